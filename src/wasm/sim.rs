//! Time histories of the full equations (A1)-(A7) from the page.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{js_error, request, to_js, JsAircraft};
use crate::api::SimulateRequest;
use crate::report::{PssReport, PssSetReport};
use crate::Error;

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
        let req: SimulateRequest = request("simulate", args)?;
        let err = |e: Error| js_error(&e);
        let p = req.resolve(&self.inner).map_err(err)?;
        let (mo, plan) = (p.model, p.options);
        let n = (plan.sim.t_end / plan.sim.dt).ceil();
        if n > MAX_BROWSER_SAMPLES as f64 {
            return Err(err(Error::LimitExceeded {
                what: "time-history samples (t_end_s / dt_s)",
                limit: MAX_BROWSER_SAMPLES,
                requested: n.min(1e15) as usize,
            }));
        }
        let res = crate::sim::simulate(&self.inner, &mo, &plan.scenario, &plan.pss, &plan.sim)
            .map_err(err)?;
        let verification = match &plan.verify {
            Some(vo) => {
                let ver =
                    crate::sim::verify::verify(&self.inner, &plan.pss, &res, vo).map_err(err)?;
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
            }
            None => None,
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
