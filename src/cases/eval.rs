//! Evaluation of a [`Case`] on an aircraft: the sweep (the branch diagram of Figs. 3-5), the
//! time histories (Figs. 6-9) and the threshold scans, then one verdict per statement.

use super::checks::Ctx;
use super::{Case, Check, Verdict};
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
pub(super) fn dist(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    let vo = VerifyOptions::default();
    let d = (
        (a.0 - b.0) / vo.scales.0,
        (a.1 - b.1) / vo.scales.1,
        (a.2 - b.2) / vo.scales.2,
    );
    (d.0 * d.0 + d.1 * d.1 + d.2 * d.2).sqrt()
}

/// (p rad/s, alpha deg, beta deg).
pub(super) fn pab(x: &State5) -> (f64, f64, f64) {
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
            p_radps: fin(d.1.state.p)?,
            alpha_deg: fin(d.1.state.alpha / DEG)?,
            beta_deg: fin(d.1.state.beta / DEG)?,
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
