//! The standard workloads W1-W6 on the default aircraft (issues "performance"
//! and "beyond the paper"), defined once for the criterion benches
//! (benches/pss.rs, benches/sim.rs) and the callgrind driver
//! (examples/prof_workloads.rs). tests/bench/workloads.mjs runs the same
//! calls through the wasm API. Each returns a checksum of its results so the
//! work cannot be optimised away.
#![allow(dead_code)] // every user takes the workloads it needs

use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::envelope::{envelope, ControlPair, EnvelopeOptions, Range};
use jumpcalc::model::{Controls, Gravity, ModelOptions};
use jumpcalc::pss::{find_all, find_all_in, AlphaScan, PssOptions, Stability};
use jumpcalc::sim::{simulate, Initial, Scenario, Schedule, SimOptions, Theta0};
use jumpcalc::Aircraft;

/// The aircraft, its search options and a prepared alpha scan (the page keeps one).
pub struct Setup {
    pub ac: Aircraft,
    pub po: PssOptions,
    pub mo: ModelOptions,
    pub scan: AlphaScan,
}

impl Setup {
    pub fn new() -> Setup {
        let text = jumpcalc::presets::preset("paper-fighter").expect("preset");
        let ac = jumpcalc::parse_aircraft(text).expect("preset parses");
        let po = PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        };
        let scan = AlphaScan::new(&ac.model, &po).expect("scan");
        Setup {
            ac,
            po,
            mo: ModelOptions::default(),
            scan,
        }
    }
}

/// W1: every PSS with stability at de = +4, da = 18 deg, with the prepared scan.
pub fn w1(s: &Setup) -> usize {
    let u = Controls::from_deg(4.0, 18.0, 0.0);
    let set = find_all_in(&s.scan, &s.ac.model, &s.mo, &u, &s.po).expect("W1");
    set.states.len()
}

/// W1 with the alpha scan built in the call.
pub fn w1_cold(s: &Setup) -> usize {
    let u = Controls::from_deg(4.0, 18.0, 0.0);
    find_all(&s.ac.model, &s.mo, &u, &s.po)
        .expect("W1 cold")
        .states
        .len()
}

/// W2 (qr = false) and W3 (qr = true): the aileron diagram 0..30 step 0.5 at
/// the paper's three elevators.
pub fn diagrams(s: &Setup, qr: bool) -> usize {
    let mo = ModelOptions {
        qr_term: qr,
        ..Default::default()
    };
    let so = SweepOptions {
        pss: s.po,
        ..Default::default()
    };
    let mut n = 0;
    for de in [-2.8, 4.0, -10.8] {
        let r = sweep(&s.ac.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so).expect("sweep");
        n += r.branches.iter().map(|b| b.points.len()).sum::<usize>() + r.critical.folds.len();
    }
    n
}

/// W4's inputs: the Fig. 7 schedule (de = +4, da = 18 deg for 5 s then 24),
/// varying gravity, 30 s, default tolerances, from the trim.
pub fn w4_inputs(s: &Setup) -> (ModelOptions, Scenario, SimOptions) {
    let mo = ModelOptions {
        gravity: Gravity::Varying,
        ..s.ac.defaults
    };
    let sc = Scenario {
        base: Controls::from_deg(4.0, 0.0, 0.0),
        schedule: Schedule::parse("0:da=18;5:da=24").expect("schedule"),
        initial: Initial::Trim(Theta0::Level),
    };
    let so = SimOptions {
        t_end: 30.0,
        ..Default::default()
    };
    (mo, sc, so)
}

/// W4: the time history of [`w4_inputs`].
pub fn w4(s: &Setup) -> usize {
    let (mo, sc, so) = w4_inputs(s);
    simulate(&s.ac, &mo, &sc, &s.po, &so)
        .expect("W4")
        .samples
        .t_s
        .len()
}

/// W5: a 40 x 40 (da, de) grid, da 0..30, de -12..6: stable PSS counted.
pub fn w5(s: &Setup) -> usize {
    let mut n = 0;
    for i in 0..40 {
        for j in 0..40 {
            let u = Controls::from_deg(-12.0 + 18.0 * j as f64 / 39.0, 30.0 * i as f64 / 39.0, 0.0);
            let set = find_all_in(&s.scan, &s.ac.model, &s.mo, &u, &s.po).expect("W5");
            n += set
                .states
                .iter()
                .filter(|p| p.stability == Stability::Stable)
                .count();
        }
    }
    n
}

/// W6: the page's default da-de map (da 0..30 step 1, de -12..6 step 1) with
/// grid counts and the fold and Hopf boundaries.
pub fn w6(s: &Setup) -> usize {
    let eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(0.0, 30.0, 1.0),
        Range::new(-12.0, 6.0, 1.0),
        s.po,
    );
    let e = envelope(&s.ac.model, &s.mo, &Controls::default(), &eo).expect("W6");
    e.grid.len() + e.fold_curves.len() + e.hopf_curves.len()
}

/// W7's inputs: the F-16's aileron diagram at de = 0 from 22 to 60 deg (qr term
/// kept) and its sweep, whose one Hopf point, near 24 deg, starts a subcritical
/// orbit family that turns at a fold of cycles (tests/cycles.rs) and crosses
/// the alpha table's breakpoints on every orbit.
pub struct CyclesSetup {
    pub ac: Aircraft,
    pub mo: ModelOptions,
    pub base: Controls,
    pub so: SweepOptions,
    pub sweep: jumpcalc::branch::SweepResult,
}

impl CyclesSetup {
    pub fn new() -> CyclesSetup {
        let text = jumpcalc::presets::preset("f16").expect("preset");
        let ac = jumpcalc::parse_aircraft(text).expect("preset parses");
        let mo = ModelOptions {
            qr_term: true,
            ..Default::default()
        };
        let base = Controls::from_deg(0.0, 0.0, 0.0);
        let so = SweepOptions {
            from_deg: 22.0,
            to_deg: 60.0,
            ..Default::default()
        };
        let sweep = sweep(&ac.model, &mo, &base, &so).expect("sweep");
        CyclesSetup {
            ac,
            mo,
            base,
            so,
            sweep,
        }
    }
}

/// W7: the limit-cycle family of [`CyclesSetup`]'s sweep, 100 orbits (the
/// arclength step at most 0.05, half the default, so that the family has 100
/// orbits before it leaves the alpha range): the orbit count.
pub fn w7(s: &CyclesSetup) -> usize {
    let co = jumpcalc::cycles::CycleOptions {
        ds_max: 0.05,
        ..Default::default()
    };
    let rep =
        jumpcalc::cycles::aircraft::sweep_cycles(&s.ac.model, &s.mo, &s.base, &s.so, &s.sweep, &co)
            .expect("W7");
    rep.families.iter().map(|f| f.orbits.len()).sum()
}
