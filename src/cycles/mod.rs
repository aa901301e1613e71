//! Limit cycles: periodic orbits born at Hopf points, continued in one control
//! by pseudo-arclength with multiple shooting, and their stability from the
//! Floquet multipliers.
//!
//! The core works on any five-state vector field with a scalar control
//! ([`Field`]); [`aircraft`] supplies the five rate equations (A1)-(A5) with
//! gravity frozen as in the PSS, which are the equations whose Jacobian is the
//! stability matrix (Eq. 13, exact form). Nothing here does I/O.
//!
//! A family starts at a Hopf point (refined here on the field itself) with the
//! small-amplitude orbit x* + eps (a cos(w t) - b sin(w t)) of the critical
//! eigenvector as the predictor direction, the period 2 pi / w and the control
//! as unknowns, and is continued until it leaves the control range or the
//! state bounds, its period grows past a limit (approach to a homoclinic
//! orbit), its amplitude shrinks back to zero (another Hopf point), or the
//! corrector fails at the smallest step.

pub mod aircraft;
pub mod floquet;
pub mod hopf;
pub mod jumps;
pub mod modes;
pub mod shoot;
#[cfg(test)]
mod tests;

use crate::{Error, Result};
use floquet::{EventKind, Floquet};
use nalgebra::DVector;
use serde::Serialize;
use shoot::{Closure, Mesh, Phase};

/// A five-state vector field x' = f(x, lambda) with its derivatives.
pub trait Field {
    fn rhs(&self, x: &[f64; 5], lambda: f64) -> [f64; 5];
    /// d f / d x, row i = d f_i / d x_j.
    fn jac(&self, x: &[f64; 5], lambda: f64) -> [[f64; 5]; 5];
    /// d f / d lambda.
    fn d_lambda(&self, x: &[f64; 5], lambda: f64) -> [f64; 5];
    /// f and d f / d lambda together (a field may share the work).
    fn rhs_and_d_lambda(&self, x: &[f64; 5], lambda: f64) -> ([f64; 5], [f64; 5]) {
        (self.rhs(x, lambda), self.d_lambda(x, lambda))
    }
    /// f(x), the Jacobian at `xj` (x itself, or x moved onto one side of a
    /// kink) and d f / d lambda at x: the variational equations' terms.
    fn aug_terms(
        &self,
        x: &[f64; 5],
        xj: &[f64; 5],
        lambda: f64,
    ) -> ([f64; 5], [[f64; 5]; 5], [f64; 5]) {
        let (f, fl) = self.rhs_and_d_lambda(x, lambda);
        (f, self.jac(xj, lambda), fl)
    }
    /// True when an orbit with these state extremes has left the region where
    /// the model is valid (e.g. outside the aerodynamic tables).
    fn out_of_bounds(&self, _lo: &[f64; 5], _hi: &[f64; 5]) -> bool {
        false
    }
    /// Values of one state (its index) where the Jacobian jumps (table breakpoints).
    fn kinks(&self) -> (usize, &[f64]) {
        (0, &[])
    }
}

/// The largest relative error |fd - a| / (1 + |fd|) of the field's Jacobian
/// and d f / d lambda at (x, lambda) against central differences with step
/// `h`: the one check of a [`Field`]'s derivatives (unit tests of the
/// aircraft field and tests/cycles.rs on the presets).
pub fn derivative_error<F: Field>(f: &F, x: &[f64; 5], lambda: f64, h: f64) -> f64 {
    let a = f.jac(x, lambda);
    let mut worst = 0.0f64;
    let rel = |fd: f64, an: f64| (fd - an).abs() / (1.0 + fd.abs());
    for j in 0..5 {
        let (mut xp, mut xm) = (*x, *x);
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (f.rhs(&xp, lambda), f.rhs(&xm, lambda));
        for i in 0..5 {
            worst = worst.max(rel((fp[i] - fm[i]) / (2.0 * h), a[i][j]));
        }
    }
    let (fp, fm) = (f.rhs(x, lambda + h), f.rhs(x, lambda - h));
    let dl = f.d_lambda(x, lambda);
    for i in 0..5 {
        worst = worst.max(rel((fp[i] - fm[i]) / (2.0 * h), dl[i]));
    }
    worst
}

/// Options of a family continuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleOptions {
    /// Shooting segments M (default 8).
    pub segments: usize,
    /// Least RK4 steps per segment (default 24).
    pub min_steps_per_segment: usize,
    /// Largest RK4 step, seconds (default 0.01).
    pub h_max_s: f64,
    /// First, smallest and largest arclength step (default 0.02, 1e-5, 0.1),
    /// in the weighted norm: RMS of the states over the mesh points (their own
    /// units, rad and rad/s), plus `weight_period` * dT^2 and `weight_lambda` * dlambda^2.
    pub ds_init: f64,
    pub ds_min: f64,
    pub ds_max: f64,
    /// Default 0.01 (1/s^2) and 1 (1/rad^2).
    pub weight_period: f64,
    pub weight_lambda: f64,
    /// Most orbits of a family (default 100).
    pub max_orbits: usize,
    /// Control range, rad: the family ends where it leaves it.
    pub lambda_min: f64,
    pub lambda_max: f64,
    /// The family ends when the period exceeds this, seconds (default 200),
    /// or `max_period_factor` times the Hopf period 2 pi / omega (default 5).
    pub max_period_s: f64,
    pub max_period_factor: f64,
    /// Newton tolerance on the update (default 1e-10).
    pub newton_tol: f64,
}

impl Default for CycleOptions {
    fn default() -> Self {
        CycleOptions {
            segments: 8,
            min_steps_per_segment: 24,
            h_max_s: 0.01,
            ds_init: 0.02,
            ds_min: 1e-5,
            ds_max: 0.1,
            weight_period: 0.01,
            weight_lambda: 1.0,
            max_orbits: 100,
            lambda_min: -f64::INFINITY,
            lambda_max: f64::INFINITY,
            max_period_s: 200.0,
            max_period_factor: 5.0,
            newton_tol: 1e-10,
        }
    }
}

impl CycleOptions {
    pub fn validate(&self) -> Result<()> {
        let pos = |name: &str, v: f64| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::option(
                    name,
                    format!("must be positive and finite, got {v}"),
                ))
            }
        };
        if !(2..=64).contains(&self.segments) {
            return Err(Error::option(
                "segments",
                format!("must be 2..=64, got {}", self.segments),
            ));
        }
        if !(1..=10_000).contains(&self.min_steps_per_segment) {
            return Err(Error::option("min_steps_per_segment", "must be 1..=10000"));
        }
        pos("h_max_s", self.h_max_s)?;
        pos("ds_init", self.ds_init)?;
        pos("ds_min", self.ds_min)?;
        pos("ds_max", self.ds_max)?;
        pos("weight_period", self.weight_period)?;
        pos("weight_lambda", self.weight_lambda)?;
        pos("max_period_s", self.max_period_s)?;
        pos("max_period_factor", self.max_period_factor)?;
        pos("newton_tol", self.newton_tol)?;
        if self.max_orbits == 0 || self.max_orbits > 10_000 {
            return Err(Error::LimitExceeded {
                what: "orbits per family",
                limit: 10_000,
                requested: self.max_orbits,
            });
        }
        if self.lambda_min.is_nan()
            || self.lambda_max.is_nan()
            || self.lambda_min >= self.lambda_max
        {
            return Err(Error::option("control range", "need min < max"));
        }
        Ok(())
    }
}

/// One periodic orbit.
#[derive(Debug, Clone, PartialEq)]
pub struct Orbit {
    pub lambda: f64,
    pub period_s: f64,
    /// The orbit's point on the phase section (start of segment 0).
    pub start: [f64; 5],
    /// Smallest and largest value of each state over the orbit (at the RK steps).
    pub min: [f64; 5],
    pub max: [f64; 5],
    pub floquet: Floquet,
    pub newton_iterations: usize,
    /// d lambda / ds of the family's unit tangent here (its sign change marks a fold).
    pub tangent_lambda: f64,
}

impl Orbit {
    pub fn stable(&self) -> bool {
        self.floquet.stable()
    }
    /// Largest peak-to-peak range over the states, half of it.
    pub fn amplitude(&self) -> f64 {
        (0..5)
            .map(|i| 0.5 * (self.max[i] - self.min[i]))
            .fold(0.0, f64::max)
    }
}

/// A bifurcation located between orbits `after` and `after + 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub kind: EventKind,
    pub after: usize,
    pub lambda: f64,
    pub period_s: f64,
}

/// Why a family ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FamilyEnd {
    /// Left the control range.
    ControlLimit,
    /// An orbit left the state bounds (the next orbit was not kept).
    StateBounds,
    /// The period exceeded `max_period_s`: approach to a homoclinic orbit (or a very slow cycle).
    PeriodUnbounded,
    /// The amplitude shrank back to zero: the family ends on another Hopf point.
    ReturnedToHopf,
    /// `max_orbits` orbits computed.
    MaxOrbits,
    /// The corrector failed at the smallest step.
    StepTooSmall,
}

/// Super- or subcritical Hopf point, from the side of the first small orbits
/// relative to the side where the critical pair is unstable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Criticality {
    /// Small orbits where the equilibrium's critical pair is unstable (first Lyapunov coefficient < 0).
    Supercritical,
    /// Small orbits where it is stable (first Lyapunov coefficient > 0).
    Subcritical,
    /// The first orbit did not move the control measurably (degenerate Hopf point).
    Undetermined,
}

/// A family of periodic orbits from one Hopf point.
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    pub hopf: hopf::HopfPoint,
    pub criticality: Criticality,
    pub orbits: Vec<Orbit>,
    pub events: Vec<Event>,
    pub end: FamilyEnd,
    pub warnings: Vec<String>,
}

/// Weights of the arclength norm.
fn weights(o: &CycleOptions) -> DVector<f64> {
    let m = o.segments;
    DVector::from_fn(5 * m + 2, |k, _| {
        if k < 5 * m {
            1.0 / m as f64
        } else if k == 5 * m {
            o.weight_period
        } else {
            o.weight_lambda
        }
    })
}

fn mesh_for(o: &CycleOptions, period: f64) -> Mesh {
    let per_seg = period / o.segments as f64 / o.h_max_s;
    let steps = if per_seg.is_finite() {
        per_seg.ceil().min(1e6) as usize
    } else {
        1
    };
    Mesh {
        segments: o.segments,
        steps: steps.max(o.min_steps_per_segment),
    }
}

fn orbit_of<F: Field>(
    f: &F,
    mesh: &Mesh,
    x: &DVector<f64>,
    sys: &shoot::System,
    iters: usize,
    tl: f64,
) -> Option<Orbit> {
    let m = mesh.segments;
    let start: [f64; 5] = std::array::from_fn(|k| x[k]);
    let mono = shoot::monodromy(&sys.segs);
    let mut floquet = floquet::analyse(&mono)?;
    if floquet.trivial_error > 1e-4 {
        // the variational monodromy is poor across table breakpoints: differences instead
        let fd = shoot::fd_monodromy(f, mesh, &start, x[5 * m], x[5 * m + 1])?;
        let alt = floquet::analyse(&fd)?;
        if alt.trivial_error < floquet.trivial_error {
            floquet = alt;
        }
    }
    let (mut lo, mut hi) = (start, start);
    for s in &sys.segs {
        for k in 0..5 {
            lo[k] = lo[k].min(s.lo[k]);
            hi[k] = hi[k].max(s.hi[k]);
        }
    }
    Some(Orbit {
        lambda: x[5 * m + 1],
        period_s: x[5 * m],
        start,
        min: lo,
        max: hi,
        floquet,
        newton_iterations: iters,
        tangent_lambda: tl,
    })
}

/// <d_a, d_b> of the deviations of the mesh points from their means.
fn deviation_dot(a: &DVector<f64>, b: &DVector<f64>, m: usize) -> f64 {
    let mean = |v: &DVector<f64>, k: usize| (0..m).map(|i| v[5 * i + k]).sum::<f64>() / m as f64;
    let (ma, mb): ([f64; 5], [f64; 5]) = (
        std::array::from_fn(|k| mean(a, k)),
        std::array::from_fn(|k| mean(b, k)),
    );
    (0..m)
        .flat_map(|i| (0..5).map(move |k| (i, k)))
        .map(|(i, k)| (a[5 * i + k] - ma[k]) * (b[5 * i + k] - mb[k]))
        .sum()
}

/// Continue the family of periodic orbits from the Hopf point near (x0, lambda0).
pub fn family<F: Field>(f: &F, x0: &[f64; 5], lambda0: f64, o: &CycleOptions) -> Result<Family> {
    family_with_progress(f, x0, lambda0, o, &mut |_| {})
}

/// [`family`], calling `progress(orbits so far)` after every orbit kept.
pub fn family_with_progress<F: Field>(
    f: &F,
    x0: &[f64; 5],
    lambda0: f64,
    o: &CycleOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<Family> {
    o.validate()?;
    let hp = hopf::refine(f, x0, lambda0).ok_or(Error::NoConvergence {
        what: "Hopf point refinement (equilibrium Newton and critical pair)",
        iterations: 40,
        residual: f64::NAN,
        alpha_deg: Some(x0[2].to_degrees()),
    })?;
    let m = o.segments;
    let n = 5 * m + 2;
    let w = weights(o);
    let t0 = 2.0 * std::f64::consts::PI / hp.omega;
    let (mut xprev, mut tau) = hopf_start(&hp, m, &w);
    let mut phase = Phase {
        x_ref: hp.x,
        d_ref: hp.b.map(|v| -v),
    };
    let mut ds = o.ds_init.min(o.ds_max);
    let mut orbits: Vec<Orbit> = Vec::new();
    let mut events = Vec::new();
    let mut warnings = Vec::new();
    let mut peak_amp = 0.0f64;
    let (mut bad_trivial, mut worst_trivial) = (0usize, 0.0f64);
    let period_limit = o.max_period_s.min(o.max_period_factor * t0);
    let end = loop {
        if orbits.len() >= o.max_orbits {
            break FamilyEnd::MaxOrbits;
        }
        let pred = &xprev + &tau * ds;
        let mesh = mesh_for(o, pred[5 * m]);
        let cl = Closure::Arclength {
            prev: &xprev,
            tau: &tau,
            w: &w,
            ds,
        };
        let conv = shoot::newton(f, &mesh, pred, &phase, &cl, o.newton_tol, 12);
        let Some(c) = conv else {
            ds *= 0.5;
            if ds < o.ds_min {
                break FamilyEnd::StepTooSmall;
            }
            continue;
        };
        let Some(tnew) = shoot::tangent(&c.sys, &tau, &w) else {
            ds *= 0.5;
            if ds < o.ds_min {
                break FamilyEnd::StepTooSmall;
            }
            continue;
        };
        let Some(orb) = orbit_of(f, &mesh, &c.x, &c.sys, c.iterations, tnew[n - 1]) else {
            break FamilyEnd::StepTooSmall;
        };
        if orbits.is_empty() && orb.amplitude() < 1e-3 * ds {
            // converged back onto the equilibrium: a smaller first step
            ds *= 0.5;
            if ds < o.ds_min {
                break FamilyEnd::StepTooSmall;
            }
            continue;
        }
        if orb.lambda < o.lambda_min || orb.lambda > o.lambda_max {
            break FamilyEnd::ControlLimit;
        }
        if f.out_of_bounds(&orb.min, &orb.max) {
            break FamilyEnd::StateBounds;
        }
        if orb.floquet.trivial_error > 1e-2 {
            bad_trivial += 1;
            worst_trivial = worst_trivial.max(orb.floquet.trivial_error);
        }
        if let Some(prev) = orbits.last() {
            push_events(&mut events, prev, &orb, orbits.len() - 1, ds);
        }
        let amp = orb.amplitude();
        let period = orb.period_s;
        // Passing through zero amplitude flips the orbit's deviation from its mean.
        let flipped = !orbits.is_empty() && deviation_dot(&xprev, &c.x, m) < 0.0;
        if flipped {
            break FamilyEnd::ReturnedToHopf;
        }
        let iters = orb.newton_iterations;
        phase = Phase {
            x_ref: orb.start,
            d_ref: f.rhs(&orb.start, orb.lambda),
        };
        orbits.push(orb);
        progress(orbits.len());
        xprev = c.x;
        tau = tnew;
        if period > period_limit {
            break FamilyEnd::PeriodUnbounded;
        }
        peak_amp = peak_amp.max(amp);
        if orbits.len() > 3 && amp < 0.5 * o.ds_init && peak_amp > 4.0 * amp {
            break FamilyEnd::ReturnedToHopf;
        }
        if iters <= 3 {
            ds = (ds * 1.3).min(o.ds_max);
        } else if iters >= 6 {
            ds = (ds * 0.6).max(o.ds_min);
        }
    };
    if bad_trivial > 0 {
        warnings.push(format!(
            "{bad_trivial} orbits have their trivial multiplier more than 1e-2 from 1 (worst {worst_trivial:.3e}, after finite differences): \
             their multipliers and stability are unreliable (fixed-step integration across table breakpoints)"
        ));
    }
    let criticality = criticality(&hp, orbits.first());
    Ok(Family {
        hopf: hp,
        criticality,
        orbits,
        events,
        end,
        warnings,
    })
}

/// The first point of the continuation: the trivial orbit at the Hopf point
/// (period 2 pi / omega) and the eigen-orbit direction, normalised in the
/// weights `w`.
fn hopf_start(hp: &hopf::HopfPoint, m: usize, w: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
    let n = 5 * m + 2;
    let t0 = 2.0 * std::f64::consts::PI / hp.omega;
    let mut xprev = DVector::zeros(n);
    let mut tau = DVector::zeros(n);
    for i in 0..m {
        let (s, c) = (hp.omega * t0 * i as f64 / m as f64).sin_cos();
        for k in 0..5 {
            xprev[5 * i + k] = hp.x[k];
            tau[5 * i + k] = hp.a[k] * c - hp.b[k] * s;
        }
    }
    xprev[5 * m] = t0;
    xprev[5 * m + 1] = hp.lambda;
    let tn = tau
        .iter()
        .zip(w.iter())
        .map(|(v, wk)| wk * v * v)
        .sum::<f64>()
        .sqrt();
    tau /= tn;
    (xprev, tau)
}

/// The events between two consecutive orbits of the family (`after` is the
/// index of `prev`): a fold where the tangent's lambda component changes
/// sign, and a Floquet multiplier crossing the unit circle.
fn push_events(events: &mut Vec<Event>, prev: &Orbit, orb: &Orbit, after: usize, ds: f64) {
    let fold = prev.tangent_lambda * orb.tangent_lambda < 0.0;
    if fold {
        let (u, lam) = floquet::fold_location(
            prev.lambda,
            orb.lambda,
            prev.tangent_lambda,
            orb.tangent_lambda,
            ds,
        );
        events.push(Event {
            kind: EventKind::Fold,
            after,
            lambda: lam,
            period_s: prev.period_s + u * (orb.period_s - prev.period_s),
        });
    }
    if let Some((kind, u)) = floquet::crossing(&prev.floquet, &orb.floquet, fold) {
        events.push(Event {
            kind,
            after,
            lambda: prev.lambda + u * (orb.lambda - prev.lambda),
            period_s: prev.period_s + u * (orb.period_s - prev.period_s),
        });
    }
}

/// Super- or subcritical: the sign of the critical pair's real part at the
/// first orbit's control, from its derivative at the Hopf point.
fn criticality(hp: &hopf::HopfPoint, first: Option<&Orbit>) -> Criticality {
    match first {
        Some(first) => {
            let sigma = hp.dsigma_dlambda * (first.lambda - hp.lambda);
            let dl = (first.lambda - hp.lambda).abs();
            if dl <= 1e-12 * (1.0 + hp.lambda.abs()) || !sigma.is_finite() || sigma == 0.0 {
                Criticality::Undetermined
            } else if sigma > 0.0 {
                Criticality::Supercritical
            } else {
                Criticality::Subcritical
            }
        }
        None => Criticality::Undetermined,
    }
}
