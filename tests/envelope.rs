//! Maps over two controls (fold and Hopf curves of the basic solution),
//! sensitivities of the critical input, comparisons.

use jumpcalc::branch::StabilityChangeKind;
use jumpcalc::branch::{sweep, SweepOptions, SweepResult};
use jumpcalc::envelope::{
    compare, envelope, scale_parameter, sensitivity, CompareOptions, ControlPair, Envelope,
    EnvelopeOptions, Range, SensitivityOptions,
};
use jumpcalc::model::State5;
use jumpcalc::model::{
    AlphaDerivs, BetaDerivs, Controls, Curve, Kinematics, Model, ModelOptions, PitchDerivs,
    RollDerivs, YawDerivs, DEG,
};
use jumpcalc::pss::solve::scaled_residual;
use jumpcalc::pss::stability::eigenvalues;
use jumpcalc::pss::PssOptions;
use jumpcalc::{Aircraft, Error};

fn paper() -> Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap()
}

fn po(ac_range: (f64, f64)) -> PssOptions {
    PssOptions {
        alpha_range_deg: ac_range,
        ..Default::default()
    }
}

fn sweep_at(
    m: &Model,
    mo: &ModelOptions,
    p: PssOptions,
    de: f64,
    to: f64,
    step: f64,
) -> SweepResult {
    let so = SweepOptions {
        from_deg: 0.0,
        to_deg: to,
        step_deg: step,
        pss: p,
        ..Default::default()
    };
    sweep(m, mo, &Controls::from_deg(de, 0.0, 0.0), &so).unwrap()
}

/// The fold-curve point solved exactly at this elevator that is the basic solution's fold.
fn basic_fold_on_curves(env: &Envelope, de: f64) -> Vec<f64> {
    env.fold_curves
        .iter()
        .flat_map(|c| c.points.iter())
        .filter(|p| p.at_grid && (p.c2_deg - de).abs() < 1e-9 && p.basic == Some(true))
        .map(|p| p.c1_deg)
        .collect()
}

#[test]
fn da_de_fold_curve_agrees_with_one_parameter_sweeps() {
    let ac = paper();
    let mo = ModelOptions::default();
    let p = po(ac.alpha_range_deg);
    let mut eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(0.0, 30.0, 2.0),
        Range::new(3.0, 5.0, 1.0),
        p,
    );
    eo.grid_counts = true;
    let env = envelope(&ac.model, &mo, &Controls::default(), &eo).unwrap();
    assert_eq!(env.grid.len(), 16 * 3);
    for de in [3.0, 4.0, 5.0] {
        let r = sweep_at(&ac.model, &mo, p, de, 30.0, 2.0);
        let j = r.critical.jumps.first().expect("a jump at this elevator");
        let on = basic_fold_on_curves(&env, de);
        assert_eq!(on.len(), 1, "de {de}: {on:?}");
        assert!(
            (on[0] - j.control_deg).abs() < 1e-6,
            "de {de}: map {} sweep {}",
            on[0],
            j.control_deg
        );
        let row = env.rows.iter().find(|r| r.c2_deg == de).unwrap();
        let up = row.upper_c1_deg.unwrap();
        assert!((up - j.control_deg).abs() < 1e-6);
        // the grid: the basic solution exists up to the fold, not beyond
        for c in env.grid.iter().filter(|c| c.c2_deg == de) {
            assert_eq!(c.basic_exists, c.c1_deg <= up, "{c:?}");
            assert!(c.count.unwrap() >= c.stable_count.unwrap());
            if c.basic_exists {
                assert!(c.count.unwrap() >= 1);
            }
        }
    }
    // the fold curve is one connected curve through all three rows
    let c = env
        .fold_curves
        .iter()
        .find(|c| c.points.iter().filter(|p| p.basic == Some(true)).count() == 3)
        .expect("one fold curve through the three rows");
    for w in c.points.windows(2) {
        let d = ((w[1].c1_deg - w[0].c1_deg).powi(2) + (w[1].c2_deg - w[0].c2_deg).powi(2)).sqrt();
        assert!(d < 5.0, "gap in the fold curve: {:?} {:?}", w[0], w[1]);
    }
}

#[test]
fn hopf_curves_are_hopf_points_and_rows_match_the_sweeps() {
    let ac = paper();
    let mo = ModelOptions::default();
    let p = po(ac.alpha_range_deg);
    let mut eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(0.0, 30.0, 2.0),
        Range::new(-6.0, -5.0, 1.0),
        p,
    );
    eo.grid_counts = false;
    eo.fold_curves = false;
    let env = envelope(&ac.model, &mo, &Controls::default(), &eo).unwrap();
    // Hopf curves: every point is a PSS with a complex pair on the imaginary axis
    let mut n_hopf = 0;
    for h in env.hopf_curves.iter().flat_map(|c| c.points.iter()) {
        let x = State5 {
            r: h.r_radps,
            q: h.q_radps,
            alpha: h.alpha_deg * DEG,
            beta: h.beta_deg * DEG,
            p: h.p_radps,
        };
        let u = Controls::from_deg(h.c2_deg, h.c1_deg, 0.0);
        assert!(scaled_residual(&ac.model, &mo, &x, &u) < 1e-9, "{h:?}");
        let ev = eigenvalues(&ac.model, &mo, &x, &u, &p.stability).unwrap();
        let crit = ev
            .iter()
            .filter(|z| z.1.abs() > 1e-4)
            .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
            .unwrap();
        assert!(crit.0.abs() < 1e-7, "{h:?} {ev:?}");
        assert!((crit.1.abs() - h.frequency_radps.unwrap()).abs() < 1e-6);
        n_hopf += 1;
    }
    // the rows' Hopf points on the basic solution are the sweep's (curve 1, Hopf kind)
    for de in [-6.0, -5.0] {
        let r = sweep_at(&ac.model, &mo, p, de, 30.0, 2.0);
        let sw: Vec<f64> = r
            .critical
            .stability_changes
            .iter()
            .filter(|c| c.curve == 1 && c.kind == StabilityChangeKind::Hopf)
            .map(|c| c.control_deg)
            .collect();
        let row = env.rows.iter().find(|r| r.c2_deg == de).unwrap();
        let mine: Vec<f64> = row.hopf.iter().map(|h| h.c1_deg).collect();
        assert_eq!(sw.len(), mine.len(), "de {de}: sweep {sw:?} map {mine:?}");
        for (a, b) in sw.iter().zip(&mine) {
            assert!((a - b).abs() < 1e-6, "de {de}: sweep {a} map {b}");
        }
    }
    assert!(n_hopf > 10, "only {n_hopf} Hopf-curve points");
}

/// Constant derivatives (the paper fighter's near alpha = -5 deg, rounded),
/// pitch and normal force linear in alpha.
fn linear_model() -> Model {
    let k = Curve::Const;
    let a0 = -5.0 * DEG;
    let (m0, dm0) = (0.5509, -5.475);
    let (z0, dz0) = (0.0253, -0.3505);
    Model {
        jx: 0.7057,
        jy: 0.9399,
        jz: 0.6955,
        g_over_v: 0.03698,
        roll: RollDerivs {
            beta: k(-6.083),
            p: k(-1.041),
            q: k(0.0),
            r: k(0.0056),
            da: k(3.485),
            dr: k(1.437),
        },
        pitch: PitchDerivs {
            constant: k(m0 - dm0 * a0),
            alpha: k(dm0),
            q: k(-0.449),
            alphadot: k(-0.112),
            de: k(-8.523),
        },
        yaw: YawDerivs {
            beta: k(3.930),
            p: k(0.0004),
            q: k(0.0),
            r: k(-0.1989),
            da: k(0.0991),
            dr: k(-1.796),
        },
        alpha: AlphaDerivs {
            constant: k(z0 - dz0 * a0),
            alpha: k(dz0),
            de: k(-0.02646),
        },
        beta: BetaDerivs {
            beta: k(-0.0659),
            p: k(0.0),
            r: k(0.00098),
            da: k(0.0),
            dr: k(0.01058),
        },
    }
}

/// Does the basic solution (followed from its da = 0 trim) reach `da` without
/// a fold? (The sweep over 0..da reports no jump.)
fn basic_reaches(m: &Model, mo: &ModelOptions, p: PssOptions, de: f64, da: f64) -> bool {
    // seeds at 0 and da only: the basic curve is traced from its trim anyway
    let r = sweep_at(m, mo, p, de, da, da.max(0.05));
    r.branches.iter().any(|b| b.basic) && r.critical.jumps.is_empty()
}

#[test]
fn linear_aero_boundary_matches_a_bisection_on_sweep_existence() {
    let m = linear_model();
    let mo = ModelOptions {
        kinematics: Kinematics::SmallAngle,
        ..Default::default()
    };
    let p = po((-20.0, 30.0));
    let des = [3.0, 5.0];
    let mut eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(0.0, 40.0, 2.0),
        Range::new(des[0], des[1], 2.0),
        p,
    );
    eo.grid_counts = false;
    eo.hopf_curves = false;
    let env = envelope(&m, &mo, &Controls::default(), &eo).unwrap();
    for de in des {
        let on = basic_fold_on_curves(&env, de);
        assert_eq!(on.len(), 1, "de {de}: {on:?} rows {:?}", env.rows);
        // bisection on the existence of the basic solution in whole sweeps: a
        // consistency check of the map's fold curve (continued in two
        // controls) against `sweep`'s one-control fold, not an independent
        // brute force (both rest on the same continuation and PSS search)
        let (mut lo, mut hi) = (on[0] - 0.05, on[0] + 0.05);
        assert!(basic_reaches(&m, &mo, p, de, lo));
        assert!(!basic_reaches(&m, &mo, p, de, hi));
        for _ in 0..10 {
            let mid = 0.5 * (lo + hi);
            if basic_reaches(&m, &mo, p, de, mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        assert!(hi - lo < 1e-4);
        assert!(
            on[0] >= lo - 1e-6 && on[0] <= hi + 1e-6,
            "de {de}: map {} brute force [{lo}, {hi}]",
            on[0]
        );
    }
}

#[test]
fn sensitivities_agree_with_finite_differences() {
    let ac = paper();
    let mo = ModelOptions::default();
    let p = po(ac.alpha_range_deg);
    let base = Controls::from_deg(4.0, 0.0, 0.0);
    let so = SweepOptions {
        to_deg: 28.0,
        step_deg: 4.0,
        pss: p,
        ..Default::default()
    };
    let s = sensitivity(
        &ac.model,
        &mo,
        &base,
        &SensitivityOptions {
            sweep: so,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(s.entries.len() >= 15);
    // ranked
    for w in s.entries.windows(2) {
        assert!(w[0].dcrit_deg_per_unit.abs() >= w[1].dcrit_deg_per_unit.abs());
    }
    // the built-in check (the fold re-solved on the scaled model)
    for e in s
        .entries
        .iter()
        .filter(|e| e.dcrit_deg_per_unit.abs() > 0.05)
    {
        let fd = e.fd_dcrit_deg_per_unit.unwrap();
        let rel = (fd - e.dcrit_deg_per_unit).abs() / e.dcrit_deg_per_unit.abs();
        assert!(rel < 1e-3, "{e:?}");
    }
    // independent check of the top three: whole sweeps of the scaled models
    let j0 = sweep(&ac.model, &mo, &base, &so).unwrap().critical.jumps[0].control_deg;
    assert!((j0 - s.critical_deg).abs() < 1e-6);
    let eps = 1e-3;
    for e in s.entries.iter().take(3) {
        let at = |k: f64| {
            let m = scale_parameter(&ac.model, &e.parameter, k).unwrap();
            sweep(&m, &mo, &base, &so).unwrap().critical.jumps[0].control_deg
        };
        let fd = (at(1.0 + eps) - at(1.0 - eps)) / (2.0 * eps);
        let rel = (fd - e.dcrit_deg_per_unit).abs() / e.dcrit_deg_per_unit.abs();
        assert!(
            rel < 1e-3,
            "{}: implicit {} sweeps {fd}",
            e.parameter,
            e.dcrit_deg_per_unit
        );
    }
}

#[test]
fn compare_reports_the_change_of_the_jump() {
    let ac = paper();
    let mo = ModelOptions::default();
    let p = po(ac.alpha_range_deg);
    let so = SweepOptions {
        to_deg: 28.0,
        step_deg: 4.0,
        pss: p,
        ..Default::default()
    };
    let base = Controls::from_deg(4.0, 0.0, 0.0);
    let same = compare(
        &ac.model,
        &ac.model,
        &mo,
        &base,
        &CompareOptions { sweep: so },
    )
    .unwrap();
    assert!(!same.jumps.is_empty());
    for c in same
        .jumps
        .iter()
        .chain(&same.folds)
        .chain(&same.stability_changes)
    {
        assert_eq!(c.change_deg, Some(0.0), "{c:?}");
    }
    let b = scale_parameter(&ac.model, "yaw.beta", 1.2).unwrap();
    let r = compare(&ac.model, &b, &mo, &base, &CompareOptions { sweep: so }).unwrap();
    let ja = sweep(&ac.model, &mo, &base, &so).unwrap().critical.jumps[0].control_deg;
    let jb = sweep(&b, &mo, &base, &so).unwrap().critical.jumps[0].control_deg;
    let j = &r.jumps[0];
    assert_eq!(j.a_deg, Some(ja));
    assert_eq!(j.b_deg, Some(jb));
    assert!((j.change_deg.unwrap() - (jb - ja)).abs() < 1e-12);
    assert!(scale_parameter(&ac.model, "no.such", 1.0).is_err());
}

#[test]
fn huge_grids_and_bad_ranges_are_refused() {
    let ac = paper();
    let mo = ModelOptions::default();
    let eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(-30.0, 30.0, 0.01),
        Range::new(-10.0, 10.0, 0.01),
        po(ac.alpha_range_deg),
    );
    let e = envelope(&ac.model, &mo, &Controls::default(), &eo).unwrap_err();
    assert!(matches!(e, Error::LimitExceeded { .. }), "{e:?}");
    let mut eo2 = eo;
    eo2.c1 = Range::new(5.0, 1.0, 1.0);
    // the crate's one range check and message (`jumpcalc::range`), as the request's
    let e = envelope(&ac.model, &mo, &Controls::default(), &eo2).unwrap_err();
    assert!(matches!(e, Error::InvalidValue { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "`c1.to_deg` = 1: must be greater than from_deg (5)"
    );
    eo2.c1 = Range::new(0.0, 1.0, f64::NAN);
    assert!(envelope(&ac.model, &mo, &Controls::default(), &eo2).is_err());
    // the sensitivity's step: the request's check (0..0.1), before the sweep
    let e = sensitivity(
        &ac.model,
        &mo,
        &Controls::default(),
        &SensitivityOptions {
            fd_relative_step: 0.5,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        format!("{}: {e}", e.kind()),
        "InvalidValue: `fd_relative_step` = 0.5: must be finite and within 0..0.1"
    );
}

#[test]
fn cli_envelope_json_names_the_controls() {
    let exe = env!("CARGO_BIN_EXE_jumpcalc");
    let out = std::process::Command::new(exe)
        .args([
            "envelope",
            "--aircraft",
            "paper-fighter",
            "--da",
            "0:30:10",
            "--dr",
            "-2:2:2",
            "--de",
            "4",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["c1"], "da");
    assert_eq!(v["c2"], "dr");
    let cell = &v["grid"][0];
    assert!(
        cell["da_deg"].is_number() && cell["dr_deg"].is_number(),
        "{cell}"
    );
    assert!(v["rows"][0]["upper_da_deg"].is_number());
    let bad = std::process::Command::new(exe)
        .args(["envelope", "--da", "0:30:5", "--de", "4"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let s = std::process::Command::new(exe)
        .args([
            "sensitivity",
            "--de",
            "4",
            "--da",
            "0:28:4",
            "--no-fd",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
    let v: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    assert!(v["entries"][0]["dcrit_deg_per_unit"].is_number());
    let c = std::process::Command::new(exe)
        .args([
            "compare",
            "--scale",
            "roll.p=1.1",
            "--de",
            "4",
            "--da",
            "0:28:4",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
}
