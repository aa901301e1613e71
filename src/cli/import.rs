//! `jumpcalc import` and `--aircraft MODEL.dml|MODEL.xml` on every command:
//! a third-party aerodynamic model file read by its importer and reduced to
//! an aircraft by the shared reduction (`jumpcalc::import::reduce`) at the
//! flight condition and mass given by the options below. The options are the
//! same for every model format.

use super::args::{parse_number, parse_range, Args};
use jumpcalc::daveml::aero::{DaveAero, DaveOptions};
use jumpcalc::import::{
    reduce, AeroModel, Condition, Elevator, MassGeometry, ReduceOptions, Reduced,
};
use jumpcalc::{Error, Result};

/// The model-file formats the importers read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelFormat {
    DaveMl,
    JsBSim,
}

/// `Some(format)` when `path` names a model file (by extension, and for
/// `.xml` by its root element).
pub fn model_format(path: &str, text: &str) -> Option<ModelFormat> {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".dml") {
        return Some(ModelFormat::DaveMl);
    }
    if lower.ends_with(".xml") {
        let head: String = text.chars().take(4096).collect();
        if head.contains("<DAVEfunc") {
            return Some(ModelFormat::DaveMl);
        }
        return Some(ModelFormat::JsBSim);
    }
    None
}

/// The importer of each format: one match arm per format.
fn read_model(
    format: ModelFormat,
    path: &str,
    text: &str,
    args: &Args,
) -> Result<Box<dyn AeroModel>> {
    match format {
        ModelFormat::DaveMl => {
            let opts = DaveOptions {
                map: pairs(args, "map")?.into_iter().collect(),
                set: pairs(args, "set")?
                    .into_iter()
                    .map(|(k, v)| parse_number("set", &v).map(|x| (k, x)))
                    .collect::<Result<Vec<_>>>()?,
                file_name: file_name(path),
            };
            Ok(Box::new(DaveAero::from_text(text, &opts)?))
        }
        ModelFormat::JsBSim => Err(Error::option(
            "--aircraft",
            format!("`{path}`: JSBSim models are not read by this build"),
        )),
    }
}

fn file_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or_else(|| path.to_string(), |s| s.to_string_lossy().into_owned())
}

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

/// The reduction's options from the command line.
pub fn reduce_options(args: &Args) -> Result<ReduceOptions> {
    let v = args.require("v-fps")?;
    let g = args.number("g-fps2")?;
    let mut mass = MassGeometry {
        s_ft2: args.number("s-ft2")?,
        b_ft: args.number("b-ft")?,
        cbar_ft: args.number("cbar-ft")?,
        weight_lb: args.number("weight-lb")?,
        g_fps2: g,
        ix_slugft2: args.number("ixx-slugft2")?,
        iy_slugft2: args.number("iyy-slugft2")?,
        iz_slugft2: args.number("izz-slugft2")?,
        ixz_slugft2: args.number("ixz-slugft2")?,
    };
    if let Some(m) = args.number("mass-slug")? {
        if mass.weight_lb.is_some() {
            return Err(Error::option(
                "--mass-slug",
                "give --mass-slug or --weight-lb, not both",
            ));
        }
        mass.weight_lb = Some(m * g.unwrap_or(jumpcalc::aircraft::G_DEFAULT));
    }
    let elevator = match args.get("de0-deg") {
        None | Some("trim") => Elevator::Trim,
        Some(s) => Elevator::Deg(parse_number("de0-deg", s)?),
    };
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
            let dir = if b > a { 1.0 } else { -1.0 };
            let mut g: Vec<f64> = (0..n).map(|k| a + dir * h * k as f64).collect();
            g.sort_by(f64::total_cmp);
            Some(g)
        }
    };
    Ok(ReduceOptions {
        condition: Condition {
            v_fps: parse_number("v-fps", v)?,
            h_ft: args.number("h-ft")?,
            qbar_psf: args.number("qbar-psf")?,
            mach: args.number("mach")?,
        },
        mass,
        elevator,
        alpha_grid_deg,
        theta0_deg: args.number("theta0")?,
        name: args.get("name").map(str::to_string),
        ..ReduceOptions::default()
    })
}

/// Read and reduce a model file; prints nothing.
pub fn load_reduced(path: &str, text: &str, args: &Args) -> Result<Option<Reduced>> {
    let Some(format) = model_format(path, text) else {
        return Ok(None);
    };
    let model = read_model(format, path, text, args)?;
    let opts = reduce_options(args)?;
    reduce(model.as_ref(), &opts).map(Some)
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
