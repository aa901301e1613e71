//! Unit tests of the workspace's private pieces (the public behaviour is
//! tested in `tests/workspace.rs`).

use serde::Serialize;
use serde_json::Value;

use super::json::keys;
use super::percent::fmt_num;
use super::query::{query_key_of, query_keys};
use super::settings::Named;
use super::*;
use crate::branch::Swept;
use crate::envelope::{ControlPair, Range};
use crate::model::{Gravity, ModelOptions};
use crate::pss::PssOptions;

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
    check::<GravitySetting>();
    check::<Panel>();
}

#[test]
fn every_path_has_a_query_key() {
    for (section, keys) in [
        ("sweep", keys::<SweepSettings>()),
        ("sim", keys::<SimSettings>()),
        ("envelope", keys::<EnvelopeSettings>()),
    ] {
        for k in keys {
            let p = format!("{section}.{k}");
            let q = query_key_of(&p).unwrap_or_else(|| panic!("{p}"));
            assert!(query_keys().any(|k| k == q), "{q}");
        }
    }
    assert_eq!(query_key_of("envelope.c1.step_deg"), Some("e1"));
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
    w.sweep.swept = Swept::Rudder;
    w.sweep.de_deg = -2.5;
    w.sweep.from_deg = -10.0;
    w.sweep.to_deg = 1e-300;
    w.sweep.step_deg = 0.1;
    w.sim.schedule = "0:da=18;5:da=0..30@2".into();
    w.envelope.pair = ControlPair::DeDr;
    w.envelope.c1 = Range::new(-12.0, 6.0, 0.5);
    w.envelope.c2 = Range::new(-10.0, 10.0, 1.0);
    w.view.embed = true;
    let q = w.to_query().unwrap();
    assert!(q.contains("sr=-10:1e-300:0.1"), "{q}");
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
}

#[test]
fn json_rejects_duplicates_unknown_fields_and_bad_headers() {
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":1,"sweep":{"de_deg":4,"de_deg":5}}"#,
    ));
    assert_eq!(k, "SyntaxError");
    assert!(m.contains("duplicate field `de_deg`"), "{m}");
    let (k, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":1,"sweep":{"de":4}}"#,
    ));
    assert_eq!(k, "UnknownField");
    assert!(m.contains("sweep.de"), "{m}");
    let (k, _) = kind(Workspace::from_json(r#"{"version":1}"#));
    assert_eq!(k, "MissingField");
    let (_, m) = kind(Workspace::from_json(
        r#"{"format":"jumpcalc-workspace","version":2}"#,
    ));
    assert!(m.contains("newer"), "{m}");
}

#[test]
fn helpers_build_valid_options() {
    let w = Workspace::default();
    w.sweep.sweep_options().validate().unwrap();
    w.sim.parsed_schedule().unwrap();
    let e = w.envelope.options(PssOptions::default());
    assert_eq!(e.pair, ControlPair::DaDe);
    assert!(e.grid_counts);
    let mo = w.sweep.model_options(ModelOptions {
        gravity: Gravity::None,
        ..Default::default()
    });
    assert_eq!(mo.gravity, Gravity::None);
    assert_eq!(
        GravitySetting::Constant.resolve(Gravity::None),
        Gravity::Constant
    );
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
/// the paths in its messages, duplicate keys and exact numbers).
#[test]
fn serde_reads_the_sections_as_the_file_reader_does() {
    let text = include_str!("../../tests/fixtures/workspace/good/everything.json");
    let w = Workspace::from_json(text).unwrap();
    let v: Value = serde_json::from_str(text).unwrap();
    let sweep: SweepSettings = serde_json::from_value(v["sweep"].clone()).unwrap();
    let sim: SimSettings = serde_json::from_value(v["sim"].clone()).unwrap();
    let envelope: EnvelopeSettings = serde_json::from_value(v["envelope"].clone()).unwrap();
    let view: ViewSettings = serde_json::from_value(v["view"].clone()).unwrap();
    assert_eq!(
        (sweep, sim, envelope, view),
        (w.sweep, w.sim.clone(), w.envelope, w.view)
    );
    // Missing fields take the defaults there too; unknown ones are refused.
    let s: SweepSettings = serde_json::from_str(r#"{"cycles": true}"#).unwrap();
    assert_eq!(
        s,
        SweepSettings {
            cycles: true,
            ..Default::default()
        }
    );
    assert!(serde_json::from_str::<SweepSettings>(r#"{"de": 1}"#).is_err());
    assert_eq!(keys::<ViewSettings>(), ["panel", "embed"]);
}
