//! `jumpcalc pss`, `jumpcalc sweep`, `jumpcalc check`.

use super::args::Args;
use super::common::{load_aircraft, model_options, pss_options};
use jumpcalc::model::Controls;
use jumpcalc::report::PssSetReport;
use jumpcalc::{Error, Result};
use std::fmt::Write;

pub const FLAGS: &[&str] = &["qr", "no-qr", "json", "csv", "paper-matrix", "raw"];

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))
}

pub fn pss(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mo = model_options(&args, &ac)?;
    let po = pss_options(&args, &ac)?;
    let de = args
        .number("de")?
        .ok_or_else(|| Error::option("--de", "is required"))?;
    let da = args
        .number("da")?
        .ok_or_else(|| Error::option("--da", "is required"))?;
    let dr = args.number_or("dr", 0.0)?;
    let json = args.flag("json");
    args.finish()?;
    let u = Controls::from_deg(de, da, dr);
    let set = jumpcalc::pss::find_all(&ac.model, &mo, &u, &po)?;
    let rep = PssSetReport::new(&u, &set);
    if json {
        return to_json(&rep);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: de = {de} deg, da = {da} deg, dr = {dr} deg, qr term {}: {} PSS ({} stable)",
        ac.name,
        if mo.qr_term { "kept" } else { "neglected" },
        rep.count,
        rep.stable_count
    );
    let _ = writeln!(
        s,
        "{:>10} {:>10} {:>10} {:>10} {:>10}  {:<12} {:>10} {:>9}",
        "p_radps", "alpha_deg", "beta_deg", "q_radps", "r_radps", "stability", "max_re", "residual"
    );
    for p in &rep.states {
        let _ = writeln!(
            s,
            "{:>10.4} {:>10.3} {:>10.3} {:>10.4} {:>10.4}  {:<12} {:>10.4} {:>9.1e}",
            p.p_radps,
            p.alpha_deg,
            p.beta_deg,
            p.q_radps,
            p.r_radps,
            format!("{:?}", p.stability).to_lowercase(),
            p.max_real_part_per_s,
            p.residual
        );
    }
    Ok(s)
}

pub fn sweep(_argv: &[String]) -> Result<String> {
    Err(Error::option("sweep", "not available yet"))
}

pub fn check(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let json = args.flag("json");
    args.finish()?;
    let m = &ac.model;
    if json {
        let v = serde_json::json!({
            "name": ac.name,
            "source": ac.source,
            "alpha_range_deg": [ac.alpha_range_deg.0, ac.alpha_range_deg.1],
            "table_limits_deg": ac.table_limits_deg.map(|(a, b)| [a, b]),
            "principal_axis_rotation_deg": ac.principal_axis_rotation_deg,
            "Jx": m.jx, "Jy": m.jy, "Jz": m.jz, "g_over_V_per_s": m.g_over_v,
            "notes": ac.notes,
        });
        return to_json(&v);
    }
    let mut s = String::new();
    let _ = writeln!(s, "OK: {}", ac.name);
    if !ac.source.is_empty() {
        let _ = writeln!(s, "source: {}", ac.source);
    }
    let _ = writeln!(
        s,
        "alpha range {} .. {} deg; Jx = {:.4}, Jy = {:.4}, Jz = {:.4}, g/V = {:.5} 1/s",
        ac.alpha_range_deg.0, ac.alpha_range_deg.1, m.jx, m.jy, m.jz, m.g_over_v
    );
    if let Some(e) = ac.principal_axis_rotation_deg {
        let _ = writeln!(s, "principal axes: rotated by {e:.4} deg from body axes");
    }
    if ac.notes.is_empty() {
        let _ = writeln!(s, "assumptions: none");
    } else {
        let _ = writeln!(s, "assumptions and conversions:");
        for n in &ac.notes {
            let _ = writeln!(s, "  - {n}");
        }
    }
    Ok(s)
}
