//! Options shared by the subcommands: the aircraft and the analysis settings.

use super::args::Args;
use jumpcalc::model::{Gravity, Kinematics, ModelOptions};
use jumpcalc::pss::PssOptions;
use jumpcalc::{Aircraft, Error, Result};

/// `--aircraft` is a preset name or a file path (JSON; `.csv` needs `--meta`; a model
/// file `.dml`/`.xml` is imported with the condition and mass options, see `import`).
pub fn load_aircraft(args: &Args) -> Result<Aircraft> {
    let a = args
        .get("aircraft")
        .unwrap_or(jumpcalc::presets::DEFAULT_PRESET);
    load_aircraft_from(a, args)
}

/// [`load_aircraft`] for the aircraft `a` (a preset name or a path); a model
/// file takes its condition and mass options from `args`.
pub fn load_aircraft_from(a: &str, args: &Args) -> Result<Aircraft> {
    if let Some(text) = jumpcalc::presets::preset(a) {
        return jumpcalc::parse_aircraft(text);
    }
    let text = std::fs::read_to_string(a).map_err(|e| {
        Error::option(
            "--aircraft",
            format!(
                "`{a}` is neither a preset ({}) nor a readable file: {e}",
                jumpcalc::presets::preset_names().join(", ")
            ),
        )
    })?;
    if let Some(red) = super::import::load_reduced(a, &text, args)? {
        // the self-check and warnings reach the terminal on every command
        for w in &red.warnings {
            eprintln!("jumpcalc: WARNING: {w}");
        }
        if let Some(n) = red.aircraft.notes.iter().find(|n| n.contains("self-check")) {
            eprintln!("jumpcalc: {a}: {n}");
        }
        return Ok(red.aircraft);
    }
    if a.to_ascii_lowercase().ends_with(".csv") {
        let meta_path = args.require("meta")?;
        let meta_text = std::fs::read_to_string(meta_path)
            .map_err(|e| Error::option("--meta", format!("cannot read `{meta_path}`: {e}")))?;
        let meta = jumpcalc::aircraft::CsvMeta::from_json(&meta_text)?;
        return jumpcalc::aircraft::parse_coefficient_csv(&text, &meta);
    }
    jumpcalc::parse_aircraft(&text)
}

/// Model options: the aircraft file's defaults, overridden by the command line.
pub fn model_options(args: &Args, ac: &Aircraft) -> Result<ModelOptions> {
    let mut o = ac.defaults;
    if args.flag("qr") {
        o.qr_term = true;
    }
    if args.flag("no-qr") {
        o.qr_term = false;
    }
    if let Some(k) = args.get("kinematics") {
        o.kinematics = match k {
            "exact" => Kinematics::Exact,
            "small_angle" | "small-angle" => Kinematics::SmallAngle,
            _ => {
                return Err(Error::option(
                    "--kinematics",
                    format!("`{k}`: use exact or small_angle"),
                ))
            }
        };
    }
    if let Some(g) = args.get("gravity") {
        o.gravity = match g {
            "varying" => Gravity::Varying,
            "constant" => Gravity::Constant,
            "none" => Gravity::None,
            _ => {
                return Err(Error::option(
                    "--gravity",
                    format!("`{g}`: use varying, constant or none"),
                ))
            }
        };
    }
    if let Some(t) = args.number("theta0")? {
        o.theta0_deg = t;
    }
    Ok(o)
}

/// PSS search options from the aircraft and the command line.
pub fn pss_options(args: &Args, ac: &Aircraft) -> Result<PssOptions> {
    let mut po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    if let Some(v) = args.number("alpha-min")? {
        po.alpha_range_deg.0 = v;
    }
    if let Some(v) = args.number("alpha-max")? {
        po.alpha_range_deg.1 = v;
    }
    if let Some(v) = args.number("alpha-step")? {
        po.alpha_step_deg = v;
    }
    if let Some(v) = args.number("p-max")? {
        po.p_max_radps = v;
    }
    if args.flag("paper-matrix") {
        po.stability.paper_matrix = true;
    }
    if let Some(v) = args.number("slight-growth")? {
        po.stability.slight_growth_per_s = v;
    }
    if let Some((lo, hi)) = ac.table_limits_deg {
        if po.alpha_range_deg.0 < lo || po.alpha_range_deg.1 > hi {
            return Err(Error::option(
                "--alpha-min/--alpha-max",
                format!(
                    "the aircraft's tables cover alpha {lo}..{hi} deg and it does not allow extrapolation"
                ),
            ));
        }
    }
    po.validate()?;
    Ok(po)
}
