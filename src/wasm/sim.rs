//! Time histories of the full equations (A1)-(A7) from the page.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::analysis::AnalysisArgs;
use super::{check_keys, from_js, js_error, to_js, JsAircraft};
use crate::model::Gravity;
use crate::report::{PssReport, PssSetReport};
use crate::sim::schedule::{Action, Schedule, ScheduleItem, Surface};
use crate::sim::{Initial, Scenario, SimOptions, Theta0};
use crate::Error;

/// A roll manoeuvre from the symmetric trim at `de_deg`: aileron
/// `da_deg` applied at `t_step_s`, as a step or as a ramp of `ramp_s`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SimArgs {
    de_deg: f64,
    /// Aileron of a single step at `t_step_s` (or a ramp over `ramp_s`); not
    /// needed when `schedule` is given.
    #[serde(default)]
    da_deg: Option<f64>,
    /// A full control schedule in the CLI syntax ("0:da=18;5:da=24", see
    /// docs/simulate.md); replaces da_deg / dr_deg / t_step_s / ramp_s.
    #[serde(default)]
    schedule: Option<String>,
    #[serde(default)]
    dr_deg: f64,
    #[serde(default = "default_t_step")]
    t_step_s: f64,
    #[serde(default)]
    ramp_s: f64,
    #[serde(default = "default_t_end")]
    t_end_s: f64,
    #[serde(default = "default_dt")]
    dt_s: f64,
    #[serde(default)]
    qr_term: Option<bool>,
    /// "varying" (theta, phi integrated: the paper's time histories),
    /// "constant" (frozen, as the PSS assume) or "none"; default the file's.
    #[serde(default)]
    gravity: Option<Gravity>,
    /// Also compare the end of the run with the PSS of the final controls
    /// (continues the starting branch: can take many seconds).
    #[serde(default)]
    verify: bool,
}
fn default_t_step() -> f64 {
    1.0
}
fn default_t_end() -> f64 {
    20.0
}
fn default_dt() -> f64 {
    0.05
}

/// Most samples a browser run may return (t_end / dt).
pub const MAX_BROWSER_SAMPLES: usize = 20_000;

#[derive(Serialize)]
struct TrimReport {
    alpha_deg: f64,
    theta0_deg: f64,
    stable: bool,
    candidates: usize,
}

#[derive(Serialize)]
struct SimReport {
    status: &'static str,
    t_stop_s: f64,
    trim: Option<TrimReport>,
    stats: crate::sim::dopri::Stats,
    /// With `verify: true`.
    verification: Option<VerifyReport>,
}

#[derive(Serialize)]
struct VerifyReport {
    outcome: crate::sim::verify::Outcome,
    outcome_label: &'static str,
    jump_time_s: Option<f64>,
    settled: Option<PssReport>,
    settled_on_starting_branch: bool,
    final_pss: PssSetReport,
    /// A periodic end state and the limit cycle predicted there (src/sim/periodic.rs).
    cycle: Option<crate::sim::periodic::CycleCheck>,
    cycle_text: Option<String>,
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// A time history (A1-A7): trim at `de_deg`, then aileron `da_deg` (and
    /// rudder `dr_deg`) at `t_step_s` (default 1 s) as a step, or a ramp of
    /// `ramp_s` s; `t_end_s` (default 20), `dt_s` (default 0.05), `qr_term`,
    /// `verify` (default false: it can take many seconds).
    /// -> `{ status, t_stop_s, samples: { t_s: [...], p_radps: [...], ... },
    /// trim, stats, verification: null | { outcome, outcome_label, jump_time_s,
    /// settled, settled_on_starting_branch, final_pss } }`.
    pub fn simulate(&self, args: JsValue) -> Result<JsValue, JsValue> {
        check_keys(
            &args,
            "simulate",
            &[
                "de_deg", "da_deg", "dr_deg", "t_step_s", "ramp_s", "t_end_s", "dt_s", "qr_term",
                "verify", "schedule", "gravity",
            ],
        )?;
        let a: SimArgs = from_js("simulate", args)?;
        let err = |e: Error| js_error(&e);
        let so = SimOptions {
            t_end: a.t_end_s,
            dt: a.dt_s,
            ..Default::default()
        };
        so.validate().map_err(err)?;
        let n = (a.t_end_s / a.dt_s).ceil();
        if n > MAX_BROWSER_SAMPLES as f64 {
            return Err(err(Error::LimitExceeded {
                what: "time-history samples (t_end_s / dt_s)",
                limit: MAX_BROWSER_SAMPLES,
                requested: n.min(1e15) as usize,
            }));
        }
        if !(a.ramp_s.is_finite() && a.ramp_s >= 0.0) {
            return Err(err(Error::option(
                "ramp_s",
                format!("{}: must be >= 0", a.ramp_s),
            )));
        }
        let action = |to: f64| {
            if a.ramp_s > 0.0 {
                Action::Ramp {
                    from: None,
                    to,
                    duration: a.ramp_s,
                }
            } else {
                Action::Set(to)
            }
        };
        let schedule = match (&a.schedule, a.da_deg) {
            (Some(text), _) => Schedule::parse(text).map_err(err)?,
            (None, Some(da)) => {
                let mut items = vec![ScheduleItem {
                    t: a.t_step_s,
                    surface: Surface::Da,
                    action: action(da),
                }];
                if a.dr_deg != 0.0 {
                    items.push(ScheduleItem {
                        t: a.t_step_s,
                        surface: Surface::Dr,
                        action: action(a.dr_deg),
                    });
                }
                Schedule::new(items).map_err(err)?
            }
            (None, None) => {
                return Err(err(Error::option(
                    "simulate",
                    "give da_deg (a step) or schedule (e.g. \"0:da=18;5:da=24\")",
                )))
            }
        };
        let base_args = AnalysisArgs {
            de_deg: Some(a.de_deg),
            qr_term: a.qr_term,
            gravity: a.gravity,
            ..Default::default()
        };
        let (mo, po, base) = self.options(&base_args, true)?;
        let sc = Scenario {
            base,
            schedule,
            initial: Initial::Trim(Theta0::Level),
        };
        let res = crate::sim::simulate(&self.inner, &mo, &sc, &po, &so).map_err(err)?;
        let verification = if a.verify {
            let ver = crate::sim::verify::verify(&self.inner, &po, &res, &Default::default())
                .map_err(err)?;
            Some(VerifyReport {
                outcome: ver.outcome,
                outcome_label: ver.outcome.label(),
                jump_time_s: ver.jump_time_s,
                settled: ver.settled().map(PssReport::from),
                settled_on_starting_branch: ver.settled_on_starting_branch,
                final_pss: PssSetReport::new(&ver.final_controls, &ver.pss),
                cycle_text: ver.cycle.as_ref().map(|c| c.text()),
                cycle: ver.cycle,
            })
        } else {
            None
        };
        let report = to_js(&SimReport {
            status: res.status.name(),
            t_stop_s: res.t_stop,
            trim: res.trim.as_ref().map(|t| TrimReport {
                alpha_deg: t.state.alpha / crate::model::DEG,
                theta0_deg: t.theta0_deg,
                stable: t.stable,
                candidates: t.candidates,
            }),
            stats: res.stats,
            verification,
        })?;
        let samples = samples_object(&res.samples)?;
        js_sys::Reflect::set(&report, &JsValue::from_str("samples"), &samples)?;
        Ok(report)
    }
}

/// The samples as `{ t_s: Float64Array, p_radps: Float64Array, ... }`: bulk
/// series cross the boundary (and worker messages) as typed arrays.
fn samples_object(s: &crate::sim::Samples) -> Result<JsValue, JsValue> {
    let obj = js_sys::Object::new();
    for (name, v) in [
        ("t_s", &s.t_s),
        ("p_radps", &s.p_radps),
        ("q_radps", &s.q_radps),
        ("r_radps", &s.r_radps),
        ("alpha_deg", &s.alpha_deg),
        ("beta_deg", &s.beta_deg),
        ("phi_deg", &s.phi_deg),
        ("theta_deg", &s.theta_deg),
        ("da_deg", &s.da_deg),
        ("de_deg", &s.de_deg),
        ("dr_deg", &s.dr_deg),
        ("nz_g", &s.nz_g),
    ] {
        let arr = js_sys::Float64Array::from(v.as_slice());
        js_sys::Reflect::set(&obj, &JsValue::from_str(name), &arr)?;
    }
    Ok(obj.into())
}
