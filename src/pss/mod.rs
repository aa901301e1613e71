//! All pseudosteady states (PSS) for given controls, and their stability.
//!
//! Method (paper, "Solution for Pseudosteady States"; spec section 3-4):
//! for fixed alpha the PSS equations (1)-(3) are linear in (q, r, beta);
//! eliminating them turns (4) and (5) into the polynomials (10) and (11) or
//! (12) in p. A PSS is a common real root. Instead of pairing roots of (10)
//! between alpha samples, we follow one scalar function of alpha, the
//! resultant of the two polynomials with the spurious p = 0 factor divided
//! out exactly (see `resultant`), bracket its sign changes and its
//! near-tangencies, refine, recover p, and polish on all five equations.

pub mod elimination;
pub mod poly;
pub mod resultant;
pub mod solve;
pub mod stability;

pub use solve::{find_all, find_all_in, AlphaScan, PssOptions, PssSet};
pub use stability::{classify, Stability, StabilityOptions};

use crate::model::State5;
use serde::Serialize;

/// One pseudosteady state with its stability.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pss {
    /// (r, q, alpha, beta, p) in rad and rad/s.
    #[serde(skip)]
    pub state: State5,
    /// Largest scaled residual of the five PSS equations (dimensionless).
    pub residual: f64,
    /// Eigenvalues of the stability matrix, (real, imaginary) in 1/s, sorted by real part descending.
    #[serde(skip)]
    pub eigenvalues: Vec<(f64, f64)>,
    pub stability: Stability,
    /// Growth rate of the least stable mode (1/s): the largest real part.
    pub max_real_part: f64,
    /// Stable, or oscillatory with a growth rate within
    /// `StabilityOptions::slight_growth_per_s`: where a jump may land.
    pub potential_attractor: bool,
}
