//! The JSBSim reader on a hand-written file (known coefficients), on hostile
//! XML, and on the shared JSBSim files when present.

use jumpcalc::import::{AeroModel, AeroState};
use jumpcalc::jsbsim::aero::{Condition, JsbsimAero};
use jumpcalc::jsbsim::{self, parse};
use std::path::PathBuf;

const TINY: &str = include_str!("fixtures/jsbsim_tiny.xml");

fn cond(de_coef: f64) -> Condition {
    Condition {
        mach: Some(0.5),
        altitude_ft: 20_000.0,
        inputs: vec![("test/de-coef".into(), de_coef)],
        ..Condition::default()
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn tiny_aircraft_coefficients_by_hand() {
    let file = parse(TINY, "tiny.xml").unwrap();
    let m = JsbsimAero::new(file, &cond(-1.0)).unwrap();
    assert_eq!(m.elevator.sign, 1.0, "{:?}", m.notes);
    let (a, b, de, da, dr) = (0.2f64, 0.05f64, 0.03, -0.04, 0.02);
    let s = AeroState {
        alpha_rad: a,
        beta_rad: b,
        de_rad: de,
        da_rad: da,
        dr_rad: dr,
        ..AeroState::default()
    };
    let c = m.coeffs(&s).unwrap();
    let (cl, cd, cs) = (0.1 + 4.0 * a, 0.02 + 0.5 * a * a, -0.8 * b);
    let t = jsbsim::tw2b(a, b);
    let w = [-cd, cs, -cl];
    let f: Vec<f64> = (0..3)
        .map(|i| t[i][0] * w[0] + t[i][1] * w[1] + t[i][2] * w[2])
        .collect();
    assert!(
        close(c.cx, f[0], 1e-14) && close(c.cy, f[1], 1e-14) && close(c.cz, f[2], 1e-14),
        "{c:?}"
    );
    // AERORP 1 ft aft of the cg: Cm + CZ * 1/cbar, Cn - CY * 1/b.
    assert!(close(c.cm, -0.5 * a - de + 0.1 * f[2], 1e-14), "{c:?}");
    assert!(close(c.cl, -0.1 * b + 0.2 * da, 1e-14), "{c:?}");
    assert!(
        close(c.cn, 0.1 * b - 0.1 * dr - f[1] / 20.0, 1e-14),
        "{c:?}"
    );
    // alpha breakpoints of the lift table, clamped beyond them.
    assert_eq!(m.alpha_breakpoints_rad(), vec![-1.0, 0.0, 1.0]);
    let far = m
        .coeffs(&AeroState {
            alpha_rad: 1.3,
            ..AeroState::default()
        })
        .unwrap();
    let (cl, cd) = (4.1, 0.02 + 0.5 * 1.3 * 1.3);
    assert!(
        close(far.cz, -cd * 1.3f64.sin() - cl * 1.3f64.cos(), 1e-14),
        "{far:?}"
    );
    // Mass as loaded: Ixz is minus the file's tensor element here.
    assert!(close(m.mass.ixz(), 300.0, 1e-12), "{:?}", m.mass);
    assert!(
        m.notes.iter().any(|n| n.contains("test/de-coef = -1")),
        "{:?}",
        m.notes
    );
}

#[test]
fn reversed_elevator_is_detected_and_converted() {
    let file = parse(TINY, "tiny.xml").unwrap();
    let m = JsbsimAero::new(file, &cond(1.0)).unwrap();
    assert_eq!(m.elevator.sign, -1.0);
    assert!(
        m.notes
            .iter()
            .any(|n| n.contains("elevator") && n.contains("sign -1")),
        "{:?}",
        m.notes
    );
    let s = |de| AeroState {
        alpha_rad: 0.1,
        de_rad: de,
        ..AeroState::default()
    };
    let d = m.coeffs(&s(0.01)).unwrap().cm - m.coeffs(&s(0.0)).unwrap().cm;
    assert!(
        d < 0.0,
        "positive elevator must pitch nose down after conversion: {d}"
    );
}

#[test]
fn bad_conditions_and_inputs_are_named_errors() {
    let file = parse(TINY, "tiny.xml").unwrap();
    let mut c = cond(-1.0);
    c.inputs.push(("no/such-prop".into(), 1.0));
    let e = JsbsimAero::new(file.clone(), &c).unwrap_err();
    assert_eq!(e.kind(), "InvalidOption");
    assert!(e.to_string().contains("no/such-prop"), "{e}");
    let c = Condition {
        altitude_ft: 1e6,
        mach: Some(0.5),
        ..Condition::default()
    };
    assert!(JsbsimAero::new(file.clone(), &c).is_err());
    let c = Condition {
        altitude_ft: 0.0,
        ..Condition::default()
    };
    assert_eq!(
        JsbsimAero::new(file, &c).unwrap_err().kind(),
        "InvalidOption"
    );
}

fn refused(text: &str, needle: &str) {
    match parse(text, "bad.xml") {
        Ok(_) => panic!("accepted: {needle}"),
        Err(e) => {
            assert!(
                matches!(e.kind(), "XmlError" | "LimitExceeded"),
                "{}: {e}",
                e.kind()
            );
            assert!(e.to_string().contains(needle), "wanted `{needle}` in: {e}");
        }
    }
}

#[test]
fn hostile_and_malformed_xml_is_refused_with_a_named_error() {
    refused(&TINY[..TINY.len() / 2], "JSBSim file");
    refused(
        "<?xml version=\"1.0\"?><!DOCTYPE x [<!ENTITY a \"aaaa\"><!ENTITY b \"&a;&a;&a;\">]><fdm_config/>",
        "DTD",
    );
    let deep = format!("{}{}", "<a>".repeat(200), "</a>".repeat(200));
    refused(&deep, "nest deeper");
    refused(
        &TINY
            .replace("<sum>", "<integral>")
            .replace("</sum>", "</integral>"),
        "integral",
    );
    refused(
        &TINY.replace("axis name=\"YAW\"", "axis name=\"WOBBLE\""),
        "WOBBLE",
    );
    refused(
        &TINY.replace("axis name=\"SIDE\"", "axis name=\"Y\""),
        "mixes",
    );
    refused(
        &TINY.replace("<wingspan unit=\"FT\">", "<wingspan unit=\"CUBITS\">"),
        "CUBITS",
    );
    refused(&TINY.replace("1.0   4.0", "1.0   4.0  7"), "row 3");
    refused(&TINY.replace(" 0.0   0.0", " 2.0   0.0"), "decrease");
    refused(
        &TINY.replace("<value> 0.1 </value>", "<value> 0.1x </value>"),
        "0.1x",
    );
    // functions that read each other
    let cyc = TINY.replace(
        "<value> 0.5 </value>\n    </function>",
        "<property>aero/force/L</property>\n    </function>",
    );
    let cyc = cyc.replace(
        "<value> 0.1 </value>\n            <table>",
        "<property>aero/function/half</property>\n            <table>",
    );
    refused(&cyc, "depend on each other");
    // a huge table: more numbers than the limit
    let mut big = String::from("<tableData>\n");
    for i in 0..600_000 {
        big.push_str(&format!("{i} 1\n"));
    }
    big.push_str("</tableData>");
    let start = TINY.find("<tableData>").unwrap();
    let end = TINY.find("</tableData>").unwrap() + "</tableData>".len();
    let huge = format!("{}{}{}", &TINY[..start], big, &TINY[end..]);
    refused(&huge, "more than");
    // the element and line are named
    let e = parse(&TINY.replace("<sum>", "<integral>"), "bad.xml").unwrap_err();
    assert!(e.to_string().contains("line "), "{e}");
}

fn shared_jsbsim(file: &str) -> Option<PathBuf> {
    let mut roots = Vec::new();
    if let Some(s) = std::env::var_os("JUMPCALC_SHARED") {
        roots.push(PathBuf::from(s));
    }
    roots.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared"));
    roots.push(PathBuf::from("/work/shared"));
    roots
        .into_iter()
        .map(|r| r.join("data/jsbsim").join(file))
        .find(|p| p.exists())
}

#[test]
fn shared_f16_imports_with_its_own_conventions() {
    let Some(path) = shared_jsbsim("f16/f16.xml") else {
        println!("skipped: not present");
        return;
    };
    let text = std::fs::read_to_string(path).unwrap();
    let file = parse(&text, "f16.xml").unwrap();
    let c = Condition {
        mach: Some(0.6),
        altitude_ft: 20_000.0,
        ..Condition::default()
    };
    let m = JsbsimAero::new(file, &c).unwrap();
    // The file's conventions already match jumpcalc's.
    assert_eq!(
        (m.elevator.sign, m.aileron.sign, m.rudder.sign),
        (1.0, 1.0, 1.0),
        "{:?}",
        m.notes
    );
    let bp = m.alpha_breakpoints_rad();
    assert!(bp.len() >= 12, "{bp:?}");
    assert!(
        close(bp[0].to_degrees(), -10.0, 0.01) && close(bp[bp.len() - 1].to_degrees(), 45.0, 0.01),
        "{bp:?}"
    );
    let at = |a: f64| {
        m.coeffs(&AeroState {
            alpha_rad: a.to_radians(),
            ..AeroState::default()
        })
        .unwrap()
    };
    // Lift curve slope about 3.5-4.5 per rad at small alpha (CZ falls).
    let slope = (at(4.0).cz - at(0.0).cz) / 4f64.to_radians();
    assert!((-5.0..-3.0).contains(&slope), "{slope}");
    assert!(
        m.mass.weight_lbs > 20_000.0 && m.mass.weight_lbs < 21_000.0,
        "{:?}",
        m.mass
    );
    assert!(
        m.notes.iter().any(|n| n.contains("fcs/lef-pos-rad")),
        "{:?}",
        m.notes
    );
}

#[test]
fn shared_files_all_load() {
    let mut n = 0;
    for f in [
        "f16/f16.xml",
        "f15/f15.xml",
        "X15/X15.xml",
        "F4N/F4N.xml",
        "pa28/pa28.xml",
    ] {
        let Some(path) = shared_jsbsim(f) else {
            continue;
        };
        let text = std::fs::read_to_string(path).unwrap();
        let file = parse(&text, f).unwrap();
        let c = Condition {
            mach: Some(0.8),
            altitude_ft: 30_000.0,
            ..Condition::default()
        };
        let m = JsbsimAero::new(file, &c).unwrap();
        for a in [-5.0f64, 0.0, 10.0, 30.0] {
            let s = AeroState {
                alpha_rad: a.to_radians(),
                beta_rad: 0.02,
                p_radps: 0.1,
                ..AeroState::default()
            };
            let c = m.coeffs(&s).unwrap();
            assert!(
                [c.cx, c.cy, c.cz, c.cl, c.cm, c.cn]
                    .iter()
                    .all(|x| x.is_finite()),
                "{f}"
            );
        }
        n += 1;
    }
    if n == 0 {
        println!("skipped: not present");
    }
}

#[test]
fn inspect_and_import_through_the_shared_dispatch() {
    use jumpcalc::import::{import_model, inspect_model, ImportOptions, ModelFormat};
    let i = inspect_model("tiny.xml", TINY).unwrap();
    assert_eq!(i.format, ModelFormat::JsBSim);
    assert_eq!(i.known.s_ft2, Some(200.0));
    assert_eq!(i.known.weight_lb, Some(15_000.0));
    assert!(
        close(i.known.ixz_slugft2.unwrap(), 300.0, 1e-12),
        "{:?}",
        i.known
    );
    assert_eq!(i.alpha_breakpoints_deg.len(), 3);
    let mut opts = ImportOptions {
        v_fps: Some(500.0),
        h_ft: Some(10_000.0),
        ..ImportOptions::default()
    };
    opts.set.insert("test/de-coef".into(), -1.0);
    let red = import_model("tiny.xml", TINY, &opts).unwrap().unwrap();
    let (alpha, de) = red.trim_deg.unwrap();
    // 1-g trim: CL = 0.1 + 4 alpha carries the weight (CD's share is small).
    let qs = 0.5
        * jumpcalc::atmosphere::standard(10_000.0)
            .unwrap()
            .rho_slugft3
        * 500.0
        * 500.0
        * 200.0;
    let cl_needed = 15_000.0 / qs;
    assert!(
        (alpha.to_radians() - (cl_needed - 0.1) / 4.0).abs() < 0.01,
        "{alpha} {de}"
    );
    assert!(
        red.aircraft.name.contains("JSBSim import"),
        "{}",
        red.aircraft.name
    );
    // An unknown control name is a named error.
    opts.map.insert("flap".into(), "fcs/flap-pos-deg".into());
    let e = import_model("tiny.xml", TINY, &opts).unwrap_err();
    assert_eq!(e.kind(), "InvalidOption", "{e}");
}

#[test]
fn control_positions_in_other_units_are_warned_about() {
    let text = TINY.replace("fcs/rudder-pos-rad", "fcs/rudder-pos-norm");
    let m = JsbsimAero::new(parse(&text, "tiny.xml").unwrap(), &cond(-1.0)).unwrap();
    assert!(
        m.warnings.iter().any(|w| w.contains("fcs/rudder-pos-norm")),
        "{:?}",
        m.warnings
    );
    assert!(m.rudder.targets.is_empty());
    let m = JsbsimAero::new(parse(TINY, "tiny.xml").unwrap(), &cond(-1.0)).unwrap();
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
}
