//! The control-schedule parser of
//! `jumpcalc::sim` (`Schedule::parse`, text like `0:da=18;5:da=0..30@20`) on
//! arbitrary bytes (UTF-8-lossy). A schedule that parses is evaluated at its
//! breakpoints and in between. Only a panic is a finding.
//!
//! The body lives in `bodies/schedule.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/schedule.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
