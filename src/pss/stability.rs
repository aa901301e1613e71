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
    if let Some(ev) = hqr5(a) {
        let mut v = ev.to_vec();
        crate::sort::sort_by(&mut v, |x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
        return Some(v);
    }
    eig5_schur(a)
}

/// [`eig5`] by nalgebra's Schur decomposition (also computes the Schur vectors).
pub fn eig5_schur(a: &[[f64; 5]; 5]) -> Option<Vec<(f64, f64)>> {
    if a.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let m = Matrix5::from_fn(|i, j| a[i][j]);
    let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 10_000)?;
    let ev = schur.complex_eigenvalues();
    let mut v: Vec<(f64, f64)> = ev.iter().map(|z| (z.re, z.im)).collect();
    crate::sort::sort_by(&mut v, |x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    Some(v)
}

/// Eigenvalues only (no Schur vectors) of a finite 5x5 matrix: scaling by
/// the largest entry, Householder reduction to Hessenberg form, and the
/// Francis double-shift QR iteration (EISPACK `hqr`). None when it does not
/// converge (the caller then uses the Schur decomposition).
#[allow(clippy::needless_range_loop)] // index arithmetic as in the reference algorithm
fn hqr5(a0: &[[f64; 5]; 5]) -> Option<[(f64, f64); 5]> {
    const N: usize = 5;
    let amax = a0.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if amax == 0.0 {
        return Some([(0.0, 0.0); N]);
    }
    // 1-based copy, scaled
    let mut a = [[0.0f64; N + 1]; N + 1];
    for i in 0..N {
        for j in 0..N {
            a[i + 1][j + 1] = a0[i][j] / amax;
        }
    }
    // Householder reduction to upper Hessenberg form
    for k in 1..N - 2 + 1 {
        let mut norm2 = 0.0;
        for i in k + 1..N + 1 {
            norm2 += a[i][k] * a[i][k];
        }
        if norm2 == 0.0 {
            continue;
        }
        let x0 = a[k + 1][k];
        let alpha = -norm2.sqrt().copysign(x0);
        let mut v = [0.0f64; N + 1];
        for i in k + 1..N + 1 {
            v[i] = a[i][k];
        }
        v[k + 1] -= alpha;
        let vv: f64 = (k + 1..N + 1).map(|i| v[i] * v[i]).sum();
        if vv == 0.0 {
            continue;
        }
        let beta = 2.0 / vv;
        for j in 1..N + 1 {
            let s: f64 = (k + 1..N + 1).map(|i| v[i] * a[i][j]).sum();
            let f = beta * s;
            for i in k + 1..N + 1 {
                a[i][j] -= f * v[i];
            }
        }
        for row in a.iter_mut().skip(1) {
            let s: f64 = (k + 1..N + 1).map(|j| row[j] * v[j]).sum();
            let f = beta * s;
            for j in k + 1..N + 1 {
                row[j] -= f * v[j];
            }
        }
        a[k + 1][k] = alpha;
        for row in a.iter_mut().skip(k + 2) {
            row[k] = 0.0;
        }
    }
    let mut anorm = 0.0;
    for i in 1..N + 1 {
        for j in (i.max(2) - 1)..N + 1 {
            anorm += a[i][j].abs();
        }
    }
    let mut wr = [0.0f64; N + 1];
    let mut wi = [0.0f64; N + 1];
    let sign = |a: f64, b: f64| if b >= 0.0 { a.abs() } else { -a.abs() };
    let mut nn = N as isize;
    let mut t = 0.0;
    let (mut x, mut y, mut z, mut w);
    while nn >= 1 {
        let mut its = 0;
        loop {
            let n = nn as usize;
            let mut l = n;
            while l >= 2 {
                let mut s = a[l - 1][l - 1].abs() + a[l][l].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[l][l - 1].abs() + s == s {
                    a[l][l - 1] = 0.0;
                    break;
                }
                l -= 1;
            }
            x = a[n][n];
            if l == n {
                wr[n] = x + t;
                wi[n] = 0.0;
                nn -= 1;
            } else {
                y = a[n - 1][n - 1];
                w = a[n][n - 1] * a[n - 1][n];
                if l == n - 1 {
                    let p = 0.5 * (y - x);
                    let q = p * p + w;
                    z = q.abs().sqrt();
                    x += t;
                    if q >= 0.0 {
                        z = p + sign(z, p);
                        wr[n - 1] = x + z;
                        wr[n] = x + z;
                        if z != 0.0 {
                            wr[n] = x - w / z;
                        }
                        wi[n - 1] = 0.0;
                        wi[n] = 0.0;
                    } else {
                        wr[n - 1] = x + p;
                        wr[n] = x + p;
                        wi[n - 1] = -z;
                        wi[n] = z;
                    }
                    nn -= 2;
                } else {
                    if its == 60 {
                        return None;
                    }
                    if its % 10 == 0 && its > 0 {
                        // exceptional shift
                        t += x;
                        for i in 1..n + 1 {
                            a[i][i] -= x;
                        }
                        let s = a[n][n - 1].abs() + a[n - 1][n - 2].abs();
                        x = 0.75 * s;
                        y = x;
                        w = -0.4375 * s * s;
                    }
                    its += 1;
                    let (mut p, mut q, mut r);
                    let mut m = n - 2;
                    loop {
                        z = a[m][m];
                        r = x - z;
                        let s = y - z;
                        p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
                        q = a[m + 1][m + 1] - z - r - s;
                        r = a[m + 2][m + 1];
                        let s = p.abs() + q.abs() + r.abs();
                        p /= s;
                        q /= s;
                        r /= s;
                        if m == l {
                            break;
                        }
                        let u = a[m][m - 1].abs() * (q.abs() + r.abs());
                        let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
                        if u + v == v {
                            break;
                        }
                        m -= 1;
                    }
                    for i in m + 2..n + 1 {
                        a[i][i - 2] = 0.0;
                        if i != m + 2 {
                            a[i][i - 3] = 0.0;
                        }
                    }
                    let mut k = m;
                    while k < n {
                        if k != m {
                            p = a[k][k - 1];
                            q = a[k + 1][k - 1];
                            r = 0.0;
                            if k != n - 1 {
                                r = a[k + 2][k - 1];
                            }
                            x = p.abs() + q.abs() + r.abs();
                            if x != 0.0 {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        let s = sign((p * p + q * q + r * r).sqrt(), p);
                        if s != 0.0 {
                            if k == m {
                                if l != m {
                                    a[k][k - 1] = -a[k][k - 1];
                                }
                            } else {
                                a[k][k - 1] = -s * x;
                            }
                            p += s;
                            x = p / s;
                            y = q / s;
                            z = r / s;
                            q /= p;
                            r /= p;
                            for j in k..n + 1 {
                                p = a[k][j] + q * a[k + 1][j];
                                if k != n - 1 {
                                    p += r * a[k + 2][j];
                                    a[k + 2][j] -= p * z;
                                }
                                a[k + 1][j] -= p * y;
                                a[k][j] -= p * x;
                            }
                            let mmin = if n < k + 3 { n } else { k + 3 };
                            for row in a[l..mmin + 1].iter_mut() {
                                p = x * row[k] + y * row[k + 1];
                                if k != n - 1 {
                                    p += z * row[k + 2];
                                    row[k + 2] -= p * r;
                                }
                                row[k + 1] -= p * q;
                                row[k] -= p;
                            }
                        }
                        k += 1;
                    }
                }
            }
            if !(nn >= 1 && (l as isize) < nn - 1) {
                break;
            }
        }
    }
    let mut out = [(0.0, 0.0); N];
    for i in 0..N {
        if !(wr[i + 1].is_finite() && wi[i + 1].is_finite()) {
            return None;
        }
        out[i] = (wr[i + 1] * amax, wi[i + 1] * amax);
    }
    Some(out)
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
    fn hqr_eigenvalues_equal_the_schur_decomposition() {
        // deterministic pseudo-random matrices of several kinds
        let mut rnd = crate::testutil::uniform(12345);
        for case in 0..3000 {
            let mut a = [[0.0; 5]; 5];
            for row in a.iter_mut() {
                for v in row.iter_mut() {
                    *v = rnd() * if case % 3 == 0 { 100.0 } else { 1.0 };
                }
            }
            if case % 4 == 1 {
                // block structure and exact zeros, as in the stability matrices
                a[2][0] = 0.0;
                a[1][3] = 0.0;
                a[2][1] = 1.0;
            }
            if case % 5 == 2 {
                a[4] = [0.0; 5];
            }
            let h = hqr5(&a).expect("converges");
            let mut h = h.to_vec();
            h.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
            let s = eig5_schur(&a).unwrap();
            let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for (x, y) in h.iter().zip(&s) {
                assert!(
                    (x.0 - y.0).abs() + (x.1 - y.1).abs() < 1e-8 * scale,
                    "case {case}: {h:?} {s:?}"
                );
            }
        }
        // the PSS stability matrices of a sweep
        let ac = crate::parse_aircraft(crate::presets::preset("paper-fighter").unwrap()).unwrap();
        let po = crate::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        };
        let mo = crate::model::ModelOptions::default();
        let mut n = 0;
        for k in 0..=30 {
            let u = Controls::from_deg(4.0, k as f64, 0.0);
            for p in crate::pss::find_all(&ac.model, &mo, &u, &po)
                .unwrap()
                .states
            {
                let j = crate::model::equations::jacobian(
                    &ac.model,
                    &mo,
                    &p.state,
                    &u,
                    JacobianKind::Exact,
                );
                let s = eig5_schur(&j).unwrap();
                let so = StabilityOptions::default();
                assert_eq!(classify(&p.eigenvalues, &so), classify(&s, &so));
                for (x, y) in p.eigenvalues.iter().zip(&s) {
                    assert!((x.0 - y.0).abs() + (x.1 - y.1).abs() < 1e-9 * (1.0 + y.0.abs()));
                }
                n += 1;
            }
        }
        assert!(n > 100);
    }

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
