//! The gallery of historic roll-coupling aircraft from the `jsbsim` 1.3.3
//! package (issue 22 item 7): each file reduced at a stated condition is
//! shipped in `data/jsbsim_gallery/` with its provenance, and its branch
//! diagram in `docs/jsbsim-gallery/`. This test re-reduces the package's XML
//! (never copied into the repository) and checks that the shipped files are
//! what the reader and the reduction give today; with `JUMPCALC_REGENERATE=1`
//! it writes them. Without the package it prints "skipped: not present".

use jumpcalc::import::{import_model, ImportOptions};
use jumpcalc::model::{Controls, DEG};
use jumpcalc::plot::{line_plot_svg, LineStyle, PlotSpec, Series};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

struct Entry {
    key: &'static str,
    /// `aircraft/<this>` in the package.
    file: &'static str,
    mach: f64,
    h_ft: f64,
    /// Elevator of the sweep (deg).
    de_deg: Option<f64>,
    alpha_grid_deg: Option<(f64, f64, f64)>,
    what: &'static str,
}

const GALLERY: [Entry; 2] = [
    Entry {
        key: "f104",
        file: "f104/f104.xml",
        mach: 0.9,
        h_ft: 30_000.0,
        de_deg: Some(2.0),
        alpha_grid_deg: None,
        what: "F-104C at Mach 0.9, 30,000 ft, elevator +2 deg (pushed over from the 1-g trim at -4.84 deg)",
    },
    Entry {
        key: "x15",
        file: "X15/X15.xml",
        mach: 2.0,
        h_ft: 60_000.0,
        de_deg: Some(-5.16),
        alpha_grid_deg: Some((-10.0, 30.0, 2.5)),
        what: "X-15 at Mach 2, 60,000 ft, elevator -5.16 deg (its 1-g trim; alpha rows every 2.5 deg: the file has no alpha tables)",
    },
];

fn package_aircraft_dir() -> Option<PathBuf> {
    let py = match std::env::var_os("JUMPCALC_JSBSIM_PYTHON") {
        Some(p) => PathBuf::from(p),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("target/jsbsim-venv/bin/python"),
    };
    let out = Command::new(py)
        .args(["-c", "import jsbsim; assert jsbsim.__version__ == '1.3.3'; print(jsbsim.get_default_root_dir())"])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let root = String::from_utf8_lossy(&out.stdout).trim().to_string();
    Some(Path::new(&root).join("aircraft"))
}

fn reduce(e: &Entry, text: &str) -> (Value, f64) {
    let mut opts = ImportOptions {
        mach: Some(e.mach),
        h_ft: Some(e.h_ft),
        alpha_grid_deg: e.alpha_grid_deg.map(|(a, b, h)| {
            let n = ((b - a) / h).round() as usize;
            (0..=n).map(|k| a + h * k as f64).collect()
        }),
        ..ImportOptions::default()
    };
    opts.name = None;
    let red = import_model(e.file, text, &opts).unwrap().unwrap();
    let de = e.de_deg.unwrap_or_else(|| red.trim_deg.unwrap().1);
    let mut file = red.file.clone();
    file["source"] = Value::String(format!(
        "JSBSim aircraft file aircraft/{} of the jsbsim 1.3.3 package on PyPI (JSBSim-Team/jsbsim, LGPL-2.1; the file itself is not copied here), reduced by jumpcalc import at Mach {}, {} ft with the file's loaded mass: {}",
        e.file, e.mach, e.h_ft, e.what
    ));
    (file, de)
}

fn diagram(e: &Entry, file: &Value, de: f64) -> (String, String) {
    let text = serde_json::to_string(file).unwrap();
    let ac = jumpcalc::aircraft::parse_aircraft(&text).unwrap();
    let so = jumpcalc::branch::SweepOptions {
        from_deg: 0.0,
        to_deg: 30.0,
        step_deg: 0.5,
        pss: jumpcalc::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    let base = Controls::from_deg(de, 0.0, 0.0);
    let r = jumpcalc::branch::sweep(&ac.model, &ac.defaults, &base, &so).unwrap();
    let rep = jumpcalc::report::SweepReport::new(&base, &r);
    let mut spec = PlotSpec::new(
        &format!("{}: de {de:.2} deg", ac.name),
        "aileron deflection da (deg)",
        "roll rate p (rad/s)",
    );
    for c in &rep.curves {
        spec.series.push(Series {
            name: if c.basic {
                "basic solution".into()
            } else {
                format!("curve {}", c.number)
            },
            points: c
                .points
                .iter()
                .map(|p| (p.control_deg, p.p_radps))
                .collect(),
            style: if c.basic {
                LineStyle::Solid
            } else {
                LineStyle::Dashed
            },
            colour: Some(if c.basic { 0 } else { 1 }),
            label: Some(c.number.to_string()),
            marker: None,
        });
    }
    let svg = line_plot_svg(&spec).unwrap();
    let summary = match r.critical.jumps.first() {
        Some(j) => format!(
            "the basic solution jumps at da = {:.2} deg (p {:.2} rad/s, alpha {:.1} deg)",
            j.control_deg,
            j.basic_at_fold.state.p,
            j.basic_at_fold.state.alpha / DEG
        ),
        None => "no jump of the basic solution in 0..30 deg".into(),
    };
    let _ = e;
    (svg, summary)
}

#[test]
fn gallery_files_are_what_the_package_gives() {
    let Some(dir) = package_aircraft_dir() else {
        println!("skipped: not present (jsbsim 1.3.3 venv; run scripts/jsbsim-check.sh)");
        return;
    };
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let regenerate = std::env::var_os("JUMPCALC_REGENERATE").is_some();
    for e in &GALLERY {
        let text = std::fs::read_to_string(dir.join(e.file)).unwrap();
        let (file, de) = reduce(e, &text);
        let (svg, summary) = diagram(e, &file, de);
        println!("{}: {summary}", e.key);
        let json_path = repo.join(format!("data/jsbsim_gallery/{}.json", e.key));
        let svg_path = repo.join(format!("docs/jsbsim-gallery/{}.svg", e.key));
        let text_out = serde_json::to_string_pretty(&file).unwrap() + "\n";
        if regenerate {
            std::fs::create_dir_all(json_path.parent().unwrap()).unwrap();
            std::fs::create_dir_all(svg_path.parent().unwrap()).unwrap();
            std::fs::write(&json_path, &text_out).unwrap();
            std::fs::write(&svg_path, &svg).unwrap();
            continue;
        }
        let shipped: Value =
            serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
        let fresh: Value = serde_json::from_str(&text_out).unwrap();
        assert_eq!(
            shipped, fresh,
            "{}: regenerate with JUMPCALC_REGENERATE=1",
            e.key
        );
    }
}

#[test]
fn shipped_gallery_files_load_and_jump() {
    // Needs no package: the shipped files themselves.
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (e, want_jump) in GALLERY.iter().zip([true, true]) {
        let p = repo.join(format!("data/jsbsim_gallery/{}.json", e.key));
        let text = std::fs::read_to_string(&p).unwrap();
        let file: Value = serde_json::from_str(&text).unwrap();
        assert!(file["source"].as_str().unwrap().contains("jsbsim 1.3.3"));
        let de = e.de_deg.unwrap_or(0.0);
        let (_, summary) = diagram(e, &file, de);
        assert_eq!(summary.contains("jumps"), want_jump, "{}: {summary}", e.key);
    }
}
