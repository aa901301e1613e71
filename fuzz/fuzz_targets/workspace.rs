//! The saved-workspace and permalink parsers
//! (`Workspace::from_json`, `Workspace::from_query`) on the same arbitrary
//! bytes (UTF-8-lossy). A workspace that loads must round-trip exactly
//! through `to_json`, through `serde_json::to_value` + `from_value` (what the
//! page binding does) and, unless its aircraft is inline, through `to_query`.
//! An `Err` from a parser is fine; a panic or a failed round trip is a finding.
//!
//! The body lives in `bodies/workspace.rs`, shared with the stable smoke test
//! `tests/fuzz_smoke.rs` of the main crate.
#![no_main]

#[path = "bodies/workspace.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
