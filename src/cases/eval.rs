//! Evaluation of a [`Case`] on an aircraft: the sweep (the branch diagram of Figs. 3-5), the
//! time histories (Figs. 6-9) and the threshold scans, then one verdict per statement.

use super::{Case, Check, CountSpan, Until, Verdict};
use crate::branch::{sweep, SweepOptions, SweepResult};
use crate::model::{Controls, Gravity, ModelOptions, State5, DEG};
use crate::pss::{PssOptions, Stability};
use crate::sim::verify::{verify, Outcome, Verification, VerifyOptions};
use crate::sim::{simulate, Initial, Scenario, Schedule, SimOptions, SimResult, Theta0};
use crate::{Aircraft, Result};
use serde::Serialize;

// ------------------------------------------------------------------ counts on the traced curves

/// One traced curve covering a seed aileron.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveMember {
    pub curve: usize,
    pub basic: bool,
    pub stability: Stability,
    /// The curve's point nearest to the seed aileron.
    pub state: State5,
}

/// PSS at one seed aileron of a sweep, counted on the traced curves.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveCount {
    pub da_deg: f64,
    pub count: usize,
    pub stable_count: usize,
    /// `find_all`'s count at this aileron (the seed set).
    pub find_all_count: usize,
    pub members: Vec<CurveMember>,
}

impl CurveCount {
    /// Whether the basic curve covers this aileron and is stable there.
    pub fn basic_stable(&self) -> Option<bool> {
        self.members
            .iter()
            .find(|m| m.basic)
            .map(|m| m.stability == Stability::Stable)
    }
}

/// PSS counts at every seed aileron of a sweep, counted on the traced curves: a curve counts
/// where its control range covers the aileron (a curve that ends at a fold exactly there does
/// not), with the stability of its point nearest to it. Unlike the seed sets of `find_all`
/// this does not depend on the solver finding every PSS at every aileron (shared with
/// tests/paper.rs).
pub fn curve_counts(r: &SweepResult) -> Vec<CurveCount> {
    let end = r
        .seeds
        .iter()
        .map(|s| s.control_deg)
        .fold(f64::NEG_INFINITY, f64::max);
    r.seeds
        .iter()
        .map(|s| {
            let d = s.control_deg;
            let mut members = Vec::new();
            for b in &r.branches {
                let (lo, hi) = b.control_range_deg();
                if d < lo - 1e-9 || d > hi + 1e-9 || (hi < end - 1e-9 && (d - hi).abs() < 1e-9) {
                    continue;
                }
                let q = b.points.iter().min_by(|a, c| {
                    (a.control_deg - d)
                        .abs()
                        .total_cmp(&(c.control_deg - d).abs())
                });
                if let Some(q) = q {
                    members.push(CurveMember {
                        curve: b.number,
                        basic: b.basic,
                        stability: q.stability,
                        state: q.state,
                    });
                }
            }
            CurveCount {
                da_deg: tidy(d),
                count: members.len(),
                stable_count: members
                    .iter()
                    .filter(|m| m.stability == Stability::Stable)
                    .count(),
                find_all_count: s.count,
                members,
            }
        })
        .collect()
}

// ------------------------------------------------------------------ report types

/// Settings actually used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Settings {
    pub da_from_deg: f64,
    pub da_to_deg: f64,
    pub da_step_deg: f64,
    /// The paper's range intersected with the aircraft's.
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    pub qr_term: bool,
    pub theta0_deg: f64,
}

/// A PSS on a curve (or a destination), user units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointSummary {
    pub da_deg: f64,
    pub p_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub stability: Stability,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curve: Option<usize>,
}

/// Seed ailerons with the same numbers of PSS and stable PSS on the traced curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CountRange {
    pub from_da_deg: f64,
    pub to_da_deg: f64,
    pub count: usize,
    pub stable_count: usize,
}

/// Key numbers of the branch diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepSummary {
    pub curves: usize,
    /// Where the basic solution ends (the predicted jump).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fold_da_deg: Option<f64>,
    pub jumps: usize,
    /// The basic solution at da = 0 (the trim when p = 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub basic_start: Option<PointSummary>,
    /// The basic solution's last point (the fold, or the sweep's end).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub basic_end: Option<PointSummary>,
    /// The jump's destination: stable preferred (at the probe aileron just beyond the fold).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub destination: Option<PointSummary>,
    pub count_ranges: Vec<CountRange>,
    /// Smallest aileron where a curve other than the basic is stable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_other_stable_da_deg: Option<f64>,
    /// Closest approach of the basic to another curve (normalised p, alpha/10 deg, beta/10 deg).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closest_approach_distance: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closest_approach_da_deg: Option<f64>,
    pub warnings: Vec<String>,
}

/// (p, alpha, beta) of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Triple {
    pub p_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
}

/// The PSS of the final controls nearest to a run's final-window mean.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NearestPss {
    pub p_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub stability: Stability,
    /// Normalised distance from the window mean.
    pub distance: f64,
}

/// One of the paper's time histories, as run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioOutcome {
    pub id: &'static str,
    pub figure: u32,
    pub title: &'static str,
    pub schedule: &'static str,
    pub gravity: Gravity,
    pub t_end_s: f64,
    /// `SimStatus` name ("finished", "alpha_limit", ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub status: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub t_stop_s: Option<f64>,
    pub jumped: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_time_s: Option<f64>,
    /// Last aileron where the starting branch existed (a fold passed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch_lost_da_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome: Option<Outcome>,
    pub settled_on_starting_branch: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub final_state: Option<Triple>,
    /// Mean over the last 5 s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub window_mean: Option<Triple>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nearest_pss: Option<NearestPss>,
    /// Stable PSS at the final controls.
    pub stable_pss_at_end: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// One run of a threshold scan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScanRunOutcome {
    pub da_deg: f64,
    pub jumped: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_time_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outcome: Option<Outcome>,
    pub settled_on_starting_branch: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// A threshold scan, as run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScanOutcome {
    pub id: &'static str,
    pub title: &'static str,
    pub gravity: Gravity,
    pub t_end_s: f64,
    pub runs: Vec<ScanRunOutcome>,
    /// Smallest scan aileron from which every run jumps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub threshold_da_deg: Option<f64>,
}

/// The verdict on one statement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatementResult {
    pub id: &'static str,
    pub figure: &'static str,
    /// The paper's words.
    pub paper: &'static str,
    /// What was computed, in a short sentence with the number.
    pub computed: String,
    pub verdict: Verdict,
    /// The rule and the tolerance behind the verdict.
    pub detail: String,
    pub check: Check,
    /// Whether the default aircraft was fitted to this statement ([`super::fit_role`]).
    pub fit: super::FitRole,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub struct Tally {
    pub agrees: usize,
    pub close: usize,
    pub disagrees: usize,
}

impl Tally {
    fn add(&mut self, v: Verdict) {
        match v {
            Verdict::Agrees => self.agrees += 1,
            Verdict::Close => self.close += 1,
            Verdict::Disagrees => self.disagrees += 1,
        }
    }
    fn merge(&mut self, o: &Tally) {
        self.agrees += o.agrees;
        self.close += o.close;
        self.disagrees += o.disagrees;
    }
}

/// One case evaluated on one aircraft (serialisable; no NaN: absent numbers are omitted).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseReport {
    pub id: &'static str,
    pub title: &'static str,
    pub figures: Vec<u32>,
    pub aircraft: String,
    pub de_deg: f64,
    pub paper_trim_alpha_deg: f64,
    pub paper_load_factor_g: f64,
    pub settings: Settings,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepSummary>,
    pub scenarios: Vec<ScenarioOutcome>,
    pub scans: Vec<ScanOutcome>,
    pub statements: Vec<StatementResult>,
    pub tally: Tally,
    /// What could not be computed (the affected statements disagree).
    pub errors: Vec<String>,
}

/// All three cases on one aircraft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CasesReport {
    pub aircraft: String,
    pub cases: Vec<CaseReport>,
    pub tally: Tally,
}

/// A time history of a case with its verification (for plotting).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioRun {
    pub id: &'static str,
    pub result: Result<(SimResult, Verification)>,
}

/// A case evaluated, with the data behind the report: the sweep (the branch diagram) and the
/// runs of the paper's time histories.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRun {
    pub report: CaseReport,
    pub sweep: Option<SweepResult>,
    pub runs: Vec<ScenarioRun>,
}

// ------------------------------------------------------------------ evaluation

/// A seed aileron without its round-off (seeds are from + step * k, converted to radians and back).
fn tidy(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

fn fin(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn point(da: f64, x: &State5, st: Stability, curve: Option<usize>) -> Option<PointSummary> {
    Some(PointSummary {
        da_deg: fin(da)?,
        p_radps: fin(x.p)?,
        alpha_deg: fin(x.alpha / DEG)?,
        beta_deg: fin(x.beta / DEG)?,
        stability: st,
        curve,
    })
}

fn triple(p: f64, alpha_deg: f64, beta_deg: f64) -> Option<Triple> {
    Some(Triple {
        p_radps: fin(p)?,
        alpha_deg: fin(alpha_deg)?,
        beta_deg: fin(beta_deg)?,
    })
}

/// Normalised distance of `sim::verify`: p / 1 rad/s, alpha / 10 deg, beta / 10 deg.
fn dist(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    let vo = VerifyOptions::default();
    let d = (
        (a.0 - b.0) / vo.scales.0,
        (a.1 - b.1) / vo.scales.1,
        (a.2 - b.2) / vo.scales.2,
    );
    (d.0 * d.0 + d.1 * d.1 + d.2 * d.2).sqrt()
}

/// (p rad/s, alpha deg, beta deg).
fn pab(x: &State5) -> (f64, f64, f64) {
    (x.p, x.alpha / DEG, x.beta / DEG)
}

fn settings(case: &Case, ac: &Aircraft) -> (ModelOptions, PssOptions, SweepOptions, Settings) {
    let (lo, hi) = (
        case.sweep.alpha_range_deg.0.max(ac.alpha_range_deg.0),
        case.sweep.alpha_range_deg.1.min(ac.alpha_range_deg.1),
    );
    let alpha = if lo < hi {
        (lo, hi)
    } else {
        ac.alpha_range_deg
    };
    let po = PssOptions {
        alpha_range_deg: alpha,
        ..Default::default()
    };
    let mo = ModelOptions {
        qr_term: case.sweep.qr_term,
        theta0_deg: case.sweep.theta0_deg,
        ..ac.defaults
    };
    let so = SweepOptions {
        from_deg: case.sweep.da_from_deg,
        to_deg: case.sweep.da_to_deg,
        step_deg: case.sweep.da_step_deg,
        pss: po,
        ..Default::default()
    };
    let s = Settings {
        da_from_deg: so.from_deg,
        da_to_deg: so.to_deg,
        da_step_deg: so.step_deg,
        alpha_min_deg: alpha.0,
        alpha_max_deg: alpha.1,
        qr_term: mo.qr_term,
        theta0_deg: mo.theta0_deg,
    };
    (mo, po, so, s)
}

/// Step limit of one case run (55 runs per evaluation of the three cases).
pub const MAX_STEPS_PER_RUN: usize = 100_000;

fn run_sim(
    ac: &Aircraft,
    po: &PssOptions,
    de_deg: f64,
    schedule: &str,
    gravity: Gravity,
    t_end_s: f64,
) -> Result<(SimResult, Verification)> {
    let sc = Scenario {
        base: Controls::from_deg(de_deg, 0.0, 0.0),
        schedule: Schedule::parse(schedule)?,
        initial: Initial::Trim(Theta0::Level),
    };
    let mo = ModelOptions {
        gravity,
        ..ac.defaults
    };
    let mut so = SimOptions {
        t_end: t_end_s,
        ..Default::default()
    };
    // The paper fighter needs under 1000 steps for 30 s; a stiff or wild user aircraft stops
    // here (status max_steps, outcome diverging) instead of holding the page for seconds.
    so.integrator.max_steps = MAX_STEPS_PER_RUN;
    let res = simulate(ac, &mo, &sc, po, &so)?;
    let v = verify(ac, po, &res, &VerifyOptions::default())?;
    Ok((res, v))
}

fn summarise_sweep(r: &SweepResult, counts: &[CurveCount]) -> SweepSummary {
    let basic = r.branches.iter().find(|b| b.basic);
    let at = |want: f64| {
        basic.and_then(|b| {
            b.points.iter().min_by(|a, c| {
                (a.control_deg - want)
                    .abs()
                    .total_cmp(&(c.control_deg - want).abs())
            })
        })
    };
    let basic_start = at(0.0).and_then(|p| point(p.control_deg, &p.state, p.stability, Some(1)));
    let basic_end = basic
        .and_then(|b| {
            b.points
                .iter()
                .max_by(|a, c| a.control_deg.total_cmp(&c.control_deg))
        })
        .and_then(|p| point(p.control_deg, &p.state, p.stability, Some(1)));
    let jump = r.critical.jumps.first();
    let destination = jump.and_then(|j| {
        let d = j
            .destinations
            .iter()
            .find(|d| d.1.stability == Stability::Stable)
            .or_else(|| j.destinations.first())?;
        Some(PointSummary {
            da_deg: fin(j.probe_control_deg)?,
            p_radps: fin(d.1.p_radps)?,
            alpha_deg: fin(d.1.alpha_deg)?,
            beta_deg: fin(d.1.beta_deg)?,
            stability: d.1.stability,
            curve: (d.0 > 0).then_some(d.0),
        })
    });
    let mut count_ranges: Vec<CountRange> = Vec::new();
    for c in counts {
        match count_ranges.last_mut() {
            Some(l) if l.count == c.count && l.stable_count == c.stable_count => {
                l.to_da_deg = c.da_deg
            }
            _ => count_ranges.push(CountRange {
                from_da_deg: c.da_deg,
                to_da_deg: c.da_deg,
                count: c.count,
                stable_count: c.stable_count,
            }),
        }
    }
    // the fold partner shares the basic's fold point: not "another stable PSS"
    let basic_no = basic.map(|b| b.number);
    let basic_folds: Vec<f64> = r
        .critical
        .folds
        .iter()
        .filter(|f| Some(f.curves.0) == basic_no || Some(f.curves.1) == basic_no)
        .map(|f| f.control_deg)
        .collect();
    let first_other_stable_da_deg = r
        .branches
        .iter()
        .filter(|b| !b.basic)
        .flat_map(|b| b.points.iter())
        .filter(|p| p.stability == Stability::Stable)
        .filter(|p| !basic_folds.iter().any(|f| (p.control_deg - f).abs() < 1e-5))
        .map(|p| p.control_deg)
        .filter(|d| d.is_finite())
        .reduce(f64::min);
    let ca = r.critical.closest_approach.as_ref();
    SweepSummary {
        curves: r.branches.len(),
        fold_da_deg: jump.and_then(|j| fin(j.control_deg)),
        jumps: r.critical.jumps.len(),
        basic_start,
        basic_end,
        destination,
        count_ranges,
        first_other_stable_da_deg,
        closest_approach_distance: ca.and_then(|c| fin(c.distance)),
        closest_approach_da_deg: ca.and_then(|c| fin(c.control_deg)),
        warnings: r.warnings.clone(),
    }
}

fn outcome_of(sc: &super::CaseScenario, r: &Result<(SimResult, Verification)>) -> ScenarioOutcome {
    let mut o = ScenarioOutcome {
        id: sc.id,
        figure: sc.figure,
        title: sc.title,
        schedule: sc.schedule,
        gravity: sc.gravity,
        t_end_s: sc.t_end_s,
        status: None,
        t_stop_s: None,
        jumped: false,
        jump_time_s: None,
        branch_lost_da_deg: None,
        outcome: None,
        settled_on_starting_branch: false,
        final_state: None,
        window_mean: None,
        nearest_pss: None,
        stable_pss_at_end: 0,
        error: None,
    };
    match r {
        Err(e) => o.error = Some(format!("{}: {e}", e.kind())),
        Ok((res, v)) => {
            o.status = Some(res.status.name());
            o.t_stop_s = fin(res.t_stop);
            o.jumped = v.jumped();
            o.jump_time_s = v.jump_time_s.and_then(fin);
            o.branch_lost_da_deg = v.branch_lost.and_then(|b| fin(b.controls.da_rad / DEG));
            o.outcome = Some(v.outcome);
            o.settled_on_starting_branch = v.settled_on_starting_branch;
            let s = &res.samples;
            if let Some(i) = s.len().checked_sub(1) {
                o.final_state = triple(s.p_radps[i], s.alpha_deg[i], s.beta_deg[i]);
            }
            let m = v.window_mean;
            o.window_mean = triple(m.0, m.1, m.2);
            o.nearest_pss = v.nearest().and_then(|p| {
                let (pp, a, b) = pab(&p.state);
                Some(NearestPss {
                    p_radps: fin(pp)?,
                    alpha_deg: fin(a)?,
                    beta_deg: fin(b)?,
                    stability: p.stability,
                    distance: fin(v.nearest_distance?)?,
                })
            });
            o.stable_pss_at_end = v
                .pss
                .states
                .iter()
                .filter(|p| p.stability == Stability::Stable)
                .count();
        }
    }
    o
}

fn run_scan(ac: &Aircraft, po: &PssOptions, de: f64, scan: &super::ThresholdScan) -> ScanOutcome {
    let runs: Vec<ScanRunOutcome> = scan
        .da_deg
        .iter()
        .map(|&da| {
            match run_sim(
                ac,
                po,
                de,
                &format!("0:da={da}"),
                scan.gravity,
                scan.t_end_s,
            ) {
                Ok((_, v)) => ScanRunOutcome {
                    da_deg: da,
                    jumped: v.jumped(),
                    jump_time_s: v.jump_time_s.and_then(fin),
                    outcome: Some(v.outcome),
                    settled_on_starting_branch: v.settled_on_starting_branch,
                    error: None,
                },
                Err(e) => ScanRunOutcome {
                    da_deg: da,
                    jumped: false,
                    jump_time_s: None,
                    outcome: None,
                    settled_on_starting_branch: false,
                    error: Some(format!("{}: {e}", e.kind())),
                },
            }
        })
        .collect();
    // the smallest aileron from which every run jumps
    let mut threshold = None;
    for r in runs.iter().rev() {
        if r.jumped {
            threshold = Some(r.da_deg);
        } else {
            break;
        }
    }
    ScanOutcome {
        id: scan.id,
        title: scan.title,
        gravity: scan.gravity,
        t_end_s: scan.t_end_s,
        runs,
        threshold_da_deg: threshold,
    }
}

/// Evaluate one case: the sweep, the paper's time histories, the scans, the verdicts.
pub fn run(case: &Case, ac: &Aircraft) -> Result<CaseRun> {
    let (mo, po, so, settings) = settings(case, ac);
    let base = Controls::from_deg(case.de_deg, 0.0, 0.0);
    let mut errors = Vec::new();
    let sw = match sweep(&ac.model, &mo, &base, &so) {
        Ok(r) => Some(r),
        Err(e) => {
            errors.push(format!("sweep: {}: {e}", e.kind()));
            None
        }
    };
    let counts = sw.as_ref().map(curve_counts).unwrap_or_default();
    let runs: Vec<ScenarioRun> = case
        .scenarios
        .iter()
        .map(|sc| ScenarioRun {
            id: sc.id,
            result: run_sim(ac, &po, case.de_deg, sc.schedule, sc.gravity, sc.t_end_s),
        })
        .collect();
    let scenarios: Vec<ScenarioOutcome> = case
        .scenarios
        .iter()
        .zip(&runs)
        .map(|(sc, r)| outcome_of(sc, &r.result))
        .collect();
    for s in &scenarios {
        if let Some(e) = &s.error {
            errors.push(format!("time history {}: {e}", s.id));
        }
    }
    let scans: Vec<ScanOutcome> = case
        .scans
        .iter()
        .map(|s| run_scan(ac, &po, case.de_deg, s))
        .collect();
    for s in &scans {
        let n = s.runs.iter().filter(|r| r.error.is_some()).count();
        if let Some(e) = s.runs.iter().find_map(|r| r.error.as_ref()) {
            errors.push(format!("scan {}: {n} run(s) failed, e.g. {e}", s.id));
        }
    }
    let ctx = Ctx {
        case,
        ac,
        mo,
        po,
        sweep: sw.as_ref(),
        counts: &counts,
        runs: &runs,
        scans: &scans,
    };
    let mut tally = Tally::default();
    let statements: Vec<StatementResult> = case
        .statements
        .iter()
        .map(|st| {
            let (verdict, computed, detail) = match ctx.check(&st.check) {
                Ok(x) => x,
                Err(why) => (
                    Verdict::Disagrees,
                    format!("could not be computed: {why}"),
                    String::new(),
                ),
            };
            tally.add(verdict);
            StatementResult {
                id: st.id,
                figure: st.figure,
                paper: st.paper,
                computed,
                verdict,
                detail: if detail.is_empty() {
                    format!("tolerance: {}", st.tolerance)
                } else {
                    format!("{detail}; tolerance: {}", st.tolerance)
                },
                check: st.check.clone(),
                fit: super::fit_role(case.id, st.id),
            }
        })
        .collect();
    let report = CaseReport {
        id: case.id,
        title: case.title,
        figures: case.figures.clone(),
        aircraft: ac.name.clone(),
        de_deg: case.de_deg,
        paper_trim_alpha_deg: case.paper_trim_alpha_deg,
        paper_load_factor_g: case.paper_load_factor_g,
        settings,
        sweep: sw.as_ref().map(|r| summarise_sweep(r, &counts)),
        scenarios,
        scans,
        statements,
        tally,
        errors,
    };
    Ok(CaseRun {
        report,
        sweep: sw,
        runs,
    })
}

/// Evaluate one case; the report only.
pub fn evaluate(case: &Case, ac: &Aircraft) -> Result<CaseReport> {
    run(case, ac).map(|r| r.report)
}

/// Evaluate the three cases.
pub fn evaluate_all(ac: &Aircraft) -> Result<CasesReport> {
    let mut tally = Tally::default();
    let mut cases = Vec::new();
    for c in super::all() {
        let r = evaluate(&c, ac)?;
        tally.merge(&r.tally);
        cases.push(r);
    }
    Ok(CasesReport {
        aircraft: ac.name.clone(),
        cases,
        tally,
    })
}

// ------------------------------------------------------------------ the checks

type Checked = std::result::Result<(Verdict, String, String), String>;

struct Ctx<'a> {
    case: &'a Case,
    ac: &'a Aircraft,
    mo: ModelOptions,
    po: PssOptions,
    sweep: Option<&'a SweepResult>,
    counts: &'a [CurveCount],
    runs: &'a [ScenarioRun],
    scans: &'a [ScanOutcome],
}

/// Agrees when every item is ok, close when at least half are, else disagrees.
fn by_fraction(ok: usize, n: usize) -> Verdict {
    if n > 0 && ok == n {
        Verdict::Agrees
    } else if n > 0 && 2 * ok >= n {
        Verdict::Close
    } else {
        Verdict::Disagrees
    }
}

fn deg(x: f64) -> String {
    format!("{x:.2}")
}

/// "7 at da 0-19.5, 5 at 20-30" from per-seed counts.
fn describe_counts(c: &[CurveCount]) -> String {
    let mut parts: Vec<(usize, f64, f64)> = Vec::new();
    for x in c {
        match parts.last_mut() {
            Some(l) if l.0 == x.count => l.2 = x.da_deg,
            _ => parts.push((x.count, x.da_deg, x.da_deg)),
        }
    }
    parts
        .iter()
        .map(|(n, a, b)| {
            if a == b {
                format!("{n} at {a}")
            } else {
                format!("{n} at {a}-{b}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

impl Ctx<'_> {
    fn sweep(&self) -> std::result::Result<&SweepResult, String> {
        self.sweep
            .ok_or_else(|| "the sweep failed (see errors)".to_string())
    }

    fn fold(&self) -> Option<f64> {
        self.sweep
            .and_then(|r| r.critical.jumps.first())
            .map(|j| j.control_deg)
    }

    fn end(&self) -> f64 {
        self.case.sweep.da_to_deg
    }

    fn until(&self, u: Until) -> f64 {
        match u {
            Until::Deg(x) => x,
            Until::Fold => self.fold().unwrap_or(self.end() + 1e-9),
            Until::End => self.end() + 1e-9,
        }
    }

    fn run(&self, id: &str) -> std::result::Result<&(SimResult, Verification), String> {
        match self.runs.iter().find(|r| r.id == id) {
            None => Err(format!("no time history `{id}` in the case")),
            Some(r) => r
                .result
                .as_ref()
                .map_err(|e| format!("time history {id}: {}: {e}", e.kind())),
        }
    }

    /// A scan whose runs all ran (a failed run makes the check not computable).
    fn scan(&self, id: &str) -> std::result::Result<&ScanOutcome, String> {
        let s = self
            .scans
            .iter()
            .find(|s| s.id == id)
            .ok_or_else(|| format!("no scan `{id}` in the case"))?;
        let failed: Vec<&ScanRunOutcome> = s.runs.iter().filter(|r| r.error.is_some()).collect();
        match failed.first().and_then(|r| r.error.as_ref()) {
            Some(e) => Err(format!(
                "scan {id}: {} of {} runs failed, e.g. {e}",
                failed.len(),
                s.runs.len()
            )),
            None => Ok(s),
        }
    }

    fn basic(&self) -> std::result::Result<&crate::branch::Branch, String> {
        self.sweep()?
            .branches
            .iter()
            .find(|b| b.basic)
            .ok_or_else(|| "no PSS at da = 0, so no basic solution (no trim)".to_string())
    }

    fn check(&self, c: &Check) -> Checked {
        match c {
            Check::Trim { alpha_deg, tol_deg } => self.trim(*alpha_deg, *tol_deg),
            Check::Counts { spans } => self.counts(spans),
            Check::OnlyBasicStable {
                until,
                tol_deg,
                close_deg,
            } => self.only_basic_stable(*until, *tol_deg, *close_deg),
            Check::BasicPersists => self.basic_persists(),
            Check::FarApart {
                min_distance,
                close_distance,
            } => self.far_apart(*min_distance, *close_distance),
            Check::Fold { da_deg, tol_deg } => self.fold_check(*da_deg, *tol_deg),
            Check::StableDestination => self.stable_destination(),
            Check::OneStableBeyondFold => self.beyond_fold(true),
            Check::NoStableBeyondFold => self.beyond_fold(false),
            Check::RollReversal { from_da_deg } => self.roll_reversal(*from_da_deg),
            Check::Follows {
                scenario,
                p_negative,
            } => self.follows(scenario, *p_negative),
            Check::AllFollow { scan } => self.all_follow(scan),
            Check::OnBasicAt {
                scenario,
                t_s,
                da_deg,
                within,
                close_within,
            } => self.on_basic_at(scenario, *t_s, *da_deg, *within, *close_within),
            Check::JumpTime {
                scenario,
                after_s,
                t_s,
                tol_s,
            } => self.jump_time(scenario, *after_s, *t_s, *tol_s),
            Check::LandsNearStable {
                scenario,
                within,
                close_within,
            } => self.lands_near_stable(scenario, *within, *close_within),
            Check::JumpsNoStable { scenario } => self.jumps_no_stable(scenario),
            Check::Threshold {
                scan,
                da_deg,
                tol_deg,
            } => self.threshold(scan, *da_deg, *tol_deg),
            Check::ThresholdOrder { lower, higher } => self.threshold_order(lower, higher),
            Check::SlowerJump { faster, slower } => self.slower_jump(faster, slower),
        }
    }

    /// Figs. 6, 7, 9 captions: the trim alpha0.
    fn trim(&self, alpha_deg: f64, tol: f64) -> Checked {
        let b = self.basic()?;
        let p = b
            .points
            .iter()
            .min_by(|a, c| a.control_deg.abs().total_cmp(&c.control_deg.abs()))
            .ok_or("the basic curve is empty")?;
        let x = p.state;
        let symmetric = p.control_deg.abs() < 1e-9 && x.p.abs() < 1e-6 && x.beta.abs() < 1e-6;
        let stable = p.stability == Stability::Stable;
        let a = x.alpha / DEG;
        if !symmetric {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no symmetric trim: the basic PSS at da = 0 has p = {:.3} rad/s, alpha = {} deg",
                    x.p,
                    deg(a)
                ),
                String::new(),
            ));
        }
        let v = if !stable {
            Verdict::Disagrees
        } else if (a - alpha_deg).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "trim alpha = {a:.3} deg ({}), paper {alpha_deg}",
                if stable { "stable" } else { "unstable" }
            ),
            String::new(),
        ))
    }

    /// Figs. 3 and 4: numbers of PSS on the traced curves.
    fn counts(&self, spans: &[CountSpan]) -> Checked {
        self.sweep()?;
        let (mut ok, mut n) = (0, 0);
        for s in spans {
            let to = self.until(s.to);
            let inc = matches!(s.to, Until::End);
            let sel: Vec<&CurveCount> = self
                .counts
                .iter()
                .filter(|c| {
                    c.da_deg >= s.from_da_deg - 1e-9 && (c.da_deg < to || inc && c.da_deg <= to)
                })
                .collect();
            if sel.is_empty() {
                n += 1; // an empty span: the paper's range does not exist here
            }
            n += sel.len();
            ok += sel.iter().filter(|c| c.count == s.count).count();
        }
        Ok((
            by_fraction(ok, n),
            format!("PSS on the traced curves: {}", describe_counts(self.counts)),
            format!("the paper's count at {ok} of {n} seed ailerons in its ranges"),
        ))
    }

    /// Figs. 3 and 4: the basic solution is the only stable PSS (until the fold).
    fn only_basic_stable(&self, until: Until, tol: f64, close: f64) -> Checked {
        let r = self.sweep()?;
        let u = self.until(until);
        let bad_seed = self
            .counts
            .iter()
            .filter(|c| c.da_deg < u)
            .find(|c| !(c.stable_count == 1 && c.basic_stable() == Some(true)));
        let others: Vec<(usize, f64)> = r
            .branches
            .iter()
            .filter(|b| !b.basic)
            .flat_map(|b| b.points.iter().map(move |p| (b.number, p)))
            .filter(|(_, p)| p.stability == Stability::Stable && p.control_deg < u)
            .map(|(n, p)| (n, p.control_deg))
            .collect();
        let other = others.iter().map(|o| o.1).reduce(f64::min).map(|lo| {
            // every curve stable there (two curves share a fold point)
            let mut n: Vec<usize> = others
                .iter()
                .filter(|o| o.1 <= lo + 1e-6)
                .map(|o| o.0)
                .collect();
            crate::sort::sort_by(&mut n, usize::cmp); // not sort_unstable: one more std sort instance
            n.dedup();
            (n, lo)
        });
        let first_bad = [bad_seed.map(|c| c.da_deg), other.as_ref().map(|o| o.1)]
            .into_iter()
            .flatten()
            .reduce(f64::min);
        let upto = match until {
            Until::Fold if self.fold().is_some() => format!("the fold at {} deg", deg(u)),
            _ => format!("{} deg", deg(u.min(self.end()))),
        };
        let Some(fb) = first_bad else {
            return Ok((
                Verdict::Agrees,
                format!("only the basic solution stable at every aileron up to {upto}"),
                String::new(),
            ));
        };
        let what = match (&other, bad_seed) {
            (Some((n, lo)), _) if *lo <= fb + 1e-12 => {
                let n: Vec<String> = n.iter().map(|x| x.to_string()).collect();
                format!(
                    "a second stable PSS from da = {} deg (curve {})",
                    deg(*lo),
                    n.join("/")
                )
            }
            (_, Some(c)) => format!(
                "at da = {} deg {} stable PSS, basic {}",
                c.da_deg,
                c.stable_count,
                match c.basic_stable() {
                    Some(true) => "stable",
                    Some(false) => "unstable",
                    None => "absent",
                }
            ),
            _ => format!("a second stable PSS from da = {}", deg(fb)),
        };
        let v = if fb >= u - tol {
            Verdict::Agrees
        } else if fb >= u - close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!("{what}, {} deg before {upto}", deg(u.min(self.end()) - fb)),
            String::new(),
        ))
    }

    /// Fig. 3: no jump at 1 g.
    fn basic_persists(&self) -> Checked {
        let r = self.sweep()?;
        if let Some(j) = r.critical.jumps.first() {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "the basic solution ends at da = {} deg (a jump)",
                    deg(j.control_deg)
                ),
                String::new(),
            ));
        }
        let b = self.basic()?;
        let hi = b
            .points
            .iter()
            .max_by(|a, c| a.control_deg.total_cmp(&c.control_deg))
            .ok_or("the basic curve is empty")?;
        let all_stable = b.points.iter().all(|p| p.stability == Stability::Stable);
        let reaches = hi.control_deg >= self.end() - 1e-9;
        let (p, a, be) = pab(&hi.state);
        let v = if all_stable && reaches {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "no fold of the basic solution; {} to da = {}: p = {p:.2} rad/s, alpha = {a:.1} deg, beta = {be:.1} deg",
                if all_stable { "stable" } else { "not stable everywhere" },
                deg(hi.control_deg)
            ),
            String::new(),
        ))
    }

    /// Fig. 3: the basic solution stays far from the other curves.
    fn far_apart(&self, min_d: f64, close_d: f64) -> Checked {
        let r = self.sweep()?;
        self.basic()?;
        let Some(ca) = &r.critical.closest_approach else {
            return Ok((
                Verdict::Agrees,
                "no other curve to approach".into(),
                String::new(),
            ));
        };
        let d = ca.distance;
        let v = if d > min_d {
            Verdict::Agrees
        } else if d > close_d {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!(
                "closest approach {d:.2} (to curve {} at da = {} deg)",
                ca.other_curve,
                deg(ca.control_deg)
            ),
            String::new(),
        ))
    }

    /// Figs. 4 and 5: where the basic solution ends.
    fn fold_check(&self, want: f64, tol: f64) -> Checked {
        self.sweep()?;
        let Some(f) = self.fold() else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "the basic solution does not end in da 0-{} deg (no jump)",
                    self.end()
                ),
                String::new(),
            ));
        };
        let v = if (f - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!("the basic solution ends at da = {f:.2} deg (paper {want})"),
            String::new(),
        ))
    }

    /// Fig. 4: the jump lands on the stable positive-alpha curve 4.
    fn stable_destination(&self) -> Checked {
        let r = self.sweep()?;
        let Some(j) = r.critical.jumps.first() else {
            return Ok((
                Verdict::Disagrees,
                "no jump, so no destination".into(),
                String::new(),
            ));
        };
        let p0 = j.basic_at_fold.p_radps.abs();
        let good = j.destinations.iter().find(|d| {
            d.1.stability == Stability::Stable && d.1.alpha_deg > 0.0 && d.1.p_radps.abs() > p0
        });
        let any = good
            .or_else(|| {
                j.destinations
                    .iter()
                    .find(|d| d.1.stability == Stability::Stable)
            })
            .or_else(|| j.destinations.first());
        let Some(d) = any else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no stable or slightly unstable PSS beyond the fold at da = {}",
                    deg(probe(j))
                ),
                String::new(),
            ));
        };
        let v = if good.is_some() {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "destination (curve {}) at da = {}: p = {:.2} rad/s, alpha = {:.2} deg, beta = {:.2} deg ({})",
                d.0,
                deg(probe(j)),
                d.1.p_radps,
                d.1.alpha_deg,
                d.1.beta_deg,
                stability_name(d.1.stability)
            ),
            format!("basic at the fold: p = {:.2} rad/s", j.basic_at_fold.p_radps),
        ))
    }

    /// Figs. 4 and 5: what is stable beyond the fold.
    fn beyond_fold(&self, one_positive: bool) -> Checked {
        let r = self.sweep()?;
        let Some(f) = self.fold() else {
            return Ok((
                Verdict::Disagrees,
                "the basic solution does not end, so there is no 'beyond the fold'".into(),
                String::new(),
            ));
        };
        let sel: Vec<&CurveCount> = self.counts.iter().filter(|c| c.da_deg > f + 1e-9).collect();
        if sel.is_empty() {
            return Ok((
                Verdict::Disagrees,
                format!("no seed aileron beyond the fold at {}", deg(f)),
                String::new(),
            ));
        }
        let stable_states = |c: &CurveCount| -> Vec<State5> {
            c.members
                .iter()
                .filter(|m| m.stability == Stability::Stable)
                .map(|m| m.state)
                .collect()
        };
        let range = format!("da {}-{}", sel[0].da_deg, sel[sel.len() - 1].da_deg);
        if one_positive {
            let ok = sel
                .iter()
                .filter(|c| {
                    let s = stable_states(c);
                    s.len() == 1 && s[0].alpha > 0.0
                })
                .count();
            let all: Vec<State5> = sel.iter().flat_map(|c| stable_states(c)).collect();
            let lo_hi = |f: &dyn Fn(&State5) -> f64| {
                let v: Vec<f64> = all.iter().map(f).collect();
                (
                    v.iter().copied().fold(f64::INFINITY, f64::min),
                    v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            let computed = if all.is_empty() {
                format!("no stable PSS at {range} deg")
            } else {
                let (p0, p1) = lo_hi(&|x| x.p);
                let (a0, a1) = lo_hi(&|x| x.alpha / DEG);
                format!(
                    "one stable PSS at alpha > 0 at {ok} of {} seed ailerons ({range} deg); stable PSS there: p {p0:.2} to {p1:.2} rad/s, alpha {a0:.1} to {a1:.1} deg",
                    sel.len()
                )
            };
            Ok((by_fraction(ok, sel.len()), computed, String::new()))
        } else {
            let ok = sel.iter().filter(|c| c.stable_count == 0).count();
            let stable_dest = r.critical.jumps.first().is_some_and(|j| {
                j.destinations
                    .iter()
                    .any(|d| d.1.stability == Stability::Stable)
            });
            let mut v = by_fraction(ok, sel.len());
            if stable_dest && v == Verdict::Agrees {
                v = Verdict::Close;
            }
            Ok((
                v,
                format!(
                    "no stable PSS at {ok} of {} seed ailerons ({range} deg){}",
                    sel.len(),
                    if stable_dest {
                        "; a stable destination just beyond the fold"
                    } else {
                        ""
                    }
                ),
                String::new(),
            ))
        }
    }

    /// Fig. 5: roll reversal on the basic curve.
    fn roll_reversal(&self, from: f64) -> Checked {
        let b = self.basic()?;
        let u = self.until(Until::Fold);
        let pts: Vec<_> = b
            .points
            .iter()
            .filter(|p| p.control_deg > from && p.control_deg < u)
            .collect();
        if pts.is_empty() {
            return Ok((
                Verdict::Disagrees,
                format!("no basic-curve point with {from} < da < {}", deg(u)),
                String::new(),
            ));
        }
        let neg = pts.iter().filter(|p| p.state.p < 0.0).count();
        let last = pts
            .iter()
            .max_by(|a, c| a.control_deg.total_cmp(&c.control_deg))
            .ok_or("no point")?;
        Ok((
            if neg == pts.len() {
                Verdict::Agrees
            } else if 2 * neg > pts.len() {
                Verdict::Close
            } else {
                Verdict::Disagrees
            },
            format!(
                "p < 0 at {neg} of {} basic-curve points with {from} < da < {} deg (p = {:.3} rad/s at da = {})",
                pts.len(),
                deg(u.min(self.end())),
                last.state.p,
                deg(last.control_deg)
            ),
            String::new(),
        ))
    }

    /// Figs. 6 and 9: the run follows the basic solution.
    fn follows(&self, id: &str, p_negative: bool) -> Checked {
        let (_, v) = self.run(id)?;
        let m = v.window_mean;
        if let Some(t) = v.jump_time_s {
            return Ok((
                Verdict::Disagrees,
                format!("jumps at t = {t:.2} s"),
                String::new(),
            ));
        }
        let on = v.outcome == Outcome::NearPss && v.settled_on_starting_branch;
        let sign_ok = !p_negative || m.0 < 0.0;
        let v = if !sign_ok {
            Verdict::Disagrees
        } else if on {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "no jump; {}: p = {:.3} rad/s, alpha = {:.2} deg, beta = {:.2} deg (mean of the last 5 s)",
                if on {
                    "settles on the basic PSS"
                } else {
                    "does not settle on the basic PSS"
                },
                m.0,
                m.1,
                m.2
            ),
            String::new(),
        ))
    }

    /// Text of Fig. 6: every aileron follows the basic solution.
    fn all_follow(&self, id: &str) -> Checked {
        let s = self.scan(id)?;
        let n = s.runs.len();
        let jumped: Vec<f64> = s
            .runs
            .iter()
            .filter(|r| r.jumped)
            .map(|r| r.da_deg)
            .collect();
        let on = s
            .runs
            .iter()
            .filter(|r| {
                !r.jumped && r.outcome == Some(Outcome::NearPss) && r.settled_on_starting_branch
            })
            .count();
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (v, computed) = if !jumped.is_empty() {
            (
                Verdict::Disagrees,
                format!("a jump at da = {} deg", list(&jumped)),
            )
        } else if on == n {
            (
                Verdict::Agrees,
                format!("all {n} runs settle on the basic PSS, no jump"),
            )
        } else {
            (
                Verdict::Close,
                format!("no jump; {on} of {n} runs settle on the basic PSS"),
            )
        };
        Ok((v, computed, String::new()))
    }

    /// Fig. 7: on the basic PSS at 5 s.
    fn on_basic_at(&self, id: &str, t_s: f64, da: f64, within: f64, close: f64) -> Checked {
        let (res, _) = self.run(id)?;
        let b = self.basic()?;
        let s = &res.samples;
        let i = s
            .t_s
            .iter()
            .rposition(|&t| t <= t_s + 1e-9)
            .ok_or("no sample")?;
        if (s.t_s[i] - t_s).abs() > 0.5 {
            return Ok((
                Verdict::Disagrees,
                format!("the run stopped at t = {:.2} s", res.t_stop),
                String::new(),
            ));
        }
        let near = b
            .points
            .iter()
            .min_by(|a, c| {
                (a.control_deg - da)
                    .abs()
                    .total_cmp(&(c.control_deg - da).abs())
            })
            .ok_or("the basic curve is empty")?;
        let u = Controls::from_deg(self.case.de_deg, da, 0.0);
        let x = if (near.control_deg - da).abs() > 1.0 {
            None
        } else {
            crate::pss::solve::newton(
                &self.ac.model,
                &self.mo,
                &u,
                near.state,
                self.po.residual_tol,
            )
            .map(|(x, _)| x)
        };
        let Some(x) = x else {
            return Ok((
                Verdict::Disagrees,
                format!("the basic solution does not reach da = {da} deg"),
                String::new(),
            ));
        };
        let run = (s.p_radps[i], s.alpha_deg[i], s.beta_deg[i]);
        let d = dist(run, pab(&x));
        let v = if d <= within {
            Verdict::Agrees
        } else if d <= close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!(
                "at t = {} s: p = {:.3} rad/s, alpha = {:.2} deg, beta = {:.2} deg; basic PSS at da = {da}: p = {:.3}, alpha = {:.2}, beta = {:.2} (distance {d:.2})",
                s.t_s[i], run.0, run.1, run.2, x.p, x.alpha / DEG, x.beta / DEG
            ),
            String::new(),
        ))
    }

    /// Fig. 7: when the jump happens.
    fn jump_time(&self, id: &str, after: f64, want: f64, tol: f64) -> Checked {
        let (_, v) = self.run(id)?;
        let Some(t) = v.jump_time_s else {
            return Ok((Verdict::Disagrees, "no jump".into(), String::new()));
        };
        let verdict = if t <= after {
            Verdict::Disagrees
        } else if (t - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            verdict,
            format!("jump at t = {t:.2} s (paper: around {want} s)"),
            match v.branch_lost {
                Some(b) => format!(
                    "starting branch lost beyond da = {} deg",
                    deg(b.controls.da_rad / DEG)
                ),
                None => String::new(),
            },
        ))
    }

    /// Figs. 7 and 8: after the jump, near the stable positive-alpha PSS.
    fn lands_near_stable(&self, id: &str, within: f64, close: f64) -> Checked {
        let (_, v) = self.run(id)?;
        let m = v.window_mean;
        let best = v
            .pss
            .states
            .iter()
            .filter(|p| p.stability == Stability::Stable && p.state.alpha > 0.0)
            .map(|p| (p, dist(m, pab(&p.state))))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some(t) = v.jump_time_s else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no jump: mean of the last 5 s p = {:.2} rad/s, alpha = {:.2} deg",
                    m.0, m.1
                ),
                String::new(),
            ));
        };
        let Some((p, d)) = best else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "jump at t = {t:.2} s, but no stable PSS at alpha > 0 at the final controls"
                ),
                String::new(),
            ));
        };
        let verdict = if d <= within {
            Verdict::Agrees
        } else if d <= close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            verdict,
            format!(
                "jump at t = {t:.2} s; mean of the last 5 s (p = {:.2} rad/s, alpha = {:.2} deg, beta = {:.2} deg) is {d:.2} from the stable PSS p = {:.2}, alpha = {:.2}, beta = {:.2}",
                m.0,
                m.1,
                m.2,
                p.state.p,
                p.state.alpha / DEG,
                p.state.beta / DEG
            ),
            format!(
                "{} (rms about the window mean {:.2})",
                v.outcome.label(),
                v.window_rms
            ),
        ))
    }

    /// Fig. 9: jumps with nothing stable to land on.
    fn jumps_no_stable(&self, id: &str) -> Checked {
        let (_, v) = self.run(id)?;
        let stable = v
            .pss
            .states
            .iter()
            .filter(|p| p.stability == Stability::Stable)
            .count();
        let Some(t) = v.jump_time_s else {
            return Ok((Verdict::Disagrees, "no jump".into(), String::new()));
        };
        let verdict = if stable == 0 && v.outcome != Outcome::NearPss {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            verdict,
            format!(
                "jump at t = {t:.2} s; {stable} stable PSS at the final controls; {}",
                v.outcome.label()
            ),
            String::new(),
        ))
    }

    /// Text of Figs. 7 and 9: the aileron from which the runs jump.
    fn threshold(&self, id: &str, want: f64, tol: f64) -> Checked {
        let s = self.scan(id)?;
        let first = s.runs.first().map(|r| r.da_deg);
        let last = s.runs.last().map(|r| r.da_deg);
        let Some(t) = s.threshold_da_deg else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no jump at da = {} deg (the top of the scan, {}-s runs)",
                    last.map_or("?".into(), |x| x.to_string()),
                    s.t_end_s
                ),
                String::new(),
            ));
        };
        let below = s
            .runs
            .iter()
            .filter(|r| r.da_deg < t)
            .map(|r| r.da_deg)
            .reduce(f64::max);
        let verdict = if (t - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        let computed = match below {
            Some(b) => format!(
                "no jump at da = {b} deg, a jump at every scan aileron from {t} deg ({}-s runs)",
                s.t_end_s
            ),
            None => format!(
                "a jump at every scan aileron from {t} deg, the scan's start (the threshold may be lower)"
            ),
        };
        Ok((
            verdict,
            computed,
            format!(
                "scan {}..{} deg; paper {want}",
                first.unwrap_or(f64::NAN),
                last.unwrap_or(f64::NAN)
            ),
        ))
    }

    /// Text of Figs. 7 and 9: varying gravity needs more aileron.
    fn threshold_order(&self, lower: &str, higher: &str) -> Checked {
        let (a, b) = (self.scan(lower)?, self.scan(higher)?);
        let name = |s: &ScanOutcome| match s.threshold_da_deg {
            Some(t) => format!("{t} deg"),
            None => "none on the scan".to_string(),
        };
        let computed = format!("thresholds: {} {}, {} {}", a.id, name(a), b.id, name(b));
        let v = match (a.threshold_da_deg, b.threshold_da_deg) {
            (Some(x), Some(y)) if y > x => Verdict::Agrees,
            (Some(x), Some(y)) if y == x => Verdict::Close,
            (Some(_), None) => Verdict::Close,
            _ => Verdict::Disagrees,
        };
        Ok((v, computed, String::new()))
    }

    /// Text of Fig. 9: the jump is slower with varying gravity.
    fn slower_jump(&self, faster: &str, slower: &str) -> Checked {
        let (a, b) = (self.scan(faster)?, self.scan(slower)?);
        let pairs: Vec<(f64, f64, f64)> = a
            .runs
            .iter()
            .filter_map(|r| {
                let o = b.runs.iter().find(|q| (q.da_deg - r.da_deg).abs() < 1e-9)?;
                Some((r.da_deg, r.jump_time_s?, o.jump_time_s?))
            })
            .collect();
        let ok = pairs.iter().filter(|p| p.2 > p.1).count();
        let ex = pairs
            .iter()
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map(|p| format!(" (da = {}: {:.2} s vs {:.2} s)", p.0, p.2, p.1))
            .unwrap_or_default();
        Ok((
            by_fraction(ok, pairs.len()),
            format!(
                "{} jumps later than {} at {ok} of {} ailerons where both jump{ex}",
                b.id,
                a.id,
                pairs.len()
            ),
            String::new(),
        ))
    }
}

fn probe(j: &crate::branch::Jump) -> f64 {
    j.probe_control_deg
}

fn stability_name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Divergent => "divergent",
        Stability::Oscillatory => "oscillatory",
    }
}
