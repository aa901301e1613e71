//! Options shared by the subcommands: the aircraft and the analysis settings.

use super::args::Args;
use jumpcalc::api::{range, PssRequest};
use jumpcalc::model::Kinematics;
use jumpcalc::{Aircraft, Error, Result};
use serde::de::Unexpected;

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

/// A number flag of a request field `field`. Any number text is taken (a
/// non-finite one is then refused by the request's checks, as the binding
/// refuses NaN); other text is refused as the binding refuses a string there.
pub fn number(args: &Args, flag: &str, field: &str) -> Result<Option<f64>> {
    args.get(flag).map(|s| number_text(field, s)).transpose()
}

/// [`number`] of a text.
pub fn number_text(field: &str, s: &str) -> Result<f64> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| not_a(field, Unexpected::Str(s), "f64"))
}

/// A count flag (a non-negative integer) of a request field.
pub fn count(args: &Args, flag: &str, field: &str) -> Result<Option<usize>> {
    let Some(s) = args.get(flag) else {
        return Ok(None);
    };
    let v = s
        .trim()
        .parse::<f64>()
        .map_err(|_| not_a(field, Unexpected::Str(s), "usize"))?;
    if v >= 0.0 && v.fract() == 0.0 && v <= 9_007_199_254_740_991.0 {
        Ok(Some(v as usize))
    } else {
        Err(not_a(field, Unexpected::Float(v), "usize"))
    }
}

/// A name flag (an enum of a request field), decoded by serde as the binding decodes it.
pub fn name<T: serde::de::DeserializeOwned>(
    args: &Args,
    flag: &str,
    field: &str,
) -> Result<Option<T>> {
    args.get(flag)
        .map(|s| {
            serde_json::from_value(serde_json::Value::String(s.to_string()))
                .map_err(|e| range::decode_error(field, e))
        })
        .transpose()
}

/// The decode error the binding gives for a value `got` where `expected` is wanted.
fn not_a(field: &str, got: Unexpected, expected: &str) -> Error {
    range::decode_error(
        field,
        <serde_json::Error as serde::de::Error>::invalid_type(got, &expected),
    )
}

/// The shared request fields (model options and PSS search; controls are the
/// command's) from the common flags: --qr/--no-qr, --kinematics, --gravity,
/// --theta0, --alpha-min/--alpha-max (the other end the aircraft's),
/// --alpha-step, --p-max, --paper-matrix, --slight-growth.
pub fn pss_request(args: &Args, ac: &Aircraft) -> Result<PssRequest> {
    let mut r = PssRequest::default();
    if args.flag("qr") {
        r.qr_term = Some(true);
    }
    if args.flag("no-qr") {
        r.qr_term = Some(false);
    }
    r.kinematics = match args.get("kinematics") {
        Some("small-angle") => Some(Kinematics::SmallAngle),
        _ => name(args, "kinematics", "kinematics")?,
    };
    r.gravity = name(args, "gravity", "gravity")?;
    r.theta0_deg = number(args, "theta0", "theta0_deg")?;
    let lo = number(args, "alpha-min", "alpha_range_deg[0]")?;
    let hi = number(args, "alpha-max", "alpha_range_deg[1]")?;
    if lo.is_some() || hi.is_some() {
        r.alpha_range_deg = Some((
            lo.unwrap_or(ac.alpha_range_deg.0),
            hi.unwrap_or(ac.alpha_range_deg.1),
        ));
    }
    r.alpha_step_deg = number(args, "alpha-step", "alpha_step_deg")?;
    r.p_max_radps = number(args, "p-max", "p_max_radps")?;
    if args.flag("paper-matrix") {
        r.paper_matrix = Some(true);
    }
    r.slight_growth_per_s = number(args, "slight-growth", "slight_growth_per_s")?;
    Ok(r)
}

/// --de/--da/--dr: each a number or FROM:TO:STEP (deg). The numbers (absent:
/// None) and the ranges as (control index 0 de, 1 da, 2 dr, text parts).
#[allow(clippy::type_complexity)] // one private return tuple
pub fn controls(args: &Args) -> Result<([Option<f64>; 3], Vec<(usize, [String; 3])>)> {
    let mut fixed = [None; 3];
    let mut ranges = Vec::new();
    for (i, (flag, field)) in [("de", "de_deg"), ("da", "da_deg"), ("dr", "dr_deg")]
        .iter()
        .enumerate()
    {
        let Some(v) = args.get(flag) else { continue };
        if v.contains(':') {
            let parts: Vec<&str> = v.split(':').collect();
            let [a, b, h] = parts.as_slice() else {
                return Err(Error::option(
                    format!("--{flag}"),
                    format!("`{v}` is not FROM:TO:STEP"),
                ));
            };
            ranges.push((i, [a.to_string(), b.to_string(), h.to_string()]));
        } else {
            fixed[i] = Some(number_text(field, v)?);
        }
    }
    Ok((fixed, ranges))
}

/// The parts of a range FROM:TO:STEP as numbers (fields `{prefix}from_deg`
/// ... in errors); `ordered`: FROM and TO swapped when FROM > TO.
pub fn range_numbers(prefix: &str, parts: &[String; 3], ordered: bool) -> Result<(f64, f64, f64)> {
    let a = number_text(&format!("{prefix}from_deg"), &parts[0])?;
    let b = number_text(&format!("{prefix}to_deg"), &parts[1])?;
    let h = number_text(&format!("{prefix}step_deg"), &parts[2])?;
    Ok(if ordered && a > b {
        (b, a, h)
    } else {
        (a, b, h)
    })
}
