//! The PSS solver (`jumpcalc::pss::find_all`) checked against an independent
//! brute-force search (tests/support: dense (alpha, p) grid, (q, r, beta)
//! from Eqs. (1)-(3) as a 3x3 linear system, Newton on all five equations),
//! plus hard cases (fold, mirror symmetry, tiny aileron, a PSS at a table
//! breakpoint), linear aircraft with exact PSS counts, grid independence and
//! the effect of the qr term.
//!
//! Run: `cargo test --test pss -- --nocapture` (debug, ~35 s on 2 busy
//! cores; the counts are printed). The dense sweeps (the full sweep of the
//! presets, a dense aileron sweep, the degenerate cases) are in
//! `tests/dense_completeness.rs`, run in release.
//!
//! History: the solver of commit ae5ba30 missed 4 of 571 brute-force PSS in
//! the full sweep and 15 of 3331 in the dense aileron sweep, among them the
//! BASIC solution of the paper fighter at de = +4 for da = 0.25 ... 1.5 and
//! of the F-16 at de = -0.565 for da = 0.25, 0.5 (two zeros of the deflated
//! resultant inside one alpha sample interval; the `solver_misses_*` tests
//! below keep those settings). The solver of 136019e missed 6 and 47, and
//! one state of a split mirror pair at da = 1e-4
//! (`tiny_aileron_splits_mirror_pairs`). Both dense sweeps have found no miss
//! since (0 of 536 and 0 of 3133 on the presets as of 7867136), and the list
//! of known misses that let them pass is gone. A symmetric aircraft at
//! de = 0 (PSS at alpha exactly 0, where the quartic (10) vanishes for every
//! p) gave an empty set until the common-root guesses also took the roots of
//! (11)/(12): `tests/dense_completeness.rs`.

mod support;
#[path = "support/tally.rs"]
mod tally;

use jumpcalc::model::{
    AlphaDerivs, BetaDerivs, Controls, Curve, Extrapolation, Interpolation, Kinematics, Model,
    ModelOptions, PitchDerivs, RollDerivs, State5, Table, YawDerivs, DEG,
};
use jumpcalc::pss::{find_all, PssOptions, Stability};
use nalgebra::{Matrix4, Vector4};
use support::*;
use tally::*;

/// Always-on subset of the sweep (about 20 s in debug).
#[test]
fn brute_force_agrees_with_solver_representative_controls() {
    let mut t = Tally::default();
    let f16 = preset("f16");
    for (de, da, dr, qr) in [
        (-0.565, 0.0, 0.0, false),
        (-0.565, 10.0, 5.0, true),
        (-0.565, 20.0, 5.0, false),
        (1.0, 10.0, 5.0, false),
        (1.0, 20.0, 0.0, true),
        (-2.0, 5.0, 5.0, false),
    ] {
        let bo = brute_opts(f16.alpha_range_deg);
        Setup::new("f16", &f16.model, f16.alpha_range_deg, &bo, false).check(
            &mut t,
            &qr_opts(qr),
            (de, da, dr),
        );
    }
    let pf = preset("paper-fighter");
    for (de, da, qr) in [
        (-2.8, 0.0, false),
        (-2.8, 5.0, true),
        (-2.8, 20.0, false),
        (4.0, 15.0, false),
        (4.0, 30.0, true),
        (-10.8, 5.0, true),
        (-10.8, 15.0, false),
    ] {
        let bo = brute_opts(pf.alpha_range_deg);
        Setup::new("paper-fighter", &pf.model, pf.alpha_range_deg, &bo, false).check(
            &mut t,
            &qr_opts(qr),
            (de, da, 0.0),
        );
    }
    report("representative sweep", &t);
}

/// The brute force's prescreen (Newton only near sign changes of Eqs. 4, 5)
/// finds what Newton from every point of a 1 deg x 0.2 rad/s grid finds.
#[test]
fn brute_force_prescreen_loses_nothing() {
    {
        let (name, de, da, dr) = ("paper-fighter", -10.8, 5.0, 0.0);
        let a = preset(name);
        let o = qr_opts(true);
        let u = Controls::from_deg(de, da, dr);
        let fast = brute_force(&a.model, &o, &u, &brute_opts(a.alpha_range_deg));
        let mut bo = BruteOptions::new(a.alpha_range_deg);
        bo.prescreen = false;
        let full = brute_force(&a.model, &o, &u, &bo);
        let c = compare(&full, &fast, MATCH_TOL, &bo);
        println!(
            "{name} de={de} da={da} dr={dr}: exhaustive {} prescreened {}",
            full.len(),
            fast.len()
        );
        assert!(c.missing.is_empty(), "prescreen lost {:?}", c.missing);
    }
}

// ---------------------------------------------------------------------------
// Solver failures found by the brute force. Each test fails until fixed.
//
// Cause (diagnosed with the public `pss::elimination` / `pss::resultant`):
// the deflated resultant R~(alpha) has two zeros inside one 0.25 deg sample
// interval whose end values have the same sign, and the left or right sample
// is not a same-sign local minimum of |R~| (its other neighbour has the
// opposite sign), so `scan` neither brackets nor refines them.
// ---------------------------------------------------------------------------

fn assert_found(name: &str, o: ModelOptions, u: Controls, want: State5) {
    let a = preset(name);
    assert!(
        max_abs_residual(&a.model, &o, &u, &want) < 1e-12,
        "reference state"
    );
    let set = solve(&a.model, &o, &u, a.alpha_range_deg);
    let got: Vec<State5> = set.states.iter().map(|s| s.state).collect();
    assert!(
        got.iter().any(|s| same(s, &want, MATCH_TOL)),
        "{name} {u:?} qr={}: solver misses the PSS {}\nsolver set:\n{}",
        o.qr_term,
        fmt_state(&want),
        got.iter().map(fmt_state).collect::<Vec<_>>().join("\n")
    );
}

/// Paper fighter, de = +4, da = 0.5 deg, dr = 0: the solver misses the BASIC
/// solution (continuation of the trim p = 0 at alpha = -5.1 deg). R~ has
/// zeros at alpha = -5.1859 and -5.1007 deg, both in the sample interval
/// (-5.25, -5.0). With alpha_step_deg 0.1 or 0.5 it is found.
#[test]
fn solver_misses_basic_pss_paper_fighter_de4_da0p5() {
    let want = State5 {
        alpha: -0.089023711897864,
        p: 0.039191538038927,
        q: -0.061048424919826,
        r: -0.003460997626089,
        beta: -0.000630642809150,
    };
    let u = Controls::from_deg(4.0, 0.5, 0.0);
    assert_found("paper-fighter-v1", qr_opts(false), u, want);
    let want_qr = State5 {
        alpha: -0.089023601729549,
        p: 0.039010672367057,
        q: -0.061048167060953,
        r: -0.003445009785742,
        beta: -0.000627907483900,
    };
    assert_found("paper-fighter-v1", qr_opts(true), u, want_qr);
    // and the set then depends on the alpha step (6 PSS at 0.25 deg, 7 at 0.1 and 0.5)
    let a = preset("paper-fighter");
    let count = |step: f64| {
        let po = PssOptions {
            alpha_range_deg: a.alpha_range_deg,
            alpha_step_deg: step,
            ..Default::default()
        };
        find_all(&a.model, &qr_opts(false), &u, &po)
            .unwrap()
            .states
            .len()
    };
    assert_eq!(
        count(0.25),
        count(0.1),
        "PSS count depends on alpha_step_deg"
    );
}

/// F-16, de = -0.565, da = 5, dr = 0, qr off: misses the PSS at alpha =
/// 29.3755 deg, p = -0.0285 (the same state exists, and is found, with qr
/// on; there it is stable). R~ has zeros at 29.335 and 29.3755 deg inside the
/// sample interval (29.2008, 29.4508). alpha_step_deg 0.1 finds it, 0.5 not.
/// Also with the file's defaults (theta0 = 3.43 deg): alpha = 29.3723 deg.
#[test]
fn solver_misses_pss_f16_de_m0p565_da5() {
    let want = State5 {
        alpha: 0.512698892251412,
        p: -0.028455557704148,
        q: 0.261813241373323,
        r: -0.027105928694032,
        beta: 0.044279443476697,
    };
    assert_found(
        "f16",
        qr_opts(false),
        Controls::from_deg(-0.565, 5.0, 0.0),
        want,
    );
}

/// F-16, de = +1, da = 0, dr = +5, qr off: two PSS 0.003 deg apart in alpha
/// (a near-fold pair), both missed since 136019e (found by ae5ba30). The
/// first is a PSS with default options (theta0 = 0), the second with the
/// file's defaults (theta0 = 3.43 deg); the test picks the options under
/// which each satisfies the equations.
#[test]
fn solver_misses_close_pair_f16_de1_dr5() {
    let f16 = preset("f16");
    let u = Controls::from_deg(1.0, 0.0, 5.0);
    for want in [
        State5 {
            alpha: 0.515655488419099,
            p: -0.633152965999452,
            q: 0.268172006284030,
            r: -0.359086580769463,
            beta: -0.002847709152430,
        },
        State5 {
            alpha: 0.515707354540998,
            p: -0.633125944367350,
            q: 0.268067438911418,
            r: -0.359118794437817,
            beta: -0.002832075579399,
        },
    ] {
        let o = [qr_opts(false), f16.defaults]
            .into_iter()
            .find(|o| max_abs_residual(&f16.model, o, &u, &want) < 1e-12)
            .expect("reference state is a PSS under one of the option sets");
        assert_found("f16", o, u, want);
    }
}

// ---------------------------------------------------------------------------
// Hard cases
// ---------------------------------------------------------------------------

/// (a) Fold of the basic branch of the paper fighter at de = +4 (da ~ 20.8).
/// Bisect on the solver's PSS count to 1e-4 deg; just below, the merging
/// pair is closer than the 0.25 deg alpha grid; both must be found, distinct,
/// and confirmed by a refined local brute force; just above, the local brute
/// force must find nothing there (so the count drop is a real fold, not a
/// solver miss).
#[test]
fn fold_pair_closer_than_grid_is_found() {
    let a = preset("paper-fighter");
    let m = &a.model;
    let o = qr_opts(false);
    let range = a.alpha_range_deg;
    let count = |da: f64| {
        solve(m, &o, &Controls::from_deg(4.0, da, 0.0), range)
            .states
            .len()
    };
    // bracket from following the basic branch with Newton (no solver):
    // it exists at da = lo and is gone at lo + 0.25 (about 20.8 deg)
    let branch = basic_branch(m, &o, 4.0, 30.0);
    let mut lo = branch.last().unwrap().0;
    let mut hi = lo + 0.25;
    assert!(
        lo < 30.0,
        "the basic branch at de = +4 does not fold below da = 30"
    );
    let n_lo = count(lo);
    let n_hi = count(hi);
    println!("basic branch followed to da = {lo}; {n_lo} PSS there, {n_hi} at {hi}");
    assert_eq!(n_lo, n_hi + 2, "PSS counts either side of the fold");
    while hi - lo > 1e-4 {
        let mid = 0.5 * (lo + hi);
        if count(mid) == n_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    println!("fold of the basic branch at de=4: da in ({lo:.6}, {hi:.6}) deg");
    let below = solve(m, &o, &Controls::from_deg(4.0, lo, 0.0), range);
    let above = solve(m, &o, &Controls::from_deg(4.0, hi, 0.0), range);
    let above: Vec<State5> = above.states.iter().map(|s| s.state).collect();
    let pair: Vec<&jumpcalc::pss::Pss> = below
        .states
        .iter()
        .filter(|s| !above.iter().any(|x| dist(x, &s.state) < 0.02))
        .collect();
    assert_eq!(pair.len(), 2, "states that vanish at the fold");
    let (x1, x2) = (pair[0].state, pair[1].state);
    let sep_deg = (x1.alpha - x2.alpha).abs() / DEG;
    println!(
        "merging pair at da = {lo:.6}: separation {sep_deg:.4} deg in alpha, {:.2e} in p\n  {} ({:?})\n  {} ({:?})",
        (x1.p - x2.p).abs(),
        fmt_state(&x1),
        pair[0].stability,
        fmt_state(&x2),
        pair[1].stability
    );
    assert!(
        sep_deg < 0.25,
        "pair separation {sep_deg} deg is not below the grid"
    );
    assert!(dist(&x1, &x2) > 1e-6, "the two PSS coincide");
    // refined local brute force around the pair
    let u = Controls::from_deg(4.0, lo, 0.0);
    let mid_a = 0.5 * (x1.alpha + x2.alpha) / DEG;
    let mid_p = 0.5 * (x1.p + x2.p);
    let bo = BruteOptions::new(range);
    let boxed = |u: &Controls| {
        brute_force_box(
            m,
            &o,
            u,
            (mid_a - 0.5, mid_a + 0.5),
            (mid_p - 0.1, mid_p + 0.1),
            30,
            &bo,
        )
    };
    let local = boxed(&u);
    for x in [x1, x2] {
        assert!(
            local.iter().any(|b| same(b, &x, MATCH_TOL)),
            "local brute force does not confirm {}; it found {:?}",
            fmt_state(&x),
            local.iter().map(fmt_state).collect::<Vec<_>>()
        );
    }
    let past = boxed(&Controls::from_deg(4.0, hi, 0.0));
    assert!(
        past.iter()
            .all(|b| above.iter().any(|s| same(s, b, MATCH_TOL))),
        "past the fold the brute force still finds PSS the solver lacks: {:?}",
        past.iter().map(fmt_state).collect::<Vec<_>>()
    );
    // and the global comparison at the fold
    let mut t = Tally::default();
    Setup::new("paper-fighter", m, range, &brute_opts(range), false).check(
        &mut t,
        &o,
        (4.0, lo, 0.0),
    );
    report("fold", &t);
}

fn mirror(x: &State5) -> State5 {
    State5 {
        r: -x.r,
        q: x.q,
        alpha: x.alpha,
        beta: -x.beta,
        p: -x.p,
    }
}

/// (b) da = dr = 0: the set is invariant under (p, r, beta) -> -(p, r, beta)
/// and contains the symmetric trim.
#[test]
fn mirror_symmetry_and_symmetric_trim() {
    let mut n = 0;
    for (name, de) in [
        ("paper-fighter", -2.8),
        ("paper-fighter", 4.0),
        ("paper-fighter", -10.8),
        ("f16", -0.565),
        ("f16", 1.0),
    ] {
        let a = preset(name);
        for qr in [false, true] {
            let o = qr_opts(qr);
            let u = Controls::from_deg(de, 0.0, 0.0);
            let set = solve(&a.model, &o, &u, a.alpha_range_deg);
            let xs: Vec<State5> = set.states.iter().map(|s| s.state).collect();
            for x in &xs {
                assert!(
                    xs.iter().any(|y| same(y, &mirror(x), 1e-9)),
                    "{name} de={de} qr={qr}: no mirror image of {}",
                    fmt_state(x)
                );
            }
            let trims: Vec<&State5> = xs
                .iter()
                .filter(|x| x.p.abs() < 1e-12 && x.r.abs() < 1e-12 && x.beta.abs() < 1e-12)
                .collect();
            assert!(
                !trims.is_empty(),
                "{name} de={de} qr={qr}: no symmetric trim in {xs:?}"
            );
            println!(
                "{name} de={de} qr={qr}: {} PSS, symmetric trim at alpha {:.6} deg",
                xs.len(),
                trims[0].alpha / DEG
            );
            n += xs.len();
        }
    }
    println!("mirror symmetry checked on {n} PSS");
}

/// (c) da = 1e-4 deg: each mirror pair has the same alpha at da = 0 (a double
/// zero of the resultant); the tiny aileron splits it into two alphas about
/// 1e-4 deg apart, far below the grid. Same count as at da = 0, every state
/// close to a da = 0 state, all confirmed by the brute force.
///
/// Passes with the solver of ae5ba30; FAILS since 136019e ("PSS search 4-6x
/// faster"), which misses one state of a split pair (brute force finds it):
///   de = -2.8, da = 1e-4: alpha = 0.851832001831771 rad (48.806379 deg),
///     p = -1.221612978838055, q = -0.015076269251942, r = -1.402274870724227,
///     beta = 0.083037000330410
///   de = +4, da = 1e-4: alpha = 0.846243194344122 rad (48.486163 deg),
///     p = -1.500877903710795, q = -0.040113913063915, r = -1.702740185527183,
///     beta = 0.086097163498786
#[test]
fn tiny_aileron_splits_mirror_pairs() {
    let mut t = Tally::default();
    for de in [-2.8, 4.0] {
        let a = preset("paper-fighter");
        let o = qr_opts(false);
        let s0 = solve(
            &a.model,
            &o,
            &Controls::from_deg(de, 0.0, 0.0),
            a.alpha_range_deg,
        );
        let u = Controls::from_deg(de, 1e-4, 0.0);
        let s1 = solve(&a.model, &o, &u, a.alpha_range_deg);
        // brute force first, so that a missing state is reported with its numbers
        Setup::new(
            "paper-fighter",
            &a.model,
            a.alpha_range_deg,
            &brute_opts(a.alpha_range_deg),
            false,
        )
        .check(&mut t, &o, (de, 1e-4, 0.0));
        if s0.states.len() != s1.states.len() {
            t.failures.push(format!(
                "de={de}: {} PSS at da = 0 but {} at da = 1e-4:\n  da=0: {}\n  da=1e-4: {}",
                s0.states.len(),
                s1.states.len(),
                s0.states
                    .iter()
                    .map(|s| fmt_state(&s.state))
                    .collect::<Vec<_>>()
                    .join("\n        "),
                s1.states
                    .iter()
                    .map(|s| fmt_state(&s.state))
                    .collect::<Vec<_>>()
                    .join("\n        ")
            ));
            continue;
        }
        let mut min_split = f64::INFINITY;
        for x in &s1.states {
            let near = s0
                .states
                .iter()
                .map(|y| dist(&x.state, &y.state))
                .fold(f64::INFINITY, f64::min);
            assert!(
                near < 1e-3,
                "de={de}: {} has no da = 0 counterpart",
                fmt_state(&x.state)
            );
            // alpha split of the pair: partner is the state nearest to the mirror image
            if x.state.p.abs() > 1e-3 {
                let m = mirror(&x.state);
                let partner = s1
                    .states
                    .iter()
                    .min_by(|a, b| dist(&a.state, &m).total_cmp(&dist(&b.state, &m)))
                    .unwrap();
                let split = (partner.state.alpha - x.state.alpha).abs() / DEG;
                assert!(split > 0.0, "de={de}: pair not split");
                min_split = min_split.min(split);
            }
        }
        println!(
            "de={de}: {} PSS at da=1e-4, smallest alpha split of a pair {min_split:.2e} deg",
            s1.states.len()
        );
        assert!(min_split < 0.25);
    }
    report("tiny aileron", &t);
}

/// A model with every derivative constant (exact plausible numbers).
fn linear_model(v: &[f64; 27]) -> Model {
    let c = Curve::Const;
    Model {
        jx: v[0],
        jy: v[1],
        jz: v[2],
        g_over_v: v[3],
        roll: RollDerivs {
            beta: c(v[4]),
            p: c(v[5]),
            q: c(v[6]),
            r: c(v[7]),
            da: c(v[8]),
            dr: c(v[9]),
        },
        pitch: PitchDerivs {
            constant: c(v[10]),
            alpha: c(v[11]),
            q: c(v[12]),
            alphadot: c(v[13]),
            de: c(v[14]),
        },
        yaw: YawDerivs {
            beta: c(v[15]),
            p: c(v[16]),
            q: c(v[17]),
            r: c(v[18]),
            da: c(v[19]),
            dr: c(v[20]),
        },
        alpha: AlphaDerivs {
            constant: c(v[21]),
            alpha: c(v[22]),
            de: c(v[23]),
        },
        beta: BetaDerivs {
            beta: c(v[24]),
            p: c(v[25]),
            r: c(v[26]),
            da: c(0.005),
            dr: c(0.02),
        },
    }
}

/// (d) A PSS exactly at a table breakpoint. Freeze the paper fighter's
/// derivatives at alpha* = 12 deg, make most curves linear tables with a
/// breakpoint at alpha* and different slopes either side (a kink in every
/// one), then choose the elevator so that a PSS has alpha = alpha* exactly
/// (solve the five equations at fixed alpha for (r, q, beta, p, de)). Also a
/// symmetric trim (da = 0) on the breakpoint.
#[test]
fn pss_at_a_table_breakpoint() {
    let pf = preset("paper-fighter");
    let alpha_star = 12.0 * DEG;
    let c = pf.model.coeffs(alpha_star);
    // constants frozen at alpha*; m0 and z0 carried by the `constant` curves
    let mut v = [0.0; 27];
    let vals = [
        pf.model.jx,
        pf.model.jy,
        pf.model.jz,
        pf.model.g_over_v,
        c.l_b,
        c.l_p,
        c.l_q,
        c.l_r,
        c.l_da,
        c.l_dr,
        c.m0,
        0.0,
        c.m_q,
        c.m_ad,
        c.m_de,
        c.n_b,
        c.n_p,
        c.n_q,
        c.n_r,
        c.n_da,
        c.n_dr,
        c.z0,
        0.0,
        c.z_de,
        c.y_b,
        c.y_p,
        c.y_r,
    ];
    v.copy_from_slice(&vals);
    let kinked = |value: f64, s_left: f64, s_right: f64| {
        let h = 10.0 * DEG;
        Curve::Table(
            Table::new(
                vec![alpha_star - h, alpha_star, alpha_star + h],
                vec![value - s_left * h, value, value + s_right * h],
                Interpolation::Linear,
                Extrapolation::Linear,
            )
            .expect("table"),
        )
    };
    let mut m = linear_model(&v);
    m.beta.da = Curve::Const(c.y_da);
    m.beta.dr = Curve::Const(c.y_dr);
    // kinks: slopes chosen so that the model resembles the real one nearby
    m.roll.beta = kinked(c.l_b, -20.0, -5.0);
    m.roll.p = kinked(c.l_p, 1.0, 2.0);
    m.roll.r = kinked(c.l_r, 0.5, 3.0);
    m.roll.da = kinked(c.l_da, 5.0, -8.0);
    m.pitch.constant = kinked(c.m0, -5.0, -9.0);
    m.yaw.beta = kinked(c.n_b, -4.0, -10.0);
    m.yaw.r = kinked(c.n_r, 0.1, 0.3);
    m.yaw.da = kinked(c.n_da, -0.5, -0.2);
    m.alpha.constant = kinked(c.z0, -0.25, -0.4);
    m.beta.beta = kinked(c.y_b, 0.02, 0.04);
    let o = qr_opts(false);
    let range = (-30.0, 60.0);
    // PSS of the kinked model with alpha exactly alpha*: solve (1)-(5) at
    // fixed alpha for (r, q, beta, p) and the elevator de.
    let xs = pss_at_fixed_alpha(&m, &o, alpha_star, 15.0 * DEG);
    assert!(!xs.is_empty(), "no PSS at the breakpoint");
    let mut t = Tally::default();
    for (x, de_rad) in xs {
        let u = Controls {
            de_rad,
            da_rad: 15.0 * DEG,
            dr_rad: 0.0,
        };
        assert!(max_abs_residual(&m, &o, &u, &x) < 1e-12);
        let set = solve(&m, &o, &u, range);
        let got: Vec<State5> = set.states.iter().map(|s| s.state).collect();
        println!(
            "breakpoint PSS at de = {:.6} deg: {} (solver set {})",
            de_rad / DEG,
            fmt_state(&x),
            got.len()
        );
        assert!(
            got.iter().any(|s| same(s, &x, 1e-9)),
            "solver misses the PSS on the breakpoint {}; set {:?}",
            fmt_state(&x),
            got.iter().map(fmt_state).collect::<Vec<_>>()
        );
        // brute-force agreement on the whole set (de in degrees for the report)
        let bo = brute_opts(range);
        let brute = brute_force(&m, &o, &u, &bo);
        let cmp = compare(&brute, &got, MATCH_TOL, &bo);
        assert!(
            cmp.missing.is_empty(),
            "brute-force PSS missing: {:?}",
            cmp.missing
        );
        t.settings += 1;
        t.matched += cmp.matched;
    }
    // trim on a breakpoint: da = 0, de chosen so that T(alpha*) = 0
    let cm = m.coeffs(alpha_star);
    let z0 = cm.z0 + o.pss_gravity(&m);
    // T = m0 + m_de de - m_q (z0 + z_de de) = 0
    let de_rad = -(cm.m0 - cm.m_q * z0) / (cm.m_de - cm.m_q * cm.z_de);
    let u = Controls {
        de_rad,
        da_rad: 0.0,
        dr_rad: 0.0,
    };
    let set = solve(&m, &o, &u, range);
    let trim = set
        .states
        .iter()
        .find(|s| s.state.p == 0.0 && s.state.beta == 0.0)
        .expect("symmetric trim");
    println!("trim on the breakpoint: {}", fmt_state(&trim.state));
    assert!((trim.state.alpha - alpha_star).abs() < 1e-10);
    println!(
        "breakpoint cases: {} settings, {} brute-force PSS matched",
        t.settings, t.matched
    );
}

/// PSS with alpha fixed at `alpha` and da given: unknowns (q, r, beta, p, de).
/// Newton from a few starting p; returns distinct solutions.
fn pss_at_fixed_alpha(m: &Model, o: &ModelOptions, alpha: f64, da: f64) -> Vec<(State5, f64)> {
    let mut out: Vec<(State5, f64)> = Vec::new();
    for k in 0..60 {
        let p0 = -3.0 + 0.1 * k as f64;
        // unknown vector y = (r, q, de, beta, p); residual = pss_residual
        let mut y = [0.0, 0.0, -2.8 * DEG, 0.0, p0];
        let f = |y: &[f64; 5]| {
            let x = State5 {
                r: y[0],
                q: y[1],
                alpha,
                beta: y[3],
                p: y[4],
            };
            let u = Controls {
                de_rad: y[2],
                da_rad: da,
                dr_rad: 0.0,
            };
            jumpcalc::model::equations::pss_residual(m, o, &x, &u)
        };
        let mut ok = false;
        for _ in 0..60 {
            let f0 = f(&y);
            if f0.iter().all(|v| v.abs() < 1e-14) {
                ok = true;
                break;
            }
            // finite-difference Jacobian
            let mut j = nalgebra::Matrix5::zeros();
            for c in 0..5 {
                let mut yp = y;
                let h = 1e-7 * (1.0 + y[c].abs());
                yp[c] += h;
                let f1 = f(&yp);
                for r in 0..5 {
                    j[(r, c)] = (f1[r] - f0[r]) / h;
                }
            }
            let Some(dy) = j.lu().solve(&(-nalgebra::Vector5::from_column_slice(&f0))) else {
                break;
            };
            for c in 0..5 {
                y[c] += dy[c];
            }
            if y.iter().any(|v| !v.is_finite() || v.abs() > 20.0) {
                break;
            }
        }
        if ok && y[4].abs() > 0.05 && y[2].abs() < 20.0 * DEG {
            let x = State5 {
                r: y[0],
                q: y[1],
                alpha,
                beta: y[3],
                p: y[4],
            };
            if !out.iter().any(|(z, _)| same(z, &x, 1e-8)) {
                out.push((x, y[2]));
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------
// Linear aircraft (Schy & Hannah 1977): constant derivatives, small angles
// ---------------------------------------------------------------------------

/// Small deterministic PRNG (xorshift64*), uniform in [lo, hi).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn u(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A random but plausible linear fighter (plain dimensional derivatives in
/// the ranges of the two presets) and controls (deg).
fn random_linear(rng: &mut Rng) -> (Model, Controls) {
    let v = [
        rng.u(0.6, 0.9),     // jx
        rng.u(0.8, 0.98),    // jy
        rng.u(0.5, 0.8),     // jz
        rng.u(0.03, 0.07),   // g/V
        rng.u(-30.0, -5.0),  // l_b
        rng.u(-3.0, -0.4),   // l_p
        rng.u(-0.1, 0.1),    // l_q
        rng.u(0.0, 1.5),     // l_r
        rng.u(2.0, 30.0),    // l_da
        rng.u(0.0, 5.0),     // l_dr
        rng.u(-0.3, 0.3),    // m const
        rng.u(-8.0, -2.0),   // m_alpha
        rng.u(-1.0, -0.3),   // m_q
        rng.u(-0.2, 0.0),    // m_alphadot
        rng.u(-9.0, -6.0),   // m_de
        rng.u(0.5, 7.0),     // n_b
        rng.u(-0.05, 0.05),  // n_p
        rng.u(-0.05, 0.05),  // n_q
        rng.u(-0.6, -0.1),   // n_r
        rng.u(-0.3, 0.8),    // n_da
        rng.u(-3.0, -1.5),   // n_dr
        rng.u(-0.03, 0.03),  // Z const
        rng.u(-0.8, -0.3),   // Z_alpha
        rng.u(-0.08, -0.02), // Z_de
        rng.u(-0.2, -0.05),  // y_b
        rng.u(-0.01, 0.01),  // y_p
        rng.u(0.0, 0.01),    // y_r
    ];
    let u = Controls::from_deg(rng.u(-10.0, 5.0), rng.u(2.0, 30.0), rng.u(-5.0, 5.0));
    (linear_model(&v), u)
}

/// With constant derivatives and small-angle kinematics the PSS equations at
/// fixed p are LINEAR in (q, r, beta, alpha): m0 = m_c + m_a alpha and
/// Z0 = z_c + z_a alpha, and sin(alpha) -> alpha enters (4) only as p alpha.
///   (1) (n_q - Jz p) q + n_r r + n_b beta           = -(n_p p + n0)
///   (2) m_q q + Jy p r + m_a alpha                  = -(m_c + m_de de)
///   (3) q - p beta + z_a alpha                      = -(z_c + z_de de + g/V)
///   (4) (y_r - 1) r + y_b beta + p alpha            = -(y_p p + y0)
///   (5) l_q q + l_r r + l_b beta - [Jx q r]         = -(l_p p + l0)
/// Solve (1)-(4) (4x4, every entry of degree <= 1 in p) by Cramer: Delta(p)
/// and the numerators have degree <= 4. Then Delta * (5) (qr = 0) is a
/// polynomial of degree <= 5 in p, and Delta^2 * (5) (qr kept, the product
/// Nq Nr has degree <= 8 and (l_p p + l0) Delta^2 degree <= 9) of degree
/// <= 9. Every PSS with Delta(p) != 0 is a real root, so (generically) at
/// most 5 PSS with qr = 0 and at most 9 with qr kept, whatever the alpha
/// range: Schy & Hannah's quintic and ninth-degree polynomials.
///
/// `exact_linear_pss` uses this: sample g(p) = Delta^k (5) on a fine p grid,
/// bisect sign changes, recover the state, polish with Newton. For generic
/// models (no double roots) that is the complete set.
fn linear_system(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    p: f64,
) -> (Matrix4<f64>, Vector4<f64>) {
    let c = m.coeffs(0.0);
    let cp = m.pitch.constant.value(0.0);
    let ma = m.pitch.alpha.value(0.0);
    let zc = m.alpha.constant.value(0.0);
    let za = m.alpha.alpha.value(0.0);
    let n0 = c.n_da * u.da_rad + c.n_dr * u.dr_rad;
    let y0 = c.y_da * u.da_rad + c.y_dr * u.dr_rad;
    let a = Matrix4::new(
        c.n_q - m.jz * p,
        c.n_r,
        c.n_b,
        0.0,
        c.m_q,
        m.jy * p,
        0.0,
        ma,
        1.0,
        0.0,
        -p,
        za,
        0.0,
        c.y_r - 1.0,
        c.y_b,
        p,
    );
    let b = Vector4::new(
        -(c.n_p * p + n0),
        -(cp + c.m_de * u.de_rad),
        -(zc + c.z_de * u.de_rad + o.pss_gravity(m)),
        -(c.y_p * p + y0),
    );
    (a, b)
}

fn linear_g(m: &Model, o: &ModelOptions, u: &Controls, p: f64) -> Option<(f64, State5)> {
    let (a, b) = linear_system(m, o, u, p);
    let d = a.determinant();
    let x = a.lu().solve(&b)?;
    let (q, r, beta, alpha) = (x[0], x[1], x[2], x[3]);
    let c = m.coeffs(0.0);
    let l0 = c.l_da * u.da_rad + c.l_dr * u.dr_rad;
    let qr = if o.qr_term { m.jx * q * r } else { 0.0 };
    let f5 = c.l_q * q + c.l_r * r + c.l_b * beta + c.l_p * p + l0 - qr;
    let g = if o.qr_term { d * d * f5 } else { d * f5 };
    Some((
        g,
        State5 {
            r,
            q,
            alpha,
            beta,
            p,
        },
    ))
}

fn exact_linear_pss(m: &Model, o: &ModelOptions, u: &Controls, range: (f64, f64)) -> Vec<State5> {
    let n = 5_000;
    let pm = 10.0;
    let ps: Vec<f64> = (0..=n)
        .map(|i| -pm + 2.0 * pm * i as f64 / n as f64)
        .collect();
    let gs: Vec<Option<f64>> = ps
        .iter()
        .map(|&p| linear_g(m, o, u, p).map(|x| x.0))
        .collect();
    let mut out = Vec::new();
    for i in 0..n {
        let (Some(g0), Some(g1)) = (gs[i], gs[i + 1]) else {
            continue;
        };
        if g0 == 0.0 || g0 * g1 < 0.0 {
            let (mut a, mut b, mut ga) = (ps[i], ps[i + 1], g0);
            for _ in 0..100 {
                let c = 0.5 * (a + b);
                let gc = linear_g(m, o, u, c).map(|x| x.0).unwrap_or(0.0);
                if gc == 0.0 {
                    a = c;
                    b = c;
                    break;
                }
                if ga * gc < 0.0 {
                    b = c;
                } else {
                    a = c;
                    ga = gc;
                }
            }
            let Some((_, x0)) = linear_g(m, o, u, 0.5 * (a + b)) else {
                continue;
            };
            let Some(x) = newton5(m, o, u, x0, 1e-11, 20) else {
                continue;
            };
            if x.alpha >= range.0 * DEG && x.alpha <= range.1 * DEG && x.p.abs() <= pm {
                out.push(x);
            }
        }
    }
    dedup(out, 1e-9)
}

#[test]
fn linear_aircraft_pss_counts_and_exact_agreement() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let range = (-60.0, 80.0);
    let mut max_count = [0usize; 2];
    let mut total = 0;
    let mut brute_done = false;
    for k in 0..40 {
        let (m, u) = random_linear(&mut rng);
        for (qi, qr) in [false, true].into_iter().enumerate() {
            let o = ModelOptions {
                qr_term: qr,
                kinematics: Kinematics::SmallAngle,
                ..Default::default()
            };
            let exact = exact_linear_pss(&m, &o, &u, range);
            let set = solve(&m, &o, &u, range);
            let got: Vec<State5> = set.states.iter().map(|s| s.state).collect();
            let bound = if qr { 9 } else { 5 };
            assert!(
                got.len() <= bound,
                "model {k} qr={qr}: {} PSS > {bound}",
                got.len()
            );
            for s in &got {
                assert!(max_abs_residual(&m, &o, &u, s) < SOLVER_RES_TOL);
            }
            let bo = BruteOptions::new(range);
            let c = compare(&exact, &got, MATCH_TOL, &bo);
            let back = compare(&got, &exact, MATCH_TOL, &bo);
            assert!(
                c.missing.is_empty() && back.missing.is_empty(),
                "model {k} qr={qr} {u:?}: exact {} solver {}\n missing from solver {:?}\n solver not exact {:?}",
                exact.len(),
                got.len(),
                c.missing.iter().map(fmt_state).collect::<Vec<_>>(),
                back.missing.iter().map(fmt_state).collect::<Vec<_>>()
            );
            println!(
                "linear model {k} qr={qr}: {} PSS (exact {})",
                got.len(),
                exact.len()
            );
            max_count[qi] = max_count[qi].max(got.len());
            total += got.len();
            if !brute_done && got.len() == 5 {
                brute_done = true;
                let bo = BruteOptions {
                    alpha_step_deg: 1.0,
                    p_step: 0.1,
                    ..BruteOptions::new(range)
                };
                let brute = brute_force(&m, &o, &u, &bo);
                let c = compare(&brute, &got, MATCH_TOL, &bo);
                assert!(c.missing.is_empty(), "brute force: {:?}", c.missing);
                println!(
                    "  brute force on model {k}: {} PSS, all in the solver set",
                    brute.len()
                );
            }
        }
    }
    println!(
        "linear aircraft: {total} PSS compared; most with qr=0: {}, with qr: {}",
        max_count[0], max_count[1]
    );
    assert!(brute_done, "no model with 5 PSS for the brute-force check");
    assert_eq!(
        max_count[0], 5,
        "the quintic bound is attained by some of these models"
    );
}

// ---------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------

/// The set does not depend on the alpha sample spacing (0.1, 0.25, 0.5 deg).
#[test]
fn alpha_step_does_not_change_the_set() {
    let a = preset("paper-fighter");
    let mut n = 0;
    for (de, da) in [
        (-2.8, 5.0),
        (-2.8, 20.0),
        (4.0, 10.0),
        (4.0, 25.0),
        (-10.8, 5.0),
        (-10.8, 30.0),
    ] {
        for qr in [false, true] {
            let o = qr_opts(qr);
            let u = Controls::from_deg(de, da, 0.0);
            let sets: Vec<Vec<State5>> = [0.1, 0.25, 0.5]
                .iter()
                .map(|&step| {
                    let po = PssOptions {
                        alpha_range_deg: a.alpha_range_deg,
                        alpha_step_deg: step,
                        ..Default::default()
                    };
                    find_all(&a.model, &o, &u, &po)
                        .unwrap()
                        .states
                        .iter()
                        .map(|s| s.state)
                        .collect()
                })
                .collect();
            for s in &sets[1..] {
                assert_eq!(
                    s.len(),
                    sets[0].len(),
                    "de={de} da={da} qr={qr}: counts differ"
                );
                for x in s {
                    assert!(
                        sets[0].iter().any(|y| same(x, y, 1e-8)),
                        "de={de} da={da} qr={qr}: {} depends on the step",
                        fmt_state(x)
                    );
                }
            }
            n += sets[0].len();
        }
    }
    println!("grid independence: {n} PSS");
}

/// Follow the basic solution (the trim p = 0 at da = 0) in steps of 0.25 deg
/// of aileron with Newton on the five equations (no solver), stop at a fold.
fn basic_branch(m: &Model, o: &ModelOptions, de: f64, da_to: f64) -> Vec<(f64, State5)> {
    let c = |alpha: f64| m.coeffs(alpha);
    // trim: T(alpha) = 0 by bisection over the range
    let u0 = Controls::from_deg(de, 0.0, 0.0);
    let t = |alpha: f64| {
        let k = c(alpha);
        let z0 = k.z0 + k.z_de * u0.de_rad + o.pss_gravity(m);
        (k.m0 + k.m_de * u0.de_rad) - k.m_q * z0
    };
    let (mut a, mut b) = (-20.0 * DEG, 40.0 * DEG);
    assert!(t(a) * t(b) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if t(a) * t(mid) <= 0.0 {
            b = mid;
        } else {
            a = mid;
        }
    }
    let k = c(a);
    let mut x = State5 {
        r: 0.0,
        q: -(k.z0 + k.z_de * u0.de_rad + o.pss_gravity(m)),
        alpha: a,
        beta: 0.0,
        p: 0.0,
    };
    let mut out = vec![(0.0, x)];
    let steps = (da_to / 0.25).round() as usize;
    for i in 1..=steps {
        let da = 0.25 * i as f64;
        let u = Controls::from_deg(de, da, 0.0);
        match newton5(m, o, &u, x, 1e-11, 40) {
            Some(y) if dist(&y, &x) < 0.2 => {
                x = y;
                out.push((da, x));
            }
            _ => break,
        }
    }
    out
}

/// qr on vs off on the paper fighter, de = -2.8 and +4, da = 0..30 step 5.
///
/// Measured on presets/paper-fighter.json as of commit af51b90 (this test's table; basic solution followed from the trim with
/// Newton in 0.25 deg aileron steps):
///   de = -2.8: counts equal at every da (7 at da = 0, then 5); basic p
///     differs by 0.03 % (da 5) rising to 0.38 % (da 30), alpha by < 0.02 deg.
///   de = +4: counts equal at every da (7 up to da 20, 5 at 25 and 30); basic
///     p differs by 0.5 % (da 5), 0.6 % (10), 1.0 % (15), 3.4 % (20, close to
///     the fold). The fold of the basic branch moves from da = 20.82 (qr off)
///     to about 21.5 (qr on): the qr term delays the jump by ~0.7 deg.
///   So "no new solutions" holds for these cases (equal counts); "minor
///   differences" holds away from the fold.
/// Asserted: equal counts at every da, basic p within 1.5 % for da <= 15 and
/// within 5 % wherever both branches exist, and qr on does not fold earlier.
#[test]
fn qr_term_makes_only_minor_differences() {
    let a = preset("paper-fighter");
    let m = &a.model;
    let mut fails = Vec::new();
    for de in [-2.8, 4.0] {
        let b0 = basic_branch(m, &qr_opts(false), de, 30.0);
        let b1 = basic_branch(m, &qr_opts(true), de, 30.0);
        let (end0, end1) = (b0.last().unwrap().0, b1.last().unwrap().0);
        println!("de={de}: basic branch followed to da = {end0} (qr off), {end1} (qr on)");
        if end1 < end0 {
            fails.push(format!("de={de}: qr on folds earlier ({end1} < {end0})"));
        }
        println!("  da   n(qr off) n(qr on)  p_basic(off)  p_basic(on)  rel.diff  alpha(off) alpha(on) deg");
        for i in 0..=6 {
            let da = 5.0 * i as f64;
            let u = Controls::from_deg(de, da, 0.0);
            let n0 = solve(m, &qr_opts(false), &u, a.alpha_range_deg)
                .states
                .len();
            let n1 = solve(m, &qr_opts(true), &u, a.alpha_range_deg).states.len();
            // between the two folds the basic pair exists with qr and not without
            let between_folds = da > end0 && da <= end1;
            if n0 != n1 && !(between_folds && n1 == n0 + 2) {
                fails.push(format!("de={de} da={da}: {n0} PSS without qr, {n1} with"));
            }
            let p0 = b0.iter().find(|(d, _)| *d == da).map(|x| x.1);
            let p1 = b1.iter().find(|(d, _)| *d == da).map(|x| x.1);
            match (p0, p1) {
                (Some(x0), Some(x1)) => {
                    let rel = if x0.p.abs() > 1e-12 {
                        (x1.p - x0.p).abs() / x0.p.abs()
                    } else {
                        0.0
                    };
                    println!(
                        "  {da:4} {n0:8} {n1:8}   {:12.6} {:12.6}  {:8.4}%  {:9.4} {:9.4}",
                        x0.p,
                        x1.p,
                        100.0 * rel,
                        x0.alpha / DEG,
                        x1.alpha / DEG
                    );
                    let lim = if da <= 15.0 { 0.015 } else { 0.05 };
                    if rel >= lim {
                        fails.push(format!(
                            "de={de} da={da}: basic p differs by {:.2}%",
                            100.0 * rel
                        ));
                    }
                }
                _ => println!("  {da:4} {n0:8} {n1:8}   basic solution gone (past the fold)"),
            }
        }
    }
    assert!(fails.is_empty(), "{}", fails.join("\n"));
}

/// Stability is attached to every state and the basic solution at small
/// aileron is stable (the trim of a stable airplane).
#[test]
fn basic_solution_near_trim_is_stable() {
    let a = preset("paper-fighter");
    let u = Controls::from_deg(-2.8, 5.0, 0.0);
    let set = solve(&a.model, &qr_opts(false), &u, a.alpha_range_deg);
    let b = basic_branch(&a.model, &qr_opts(false), -2.8, 5.0);
    let x = b.last().unwrap().1;
    let s = set
        .states
        .iter()
        .find(|s| same(&s.state, &x, MATCH_TOL))
        .expect("basic in set");
    assert_eq!(s.stability, Stability::Stable, "{:?}", s.eigenvalues);
    assert_eq!(s.eigenvalues.len(), 5);
}
