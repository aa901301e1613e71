//! `jumpcalc cases`: the paper's three cases (Figs. 3-9) evaluated on an aircraft, each
//! statement of the paper beside the computed result with a verdict (see docs/cases.md).

use super::args::Args;
use super::common::load_aircraft;
use jumpcalc::api::CasesRequest;
use jumpcalc::cases::{self, CaseReport, CasesReport, Tally, Verdict};
use jumpcalc::{Error, Result};
use std::fmt::Write;

pub const FLAGS: &[&str] = &["json"];

pub const USAGE: &str = "\
jumpcalc cases [--aircraft A] [--case one-g|negative-g|positive-g] [--json]

The paper's three cases (Young, Schy & Johnson 1978, Figs. 3-9): the 1-g trim
(de = -2.8 deg), the -0.65-g manoeuvre (de = +4 deg) and the 2.1-g pull-up
(de = -10.8 deg). For each: the aileron sweep 0..30 deg (qr neglected), the
paper's time histories and threshold scans, and every statement of the paper
with the computed result and a verdict: agrees (within the tolerance), close
(right qualitatively, outside it) or disagrees. On an aircraft other than the
paper's most statements disagree: that is the answer, not an error.
";

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))
}

pub fn run(argv: &[String]) -> Result<String> {
    if argv.iter().any(|a| a == "--help" || a == "-h") {
        return Ok(USAGE.to_string());
    }
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let req = CasesRequest {
        case: args.get("case").map(str::to_string),
    };
    let json = args.flag("json");
    args.finish()?;
    let report = match req.resolve()?.as_slice() {
        [case] if req.case.is_some() => {
            let r = cases::evaluate(case, &ac)?;
            CasesReport {
                aircraft: r.aircraft.clone(),
                tally: r.tally,
                cases: vec![r],
            }
        }
        _ => cases::evaluate_all(&ac)?,
    };
    if json {
        return to_json(&report);
    }
    let mut s = String::new();
    let _ = writeln!(s, "aircraft: {}", report.aircraft);
    for c in &report.cases {
        text_case(&mut s, c);
    }
    let _ = writeln!(s, "\nall: {}", tally(&report.tally));
    Ok(s)
}

fn tally(t: &Tally) -> String {
    format!(
        "{} agree, {} close, {} disagree",
        t.agrees, t.close, t.disagrees
    )
}

fn mark(v: Verdict) -> &'static str {
    match v {
        Verdict::Agrees => "agrees",
        Verdict::Close => "close",
        Verdict::Disagrees => "DISAGREES",
    }
}

fn text_case(s: &mut String, c: &CaseReport) {
    let figs: Vec<String> = c.figures.iter().map(|f| f.to_string()).collect();
    let _ = writeln!(s, "\n== {}: {} (Figs. {})", c.id, c.title, figs.join(", "));
    if let Some(w) = &c.sweep {
        let mut line = format!(
            "sweep da {}..{} step {} deg, alpha {:.2}..{:.2} deg, qr neglected: {} curves; ",
            c.settings.da_from_deg,
            c.settings.da_to_deg,
            c.settings.da_step_deg,
            c.settings.alpha_min_deg,
            c.settings.alpha_max_deg,
            w.curves
        );
        match w.fold_da_deg {
            Some(f) => line += &format!("basic solution ends at da = {f:.2} deg"),
            None => line += "no fold of the basic solution",
        }
        if let Some(d) = &w.destination {
            line += &format!(
                "; destination p = {:.2} rad/s, alpha = {:.2} deg ({})",
                d.p_radps,
                d.alpha_deg,
                format!("{:?}", d.stability).to_lowercase()
            );
        }
        let _ = writeln!(s, "{line}");
    }
    for r in &c.scenarios {
        let what = match (&r.error, r.jump_time_s) {
            (Some(e), _) => format!("failed: {e}"),
            (None, Some(t)) => format!("jump at t = {t:.2} s"),
            (None, None) => "no jump".to_string(),
        };
        let _ = writeln!(
            s,
            "run {} (Fig. {}, \"{}\", {} gravity, {} s): {what}",
            r.id,
            r.figure,
            r.schedule,
            jumpcalc::sim::gravity_name(r.gravity),
            r.t_end_s
        );
    }
    for r in &c.scans {
        let j: Vec<String> = r
            .runs
            .iter()
            .map(|x| {
                let m = match (&x.error, x.jumped) {
                    (Some(_), _) => "!",
                    (None, true) => "J",
                    (None, false) => "-",
                };
                format!("{}{m}", x.da_deg)
            })
            .collect();
        let _ = writeln!(
            s,
            "scan {} ({} s runs; J = jump, ! = failed): {}; threshold {}",
            r.id,
            r.t_end_s,
            j.join(" "),
            r.threshold_da_deg
                .map_or("none".to_string(), |t| format!("{t} deg"))
        );
    }
    let _ = writeln!(
        s,
        "{:<10} {:<7} {:<22} {:<13} computed / paper",
        "verdict", "fit", "statement", "figure"
    );
    for st in &c.statements {
        let _ = writeln!(
            s,
            "{:<10} {:<7} {:<22} {:<13} {}",
            mark(st.verdict),
            st.fit.label(),
            st.id,
            st.figure,
            st.computed
        );
        let _ = writeln!(s, "{:55}paper: \"{}\"", "", st.paper);
        if st.verdict != Verdict::Agrees {
            let _ = writeln!(s, "{:55}{}", "", st.detail);
        }
    }
    for e in &c.errors {
        let _ = writeln!(s, "error: {e}");
    }
    let _ = writeln!(s, "{}: {}", c.id, tally(&c.tally));
}
