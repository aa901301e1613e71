//! The resultant of the two PSS polynomials with the spurious p = 0 root
//! divided out exactly.
//!
//! Res(A, B) (Sylvester) vanishes at every alpha where (10) and (11)/(12)
//! share a root. Both constant terms carry the longitudinal trim factor T
//! (spec section 3), so Res = T * R~ and Res has a spurious zero wherever T
//! does (p = 0 is then a common root for every aileron). In the Sylvester
//! matrix the constant terms a0, b0 are the only entries of the last column,
//! so by linearity of the determinant in that column
//!     Res(A, B) = T * det(S with a0, b0 replaced by a0/T, b0/T),
//! and the second determinant R~ is computed directly from the T-free
//! constants: no division, no cancellation, no spurious zero. What is left
//! vanishes exactly at the alpha of genuine common roots (p != 0), plus the
//! isolated alpha where a common root is also a root of D: there R~ has the
//! factor E (E^2 with the qr term) of `elimination::spurious_factors`, which
//! the scan divides out.

use super::elimination::Pair;
use super::poly::Poly;

const N: usize = 12;

/// R~(alpha) for polynomials `a`, `b` (formal degrees as given) whose constant
/// terms are T*a0_free and T*b0_free. Each polynomial is normalised to unit
/// coefficient norm first: this changes the value by a positive factor only,
/// so the sign (all the search uses) is unchanged.
pub fn deflated_resultant(a: &Poly, b: &Poly, a0_free: f64, b0_free: f64) -> f64 {
    deflated_resultant_with_t(a, b, a0_free, b0_free, None)
}

/// As [`deflated_resultant`]; when the trim factor `t` (with its scale) is
/// given, [`deflated_resultant_scaled`] with the polynomials' own norm factors:
/// the Bezout forms divided by T where T is not small (the same value at a
/// fraction of the cost), the deflated Sylvester determinant near T = 0.
pub fn deflated_resultant_with_t(
    a: &Poly,
    b: &Poly,
    a0_free: f64,
    b0_free: f64,
    t: Option<(f64, f64)>,
) -> f64 {
    if let Some(t) = t {
        let (ka, kb) = norm_factors(a, b, a0_free, b0_free);
        return deflated_resultant_scaled(a, b, a0_free, b0_free, t, ka, kb);
    }
    // Fixed sizes for the cases the solver meets (quartic-quartic, quartic-sextic,
    // and their halves in s = p^2), so the matrix lives on the stack at its size.
    match a.deg() + b.deg() {
        8 => deflated_n::<8>(a, b, a0_free, b0_free),
        10 => deflated_n::<10>(a, b, a0_free, b0_free),
        4 => deflated_n::<4>(a, b, a0_free, b0_free),
        5 => deflated_n::<5>(a, b, a0_free, b0_free),
        s if s > 0 && s <= N => deflated_n::<N>(a, b, a0_free, b0_free),
        _ => f64::NAN,
    }
}

/// R~ of (ka A, kb B) with fixed scale factors `ka`, `kb` instead of the
/// polynomials' own norms, and with the trim factor (t, t_scale): where T is
/// not small, the Bezout determinant divided by T (for two quartics Res =
/// det(Bez); for the quartic and the sextic see `bezout_4_6`). With the
/// factors fixed this is a polynomial in any quantity the coefficients are
/// polynomial in (the controls: degree 8 for two quartics, 14 for the
/// quartic and the sextic), which a sweep uses to interpolate it in the control.
#[inline]
pub fn deflated_resultant_scaled(
    a: &Poly,
    b: &Poly,
    a0_free: f64,
    b0_free: f64,
    (t, t_scale): (f64, f64),
    ka: f64,
    kb: f64,
) -> f64 {
    if a.deg() == 4 && b.deg() == 4 && t.abs() > 1e-3 * t_scale {
        return bezout_det::<4>(a, b, ka, kb) / t;
    }
    if let Some(r) = bezout_4_6(a, b, (t, t_scale), ka, kb) {
        return r;
    }
    match a.deg() + b.deg() {
        8 => deflated_k::<8>(a, b, a0_free, b0_free, ka, kb),
        10 => deflated_k::<10>(a, b, a0_free, b0_free, ka, kb),
        s if s > 0 && s <= N => deflated_k::<N>(a, b, a0_free, b0_free, ka, kb),
        _ => f64::NAN,
    }
}

/// The scale factors [`deflated_resultant_with_t`] uses: 1 / the coefficient
/// norms of A and B with their T-free constants.
#[inline]
pub fn norm_factors(a: &Poly, b: &Poly, a0_free: f64, b0_free: f64) -> (f64, f64) {
    (
        1.0 / norm_with_free(a, a0_free),
        1.0 / norm_with_free(b, b0_free),
    )
}

#[inline(never)]
fn deflated_k<const M: usize>(
    a: &Poly,
    b: &Poly,
    a0_free: f64,
    b0_free: f64,
    ka: f64,
    kb: f64,
) -> f64 {
    let (m, n) = (a.deg(), b.deg());
    let size = m + n;
    let mut s = [[0.0f64; M]; M];
    for i in 0..n {
        for k in 0..=m {
            s[i][i + k] = a.coef(m - k) * ka;
        }
    }
    for i in 0..m {
        for k in 0..=n {
            s[n + i][i + k] = b.coef(n - k) * kb;
        }
    }
    s[n - 1][size - 1] = a0_free * ka;
    s[n + m - 1][size - 1] = b0_free * kb;
    det(&mut s, size)
}

#[inline(never)]
fn deflated_n<const M: usize>(a: &Poly, b: &Poly, a0_free: f64, b0_free: f64) -> f64 {
    let (m, n) = (a.deg(), b.deg());
    let size = m + n;
    let na = norm_with_free(a, a0_free);
    let nb = norm_with_free(b, b0_free);
    let mut s = [[0.0f64; M]; M];
    // rows 0..n: shifts of A (descending coefficients); rows n..n+m: shifts of B
    for i in 0..n {
        for k in 0..=m {
            s[i][i + k] = a.coef(m - k) / na;
        }
    }
    for i in 0..m {
        for k in 0..=n {
            s[n + i][i + k] = b.coef(n - k) / nb;
        }
    }
    // last column: only the last A-shift row and the last B-shift row have entries
    s[n - 1][size - 1] = a0_free / na;
    s[n + m - 1][size - 1] = b0_free / nb;
    det(&mut s, size)
}

/// det of the Bezout matrix of (ka A, kb B), both taken with formal degree N
/// (A padded with zero leading coefficients when it is of lower degree):
/// (A(x)B(y) - A(y)B(x)) / (x - y) = sum c_ij x^i y^j.
fn bezout_det<const N: usize>(a: &Poly, b: &Poly, ka: f64, kb: f64) -> f64 {
    let av: [f64; 8] = std::array::from_fn(|k| if k <= N { a.coef(k) * ka } else { 0.0 });
    let bv: [f64; 8] = std::array::from_fn(|k| if k <= N { b.coef(k) * kb } else { 0.0 });
    let dd = |p: usize, q: usize| av[p] * bv[q] - av[q] * bv[p];
    let mut c = [[0.0f64; N]; N];
    // c_{i,j} = D_{i+1,j} + c_{i+1,j-1}
    for i in (0..N).rev() {
        for j in 0..N {
            let mut v = dd(i + 1, j);
            if j > 0 && i + 1 < N {
                v += c[i + 1][j - 1];
            }
            c[i][j] = v;
        }
    }
    if N == 4 {
        return det4(std::array::from_fn(|i| std::array::from_fn(|j| c[i][j])));
    }
    det(&mut c, N)
}

/// 4x4 determinant by Laplace expansion in the 2x2 minors of the top and
/// bottom row pairs: about 50 flops and no branches, against ~400
/// instructions for pivoted elimination (callgrind). Every term is a product of four entries, so the
/// rounding error stays a few ulps of sum |terms|, the same scale as the
/// pivoted form's.
fn det4(m: [[f64; 4]; 4]) -> f64 {
    let s = |i: usize, j: usize| m[0][i] * m[1][j] - m[0][j] * m[1][i];
    let c = |i: usize, j: usize| m[2][i] * m[3][j] - m[2][j] * m[3][i];
    s(0, 1) * c(2, 3) - s(0, 2) * c(1, 3) + s(0, 3) * c(1, 2) + s(1, 2) * c(0, 3)
        - s(1, 3) * c(0, 2)
        + s(2, 3) * c(0, 1)
}

/// R~ of (ka A, kb B) for the quartic (10) and the sextic (12) by the 6x6
/// Bezout matrix (A padded to degree 6) instead of the 10x10 Sylvester one:
/// det(Bez) = -b6^2 Res(A, B) (checked in the tests), so R~ = Res / T =
/// -det(Bez) / ((kb b6)^2 T). None where T or b6 is small, since the
/// divisions would then lose digits (the caller uses the Sylvester form).
#[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN in T or b6 must mean None
fn bezout_4_6(a: &Poly, b: &Poly, (t, t_scale): (f64, f64), ka: f64, kb: f64) -> Option<f64> {
    if a.deg() != 4 || b.deg() != 6 || !(t.abs() > 1e-3 * t_scale) {
        return None;
    }
    let b6 = b.coef(6);
    if !(b6.abs() > 1e-3 * b.norm()) {
        return None;
    }
    let kb6 = kb * b6;
    Some(-bezout_det::<6>(a, b, ka, kb) / (kb6 * kb6 * t))
}

#[inline]
fn norm_with_free(p: &Poly, free: f64) -> f64 {
    let s = (free * free + p.coeffs()[1..].iter().map(|c| c * c).sum::<f64>()).sqrt();
    if s > 0.0 && s.is_finite() {
        s
    } else {
        1.0
    }
}

/// Determinant of the leading n x n block by LU with partial pivoting (destroys `m`).
fn det<const M: usize>(m: &mut [[f64; M]; M], n: usize) -> f64 {
    let mut d = 1.0;
    for col in 0..n {
        let mut piv = col;
        let mut best = m[col][col].abs();
        for (r, row) in m.iter().enumerate().take(n).skip(col + 1) {
            let v = row[col].abs();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best == 0.0 {
            return 0.0;
        }
        if piv != col {
            m.swap(piv, col);
            d = -d;
        }
        let pv = m[col][col];
        d *= pv;
        let inv = 1.0 / pv;
        let (top, rest) = m.split_at_mut(col + 1);
        let prow = &top[col];
        for row in rest.iter_mut().take(n - col - 1) {
            let f = row[col] * inv;
            if f != 0.0 {
                for c in col + 1..n {
                    row[c] -= f * prow[c];
                }
            }
        }
    }
    d
}

/// Plain Sylvester resultant (for tests).
impl Pair {
    /// [`norm_factors`] of this pair.
    pub fn norm_factors(&self) -> (f64, f64) {
        norm_factors(&self.a, &self.b, self.a0_free, self.b0_free)
    }

    /// [`deflated_resultant_scaled`] of this pair, with the factors `(ka, kb)`
    /// of a reference pair (a sweep scales every setting alike).
    pub fn resultant_scaled(&self, (ka, kb): (f64, f64)) -> f64 {
        deflated_resultant_scaled(
            &self.a,
            &self.b,
            self.a0_free,
            self.b0_free,
            (self.t, self.t_scale),
            ka,
            kb,
        )
    }
}

#[cfg(test)]
pub fn resultant(a: &Poly, b: &Poly) -> f64 {
    let (m, n) = (a.deg(), b.deg());
    let size = m + n;
    let mut s = [[0.0f64; N]; N];
    for i in 0..n {
        for k in 0..=m {
            s[i][i + k] = a.coef(m - k);
        }
    }
    for i in 0..m {
        for k in 0..=n {
            s[n + i][i + k] = b.coef(n - k);
        }
    }
    det(&mut s, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(r: &[f64], lead: f64) -> Poly {
        let mut p = Poly::constant(lead);
        for &x in r {
            p = p.mul(&Poly::linear(-x, 1.0));
        }
        p
    }

    #[test]
    fn sylvester_resultant_is_the_product_formula() {
        // Res(A, B) = a_m^n prod B(x_i)
        let ra = [1.0, -2.0, 0.5, 3.0];
        let a = from_roots(&ra, 2.0);
        let b = Poly::new(&[1.0, -1.0, 0.3, 0.2, -0.7]);
        let want = 2.0f64.powi(4) * ra.iter().map(|x| b.eval(*x)).product::<f64>();
        let got = resultant(&a, &b);
        assert!((got - want).abs() < 1e-9 * want.abs(), "{got} {want}");
    }

    #[test]
    fn laplace_4x4_determinant_equals_elimination() {
        let mut rnd = crate::testutil::uniform(99);
        for _ in 0..200 {
            let m: [[f64; 4]; 4] = std::array::from_fn(|_| std::array::from_fn(|_| rnd()));
            let mut e = m;
            let want = det(&mut e, 4);
            assert!((det4(m) - want).abs() < 1e-13, "{} {want}", det4(m));
        }
        let mut sing = [
            [1.0, 2.0, 3.0, 4.0],
            [2.0, 4.0, 6.0, 8.0],
            [0.0, 1.0, 0.0, 1.0],
            [5.0, 0.0, 1.0, 2.0],
        ];
        assert_eq!(det4(sing), 0.0);
        sing[1][0] = 3.0;
        let mut e = sing;
        assert!((det4(sing) - det(&mut e, 4)).abs() < 1e-12);
    }

    #[test]
    fn bezout_path_equals_the_deflated_sylvester_determinant() {
        let (af, bf) = (0.6, -0.35);
        for t in [1.0, 0.3, -2.0, 0.05] {
            let a = Poly::new(&[t * af, 0.7, -1.1, 0.4, 0.9]);
            let b = Poly::new(&[t * bf, -0.3, 0.8, 0.2, -1.5]);
            let syl = deflated_resultant(&a, &b, af, bf);
            let bez = deflated_resultant_with_t(&a, &b, af, bf, Some((t, 1.0)));
            assert!(
                (syl - bez).abs() < 1e-12 * syl.abs().max(1e-300),
                "{t}: {syl} {bez}"
            );
        }
        // vanishing leading coefficient (A4 = sin alpha + y_p = 0)
        let a = Poly::new(&[0.2 * af, 0.7, -1.1, 0.4, 0.0]);
        let b = Poly::new(&[0.2 * bf, -0.3, 0.8, 0.2, -1.5]);
        let syl = deflated_resultant(&a, &b, af, bf);
        let bez = deflated_resultant_with_t(&a, &b, af, bf, Some((0.2, 1.0)));
        assert!((syl - bez).abs() < 1e-12 * syl.abs(), "{syl} {bez}");
    }

    #[test]
    fn bezout_path_of_the_quartic_and_the_sextic_equals_the_sylvester_determinant() {
        let (af, bf) = (0.6, -0.35);
        for (t, b6) in [(1.0, -1.5), (0.3, 0.8), (-2.0, 2.5), (0.05, -0.2)] {
            let a = Poly::new(&[t * af, 0.7, -1.1, 0.4, 0.9]);
            let b = Poly::new(&[t * bf, -0.3, 0.8, 0.2, -1.5, 0.6, b6]);
            let syl = deflated_resultant(&a, &b, af, bf);
            let bez = deflated_resultant_with_t(&a, &b, af, bf, Some((t, 1.0)));
            assert!(
                (syl - bez).abs() < 1e-12 * syl.abs().max(1e-300),
                "{t}: {syl} {bez}"
            );
            // the fixed-factor form a sweep interpolates
            let (ka, kb) = (0.37, 1.9);
            let syl_k = deflated_k::<10>(&a, &b, af, bf, ka, kb);
            let bez_k = deflated_resultant_scaled(&a, &b, af, bf, (t, 1.0), ka, kb);
            assert!(
                (syl_k - bez_k).abs() < 1e-12 * syl_k.abs(),
                "{syl_k} {bez_k}"
            );
            assert!(bezout_4_6(&a, &b, (t, 1.0), ka, kb).is_some());
        }
        // a small leading sextic coefficient (roll damping near zero) or a small
        // trim factor: the Sylvester form is used
        let a = Poly::new(&[0.6, 0.7, -1.1, 0.4, 0.9]);
        let b = Poly::new(&[-0.35, -0.3, 0.8, 0.2, -1.5, 0.6, 1e-4]);
        assert!(bezout_4_6(&a, &b, (1.0, 1.0), 1.0, 1.0).is_none());
        assert!(bezout_4_6(&a, &b, (1e-4, 1.0), 1.0, 1.0).is_none());
    }

    #[test]
    fn bezout_and_sylvester_forms_agree_on_the_shipped_aircraft() {
        use crate::model::{Controls, ModelOptions};
        for (name, qr) in [
            ("paper-fighter", false),
            ("paper-fighter", true),
            ("f16", false),
            ("f16", true),
        ] {
            let mo = ModelOptions {
                qr_term: qr,
                ..Default::default()
            };
            let ac = crate::parse_aircraft(crate::presets::preset(name).unwrap()).unwrap();
            for (de, da, dr) in [(4.0, 18.0, 0.0), (-10.8, 5.0, 0.0), (-2.8, 30.0, 3.0)] {
                let u = Controls::from_deg(de, da, dr);
                let vals: Vec<(f64, f64)> = (0..=900)
                    .map(|k| {
                        let alpha = (-30.0 + 0.1 * k as f64).to_radians();
                        let c = ac.model.coeffs(alpha);
                        let e = crate::pss::elimination::eliminate_pair(
                            &ac.model,
                            &mo,
                            &c,
                            alpha,
                            alpha.sin_cos(),
                            &u,
                        );
                        let (ka, kb) = e.norm_factors();
                        let syl = if qr {
                            deflated_k::<10>(&e.a, &e.b, e.a0_free, e.b0_free, ka, kb)
                        } else {
                            deflated_k::<8>(&e.a, &e.b, e.a0_free, e.b0_free, ka, kb)
                        };
                        (syl, e.resultant_scaled((ka, kb)))
                    })
                    .collect();
                let scale = vals.iter().fold(0.0f64, |m, v| m.max(v.0.abs()));
                let worst = vals
                    .iter()
                    .map(|(s, b)| (s - b).abs() / scale)
                    .fold(0.0, f64::max);
                assert!(worst < 1e-10, "{name} qr {qr} {de} {da} {dr}: {worst:e}");
            }
        }
    }

    #[test]
    fn deflation_removes_exactly_the_factor_t() {
        let a_hi = [0.0, 0.7, -1.1, 0.4, 0.9];
        let b_hi = [0.0, -0.3, 0.8, 0.2, -1.5];
        let (af, bf) = (0.6, -0.35);
        for t in [1.0, 0.3, -2.0, 1e-3] {
            let mut a = Poly::new(&a_hi);
            let mut b = Poly::new(&b_hi);
            let mut ac = a.coeffs().to_vec();
            ac[0] = t * af;
            a = Poly::new(&ac);
            let mut bc = b.coeffs().to_vec();
            bc[0] = t * bf;
            b = Poly::new(&bc);
            let full = resultant(&a, &b);
            let defl = deflated_resultant(&a, &b, af, bf)
                * norm_with_free(&a, af).powi(4)
                * norm_with_free(&b, bf).powi(4);
            assert!(
                (full - t * defl).abs() < 1e-12 * (1.0 + full.abs()),
                "{t}: {full} {defl}"
            );
        }
        // at T = 0 the deflated resultant is not zero (no spurious root)
        let a = Poly::new(&a_hi);
        let b = Poly::new(&b_hi);
        let r = deflated_resultant(&a, &b, af, bf);
        assert!(r.abs() > 1e-6, "{r}");
    }
}
