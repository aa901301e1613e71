//! Shared helpers for integration tests: an independent brute-force PSS
//! search and state matching.
//!
//! The brute force uses only the model (`Model::coeffs`, `pss_residual`,
//! `jacobian(.., JacobianKind::Pss)`), never the solver in `jumpcalc::pss`:
//! on a dense (alpha, p) grid it solves the PSS equations (1)-(3) for
//! (q, r, beta) as a 3x3 linear system, then runs a damped Newton iteration
//! on all five equations (1)-(5) from there, and keeps the converged points.
//! It can miss roots (Newton basins), but it cannot invent them: every state
//! it returns satisfies the five equations to `residual_tol`.
#![allow(dead_code)] // each test binary that includes this module uses a different part of it

use jumpcalc::model::equations::{jacobian, pss_residual, JacobianKind};
use jumpcalc::model::{Coeffs, Controls, Kinematics, Model, ModelOptions, State5, DEG};
use nalgebra::{Matrix3, Matrix5, Vector3, Vector5};

/// Load a built-in aircraft.
/// A shipped preset, or "paper-fighter-v1": the first reconstruction of the
/// paper's fighter (tests/fixtures/aircraft), kept for regression cases found on it.
pub fn preset(name: &str) -> jumpcalc::Aircraft {
    if name == "paper-fighter-v1" {
        let text = include_str!("../fixtures/aircraft/paper-fighter-v1.json");
        return jumpcalc::parse_aircraft(text).unwrap_or_else(|e| panic!("{name}: {e:?}"));
    }
    let text = jumpcalc::presets::preset(name).unwrap_or_else(|| panic!("no preset {name}"));
    jumpcalc::parse_aircraft(text).unwrap_or_else(|e| panic!("preset {name}: {e:?}"))
}

/// Grid and acceptance settings of the brute-force search.
#[derive(Debug, Clone, Copy)]
pub struct BruteOptions {
    /// Alpha interval (deg) searched; converged states outside it are dropped.
    pub alpha_range_deg: (f64, f64),
    /// Alpha grid spacing (deg).
    pub alpha_step_deg: f64,
    /// Largest |p| kept (rad/s); the p grid covers [-p_max, p_max].
    pub p_max: f64,
    /// p grid spacing (rad/s). The grid is offset by half a step so that it
    /// never hits p = 0, where the (q, r, beta) system is singular.
    pub p_step: f64,
    /// Converged when max |residual| of (1)-(5) is below this (raw units, rad/s, rad/s^2).
    pub residual_tol: f64,
    /// Newton iterations per start.
    pub max_iter: usize,
    /// Start Newton only where it can matter (see [`brute_force`]); false:
    /// from every grid point (exhaustive, slow).
    pub prescreen: bool,
}

impl BruteOptions {
    pub fn new(alpha_range_deg: (f64, f64)) -> Self {
        BruteOptions {
            alpha_range_deg,
            alpha_step_deg: 1.0,
            p_max: 10.0,
            p_step: 0.2,
            residual_tol: 1e-10,
            max_iter: 40,
            prescreen: true,
        }
    }
}

/// Largest absolute residual of the PSS equations (1)-(5).
pub fn max_abs_residual(m: &Model, o: &ModelOptions, u: &Controls, x: &State5) -> f64 {
    pss_residual(m, o, x, u)
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()))
}

/// (q, r, beta) from the PSS equations (1)-(3) at fixed (alpha, p), solved as
/// a 3x3 linear system written out from the model's equations:
///   (1) (n_q - Jz p) q + n_r r + n_b beta = -(n_p p + n_da da + n_dr dr)
///   (2) m_q q + Jy p r                    = -(m0 + m_de de)
///   (3) q - p beta                        = -(Z0 + Z_de de + g/V cos theta0)
pub fn qrb_linear(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    alpha: f64,
    p: f64,
) -> Option<(f64, f64, f64)> {
    qrb_from_coeffs(m, o, u, &m.coeffs(alpha), p).map(|x| (x.0, x.1, x.2))
}

/// As [`qrb_linear`] with the coefficients at alpha already evaluated; also
/// returns the determinant D of the system.
pub fn qrb_from_coeffs(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    c: &Coeffs,
    p: f64,
) -> Option<(f64, f64, f64, f64)> {
    let a = Matrix3::new(
        c.n_q - m.jz * p,
        c.n_r,
        c.n_b,
        c.m_q,
        m.jy * p,
        0.0,
        1.0,
        0.0,
        -p,
    );
    let b = Vector3::new(
        -(c.n_p * p + c.n_da * u.da_rad + c.n_dr * u.dr_rad),
        -(c.m0 + c.m_de * u.de_rad),
        -(c.z0 + c.z_de * u.de_rad + o.pss_gravity(m)),
    );
    let d = a.determinant();
    let x = a.lu().solve(&b)?;
    if x.iter().all(|v| v.is_finite()) {
        Some((x[0], x[1], x[2], d))
    } else {
        None
    }
}

/// sin and cos of alpha as the kinematics option says.
pub fn kin(o: &ModelOptions, alpha: f64) -> (f64, f64) {
    match o.kinematics {
        Kinematics::Exact => alpha.sin_cos(),
        Kinematics::SmallAngle => (alpha, 1.0),
    }
}

/// Residuals of the PSS equations (4) and (5), written out from the spec,
/// at (alpha, p) with (q, r, beta) from (1)-(3), times D (Eq. 4) and D or D^2
/// (Eq. 5 without / with the qr term), D the determinant of (1)-(3): that
/// makes them polynomials in p (the quartics / sextic of the paper), with no
/// sign changes across the poles D = 0.
pub fn lateral_residual(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    c: &Coeffs,
    alpha: f64,
    p: f64,
) -> Option<(f64, f64)> {
    let (q, r, b, d) = qrb_from_coeffs(m, o, u, c, p)?;
    let (sa, ca) = kin(o, alpha);
    let f4 = -r * ca
        + p * sa
        + c.y_b * b
        + c.y_p * p
        + c.y_r * r
        + c.y_da * u.da_rad
        + c.y_dr * u.dr_rad;
    let qr = if o.qr_term { m.jx * q * r } else { 0.0 };
    let f5 =
        -qr + c.l_b * b + c.l_p * p + c.l_q * q + c.l_r * r + c.l_da * u.da_rad + c.l_dr * u.dr_rad;
    let (f4, f5) = (d * f4, if o.qr_term { d * d * f5 } else { d * f5 });
    if f4.is_finite() && f5.is_finite() {
        Some((f4, f5))
    } else {
        None
    }
}

/// Damped Newton on the five PSS equations from `x0`. Returns the state when
/// max |residual| < `tol`.
pub fn newton5(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    x0: State5,
    tol: f64,
    max_iter: usize,
) -> Option<State5> {
    let f = |x: &State5| Vector5::from_column_slice(&pss_residual(m, o, x, u));
    let mut x = x0;
    let mut fx = f(&x);
    let mut nf = fx.norm();
    for _ in 0..max_iter {
        if !nf.is_finite() {
            return None;
        }
        if fx.amax() < tol * 1e-3 {
            break;
        }
        // Far outside anything plausible: give up early.
        if x.alpha.abs() > 1.6 || x.p.abs() > 30.0 {
            return None;
        }
        let j = jacobian(m, o, &x, u, JacobianKind::Pss);
        let jm = Matrix5::from_fn(|i, k| j[i][k]);
        let dx = jm.lu().solve(&(-fx))?;
        // Limit the alpha step to 5 deg and the p step to 2 rad/s.
        let lim = (dx[2].abs() / (5.0 * DEG)).max(dx[4].abs() / 2.0).max(1.0);
        let mut t = 1.0 / lim;
        let xa = x.to_array();
        let mut accepted = false;
        for _ in 0..20 {
            let xn = State5::from_array(std::array::from_fn(|k| xa[k] + t * dx[k]));
            let fnew = f(&xn);
            let nn = fnew.norm();
            if nn.is_finite() && nn < nf {
                x = xn;
                fx = fnew;
                nf = nn;
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if fx.amax() < tol {
        Some(x)
    } else {
        None
    }
}

/// Two states agree within `tol` in every component (alpha in rad, rates in rad/s).
pub fn same(a: &State5, b: &State5, tol: f64) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array().iter())
        .all(|(x, y)| (x - y).abs() <= tol)
}

/// Largest componentwise difference.
pub fn dist(a: &State5, b: &State5) -> f64 {
    a.to_array()
        .iter()
        .zip(b.to_array().iter())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// Keep one state of every cluster closer than `tol`.
pub fn dedup(states: Vec<State5>, tol: f64) -> Vec<State5> {
    let mut out: Vec<State5> = Vec::new();
    for x in states {
        if !out.iter().any(|y| same(&x, y, tol)) {
            out.push(x);
        }
    }
    out.sort_by(|a, b| a.p.total_cmp(&b.p).then(a.alpha.total_cmp(&b.alpha)));
    out
}

/// Human-readable state, full precision.
pub fn fmt_state(x: &State5) -> String {
    format!(
        "alpha={:.12} deg ({:.15} rad) p={:.15} q={:.15} r={:.15} beta={:.15}",
        x.alpha / DEG,
        x.alpha,
        x.p,
        x.q,
        x.r,
        x.beta
    )
}

/// Newton from one start given by (alpha, p) with (q, r, beta) from (1)-(3).
pub fn newton_from(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    alpha: f64,
    p: f64,
    bo: &BruteOptions,
) -> Option<State5> {
    let (q, r, beta) = qrb_linear(m, o, u, alpha, p)?;
    // Skip starts where the elimination blows up (near D = 0).
    if !(q.abs() < 100.0 && r.abs() < 100.0 && beta.abs() < 100.0) {
        return None;
    }
    newton5(
        m,
        o,
        u,
        State5 {
            r,
            q,
            alpha,
            beta,
            p,
        },
        bo.residual_tol,
        bo.max_iter,
    )
}

fn in_range(x: &State5, bo: &BruteOptions) -> bool {
    let (lo, hi) = bo.alpha_range_deg;
    x.alpha >= lo * DEG && x.alpha <= hi * DEG && x.p.abs() <= bo.p_max
}

/// Brute-force search for every PSS on a dense (alpha, p) grid, plus the
/// symmetric trims p = r = beta = 0 tried from every alpha grid point (with
/// q = -Z0 from Eq. 3). Deduplicated to 1e-8.
///
/// With `prescreen`, the eliminated lateral residuals (f4, f5) = Eqs. (4),
/// (5) at (q, r, beta) from (1)-(3) are tabulated on the grid first, and
/// Newton starts only from grid points whose 3x3 block of neighbours shows a
/// sign change of f4 and one of f5 (a PSS is a crossing of the zero curves
/// of f4 and f5, so a root inside the block's cells shows up unless both
/// curves enter and leave the block through the same side, i.e. unless two
/// roots are closer than a grid step: the fold cases get a local refinement).
/// Without it, Newton starts from every grid point.
pub fn brute_force(m: &Model, o: &ModelOptions, u: &Controls, bo: &BruteOptions) -> Vec<State5> {
    let (lo, hi) = bo.alpha_range_deg;
    let na = ((hi - lo) / bo.alpha_step_deg).ceil().max(1.0) as usize;
    let np = (bo.p_max / bo.p_step).ceil() as i64;
    let alphas: Vec<f64> = (0..=na)
        .map(|i| (lo + (hi - lo) * i as f64 / na as f64) * DEG)
        .collect();
    let ps: Vec<f64> = (-np..np).map(|j| (j as f64 + 0.5) * bo.p_step).collect();
    let mut found = Vec::new();
    let starts: Vec<(usize, usize)> = if bo.prescreen {
        let f: Vec<Vec<Option<(f64, f64)>>> = alphas
            .iter()
            .map(|&a| {
                let c = m.coeffs(a);
                ps.iter()
                    .map(|&p| lateral_residual(m, o, u, &c, a, p))
                    .collect()
            })
            .collect();
        let mut v = Vec::new();
        for i in 0..alphas.len() {
            for j in 0..ps.len() {
                let (mut s4, mut s5) = ([false; 2], [false; 2]);
                for row in &f[i.saturating_sub(1)..(i + 2).min(alphas.len())] {
                    for &(a, b) in row[j.saturating_sub(1)..(j + 2).min(ps.len())]
                        .iter()
                        .flatten()
                    {
                        s4[(a >= 0.0) as usize] = true;
                        s5[(b >= 0.0) as usize] = true;
                    }
                }
                if s4[0] && s4[1] && s5[0] && s5[1] {
                    v.push((i, j));
                }
            }
        }
        v
    } else {
        (0..alphas.len())
            .flat_map(|i| (0..ps.len()).map(move |j| (i, j)))
            .collect()
    };
    for (i, j) in starts {
        if let Some(x) = newton_from(m, o, u, alphas[i], ps[j], bo) {
            if in_range(&x, bo) {
                found.push(x);
            }
        }
    }
    for &alpha in &alphas {
        // symmetric-trim starts
        let c = m.coeffs(alpha);
        let q = -(c.z0 + c.z_de * u.de_rad + o.pss_gravity(m));
        let x0 = State5 {
            r: 0.0,
            q,
            alpha,
            beta: 0.0,
            p: 0.0,
        };
        if let Some(x) = newton5(m, o, u, x0, bo.residual_tol, bo.max_iter) {
            if in_range(&x, bo) {
                found.push(x);
            }
        }
    }
    dedup(found, 1e-8)
}

/// Local brute force: a fine grid over a small (alpha, p) box (deg, rad/s).
pub fn brute_force_box(
    m: &Model,
    o: &ModelOptions,
    u: &Controls,
    alpha_deg: (f64, f64),
    p: (f64, f64),
    n: usize,
    bo: &BruteOptions,
) -> Vec<State5> {
    let mut found = Vec::new();
    for i in 0..=n {
        let a = (alpha_deg.0 + (alpha_deg.1 - alpha_deg.0) * i as f64 / n as f64) * DEG;
        for j in 0..=n {
            let pp = p.0 + (p.1 - p.0) * (j as f64 + 0.5) / (n as f64 + 1.0);
            if let Some(x) = newton_from(m, o, u, a, pp, bo) {
                if in_range(&x, bo) {
                    found.push(x);
                }
            }
        }
    }
    dedup(found, 1e-9)
}

/// Result of comparing a brute-force set with a solver set.
#[derive(Debug, Default)]
pub struct Comparison {
    /// Brute-force states matched by a solver state.
    pub matched: usize,
    /// Brute-force states with no solver state within the tolerance.
    pub missing: Vec<State5>,
    /// Brute-force states without a match but within `edge_tol` of the
    /// alpha or p boundary (inclusion there is a matter of rounding).
    pub edge: Vec<State5>,
    /// Solver states not found by the brute force.
    pub solver_only: Vec<State5>,
}

/// Match brute ⊆ solver within `tol`; also list solver-only states.
pub fn compare(brute: &[State5], solver: &[State5], tol: f64, bo: &BruteOptions) -> Comparison {
    let mut c = Comparison::default();
    let (lo, hi) = bo.alpha_range_deg;
    let edge_tol = 1e-6;
    for b in brute {
        if solver.iter().any(|s| same(b, s, tol)) {
            c.matched += 1;
        } else if (b.alpha - lo * DEG).abs() < edge_tol
            || (b.alpha - hi * DEG).abs() < edge_tol
            || (b.p.abs() - bo.p_max).abs() < edge_tol
        {
            c.edge.push(*b);
        } else {
            c.missing.push(*b);
        }
    }
    for s in solver {
        if !brute.iter().any(|b| same(b, s, tol)) {
            c.solver_only.push(*s);
        }
    }
    c
}
