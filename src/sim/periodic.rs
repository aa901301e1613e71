//! A periodic end state of a time history (issue 23): when the run does not
//! settle on a PSS, is its end periodic, and is it the limit cycle that the
//! five rate equations predict at the final controls?
//!
//! **Detection.** Over the second half of the run, the upward crossings of
//! the roll rate through its mean (linear interpolation between samples); the
//! motion is periodic when at least three full periods follow each other with
//! intervals within 3 % of their mean over the last three, and the last
//! period swings p by more than 1e-3 rad/s or alpha or beta by more than 0.01
//! deg (half the range; less is a ripple on a settled state). The simulated
//! period is that mean, the simulated amplitudes half the ranges of p, alpha
//! and beta over the last period.
//!
//! **Prediction.** The limit cycle at the final controls by multiple shooting
//! (src/cycles/shoot.rs: the same equations as the cycle families, gravity
//! frozen as in the PSS, the qr term kept as the time history keeps it), with
//! the control fixed, from the simulated states over the last period: the end
//! state is an excellent initial guess. Its period, amplitudes and Floquet
//! multipliers are compared: the prediction agrees when the periods differ by
//! less than 2 % and each amplitude by less than 10 % (plus 0.02 rad/s for p,
//! 0.2 deg for the angles: the samples miss the extremes between them).

use super::Samples;
use crate::branch::Swept;
use crate::cycles::aircraft::AircraftField;
use crate::cycles::shoot::{self, Closure, Mesh, Phase};
use crate::cycles::{floquet, Field};
use crate::model::{Controls, Gravity, Model, ModelOptions, DEG};
use nalgebra::DVector;
use serde::Serialize;

/// The limit cycle predicted at the final controls.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PredictedCycle {
    pub period_s: f64,
    pub p_amplitude_radps: f64,
    pub alpha_amplitude_deg: f64,
    pub beta_amplitude_deg: f64,
    pub p_min_radps: f64,
    pub p_max_radps: f64,
    pub stable: bool,
    /// Largest non-trivial Floquet multiplier modulus.
    pub max_multiplier: f64,
    /// |mu - 1| of the trivial multiplier.
    pub trivial_multiplier_error: f64,
}

/// The periodic end state and its comparison with the prediction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleCheck {
    /// Period of the simulated motion (mean of the last three crossing intervals).
    pub simulated_period_s: f64,
    /// Largest relative spread of those intervals about their mean.
    pub period_spread: f64,
    pub simulated_p_amplitude_radps: f64,
    pub simulated_alpha_amplitude_deg: f64,
    pub simulated_beta_amplitude_deg: f64,
    /// The shooting result, None when it did not converge.
    pub predicted: Option<PredictedCycle>,
    /// Period and amplitudes agree (within the tolerances of the module documentation).
    pub agrees: bool,
    /// Gravity varied with the attitude in the run, while the prediction freezes it.
    pub gravity_frozen_in_prediction: bool,
}

impl CycleCheck {
    /// One line: "settles on a limit cycle: period T s (simulated T' s), ...".
    pub fn text(&self) -> String {
        let sim = format!(
            "simulated period {:.3} s, amplitude p {:.3} rad/s, alpha {:.2} deg, beta {:.2} deg",
            self.simulated_period_s,
            self.simulated_p_amplitude_radps,
            self.simulated_alpha_amplitude_deg,
            self.simulated_beta_amplitude_deg
        );
        match &self.predicted {
            Some(c) => format!(
                "settles on a limit cycle: period {:.3} s ({sim}); predicted amplitude p {:.3} rad/s, \
                 alpha {:.2} deg, beta {:.2} deg: {}, {} (max |mu| {:.3}){}",
                c.period_s,
                c.p_amplitude_radps,
                c.alpha_amplitude_deg,
                c.beta_amplitude_deg,
                if self.agrees { "agree" } else { "disagree" },
                if c.stable { "stable" } else { "unstable" },
                c.max_multiplier,
                if self.gravity_frozen_in_prediction {
                    " (the prediction freezes gravity, the run varies it)"
                } else {
                    ""
                }
            ),
            None => format!("periodic motion ({sim}); no limit cycle converged from it"),
        }
    }
}

/// Upward crossings of `v` through `level` at times `t` (linear interpolation).
fn up_crossings(t: &[f64], v: &[f64], level: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..v.len().min(t.len()) {
        let (a, b) = (v[i - 1] - level, v[i] - level);
        if a < 0.0 && b >= 0.0 {
            out.push(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
        }
    }
    out
}

fn half_range(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
            (l.min(*x), h.max(*x))
        });
    0.5 * (hi - lo)
}

/// The state (r, q, alpha, beta, p) at time `t` by linear interpolation.
fn state_at(s: &Samples, t: f64) -> [f64; 5] {
    let i = s.t_s.partition_point(|x| *x < t).clamp(1, s.len() - 1);
    let (t0, t1) = (s.t_s[i - 1], s.t_s[i]);
    let u = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    let l = |v: &[f64]| v[i - 1] + u * (v[i] - v[i - 1]);
    [
        l(&s.r_radps),
        l(&s.q_radps),
        l(&s.alpha_deg) * DEG,
        l(&s.beta_deg) * DEG,
        l(&s.p_radps),
    ]
}

/// The periodic end state of `s` (see the module documentation), or None
/// when the end is not periodic.
pub fn check(model: &Model, mo: &ModelOptions, s: &Samples) -> Option<CycleCheck> {
    let n = s.len();
    if n < 16 {
        return None;
    }
    let t_end = s.t_s[n - 1];
    let first = s.t_s.partition_point(|t| *t < 0.5 * t_end);
    let p = &s.p_radps[first..];
    let mean = p.iter().sum::<f64>() / p.len() as f64;
    let ups = up_crossings(&s.t_s[first..], p, mean);
    if ups.len() < 4 {
        return None;
    }
    let k = ups.len();
    let iv = [
        ups[k - 3] - ups[k - 4],
        ups[k - 2] - ups[k - 3],
        ups[k - 1] - ups[k - 2],
    ];
    let tp = iv.iter().sum::<f64>() / 3.0;
    let spread = iv.iter().map(|d| (d / tp - 1.0).abs()).fold(0.0, f64::max);
    // a period must span several samples and the motion must repeat
    let dt = t_end / (n - 1) as f64;
    if !(tp > 4.0 * dt && spread < 0.03 && half_range(p) > 1e-4) {
        return None;
    }
    let last = s.t_s.partition_point(|t| *t < t_end - tp);
    let amp = |v: &[f64]| half_range(&v[last..]);
    let (sp, sa, sb) = (amp(&s.p_radps), amp(&s.alpha_deg), amp(&s.beta_deg));
    if sp < 1e-3 && sa < 1e-2 && sb < 1e-2 {
        return None; // a decaying ripple on a settled state, not a cycle
    }
    let u = Controls::from_deg(s.de_deg[n - 1], s.da_deg[n - 1], s.dr_deg[n - 1]);
    let predicted = predict(model, mo, &u, s, t_end, tp);
    let agrees = predicted.as_ref().is_some_and(|c| {
        (c.period_s / tp - 1.0).abs() < 0.02
            && (c.p_amplitude_radps - sp).abs() < 0.1 * sp + 0.02
            && (c.alpha_amplitude_deg - sa).abs() < 0.1 * sa + 0.2
            && (c.beta_amplitude_deg - sb).abs() < 0.1 * sb + 0.2
    });
    Some(CycleCheck {
        simulated_period_s: tp,
        period_spread: spread,
        simulated_p_amplitude_radps: sp,
        simulated_alpha_amplitude_deg: sa,
        simulated_beta_amplitude_deg: sb,
        predicted,
        agrees,
        gravity_frozen_in_prediction: mo.gravity == Gravity::Varying,
    })
}

/// The limit cycle at controls `u` by shooting from the samples' last period `tp`.
fn predict(
    model: &Model,
    mo: &ModelOptions,
    u: &Controls,
    s: &Samples,
    t_end: f64,
    tp: f64,
) -> Option<PredictedCycle> {
    let mo = ModelOptions {
        qr_term: true,
        ..*mo
    };
    let fast = crate::model::FastCoeffs::new(model);
    let mut field = AircraftField::new(model, &mo, *u, Swept::Aileron);
    field.src = crate::model::CoeffSource::new(model, &fast);
    let m = 8;
    let mesh = Mesh {
        segments: m,
        steps: ((tp / m as f64 / 0.01).ceil().min(1e5) as usize).max(24),
    };
    let mut x0 = DVector::zeros(5 * m + 2);
    for i in 0..m {
        let x = state_at(s, t_end - tp + tp * i as f64 / m as f64);
        for k in 0..5 {
            x0[5 * i + k] = x[k];
        }
    }
    x0[5 * m] = tp;
    x0[5 * m + 1] = u.da_rad;
    let start: [f64; 5] = std::array::from_fn(|k| x0[k]);
    let phase = Phase {
        x_ref: start,
        d_ref: field.rhs(&start, u.da_rad),
    };
    let c = shoot::newton(&field, &mesh, x0, &phase, &Closure::FixedLambda, 1e-10, 20)?;
    let period = c.x[5 * m];
    if !(period > 0.0 && (period / tp - 1.0).abs() < 0.5) {
        return None;
    }
    let mut fl = floquet::analyse(&shoot::monodromy(&c.sys.segs))?;
    if fl.trivial_error > 1e-4 {
        let x: [f64; 5] = std::array::from_fn(|k| c.x[k]);
        if let Some(fd) = shoot::fd_monodromy(&field, &mesh, &x, period, u.da_rad) {
            if let Some(alt) = floquet::analyse(&fd) {
                if alt.trivial_error < fl.trivial_error {
                    fl = alt;
                }
            }
        }
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 5], [f64::NEG_INFINITY; 5]);
    for sg in &c.sys.segs {
        for k in 0..5 {
            lo[k] = lo[k].min(sg.lo[k]);
            hi[k] = hi[k].max(sg.hi[k]);
        }
    }
    let max_multiplier = fl.nontrivial().map(|z| z.0.hypot(z.1)).fold(0.0, f64::max);
    Some(PredictedCycle {
        period_s: period,
        p_amplitude_radps: 0.5 * (hi[4] - lo[4]),
        alpha_amplitude_deg: 0.5 * (hi[2] - lo[2]) / DEG,
        beta_amplitude_deg: 0.5 * (hi[3] - lo[3]) / DEG,
        p_min_radps: lo[4],
        p_max_radps: hi[4],
        stable: fl.stable(),
        max_multiplier,
        trivial_multiplier_error: fl.trivial_error,
    })
}
