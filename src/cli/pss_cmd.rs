//! `jumpcalc pss`, `jumpcalc sweep`, `jumpcalc check`.

use super::args::Args;
use super::common::{controls, load_aircraft, pss_request, range_numbers};
use jumpcalc::api::SweepRequest;
use jumpcalc::report::PssSetReport;
use jumpcalc::{Error, Result};
use std::fmt::Write;

pub const FLAGS: &[&str] = &[
    "qr",
    "no-qr",
    "json",
    "csv",
    "paper-matrix",
    "raw",
    "cycles",
];

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))
}

pub fn pss(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mut req = pss_request(&args, &ac)?;
    let (fixed, ranges) = controls(&args)?;
    if let Some((i, _)) = ranges.first() {
        return Err(Error::option(
            format!("--{}", ["de", "da", "dr"][*i]),
            "is a number here (a range is for `sweep`)",
        ));
    }
    [req.de_deg, req.da_deg, req.dr_deg] = fixed;
    if req.de_deg.is_some() && req.da_deg.is_none() {
        return Err(Error::option("--da", "is required"));
    }
    let json = args.flag("json");
    args.finish()?;
    let p = req.resolve(&ac)?;
    let (mo, u) = (p.model, p.controls);
    let (de, da, dr) = (
        req.de_deg.unwrap_or(0.0),
        req.da_deg.unwrap_or(0.0),
        req.dr_deg.unwrap_or(0.0),
    );
    let set = jumpcalc::pss::find_all(&ac.model, &mo, &u, &p.options)?;
    let rep = PssSetReport::new(&u, &set);
    // mode names of each PSS's eigenvalues (exact stability matrix), same order as rep.states
    let modes: Vec<_> = set
        .states
        .iter()
        .map(|p| jumpcalc::cycles::modes::pss_modes(&ac.model, &mo, &p.state, &u))
        .collect();
    if json {
        let mut v = serde_json::to_value(&rep)
            .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))?;
        if let Some(states) = v.get_mut("states").and_then(|s| s.as_array_mut()) {
            for (s, m) in states.iter_mut().zip(&modes) {
                if let Some(o) = s.as_object_mut() {
                    o.insert(
                        "modes".into(),
                        serde_json::to_value(m).unwrap_or(serde_json::Value::Null),
                    );
                }
            }
        }
        return to_json(&v);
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
    for (i, p) in rep.states.iter().enumerate() {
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
        if let Some(ms) = modes.get(i) {
            let names: Vec<String> = ms
                .iter()
                .filter(|m| m.im_radps >= 0.0)
                .map(|m| {
                    let what = if m.name == "coupled" {
                        format!("coupled({})", m.dominant.join(","))
                    } else {
                        m.name.to_string()
                    };
                    if m.im_radps > 0.0 {
                        format!("{what} {:.3}+-{:.3}i", m.re_per_s, m.im_radps)
                    } else {
                        format!("{what} {:.3}", m.re_per_s)
                    }
                })
                .collect();
            let _ = writeln!(s, "{:>12}modes: {}", "", names.join("; "));
        }
    }
    Ok(s)
}

pub fn sweep(argv: &[String]) -> Result<String> {
    use jumpcalc::branch::Swept;
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mut req = SweepRequest::from_pss(pss_request(&args, &ac)?);
    let json = args.flag("json");
    req.cycles = args.flag("cycles");
    // exactly one control is a range FROM:TO:STEP (default da 0:30:0.5)
    let (fixed, ranges) = controls(&args)?;
    if let Some((i, _)) = ranges.get(1) {
        return Err(Error::option(
            format!("--{}", ["de", "da", "dr"][*i]),
            "only one control may be swept",
        ));
    }
    [req.de_deg, req.da_deg, req.dr_deg] = fixed;
    if let Some((i, parts)) = ranges.first() {
        let (a, b, h) = range_numbers("", parts, true)?;
        req.swept = Some([Swept::Elevator, Swept::Aileron, Swept::Rudder][*i]);
        (req.from_deg, req.to_deg, req.step_deg) = (Some(a), Some(b), Some(h));
    }
    args.finish()?;
    let p = req.resolve(&ac)?;
    let (mo, base, (so, co)) = (p.model, p.controls, p.options);
    let (from, to, h) = (so.from_deg, so.to_deg, so.step_deg);
    let r = jumpcalc::branch::sweep(&ac.model, &mo, &base, &so)?;
    let rep = jumpcalc::report::SweepReport::new(&base, &r);
    let cyc = match co {
        Some(co) => Some(jumpcalc::cycles::aircraft::sweep_cycles(
            &ac.model, &mo, &base, &so, &r, &co,
        )?),
        None => None,
    };
    if json {
        return match &cyc {
            None => to_json(&rep),
            Some(c) => to_json(&serde_json::json!({ "sweep": rep, "cycles": c })),
        };
    }
    let mut s = String::new();
    let c = rep.swept_control;
    let _ = writeln!(
        s,
        "{}: {c} from {from} to {to} step {h} deg; {} curves",
        ac.name,
        rep.curves.len()
    );
    for b in &rep.curves {
        if let (Some(f), Some(l)) = (b.points.first(), b.points.last()) {
            let _ = writeln!(
                s,
                "  curve {}{}: {c} {:.3} -> {:.3} deg, p {:.3} -> {:.3} rad/s, alpha {:.2} -> {:.2} deg",
                b.number,
                if b.basic { " (basic)" } else { "" },
                f.control_deg,
                l.control_deg,
                f.p_radps,
                l.p_radps,
                f.alpha_deg,
                l.alpha_deg
            );
        }
    }
    for j in &rep.critical.jumps {
        let _ = writeln!(
            s,
            "JUMP: the basic solution ends at {c} = {:.6} deg (p {:.3} rad/s, alpha {:.2} deg)",
            j.control_deg, j.basic_at_fold.p_radps, j.basic_at_fold.alpha_deg
        );
        if j.destinations.is_empty() {
            let _ = writeln!(
                s,
                "  no stable or slightly unstable PSS beyond it: irregular motion expected"
            );
        }
        for (n, d) in &j.destinations {
            let _ = writeln!(
                s,
                "  candidate destination: curve {n}, p {:.3} rad/s, alpha {:.2} deg, beta {:.2} deg ({:?})",
                d.p_radps, d.alpha_deg, d.beta_deg, d.stability
            );
        }
    }
    if rep.critical.jumps.is_empty() {
        let _ = writeln!(s, "no fold of the basic solution in the range");
    }
    for f in &rep.critical.folds {
        let _ = writeln!(
            s,
            "fold at {c} = {:.6} deg between curves {} and {} ({:?})",
            f.control_deg, f.curves.0, f.curves.1, f.kind
        );
    }
    for t in &rep.critical.stability_changes {
        let _ = writeln!(
            s,
            "stability change on curve {} at {c} = {:.4} deg: {:?} -> {:?} ({:?})",
            t.curve, t.control_deg, t.from, t.to, t.kind
        );
    }
    if let Some(ca) = &rep.critical.closest_approach {
        let _ = writeln!(
            s,
            "closest approach of the basic solution: {:.3} (normalised) to curve {} at {c} = {:.2} deg",
            ca.distance, ca.other_curve, ca.control_deg
        );
    }
    for w in &rep.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    if let Some(c) = &cyc {
        super::cycles_text::write(&mut s, c, rep.swept_control);
    }
    Ok(s)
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
