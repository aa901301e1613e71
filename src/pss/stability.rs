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
mod eispack_ref;
#[cfg(test)]
mod tests;
