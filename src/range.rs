//! The range checks of the whole crate, with one message format: an
//! [`Error::InvalidValue`] naming the field (its request path) and the value,
//! e.g. "`de_deg` = 100: must be finite and within +-90 deg".
//!
//! Used by the requests of [`crate::api`] (re-exported there as `api::range`,
//! and so by the command line, the binding and the workspace) and by the
//! core's own `validate` of its option structs (`pss::PssOptions`,
//! `branch::SweepOptions`, `envelope::Range`): no other module spells these
//! checks. Depends on nothing but [`crate::Error`].

use crate::{Error, Result};

/// Largest |deflection| and |alpha|, degrees.
pub const MAX_ANGLE_DEG: f64 = 90.0;

/// `prefix` + `name`: the path of a field inside a request (the workspace
/// validates its requests under "sweep.", "sim.", ...).
pub fn path(prefix: &str, name: &str) -> String {
    format!("{prefix}{name}")
}

/// A finite angle within +-[`MAX_ANGLE_DEG`].
pub fn angle_deg(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v.abs() <= MAX_ANGLE_DEG {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            Some(v),
            format!("must be finite and within +-{MAX_ANGLE_DEG} deg"),
        ))
    }
}

/// A finite number > 0.
pub fn positive(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            Some(v),
            "must be positive and finite",
        ))
    }
}

/// A finite number >= 0.
pub fn non_negative(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, Some(v), "must be finite and >= 0"))
    }
}

/// A finite number within `lo..=hi`.
pub fn within(field: &str, v: f64, lo: f64, hi: f64) -> Result<()> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            Some(v),
            format!("must be finite and within {lo}..{hi}"),
        ))
    }
}

/// An integer count within `lo..=hi`.
pub fn count(field: &str, n: usize, lo: usize, hi: usize) -> Result<()> {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            Some(n as f64),
            format!("must be an integer in {lo}..={hi}"),
        ))
    }
}

/// `hi` (the field `hi_field`) greater than `lo` (named `lo_name` in the message).
pub fn increasing(lo_name: &str, lo: f64, hi_field: &str, hi: f64) -> Result<()> {
    if hi > lo {
        Ok(())
    } else {
        Err(Error::invalid(
            hi_field,
            Some(hi),
            format!("must be greater than {lo_name} ({lo})"),
        ))
    }
}

/// A range of one control, degrees: `{prefix}from_deg` < `{prefix}to_deg`, both
/// angles, and `{prefix}step_deg` > 0. Returns (to - from) / step.
pub fn range_deg(prefix: &str, from: f64, to: f64, step: f64) -> Result<f64> {
    angle_deg(&path(prefix, "from_deg"), from)?;
    angle_deg(&path(prefix, "to_deg"), to)?;
    increasing("from_deg", from, &path(prefix, "to_deg"), to)?;
    positive(&path(prefix, "step_deg"), step)?;
    Ok((to - from) / step)
}

/// An alpha interval `[lo, hi]` (the field `field`): two angles, increasing.
pub fn alpha_range_deg(field: &str, (lo, hi): (f64, f64)) -> Result<()> {
    angle_deg(&format!("{field}[0]"), lo)?;
    angle_deg(&format!("{field}[1]"), hi)?;
    increasing(&format!("{field}[0]"), lo, &format!("{field}[1]"), hi)
}

/// The alpha interval `[lo, hi]` inside the aircraft's tables `limits` (an
/// aircraft that does not allow extrapolation; `None`: no limits).
pub fn within_tables(field: &str, (lo, hi): (f64, f64), limits: Option<(f64, f64)>) -> Result<()> {
    match limits {
        Some((a, b)) if lo < a || hi > b => Err(Error::invalid(
            field,
            None,
            format!(
                "[{lo}, {hi}] deg: the aircraft's tables cover alpha {a}..{b} deg and it does not allow extrapolation"
            ),
        )),
        _ => Ok(()),
    }
}

/// Work of `requested` units (a count computed from a range and its step)
/// within `limit`: else a [`Error::LimitExceeded`] naming `what`.
pub fn at_most(what: &'static str, requested: f64, limit: usize) -> Result<()> {
    if requested > limit as f64 {
        Err(Error::LimitExceeded {
            what,
            limit,
            requested: requested.min(1e15) as usize,
        })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_field_and_the_value() {
        let e = angle_deg("de_deg", 100.0).unwrap_err();
        assert_eq!(e.kind(), "InvalidValue");
        assert_eq!(
            e.to_string(),
            "`de_deg` = 100: must be finite and within +-90 deg"
        );
        assert!(angle_deg("x", f64::NAN).is_err());
        assert!(angle_deg("x", -90.0).is_ok());
        let e = range_deg("c1.", 5.0, 1.0, 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "`c1.to_deg` = 1: must be greater than from_deg (5)"
        );
        assert_eq!(range_deg("", 0.0, 30.0, 0.5).unwrap(), 60.0);
        assert!(range_deg("", 0.0, 30.0, 0.0).is_err());
        let e = alpha_range_deg("alpha_range_deg", (10.0, -10.0)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "`alpha_range_deg[1]` = -10: must be greater than alpha_range_deg[0] (10)"
        );
        assert!(within_tables("a", (-10.0, 50.0), Some((-10.0, 40.0))).is_err());
        assert!(within_tables("a", (-10.0, 40.0), Some((-10.0, 40.0))).is_ok());
        assert!(within_tables("a", (-80.0, 80.0), None).is_ok());
        assert!(positive("p", 0.0).is_err() && non_negative("p", 0.0).is_ok());
        assert!(count("n", 0, 1, 5).is_err() && count("n", 5, 1, 5).is_ok());
        assert!(within("w", 2.0, 0.0, 1.0).is_err());
        assert!(at_most("w", 10.0, 10).is_ok());
        let e = at_most("sweep points", 300001.0, 20000).unwrap_err();
        assert_eq!(e.kind(), "LimitExceeded");
        assert_eq!(
            e.to_string(),
            "sweep points: 300001 requested, the limit is 20000"
        );
    }
}
