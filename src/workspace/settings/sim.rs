//! Time-history settings.

use serde::{Deserialize, Serialize};

use super::GravitySetting;
use crate::api::{range, SimulateRequest};
use crate::model::ModelOptions;
use crate::sim::Schedule;
use crate::workspace::{shorten, DEFAULT_SCHEDULE, MAX_SCHEDULE_BYTES, MAX_T_END_S};
use crate::{Error, Result};

/// Time-history settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimSettings {
    /// Elevator of the starting trim, degrees.
    pub de_deg: f64,
    /// Control schedule in the CLI syntax (`docs/simulate.md`).
    pub schedule: String,
    pub t_end_s: f64,
    pub qr_term: bool,
    pub gravity: GravitySetting,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            de_deg: 4.0,
            schedule: DEFAULT_SCHEDULE.to_string(),
            t_end_s: 20.0,
            qr_term: false,
            gravity: GravitySetting::File,
        }
    }
}

impl SimSettings {
    /// The analysis request of these settings (`api::SimulateRequest`).
    pub fn request(&self) -> SimulateRequest {
        SimulateRequest {
            de_deg: Some(self.de_deg),
            qr_term: Some(self.qr_term),
            gravity: self.gravity.request(),
            schedule: Some(self.schedule.clone()),
            t_end_s: Some(self.t_end_s),
            ..Default::default()
        }
    }

    /// The request's checks (paths under `sim.`), the schedule parsed, and
    /// the page's longest run.
    pub fn validate(&self) -> Result<()> {
        self.request().validate_at("sim.")?;
        self.parsed_schedule()?;
        range::within("sim.t_end_s", self.t_end_s, 0.0, MAX_T_END_S)
    }

    /// The schedule, parsed (errors name `sim.schedule` and its text).
    pub fn parsed_schedule(&self) -> Result<Schedule> {
        if self.schedule.len() > MAX_SCHEDULE_BYTES {
            return Err(Error::invalid(
                "sim.schedule",
                None,
                format!(
                    "has {} bytes; the limit is {MAX_SCHEDULE_BYTES}",
                    self.schedule.len()
                ),
            ));
        }
        Schedule::parse(&self.schedule).map_err(|e| {
            Error::invalid(
                "sim.schedule",
                None,
                format!("`{}`: {e}", shorten(&self.schedule)),
            )
        })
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
