//! jumpcalc: pseudosteady-state (PSS) prediction of roll-coupling jumps,
//! after Young, Schy & Johnson (1978), "Prediction of Jump Phenomena in
//! Aircraft Maneuvers, Including Nonlinear Aerodynamic Effects".
//!
//! The crate is a pure numerical core (no I/O, clocks, threads or wasm):
//! text and structs in, structs out. The only module that names
//! wasm-bindgen is `wasm`, compiled for `wasm32` only.

pub mod aeromodel;
pub mod aircraft;
pub mod api;
pub mod atmosphere;
pub mod branch;
pub mod cases;
pub mod cycles;
pub mod daveml;
pub mod envelope;
pub mod error;
pub mod import;
pub mod jsbsim;
pub mod linalg;
pub mod model;
pub mod plot;
pub mod presets;
pub mod pss;
pub mod range;
pub mod report;
pub mod sim;
mod sort;
pub mod tape;
#[cfg(test)]
mod testutil;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
pub mod workspace;

pub use aircraft::{parse_aircraft, Aircraft};
pub use error::{Error, Result};
