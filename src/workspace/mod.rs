//! The page's whole state as a saved workspace (JSON) and as a permalink
//! (URL query string). Contract, defaults, units and the query keys:
//! `docs/workspace.md`.
//!
//! Both forms are validated like aircraft files: any text gives either a
//! valid [`Workspace`] or an [`Error`](crate::Error) naming the field (JSON path, or query
//! key and path) and the value. Every number is finite and within its bound,
//! every string bounded in length; unknown JSON fields, duplicate JSON keys,
//! unknown and repeated query keys are errors (a file or link from a newer
//! version says what this one did not understand).
//!
//! The aircraft of a permalink is either a preset name or an opaque packed
//! string (`acz`: the page deflates the file text and base64url-encodes it in
//! JavaScript); Rust only checks its alphabet and length and never inflates it.
//!
//! Files: `aircraft` (where the aircraft comes from), `settings` (the
//! sections of the page's state: the analysis requests with the page's
//! defaults and limits), `json` (the strict file reader and the writer),
//! `v1` (files of the first format version), `query` (the permalink).

mod aircraft;
mod json;
mod percent;
mod query;
mod settings;
mod v1;

pub use aircraft::AircraftRef;
pub use query::query_keys;
pub use settings::{defaults, parsed_schedule, CompareKind, CompareSettings, Panel, ViewSettings};

use crate::api::{EnvelopeRequest, SimulateRequest, SweepRequest};
use crate::Result;

/// Value of the `format` field of a workspace file.
pub const FORMAT: &str = "jumpcalc-workspace";
/// The workspace format version this build writes (it reads 1 and 2).
pub const VERSION: u64 = 2;
/// Largest workspace JSON text, bytes (an inline aircraft of 5 MiB, escaped).
pub const MAX_JSON_BYTES: usize = 16 * 1024 * 1024;
/// Largest inline aircraft text, bytes (the page's file limit).
pub const MAX_INLINE_BYTES: usize = 5 * 1024 * 1024;
/// Longest aircraft file name, characters.
pub const MAX_FILE_NAME_CHARS: usize = 255;
/// Longest packed (deflated, base64url) aircraft, characters.
pub const MAX_PACKED_CHARS: usize = 64 * 1024;
/// Longest schedule text, bytes.
pub const MAX_SCHEDULE_BYTES: usize = 4096;
/// Longest query string, bytes (a full packed aircraft plus every other key).
pub const MAX_QUERY_BYTES: usize = 96 * 1024;
/// Longest number in a query value, characters.
pub const MAX_NUMBER_CHARS: usize = 64;
/// Largest |deflection| and |alpha|, degrees (the requests' bound).
pub use crate::api::range::MAX_ANGLE_DEG;
/// Most steps of a sweep ((to - from) / step).
pub const MAX_SWEEP_STEPS: f64 = 2000.0;
/// Longest simulated time, s (20 000 samples at the page's 0.05 s).
pub const MAX_T_END_S: f64 = 1000.0;
/// File name of an inline or packed aircraft when none is given.
pub const DEFAULT_FILE_NAME: &str = "aircraft.json";
/// The page's default schedule: aileron 25 deg from t = 1 s.
pub const DEFAULT_SCHEDULE: &str = "1:da=25";

/// The whole state of the page. Each analysis section is the analysis
/// request itself (`crate::api`: what the page runs, what the command line
/// and the binding take), restricted to the fields of the page's forms.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    pub aircraft: AircraftRef,
    /// The branch diagram (and its "limit cycles" switch).
    pub sweep: SweepRequest,
    /// The time history.
    pub sim: SimulateRequest,
    /// The critical-control map.
    pub envelope: EnvelopeRequest,
    pub compare: CompareSettings,
    pub view: ViewSettings,
}

impl Default for Workspace {
    fn default() -> Self {
        Workspace {
            aircraft: AircraftRef::default(),
            sweep: defaults::sweep(),
            sim: defaults::sim(),
            envelope: defaults::envelope(),
            compare: CompareSettings::default(),
            view: ViewSettings::default(),
        }
    }
}

impl Workspace {
    /// Check every field (the parsers call this; fields are public, so a
    /// hand-built workspace can be checked too). Errors name the JSON path.
    pub fn validate(&self) -> Result<()> {
        self.aircraft.validate()?;
        settings::SWEEP.check("sweep", &self.sweep, &defaults::sweep())?;
        settings::validate_sweep(&self.sweep)?;
        settings::SIM.check("sim", &self.sim, &defaults::sim())?;
        settings::validate_sim(&self.sim)?;
        settings::ENVELOPE.check("envelope", &self.envelope, &defaults::envelope())?;
        settings::validate_envelope(&self.envelope)?;
        self.compare.validate()
    }
}

/// First 40 characters of user text, for messages (never echo a megabyte).
pub(crate) use crate::aircraft::shorten;

#[cfg(test)]
mod tests;
