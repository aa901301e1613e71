//! DAVE-ML reader: the shared NASA files (skipped when absent) and the own fixtures.

use jumpcalc::daveml::DaveModel;
use std::path::PathBuf;

/// `../shared/data/daveml` via JUMPCALC_SHARED, ../shared, /work/shared.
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

#[test]
fn shared_files_report() {
    let Some(dir) = shared_daveml() else {
        eprintln!("skipped: not present (shared DAVE-ML files)");
        return;
    };
    for sub in [
        "Demos/F16_aero.dml",
        "Models/F-16/F16_aero.dml",
        "Models/F-16/F16_aero_latdir.dml",
        "Models/F-16/F16_aero_pitch_moment.dml",
    ] {
        let t = std::fs::read_to_string(dir.join(sub)).unwrap();
        match DaveModel::parse(&t) {
            Ok(m) => eprintln!("{sub}: {}", m.run_checks().summary()),
            Err(e) => eprintln!("{sub}: ERR {e}"),
        }
    }
    for e in std::fs::read_dir(dir.join("Examples")).unwrap() {
        let p = e.unwrap().path();
        let t = std::fs::read_to_string(&p).unwrap();
        match DaveModel::parse(&t) {
            Ok(m) => {
                let r = m.run_checks();
                eprintln!("{}: {} {:?}", p.display(), r.summary(), r.problems());
            }
            Err(e) => eprintln!("{}: ERR {e}", p.display()),
        }
    }
}
