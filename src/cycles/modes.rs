//! Mode names for the eigenvalues of a PSS, from the participation factors of
//! their eigenvectors (Perez-Arriaga, Verghese & Schweppe 1982):
//! p_k = |w_k v_k| / sum_j |w_j v_j| with v the right and w the left
//! eigenvector. Participation factors do not depend on the units of the states.
//!
//! Classical names where one subsystem dominates (participation >= 0.8):
//! - lateral (r, beta, p), complex: Dutch roll;
//! - lateral, real, p the largest share: roll subsidence;
//! - lateral, real, r or beta the largest share: spiral (the five-state model
//!   freezes phi, so this is the yaw-dominated real root that takes the spiral's
//!   place, not the bank-angle mode of the full equations);
//! - longitudinal (q, alpha), complex or real: short period.
//!
//! Otherwise "coupled", with the dominant states named (every state with a
//! share of at least 0.15, largest first), as in fast rolls where inertia
//! coupling mixes the motions.

use nalgebra::{Complex, Matrix5};
use serde::Serialize;

/// State names in the paper's order (r, q, alpha, beta, p).
pub const STATE_NAMES: [&str; 5] = ["r", "q", "alpha", "beta", "p"];

/// The name of one eigenvalue's mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    pub re_per_s: f64,
    pub im_radps: f64,
    /// roll_subsidence, spiral, dutch_roll, short_period or coupled.
    pub name: &'static str,
    /// States with a participation share >= 0.15, largest first.
    pub dominant: Vec<&'static str>,
    /// Participation shares of (r, q, alpha, beta, p), summing to 1.
    pub participation: [f64; 5],
}

type C = Complex<f64>;

/// Null vector of a complex 5x5 matrix (right singular vector of the smallest singular value).
fn null_vector(m: &Matrix5<C>) -> Option<[C; 5]> {
    let svd = nalgebra::linalg::SVD::try_new(*m, false, true, f64::EPSILON, 1000)?;
    let (imin, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let vt = svd.v_t?;
    Some(std::array::from_fn(|k| vt[(imin, k)].conj()))
}

/// Participation shares of each state in the mode of eigenvalue `lam` of `a`.
pub fn participation(a: &[[f64; 5]; 5], lam: (f64, f64)) -> Option<[f64; 5]> {
    let l = C::new(lam.0, lam.1);
    let m =
        Matrix5::from_fn(|i, j| C::new(a[i][j], 0.0) - if i == j { l } else { C::new(0.0, 0.0) });
    let v = null_vector(&m)?;
    let w = null_vector(&m.adjoint())?;
    // w^H v-normalised products; only magnitudes matter
    let prod: [f64; 5] = std::array::from_fn(|k| (w[k].conj() * v[k]).norm());
    let s: f64 = prod.iter().sum();
    if !(s.is_finite() && s > 0.0) {
        return None;
    }
    Some(prod.map(|x| x / s))
}

/// Name one mode from its eigenvalue and participation shares; `slowest_lateral_real`
/// says whether it is the real lateral root of smallest magnitude.
fn name_of(lam: (f64, f64), p: &[f64; 5]) -> &'static str {
    let lat = p[0] + p[3] + p[4];
    let lon = p[1] + p[2];
    let complex = lam.1.abs() > 1e-9;
    if lon >= 0.8 {
        "short_period"
    } else if lat >= 0.8 {
        if complex {
            "dutch_roll"
        } else if p[4] >= p[0].max(p[3]) {
            "roll_subsidence"
        } else {
            "spiral"
        }
    } else {
        "coupled"
    }
}

/// Modes of all eigenvalues `ev` of the stability matrix `a`.
pub fn modes(a: &[[f64; 5]; 5], ev: &[(f64, f64)]) -> Vec<Mode> {
    ev.iter()
        .map(|&lam| {
            let part = participation(a, lam).unwrap_or([f64::NAN; 5]);
            let mut idx: Vec<usize> = (0..5).filter(|&k| part[k] >= 0.15).collect();
            idx.sort_by(|&x, &y| part[y].total_cmp(&part[x]));
            let name = if part[0].is_nan() {
                "coupled"
            } else {
                name_of(lam, &part)
            };
            Mode {
                re_per_s: lam.0,
                im_radps: lam.1,
                name,
                dominant: idx.into_iter().map(|k| STATE_NAMES[k]).collect(),
                participation: part,
            }
        })
        .collect()
}

/// Modes of a PSS of the aircraft: the exact stability matrix at `x`, its eigenvalues, their names.
pub fn pss_modes(
    model: &crate::model::Model,
    mopts: &crate::model::ModelOptions,
    x: &crate::model::State5,
    u: &crate::model::Controls,
) -> Vec<Mode> {
    let a = crate::model::equations::jacobian(
        model,
        mopts,
        x,
        u,
        crate::model::equations::JacobianKind::Exact,
    );
    match crate::pss::stability::eig5(&a) {
        Some(ev) => modes(&a, &ev),
        None => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decoupled_blocks_get_the_classical_names() {
        // longitudinal (q, alpha) pair, lateral (r, beta, p) Dutch roll pair and a fast p root
        let a = [
            [-0.3, 0.0, 0.0, 4.0, 0.0],
            [0.0, -1.0, -6.0, 0.0, 0.0],
            [0.0, 1.0, -0.8, 0.0, 0.0],
            [-1.0, 0.0, 0.0, -0.1, 0.0],
            [0.5, 0.0, 0.0, -8.0, -3.0],
        ];
        let ev = crate::pss::stability::eig5(&a).unwrap();
        let m = modes(&a, &ev);
        let names: Vec<&str> = m.iter().map(|x| x.name).collect();
        assert_eq!(
            names.iter().filter(|n| **n == "short_period").count(),
            2,
            "{m:?}"
        );
        assert_eq!(
            names.iter().filter(|n| **n == "dutch_roll").count(),
            2,
            "{m:?}"
        );
        assert_eq!(
            names.iter().filter(|n| **n == "roll_subsidence").count(),
            1,
            "{m:?}"
        );
        for x in &m {
            assert!((x.participation.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        let roll = m.iter().find(|x| x.name == "roll_subsidence").unwrap();
        assert_eq!(roll.dominant, vec!["p"]);
        assert!((roll.re_per_s + 3.0).abs() < 1e-9);
    }

    #[test]
    fn strong_coupling_is_named_coupled_with_its_states() {
        // p couples into alpha and q strongly: the fast roll root shares with alpha
        let a = [
            [-0.3, 0.0, 0.0, 4.0, 0.0],
            [0.0, -1.0, -6.0, 0.0, 3.0],
            [0.0, 1.0, -0.8, 0.0, 2.0],
            [-1.0, 0.0, 0.0, -0.1, 0.0],
            [0.5, 2.0, 3.0, -8.0, -1.5],
        ];
        let ev = crate::pss::stability::eig5(&a).unwrap();
        let m = modes(&a, &ev);
        assert!(
            m.iter()
                .any(|x| x.name == "coupled" && x.dominant.len() >= 2),
            "{m:?}"
        );
    }
}
