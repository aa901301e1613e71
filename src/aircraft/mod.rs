//! Aircraft files: parsing, validation and conversion to the solver's [`Model`].
//!
//! The contract is `docs/aircraft-format.md` (both forms of the
//! `jumpcalc-aircraft/1` JSON format, and the CSV coefficient-table import).

use crate::model::{Model, ModelOptions};

/// One aircraft at one flight condition, ready for analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Aircraft {
    pub name: String,
    pub source: String,
    /// Where the PSS search looks, degrees (min, max).
    pub alpha_range_deg: (f64, f64),
    /// Plain dimensional derivatives, principal axes, paper's aileron sign.
    pub model: Model,
    /// Analysis defaults given in the file (qr term, kinematics, gravity, theta0).
    pub defaults: ModelOptions,
    /// Everything the loader assumed or converted, in words for the user:
    /// coefficients taken as zero, CZ = -CL, per-degree conversions, aileron
    /// sign flip, principal-axis rotation.
    pub notes: Vec<String>,
    /// With `extrapolation: "error"`: the alpha interval (deg) covered by the tables;
    /// analysis is confined to it and simulations stop when alpha leaves it.
    pub table_limits_deg: Option<(f64, f64)>,
    /// Angle (deg) from body x to the principal x axis when the file gave Ixz.
    pub principal_axis_rotation_deg: Option<f64>,
}
