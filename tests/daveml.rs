//! DAVE-ML: the shared NASA files (skipped, saying so, when absent), the
//! reduction of the F-16 model against the F-16 preset, and the own fixtures
//! in `tests/fixtures/daveml/`.

use jumpcalc::daveml::aero::{DaveAero, DaveOptions};
use jumpcalc::daveml::DaveModel;
use jumpcalc::import::{reduce, Condition, Elevator, MassGeometry, ReduceOptions};
use std::path::PathBuf;

/// `data/daveml` of the shared folder: JUMPCALC_SHARED, ../shared, /work/shared.
fn shared_daveml() -> Option<PathBuf> {
    let mut cands = Vec::new();
    if let Ok(s) = std::env::var("JUMPCALC_SHARED") {
        cands.push(PathBuf::from(s));
    }
    cands.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared"));
    cands.push(PathBuf::from("/work/shared"));
    cands
        .into_iter()
        .map(|p| p.join("data/daveml"))
        .find(|p| p.is_dir())
}

fn shared_file(rel: &str) -> Option<String> {
    let Some(dir) = shared_daveml() else {
        eprintln!("skipped: not present (shared DAVE-ML folder data/daveml)");
        return None;
    };
    match std::fs::read_to_string(dir.join(rel)) {
        Ok(t) => Some(t),
        Err(_) => {
            eprintln!("skipped: not present ({rel})");
            None
        }
    }
}

/// What each shared file must give: Ok(shots reproduced, shots) or the error kind
/// and a substring of its message (the files' own defects, see their README).
fn expected(rel: &str) -> Result<(usize, usize), (&'static str, &'static str)> {
    match rel {
        "Demos/F16_aero.dml" => Ok((17, 17)),
        "Models/F-16/F16_aero.dml" => Err(("XmlError", "line 137")),
        "Models/F-16/F16_aero_latdir.dml" => Err(("XmlError", "undefined variable `cbar`")),
        "Models/F-16/F16_aero_pitch_moment.dml" => Err(("XmlError", "`absbeta`")),
        "Examples/simple_aero.dml" => Ok((0, 0)),
        "Examples/twoD_table.dml" => Ok((0, 0)),
        "Examples/tables.dml" => Ok((6, 6)),
        "Examples/twoD_ungridded.dml" => Ok((4, 4)),
        // 48 scattered points in three inputs, no check data (see the test below)
        "Examples/threeD_ungridded.dml" => Ok((0, 0)),
        // shot 3 expects quotient(6, 5) = 1.2: MathML's quotient is the integer part (1)
        "Examples/basic_functions.dml" => Ok((2, 3)),
        "Examples/switch_logic.dml" => Ok((14, 14)),
        "Examples/comparison_functions.dml" => Ok((5, 5)),
        "Examples/unary_and_binary_minus.dml" => Ok((4, 4)),
        "Examples/limited_variableDef.dml" => Ok((5, 5)),
        "Examples/alpha_beta_to_alphaT_phi.dml" => Ok((17, 17)),
        _ => Err(("?", "unlisted file")),
    }
}

#[test]
fn every_shared_file_reproduces_its_check_cases_or_its_documented_defect() {
    let Some(dir) = shared_daveml() else {
        eprintln!("skipped: not present (shared DAVE-ML folder data/daveml)");
        return;
    };
    let mut files = vec![
        "Demos/F16_aero.dml".to_string(),
        "Models/F-16/F16_aero.dml".to_string(),
        "Models/F-16/F16_aero_latdir.dml".to_string(),
        "Models/F-16/F16_aero_pitch_moment.dml".to_string(),
    ];
    if let Ok(rd) = std::fs::read_dir(dir.join("Examples")) {
        let mut ex: Vec<String> = rd
            .filter_map(|e| e.ok())
            .map(|e| format!("Examples/{}", e.file_name().to_string_lossy()))
            .filter(|n| n.ends_with(".dml"))
            .collect();
        ex.sort();
        files.extend(ex);
    }
    let mut failures = Vec::new();
    for rel in &files {
        let Ok(text) = std::fs::read_to_string(dir.join(rel)) else {
            eprintln!("skipped: not present ({rel})");
            continue;
        };
        let got = DaveModel::parse(&text).map(|m| {
            let r = m.run_checks();
            eprintln!("{rel}: {}", r.summary());
            for p in r.problems() {
                eprintln!("    {p}");
            }
            (r.passed, r.shots.len())
        });
        match (expected(rel), &got) {
            (Ok(want), Ok(g)) if want == *g => {}
            (Err((kind, sub)), Err(e)) if e.kind() == kind && e.to_string().contains(sub) => {
                eprintln!("{rel}: {e}");
            }
            (want, _) => failures.push(format!("{rel}: expected {want:?}, got {got:?}")),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn three_input_scattered_table_matches_a_brute_force_delaunay_interpolation() {
    // threeD_ungridded.dml has no check data. Its 48 points (a jittered 4 x 4 x 3
    // grid) are in general position, so their Delaunay decomposition (each input
    // scaled to the points' range) is unique: 205 tetrahedra, found independently
    // by testing every 4-point subset's circumsphere (Python, exact barycentric
    // weights), which gives these values. (In the file's units it has 209, and
    // 4 of these 7 values differ by up to 1.1e-4.)
    let Some(text) = shared_file("Examples/threeD_ungridded.dml") else {
        return;
    };
    let m = DaveModel::parse(&text).expect("threeD_ungridded");
    assert!(
        m.notes.iter().any(|n| n.contains("Delaunay decomposition")),
        "{:?}",
        m.notes
    );
    assert_eq!(m.tables.len(), 2);
    for t in &m.tables {
        assert_eq!(t.simplices.as_ref().map(|s| s.len()), Some(205));
    }
    let ids = ["angleOfAttack", "angleOfSideslip", "yawControlDeflection"];
    let inp: Vec<usize> = ids.iter().map(|k| m.find(k).unwrap()).collect();
    let out1 = m.find("aeroBodyYawMomentCoefficient_1").unwrap();
    let out2 = m.find("aeroBodyYawMomentCoefficient_2").unwrap();
    let cases = [
        ([0.0, 0.0, 0.0], 9.179139710115391e-05),
        ([1.0, 2.0, -1.0], 0.00743443767488013),
        ([3.0, 7.0, 2.0], 0.01480484634431026),
        ([-1.0, -3.0, 4.0], -0.013846351530796818),
        ([2.5, 4.5, -3.5], 0.019458468416391168),
        ([0.3, 8.2, 0.7], 0.02106304820645048),
        ([-1.5, 1.5, -2.2], 0.008537509659111705),
    ];
    for (x, want) in cases {
        let set: Vec<(usize, f64)> = inp.iter().copied().zip(x).collect();
        let v = m.evaluate(&set).unwrap();
        assert!(
            (v[out1] - want).abs() < 1e-15,
            "{x:?}: {} vs {want}",
            v[out1]
        );
        assert_eq!(
            v[out1], v[out2],
            "{x:?}: the table by reference and the inline one"
        );
    }
    // its data points come back exactly, and the function's min/max hold the inputs
    let set = [
        (inp[0], -0.1214591),
        (inp[1], -0.0047960),
        (inp[2], 0.2788827),
    ];
    assert_eq!(m.evaluate(&set).unwrap()[out1], -0.000487753);
    let far = [(inp[0], 50.0), (inp[1], 0.0), (inp[2], 0.0)];
    let held = [(inp[0], 5.0), (inp[1], 0.0), (inp[2], 0.0)];
    assert_eq!(
        m.evaluate(&far).unwrap()[out1],
        m.evaluate(&held).unwrap()[out1]
    );
}

/// The F-16 preset's condition and mass (presets/f16.json, DERIVATION.md).
fn f16_options() -> ReduceOptions {
    ReduceOptions {
        condition: Condition {
            v_fps: 500.0,
            h_ft: Some(10_000.0),
            ..Condition::default()
        },
        mass: MassGeometry {
            s_ft2: Some(300.0),
            weight_lb: Some(25_000.0),
            g_fps2: Some(32.17),
            ix_slugft2: Some(9496.0),
            iy_slugft2: Some(55814.0),
            iz_slugft2: Some(63100.0),
            ixz_slugft2: Some(982.0),
            ..MassGeometry::default()
        },
        elevator: Elevator::Trim,
        ..ReduceOptions::default()
    }
}

fn f16_dave() -> Option<DaveAero> {
    let text = shared_file("Demos/F16_aero.dml")?;
    let opts = DaveOptions {
        set: vec![("xcg".into(), 0.35)],
        file_name: "F16_aero.dml".into(),
        ..DaveOptions::default()
    };
    Some(DaveAero::from_text(&text, &opts).expect("F-16 rev 400 loads"))
}

#[test]
fn f16_import_gives_the_presets_coefficients_and_pss_sets() {
    let Some(dave) = f16_dave() else { return };
    let red = reduce(&dave, &f16_options()).expect("F-16 reduces");
    let (a_trim, de_trim) = red.trim_deg.expect("trim");
    // the preset's trim (DERIVATION.md): alpha 4.476 deg, de -0.565 deg
    assert!((a_trim - 4.47600704911).abs() < 1e-6, "{a_trim}");
    assert!((de_trim + 0.565).abs() < 1e-3, "{de_trim}");
    let preset: serde_json::Value =
        serde_json::from_str(jumpcalc::presets::preset("f16").expect("f16 preset")).unwrap();
    let pc = &preset["model"]["coefficients"];
    let ic = &red.file["model"]["coefficients"];
    let per_deg = [
        "CZde", "Cmde", "CYb", "CYda", "CYdr", "Clb", "Clda", "Cldr", "Cnb", "Cnda", "Cndr",
    ];
    let n = 12;
    let mut checked = 0;
    for (name, iv) in ic.as_object().unwrap() {
        let ivals: Vec<f64> = iv
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(ivals.len(), n, "{name}");
        let pvals: Vec<f64> = match pc.get(name) {
            None => vec![0.0; n],
            Some(serde_json::Value::Array(a)) => a.iter().map(|x| x.as_f64().unwrap()).collect(),
            Some(x) => vec![x.as_f64().unwrap(); n],
        };
        // preset: per degree, aileron_sign -1 (Stevens & Lewis' left-roll aileron)
        let unit = if per_deg.contains(&name.as_str()) {
            180.0 / std::f64::consts::PI
        } else {
            1.0
        };
        let sign = if name.ends_with("da") { -1.0 } else { 1.0 };
        for k in 0..n {
            let want = pvals[k] * unit * sign;
            let got = ivals[k];
            // the preset's numbers were printed with 12 significant digits
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1e-3),
                "{name} row {k}: import {got}, preset {want}"
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 24);
    // the same PSS sets: compare the sweep from the preset and from the import
    let pre = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").unwrap()).unwrap();
    let imp = &red.aircraft;
    assert_eq!(pre.alpha_range_deg, imp.alpha_range_deg);
    assert!((pre.defaults.theta0_deg - imp.defaults.theta0_deg).abs() < 1e-6);
    let po = jumpcalc::pss::PssOptions {
        alpha_range_deg: pre.alpha_range_deg,
        ..Default::default()
    };
    for &(de, da) in &[(-0.565, 0.0), (-0.565, 5.0), (-4.0, 12.0), (2.0, -8.0)] {
        let c = jumpcalc::model::Controls::from_deg(de, da, 0.0);
        let a = jumpcalc::pss::find_all(&pre.model, &pre.defaults, &c, &po).unwrap();
        let b = jumpcalc::pss::find_all(&imp.model, &imp.defaults, &c, &po).unwrap();
        assert_eq!(a.states.len(), b.states.len(), "de {de} da {da}");
        for (x, y) in a.states.iter().zip(&b.states) {
            for (u, v) in x.state.to_array().iter().zip(y.state.to_array()) {
                assert!((u - v).abs() < 1e-7, "de {de} da {da}: {x:?} vs {y:?}");
            }
        }
    }
}

fn fixture(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/daveml")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn every_mathml_operator_matches_python_math() {
    let m = DaveModel::parse(&fixture("operators.dml")).expect("operators.dml");
    let r = m.run_checks();
    assert_eq!(r.shots.len(), 5);
    assert!(r.all_passed(), "{}: {:#?}", r.summary(), r.problems());
    assert!(r.worst_error <= 1e-12, "{}", r.summary());
}

#[test]
fn every_table_kind_and_lookup_option_matches_its_check_cases() {
    let m = DaveModel::parse(&fixture("tables.dml")).expect("tables.dml");
    let r = m.run_checks();
    assert_eq!(r.shots.len(), 7);
    assert!(r.all_passed(), "{}: {:#?}", r.summary(), r.problems());
}

#[test]
fn every_interpolate_value_matches_its_exact_check_cases() {
    // discrete, floor, ceiling, linear, quadraticSpline, cubicSpline (natural,
    // clamped at both ends, at one end), a spline along one input of a 2-D
    // table, and a 3-input ungridded table off a grid (held, extrapolated):
    // expected values in exact arithmetic by make_interp.py
    let m = DaveModel::parse(&fixture("interp.dml")).expect("interp.dml");
    let r = m.run_checks();
    assert_eq!(r.shots.len(), 9);
    assert!(r.all_passed(), "{}: {:#?}", r.summary(), r.problems());
    assert!(r.worst_error <= 1e-12, "{}", r.summary());
    // an interpolation the grid gives no meaning to off a grid is refused
    let out = "<variableDef name=\"out\" varID=\"out\" units=\"nd\"/>\
               <breakpointDef bpID=\"B\"><bpVals>0 1</bpVals></breakpointDef>";
    let e = parse_err(&doc(&format!(
        "{out}<function name=\"f\"><independentVarRef varID=\"x\" interpolate=\"cubicSpline\"/>\
         <independentVarRef varID=\"y\"/><dependentVarRef varID=\"out\"/><functionDefn>\
         <ungriddedTableDef utID=\"u\"><dataPoint>0 0 1</dataPoint><dataPoint>1 0 2</dataPoint>\
         <dataPoint>0 1 3</dataPoint></ungriddedTableDef></functionDefn></function>"
    )));
    assert!(e.to_string().contains("only defined on a grid"), "{e}");
    let e = parse_err(&doc(&format!(
        "{out}<function name=\"f\"><independentVarRef varID=\"x\" interpolate=\"akima\"/>\
         <dependentVarRef varID=\"out\"/><functionDefn><griddedTable><breakpointRefs>\
         <bpRef bpID=\"B\"/></breakpointRefs><dataTable>1 2</dataTable></griddedTable>\
         </functionDefn></function>"
    )));
    assert!(e.to_string().contains("interpolate=\"akima\""), "{e}");
    // scattered points in three inputs that lie in a plane, and in seven inputs
    let refs = |k: usize| "<independentVarRef varID=\"x\"/>".repeat(k);
    let table = |k: usize, pts: &str| {
        format!(
            "{out}<function name=\"f\">{}<dependentVarRef varID=\"out\"/><functionDefn>\
             <ungriddedTableDef utID=\"u\">{pts}</ungriddedTableDef></functionDefn></function>",
            refs(k)
        )
    };
    let flat: String = (0..6)
        .map(|k| format!("<dataPoint>{k} {} 2 1</dataPoint>", k * k % 5))
        .collect();
    let e = parse_err(&doc(&table(3, &flat)));
    assert_eq!(e.kind(), "XmlError");
    assert!(
        e.to_string().contains("hyperplane") && e.to_string().contains("line"),
        "{e}"
    );
    let seven: String = (0..9)
        .map(|k| format!("<dataPoint>{k} {} 0 0 0 0 {} 1</dataPoint>", k % 2, k % 3))
        .collect();
    let e = parse_err(&doc(&table(7, &seven)));
    assert!(e.to_string().contains("from 2 to 6"), "{e}");
}

/// A minimal valid model with `body` inserted after the variables x, y.
fn doc(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<DAVEfunc>\n<fileHeader name=\"t\"/>\n\
         <variableDef name=\"x\" varID=\"x\" units=\"nd\"/>\n\
         <variableDef name=\"y\" varID=\"y\" units=\"nd\"/>\n{body}\n</DAVEfunc>\n"
    )
}

fn parse_err(text: &str) -> jumpcalc::Error {
    match DaveModel::parse(text) {
        Ok(_) => panic!("accepted: {}", &text[..text.len().min(300)]),
        Err(e) => e,
    }
}

#[test]
fn malformed_and_hostile_xml_get_named_errors() {
    // not well-formed: names the line
    let e = parse_err("<DAVEfunc>\n<variableDef varID=\"x\">\n</DAVEfunc>");
    assert_eq!(e.kind(), "XmlError");
    assert!(e.to_string().contains("line 3"), "{e}");
    // billion laughs: bounded entity expansion
    let mut dtd = String::from("<!DOCTYPE DAVEfunc [\n<!ENTITY lol \"lol\">\n");
    for k in 1..=9 {
        let prev = if k == 1 {
            "lol".to_string()
        } else {
            format!("lol{}", k - 1)
        };
        dtd.push_str(&format!(
            "<!ENTITY lol{k} \"{}\">\n",
            format!("&{prev};").repeat(10)
        ));
    }
    dtd.push_str("]>\n");
    let bomb =
        format!("<?xml version=\"1.0\"?>\n{dtd}<DAVEfunc><fileHeader name=\"&lol9;\"/></DAVEfunc>");
    let t0 = std::time::Instant::now();
    let e = parse_err(&bomb);
    assert_eq!(e.kind(), "XmlError", "{e}");
    assert!(t0.elapsed().as_secs_f64() < 5.0);
    // external entity: never fetched
    let xxe = "<?xml version=\"1.0\"?>\n<!DOCTYPE DAVEfunc [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>\n<DAVEfunc><fileHeader name=\"&x;\"/></DAVEfunc>";
    let e = parse_err(xxe);
    assert_eq!(e.kind(), "XmlError", "{e}");
    // deep element nesting
    let deep = format!(
        "<DAVEfunc>{}{}</DAVEfunc>",
        "<a>".repeat(100_000),
        "</a>".repeat(100_000)
    );
    let e = parse_err(&deep);
    assert_eq!(e.kind(), "XmlError", "{e}");
    // deep MathML nesting within the element limit
    let mut m = "<ci>x</ci>".to_string();
    for _ in 0..100 {
        m = format!("<apply><abs/>{m}</apply>");
    }
    let e = parse_err(&doc(&format!(
        "<variableDef name=\"o\" varID=\"o\" units=\"nd\"><calculation><math>{m}</math></calculation></variableDef>"
    )));
    assert!(
        e.to_string().contains("deep") || e.to_string().contains("nest"),
        "{e}"
    );
    // a table too large to allocate: refused before the data are read
    let bp: String = (0..3000).map(|k| format!("{k} ")).collect();
    let huge = doc(&format!(
        "<variableDef name=\"o\" varID=\"o\" units=\"nd\"/>\
         <breakpointDef bpID=\"B1\"><bpVals>{bp}</bpVals></breakpointDef>\
         <breakpointDef bpID=\"B2\"><bpVals>{bp}</bpVals></breakpointDef>\
         <function name=\"f\"><independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/><dependentVarRef varID=\"o\"/>\
         <functionDefn><griddedTable><breakpointRefs><bpRef bpID=\"B1\"/><bpRef bpID=\"B2\"/></breakpointRefs><dataTable>1 2 3</dataTable></griddedTable></functionDefn></function>"
    ));
    let e = parse_err(&huge);
    assert!(matches!(e.kind(), "LimitExceeded" | "XmlError"), "{e}");
    assert!(
        e.to_string().contains("9000000") || e.to_string().contains("limit"),
        "{e}"
    );
    // a table whose data do not fill its grid
    let short = doc(
        "<variableDef name=\"o\" varID=\"o\" units=\"nd\"/>\
         <breakpointDef bpID=\"B1\"><bpVals>0 1 2</bpVals></breakpointDef>\
         <function name=\"f\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"o\"/>\
         <functionDefn><griddedTable><breakpointRefs><bpRef bpID=\"B1\"/></breakpointRefs><dataTable>1 2</dataTable></griddedTable></functionDefn></function>",
    );
    let e = parse_err(&short);
    assert!(
        e.to_string().contains('3') && e.to_string().contains('2'),
        "{e}"
    );
    // a dependency cycle
    let calc = |id: &str, other: &str| {
        format!("<variableDef name=\"{id}\" varID=\"{id}\" units=\"nd\"><calculation><math><apply><plus/><ci>{other}</ci><cn>1</cn></apply></math></calculation></variableDef>")
    };
    let e = parse_err(&doc(&format!("{}{}", calc("a", "b"), calc("b", "a"))));
    assert_eq!(e.kind(), "XmlError");
    assert!(e.to_string().contains("cycle"), "{e}");
    // a self-reference, an undefined variable, an unknown element and operator, the wrong root
    let e = parse_err(&doc(&calc("a", "a")));
    assert!(e.to_string().contains("cycle"), "{e}");
    let e = parse_err(&doc(&calc("a", "nowhere")));
    assert!(
        e.to_string().contains("undefined variable `nowhere`"),
        "{e}"
    );
    let e = parse_err(&doc("<gizmo/>"));
    assert!(
        e.to_string().contains("gizmo") && e.to_string().contains("line"),
        "{e}"
    );
    let e = parse_err(&doc(
        "<variableDef name=\"o\" varID=\"o\" units=\"nd\"><calculation><math><apply><factorial/><ci>x</ci></apply></math></calculation></variableDef>",
    ));
    assert!(e.to_string().contains("factorial"), "{e}");
    let e = parse_err("<fdm_config/>");
    assert!(e.to_string().contains("DAVEfunc"), "{e}");
    // duplicate IDs
    let e = parse_err(&doc("<variableDef name=\"x\" varID=\"x\" units=\"nd\"/>"));
    assert!(e.to_string().contains("twice"), "{e}");
}

#[test]
fn cli_import_writes_an_aircraft_file_and_refuses_hostile_files() {
    let exe = env!("CARGO_BIN_EXE_jumpcalc");
    let dir = std::env::temp_dir().join(format!("jumpcalc-daveml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // a cycle: exit 2, named error on stderr
    let bad = dir.join("cycle.dml");
    std::fs::write(
        &bad,
        doc("<variableDef name=\"a\" varID=\"a\" units=\"nd\"><calculation><math><ci>a</ci></math></calculation></variableDef>"),
    )
    .unwrap();
    let out = std::process::Command::new(exe)
        .args([
            "import",
            bad.to_str().unwrap(),
            "--v-fps",
            "500",
            "--h-ft",
            "0",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("XmlError") && err.contains("cycle"), "{err}");
    // the F-16, when present
    let Some(dir_sh) = shared_daveml() else {
        eprintln!("skipped: not present (shared DAVE-ML folder data/daveml)");
        return;
    };
    let f16 = dir_sh.join("Demos/F16_aero.dml");
    let file = dir.join("f16.json");
    let args = [
        "--v-fps",
        "500",
        "--h-ft",
        "10000",
        "--weight-lb",
        "25000",
        "--g-fps2",
        "32.17",
        "--ixx-slugft2",
        "9496",
        "--iyy-slugft2",
        "55814",
        "--izz-slugft2",
        "63100",
        "--ixz-slugft2",
        "982",
        "--s-ft2",
        "300",
        "--set",
        "xcg=0.35",
    ];
    let out = std::process::Command::new(exe)
        .arg("import")
        .arg(&f16)
        .args(args)
        .arg("--out")
        .arg(&file)
        .output()
        .unwrap();
    let so = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{so} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(so.contains("17 of 17 check cases reproduced"), "{so}");
    let ac = jumpcalc::parse_aircraft(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let pre = jumpcalc::parse_aircraft(jumpcalc::presets::preset("f16").unwrap()).unwrap();
    // both in principal axes (Ixz rotation by 1.049 deg)
    assert_eq!(ac.alpha_range_deg, pre.alpha_range_deg);
    // --aircraft FILE.dml on another command, and the same sweep as the preset
    let sweep = |aircraft: &std::path::Path, extra: &[&str]| {
        let o = std::process::Command::new(exe)
            .args(["sweep", "--aircraft"])
            .arg(aircraft)
            .args(extra)
            .args(["--de", "-0.565", "--da", "0:20:4", "--json"])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["curves"].clone()
    };
    let a = sweep(&f16, &args);
    let b = sweep(std::path::Path::new("f16"), &[]);
    assert_eq!(a.as_array().map(Vec::len), b.as_array().map(Vec::len));
    assert!(a.as_array().is_some_and(|c| !c.is_empty()));
    // compare: the preset against the imported model at the same condition
    let out = std::process::Command::new(exe)
        .args(["compare", "--aircraft", "f16", "--aircraft2"])
        .arg(&f16)
        .args(args)
        .args(["--de", "-0.565", "--da", "0:20:5", "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["curves_a"], v["curves_b"]);
    let crit: Vec<serde_json::Value> = ["jumps", "folds"]
        .iter()
        .flat_map(|k| v[*k].as_array().cloned().unwrap_or_default())
        .collect();
    assert!(crit.len() >= 2, "{v}");
    for c in &crit {
        let d = c["change_deg"].as_f64().unwrap_or(f64::NAN);
        assert!(d.abs() < 1e-6, "{c}");
    }
    // missing mass: a MissingField naming the option
    let out = std::process::Command::new(exe)
        .arg("import")
        .arg(&f16)
        .args(["--v-fps", "500", "--h-ft", "10000", "--set", "xcg=0.35"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.contains("MissingField") && err.contains("--s-ft2"),
        "{err}"
    );
    // --alt-ft is --h-ft by another name: the same error as above; both at once are refused
    let out = std::process::Command::new(exe)
        .arg("import")
        .arg(&f16)
        .args(["--v-fps", "500", "--alt-ft", "10000", "--set", "xcg=0.35"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("MissingField") && err.contains("--s-ft2"),
        "{err}"
    );
    let out = std::process::Command::new(exe)
        .arg("import")
        .arg(&f16)
        .args(["--v-fps", "500", "--h-ft", "1", "--alt-ft", "2"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(err.contains("--alt-ft"), "{err}");
    // a missing model input: names it and the option
    let out = std::process::Command::new(exe)
        .arg("import")
        .arg(&f16)
        .args(&args[..args.len() - 2])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("xcg") && err.contains("--set"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn tiny_model_reduces_to_its_known_derivatives() {
    let text = fixture("tiny_aero.dml");
    let dave = DaveAero::from_text(&text, &DaveOptions::default()).expect("tiny_aero.dml");
    let info = jumpcalc::import::AeroModel::info(&dave);
    assert!(info.warnings.is_empty(), "{:?}", info.warnings);
    assert!(
        info.notes
            .iter()
            .any(|n| n.contains("2 of 2 check cases reproduced")),
        "{:?}",
        info.notes
    );
    assert_eq!(info.known.s_ft2, Some(300.0));
    assert_eq!(info.known.b_ft, Some(30.0));
    assert_eq!(info.known.cbar_ft, Some(10.0));
    let opts = ReduceOptions {
        condition: Condition {
            v_fps: 500.0,
            qbar_psf: Some(200.0),
            ..Condition::default()
        },
        mass: MassGeometry {
            weight_lb: Some(20_000.0),
            ix_slugft2: Some(10_000.0),
            iy_slugft2: Some(50_000.0),
            iz_slugft2: Some(58_000.0),
            ..MassGeometry::default()
        },
        elevator: Elevator::Deg(2.0),
        ..ReduceOptions::default()
    };
    let red = reduce(&dave, &opts).expect("reduces");
    let r2d = 180.0 / std::f64::consts::PI;
    let c = &red.file["model"]["coefficients"];
    let col = |n: &str| -> Vec<f64> {
        c[n].as_array()
            .unwrap_or_else(|| panic!("{n}"))
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let want: [(&str, f64); 21] = [
        ("CZde", -0.005 * r2d),
        ("Cmde", -0.01 * r2d),
        ("Cmq", -5.0),
        ("Cmadot", 0.0),
        ("Clq", 0.01),
        ("Cnq", 0.0),
        ("CYb", -0.02 * r2d),
        ("CYp", 0.1),
        ("CYr", 0.3),
        ("CYda", -0.0005 * r2d), // left-roll aileron: negated
        ("CYdr", 0.002 * r2d),
        ("Clb", -0.002 * r2d),
        ("Clp", -0.4),
        ("Clr", 0.1),
        ("Clda", 0.002 * r2d),
        ("Cldr", 0.0005 * r2d),
        ("Cnb", 0.003 * r2d),
        ("Cnp", -0.02),
        ("Cnr", -0.3),
        ("Cnda", -0.0004 * r2d),
        ("Cndr", -0.0015 * r2d),
    ];
    for (n, w) in want {
        for (k, g) in col(n).iter().enumerate() {
            assert!(
                (g - w).abs() <= 1e-8 * w.abs().max(1.0),
                "{n} row {k}: {g} vs {w}"
            );
        }
    }
    let alpha: Vec<f64> = red.file["model"]["alpha_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(alpha, vec![-10.0, 0.0, 10.0, 20.0, 30.0]);
    // CZ and Cm are the tangent lines at de0 = 2 deg continued to de = 0: the tables
    let cz0 = [0.3, -0.1, -0.9, -1.5, -1.8];
    let cm0 = [0.02, 0.0, -0.02, -0.01, 0.01];
    for k in 0..5 {
        assert!((col("CZ")[k] - cz0[k]).abs() < 1e-12, "CZ row {k}");
        assert!((col("Cm")[k] - cm0[k]).abs() < 1e-12, "Cm row {k}");
        let cx = -0.02 + 0.1 * alpha[k] / r2d;
        assert!((col("CX")[k] - cx).abs() < 1e-12, "CX row {k}");
    }
    assert_eq!(red.file["model"]["S_ft2"].as_f64(), Some(300.0));
    assert!(
        red.aircraft.notes.iter().any(|n| n.contains("da = -`ail`")),
        "{:?}",
        red.aircraft.notes
    );
    // the saved file loads to the same aircraft
    let again = jumpcalc::parse_aircraft(&red.file_text()).unwrap();
    assert_eq!(again.model, red.aircraft.model);
    // a map override: the aileron taken with the file's own sign
    let mut o2 = DaveOptions::default();
    o2.map.push(("da".into(), "ail".into()));
    let dave2 = DaveAero::from_text(&text, &o2).unwrap();
    let red2 = reduce(&dave2, &opts).unwrap();
    let clda2 = red2.file["model"]["coefficients"]["Clda"][0]
        .as_f64()
        .unwrap();
    assert!((clda2 + 0.002 * r2d).abs() < 1e-8, "{clda2}");
    // what is missing is named
    let e = reduce(
        &dave,
        &ReduceOptions {
            mass: MassGeometry::default(),
            ..opts.clone()
        },
    )
    .unwrap_err();
    assert_eq!(e.kind(), "MissingField");
    assert!(e.to_string().contains("weight_lb"), "{e}");
}

#[test]
fn a_model_failing_its_check_cases_loads_with_a_warning_naming_the_shot() {
    let text = fixture("tiny_aero.dml").replace(
        "<signalValue>-0.030625000000000003</signalValue>",
        "<signalValue>-0.0307</signalValue>",
    );
    let dave = DaveAero::from_text(&text, &DaveOptions::default()).expect("still loads");
    let info = jumpcalc::import::AeroModel::info(&dave);
    assert!(
        info.notes
            .iter()
            .any(|n| n.contains("1 of 2 check cases reproduced")),
        "{:?}",
        info.notes
    );
    assert_eq!(info.warnings.len(), 1, "{:?}", info.warnings);
    assert!(
        info.warnings[0].contains("\"shot 1\"") && info.warnings[0].contains("cy"),
        "{}",
        info.warnings[0]
    );
    let opts = ReduceOptions {
        condition: Condition {
            v_fps: 500.0,
            qbar_psf: Some(200.0),
            ..Condition::default()
        },
        mass: MassGeometry {
            weight_lb: Some(20_000.0),
            ix_slugft2: Some(10_000.0),
            iy_slugft2: Some(50_000.0),
            iz_slugft2: Some(58_000.0),
            ..MassGeometry::default()
        },
        elevator: Elevator::Deg(0.0),
        ..ReduceOptions::default()
    };
    let red = reduce(&dave, &opts).unwrap();
    assert_eq!(red.warnings.len(), 1);
    assert!(
        red.aircraft.notes[0].starts_with("WARNING: "),
        "{}",
        red.aircraft.notes[0]
    );
}
