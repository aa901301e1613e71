//! Aircraft files: parsing, validation and conversion to the solver's [`Model`].
//!
//! The contract is `docs/aircraft-format.md` (both forms of the
//! `jumpcalc-aircraft/1` JSON format, and the CSV coefficient-table import).
//!
//! - [`parse_aircraft`]: JSON text -> [`Aircraft`] (form 1 nondimensional
//!   coefficients, converted to plain dimensional derivatives in principal
//!   axes; or form 2 dimensional derivatives, mapped 1:1).
//! - [`parse_coefficient_csv`]: a CSV coefficient table plus [`CsvMeta`] -> [`Aircraft`],
//!   exactly as if the same numbers were given as a form-1 file.
//!
//! Every error is a [`crate::Error`] naming the full field path (e.g.
//! `model.coefficients.Clb`) and, for tables, the row (CSV: line and column).
//! Nothing here panics on any input.

mod coef;
mod convert;
mod csv;
mod document;
mod form1;
mod json;
pub(crate) use json::{join, parse_value, shorten};
mod principal;

pub use convert::{AngleUnit, ALPHA_RANGE_DEFAULT, COEFFICIENT_NAMES, G_DEFAULT};
pub use csv::{parse_coefficient_csv, CsvMeta, CSV_META_FIELDS};
pub use document::{FORMAT_TAG, MAX_POLY_TERMS};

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
    /// Angle (deg) from body x to the principal x axis when the file gave Ixz,
    /// positive when the principal x axis lies below body x (towards +z, the
    /// usual case Ixz > 0); then principal alpha = body alpha - this angle.
    pub principal_axis_rotation_deg: Option<f64>,
    /// The file's free-text `notes` field, if any.
    pub file_notes: Option<String>,
    /// The file's `provenance` field, if any.
    pub provenance: Option<String>,
}

/// Parse a `jumpcalc-aircraft/1` JSON document (either form).
pub fn parse_aircraft(text: &str) -> crate::Result<Aircraft> {
    document::parse_document(text)
}
