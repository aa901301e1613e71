//! `jumpcalc simulate`: a time history of (A1)-(A7) under a control schedule,
//! checked against the PSS predictions (see docs/simulate.md).

use super::args::Args;
use super::common::{count, load_aircraft, name, number, number_text, pss_request};
use jumpcalc::api::{SimulateRequest, StartState};
use jumpcalc::model::{Gravity, Kinematics, DEG};
use jumpcalc::report::{PssReport, PssSetReport};
use jumpcalc::sim::verify::{verify, Verification};
use jumpcalc::sim::{simulate, Samples, SimResult};
use jumpcalc::{Error, Result};
use serde_json::json;
use std::fmt::Write;

/// Options of `simulate` that take no value.
pub const FLAGS: &[&str] = &["qr", "no-qr", "json", "csv", "raw", "paper-matrix"];

pub const USAGE: &str = "\
jumpcalc simulate --aircraft A --de DEG --schedule SCHEDULE [options]

Integrates the paper's equations (A1)-(A7) from the symmetric trim at da = 0
(theta0 = alpha0 unless --theta0) under a control schedule, and compares the
end of the run with the PSS of the final controls.

SCHEDULE: entries `TIME:CONTROL=VALUE[,CONTROL=VALUE...]` separated by `;`,
  times in s (non-decreasing), controls da, de, dr in deg (|value| <= 90).
  `da=24` is a step; `da=0..30@20` ramps from 0 to 30 deg over 20 s;
  `da=30@20` ramps from the current value. Example: \"0:da=18;5:da=24\".

Options:
  --t-end S (30)  --dt S (0.05)  --raw (also every accepted step)
  --gravity varying|constant|none  --theta0 DEG  --qr|--no-qr  --kinematics exact|small_angle
  --rtol X (1e-8)  --atol X (1e-10)  --h-max S (0.25)  --max-steps N (1000000)  --control pi|standard
  --alpha-limit DEG (90)  --beta-limit DEG (60)
  --start \"p=..,q=..,r=..,alpha=..,beta=..,phi=..,theta=..\" (rad/s and deg; missing = 0;
          theta defaults to --theta0 or 0) instead of the trim
  --window S (5)  --jump-distance X (0.75)   verification settings
  --alpha-min/--alpha-max/--alpha-step/--p-max/--paper-matrix/--slight-growth (PSS search)
Output: a summary; --csv: columns
  t_s,p_radps,q_radps,r_radps,alpha_deg,beta_deg,phi_deg,theta_deg,da_deg,de_deg,dr_deg,nz_g
  --json: column arrays, status, statistics, verification.
";

fn to_json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::option("output", format!("cannot serialise: {e}")))
}

/// `--start "p=..,q=..,r=..,alpha=..,beta=..,phi=..,theta=.."` (rad/s and deg; missing = 0).
fn parse_start(text: &str) -> Result<StartState> {
    let mut x = StartState::default();
    for part in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let Some((k, v)) = part.split_once('=') else {
            return Err(Error::option(
                "--start",
                format!("`{part}`: expected NAME=VALUE"),
            ));
        };
        let k = k.trim();
        let v = |field: &str| number_text(&format!("start.{field}"), v);
        match k {
            "r" => x.r_radps = v("r_radps")?,
            "q" => x.q_radps = v("q_radps")?,
            "alpha" => x.alpha_deg = v("alpha_deg")?,
            "beta" => x.beta_deg = v("beta_deg")?,
            "p" => x.p_radps = v("p_radps")?,
            "phi" => x.phi_deg = v("phi_deg")?,
            "theta" => x.theta_deg = Some(v("theta_deg")?),
            other => {
                return Err(Error::option(
                    "--start",
                    format!("unknown state `{other}` (use p, q, r, alpha, beta, phi, theta)"),
                ))
            }
        }
    }
    Ok(x)
}

pub fn run(argv: &[String]) -> Result<String> {
    if argv.iter().any(|a| a == "--help" || a == "-h") {
        return Ok(USAGE.to_string());
    }
    let args = Args::parse(argv, FLAGS)?;
    let ac = load_aircraft(&args)?;
    let mut req = SimulateRequest::from_pss(pss_request(&args, &ac)?);
    req.de_deg = number(&args, "de", "de_deg")?;
    req.schedule = Some(args.get("schedule").unwrap_or("").to_string());
    req.t_end_s = Some(number(&args, "t-end", "t_end_s")?.unwrap_or(30.0));
    req.dt_s = number(&args, "dt", "dt_s")?;
    req.raw = args.flag("raw");
    req.alpha_limit_deg = number(&args, "alpha-limit", "alpha_limit_deg")?;
    req.beta_limit_deg = number(&args, "beta-limit", "beta_limit_deg")?;
    req.rtol = number(&args, "rtol", "rtol")?;
    req.atol = number(&args, "atol", "atol")?;
    req.h_max_s = number(&args, "h-max", "h_max_s")?;
    req.max_steps = count(&args, "max-steps", "max_steps")?;
    req.step_control = name(&args, "control", "step_control")?;
    req.window_s = number(&args, "window", "window_s")?;
    req.jump_distance = number(&args, "jump-distance", "jump_distance")?;
    req.start = args.get("start").map(parse_start).transpose()?;
    let csv = args.flag("csv");
    let json = args.flag("json");
    args.finish()?;
    if csv && json {
        return Err(Error::option("--csv/--json", "choose one"));
    }
    req.verify = !csv;
    let p = req.resolve(&ac)?;
    let (mo, plan) = (p.model, p.options);
    let res = simulate(&ac, &mo, &plan.scenario, &plan.pss, &plan.sim)?;
    if csv {
        return Ok(match &res.raw {
            Some(r) => merge(&res.samples, r).to_csv(),
            None => res.samples.to_csv(),
        });
    }
    let vo = plan.verify.unwrap_or_default();
    let ver = verify(&ac, &plan.pss, &res, &vo)?;
    if json {
        return to_json(&json_report(&ac.name, &res, &ver));
    }
    Ok(summary(&ac.name, &res, &ver))
}

/// Union of two sample sets by time (duplicates within 1e-12 s dropped).
fn merge(a: &Samples, b: &Samples) -> Samples {
    let mut rows: Vec<(f64, &Samples, usize)> = (0..a.len())
        .map(|i| (a.t_s[i], a, i))
        .chain((0..b.len()).map(|i| (b.t_s[i], b, i)))
        .collect();
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    rows.dedup_by(|x, y| (x.0 - y.0).abs() <= 1e-12);
    let mut m = Samples::default();
    for (_, s, i) in rows {
        m.t_s.push(s.t_s[i]);
        m.p_radps.push(s.p_radps[i]);
        m.q_radps.push(s.q_radps[i]);
        m.r_radps.push(s.r_radps[i]);
        m.alpha_deg.push(s.alpha_deg[i]);
        m.beta_deg.push(s.beta_deg[i]);
        m.phi_deg.push(s.phi_deg[i]);
        m.theta_deg.push(s.theta_deg[i]);
        m.da_deg.push(s.da_deg[i]);
        m.de_deg.push(s.de_deg[i]);
        m.dr_deg.push(s.dr_deg[i]);
        m.nz_g.push(s.nz_g[i]);
    }
    m
}

fn gravity(g: Gravity) -> &'static str {
    jumpcalc::sim::gravity_name(g)
}

fn json_report(name: &str, res: &SimResult, v: &Verification) -> serde_json::Value {
    let mo = res.model_options;
    let settled = v.settled().map(PssReport::from);
    json!({
        "aircraft": name,
        "model_options": {
            "gravity": gravity(mo.gravity),
            "qr_term": mo.qr_term,
            "kinematics": match mo.kinematics { Kinematics::Exact => "exact", Kinematics::SmallAngle => "small_angle" },
            "theta0_deg": mo.theta0_deg,
        },
        "trim": res.trim.map(|t| json!({
            "alpha_deg": t.state.alpha / DEG,
            "q_radps": t.state.q,
            "theta0_deg": t.theta0_deg,
            "stable": t.stable,
            "candidates": t.candidates,
        })),
        "status": res.status,
        "t_stop_s": res.t_stop,
        "restart_times_s": res.restarts,
        "statistics": {
            "steps": res.stats.steps,
            "rejected": res.stats.rejected,
            "fevals": res.stats.fevals,
        },
        "samples": res.samples,
        "raw_samples": res.raw,
        "verification": {
            "outcome": v.outcome,
            "label": v.outcome.label(),
            "settled_pss": settled,
            "settled_on_starting_branch": v.settled_on_starting_branch,
            "nearest_pss": v.nearest().map(PssReport::from),
            "nearest_distance": v.nearest_distance,
            "window_mean": {
                "p_radps": v.window_mean.0,
                "alpha_deg": v.window_mean.1,
                "beta_deg": v.window_mean.2,
            },
            "window_rms": v.window_rms,
            "jumped": v.jumped(),
            "jump_time_s": v.jump_time_s,
            "max_branch_distance": v.max_branch_distance,
            "branch_lost": v.branch_lost.map(|b| json!({
                "t_s": b.t_s,
                "de_deg": b.controls.de_rad / DEG,
                "da_deg": b.controls.da_rad / DEG,
                "dr_deg": b.controls.dr_rad / DEG,
                "p_radps": b.state.p,
                "alpha_deg": b.state.alpha / DEG,
                "beta_deg": b.state.beta / DEG,
            })),
            "final_pss": PssSetReport::new(&v.final_controls, &v.pss),
            "cycle": v.cycle,
        },
    })
}

fn summary(name: &str, res: &SimResult, v: &Verification) -> String {
    let mut s = String::new();
    let mo = res.model_options;
    let _ = writeln!(s, "{name}");
    let _ = writeln!(
        s,
        "gravity {}, qr term in time history always kept, theta0 = {:.3} deg",
        gravity(mo.gravity),
        mo.theta0_deg
    );
    if let Some(t) = res.trim {
        let _ = writeln!(
            s,
            "start: symmetric trim alpha = {:.3} deg, q = {:.5} rad/s ({}, {} candidate(s))",
            t.state.alpha / DEG,
            t.state.q,
            if t.stable { "stable" } else { "not stable" },
            t.candidates
        );
    }
    let _ = writeln!(
        s,
        "status: {} at t = {:.3} s ({} steps, {} rejected, {} evaluations)",
        res.status.name(),
        res.t_stop,
        res.stats.steps,
        res.stats.rejected,
        res.stats.fevals
    );
    let n = res.samples.len();
    if n > 0 {
        let i = n - 1;
        let sm = &res.samples;
        let _ = writeln!(
            s,
            "final: p = {:.4} rad/s, alpha = {:.3} deg, beta = {:.3} deg, phi = {:.1} deg, nz = {:.3} g (da = {} deg)",
            sm.p_radps[i], sm.alpha_deg[i], sm.beta_deg[i], sm.phi_deg[i], sm.nz_g[i], sm.da_deg[i]
        );
    }
    let (p, a, b) = v.window_mean;
    let _ = writeln!(
        s,
        "window mean: p = {p:.4} rad/s, alpha = {a:.3} deg, beta = {b:.3} deg (rms {:.3})",
        v.window_rms
    );
    match v.settled() {
        Some(ps) => {
            let _ = writeln!(
                s,
                "settled near PSS p = {:.4} rad/s, alpha = {:.3} deg, beta = {:.3} deg ({:?}){}",
                ps.state.p,
                ps.state.alpha / DEG,
                ps.state.beta / DEG,
                ps.stability,
                if v.settled_on_starting_branch {
                    ", the starting branch"
                } else {
                    ", not the starting branch"
                }
            );
        }
        None => {
            let _ = writeln!(s, "settled: {}", v.outcome.label());
            if let (Some(ps), Some(d)) = (v.nearest(), v.nearest_distance) {
                let _ = writeln!(
                    s,
                    "  nearest PSS to the window mean: p = {:.4} rad/s, alpha = {:.3} deg, beta = {:.3} deg ({:?}), distance {d:.3}",
                    ps.state.p,
                    ps.state.alpha / DEG,
                    ps.state.beta / DEG,
                    ps.stability
                );
            }
        }
    }
    if let Some(c) = &v.cycle {
        let _ = writeln!(s, "{}", c.text());
    }
    if let Some(bl) = v.branch_lost {
        let _ = writeln!(
            s,
            "starting branch lost (fold) beyond da = {:.3} deg (passed at t = {:.3} s)",
            bl.controls.da_rad / DEG,
            bl.t_s
        );
    }
    match v.jump_time_s {
        Some(t) => {
            let _ = writeln!(s, "jump at t = {t:.3} s");
        }
        None if v.start.is_none() => {
            let _ = writeln!(s, "jump: not assessed (the start is not near a PSS)");
        }
        None => {
            let _ = writeln!(
                s,
                "no jump (largest distance from the starting branch {:.3})",
                v.max_branch_distance
            );
        }
    }
    s
}
