//! The complete PSS search for one control setting.

use super::elimination::{eliminate, eliminate_pair, Elimination, Pair, SpuriousAlongSweep};
use super::resultant::{deflated_resultant, deflated_resultant_with_t};
use super::stability::{classify, eigenvalues_from, eigenvalues_from_near, StabilityOptions};
use super::Pss;
use crate::model::equations::{jacobian_at, pss_residual_at, sin_cos, JacobianKind};
use crate::model::{
    CoeffSource, Coeffs, Controls, Curve, FastCoeffs, Model, ModelOptions, State5, DEG,
};
use crate::{range, Error, Result};
use nalgebra::{Matrix5, Vector5};
use serde::{Deserialize, Serialize};

mod bracket;
mod newton;
#[cfg(test)]
mod tests;

use bracket::{alpha_grid, scan, slope_step};
use newton::{near_fold_direction, newton_deflated};

pub(crate) use newton::residuals_at;
pub use newton::{newton, newton_with, scaled_residual, scaled_residual_from};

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
    /// The crate's range checks ([`crate::range`]): an alpha interval of two
    /// increasing angles, a positive step (and at most [`MAX_ALPHA_SAMPLES`]
    /// samples), a positive `p_max_radps` and `residual_tol`.
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = self.alpha_range_deg;
        range::alpha_range_deg("alpha_range_deg", (lo, hi))?;
        range::positive("alpha_step_deg", self.alpha_step_deg)?;
        let n = ((hi - lo) / self.alpha_step_deg).ceil();
        range::at_most("alpha samples", n, MAX_ALPHA_SAMPLES)?;
        range::positive("p_max_radps", self.p_max_radps)?;
        range::positive("residual_tol", self.residual_tol)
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
    /// Coefficients a finite-difference step to the right of each sample, and to
    /// the left of samples on table breakpoints (slope discontinuities) and of the last one.
    plus: Vec<Coeffs>,
    minus: Vec<Option<Coeffs>>,
    /// sin_cos of the sample alphas and of the points beside them.
    sc: Vec<(f64, f64)>,
    sc_plus: Vec<(f64, f64)>,
    sc_minus: Vec<(f64, f64)>,
    /// The model's curves in piecewise-linear form (for evaluations between samples).
    fast: FastCoeffs,
}

impl AlphaScan {
    pub fn new(model: &Model, po: &PssOptions) -> Result<AlphaScan> {
        po.validate()?;
        let lo = po.alpha_range_deg.0 * DEG;
        let hi = po.alpha_range_deg.1 * DEG;
        let grid = alpha_grid(model, lo, hi, po.alpha_step_deg * DEG);
        let fast = FastCoeffs::new(model);
        let coeffs = grid.iter().map(|&a| fast.coeffs(a)).collect();
        let kinks = model.breakpoints();
        let n = grid.len();
        let plus = grid
            .iter()
            .map(|&a| fast.coeffs(a + slope_step(a)))
            .collect();
        let minus = grid
            .iter()
            .enumerate()
            .map(|(i, &a)| {
                let kink = kinks.iter().any(|k| (k - a).abs() < 1e-12);
                (i > 0 && (kink || i + 1 == n)).then(|| fast.coeffs(a - slope_step(a)))
            })
            .collect();
        let sc = grid.iter().map(|a| sin_cos(*a)).collect();
        let sc_plus = grid.iter().map(|a| sin_cos(a + slope_step(*a))).collect();
        let sc_minus = grid.iter().map(|a| sin_cos(a - slope_step(*a))).collect();
        Ok(AlphaScan {
            sc,
            sc_plus,
            sc_minus,
            alpha_range_deg: po.alpha_range_deg,
            alpha_step_deg: po.alpha_step_deg,
            grid,
            coeffs,
            plus,
            minus,
            fast,
        })
    }

    /// The coefficients of `model` (the model this scan was built from), evaluated fast.
    pub fn coeff_source<'a>(&'a self, model: &'a Model) -> CoeffSource<'a> {
        CoeffSource::new(model, &self.fast)
    }

    /// Whether this scan was prepared for the alpha range and step of `po`.
    pub fn matches(&self, po: &PssOptions) -> bool {
        self.alpha_range_deg == po.alpha_range_deg && self.alpha_step_deg == po.alpha_step_deg
    }

    /// Values of `f` at the samples and its one-sided slopes (right, left).
    fn sample(&self, f: &SampleFn) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.grid.len();
        let v: Vec<f64> = (0..n)
            .map(|i| f(&self.coeffs[i], self.grid[i], self.sc[i]))
            .collect();
        let mut g_r = vec![0.0; n];
        let mut g_l = vec![0.0; n];
        for i in 0..n {
            let a = self.grid[i];
            let h = slope_step(a);
            g_r[i] = (f(&self.plus[i], a + h, self.sc_plus[i]) - v[i]) / h;
            g_l[i] = match &self.minus[i] {
                Some(c) => (v[i] - f(c, a - h, self.sc_minus[i])) / h,
                None => g_r[i],
            };
        }
        (v, g_r, g_l)
    }
}

/// A function of the coefficients, alpha and (sin, cos) alpha at a sample.
type SampleFn<'a> = dyn Fn(&Coeffs, f64, (f64, f64)) -> f64 + 'a;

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
    find_all_presampled(sc, model, mopts, u, po, None, &[])
}

/// Samples of the scan function at one control setting, computed by the
/// caller (a sweep, see [`presample_sweep`]): the deflated resultant with the
/// polynomials scaled by their norms at the reference controls `u_ref`
/// (instead of their own), with its one-sided slopes.
#[derive(Debug, Clone)]
pub(crate) struct Presampled {
    v: Vec<f64>,
    g_r: Vec<f64>,
    g_l: Vec<f64>,
    u_ref: Controls,
}

/// The PSS of `set` closest to `x` (rates in 0.1 rad/s, angles in degrees),
/// if within one such unit: its eigenvalues start those of `x`.
fn nearest<'a>(set: &'a [Pss], x: &State5) -> Option<&'a Pss> {
    let d = |y: &State5| {
        let (a, b) = (x.to_array(), y.to_array());
        let w = [10.0, 10.0, 1.0 / DEG, 1.0 / DEG, 10.0];
        (0..5)
            .map(|k| ((a[k] - b[k]) * w[k]).abs())
            .fold(0.0, f64::max)
    };
    set.iter()
        .map(|p| (d(&p.state), p))
        .filter(|(dist, _)| *dist < 1.0)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// [`find_all_in`], with the scan function's samples given (they are used
/// unless the controls are mirror symmetric), and the PSS of a neighbouring
/// setting (a sweep's previous one; may be empty) whose eigenvalues start
/// those of the PSS close to them.
#[inline(never)]
pub(crate) fn find_all_presampled(
    sc: &AlphaScan,
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    po: &PssOptions,
    pre: Option<Presampled>,
    neighbours: &[Pss],
) -> Result<PssSet> {
    po.validate()?;
    if !sc.matches(po) {
        return Err(Error::option(
            "alpha scan",
            "was prepared for another alpha range or step",
        ));
    }
    if ![u.de_rad, u.da_rad, u.dr_rad].iter().all(|x| x.is_finite()) {
        return Err(Error::option("controls", "must be finite"));
    }
    let grid = &sc.grid;
    let mirror = is_mirror_symmetric(model, u);
    let mut evals = 0usize;
    let src = sc.coeff_source(model);
    let pre = pre.filter(|p| !mirror && p.v.len() == grid.len());
    let u_ref = pre.as_ref().map(|p| p.u_ref);

    // R~ with its spurious factor divided out (`spurious_factors`)
    let resultant_at = |e: &Pair| -> f64 {
        if mirror {
            deflated_resultant(
                &e.a.even_part_in_square(),
                &e.b.even_part_in_square(),
                e.a0_free,
                e.b0_free,
            ) / e.spurious[1]
        } else {
            deflated_resultant_with_t(&e.a, &e.b, e.a0_free, e.b0_free, Some((e.t, e.t_scale)))
                / e.spurious[0]
        }
    };

    // the scan function at alpha (refinement between the samples)
    let scan_fn = |a: f64| -> f64 {
        let c = src.coeffs(a);
        let s = sin_cos(a);
        let e = eliminate_pair(model, mopts, &c, a, s, u);
        match &u_ref {
            None => resultant_at(&e),
            Some(ur) => {
                let k = eliminate_pair(model, mopts, &c, a, s, ur).norm_factors();
                e.resultant_scaled(k) / e.spurious[0]
            }
        }
    };
    let (samples, g_r, g_l) = match pre {
        Some(p) => (p.v, p.g_r, p.g_l),
        None => sc.sample(&|c, a, s| resultant_at(&eliminate_pair(model, mopts, c, a, s, u))),
    };
    evals += 2 * samples.len();
    // Degenerate data (e.g. every lateral derivative zero): the resultant vanishes
    // identically, every alpha would be a root and no PSS is isolated. Refuse
    // explicitly instead of refining every interval.
    let zeros = samples.iter().filter(|v| **v == 0.0).count();
    if samples.len() >= 4 && 2 * zeros > samples.len() {
        return Err(Error::invalid(
            "model",
            None,
            format!(
                "the PSS polynomials (10) and (11)/(12) share a root at {zeros} of {} alpha samples: \
                 the lateral-directional derivatives are zero or degenerate, so the PSS are not isolated",
                samples.len()
            ),
        ));
    }
    let mut roots = {
        let mut f = |a: f64| {
            evals += 1;
            scan_fn(a)
        };
        scan(&mut f, grid, &samples, &g_r, &g_l)
    };
    // two sign changes closer than rounding (a pair at a spurious zero of D)
    // give the same guesses twice
    roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + b.abs()));
    let p_lim = po.p_max_radps * 1.05 + 0.1;
    let mut cands = candidates_at(&src, model, mopts, u, &roots, p_lim);
    if mirror {
        trim_candidates(sc, &src, model, mopts, u, &mut cands);
    }

    let mut found = polish(&src, mopts, u, po, cands, mirror);
    if mirror {
        symmetrise(&mut found);
    }
    crate::sort::sort_by(&mut found, |a, b| {
        a.0.p
            .total_cmp(&b.0.p)
            .then(a.0.alpha.total_cmp(&b.0.alpha))
    });
    let states = found
        .into_iter()
        .map(|(x, residual)| {
            let near = nearest(neighbours, &x).map_or(&[][..], |n| &n.eigenvalues[..]);
            make_pss_near(&src, mopts, u, x, residual, &po.stability, near)
        })
        .collect();
    Ok(PssSet {
        states,
        alpha_samples: grid.len(),
        resultant_evals: evals,
    })
}

/// The PSS candidates at the zeros `roots` of the scan function: p from the common-root
/// guesses of (10) and (11)/(12), and from the roots of (11)/(12) where the five
/// equations nearly hold; (q, r, beta) from (7)-(9).
#[inline(never)]
fn candidates_at(
    src: &CoeffSource,
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    roots: &[f64],
    p_lim: f64,
) -> Vec<State5> {
    let mut cands: Vec<State5> = Vec::new();
    for &alpha in roots {
        let c = src.coeffs(alpha);
        let e = eliminate(model, mopts, &c, alpha, u);
        let guesses = common_root_guesses(&e, p_lim);
        let push = |p: f64, cands: &mut Vec<State5>| {
            let (q, r, beta) = e.qrb(p)?;
            let x = State5 {
                r,
                q,
                alpha,
                beta,
                p,
            };
            cands.push(x);
            Some(x)
        };
        for &p in &guesses {
            push(p, &mut cands);
        }
        // Where (10) vanishes identically, or nearly (a symmetric aircraft at
        // alpha = 0 with no constant terms: every numerator (7)-(9) is zero
        // there, so (10) is 0 for every p), its roots say nothing about the
        // common root. The roots of (11)/(12) are tried as well, kept when the
        // five equations (1)-(5) themselves nearly hold there.
        for p in e.b.real_roots_in(-p_lim, p_lim) {
            if guesses
                .iter()
                .any(|g| (g - p).abs() <= 1e-9 * (1.0 + p.abs()))
            {
                continue;
            }
            let Some(x) = push(p, &mut Vec::new()) else {
                continue;
            };
            if residuals_at(model, mopts, &c, &x, u).1 < 1e-6 {
                cands.push(x);
            }
        }
    }
    cands
}

/// With mirror symmetry: the symmetric trims p = r = beta = 0, roots of T(alpha),
/// Eqs. (2)-(3), as candidates.
#[inline(never)]
fn trim_candidates(
    sc: &AlphaScan,
    src: &CoeffSource,
    model: &Model,
    mopts: &ModelOptions,
    u: &Controls,
    cands: &mut Vec<State5>,
) {
    // The symmetric trims p = r = beta = 0: roots of T(alpha), Eqs. (2)-(3).
    let trim = |c: &Coeffs| {
        let m0 = c.m0 + c.m_de * u.de_rad;
        let z0 = c.z0 + c.z_de * u.de_rad + mopts.pss_gravity(model);
        let scale = (m0 * m0 + (c.m_q * z0).powi(2)).sqrt();
        (m0 - c.m_q * z0) / if scale > 0.0 { scale } else { 1.0 }
    };
    let (tv, tg_r, tg_l) = sc.sample(&|c, _, _| trim(c));
    let mut g = |a: f64| trim(&src.coeffs(a));
    let roots = scan(&mut g, &sc.grid, &tv, &tg_r, &tg_l);
    for &alpha in &roots {
        let c = src.coeffs(alpha);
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

/// Newton on (1)-(5) from every candidate, kept inside the search box and once
/// each, and the partners of near-fold pairs by deflated Newton.
#[inline(never)]
fn polish(
    src: &CoeffSource,
    mopts: &ModelOptions,
    u: &Controls,
    po: &PssOptions,
    cands: Vec<State5>,
    mirror: bool,
) -> Vec<(State5, f64)> {
    let lo = po.alpha_range_deg.0 * DEG;
    let hi = po.alpha_range_deg.1 * DEG;
    let mut found: Vec<(State5, f64)> = Vec::new();
    for x0 in cands {
        let Some((x, res)) = newton_with(src, mopts, u, x0, po.residual_tol) else {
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
    // Near a fold two PSS are nearly a double root: Newton from the one
    // candidate may land on either. Where the Jacobian is nearly singular,
    // look for the partner by deflated Newton from both sides.
    let mut partners = Vec::new();
    for (x, _) in &found {
        let Some(v) = near_fold_direction(src, mopts, u, x) else {
            continue;
        };
        for sgn in [1.0, -1.0] {
            let xa = x.to_array();
            let x0 = State5::from_array(std::array::from_fn(|k| xa[k] + sgn * 1e-4 * v[k]));
            if let Some((y, res)) = newton_deflated(src, mopts, u, x0, x, po.residual_tol) {
                let inside =
                    y.alpha >= lo - 1e-9 && y.alpha <= hi + 1e-9 && y.p.abs() <= po.p_max_radps;
                if inside
                    && !found.iter().any(|(z, _)| same_state(&y, z))
                    && !partners.iter().any(|(z, _)| same_state(&y, z))
                {
                    partners.push((y, res));
                }
            }
        }
    }
    found.extend(partners);
    found
}

/// For a sweep over the controls `us` (values `lam` of the swept control, with
/// `at(lambda)` the controls): the scan-function samples of every setting
/// that is not mirror symmetric, by interpolation in the swept control.
/// With the polynomials scaled by factors that do not depend on the control,
/// the deflated resultant is a polynomial in it of degree at most 8 (14 with
/// the qr term), and R~ / E^k of degree 6 (10) where the spurious factor E is
/// a quadratic in the control, so its values at that many + 1 Chebyshev points
/// of the swept range give it exactly (barycentric formula, up to rounding) at
/// every setting: 7 (11) evaluations per alpha sample instead of one per
/// setting. None for a setting (or all) where that would not pay.
#[inline(never)]
pub(crate) fn presample_sweep(
    sc: &AlphaScan,
    model: &Model,
    mopts: &ModelOptions,
    lam: &[f64],
    at: &dyn Fn(f64) -> Controls,
) -> Vec<Option<Presampled>> {
    let mut out: Vec<Option<Presampled>> = vec![None; lam.len()];
    let idx: Vec<usize> = (0..lam.len())
        .filter(|&k| lam[k].is_finite() && !is_mirror_symmetric(model, &at(lam[k])))
        .collect();
    let deg = if mopts.qr_term { 14 } else { 8 };
    if idx.len() < 2 * (deg + 1) {
        return out;
    }
    let lo = idx.iter().map(|&k| lam[k]).fold(f64::INFINITY, f64::min);
    let hi = idx
        .iter()
        .map(|&k| lam[k])
        .fold(f64::NEG_INFINITY, f64::max);
    if hi <= lo {
        return out; // (finite: the settings are filtered)
    }
    let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let u_ref = at(mid);
    let s_of = |l: f64| (l - lo) / (hi - lo);
    // R~ = E^k R^ (`spurious_factors`) with E of degree e_deg in the control,
    // so R^ is a polynomial of degree deg - k e_deg: where E has degree 2 that
    // is 6 (10 with qr) and R^ itself is interpolated, from fewer nodes. Node
    // sets for the three degrees E can have (built when first needed).
    let k_pow = if mopts.qr_term { 2 } else { 1 };
    let mut sets: [Option<Nodes>; 3] = [None, None, None];
    let n = sc.grid.len();
    let mut v = vec![vec![0.0; n]; idx.len()];
    let mut vp = vec![vec![0.0; n]; idx.len()];
    let mut vm = vec![vec![f64::NAN; n]; idx.len()];
    // per sample and offset (value, right, left): the spurious factor still to
    // divide out setting by setting, where R~ rather than R^ was interpolated
    let mut undivided: Vec<[Option<SpuriousAlongSweep>; 3]> = vec![[None; 3]; n];
    let (u_lo, u_hi) = (at(lo), at(hi));
    let mut f = Vec::with_capacity(deg + 1);
    let mut sample =
        |c: &Coeffs, a: f64, sin_cos: (f64, f64), dst: &mut Vec<Vec<f64>>, i: usize| {
            let along = SpuriousAlongSweep::new(model, mopts, c, &u_lo, &u_hi);
            let kr = eliminate_pair(model, mopts, c, a, sin_cos, &u_ref).norm_factors();
            let r_at =
                |u: &Controls| eliminate_pair(model, mopts, c, a, sin_cos, u).resultant_scaled(kr);
            let e_deg = along.degree();
            if e_deg > 0 {
                let set = sets[e_deg].get_or_insert_with(|| {
                    Nodes::new(deg - k_pow * e_deg, mid, half, lam, &idx, at)
                });
                // E^k at the nodes, away from its zeros (else R^ = R~ / E^k loses digits)
                let mut ek = [0.0; 16]; // (at most 15 nodes)
                for (e, (s, _)) in ek.iter_mut().zip(&set.u) {
                    *e = along.e(*s).powi(k_pow as i32);
                }
                let ek = &ek[..set.u.len()];
                let big = ek.iter().fold(0.0f64, |m, e| m.max(e.abs()));
                if big.is_normal() && ek.iter().all(|e| e.abs() >= 1e-3 * big) {
                    f.clear();
                    f.extend(set.u.iter().zip(ek).map(|((_, u), e)| r_at(u) / e));
                    set.interp(&f, dst, i);
                    return None;
                }
            }
            let set = sets[0].get_or_insert_with(|| Nodes::new(deg, mid, half, lam, &idx, at));
            f.clear();
            f.extend(set.u.iter().map(|(_, u)| r_at(u)));
            set.interp(&f, dst, i);
            Some(along)
        };
    for (i, und) in undivided.iter_mut().enumerate() {
        let a = sc.grid[i];
        let h = slope_step(a);
        und[0] = sample(&sc.coeffs[i], a, sc.sc[i], &mut v, i);
        und[1] = sample(&sc.plus[i], a + h, sc.sc_plus[i], &mut vp, i);
        if let Some(c) = &sc.minus[i] {
            und[2] = sample(c, a - h, sc.sc_minus[i], &mut vm, i);
        }
    }
    let qr = mopts.qr_term;
    for (r, &k) in idx.iter().enumerate() {
        let s = s_of(lam[k]);
        let mut g_r = vec![0.0; n];
        let mut g_l = vec![0.0; n];
        for (i, [e, ep, em]) in undivided.iter().enumerate() {
            if let Some(e) = e {
                v[r][i] /= e.factor(s, qr);
            }
            if let Some(e) = ep {
                vp[r][i] /= e.factor(s, qr);
            }
            if let Some(e) = em {
                vm[r][i] /= e.factor(s, qr);
            }
            let h = slope_step(sc.grid[i]);
            g_r[i] = (vp[r][i] - v[r][i]) / h;
            g_l[i] = if sc.minus[i].is_some() {
                (v[r][i] - vm[r][i]) / h
            } else {
                g_r[i]
            };
        }
        out[k] = Some(Presampled {
            v: std::mem::take(&mut v[r]),
            g_r,
            g_l,
            u_ref,
        });
    }
    out
}

/// Chebyshev points of a sweep's range for one polynomial degree: their
/// controls (with s = their position in the range, 0..1) and every
/// setting's barycentric weights.
struct Nodes {
    u: Vec<(f64, Controls)>,
    /// Setting r's weight of node j at `weights[r * u.len() + j]` (one flat
    /// block: `interp` runs for every alpha sample and every setting).
    weights: Vec<f64>,
}

impl Nodes {
    fn new(
        deg: usize,
        mid: f64,
        half: f64,
        lam: &[f64],
        idx: &[usize],
        at: &dyn Fn(f64) -> Controls,
    ) -> Nodes {
        let deg = deg.max(1);
        let x: Vec<f64> = (0..=deg)
            .map(|j| mid + half * (std::f64::consts::PI * j as f64 / deg as f64).cos())
            .collect();
        let w: Vec<f64> = (0..=deg)
            .map(|j| {
                let s = if j % 2 == 0 { 1.0 } else { -1.0 };
                if j == 0 || j == deg {
                    0.5 * s
                } else {
                    s
                }
            })
            .collect();
        let weights = idx
            .iter()
            .flat_map(|&k| {
                let l = lam[k];
                if let Some(j) = x.iter().position(|&xj| xj == l) {
                    return (0..=deg).map(|i| if i == j { 1.0 } else { 0.0 }).collect();
                }
                let t: Vec<f64> = (0..=deg).map(|j| w[j] / (l - x[j])).collect();
                let sum: f64 = t.iter().sum();
                t.iter().map(|v| v / sum).collect::<Vec<f64>>()
            })
            .collect();
        let u = x
            .iter()
            .map(|&xj| ((xj - (mid - half)) / (2.0 * half), at(xj)))
            .collect();
        Nodes { u, weights }
    }

    /// The interpolant of the node values `f` at every setting, into column `i` of `dst`.
    fn interp(&self, f: &[f64], dst: &mut [Vec<f64>], i: usize) {
        // the usual node counts (R^ of degree 6, 10) as fixed-size dot products
        if let Ok(f) = <&[f64; 7]>::try_from(f) {
            return dot_rows(&self.weights, f, dst, i);
        }
        if let Ok(f) = <&[f64; 11]>::try_from(f) {
            return dot_rows(&self.weights, f, dst, i);
        }
        for (row, cf) in dst
            .iter_mut()
            .zip(self.weights.chunks_exact(f.len().max(1)))
        {
            row[i] = cf.iter().zip(f).map(|(c, v)| c * v).sum();
        }
    }
}

/// Row r of `dst`, column i: the dot product of f with the r-th block of N weights.
fn dot_rows<const N: usize>(weights: &[f64], f: &[f64; N], dst: &mut [Vec<f64>], i: usize) {
    for (row, cf) in dst.iter_mut().zip(weights.chunks_exact(N)) {
        row[i] = cf.iter().zip(f).fold(0.0, |s, (c, v)| s + c * v);
    }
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
    make_pss_near(&CoeffSource::plain(model), mopts, u, x, residual, so, &[])
}

/// [`make_pss`] with the coefficients from `src`, for a state near one whose
/// eigenvalues `near` are known (the previous point of a curve, the nearest
/// PSS of a neighbouring setting; empty: none): [`eigenvalues_from_near`].
#[inline(never)]
pub fn make_pss_near(
    src: &CoeffSource,
    mopts: &ModelOptions,
    u: &Controls,
    x: State5,
    residual: f64,
    so: &StabilityOptions,
    near: &[(f64, f64)],
) -> Pss {
    let ev = if near.is_empty() {
        eigenvalues_from(src, mopts, &x, u, so)
    } else {
        eigenvalues_from_near(src, mopts, &x, u, so, near)
    }
    .unwrap_or_default();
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
#[inline(never)]
fn symmetrise(found: &mut Vec<(State5, f64)>) {
    let mut extra = Vec::new();
    let on_mirror = |x: &State5| x.p.abs() < 1e-12 && x.beta.abs() < 1e-12 && x.r.abs() < 1e-12;
    for (x, _) in found.iter_mut() {
        if on_mirror(x) {
            // a symmetric trim: exactly p = r = beta = 0 (not -0, which would sort first)
            (x.p, x.r, x.beta) = (0.0, 0.0, 0.0);
        }
    }
    for (x, r) in found.iter() {
        if on_mirror(x) {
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
#[inline(never)]
fn common_root_guesses(e: &Elimination, p_lim: f64) -> Vec<f64> {
    let roots = e.a.real_roots_in(-p_lim, p_lim);
    let mut scored: Vec<(f64, f64)> = roots
        .into_iter()
        .map(|p| {
            let (v, s) = e.b.eval_with_scale(p);
            (p, if s > 0.0 { v.abs() / s } else { 0.0 })
        })
        .collect();
    crate::sort::sort_by(&mut scored, |a, b| a.1.total_cmp(&b.1));
    let mut out: Vec<f64> = scored.iter().filter(|x| x.1 <= 1e-3).map(|x| x.0).collect();
    if out.is_empty() {
        if let Some(b) = scored.first() {
            out.push(b.0);
        }
    }
    out
}
