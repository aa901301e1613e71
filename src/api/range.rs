//! The checks of the request fields: the crate's range checks
//! ([`crate::range`], re-exported here so that `api::range::angle_deg` and
//! the like keep working), plus what only a request needs (a required field,
//! a value that does not decode).

pub use crate::range::*;

use crate::{Error, Result};

/// The value of a required field.
pub fn required<T>(field: &str, v: Option<T>, what: &str) -> Result<T> {
    v.ok_or_else(|| Error::option(field, format!("is required ({what})")))
}

/// A value that does not decode into its field's type (wrong type, unknown
/// name of an enum): the binding and the command line both report it so.
pub fn decode_error(field: &str, e: impl std::fmt::Display) -> Error {
    Error::option(field, e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_required_field_is_named() {
        assert_eq!(
            required::<f64>("de_deg", None, "elevator, deg")
                .unwrap_err()
                .to_string(),
            "option `de_deg`: is required (elevator, deg)"
        );
        assert!(angle_deg("de_deg", 100.0).is_err(), "the re-export");
    }
}
