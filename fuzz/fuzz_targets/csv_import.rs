//! The coefficient-table CSV import
//! (`parse_coefficient_csv`) on arbitrary bytes (UTF-8-lossy) with the fixed,
//! valid metadata of the paper-fighter test fixture. Only a panic is a finding.
//!
//! The body lives in `bodies/csv_import.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/csv_import.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
