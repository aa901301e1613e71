//! The paper's three worked cases (Young, Schy & Johnson 1978, "Results and Discussion",
//! Figs. 3-9) as data, and their evaluation on any aircraft ([`evaluate`]).
//!
//! Each [`Case`] holds what the paper did: the elevator of the trim, the aileron sweep of its
//! branch diagram (Figs. 3, 4, 5: aileron 0..30 deg, qr neglected in Eq. (5) as the paper did),
//! the time histories it shows (Figs. 6-9, in the schedule syntax of [`crate::sim::Schedule`],
//! with end time and gravity option), the aileron scans behind its statements about jump
//! thresholds (text of the "Time Histories" section), and its statements, each with a short
//! quote, a figure reference, a machine [`Check`] and its tolerance.
//!
//! [`evaluate`] runs the sweep and the simulations with the public APIs
//! ([`crate::branch::sweep`], [`crate::sim::simulate`], [`crate::sim::verify::verify`]) and
//! gives a verdict per statement: `agrees` (within the stated tolerance), `close` (right
//! qualitatively, outside the tolerance) or `disagrees` (including: could not be computed).
//! On an aircraft other than the paper's most statements disagree; that is an answer, not an
//! error. Method, tolerances and verdict rules: `docs/cases.md`.

mod checks;
mod eval;
mod paper;

pub use eval::{
    curve_counts, evaluate, evaluate_all, run, CaseReport, CaseRun, CasesReport, CountRange,
    CurveCount, CurveMember, NearestPss, PointSummary, ScanOutcome, ScanRunOutcome,
    ScenarioOutcome, ScenarioRun, Settings, StatementResult, SweepSummary, Tally, Triple,
    MAX_STEPS_PER_RUN,
};
pub use paper::{negative_g, one_g, positive_g};

use crate::model::{Controls, Gravity, ModelOptions};
use crate::sim::{Initial, Scenario, Schedule, Theta0};
use crate::{Aircraft, Error, Result};
use serde::Serialize;

/// Verdict on one statement of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Met within the stated tolerance.
    Agrees,
    /// Right qualitatively, outside the tolerance.
    Close,
    /// Not met (or could not be computed; the detail says which).
    Disagrees,
}

impl Verdict {
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Close => "close",
            Verdict::Disagrees => "disagrees",
        }
    }
}

/// Upper end of an aileron range in a check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Until {
    /// A fixed aileron, degrees (exclusive).
    Deg(f64),
    /// The fold where the basic solution ends (exclusive); the sweep's end if there is none.
    Fold,
    /// The end of the sweep (inclusive).
    End,
}

/// "`count` PSS at every seed aileron in [from, to)".
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CountSpan {
    pub from_da_deg: f64,
    pub to: Until,
    pub count: usize,
}

/// The machine check of a statement. Sweep checks count PSS on the traced curves
/// ([`curve_counts`]); distances in state space are normalised as in
/// [`crate::sim::verify`]: p / 1 rad/s, alpha / 10 deg, beta / 10 deg.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Check {
    /// The basic solution at da = 0 is a stable symmetric trim (p = 0) at `alpha_deg`.
    /// Close: stable trim at another alpha.
    Trim { alpha_deg: f64, tol_deg: f64 },
    /// PSS counts on the traced curves. Agrees: every seed aileron of every span; close: at
    /// least half of them.
    Counts { spans: Vec<CountSpan> },
    /// Exactly one stable PSS, the basic, at every seed aileron below `until - tol_deg`, and
    /// no other curve stable there. Close: the same below `until - close_deg`.
    OnlyBasicStable {
        until: Until,
        tol_deg: f64,
        close_deg: f64,
    },
    /// No jump: the basic solution covers the whole sweep and is stable everywhere. Close: no
    /// fold of the basic, but unstable somewhere or ending otherwise.
    BasicPersists,
    /// The closest approach of the basic solution to any other curve exceeds `min_distance`
    /// (close: `close_distance`).
    FarApart {
        min_distance: f64,
        close_distance: f64,
    },
    /// The basic solution ends (the jump) within `tol_deg` of `da_deg`. Close: it ends elsewhere.
    Fold { da_deg: f64, tol_deg: f64 },
    /// A stable destination of the jump at positive alpha with |p| above the basic's at the
    /// fold (the paper's curve 4). Close: a destination of another kind.
    StableDestination,
    /// Exactly one stable PSS, at positive alpha, at every seed aileron beyond the fold. Close:
    /// at least half of them.
    OneStableBeyondFold,
    /// No stable PSS at any seed aileron beyond the fold, none among the jump's destinations.
    /// Close: at least half of them.
    NoStableBeyondFold,
    /// p < 0 on the basic curve for `from_da_deg` < da < fold (or the sweep's end). Close: at
    /// more than half of those points.
    RollReversal { from_da_deg: f64 },
    /// The run settles near the PSS of the starting (basic) branch with no jump (and with
    /// `p_negative`, a negative mean roll rate). Close: no jump, but not settled on it.
    Follows {
        scenario: &'static str,
        p_negative: bool,
    },
    /// Every run of a scan follows the basic branch (as `Follows`). Close: no jump anywhere.
    AllFollow { scan: &'static str },
    /// At `t_s` the run is within `within` of the basic PSS at aileron `da_deg` (close:
    /// `close_within`).
    OnBasicAt {
        scenario: &'static str,
        t_s: f64,
        da_deg: f64,
        within: f64,
        close_within: f64,
    },
    /// The run jumps after `after_s`, at `t_s` +- `tol_s`. Close: a jump after `after_s`.
    JumpTime {
        scenario: &'static str,
        after_s: f64,
        t_s: f64,
        tol_s: f64,
    },
    /// The run jumps and its final window is within `within` of a stable PSS at positive alpha
    /// (close: `close_within`, or a stable PSS at alpha <= 0).
    LandsNearStable {
        scenario: &'static str,
        within: f64,
        close_within: f64,
    },
    /// The run jumps, no stable PSS exists at the final controls and the run does not settle.
    /// Close: it jumps, but settles or a stable PSS exists.
    JumpsNoStable { scenario: &'static str },
    /// The scan's jump threshold (the smallest aileron from which every run of the scan jumps)
    /// is within `tol_deg` of `da_deg`. Close: there is a threshold elsewhere on the scan.
    Threshold {
        scan: &'static str,
        da_deg: f64,
        tol_deg: f64,
    },
    /// The threshold of `higher` exceeds that of `lower`. Close: equal, or `higher` has no
    /// threshold on its scan while `lower` has.
    ThresholdOrder {
        lower: &'static str,
        higher: &'static str,
    },
    /// At every aileron where both scans jump, `slower` jumps later than `faster`. Close: at
    /// least half of them.
    SlowerJump {
        faster: &'static str,
        slower: &'static str,
    },
}

/// One statement of the paper with its machine check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Statement {
    /// Unique within its case.
    pub id: &'static str,
    /// e.g. "Fig. 4", "text, Fig. 7".
    pub figure: &'static str,
    /// A short quote (OCR errors of the source mended).
    pub paper: &'static str,
    pub check: Check,
    /// The tolerance in words.
    pub tolerance: &'static str,
}

/// The branch diagram's settings (Figs. 3-5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CaseSweep {
    pub da_from_deg: f64,
    pub da_to_deg: f64,
    pub da_step_deg: f64,
    /// The paper's search range; intersected with the aircraft's.
    pub alpha_range_deg: (f64, f64),
    /// The qr product of Eq. (5); the paper neglected it.
    pub qr_term: bool,
    /// theta0 of the PSS g/V term (the reconstruction's analysis setting).
    pub theta0_deg: f64,
}

/// A time history the paper shows (Figs. 6-9). Every run starts at the level-flight
/// symmetric trim (theta0 = alpha0) of the case's elevator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CaseScenario {
    pub id: &'static str,
    pub figure: u32,
    pub title: &'static str,
    /// In the syntax of [`Schedule::parse`].
    pub schedule: &'static str,
    pub t_end_s: f64,
    pub gravity: Gravity,
}

/// Steady aileron steps at `da_deg` from trim, one run each: the runs behind the paper's
/// statements of jump thresholds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThresholdScan {
    pub id: &'static str,
    pub title: &'static str,
    pub da_deg: Vec<f64>,
    pub t_end_s: f64,
    pub gravity: Gravity,
}

/// One of the paper's three cases.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// "one-g", "negative-g", "positive-g".
    pub id: &'static str,
    pub title: &'static str,
    pub figures: Vec<u32>,
    pub de_deg: f64,
    /// The paper's trim alpha (captions of Figs. 6, 7, 9).
    pub paper_trim_alpha_deg: f64,
    /// The paper's load factor of the manoeuvre.
    pub paper_load_factor_g: f64,
    pub sweep: CaseSweep,
    pub scenarios: Vec<CaseScenario>,
    pub scans: Vec<ThresholdScan>,
    pub statements: Vec<Statement>,
}

/// Ids of the three cases, in the paper's order.
pub const CASE_IDS: [&str; 3] = ["one-g", "negative-g", "positive-g"];

/// How a statement relates to the fitting of the default aircraft (the
/// reconstructed paper fighter, `data/paper_fighter/README.md`): a reader
/// sees which agreements are out-of-sample evidence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FitRole {
    /// True by construction: the longitudinal tables were solved for the three trims.
    Constructed,
    /// A term of the objective version 2 was fitted to (`examples/fit_paper_fighter.rs`,
    /// with jumpcalc's own sweep).
    FitTarget,
    /// Among the targets version 1, the starting point of version 2, was tuned to
    /// (another solver); not in version 2's objective.
    Version1Target,
    /// Used by neither fit: out-of-sample evidence.
    OutOfSample,
}

impl FitRole {
    /// Short label for tables.
    pub fn label(self) -> &'static str {
        match self {
            FitRole::Constructed => "built",
            FitRole::FitTarget => "fit",
            FitRole::Version1Target => "fit v1",
            FitRole::OutOfSample => "-",
        }
    }
}

/// The role of statement `statement_id` of case `case_id` in the fitting of
/// the default aircraft (see [`FitRole`]; the objective terms are listed in
/// `examples/fit_paper_fighter.rs`, the version-1 targets in the data README).
pub fn fit_role(case_id: &str, statement_id: &str) -> FitRole {
    match (case_id, statement_id) {
        (_, "trim") => FitRole::Constructed,
        ("one-g", "five-pss" | "only-basic-stable" | "no-jump")
        | (
            "negative-g",
            "counts" | "only-basic-stable" | "fold" | "destination" | "one-stable-beyond",
        )
        | ("positive-g", "roll-reversal" | "fold" | "nothing-stable-beyond") => FitRole::FitTarget,
        ("one-g", "far-apart")
        | ("negative-g", "threshold-constant" | "threshold-varying" | "threshold-order") => {
            FitRole::Version1Target
        }
        _ => FitRole::OutOfSample,
    }
}

/// The three cases, in the paper's order.
pub fn all() -> Vec<Case> {
    vec![one_g(), negative_g(), positive_g()]
}

/// The case with this id ("one-g", "negative-g", "positive-g").
pub fn by_id(id: &str) -> Result<Case> {
    all().into_iter().find(|c| c.id == id).ok_or_else(|| {
        Error::option(
            "case",
            format!("unknown case `{id}` (use {})", CASE_IDS.join(", ")),
        )
    })
}

impl CaseScenario {
    /// The run as a [`Scenario`]: from the level-flight trim at `de_deg`.
    pub fn to_scenario(&self, de_deg: f64) -> Result<Scenario> {
        Ok(Scenario {
            base: Controls::from_deg(de_deg, 0.0, 0.0),
            schedule: Schedule::parse(self.schedule)?,
            initial: Initial::Trim(Theta0::Level),
        })
    }

    /// Model options of the run: the aircraft's, with this run's gravity.
    pub fn model_options(&self, ac: &Aircraft) -> ModelOptions {
        ModelOptions {
            gravity: self.gravity,
            ..ac.defaults
        }
    }
}
