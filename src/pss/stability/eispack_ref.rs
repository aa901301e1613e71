//! The reference for the eigenvalue tests: the EISPACK `hqr` port that `eig5`
//! used before, kept only to compare against (1-based indices as in EISPACK).
#![allow(clippy::needless_range_loop)] // index arithmetic as in the reference algorithm

const N: usize = 5;

/// A 5x5 matrix with 1-based indices (row and column 0 unused), as in EISPACK.
type Mat1 = [[f64; N + 1]; N + 1];

/// `|a|` with the sign of `b` (Fortran's SIGN).
fn sign(a: f64, b: f64) -> f64 {
    if b >= 0.0 {
        a.abs()
    } else {
        -a.abs()
    }
}

/// The reference: the EISPACK `hqr` port eig5 used before (1-based indices).
/// Eigenvalues only (no Schur vectors) of a finite 5x5 matrix: scaling by
/// the largest entry, Householder reduction to Hessenberg form, and the
/// Francis double-shift QR iteration (EISPACK `hqr`). None when it does not
/// converge (the caller then uses the Schur decomposition).
pub(crate) fn hqr5_eispack(a0: &[[f64; 5]; 5]) -> Option<[(f64, f64); 5]> {
    let amax = a0.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if amax == 0.0 {
        return Some([(0.0, 0.0); N]);
    }
    // 1-based copy, scaled
    let mut a: Mat1 = [[0.0f64; N + 1]; N + 1];
    for i in 0..N {
        for j in 0..N {
            a[i + 1][j + 1] = a0[i][j] / amax;
        }
    }
    hessenberg(&mut a);
    let (wr, wi) = hqr(&mut a)?;
    let mut out = [(0.0, 0.0); N];
    for i in 0..N {
        if !(wr[i + 1].is_finite() && wi[i + 1].is_finite()) {
            return None;
        }
        out[i] = (wr[i + 1] * amax, wi[i + 1] * amax);
    }
    Some(out)
}

/// Householder reduction of `a` to upper Hessenberg form, in place.
fn hessenberg(a: &mut Mat1) {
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
}

/// The eigenvalues (real and imaginary parts, 1-based) of the Hessenberg matrix `a`
/// by the Francis double-shift QR iteration (EISPACK `hqr`); None after 60
/// iterations on one eigenvalue.
fn hqr(a: &mut Mat1) -> Option<([f64; N + 1], [f64; N + 1])> {
    let mut anorm = 0.0;
    for i in 1..N + 1 {
        for j in (i.max(2) - 1)..N + 1 {
            anorm += a[i][j].abs();
        }
    }
    let mut wr = [0.0f64; N + 1];
    let mut wi = [0.0f64; N + 1];
    let mut nn = N as isize;
    let mut t = 0.0;
    while nn >= 1 {
        let mut its = 0;
        loop {
            let n = nn as usize;
            let l = small_subdiagonal(a, n, anorm);
            let mut x = a[n][n];
            if l == n {
                // one root found
                wr[n] = x + t;
                wi[n] = 0.0;
                nn -= 1;
            } else {
                let mut y = a[n - 1][n - 1];
                let mut w = a[n][n - 1] * a[n - 1][n];
                if l == n - 1 {
                    // two roots found
                    let ((r1, i1), (r2, i2)) = root_pair(x, y, w, t);
                    (wr[n - 1], wi[n - 1], wr[n], wi[n]) = (r1, i1, r2, i2);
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
                    let (m, pqr) = shift_start(a, n, l, (x, y, w));
                    double_shift_sweep(a, n, l, m, pqr);
                }
            }
            if !(nn >= 1 && (l as isize) < nn - 1) {
                break;
            }
        }
    }
    Some((wr, wi))
}

/// The start `l` of the active block ending at row `n`: the last negligible
/// subdiagonal element (set to zero), or 1.
fn small_subdiagonal(a: &mut Mat1, n: usize, anorm: f64) -> usize {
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
    l
}

/// The two eigenvalues of the trailing 2x2 block (`x` = a[n][n], `y` = a[n-1][n-1],
/// `w` = a[n][n-1] a[n-1][n]), shifted back by `t`: ((wr, wi) of n-1, (wr, wi) of n).
fn root_pair(x: f64, y: f64, w: f64, t: f64) -> ((f64, f64), (f64, f64)) {
    let p = 0.5 * (y - x);
    let q = p * p + w;
    let z = q.abs().sqrt();
    let x = x + t;
    if q >= 0.0 {
        let z = p + sign(z, p);
        let mut wr_n = x + z;
        if z != 0.0 {
            wr_n = x - w / z;
        }
        ((x + z, 0.0), (wr_n, 0.0))
    } else {
        ((x + p, -z), (x + p, z))
    }
}

/// The row `m` where the double-shift QR step on rows l..n starts (two consecutive
/// small subdiagonal elements), with the first column (p, q, r) of the shifted
/// matrix there, scaled; `(x, y, w)`: the shifts' data.
fn shift_start(
    a: &Mat1,
    n: usize,
    l: usize,
    (x, y, w): (f64, f64, f64),
) -> (usize, (f64, f64, f64)) {
    let (mut p, mut q, mut r);
    let mut m = n - 2;
    loop {
        let z = a[m][m];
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
    (m, (p, q, r))
}

/// The double-shift QR step on rows l..n from row `m` (first column `(p, q, r)`):
/// Householder reflections chasing the bulge down the Hessenberg matrix.
fn double_shift_sweep(a: &mut Mat1, n: usize, l: usize, m: usize, (p, q, r): (f64, f64, f64)) {
    let (mut p, mut q, mut r) = (p, q, r);
    for i in m + 2..n + 1 {
        a[i][i - 2] = 0.0;
        if i != m + 2 {
            a[i][i - 3] = 0.0;
        }
    }
    // x is read (at k > m) only after it is set at the same k
    let mut x = 0.0;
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
            let y = q / s;
            let z = r / s;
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
