//! The request layer: defaults, keys, checks and what requests resolve to.

use super::*;
use crate::presets;

fn paper() -> Aircraft {
    crate::parse_aircraft(presets::preset(presets::DEFAULT_PRESET).unwrap()).unwrap()
}

fn from_json<T: serde::de::DeserializeOwned>(v: serde_json::Value) -> crate::Result<T> {
    serde_json::from_value(v).map_err(|e| range::decode_error("request", e))
}

#[test]
fn fields_come_from_serde() {
    let f = fields::<SweepRequest>();
    for k in [
        "de_deg",
        "alpha_range_deg",
        "swept",
        "from_deg",
        "cycles",
        "max_orbits",
    ] {
        assert!(f.contains(&k), "{k}: {f:?}");
    }
    assert!(!fields::<PssRequest>().contains(&"swept"));
    assert!(fields::<EnvelopeRequest>().contains(&"c1"));
    assert!(fields::<SimulateRequest>().contains(&"t_end_s"));
    assert_eq!(fields::<CasesRequest>(), &["case"]);
}

#[test]
fn unknown_keys_and_wrong_types_are_refused() {
    let e = from_json::<PssRequest>(serde_json::json!({"de_deg": 1, "da": 2})).unwrap_err();
    assert_eq!(e.kind(), "InvalidOption");
    assert!(e.to_string().contains("unknown field `da`"), "{e}");
    let e = from_json::<PssRequest>(serde_json::json!({"de_deg": "x"})).unwrap_err();
    assert!(
        e.to_string()
            .contains("invalid type: string \"x\", expected f64"),
        "{e}"
    );
}

#[test]
fn defaults_resolve_to_the_core_defaults() {
    let ac = paper();
    let p = PssRequest {
        de_deg: Some(4.0),
        da_deg: Some(18.0),
        ..Default::default()
    }
    .resolve(&ac)
    .unwrap();
    assert_eq!(p.model, ac.defaults);
    assert_eq!(
        p.options,
        crate::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        }
    );
    assert_eq!(p.controls, crate::model::Controls::from_deg(4.0, 18.0, 0.0));
    let s = SweepRequest {
        de_deg: Some(4.0),
        ..Default::default()
    }
    .resolve(&ac)
    .unwrap();
    let (so, co) = s.options;
    let d = crate::branch::SweepOptions::default();
    assert_eq!(
        (so.from_deg, so.to_deg, so.step_deg),
        (d.from_deg, d.to_deg, d.step_deg)
    );
    assert!(co.is_none());
}

#[test]
fn checks_name_the_field_and_the_value() {
    let ac = paper();
    let bad = |r: PssRequest| r.resolve(&ac).unwrap_err().to_string();
    assert_eq!(
        bad(PssRequest::default()),
        "option `de_deg`: is required (elevator, deg)"
    );
    assert_eq!(
        bad(PssRequest {
            de_deg: Some(100.0),
            ..Default::default()
        }),
        "`de_deg` = 100: must be finite and within +-90 deg"
    );
    let e = SweepRequest {
        de_deg: Some(0.0),
        from_deg: Some(10.0),
        to_deg: Some(0.0),
        ..Default::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "`to_deg` = 0: must be greater than from_deg (10)"
    );
    let e = EnvelopeRequest::default().validate().unwrap_err();
    assert_eq!(
        e.to_string(),
        "option `c1`: is required: { from_deg, to_deg, step_deg }"
    );
    let e = SweepRequest {
        de_deg: Some(0.0),
        step_deg: Some(1e-9),
        ..Default::default()
    }
    .resolve(&ac)
    .unwrap_err();
    assert_eq!(e.kind(), "LimitExceeded");
}

#[test]
fn table_limits_are_checked_for_every_caller() {
    let mut ac = paper();
    ac.table_limits_deg = Some((-10.0, 40.0));
    let r = PssRequest {
        de_deg: Some(0.0),
        alpha_range_deg: Some((-10.0, 50.0)),
        ..Default::default()
    };
    let e = r.resolve(&ac).unwrap_err();
    assert_eq!(e.kind(), "InvalidValue");
    assert!(e.to_string().contains("tables cover alpha -10..40"), "{e}");
}

#[test]
fn prefixes_give_workspace_paths() {
    let r = SweepRequest {
        de_deg: Some(95.0),
        ..Default::default()
    };
    assert_eq!(
        r.validate_at("sweep.").unwrap_err().to_string(),
        "`sweep.de_deg` = 95: must be finite and within +-90 deg"
    );
}

#[test]
fn requests_round_trip_through_json() {
    let r = SimulateRequest {
        de_deg: Some(4.0),
        schedule: Some("0:da=18".into()),
        verify: true,
        ..Default::default()
    };
    let v = serde_json::to_value(&r).unwrap();
    assert_eq!(
        v,
        serde_json::json!({"de_deg": 4.0, "schedule": "0:da=18", "verify": true})
    );
    assert_eq!(from_json::<SimulateRequest>(v).unwrap(), r);
}
