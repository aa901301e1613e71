//! Branch diagrams and critical inputs on the shipped presets.

use jumpcalc::branch::{sweep, SweepOptions, SweepResult};
use jumpcalc::model::equations::{jacobian, pss_residual, JacobianKind};
use jumpcalc::model::{Controls, ModelOptions, State5, DEG};
use jumpcalc::pss::{find_all, PssOptions, Stability};
use jumpcalc::Aircraft;
use nalgebra::{Matrix5, Matrix6, Vector6};

fn paper() -> Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap()
}

/// Model options (qr term on or off) and the default sweep over the aircraft's alpha range.
fn options(ac: &Aircraft, qr: bool) -> (ModelOptions, SweepOptions) {
    let mo = ModelOptions {
        qr_term: qr,
        ..Default::default()
    };
    let so = SweepOptions {
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    (mo, so)
}

fn run(ac: &Aircraft, de: f64) -> SweepResult {
    let so = SweepOptions {
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    sweep(
        &ac.model,
        &ModelOptions::default(),
        &Controls::from_deg(de, 0.0, 0.0),
        &so,
    )
    .unwrap()
}

/// Independent fold solve: Newton on F(x, da) = 0, det(dF/dx) = 0 with a
/// finite-difference Jacobian of the extended system.
fn direct_fold(ac: &Aircraft, de: f64, x0: State5, da0: f64) -> (State5, f64) {
    let m = &ac.model;
    let o = ModelOptions::default();
    let g = |y: &Vector6<f64>| -> Vector6<f64> {
        let x = State5::from_array([y[0], y[1], y[2], y[3], y[4]]);
        let u = Controls {
            de_rad: de * DEG,
            da_rad: y[5],
            dr_rad: 0.0,
        };
        let f = pss_residual(m, &o, &x, &u);
        let j = jacobian(m, &o, &x, &u, JacobianKind::Pss);
        let d = Matrix5::from_fn(|i, k| j[i][k]).determinant();
        Vector6::new(f[0], f[1], f[2], f[3], f[4], d)
    };
    let a = x0.to_array();
    let mut y = Vector6::new(a[0], a[1], a[2], a[3], a[4], da0);
    for _ in 0..50 {
        let gy = g(&y);
        let h = 1e-7;
        let jm = Matrix6::from_fn(|i, k| {
            let mut yp = y;
            let mut ym = y;
            yp[k] += h;
            ym[k] -= h;
            (g(&yp)[i] - g(&ym)[i]) / (2.0 * h)
        });
        let dy = jm.lu().solve(&(-gy)).unwrap();
        y += dy;
        if dy.norm() < 1e-13 {
            break;
        }
    }
    (State5::from_array([y[0], y[1], y[2], y[3], y[4]]), y[5])
}

#[test]
fn negative_g_basic_solution_folds_near_20_deg_and_jumps_to_a_stable_high_roll_rate_state() {
    let ac = paper();
    let r = run(&ac, 4.0);
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    assert_eq!(basic.number, 1);
    assert_eq!(r.critical.jumps.len(), 1, "{:?}", r.critical.jumps);
    let j = &r.critical.jumps[0];
    // The paper: "for aileron levels greater than about 20 deg, the basic solution
    // disappears". The reconstruction puts the fold at 20.8 (data README, target 3b).
    assert!(
        (j.control_deg - 20.0).abs() < 1.5,
        "fold at {}",
        j.control_deg
    );
    // basic curve stable up to the fold
    assert!(basic
        .points
        .iter()
        .filter(|p| p.control_deg < j.control_deg - 0.5)
        .all(|p| p.stability == Stability::Stable));
    // destination: the stable high-roll-rate branch (data README 3c, v2: p about 3.0, alpha about 8 deg)
    let stable: Vec<_> = j
        .destinations
        .iter()
        .filter(|d| d.1.stability == Stability::Stable)
        .collect();
    assert_eq!(stable.len(), 1, "{:?}", j.destinations);
    let d = &stable[0].1.state;
    let (p, alpha_deg) = (d.p, d.alpha / DEG);
    assert!(
        p > 2.7 && p < 3.6 && alpha_deg > 3.0 && alpha_deg < 10.0,
        "{d:?}"
    );
    assert!(stable[0].0 > 1, "destination must lie on a traced curve");

    // the fold agrees with a direct solve of F = 0, det(F_x) = 0 to 1e-6 deg
    let f = r
        .critical
        .folds
        .iter()
        .find(|f| f.curves.0 == 1 || f.curves.1 == 1)
        .unwrap();
    let x0 = f.state.state;
    let (_, da) = direct_fold(&ac, 4.0, x0, f.control_deg * DEG);
    assert!(
        (da / DEG - f.control_deg).abs() < 1e-6,
        "sweep {} direct {}",
        f.control_deg,
        da / DEG
    );
}

#[test]
fn one_g_basic_solution_persists_and_is_the_only_stable_one() {
    let ac = paper();
    let r = run(&ac, -2.8);
    assert!(r.critical.jumps.is_empty(), "{:?}", r.critical.jumps);
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    let last = basic.points.last().unwrap();
    assert!((last.control_deg - 30.0).abs() < 1e-9);
    // data README target 2b (v2): p = 1.62 rad/s, alpha 7.4 deg at 30
    assert!((last.state.p - 1.62).abs() < 0.05 && (last.state.alpha / DEG - 7.4).abs() < 0.3);
    assert!(basic
        .points
        .iter()
        .all(|p| p.stability == Stability::Stable));
    for b in r.branches.iter().filter(|b| !b.basic) {
        assert!(
            b.points.iter().all(|p| p.stability != Stability::Stable),
            "curve {} has a stable point",
            b.number
        );
    }
    // five PSS for da >= 8 (the reconstruction has 7 below about 7.4: data README target 2a)
    for s in r.seeds.iter().filter(|s| s.control_deg >= 8.0) {
        assert_eq!(s.count, 5, "da {}", s.control_deg);
        assert_eq!(s.stable_count, 1);
    }
    // far apart in alpha: closeness in p alone is not closeness
    let ca = r.critical.closest_approach.as_ref().unwrap();
    assert!(ca.distance > 1.0, "{ca:?}");
}

#[test]
fn positive_g_roll_reversal_then_fold_with_no_stable_state_beyond() {
    let ac = paper();
    let r = run(&ac, -10.8);
    let basic = r.branches.iter().find(|b| b.basic).unwrap();
    // roll reversal: positive aileron, negative roll rate on the basic curve
    assert!(basic
        .points
        .iter()
        .filter(|p| p.control_deg > 0.5)
        .all(|p| p.state.p < 0.0));
    let j = r.critical.jumps.first().expect("basic solution must end");
    // The paper: near 4 deg; the reconstruction is 1.7 deg late (README target 4).
    assert!(
        j.control_deg > 3.5 && j.control_deg < 6.5,
        "{}",
        j.control_deg
    );
    assert!(
        j.destinations
            .iter()
            .all(|d| d.1.stability != Stability::Stable),
        "{:?}",
        j.destinations
    );
}

#[test]
fn every_curve_point_solves_the_pss_equations_and_every_seed_lies_on_a_curve() {
    let ac = paper();
    let o = ModelOptions::default();
    let po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let r = run(&ac, 4.0);
    for b in &r.branches {
        for p in &b.points {
            assert!(
                p.residual < 1e-9,
                "curve {} da {} residual {}",
                b.number,
                p.control_deg,
                p.residual
            );
        }
    }
    for da in [0.0, 7.5, 16.0, 20.5, 25.0] {
        let set = find_all(&ac.model, &o, &Controls::from_deg(4.0, da, 0.0), &po).unwrap();
        for s in &set.states {
            let on = r.branches.iter().any(|b| {
                b.points.windows(2).any(|w| {
                    let (a, c) = (&w[0], &w[1]);
                    if (a.control_deg - da) * (c.control_deg - da) > 0.0 {
                        return false;
                    }
                    let t = if c.control_deg != a.control_deg {
                        (da - a.control_deg) / (c.control_deg - a.control_deg)
                    } else {
                        0.0
                    };
                    let pa = a.state.p + t * (c.state.p - a.state.p);
                    let al = a.state.alpha + t * (c.state.alpha - a.state.alpha);
                    (pa - s.state.p).abs() < 0.02 && (al - s.state.alpha).abs() < 0.3 * DEG
                })
            });
            assert!(
                on,
                "PSS at da {da} (p {}, alpha {} deg) is on no curve",
                s.state.p,
                s.state.alpha / DEG
            );
        }
    }
}

#[test]
fn no_curve_is_traced_twice_nor_lists_a_point_twice() {
    // With long continuation steps, fixed-control Newton could not tell a
    // fold's two close PSS apart, a seed on the basic path was not marked
    // covered and the whole path came out twice (de = -10.8 with qr: 10 curves
    // instead of 6).
    let paper = paper();
    let f16 = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").unwrap()).unwrap();
    // (aircraft, qr, elevators, rudder); the F-16 has folds on table breakpoints
    // and close branches (longer steps once jumped between them at de 1, dr 5)
    let runs: [(&Aircraft, bool, &[f64], f64); 6] = [
        (&paper, false, &[-2.8, 4.0, -10.8], 0.0),
        (&paper, true, &[-2.8, 4.0, -10.8], 0.0),
        // a fold on a table breakpoint (alpha 20 deg at da 17.7): longer steps
        // made the path turn back on itself there
        (&paper, false, &[1.0], -4.0),
        (&f16, false, &[-0.565, -2.0], 0.0),
        (&f16, false, &[1.0], 5.0),
        (&f16, true, &[1.0, 5.0], 0.0),
    ];
    for (ac, qr, des, dr) in runs {
        let (mo, so) = options(ac, qr);
        for &de in des {
            let r = sweep(&ac.model, &mo, &Controls::from_deg(de, 0.0, dr), &so).unwrap();
            let ends = |b: &jumpcalc::branch::Branch| {
                let (f, l) = (&b.points[0], &b.points[b.points.len() - 1]);
                [
                    f.control_deg,
                    f.state.p,
                    f.state.alpha,
                    l.control_deg,
                    l.state.p,
                    l.state.alpha,
                ]
            };
            for (i, a) in r.branches.iter().enumerate() {
                for b in &r.branches[i + 1..] {
                    let (ea, eb) = (ends(a), ends(b));
                    let same = ea.iter().zip(&eb).all(|(x, y)| (x - y).abs() < 1e-7);
                    assert!(
                        !same,
                        "{} de {de} dr {dr} qr {qr}: curves {} and {} coincide",
                        ac.name, a.number, b.number
                    );
                }
            }
            // nor overlaps another along a stretch: curve a's interior points
            // against curve b interpolated at their control values (curves are
            // single-valued in the control between folds; base of F-16 de 5 with
            // qr once had a curve traced twice with different end points)
            for a in &r.branches {
                for b in r.branches.iter().filter(|b| b.number != a.number) {
                    let on_b = a.points[1..a.points.len().saturating_sub(1)]
                        .iter()
                        .filter(|pa| {
                            b.points.windows(2).any(|w| {
                                let (lo, hi) = (w[0].control_deg, w[1].control_deg);
                                // (fold partners are close near their common end)
                                let (b0, b1) = b.control_range_deg();
                                let near_end =
                                    (pa.control_deg - b0).abs().min((pa.control_deg - b1).abs())
                                        < 0.01;
                                if near_end || !(lo < pa.control_deg && pa.control_deg < hi) {
                                    return false;
                                }
                                let f = (pa.control_deg - lo) / (hi - lo);
                                let at = |g: fn(&State5) -> f64| {
                                    g(&w[0].state) + f * (g(&w[1].state) - g(&w[0].state))
                                };
                                (at(|x| x.p) - pa.state.p).abs() < 2e-3
                                    && (at(|x| x.alpha) - pa.state.alpha).abs() < 2e-4
                            })
                        })
                        .count();
                    assert!(
                        on_b <= 2,
                        "{} de {de} dr {dr} qr {qr}: {on_b} points of curve {} lie on curve {}",
                        ac.name,
                        a.number,
                        b.number
                    );
                }
            }
            // and no curve lists a point twice (every curve starting on the
            // swept range's end once began with its first point twice)
            for b in &r.branches {
                for w in b.points.windows(2) {
                    let d = (w[1].control_deg - w[0].control_deg).abs()
                        + (w[1].state.p - w[0].state.p).abs()
                        + (w[1].state.alpha - w[0].state.alpha).abs();
                    assert!(
                        d > 1e-10,
                        "{} de {de} dr {dr} qr {qr}: curve {} repeats the point at {} deg",
                        ac.name,
                        b.number,
                        w[0].control_deg
                    );
                }
            }
            if de == -10.8 {
                assert_eq!(r.branches.len(), 6, "de {de} qr {qr}");
            }
            if de == -0.565 {
                assert_eq!(r.branches.len(), 15, "F-16 de {de}");
            }
        }
    }
}

/// Counts of unstable (real, complex) eigenvalues, as the sweep counts them.
fn unstable_counts(ev: &[(f64, f64)], tol: f64) -> (usize, usize) {
    let real = |z: &&(f64, f64)| z.1.abs() <= tol * (1.0 + z.0.abs());
    let r = ev.iter().filter(|z| real(z) && z.0 >= 0.0).count();
    let c = ev.iter().filter(|z| !real(z) && z.0 >= 0.0).count();
    (r, c)
}

#[test]
fn every_stability_change_of_a_densely_sampled_curve_is_reported() {
    // Each curve is resampled at 40 points between consecutive points (the
    // corrector on hyperplanes across the chord) and every change of the
    // unstable-eigenvalue counts away from the curve's ends must be within
    // 0.02 deg of a reported one. Longer continuation steps first merged a
    // Hopf and a real crossing 0.02 deg apart (paper, de 4) and lost changes
    // next to F-16 fold tips.
    use jumpcalc::branch::continuation::{scale, Problem};
    use jumpcalc::pss::stability::eigenvalues_from;
    let paper = paper();
    let f16 = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").unwrap()).unwrap();
    let runs: [(&Aircraft, bool, f64, f64); 4] = [
        (&paper, false, 4.0, 0.0),
        (&paper, false, 4.0, 4.0),
        (&f16, false, -0.565, 0.0),
        (&f16, true, 1.0, 5.0),
    ];
    for (ac, qr, de, dr) in runs {
        let (mo, so) = options(ac, qr);
        let base = Controls::from_deg(de, 0.0, dr);
        let r = sweep(&ac.model, &mo, &base, &so).unwrap();
        let pb = Problem {
            model: &ac.model,
            opts: &mo,
            base,
            swept: so.swept,
            fast: None,
        };
        let tol = so.pss.stability.real_tol_per_s;
        let counts = |y: &Vector6<f64>| {
            let (x, l) = Problem::state(y);
            eigenvalues_from(&pb.src(), &mo, &x, &pb.controls(l), &so.pss.stability)
                .map(|e| unstable_counts(&e, tol))
        };
        let mut checked = 0;
        for b in &r.branches {
            let (lo, hi) = b.control_range_deg();
            let mut prev = None;
            for w in b.points.windows(2) {
                let ya = Problem::pack(&w[0].state, w[0].control_deg * DEG);
                let yb = Problem::pack(&w[1].state, w[1].control_deg * DEG);
                let chord = scale(&yb) - scale(&ya);
                let len = chord.norm();
                if len < 1e-9 {
                    continue;
                }
                let m = 40;
                for k in 0..=m {
                    let y = match k {
                        0 => Some(ya),
                        k if k == m => Some(yb),
                        k => pb
                            .point_at(&ya, &(chord / len), len * k as f64 / m as f64)
                            .filter(|y| {
                                let zl = scale(&ya) + chord * (k as f64 / m as f64);
                                (scale(y) - zl).norm() < 0.5 * len
                            }),
                    };
                    let Some(c) = y.as_ref().and_then(counts) else {
                        continue;
                    };
                    let y = y.unwrap();
                    let at = y[5] / DEG;
                    if prev.is_some_and(|p| p != c)
                        && (at - lo).abs() > 1e-3
                        && (at - hi).abs() > 1e-3
                    {
                        checked += 1;
                        assert!(
                            r.critical
                                .stability_changes
                                .iter()
                                .any(|s| s.curve == b.number && (s.control_deg - at).abs() < 0.02),
                            "{} de {de} dr {dr} qr {qr}: curve {} changes {:?} -> {c:?} at {at:.5} deg, not reported",
                            ac.name,
                            b.number,
                            prev.unwrap()
                        );
                    }
                    prev = Some(c);
                }
            }
        }
        assert!(checked > 0, "{} de {de}: no change sampled", ac.name);
    }
}

#[test]
fn without_a_symmetric_trim_there_is_no_basic_solution() {
    // F-16 at de = 5 and 10 deg: no symmetric trim (p = r = beta = 0) in the
    // alpha range, only autorotating mirror pairs. Issue 24 item 5: no curve
    // is labelled basic (it once was the member of the pair that rolls with
    // the aileron, and a jump was reported from it), no jump is reported, and
    // the sweep says why.
    let f16 = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").unwrap()).unwrap();
    for qr in [false, true] {
        let (mo, so) = options(&f16, qr);
        for de in [5.0, 10.0] {
            let r = sweep(&f16.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so).unwrap();
            let at0 =
                find_all(&f16.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so.pss).unwrap();
            assert!(
                at0.states.iter().all(|s| s.state.p.abs() > 1e-3),
                "qr {qr} de {de}: a trim exists after all"
            );
            assert!(!at0.states.is_empty(), "qr {qr} de {de}: no PSS at all");
            assert!(r.branches.iter().all(|b| !b.basic), "qr {qr} de {de}");
            assert!(
                r.critical.jumps.is_empty(),
                "qr {qr} de {de}: {:?}",
                r.critical.jumps
            );
            assert!(
                r.warnings.iter().any(|w| w.contains("no symmetric trim")),
                "qr {qr} de {de}: {:?}",
                r.warnings
            );
        }
    }
}

fn symmetric_jet() -> Aircraft {
    jumpcalc::parse_aircraft(include_str!("fixtures/aircraft/symmetric-jet.json")).unwrap()
}

fn jet_sweep(ac: &Aircraft, p_max: f64, to_deg: f64) -> SweepResult {
    let mo = ModelOptions {
        qr_term: true,
        kinematics: jumpcalc::model::Kinematics::SmallAngle,
        gravity: jumpcalc::model::Gravity::None,
        ..Default::default()
    };
    let so = SweepOptions {
        to_deg,
        step_deg: 1.0,
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            p_max_radps: p_max,
            ..Default::default()
        },
        ..Default::default()
    };
    sweep(&ac.model, &mo, &Controls::from_deg(0.0, 0.0, 0.0), &so).unwrap()
}

/// Issue 24 items 1 and 4: the symmetric jet at de = 0: the basic curve is
/// the symmetric roll p = 5 da (alpha = 0) from the trim; where it leaves the
/// roll-rate bound the sweep says so, and the bound is an option.
#[test]
fn symmetric_roll_is_drawn_and_the_roll_rate_bound_is_reported() {
    let ac = symmetric_jet();
    let r = jet_sweep(&ac, 2.0, 30.0);
    let basic = r.branches.iter().find(|b| b.basic).expect("basic curve");
    for pt in &basic.points {
        let p = 5.0 * pt.control_deg * DEG;
        assert!(pt.state.alpha.abs() < 1e-9, "{pt:?}");
        assert!((pt.state.p - p).abs() < 1e-9, "{pt:?}");
    }
    // p = 2 at da = 2/5 rad = 22.92 deg: the curve ends there, with a warning
    let (_, hi) = basic.control_range_deg();
    assert!((hi - 0.4 / DEG).abs() < 1e-6, "ends at {hi}");
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("roll-rate bound |p| = 2 rad/s") && w.contains("--p-max")),
        "{:?}",
        r.warnings
    );
    // with the bound raised the curve goes on to the end of the range, no warning
    let r = jet_sweep(&ac, 10.0, 30.0);
    let basic = r.branches.iter().find(|b| b.basic).expect("basic curve");
    assert!((basic.control_range_deg().1 - 30.0).abs() < 1e-9);
    assert!(
        !r.warnings.iter().any(|w| w.contains("roll-rate bound")),
        "{:?}",
        r.warnings
    );
}

/// Issue 24 item 5: with no symmetric trim at the elevator there is no basic
/// solution and no jump, and the sweep says so.
#[test]
fn no_trim_no_basic_solution_and_no_jump() {
    let mut ac = symmetric_jet();
    // a nose-down moment no alpha in range balances: T(alpha) = -5 - 5 alpha
    // vanishes only at alpha = -57 deg
    ac.model.pitch.constant = jumpcalc::model::Curve::Const(-5.0);
    let r = jet_sweep(&ac, 10.0, 30.0);
    assert!(
        r.branches.iter().all(|b| !b.basic),
        "{:?}",
        r.branches.len()
    );
    assert!(r.critical.jumps.is_empty(), "{:?}", r.critical.jumps);
    assert!(
        r.warnings.iter().any(|w| w.contains("no symmetric trim")),
        "{:?}",
        r.warnings
    );
}

/// The native numbers that `tests/node/analysis.test.mjs` compares the wasm
/// build with (issue 24 item 6): the jump of the paper fighter at de = 4 deg
/// with the aircraft's defaults and the default sweep (what
/// `paper.sweep({ de_deg: 4 })` computes). The fixture must match this build
/// to 1e-12; `JUMPCALC_WRITE_FIXTURES=1` rewrites it.
#[test]
fn native_reference_for_the_wasm_check() {
    let ac = paper();
    let so = SweepOptions {
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    let r = sweep(
        &ac.model,
        &ac.defaults,
        &Controls::from_deg(4.0, 0.0, 0.0),
        &so,
    )
    .unwrap();
    let j = &r.critical.jumps[0];
    let got = [
        j.control_deg,
        j.basic_at_fold.state.p,
        j.basic_at_fold.state.alpha / DEG,
        j.basic_at_fold.state.beta / DEG,
    ];
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/native/fold-de4.json");
    let text = format!(
        "{{\n  \"what\": \"paper-fighter sweep de = 4 deg, defaults: critical.jumps[0] (tests/branch.rs native_reference_for_the_wasm_check)\",\n  \"control_deg\": {:e},\n  \"p_radps\": {:e},\n  \"alpha_deg\": {:e},\n  \"beta_deg\": {:e}\n}}\n",
        got[0], got[1], got[2], got[3]
    );
    if std::env::var("JUMPCALC_WRITE_FIXTURES").is_ok() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("fixture")).unwrap();
    for (k, x) in ["control_deg", "p_radps", "alpha_deg", "beta_deg"]
        .iter()
        .zip(got)
    {
        let want = v[k].as_f64().unwrap();
        assert!(
            (x - want).abs() <= 1e-12 * (1.0 + want.abs()),
            "{k}: native {x:e}, fixture {want:e} (rewrite with JUMPCALC_WRITE_FIXTURES=1)"
        );
    }
}

#[test]
fn the_core_checks_its_options_with_the_requests_messages() {
    // `SweepOptions::validate` and `PssOptions::validate` use the crate's one set of range
    // checks (`jumpcalc::range`): the same kind and message as a bad request field.
    let msg = |so: SweepOptions| {
        let e = so.validate().unwrap_err();
        format!("{}: {e}", e.kind())
    };
    let d = SweepOptions::default();
    assert_eq!(
        msg(SweepOptions { to_deg: 95.0, ..d }),
        "InvalidValue: `to_deg` = 95: must be finite and within +-90 deg"
    );
    assert_eq!(
        msg(SweepOptions {
            from_deg: 5.0,
            to_deg: 5.0,
            ..d
        }),
        "InvalidValue: `to_deg` = 5: must be greater than from_deg (5)"
    );
    assert_eq!(
        msg(SweepOptions {
            step_deg: 1e-4,
            ..d
        }),
        "LimitExceeded: sweep points: 300001 requested, the limit is 20000"
    );
    let pss = |p: PssOptions| msg(SweepOptions { pss: p, ..d });
    let po = PssOptions::default();
    assert_eq!(
        pss(PssOptions {
            alpha_range_deg: (10.0, -10.0),
            ..po
        }),
        "InvalidValue: `alpha_range_deg[1]` = -10: must be greater than alpha_range_deg[0] (10)"
    );
    assert_eq!(
        pss(PssOptions {
            alpha_step_deg: 0.0,
            ..po
        }),
        "InvalidValue: `alpha_step_deg` = 0: must be positive and finite"
    );
    assert_eq!(
        msg(SweepOptions {
            beta_scale_deg: f64::NAN,
            ..d
        }),
        "InvalidValue: `beta_scale_deg` = NaN: must be positive and finite"
    );
}
