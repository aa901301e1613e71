//! The `jumpcalc` binary: outputs, exit codes, and the malformed corpus.

#[path = "support/cli.rs"]
mod cli_support;
use cli_support::jumpcalc;

#[test]
fn pss_json_has_units_in_names_residuals_and_eigenvalues() {
    let (code, out, err) = jumpcalc(&[
        "pss",
        "--aircraft",
        "paper-fighter",
        "--de",
        "4",
        "--da",
        "18",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), v["count"].as_u64().unwrap() as usize);
    assert!(states.len() >= 5);
    for s in states {
        for k in [
            "p_radps",
            "q_radps",
            "r_radps",
            "alpha_deg",
            "beta_deg",
            "residual",
            "stability",
        ] {
            assert!(s.get(k).is_some(), "missing {k}");
        }
        assert!(s["residual"].as_f64().unwrap() < 1e-9);
        assert_eq!(s["eigenvalues"].as_array().unwrap().len(), 5);
    }
    assert_eq!(v["controls"]["da_deg"].as_f64(), Some(18.0));
}

#[test]
fn sweep_json_reports_the_jump() {
    let (code, out, err) = jumpcalc(&[
        "sweep",
        "--aircraft",
        "paper-fighter",
        "--de",
        "4",
        "--da",
        "0:30:1",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["swept_control"], "da");
    let j = &v["critical"]["jumps"][0];
    let da = j["control_deg"].as_f64().unwrap();
    // the default aircraft's negative-g fold (data README target 3b, v2: 19.96)
    assert!((da - 19.96).abs() < 0.1, "{da}");
    assert!(v["curves"].as_array().unwrap().len() >= 5);
}

#[test]
fn check_lists_assumptions_and_f16_rotation() {
    let (code, out, _) = jumpcalc(&["check", "--aircraft", "f16"]);
    assert_eq!(code, 0);
    assert!(out.contains("principal axes"), "{out}");
    assert!(out.contains("aileron_sign -1"), "{out}");
}

#[test]
fn bad_input_exits_2_with_one_message() {
    for args in [
        vec!["pss", "--de", "4"],
        vec!["pss", "--de", "x", "--da", "1"],
        vec!["pss", "--de", "4", "--da", "1", "--bogus", "3"],
        vec!["sweep", "--de", "4", "--da", "0:30:0"],
        vec!["sweep", "--de", "4", "--da", "0:30:0.0001"],
        vec!["frobnicate"],
        vec![
            "pss",
            "--aircraft",
            "/nonexistent.json",
            "--de",
            "1",
            "--da",
            "1",
        ],
    ] {
        let (code, out, err) = jumpcalc(&args);
        assert_eq!(code, 2, "{args:?}: {out} {err}");
        assert!(err.starts_with("jumpcalc: "), "{err}");
        assert!(out.is_empty());
    }
}

#[test]
fn every_malformed_file_is_refused_with_its_kind() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/malformed");
    let index = std::fs::read_to_string(dir.join("EXPECTED.tsv")).unwrap();
    let mut n = 0;
    for line in index
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
    {
        let cols: Vec<&str> = line.split('\t').collect();
        let (file, kind) = (cols[0], cols[1]);
        let path = dir.join(file);
        let meta = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/aircraft/paper-fighter.meta.json");
        let mut args = vec!["check", "--aircraft", path.to_str().unwrap()];
        if file.ends_with(".csv") {
            args.extend(["--meta", meta.to_str().unwrap()]);
        }
        let (code, _, err) = jumpcalc(&args);
        assert_eq!(code, 2, "{file}");
        assert!(err.contains(kind), "{file}: {err}");
        n += 1;
    }
    assert!(n >= 40, "only {n} cases");
}

/// The command line reports a malformed request with the error of the request
/// layer itself (`jumpcalc::api`), as the binding does.
#[test]
fn request_errors_are_the_api_layer_s() {
    use jumpcalc::api::{PssRequest, SweepRequest};
    let line = |e: jumpcalc::Error| format!("jumpcalc: {}: {e}\n", e.kind());
    let cases: Vec<(Vec<&str>, jumpcalc::Error)> = vec![
        (
            vec!["pss", "--de", "100", "--da", "0"],
            PssRequest {
                de_deg: Some(100.0),
                da_deg: Some(0.0),
                ..Default::default()
            }
            .validate()
            .unwrap_err(),
        ),
        (
            vec!["sweep", "--de", "4", "--da", "0:30:0"],
            SweepRequest {
                de_deg: Some(4.0),
                from_deg: Some(0.0),
                to_deg: Some(30.0),
                step_deg: Some(0.0),
                ..Default::default()
            }
            .validate()
            .unwrap_err(),
        ),
        (
            vec!["sweep", "--da", "0:30:1"],
            SweepRequest::default().validate().unwrap_err(),
        ),
    ];
    for (args, e) in cases {
        let (code, out, err) = jumpcalc(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert_eq!(err, line(e), "{args:?}");
    }
}
