//! The aircraft JSON loader
//! (`jumpcalc::parse_aircraft`) on arbitrary bytes, read as UTF-8 with invalid
//! sequences replaced. Any `Err` is fine; only a panic is a finding. A file
//! that loads has its curves evaluated across and beyond its alpha range
//! (table look-up, PCHIP, extrapolation).
//!
//! The body lives in `bodies/aircraft_json.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/aircraft_json.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
