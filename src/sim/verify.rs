//! Prediction versus simulation: which PSS a run settles near, and when (if
//! ever) it jumps off the branch it started on.
//!
//! Distances are taken in normalised (p, alpha, beta): p / 1 rad/s,
//! alpha / 10 deg, beta / 10 deg (options), Euclidean.
//!
//! **Settling.** The window is the last `window_s` seconds of the run (at
//! most half of it). The run has settled when the RMS distance of the window's
//! samples from their mean is at most `settle_rms`; it then settled near the
//! PSS of the final controls (all of them, `crate::pss::find_all`) nearest to
//! the mean if that is within `near`, else near none. An unsettled window is
//! "diverging" when the run stopped on an event or the RMS of the window's
//! second half exceeds 1.5 times that of its first half, else "oscillating".
//!
//! **Jump.** The starting branch is followed in control space by natural
//! continuation: along the sampled controls, in increments of at most
//! `continuation_step_deg` (any control), Newton on the PSS equations from the
//! previous branch point (`crate::pss::solve::newton`), accepting a point only
//! if it lies within `continuation_max_move` of the previous one, halving the
//! increment on failure (down to 1/4096 of the largest); when no increment works the branch is lost
//! (a fold: `branch_lost`). The branch points visited up to each sample form a
//! polyline in (p, alpha, beta); the jump time is the first sample whose
//! distance from that polyline exceeds `jump_distance`. Measuring from the
//! whole polyline (not just the current branch point) means the ordinary
//! transient after a control step, which runs from the old branch point to
//! the new one roughly along the branch, is not mistaken for a jump.
//!
//! **Periodic end state.** When the run finished without settling near a
//! stable PSS, [`super::periodic::check`] looks for periodic motion over its
//! second half and computes the limit cycle at the final controls by shooting
//! from the simulated end state (`cycle`): "settles on a limit cycle: period
//! T s (simulated T' s), amplitudes ..., agree / disagree, stable / unstable".

use super::SimResult;
use crate::model::{Controls, ModelOptions, State5, DEG};
use crate::pss::{find_all, Pss, PssOptions, PssSet};
use crate::{Aircraft, Result};
use serde::Serialize;

/// Options of the verification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerifyOptions {
    /// Normalisation of (p, alpha, beta): rad/s, deg, deg. Default (1, 10, 10).
    pub scales: (f64, f64, f64),
    /// Length of the final window, s. Default 5 (at most half the run).
    pub window_s: f64,
    /// Settled when the window's RMS distance from its mean is at most this. Default 0.1.
    pub settle_rms: f64,
    /// The window mean is "near" a PSS within this distance. Default 0.3.
    pub near: f64,
    /// Jump when the state is farther than this from the starting branch. Default
    /// 0.75: the ordinary transient after the paper fighter's largest 1-g step
    /// (da = 0 -> 30 deg) stays within 0.46 of its branch, while a jump moves by 1.5 or more.
    pub jump_distance: f64,
    /// Largest control increment of the branch continuation, deg. Default 0.25.
    pub continuation_step_deg: f64,
    /// Largest move between consecutive branch points. Default 0.3.
    pub continuation_max_move: f64,
}

impl Default for VerifyOptions {
    fn default() -> Self {
        VerifyOptions {
            scales: (1.0, 10.0, 10.0),
            window_s: 5.0,
            settle_rms: 0.1,
            near: 0.3,
            jump_distance: 0.75,
            continuation_step_deg: 0.25,
            continuation_max_move: 0.3,
        }
    }
}

/// How the run ended up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Settled near a PSS of the final controls.
    NearPss,
    /// Settled, but no PSS is near.
    NotNearPss,
    /// Bounded but not settled.
    Oscillating,
    /// Growing, or stopped on an event.
    Diverging,
}

impl Outcome {
    /// Human label: "near PSS", "none: oscillating", ...
    pub fn label(self) -> &'static str {
        match self {
            Outcome::NearPss => "near PSS",
            Outcome::NotNearPss => "none: not near any PSS",
            Outcome::Oscillating => "none: oscillating",
            Outcome::Diverging => "none: diverging",
        }
    }
}

/// Where the starting branch was lost (passed a fold).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchLoss {
    /// Time of the first sample whose controls lie beyond the fold.
    pub t_s: f64,
    /// Last controls at which the branch still existed.
    pub controls: Controls,
    /// The last branch point.
    pub state: State5,
}

/// Result of [`verify`].
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    pub final_controls: Controls,
    /// All PSS at the final controls.
    pub pss: PssSet,
    pub outcome: Outcome,
    /// Index into `pss.states` of the PSS settled near (with `NearPss`).
    pub settled_index: Option<usize>,
    /// Index into `pss.states` of the PSS nearest to the window mean (whatever the outcome).
    pub nearest_index: Option<usize>,
    /// Distance of the window mean from the nearest PSS (normalised), if any PSS.
    pub nearest_distance: Option<f64>,
    /// Mean (p rad/s, alpha deg, beta deg) over the window.
    pub window_mean: (f64, f64, f64),
    /// RMS distance of the window samples from their mean (normalised).
    pub window_rms: f64,
    /// The PSS the run starts on (None if the initial state is not near one).
    pub start: Option<State5>,
    /// The starting branch continued to the final controls (None if lost or no start).
    pub branch_final: Option<State5>,
    pub branch_lost: Option<BranchLoss>,
    /// Branch points computed.
    pub branch_points: usize,
    /// First time the state is farther than `jump_distance` from the starting branch.
    pub jump_time_s: Option<f64>,
    /// Largest distance of the state from the starting branch.
    pub max_branch_distance: f64,
    /// The PSS settled near is the continuation of the starting branch.
    pub settled_on_starting_branch: bool,
    /// The periodic end state and the predicted limit cycle (None when the run
    /// settled near a stable PSS, stopped early, or its end is not periodic).
    pub cycle: Option<super::periodic::CycleCheck>,
}

impl Verification {
    pub fn settled(&self) -> Option<&Pss> {
        self.settled_index.and_then(|i| self.pss.states.get(i))
    }
    /// The PSS nearest to the window mean, whatever the outcome.
    pub fn nearest(&self) -> Option<&Pss> {
        self.nearest_index.and_then(|i| self.pss.states.get(i))
    }
    pub fn jumped(&self) -> bool {
        self.jump_time_s.is_some()
    }
}

type P3 = [f64; 3];

fn norm3(vo: &VerifyOptions, p: f64, alpha_rad: f64, beta_rad: f64) -> P3 {
    [
        p / vo.scales.0,
        alpha_rad / (vo.scales.1 * DEG),
        beta_rad / (vo.scales.2 * DEG),
    ]
}

fn dist(a: &P3, b: &P3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn seg_dist(x: &P3, a: &P3, b: &P3) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let t = if l2 > 0.0 {
        (((x[0] - a[0]) * ab[0] + (x[1] - a[1]) * ab[1] + (x[2] - a[2]) * ab[2]) / l2)
            .clamp(0.0, 1.0)
    } else {
        0.0
    };
    let c = [a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]];
    dist(x, &c)
}

/// Most Newton solves of one branch continuation.
pub const MAX_CONTINUATION_SOLVES: usize = 200_000;

struct Follower<'a> {
    ac: &'a Aircraft,
    mo: ModelOptions,
    tol: f64,
    vo: VerifyOptions,
    solves: usize,
}

impl Follower<'_> {
    fn p3(&self, x: &State5) -> P3 {
        norm3(&self.vo, x.p, x.alpha, x.beta)
    }
    fn try_at(&mut self, x: &State5, u: &Controls) -> Option<State5> {
        self.solves += 1;
        let (xn, _) = crate::pss::solve::newton(&self.ac.model, &self.mo, u, *x, self.tol)?;
        if dist(&self.p3(&xn), &self.p3(x)) <= self.vo.continuation_max_move {
            Some(xn)
        } else {
            None
        }
    }
    /// Continue from (x at ua) to ub, pushing points. Err(last u, last x) if lost.
    fn advance(
        &mut self,
        x: State5,
        ua: Controls,
        ub: Controls,
        pts: &mut Vec<P3>,
    ) -> std::result::Result<State5, (Controls, State5)> {
        let d = [
            (ub.de_rad - ua.de_rad) / DEG,
            (ub.da_rad - ua.da_rad) / DEG,
            (ub.dr_rad - ua.dr_rad) / DEG,
        ];
        let span = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if span == 0.0 {
            return Ok(x);
        }
        let lerp = |s: f64| Controls {
            de_rad: ua.de_rad + s * (ub.de_rad - ua.de_rad),
            da_rad: ua.da_rad + s * (ub.da_rad - ua.da_rad),
            dr_rad: ua.dr_rad + s * (ub.dr_rad - ua.dr_rad),
        };
        let ds0 = (self.vo.continuation_step_deg / span).min(1.0);
        let (mut s, mut x) = (0.0f64, x);
        let mut ds = ds0;
        while s < 1.0 {
            if self.solves >= MAX_CONTINUATION_SOLVES {
                return Err((lerp(s), x));
            }
            let s1 = (s + ds).min(1.0);
            match self.try_at(&x, &lerp(s1)) {
                Some(xn) => {
                    x = xn;
                    s = s1;
                    pts.push(self.p3(&x));
                    ds = (ds * 2.0).min(ds0);
                }
                None => {
                    // Smallest increment: ds0 / 4096 (6e-5 deg by default),
                    // also after successes, so that an approach to a fold
                    // ends after a few dozen points.
                    ds *= 0.5;
                    if ds < ds0 / 4096.0 {
                        return Err((lerp(s), x));
                    }
                }
            }
        }
        Ok(x)
    }
}

/// Compare a run with the PSS predictions (see the module documentation).
/// `po` is the PSS search used for the final controls (normally the
/// aircraft's alpha range).
pub fn verify(
    ac: &Aircraft,
    po: &PssOptions,
    res: &SimResult,
    vo: &VerifyOptions,
) -> Result<Verification> {
    let s = &res.samples;
    let mo = res.model_options;
    let n = s.len();
    let last = n.saturating_sub(1);
    let u_fin = if n > 0 {
        sample_controls(s, last)
    } else {
        Controls::default()
    };
    let pss = find_all(&ac.model, &mo, &u_fin, po)?;
    let pts: Vec<P3> = (0..n)
        .map(|i| {
            let (p, a, b) = s.pab(i);
            norm3(vo, p, a, b)
        })
        .collect();

    let st = settling(res, &pts, &pss, vo);

    // --- starting branch
    let mut fol = Follower {
        ac,
        mo,
        tol: po.residual_tol,
        vo: *vo,
        solves: 0,
    };
    let start = starting_state(&fol, res, po, vo)?;
    let tr = match start {
        Some(xs) => fol.track(xs, res, &pts),
        None => Tracking::default(),
    };
    let settled_on_starting_branch = match (
        st.settled_index.and_then(|i| pss.states.get(i)),
        tr.branch_final,
    ) {
        (Some(p), Some(b)) => dist(&fol.p3(&p.state), &fol.p3(&b)) < 1e-6,
        _ => false,
    };
    let settled_stable = st
        .settled_index
        .and_then(|i| pss.states.get(i))
        .is_some_and(|p| p.stability == crate::pss::Stability::Stable);
    let cycle = if res.status == super::SimStatus::Finished && !settled_stable {
        super::periodic::check(&ac.model, &mo, s)
    } else {
        None
    };
    Ok(Verification {
        cycle,
        final_controls: u_fin,
        pss,
        outcome: st.outcome,
        settled_index: st.settled_index,
        nearest_index: st.nearest.map(|x| x.0),
        nearest_distance: st.nearest.map(|x| x.1),
        window_mean: st.window_mean,
        window_rms: st.rms,
        start,
        branch_final: tr.branch_final,
        branch_lost: tr.branch_lost,
        branch_points: tr.branch_points,
        jump_time_s: tr.jump_time_s,
        max_branch_distance: tr.max_d,
        settled_on_starting_branch,
    })
}

/// The controls of sample `i`.
fn sample_controls(s: &super::Samples, i: usize) -> Controls {
    Controls::from_deg(s.de_deg[i], s.da_deg[i], s.dr_deg[i])
}

/// How the run ends: the settling window and the PSS nearest its mean.
struct Settling {
    outcome: Outcome,
    settled_index: Option<usize>,
    /// Index and normalised distance of the PSS nearest the window mean.
    nearest: Option<(usize, f64)>,
    /// Window mean in user units.
    window_mean: (f64, f64, f64),
    rms: f64,
}

/// The last `vo.window_s` (at most half the run) of the normalised points
/// `pts`: its mean and rms, the rms of its two halves, and the PSS of `pss`
/// nearest the mean give the outcome.
fn settling(res: &SimResult, pts: &[P3], pss: &PssSet, vo: &VerifyOptions) -> Settling {
    let s = &res.samples;
    let n = s.len();
    let last = n.saturating_sub(1);
    let t_stop = s.t_s.last().copied().unwrap_or(0.0);
    let w = vo.window_s.min(0.5 * t_stop).max(0.0);
    let first = s.t_s.iter().position(|&t| t >= t_stop - w).unwrap_or(last);
    let win = &pts[first.min(n)..];
    let mean = mean3(win);
    let rms = rms3(win, &mean);
    let half = win.len() / 2;
    let (r1, r2) = if half >= 2 {
        let a = &win[..half];
        let b = &win[half..];
        (rms3(a, &mean3(a)), rms3(b, &mean3(b)))
    } else {
        (rms, rms)
    };
    let nearest = pss
        .states
        .iter()
        .enumerate()
        .map(|(i, p)| {
            (
                i,
                dist(&mean, &norm3(vo, p.state.p, p.state.alpha, p.state.beta)),
            )
        })
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let mut settled_index = None;
    let outcome = if res.status != super::SimStatus::Finished {
        Outcome::Diverging
    } else if rms <= vo.settle_rms {
        match nearest {
            Some((i, d)) if d <= vo.near => {
                settled_index = Some(i);
                Outcome::NearPss
            }
            _ => Outcome::NotNearPss,
        }
    } else if r2 > 1.5 * r1 {
        Outcome::Diverging
    } else {
        Outcome::Oscillating
    };
    let window_mean = (
        mean[0] * vo.scales.0,
        mean[1] * vo.scales.1,
        mean[2] * vo.scales.2,
    );
    Settling {
        outcome,
        settled_index,
        nearest,
        window_mean,
        rms,
    }
}

/// The PSS the run starts on: the initial state is a PSS of the controls
/// before the schedule starts; Newton from it, else the nearest PSS of a
/// full search, within `vo.near`.
fn starting_state(
    fol: &Follower,
    res: &SimResult,
    po: &PssOptions,
    vo: &VerifyOptions,
) -> Result<Option<State5>> {
    let (ac, mo) = (fol.ac, fol.mo);
    let y0 = res.initial;
    let x0 = State5 {
        r: y0[0],
        q: y0[1],
        alpha: y0[2],
        beta: y0[3],
        p: y0[4],
    };
    let u0 = res.base_controls;
    let p0 = fol.p3(&x0);
    let mut start = crate::pss::solve::newton(&ac.model, &mo, &u0, x0, po.residual_tol)
        .map(|(x, _)| x)
        .filter(|x| dist(&fol.p3(x), &p0) <= vo.near);
    if start.is_none() {
        let set0 = find_all(&ac.model, &mo, &u0, po)?;
        start = set0
            .states
            .iter()
            .map(|p| (p.state, dist(&fol.p3(&p.state), &p0)))
            .filter(|(_, d)| *d <= vo.near)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(x, _)| x);
    }
    Ok(start)
}

/// The starting branch followed along the run's controls.
#[derive(Default)]
struct Tracking {
    branch_final: Option<State5>,
    branch_lost: Option<BranchLoss>,
    jump_time_s: Option<f64>,
    /// Largest distance of a sample from the branch polyline.
    max_d: f64,
    branch_points: usize,
}

impl Follower<'_> {
    /// Follow the branch from `xs` through every sample's controls; the
    /// distance of each sample from the branch polyline so far gives the
    /// jump time (first beyond `vo.jump_distance`).
    #[allow(clippy::needless_range_loop)] // i indexes the samples and their points together
    fn track(&mut self, xs: State5, res: &SimResult, pts: &[P3]) -> Tracking {
        let s = &res.samples;
        let mut tr = Tracking::default();
        let mut poly: Vec<P3> = vec![self.p3(&xs)];
        let mut x = xs;
        let mut alive = true;
        let mut u_prev = res.base_controls;
        for i in 0..s.len() {
            let ui = sample_controls(s, i);
            if alive {
                match self.advance(x, u_prev, ui, &mut poly) {
                    Ok(xn) => x = xn,
                    Err((ul, xl)) => {
                        alive = false;
                        tr.branch_lost = Some(BranchLoss {
                            t_s: s.t_s[i],
                            controls: ul,
                            state: xl,
                        });
                    }
                }
            }
            u_prev = ui;
            let d = if poly.len() == 1 {
                dist(&pts[i], &poly[0])
            } else {
                poly.windows(2)
                    .map(|w| seg_dist(&pts[i], &w[0], &w[1]))
                    .fold(f64::INFINITY, f64::min)
            };
            tr.max_d = tr.max_d.max(d);
            if tr.jump_time_s.is_none() && d > self.vo.jump_distance {
                tr.jump_time_s = Some(s.t_s[i]);
            }
        }
        if alive {
            tr.branch_final = Some(x);
        }
        tr.branch_points = poly.len();
        tr
    }
}

fn mean3(v: &[P3]) -> P3 {
    if v.is_empty() {
        return [f64::NAN; 3];
    }
    let mut m = [0.0; 3];
    for x in v {
        for k in 0..3 {
            m[k] += x[k];
        }
    }
    m.map(|s| s / v.len() as f64)
}

fn rms3(v: &[P3], m: &P3) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    (v.iter().map(|x| dist(x, m).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
}
