//! Unit tests of the workspace's private pieces (the public behaviour is
//! tested in `tests/workspace.rs`).

use serde::Serialize;
use serde_json::Value;

use super::json::keys;
use super::percent::fmt_num;
use super::query::{query_key_of, query_keys};
use super::settings::{Named, ENVELOPE, SIM, SWEEP};
use super::*;
use crate::api::{EnvelopeRequest, SimulateRequest, SweepRequest};
use crate::branch::Swept;
use crate::envelope::{ControlPair, Range};
use crate::model::Gravity;

fn kind(r: Result<Workspace>) -> (&'static str, String) {
    match r {
        Ok(w) => panic!("accepted: {w:?}"),
        Err(e) => (e.kind(), e.to_string()),
    }
}

#[test]
fn default_is_valid_and_round_trips() {
    let w = Workspace::default();
    w.validate().unwrap();
    assert_eq!(Workspace::from_json(&w.to_json()).unwrap(), w);
    assert_eq!(w.to_query().unwrap(), "");
    assert_eq!(Workspace::from_query("").unwrap(), w);
    assert_eq!(Workspace::from_query("?").unwrap(), w);
    let v = serde_json::to_value(&w).unwrap();
    assert_eq!(Workspace::from_value(v).unwrap(), w);
    // The page's object may leave the header out.
    assert_eq!(
        Workspace::from_value(serde_json::json!({"sweep": {"de_deg": 4}})).unwrap(),
        w
    );
}

#[test]
fn enum_names_match_serde() {
    fn check<T: Named + Serialize>() {
        for (n, v) in T::ALL {
            assert_eq!(serde_json::to_value(v).unwrap(), Value::from(*n));
        }
    }
    check::<Swept>();
    check::<ControlPair>();
    check::<Gravity>();
    check::<Panel>();
}

#[test]
fn every_path_has_a_query_key() {
    for (section, keys) in [
        ("sweep", SWEEP.fields),
        ("sim", SIM.fields),
        ("envelope", ENVELOPE.fields),
    ] {
        for k in keys {
            let p = format!("{section}.{k}");
            let q = query_key_of(&p).unwrap_or_else(|| panic!("{p}"));
            assert!(query_keys().any(|k| k == q), "{q}");
        }
    }
    assert_eq!(query_key_of("envelope.c1.step_deg"), Some("e1"));
    assert_eq!(query_key_of("envelope.de_deg"), Some("ef"));
    assert_eq!(query_key_of("sweep.alpha_range_deg[1]"), Some("al"));
    assert_eq!(query_key_of("sweep.alpha_range_deg"), Some("al"));
    assert_eq!(query_key_of("sweep.de_degx"), None);
}

#[test]
fn query_round_trip_and_encoding() {
    let mut w = Workspace {
        aircraft: AircraftRef::Packed {
            data: "q1Y-_w".into(),
            file_name: "my plane (v2).json".into(),
        },
        ..Default::default()
    };
    w.sweep.swept = Some(Swept::Rudder);
    w.sweep.de_deg = Some(-2.5);
    w.sweep.from_deg = Some(-10.0);
    w.sweep.to_deg = Some(1e-300);
    w.sweep.step_deg = Some(0.1);
    w.sweep.alpha_range_deg = Some((-5.5, 40.0));
    w.sweep.gravity = Some(Gravity::Constant);
    w.sim.schedule = Some("0:da=18;5:da=0..30@2".into());
    w.envelope.pair = Some(ControlPair::DeDr);
    w.envelope.c1 = Some(Range::new(-12.0, 6.0, 0.5));
    w.envelope.c2 = Some(Range::new(-10.0, 10.0, 1.0));
    w.envelope.da_deg = Some(-3.0); // the third control of de_dr
    w.view.embed = true;
    let q = w.to_query().unwrap();
    assert!(q.contains("sr=-10:1e-300:0.1"), "{q}");
    assert!(q.contains("al=-5.5:40&"), "{q}");
    assert!(q.contains("g=constant&"), "{q}");
    assert!(q.contains("ef=-3&"), "{q}");
    assert!(q.contains("ss=0:da%3D18%3B5:da%3D0..30@2"), "{q}");
    assert!(q.contains("acn=my%20plane%20%28v2%29.json"), "{q}");
    assert_eq!(Workspace::from_query(&q).unwrap(), w);
    assert_eq!(Workspace::from_query(&format!("?{q}")).unwrap(), w);
    // + is a space, %xx in either case
    let w2 = Workspace::from_query("acz=q1Y-_w&acn=my+plane+%28v2%29.json").unwrap();
    assert_eq!(w2.aircraft, w.aircraft);
}

#[test]
fn query_errors_name_the_key() {
    let (k, m) = kind(Workspace::from_query("de=4&zz=1"));
    assert_eq!(k, "UnknownField");
    assert!(m.contains("`zz`"), "{m}");
    let (k, m) = kind(Workspace::from_query("de=4&de=5"));
    assert_eq!(k, "InvalidValue");
    assert!(m.contains("`de`") && m.contains("more than once"), "{m}");
    let (k, m) = kind(Workspace::from_query("sr=0:30:0"));
    assert_eq!(k, "InvalidValue");
    assert!(
        m.contains("sr (sweep.step_deg)") && m.contains("= 0"),
        "{m}"
    );
    let (k, m) = kind(Workspace::from_query("de=%zz"));
    assert_eq!(k, "SyntaxError");
    assert!(m.contains("column 4"), "{m}");
    let (k, _) = kind(Workspace::from_query("de=%"));
    assert_eq!(k, "SyntaxError");
    let (k, m) = kind(Workspace::from_query("acn=%FF"));
    assert_eq!(k, "SyntaxError");
    assert!(m.contains("UTF-8"), "{m}");
    let (_, m) = kind(Workspace::from_query("de=NaN"));
    assert!(m.contains("de (sweep.de_deg)") && m.contains("NaN"), "{m}");
    let (_, m) = kind(Workspace::from_query("g=lunar"));
    assert!(m.contains("file, varying, constant, none"), "{m}");
    let (_, m) = kind(Workspace::from_query("al=10"));
    assert!(m.contains("MIN:MAX"), "{m}");
}

#[test]
fn query_gravity_file_and_the_third_control() {
    // `file` (links of version 1 pages too) is the absent override
    let w = Workspace::from_query("g=file&sg=none").unwrap();
    assert_eq!(w.sweep.gravity, None);
    assert_eq!(w.sim.gravity, Some(Gravity::None));
    // the third control goes where the pair puts it
    let w = Workspace::from_query("ep=da_dr&ef=-2").unwrap();
    assert_eq!((w.envelope.de_deg, w.envelope.dr_deg), (Some(-2.0), None));
    assert_eq!(w.to_query().unwrap(), "ep=da_dr&ef=-2");
    let w = Workspace::from_query("ef=1.5").unwrap();
    assert_eq!(w.envelope.dr_deg, Some(1.5));
}

#[test]
fn json_rejects_duplicates_unknown_fields_and_bad_headers() {
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2,"sweep":{"de_deg":4,"de_deg":5}}"#,
    ));
    assert_eq!(k, "SyntaxError");
    assert!(m.contains("duplicate field `de_deg`"), "{m}");
    // (version, sweep section, the unknown field): a typo, a request field
    // the page has no setting for (not kept), and each version's own names
    for (version, sweep, field) in [
        (2, r#"{"de":4}"#, "sweep.de"),
        (2, r#"{"alpha_step_deg":0.1}"#, "sweep.alpha_step_deg"),
        (2, r#"{"alpha_min_deg":0}"#, "sweep.alpha_min_deg"),
        (1, r#"{"alpha_range_deg":[0, 1]}"#, "sweep.alpha_range_deg"),
    ] {
        let text =
            format!(r#"{{"format":"jumpcalc-workspace","version":{version},"sweep":{sweep}}}"#);
        let (k, m) = kind(Workspace::from_json(&text));
        assert_eq!(k, "UnknownField", "{text}");
        assert!(m.contains(field), "{m}");
    }
    let (k, _) = kind(Workspace::from_json(r#"{"version":1}"#));
    assert_eq!(k, "MissingField");
    let (_, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":3}"#,
    ));
    assert!(m.contains("newer"), "{m}");
}

#[test]
fn null_only_where_a_section_has_an_absent_value() {
    let w = Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2,"sweep":{"gravity":null,"alpha_range_deg":null},"envelope":{"dr_deg":null}}"#,
    )
    .unwrap();
    assert_eq!(w, Workspace::default());
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2,"sweep":{"de_deg":null}}"#,
    ));
    assert_eq!(k, "InvalidValue");
    assert!(m.contains("`sweep.de_deg`") && m.contains("null"), "{m}");
    // wrong types name the field, with serde's message
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2,"sim":{"gravity":"lunar"}}"#,
    ));
    assert_eq!(k, "InvalidValue");
    assert!(m.contains("`sim.gravity`") && m.contains("lunar"), "{m}");
    // the pair's own controls are the map's ranges, not settings
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2,"envelope":{"da_deg":3}}"#,
    ));
    assert_eq!(k, "InvalidValue");
    assert!(m.contains("envelope.da_deg") && m.contains("dr_deg"), "{m}");
}

#[test]
fn a_hand_built_section_is_checked_like_a_file() {
    let mut w = Workspace::default();
    w.sweep.alpha_step_deg = Some(0.1);
    assert_eq!(w.validate().unwrap_err().kind(), "UnknownField");
    let mut w = Workspace::default();
    w.sim.t_end_s = None;
    assert_eq!(w.validate().unwrap_err().kind(), "MissingField");
}

#[test]
fn sections_are_the_requests_the_page_runs() {
    let w = Workspace::default();
    let ac = crate::parse_aircraft(crate::presets::preset(crate::presets::DEFAULT_PRESET).unwrap())
        .unwrap();
    let p = w.sweep.resolve(&ac).unwrap();
    assert_eq!(p.options.0.from_deg, 0.0);
    assert_eq!(p.options.0.pss.alpha_range_deg, ac.alpha_range_deg);
    assert!(p.options.1.is_none());
    w.sim.resolve(&ac).unwrap();
    let e = w.envelope.resolve(&ac).unwrap();
    assert_eq!(e.options.pair, ControlPair::DaDe);
    assert!(e.options.grid_counts);
    parsed_schedule(w.sim.schedule.as_deref().unwrap()).unwrap();
}

#[test]
fn numbers_print_short() {
    assert_eq!(fmt_num(4.0), "4");
    assert_eq!(fmt_num(-0.5), "-0.5");
    assert_eq!(fmt_num(1e-300), "1e-300");
    for v in [0.1 + 0.2, 1e-7, 89.99999999999999, -1e-320, 5e-324] {
        assert_eq!(fmt_num(v).parse::<f64>().unwrap(), v);
    }
}

/// The sections' serde form is the file's: serde's own `Deserialize` of
/// each section reads what the strict reader reads (the strict reader adds
/// the paths in its messages, duplicate keys, exact numbers and the page's
/// defaults for the fields a file leaves out).
#[test]
fn serde_reads_the_sections_as_the_file_reader_does() {
    let text = include_str!("../../tests/fixtures/workspace/good/everything.json");
    let w = Workspace::from_json(text).unwrap();
    let v: Value = serde_json::from_str(text).unwrap();
    let sweep: SweepRequest = serde_json::from_value(v["sweep"].clone()).unwrap();
    let sim: SimulateRequest = serde_json::from_value(v["sim"].clone()).unwrap();
    let envelope: EnvelopeRequest = serde_json::from_value(v["envelope"].clone()).unwrap();
    let view: ViewSettings = serde_json::from_value(v["view"].clone()).unwrap();
    assert_eq!(
        (sweep, sim, envelope, view),
        (w.sweep, w.sim.clone(), w.envelope, w.view)
    );
    assert!(serde_json::from_str::<SweepRequest>(r#"{"de": 1}"#).is_err());
    assert_eq!(keys::<ViewSettings>(), ["panel", "embed"]);
    // the kept fields are the request's own
    for (fields, all) in [
        (SWEEP.fields, keys::<SweepRequest>()),
        (SIM.fields, keys::<SimulateRequest>()),
        (ENVELOPE.fields, keys::<EnvelopeRequest>()),
    ] {
        assert!(fields.iter().all(|f| all.contains(f)), "{fields:?}");
    }
}
