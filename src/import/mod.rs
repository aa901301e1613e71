//! Importers of third-party aerodynamic models (DAVE-ML, JSBSim) and their
//! reduction to the aircraft-file contract's form 1.
//!
//! Each reader turns its file into an [`AeroModel`]: a function from one
//! aerodynamic state to the six body-axis coefficients. The reduction to the
//! PSS model (central differences at beta = 0 on the model's own alpha
//! breakpoints, see `reduce`) is written once, here, for every reader.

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

/// What every importer provides to the shared reduction.
pub trait AeroModel {
    /// The six body-axis coefficients at one state.
    fn coeffs(&self, state: &AeroState) -> Result<BodyCoeffs>;
    /// The model's own alpha breakpoints (radians, ascending, may be empty),
    /// which the reduction's alpha grid keeps.
    fn alpha_breakpoints_rad(&self) -> Vec<f64>;
}
