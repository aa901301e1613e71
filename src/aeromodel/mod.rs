//! What an importer gives and how it becomes an aircraft: the [`AeroModel`]
//! trait (a function from one aerodynamic state to the six body-axis
//! coefficients), the reduction to the aircraft-file contract's form 1
//! (central differences at beta = 0 on the model's own alpha breakpoints, see
//! [`reduce`]), written once for every reader, and the dependency order of
//! definitions both formats need ([`order`]). The readers (`daveml`, `jsbsim`)
//! depend on this module; the format dispatch (`import`) depends on them, so
//! there is no cycle (tests/architecture.rs).

pub mod order;
mod reduce;

pub use reduce::{reduce, Condition, Elevator, ReduceOptions, Reduced, Steps, MAX_GRID};

use crate::Result;

/// One aerodynamic state, in the units the core uses (radians, rad/s, ft/s).
///
/// Controls follow the jumpcalc/paper convention: positive elevator trailing
/// edge down (nose-down moment), positive aileron gives positive (right wing
/// down) roll, positive rudder trailing edge left (nose-left yaw). A reader
/// whose file uses another sign converts at its boundary and says so in its notes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroState {
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    /// Rate of change of alpha (some models have Cm_alphadot / CL_alphadot terms).
    pub alphadot_radps: f64,
    pub de_rad: f64,
    pub da_rad: f64,
    pub dr_rad: f64,
    pub v_fps: f64,
    pub mach: f64,
    pub altitude_ft: f64,
}

/// Nondimensional body-axis force and moment coefficients: X forward, Y right,
/// Z down; moments about the centre of gravity (a reader transfers them from
/// its own reference point), roll and yaw on the span, pitch on the chord.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyCoeffs {
    pub cx: f64,
    pub cy: f64,
    pub cz: f64,
    pub cl: f64,
    pub cm: f64,
    pub cn: f64,
}

/// Reference geometry and mass properties, each when known. A model file
/// fills what it has ([`AeroModel::info`]); the user's values
/// ([`ReduceOptions::mass`]) take precedence; the reduction needs all but Ixz.
/// Field names are those of the aircraft file (form 1).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct MassGeometry {
    #[serde(rename = "S_ft2")]
    pub s_ft2: Option<f64>,
    pub b_ft: Option<f64>,
    pub cbar_ft: Option<f64>,
    pub weight_lb: Option<f64>,
    pub g_fps2: Option<f64>,
    #[serde(rename = "Ix_slugft2")]
    pub ix_slugft2: Option<f64>,
    #[serde(rename = "Iy_slugft2")]
    pub iy_slugft2: Option<f64>,
    #[serde(rename = "Iz_slugft2")]
    pub iz_slugft2: Option<f64>,
    #[serde(rename = "Ixz_slugft2")]
    pub ixz_slugft2: Option<f64>,
}

impl MassGeometry {
    /// Each field from `self` when set, else from `other`.
    pub fn or(&self, other: &MassGeometry) -> MassGeometry {
        MassGeometry {
            s_ft2: self.s_ft2.or(other.s_ft2),
            b_ft: self.b_ft.or(other.b_ft),
            cbar_ft: self.cbar_ft.or(other.cbar_ft),
            weight_lb: self.weight_lb.or(other.weight_lb),
            g_fps2: self.g_fps2.or(other.g_fps2),
            ix_slugft2: self.ix_slugft2.or(other.ix_slugft2),
            iy_slugft2: self.iy_slugft2.or(other.iy_slugft2),
            iz_slugft2: self.iz_slugft2.or(other.iz_slugft2),
            ixz_slugft2: self.ixz_slugft2.or(other.ixz_slugft2),
        }
    }
}

/// What a model file says about itself, for the reduced aircraft's name,
/// source and notes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelInfo {
    /// e.g. "F-16 (DAVE-ML)".
    pub name: String,
    /// "DAVE-ML file `F16_aero.dml`, rev 400 ...".
    pub source: String,
    /// Geometry and mass the file gives.
    pub known: MassGeometry,
    /// What the reader assumed, mapped, converted or checked (e.g. the
    /// check-case summary), in words.
    pub notes: Vec<String>,
    /// Warnings the user must see (e.g. check cases not reproduced).
    pub warnings: Vec<String>,
}

/// What every importer provides to the shared reduction.
pub trait AeroModel {
    /// The six body-axis coefficients at one state.
    fn coeffs(&self, state: &AeroState) -> Result<BodyCoeffs>;
    /// The model's own alpha breakpoints (radians, ascending, may be empty),
    /// which the reduction's alpha grid keeps.
    fn alpha_breakpoints_rad(&self) -> Vec<f64>;
    /// Name, source, known geometry and mass, notes. Default: nothing known.
    fn info(&self) -> ModelInfo {
        ModelInfo::default()
    }
}
