//! The start of an orbit family: a Hopf point refined on the field's own
//! equations (equilibrium by Newton, the critical pair's real part to zero by
//! secant in the control), its frequency and critical eigenvector.

use super::shoot::eigenvalues;
use super::Field;
use nalgebra::{DMatrix, Matrix5, Vector5};

/// A refined Hopf point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HopfPoint {
    pub x: [f64; 5],
    pub lambda: f64,
    /// Imaginary part of the critical pair, rad/s.
    pub omega: f64,
    /// d Re(eigenvalue) / d lambda of the critical pair (transversality), 1/(s rad).
    pub dsigma_dlambda: f64,
    /// Critical eigenvector v = a + i b with J a = -omega b, J b = omega a, a orthogonal to b.
    pub a: [f64; 5],
    pub b: [f64; 5],
}

/// Equilibrium f(x, lambda) = 0 by Newton from `x0`.
pub fn equilibrium<F: Field>(f: &F, x0: &[f64; 5], lambda: f64) -> Option<[f64; 5]> {
    let mut x = *x0;
    for _ in 0..30 {
        let r = Vector5::from(f.rhs(&x, lambda));
        let j = f.jac(&x, lambda);
        let jm = Matrix5::from_fn(|i, k| j[i][k]);
        let dx = jm.lu().solve(&r)?;
        for i in 0..5 {
            x[i] -= dx[i];
        }
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        if dx.amax() <= 1e-14 * (1.0 + x.iter().fold(0.0f64, |m, v| m.max(v.abs()))) {
            return Some(x);
        }
    }
    let r = f.rhs(&x, lambda);
    (r.iter().fold(0.0f64, |m, v| m.max(v.abs())) < 1e-10).then_some(x)
}

/// The complex pair (re, im > 0) of J(x, lambda) closest to frequency `omega_near`
/// (or the one with the smallest |re| when `omega_near` is None).
pub fn critical_pair<F: Field>(
    f: &F,
    x: &[f64; 5],
    lambda: f64,
    omega_near: Option<f64>,
) -> Option<(f64, f64)> {
    let ev = eigenvalues(&f.jac(x, lambda))?;
    ev.into_iter().filter(|e| e.1 > 1e-9).min_by(|a, b| {
        let key = |e: &(f64, f64)| match omega_near {
            Some(w) => (e.1 - w).abs() + e.0.abs(),
            None => e.0.abs(),
        };
        key(a).total_cmp(&key(b))
    })
}

/// Refine a Hopf point near (x0, lambda0). None when no complex pair is found
/// or the real part does not reach zero (no convergence within 40 secant steps).
pub fn refine<F: Field>(f: &F, x0: &[f64; 5], lambda0: f64) -> Option<HopfPoint> {
    let sigma_at = |x: &[f64; 5], l: f64, w: Option<f64>| -> Option<([f64; 5], f64, f64)> {
        let xe = equilibrium(f, x, l)?;
        let (re, im) = critical_pair(f, &xe, l, w)?;
        Some((xe, re, im))
    };
    let (mut x1, mut s1, mut w1) = sigma_at(x0, lambda0, None)?;
    let mut l1 = lambda0;
    let mut l0 = lambda0 + 1e-6 * (1.0 + lambda0.abs());
    let (mut x_0, mut s0, _) = sigma_at(&x1, l0, Some(w1))?;
    let mut slope = (s1 - s0) / (l1 - l0);
    for _ in 0..40 {
        if s1.abs() < 1e-13 {
            break;
        }
        if s1 == s0 {
            return None;
        }
        let l2 = l1 - s1 * (l1 - l0) / (s1 - s0);
        if !l2.is_finite() {
            return None;
        }
        let (x2, s2, w2) = sigma_at(&x1, l2, Some(w1))?;
        slope = (s2 - s1) / (l2 - l1);
        (l0, s0, x_0) = (l1, s1, x1);
        (l1, s1, x1, w1) = (l2, s2, x2, w2);
        if (l1 - l0).abs() < 1e-15 * (1.0 + l1.abs()) {
            break;
        }
    }
    let _ = x_0;
    if s1.abs() > 1e-9 {
        return None;
    }
    let j = f.jac(&x1, l1);
    let (a, b) = eigenvector(&j, w1)?;
    Some(HopfPoint {
        x: x1,
        lambda: l1,
        omega: w1,
        dsigma_dlambda: slope,
        a,
        b,
    })
}

/// Real and imaginary parts (a, b) of the eigenvector of `j` for i omega, as the
/// null space of [[J, omega I], [-omega I, J]], rotated so that a is orthogonal
/// to b, scaled to |a|^2 + |b|^2 = 2.
pub fn eigenvector(j: &[[f64; 5]; 5], omega: f64) -> Option<([f64; 5], [f64; 5])> {
    let mut m = DMatrix::zeros(10, 10);
    for i in 0..5 {
        for k in 0..5 {
            m[(i, k)] = j[i][k];
            m[(5 + i, 5 + k)] = j[i][k];
        }
        m[(i, 5 + i)] = omega;
        m[(5 + i, i)] = -omega;
    }
    let svd = nalgebra::linalg::SVD::try_new(m, false, true, f64::EPSILON, 1000)?;
    let (imin, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let vt = svd.v_t?;
    let a: [f64; 5] = std::array::from_fn(|i| vt[(imin, i)]);
    let b: [f64; 5] = std::array::from_fn(|i| vt[(imin, 5 + i)]);
    let dot = |u: &[f64; 5], v: &[f64; 5]| (0..5).map(|i| u[i] * v[i]).sum::<f64>();
    let th = 0.5 * (-2.0 * dot(&a, &b)).atan2(dot(&a, &a) - dot(&b, &b));
    let (s, c) = th.sin_cos();
    let a2: [f64; 5] = std::array::from_fn(|i| a[i] * c - b[i] * s);
    let b2: [f64; 5] = std::array::from_fn(|i| a[i] * s + b[i] * c);
    let n = ((dot(&a2, &a2) + dot(&b2, &b2)) / 2.0).sqrt();
    if !(n.is_finite() && n > 0.0) {
        return None;
    }
    Some((a2.map(|v| v / n), b2.map(|v| v / n)))
}
