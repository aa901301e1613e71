//! Range checks of the settings (degrees).

use super::super::MAX_ANGLE_DEG;
use crate::{Error, Result};

// ---------------------------------------------------------------- validation

pub(super) fn angle(field: &str, v: f64) -> Result<()> {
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

/// from < to within +-90 deg and step > 0; returns (to - from) / step.
pub(super) fn range(prefix: &str, from: f64, to: f64, step: f64) -> Result<f64> {
    angle(&format!("{prefix}from_deg"), from)?;
    angle(&format!("{prefix}to_deg"), to)?;
    if to <= from {
        return Err(Error::invalid(
            format!("{prefix}to_deg"),
            Some(to),
            format!("must be greater than from_deg ({from})"),
        ));
    }
    if !(step.is_finite() && step > 0.0) {
        return Err(Error::invalid(
            format!("{prefix}step_deg"),
            Some(step),
            "must be positive and finite",
        ));
    }
    Ok((to - from) / step)
}
