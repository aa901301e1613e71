//! Body of the `workspace` target: the saved-workspace and permalink parsers
//! (`Workspace::from_json`, `Workspace::from_query`) on the same arbitrary
//! bytes (UTF-8-lossy). A workspace that loads must round-trip exactly
//! through `to_json`, through `serde_json::to_value` + `from_value` (what the
//! page binding does) and, unless its aircraft is inline, through `to_query`.
//! An `Err` from a parser is fine; a panic or a failed round trip is a finding.

use jumpcalc::workspace::{AircraftRef, Workspace};

pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(w) = Workspace::from_json(&text) {
        round_trips(&w);
    }
    if let Ok(w) = Workspace::from_query(&text) {
        round_trips(&w);
    }
}

fn round_trips(w: &Workspace) {
    let json = w.to_json();
    match Workspace::from_json(&json) {
        Ok(back) => assert_eq!(&back, w, "JSON round trip changed the workspace:\n{json}"),
        Err(e) => panic!("to_json output does not load: {e}\n{json}"),
    }
    let value = serde_json::to_value(w).expect("a workspace serializes");
    match Workspace::from_value(value) {
        Ok(back) => assert_eq!(&back, w, "from_value(to_value) changed the workspace"),
        Err(e) => panic!("to_value output does not load: {e}"),
    }
    match w.to_query() {
        Ok(q) => match Workspace::from_query(&q) {
            Ok(back) => assert_eq!(&back, w, "query round trip changed the workspace: {q}"),
            Err(e) => panic!("to_query output does not load: {e}\n{q}"),
        },
        Err(e) => assert!(
            matches!(w.aircraft, AircraftRef::Inline { .. }),
            "to_query failed without an inline aircraft: {e}"
        ),
    }
}
