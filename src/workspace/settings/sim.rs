//! The time-history section: an [`api::SimulateRequest`](SimulateRequest)
//! with the page's defaults, its schedule parsed and its longest run.

use super::Fields;
use crate::api::{range, SimulateRequest};
use crate::sim::Schedule;
use crate::workspace::{shorten, DEFAULT_SCHEDULE, MAX_SCHEDULE_BYTES, MAX_T_END_S};
use crate::{Error, Result};

/// The request fields a workspace keeps (the page's time-history form);
/// `gravity` may be absent (the aircraft file's).
pub(crate) const FIELDS: Fields = Fields {
    fields: &["de_deg", "schedule", "t_end_s", "qr_term", "gravity"],
    optional: &["gravity"],
};

/// The page's first time history: trimmed at de = 4 deg, aileron 25 deg
/// from t = 1 s, 20 s.
pub fn default_request() -> SimulateRequest {
    SimulateRequest {
        de_deg: Some(4.0),
        schedule: Some(DEFAULT_SCHEDULE.to_string()),
        t_end_s: Some(20.0),
        qr_term: Some(false),
        ..Default::default()
    }
}

/// The request's checks (paths under `sim.`), the schedule parsed, and the
/// page's longest run.
pub(crate) fn validate(r: &SimulateRequest) -> Result<()> {
    r.validate_at("sim.")?;
    let text = r.schedule.as_deref().unwrap_or_default();
    parsed_schedule(text)?;
    range::within(
        "sim.t_end_s",
        r.t_end_s.unwrap_or_default(),
        0.0,
        MAX_T_END_S,
    )
}

/// The schedule, parsed (errors name `sim.schedule` and its text).
pub fn parsed_schedule(text: &str) -> Result<Schedule> {
    if text.len() > MAX_SCHEDULE_BYTES {
        return Err(Error::invalid(
            "sim.schedule",
            None,
            format!(
                "has {} bytes; the limit is {MAX_SCHEDULE_BYTES}",
                text.len()
            ),
        ));
    }
    Schedule::parse(text)
        .map_err(|e| Error::invalid("sim.schedule", None, format!("`{}`: {e}", shorten(text))))
}
