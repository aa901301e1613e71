//! Rotation from body axes with a product of inertia Ixz to principal axes.
//!
//! Conventions (derivation in `docs/aircraft-format.md`): body x forward,
//! z down; Ixz is the Stevens & Lewis product of inertia (the one in
//! `Ix p' - Ixz r' = L`), i.e. the x-z block of the inertia tensor is
//! `[[Ix, -Ixz], [-Ixz, Iz]]`. The principal x axis lies at the angle
//! `eps = atan2(2 Ixz, Iz - Ix) / 2` from body x, measured from +x towards
//! +z, so `eps > 0` (the usual case, Ixz > 0) means the principal axis points
//! *below* the body x axis (nose down) and
//!
//! ```text
//! alpha_principal = alpha_body - eps
//! ```
//!
//! Vector components (moments L, N; rates p, r; forces X, Z) transform as
//! `a'_x = c a_x + s a_z`, `a'_z = -s a_x + c a_z` with `c = cos eps`, `s = sin eps`.
//! Derivatives with respect to a rate transform like the rate (orthogonal
//! matrix), so the (roll, yaw) x (p, r) block becomes `R M R^T`.

use super::coef::Coef;

/// Principal axes of the x-z inertia block: (eps rad, Ix', Iz').
///
/// The principal axis nearest body x is taken (|eps| <= 45 deg), whichever of
/// Ix, Iz is larger: with Ix < Iz (the usual airplane) it is the axis of the
/// smaller moment, `eps = atan2(2 Ixz, Iz - Ix) / 2`; with Ix > Iz it is the
/// larger one, eps = atan(2 Ixz / (Iz - Ix)) / 2, so that alpha stays the
/// angle to (nearly) the fuselage axis. Ix' + Iz' = Ix + Iz either way.
pub(crate) fn principal_axes(ix: f64, iz: f64, ixz: f64) -> (f64, f64, f64) {
    let mean = 0.5 * (ix + iz);
    let rad = (0.5 * (iz - ix)).hypot(ixz);
    if iz >= ix {
        let eps = 0.5 * (2.0 * ixz).atan2(iz - ix);
        (eps, mean - rad, mean + rad)
    } else {
        let eps = 0.5 * (2.0 * ixz / (iz - ix)).atan();
        (eps, mean + rad, mean - rad)
    }
}

/// Linear combination of coefficients, `sum w_i x_i`, evaluated pointwise in alpha.
pub(crate) trait Mixer<T> {
    fn lin(&self, terms: &[(f64, &T)]) -> T;
}

/// Plain numbers (for tests).
#[cfg(test)]
pub(crate) struct Plain;

#[cfg(test)]
impl Mixer<f64> for Plain {
    fn lin(&self, terms: &[(f64, &f64)]) -> f64 {
        terms.iter().map(|(w, x)| w * **x).sum()
    }
}

/// Coefficients: constants and polynomials combine exactly; anything combined
/// with a table is sampled at the table's alpha grid (radians).
pub(crate) struct GridMixer<'a> {
    pub(crate) alpha_rad: &'a [f64],
}

impl Mixer<Coef> for GridMixer<'_> {
    fn lin(&self, terms: &[(f64, &Coef)]) -> Coef {
        let any_table = terms.iter().any(|(_, c)| matches!(c, Coef::Table(_)));
        let any_poly = terms.iter().any(|(_, c)| matches!(c, Coef::Poly(_)));
        if any_table {
            let vals = self
                .alpha_rad
                .iter()
                .enumerate()
                .map(|(i, a)| terms.iter().map(|(w, c)| w * c.at(i, *a)).sum())
                .collect();
            Coef::Table(vals)
        } else if any_poly {
            let n = terms
                .iter()
                .map(|(_, c)| match c {
                    Coef::Poly(p) => p.len(),
                    _ => 1,
                })
                .max()
                .unwrap_or(1);
            let mut out = vec![0.0; n];
            for (w, c) in terms {
                match c {
                    Coef::Poly(p) => {
                        for (o, x) in out.iter_mut().zip(p) {
                            *o += w * x;
                        }
                    }
                    Coef::Const(x) => {
                        if let Some(o) = out.first_mut() {
                            *o += w * x;
                        }
                    }
                    Coef::Table(_) => {}
                }
            }
            Coef::Poly(out)
        } else {
            Coef::Const(
                terms
                    .iter()
                    .map(|(w, c)| match c {
                        Coef::Const(x) => w * x,
                        _ => 0.0,
                    })
                    .sum(),
            )
        }
    }
}

/// Everything the rotation touches (nondimensional coefficients).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Lateral<T> {
    // Moment index only (derivatives w.r.t. beta, controls and q).
    pub clb: T,
    pub cnb: T,
    pub clda: T,
    pub cnda: T,
    pub cldr: T,
    pub cndr: T,
    pub clq: T,
    pub cnq: T,
    // Both indices: (roll, yaw) x (p, r).
    pub clp: T,
    pub clr: T,
    pub cnp: T,
    pub cnr: T,
    // Rate index only (side force is along y, which does not move).
    pub cyp: T,
    pub cyr: T,
    // Normal force: Z' = -s X + c Z.
    pub cz: T,
    pub czde: T,
    pub cx: Option<T>,
}

/// Rotate by `eps` (radians, from +x towards +z); pointwise in alpha (the
/// re-indexing alpha' = alpha - eps is done separately).
pub(crate) fn rotate<T, M: Mixer<T>>(m: &M, l: &Lateral<T>, eps: f64) -> Lateral<T> {
    let (s, c) = eps.sin_cos();
    // Moment vector (L, N): L' = c L + s N, N' = -s L + c N.
    let mom_l = |a: &T, b: &T| m.lin(&[(c, a), (s, b)]);
    let mom_n = |a: &T, b: &T| m.lin(&[(-s, a), (c, b)]);
    let (cc, ss, cs) = (c * c, s * s, c * s);
    Lateral {
        clb: mom_l(&l.clb, &l.cnb),
        cnb: mom_n(&l.clb, &l.cnb),
        clda: mom_l(&l.clda, &l.cnda),
        cnda: mom_n(&l.clda, &l.cnda),
        cldr: mom_l(&l.cldr, &l.cndr),
        cndr: mom_n(&l.cldr, &l.cndr),
        clq: mom_l(&l.clq, &l.cnq),
        cnq: mom_n(&l.clq, &l.cnq),
        // M' = R M R^T with R = [[c, s], [-s, c]], M = [[Clp, Clr], [Cnp, Cnr]].
        clp: m.lin(&[(cc, &l.clp), (cs, &l.cnp), (cs, &l.clr), (ss, &l.cnr)]),
        clr: m.lin(&[(cc, &l.clr), (-ss, &l.cnp), (cs, &l.cnr), (-cs, &l.clp)]),
        cnp: m.lin(&[(cc, &l.cnp), (-ss, &l.clr), (cs, &l.cnr), (-cs, &l.clp)]),
        cnr: m.lin(&[(ss, &l.clp), (-cs, &l.cnp), (-cs, &l.clr), (cc, &l.cnr)]),
        // Y = CYp p + CYr r with p = c p' - s r', r = s p' + c r'.
        cyp: m.lin(&[(c, &l.cyp), (s, &l.cyr)]),
        cyr: m.lin(&[(-s, &l.cyp), (c, &l.cyr)]),
        cz: match &l.cx {
            Some(cx) => m.lin(&[(c, &l.cz), (-s, cx)]),
            None => m.lin(&[(c, &l.cz)]),
        },
        czde: m.lin(&[(c, &l.czde)]),
        cx: l.cx.as_ref().map(|cx| m.lin(&[(c, cx), (s, &l.cz)])),
    }
}

/// Coefficients of q(x) = p(x + h) (Taylor shift), for re-indexing a
/// polynomial in body alpha to principal alpha (h = eps).
pub(crate) fn shift_poly(p: &[f64], h: f64) -> Vec<f64> {
    // Repeated synthetic division (Horner's scheme for the Taylor coefficients).
    let mut a = p.to_vec();
    let n = a.len();
    for k in 0..n {
        for j in (k..n.saturating_sub(1)).rev() {
            let next = a.get(j + 1).copied().unwrap_or(0.0);
            if let Some(x) = a.get_mut(j) {
                *x += h * next;
            }
        }
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Lateral<f64> {
        Lateral {
            clb: -0.08,
            cnb: 0.14,
            clda: 0.036,
            cnda: -0.002,
            cldr: 0.01,
            cndr: -0.07,
            clq: 0.003,
            cnq: -0.01,
            clp: -0.23,
            clr: 0.023,
            cnp: -0.009,
            cnr: -0.33,
            cyp: 0.05,
            cyr: 0.5,
            cz: -0.41,
            czde: -0.3,
            cx: Some(-0.03),
        }
    }

    fn close(a: &Lateral<f64>, b: &Lateral<f64>, tol: f64) -> bool {
        let f = |l: &Lateral<f64>| {
            vec![
                l.clb, l.cnb, l.clda, l.cnda, l.cldr, l.cndr, l.clq, l.cnq, l.clp, l.clr, l.cnp,
                l.cnr, l.cyp, l.cyr, l.cz, l.czde,
            ]
        };
        f(a).iter().zip(f(b)).all(|(x, y)| (x - y).abs() < tol)
    }

    #[test]
    fn zero_ixz_changes_nothing() {
        let (eps, ix, iz) = principal_axes(9496.0, 63100.0, 0.0);
        assert_eq!((eps, ix, iz), (0.0, 9496.0, 63100.0));
        let l = sample();
        assert_eq!(rotate(&Plain, &l, 0.0), l);
    }

    #[test]
    fn rotation_by_eps_then_minus_eps_is_identity() {
        let l = sample();
        let mut back = rotate(&Plain, &rotate(&Plain, &l, 0.3), -0.3);
        // With CX given, (CX, CZ) rotate as a vector and come back; CZde has no CXde
        // partner and only keeps its cos(eps) part (cos^2 after two rotations).
        assert!((back.czde - l.czde * 0.3f64.cos().powi(2)).abs() < 1e-15);
        back.czde = l.czde;
        assert!(close(&back, &l, 1e-14), "{back:?}");
        assert!((back.cx.unwrap_or(0.0) - l.cx.unwrap_or(0.0)).abs() < 1e-14);
    }

    #[test]
    fn principal_inertias_keep_trace_and_determinant_and_diagonalise() {
        // F-16 (Stevens & Lewis): Ix 9496, Iz 63100, Ixz 982.
        let (ix, iz, ixz) = (9496.0, 63100.0, 982.0);
        let (eps, a, b) = principal_axes(ix, iz, ixz);
        assert!((a + b - (ix + iz)).abs() < 1e-9);
        assert!((a * b - (ix * iz - ixz * ixz)).abs() < 1e-6 * ix * iz);
        assert!(a < ix && b > iz);
        // Ixz > 0: principal axis below body x (eps > 0), about 1.05 deg.
        assert!(
            eps > 0.0 && (eps.to_degrees() - 1.0493).abs() < 1e-3,
            "{}",
            eps.to_degrees()
        );
        // The off-diagonal term vanishes in the rotated frame: x' = (c, s), z' = (-s, c).
        let (s, c) = eps.sin_cos();
        let j = [[ix, -ixz], [-ixz, iz]];
        let xp = [c, s];
        let zp = [-s, c];
        let quad = |u: [f64; 2], v: [f64; 2]| {
            (0..2)
                .map(|i| (0..2).map(|k| u[i] * j[i][k] * v[k]).sum::<f64>())
                .sum::<f64>()
        };
        assert!(quad(xp, zp).abs() < 1e-9 * iz);
        assert!((quad(xp, xp) - a).abs() < 1e-9 * iz);
    }

    #[test]
    fn with_ix_above_iz_the_axis_nearest_body_x_is_kept() {
        // a flying boat style set (Ix > Iz in body axes), both signs of Ixz
        for ixz in [900.0, -900.0, 0.0] {
            let (ix, iz) = (60000.0, 50000.0);
            let (eps, a, b) = principal_axes(ix, iz, ixz);
            assert!(eps.abs() < 45f64.to_radians(), "{}", eps.to_degrees());
            assert!((a + b - (ix + iz)).abs() < 1e-9);
            assert!((a * b - (ix * iz - ixz * ixz)).abs() < 1e-6 * ix * iz);
            assert!(a >= ix && b <= iz, "{a} {b}");
            let (s, c) = eps.sin_cos();
            let j = [[ix, -ixz], [-ixz, iz]];
            let quad = |u: [f64; 2], v: [f64; 2]| {
                (0..2)
                    .map(|i| (0..2).map(|k| u[i] * j[i][k] * v[k]).sum::<f64>())
                    .sum::<f64>()
            };
            assert!(quad([c, s], [-s, c]).abs() < 1e-9 * ix);
            assert!((quad([c, s], [c, s]) - a).abs() < 1e-9 * ix);
        }
    }

    #[test]
    fn rate_block_rotation_is_similarity() {
        // Trace and determinant of [[Clp, Clr], [Cnp, Cnr]] are invariant.
        let l = sample();
        let r = rotate(&Plain, &l, 0.2);
        assert!(((r.clp + r.cnr) - (l.clp + l.cnr)).abs() < 1e-14);
        let det = |x: &Lateral<f64>| x.clp * x.cnr - x.clr * x.cnp;
        assert!((det(&r) - det(&l)).abs() < 1e-14);
        // Moment vectors keep their length.
        assert!((r.clb.hypot(r.cnb) - l.clb.hypot(l.cnb)).abs() < 1e-14);
    }

    #[test]
    fn rolling_moment_from_a_body_roll_rate_matches_direct_projection() {
        // A pure body roll rate p; rolling moment about principal x computed two ways.
        let l = sample();
        let eps: f64 = 0.1;
        let (s, c) = eps.sin_cos();
        let (p, r) = (1.0, 0.0);
        let (lb, nb) = (l.clp * p + l.clr * r, l.cnp * p + l.cnr * r);
        let l_direct = c * lb + s * nb;
        let (pp, rp) = (c * p + s * r, -s * p + c * r);
        let rot = rotate(&Plain, &l, eps);
        assert!((rot.clp * pp + rot.clr * rp - l_direct).abs() < 1e-14);
    }

    #[test]
    fn taylor_shift() {
        // p(x) = 1 + 2x + 3x^2; p(x + 0.5) = 2.75 + 5x + 3x^2.
        let q = shift_poly(&[1.0, 2.0, 3.0], 0.5);
        assert!((q[0] - 2.75).abs() < 1e-15 && (q[1] - 5.0).abs() < 1e-15 && q[2] == 3.0);
        assert!(shift_poly(&[], 1.0).is_empty());
    }

    #[test]
    fn grid_mixer_samples_polys_at_the_grid() {
        let m = GridMixer {
            alpha_rad: &[0.0, 1.0],
        };
        let t = Coef::Table(vec![1.0, 2.0]);
        let p = Coef::Poly(vec![0.0, 1.0]);
        assert_eq!(m.lin(&[(1.0, &t), (2.0, &p)]), Coef::Table(vec![1.0, 4.0]));
        assert_eq!(
            m.lin(&[(1.0, &Coef::Const(1.0)), (2.0, &p)]),
            Coef::Poly(vec![1.0, 2.0])
        );
    }
}
