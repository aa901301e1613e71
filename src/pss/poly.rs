//! Small dense polynomials in one variable (coefficients ascending), the
//! arithmetic the PSS elimination needs, and robust real-root isolation on a
//! bounded interval.

/// Maximum degree handled without allocation (the sextic (12) times a quadratic fits).
pub const MAX_DEG: usize = 10;

/// Polynomial `c[0] + c[1] x + ... + c[deg] x^deg` with a fixed-capacity buffer.
#[derive(Clone, Copy, PartialEq)]
pub struct Poly {
    c: [f64; MAX_DEG + 1],
    /// Formal degree (leading coefficient may be zero).
    deg: usize,
}

impl std::fmt::Debug for Poly {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.coeffs()).finish()
    }
}

impl Poly {
    pub const ZERO: Poly = Poly {
        c: [0.0; MAX_DEG + 1],
        deg: 0,
    };

    /// From ascending coefficients (at most MAX_DEG + 1 of them; extra are ignored).
    pub fn new(coeffs: &[f64]) -> Poly {
        let mut p = Poly::ZERO;
        let n = coeffs.len().min(MAX_DEG + 1);
        p.c[..n].copy_from_slice(&coeffs[..n]);
        p.deg = n.saturating_sub(1);
        p
    }

    /// a + b x
    pub fn linear(a: f64, b: f64) -> Poly {
        Poly::new(&[a, b])
    }

    pub fn constant(a: f64) -> Poly {
        Poly::new(&[a])
    }

    pub fn deg(&self) -> usize {
        self.deg
    }

    pub fn coeffs(&self) -> &[f64] {
        &self.c[..=self.deg]
    }

    /// Coefficient of x^k (zero beyond the degree).
    pub fn coef(&self, k: usize) -> f64 {
        if k <= self.deg {
            self.c[k]
        } else {
            0.0
        }
    }

    pub fn add(&self, o: &Poly) -> Poly {
        let mut r = Poly::ZERO;
        r.deg = self.deg.max(o.deg);
        for k in 0..=r.deg {
            r.c[k] = self.coef(k) + o.coef(k);
        }
        r
    }

    pub fn sub(&self, o: &Poly) -> Poly {
        self.add(&o.scale(-1.0))
    }

    pub fn scale(&self, k: f64) -> Poly {
        let mut r = *self;
        for x in r.c[..=r.deg].iter_mut() {
            *x *= k;
        }
        r
    }

    /// Product; the degree is capped at MAX_DEG (callers stay far below it).
    pub fn mul(&self, o: &Poly) -> Poly {
        let mut r = Poly::ZERO;
        r.deg = (self.deg + o.deg).min(MAX_DEG);
        for i in 0..=self.deg {
            for j in 0..=o.deg {
                if i + j <= MAX_DEG {
                    r.c[i + j] += self.c[i] * o.c[j];
                }
            }
        }
        r
    }

    /// Divide by x, dropping the constant term (exact when it is zero).
    pub fn shift_down(&self) -> Poly {
        let mut r = Poly::ZERO;
        r.deg = self.deg.saturating_sub(1);
        for k in 1..=self.deg {
            r.c[k - 1] = self.c[k];
        }
        r
    }

    /// Keep only the even powers as a polynomial in s = x^2.
    pub fn even_part_in_square(&self) -> Poly {
        let mut r = Poly::ZERO;
        r.deg = self.deg / 2;
        for k in 0..=r.deg {
            r.c[k] = self.c[2 * k];
        }
        r
    }

    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let mut v = 0.0;
        for k in (0..=self.deg).rev() {
            v = v * x + self.c[k];
        }
        v
    }

    /// Value and an error scale: sum of |c_k| |x|^k (rounding in `eval` is a small multiple of eps times it).
    #[inline]
    pub fn eval_with_scale(&self, x: f64) -> (f64, f64) {
        let mut v = 0.0;
        let mut s = 0.0;
        let ax = x.abs();
        for k in (0..=self.deg).rev() {
            v = v * x + self.c[k];
            s = s * ax + self.c[k].abs();
        }
        (v, s)
    }

    pub fn derivative(&self) -> Poly {
        let mut r = Poly::ZERO;
        r.deg = self.deg.saturating_sub(1);
        for k in 1..=self.deg {
            r.c[k - 1] = self.c[k] * k as f64;
        }
        r
    }

    /// Euclidean norm of the coefficient vector.
    pub fn norm(&self) -> f64 {
        self.coeffs().iter().map(|x| x * x).sum::<f64>().sqrt()
    }

    /// Degree after dropping leading coefficients that are negligible relative to the rest.
    fn effective_degree(&self) -> usize {
        let n = self.norm();
        let mut d = self.deg;
        while d > 0 && self.c[d].abs() <= 1e-14 * n {
            d -= 1;
        }
        d
    }

    /// All real roots in [lo, hi], ascending. A root of even multiplicity
    /// (tangency) is reported when |P| at the critical point is within rounding.
    ///
    /// Method: the roots of P' split [lo, hi] into intervals on which P is
    /// monotone; each sign change there is one root, found by safeguarded
    /// Newton-bisection. Recursion on P' gives its roots the same way, so no
    /// root is missed however close two roots are (down to rounding).
    pub fn real_roots_in(&self, lo: f64, hi: f64) -> Vec<f64> {
        let mut out = RootBuf::default();
        self.roots_rec(lo, hi, &mut out);
        out.as_slice().to_vec()
    }

    // On the stack (no allocation per level: this runs once per root alpha of
    // every PSS search).
    fn roots_rec(&self, lo: f64, hi: f64, out: &mut RootBuf) {
        let d = self.effective_degree();
        if d == 0 {
            return;
        }
        let mut p = *self;
        p.deg = d;
        if d == 1 {
            let x = -p.c[0] / p.c[1];
            if x >= lo && x <= hi && x.is_finite() {
                out.push(x);
            }
            return;
        }
        let mut crit = RootBuf::default();
        p.derivative().roots_rec(lo, hi, &mut crit);
        let mut pts = [0.0f64; MAX_DEG + 2];
        let mut np = 0;
        pts[np] = lo;
        np += 1;
        for &x in crit.as_slice() {
            if x > lo && x < hi {
                pts[np] = x;
                np += 1;
            }
        }
        pts[np] = hi;
        np += 1;
        let eps = 8.0 * f64::EPSILON;
        for w in pts[..np].windows(2) {
            let (a, b) = (w[0], w[1]);
            let (fa, sa) = p.eval_with_scale(a);
            let (fb, _) = p.eval_with_scale(b);
            if fa == 0.0 || fa.abs() <= eps * sa {
                out.push_unique(a);
                continue;
            }
            if fa.signum() != fb.signum() && fb != 0.0 {
                out.push(p.monotone_root(a, b, fa));
            }
        }
        // the right end itself
        let (fh, sh) = p.eval_with_scale(hi);
        if fh == 0.0 || fh.abs() <= eps * sh {
            out.push_unique(hi);
        }
        out.sort();
    }

    /// The single root of a monotone P on [a, b] with a sign change (f(a) = fa).
    fn monotone_root(&self, mut a: f64, mut b: f64, fa: f64) -> f64 {
        let dp = self.derivative();
        let sa = fa.signum();
        let mut x = 0.5 * (a + b);
        for _ in 0..200 {
            let (fx, sx) = self.eval_with_scale(x);
            if fx == 0.0 {
                return x;
            }
            let d = dp.eval(x);
            // P at rounding level and a Newton correction below 1e-12: x is as
            // good as the arithmetic allows (waiting for the bracket or the last
            // ulp costs ~8 more steps). Not for clustered roots, where P' is
            // small and the correction stays large.
            if fx.abs() <= 4.0 * f64::EPSILON * sx && (fx / d).abs() <= 1e-12 * (1.0 + x.abs()) {
                return x;
            }
            if fx.signum() == sa {
                a = x;
            } else {
                b = x;
            }
            let newton = x - fx / d;
            let prev = x;
            x = if d != 0.0 && newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
            if (b - a).abs() <= 4.0 * f64::EPSILON * (a.abs() + b.abs()) + f64::MIN_POSITIVE {
                break;
            }
            // converged Newton step
            if (x - prev).abs() <= 2.0 * f64::EPSILON * x.abs() {
                break;
            }
        }
        x
    }
}

/// At most MAX_DEG roots, on the stack.
#[derive(Default)]
struct RootBuf {
    v: [f64; MAX_DEG],
    n: usize,
}

impl RootBuf {
    fn as_slice(&self) -> &[f64] {
        &self.v[..self.n]
    }

    /// Keeps the first MAX_DEG (a polynomial of degree <= MAX_DEG has no more).
    fn push(&mut self, x: f64) {
        if self.n < MAX_DEG {
            self.v[self.n] = x;
            self.n += 1;
        }
    }

    fn push_unique(&mut self, x: f64) {
        if !self
            .as_slice()
            .iter()
            .any(|y| (y - x).abs() <= 1e-12 * (1.0 + x.abs()))
        {
            self.push(x);
        }
    }

    fn sort(&mut self) {
        let n = self.n;
        self.v[..n].sort_by(f64::total_cmp);
    }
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
    fn arithmetic() {
        let a = Poly::new(&[1.0, 2.0]);
        let b = Poly::new(&[-1.0, 0.0, 3.0]);
        assert_eq!(a.mul(&b).coeffs(), &[-1.0, -2.0, 3.0, 6.0]);
        assert_eq!(a.add(&b).coeffs(), &[0.0, 2.0, 3.0]);
        assert_eq!(b.derivative().coeffs(), &[0.0, 6.0]);
        assert_eq!(b.shift_down().coeffs(), &[0.0, 3.0]);
        assert_eq!(b.even_part_in_square().coeffs(), &[-1.0, 3.0]);
        assert_eq!(b.eval(2.0), 11.0);
    }

    #[test]
    fn finds_all_real_roots_including_close_and_double_ones() {
        let cases: &[&[f64]] = &[
            &[-3.0, -1.0, 0.5, 2.0],
            &[1.0, 1.0 + 1e-7, 2.0, -4.0],
            &[0.0, 0.3, 0.3 + 1e-6],
            &[-0.5, 1.5, 1.5001, 1.5002, 2.5, 3.0],
        ];
        for r in cases {
            let p = from_roots(r, 2.5);
            let got = p.real_roots_in(-10.0, 10.0);
            assert_eq!(got.len(), r.len(), "{r:?} -> {got:?}");
            let mut want = r.to_vec();
            want.sort_by(f64::total_cmp);
            for (g, w) in got.iter().zip(&want) {
                // close pairs are ill-conditioned: ~sqrt(eps) accuracy is all rounding allows
                assert!((g - w).abs() < 1e-6, "{got:?} vs {want:?}");
            }
        }
        // exact double root
        let p = from_roots(&[1.0, 1.0, -2.0], 1.0);
        let got = p.real_roots_in(-5.0, 5.0);
        assert!(got.iter().any(|x| (x - 1.0).abs() < 1e-7), "{got:?}");
        assert!(got.iter().any(|x| (x + 2.0).abs() < 1e-12), "{got:?}");
        // no real roots
        assert!(Poly::new(&[1.0, 0.0, 1.0])
            .real_roots_in(-9.0, 9.0)
            .is_empty());
    }

    #[test]
    fn vanishing_leading_coefficient_is_harmless() {
        // 1e-20 x^4 + (x - 1)(x + 2)
        let p = Poly::new(&[-2.0, 1.0, 1.0, 0.0, 1e-20]);
        let got = p.real_roots_in(-10.0, 10.0);
        assert_eq!(got.len(), 2, "{got:?}");
    }
}
