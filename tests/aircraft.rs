//! Integration tests of the aircraft loader: presets, both forms, the options
//! of form 1, the CSV import, the Ixz rotation and the malformed-input corpus
//! (`tests/fixtures/malformed/EXPECTED.tsv`).

use std::path::PathBuf;

use jumpcalc::aircraft::{parse_coefficient_csv, CsvMeta};
use jumpcalc::model::{Coeffs, Gravity, Kinematics, Model, DEG};
use jumpcalc::presets::{preset, preset_names};
use jumpcalc::{parse_aircraft, Aircraft, Error};
use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    let p = root().join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn paper_text() -> &'static str {
    preset("paper-fighter").expect("paper-fighter preset")
}

fn paper() -> Aircraft {
    parse_aircraft(paper_text()).expect("paper fighter loads")
}

fn paper_json() -> Value {
    serde_json::from_str(paper_text()).expect("preset is JSON")
}

fn load_value(v: &Value) -> jumpcalc::Result<Aircraft> {
    parse_aircraft(&v.to_string())
}

fn meta() -> CsvMeta {
    CsvMeta::from_json(&read("tests/fixtures/aircraft/paper-fighter.meta.json")).expect("meta")
}

fn arr(c: &Coeffs) -> [f64; 23] {
    [
        c.l_b, c.l_p, c.l_q, c.l_r, c.l_da, c.l_dr, c.m0, c.m_q, c.m_ad, c.m_de, c.n_b, c.n_p,
        c.n_q, c.n_r, c.n_da, c.n_dr, c.z0, c.z_de, c.y_b, c.y_p, c.y_r, c.y_da, c.y_dr,
    ]
}

/// Every derivative and slope agrees within `tol` (relative to 1 + |value|) on -35..65 deg.
fn assert_models_close(a: &Model, b: &Model, tol: f64) {
    for (x, y, n) in [
        (a.jx, b.jx, "jx"),
        (a.jy, b.jy, "jy"),
        (a.jz, b.jz, "jz"),
        (a.g_over_v, b.g_over_v, "g/V"),
    ] {
        assert!((x - y).abs() <= tol * (1.0 + x.abs()), "{n}: {x} vs {y}");
    }
    for k in -70..=130 {
        let alpha = 0.5 * k as f64 * DEG;
        let (va, sa) = a.coeffs_with_slopes(alpha);
        let (vb, sb) = b.coeffs_with_slopes(alpha);
        for (i, (x, y)) in arr(&va)
            .iter()
            .zip(arr(&vb))
            .chain(arr(&sa).iter().zip(arr(&sb)))
            .enumerate()
        {
            assert!(
                (x - y).abs() <= tol * (1.0 + x.abs()),
                "coefficient #{i} at alpha {} deg: {x} vs {y}",
                alpha / DEG
            );
        }
    }
}

#[test]
fn both_presets_load() {
    assert_eq!(preset_names().first(), Some(&"paper-fighter"));
    assert!(preset_names().contains(&"f16"));
    for n in preset_names() {
        let a = parse_aircraft(preset(n).unwrap_or_default());
        assert!(a.is_ok(), "{n}: {a:?}");
    }
    let p = paper();
    assert!(p.name.contains("RECONSTRUCTED"));
    assert!(p.source.contains("RECONSTRUCTED"));
    assert_eq!(p.alpha_range_deg, (-30.0, 60.0));
    assert_eq!(p.principal_axis_rotation_deg, None);
    assert_eq!(p.table_limits_deg, None);
    assert!(!p.defaults.qr_term);
    assert_eq!(p.defaults.theta0_deg, 0.0);
    // All 21 standard coefficients are given: nothing taken as zero.
    assert!(
        p.notes.iter().all(|n| !n.contains("taken as zero")),
        "{:?}",
        p.notes
    );
}

/// The first reconstruction (v1), whose table rows the hand numbers below use.
fn paper_v1() -> jumpcalc::Aircraft {
    parse_aircraft(&read("tests/fixtures/aircraft/paper-fighter-v1.json")).expect("v1 fixture")
}

#[test]
fn paper_fighter_numbers_by_hand_at_5_deg() {
    let m = paper_v1().model;
    let (qbar, s, b, c) = (175.0, 530.0, 38.67, 16.04);
    let (ix, iy, iz) = (24960.0, 122186.0, 139800.0);
    let (v, mass) = (870.0, 38894.0 / 32.174);
    let k = m.coeffs(5.0 * DEG);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + y.abs());
    // Table row alpha = 5: Clb -0.0833076, Cnr -0.332977, Cmq -4, CZ -0.409134, CYr 0.5, Clda 0.0357837.
    assert!(close(k.l_b, qbar * s * b * -0.0833076 / ix), "{}", k.l_b);
    // by hand: 175 * 530 * 38.67 / 24960 = 143.696 1/s^2 per rad; times -0.0833076 = -11.971
    assert!((k.l_b - (-11.971)).abs() < 1e-3, "{}", k.l_b);
    assert!(close(k.n_r, qbar * s * b * -0.332977 / iz * b / (2.0 * v)));
    assert!(close(k.m_q, qbar * s * c * -4.0 / iy * c / (2.0 * v)));
    assert!(close(k.z0, qbar * s * -0.409134 / (mass * v)));
    assert!((k.z0 - (-0.036083)).abs() < 1e-5, "{}", k.z0);
    assert!(close(k.y_r, qbar * s * 0.5 / (mass * v) * b / (2.0 * v)));
    assert!(close(k.l_da, qbar * s * b * 0.0357837 / ix));
    assert!(close(k.m0, qbar * s * c * -0.0306614 / iy));
    assert!(
        close(m.jx, (iz - iy) / ix) && close(m.jy, (iz - ix) / iy) && close(m.jz, (iy - ix) / iz)
    );
    assert!(close(m.g_over_v, 32.174 / 870.0));
    // Between rows: linear; outside: the end slope.
    let mid = m.coeffs(7.5 * DEG).l_b;
    assert!(close(
        mid,
        qbar * s * b / ix * 0.5 * (-0.0833076 + -0.0999493)
    ));
    let ext = m.coeffs(45.0 * DEG).n_b;
    let slope = (-0.05 - -0.0410952) / 5.0;
    assert!(close(ext, qbar * s * b / iz * (-0.05 + 5.0 * slope)));
}

#[test]
fn form2_file_loads_one_to_one() {
    let a = parse_aircraft(&read("tests/fixtures/aircraft/form2.json")).expect("form 2");
    let m = &a.model;
    assert_eq!(
        (m.jx, m.jy, m.jz, m.g_over_v),
        (0.7057, 0.9399, 0.6955, 0.037)
    );
    assert_eq!(a.defaults.kinematics, Kinematics::SmallAngle);
    let k = m.coeffs(10.0 * DEG);
    assert_eq!(k.l_b, -20.0);
    assert!((k.l_p - -1.2).abs() < 1e-15);
    // aileron_sign -1 flips roll.da (8 -> -8).
    assert_eq!(k.l_da, -8.0);
    // pitch.const is {"poly": [0.1, -2]} in alpha (rad).
    assert!((k.m0 - (0.1 - 2.0 * 10.0 * DEG)).abs() < 1e-15);
    assert_eq!(
        (k.n_b, k.n_r, k.z0, k.z_de, k.y_b),
        (3.0, -0.3, -0.5, -0.05, -0.1)
    );
    assert!(a
        .notes
        .iter()
        .any(|n| n.contains("taken as zero") && n.contains("roll.q")));
}

#[test]
fn cl_instead_of_cz() {
    let mut v = paper_json();
    let cz = v["model"]["coefficients"]["CZ"].clone();
    let cl: Vec<Value> = cz
        .as_array()
        .map(|a| {
            a.iter()
                .map(|x| Value::from(-x.as_f64().unwrap_or(f64::NAN)))
                .collect()
        })
        .unwrap_or_default();
    let co = v["model"]["coefficients"].as_object_mut().expect("object");
    co.remove("CZ");
    co.insert("CL".into(), Value::from(cl));
    let a = load_value(&v).expect("CL file");
    assert_models_close(&a.model, &paper().model, 1e-15);
    assert!(
        a.notes.iter().any(|n| n.contains("CZ = -CL")),
        "{:?}",
        a.notes
    );
    assert!(a.notes.iter().all(|n| !n.contains("taken as zero")));
}

const PER_ANGLE: &[&str] = &[
    "CZde", "Cmde", "CYb", "CYda", "CYdr", "Clb", "Clda", "Cldr", "Cnb", "Cnda", "Cndr",
];

fn map_coef(v: &mut Value, name: &str, f: impl Fn(f64) -> f64) {
    let c = &mut v["model"]["coefficients"][name];
    if let Some(a) = c.as_array_mut() {
        for x in a.iter_mut() {
            *x = Value::from(f(x.as_f64().unwrap_or(f64::NAN)));
        }
    }
}

#[test]
fn per_degree_derivatives_are_converted() {
    let mut v = paper_json();
    v["model"]["angle_unit"] = Value::from("deg");
    for n in PER_ANGLE {
        map_coef(&mut v, n, |x| x * DEG);
    }
    let a = load_value(&v).expect("deg file");
    assert_models_close(&a.model, &paper().model, 1e-13);
    assert!(
        a.notes.iter().any(|n| n.contains("per degree")),
        "{:?}",
        a.notes
    );
}

#[test]
fn aileron_sign_minus_one_flips_every_aileron_derivative() {
    let mut v = paper_json();
    v["aileron_sign"] = Value::from(-1);
    for n in ["Clda", "Cnda", "CYda"] {
        map_coef(&mut v, n, |x| -x);
    }
    let a = load_value(&v).expect("flipped file");
    assert_models_close(&a.model, &paper().model, 1e-15);
    assert!(a.notes.iter().any(|n| n.contains("aileron_sign -1")));
    // Without the compensating data change the derivatives really flip.
    let mut w = paper_json();
    w["aileron_sign"] = Value::from(-1);
    let b = load_value(&w).expect("flipped");
    let (x, y) = (b.model.coeffs(0.1), paper().model.coeffs(0.1));
    assert_eq!((x.l_da, x.n_da, x.y_da), (-y.l_da, -y.n_da, -y.y_da));
    assert_eq!(x.l_b, y.l_b);
}

#[test]
fn pchip_interpolation() {
    let mut v = paper_json();
    v["interpolation"] = Value::from("pchip");
    let a = load_value(&v).expect("pchip");
    let lin = paper().model;
    // Same values at the nodes, different between them, continuous slope at a node.
    for deg in [-20.0, 0.0, 5.0, 15.0, 40.0] {
        let (x, y) = (a.model.coeffs(deg * DEG).l_b, lin.coeffs(deg * DEG).l_b);
        assert!((x - y).abs() < 1e-12, "{deg}: {x} {y}");
    }
    let (x, y) = (a.model.coeffs(12.5 * DEG).l_b, lin.coeffs(12.5 * DEG).l_b);
    assert!((x - y).abs() > 1e-6);
    let e = 1e-7;
    let (l, r) = (
        a.model.coeffs_with_slopes(10.0 * DEG - e).1.n_b,
        a.model.coeffs_with_slopes(10.0 * DEG + e).1.n_b,
    );
    assert!((l - r).abs() < 1e-4 * (1.0 + l.abs()), "{l} {r}");
}

#[test]
fn csv_import_equals_the_json_preset() {
    let csv = read("data/paper_fighter/coefficients.csv");
    let a = parse_coefficient_csv(&csv, &meta()).expect("CSV import");
    let p = paper();
    assert_models_close(&a.model, &p.model, 1e-15);
    assert_eq!(a.alpha_range_deg, p.alpha_range_deg);
    assert_eq!(a.defaults, p.defaults);
    assert_eq!(a.name, p.name);
    // The same metadata through serde (what the CLI may do) gives the same result.
    let m2: CsvMeta =
        serde_json::from_str(&read("tests/fixtures/aircraft/paper-fighter.meta.json"))
            .expect("serde");
    assert_eq!(m2, meta());
    // BOM, CRLF, comments, spaces and blank trailing lines are accepted
    // (quirky.csv is the v1 table written badly).
    let q = parse_coefficient_csv(&read("tests/fixtures/aircraft/quirky.csv"), &meta())
        .expect("quirky");
    let v1 = parse_coefficient_csv(&read("data/paper_fighter/coefficients_v1.csv"), &meta())
        .expect("v1 CSV");
    assert_eq!(q.model, v1.model);
    assert_models_close(&v1.model, &paper_v1().model, 1e-15);
}

#[test]
fn csv_meta_errors_are_precise() {
    let e = CsvMeta::from_json(r#"{"name": "x", "S_ft": 3}"#).unwrap_err();
    assert_eq!(e.kind(), "UnknownField");
    assert!(e.to_string().contains("`S_ft`"));
    let mut m = meta();
    m.ix_slugft2 = None;
    let csv = read("data/paper_fighter/coefficients.csv");
    assert_eq!(
        parse_coefficient_csv(&csv, &m).unwrap_err(),
        Error::MissingField {
            field: "Ix_slugft2".into()
        }
    );
    let mut m = meta();
    m.s_ft2 = Some(f64::NAN);
    assert_eq!(
        parse_coefficient_csv(&csv, &m).unwrap_err().kind(),
        "InvalidValue"
    );
}

#[test]
fn constants_and_polynomials() {
    let mut v = paper_json();
    v["model"]["coefficients"]["Cmq"] = Value::from(-4.0);
    v["model"]["coefficients"]["Cnb"] = serde_json::json!({"poly": [0.15, -0.2, 0.1]});
    let a = load_value(&v).expect("poly");
    let alpha = 0.3;
    let k = a.model.coeffs(alpha);
    let (qbar, s, b, iz) = (175.0, 530.0, 38.67, 139800.0);
    let want = qbar * s * b / iz * (0.15 - 0.2 * alpha + 0.1 * alpha * alpha);
    assert!((k.n_b - want).abs() < 1e-12);
    let slope = a.model.coeffs_with_slopes(alpha).1.n_b;
    assert!((slope - qbar * s * b / iz * (-0.2 + 0.2 * alpha)).abs() < 1e-12);
}

#[test]
fn options_and_table_limits() {
    let mut v = paper_json();
    v["extrapolation"] = Value::from("error");
    v["alpha_range_deg"] = serde_json::json!([-20, 40]);
    v["model"]["gravity"] = Value::from("constant");
    v["model"]["kinematics"] = Value::from("small_angle");
    v["model"]["qr_term"] = Value::from(true);
    v["model"]["theta0_deg"] = Value::from(3.5);
    let a = load_value(&v).expect("options");
    assert_eq!(a.table_limits_deg, Some((-20.0, 40.0)));
    assert_eq!(a.defaults.gravity, Gravity::Constant);
    assert_eq!(a.defaults.kinematics, Kinematics::SmallAngle);
    assert!(a.defaults.qr_term);
    assert_eq!(a.defaults.theta0_deg, 3.5);
    // Options may also sit at the top level.
    let mut w = paper_json();
    w["model"].as_object_mut().map(|m| m.remove("qr_term"));
    w["qr_term"] = Value::from(true);
    assert!(load_value(&w).expect("top-level option").defaults.qr_term);
    // Missing alpha_range_deg with "error": the table limits.
    let mut u = paper_json();
    u["extrapolation"] = Value::from("error");
    u.as_object_mut().map(|m| m.remove("alpha_range_deg"));
    assert_eq!(
        load_value(&u).expect("default range").alpha_range_deg,
        (-20.0, 40.0)
    );
}

/// (Ix, Iz) from Jx = (Iz - Iy)/Ix and Jz = (Iy - Ix)/Iz.
fn principal_from_j(m: &Model, iy: f64) -> (f64, f64) {
    let ixp = iy * (1.0 - m.jz) / (1.0 + m.jx * m.jz);
    (ixp, m.jx * ixp + iy)
}

/// A small body-axis aircraft with Ixz and CX.
fn ixz_file(ixz: Option<f64>) -> Value {
    let mut v: Value =
        serde_json::from_str(&read("tests/fixtures/aircraft/ixz.json")).expect("ixz");
    match ixz {
        Some(x) => v["model"]["Ixz_slugft2"] = Value::from(x),
        None => {
            v["model"].as_object_mut().map(|m| m.remove("Ixz_slugft2"));
        }
    }
    v
}

#[test]
fn ixz_rotation_to_principal_axes() {
    let body = load_value(&ixz_file(Some(0.0))).expect("Ixz = 0");
    let plain = load_value(&ixz_file(None)).expect("no Ixz");
    assert_eq!(body.model, plain.model);
    assert_eq!(body.principal_axis_rotation_deg, Some(0.0));

    let v = ixz_file(Some(982.0));
    let a = load_value(&v).expect("Ixz");
    let (ix, iy, iz, ixz): (f64, f64, f64, f64) = (9496.0, 55814.0, 63100.0, 982.0);
    let eps = 0.5 * (2.0 * ixz).atan2(iz - ix);
    let eps_deg = a.principal_axis_rotation_deg.expect("rotation");
    assert!((eps_deg - eps / DEG).abs() < 1e-12 && eps_deg > 1.04 && eps_deg < 1.06);
    assert!(
        a.notes
            .iter()
            .any(|n| n.contains("rotated to principal axes by 1.049")),
        "{:?}",
        a.notes
    );
    // Principal inertias: trace and determinant of the x-z block.
    let m = &a.model;
    let (ixp, izp) = principal_from_j(m, iy);
    assert!((ixp + izp - (ix + iz)).abs() < 1e-6, "{ixp} {izp}");
    assert!((ixp * izp - (ix * iz - ixz * ixz)).abs() < 1e-9 * ix * iz);
    assert!(ixp < ix && izp > iz);

    // Tables are re-indexed: principal alpha = body alpha - eps; rolling moment
    // due to sideslip at body alpha 10 deg (a table node) rotates as a vector.
    let (s, c) = eps.sin_cos();
    let (qbar, sw, b) = (219.44, 300.0, 30.0);
    let clb_10 = -0.0032 * 180.0 / std::f64::consts::PI; // per-deg file
    let cnb_10 = 0.0038 * 180.0 / std::f64::consts::PI;
    let k = m.coeffs(10.0 * DEG - eps);
    assert!(
        (k.l_b - qbar * sw * b * (c * clb_10 + s * cnb_10) / ixp).abs() < 1e-9,
        "{}",
        k.l_b
    );
    assert!(
        (k.n_b - qbar * sw * b * (-s * clb_10 + c * cnb_10) / izp).abs() < 1e-9,
        "{}",
        k.n_b
    );
    // CZ' = c CZ - s CX at the node.
    let (cz, cx) = (-0.731, 0.0312);
    let mass = 25000.0 / 32.17;
    assert!((k.z0 - qbar * sw * (c * cz - s * cx) / (mass * 500.0)).abs() < 1e-12);
    // alpha_range_deg moves with the axes.
    assert!((a.alpha_range_deg.0 - (-10.0 - eps_deg)).abs() < 1e-12);
    // theta0 is a pitch attitude of the x axis: it moves too.
    assert!((a.defaults.theta0_deg - (4.0 - eps_deg)).abs() < 1e-12);
}

#[test]
fn negative_ixz_tilts_the_other_way() {
    let a = load_value(&ixz_file(Some(-982.0))).expect("Ixz < 0");
    assert!(a.principal_axis_rotation_deg.unwrap_or(0.0) < -1.0);
}

#[test]
fn ixz_rotation_is_consistent_in_physical_terms() {
    // Rolling moment about the principal x axis from a body-axis roll rate,
    // computed from the rotated model, equals the projection of the body moments.
    let body = load_value(&ixz_file(None)).expect("body");
    let a = load_value(&ixz_file(Some(982.0))).expect("principal");
    let eps = a.principal_axis_rotation_deg.unwrap_or(0.0) * DEG;
    let (s, c) = eps.sin_cos();
    let alpha_b = 12.0 * DEG;
    let kb = body.model.coeffs(alpha_b);
    let kp = a.model.coeffs(alpha_b - eps);
    let (ix, iz) = (9496.0, 63100.0);
    // Body moments (L, N) per unit p: Ix l_p, Iz n_p (plain derivatives times inertia).
    let (lb, nb) = (ix * kb.l_p, iz * kb.n_p);
    let m = &a.model;
    let iy = 55814.0;
    let (ixp, izp) = principal_from_j(m, iy);
    // p_body = 1 -> p' = c, r' = -s.
    let lp = ixp * (kp.l_p * c + kp.l_r * -s);
    let np = izp * (kp.n_p * c + kp.n_r * -s);
    assert!(
        (lp - (c * lb + s * nb)).abs() < 1e-9 * (1.0 + lb.abs()),
        "{lp} {}",
        c * lb + s * nb
    );
    assert!(
        (np - (-s * lb + c * nb)).abs() < 1e-9 * (1.0 + nb.abs()),
        "{np}"
    );
}

#[test]
fn malformed_corpus() {
    let dir = root().join("tests/fixtures/malformed");
    let index = read("tests/fixtures/malformed/EXPECTED.tsv");
    let meta = meta();
    let mut listed = Vec::new();
    let mut failures = Vec::new();
    for line in index.lines() {
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split('\t').collect();
        let [file, kind, substring] = cols.as_slice() else {
            panic!("bad EXPECTED.tsv line: {line:?}");
        };
        listed.push(file.to_string());
        let text =
            std::fs::read_to_string(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let result = if file.ends_with(".csv") {
            parse_coefficient_csv(&text, &meta)
        } else {
            parse_aircraft(&text)
        };
        match result {
            Ok(_) => failures.push(format!("{file}: accepted, expected {kind}")),
            Err(e) => {
                let msg = e.to_string();
                if std::env::var_os("JUMPCALC_SHOW_ERRORS").is_some() {
                    println!("{file}: {}: {msg}", e.kind());
                }
                if e.kind() != *kind || !msg.contains(substring) {
                    failures.push(format!(
                        "{file}: got {} `{msg}`, expected {kind} containing `{substring}`",
                        e.kind()
                    ));
                }
            }
        }
    }
    assert!(listed.len() >= 40, "only {} cases", listed.len());
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n != "EXPECTED.tsv")
        .collect();
    on_disk.sort();
    let mut l = listed.clone();
    l.sort();
    assert_eq!(on_disk, l, "files and EXPECTED.tsv disagree");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_corpus_base_is_valid() {
    // The malformed files each break this one in one way.
    let a = parse_aircraft(&read("tests/fixtures/aircraft/small-form1.json")).expect("base");
    assert!(
        a.notes.is_empty() || a.notes.iter().all(|n| !n.contains("warning")),
        "{:?}",
        a.notes
    );
}

mod no_panics {
    //! Random damage to valid files must give errors or aircraft, never a panic.
    use super::*;
    use proptest::prelude::*;

    fn base() -> String {
        read("tests/fixtures/aircraft/small-form1.json")
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

        #[test]
        fn json_with_a_damaged_byte(pos in 0usize..4000, byte in 32u8..127) {
            let mut b = base().into_bytes();
            let n = b.len();
            if let Some(x) = b.get_mut(pos % n) {
                *x = byte;
            }
            let text = String::from_utf8_lossy(&b).into_owned();
            let _ = parse_aircraft(&text);
        }

        #[test]
        fn json_truncated(cut in 0usize..4000) {
            let t = base();
            let cut = cut % (t.len() + 1);
            let _ = parse_aircraft(t.get(..cut).unwrap_or(""));
        }

        #[test]
        fn any_number_anywhere(k in 0usize..200, x in prop_oneof![
            any::<f64>(), -1e13f64..1e13, Just(0.0), Just(-0.0), Just(1e-300)
        ]) {
            // Replace the k-th number of the file by x (as JSON text, if representable).
            let t = base();
            let mut count = 0;
            let mut out = String::new();
            let mut chars = t.chars().peekable();
            while let Some(c) = chars.next() {
                if (c == '-' || c.is_ascii_digit()) && !out.ends_with(|p: char| p.is_ascii_alphanumeric() || p == '_' || p == '/') {
                    let mut num = c.to_string();
                    while let Some(&d) = chars.peek() {
                        if d.is_ascii_digit() || d == '.' || d == 'e' || d == 'E' || d == '-' || d == '+' {
                            num.push(d);
                            chars.next();
                        } else {
                            break;
                        }
                    }
                    if count == k {
                        out.push_str(&format!("{x:e}"));
                    } else {
                        out.push_str(&num);
                    }
                    count += 1;
                } else {
                    out.push(c);
                }
            }
            let _ = parse_aircraft(&out);
            let _ = parse_aircraft(&out.replace("\"rad\"", "\"deg\"").replace("\"linear\"", "\"pchip\""));
        }

        #[test]
        fn csv_arbitrary_text(s in "[-0-9a-zA-Z_,.;#\" \t\r\n]{0,200}") {
            let _ = parse_coefficient_csv(&s, &meta());
            let _ = parse_coefficient_csv(&format!("alpha_deg,CZ,Clb\n{s}"), &meta());
        }

        #[test]
        fn ixz_any_value(ixz in -1e6f64..1e6) {
            let v = ixz_file(Some(ixz));
            if let Ok(a) = load_value(&v) {
                prop_assert!(a.model.jx > 0.0 && a.model.jz > 0.0);
            }
        }
    }
}

/// Issue 22 item 6: any inertia set a rigid body can have loads, with a
/// warning where the airplane order Ix < Iy < Iz does not hold; the coupling
/// factors are the plain ones, of either sign. Sets no rigid body has are refused.
#[test]
fn any_rigid_body_inertia_loads() {
    let set = |ix: f64, iy: f64, iz: f64| {
        let mut v = paper_json();
        v["model"]["Ix_slugft2"] = Value::from(ix);
        v["model"]["Iy_slugft2"] = Value::from(iy);
        v["model"]["Iz_slugft2"] = Value::from(iz);
        load_value(&v)
    };
    for (ix, iy, iz, warn) in [
        (25_000.0, 140_000.0, 125_000.0, "Iy >= Iz"),
        (60_000.0, 50_000.0, 100_000.0, "Ix >= Iy"),
        (90_000.0, 100_000.0, 80_000.0, "Ix >= Iz"),
    ] {
        let a = set(ix, iy, iz).unwrap_or_else(|e| panic!("({ix}, {iy}, {iz}): {e}"));
        let m = &a.model;
        assert!((m.jx - (iz - iy) / ix).abs() < 1e-15);
        assert!((m.jy - (iz - ix) / iy).abs() < 1e-15);
        assert!((m.jz - (iy - ix) / iz).abs() < 1e-15);
        assert!(
            a.notes.iter().any(|n| n.contains(warn)),
            "({ix}, {iy}, {iz}): {:?}",
            a.notes
        );
    }
    // the usual order: no inertia warning
    let a = set(25_000.0, 120_000.0, 140_000.0).expect("usual");
    assert!(
        !a.notes.iter().any(|n| n.contains("unusual")),
        "{:?}",
        a.notes
    );
    // no rigid body: one moment above the sum of the other two
    let e = set(300_000.0, 120_000.0, 140_000.0).unwrap_err();
    assert_eq!(e.kind(), "InvalidInertia", "{e}");
    assert!(e.to_string().contains("exceeds the sum"), "{e}");
    // a flat body is possible (Iz = Ix + Iy), with a note
    let a = set(40_000.0, 100_000.0, 140_000.0).expect("flat");
    assert!(
        a.notes.iter().any(|n| n.contains("flat body")),
        "{:?}",
        a.notes
    );
}

/// Form 2: coupling factors of either sign within |J| <= 1.
#[test]
fn form2_coupling_factors_of_either_sign() {
    let text = read("tests/fixtures/aircraft/form2.json");
    let mut v: Value = serde_json::from_str(&text).expect("json");
    // Ix = 1, Iy = 5.6, Iz = 5 (Iy > Iz): Jx = -0.6, Jy = 4/5.6, Jz = 4.6/5
    v["model"]["Jx"] = Value::from(-0.6);
    v["model"]["Jy"] = Value::from(4.0 / 5.6);
    v["model"]["Jz"] = Value::from(4.6 / 5.0);
    let a = load_value(&v).expect("Jx < 0");
    assert_eq!(a.model.jx, -0.6);
    assert!(
        a.notes
            .iter()
            .any(|n| n.contains("Jx = -0.6 is not positive")),
        "{:?}",
        a.notes
    );
    assert!(
        !a.notes.iter().any(|n| n.contains("inconsistent")),
        "{:?}",
        a.notes
    );
    v["model"]["Jx"] = Value::from(-1.5);
    let e = load_value(&v).unwrap_err();
    assert_eq!(e.kind(), "InvalidValue", "{e}");
    assert!(e.to_string().contains("at most 1"), "{e}");
}
