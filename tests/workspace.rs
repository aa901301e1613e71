//! Saved workspaces and permalinks (`jumpcalc::workspace`): the fixtures in
//! tests/fixtures/workspace (good files, a table of bad ones), hostile query
//! strings, and exact round trips of random valid workspaces.

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

use jumpcalc::api::{EnvelopeRequest, SimulateRequest, SweepRequest};
use jumpcalc::branch::Swept;
use jumpcalc::envelope::{ControlPair, Range};
use jumpcalc::model::Gravity;
use jumpcalc::workspace::{
    defaults, AircraftRef, Panel, Workspace, MAX_INLINE_BYTES, MAX_JSON_BYTES, MAX_QUERY_BYTES,
};
use proptest::prelude::*;

const DIR: &str = "tests/fixtures/workspace";

fn read(rel: &str) -> String {
    let p = Path::new(DIR).join(rel);
    fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn err(r: jumpcalc::Result<Workspace>) -> (&'static str, String) {
    match r {
        Ok(w) => panic!("accepted: {w:?}"),
        Err(e) => (e.kind(), e.to_string()),
    }
}

#[test]
fn default_file_is_the_default_and_written_byte_for_byte() {
    let text = read("good/default.json");
    let w = Workspace::from_json(&text).unwrap();
    assert_eq!(w, Workspace::default());
    assert_eq!(format!("{}\n", w.to_json()), text);
    assert_eq!(Workspace::from_json(&read("good/minimal.json")).unwrap(), w);
}

#[test]
fn good_files_load() {
    let every = Workspace::from_json(&read("good/everything.json")).unwrap();
    assert_eq!(every.aircraft, AircraftRef::Preset { name: "f16".into() });
    assert_eq!(every.sweep.swept, Some(Swept::Elevator));
    assert_eq!(every.sweep.gravity, Some(Gravity::None));
    assert_eq!(every.sweep.alpha_range_deg, Some((-20.0, 45.0)));
    assert!(every.sweep.cycles);
    assert_eq!(every.sim.schedule.as_deref(), Some("0:da=18;5:da=24"));
    assert_eq!(every.envelope.pair, Some(ControlPair::DaDr));
    assert_eq!(every.envelope.c2, Some(Range::new(-10.0, 10.0, 1.0)));
    assert_eq!(every.envelope.de_deg, Some(-2.0));
    // written back byte for byte
    assert_eq!(
        format!("{}\n", every.to_json()),
        read("good/everything.json")
    );
    assert_eq!(every.view.panel, Panel::Envelope);
    // The committed permalink of the same state.
    let q = read("good/everything.query");
    assert_eq!(Workspace::from_query(q.trim_end()).unwrap(), every);
    assert_eq!(every.to_query().unwrap(), q.trim_end());

    // A byte-order mark and only some fields.
    let p = Workspace::from_json(&read("good/partial.json")).unwrap();
    let mut want = Workspace::default();
    want.sweep.de_deg = Some(-2.8);
    want.sweep.to_deg = Some(20.0);
    want.view.embed = true;
    assert_eq!(p, want);

    // An inline aircraft: the file text comes back exactly; no permalink.
    let inl = Workspace::from_json(&read("good/inline.json")).unwrap();
    match &inl.aircraft {
        AircraftRef::Inline { text, file_name } => {
            assert_eq!(
                Some(text.as_str()),
                jumpcalc::presets::preset("paper-fighter")
            );
            assert_eq!(file_name, "paper fighter (copy).json");
        }
        other => panic!("{other:?}"),
    }
    let e = inl.to_query().unwrap_err();
    assert_eq!(e.kind(), "InvalidOption");
    assert!(e.to_string().contains("packed"), "{e}");

    // A packed aircraft in a `?`-prefixed query with %-escapes and `+`.
    let pk = Workspace::from_query(read("good/packed.query").trim_end()).unwrap();
    assert_eq!(
        pk.aircraft,
        AircraftRef::Packed {
            data: "q1YqSi0uSk1RslIqTi0uzszPUy8oyi9Q0lFKSU1LLM1RMjIwMqoFAA".into(),
            file_name: "my plane.json".into()
        }
    );
    assert_eq!(pk.view.panel, Panel::History);
    assert_eq!(pk.sim.schedule.as_deref(), Some("0:da=18;5:da=24"));
    assert_eq!(pk.sim.t_end_s, Some(30.0));
    assert_eq!(Workspace::from_query(&pk.to_query().unwrap()).unwrap(), pk);
}

/// A CSV-imported aircraft keeps its table and metadata; its metadata is
/// validated like the import form's; no permalink without packing.
#[test]
fn csv_aircraft_round_trips_and_its_metadata_is_checked() {
    let w = Workspace::from_json(&read("good/csv.json")).unwrap();
    let AircraftRef::Csv {
        text,
        meta,
        file_name,
    } = &w.aircraft
    else {
        panic!("{:?}", w.aircraft)
    };
    assert!(text.starts_with("alpha_deg,"));
    assert_eq!(meta["S_ft2"], 530.0);
    assert_eq!(file_name, "coefficients.csv");
    assert_eq!(w.view.panel, Panel::Sensitivity);
    assert_eq!(Workspace::from_json(&w.to_json()).unwrap(), w);
    assert_eq!(w.to_query().unwrap_err().kind(), "InvalidOption");
}

/// Every file in bad/: (file stem, error kind, fragment of the message).
const BAD: &[(&str, &str, &str)] = &[
    (
        "compare_unknown_parameter",
        "InvalidValue",
        "compare.parameter",
    ),
    ("csv_meta_unknown_field", "UnknownField", "Ix"),
    ("csv_missing_meta", "MissingField", "aircraft.meta"),
    ("empty", "SyntaxError", "the workspace file is empty"),
    ("truncated", "SyntaxError", "EOF while parsing"),
    (
        "not_an_object",
        "InvalidValue",
        "`(top level)`: expected an object, found an array",
    ),
    ("no_format", "MissingField", "missing field `format`"),
    (
        "wrong_format",
        "InvalidValue",
        "`format`: expected \"jumpcalc-workspace\", found the string \"jumpcalc-aircraft/1\"",
    ),
    (
        "newer_version",
        "InvalidValue",
        "`version` = 3: this build reads versions 1 to 2; the file is newer",
    ),
    ("unknown_section", "UnknownField", "unknown field `plots`"),
    (
        "unknown_sweep_field",
        "UnknownField",
        "unknown field `sweep.de` (expected one of: swept, de_deg",
    ),
    ("duplicate_key", "SyntaxError", "duplicate field `de_deg`"),
    (
        "unknown_preset",
        "InvalidValue",
        "`aircraft.name`: unknown preset `f-22` (known: paper-fighter, f16, f104-jsbsim, x15-jsbsim)",
    ),
    (
        "source_missing_kind",
        "MissingField",
        "missing field `aircraft.kind`",
    ),
    (
        "source_bad_kind",
        "InvalidValue",
        "`aircraft.kind`: `url` is not one of: preset, inline, csv, packed",
    ),
    (
        "inline_missing_text",
        "MissingField",
        "missing field `aircraft.text`",
    ),
    (
        "inline_field_on_preset",
        "UnknownField",
        "unknown field `aircraft.text` (expected one of: kind, name)",
    ),
    (
        "file_name_too_long",
        "InvalidValue",
        "`aircraft.file_name`: must have 1 to 255 characters, has 305",
    ),
    (
        "file_name_control_char",
        "InvalidValue",
        "`aircraft.file_name`: `a\0.json` contains a control character",
    ),
    (
        "packed_not_base64url",
        "InvalidValue",
        "`aircraft.data`: not base64url (A-Z a-z 0-9 - _, no padding) at character 4",
    ),
    (
        "step_zero",
        "InvalidValue",
        "`sweep.step_deg` = 0: must be positive and finite",
    ),
    (
        "reversed_range",
        "InvalidValue",
        "`sweep.to_deg` = 0: must be greater than from_deg (30)",
    ),
    (
        "too_many_steps",
        "InvalidValue",
        "`sweep.step_deg` = 0.001: gives 180000 steps over -90..90 deg; the limit is 2000",
    ),
    (
        "number_out_of_range",
        "SyntaxError",
        "number out of range (a number too large for a 64-bit float)",
    ),
    (
        "nan",
        "SyntaxError",
        "line 1, column 68: expected value: JSON has no NaN or Infinity",
    ),
    (
        "angle_too_large",
        "InvalidValue",
        "`sweep.de_deg` = 1000000000000000000000",
    ),
    (
        "alpha_reversed",
        "InvalidValue",
        "`sweep.alpha_range_deg[1]` = -30: must be greater than sweep.alpha_range_deg[0] (60)",
    ),
    (
        "v1_alpha_reversed",
        "InvalidValue",
        "`sweep.alpha_range_deg[1]` = -30: must be greater than sweep.alpha_range_deg[0] (60)",
    ),
    (
        "string_for_number",
        "InvalidValue",
        "`sweep.de_deg`: invalid type: string \"4\", expected f64",
    ),
    (
        "null_for_bool",
        "InvalidValue",
        "`sweep.qr_term`: is null; leave the field out for its default",
    ),
    (
        "bad_swept",
        "InvalidValue",
        "`sweep.swept`: unknown variant `throttle`, expected one of `aileron`, `elevator`, `rudder`",
    ),
    (
        "bad_gravity",
        "InvalidValue",
        "`sim.gravity`: unknown variant `lunar`, expected one of `varying`, `constant`, `none`",
    ),
    (
        "v1_bad_gravity",
        "InvalidValue",
        "`sim.gravity`: unknown variant `lunar`",
    ),
    (
        "bad_schedule",
        "InvalidValue",
        "`sim.schedule`: `0:dq=1`: schedule syntax error: entry 1 `0:dq=1`: unknown control `dq`",
    ),
    (
        "schedule_time_goes_back",
        "InvalidValue",
        "`sim.schedule`: `5:da=1;2:da=3`: `--schedule: schedule entry 2",
    ),
    (
        "t_end_zero",
        "InvalidValue",
        "`sim.t_end_s` = 0: must be positive and finite",
    ),
    ("t_end_too_long", "InvalidValue", "`sim.t_end_s` = 1000000"),
    (
        "envelope_too_many_cells",
        "InvalidValue",
        "`envelope.c2`: 361 x 361 = 130321 grid cells; the limit is 40000 with grid_counts",
    ),
    (
        "envelope_range_unknown_field",
        "UnknownField",
        "unknown field `envelope.c1.from` (expected one of: from_deg, to_deg, step_deg)",
    ),
    (
        "bad_pair",
        "InvalidValue",
        "`envelope.pair`: unknown variant `da-de`, expected one of `da_de`, `da_dr`, `de_dr`",
    ),
    (
        "bad_panel",
        "InvalidValue",
        "`view.panel`: unknown variant `3d`, expected one of `aircraft`, `branch`, `history`",
    ),
    (
        "section_not_object",
        "InvalidValue",
        "`view`: expected an object, found the string \"branch\"",
    ),
];

#[test]
fn every_bad_file_fails_as_the_table_says() {
    let on_disk: BTreeSet<String> = fs::read_dir(Path::new(DIR).join("bad"))
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            p.file_stem().unwrap().to_string_lossy().into_owned()
        })
        .collect();
    let in_table: BTreeSet<String> = BAD.iter().map(|b| b.0.to_string()).collect();
    assert_eq!(on_disk, in_table, "bad/ and the table disagree");
    let mut failures = Vec::new();
    for (name, kind, fragment) in BAD {
        let text = read(&format!("bad/{name}.json"));
        match Workspace::from_json(&text) {
            Ok(_) => failures.push(format!("{name}: accepted")),
            Err(e) => {
                let m = e.to_string();
                if e.kind() != *kind || !m.contains(fragment) {
                    failures.push(format!("{name}: {} {m}", e.kind()));
                }
            }
        }
        // The same object handed over by the page fails the same way.
        if let Ok(serde_json::Value::Object(mut m)) = serde_json::from_str(&text) {
            m.remove("format");
            m.remove("version");
            if let Ok(w) = Workspace::from_value(serde_json::Value::Object(m)) {
                if !matches!(
                    *name,
                    "no_format" | "newer_version" | "wrong_format" | "duplicate_key"
                ) {
                    failures.push(format!("{name}: from_value accepted {w:?}"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn size_limits() {
    let big = " ".repeat(MAX_JSON_BYTES + 1);
    let (k, m) = err(Workspace::from_json(&big));
    assert_eq!(k, "LimitExceeded", "{m}");

    let inline = |n: usize| {
        format!(
            r#"{{"format": "jumpcalc-workspace", "version": 2, "aircraft": {{"kind": "inline", "text": "{}"}}}}"#,
            "x".repeat(n)
        )
    };
    let w = Workspace::from_json(&inline(MAX_INLINE_BYTES)).unwrap();
    assert!(
        matches!(&w.aircraft, AircraftRef::Inline { file_name, .. } if file_name == "aircraft.json")
    );
    let (k, m) = err(Workspace::from_json(&inline(MAX_INLINE_BYTES + 1)));
    assert_eq!(k, "InvalidValue");
    assert!(m.contains("aircraft.text") && m.contains("5242881"), "{m}");

    // Deep nesting stops at serde_json's recursion limit, not the stack.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    let (k, m) = err(Workspace::from_json(&deep));
    assert!(k == "SyntaxError" && m.contains("recursion limit"), "{m}");

    let (k, _) = err(Workspace::from_query(&format!(
        "ss={}",
        "x".repeat(MAX_QUERY_BYTES)
    )));
    assert_eq!(k, "LimitExceeded");
    let packed = |n: usize| format!("acz={}", "A".repeat(n));
    assert!(Workspace::from_query(&packed(64 * 1024)).is_ok());
    let (_, m) = err(Workspace::from_query(&packed(64 * 1024 + 4)));
    assert!(
        m.contains("acz (aircraft.data)") && m.contains("65540"),
        "{m}"
    );
}

/// Hostile permalinks: (query, error kind, fragment of the message).
const HOSTILE: &[(&str, &str, &str)] = &[
    (
        "de=1e400",
        "InvalidValue",
        "`de (sweep.de_deg)` = inf: must be finite",
    ),
    ("de=-inf", "InvalidValue", "`de (sweep.de_deg)` = -inf"),
    ("de=NaN", "InvalidValue", "`de (sweep.de_deg)` = NaN"),
    ("de=91", "InvalidValue", "within +-90 deg"),
    ("de=4x", "InvalidValue", "`de`: `4x` is not a number"),
    ("de=", "InvalidValue", "`de`: `` is not a number"),
    ("de=0x10", "InvalidValue", "`0x10` is not a number"),
    (
        "de=%",
        "SyntaxError",
        "column 4: `%` must be followed by two hex digits, found `%`",
    ),
    (
        "?qr=1&de=%4",
        "SyntaxError",
        "column 10: `%` must be followed by two hex digits, found `%4`",
    ),
    ("de=%zz", "SyntaxError", "found `%zz`"),
    ("acn=%C3%28", "SyntaxError", "does not decode to UTF-8"),
    ("%ZZ=1", "SyntaxError", "column 1"),
    ("de", "SyntaxError", "`de`: expected KEY=VALUE"),
    ("de=4&de=4", "InvalidValue", "`de`: given more than once"),
    (
        "sw=rudder&qr=1&sw=elevator",
        "InvalidValue",
        "`sw`: given more than once",
    ),
    (
        "zoom=2",
        "UnknownField",
        "unknown field `zoom` (expected one of: ac, acz",
    ),
    ("de=4&DE=4", "UnknownField", "unknown field `DE`"),
    (
        "ac=f-22",
        "InvalidValue",
        "`ac (aircraft.name)`: unknown preset `f-22`",
    ),
    ("ac=", "InvalidValue", "unknown preset ``"),
    ("ac=f16&acz=AAAA", "InvalidOption", "not both"),
    ("acn=x.json", "InvalidOption", "needs a packed aircraft"),
    (
        "acz=AAAAA",
        "InvalidValue",
        "5 characters is not a base64url length",
    ),
    ("acz=AA%2BA", "InvalidValue", "not base64url"),
    (
        "acz=AAAA&acn=",
        "InvalidValue",
        "must have 1 to 255 characters, has 0",
    ),
    (
        "acz=AAAA&acn=a%0Ab",
        "InvalidValue",
        "contains a control character",
    ),
    (
        "sr=0:30:0",
        "InvalidValue",
        "`sr (sweep.step_deg)` = 0: must be positive",
    ),
    ("sr=0:30:-1", "InvalidValue", "`sr (sweep.step_deg)` = -1"),
    (
        "sr=30:0:0.5",
        "InvalidValue",
        "`sr (sweep.to_deg)` = 0: must be greater than from_deg (30)",
    ),
    (
        "sr=0:0:1",
        "InvalidValue",
        "must be greater than from_deg (0)",
    ),
    (
        "sr=0:30",
        "InvalidValue",
        "`sr`: `0:30` is not FROM:TO:STEP",
    ),
    (
        "sr=0:30:1:2",
        "InvalidValue",
        "`0:30:1:2` is not FROM:TO:STEP",
    ),
    ("sr=0:30:1e-300", "InvalidValue", "steps"),
    ("sr=-90:90:0.05", "InvalidValue", "gives 3600 steps"),
    (
        "al=60:-30",
        "InvalidValue",
        "`al (sweep.alpha_range_deg[1])` = -30",
    ),
    ("al=-30:60:1", "InvalidValue", "is not MIN:MAX"),
    (
        "ss=0:dq%3D1",
        "InvalidValue",
        "`ss (sim.schedule)`: `0:dq=1`: schedule syntax error",
    ),
    ("ss=0:da%3D95", "InvalidValue", "within +-90 deg"),
    ("st=0", "InvalidValue", "`st (sim.t_end_s)` = 0"),
    (
        "st=1e9",
        "InvalidValue",
        "must be finite and within 0..1000",
    ),
    ("qr=yes", "InvalidValue", "`qr`: `yes` is not 0 or 1"),
    ("embed=2", "InvalidValue", "`embed`: `2` is not 0 or 1"),
    (
        "sw=throttle",
        "InvalidValue",
        "`sw`: `throttle` is not one of: aileron, elevator, rudder",
    ),
    ("g=lunar", "InvalidValue", "`g`: `lunar` is not one of"),
    (
        "ep=da-de",
        "InvalidValue",
        "`ep`: `da-de` is not one of: da_de, da_dr, de_dr",
    ),
    ("v=3d", "InvalidValue", "`v`: `3d` is not one of"),
    (
        "e1=-90:90:0.01",
        "InvalidValue",
        "`e1 (envelope.c1.step_deg)` = 0.01: gives more than 2000 values",
    ),
    (
        "e1=-90:90:0.1&e2=-90:90:0.1",
        "InvalidValue",
        "`e2 (envelope.c2)`: 1801 x 1801 = 3243601 grid cells",
    ),
    (
        "e1=-90:90:0.25&e2=-90:90:0.25&egc=0",
        "InvalidValue",
        "721 x 721 = 519841 grid cells; the limit is 250000",
    ),
    ("ef=-1e-400x", "InvalidValue", "is not a number"),
];

#[test]
fn hostile_queries_fail_as_the_table_says() {
    let mut failures = Vec::new();
    for (q, kind, fragment) in HOSTILE {
        match Workspace::from_query(q) {
            Ok(w) => failures.push(format!("{q}: accepted {w:?}")),
            Err(e) => {
                let m = e.to_string();
                if e.kind() != *kind || !m.contains(fragment) {
                    failures.push(format!("{q}: {} {m}", e.kind()));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn hostile_queries_that_are_fine() {
    // Empty pairs, case of %-escapes, a `+` for a space, 1e-300 (a finite
    // number within bounds), -0.
    let w = Workspace::from_query("&&de=1e-300&&sr=-0:30:0.5&ss=0%3ada%3d18,dr%3D2&").unwrap();
    assert_eq!(w.sweep.de_deg, Some(1e-300));
    assert_eq!(w.sweep.from_deg, Some(0.0));
    assert_eq!(w.sim.schedule.as_deref(), Some("0:da=18,dr=2"));
    // 1 MB of garbage in one value is refused before it is decoded.
    let huge = format!("de={}", "%".repeat(1 << 20));
    assert_eq!(err(Workspace::from_query(&huge)).0, "LimitExceeded");
    // A long number is refused without echoing it.
    let long = format!("de={}", "1".repeat(5000));
    let (k, m) = err(Workspace::from_query(&long));
    assert_eq!(k, "InvalidValue");
    assert!(m.len() < 200 && m.contains("longer than 64"), "{m}");
    // Multi-byte UTF-8 in a file name, in both encodings.
    let w = Workspace::from_query("acz=AAAA&acn=%C3%A9t%C3%A9.json").unwrap();
    let q = w.to_query().unwrap();
    assert_eq!(q, "acz=AAAA&acn=%C3%A9t%C3%A9.json");
    let w2 = Workspace::from_query("acz=AAAA&acn=été.json").unwrap();
    assert_eq!(w2, w);
}

/// A value other than the default for every query key: each alone reads to a
/// workspace other than the default and writes back to the same text.
const EVERY_KEY: &[(&str, &str)] = &[
    ("ac", "ac=f16"),
    ("acz", "acz=AAAA"),
    ("acn", "acz=AAAA&acn=b.json"),
    ("sw", "sw=elevator"),
    ("de", "de=-2.8"),
    ("da", "da=1.5"),
    ("dr", "dr=-1"),
    ("sr", "sr=-12:6:0.25"),
    ("qr", "qr=1"),
    ("g", "g=constant"),
    ("al", "al=-10:40"),
    ("cy", "cy=1"),
    ("sde", "sde=-10.8"),
    ("ss", "ss=0:da%3D18%3B5:da%3D24"),
    ("st", "st=12"),
    ("sqr", "sqr=1"),
    ("sg", "sg=none"),
    ("ep", "ep=de_dr"),
    ("e1", "e1=-5:5:0.5"),
    ("e2", "e2=0:10:2"),
    ("ef", "ef=2"),
    ("egc", "egc=0"),
    ("eqr", "eqr=1"),
    ("eg", "eg=varying"),
    ("ck", "ck=preset"),
    ("cp", "cp=roll.beta"),
    ("cf", "cf=0.8"),
    ("cb", "cb=f16"),
    ("v", "v=envelope"),
    ("embed", "embed=1"),
];

#[test]
fn every_query_key_round_trips() {
    let keys: Vec<&str> = jumpcalc::workspace::query_keys().collect();
    let listed: Vec<&str> = EVERY_KEY.iter().map(|k| k.0).collect();
    assert_eq!(keys, listed, "the key table and this list disagree");
    let d = Workspace::default();
    for (k, q) in EVERY_KEY {
        let w = Workspace::from_query(q).unwrap_or_else(|e| panic!("{q}: {e}"));
        assert_ne!(w, d, "{k}: {q} gave the default");
        assert_eq!(w.to_query().unwrap(), *q, "{k}");
        assert_eq!(Workspace::from_query(&w.to_query().unwrap()).unwrap(), w);
    }
    // The example of docs/workspace.md.
    let w = Workspace::from_query("?ac=f16&de=-2&sr=-12:6:0.25&v=envelope").unwrap();
    assert_eq!(w.aircraft, AircraftRef::Preset { name: "f16".into() });
    assert_eq!(
        (
            w.sweep.de_deg,
            w.sweep.from_deg,
            w.sweep.to_deg,
            w.sweep.step_deg
        ),
        (Some(-2.0), Some(-12.0), Some(6.0), Some(0.25))
    );
    assert_eq!(w.view.panel, Panel::Envelope);
    assert_eq!(
        w.to_query().unwrap(),
        "ac=f16&de=-2&sr=-12:6:0.25&v=envelope"
    );
}

// ---------------------------------------------------------------- round trips

/// Any finite value in [lo, hi], including awkward ones (-0, many digits, tiny).
fn within(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        lo..=hi,
        (-2000i32..=2000).prop_map(move |k| (k as f64 * 0.5).clamp(lo, hi)),
        Just(if lo <= 0.0 && hi >= 0.0 { -0.0 } else { lo }),
        Just(lo),
        Just(hi),
    ]
}

/// (from, to, step) with from < to and at most `max_steps` steps.
fn range(max_steps: f64) -> impl Strategy<Value = (f64, f64, f64)> {
    (within(-90.0, 89.0), 0.001f64..1.0, 0.0f64..1.0).prop_map(move |(a, t, s)| {
        let b = (a + t * (90.0 - a)).max(a + 0.5).min(90.0);
        let n = 1.0 + s * (max_steps - 1.0);
        (a, b, ((b - a) / n) * 1.000001)
    })
}

/// A gravity override, or none (the aircraft file's).
fn gravity() -> impl Strategy<Value = Option<Gravity>> {
    prop_oneof![
        Just(None),
        Just(Some(Gravity::Varying)),
        Just(Some(Gravity::Constant)),
        Just(Some(Gravity::None)),
    ]
}

fn aircraft() -> impl Strategy<Value = AircraftRef> {
    let name = "[ -~]{1,40}|[a-zé ]{1,20}\\.json";
    prop_oneof![
        Just(AircraftRef::Preset {
            name: "paper-fighter".into()
        }),
        Just(AircraftRef::Preset { name: "f16".into() }),
        ("[A-Za-z0-9_-]{0,100}", name).prop_filter_map("base64url length", |(d, f)| {
            let d = format!("AAAA{d}");
            (d.len() % 4 != 1).then_some(AircraftRef::Packed {
                data: d,
                file_name: f,
            })
        }),
        ("(?s).{1,200}", name).prop_map(|(t, f)| AircraftRef::Inline {
            text: t,
            file_name: f
        }),
    ]
}

fn schedule() -> impl Strategy<Value = String> {
    prop_oneof![
        Just(String::new()),
        Just("1:da=25".to_string()),
        (
            0.0f64..100.0,
            -90.0f64..90.0,
            0.001f64..50.0,
            -90.0f64..90.0
        )
            .prop_map(|(t, a, d, b)| format!(
                "0:da={a};{t}:da={a}..{b}@{d}, dr = {b} ; {t}:de={a}"
            )),
    ]
}

fn workspace() -> impl Strategy<Value = Workspace> {
    let sweep = (
        prop_oneof![
            Just(Swept::Aileron),
            Just(Swept::Elevator),
            Just(Swept::Rudder)
        ],
        (
            within(-90.0, 90.0),
            within(-90.0, 90.0),
            within(-90.0, 90.0),
        ),
        range(2000.0),
        any::<bool>(),
        gravity(),
        proptest::option::of((within(-90.0, 89.0), 0.001f64..1.0)),
    )
        .prop_map(
            |(swept, (de, da, dr), (a, b, h), qr, g, alpha)| SweepRequest {
                swept: Some(swept),
                de_deg: Some(de),
                da_deg: Some(da),
                dr_deg: Some(dr),
                from_deg: Some(a),
                to_deg: Some(b),
                step_deg: Some(h),
                qr_term: Some(qr),
                gravity: g,
                alpha_range_deg: alpha
                    .map(|(lo, t)| (lo, (lo + t * (90.0 - lo)).max(lo + 1e-9).min(90.0))),
                cycles: qr ^ (g == Some(Gravity::Varying)),
                ..Default::default()
            },
        );
    let sim = (
        within(-90.0, 90.0),
        schedule(),
        prop_oneof![0.001f64..=1000.0, Just(1000.0), Just(20.0)],
        any::<bool>(),
        gravity(),
    )
        .prop_map(|(de, s, t, qr, g)| SimulateRequest {
            de_deg: Some(de),
            schedule: Some(s),
            t_end_s: Some(t),
            qr_term: Some(qr),
            gravity: g,
            ..Default::default()
        });
    let env = (
        prop_oneof![
            Just(ControlPair::DaDe),
            Just(ControlPair::DaDr),
            Just(ControlPair::DeDr)
        ],
        range(190.0),
        range(190.0),
        proptest::option::of(within(-90.0, 90.0)),
        any::<bool>(),
        any::<bool>(),
        gravity(),
    )
        .prop_map(|(pair, (a1, b1, h1), (a2, b2, h2), f, gc, qr, g)| {
            let mut r = EnvelopeRequest {
                pair: Some(pair),
                c1: Some(Range::new(a1, b1, h1)),
                c2: Some(Range::new(a2, b2, h2)),
                grid_counts: Some(gc),
                qr_term: Some(qr),
                gravity: g,
                ..Default::default()
            };
            // the third control, the one the pair does not sweep
            match pair {
                ControlPair::DaDe => r.dr_deg = f,
                ControlPair::DaDr => r.de_deg = f,
                ControlPair::DeDr => r.da_deg = f,
            }
            r
        });
    let view = (
        prop_oneof![
            Just(Panel::Aircraft),
            Just(Panel::Branch),
            Just(Panel::History),
            Just(Panel::Envelope),
            Just(Panel::Derivatives),
            Just(Panel::Cases),
            Just(Panel::Sensitivity),
            Just(Panel::Compare)
        ],
        any::<bool>(),
    )
        .prop_map(|(panel, embed)| jumpcalc::workspace::ViewSettings { panel, embed });
    let names = jumpcalc::envelope::parameter_names();
    let compare = (
        any::<bool>(),
        0..names.len(),
        within(-1000.0, 1000.0),
        prop_oneof![Just("paper-fighter"), Just("f16")],
    )
        .prop_map(
            move |(scaled, i, factor, preset)| jumpcalc::workspace::CompareSettings {
                kind: if scaled {
                    jumpcalc::workspace::CompareKind::Scaled
                } else {
                    jumpcalc::workspace::CompareKind::Preset
                },
                parameter: names[i].to_string(),
                factor,
                preset: preset.to_string(),
            },
        );
    (aircraft(), sweep, sim, env, compare, view).prop_map(
        |(aircraft, sweep, sim, envelope, compare, view)| Workspace {
            aircraft,
            sweep,
            sim,
            envelope,
            compare,
            view,
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn random_workspaces_round_trip_exactly(w in workspace()) {
        // Every generated workspace is valid (the strategy stays in bounds)...
        prop_assert!(w.validate().is_ok(), "{:?}", w.validate());
        // ...and comes back identical through every form.
        let json = w.to_json();
        prop_assert_eq!(&Workspace::from_json(&json).unwrap(), &w);
        let v = serde_json::to_value(&w).unwrap();
        prop_assert_eq!(&Workspace::from_value(v).unwrap(), &w);
        match w.to_query() {
            Ok(q) => {
                let back = Workspace::from_query(&q);
                prop_assert!(back.is_ok(), "{}: {:?}", q, back);
                prop_assert_eq!(&back.unwrap(), &w);
                // Safe to paste anywhere: no spaces, `#` or `+`, one `=` per pair.
                prop_assert!(!q.contains([' ', '#', '+']), "{}", q);
                prop_assert!(q.split('&').all(|kv| kv.matches('=').count() == 1), "{}", q);
            }
            Err(e) => prop_assert!(matches!(w.aircraft, AircraftRef::Inline { .. }), "{}", e),
        }
        // What the page hands to the solver is accepted there too.
        let ac = jumpcalc::aircraft::parse_aircraft(
            jumpcalc::presets::preset("paper-fighter").unwrap(),
        )
        .unwrap();
        let plan = w.sweep.resolve(&ac);
        prop_assert!(plan.is_ok(), "{:?}", plan);
        let map = w.envelope.resolve(&ac);
        prop_assert!(map.is_ok(), "{:?}", map);
    }

    #[test]
    fn only_changed_settings_go_into_the_query(de in -90.0f64..90.0) {
        let mut w = Workspace::default();
        w.sweep.de_deg = Some(de);
        let q = w.to_query().unwrap();
        if de == 4.0 {
            prop_assert_eq!(q, "");
        } else {
            prop_assert!(q.starts_with("de=") && !q.contains('&'), "{}", q);
        }
    }
}

/// A file written by the page of format version 1 (byte for byte `to_json()`
/// of that build, before the limit-cycles switch, every section present)
/// still loads, to the same state as the version 2 file with the switch off:
/// its alpha range is `alpha_range_deg`, its map's `fixed_deg` the pair's
/// third control, its `"file"` gravity absent.
#[test]
fn a_file_saved_by_the_earlier_page_still_loads() {
    let w = Workspace::from_json(&read("good/saved-v1.json")).unwrap();
    let mut want = Workspace::from_json(&read("good/everything.json")).unwrap();
    want.compare.kind = jumpcalc::workspace::CompareKind::Preset;
    want.compare.parameter = "roll.beta".into();
    want.compare.factor = 0.8;
    want.sweep.cycles = false;
    assert_eq!(w, want);
    assert_eq!(w.sweep.alpha_range_deg, Some((-20.0, 45.0)));
    assert_eq!(w.envelope.de_deg, Some(-2.0));
    // Written again, it is a version 2 file.
    assert!(w.to_json().contains("\"version\": 2"));
    // "file" gravity and a default fixed control of version 1 are absent in 2
    let v1 = r#"{"format": "jumpcalc-workspace", "version": 1,
        "sweep": {"gravity": "file"}, "envelope": {"pair": "de_dr", "fixed_deg": 3}}"#;
    let w = Workspace::from_json(v1).unwrap();
    assert_eq!(w.sweep.gravity, None);
    assert_eq!((w.envelope.da_deg, w.envelope.dr_deg), (Some(3.0), None));
}

/// The workspace's sections are the analysis requests of `jumpcalc::api`:
/// the page's defaults resolve on an aircraft to the solver's defaults, and a
/// bad value fails with the request's message under the section.
#[test]
fn sections_resolve_through_the_api_requests() {
    let ac =
        jumpcalc::aircraft::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap())
            .unwrap();
    let w = Workspace::from_json(&read("good/everything.json")).unwrap();
    let plan = w.sweep.resolve(&ac).unwrap();
    let (so, cycles) = plan.options;
    assert_eq!(
        (so.swept, so.from_deg, so.to_deg, so.step_deg),
        (Swept::Elevator, -12.0, 6.0, 0.25)
    );
    assert_eq!(so.pss.alpha_range_deg, (-20.0, 45.0));
    assert!(cycles.is_some(), "everything.json has the limit cycles on");
    assert_eq!(plan.model.gravity, Gravity::None);
    assert!(plan.model.qr_term);

    let e = w.envelope.resolve(&ac).unwrap();
    assert_eq!(e.options.pair, ControlPair::DaDr);
    assert_eq!(
        e.controls,
        jumpcalc::model::Controls::from_deg(-2.0, 0.0, 0.0)
    );
    assert_eq!(e.model.gravity, Gravity::Varying);
    assert!(w.sim.resolve(&ac).is_ok());

    // The defaults are the page's first analyses.
    assert_eq!(defaults::sweep().de_deg, Some(4.0));
    assert_eq!(defaults::sim().schedule.as_deref(), Some("1:da=25"));
    assert_eq!(defaults::envelope().c2, Some(Range::new(-12.0, 6.0, 1.0)));

    // One message for one check, whoever asks.
    let mut bad = Workspace::default();
    bad.sweep.de_deg = Some(100.0);
    let api_msg = SweepRequest {
        de_deg: Some(100.0),
        ..Default::default()
    }
    .validate()
    .unwrap_err()
    .to_string();
    let ws_msg = bad.validate().unwrap_err().to_string();
    assert_eq!(ws_msg, api_msg.replace("`de_deg`", "`sweep.de_deg`"));
}
