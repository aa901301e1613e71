//! The sections of the page's state: one file per analysis (`sweep`, `sim`,
//! `envelope`, `compare`), the shared enums, and [`Named`], the spelling of
//! every enum in JSON and in the query.

mod compare;
mod envelope;
mod sim;
mod sweep;

pub use compare::{CompareKind, CompareSettings};
pub use envelope::EnvelopeSettings;
pub use sim::SimSettings;
pub use sweep::SweepSettings;

use serde::{Deserialize, Serialize};

use crate::branch::Swept;
use crate::envelope::ControlPair;
use crate::model::Gravity;

/// Gravity setting of an analysis: the aircraft file's default or an override.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum GravitySetting {
    #[default]
    File,
    Varying,
    Constant,
    None,
}

impl GravitySetting {
    /// The override of a request (`crate::api`): none for the file's default.
    pub fn request(self) -> Option<Gravity> {
        match self {
            GravitySetting::File => None,
            GravitySetting::Varying => Some(Gravity::Varying),
            GravitySetting::Constant => Some(Gravity::Constant),
            GravitySetting::None => Some(Gravity::None),
        }
    }

    /// The gravity to use given the aircraft file's default.
    pub fn resolve(self, file: Gravity) -> Gravity {
        match self {
            GravitySetting::File => file,
            GravitySetting::Varying => Gravity::Varying,
            GravitySetting::Constant => Gravity::Constant,
            GravitySetting::None => Gravity::None,
        }
    }
}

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

impl Named for GravitySetting {
    const ALL: &'static [(&'static str, Self)] = &[
        ("file", GravitySetting::File),
        ("varying", GravitySetting::Varying),
        ("constant", GravitySetting::Constant),
        ("none", GravitySetting::None),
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
