//! `jumpcalc envelope`, `jumpcalc sensitivity`, `jumpcalc compare`.

use super::args::{parse_number, Args};
use super::common::{
    controls, count, load_aircraft, load_aircraft_from, pss_request, range_numbers,
};
use jumpcalc::api::{CompareRequest, EnvelopeRequest, PssRequest, SensitivityRequest};
use jumpcalc::branch::Swept;
use jumpcalc::envelope::{
    compare as compare_models, envelope, envelope_json, scale_parameter, sensitivity as sens,
    ControlPair, Range,
};
use jumpcalc::{Error, Result};
use std::fmt::Write;

const FLAGS: &[&str] = &[
    "qr",
    "no-qr",
    "json",
    "paper-matrix",
    "no-grid",
    "no-folds",
    "no-hopf",
    "no-fd",
];

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))
}

/// `jumpcalc envelope --da FROM:TO:STEP --de FROM:TO:STEP [--dr DEG]` (any two as ranges).
pub fn run(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mut req = EnvelopeRequest::from_pss(pss_request(&args, &ac)?);
    let json = args.flag("json");
    let (fixed, ranges) = controls(&args)?;
    [req.de_deg, req.da_deg, req.dr_deg] = fixed;
    req.max_steps = count(&args, "max-steps", "max_steps")?;
    let no_grid = args.flag("no-grid");
    req.grid_counts = Some(!no_grid);
    req.fold_curves = Some(!args.flag("no-folds"));
    req.hopf_curves = Some(!args.flag("no-hopf"));
    args.finish()?;
    let idx: Vec<usize> = ranges.iter().map(|r| r.0).collect();
    // indices: 0 de, 1 da, 2 dr
    let pair =
        match idx.as_slice() {
            [0, 1] => ControlPair::DaDe,
            [1, 2] => ControlPair::DaDr,
            [0, 2] => ControlPair::DeDr,
            _ => return Err(Error::option(
                "--da/--de/--dr",
                "exactly two of them must be ranges FROM:TO:STEP (the third a number, default 0)",
            )),
        };
    let (i1, i2) = match pair {
        ControlPair::DaDe => (1, 0),
        ControlPair::DaDr => (1, 2),
        ControlPair::DeDr => (0, 2),
    };
    let get = |i: usize, prefix: &str| -> Result<Range> {
        let Some((_, parts)) = ranges.iter().find(|r| r.0 == i) else {
            return Err(Error::option("--da/--de/--dr", "two ranges needed"));
        };
        let (a, b, h) = range_numbers(prefix, parts, true)?;
        Ok(Range::new(a, b, h))
    };
    let (c1, c2) = (get(i1, "c1.")?, get(i2, "c2.")?);
    req.pair = Some(pair);
    (req.c1, req.c2) = (Some(c1), Some(c2));
    let p = req.resolve(&ac)?;
    let (r1, r2) = (
        (c1.from_deg, c1.to_deg, c1.step_deg),
        (c2.from_deg, c2.to_deg, c2.step_deg),
    );
    let env = envelope(&ac.model, &p.model, &p.controls, &p.options)?;
    if json {
        return to_json(&envelope_json(&env)?);
    }
    let (n1, n2) = (env.c1, env.c2);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: map over {n1} {}..{} step {} and {n2} {}..{} step {} deg",
        ac.name, r1.0, r1.1, r1.2, r2.0, r2.1, r2.2
    );
    let _ = writeln!(s, "basic solution along {n1} (from its {n1} = 0 trim):");
    let fmt_end =
        |v: Option<f64>, e: Option<jumpcalc::envelope::BasicEnd>, corner: bool| match (v, e) {
            (Some(v), Some(e)) => format!(
                "{v:>11.5} {:<9}",
                format!(
                    "{}{}",
                    match e {
                        jumpcalc::envelope::BasicEnd::Fold => "fold",
                        jumpcalc::envelope::BasicEnd::RangeEnd => "edge",
                        jumpcalc::envelope::BasicEnd::Lost => "lost",
                    },
                    if corner { "(kink)" } else { "" }
                )
            ),
            _ => format!("{:>11} {:<9}", "-", "no trim"),
        };
    let _ = writeln!(
        s,
        "  {:>9} {:>21} {:>21}  hopf ({n1}_deg)",
        format!("{n2}_deg"),
        format!("lower end {n1}_deg"),
        format!("upper end {n1}_deg")
    );
    for r in &env.rows {
        let h: Vec<String> = r.hopf.iter().map(|h| format!("{:.4}", h.c1_deg)).collect();
        let _ = writeln!(
            s,
            "  {:>9.3} {} {}  {}",
            r.c2_deg,
            fmt_end(r.lower_c1_deg, r.lower_end, r.lower_fold_at_breakpoint),
            fmt_end(r.upper_c1_deg, r.upper_end, r.upper_fold_at_breakpoint),
            h.join(" ")
        );
    }
    for (name, curves) in [("fold", &env.fold_curves), ("Hopf", &env.hopf_curves)] {
        for (k, c) in curves.iter().enumerate() {
            let (Some(f), Some(l)) = (c.points.first(), c.points.last()) else {
                continue;
            };
            let _ = writeln!(
                s,
                "{name} curve {}: {} points, ({n1} {:.4}, {n2} {:.4}) [{:?}] -> ({n1} {:.4}, {n2} {:.4}) [{:?}]",
                k + 1,
                c.points.len(),
                f.c1_deg,
                f.c2_deg,
                c.first_end,
                l.c1_deg,
                l.c2_deg,
                c.last_end
            );
        }
    }
    if !no_grid {
        let _ = writeln!(
            s,
            "grid: PSS count/stable count, * = the basic solution exists ({n2} rows, {n1} columns)"
        );
        let mut c2 = f64::NAN;
        for g in &env.grid {
            if g.c2_deg != c2 {
                if !c2.is_nan() {
                    s.push('\n');
                }
                c2 = g.c2_deg;
                let _ = write!(s, "  {n2} {:>8.3} |", c2);
            }
            let _ = write!(
                s,
                " {}/{}{}",
                g.count.unwrap_or(0),
                g.stable_count.unwrap_or(0),
                if g.basic_exists { "*" } else { " " }
            );
        }
        s.push('\n');
    }
    for w in &env.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    Ok(s)
}

/// The sweep fields shared by `sensitivity` and `compare`: one control may be
/// a range (default da 0:30:0.5), --de required.
fn sweep_fields(args: &Args, ac: &jumpcalc::Aircraft) -> Result<(PssRequest, Option<SweepRange>)> {
    let mut req = pss_request(args, ac)?;
    let (fixed, ranges) = controls(args)?;
    [req.de_deg, req.da_deg, req.dr_deg] = fixed;
    if ranges.len() > 1 {
        return Err(Error::option(
            "--da/--de/--dr",
            "only one control may be a range",
        ));
    }
    let range = match ranges.first() {
        Some((i, parts)) => Some((
            [Swept::Elevator, Swept::Aileron, Swept::Rudder][*i],
            range_numbers("", parts, false)?,
        )),
        None => None,
    };
    Ok((req, range))
}

/// The swept control and its FROM, TO, STEP.
type SweepRange = (Swept, (f64, f64, f64));

/// Set the sweep fields of a request from [`sweep_fields`].
macro_rules! set_sweep {
    ($req:expr, $range:expr) => {
        if let Some((swept, (a, b, h))) = $range {
            $req.swept = Some(swept);
            ($req.from_deg, $req.to_deg, $req.step_deg) = (Some(a), Some(b), Some(h));
        }
    };
}

/// `jumpcalc sensitivity --de DEG [--da FROM:TO:STEP] [--jump N] [--no-fd] [--json]`.
pub fn sensitivity(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let json = args.flag("json");
    let (pss, range) = sweep_fields(&args, &ac)?;
    let mut req = SensitivityRequest::from_pss(pss);
    set_sweep!(req, range);
    req.jump = count(&args, "jump", "jump")?;
    if args.flag("no-fd") {
        req.fd_relative_step = Some(0.0);
    }
    args.finish()?;
    let p = req.resolve(&ac)?;
    let r = sens(&ac.model, &p.model, &p.controls, &p.options)?;
    if json {
        return to_json(&r);
    }
    let c = r.swept_control;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: critical {c} = {:.6} deg (basic-solution fold{}, alpha {:.3} deg, p {:.4} rad/s)",
        ac.name,
        r.critical_deg,
        if r.fold_at_breakpoint {
            " at a table breakpoint"
        } else {
            ""
        },
        r.alpha_at_fold_deg,
        r.p_at_fold_radps
    );
    let _ = writeln!(
        s,
        "{:<16} {:>22} {:>22}",
        "parameter",
        format!("d{c}_crit_deg_per_unit"),
        "finite_difference"
    );
    for e in &r.entries {
        let _ = writeln!(
            s,
            "{:<16} {:>22.6} {:>22}",
            e.parameter,
            e.dcrit_deg_per_unit,
            e.fd_dcrit_deg_per_unit
                .map(|v| format!("{v:.6}"))
                .unwrap_or_else(|| "-".into())
        );
    }
    Ok(s)
}

/// `jumpcalc compare --aircraft A (--aircraft2 B | --scale NAME=K[,NAME=K]) --de DEG [--da FROM:TO:STEP]`.
pub fn compare(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let json = args.flag("json");
    let (pss, range) = sweep_fields(&args, &ac)?;
    let mut req = CompareRequest::from_pss(pss);
    set_sweep!(req, range);
    let other = args.get("aircraft2").map(str::to_string);
    let scale = args.get("scale").map(str::to_string);
    // a model file as the second aircraft takes the same condition and mass options
    let acb = match (&other, &scale) {
        (Some(b), None) => Some(load_aircraft_from(b, &args)?),
        (Some(_), Some(_)) => {
            return Err(Error::option(
                "--aircraft2/--scale",
                "give exactly one of them",
            ))
        }
        _ => None,
    };
    args.finish()?;
    let (b_model, b_name) = match (acb, scale) {
        (Some(acb), None) => (acb.model, acb.name),
        (None, Some(sc)) => {
            let mut m = ac.model.clone();
            for item in sc.split(',') {
                let Some((name, k)) = item.split_once('=') else {
                    return Err(Error::option(
                        "--scale",
                        format!("`{item}` is not NAME=FACTOR"),
                    ));
                };
                let k = parse_number("scale", k)?;
                m = scale_parameter(&m, name.trim(), k)?;
            }
            (m, format!("{} with {sc}", ac.name))
        }
        _ => {
            return Err(Error::option(
                "--aircraft2/--scale",
                "give exactly one of them",
            ))
        }
    };
    let p = req.resolve(&ac)?;
    let r = compare_models(&ac.model, &b_model, &p.model, &p.controls, &p.options)?;
    if json {
        return to_json(&r);
    }
    let c = r.swept_control;
    let mut s = String::new();
    let _ = writeln!(s, "A: {}\nB: {}", ac.name, b_name);
    let _ = writeln!(
        s,
        "{:<52} {:>12} {:>12} {:>12}",
        "critical input",
        format!("A {c}_deg"),
        format!("B {c}_deg"),
        "change_deg"
    );
    let f = |v: Option<f64>| v.map(|x| format!("{x:.5}")).unwrap_or_else(|| "-".into());
    for ch in r.jumps.iter().chain(&r.folds).chain(&r.stability_changes) {
        let _ = writeln!(
            s,
            "{:<52} {:>12} {:>12} {:>12}",
            ch.what,
            f(ch.a_deg),
            f(ch.b_deg),
            f(ch.change_deg)
        );
    }
    for w in &r.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    Ok(s)
}
