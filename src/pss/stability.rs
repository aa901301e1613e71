//! Stability of a PSS: eigenvalues of the linearised first five
//! time-history equations (paper, Eq. 13) and the paper's classification.

use crate::model::equations::{jacobian_at, JacobianKind};
use crate::model::{CoeffSource, Controls, Model, ModelOptions, State5};
use nalgebra::Matrix5;
use serde::{Deserialize, Serialize};

/// The line style classes of the paper's figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stability {
    /// All eigenvalues in the left half-plane (solid line).
    Stable,
    /// A real eigenvalue >= 0 (dotted line): the state diverges.
    Divergent,
    /// Only complex pairs unstable (dashed line).
    Oscillatory,
}

/// Options of the stability analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StabilityOptions {
    /// Use the matrix as printed in the paper (no alpha-dot coupling,
    /// d(beta')/d(alpha) = p + Y') instead of the exact Jacobian. Default false.
    pub paper_matrix: bool,
    /// An oscillatory PSS whose growth rate is at most this (1/s) counts as a
    /// potential attractor ("only a slightly unstable oscillation"). Default 0.1 1/s
    /// (time to double about 7 s).
    pub slight_growth_per_s: f64,
    /// |Im| below this (1/s) counts as a real eigenvalue. Default 1e-7.
    pub real_tol_per_s: f64,
}

impl Default for StabilityOptions {
    fn default() -> Self {
        StabilityOptions {
            paper_matrix: false,
            slight_growth_per_s: 0.1,
            real_tol_per_s: 1e-7,
        }
    }
}

/// Eigenvalues (re, im) of the stability matrix at `x`, sorted by real part
/// descending. None when the QR iteration fails (non-finite input).
pub fn eigenvalues(
    model: &Model,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    so: &StabilityOptions,
) -> Option<Vec<(f64, f64)>> {
    eigenvalues_from(&CoeffSource::plain(model), opts, x, u, so)
}

/// [`eigenvalues`] with the coefficients from `src`.
pub fn eigenvalues_from(
    src: &CoeffSource,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    so: &StabilityOptions,
) -> Option<Vec<(f64, f64)>> {
    let kind = if so.paper_matrix {
        JacobianKind::Paper
    } else {
        JacobianKind::Exact
    };
    let (c, d) = src.coeffs_with_slopes(x.alpha);
    let a = jacobian_at(src.model, opts, &c, &d, x, u, kind);
    eig5(&a)
}

/// Eigenvalues of a 5x5 matrix, sorted by real part descending.
pub fn eig5(a: &[[f64; 5]; 5]) -> Option<Vec<(f64, f64)>> {
    if a.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let m = Matrix5::from_fn(|i, j| a[i][j]);
    let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 10_000)?;
    let ev = schur.complex_eigenvalues();
    let mut v: Vec<(f64, f64)> = ev.iter().map(|z| (z.re, z.im)).collect();
    v.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    Some(v)
}

/// Classify eigenvalues as in the paper's figures; returns the class and
/// whether the PSS is a potential attractor (stable, or oscillatory with growth
/// rate at most `slight_growth_per_s`).
pub fn classify(ev: &[(f64, f64)], so: &StabilityOptions) -> (Stability, bool) {
    let is_real = |z: &(f64, f64)| z.1.abs() <= so.real_tol_per_s * (1.0 + z.0.abs());
    if ev.iter().any(|z| is_real(z) && z.0 >= 0.0) {
        return (Stability::Divergent, false);
    }
    let worst = ev.iter().map(|z| z.0).fold(f64::NEG_INFINITY, f64::max);
    if worst < 0.0 {
        (Stability::Stable, true)
    } else {
        (Stability::Oscillatory, worst <= so.slight_growth_per_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_a_known_matrix() {
        // block diag: [[-1, 2], [-2, -1]] (-1 +- 2i), 0.5, -3, -4
        let mut a = [[0.0; 5]; 5];
        a[0][0] = -1.0;
        a[0][1] = 2.0;
        a[1][0] = -2.0;
        a[1][1] = -1.0;
        a[2][2] = 0.5;
        a[3][3] = -3.0;
        a[4][4] = -4.0;
        let ev = eig5(&a).unwrap();
        assert!((ev[0].0 - 0.5).abs() < 1e-12 && ev[0].1.abs() < 1e-12);
        assert!((ev[1].0 + 1.0).abs() < 1e-12 && (ev[1].1.abs() - 2.0).abs() < 1e-12);
        let so = StabilityOptions::default();
        assert_eq!(classify(&ev, &so).0, Stability::Divergent);
        a[2][2] = -0.5;
        let ev = eig5(&a).unwrap();
        assert_eq!(classify(&ev, &so), (Stability::Stable, true));
        a[0][0] = 0.05;
        a[1][1] = 0.05;
        let ev = eig5(&a).unwrap();
        assert_eq!(classify(&ev, &so), (Stability::Oscillatory, true));
        a[0][0] = 0.5;
        a[1][1] = 0.5;
        let ev = eig5(&a).unwrap();
        assert_eq!(classify(&ev, &so), (Stability::Oscillatory, false));
        a[0][0] = f64::NAN;
        assert!(eig5(&a).is_none());
    }
}
