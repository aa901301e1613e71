//! Branch-diagram settings.

use serde::{Deserialize, Serialize};

use super::GravitySetting;
use crate::api::{range, SweepRequest};
use crate::branch::{SweepOptions, Swept};
use crate::model::{Controls, ModelOptions};
use crate::pss::PssOptions;
use crate::workspace::MAX_SWEEP_STEPS;
use crate::{Error, Result};

/// Branch-diagram settings (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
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
    /// The analysis request of these settings: what the page's branch
    /// diagram runs (`api::SweepRequest`, its checks and `resolve`).
    pub fn request(&self) -> SweepRequest {
        SweepRequest {
            de_deg: Some(self.de_deg),
            da_deg: Some(self.da_deg),
            dr_deg: Some(self.dr_deg),
            qr_term: Some(self.qr_term),
            gravity: self.gravity.request(),
            alpha_range_deg: Some((self.alpha_min_deg, self.alpha_max_deg)),
            swept: Some(self.swept),
            from_deg: Some(self.from_deg),
            to_deg: Some(self.to_deg),
            step_deg: Some(self.step_deg),
            cycles: self.cycles,
            ..Default::default()
        }
    }

    /// The request's checks (paths under `sweep.`), the alpha range under
    /// the workspace's names, and the page's limit on the number of steps.
    pub fn validate(&self) -> Result<()> {
        let req = SweepRequest {
            alpha_range_deg: None,
            ..self.request()
        };
        req.validate_at("sweep.")?;
        let n = (self.to_deg - self.from_deg) / self.step_deg;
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
        let (lo, hi) = (self.alpha_min_deg, self.alpha_max_deg);
        range::angle_deg("sweep.alpha_min_deg", lo)?;
        range::angle_deg("sweep.alpha_max_deg", hi)?;
        range::increasing("alpha_min_deg", lo, "sweep.alpha_max_deg", hi)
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
