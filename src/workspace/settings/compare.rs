//! Comparison settings.

use serde::{Deserialize, Serialize};

use crate::workspace::shorten;
use crate::{Error, Result};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CompareKind {
    /// The active aircraft with one parameter scaled.
    #[default]
    Scaled,
    /// A built-in aircraft.
    Preset,
}

/// Comparison settings (configuration B; A is the active aircraft).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CompareSettings {
    pub kind: CompareKind,
    /// A name of `envelope::parameter_names()` (scaled).
    pub parameter: String,
    /// Its scale factor (scaled), finite, |factor| <= 1000.
    pub factor: f64,
    /// A built-in aircraft (preset).
    pub preset: String,
}

impl Default for CompareSettings {
    fn default() -> Self {
        CompareSettings {
            kind: CompareKind::Scaled,
            parameter: "yaw.beta".into(),
            factor: 1.2,
            preset: crate::presets::DEFAULT_PRESET.into(),
        }
    }
}

impl CompareSettings {
    pub fn validate(&self) -> Result<()> {
        if !crate::envelope::parameter_names().contains(&self.parameter.as_str()) {
            return Err(Error::invalid(
                "compare.parameter",
                None,
                format!(
                    "`{}` is not one of: {}",
                    shorten(&self.parameter),
                    crate::envelope::parameter_names().join(", ")
                ),
            ));
        }
        crate::api::range::within("compare.factor", self.factor, -1000.0, 1000.0)?;
        if crate::presets::preset(&self.preset).is_none() {
            return Err(Error::invalid(
                "compare.preset",
                None,
                format!(
                    "unknown preset `{}` (known: {})",
                    shorten(&self.preset),
                    crate::presets::preset_names().join(", ")
                ),
            ));
        }
        Ok(())
    }
}
