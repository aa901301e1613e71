//! Completeness of the PSS search (`jumpcalc::pss::find_all`) on dense grids
//! and on the degenerate cases, each compared with the brute force of
//! `tests/support` (dense (alpha, p) grid, Newton on the five equations; it
//! never calls the solver's elimination or scan). No known misses are
//! allowed: every brute-force PSS the solver lacks is a failure.
//!
//! Run (release; about 1-2 min on two idle cores, the counts are printed):
//! `cargo test --release --test dense_completeness -- --nocapture`. A debug
//! build compiles this file to nothing (it would take far longer than the
//! release build); scripts/test.sh runs it in its release stage.
//!
//! Cases:
//! - a symmetric aircraft (tests/fixtures/aircraft/symmetric-jet.json:
//!   constant derivatives, no gravity, no constant terms, the qr term, no
//!   aileron yaw or side force) at de = 0, where the exact PSS alpha = beta =
//!   q = r = 0, p = -roll.da da / roll.p lies at alpha exactly 0, on a zero
//!   of the trim function T and where the quartic (10) vanishes for every p;
//!   the same on a table breakpoint at alpha = 0; at zero controls;
//! - settings a hair from folds (two PSS merging: a near-double root);
//! - coupling factors of either sign (Iy > Iz: Jx < 0; Ix > Iy: Jz < 0);
//! - the two presets: the full sweep (exhaustive brute force) and a dense
//!   aileron sweep (every 0.25 deg from 0 to 30 at three elevators each).
//!
//! Results (solver of this commit): see the `report` lines printed by each
//! test; all report 0 failures. Before the fix of `find_all`'s common-root
//! guesses the symmetric jet at de = 0 gave no PSS at all for every aileron
//! (the guesses came only from the roots of (10), which is identically zero
//! at alpha = 0 there).

#![cfg(not(debug_assertions))]

mod support;
#[path = "support/tally.rs"]
mod tally;

use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::model::{
    Curve, Extrapolation, Gravity, Interpolation, Kinematics, Model, ModelOptions, Table, DEG,
};
use jumpcalc::pss::PssOptions;
use jumpcalc::Aircraft;
use support::*;
use tally::*;

fn jet() -> Aircraft {
    let text = include_str!("fixtures/aircraft/symmetric-jet.json");
    jumpcalc::parse_aircraft(text).expect("symmetric-jet.json")
}

fn jet_opts(qr: bool, kinematics: Kinematics) -> ModelOptions {
    ModelOptions {
        qr_term: qr,
        kinematics,
        gravity: Gravity::None,
        ..Default::default()
    }
}

/// The solver set contains the symmetric roll alpha = beta = q = r = 0,
/// p = -roll.da da / roll.p (exactly, to 1e-12).
fn assert_symmetric_roll(tag: &str, m: &Model, o: &ModelOptions, range: (f64, f64), da: f64) {
    let u = jumpcalc::model::Controls::from_deg(0.0, da, 0.0);
    let c = m.coeffs(0.0);
    let p = -c.l_da * u.da_rad / c.l_p;
    let set = solve(m, o, &u, range);
    let hit = set.states.iter().any(|s| {
        let x = s.state;
        x.alpha.abs() < 1e-12
            && x.beta.abs() < 1e-12
            && x.q.abs() < 1e-12
            && x.r.abs() < 1e-12
            && (x.p - p).abs() < 1e-12 * (1.0 + p.abs())
    });
    assert!(
        hit,
        "{tag}: the exact PSS alpha = 0, p = {p} is missing; solver set: {:?}",
        set.states
            .iter()
            .map(|s| fmt_state(&s.state))
            .collect::<Vec<_>>()
    );
}

#[test]
fn symmetric_jet_at_zero_elevator_has_its_symmetric_roll() {
    let ac = jet();
    let bo = brute_opts(ac.alpha_range_deg);
    let mut t = Tally::default();
    for qr in [true, false] {
        for kin in [Kinematics::SmallAngle, Kinematics::Exact] {
            let o = jet_opts(qr, kin);
            for i in 0..=19 {
                let da = 2.0 * i as f64;
                let tag = format!("symmetric jet qr={qr} {kin:?} da={da}");
                assert_symmetric_roll(&tag, &ac.model, &o, ac.alpha_range_deg, da);
                for de in [0.0, 0.001, -0.001] {
                    Setup::new("symmetric-jet", &ac.model, ac.alpha_range_deg, &bo, false).check(
                        &mut t,
                        &o,
                        (de, da, 0.0),
                    );
                }
            }
        }
    }
    report("symmetric jet", &t);
}

/// A linear table with a kink at alpha = 0 (value v there, slopes per rad).
fn kinked(v: f64, s_left: f64, s_right: f64) -> Curve {
    let h = 10.0 * DEG;
    Curve::Table(
        Table::new(
            vec![-h, 0.0, h],
            vec![v - s_left * h, v, v + s_right * h],
            Interpolation::Linear,
            Extrapolation::Linear,
        )
        .expect("table"),
    )
}

#[test]
fn symmetric_roll_on_a_table_breakpoint_at_alpha_zero() {
    let ac = jet();
    let mut m = ac.model.clone();
    // kinks at alpha = 0 in the roll damping, the dihedral and the weathercock
    // stability: the exact PSS sits on the breakpoint
    m.roll.p = kinked(-2.0, 1.0, -3.0);
    m.roll.beta = kinked(-10.0, -4.0, 6.0);
    m.yaw.beta = kinked(3.0, 2.0, -1.0);
    m.pitch.alpha = kinked(-4.0, 0.5, -2.0);
    let bo = brute_opts(ac.alpha_range_deg);
    let mut t = Tally::default();
    for qr in [true, false] {
        let o = jet_opts(qr, Kinematics::SmallAngle);
        for i in 0..=15 {
            let da = 2.5 * i as f64;
            assert_symmetric_roll(
                &format!("breakpoint qr={qr} da={da}"),
                &m,
                &o,
                ac.alpha_range_deg,
                da,
            );
            for de in [0.0, 0.002] {
                Setup::new("symmetric-jet-kinked", &m, ac.alpha_range_deg, &bo, false).check(
                    &mut t,
                    &o,
                    (de, da, 0.0),
                );
            }
        }
    }
    report("table breakpoint at alpha = 0", &t);
}

#[test]
fn zero_controls_symmetric_trims() {
    let mut t = Tally::default();
    // the symmetric jet: the trim alpha = 0, p = 0 (and nothing may be lost
    // around it); then the presets at zero aileron and rudder
    let ac = jet();
    for qr in [true, false] {
        for kin in [Kinematics::SmallAngle, Kinematics::Exact] {
            let o = jet_opts(qr, kin);
            let u = jumpcalc::model::Controls::from_deg(0.0, 0.0, 0.0);
            let set = solve(&ac.model, &o, &u, ac.alpha_range_deg);
            assert!(
                set.states
                    .iter()
                    .any(|s| s.state.alpha == 0.0 && s.state.p == 0.0 && s.state.q.abs() < 1e-15),
                "symmetric jet at zero controls: the trim alpha = 0 is missing: {:?}",
                set.states
            );
            let bo = BruteOptions {
                prescreen: false,
                ..brute_opts(ac.alpha_range_deg)
            };
            Setup::new("symmetric-jet", &ac.model, ac.alpha_range_deg, &bo, false).check(
                &mut t,
                &o,
                (0.0, 0.0, 0.0),
            );
        }
    }
    for (name, des) in [
        ("paper-fighter", [-10.8, -2.8, 0.0, 4.0]),
        ("f16", [-2.0, -0.565, 0.0, 1.0]),
    ] {
        let a = preset(name);
        let bo = brute_opts(a.alpha_range_deg);
        for qr in [false, true] {
            for de in des {
                Setup::new(name, &a.model, a.alpha_range_deg, &bo, true).check(
                    &mut t,
                    &qr_opts(qr),
                    (de, 0.0, 0.0),
                );
            }
        }
    }
    report("zero lateral controls", &t);
}

/// A hair (1e-3 deg) on either side of every fold of the aileron sweeps: a
/// near-double root. On the side where the pair exists, both its members
/// must be in the set (and everything the brute force finds on both sides).
#[test]
fn settings_next_to_folds() {
    let mut t = Tally::default();
    let mut folds = 0;
    for (name, des) in [("paper-fighter", [4.0, -2.8]), ("f16", [-0.565, 1.0])] {
        let a = preset(name);
        let bo = brute_opts(a.alpha_range_deg);
        for de in des {
            let so = SweepOptions {
                to_deg: 30.0,
                step_deg: 1.0,
                pss: PssOptions {
                    alpha_range_deg: a.alpha_range_deg,
                    ..Default::default()
                },
                ..Default::default()
            };
            let base = jumpcalc::model::Controls::from_deg(de, 0.0, 0.0);
            let r = sweep(&a.model, &qr_opts(false), &base, &so).expect("sweep");
            for f in &r.critical.folds {
                folds += 1;
                let mut near = 0;
                for side in [-1e-3, 1e-3] {
                    let da = f.control_deg + side;
                    let u = jumpcalc::model::Controls::from_deg(de, da, 0.0);
                    let set = solve(&a.model, &qr_opts(false), &u, a.alpha_range_deg);
                    near = near.max(
                        set.states
                            .iter()
                            .filter(|s| {
                                (s.state.alpha / DEG - f.state.state.alpha / DEG).abs() < 0.5
                                    && (s.state.p - f.state.state.p).abs() < 0.05
                            })
                            .count(),
                    );
                    Setup::new(name, &a.model, a.alpha_range_deg, &bo, false).check(
                        &mut t,
                        &qr_opts(false),
                        (de, da, 0.0),
                    );
                }
                assert!(
                    near >= 2,
                    "{name} de={de}: fold at da = {} ({:?}): the merging pair is not found on either side",
                    f.control_deg,
                    f.state
                );
            }
        }
    }
    println!("{folds} folds");
    assert!(folds >= 4, "expected folds on these sweeps, got {folds}");
    report("next to folds", &t);
}

/// Coupling factors of an inertia set (principal moments).
fn with_inertia(m: &Model, ix: f64, iy: f64, iz: f64) -> Model {
    let mut m = m.clone();
    m.jx = (iz - iy) / ix;
    m.jy = (iz - ix) / iy;
    m.jz = (iy - ix) / iz;
    m
}

/// Issue 22 item 6: the search needs no ordering of the inertias. Iy > Iz
/// (Jx < 0, the F-4N of the shared JSBSim files), Ix > Iy (Jz < 0, a flying
/// boat) and Ix > Iz (Jy < 0), on both presets' aerodynamics.
#[test]
fn negative_coupling_factors() {
    let mut t = Tally::default();
    let sets = [
        (25_000.0, 140_000.0, 125_000.0),
        (60_000.0, 50_000.0, 100_000.0),
        (90_000.0, 100_000.0, 80_000.0),
    ];
    for (name, des) in [
        ("paper-fighter", [-10.8, -2.8, 4.0]),
        ("f16", [-2.0, -0.565, 1.0]),
    ] {
        let a = preset(name);
        let bo = brute_opts(a.alpha_range_deg);
        for (ix, iy, iz) in sets {
            let m = with_inertia(&a.model, ix, iy, iz);
            for de in des {
                for i in 0..=10 {
                    let da = 3.0 * i as f64;
                    Setup::new(name, &m, a.alpha_range_deg, &bo, false).check(
                        &mut t,
                        &qr_opts(i % 2 == 1),
                        (de, da, 0.0),
                    );
                }
            }
        }
    }
    report("negative coupling factors", &t);
}

const F16_DE: [f64; 3] = [-2.0, -0.565, 1.0];
const F16_DA: [f64; 5] = [0.0, 1.0, 5.0, 10.0, 20.0];
const F16_DR: [f64; 2] = [0.0, 5.0];
const PF_DE: [f64; 3] = [-2.8, 4.0, -10.8];
const PF_DA: [f64; 6] = [0.0, 0.5, 5.0, 15.0, 20.0, 30.0];

/// The whole sweep: F-16 3 x 5 x 2 controls, paper fighter 3 x 6, each with
/// qr off and on (96 settings), plus the F-16 file's own analysis defaults
/// (theta0 = 3.43 deg), the brute force exhaustive (Newton from every point
/// of a 1 deg x 0.2 rad/s grid as well).
#[test]
fn brute_force_full_sweep() {
    let mut t = Tally::default();
    let f16 = preset("f16");
    let bo = brute_opts(f16.alpha_range_deg);
    let mut f16_opts = vec![qr_opts(false), qr_opts(true)];
    f16_opts.push(f16.defaults);
    for o in &f16_opts {
        for de in F16_DE {
            for da in F16_DA {
                for dr in F16_DR {
                    Setup::new("f16", &f16.model, f16.alpha_range_deg, &bo, true).check(
                        &mut t,
                        o,
                        (de, da, dr),
                    );
                }
            }
        }
    }
    let pf = preset("paper-fighter");
    let bo = brute_opts(pf.alpha_range_deg);
    for qr in [false, true] {
        for de in PF_DE {
            for da in PF_DA {
                Setup::new("paper-fighter", &pf.model, pf.alpha_range_deg, &bo, true).check(
                    &mut t,
                    &qr_opts(qr),
                    (de, da, 0.0),
                );
            }
        }
    }
    report("full sweep", &t);
}

/// Dense aileron sweep (da 0..30 step 0.25 deg, qr off, dr 0) on both
/// presets at three elevators each, brute force vs solver. It found the
/// misses of the solvers of ae5ba30 and 136019e (see `tests/pss.rs`).
#[test]
fn dense_aileron_sweep() {
    let mut t = Tally::default();
    for (name, des) in [("paper-fighter", PF_DE), ("f16", F16_DE)] {
        let a = preset(name);
        let bo = brute_opts(a.alpha_range_deg);
        for de in des {
            for i in 0..=120 {
                let da = 0.25 * i as f64;
                Setup::new(name, &a.model, a.alpha_range_deg, &bo, false).check(
                    &mut t,
                    &qr_opts(false),
                    (de, da, 0.0),
                );
            }
        }
    }
    report("dense aileron sweep", &t);
}

/// Issue 24 item 6: the paper cases count PSS on the traced curves
/// (`cases::curve_counts`), which bypasses `find_all`; here `find_all`'s own
/// set at every seed aileron of the three case sweeps must have the same
/// count (the dense aileron sweep above checks those sets against the brute
/// force at the same elevators).
#[test]
fn paper_cases_find_all_sets_equal_the_traced_counts() {
    let ac = preset("paper-fighter");
    let mut seeds = 0;
    for id in jumpcalc::cases::CASE_IDS {
        let case = jumpcalc::cases::by_id(id).expect("case");
        let run = jumpcalc::cases::run(&case, &ac).expect("run");
        let sw = run.sweep.as_ref().expect("sweep");
        for c in jumpcalc::cases::curve_counts(sw) {
            // an aileron where a curve ends at a fold exactly is counted
            // without that curve; the set may hold its (double) point
            let at_fold = sw
                .critical
                .folds
                .iter()
                .any(|f| (f.control_deg - c.da_deg).abs() < 1e-6);
            if !at_fold {
                assert_eq!(
                    c.find_all_count, c.count,
                    "{id} da = {}: find_all {} PSS, traced curves {} ({:?})",
                    c.da_deg, c.find_all_count, c.count, c.members
                );
            }
            seeds += 1;
        }
    }
    println!("{seeds} seed ailerons, find_all = traced counts");
    assert!(seeds > 150);
}
