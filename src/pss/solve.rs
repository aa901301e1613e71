//! The complete PSS search for one control setting.

use super::elimination::{eliminate, Elimination};
use super::resultant::{deflated_resultant, deflated_resultant_with_t};
use super::stability::{classify, eigenvalues, StabilityOptions};
use super::Pss;
use crate::model::equations::{jacobian, pss_residual_at, JacobianKind};
use crate::model::{Coeffs, Controls, Curve, Model, ModelOptions, State5, DEG};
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

/// The alpha samples of a search and the coefficients there. They do not
/// depend on the controls, so a sweep builds this once and reuses it for
/// every control setting.
#[derive(Debug, Clone)]
pub struct AlphaScan {
    alpha_range_deg: (f64, f64),
    alpha_step_deg: f64,
    grid: Vec<f64>,
    coeffs: Vec<Coeffs>,
    /// Table breakpoints inside the range (slope discontinuities).
    kinks: Vec<f64>,
}

impl AlphaScan {
    pub fn new(model: &Model, po: &PssOptions) -> Result<AlphaScan> {
        po.validate()?;
        let lo = po.alpha_range_deg.0 * DEG;
        let hi = po.alpha_range_deg.1 * DEG;
        let grid = alpha_grid(model, lo, hi, po.alpha_step_deg * DEG);
        let coeffs = grid.iter().map(|&a| model.coeffs(a)).collect();
        let kinks = model.breakpoints();
        Ok(AlphaScan {
            kinks,
            alpha_range_deg: po.alpha_range_deg,
            alpha_step_deg: po.alpha_step_deg,
            grid,
            coeffs,
        })
    }
}

/// Find every PSS with alpha in `po.alpha_range_deg` and |p| <= `po.p_max_radps`.
pub fn find_all(
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    po: &PssOptions,
) -> Result<PssSet> {
    let scan = AlphaScan::new(model, po)?;
    find_all_in(&scan, model, mopts, u, po)
}

/// [`find_all`] with a prepared [`AlphaScan`] (built from the same model and options).
pub fn find_all_in(
    sc: &AlphaScan,
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    po: &PssOptions,
) -> Result<PssSet> {
    po.validate()?;
    if sc.alpha_range_deg != po.alpha_range_deg || sc.alpha_step_deg != po.alpha_step_deg {
        return Err(Error::option(
            "alpha scan",
            "was prepared for another alpha range or step",
        ));
    }
    if ![u.de_rad, u.da_rad, u.dr_rad].iter().all(|x| x.is_finite()) {
        return Err(Error::option("controls", "must be finite"));
    }
    let lo = po.alpha_range_deg.0 * DEG;
    let hi = po.alpha_range_deg.1 * DEG;
    let grid = &sc.grid;
    let mirror = is_mirror_symmetric(model, u);
    let mut evals = 0usize;

    let elim_with = |c: &Coeffs, a: f64| -> Elimination { eliminate(model, mopts, c, a, u) };
    let elim_at = |a: f64| -> Elimination { elim_with(&model.coeffs(a), a) };
    let resultant_at = |e: &Elimination| -> f64 {
        if mirror {
            deflated_resultant(
                &e.a.even_part_in_square(),
                &e.b.even_part_in_square(),
                e.a0_free,
                e.b0_free,
            )
        } else {
            deflated_resultant_with_t(&e.a, &e.b, e.a0_free, e.b0_free, Some((e.t, e.t_scale)))
        }
    };

    let samples: Vec<f64> = grid
        .iter()
        .zip(&sc.coeffs)
        .map(|(&a, c)| resultant_at(&elim_with(c, a)))
        .collect();
    evals += samples.len();
    let mut roots = {
        let mut f = |a: f64| {
            evals += 1;
            resultant_at(&elim_at(a))
        };
        scan(&mut f, grid, &samples, &sc.kinks)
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
        let trim = |c: &Coeffs| {
            let m0 = c.m0 + c.m_de * u.de_rad;
            let z0 = c.z0 + c.z_de * u.de_rad + mopts.pss_gravity(model);
            let scale = (m0 * m0 + (c.m_q * z0).powi(2)).sqrt();
            (m0 - c.m_q * z0) / if scale > 0.0 { scale } else { 1.0 }
        };
        let tv: Vec<f64> = sc.coeffs.iter().map(trim).collect();
        let mut g = |a: f64| trim(&model.coeffs(a));
        roots = scan(&mut g, grid, &tv, &sc.kinks);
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
///
/// `kinks` are the grid points where the function may have a slope
/// discontinuity (table breakpoints); the cheap parabola test that skips the
/// refinement of minima that are clearly far from zero is not trusted across them.
pub(crate) fn scan(
    f: &mut dyn FnMut(f64) -> f64,
    grid: &[f64],
    v: &[f64],
    kinks: &[f64],
) -> Vec<f64> {
    let n = grid.len().min(v.len());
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
        let s = v[i].signum();
        if clearly_positive_min(grid, v, i, s, kinks) {
            continue;
        }
        let a = grid[i.saturating_sub(1)];
        let b = grid[(i + 1).min(n - 1)];
        let (xm, fm) = golden_min(&mut |x| s * f(x), a, b);
        if fm < 0.0 {
            // two zeros around the minimum
            let fa = if i > 0 { v[i - 1] } else { v[i] };
            let fb = if i + 1 < n { v[i + 1] } else { v[i] };
            let fmv = s * fm;
            if fa * fmv < 0.0 {
                out.push(brent_root(f, a, xm, fa, fmv));
            }
            if fb * fmv < 0.0 {
                out.push(brent_root(f, xm, b, fmv, fb));
            }
        } else {
            // possible tangency: Newton on the full equations decides
            out.push(xm);
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

/// Whether the sampled local minimum of s*f at `i` (s*f > 0 there) is
/// clearly not hiding a pair of zeros: the parabola through three samples on
/// one smooth piece, which is exact for the quadratic shape of f near a
/// double zero, stays above half the sampled minimum on the window.
fn clearly_positive_min(grid: &[f64], v: &[f64], i: usize, s: f64, kinks: &[f64]) -> bool {
    let n = grid.len().min(v.len());
    let is_kink = |k: usize| kinks.iter().any(|x| (x - grid[k]).abs() < 1e-12);
    let ym = s * v[i];
    // parabola through samples j0 < j1 < j2, minimum over [lo, hi]
    let para_min = |j0: usize, lo: f64, hi: f64| -> f64 {
        let (x0, x1, x2) = (grid[j0], grid[j0 + 1], grid[j0 + 2]);
        let (y0, y1, y2) = (s * v[j0], s * v[j0 + 1], s * v[j0 + 2]);
        let d01 = (y1 - y0) / (x1 - x0);
        let d12 = (y2 - y1) / (x2 - x1);
        let c2 = (d12 - d01) / (x2 - x0);
        let c1 = d01 - c2 * (x0 + x1);
        let c0 = y0 - c1 * x0 - c2 * x0 * x0;
        let q = |x: f64| c0 + c1 * x + c2 * x * x;
        let mut m = q(lo).min(q(hi));
        if c2 > 0.0 {
            let xv = -c1 / (2.0 * c2);
            if xv > lo && xv < hi {
                m = m.min(q(xv));
            }
        }
        m
    };
    // every sub-interval next to i must be covered by a kink-free parabola
    let mut windows: Vec<(usize, f64, f64)> = Vec::new();
    if i > 0 {
        windows.push((i - 1, grid[i - 1], grid[i]));
    }
    if i + 1 < n {
        windows.push((i, grid[i], grid[i + 1]));
    }
    windows.iter().all(|&(left, lo, hi)| {
        // candidate stencils containing [lo, hi]: (left-1, left, left+1) or (left, left+1, left+2)
        let ok = |j0: usize| -> bool {
            j0 + 2 < n && (j0 + 1..j0 + 2).all(|k| !is_kink(k)) && {
                let m = para_min(j0, lo, hi);
                m.is_finite() && m > 0.5 * ym
            }
        };
        (left >= 1 && ok(left - 1)) || ok(left)
    })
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
        // Newton on the five equations polishes afterwards: 1e-12 rad is plenty
        if fb == 0.0 || (b - a).abs() < 1e-12 * (1.0 + b.abs()) {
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

/// Minimum of f on [a, b] by Brent's method (golden section with parabolic
/// steps), stopping early as soon as a negative value is seen (then a sign
/// change is bracketed and that is all the caller needs).
fn golden_min(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let cg = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + cg * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        if fx < 0.0 {
            break;
        }
        let m = 0.5 * (a + b);
        let tol = 1e-10 * (1.0 + x.abs());
        if (x - m).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            let q0 = (x - v) * (fx - fw);
            let mut p = (x - v) * q0 - (x - w) * r;
            let mut q = 2.0 * (q0 - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    d = if x < m { tol } else { -tol };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = cg * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if fu <= fv || v == x || v == w {
                v = u;
                fv = fu;
            }
        }
    }
    (x, fx)
}

/// Scaled residual: max over equations of |f_i| / max(sum |terms_i|, floor_i).
pub fn scaled_residual(model: &Model, mopts: &ModelOptions, x: &State5, u: &Controls) -> f64 {
    residual_eval(model, mopts, x, u).1
}

/// The five residuals and the scaled residual, with one coefficient evaluation.
fn residual_eval(model: &Model, mopts: &ModelOptions, x: &State5, u: &Controls) -> ([f64; 5], f64) {
    let c = model.coeffs(x.alpha);
    let (f, s) = pss_residual_at(model, mopts, &c, x, u);
    // floor: the size of the terms for a 1e-9 rad (rad/s) perturbation
    let fl = [
        c.n_b.abs() + c.n_p.abs() + c.n_r.abs() + c.n_q.abs() + model.jz.abs(),
        c.m_q.abs() + model.jy.abs() + c.m0.abs(),
        1.0 + c.z0.abs(),
        c.y_b.abs() + c.y_p.abs() + c.y_r.abs() + 1.0,
        c.l_b.abs() + c.l_p.abs() + c.l_r.abs() + c.l_q.abs() + model.jx.abs(),
    ];
    let r = (0..5)
        .map(|i| f[i].abs() / s[i].max(1e-9 * fl[i]).max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max);
    (f, r)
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
        let (f, r) = residual_eval(model, mopts, x, u);
        (Vector5::from_column_slice(&f), r)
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
