//! The equations of motion: the paper's Appendix (A1)-(A7) for time
//! histories, the PSS equations (1)-(5), and their Jacobians (the stability
//! matrix of Eq. 13, computed exactly for the model that is integrated).

use super::{Coeffs, Controls, Gravity, Kinematics, Model, ModelOptions, State5, DEG};

/// Full 7-state vector for time histories: (r, q, alpha, beta, p, phi, theta).
pub type State7 = [f64; 7];

/// sin and cos of `x`. On wasm32 std's `sin_cos` is two libm calls, each with
/// its own argument reduction; `libm::sincos` shares one and gives the same
/// values (std's sin and cos there are the same libm code).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(target_arch = "wasm32")]
    {
        libm::sincos(x)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        x.sin_cos()
    }
}

/// sin/cos of alpha as the kinematic option requires, with their alpha-derivatives.
#[inline]
fn kin(k: Kinematics, alpha: f64) -> (f64, f64, f64, f64) {
    match k {
        // (sin, cos, dsin, dcos)
        Kinematics::Exact => {
            let (s, c) = sin_cos(alpha);
            (s, c, c, -s)
        }
        Kinematics::SmallAngle => (alpha, 1.0, 1.0, 0.0),
    }
}

/// The lateral-directional and longitudinal "aerodynamic" sums of each
/// equation, without the inertia-coupling and kinematic terms.
#[inline]
fn aero_terms(c: &Coeffs, x: &State5, u: &Controls) -> [f64; 5] {
    let (r, q, a, b, p) = (x.r, x.q, x.alpha, x.beta, x.p);
    let _ = a;
    [
        c.n_b * b + c.n_p * p + c.n_q * q + c.n_r * r + c.n_da * u.da_rad + c.n_dr * u.dr_rad,
        c.m0 + c.m_q * q + c.m_de * u.de_rad,
        c.z0 + c.z_de * u.de_rad,
        c.y_b * b + c.y_p * p + c.y_r * r + c.y_da * u.da_rad + c.y_dr * u.dr_rad,
        c.l_b * b + c.l_p * p + c.l_q * q + c.l_r * r + c.l_da * u.da_rad + c.l_dr * u.dr_rad,
    ]
}

/// Time derivatives of the 7 states, Eqs. (A1)-(A7), with the chosen gravity
/// option. `theta0` is used by `Gravity::Constant`.
pub fn rates7(model: &Model, opts: &ModelOptions, x: &State7, u: &Controls) -> State7 {
    rates7_from(&super::CoeffSource::plain(model), opts, x, u)
}

/// [`rates7`] with the coefficients from `src`.
#[inline]
pub fn rates7_from(
    src: &super::CoeffSource,
    opts: &ModelOptions,
    x: &State7,
    u: &Controls,
) -> State7 {
    let model = src.model;
    let s5 = State5 {
        r: x[0],
        q: x[1],
        alpha: x[2],
        beta: x[3],
        p: x[4],
    };
    let (phi, theta) = (x[5], x[6]);
    let c = src.coeffs(s5.alpha);
    let t = aero_terms(&c, &s5, u);
    let (sa, ca, _, _) = kin(opts.kinematics, s5.alpha);
    let (sp, cp) = sin_cos(phi);
    let (st, ct) = sin_cos(theta);
    let (gz, gy) = match opts.gravity {
        Gravity::Varying => (model.g_over_v * ct * cp, model.g_over_v * ct * sp),
        Gravity::Constant => (model.g_over_v * (opts.theta0_deg * DEG).cos(), 0.0),
        Gravity::None => (0.0, 0.0),
    };
    let (r, q, b, p) = (s5.r, s5.q, s5.beta, s5.p);
    let alpha_dot = q - p * b + t[2] + gz; // (A3)
    let r_dot = -model.jz * p * q + t[0]; // (A1)
    let q_dot = model.jy * p * r + t[1] + c.m_ad * alpha_dot; // (A2), alpha' substituted
    let beta_dot = -r * ca + p * sa + t[3] + gy; // (A4)
    let p_dot = -model.jx * q * r + t[4]; // (A5)
    let phi_dot = p + st / ct * (q * sp + r * cp); // (A6)
    let theta_dot = q * cp - r * sp; // (A7)
    [r_dot, q_dot, alpha_dot, beta_dot, p_dot, phi_dot, theta_dot]
}

/// The first five rates of [`rates7_from`] at phi = 0 with the coefficients
/// `c` at `x.alpha` already evaluated and the gravity term of (A3) given
/// (`gz` = g/V cos(theta0) for `Gravity::Constant`, 0 for none): the same
/// numbers as `rates7_from` at phi = 0, for the limit-cycle field
/// (src/cycles/aircraft.rs), which evaluates the coefficients once for the
/// rates, their control derivative and the Jacobian.
#[inline]
pub fn rates5_at(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    x: &State5,
    u: &Controls,
    gz: f64,
) -> [f64; 5] {
    let t = aero_terms(c, x, u);
    let (sa, ca, _, _) = kin(opts.kinematics, x.alpha);
    let (r, q, b, p) = (x.r, x.q, x.beta, x.p);
    let alpha_dot = q - p * b + t[2] + gz; // (A3)
    let r_dot = -model.jz * p * q + t[0]; // (A1)
    let q_dot = model.jy * p * r + t[1] + c.m_ad * alpha_dot; // (A2), alpha' substituted
    let beta_dot = -r * ca + p * sa + t[3] + 0.0; // (A4), phi = 0
    let p_dot = -model.jx * q * r + t[4]; // (A5)
    [r_dot, q_dot, alpha_dot, beta_dot, p_dot]
}

/// Residuals of the PSS equations (1)-(5), written as the first five rate
/// equations with all derivatives zero, phi = 0 and theta = theta0 frozen.
/// Order (r', q', alpha', beta', p'), units rad/s^2 and rad/s. The qr product
/// of Eq. (5) is included only with `opts.qr_term`.
pub fn pss_residual(model: &Model, opts: &ModelOptions, x: &State5, u: &Controls) -> [f64; 5] {
    pss_residual_with_scale(model, opts, x, u).0
}

/// As [`pss_residual`], plus for each equation the sum of the absolute values
/// of its terms (for a scale-free residual).
pub fn pss_residual_with_scale(
    model: &Model,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
) -> ([f64; 5], [f64; 5]) {
    pss_residual_at(model, opts, &model.coeffs(x.alpha), x, u)
}

/// As [`pss_residual_with_scale`] with the coefficients at `x.alpha` already evaluated.
pub fn pss_residual_at(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    x: &State5,
    u: &Controls,
) -> ([f64; 5], [f64; 5]) {
    let g = opts.pss_gravity(model);
    let (sa, ca, _, _) = kin(opts.kinematics, x.alpha);
    let (r, q, b, p) = (x.r, x.q, x.beta, x.p);
    let (de, da, dr) = (u.de_rad, u.da_rad, u.dr_rad);
    let qr = if opts.qr_term { model.jx * q * r } else { 0.0 };
    let terms: [&[f64]; 5] = [
        &[
            -model.jz * p * q,
            c.n_b * b,
            c.n_p * p,
            c.n_q * q,
            c.n_r * r,
            c.n_da * da,
            c.n_dr * dr,
        ],
        &[model.jy * p * r, c.m0, c.m_q * q, c.m_de * de],
        &[q, -p * b, c.z0, c.z_de * de, g],
        &[
            -r * ca,
            p * sa,
            c.y_b * b,
            c.y_p * p,
            c.y_r * r,
            c.y_da * da,
            c.y_dr * dr,
        ],
        &[
            -qr,
            c.l_b * b,
            c.l_p * p,
            c.l_q * q,
            c.l_r * r,
            c.l_da * da,
            c.l_dr * dr,
        ],
    ];
    let mut f = [0.0; 5];
    let mut s = [0.0; 5];
    for i in 0..5 {
        f[i] = terms[i].iter().sum();
        s[i] = terms[i].iter().map(|t| t.abs()).sum();
    }
    (f, s)
}

/// Largest scaled residual of the five PSS equations: each equation divided by
/// the sum of the magnitudes of its terms (floored at `floor`, which sets the
/// absolute scale where every term vanishes, e.g. the symmetric trim's lateral
/// equations).
pub fn pss_scaled_residual(
    model: &Model,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    floor: f64,
) -> f64 {
    let (f, s) = pss_residual_with_scale(model, opts, x, u);
    (0..5)
        .map(|i| f[i].abs() / s[i].max(floor))
        .fold(0.0, f64::max)
}

/// Which linearisation to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JacobianKind {
    /// The PSS equations (1)-(5) as solved (Newton, folds): no alpha-dot
    /// coupling, qr product per `opts.qr_term`.
    Pss,
    /// The first five time-history equations (A1)-(A5), gravity frozen as in the
    /// PSS, qr product always kept, alpha-dot coupling and the exact
    /// d(beta')/d(alpha): the honest stability matrix.
    Exact,
    /// The matrix as printed in the paper (Eq. 13): d(beta')/d(alpha) = p + Y', no
    /// alpha-dot coupling, qr kept.
    Paper,
}

/// 5x5 Jacobian in the paper's order (r, q, alpha, beta, p), row i = d(rate_i)/d(x_j).
pub fn jacobian(
    model: &Model,
    opts: &ModelOptions,
    x: &State5,
    u: &Controls,
    kind: JacobianKind,
) -> [[f64; 5]; 5] {
    let (c, d) = model.coeffs_with_slopes(x.alpha);
    jacobian_at(model, opts, &c, &d, x, u, kind)
}

/// [`jacobian`] with the coefficients `c` and their alpha-slopes `d` at `x.alpha`.
pub fn jacobian_at(
    model: &Model,
    opts: &ModelOptions,
    c: &Coeffs,
    d: &Coeffs,
    x: &State5,
    u: &Controls,
    kind: JacobianKind,
) -> [[f64; 5]; 5] {
    let (sa, ca, dsa, dca) = kin(opts.kinematics, x.alpha);
    let (r, q, b, p) = (x.r, x.q, x.beta, x.p);
    let (de, da, dr) = (u.de_rad, u.da_rad, u.dr_rad);
    let (jx, jy, jz) = (model.jx, model.jy, model.jz);
    let keep_qr = match kind {
        JacobianKind::Pss => opts.qr_term,
        _ => true,
    };
    let jxq = if keep_qr { jx } else { 0.0 };
    // alpha-derivative column (column 3 of Eq. 13): n', m', Z', Y', l'.
    let dt = aero_terms(d, x, u);
    let n_a = dt[0];
    let m_a = d.m0 + d.m_q * q + d.m_de * de;
    let z_a = d.z0 + d.z_de * de;
    let y_a = dt[3];
    let l_a = dt[4];
    let beta_alpha = match kind {
        JacobianKind::Paper => p + y_a,
        _ => -r * dca + p * dsa + y_a,
    };
    let _ = (da, dr);
    let mut a = [
        [c.n_r, -jz * p + c.n_q, n_a, c.n_b, c.n_p - jz * q],
        [jy * p, c.m_q, m_a, 0.0, jy * r],
        [0.0, 1.0, z_a, -p, -b],
        [c.y_r - ca, 0.0, beta_alpha, c.y_b, c.y_p + sa],
        [c.l_r - jxq * q, -jxq * r + c.l_q, l_a, c.l_b, c.l_p],
    ];
    if kind == JacobianKind::Exact {
        // q' contains m_ad * alpha'; alpha' is row 2. Its own alpha-slope times
        // alpha' vanishes at a PSS (alpha' = 0) but is kept for general states.
        let g = opts.pss_gravity(model);
        let alpha_dot = q - p * b + c.z0 + c.z_de * de + g;
        let alpha_row = a[2];
        for (qj, aj) in a[1].iter_mut().zip(alpha_row) {
            *qj += c.m_ad * aj;
        }
        a[1][2] += d.m_ad * alpha_dot;
    }
    a
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::model::{AlphaDerivs, BetaDerivs, Curve, PitchDerivs, RollDerivs, YawDerivs};

    #[test]
    fn libm_sincos_gives_libm_sin_and_cos_bit_for_bit() {
        // sin_cos on wasm32 is libm::sincos, where std's sin and cos are libm's
        // own (compiler_builtins); the time histories must not depend on which.
        // Angles of every size class: the kernels' range, pi/4 multiples, the
        // medium and the large (Payne-Hanek) argument reductions.
        for k in 0..50_000u32 {
            let t = f64::from(k) / 50_000.0;
            for x in [
                8.0 * t - 4.0,
                400.0 * t - 200.0,
                1e9 * t,
                (1.0 + t) * 1e300,
                -1e-3 * t,
            ] {
                let (s, c) = libm::sincos(x);
                assert_eq!(s.to_bits(), libm::sin(x).to_bits(), "sin({x:e})");
                assert_eq!(c.to_bits(), libm::cos(x).to_bits(), "cos({x:e})");
            }
        }
    }

    /// A model whose every derivative varies with alpha, so that the slope column is exercised.
    pub(crate) fn wiggly_model() -> Model {
        let p = |c0: f64, c1: f64, c2: f64| Curve::Poly(vec![c0, c1, c2]);
        Model {
            jx: 0.9,
            jy: 0.8,
            jz: 0.7,
            g_over_v: 0.037,
            roll: RollDerivs {
                beta: p(-10.0, -3.0, 4.0),
                p: p(-1.5, 0.5, 0.3),
                q: p(0.05, 0.1, 0.0),
                r: p(0.3, 1.0, -0.5),
                da: p(8.0, -2.0, -3.0),
                dr: p(1.0, 0.2, 0.0),
            },
            pitch: PitchDerivs {
                constant: p(-0.5, 0.0, 0.3),
                alpha: p(-4.0, 1.0, 0.0),
                q: p(-0.6, 0.1, 0.05),
                alphadot: p(-0.2, 0.05, 0.0),
                de: p(-5.0, 1.0, 0.0),
            },
            yaw: YawDerivs {
                beta: p(3.0, -6.0, -2.0),
                p: p(-0.05, 0.2, 0.0),
                q: p(0.02, 0.0, 0.1),
                r: p(-0.4, 0.1, 0.0),
                da: p(-0.2, 0.5, 0.0),
                dr: p(-2.0, 0.1, 0.0),
            },
            alpha: AlphaDerivs {
                constant: p(-0.02, 0.0, 0.1),
                alpha: p(-0.6, 0.3, 0.0),
                de: p(-0.05, 0.0, 0.0),
            },
            beta: BetaDerivs {
                beta: p(-0.15, 0.05, 0.0),
                p: p(0.01, 0.0, 0.0),
                r: p(0.05, 0.0, 0.0),
                da: p(0.01, 0.0, 0.0),
                dr: p(0.03, 0.01, 0.0),
            },
        }
    }

    fn fd_check(kind: JacobianKind, opts: ModelOptions) {
        let m = wiggly_model();
        let x = State5 {
            r: 0.3,
            q: -0.1,
            alpha: 0.2,
            beta: 0.05,
            p: 1.2,
        };
        let u = Controls::from_deg(2.0, 10.0, 3.0);
        let a = jacobian(&m, &opts, &x, &u, kind);
        let f = |x: &State5| -> [f64; 5] {
            match kind {
                JacobianKind::Pss => pss_residual(&m, &opts, x, &u),
                _ => {
                    let o = ModelOptions {
                        gravity: Gravity::Constant,
                        ..opts
                    };
                    let r = rates7(&m, &o, &[x.r, x.q, x.alpha, x.beta, x.p, 0.0, 0.0], &u);
                    [r[0], r[1], r[2], r[3], r[4]]
                }
            }
        };
        let h = 1e-6;
        for j in 0..5 {
            let mut xp = x.to_array();
            let mut xm = x.to_array();
            xp[j] += h;
            xm[j] -= h;
            let (fp, fm) = (f(&State5::from_array(xp)), f(&State5::from_array(xm)));
            for i in 0..5 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (fd - a[i][j]).abs() < 1e-6 * (1.0 + fd.abs()),
                    "{kind:?} d{i}/d{j}: analytic {} fd {fd}",
                    a[i][j]
                );
            }
        }
    }

    #[test]
    fn exact_jacobian_matches_finite_differences_of_the_integrated_model() {
        fd_check(JacobianKind::Exact, ModelOptions::default());
        fd_check(
            JacobianKind::Exact,
            ModelOptions {
                kinematics: Kinematics::SmallAngle,
                ..Default::default()
            },
        );
    }

    #[test]
    fn pss_jacobian_matches_finite_differences_with_and_without_qr() {
        fd_check(JacobianKind::Pss, ModelOptions::default());
        fd_check(
            JacobianKind::Pss,
            ModelOptions {
                qr_term: true,
                theta0_deg: 10.0,
                ..Default::default()
            },
        );
    }
}
