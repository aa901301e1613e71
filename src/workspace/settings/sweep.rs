//! Branch-diagram settings.

use serde::Serialize;

use super::check::{angle, range};
use super::GravitySetting;
use crate::branch::{SweepOptions, Swept};
use crate::model::{Controls, ModelOptions};
use crate::pss::PssOptions;
use crate::workspace::MAX_SWEEP_STEPS;
use crate::{Error, Result};

/// Branch-diagram settings (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepSettings {
    pub swept: Swept,
    /// Fixed controls (the swept one's value is ignored).
    pub de_deg: f64,
    pub da_deg: f64,
    pub dr_deg: f64,
    pub from_deg: f64,
    pub to_deg: f64,
    pub step_deg: f64,
    pub qr_term: bool,
    pub gravity: GravitySetting,
    /// PSS search range of alpha.
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    /// The "limit cycles" switch of the branch diagram: also continue the
    /// orbit families from its Hopf points (docs/cycles.md).
    pub cycles: bool,
}

impl Default for SweepSettings {
    fn default() -> Self {
        SweepSettings {
            swept: Swept::Aileron,
            de_deg: 4.0,
            da_deg: 0.0,
            dr_deg: 0.0,
            from_deg: 0.0,
            to_deg: 30.0,
            step_deg: 0.5,
            qr_term: false,
            gravity: GravitySetting::File,
            alpha_min_deg: -30.0,
            alpha_max_deg: 60.0,
            cycles: false,
        }
    }
}

impl SweepSettings {
    pub fn validate(&self) -> Result<()> {
        angle("sweep.de_deg", self.de_deg)?;
        angle("sweep.da_deg", self.da_deg)?;
        angle("sweep.dr_deg", self.dr_deg)?;
        let n = range("sweep.", self.from_deg, self.to_deg, self.step_deg)?;
        if n > MAX_SWEEP_STEPS {
            return Err(Error::invalid(
                "sweep.step_deg",
                Some(self.step_deg),
                format!(
                    "gives {n:.0} steps over {}..{} deg; the limit is {MAX_SWEEP_STEPS}",
                    self.from_deg, self.to_deg
                ),
            ));
        }
        angle("sweep.alpha_min_deg", self.alpha_min_deg)?;
        angle("sweep.alpha_max_deg", self.alpha_max_deg)?;
        if self.alpha_max_deg <= self.alpha_min_deg {
            return Err(Error::invalid(
                "sweep.alpha_max_deg",
                Some(self.alpha_max_deg),
                format!(
                    "must be greater than alpha_min_deg ({})",
                    self.alpha_min_deg
                ),
            ));
        }
        Ok(())
    }

    /// The fixed controls.
    pub fn controls(&self) -> Controls {
        Controls::from_deg(self.de_deg, self.da_deg, self.dr_deg)
    }

    /// Model options: the aircraft file's defaults with this qr term and gravity.
    pub fn model_options(&self, file: ModelOptions) -> ModelOptions {
        ModelOptions {
            qr_term: self.qr_term,
            gravity: self.gravity.resolve(file.gravity),
            ..file
        }
    }

    /// Sweep options (default PSS options except the alpha range).
    pub fn sweep_options(&self) -> SweepOptions {
        SweepOptions {
            swept: self.swept,
            from_deg: self.from_deg,
            to_deg: self.to_deg,
            step_deg: self.step_deg,
            pss: PssOptions {
                alpha_range_deg: (self.alpha_min_deg, self.alpha_max_deg),
                ..Default::default()
            },
            ..Default::default()
        }
    }
}
