//! Stability of a PSS: eigenvalues of the linearised first five
//! time-history equations (paper, Eq. 13) and the paper's classification.
//!
//! Eigenvalues of the 5x5 matrices ([`eig5`]): Householder reduction to Hessenberg
//! form (scaled by a power of two), a rough Francis QR iteration without Schur
//! vectors for starting points, each eigenvalue polished by Newton's method on
//! det(H - z I) (Hyman's method, deflated by the ones already found) and the set
//! accepted only when the five are apart and sum to the trace; otherwise the full
//! QR iteration (LAPACK `dlahqr`), and nalgebra's Schur decomposition where that
//! does not converge. [`eig5_near`] starts Newton from known eigenvalues of a
//! nearby matrix instead (the previous point of a branch) and skips the QR pass.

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

impl StabilityOptions {
    /// The stability matrix these options ask for.
    pub fn jacobian_kind(&self) -> JacobianKind {
        if self.paper_matrix {
            JacobianKind::Paper
        } else {
            JacobianKind::Exact
        }
    }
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
    eig5(&stability_matrix(src, opts, x, u, so))
}

/// The 5x5 stability matrix at `x`: the exact Jacobian, or the paper's printed one.
fn stability_matrix(
    src: &CoeffSource,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    so: &StabilityOptions,
) -> Mat5 {
    let (c, d) = src.coeffs_with_slopes(x.alpha);
    jacobian_at(src.model, opts, &c, &d, x, u, so.jacobian_kind())
}

/// A 5x5 matrix, rows first.
type Mat5 = [[f64; 5]; 5];

/// [`eigenvalues_from`] for a state close to one whose eigenvalues `near` are
/// known (the previous point of a continuation path): [`eig5_near`].
pub fn eigenvalues_from_near(
    src: &CoeffSource,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    so: &StabilityOptions,
    near: &[(f64, f64)],
) -> Option<Vec<(f64, f64)>> {
    eig5_near(&stability_matrix(src, opts, x, u, so), near)
}

/// Eigenvalues of a 5x5 matrix, sorted by real part descending (conjugate
/// pairs: positive imaginary part first). None when an entry is not finite.
pub fn eig5(a: &Mat5) -> Option<Vec<(f64, f64)>> {
    eig5_array(a).map(|ev| ev.to_vec())
}

/// [`eig5`] without allocating: the five eigenvalues in the same order.
pub fn eig5_array(a: &Mat5) -> Option<[(f64, f64); 5]> {
    eig5_with(a, None)
}

/// [`eig5_array`] (`near` None) and [`eig5_near_array`]. The Hessenberg form,
/// scaled by a power of two; Newton's method ([`newton_hess`]) from `near`, or
/// where that is not accepted (or without `near`) from the eigenvalues of a rough
/// QR iteration (deflating at [`LOOSE`]); where that is not accepted either, the
/// QR iteration; where that does not converge, nalgebra's Schur decomposition.
fn eig5_with(a: &Mat5, near: Option<&[(f64, f64)]>) -> Option<[(f64, f64); 5]> {
    let amax = checked_amax(a)?;
    let mut ev = if amax == 0.0 {
        [(0.0, 0.0); 5]
    } else {
        let (h, s, inv) = scaled_hessenberg(a, amax);
        // Newton from the guesses, else from a rough QR pass, else the full QR
        let mut newton = near
            .filter(|g| g.len() == 5)
            .and_then(|g| newton_hess(&h, g, s));
        if newton.is_none() {
            newton = qr_hess(h, LOOSE).and_then(|(r, _)| newton_hess(&h, &r, 1.0));
        }
        match newton.or_else(|| qr_hess(h, 0.0).map(|(e, _)| e)) {
            Some(mut e) => {
                for z in e.iter_mut() {
                    *z = (z.0 * inv, z.1 * inv);
                }
                e
            }
            None => schur5(a)?,
        }
    };
    sort_desc(&mut ev);
    Some(ev)
}

/// Relative size of the subdiagonal entries the first, rough QR iteration of
/// [`eig5`] drops.
const LOOSE: f64 = 5e-2;

/// [`eig5_near`] without allocating.
pub fn eig5_near_array(a: &Mat5, near: &[(f64, f64)]) -> Option<[(f64, f64); 5]> {
    eig5_with(a, Some(near))
}

/// [`eig5`] for a matrix close to one whose eigenvalues `near` are known, as
/// [`eig5`] returned them (e.g. the previous point of a continuation path): each
/// eigenvalue is found by Newton's method on det(A - z I) (Hyman's method on the
/// Hessenberg form, deflated by the ones already found) from its neighbour in
/// `near`, about 3 evaluations each, without [`eig5`]'s rough QR pass. Where
/// that is not clearly right (no convergence, two eigenvalues within 1e-6 |A| of
/// each other, a nearly real complex pair, the trace not matched, a tiny
/// subdiagonal), or `near` does not hold 5 eigenvalues, it is [`eig5`]. Same
/// results to rounding; None when an entry of `a` is not finite.
pub fn eig5_near(a: &Mat5, near: &[(f64, f64)]) -> Option<Vec<(f64, f64)>> {
    eig5_near_array(a, near).map(|ev| ev.to_vec())
}

/// The largest entry magnitude of `a`; None when an entry is not finite.
fn checked_amax(a: &Mat5) -> Option<f64> {
    // a sum that is not finite when an entry is not (or when it overflows)
    let (mut amax, mut sum) = (0.0f64, 0.0f64);
    for v in a.iter().flatten() {
        amax = amax.max(v.abs());
        sum += v;
    }
    if !sum.is_finite() && a.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    Some(amax)
}

/// Sort eigenvalues by real part descending, then imaginary part descending.
/// (A stable insertion sort: the order `sort_by` gives, without its general driver.)
fn sort_desc(v: &mut [(f64, f64)]) {
    let before = |x: &(f64, f64), y: &(f64, f64)| {
        y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)) == std::cmp::Ordering::Less
    };
    for i in 1..v.len() {
        let x = v[i];
        let mut j = i;
        while j > 0 && before(&x, &v[j - 1]) {
            v[j] = v[j - 1];
            j -= 1;
        }
        v[j] = x;
    }
}

/// [`eig5`] by nalgebra's Schur decomposition (also computes the Schur vectors).
pub fn eig5_schur(a: &Mat5) -> Option<Vec<(f64, f64)>> {
    if a.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }
    let mut v = schur5(a)?;
    sort_desc(&mut v);
    Some(v.to_vec())
}

/// Unsorted eigenvalues of a finite matrix by nalgebra's Schur decomposition.
fn schur5(a: &Mat5) -> Option<[(f64, f64); 5]> {
    let m = Matrix5::from_fn(|i, j| a[i][j]);
    let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 10_000)?;
    let ev = schur.complex_eigenvalues();
    let mut out = [(0.0, 0.0); 5];
    for (o, z) in out.iter_mut().zip(ev.iter()) {
        *o = (z.re, z.im);
    }
    Some(out)
}

/// Powers of two `(s, 1/s)` with `amax * s` in [1, 2) (for `amax` from 2^-1000 to
/// 2^1001; within 2^-23 .. 2^24 beyond): scaling by them is exact.
fn pow2_scale(amax: f64) -> (f64, f64) {
    let e = (((amax.to_bits() >> 52) & 0x7ff) as i64 - 1023).clamp(-1000, 1000);
    (
        f64::from_bits(((1023 - e) as u64) << 52),
        f64::from_bits(((1023 + e) as u64) << 52),
    )
}

/// Sweeps allowed per deflated block before giving up (LAPACK `dlahqr`: 30 * max(10, n)).
const MAX_SWEEPS: usize = 300;

/// The Hessenberg form of `a0` scaled by a power of two `s` (largest entry of `a0`,
/// `amax` > 0, to [1, 2)), `s`, and `1 / s`.
fn scaled_hessenberg(a0: &Mat5, amax: f64) -> (Mat5, f64, f64) {
    let (s, inv) = pow2_scale(amax);
    let mut h = [[0.0f64; 5]; 5];
    for (hr, ar) in h.iter_mut().zip(a0) {
        for (x, y) in hr.iter_mut().zip(ar) {
            *x = y * s;
        }
    }
    hessenberg(&mut h);
    (h, s, inv)
}

/// Eigenvalues only (no Schur vectors) of the finite Hessenberg matrix `h`,
/// unsorted, and the number of double-shift sweeps: the Francis double-shift QR
/// iteration as in LAPACK `dlahqr` (Ahues-Kressner deflation test, a double real
/// shift equal to the trailing 2x2 eigenvalue closer to the corner, `dlanv2` for
/// the 2x2 blocks, but each sweep from the top of its block). None when it does
/// not converge or the result is not finite. With
/// `loose` > 0 a subdiagonal entry is also dropped when it is below `loose`
/// times its diagonal neighbours: eigenvalues to about that relative accuracy, as
/// starting points for Newton's method.
fn qr_hess(mut h: Mat5, loose: f64) -> Option<([(f64, f64); 5], usize)> {
    let ulp = f64::EPSILON;
    let smlnum = f64::MIN_POSITIVE * (5.0 / ulp);
    let mut wr = [0.0f64; 5];
    let mut wi = [0.0f64; 5];
    let mut sweeps = 0;
    // bottom row of the active block
    let mut i = 4usize;
    loop {
        let mut l = 0usize;
        let mut its = 0;
        loop {
            // a negligible subdiagonal entry h[k][k-1], k in l+1..=i
            let mut k = i;
            while k > l {
                if subdiag_negligible(&h, k, ulp, smlnum) {
                    break;
                }
                if loose > 0.0
                    && h[k][k - 1].abs() <= loose * (h[k - 1][k - 1].abs() + h[k][k].abs())
                {
                    break;
                }
                k -= 1;
            }
            l = k;
            if l > 0 {
                h[l][l - 1] = 0.0;
            }
            if l + 1 >= i {
                break;
            }
            if its == MAX_SWEEPS {
                return None;
            }
            its += 1;
            sweeps += 1;
            let shifts = francis_shifts(&h, l, i, its);
            qr_sweep(&mut h, l, i, shifts);
        }
        if l == i {
            wr[i] = h[i][i];
            wi[i] = 0.0;
        } else {
            let (a, b, c, d) = (h[i - 1][i - 1], h[i - 1][i], h[i][i - 1], h[i][i]);
            let (r1, i1, r2, i2) = lanv2(a, b, c, d);
            wr[i - 1] = r1;
            wi[i - 1] = i1;
            wr[i] = r2;
            wi[i] = i2;
        }
        if l == 0 {
            break;
        }
        i = l - 1;
    }
    let mut out = [(0.0, 0.0); 5];
    for (o, (r, im)) in out.iter_mut().zip(wr.iter().zip(&wi)) {
        if !(r.is_finite() && im.is_finite()) {
            return None;
        }
        *o = (*r, *im);
    }
    Some((out, sweeps))
}

/// Newton iterations allowed per eigenvalue in [`newton_hess`].
const MAX_NEWTON: usize = 12;

/// The eigenvalues of the Hessenberg matrix `h` (of a matrix scaled by `s`) by
/// Newton's method from `near` scaled by `s` (see [`eig5_near`]); None where it
/// is not clearly right.
fn newton_hess(h: &Mat5, near: &[(f64, f64)], s: f64) -> Option<[(f64, f64); 5]> {
    if near.len() != 5 {
        return None;
    }
    // Hyman's method divides by the subdiagonal (the largest entry is in [1, 2))
    let mut isub = [0.0f64; 4];
    for (k, d) in isub.iter_mut().enumerate() {
        let x = h[k + 1][k];
        if x.abs() <= 1e-8 {
            return None;
        }
        *d = 1.0 / x;
    }
    let mut found = [(0.0f64, 0.0f64); 5];
    let mut nf = 0;
    for &(re, im) in near {
        if !(re.is_finite() && im.is_finite()) {
            return None;
        }
        if im < 0.0 {
            continue;
        }
        if im == 0.0 {
            if nf >= 5 {
                return None;
            }
            found[nf] = (newton_real(h, &isub, re * s, &found[..nf])?, 0.0);
            nf += 1;
        } else {
            if nf >= 4 {
                return None;
            }
            let z = newton_complex(h, &isub, (re * s, im * s), &found[..nf])?;
            // a nearly real pair: leave it to the QR iteration
            if z.1.abs() <= 1e-6 {
                return None;
            }
            found[nf] = (z.0, z.1.abs());
            found[nf + 1] = (z.0, -z.1.abs());
            nf += 2;
        }
    }
    if nf != 5 {
        return None;
    }
    // all five, apart, and their sum the trace
    let mut tr = 0.0;
    let mut sum = 0.0;
    for (k, z) in found.iter().enumerate() {
        tr += h[k][k];
        sum += z.0;
        for w in &found[k + 1..] {
            if (z.0 - w.0).abs() + (z.1 - w.1).abs() < 1e-6 {
                return None;
            }
        }
    }
    // (false for a NaN)
    let trace_matched = (sum - tr).abs() <= 1e-11;
    if !trace_matched {
        return None;
    }
    Some(found)
}

/// A real zero of det(H - z I) other than the `found` ones, by Newton's method
/// from `z`; None when it does not converge.
fn newton_real(h: &Mat5, isub: &[f64; 4], mut z: f64, found: &[(f64, f64)]) -> Option<f64> {
    for _ in 0..MAX_NEWTON {
        // Hyman: x with (H - z I) x = r e1, x4 = 1, and its z-derivative dx
        let mut x = [0.0f64; 5];
        let mut dx = [0.0f64; 5];
        x[4] = 1.0;
        for k in (0..4).rev() {
            let row = &h[k + 1];
            let (mut sx, mut sd) = (
                (row[k + 1] - z) * x[k + 1],
                (row[k + 1] - z) * dx[k + 1] - x[k + 1],
            );
            for j in k + 2..5 {
                sx += row[j] * x[j];
                sd += row[j] * dx[j];
            }
            x[k] = -sx * isub[k];
            dx[k] = -sd * isub[k];
        }
        let (mut r, mut dr) = ((h[0][0] - z) * x[0], (h[0][0] - z) * dx[0] - x[0]);
        for j in 1..5 {
            r += h[0][j] * x[j];
            dr += h[0][j] * dx[j];
        }
        // d/dz log of det / prod (z - found)
        let mut g = dr / r;
        for w in found {
            let (pr, pi) = (z - w.0, -w.1);
            g -= pr / (pr * pr + pi * pi);
        }
        let step = 1.0 / g;
        if !step.is_finite() {
            return None;
        }
        z -= step;
        if step.abs() <= 1e-10 {
            return Some(z);
        }
    }
    None
}

/// A complex zero of det(H - z I) other than the `found` ones, by Newton's method
/// from `z`; None when it does not converge.
fn newton_complex(
    h: &Mat5,
    isub: &[f64; 4],
    z: (f64, f64),
    found: &[(f64, f64)],
) -> Option<(f64, f64)> {
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let (mut zr, mut zi) = z;
    for _ in 0..MAX_NEWTON {
        let mut x = [(0.0f64, 0.0f64); 5];
        let mut dx = [(0.0f64, 0.0f64); 5];
        x[4] = (1.0, 0.0);
        for k in (0..4).rev() {
            let row = &h[k + 1];
            let d = (row[k + 1] - zr, -zi);
            let mut sx = mul(d, x[k + 1]);
            let t = mul(d, dx[k + 1]);
            let mut sd = (t.0 - x[k + 1].0, t.1 - x[k + 1].1);
            for j in k + 2..5 {
                sx = (sx.0 + row[j] * x[j].0, sx.1 + row[j] * x[j].1);
                sd = (sd.0 + row[j] * dx[j].0, sd.1 + row[j] * dx[j].1);
            }
            x[k] = (-sx.0 * isub[k], -sx.1 * isub[k]);
            dx[k] = (-sd.0 * isub[k], -sd.1 * isub[k]);
        }
        let d = (h[0][0] - zr, -zi);
        let mut r = mul(d, x[0]);
        let t = mul(d, dx[0]);
        let mut dr = (t.0 - x[0].0, t.1 - x[0].1);
        for j in 1..5 {
            r = (r.0 + h[0][j] * x[j].0, r.1 + h[0][j] * x[j].1);
            dr = (dr.0 + h[0][j] * dx[j].0, dr.1 + h[0][j] * dx[j].1);
        }
        // g = dr / r - sum 1 / (z - w), over the found ones and their conjugates
        let rr = r.0 * r.0 + r.1 * r.1;
        let mut g = (
            (dr.0 * r.0 + dr.1 * r.1) / rr,
            (dr.1 * r.0 - dr.0 * r.1) / rr,
        );
        for w in found {
            let (pr, pi) = (zr - w.0, zi - w.1);
            let q = pr * pr + pi * pi;
            g = (g.0 - pr / q, g.1 + pi / q);
        }
        let gg = g.0 * g.0 + g.1 * g.1;
        let step = (g.0 / gg, -g.1 / gg);
        if !(step.0.is_finite() && step.1.is_finite()) {
            return None;
        }
        zr -= step.0;
        zi -= step.1;
        if step.0.abs() + step.1.abs() <= 1e-10 {
            return Some((zr, zi));
        }
    }
    None
}

/// Householder reduction of `h` to upper Hessenberg form (a similarity).
#[allow(clippy::needless_range_loop)] // index arithmetic as in the reference algorithm
fn hessenberg(h: &mut Mat5) {
    for k in 0..3 {
        let mut v = [0.0f64; 5];
        let mut tail = 0.0;
        for i in k + 2..5 {
            v[i] = h[i][k];
            tail += v[i] * v[i];
            // (entries whose squares underflow are dropped)
            h[i][k] = 0.0;
        }
        if tail == 0.0 {
            continue;
        }
        let x0 = h[k + 1][k];
        let alpha = -(x0 * x0 + tail).sqrt().copysign(x0);
        v[k + 1] = x0 - alpha;
        // H = I - beta v v^T with v^T v = -2 alpha v[k+1]
        let beta = -1.0 / (alpha * v[k + 1]);
        for j in k + 1..5 {
            let mut s = 0.0;
            for i in k + 1..5 {
                s += v[i] * h[i][j];
            }
            let f = beta * s;
            for i in k + 1..5 {
                h[i][j] -= f * v[i];
            }
        }
        h[k + 1][k] = alpha;
        for row in h.iter_mut() {
            let mut s = 0.0;
            for j in k + 1..5 {
                s += row[j] * v[j];
            }
            let f = beta * s;
            for j in k + 1..5 {
                row[j] -= f * v[j];
            }
        }
    }
}

/// Whether h[k][k-1] is negligible (LAPACK `dlahqr`: the conservative test of
/// Ahues and Kressner).
fn subdiag_negligible(h: &Mat5, k: usize, ulp: f64, smlnum: f64) -> bool {
    let hk = h[k][k - 1].abs();
    if hk <= smlnum {
        return true;
    }
    let mut tst = h[k - 1][k - 1].abs() + h[k][k].abs();
    if tst == 0.0 {
        if k >= 2 {
            tst += h[k - 1][k - 2].abs();
        }
        if k < 4 {
            tst += h[k + 1][k].abs();
        }
    }
    if hk > ulp * tst {
        return false;
    }
    let hu = h[k - 1][k].abs();
    let (ab, ba) = if hk > hu { (hk, hu) } else { (hu, hk) };
    let dd = (h[k - 1][k - 1] - h[k][k]).abs();
    let hkk = h[k][k].abs();
    let (aa, bb) = if hkk > dd { (hkk, dd) } else { (dd, hkk) };
    let s = aa + ab;
    ba * (ab / s) <= smlnum.max(ulp * (bb * (aa / s)))
}

/// Francis double shift from the trailing 2x2 block of rows l..=i (exceptional
/// shifts after 10 and 20 sweeps), as (re1, im1, re2, im2).
fn francis_shifts(h: &Mat5, l: usize, i: usize, its: usize) -> (f64, f64, f64, f64) {
    let (h11, h12, h21, h22) = if its % 20 == 0 {
        let s = h[i][i - 1].abs() + h[i - 1][i - 2].abs();
        let d = 0.75 * s + h[i][i];
        (d, -0.4375 * s, s, d)
    } else if its % 10 == 0 {
        let s = h[l + 1][l].abs() + h[l + 2][l + 1].abs();
        let d = 0.75 * s + h[l][l];
        (d, -0.4375 * s, s, d)
    } else {
        (h[i - 1][i - 1], h[i - 1][i], h[i][i - 1], h[i][i])
    };
    let s = h11.abs() + h12.abs() + h21.abs() + h22.abs();
    if s == 0.0 {
        return (0.0, 0.0, 0.0, 0.0);
    }
    let (h11, h12, h21, h22) = (h11 / s, h12 / s, h21 / s, h22 / s);
    let tr = 0.5 * (h11 + h22);
    let det = (h11 - tr) * (h22 - tr) - h12 * h21;
    let rtdisc = det.abs().sqrt();
    if det >= 0.0 {
        // complex conjugate shifts
        (tr * s, rtdisc * s, tr * s, -rtdisc * s)
    } else {
        // real shifts: use the one closer to h22 twice
        let (r1, r2) = (tr + rtdisc, tr - rtdisc);
        let r = if (r1 - h22).abs() <= (r2 - h22).abs() {
            r1
        } else {
            r2
        };
        (r * s, 0.0, r * s, 0.0)
    }
}

/// One implicit double-shift QR sweep on rows and columns l..=i of the
/// Hessenberg matrix `h` (no Schur form outside the block: eigenvalues only).
/// It starts at row l (`dlahqr` first looks for two consecutive small subdiagonal
/// entries to start lower; in a 5x5 block that hardly ever saves anything).
fn qr_sweep(h: &mut Mat5, l: usize, i: usize, sh: (f64, f64, f64, f64)) {
    let (rt1r, rt1i, rt2r, rt2i) = sh;
    let m = l;
    // first column of (H - s1)(H - s2), scaled
    let h21 = h[m + 1][m];
    let s = (h[m][m] - rt2r).abs() + rt2i.abs() + h21.abs();
    let h21s = h21 / s;
    let v0 = h21s * h[m][m + 1] + (h[m][m] - rt1r) * ((h[m][m] - rt2r) / s) - rt1i * (rt2i / s);
    let v1 = h21s * (h[m][m] + h[m + 1][m + 1] - rt1r - rt2r);
    let v2 = h21s * h[m + 2][m + 1];
    let s = 1.0 / (v0.abs() + v1.abs() + v2.abs());
    let v = [v0 * s, v1 * s, v2 * s];
    // the bulge chase with constant bounds (unrolled, no index checks)
    match (l, i) {
        (0, 2) => chase::<0, 2>(h, v),
        (0, 3) => chase::<0, 3>(h, v),
        (1, 3) => chase::<1, 3>(h, v),
        (0, 4) => chase::<0, 4>(h, v),
        (1, 4) => chase::<1, 4>(h, v),
        _ => chase::<2, 4>(h, v),
    }
}

/// The bulge chase of [`qr_sweep`] on the block of rows and columns M..=I,
/// starting with the reflector of `v`.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // index arithmetic as in the reference algorithm
fn chase<const M: usize, const I: usize>(h: &mut Mat5, mut v: [f64; 3]) {
    for k in M..I {
        let three = k + 2 <= I;
        if k > M {
            v[0] = h[k][k - 1];
            v[1] = h[k + 1][k - 1];
            v[2] = if three { h[k + 2][k - 1] } else { 0.0 };
        }
        let t1 = larfg3(&mut v);
        if k > M {
            h[k][k - 1] = v[0];
            h[k + 1][k - 1] = 0.0;
            if three {
                h[k + 2][k - 1] = 0.0;
            }
        }
        let (v2, v3) = (v[1], v[2]);
        let (t2, t3) = (t1 * v2, t1 * v3);
        if three {
            for j in k..=I {
                let sum = h[k][j] + v2 * h[k + 1][j] + v3 * h[k + 2][j];
                h[k][j] -= sum * t1;
                h[k + 1][j] -= sum * t2;
                h[k + 2][j] -= sum * t3;
            }
            let top = if k + 3 < I { k + 3 } else { I };
            for row in h[M..=top].iter_mut() {
                let sum = row[k] + v2 * row[k + 1] + v3 * row[k + 2];
                row[k] -= sum * t1;
                row[k + 1] -= sum * t2;
                row[k + 2] -= sum * t3;
            }
        } else {
            for j in k..=I {
                let sum = h[k][j] + v2 * h[k + 1][j];
                h[k][j] -= sum * t1;
                h[k + 1][j] -= sum * t2;
            }
            for row in h[M..=I].iter_mut() {
                let sum = row[k] + v2 * row[k + 1];
                row[k] -= sum * t1;
                row[k + 1] -= sum * t2;
            }
        }
    }
}

/// Householder reflector (LAPACK `dlarfg`) of (v0, v1, v2) (v2 = 0 for an order-2
/// one): on return v = (beta, u1, u2) with (I - tau u u^T)(v0, v1, v2) = (beta, 0, 0),
/// u = (1, u1, u2); returns tau (0 when v1 = v2 = 0).
fn larfg3(v: &mut [f64; 3]) -> f64 {
    let ss = v[1] * v[1] + v[2] * v[2];
    let (xnorm, norm) = if ss > 1e-280 {
        (ss.sqrt(), (v[0] * v[0] + ss).sqrt())
    } else {
        let x = v[1].hypot(v[2]);
        (x, v[0].hypot(x))
    };
    if xnorm == 0.0 {
        return 0.0;
    }
    let beta = -norm.copysign(v[0]);
    let tau = (beta - v[0]) / beta;
    let f = 1.0 / (v[0] - beta);
    v[1] *= f;
    v[2] *= f;
    v[0] = beta;
    tau
}

/// Eigenvalues (re1, im1, re2, im2) of the 2x2 block [[a, b], [c, d]] by its
/// standard Schur form (LAPACK `dlanv2`); a complex pair with im1 > 0.
fn lanv2(mut a: f64, mut b: f64, mut c: f64, mut d: f64) -> (f64, f64, f64, f64) {
    let eps = f64::EPSILON;
    if c == 0.0 {
    } else if b == 0.0 {
        std::mem::swap(&mut a, &mut d);
        b = -c;
        c = 0.0;
    } else if a - d == 0.0 && b.signum() != c.signum() {
    } else {
        let temp = a - d;
        let p = 0.5 * temp;
        let bcmax = b.abs().max(c.abs());
        let bcmis = b.abs().min(c.abs()) * b.signum() * c.signum();
        let scale = p.abs().max(bcmax);
        let z = (p / scale) * p + (bcmax / scale) * bcmis;
        if z >= 4.0 * eps {
            // real eigenvalues
            let z = p + (scale.sqrt() * z.sqrt()).copysign(p);
            a = d + z;
            d -= (bcmax / z) * bcmis;
            c = 0.0;
        } else {
            // complex or almost equal real eigenvalues: make the diagonal equal
            let sigma = b + c;
            let tau = sigma.hypot(temp);
            let cs = (0.5 * (1.0 + sigma.abs() / tau)).sqrt();
            let sn = -(p / (tau * cs)) * sigma.signum();
            let aa = a * cs + b * sn;
            let bb = -a * sn + b * cs;
            let cc = c * cs + d * sn;
            let dd = -c * sn + d * cs;
            b = bb * cs + dd * sn;
            c = -aa * sn + cc * cs;
            let temp = 0.5 * ((aa * cs + cc * sn) + (-bb * sn + dd * cs));
            a = temp;
            d = temp;
            if c != 0.0 {
                if b != 0.0 {
                    if b.signum() == c.signum() {
                        // real eigenvalues
                        let p = (b.abs().sqrt() * c.abs().sqrt()).copysign(c);
                        a = temp + p;
                        d = temp - p;
                        c = 0.0;
                    }
                } else {
                    b = -c;
                    c = 0.0;
                }
            }
        }
    }
    if c == 0.0 {
        (a, 0.0, d, 0.0)
    } else {
        let im = b.abs().sqrt() * c.abs().sqrt();
        (a, im, d, -im)
    }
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
#[allow(clippy::needless_range_loop)] // matrix index loops
mod tests {
    use super::*;

    /// [`eig5`]'s QR iteration alone (no Newton polish), unsorted, and its sweeps.
    pub(crate) fn hqr5(a0: &Mat5, amax: f64) -> Option<([(f64, f64); 5], usize)> {
        if amax == 0.0 {
            return Some(([(0.0, 0.0); 5], 0));
        }
        let (h, _, inv) = scaled_hessenberg(a0, amax);
        let (mut ev, sweeps) = qr_hess(h, 0.0)?;
        for z in ev.iter_mut() {
            *z = (z.0 * inv, z.1 * inv);
        }
        Some((ev, sweeps))
    }

    /// Newton's method of [`eig5_near`] from `near` alone (None: it falls back).
    pub(crate) fn newton5(a0: &Mat5, amax: f64, near: &[(f64, f64)]) -> Option<[(f64, f64); 5]> {
        let (h, s, _) = scaled_hessenberg(a0, amax);
        newton_hess(&h, near, s)
    }

    /// Whether [`eig5`] takes the Newton route (rough QR, then Newton) for `a`.
    pub(crate) fn rough_then_newton(a: &Mat5, amax: f64) -> Option<[(f64, f64); 5]> {
        let (h, _, _) = scaled_hessenberg(a, amax);
        let (rough, _) = qr_hess(h, LOOSE)?;
        newton_hess(&h, &rough, 1.0)
    }

    pub(crate) fn amax_of(a: &Mat5) -> f64 {
        a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    /// The reference: the EISPACK `hqr` port eig5 used before (1-based indices).
    /// Eigenvalues only (no Schur vectors) of a finite 5x5 matrix: scaling by
    /// the largest entry, Householder reduction to Hessenberg form, and the
    /// Francis double-shift QR iteration (EISPACK `hqr`). None when it does not
    /// converge (the caller then uses the Schur decomposition).
    #[allow(clippy::needless_range_loop)] // index arithmetic as in the reference algorithm
    pub(crate) fn hqr5_eispack(a0: &[[f64; 5]; 5]) -> Option<[(f64, f64); 5]> {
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
                            let v =
                                p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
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
            let h = hqr5(&a, amax_of(&a)).expect("converges").0;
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

    // ---- accuracy against the EISPACK port and nalgebra's Schur decomposition ----

    fn fro(a: &Mat5) -> f64 {
        a.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
    }

    fn dist(x: (f64, f64), y: (f64, f64)) -> f64 {
        (x.0 - y.0).hypot(x.1 - y.1)
    }

    /// The permutation p minimising max_i |x[i] - y[p[i]]|.
    fn best_match(x: &[(f64, f64)], y: &[(f64, f64)]) -> [usize; 5] {
        fn go(
            k: usize,
            p: &mut [usize; 5],
            x: &[(f64, f64)],
            y: &[(f64, f64)],
            best: &mut (f64, [usize; 5]),
        ) {
            if k == 5 {
                let e = (0..5).map(|i| dist(x[i], y[p[i]])).fold(0.0, f64::max);
                if e < best.0 {
                    *best = (e, *p);
                }
                return;
            }
            for i in k..5 {
                p.swap(k, i);
                go(k + 1, p, x, y, best);
                p.swap(k, i);
            }
        }
        let mut best = (f64::INFINITY, [0, 1, 2, 3, 4]);
        go(0, &mut [0, 1, 2, 3, 4], x, y, &mut best);
        best.1
    }

    /// Backward error of an eigenvalue: the smallest singular value of A - z I over |A|_F.
    pub(crate) fn backward_error(a: &Mat5, z: (f64, f64)) -> f64 {
        use nalgebra::Complex;
        let m = nalgebra::Matrix5::from_fn(|i, j| {
            Complex::new(
                a[i][j] - if i == j { z.0 } else { 0.0 },
                if i == j { -z.1 } else { 0.0 },
            )
        });
        let sv = m.singular_values();
        sv.iter().fold(f64::INFINITY, |m, v| m.min(*v)) / fro(a)
    }

    /// Compare the eigenvalues `x` with the reference `y` of `a`: simple ones (no other
    /// reference eigenvalue within 1e-3 |A|) to `tol` |A|, clusters of k by their mean
    /// to `tol` |A| and each member to 10 eps^(1/k) |A| (a defective block of order k
    /// moves by eps^(1/k) under rounding). Returns the largest error of a simple one / |A|.
    fn compare(a: &Mat5, x: &[(f64, f64)], y: &[(f64, f64)], tol: f64, what: &str) -> f64 {
        let n = fro(a).max(f64::MIN_POSITIVE);
        let p = best_match(x, y);
        let mut inv = [0usize; 5];
        for (i, &pi) in p.iter().enumerate() {
            inv[pi] = i;
        }
        // clusters of the reference (single linkage)
        let mut cl = [0usize, 1, 2, 3, 4];
        for _ in 0..5 {
            for i in 0..5 {
                for j in 0..5 {
                    if dist(y[i], y[j]) < 1e-3 * n {
                        let c = cl[i].min(cl[j]);
                        cl[i] = c;
                        cl[j] = c;
                    }
                }
            }
        }
        let mut worst: f64 = 0.0;
        for c in 0..5 {
            let members: Vec<usize> = (0..5).filter(|&j| cl[j] == c).collect();
            let k = members.len();
            if k == 0 {
                continue;
            }
            let mean = |v: &dyn Fn(usize) -> (f64, f64)| {
                let s = members
                    .iter()
                    .fold((0.0, 0.0), |s, &j| (s.0 + v(j).0, s.1 + v(j).1));
                (s.0 / k as f64, s.1 / k as f64)
            };
            let my = mean(&|j| y[j]);
            let mx = mean(&|j| x[inv[j]]);
            let e = dist(mx, my) / n;
            assert!(
                e <= tol,
                "{what}: cluster {members:?} mean off by {e:e} |A|: {x:?} vs {y:?}"
            );
            if k == 1 {
                worst = worst.max(e);
            }
            for &j in &members {
                let e = dist(x[inv[j]], y[j]) / n;
                let bound = if k == 1 {
                    tol
                } else {
                    10.0 * f64::EPSILON.powf(1.0 / k as f64)
                };
                assert!(
                    e <= bound,
                    "{what}: eigenvalue {j} off by {e:e} |A|: {x:?} vs {y:?}"
                );
            }
        }
        worst
    }

    /// Statistics of [`check`]: matrices, largest error of a simple eigenvalue against the
    /// EISPACK port and against Schur, largest backward error (all relative to |A|_F).
    #[derive(Default, Debug)]
    struct Stats {
        n: usize,
        vs_old: f64,
        vs_schur: f64,
        backward: f64,
    }

    /// eig5 against the EISPACK port and Schur on one matrix; sorted like eig5, conjugate
    /// pairs exact, backward error of each eigenvalue below 1e-13 |A|.
    /// Sorted by real part descending, and every complex eigenvalue comes
    /// with its exact conjugate.
    fn assert_sorted_with_conjugates(ev: &[(f64, f64)], what: &str) {
        for w in ev.windows(2) {
            assert!(w[0].0 >= w[1].0, "{what}: not sorted: {ev:?}");
        }
        for z in ev {
            assert!(
                z.1 == 0.0 || ev.iter().any(|w| w.0 == z.0 && w.1 == -z.1),
                "{what}: {ev:?}"
            );
        }
    }

    fn check(a: &Mat5, st: &mut Stats, what: &str) -> [(f64, f64); 5] {
        let new = eig5_array(a).expect("finite");
        assert_eq!(eig5(a).unwrap(), new.to_vec());
        let mut old = match hqr5_eispack(a) {
            Some(e) => e,
            None => schur5(a).unwrap(),
        };
        sort_desc(&mut old);
        let sch = eig5_schur(a).unwrap();
        assert_sorted_with_conjugates(&new, what);
        for z in &new {
            if fro(a) > 0.0 {
                st.backward = st.backward.max(backward_error(a, *z));
            }
        }
        assert!(
            st.backward <= 1e-13,
            "{what}: backward error {:e}: {new:?}",
            st.backward
        );
        st.vs_old = st.vs_old.max(compare(a, &new, &old, 1e-10, what));
        st.vs_schur = st.vs_schur.max(compare(a, &new, &sch, 1e-10, what));
        st.n += 1;
        new
    }

    fn random_matrix(rnd: &mut impl FnMut() -> f64, scale: f64) -> Mat5 {
        let mut a = [[0.0; 5]; 5];
        for v in a.iter_mut().flatten() {
            *v = rnd() * scale;
        }
        a
    }

    fn mul(a: &Mat5, b: &Mat5) -> Mat5 {
        let mut c = [[0.0; 5]; 5];
        for i in 0..5 {
            for j in 0..5 {
                c[i][j] = (0..5).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        c
    }

    fn transpose(a: &Mat5) -> Mat5 {
        let mut t = [[0.0; 5]; 5];
        for i in 0..5 {
            for j in 0..5 {
                t[i][j] = a[j][i];
            }
        }
        t
    }

    /// A random orthogonal matrix (Gram-Schmidt on random columns).
    fn random_orthogonal(rnd: &mut impl FnMut() -> f64) -> Mat5 {
        let mut q = random_matrix(rnd, 1.0);
        for j in 0..5 {
            for _ in 0..2 {
                for k in 0..j {
                    let d: f64 = (0..5).map(|i| q[i][j] * q[i][k]).sum();
                    for i in 0..5 {
                        q[i][j] -= d * q[i][k];
                    }
                }
            }
            let n = (0..5).map(|i| q[i][j] * q[i][j]).sum::<f64>().sqrt();
            for row in q.iter_mut() {
                row[j] /= n;
            }
        }
        q
    }

    /// Q t Q^T for a random orthogonal Q.
    fn rotated(rnd: &mut impl FnMut() -> f64, t: &Mat5) -> Mat5 {
        let q = random_orthogonal(rnd);
        mul(&mul(&q, t), &transpose(&q))
    }

    #[test]
    fn eig5_agrees_with_the_eispack_port_and_schur_on_random_matrices() {
        let mut rnd = crate::testutil::uniform(2024);
        let mut st = Stats::default();
        for case in 0..3000 {
            let mut a = random_matrix(&mut rnd, if case % 3 == 0 { 100.0 } else { 1.0 });
            match case % 7 {
                1 => {
                    // block structure and exact zeros, as in the stability matrices
                    a[2][0] = 0.0;
                    a[3][1] = 0.0;
                    a[2][1] = 1.0;
                }
                2 => a[case % 5] = [0.0; 5],
                3 => {
                    for row in a.iter_mut() {
                        row[case % 5] = 0.0;
                    }
                }
                4 => {
                    // already (upper) Hessenberg, or triangular
                    for i in 0..5usize {
                        for j in 0..i.saturating_sub(case % 2) {
                            a[i][j] = 0.0;
                        }
                    }
                }
                5 => {
                    // graded
                    for i in 0..5 {
                        for j in 0..5 {
                            a[i][j] *= 10f64.powi(i as i32 - j as i32);
                        }
                    }
                }
                _ => {}
            }
            let ev = check(&a, &mut st, &format!("random case {case}"));
            // exact power-of-two scaling: the same eigenvalues, scaled exactly
            let k = [-700, -30, 1, 40, 600][case % 5];
            let f = 2f64.powi(k);
            let mut b = a;
            for v in b.iter_mut().flatten() {
                *v *= f;
            }
            let evb = eig5_array(&b).unwrap();
            for (x, y) in ev.iter().zip(&evb) {
                assert_eq!((x.0 * f, x.1 * f), *y, "case {case}, scale 2^{k}");
            }
        }
        let by_newton = (0..3000)
            .filter(|_| {
                let a = random_matrix(&mut rnd, 1.0);
                rough_then_newton(&a, amax_of(&a)).is_some()
            })
            .count();
        println!("random: {st:?}, {by_newton} of 3000 more by Newton");
        assert!(by_newton > 2000, "{by_newton}");
        assert!(st.vs_old <= 1e-12 && st.vs_schur <= 1e-12, "{st:?}");
    }

    #[test]
    fn eig5_agrees_with_the_eispack_port_and_schur_on_hard_matrices() {
        let mut rnd = crate::testutil::uniform(77);
        let mut st = Stats::default();
        let diag = |d: [f64; 5]| {
            let mut t = [[0.0; 5]; 5];
            for i in 0..5 {
                t[i][i] = d[i];
            }
            t
        };
        // eigenvalue sets: repeated, near-repeated, zero, complex repeated
        let sets: [[f64; 5]; 7] = [
            [1.0, 1.0, 1.0, -2.0, 3.0],
            [2.0; 5],
            [0.0, 0.0, 0.0, 1.0, -1.0],
            [1.0, 1.0 + 1e-9, 1.0 - 1e-9, -0.5, -0.5 + 1e-12],
            [-24.0, -0.6, -0.6, 0.09, 0.09],
            [1e-12, -1e-12, 1.0, 2.0, 1e-300],
            [0.0; 5],
        ];
        for (s, d) in sets.iter().enumerate() {
            for rep in 0..20 {
                let a = rotated(&mut rnd, &diag(*d));
                check(&a, &mut st, &format!("set {s} rep {rep}"));
            }
        }
        let jordan = |blocks: &[(usize, f64)]| {
            let mut t = [[0.0; 5]; 5];
            let mut i = 0;
            for &(k, lam) in blocks {
                for j in 0..k {
                    t[i + j][i + j] = lam;
                    if j + 1 < k {
                        t[i + j][i + j + 1] = 1.0;
                    }
                }
                i += k;
            }
            t
        };
        let pair = |re: f64, im: f64| [[re, im], [-im, re]];
        let blocks = [
            jordan(&[(2, 1.0), (3, -0.5)]),
            jordan(&[(5, 0.0)]),
            jordan(&[(2, 0.0), (2, 0.0), (1, 3.0)]),
            jordan(&[(3, 2.0), (1, 2.0), (1, -1.0)]),
            jordan(&[(4, -1.0), (1, 0.5)]),
        ];
        for (s, t) in blocks.iter().enumerate() {
            for rep in 0..20 {
                let a = if rep == 0 { *t } else { rotated(&mut rnd, t) };
                check(&a, &mut st, &format!("jordan {s} rep {rep}"));
            }
        }
        // repeated complex pairs, exactly and nearly, plus a real one
        for (re2, im2) in [
            (-1.0, 2.0),
            (-1.0 + 1e-9, 2.0),
            (-1.0, 2.0 + 1e-7),
            (0.0, 1e-6),
        ] {
            let mut t = [[0.0; 5]; 5];
            let (p, q) = (pair(-1.0, 2.0), pair(re2, im2));
            for i in 0..2 {
                for j in 0..2 {
                    t[i][j] = p[i][j];
                    t[2 + i][2 + j] = q[i][j];
                }
            }
            t[4][4] = -1.0;
            t[0][2] = 1.0; // coupling: defective where the pairs coincide
            for rep in 0..20 {
                let a = rotated(&mut rnd, &t);
                check(&a, &mut st, &format!("pairs ({re2}, {im2}) rep {rep}"));
            }
        }
        // companion matrices of polynomials with multiple roots: (x-1)^2 (x+2)^3, x^5 - 1e-10
        for c in [
            [-4.0, -2.0, 12.0, 16.0, -(-8.0)],
            [0.0, 0.0, 0.0, 0.0, 1e-10],
        ] {
            let mut a = [[0.0; 5]; 5];
            a[0] = c;
            for i in 1..5 {
                a[i][i - 1] = 1.0;
            }
            check(&a, &mut st, &format!("companion {c:?}"));
            check(&transpose(&a), &mut st, &format!("companion^T {c:?}"));
        }
        // rank one, zero rows and columns, a single nonzero entry
        for rep in 0..50 {
            let u = random_matrix(&mut rnd, 1.0)[0];
            let v = random_matrix(&mut rnd, 1.0)[0];
            let mut a = [[0.0; 5]; 5];
            for i in 0..5 {
                for j in 0..5 {
                    a[i][j] = u[i] * v[j];
                }
            }
            check(&a, &mut st, &format!("rank one {rep}"));
            let mut b = [[0.0; 5]; 5];
            b[rep % 5][(rep / 5) % 5] = u[0];
            check(&b, &mut st, &format!("single entry {rep}"));
        }
        // huge and tiny scales (Schur's own scale handling is compared after unscaling)
        for rep in 0..50 {
            let a = random_matrix(&mut rnd, 1.0);
            let ev = eig5_array(&a).unwrap();
            for f in [1e300, 1e-300, 1e-310, f64::MAX / 4.0] {
                let mut b = a;
                for v in b.iter_mut().flatten() {
                    *v *= f;
                }
                let evb = eig5_array(&b).unwrap();
                let unscaled: Vec<(f64, f64)> = evb.iter().map(|z| (z.0 / f, z.1 / f)).collect();
                // entries of 1e-310 are subnormal: they carry fewer digits
                let tol = if f < 1e-307 { 1e-3 } else { 1e-13 };
                compare(&a, &unscaled, &ev, tol, &format!("scale {f:e} rep {rep}"));
            }
        }
        println!("hard: {st:?}");
        // the exact-eigenvalue cases above are the QR iteration's: check that it
        // also takes those the rough pass would hand to Newton
        let mut rnd = crate::testutil::uniform(78);
        for rep in 0..200 {
            let a = rotated(&mut rnd, &diag([1.0, -1.0, 0.5, 2.0 + rep as f64, -3.0]));
            let (ev, _) = hqr5(&a, amax_of(&a)).unwrap();
            let mut ev = ev;
            sort_desc(&mut ev);
            compare(&a, &eig5_array(&a).unwrap(), &ev, 1e-13, "rotated diagonal");
        }
    }

    /// The stability matrices of every PSS found at a few controls of both preset aircraft.
    fn pss_matrices() -> Vec<Mat5> {
        let mut out = Vec::new();
        for name in ["paper-fighter", "f16"] {
            let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
            let po = crate::pss::PssOptions {
                alpha_range_deg: ac.alpha_range_deg,
                ..Default::default()
            };
            for qr in [false, true] {
                let mo = ModelOptions {
                    qr_term: qr,
                    ..Default::default()
                };
                for de in [-10.8, -2.8, 4.0] {
                    for k in 0..=15 {
                        let u = Controls::from_deg(
                            de,
                            2.0 * k as f64,
                            if k % 3 == 0 { 0.0 } else { 2.0 },
                        );
                        for p in crate::pss::find_all(&ac.model, &mo, &u, &po)
                            .unwrap()
                            .states
                        {
                            for kind in [JacobianKind::Exact, JacobianKind::Paper] {
                                out.push(crate::model::equations::jacobian(
                                    &ac.model, &mo, &p.state, &u, kind,
                                ));
                            }
                        }
                    }
                }
            }
        }
        out
    }

    #[test]
    fn eig5_agrees_with_the_eispack_port_and_schur_on_pss_stability_matrices() {
        let so = StabilityOptions::default();
        let mut st = Stats::default();
        let mut by_newton = 0;
        for (k, a) in pss_matrices().iter().enumerate() {
            let ev = check(a, &mut st, &format!("PSS matrix {k}"));
            if rough_then_newton(a, amax_of(a)).is_some() {
                by_newton += 1;
            }
            let mut old = hqr5_eispack(a).unwrap();
            sort_desc(&mut old);
            assert_eq!(classify(&ev, &so), classify(&old, &so), "PSS matrix {k}");
            assert_eq!(
                classify(&ev, &so),
                classify(&eig5_schur(a).unwrap(), &so),
                "PSS matrix {k}"
            );
        }
        println!("PSS: {st:?}, {by_newton} by Newton");
        assert!(
            st.n > 1000 && by_newton as f64 > 0.95 * st.n as f64,
            "{st:?} {by_newton}"
        );
    }

    #[test]
    fn eig5_of_non_finite_matrices_is_none() {
        let mut rnd = crate::testutil::uniform(5);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for k in 0..25 {
                let mut a = random_matrix(&mut rnd, 1.0);
                a[k / 5][k % 5] = bad;
                assert!(eig5(&a).is_none() && eig5_array(&a).is_none());
                assert!(eig5_schur(&a).is_none());
            }
        }
        // finite entries whose sum overflows are fine
        let mut a = [[0.0; 5]; 5];
        a[0] = [f64::MAX / 4.0; 5];
        let ev = eig5_array(&a).unwrap();
        assert_eq!(ev[0], (f64::MAX / 4.0, 0.0));
        assert!(
            ev[1..].iter().all(|z| z.0.abs() < 1e-300 && z.1 == 0.0),
            "{ev:?}"
        );
    }

    /// The stability matrices along the branches of the W2/W3-like sweeps of both
    /// presets, each with the eigenvalues of the previous point of its branch.
    fn path_matrices() -> Vec<(Mat5, Vec<(f64, f64)>)> {
        let mut out = Vec::new();
        for name in ["paper-fighter", "f16"] {
            let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
            let po = crate::pss::PssOptions {
                alpha_range_deg: ac.alpha_range_deg,
                ..Default::default()
            };
            let so = crate::branch::SweepOptions {
                pss: po,
                ..Default::default()
            };
            for qr in [false, true] {
                let mo = ModelOptions {
                    qr_term: qr,
                    ..Default::default()
                };
                for de in [-2.8, 4.0, -10.8] {
                    let u0 = Controls::from_deg(de, 0.0, 0.0);
                    let r = crate::branch::sweep(&ac.model, &mo, &u0, &so).unwrap();
                    for b in &r.branches {
                        for w in b.points.windows(2) {
                            let u = Controls::from_deg(de, w[1].control_deg, 0.0);
                            let a = crate::model::equations::jacobian(
                                &ac.model,
                                &mo,
                                &w[1].state,
                                &u,
                                JacobianKind::Exact,
                            );
                            out.push((a, w[0].eigenvalues.clone()));
                        }
                    }
                }
            }
        }
        out
    }

    #[test]
    fn eig5_near_agrees_with_eig5_along_sweep_paths() {
        let so = StabilityOptions::default();
        let (mut n, mut by_newton) = (0, 0);
        let mut worst: f64 = 0.0;
        for (k, (a, near)) in path_matrices().iter().enumerate() {
            let ev = eig5_near(a, near).unwrap();
            let reference = eig5_array(a).unwrap();
            let what = format!("path matrix {k}");
            worst = worst.max(compare(a, &ev, &reference, 1e-10, &what));
            compare(a, &ev, &eig5_schur(a).unwrap(), 1e-10, &what);
            assert_eq!(classify(&ev, &so), classify(&reference, &so), "{what}");
            for z in &ev {
                assert!(backward_error(a, *z) <= 1e-13, "{what}: {ev:?}");
            }
            if newton5(a, amax_of(a), near).is_some() {
                by_newton += 1;
            }
            n += 1;
        }
        println!("{n} path matrices, {by_newton} by Newton, worst simple eigenvalue {worst:e} |A|");
        assert!(
            n > 2000 && by_newton as f64 > 0.98 * n as f64,
            "{n} {by_newton}"
        );
        assert!(worst <= 1e-12);
    }

    #[test]
    fn eig5_near_with_poor_or_bad_guesses_is_eig5() {
        let mut rnd = crate::testutil::uniform(99);
        let mut st = Stats::default();
        let mut by_newton = 0;
        let mut n = 0;
        let mut run = |a: &Mat5, near: &[(f64, f64)], st: &mut Stats, what: &str| {
            let ev = eig5_near(a, near).unwrap();
            let reference = check(a, st, what);
            compare(a, &ev, &reference, 1e-10, what);
            assert_sorted_with_conjugates(&ev, what);
            for z in &ev {
                if fro(a) > 0.0 {
                    assert!(backward_error(a, *z) <= 1e-13, "{what}: {ev:?}");
                }
            }
            n += 1;
            if newton5(a, amax_of(a), near).is_some() {
                by_newton += 1;
            }
        };
        for case in 0..400 {
            let a = random_matrix(&mut rnd, if case % 2 == 0 { 1.0 } else { 30.0 });
            // guesses: the eigenvalues of a perturbed matrix
            for eps in [1e-8, 1e-4, 1e-2, 0.3, 3.0] {
                let mut b = a;
                for v in b.iter_mut().flatten() {
                    *v += eps * rnd();
                }
                let near = eig5(&b).unwrap();
                run(&a, &near, &mut st, &format!("case {case} eps {eps}"));
            }
            // bad guesses
            let ev = eig5(&a).unwrap();
            let bad: [&[(f64, f64)]; 7] = [
                &[],
                &ev[..3],
                &[ev.as_slice(), ev.as_slice()].concat(),
                &[(0.0, 0.0); 5],
                &[(f64::NAN, 0.0); 5],
                &[
                    (1e300, 1e300),
                    (1e300, -1e300),
                    (-1e300, 0.0),
                    (0.0, 1e-300),
                    (0.0, -1e-300),
                ],
                &[ev[0], ev[0], ev[0], ev[0], ev[0]],
            ];
            for (k, near) in bad.iter().enumerate() {
                run(&a, near, &mut st, &format!("case {case} bad guess {k}"));
            }
        }
        // hard matrices with their exact eigenvalues as guesses
        let mut t = [[0.0; 5]; 5];
        for i in 0..5 {
            t[i][i] = [1.0, 1.0, 1.0 + 1e-9, -2.0, 0.0][i];
        }
        t[0][1] = 1.0;
        for rep in 0..50 {
            let a = rotated(&mut rnd, &t);
            let near = [(1.0, 0.0), (1.0, 0.0), (1.0, 0.0), (0.0, 0.0), (-2.0, 0.0)];
            run(&a, &near, &mut st, &format!("defective {rep}"));
            let mut z = [[0.0; 5]; 5];
            z[rep % 5] = random_matrix(&mut rnd, 1.0)[0];
            run(&z, &near, &mut st, &format!("zero rows {rep}"));
        }
        let a = [[0.0; 5]; 5];
        assert_eq!(
            eig5_near(&a, &[(1.0, 0.0); 5]).unwrap(),
            vec![(0.0, 0.0); 5]
        );
        let mut a = random_matrix(&mut rnd, 1.0);
        a[1][2] = f64::NAN;
        assert!(eig5_near(&a, &[(1.0, 0.0); 5]).is_none());
        println!("{n} matrices, {by_newton} by Newton: {st:?}");
        assert!(by_newton > n / 3, "{n} {by_newton}");
    }
}
