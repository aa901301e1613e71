//! The PSS search
//! (`jumpcalc::pss::find_all`) on random constant-derivative models: every
//! derivative, J factor and g/V typical, scaled, uniform in +-50 or any finite
//! f64 within 1e4 (see `value`), with arbitrary finite controls, model options
//! and valid PSS options. Errors are fine; only a panic is a finding.
//!
//! The body lives in `bodies/pss_const_model.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/pss_const_model.rs"]
mod body;
#[path = "bodies/common.rs"]
mod common;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
