//! The sections of the page's state: one file per analysis (`sweep`, `sim`,
//! `envelope`: each an analysis request of [`crate::api`] with the page's
//! defaults and limits; `compare`), the view, and [`Named`], the spelling of
//! every enum in JSON and in the query.

mod compare;
mod envelope;
mod sim;
mod sweep;

pub use compare::{CompareKind, CompareSettings};
pub(crate) use envelope::fixed_field;
pub(crate) use {envelope::FIELDS as ENVELOPE, sim::FIELDS as SIM, sweep::FIELDS as SWEEP};

/// The page's default requests.
pub mod defaults {
    pub use super::envelope::default_request as envelope;
    pub use super::sim::default_request as sim;
    pub use super::sweep::default_request as sweep;
}
pub use sim::parsed_schedule;
pub(crate) use {
    envelope::validate as validate_envelope, sim::validate as validate_sim,
    sweep::validate as validate_sweep,
};

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::{Error, Result};

/// What a workspace keeps of an analysis request: the fields of the page's
/// form, and which of them may be absent (the aircraft's or the request's
/// own default); every other field is always given (the page's default when
/// a file leaves it out).
pub(crate) struct Fields {
    pub fields: &'static [&'static str],
    pub optional: &'static [&'static str],
}

impl Fields {
    /// A hand-built section holds only these fields and every one that is
    /// not optional (a file's reader makes sure of both with its own messages).
    pub(crate) fn check<T: Serialize>(&self, path: &str, value: &T, default: &T) -> Result<()> {
        let (Ok(Value::Object(v)), Ok(Value::Object(d))) =
            (serde_json::to_value(value), serde_json::to_value(default))
        else {
            return Ok(()); // not reached: requests serialize as objects
        };
        if let Some(k) = v.keys().find(|k| !self.fields.contains(&k.as_str())) {
            return Err(Error::UnknownField {
                field: format!("{path}.{k}"),
                expected: self.fields.join(", "),
            });
        }
        if let Some(k) = d
            .keys()
            .find(|k| !v.contains_key(*k) && !self.optional.contains(&k.as_str()))
        {
            return Err(Error::MissingField {
                field: format!("{path}.{k}"),
            });
        }
        Ok(())
    }
}

use crate::branch::Swept;
use crate::envelope::ControlPair;
use crate::model::Gravity;

/// Which view of the page is open.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Panel {
    Aircraft,
    #[default]
    Branch,
    History,
    Envelope,
    Derivatives,
    Cases,
    Sensitivity,
    Compare,
}

/// What is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct ViewSettings {
    pub panel: Panel,
    /// Page shown without its chrome (for embedding).
    pub embed: bool,
}

// ---------------------------------------------------------------- names

/// Enums spelled the same way in JSON and in the query.
pub(crate) trait Named: Sized + Copy + PartialEq + 'static {
    const ALL: &'static [(&'static str, Self)];
    fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, v)| *v == self)
            .map_or("", |(n, _)| *n)
    }
    fn from_name(s: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == s).map(|(_, v)| *v)
    }
    fn names() -> String {
        Self::ALL
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl Named for Swept {
    const ALL: &'static [(&'static str, Self)] = &[
        ("aileron", Swept::Aileron),
        ("elevator", Swept::Elevator),
        ("rudder", Swept::Rudder),
    ];
}

impl Named for ControlPair {
    const ALL: &'static [(&'static str, Self)] = &[
        ("da_de", ControlPair::DaDe),
        ("da_dr", ControlPair::DaDr),
        ("de_dr", ControlPair::DeDr),
    ];
}

impl Named for Gravity {
    const ALL: &'static [(&'static str, Self)] = &[
        ("varying", Gravity::Varying),
        ("constant", Gravity::Constant),
        ("none", Gravity::None),
    ];
}

impl Named for CompareKind {
    const ALL: &'static [(&'static str, Self)] = &[
        ("scaled", CompareKind::Scaled),
        ("preset", CompareKind::Preset),
    ];
}

impl Named for Panel {
    const ALL: &'static [(&'static str, Self)] = &[
        ("aircraft", Panel::Aircraft),
        ("branch", Panel::Branch),
        ("history", Panel::History),
        ("envelope", Panel::Envelope),
        ("derivatives", Panel::Derivatives),
        ("cases", Panel::Cases),
        ("sensitivity", Panel::Sensitivity),
        ("compare", Panel::Compare),
    ];
}
