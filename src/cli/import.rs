//! `jumpcalc import` and `--aircraft MODEL.dml|MODEL.xml` on every command:
//! a third-party aerodynamic model file read by its importer and reduced to
//! an aircraft by the shared reduction (`jumpcalc::import::reduce`) at the
//! flight condition and mass given by the options below. The options are the
//! same for every model format; the format dispatch is
//! `jumpcalc::import::read_model`.

use super::args::{parse_number, parse_range, Args};
use jumpcalc::import::De0;
use jumpcalc::import::{ImportOptions, MassGeometry, Reduced};
use jumpcalc::{Error, Result};

/// `--NAME k=v,k=v` as pairs.
fn pairs(args: &Args, name: &str) -> Result<Vec<(String, String)>> {
    let Some(s) = args.get(name) else {
        return Ok(Vec::new());
    };
    s.split(',')
        .filter(|p| !p.trim().is_empty())
        .map(|p| match p.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() => {
                Ok((k.trim().to_string(), v.trim().to_string()))
            }
            _ => Err(Error::option(
                format!("--{name}"),
                format!("`{p}` is not NAME=VALUE"),
            )),
        })
        .collect()
}

/// The import options from the command line (same names as
/// [`ImportOptions`], `-` for `_`; `--theta0` as on the other commands).
pub fn import_options(args: &Args) -> Result<ImportOptions> {
    let alpha_grid_deg = match args.get("alpha-grid-deg") {
        None => None,
        Some(s) => {
            let (a, b, h) = parse_range("alpha-grid-deg", s)?;
            let n = ((b - a).abs() / h).round() as usize + 1;
            if n > jumpcalc::import::MAX_GRID {
                return Err(Error::option(
                    "--alpha-grid-deg",
                    format!("{n} rows: too many"),
                ));
            }
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            Some((0..n).map(|k| (lo + h * k as f64).min(hi)).collect())
        }
    };
    let mut set = std::collections::BTreeMap::new();
    for (k, v) in pairs(args, "set")? {
        set.insert(k, parse_number("set", &v)?);
    }
    Ok(ImportOptions {
        v_fps: args.number("v-fps")?,
        // --alt-ft is the name issue 22 uses; --h-ft the one of every other height option
        h_ft: match (args.number("h-ft")?, args.number("alt-ft")?) {
            (Some(_), Some(_)) => {
                return Err(Error::option(
                    "--alt-ft",
                    "is another name for --h-ft: give one of them",
                ))
            }
            (h, alt) => h.or(alt),
        },
        qbar_psf: args.number("qbar-psf")?,
        mach: args.number("mach")?,
        mass: MassGeometry {
            s_ft2: args.number("s-ft2")?,
            b_ft: args.number("b-ft")?,
            cbar_ft: args.number("cbar-ft")?,
            weight_lb: args.number("weight-lb")?,
            g_fps2: args.number("g-fps2")?,
            ix_slugft2: args.number("ixx-slugft2")?,
            iy_slugft2: args.number("iyy-slugft2")?,
            iz_slugft2: args.number("izz-slugft2")?,
            ixz_slugft2: args.number("ixz-slugft2")?,
        },
        mass_slug: args.number("mass-slug")?,
        de0_deg: match args.get("de0-deg") {
            None => None,
            Some("trim") => Some(De0::Word("trim".into())),
            Some(s) => Some(De0::Deg(parse_number("de0-deg", s)?)),
        },
        theta0_deg: args.number("theta0")?,
        alpha_grid_deg,
        name: args.get("name").map(str::to_string),
        map: pairs(args, "map")?.into_iter().collect(),
        set,
    })
}

/// Read and reduce a model file (None when `path` is not one); prints nothing.
pub fn load_reduced(path: &str, text: &str, args: &Args) -> Result<Option<Reduced>> {
    if jumpcalc::import::detect(path, text).is_none() {
        return Ok(None);
    }
    jumpcalc::import::import_model(&file_name(path), text, &import_options(args)?)
}

fn file_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or_else(|| path.to_string(), |s| s.to_string_lossy().into_owned())
}

/// `jumpcalc import MODEL [options] [--out FILE] [--json]`.
pub fn run(argv: &[String]) -> Result<String> {
    let Some((path, rest)) = argv.split_first() else {
        return Err(Error::option(
            "import",
            format!("needs a model file\n\n{}", super::USAGE),
        ));
    };
    let args = Args::parse(rest, &["json"])?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::option("import", format!("cannot read `{path}`: {e}")))?;
    let Some(red) = load_reduced(path, &text, &args)? else {
        return Err(Error::option(
            "import",
            format!(
                "`{path}`: not a model file (use .dml for DAVE-ML, .xml for DAVE-ML or JSBSim)"
            ),
        ));
    };
    let out = args.get("out").map(str::to_string);
    let json = args.flag("json");
    args.finish()?;
    let file_text = red.file_text();
    if let Some(o) = &out {
        std::fs::write(o, &file_text)
            .map_err(|e| Error::option("--out", format!("cannot write `{o}`: {e}")))?;
    }
    if json {
        let v = serde_json::json!({
            "name": red.aircraft.name,
            "warnings": red.warnings,
            "notes": red.aircraft.notes,
            "trim_deg": red.trim_deg.map(|(a, d)| serde_json::json!({"alpha_deg": a, "de_deg": d})),
            "aircraft_file": if out.is_none() { red.file.clone() } else { serde_json::Value::Null },
        });
        return Ok(serde_json::to_string_pretty(&v).unwrap_or_default() + "\n");
    }
    let mut s = String::new();
    s.push_str(&format!("imported: {}\n", red.aircraft.name));
    for w in &red.warnings {
        s.push_str(&format!("WARNING: {w}\n"));
    }
    for n in red
        .aircraft
        .notes
        .iter()
        .filter(|n| !n.starts_with("WARNING: "))
    {
        s.push_str(&format!("  - {n}\n"));
    }
    match &out {
        Some(o) => s.push_str(&format!("aircraft file written to {o}\n")),
        None => {
            s.push('\n');
            s.push_str(&file_text);
        }
    }
    Ok(s)
}
