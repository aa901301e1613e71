//! jumpcalc's reading of JSBSim aircraft files against JSBSim itself.
//!
//! `scripts/jsbsim-check.sh` installs `jsbsim==1.3.3` from PyPI into
//! `target/jsbsim-venv` and runs this test; without that venv (or
//! `JUMPCALC_JSBSIM_PYTHON`, a Python that imports jsbsim) it prints
//! "skipped: not present". The test runs `scripts/jsbsim_cases.py`, which
//! drives JSBSim's engine at random states for every aircraft of the
//! package, and evaluates the same XML files (read from the package's folder,
//! never copied) with jumpcalc's reader from JSBSim's inputs.

use jumpcalc::branch::{SweepOptions, Swept};
use jumpcalc::import::{reduce, Elevator, ReduceOptions};
use jumpcalc::jsbsim::aero::{Condition, JsbsimAero};
use jumpcalc::jsbsim::props::{derived, FlightState};
use jumpcalc::jsbsim::{self, JsbsimFile};
use jumpcalc::model::Controls;
use jumpcalc::pss::PssOptions;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Agreement required of forces and moments (relative to the vector's size).
const TOL: f64 = 1e-9;

fn python() -> Option<PathBuf> {
    let p = match std::env::var_os("JUMPCALC_JSBSIM_PYTHON") {
        Some(p) => PathBuf::from(p),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("target/jsbsim-venv/bin/python"),
    };
    if !p.exists() {
        return None;
    }
    let ok = Command::new(&p)
        .args(["-c", "import jsbsim; assert jsbsim.__version__ == '1.3.3'"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    ok.then_some(p)
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn rel(a: &[f64; 3], b: &[f64], floor: f64) -> f64 {
    let size = (b.iter().map(|x| x * x).sum::<f64>()).sqrt().max(floor);
    (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max) / size
}

struct Row {
    name: String,
    status: String,
    force_err: f64,
    moment_err: f64,
    mass_err: f64,
    cases: usize,
    pss: String,
}

/// The one setting of the table: Mach 0.5 at 10,000 ft, 1-g trim, the file's
/// loaded mass. PSS count at the trim elevator and zero aileron, and whether
/// the basic solution jumps as the aileron goes from 0 to 30 deg (the paper's
/// range).
const SETTING_MACH: f64 = 0.5;
const SETTING_H_FT: f64 = 10_000.0;

fn pss_summary(file: JsbsimFile) -> Result<String, String> {
    let cond = Condition {
        mach: Some(SETTING_MACH),
        altitude_ft: SETTING_H_FT,
        ..Condition::default()
    };
    let aero = JsbsimAero::new(file, &cond).map_err(|e| e.to_string())?;
    let no_alpha_table = jumpcalc::import::AeroModel::alpha_breakpoints_rad(&aero).len() < 2;
    let v = aero.air.v_fps;
    let opts = ReduceOptions {
        condition: jumpcalc::import::Condition {
            v_fps: v,
            h_ft: Some(SETTING_H_FT),
            qbar_psf: None,
            mach: Some(SETTING_MACH),
        },
        elevator: Elevator::Trim,
        // files without alpha tables (X15): rows every 2.5 deg
        alpha_grid_deg: no_alpha_table.then(|| (0..=24).map(|k| -10.0 + 2.5 * k as f64).collect()),
        ..ReduceOptions::default()
    };
    let red = reduce(&aero, &opts).map_err(|e| format!("not reduced: {e}"))?;
    let de = red.trim_deg.map(|t| t.1).unwrap_or(0.0);
    let ac = red.aircraft;
    let po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..PssOptions::default()
    };
    let set = jumpcalc::pss::find_all(
        &ac.model,
        &ac.defaults,
        &Controls::from_deg(de, 0.0, 0.0),
        &po,
    )
    .map_err(|e| format!("PSS: {e}"))?;
    let so = SweepOptions {
        swept: Swept::Aileron,
        from_deg: 0.0,
        to_deg: 30.0,
        step_deg: 1.0,
        pss: po,
        ..SweepOptions::default()
    };
    let jump = match jumpcalc::branch::sweep(
        &ac.model,
        &ac.defaults,
        &Controls::from_deg(de, 0.0, 0.0),
        &so,
    ) {
        Ok(r) => match r.critical.jumps.first() {
            Some(j) => format!("jumps at da {:.2} deg", j.control_deg),
            None => "no jump in 0..30 deg".into(),
        },
        Err(e) => format!("sweep: {e}"),
    };
    Ok(format!(
        "trim de {de:.2} deg; {} PSS at da 0{}; {jump}",
        set.states.len(),
        if no_alpha_table {
            " (alpha rows every 2.5 deg: no alpha table)"
        } else {
            ""
        }
    ))
}

fn check_aircraft(file: &JsbsimFile, entry: &Value) -> Result<(f64, f64, f64, usize), String> {
    let g = file.metrics.geometry;
    let mass = file.mass.total();
    let (mut fe, mut me, mut mse) = (0.0f64, 0.0f64, 0.0f64);
    let cases = entry["cases"].as_array().cloned().unwrap_or_default();
    for (k, case) in cases.iter().enumerate() {
        let pr = &case["primary"];
        let fs = FlightState {
            alpha_rad: num(&pr["alpha_rad"]),
            beta_rad: num(&pr["beta_rad"]),
            vt_fps: num(&pr["vt_fps"]),
            qbar_psf: num(&pr["qbar_psf"]),
            rho_slugft3: num(&pr["rho_slugft3"]),
            mach: num(&pr["mach"]),
            h_sl_ft: num(&pr["h_sl_ft"]),
            p_radps: num(&pr["p_radps"]),
            q_radps: num(&pr["q_radps"]),
            r_radps: num(&pr["r_radps"]),
            alphadot_radps: num(&pr["alphadot_radps"]),
            betadot_radps: num(&pr["betadot_radps"]),
            weight_lbs: num(&pr["weight_lbs"]),
        };
        let mut vals = vec![0.0; file.props.len()];
        for (i, name) in file.props.names().iter().enumerate() {
            vals[i] = match derived(name, &fs, &g) {
                // metrics/*, velocities, alpha in degrees ... computed by the reader
                Some(x) => x,
                None => case["props"]
                    .get(name)
                    .map(num)
                    .ok_or_else(|| format!("case {k}: JSBSim did not report `{name}`"))?,
            };
        }
        let f = file.evaluate(&vals, fs.alpha_rad, fs.beta_rad, &mass.cg_in);
        let jf: Vec<f64> = case["forces"].as_array().unwrap().iter().map(num).collect();
        let jm: Vec<f64> = case["moments"]
            .as_array()
            .unwrap()
            .iter()
            .map(num)
            .collect();
        fe = fe.max(rel(&f.force_lbs, &jf, 1e-6));
        me = me.max(rel(&f.moment_lbsft, &jm, 1e-6));
        let m = &case["mass"];
        let cg = [
            num(&m["inertia/cg-x-in"]),
            num(&m["inertia/cg-y-in"]),
            num(&m["inertia/cg-z-in"]),
        ];
        let w = num(&m["inertia/weight-lbs"]);
        let inertia = [
            num(&m["inertia/ixx-slugs_ft2"]),
            num(&m["inertia/iyy-slugs_ft2"]),
            num(&m["inertia/izz-slugs_ft2"]),
        ];
        let mine = [mass.j[0][0], mass.j[1][1], mass.j[2][2]];
        let scale = inertia.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(1e-9);
        let cg_scale = cg.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        mse = mse
            .max((mass.weight_lbs - w).abs() / w.abs().max(1e-9))
            .max(rel(&mass.cg_in, &cg, cg_scale))
            .max(rel(&mine, &inertia, scale))
            // JSBSim reports the tensor element J13 (minus the product Ixz).
            .max((mass.j[0][2] - num(&m["inertia/ixz-slugs_ft2"])).abs() / scale);
    }
    if mse > TOL {
        println!(
            "mass of {}: weight {} cg {:?} J {:?}; JSBSim {}",
            file.name, mass.weight_lbs, mass.cg_in, mass.j, cases[0]["mass"]
        );
    }
    Ok((fe, me, mse, cases.len()))
}

#[test]
fn agrees_with_jsbsim_for_every_aircraft_of_the_package() {
    let Some(py) = python() else {
        println!("skipped: not present (jsbsim 1.3.3 venv; run scripts/jsbsim-check.sh)");
        return;
    };
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("jsbsim-cases.json");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/jsbsim_cases.py");
    let st = Command::new(&py)
        .arg(&script)
        .arg(&out)
        .arg("30")
        .output()
        .expect("run jsbsim_cases.py");
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let data: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    for entry in data["aircraft"].as_array().unwrap() {
        let name = entry["name"].as_str().unwrap_or("").to_string();
        let path = entry["file"].as_str().unwrap_or("");
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let mut row = Row {
            name: name.clone(),
            status: String::new(),
            force_err: f64::NAN,
            moment_err: f64::NAN,
            mass_err: f64::NAN,
            cases: 0,
            pss: String::new(),
        };
        match jsbsim::parse(&text, &format!("{name}.xml")) {
            Err(e) => {
                assert!(
                    matches!(e.kind(), "XmlError" | "LimitExceeded" | "InvalidValue"),
                    "{name}: {e}"
                );
                row.status = format!("refused: {e}");
            }
            Ok(file) => {
                if let Some(err) = entry.get("jsbsim_error") {
                    row.status = format!("JSBSim itself fails: {err}");
                } else {
                    match check_aircraft(&file, entry) {
                        Err(e) => {
                            failures.push(format!("{name}: {e}"));
                            row.status = format!("error: {e}");
                        }
                        Ok((fe, me, mse, n)) => {
                            row.force_err = fe;
                            row.moment_err = me;
                            row.mass_err = mse;
                            row.cases = n;
                            let ok = fe <= TOL && me <= TOL;
                            row.status = if ok {
                                "agrees".into()
                            } else {
                                "DISAGREES".into()
                            };
                            if !ok {
                                failures.push(format!("{name}: force {fe:.3e}, moment {me:.3e}"));
                            }
                            row.pss = pss_summary(file).unwrap_or_else(|e| e);
                        }
                    }
                }
            }
        }
        rows.push(row);
    }
    let mut md = String::from(
        "| aircraft | cases | max force error | max moment error | mass/cg/inertia error | result | PSS at Mach 0.5, 10,000 ft, 1-g trim |\n|---|---|---|---|---|---|---|\n",
    );
    for r in &rows {
        md.push_str(&format!(
            "| {} | {} | {:.1e} | {:.1e} | {:.1e} | {} | {} |\n",
            r.name,
            r.cases,
            r.force_err,
            r.moment_err,
            r.mass_err,
            r.status.replace('|', "/"),
            r.pss.replace('|', "/")
        ));
    }
    let table = Path::new(env!("CARGO_TARGET_TMPDIR")).join("jsbsim-agreement.md");
    std::fs::write(&table, &md).unwrap();
    println!("{md}\nwritten to {}", table.display());
    assert!(failures.is_empty(), "{failures:#?}");
}
