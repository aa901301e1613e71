//! Floquet multipliers of a periodic orbit (eigenvalues of the monodromy
//! matrix), its stability, and the bifurcations between two neighbouring
//! orbits of a family: folds of cycles (the control passes a turning point),
//! period doubling (a real multiplier through -1), Neimark-Sacker (torus; a
//! complex pair through the unit circle) and branch points (a multiplier
//! through +1 without a fold).

use super::shoot::{eigenvalues, Mat5};
use serde::Serialize;

/// The multipliers of one orbit.
#[derive(Debug, Clone, PartialEq)]
pub struct Floquet {
    /// All five (re, im), sorted by modulus descending.
    pub multipliers: Vec<(f64, f64)>,
    /// Index in `multipliers` of the trivial one (the multiplier of the flow
    /// direction, which equals 1 for an exact periodic orbit).
    pub trivial: usize,
    /// |mu_trivial - 1|: the check that the orbit is periodic.
    pub trivial_error: f64,
    /// Non-trivial multipliers outside the unit circle.
    pub unstable: usize,
}

fn modulus(m: &(f64, f64)) -> f64 {
    m.0.hypot(m.1)
}

/// Multipliers of the monodromy matrix. None when the eigenvalue iteration fails.
pub fn analyse(mono: &Mat5) -> Option<Floquet> {
    let mut mu = eigenvalues(mono)?;
    crate::sort::sort_by(&mut mu, |a, b| modulus(b).total_cmp(&modulus(a)));
    let (trivial, trivial_error) = mu
        .iter()
        .enumerate()
        .map(|(i, m)| (i, (m.0 - 1.0).hypot(m.1)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let unstable = mu
        .iter()
        .enumerate()
        .filter(|(i, m)| *i != trivial && modulus(m) > 1.0)
        .count();
    Some(Floquet {
        multipliers: mu,
        trivial,
        trivial_error,
        unstable,
    })
}

impl Floquet {
    pub fn stable(&self) -> bool {
        self.unstable == 0
    }
    /// The non-trivial multipliers.
    pub fn nontrivial(&self) -> impl Iterator<Item = &(f64, f64)> {
        self.multipliers
            .iter()
            .enumerate()
            .filter(move |(i, _)| *i != self.trivial)
            .map(|(_, m)| m)
    }
}

/// What happens between two orbits of a family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// Fold (limit point) of cycles: the family turns back in the control.
    Fold,
    /// A real multiplier passes through -1.
    PeriodDoubling,
    /// A complex pair passes through the unit circle (torus bifurcation).
    NeimarkSacker,
    /// A real multiplier passes through +1 without a fold (another family branches off).
    BranchPoint,
}

/// Kind and location (fraction of the way from the first orbit to the second,
/// by linear interpolation of |mu| - 1) of the multiplier crossing between two
/// orbits whose unstable counts differ; None when they are equal.
pub fn crossing(a: &Floquet, b: &Floquet, fold: bool) -> Option<(EventKind, f64)> {
    if a.unstable == b.unstable {
        return None;
    }
    let mb = *b.nontrivial().min_by(|x, y| {
        (modulus(x) - 1.0)
            .abs()
            .total_cmp(&(modulus(y) - 1.0).abs())
    })?;
    let ma = *a.nontrivial().min_by(|x, y| {
        let d = |m: &(f64, f64)| (m.0 - mb.0).hypot(m.1 - mb.1);
        d(x).total_cmp(&d(y))
    })?;
    let (ea, eb) = (modulus(&ma) - 1.0, modulus(&mb) - 1.0);
    let frac = if (ea - eb).abs() > 0.0 && ea * eb <= 0.0 {
        (ea / (ea - eb)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let kind = if mb.1.abs() > 1e-6 * modulus(&mb).max(1e-300) || ma.1.abs() > 1e-6 * modulus(&ma) {
        EventKind::NeimarkSacker
    } else if mb.0 < 0.0 {
        EventKind::PeriodDoubling
    } else if fold {
        return None;
    } else {
        EventKind::BranchPoint
    };
    Some((kind, frac))
}

/// The turning point of lambda(s) on [0, h] from the cubic Hermite interpolant
/// with values (la, lb) and slopes (ta, tb), ta tb < 0. Returns (s / h, lambda).
pub fn fold_location(la: f64, lb: f64, ta: f64, tb: f64, h: f64) -> (f64, f64) {
    // lambda(u) = h00 la + h10 h ta + h01 lb + h11 h tb, u in [0, 1];
    // d/du: 6u^2-6u) la + (3u^2-4u+1) h ta + (-6u^2+6u) lb + (3u^2-2u) h tb.
    let (ta, tb) = (h * ta, h * tb);
    let qa = 6.0 * la + 3.0 * ta - 6.0 * lb + 3.0 * tb;
    let qb = -6.0 * la - 4.0 * ta + 6.0 * lb - 2.0 * tb;
    let qc = ta;
    let mut u = ta / (ta - tb); // linear fallback
    if qa.abs() > 1e-300 {
        let d = qb * qb - 4.0 * qa * qc;
        if d >= 0.0 {
            let sq = d.sqrt();
            for r in [(-qb + sq) / (2.0 * qa), (-qb - sq) / (2.0 * qa)] {
                if (0.0..=1.0).contains(&r) {
                    u = r;
                    break;
                }
            }
        }
    } else if qb.abs() > 1e-300 {
        let r = -qc / qb;
        if (0.0..=1.0).contains(&r) {
            u = r;
        }
    }
    let (u2, u3) = (u * u, u * u * u);
    let lam = (2.0 * u3 - 3.0 * u2 + 1.0) * la
        + (u3 - 2.0 * u2 + u) * ta
        + (-2.0 * u3 + 3.0 * u2) * lb
        + (u3 - u2) * tb;
    (u, lam)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diag(d: [f64; 5]) -> Mat5 {
        std::array::from_fn(|i| std::array::from_fn(|j| if i == j { d[i] } else { 0.0 }))
    }

    #[test]
    fn trivial_multiplier_and_counts() {
        let f = analyse(&diag([0.5, 1.0 + 1e-9, 3.0, -0.2, 0.01])).unwrap();
        assert!(f.trivial_error < 2e-9);
        assert_eq!(f.unstable, 1);
        assert!(!f.stable());
    }

    #[test]
    fn crossings_are_classified() {
        let a = analyse(&diag([0.5, 1.0, -0.9, 0.2, 0.01])).unwrap();
        let b = analyse(&diag([0.5, 1.0, -1.1, 0.2, 0.01])).unwrap();
        let (k, frac) = crossing(&a, &b, false).unwrap();
        assert_eq!(k, EventKind::PeriodDoubling);
        assert!((frac - 0.5).abs() < 1e-12);
        // a rotation block of modulus 0.9 -> 1.2: torus
        let rot = |r: f64| -> Mat5 {
            let mut m = diag([1.0, 0.0, 0.0, 0.3, 0.1]);
            let (s, c) = 0.7f64.sin_cos();
            m[1][1] = r * c;
            m[1][2] = -r * s;
            m[2][1] = r * s;
            m[2][2] = r * c;
            m
        };
        let (k, frac) = crossing(
            &analyse(&rot(0.9)).unwrap(),
            &analyse(&rot(1.2)).unwrap(),
            false,
        )
        .unwrap();
        assert_eq!(k, EventKind::NeimarkSacker);
        assert!((frac - 1.0 / 3.0).abs() < 1e-9);
        assert!(crossing(&a, &a, false).is_none());
    }

    #[test]
    fn fold_of_a_parabola_is_found_exactly() {
        // lambda(s) = 1 - (s - 0.3)^2 on [0, 1]: a cubic Hermite interpolant is exact.
        let l = |s: f64| 1.0 - (s - 0.3) * (s - 0.3);
        let dl = |s: f64| -2.0 * (s - 0.3);
        let (u, lam) = fold_location(l(0.0), l(1.0), dl(0.0), dl(1.0), 1.0);
        assert!(
            (u - 0.3).abs() < 1e-12 && (lam - 1.0).abs() < 1e-12,
            "{u} {lam}"
        );
    }
}
