//! The complete PSS search for one control setting.

use super::elimination::{eliminate, Elimination};
use super::resultant::deflated_resultant;
use super::stability::{classify, eigenvalues, StabilityOptions};
use super::Pss;
use crate::model::equations::{jacobian, pss_residual_with_scale, JacobianKind};
use crate::model::{Controls, Curve, Model, ModelOptions, State5, DEG};
use crate::{Error, Result};
use nalgebra::{Matrix5, Vector5};
use serde::{Deserialize, Serialize};

/// Options of the PSS search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PssOptions {
    /// Alpha interval searched, degrees. Default (-30, 60); callers normally
    /// pass the aircraft's `alpha_range_deg`.
    pub alpha_range_deg: (f64, f64),
    /// Spacing of the alpha samples of the resultant, degrees (table
    /// breakpoints are always added). Default 0.25. Closer roots are still
    /// found: near-tangencies between samples are refined (see `scan`).
    pub alpha_step_deg: f64,
    /// Largest |p| reported, rad/s. Default 10.
    pub p_max_radps: f64,
    /// Accept a PSS when its scaled residual (max over the five equations of
    /// |equation| / sum of |terms|) is below this. Default 1e-9.
    pub residual_tol: f64,
    pub stability: StabilityOptions,
}

impl Default for PssOptions {
    fn default() -> Self {
        PssOptions {
            alpha_range_deg: (-30.0, 60.0),
            alpha_step_deg: 0.25,
            p_max_radps: 10.0,
            residual_tol: 1e-9,
            stability: StabilityOptions::default(),
        }
    }
}

/// Most alpha samples one search may use.
pub const MAX_ALPHA_SAMPLES: usize = 200_000;

/// All PSS at one control setting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PssSet {
    pub states: Vec<Pss>,
    /// Number of alpha samples of the resultant.
    pub alpha_samples: usize,
    /// Resultant evaluations in all (samples plus refinement).
    pub resultant_evals: usize,
}

impl PssOptions {
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = self.alpha_range_deg;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(Error::option(
                "alpha_range_deg",
                format!("need two finite increasing values, got [{lo}, {hi}]"),
            ));
        }
        if lo < -90.0 || hi > 90.0 {
            return Err(Error::option(
                "alpha_range_deg",
                format!("[{lo}, {hi}] goes beyond +-90 deg"),
            ));
        }
        if !(self.alpha_step_deg.is_finite() && self.alpha_step_deg > 0.0) {
            return Err(Error::option(
                "alpha_step_deg",
                format!("must be positive, got {}", self.alpha_step_deg),
            ));
        }
        let n = ((hi - lo) / self.alpha_step_deg).ceil();
        if n > MAX_ALPHA_SAMPLES as f64 {
            return Err(Error::LimitExceeded {
                what: "alpha samples",
                limit: MAX_ALPHA_SAMPLES,
                requested: n.min(usize::MAX as f64) as usize,
            });
        }
        if !(self.p_max_radps.is_finite() && self.p_max_radps > 0.0) {
            return Err(Error::option(
                "p_max_radps",
                format!("must be positive, got {}", self.p_max_radps),
            ));
        }
        if !(self.residual_tol.is_finite() && self.residual_tol > 0.0) {
            return Err(Error::option("residual_tol", "must be positive"));
        }
        Ok(())
    }
}

/// True when the lateral equations are odd in (p, r, beta): no lateral
/// control acts and there are no pitch-rate lateral moments. Then every PSS
/// has a mirror image and the polynomials are even in p.
pub fn is_mirror_symmetric(model: &Model, u: &Controls) -> bool {
    let z = Curve::is_zero;
    let da_off = u.da_rad == 0.0 || (z(&model.roll.da) && z(&model.yaw.da) && z(&model.beta.da));
    let dr_off = u.dr_rad == 0.0 || (z(&model.roll.dr) && z(&model.yaw.dr) && z(&model.beta.dr));
    da_off && dr_off && z(&model.roll.q) && z(&model.yaw.q)
}

/// Find every PSS with alpha in `po.alpha_range_deg` and |p| <= `po.p_max_radps`.
pub fn find_all(
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    po: &PssOptions,
) -> Result<PssSet> {
    po.validate()?;
    if ![u.de_rad, u.da_rad, u.dr_rad].iter().all(|x| x.is_finite()) {
        return Err(Error::option("controls", "must be finite"));
    }
    let lo = po.alpha_range_deg.0 * DEG;
    let hi = po.alpha_range_deg.1 * DEG;
    let grid = alpha_grid(model, lo, hi, po.alpha_step_deg * DEG);
    let mirror = is_mirror_symmetric(model, u);
    let mut evals = 0usize;

    let elim_at = |a: f64| -> Elimination { eliminate(model, mopts, &model.coeffs(a), a, u) };
    let resultant_at = |e: &Elimination| -> f64 {
        if mirror {
            deflated_resultant(
                &e.a.even_part_in_square(),
                &e.b.even_part_in_square(),
                e.a0_free,
                e.b0_free,
            )
        } else {
            deflated_resultant(&e.a, &e.b, e.a0_free, e.b0_free)
        }
    };

    let mut roots = {
        let mut f = |a: f64| {
            evals += 1;
            resultant_at(&elim_at(a))
        };
        scan(&mut f, &grid)
    };
    let mut cands: Vec<State5> = Vec::new();
    let p_lim = po.p_max_radps * 1.05 + 0.1;
    for &alpha in &roots {
        let e = elim_at(alpha);
        for p in common_root_guesses(&e, p_lim) {
            if let Some((q, r, beta)) = e.qrb(p) {
                cands.push(State5 {
                    r,
                    q,
                    alpha,
                    beta,
                    p,
                });
            }
        }
    }
    if mirror {
        // The symmetric trims p = r = beta = 0: roots of T(alpha), Eqs. (2)-(3).
        let mut g = |a: f64| {
            let e = elim_at(a);
            let c = model.coeffs(a);
            let z0 = c.z0 + c.z_de * u.de_rad + mopts.pss_gravity(model);
            let scale = ((c.m0 + c.m_de * u.de_rad).powi(2) + (c.m_q * z0).powi(2)).sqrt();
            e.t / if scale > 0.0 { scale } else { 1.0 }
        };
        roots = scan(&mut g, &grid);
        for &alpha in &roots {
            let c = model.coeffs(alpha);
            let z0 = c.z0 + c.z_de * u.de_rad + mopts.pss_gravity(model);
            cands.push(State5 {
                r: 0.0,
                q: -z0,
                alpha,
                beta: 0.0,
                p: 0.0,
            });
        }
    }

    let mut found: Vec<(State5, f64)> = Vec::new();
    for x0 in cands {
        let Some((x, res)) = newton(model, mopts, u, x0, po.residual_tol) else {
            continue;
        };
        let tol_a = 1e-9;
        if x.alpha < lo - tol_a || x.alpha > hi + tol_a || x.p.abs() > po.p_max_radps {
            continue;
        }
        if mirror && x0.p == 0.0 && x.p.abs() > 1e-9 {
            continue; // a trim guess that wandered off: it is found from its own root
        }
        if !found.iter().any(|(y, _)| same_state(&x, y)) {
            found.push((x, res));
        }
    }
    if mirror {
        symmetrise(&mut found);
    }
    found.sort_by(|a, b| {
        a.0.p
            .total_cmp(&b.0.p)
            .then(a.0.alpha.total_cmp(&b.0.alpha))
    });
    let states = found
        .into_iter()
        .map(|(x, residual)| make_pss(model, mopts, u, x, residual, &po.stability))
        .collect();
    Ok(PssSet {
        states,
        alpha_samples: grid.len(),
        resultant_evals: evals,
    })
}

/// Attach stability to a converged state.
pub fn make_pss(
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    x: State5,
    residual: f64,
    so: &StabilityOptions,
) -> Pss {
    let ev = eigenvalues(model, mopts, &x, u, so).unwrap_or_default();
    let (stability, potential_attractor) = if ev.is_empty() {
        (super::Stability::Divergent, false)
    } else {
        classify(&ev, so)
    };
    let max_real_part = ev.first().map(|z| z.0).unwrap_or(f64::NAN);
    Pss {
        state: x,
        residual,
        eigenvalues: ev,
        stability,
        max_real_part,
        potential_attractor,
    }
}

/// With mirror symmetry, make every pair exactly symmetric (and add a
/// partner Newton found only one side of).
fn symmetrise(found: &mut Vec<(State5, f64)>) {
    let mut extra = Vec::new();
    for (x, r) in found.iter() {
        if x.p.abs() < 1e-12 && x.beta.abs() < 1e-12 && x.r.abs() < 1e-12 {
            continue;
        }
        let m = State5 {
            r: -x.r,
            q: x.q,
            alpha: x.alpha,
            beta: -x.beta,
            p: -x.p,
        };
        if !found.iter().any(|(y, _)| same_state(&m, y))
            && !extra.iter().any(|(y, _)| same_state(&m, y))
        {
            extra.push((m, *r));
        }
    }
    found.extend(extra);
}

fn same_state(a: &State5, b: &State5) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * (1.0 + x.abs().max(y.abs()));
    close(a.alpha, b.alpha)
        && close(a.p, b.p)
        && close(a.q, b.q)
        && close(a.r, b.r)
        && close(a.beta, b.beta)
}

/// Real roots of (10) in [-p_lim, p_lim] at which (11)/(12) is small, best first.
fn common_root_guesses(e: &Elimination, p_lim: f64) -> Vec<f64> {
    let roots = e.a.real_roots_in(-p_lim, p_lim);
    let mut scored: Vec<(f64, f64)> = roots
        .into_iter()
        .map(|p| {
            let (v, s) = e.b.eval_with_scale(p);
            (p, if s > 0.0 { v.abs() / s } else { 0.0 })
        })
        .collect();
    scored.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut out: Vec<f64> = scored.iter().filter(|x| x.1 <= 1e-3).map(|x| x.0).collect();
    if out.is_empty() {
        if let Some(b) = scored.first() {
            out.push(b.0);
        }
    }
    out
}

/// Sample points: uniform in [lo, hi] plus every table breakpoint inside.
fn alpha_grid(model: &Model, lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).ceil().max(1.0) as usize;
    let mut g: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    g.extend(
        model
            .breakpoints()
            .into_iter()
            .filter(|a| *a > lo && *a < hi),
    );
    g.sort_by(f64::total_cmp);
    g.dedup_by(|a, b| (*a - *b).abs() < 1e-10);
    g
}

/// All zeros of a continuous scalar function sampled on `grid`: sign changes,
/// plus pairs of zeros (or a tangency) between samples, found by minimising
/// |f| around every discrete local minimum of |f|.
pub(crate) fn scan(f: &mut dyn FnMut(f64) -> f64, grid: &[f64]) -> Vec<f64> {
    let n = grid.len();
    let v: Vec<f64> = grid.iter().map(|&a| f(a)).collect();
    let mut out = Vec::new();
    for i in 0..n {
        if v[i] == 0.0 {
            out.push(grid[i]);
        }
        if i + 1 < n && v[i] * v[i + 1] < 0.0 {
            out.push(brent_root(f, grid[i], grid[i + 1], v[i], v[i + 1]));
        }
    }
    for i in 0..n {
        if !v[i].is_finite() || v[i] == 0.0 {
            continue;
        }
        let l = if i > 0 { v[i - 1] } else { f64::INFINITY };
        let r = if i + 1 < n { v[i + 1] } else { f64::INFINITY };
        let same_l = i == 0 || v[i] * l > 0.0;
        let same_r = i + 1 == n || v[i] * r > 0.0;
        if !(same_l && same_r && v[i].abs() <= l.abs() && v[i].abs() <= r.abs()) {
            continue;
        }
        let a = grid[i.saturating_sub(1)];
        let b = grid[(i + 1).min(n - 1)];
        let s = v[i].signum();
        let (xm, fm) = golden_min(&mut |x| s * f(x), a, b);
        if fm < 0.0 {
            // two zeros around the minimum
            let fa = if i > 0 { v[i - 1] } else { v[i] };
            let fb = if i + 1 < n { v[i + 1] } else { v[i] };
            let (a0, b0) = (grid[i.saturating_sub(1)], grid[(i + 1).min(n - 1)]);
            let fmv = s * fm;
            if fa * fmv < 0.0 {
                out.push(brent_root(f, a0, xm, fa, fmv));
            }
            if fb * fmv < 0.0 {
                out.push(brent_root(f, xm, b0, fmv, fb));
            }
        } else {
            // possible tangency: Newton on the full equations decides
            out.push(xm);
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

/// Brent's root finder on a bracket with f(a) f(b) < 0.
fn brent_root(
    f: &mut dyn FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    mut fb: f64,
) -> f64 {
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc) = (a, fa);
    let mut mflag = true;
    let mut d = 0.0;
    for _ in 0..200 {
        if fb == 0.0 || (b - a).abs() < 1e-15 * (1.0 + b.abs()) {
            break;
        }
        let mut s = if fa != fc && fb != fc {
            a * fb * fc / ((fa - fb) * (fa - fc))
                + b * fa * fc / ((fb - fa) * (fb - fc))
                + c * fa * fb / ((fc - fa) * (fc - fb))
        } else {
            b - fb * (b - a) / (fb - fa)
        };
        let q = (3.0 * a + b) / 4.0;
        let cond1 = !((s > q.min(b)) && (s < q.max(b)));
        let cond2 = mflag && (s - b).abs() >= (b - c).abs() / 2.0;
        let cond3 = !mflag && (s - b).abs() >= (c - d).abs() / 2.0;
        if cond1 || cond2 || cond3 || !s.is_finite() {
            s = 0.5 * (a + b);
            mflag = true;
        } else {
            mflag = false;
        }
        let fs = f(s);
        d = c;
        c = b;
        fc = fb;
        if fa * fs < 0.0 {
            b = s;
            fb = fs;
        } else {
            a = s;
            fa = fs;
        }
        if fa.abs() < fb.abs() {
            std::mem::swap(&mut a, &mut b);
            std::mem::swap(&mut fa, &mut fb);
        }
    }
    b
}

/// Golden-section minimum of f on [a, b] (unimodal assumed), to ~1e-12 relative.
fn golden_min(f: &mut dyn FnMut(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..80 {
        if f1 < 0.0 || f2 < 0.0 {
            break; // found a sign change: enough
        }
        if (b - a).abs() < 1e-12 * (1.0 + a.abs()) {
            break;
        }
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    if f1 < f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

/// Scaled residual: max over equations of |f_i| / max(sum |terms_i|, floor_i).
pub fn scaled_residual(model: &Model, mopts: &ModelOptions, x: &State5, u: &Controls) -> f64 {
    let (f, s) = pss_residual_with_scale(model, mopts, x, u);
    let c = model.coeffs(x.alpha);
    // floor: the size of the terms for a 1e-9 rad (rad/s) perturbation
    let fl = [
        c.n_b.abs() + c.n_p.abs() + c.n_r.abs() + c.n_q.abs() + model.jz.abs(),
        c.m_q.abs() + model.jy.abs() + c.m0.abs(),
        1.0 + c.z0.abs(),
        c.y_b.abs() + c.y_p.abs() + c.y_r.abs() + 1.0,
        c.l_b.abs() + c.l_p.abs() + c.l_r.abs() + c.l_q.abs() + model.jx.abs(),
    ];
    (0..5)
        .map(|i| f[i].abs() / s[i].max(1e-9 * fl[i]).max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max)
}

/// Newton's method on the five PSS equations (1)-(5) with the analytic
/// Jacobian and step halving. Returns the state and its scaled residual when
/// it is below `tol`.
pub fn newton(
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    x0: State5,
    tol: f64,
) -> Option<(State5, f64)> {
    let mut x = x0;
    let res = |x: &State5| -> (Vector5<f64>, f64) {
        let (f, _) = pss_residual_with_scale(model, mopts, x, u);
        (
            Vector5::from_column_slice(&f),
            scaled_residual(model, mopts, x, u),
        )
    };
    let (mut f, mut r) = res(&x);
    for _ in 0..60 {
        if !r.is_finite() {
            return None;
        }
        if r < tol * 1e-4 {
            break;
        }
        let j = jacobian(model, mopts, &x, u, JacobianKind::Pss);
        let jm = Matrix5::from_fn(|i, k| j[i][k]);
        let dx = jm.lu().solve(&(-f))?;
        if dx.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut t = 1.0;
        let mut improved = false;
        for _ in 0..12 {
            let xa = x.to_array();
            let xn = State5::from_array(std::array::from_fn(|k| xa[k] + t * dx[k]));
            let (fnew, rnew) = res(&xn);
            if rnew.is_finite() && (rnew < r || fnew.norm() < f.norm()) {
                x = xn;
                f = fnew;
                r = rnew;
                improved = true;
                break;
            }
            t *= 0.5;
        }
        if !improved {
            break;
        }
        let step = dx.amax();
        if step < 1e-15 * (1.0 + x.to_array().iter().fold(0.0f64, |m, v| m.max(v.abs()))) {
            break;
        }
    }
    if r < tol {
        Some((x, r))
    } else {
        None
    }
}
