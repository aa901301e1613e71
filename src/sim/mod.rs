//! Time histories of the paper's Appendix equations (A1)-(A7), to verify
//! PSS predictions (issue "time histories"; docs/simulate.md).
//!
//! - [`dopri`]: adaptive Dormand-Prince 5(4) with dense output.
//! - [`schedule`]: control steps and ramps.
//! - [`verify`]: which PSS a run settles near, and when it jumps.
//!
//! [`simulate`] integrates from an initial state ([`Initial`]) under a
//! schedule. Integration restarts exactly at every schedule time and ramp
//! end (the right-hand side is smooth inside each segment). It never panics
//! and stops with a [`SimStatus`] on events (angle limits, leaving the tables,
//! non-finite state, step-size underflow, step limit); only invalid options
//! are errors.

pub mod dopri;
pub mod periodic;
pub mod schedule;
pub mod verify;

pub use dopri::{DopriOptions, DopriStatus, Stats, StepControl};
pub use schedule::Schedule;

use crate::model::equations::{rates7_from, State7};
use crate::model::{CoeffSource, Controls, FastCoeffs, Gravity, Model, ModelOptions, State5, DEG};
use crate::pss::{find_all, PssOptions};
use crate::{Aircraft, Error, Result};
use dopri::Dopri5;
use serde::Serialize;

/// Most output samples of one run.
pub const MAX_SAMPLES: usize = 2_000_000;

/// Pitch attitude at the start (and frozen in the constant-gravity terms).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Theta0 {
    /// theta0 = alpha0 of the trim: level flight path (gamma = 0). The trim is
    /// re-solved with this theta0 in its g/V term until both agree.
    Level,
    /// Given, degrees.
    Deg(f64),
}

/// Where a run starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Initial {
    /// The symmetric trim (p = r = beta = 0) at da = dr = 0 and the base
    /// elevator, phi = 0, theta = theta0 (see [`trim`]).
    Trim(Theta0),
    /// A given PSS state (r, q, alpha, beta, p), phi = 0, theta = theta0 deg.
    Pss { state: State5, theta0_deg: f64 },
    /// Explicit (r, q, alpha, beta, p, phi, theta), rad and rad/s; the
    /// constant-gravity theta is `ModelOptions::theta0_deg`.
    State(State7),
}

/// Default largest step of a simulation, s. Near an equilibrium the error
/// estimate is tiny and an unlimited step grows until h |lambda| reaches the
/// edge of DOPRI5's stability region (about 3.3): the step size then
/// oscillates and the state wanders at the tolerance level (measured: 3e-9
/// rad/s in q over 30 s at the paper fighter's 1-g trim, steps near 1.2 s,
/// short-period |lambda| about 3). 0.25 s keeps h |lambda| below 3.3 for modes
/// up to 13 1/s, so trims stay trims to round-off (4e-15), and costs nothing
/// during manoeuvres, where the accuracy already limits steps to about 0.1 s.
pub const DEFAULT_H_MAX: f64 = 0.25;

/// Options of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions {
    /// End time, s (default 30).
    pub t_end: f64,
    /// Sample interval, s (default 0.05).
    pub dt: f64,
    /// Also record every accepted integrator step (default false).
    pub raw: bool,
    /// Integrator options; the default is `DopriOptions::default()` with
    /// `h_max = DEFAULT_H_MAX`.
    pub integrator: DopriOptions,
    /// Stop when |alpha| exceeds this, degrees (default 90: the model's
    /// small-beta, constant-speed assumptions are long gone by then).
    pub alpha_limit_deg: f64,
    /// Stop when |beta| exceeds this, degrees (default 60; sin beta = beta is
    /// off by 17 % there).
    pub beta_limit_deg: f64,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            t_end: 30.0,
            dt: 0.05,
            raw: false,
            integrator: DopriOptions {
                h_max: DEFAULT_H_MAX,
                ..DopriOptions::default()
            },
            alpha_limit_deg: 90.0,
            beta_limit_deg: 60.0,
        }
    }
}

impl SimOptions {
    pub fn validate(&self) -> Result<()> {
        if !(self.t_end.is_finite() && self.t_end > 0.0) {
            return Err(Error::option(
                "t_end",
                format!("{}: must be positive and finite", self.t_end),
            ));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(Error::option(
                "dt",
                format!("{}: must be positive and finite", self.dt),
            ));
        }
        let n = (self.t_end / self.dt).ceil() + 2.0;
        if n > MAX_SAMPLES as f64 {
            return Err(Error::LimitExceeded {
                what: "samples (t_end / dt)",
                limit: MAX_SAMPLES,
                requested: n.min(usize::MAX as f64) as usize,
            });
        }
        for (name, v) in [
            ("alpha_limit_deg", self.alpha_limit_deg),
            ("beta_limit_deg", self.beta_limit_deg),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::option(
                    name,
                    format!("{v}: must be positive and finite"),
                ));
            }
        }
        self.integrator.validate()
    }
}

/// Why a run ended. Stable snake_case names (`SimStatus::name`, JSON).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SimStatus {
    /// Reached t_end.
    Finished,
    /// |alpha| exceeded `alpha_limit_deg`.
    AlphaLimit,
    /// |beta| exceeded `beta_limit_deg`.
    BetaLimit,
    /// Alpha left the tables of an aircraft with `extrapolation: "error"`.
    AlphaOutsideTable,
    /// A state or rate became NaN or infinite.
    NonFiniteState,
    /// The step size fell below h_min.
    StepSizeUnderflow,
    /// The integrator's step limit was reached.
    MaxSteps,
}

impl SimStatus {
    pub fn name(self) -> &'static str {
        match self {
            SimStatus::Finished => "finished",
            SimStatus::AlphaLimit => "alpha_limit",
            SimStatus::BetaLimit => "beta_limit",
            SimStatus::AlphaOutsideTable => "alpha_outside_table",
            SimStatus::NonFiniteState => "non_finite_state",
            SimStatus::StepSizeUnderflow => "step_size_underflow",
            SimStatus::MaxSteps => "max_steps",
        }
    }
}

/// Sampled time history, one column per quantity (user units). Column names
/// are the CSV / JSON names.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Samples {
    pub t_s: Vec<f64>,
    pub p_radps: Vec<f64>,
    pub q_radps: Vec<f64>,
    pub r_radps: Vec<f64>,
    pub alpha_deg: Vec<f64>,
    pub beta_deg: Vec<f64>,
    pub phi_deg: Vec<f64>,
    pub theta_deg: Vec<f64>,
    pub da_deg: Vec<f64>,
    pub de_deg: Vec<f64>,
    pub dr_deg: Vec<f64>,
    /// Aerodynamic normal load factor (see [`load_factor`]).
    pub nz_g: Vec<f64>,
}

/// CSV header, in column order.
pub const CSV_COLUMNS: &str =
    "t_s,p_radps,q_radps,r_radps,alpha_deg,beta_deg,phi_deg,theta_deg,da_deg,de_deg,dr_deg,nz_g";

impl Samples {
    pub fn len(&self) -> usize {
        self.t_s.len()
    }
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }
    fn push(&mut self, src: &CoeffSource, t: f64, x: &State7, u: &Controls) {
        self.t_s.push(t);
        self.p_radps.push(x[4]);
        self.q_radps.push(x[1]);
        self.r_radps.push(x[0]);
        self.alpha_deg.push(x[2] / DEG);
        self.beta_deg.push(x[3] / DEG);
        self.phi_deg.push(x[5] / DEG);
        self.theta_deg.push(x[6] / DEG);
        self.da_deg.push(u.da_rad / DEG);
        self.de_deg.push(u.de_rad / DEG);
        self.dr_deg.push(u.dr_rad / DEG);
        self.nz_g.push(load_factor_from(src, x[2], u));
    }
    /// (p, alpha, beta) of sample i in rad/s and rad.
    pub fn pab(&self, i: usize) -> (f64, f64, f64) {
        (
            self.p_radps[i],
            self.alpha_deg[i] * DEG,
            self.beta_deg[i] * DEG,
        )
    }
    /// Rows as CSV (header first).
    pub fn to_csv(&self) -> String {
        let mut s = String::with_capacity(self.len() * 120 + 100);
        s.push_str(CSV_COLUMNS);
        s.push('\n');
        for i in 0..self.len() {
            let row = [
                self.t_s[i],
                self.p_radps[i],
                self.q_radps[i],
                self.r_radps[i],
                self.alpha_deg[i],
                self.beta_deg[i],
                self.phi_deg[i],
                self.theta_deg[i],
                self.da_deg[i],
                self.de_deg[i],
                self.dr_deg[i],
                self.nz_g[i],
            ];
            let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
            s.push_str(&cells.join(","));
            s.push('\n');
        }
        s
    }
}

/// Aerodynamic normal load factor, g units, positive for lift "up" (out of
/// the pilot's seat): nz = -(Z(alpha) + Zde de) / (g/V), where Z = qbar S CZ /
/// (m V) is the normal-force term of (A3). It equals -qbar S CZ_total / W.
/// NaN when g/V = 0.
pub fn load_factor(model: &Model, alpha: f64, u: &Controls) -> f64 {
    load_factor_from(&CoeffSource::plain(model), alpha, u)
}

/// [`load_factor`] with the coefficients from `src` (the same numbers; a
/// time history's samples take them from its precomputed pieces).
fn load_factor_from(src: &CoeffSource, alpha: f64, u: &Controls) -> f64 {
    let model = src.model;
    if model.g_over_v == 0.0 {
        return f64::NAN;
    }
    let c = src.coeffs(alpha);
    -(c.z0 + c.z_de * u.de_rad) / model.g_over_v
}

/// The symmetric trim used as the default start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim {
    pub state: State5,
    /// Pitch attitude used (deg): alpha0 for [`Theta0::Level`].
    pub theta0_deg: f64,
    /// Stability of the trim as a PSS.
    pub stable: bool,
    /// Number of symmetric trims found at this elevator.
    pub candidates: usize,
}

/// The symmetric trim at da = dr = 0 and elevator `de_rad`: the p = 0 PSS of
/// `crate::pss::find_all`. If there are several, the stable one nearest
/// alpha = 0 (if none is stable, the one nearest alpha = 0). With
/// [`Theta0::Level`] the trim is re-solved (Newton on the PSS equations) with
/// theta0 = alpha0 in the g/V term until alpha0 stops changing (at most 20
/// times). Err when no symmetric trim exists in the alpha range.
pub fn trim(
    model: &Model,
    mo: &ModelOptions,
    de_rad: f64,
    po: &PssOptions,
    theta0: Theta0,
) -> Result<Trim> {
    let u = Controls {
        de_rad,
        da_rad: 0.0,
        dr_rad: 0.0,
    };
    let mut mo1 = *mo;
    if let Theta0::Deg(t) = theta0 {
        mo1.theta0_deg = t;
    }
    let set = find_all(model, &mo1, &u, po)?;
    let sym = |x: &State5| x.p.abs() < 1e-9 && x.r.abs() < 1e-9 && x.beta.abs() < 1e-9;
    let trims: Vec<_> = set.states.iter().filter(|s| sym(&s.state)).collect();
    let best = trims
        .iter()
        .filter(|s| s.stability == crate::pss::Stability::Stable)
        .min_by(|a, b| a.state.alpha.abs().total_cmp(&b.state.alpha.abs()))
        .or_else(|| {
            trims
                .iter()
                .min_by(|a, b| a.state.alpha.abs().total_cmp(&b.state.alpha.abs()))
        })
        .ok_or_else(|| {
            Error::invalid(
                "de",
                Some(de_rad / DEG),
                format!(
                    "no symmetric trim (p = 0 PSS at da = dr = 0) in alpha {:.2}..{:.2} deg",
                    po.alpha_range_deg.0, po.alpha_range_deg.1
                ),
            )
        })?;
    let mut x = best.state;
    let stable = best.stability == crate::pss::Stability::Stable;
    let mut th = mo1.theta0_deg;
    if theta0 == Theta0::Level {
        for _ in 0..20 {
            th = x.alpha / DEG;
            let m2 = ModelOptions {
                theta0_deg: th,
                ..mo1
            };
            let Some((xn, _)) = crate::pss::solve::newton(model, &m2, &u, x, po.residual_tol)
            else {
                return Err(Error::NoConvergence {
                    what: "level-flight trim (theta0 = alpha0)",
                    iterations: 20,
                    residual: f64::NAN,
                    alpha_deg: Some(x.alpha / DEG),
                });
            };
            let done = (xn.alpha - x.alpha).abs() < 1e-14;
            x = State5 {
                p: 0.0,
                r: 0.0,
                beta: 0.0,
                ..xn
            };
            if done {
                th = x.alpha / DEG;
                break;
            }
        }
    }
    Ok(Trim {
        state: x,
        theta0_deg: th,
        stable,
        candidates: trims.len(),
    })
}

/// A complete run description.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Controls before the first schedule entry (the elevator of the trim; da, dr normally 0).
    pub base: Controls,
    pub schedule: Schedule,
    pub initial: Initial,
}

/// A finished (or stopped) run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimResult {
    pub samples: Samples,
    /// Every accepted step, with `SimOptions::raw`.
    pub raw: Option<Samples>,
    pub status: SimStatus,
    /// Time reached (t_end, or the event time).
    pub t_stop: f64,
    pub stats: Stats,
    /// Initial state (r, q, alpha, beta, p, phi, theta).
    pub initial: State7,
    /// The model options used (theta0_deg set from the trim).
    pub model_options: ModelOptions,
    pub trim: Option<Trim>,
    /// The schedule breakpoints inside the run (integration restarts).
    pub restarts: Vec<f64>,
    /// Controls before the schedule starts (`Scenario::base`): the initial
    /// state is a PSS (the trim) of these.
    pub base_controls: Controls,
}

/// Resolve the initial state and the model options of a scenario.
pub fn initial_state(
    ac: &Aircraft,
    mo: &ModelOptions,
    sc: &Scenario,
    po: &PssOptions,
) -> Result<(State7, ModelOptions, Option<Trim>)> {
    let mut mo = *mo;
    match sc.initial {
        Initial::Trim(th) => {
            let t = trim(&ac.model, &mo, sc.base.de_rad, po, th)?;
            mo.theta0_deg = t.theta0_deg;
            let x = t.state;
            Ok((
                [x.r, x.q, x.alpha, x.beta, x.p, 0.0, t.theta0_deg * DEG],
                mo,
                Some(t),
            ))
        }
        Initial::Pss {
            state: x,
            theta0_deg,
        } => {
            if !theta0_deg.is_finite() {
                return Err(Error::option("theta0", "must be finite"));
            }
            mo.theta0_deg = theta0_deg;
            Ok((
                [x.r, x.q, x.alpha, x.beta, x.p, 0.0, theta0_deg * DEG],
                mo,
                None,
            ))
        }
        Initial::State(x) => Ok((x, mo, None)),
    }
}

/// Run a scenario. Errors only for invalid input (options, no trim, a
/// non-finite initial state); events end the run with a status.
pub fn simulate(
    ac: &Aircraft,
    mo: &ModelOptions,
    sc: &Scenario,
    po: &PssOptions,
    so: &SimOptions,
) -> Result<SimResult> {
    so.validate()?;
    let (y0, mo, trim) = initial_state(ac, mo, sc, po)?;
    if y0.iter().any(|v| !v.is_finite()) {
        return Err(Error::option("initial state", "must be finite"));
    }
    if !mo.theta0_deg.is_finite() {
        return Err(Error::option("theta0", "must be finite"));
    }
    run_from(ac, &mo, sc, so, y0, trim)
}

fn run_from(
    ac: &Aircraft,
    mo: &ModelOptions,
    sc: &Scenario,
    so: &SimOptions,
    y0: State7,
    trim: Option<Trim>,
) -> Result<SimResult> {
    let model = &ac.model;
    // the right-hand side evaluates every coefficient curve: once, fast
    let fast = FastCoeffs::new(model);
    let src = CoeffSource::new(model, &fast);
    let sched = &sc.schedule;
    let base = sc.base;
    let t_end = so.t_end;
    let (bps, restarts) = segment_ends(sched, t_end);
    let limits = StopLimits::new(ac, so);
    let mut rec = Recorder::new(&src, sched, base, so, &y0);
    let result = |rec: Recorder, status, t_stop, stats| SimResult {
        samples: rec.samples,
        raw: rec.raw,
        status,
        t_stop,
        stats,
        initial: y0,
        model_options: *mo,
        trim,
        restarts,
        base_controls: base,
    };
    let ev0 = limits.event(&y0);
    if ev0.0 > 0.0 {
        return Ok(result(rec, ev0.1, 0.0, Stats::default()));
    }

    let mut status = SimStatus::Finished;
    let mut t_stop = 0.0;
    let mut seg_start = 0.0;
    let mut stepper: Option<Dopri5<7>> = None;
    let mut y = y0;
    let mut stats = Stats::default();
    'segments: for &seg_end in &bps {
        // the schedule's pieces for this segment, resolved once (not per evaluation)
        let seg = sched.segment(&base, seg_start);
        let mut f = |t: f64, x: &State7| rates7_from(&src, mo, x, &seg.at(t));
        let st = match start_segment(&mut stepper, &mut f, seg_start, y, so) {
            Ok(st) => st,
            Err((why, st_stats)) => {
                status = why;
                if let Some(s) = st_stats {
                    stats = s;
                }
                break 'segments;
            }
        };
        let mut guard = 0usize;
        while st.t() < seg_end {
            guard += 1;
            if guard > so.integrator.max_steps.saturating_add(10) {
                status = SimStatus::MaxSteps;
                break 'segments;
            }
            let t_old = st.t();
            let tn = match st.step(&mut f, seg_end) {
                Ok(tn) => tn,
                Err(e) => {
                    status = map_status(e);
                    stats = st.stats();
                    t_stop = t_old;
                    break 'segments;
                }
            };
            let yn = *st.y();
            // event inside this step: bisect on the dense output
            let (g, why) = limits.event(&yn);
            let (t_last, y_last) = if g > 0.0 {
                let b = limits.bisect(st, t_old, tn);
                status = why;
                (b, st.dense(b))
            } else {
                (tn, yn)
            };
            rec.record_step(st, t_last, &y_last);
            y = y_last;
            t_stop = t_last;
            if status != SimStatus::Finished {
                // final state sample at the event time
                rec.push_final(t_last, &y_last);
                stats = st.stats();
                break 'segments;
            }
        }
        stats = st.stats();
        seg_start = seg_end;
    }
    if status == SimStatus::Finished {
        rec.push_final(t_end, &y);
    }
    Ok(result(rec, status, t_stop, stats))
}

/// The ends of the integration segments (the schedule's breakpoints inside
/// (0, t_end), then t_end) and the restart times (every end but the last).
fn segment_ends(sched: &Schedule, t_end: f64) -> (Vec<f64>, Vec<f64>) {
    let mut bps: Vec<f64> = sched
        .breakpoints()
        .into_iter()
        .filter(|&t| t > 0.0 && t < t_end)
        .collect();
    bps.push(t_end);
    let restarts = bps[..bps.len() - 1].to_vec();
    (bps, restarts)
}

/// Start (first segment) or restart (later ones) the integrator at
/// `(t0, y)`. On failure: the stop status, and the integrator's statistics
/// when it already existed.
fn start_segment<'s, F>(
    stepper: &'s mut Option<Dopri5<7>>,
    f: &mut F,
    t0: f64,
    y: State7,
    so: &SimOptions,
) -> std::result::Result<&'s mut Dopri5<7>, (SimStatus, Option<Stats>)>
where
    F: FnMut(f64, &State7) -> State7,
{
    match stepper {
        None => match Dopri5::new(f, t0, y, so.integrator) {
            Ok(s) => Ok(stepper.insert(s)),
            Err(e) => Err((map_status(e), None)),
        },
        Some(s) => match s.restart(f, t0, y, None) {
            Ok(()) => Ok(s),
            Err(e) => Err((map_status(e), Some(s.stats()))),
        },
    }
}

/// The limits that stop a run, in radians.
struct StopLimits {
    alpha: f64,
    beta: f64,
    /// The aircraft's table range of alpha, when it has one.
    table: Option<(f64, f64)>,
}

impl StopLimits {
    fn new(ac: &Aircraft, so: &SimOptions) -> Self {
        StopLimits {
            alpha: so.alpha_limit_deg * DEG,
            beta: so.beta_limit_deg * DEG,
            table: ac.table_limits_deg.map(|(a, b)| (a * DEG, b * DEG)),
        }
    }

    /// Event function: positive means "stop". Returns (value, status) of the worst.
    fn event(&self, y: &State7) -> (f64, SimStatus) {
        let mut worst = (y[2].abs() - self.alpha, SimStatus::AlphaLimit);
        let b = (y[3].abs() - self.beta, SimStatus::BetaLimit);
        if b.0 > worst.0 {
            worst = b;
        }
        if let Some((lo, hi)) = self.table {
            let v = (lo - y[2]).max(y[2] - hi);
            if v > worst.0 {
                worst = (v, SimStatus::AlphaOutsideTable);
            }
        }
        worst
    }

    /// The event time inside the step `(t_old, tn]` (whose end is past a
    /// limit): 60 bisections on the dense output; the end of the final
    /// bracket, where the event has fired.
    fn bisect(&self, st: &Dopri5<7>, t_old: f64, tn: f64) -> f64 {
        let (mut a, mut b) = (t_old, tn);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if self.event(&st.dense(m)).0 > 0.0 {
                b = m;
            } else {
                a = m;
            }
        }
        b
    }
}

/// The sampled output of a run: the fixed-`dt` grid, and with
/// `SimOptions::raw` every accepted step.
struct Recorder<'a> {
    src: &'a CoeffSource<'a>,
    sched: &'a Schedule,
    base: Controls,
    dt: f64,
    /// Index of the next grid sample.
    k: u64,
    samples: Samples,
    raw: Option<Samples>,
}

impl<'a> Recorder<'a> {
    /// Starts with the initial state at t = 0.
    fn new(
        src: &'a CoeffSource<'a>,
        sched: &'a Schedule,
        base: Controls,
        so: &SimOptions,
        y0: &State7,
    ) -> Self {
        let mut rec = Recorder {
            src,
            sched,
            base,
            dt: so.dt,
            k: 1,
            samples: Samples::default(),
            raw: if so.raw {
                Some(Samples::default())
            } else {
                None
            },
        };
        let u0 = sched.at(&base, 0.0);
        rec.samples.push(src, 0.0, y0, &u0);
        if let Some(r) = rec.raw.as_mut() {
            r.push(src, 0.0, y0, &u0);
        }
        rec
    }

    /// After a step ending at `(t_last, y_last)`: the grid samples in
    /// `(t_old, t_last]` from the dense output (a grid time within 1e-9
    /// relative of `t_last` snaps to it), and the raw step end.
    fn record_step(&mut self, st: &Dopri5<7>, t_last: f64, y_last: &State7) {
        loop {
            let tk = self.k as f64 * self.dt;
            let snap = (tk - t_last).abs() <= 1e-9 * (1.0 + t_last.abs());
            if !(tk < t_last || snap) {
                break;
            }
            let (tt, yy) = if snap {
                (t_last, *y_last)
            } else {
                (tk, st.dense(tk))
            };
            let u = self.sched.at(&self.base, tt);
            self.samples.push(self.src, tt, &yy, &u);
            self.k += 1;
        }
        if let Some(r) = self.raw.as_mut() {
            r.push(self.src, t_last, y_last, &self.sched.at(&self.base, t_last));
        }
    }

    /// A last grid sample at `t` unless the grid already reached it.
    fn push_final(&mut self, t: f64, y: &State7) {
        if self.samples.t_s.last().is_some_and(|&l| l < t) {
            let u = self.sched.at(&self.base, t);
            self.samples.push(self.src, t, y, &u);
        }
    }
}

fn map_status(e: DopriStatus) -> SimStatus {
    match e {
        DopriStatus::Finished => SimStatus::Finished,
        DopriStatus::StepSizeUnderflow => SimStatus::StepSizeUnderflow,
        DopriStatus::MaxSteps => SimStatus::MaxSteps,
        DopriStatus::NonFinite => SimStatus::NonFiniteState,
    }
}

/// Gravity names for messages.
pub fn gravity_name(g: Gravity) -> &'static str {
    match g {
        Gravity::Varying => "varying",
        Gravity::Constant => "constant",
        Gravity::None => "none",
    }
}
