//! The PSS search (`jumpcalc::pss::find_all`)
//! on the paper-fighter preset, built once, with arbitrary finite controls
//! within +-90 deg, arbitrary model options and arbitrary PSS options that
//! pass `validate()`. Errors are fine; only a panic is a finding.
//!
//! The body lives in `bodies/pss_preset.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/pss_preset.rs"]
mod body;
#[path = "bodies/common.rs"]
mod common;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
