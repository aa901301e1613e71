//! The DAVE-ML reader, evaluator, self-check and reduction on arbitrary
//! bytes. The body lives in `bodies/daveml.rs`, shared with the stable smoke
//! test `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/daveml.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
