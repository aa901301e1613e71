//! Adaptive Dormand-Prince 5(4) (DOPRI5, Hairer, Norsett & Wanner, "Solving
//! Ordinary Differential Equations I", 2nd ed., sec. II.4-II.6) with PI or
//! standard step-size control, FSAL, and the 4th-order continuous extension
//! ("dense output", Hairer's `contd5`).
//!
//! Generic over a right-hand side `f(t, &[f64; N]) -> [f64; N]`. Nothing
//! panics: failures are [`DopriStatus`] values.
//!
//! Two levels of use:
//! - [`Dopri5`]: a stepper (one accepted step per call, never past a given
//!   end time, dense output on the last step, `restart` after a discontinuity);
//! - [`integrate`]: a whole interval with samples every `dt`.

use serde::Serialize;

/// Step-size controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StepControl {
    /// Gustafsson / Hairer PI controller (beta = 0.04): smoother step sequences.
    Pi,
    /// The classic controller h_new = h * safe * err^(-1/5).
    Standard,
}

/// Options of the integrator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DopriOptions {
    /// Relative tolerance (default 1e-8).
    pub rtol: f64,
    /// Absolute tolerance (default 1e-10).
    pub atol: f64,
    /// First step; `None` chooses it (Hairer's `hinit`).
    pub h_init: Option<f64>,
    /// Smallest step allowed before giving up with `step_size_underflow` (default 1e-12).
    pub h_min: f64,
    /// Largest step (default infinity).
    pub h_max: f64,
    /// Most step attempts (accepted + rejected) in one run (default 1_000_000).
    pub max_steps: usize,
    /// Default PI.
    pub control: StepControl,
}

impl Default for DopriOptions {
    fn default() -> Self {
        DopriOptions {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: None,
            h_min: 1e-12,
            h_max: f64::INFINITY,
            max_steps: 1_000_000,
            control: StepControl::Pi,
        }
    }
}

impl DopriOptions {
    /// Check the options; the message names the bad field.
    pub fn validate(&self) -> crate::Result<()> {
        let bad = |f: &str, v: f64, why: &str| Err(crate::Error::option(f, format!("{v}: {why}")));
        if !(self.rtol.is_finite() && self.rtol > 0.0 && self.rtol < 1.0) {
            return bad("rtol", self.rtol, "must be in (0, 1)");
        }
        if !(self.atol.is_finite() && self.atol > 0.0) {
            return bad("atol", self.atol, "must be positive and finite");
        }
        if let Some(h) = self.h_init {
            if !(h.is_finite() && h > 0.0) {
                return bad("h_init", h, "must be positive and finite");
            }
        }
        if !(self.h_min.is_finite() && self.h_min > 0.0) {
            return bad("h_min", self.h_min, "must be positive and finite");
        }
        if self.h_max.is_nan() || self.h_max <= self.h_min {
            return bad("h_max", self.h_max, "must exceed h_min");
        }
        if self.max_steps == 0 {
            return bad("max_steps", 0.0, "must be at least 1");
        }
        Ok(())
    }
}

/// Work done.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected step attempts.
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub fevals: usize,
}

/// Why integration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DopriStatus {
    /// Reached the requested end time.
    Finished,
    /// The step size fell below `h_min`.
    StepSizeUnderflow,
    /// `max_steps` attempts used.
    MaxSteps,
    /// The state or the right-hand side became NaN / infinite and no smaller step helped.
    NonFinite,
}

impl DopriStatus {
    pub fn name(self) -> &'static str {
        match self {
            DopriStatus::Finished => "finished",
            DopriStatus::StepSizeUnderflow => "step_size_underflow",
            DopriStatus::MaxSteps => "max_steps",
            DopriStatus::NonFinite => "non_finite",
        }
    }
}

// Butcher tableau of DOPRI5.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// error coefficients (5th minus 4th order weights)
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// dense output
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

const SAFE: f64 = 0.9;
const FAC_MIN: f64 = 0.2; // h may shrink to 0.2 h
const FAC_MAX: f64 = 10.0; // and grow to 10 h
const PI_BETA: f64 = 0.04;
/// ln(1e-4): the floor of facold (as in Hairer's DOPRI5).
const LN_FACOLD0: f64 = -9.210340371976182;

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The DOPRI5 stepper.
#[derive(Debug, Clone)]
pub struct Dopri5<const N: usize> {
    opts: DopriOptions,
    t: f64,
    y: [f64; N],
    /// f(t, y) (first stage of the next step, FSAL).
    k1: [f64; N],
    /// Proposed next step.
    h: f64,
    /// ln of the last accepted step's error (at least 1e-4), for the PI control.
    ln_facold: f64,
    stats: Stats,
    attempts: usize,
    /// Dense output of the last accepted step: t_old, h, coefficients.
    t_old: f64,
    h_old: f64,
    rcont: [[f64; N]; 5],
    have_dense: bool,
    last_reject: bool,
}

impl<const N: usize> Dopri5<N> {
    /// Start at (t0, y0). Evaluates f once. Errors only on non-finite input.
    pub fn new<F>(f: &mut F, t0: f64, y0: [f64; N], opts: DopriOptions) -> Result<Self, DopriStatus>
    where
        F: FnMut(f64, &[f64; N]) -> [f64; N],
    {
        let mut s = Dopri5 {
            opts,
            t: t0,
            y: y0,
            k1: [0.0; N],
            h: 0.0,
            ln_facold: LN_FACOLD0,
            stats: Stats::default(),
            attempts: 0,
            t_old: t0,
            h_old: 0.0,
            rcont: [[0.0; N]; 5],
            have_dense: false,
            last_reject: false,
        };
        s.restart(f, t0, y0, None)?;
        Ok(s)
    }

    /// Restart at (t, y) after a discontinuity of f: recompute f(t, y), keep
    /// the statistics. The next step is `h` if given, else the last proposed
    /// step, else Hairer's initial guess.
    pub fn restart<F>(
        &mut self,
        f: &mut F,
        t: f64,
        y: [f64; N],
        h: Option<f64>,
    ) -> Result<(), DopriStatus>
    where
        F: FnMut(f64, &[f64; N]) -> [f64; N],
    {
        if !t.is_finite() || !all_finite(&y) {
            return Err(DopriStatus::NonFinite);
        }
        self.t = t;
        self.y = y;
        self.k1 = f(t, &y);
        self.stats.fevals += 1;
        if !all_finite(&self.k1) {
            return Err(DopriStatus::NonFinite);
        }
        self.ln_facold = LN_FACOLD0;
        self.last_reject = false;
        let h = match h.or(self.opts.h_init) {
            Some(h) => h,
            None if self.h > 0.0 => self.h,
            None => self.initial_step(f),
        };
        self.h = h.clamp(self.opts.h_min, self.opts.h_max);
        Ok(())
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Current state.
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }
    /// Work done so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }
    /// Step size the next step will try.
    pub fn next_h(&self) -> f64 {
        self.h
    }
    /// Start and length of the last accepted step.
    pub fn last_step(&self) -> (f64, f64) {
        (self.t_old, self.h_old)
    }

    fn norm(&self, e: &[f64; N], y0: &[f64; N], y1: &[f64; N]) -> f64 {
        if N == 0 {
            return 0.0;
        }
        let mut s = 0.0;
        for i in 0..N {
            let sk = self.opts.atol + self.opts.rtol * y0[i].abs().max(y1[i].abs());
            let v = e[i] / sk;
            s += v * v;
        }
        (s / N as f64).sqrt()
    }

    /// Hairer's `hinit`: an explicit-Euler based first step.
    #[allow(clippy::needless_range_loop)] // index loops as in Hairer's Fortran, over several arrays at once
    fn initial_step<F>(&mut self, f: &mut F) -> f64
    where
        F: FnMut(f64, &[f64; N]) -> [f64; N],
    {
        let o = self.opts;
        let sk = |v: f64| o.atol + o.rtol * v.abs();
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            dnf += (self.k1[i] / sk(self.y[i])).powi(2);
            dny += (self.y[i] / sk(self.y[i])).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(o.h_max);
        let y1: [f64; N] = std::array::from_fn(|i| self.y[i] + h * self.k1[i]);
        let f1 = f(self.t + h, &y1);
        self.stats.fevals += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            der2 += ((f1[i] - self.k1[i]) / sk(self.y[i])).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.max(dnf.sqrt());
        let h1 = if !der12.is_finite() {
            h
        } else if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        let h = (100.0 * h).min(h1).min(o.h_max);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            1e-6
        }
    }

    /// Take one accepted step, never beyond `t_end` (> t). Returns the new time.
    /// On failure the stepper stays at the last accepted point.
    pub fn step<F>(&mut self, f: &mut F, t_end: f64) -> Result<f64, DopriStatus>
    where
        F: FnMut(f64, &[f64; N]) -> [f64; N],
    {
        let o = self.opts;
        let mut nonfinite_seen = false;
        loop {
            if self.attempts >= o.max_steps {
                return Err(DopriStatus::MaxSteps);
            }
            let remaining = t_end - self.t;
            if remaining.is_nan() || remaining <= 0.0 {
                return Ok(self.t);
            }
            let mut h = self.h.min(o.h_max);
            let mut last = false;
            // Land exactly on t_end; avoid a sliver step just before it.
            if h >= remaining || 1.01 * h >= remaining {
                h = remaining;
                last = true;
            }
            if h < o.h_min && !last {
                return Err(if nonfinite_seen {
                    DopriStatus::NonFinite
                } else {
                    DopriStatus::StepSizeUnderflow
                });
            }
            self.attempts += 1;
            let (t, y, k1) = (self.t, self.y, self.k1);
            // y + h sum_j a_j k_j, each sum in the order of `coef` from -0.0 (as
            // Iterator::sum, bit for bit), one pass over the state per k: the
            // per-component sum through array::from_fn stayed a call of its
            // own in the wasm build.
            let stage = |coef: &[(f64, &[f64; N])]| -> [f64; N] {
                let mut acc = [-0.0; N];
                for (a, k) in coef {
                    for (s, kj) in acc.iter_mut().zip(k.iter()) {
                        *s += a * kj;
                    }
                }
                let mut out = y;
                for (o, s) in out.iter_mut().zip(acc) {
                    *o += h * s;
                }
                out
            };
            let k2 = f(t + C2 * h, &stage(&[(A21, &k1)]));
            let k3 = f(t + C3 * h, &stage(&[(A31, &k1), (A32, &k2)]));
            let k4 = f(t + C4 * h, &stage(&[(A41, &k1), (A42, &k2), (A43, &k3)]));
            let k5 = f(
                t + C5 * h,
                &stage(&[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
            );
            let ys = stage(&[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)]);
            let t_new = if last { t_end } else { t + h };
            let k6 = f(t_new, &ys);
            let y_new = stage(&[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)]);
            let k7 = f(t_new, &y_new);
            self.stats.fevals += 6;
            let e: [f64; N] = std::array::from_fn(|i| {
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
            });
            let err = self.norm(&e, &y, &y_new);
            if !err.is_finite() || !all_finite(&y_new) || !all_finite(&k7) {
                nonfinite_seen = true;
                self.stats.rejected += 1;
                self.h = h * 0.1;
                self.last_reject = true;
                if self.h < o.h_min {
                    return Err(DopriStatus::NonFinite);
                }
                continue;
            }
            // Step-size factor (h_new = h / fac): err^e1 / facold^beta (Hairer's
            // PI control; e1 = 1/5 without it) as exp of logarithms, one ln and
            // one exp per step instead of two powf (slow in libm on wasm).
            let e1 = match o.control {
                StepControl::Pi => 0.2 - PI_BETA * 0.75,
                StepControl::Standard => 0.2,
            };
            let ln_err = err.ln();
            if err <= 1.0 {
                let mut fac = match o.control {
                    StepControl::Pi => (e1 * ln_err - PI_BETA * self.ln_facold).exp(),
                    StepControl::Standard => (e1 * ln_err).exp(),
                };
                fac = (fac / SAFE).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_reject {
                    h_new = h_new.min(h); // no growth right after a rejection
                }
                self.ln_facold = ln_err.max(LN_FACOLD0);
                self.last_reject = false;
                // dense output coefficients
                let mut rc = [[0.0; N]; 5];
                for i in 0..N {
                    let ydiff = y_new[i] - y[i];
                    let bspl = h * k1[i] - ydiff;
                    rc[0][i] = y[i];
                    rc[1][i] = ydiff;
                    rc[2][i] = bspl;
                    rc[3][i] = ydiff - h * k7[i] - bspl;
                    rc[4][i] = h
                        * (D1 * k1[i]
                            + D3 * k3[i]
                            + D4 * k4[i]
                            + D5 * k5[i]
                            + D6 * k6[i]
                            + D7 * k7[i]);
                }
                self.rcont = rc;
                self.t_old = t;
                self.h_old = t_new - t;
                self.have_dense = true;
                self.t = t_new;
                self.y = y_new;
                self.k1 = k7;
                self.stats.steps += 1;
                // keep the proposal (not the truncated final h) for the next segment
                self.h = if last { h_new.max(self.h) } else { h_new }.min(o.h_max);
                return Ok(t_new);
            }
            self.stats.rejected += 1;
            self.last_reject = true;
            self.h = h / (1.0 / FAC_MIN).min((e1 * ln_err).exp() / SAFE);
        }
    }

    /// Dense output (4th order) at `t` inside the last accepted step
    /// (clamped to it); the current state before any step.
    pub fn dense(&self, t: f64) -> [f64; N] {
        if !self.have_dense || self.h_old <= 0.0 {
            return self.y;
        }
        if t >= self.t {
            return self.y;
        }
        let th = ((t - self.t_old) / self.h_old).clamp(0.0, 1.0);
        let th1 = 1.0 - th;
        let r = &self.rcont;
        std::array::from_fn(|i| {
            r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
        })
    }
}

/// Result of [`integrate`].
#[derive(Debug, Clone)]
pub struct Solution<const N: usize> {
    /// Sample times (t0, t0 + dt, ..., and the end or stop time).
    pub t: Vec<f64>,
    pub y: Vec<[f64; N]>,
    pub status: DopriStatus,
    pub stats: Stats,
}

/// Integrate from t0 to t_end, sampling every `dt` (and at t_end). `dt` <= 0
/// or non-finite samples only the accepted steps. Never panics.
pub fn integrate<const N: usize, F>(
    mut f: F,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    dt: f64,
    opts: DopriOptions,
) -> Solution<N>
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
{
    let mut out = Solution {
        t: vec![t0],
        y: vec![y0],
        status: DopriStatus::Finished,
        stats: Stats::default(),
    };
    if opts.validate().is_err() || !(t_end.is_finite() && t0.is_finite()) || t_end < t0 {
        out.status = DopriStatus::NonFinite;
        return out;
    }
    let mut s = match Dopri5::new(&mut f, t0, y0, opts) {
        Ok(s) => s,
        Err(e) => {
            out.status = e;
            return out;
        }
    };
    let sampled = dt.is_finite() && dt > 0.0;
    let mut k: u64 = 1;
    while s.t() < t_end {
        match s.step(&mut f, t_end) {
            Ok(tn) => {
                if sampled {
                    loop {
                        let ts = t0 + k as f64 * dt;
                        if ts > tn + 1e-12 * (1.0 + tn.abs()) || ts > t_end {
                            break;
                        }
                        let snapped = (ts - tn).abs() <= 1e-12 * (1.0 + tn.abs());
                        out.t.push(if snapped { tn } else { ts });
                        out.y.push(if snapped { *s.y() } else { s.dense(ts) });
                        k += 1;
                    }
                    if tn >= t_end && out.t.last().is_some_and(|&l| l < t_end) {
                        out.t.push(t_end);
                        out.y.push(*s.y());
                    }
                } else {
                    out.t.push(tn);
                    out.y.push(*s.y());
                }
            }
            Err(e) => {
                out.status = e;
                break;
            }
        }
    }
    out.stats = s.stats();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn osc(_t: f64, y: &[f64; 2]) -> [f64; 2] {
        [y[1], -y[0]]
    }

    #[test]
    fn the_facold_floor_is_ln_1e_minus_4() {
        assert_eq!(LN_FACOLD0, 1e-4f64.ln());
    }

    #[test]
    fn exponential_decay_to_tolerance() {
        let sol = integrate(
            |_t, y: &[f64; 1]| [-y[0]],
            0.0,
            [1.0],
            5.0,
            0.5,
            DopriOptions::default(),
        );
        assert_eq!(sol.status, DopriStatus::Finished);
        assert_eq!(sol.t.len(), 11);
        for (t, y) in sol.t.iter().zip(&sol.y) {
            assert!((y[0] - (-t).exp()).abs() < 1e-8, "t {t}: {}", y[0]);
        }
        assert!((sol.t[10] - 5.0).abs() == 0.0);
        assert!(sol.stats.fevals >= 6 * sol.stats.steps);
    }

    #[test]
    fn fixed_step_global_error_is_fifth_order() {
        // h_min = h_init, tolerances so loose nothing is ever rejected.
        let err_at = |h: f64| {
            let o = DopriOptions {
                rtol: 0.9,
                atol: 1e3,
                h_init: Some(h),
                h_max: h,
                h_min: h * 0.5,
                ..Default::default()
            };
            let sol = integrate(osc, 0.0, [1.0, 0.0], 2.0, 0.0, o);
            assert_eq!(sol.status, DopriStatus::Finished);
            let y = sol.y.last().copied().unwrap_or([0.0; 2]);
            ((y[0] - 2f64.cos()).powi(2) + (y[1] + 2f64.sin()).powi(2)).sqrt()
        };
        let (e1, e2) = (err_at(0.1), err_at(0.05));
        let order = (e1 / e2).log2();
        assert!(
            (order - 5.0).abs() < 0.3,
            "observed order {order} ({e1:e} {e2:e})"
        );
    }

    #[test]
    fn dense_output_is_fourth_order_inside_steps() {
        let o = DopriOptions {
            rtol: 0.9,
            atol: 1e3,
            h_init: Some(0.2),
            h_max: 0.2,
            h_min: 0.1,
            ..Default::default()
        };
        let mut f = osc;
        let mut s = Dopri5::new(&mut f, 0.0, [1.0, 0.0], o).unwrap();
        let mut worst = 0.0f64;
        let mut worst_half = 0.0f64;
        // one step with h = 0.2 and one with 0.1, local error of the interpolant at mid-step
        s.step(&mut f, 10.0).unwrap();
        let y = s.dense(0.1);
        worst = worst.max((y[0] - 0.1f64.cos()).abs());
        let o2 = DopriOptions {
            h_init: Some(0.1),
            h_max: 0.1,
            h_min: 0.05,
            ..o
        };
        let mut s2 = Dopri5::new(&mut f, 0.0, [1.0, 0.0], o2).unwrap();
        s2.step(&mut f, 10.0).unwrap();
        let y2 = s2.dense(0.05);
        worst_half = worst_half.max((y2[0] - 0.05f64.cos()).abs());
        // local interpolation error ~ h^5: ratio ~ 32
        let ratio = worst / worst_half;
        assert!(ratio > 16.0 && ratio < 64.0, "ratio {ratio}");
    }

    #[test]
    fn error_scales_with_tolerance_both_controllers() {
        for control in [StepControl::Pi, StepControl::Standard] {
            let mut prev = f64::INFINITY;
            for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
                let o = DopriOptions {
                    rtol: tol,
                    atol: tol,
                    control,
                    ..Default::default()
                };
                let sol = integrate(osc, 0.0, [1.0, 0.0], 20.0, 0.25, o);
                assert_eq!(sol.status, DopriStatus::Finished);
                let err = sol
                    .t
                    .iter()
                    .zip(&sol.y)
                    .map(|(t, y)| (y[0] - t.cos()).abs().max((y[1] + t.sin()).abs()))
                    .fold(0.0, f64::max);
                assert!(err < 300.0 * tol, "{control:?} tol {tol}: err {err}");
                assert!(err < prev, "{control:?}: not converging");
                prev = err;
            }
        }
    }

    #[test]
    fn failures_are_statuses_not_panics() {
        // blow-up y' = y^2, y(0) = 1: singular at t = 1
        let sol = integrate(
            |_t, y: &[f64; 1]| [y[0] * y[0]],
            0.0,
            [1.0],
            2.0,
            0.1,
            DopriOptions::default(),
        );
        assert!(matches!(
            sol.status,
            DopriStatus::StepSizeUnderflow | DopriStatus::NonFinite | DopriStatus::MaxSteps
        ));
        assert!(sol.t.last().is_some_and(|&t| t < 1.0 + 1e-6));
        // NaN right-hand side
        let sol = integrate(
            |t, _y: &[f64; 1]| [if t > 0.5 { f64::NAN } else { 1.0 }],
            0.0,
            [0.0],
            1.0,
            0.1,
            DopriOptions::default(),
        );
        assert_eq!(sol.status, DopriStatus::NonFinite);
        // max steps
        let o = DopriOptions {
            max_steps: 3,
            ..Default::default()
        };
        let sol = integrate(osc, 0.0, [1.0, 0.0], 100.0, 1.0, o);
        assert_eq!(sol.status, DopriStatus::MaxSteps);
        // bad options, non-finite start
        let o = DopriOptions {
            rtol: f64::NAN,
            ..Default::default()
        };
        assert_eq!(
            integrate(osc, 0.0, [1.0, 0.0], 1.0, 0.1, o).status,
            DopriStatus::NonFinite
        );
        let sol = integrate(
            osc,
            0.0,
            [f64::INFINITY, 0.0],
            1.0,
            0.1,
            DopriOptions::default(),
        );
        assert_eq!(sol.status, DopriStatus::NonFinite);
    }
}
