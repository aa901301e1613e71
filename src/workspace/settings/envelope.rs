//! Critical-control map settings.

use serde::{Deserialize, Serialize};

use super::GravitySetting;
use crate::api::{range, EnvelopeRequest};
use crate::envelope::{
    ControlPair, EnvelopeOptions, Range, MAX_GRID_CELLS, MAX_GRID_CELLS_NO_COUNTS, MAX_GRID_LINE,
};
use crate::model::{Controls, ModelOptions};
use crate::pss::PssOptions;
use crate::{Error, Result};

/// Critical-control map settings (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvelopeSettings {
    pub pair: ControlPair,
    /// Range of c1 (aileron for da_de / da_dr, elevator for de_dr).
    pub c1: Range,
    /// Range of c2.
    pub c2: Range,
    /// The third control (rudder for da_de, elevator for da_dr, aileron for de_dr).
    pub fixed_deg: f64,
    /// Compute the complete PSS set in every cell.
    pub grid_counts: bool,
    pub qr_term: bool,
    pub gravity: GravitySetting,
}

impl Default for EnvelopeSettings {
    fn default() -> Self {
        EnvelopeSettings {
            pair: ControlPair::DaDe,
            c1: Range::new(0.0, 30.0, 1.0),
            c2: Range::new(-12.0, 6.0, 1.0),
            fixed_deg: 0.0,
            grid_counts: true,
            qr_term: false,
            gravity: GravitySetting::File,
        }
    }
}

impl EnvelopeSettings {
    /// The analysis request of these settings (`api::EnvelopeRequest`):
    /// the third control at `fixed_deg`, the other two absent.
    pub fn request(&self) -> EnvelopeRequest {
        let f = Some(self.fixed_deg);
        let (de_deg, da_deg, dr_deg) = match self.pair {
            ControlPair::DaDe => (None, None, f),
            ControlPair::DaDr => (f, None, None),
            ControlPair::DeDr => (None, f, None),
        };
        EnvelopeRequest {
            de_deg,
            da_deg,
            dr_deg,
            qr_term: Some(self.qr_term),
            gravity: self.gravity.request(),
            pair: Some(self.pair),
            c1: Some(self.c1),
            c2: Some(self.c2),
            grid_counts: Some(self.grid_counts),
            ..Default::default()
        }
    }

    /// `fixed_deg`, the request's checks (paths under `envelope.`), then the
    /// page's limits on the grid.
    pub fn validate(&self) -> Result<()> {
        range::angle_deg("envelope.fixed_deg", self.fixed_deg)?;
        self.request().validate_at("envelope.")?;
        let mut lens = [0usize; 2];
        for (k, (prefix, r)) in [("envelope.c1.", self.c1), ("envelope.c2.", self.c2)]
            .into_iter()
            .enumerate()
        {
            let n = (r.to_deg - r.from_deg) / r.step_deg;
            // Range::values' own limit, checked here with the field name.
            if n.floor() + 1.0 > MAX_GRID_LINE as f64 {
                return Err(Error::invalid(
                    format!("{prefix}step_deg"),
                    Some(r.step_deg),
                    format!(
                        "gives more than {MAX_GRID_LINE} values over {}..{} deg",
                        r.from_deg, r.to_deg
                    ),
                ));
            }
            lens[k] = r.values(prefix)?.len();
        }
        let cells = lens[0] * lens[1];
        let limit = if self.grid_counts {
            MAX_GRID_CELLS
        } else {
            MAX_GRID_CELLS_NO_COUNTS
        };
        if cells > limit {
            return Err(Error::invalid(
                "envelope.c2",
                None,
                format!(
                    "{} x {} = {cells} grid cells; the limit is {limit}{}",
                    lens[0],
                    lens[1],
                    if self.grid_counts {
                        " with grid_counts"
                    } else {
                        ""
                    }
                ),
            ));
        }
        Ok(())
    }

    /// Controls with the third one at `fixed_deg` (c1 and c2 zero).
    pub fn controls(&self) -> Controls {
        let f = self.fixed_deg;
        match self.pair {
            ControlPair::DaDe => Controls::from_deg(0.0, 0.0, f),
            ControlPair::DaDr => Controls::from_deg(f, 0.0, 0.0),
            ControlPair::DeDr => Controls::from_deg(0.0, f, 0.0),
        }
    }

    /// Envelope options with the given PSS options.
    pub fn options(&self, pss: PssOptions) -> EnvelopeOptions {
        EnvelopeOptions {
            grid_counts: self.grid_counts,
            ..EnvelopeOptions::new(self.pair, self.c1, self.c2, pss)
        }
    }

    /// Model options: the aircraft file's defaults with this qr term and gravity.
    pub fn model_options(&self, file: ModelOptions) -> ModelOptions {
        ModelOptions {
            qr_term: self.qr_term,
            gravity: self.gravity.resolve(file.gravity),
            ..file
        }
    }
}
