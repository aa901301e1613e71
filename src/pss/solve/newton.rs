//! Residuals of the five PSS equations (1)-(5) and Newton's method on them (plain and
//! deflated next to a fold).

use super::*;

/// Scaled residual: max over equations of |f_i| / max(sum |terms_i|, floor_i).
pub fn scaled_residual(model: &Model, mopts: &ModelOptions, x: &State5, u: &Controls) -> f64 {
    residual_eval(&CoeffSource::plain(model), mopts, x, u).1
}

/// [`scaled_residual`] with the coefficients from `src`.
pub fn scaled_residual_from(
    src: &CoeffSource,
    mopts: &ModelOptions,
    x: &State5,
    u: &Controls,
) -> f64 {
    residual_eval(src, mopts, x, u).1
}

/// The five residuals and the scaled residual, with one coefficient evaluation.
pub(super) fn residual_eval(
    src: &CoeffSource,
    mopts: &ModelOptions,
    x: &State5,
    u: &Controls,
) -> ([f64; 5], f64) {
    residuals_at(src.model, mopts, &src.coeffs(x.alpha), x, u)
}

/// [`residual_eval`] with the coefficients at `x.alpha` given.
pub(crate) fn residuals_at(
    model: &Model,
    mopts: &ModelOptions,
    c: &Coeffs,
    x: &State5,
    u: &Controls,
) -> ([f64; 5], f64) {
    let (f, s) = pss_residual_at(model, mopts, c, x, u);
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

/// When the PSS Jacobian at `x` is nearly singular (a fold is close), the unit
/// direction of its smallest singular value.
#[inline(never)]
pub(super) fn near_fold_direction(
    src: &CoeffSource,
    mopts: &ModelOptions,
    u: &Controls,
    x: &State5,
) -> Option<[f64; 5]> {
    let j = pss_jacobian(src, mopts, x, u);
    let m = Matrix5::from_fn(|i, k| j[i][k]);
    // Cheap exact test first: smin >= 1 / |J^-1|_F and smax <= |J|_F, so a
    // Frobenius condition number below 1e3 proves smin > 1e-3 smax (no SVD).
    if let Some(inv) = m.try_inverse() {
        if inv.iter().all(|v| v.is_finite()) && m.norm() * inv.norm() < 1e3 {
            return None;
        }
    }
    let svd = nalgebra::linalg::SVD::try_new(m, false, true, f64::EPSILON, 200)?;
    let sv = &svd.singular_values;
    let (imin, smin) = sv.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1))?;
    let smax = sv.iter().copied().fold(0.0, f64::max);
    if smax.is_nan() || smax <= 0.0 || *smin > 1e-3 * smax {
        return None;
    }
    let vt = svd.v_t?;
    Some(std::array::from_fn(|k| vt[(imin, k)]))
}

/// Newton on the deflated system M(x) F(x) = 0, M = 1/|x - avoid|^2 + 1, which
/// has the roots of F except `avoid`: finds a second PSS next to a known one.
#[inline(never)]
pub(super) fn newton_deflated(
    src: &CoeffSource,
    mopts: &ModelOptions,
    u: &Controls,
    x0: State5,
    avoid: &State5,
    tol: f64,
) -> Option<(State5, f64)> {
    let av = avoid.to_array();
    let mut x = x0;
    for _ in 0..60 {
        let (f, r) = residual_eval(src, mopts, &x, u);
        let xa = x.to_array();
        let d: [f64; 5] = std::array::from_fn(|k| xa[k] - av[k]);
        let nd2: f64 = d.iter().map(|v| v * v).sum();
        if nd2 < 1e-24 {
            return None;
        }
        if r < tol * 1e-4 {
            break;
        }
        let m = 1.0 / nd2 + 1.0;
        let gm: [f64; 5] = std::array::from_fn(|k| -2.0 * d[k] / (nd2 * nd2));
        let j = pss_jacobian(src, mopts, &x, u);
        let jg = Matrix5::from_fn(|i, k| m * j[i][k] + f[i] * gm[k]);
        let rhs = Vector5::from_fn(|i, _| -m * f[i]);
        let dx = crate::linalg::solve_mat(&jg, &rhs)?;
        if dx.iter().any(|v| !v.is_finite()) {
            return None;
        }
        x = State5::from_array(std::array::from_fn(|k| xa[k] + dx[k]));
    }
    let (_, r) = residual_eval(src, mopts, &x, u);
    (r < tol && !same_state(&x, avoid)).then_some((x, r))
}

/// The PSS Jacobian with the coefficients from `src`.
pub(super) fn pss_jacobian(
    src: &CoeffSource,
    mopts: &ModelOptions,
    x: &State5,
    u: &Controls,
) -> [[f64; 5]; 5] {
    let (c, d) = src.coeffs_with_slopes(x.alpha);
    jacobian_at(src.model, mopts, &c, &d, x, u, JacobianKind::Pss)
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
    newton_with(&CoeffSource::plain(model), mopts, u, x0, tol)
}

/// [`newton`] with the coefficients from `src`.
pub fn newton_with(
    src: &CoeffSource,
    mopts: &ModelOptions,
    u: &Controls,
    x0: State5,
    tol: f64,
) -> Option<(State5, f64)> {
    let mut x = x0;
    let res = |x: &State5| -> (Vector5<f64>, f64) {
        let (f, r) = residual_eval(src, mopts, x, u);
        (Vector5::from_column_slice(&f), r)
    };
    let (mut f, mut r) = res(&x);
    // residuals of the last ten iterations (a ring)
    let mut hist = [f64::INFINITY; 10];
    for it in 0..60 {
        if !r.is_finite() {
            return None;
        }
        if r < tol * 1e-4 {
            break;
        }
        // Stalled: less than halved in ten iterations, far from converged
        // (damped steps creeping along a valley of |F|). Starts that end so
        // were a third of a search's Newton work and found nothing.
        let ten_ago = std::mem::replace(&mut hist[it % 10], r);
        if r > 0.5 * ten_ago && r > 1e3 * tol {
            break;
        }
        let j = pss_jacobian(src, mopts, &x, u);
        let jm = Matrix5::from_fn(|i, k| j[i][k]);
        let dx = crate::linalg::solve_mat(&jm, &(-f))?;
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
