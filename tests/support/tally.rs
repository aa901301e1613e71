//! The brute-force-vs-solver comparison shared by `tests/pss.rs` and
//! `tests/dense_completeness.rs`: one setting at a time, every miss a failure
//! (there is no list of known misses), every solver PSS checked against the
//! five equations (1)-(5) as the model evaluates them (`max_abs_residual`, the
//! library's `pss_residual`: independent of the solver's elimination and scan,
//! not of the model's equations).
#![allow(dead_code)]

use crate::support::*;
use jumpcalc::model::{Controls, Model, ModelOptions, State5};
use jumpcalc::pss::{find_all, PssOptions, PssSet};

/// Match tolerance between brute force and solver (rad, rad/s).
pub const MATCH_TOL: f64 = 1e-6;
/// Every solver PSS must satisfy the five equations to this (max |residual|, raw units).
pub const SOLVER_RES_TOL: f64 = 1e-9;

pub fn solve(m: &Model, o: &ModelOptions, u: &Controls, range: (f64, f64)) -> PssSet {
    let po = PssOptions {
        alpha_range_deg: range,
        ..Default::default()
    };
    find_all(m, o, u, &po).expect("find_all")
}

pub fn qr_opts(qr: bool) -> ModelOptions {
    ModelOptions {
        qr_term: qr,
        ..Default::default()
    }
}

/// Outcome of one brute-force vs solver comparison.
#[derive(Default)]
pub struct Tally {
    pub settings: usize,
    pub brute: usize,
    pub solver: usize,
    pub matched: usize,
    pub solver_only: usize,
    pub edge: usize,
    pub prescreen_lost: usize,
    pub failures: Vec<String>,
}

/// What stays the same over a run of settings: the aircraft (by name, its model and
/// alpha range), the brute-force grid and whether the comparison is exhaustive (every
/// brute-force PSS must be in the solver's set). Any test can use it:
///
/// ```ignore
/// mod support;
/// #[path = "support/tally.rs"]
/// mod tally;
/// let bo = tally::brute_opts(ac.alpha_range_deg);
/// let mut t = tally::Tally::default();
/// let s = tally::Setup::new("name", &ac.model, ac.alpha_range_deg, &bo, true);
/// s.check(&mut t, &tally::qr_opts(false), (de, da, dr));
/// tally::report("what", &t); // fails naming every miss
/// ```
pub struct Setup<'a> {
    pub name: &'a str,
    pub model: &'a Model,
    pub range: (f64, f64),
    pub bo: &'a BruteOptions,
    pub exhaustive: bool,
}

impl<'a> Setup<'a> {
    pub fn new(
        name: &'a str,
        model: &'a Model,
        range: (f64, f64),
        bo: &'a BruteOptions,
        exhaustive: bool,
    ) -> Self {
        Setup {
            name,
            model,
            range,
            bo,
            exhaustive,
        }
    }

    /// [`check_setting`] at controls (de, da, dr) in degrees with model options `o`.
    pub fn check(&self, t: &mut Tally, o: &ModelOptions, (de, da, dr): (f64, f64, f64)) {
        check_setting(
            t,
            self.name,
            self.model,
            o,
            self.range,
            de,
            da,
            dr,
            self.bo,
            self.exhaustive,
        );
    }
}

/// Compare brute force and solver at one setting; failures go into `t`.
#[allow(clippy::too_many_arguments)] // a test helper: each argument is one column of the report
pub fn check_setting(
    t: &mut Tally,
    name: &str,
    m: &Model,
    o: &ModelOptions,
    range: (f64, f64),
    de: f64,
    da: f64,
    dr: f64,
    bo: &BruteOptions,
    exhaustive: bool,
) {
    let u = Controls::from_deg(de, da, dr);
    let tag = format!("{name} de={de} da={da} dr={dr} qr={}", o.qr_term);
    let set = solve(m, o, &u, range);
    let solver: Vec<State5> = set.states.iter().map(|s| s.state).collect();
    for s in &set.states {
        let r = max_abs_residual(m, o, &u, &s.state);
        if !(r < SOLVER_RES_TOL && s.residual < SOLVER_RES_TOL) {
            t.failures.push(format!(
                "{tag}: solver PSS fails the equations: |res| = {r:e}, reported {:e}: {}",
                s.residual,
                fmt_state(&s.state)
            ));
        }
    }
    let mut brute = brute_force(m, o, &u, bo);
    if exhaustive {
        // union with Newton from every point of a 1 deg x 0.2 rad/s grid
        let full = BruteOptions {
            prescreen: false,
            ..BruteOptions::new(bo.alpha_range_deg)
        };
        let extra = brute_force(m, o, &u, &full);
        let lost = compare(&extra, &brute, MATCH_TOL, bo).missing.len();
        if lost > 0 {
            println!("  {tag}: the prescreen lost {lost} PSS that exhaustive Newton found");
            t.prescreen_lost += lost;
        }
        brute.extend(extra);
        brute = dedup(brute, 1e-8);
    }
    let c = compare(&brute, &solver, MATCH_TOL, bo);
    t.settings += 1;
    t.brute += brute.len();
    t.solver += solver.len();
    t.matched += c.matched;
    t.solver_only += c.solver_only.len();
    t.edge += c.edge.len();
    for x in &c.missing {
        let near = solver
            .iter()
            .min_by(|a, b| dist(a, x).total_cmp(&dist(b, x)))
            .map(|s| {
                format!(
                    "nearest solver PSS ({:e} away): {}",
                    dist(s, x),
                    fmt_state(s)
                )
            })
            .unwrap_or_else(|| "solver set empty".into());
        let msg = format!(
            "{tag}: brute-force PSS missing from the solver: {} (|res| {:e}); {near}",
            fmt_state(x),
            max_abs_residual(m, o, &u, x)
        );
        t.failures.push(msg);
    }
    for x in &c.solver_only {
        println!(
            "  {tag}: solver-only PSS (residual {:e}): {}",
            max_abs_residual(m, o, &u, x),
            fmt_state(x)
        );
    }
    for x in &c.edge {
        println!(
            "  {tag}: brute PSS on the range edge, not in the solver set: {}",
            fmt_state(x)
        );
    }
    println!(
        "{tag}: solver {} brute {} matched {} missing {} solver-only {}",
        solver.len(),
        brute.len(),
        c.matched,
        c.missing.len(),
        c.solver_only.len()
    );
}

pub fn report(label: &str, t: &Tally) {
    println!(
        "{label}: {} settings, {} solver PSS, {} brute-force PSS, {} matched, {} solver-only \
         (residual-verified), {} on range edges, {} lost by the brute-force \
         prescreen (exhaustive runs only), {} failures",
        t.settings,
        t.solver,
        t.brute,
        t.matched,
        t.solver_only,
        t.edge,
        t.prescreen_lost,
        t.failures.len()
    );
    assert!(t.failures.is_empty(), "{label}:\n{}", t.failures.join("\n"));
}

/// Brute-force grid: alpha step 0.5 deg, p step 0.1 rad/s, |p| <= 10.
pub fn brute_opts(range: (f64, f64)) -> BruteOptions {
    BruteOptions {
        alpha_step_deg: 0.5,
        p_step: 0.1,
        ..BruteOptions::new(range)
    }
}
