//! `jumpcalc envelope`, `jumpcalc sensitivity`, `jumpcalc compare`.

use super::args::{parse_number, parse_range, Args};
use super::common::{load_aircraft, model_options, pss_options};
use jumpcalc::branch::{SweepOptions, Swept};
use jumpcalc::envelope::{
    compare as compare_models, envelope, envelope_json, scale_parameter, sensitivity as sens,
    CompareOptions, ControlPair, EnvelopeOptions, Range, SensitivityOptions,
};
use jumpcalc::model::Controls;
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

/// --de/--da/--dr: each either a number or FROM:TO:STEP. Returns the fixed
/// values (de, da, dr) and the ranges by index.
#[allow(clippy::type_complexity)] // one private return tuple; a named type would be used once
fn controls_and_ranges(args: &Args) -> Result<([f64; 3], Vec<(usize, (f64, f64, f64))>)> {
    let mut fixed = [0.0f64; 3];
    let mut ranges = Vec::new();
    for (i, name) in ["de", "da", "dr"].iter().enumerate() {
        let Some(v) = args.get(name) else { continue };
        if v.contains(':') {
            let (a, b, h) = parse_range(name, v)?;
            let (a, b) = if a < b { (a, b) } else { (b, a) };
            ranges.push((i, (a, b, h)));
        } else {
            fixed[i] = parse_number(name, v)?;
        }
    }
    Ok((fixed, ranges))
}

/// `jumpcalc envelope --da FROM:TO:STEP --de FROM:TO:STEP [--dr DEG]` (any two as ranges).
pub fn run(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mo = model_options(&args, &ac)?;
    let po = pss_options(&args, &ac)?;
    let json = args.flag("json");
    let (fixed, ranges) = controls_and_ranges(&args)?;
    let max_steps = args.number("max-steps")?;
    let no_grid = args.flag("no-grid");
    let no_folds = args.flag("no-folds");
    let no_hopf = args.flag("no-hopf");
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
    let get = |i: usize| ranges.iter().find(|r| r.0 == i).map(|r| r.1);
    let (i1, i2) = match pair {
        ControlPair::DaDe => (1, 0),
        ControlPair::DaDr => (1, 2),
        ControlPair::DeDr => (0, 2),
    };
    let (Some(r1), Some(r2)) = (get(i1), get(i2)) else {
        return Err(Error::option("--da/--de/--dr", "two ranges needed"));
    };
    let mut eo = EnvelopeOptions::new(
        pair,
        Range::new(r1.0, r1.1, r1.2),
        Range::new(r2.0, r2.1, r2.2),
        po,
    );
    eo.grid_counts = !no_grid;
    eo.fold_curves = !no_folds;
    eo.hopf_curves = !no_hopf;
    if let Some(m) = max_steps {
        if !((1.0..=1e6).contains(&m) && m.fract() == 0.0) {
            return Err(Error::option(
                "--max-steps",
                "must be an integer in 1..=1000000",
            ));
        }
        eo.max_steps = m as usize;
    }
    let base = Controls::from_deg(fixed[0], fixed[1], fixed[2]);
    let env = envelope(&ac.model, &mo, &base, &eo)?;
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

/// The sweep options shared by `sensitivity` and `compare`: one control is a
/// range (default da 0:30:0.5), --de required.
fn sweep_setup(args: &Args) -> Result<(SweepOptions, Controls)> {
    let (fixed, ranges) = controls_and_ranges(args)?;
    if args.get("de").is_none() {
        return Err(Error::option("--de", "is required"));
    }
    if ranges.len() > 1 {
        return Err(Error::option(
            "--da/--de/--dr",
            "only one control may be a range",
        ));
    }
    let (which, (a, b, h)) = ranges.first().copied().unwrap_or((1, (0.0, 30.0, 0.5)));
    let so = SweepOptions {
        swept: [Swept::Elevator, Swept::Aileron, Swept::Rudder][which],
        from_deg: a,
        to_deg: b,
        step_deg: h,
        ..Default::default()
    };
    Ok((so, Controls::from_deg(fixed[0], fixed[1], fixed[2])))
}

/// `jumpcalc sensitivity --de DEG [--da FROM:TO:STEP] [--jump N] [--no-fd] [--json]`.
pub fn sensitivity(argv: &[String]) -> Result<String> {
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mo = model_options(&args, &ac)?;
    let po = pss_options(&args, &ac)?;
    let json = args.flag("json");
    let (mut so, base) = sweep_setup(&args)?;
    so.pss = po;
    let jump = args.number("jump")?.unwrap_or(0.0);
    if !((0.0..100.0).contains(&jump) && jump.fract() == 0.0) {
        return Err(Error::option(
            "--jump",
            "must be a small non-negative integer",
        ));
    }
    let no_fd = args.flag("no-fd");
    args.finish()?;
    let opts = SensitivityOptions {
        sweep: so,
        jump: jump as usize,
        fd_relative_step: if no_fd { 0.0 } else { 1e-4 },
    };
    let r = sens(&ac.model, &mo, &base, &opts)?;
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
    let mo = model_options(&args, &ac)?;
    let po = pss_options(&args, &ac)?;
    let json = args.flag("json");
    let (mut so, base) = sweep_setup(&args)?;
    so.pss = po;
    let other = args.get("aircraft2").map(str::to_string);
    let scale = args.get("scale").map(str::to_string);
    args.finish()?;
    let (b_model, b_name) = match (other, scale) {
        (Some(b), None) => {
            let a2 = Args::parse(&["--aircraft".to_string(), b], &[])?;
            let acb = load_aircraft(&a2)?;
            (acb.model, acb.name)
        }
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
    let r = compare_models(
        &ac.model,
        &b_model,
        &mo,
        &base,
        &CompareOptions { sweep: so },
    )?;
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
