//! Elimination of (q, r, beta): the linear system (6a), its determinant
//! (6b), the numerators (7)-(9) and the polynomials (10), (11) and (12) in p,
//! all built by exact polynomial arithmetic at one alpha.
//!
//! Plain (non-caret) derivatives with the J factors are used, so every
//! polynomial here equals the spec's caret form times a nonzero constant
//! (Jy Jz, or Jy Jz Jx ...): same roots, no division by inertia differences.
//! The extra pitch-rate moments roll.q and yaw.q keep the structure.

use super::poly::Poly;
use crate::model::equations::sin_cos;
use crate::model::{Coeffs, Controls, Kinematics, Model, ModelOptions};

/// The polynomials in p at one alpha.
#[derive(Debug, Clone, Copy)]
pub struct Elimination {
    /// det of the (q, r, beta) system, Eq. (6b): p times a quadratic.
    pub d: Poly,
    /// Numerators of q, r, beta (Eqs. 7-9): q = nq / d, etc.
    pub nq: Poly,
    pub nr: Poly,
    pub nb: Poly,
    /// Eq. (4) times d: the quartic (10).
    pub a: Poly,
    /// Eq. (5) times d (quartic (11)), or with qr kept times d^2 / p (sextic (12)).
    pub b: Poly,
    /// Longitudinal trim function T = (m0 + m_de de) - m_q Z0: the common
    /// factor of the constant terms, a(0) = T * a0_free, b(0) = T * b0_free.
    pub t: f64,
    /// |m0| + |m_q Z0|: what T is small relative to.
    pub t_scale: f64,
    pub a0_free: f64,
    pub b0_free: f64,
}

/// Everything the elimination needs from the coefficients at one alpha.
pub fn eliminate(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    alpha: f64,
    u: &Controls,
) -> Elimination {
    let sc = match opts.kinematics {
        Kinematics::Exact => sin_cos(alpha),
        Kinematics::SmallAngle => (alpha, 1.0),
    };
    eliminate_sc(model, opts, c, alpha, sc, u)
}

/// The two polynomials (10) and (11)/(12) with the trim factor and the T-free
/// constants: what the resultant needs.
#[derive(Debug, Clone, Copy)]
pub struct Pair {
    pub a: Poly,
    pub b: Poly,
    pub t: f64,
    pub t_scale: f64,
    pub a0_free: f64,
    pub b0_free: f64,
    /// [`spurious_factors`] at this alpha and these controls.
    pub spurious: [f64; 2],
}

/// Only the [`Pair`] of [`eliminate_sc`] (the same numbers; the numerators of
/// q, r, beta are not assembled).
#[inline(always)]
pub fn eliminate_pair(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    alpha: f64,
    sin_cos: (f64, f64),
    u: &Controls,
) -> Pair {
    let e = eliminate_sc(model, opts, c, alpha, sin_cos, u);
    let d = [e.d.coef(1), e.d.coef(2), e.d.coef(3)];
    let nb = [e.nb.coef(0), e.nb.coef(1), e.nb.coef(2)];
    Pair {
        spurious: spurious_factors(d, nb, opts.qr_term),
        a: e.a,
        b: e.b,
        t: e.t,
        t_scale: e.t_scale,
        a0_free: e.a0_free,
        b0_free: e.b0_free,
    }
}

/// [`eliminate`] with `alpha.sin_cos()` given (`sin_cos`, used with exact kinematics).
#[inline(always)]
pub fn eliminate_sc(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    alpha: f64,
    sin_cos: (f64, f64),
    u: &Controls,
) -> Elimination {
    let (jx, jy, jz) = (model.jx, model.jy, model.jz);
    let (sa, ca) = match opts.kinematics {
        Kinematics::Exact => sin_cos,
        Kinematics::SmallAngle => (alpha, 1.0),
    };
    let n0 = c.n_da * u.da_rad + c.n_dr * u.dr_rad;
    let l0 = c.l_da * u.da_rad + c.l_dr * u.dr_rad;
    let y0 = c.y_da * u.da_rad + c.y_dr * u.dr_rad;
    let m0 = c.m0 + c.m_de * u.de_rad;
    let z0 = c.z0 + c.z_de * u.de_rad + opts.pss_gravity(model);
    // M(p) [q r beta]^T = rhs(p), rows = yaw (1), pitch (2), alpha (3):
    //   [ n_q - Jz p   n_r    n_b ]         [ -(n0 + n_p p) ]
    //   [ m_q          Jy p   0   ]   rhs = [ -m0           ]
    //   [ 1            0      -p  ]         [ -z0           ]
    // Determinant and Cramer numerators expanded by hand (ascending powers of p);
    // the module tests check them against generic polynomial arithmetic.
    let t = m0 - c.m_q * z0;
    let (d, nb) = det_and_nb(model, c, n0, z0, t);
    let nq = [0.0, c.n_b * jy * z0 - c.n_r * m0, jy * n0, jy * c.n_p];
    let nr = [
        c.n_b * t,
        c.n_q * m0 - n0 * c.m_q,
        -jz * m0 - c.n_p * c.m_q,
        0.0,
    ];
    // (4) x D: (y_r - cos a) r + (sin a + y_p) p + y_b beta + y0 = 0       -> (10)
    // (5) x D with qr = 0: l_b beta + l_p p + l_q q + l_r r + l0 = 0      -> (11)
    let (ka, kp, kb) = (c.y_r - ca, sa + c.y_p, c.y_b);
    let mut a = [0.0; 5];
    let mut b4 = [0.0; 5];
    for k in 0..4 {
        a[k] += ka * nr[k] + kb * nb[k] + y0 * d[k];
        a[k + 1] += kp * d[k];
        b4[k] += c.l_b * nb[k] + c.l_q * nq[k] + c.l_r * nr[k] + l0 * d[k];
        b4[k + 1] += c.l_p * d[k];
    }
    // Constant terms: D(0) = Nq(0) = 0, Nr(0) = n_b T, Nb(0) = -n_r T.
    let a0_free = (c.y_r - ca) * c.n_b - c.y_b * c.n_r;
    let b4_free = c.l_r * c.n_b - c.l_b * c.n_r;
    let (b, b0_free) = if opts.qr_term {
        // (5) x D^2 / p, with -Jx q r: (D/p) B4 - Jx (Nq/p) Nr                 -> (12)
        let mut c6 = [0.0; 7];
        for i in 0..3 {
            for k in 0..5 {
                c6[i + k] += d[i + 1] * b4[k];
            }
            for k in 0..4 {
                c6[i + k] -= jx * nq[i + 1] * nr[k];
            }
        }
        (Poly::new(&c6), d[1] * b4_free - jx * nq[1] * c.n_b)
    } else {
        (Poly::new(&b4), b4_free)
    };
    let (d, nq, nr, nb, a) = (
        Poly::new(&d),
        Poly::new(&nq),
        Poly::new(&nr),
        Poly::new(&nb),
        Poly::new(&a),
    );
    Elimination {
        d,
        nq,
        nr,
        nb,
        a,
        b,
        t,
        t_scale: m0.abs() + (c.m_q * z0).abs(),
        a0_free,
        b0_free,
    }
}

/// D (Eq. 6b, ascending powers of p) and the numerator of beta (Eq. 9) from
/// the coefficients, n0 = n_da da + n_dr dr, Z0 and the trim function T.
#[inline(always)]
fn det_and_nb(model: &Model, c: &Coeffs, n0: f64, z0: f64, t: f64) -> ([f64; 4], [f64; 4]) {
    let (jy, jz) = (model.jy, model.jz);
    let d = [0.0, c.n_r * c.m_q - c.n_b * jy, -c.n_q * jy, jy * jz];
    let nb = [
        -c.n_r * t,
        jy * (n0 - c.n_q * z0),
        jy * (jz * z0 + c.n_p),
        0.0,
    ];
    (d, nb)
}

/// The resultant's zeros that are no PSS at all, as a factor to divide out.
///
/// Where D(p*) = 0 the (q, r, beta) system (6a) is singular; its right null
/// vector is (p*, -m_q / Jy, 1), so the adjugate has rank one with a unit beta
/// component, and where also Nb(p*) = 0 every numerator (7)-(9) vanishes.
/// Then (10) and (11) vanish at p* as well, and (12) = (D/p) (11) - Jx (Nq/p) Nr
/// vanishes to second order: p* is a common root, yet not a PSS (spec section 3:
/// roots of D are spurious). The alphas where this happens are the zeros of
/// E = Res_p(D/p, Nb), the resultant of two quadratics, and R~ has E (E^2 with
/// the qr term) as a factor. Dividing E out removes those zeros, which the scan
/// would otherwise bracket, or minimise as a tangency, at every setting.
///
/// Returns [E^k, E_s^k] (k = 2 with the qr term, else 1), E_s = the form for
/// the resultant in s = p^2 of the mirror-symmetric case, where D/p and Nb are
/// even and E = E_s^2. A factor that vanishes identically (to rounding of its
/// terms) is returned as 1: nothing is divided there. E^k changes sign only
/// at E's own zeros (never for k = 2), so every other sign change of R~ stays
/// where it is.
#[inline]
pub fn spurious_factors(d: [f64; 3], nb: [f64; 3], qr: bool) -> [f64; 2] {
    let ([u, v, w], u_terms, e_terms) = resultant_parts(d, nb);
    [
        spurious_power(u * u - v * w, 1e-12 * e_terms, qr),
        spurious_power(u, 1e-12 * u_terms, qr),
    ]
}

/// Res_p(D/p, Nb) = u^2 - v w of the quadratics d = D/p and nb = Nb (ascending
/// coefficients): [u, v, w], and the sizes of the terms of u and of u^2 - v w.
#[inline(always)]
fn resultant_parts(d: [f64; 3], nb: [f64; 3]) -> ([f64; 3], f64, f64) {
    let ([q0, q1, q2], [c0, c1, c2]) = (d, nb);
    let u_terms = (q2 * c0).abs() + (q0 * c2).abs();
    let e_terms = u_terms * u_terms
        + ((q2 * c1).abs() + (q1 * c2).abs()) * ((q1 * c0).abs() + (q0 * c1).abs());
    (
        [q2 * c0 - q0 * c2, q2 * c1 - q1 * c2, q1 * c0 - q0 * c1],
        u_terms,
        e_terms,
    )
}

/// E^k, or 1 where |E| is below `floor` (rounding of its terms) or E^k is not normal.
#[inline(always)]
fn spurious_power(e: f64, floor: f64, qr: bool) -> f64 {
    let f = if qr { e * e } else { e };
    if e.abs() > floor && f.is_normal() {
        f
    } else {
        1.0
    }
}

/// E of [`spurious_factors`] (the non-mirror one) at one alpha along a sweep,
/// where the controls are u_lo + s (u_hi - u_lo): Nb is affine in the
/// controls and D/p does not depend on them, so E is a quadratic in s.
#[derive(Clone, Copy)]
pub struct SpuriousAlongSweep {
    e: [f64; 3],
    floor: f64,
}

impl SpuriousAlongSweep {
    pub fn new(
        model: &Model,
        opts: &ModelOptions,
        c: &Coeffs,
        u_lo: &Controls,
        u_hi: &Controls,
    ) -> Self {
        let (d, lo) = spurious_terms(model, opts, c, u_lo);
        let (_, hi) = spurious_terms(model, opts, c, u_hi);
        // u, v, w of spurious_factors are affine in s
        let ((a, _, ta), (b, _, tb)) = (resultant_parts(d, lo), resultant_parts(d, hi));
        let [u0, v0, w0] = a;
        let [u1, v1, w1] = std::array::from_fn(|j| b[j] - a[j]);
        SpuriousAlongSweep {
            e: [
                u0 * u0 - v0 * w0,
                2.0 * u0 * u1 - (v0 * w1 + v1 * w0),
                u1 * u1 - v1 * w1,
            ],
            floor: 1e-12 * ta.max(tb),
        }
    }

    /// E at s.
    #[inline]
    pub fn e(&self, s: f64) -> f64 {
        self.e[0] + s * (self.e[1] + s * self.e[2])
    }

    /// E^k at s (k = 2 with the qr term), or 1 as in [`spurious_factors`].
    #[inline]
    pub fn factor(&self, s: f64, qr: bool) -> f64 {
        spurious_power(self.e(s), self.floor, qr)
    }

    /// The degree of E in s: 2, or less where the control does not enter
    /// (for example an aileron sweep of a model with no yaw due to aileron).
    pub fn degree(&self) -> usize {
        match self.e {
            [_, _, e2] if e2 != 0.0 => 2,
            [_, e1, _] if e1 != 0.0 => 1,
            _ => 0,
        }
    }
}

/// The arguments of [`spurious_factors`] straight from the coefficients (no
/// elimination): D/p, which does not depend on the controls, and Nb, which is
/// affine in them.
fn spurious_terms(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    u: &Controls,
) -> ([f64; 3], [f64; 3]) {
    let n0 = c.n_da * u.da_rad + c.n_dr * u.dr_rad;
    let m0 = c.m0 + c.m_de * u.de_rad;
    let z0 = c.z0 + c.z_de * u.de_rad + opts.pss_gravity(model);
    let (d, nb) = det_and_nb(model, c, n0, z0, m0 - c.m_q * z0);
    ([d[1], d[2], d[3]], [nb[0], nb[1], nb[2]])
}

impl Elimination {
    /// (q, r, beta) at a given p from Eqs. (7)-(9); None where D vanishes.
    pub fn qrb(&self, p: f64) -> Option<(f64, f64, f64)> {
        let (dv, ds) = self.d.eval_with_scale(p);
        if dv == 0.0 || dv.abs() <= 1e-13 * ds {
            return None;
        }
        Some((
            self.nq.eval(p) / dv,
            self.nr.eval(p) / dv,
            self.nb.eval(p) / dv,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::equations::pss_residual;
    use crate::model::{Curve, State5};

    fn model() -> Model {
        let mut m = Model {
            jx: 0.7057,
            jy: 0.9399,
            jz: 0.6955,
            g_over_v: 0.037,
            roll: Default::default(),
            pitch: Default::default(),
            yaw: Default::default(),
            alpha: Default::default(),
            beta: Default::default(),
        };
        let c = Curve::Const;
        m.roll.beta = c(-12.0);
        m.roll.p = c(-1.3);
        m.roll.r = c(0.4);
        m.roll.da = c(9.0);
        m.roll.dr = c(0.8);
        m.pitch.constant = c(0.3);
        m.pitch.alpha = c(-3.0);
        m.pitch.q = c(-0.45);
        m.pitch.de = c(-4.0);
        m.yaw.beta = c(2.5);
        m.yaw.p = c(-0.03);
        m.yaw.r = c(-0.25);
        m.yaw.da = c(-0.2);
        m.yaw.dr = c(-1.4);
        m.alpha.constant = c(-0.03);
        m.alpha.alpha = c(-0.55);
        m.alpha.de = c(-0.04);
        m.beta.beta = c(-0.12);
        m.beta.p = c(0.02);
        m.beta.r = c(0.06);
        m.beta.da = c(0.005);
        m.beta.dr = c(0.03);
        m
    }

    /// Caret derivatives and the spec's closed forms (10), (11), (12).
    struct Caret {
        nb: f64,
        np: f64,
        nr: f64,
        n0: f64,
        mq: f64,
        m0: f64,
        z0: f64,
        lb: f64,
        lp: f64,
        lr: f64,
        l0: f64,
        yb: f64,
        yp: f64,
        yr: f64,
        y0: f64,
    }

    fn caret(m: &Model, o: &ModelOptions, alpha: f64, u: &Controls) -> Caret {
        let c = m.coeffs(alpha);
        Caret {
            nb: c.n_b / m.jz,
            np: c.n_p / m.jz,
            nr: c.n_r / m.jz,
            n0: (c.n_da * u.da_rad + c.n_dr * u.dr_rad) / m.jz,
            mq: c.m_q / m.jy,
            m0: (c.m0 + c.m_de * u.de_rad) / m.jy,
            z0: c.z0 + c.z_de * u.de_rad + o.pss_gravity(m),
            lb: c.l_b / m.jx,
            lp: c.l_p / m.jx,
            lr: c.l_r / m.jx,
            l0: (c.l_da * u.da_rad + c.l_dr * u.dr_rad) / m.jx,
            yb: c.y_b,
            yp: c.y_p,
            yr: c.y_r,
            y0: c.y_da * u.da_rad + c.y_dr * u.dr_rad,
        }
    }

    fn assert_proportional(got: &Poly, want: &[f64]) {
        // find the constant k with got = k want
        let (i, _) = want
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
            .unwrap();
        let k = got.coef(i) / want[i];
        let scale = want.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for (j, w) in want.iter().enumerate() {
            assert!(
                (got.coef(j) - k * w).abs() <= 1e-11 * scale * k.abs(),
                "coefficient {j}: {} vs {} (k = {k})\n got {got:?}\n want {want:?}",
                got.coef(j),
                k * w
            );
        }
        assert!(got.deg() + 1 >= want.len());
    }

    #[test]
    fn polynomials_match_the_closed_forms_of_the_spec() {
        let m = model();
        for qr in [false, true] {
            let o = ModelOptions {
                qr_term: qr,
                ..Default::default()
            };
            for (alpha, u) in [
                (0.1, Controls::from_deg(-2.0, 15.0, 0.0)),
                (-0.2, Controls::from_deg(4.0, 7.0, 3.0)),
                (0.6, Controls::from_deg(-10.0, 0.0, -5.0)),
            ] {
                let e = eliminate(&m, &o, &m.coeffs(alpha), alpha, &u);
                let k = caret(&m, &o, alpha, &u);
                let (s, c) = alpha.sin_cos();
                let kk = k.mq * k.nr - k.nb;
                let a_want = [
                    -(k.m0 - k.z0 * k.mq) * (k.yb * k.nr - k.nb * (k.yr - c)),
                    k.y0 * kk + k.n0 * (k.yb - k.mq * (k.yr - c)),
                    k.yb * (k.z0 + k.np) + (k.yp + s) * kk - (k.yr - c) * (k.m0 + k.mq * k.np),
                    k.y0,
                    k.yp + s,
                ];
                assert_proportional(&e.a, &a_want);
                let b_want = [
                    (k.m0 - k.z0 * k.mq) * (k.lr * k.nb - k.lb * k.nr),
                    k.l0 * kk + k.n0 * (k.lb - k.lr * k.mq),
                    k.lp * kk + k.lb * (k.z0 + k.np) - k.lr * (k.m0 + k.mq * k.np),
                    k.l0,
                    k.lp,
                ];
                if !qr {
                    assert_proportional(&e.b, &b_want);
                } else {
                    // The paper's printed C coefficients (spec: they are correct).
                    let t = k.m0 - k.z0 * k.mq;
                    let w = k.nb * k.z0 - k.m0 * k.nr;
                    let c_want = [
                        t * (kk * (k.lr * k.nb - k.lb * k.nr) - k.nb * w),
                        kk * (k.l0 * kk + k.n0 * (k.lb - k.lr * k.mq)) - k.n0 * k.nb * t
                            + k.n0 * k.mq * w,
                        t * (k.lr * k.nb - k.lb * k.nr - k.nb * k.np)
                            + w * (k.m0 + k.mq * k.np)
                            + kk * (k.lp * kk + k.lb * (k.z0 + k.np) - k.lr * (k.m0 + k.mq * k.np))
                            + k.n0 * k.n0 * k.mq,
                        k.n0 * (k.m0 + k.lb + k.mq * (2.0 * k.np - k.lr)) + 2.0 * k.l0 * kk,
                        (k.m0 + k.mq * k.np) * (k.np - k.lr)
                            + 2.0 * k.lp * kk
                            + k.lb * (k.z0 + k.np),
                        k.l0,
                        k.lp,
                    ];
                    assert_proportional(&e.b, &c_want);
                }
                // the T-free constants
                assert!((e.a.coef(0) - e.t * e.a0_free).abs() < 1e-12 * (1.0 + e.a.norm()));
                assert!((e.b.coef(0) - e.t * e.b0_free).abs() < 1e-12 * (1.0 + e.b.norm()));
            }
        }
    }

    /// The hand-expanded determinant and numerators equal generic polynomial arithmetic.
    #[test]
    fn hand_expansion_equals_polynomial_arithmetic() {
        let mut m = model();
        m.roll.q = Curve::Const(0.07);
        m.yaw.q = Curve::Const(-0.05);
        let o = ModelOptions::default();
        let u = Controls::from_deg(1.0, 12.0, 2.0);
        let alpha = 0.15;
        let c = m.coeffs(alpha);
        let e = eliminate(&m, &o, &c, alpha, &u);
        let (jy, jz) = (m.jy, m.jz);
        let n0 = c.n_da * u.da_rad + c.n_dr * u.dr_rad;
        let m0 = c.m0 + c.m_de * u.de_rad;
        let z0 = c.z0 + c.z_de * u.de_rad + o.pss_gravity(&m);
        let lin = Poly::linear;
        let k = Poly::constant;
        let mm = [
            [lin(c.n_q, -jz), k(c.n_r), k(c.n_b)],
            [k(c.m_q), lin(0.0, jy), k(0.0)],
            [k(1.0), k(0.0), lin(0.0, -1.0)],
        ];
        let rhs = [lin(-n0, -c.n_p), k(-m0), k(-z0)];
        let det3 = |m: &[[Poly; 3]; 3]| -> Poly {
            let t1 = m[1][1].mul(&m[2][2]).sub(&m[1][2].mul(&m[2][1]));
            let t2 = m[1][0].mul(&m[2][2]).sub(&m[1][2].mul(&m[2][0]));
            let t3 = m[1][0].mul(&m[2][1]).sub(&m[1][1].mul(&m[2][0]));
            m[0][0]
                .mul(&t1)
                .sub(&m[0][1].mul(&t2))
                .add(&m[0][2].mul(&t3))
        };
        let with_col = |j: usize| {
            let mut x = mm;
            for (i, row) in x.iter_mut().enumerate() {
                row[j] = rhs[i];
            }
            det3(&x)
        };
        for (got, want) in [
            (e.d, det3(&mm)),
            (e.nq, with_col(0)),
            (e.nr, with_col(1)),
            (e.nb, with_col(2)),
        ] {
            for i in 0..4 {
                assert!(
                    (got.coef(i) - want.coef(i)).abs() < 1e-12 * (1.0 + want.norm()),
                    "{got:?} {want:?}"
                );
            }
        }
    }

    #[test]
    fn numerators_solve_the_linear_equations_and_roots_satisfy_all_five() {
        let mut m = model();
        m.roll.q = Curve::Const(0.07);
        m.yaw.q = Curve::Const(-0.05);
        let o = ModelOptions::default();
        let u = Controls::from_deg(1.0, 12.0, 2.0);
        let alpha = 0.15;
        let e = eliminate(&m, &o, &m.coeffs(alpha), alpha, &u);
        for p in [-1.3, 0.4, 2.2] {
            let (q, r, b) = e.qrb(p).unwrap();
            let f = pss_residual(
                &m,
                &o,
                &State5 {
                    r,
                    q,
                    alpha,
                    beta: b,
                    p,
                },
                &u,
            );
            for (i, fi) in f.iter().take(3).enumerate() {
                assert!(fi.abs() < 1e-12, "eq {i}: {fi}");
            }
            // (4) x D and (5) x D equal the polynomials
            let dv = e.d.eval(p);
            assert!((f[3] * dv - e.a.eval(p)).abs() < 1e-10 * (1.0 + e.a.norm()));
            assert!((f[4] * dv - e.b.eval(p)).abs() < 1e-10 * (1.0 + e.b.norm()));
        }
    }

    /// R~ = E^k R^ near a zero of E: the quotient by E^k is smooth there
    /// while R~ and E fall by orders of magnitude, and E^(k - 1) or E^(k + 1)
    /// leave a zero or a pole. Paper fighter at de = -2.8, where E vanishes
    /// near alpha = 4 deg (a root of D with every numerator zero).
    #[test]
    fn the_resultant_carries_the_spurious_factor_to_the_power_k() {
        use crate::pss::resultant::{deflated_resultant, deflated_resultant_with_t};
        let ac = crate::parse_aircraft(crate::presets::preset("paper-fighter").unwrap()).unwrap();
        for (qr, da) in [(false, 0.5), (true, 0.5), (false, 0.0), (true, 0.0)] {
            let mirror = da == 0.0;
            let u = Controls::from_deg(-2.8, da, 0.0);
            let pair = |a_deg: f64, qr: bool| {
                let a = a_deg.to_radians();
                let mo = ModelOptions {
                    qr_term: qr,
                    ..Default::default()
                };
                eliminate_pair(&ac.model, &mo, &ac.model.coeffs(a), a, a.sin_cos(), &u)
            };
            // E itself (the factor without the qr term), and R~ (in s = p^2 when mirrored)
            let e = |a_deg: f64| pair(a_deg, false).spurious[mirror as usize];
            let r = |a_deg: f64| {
                let p = pair(a_deg, qr);
                if mirror {
                    let (a, b) = (p.a.even_part_in_square(), p.b.even_part_in_square());
                    deflated_resultant(&a, &b, p.a0_free, p.b0_free)
                } else {
                    deflated_resultant_with_t(
                        &p.a,
                        &p.b,
                        p.a0_free,
                        p.b0_free,
                        Some((p.t, p.t_scale)),
                    )
                }
            };
            let (mut lo, mut hi) = (3.5, 4.03);
            assert!(e(lo) * e(hi) < 0.0, "qr {qr} da {da}: {} {}", e(lo), e(hi));
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                if e(m) * e(lo) > 0.0 {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            let k = if qr { 2 } else { 1 };
            for (power, smooth) in [(k, true), (k - 1, false), (k + 1, false)] {
                let q = |d: f64| r(lo + d) / e(lo + d).powi(power);
                let (near, far) = (q(1e-3), q(1e-2));
                let agree = (near / far - 1.0).abs() < 0.05 && (q(-1e-3) / near - 1.0).abs() < 0.05;
                assert_eq!(
                    agree, smooth,
                    "qr {qr} da {da} power {power}: {near:e} {far:e}"
                );
            }
            // and R~ itself falls like distance^k
            let fall = (r(lo + 1e-3) / r(lo + 1e-1)).abs();
            assert!(fall < 3.0 * 0.01f64.powi(k), "qr {qr} da {da}: {fall:e}");
        }
    }
}
