//! Limit cycles of a sweep (docs/cycles.md): the second `Aircraft` impl
//! block, apart from `analysis` so that the cycles entry point can grow
//! (progress, jump destinations) without touching the other analyses.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{js_error, request, to_js, JsAircraft};
use crate::plot::cycles::{cycle_series, CycleVar};
use crate::report::SweepReport;

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// The limit-cycle families of a sweep (docs/cycles.md): the `sweep`
    /// settings plus `max_orbits` (orbits per family, default 100) -> `{ sweep,
    /// cycles: { families: [{ curve, hopf_control_deg, hopf_frequency_radps,
    /// criticality, end, orbits: [{ control_deg, period_s, p_min_radps, ...,
    /// stable, multipliers }], events, warnings }], warnings }, envelopes: {
    /// p_radps, alpha_deg, beta_deg } }`: `sweep` and `cycles` are the JSON of
    /// `jumpcalc sweep --cycles --json`, `envelopes` the plot series (for
    /// `plot`) of the orbits' max and min on each of the diagram's plots.
    /// `progress` (optional) is called as `progress(done, total, label)` at the
    /// start of every family and after every orbit: done = family *
    /// max_orbits + orbits, total = families * max_orbits, label "family f of
    /// F, orbit k" (the worker posts it as the job's progress).
    pub fn cycles(
        &self,
        args: JsValue,
        progress: Option<js_sys::Function>,
    ) -> Result<JsValue, JsValue> {
        let mut req: crate::api::SweepRequest = request("cycles", args)?;
        req.cycles = true; // the method implies it
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, u, (so, co)) = (p.model, p.controls, p.options);
        let co = co.unwrap_or_default();
        let m = &self.inner.model;
        let r = crate::branch::sweep(m, &mo, &u, &so).map_err(|e| js_error(&e))?;
        let mut report = |p: crate::cycles::aircraft::CyclesProgress| {
            if let Some(f) = &progress {
                let done = (p.family * p.max_orbits + p.orbits) as f64;
                let total = (p.families * p.max_orbits) as f64;
                let label = format!(
                    "family {} of {}, orbit {}",
                    p.family + 1,
                    p.families,
                    p.orbits
                );
                // a throwing callback does not stop the computation
                let _ = f.call3(
                    &JsValue::NULL,
                    &JsValue::from_f64(done),
                    &JsValue::from_f64(total),
                    &JsValue::from_str(&label),
                );
            }
        };
        let c = crate::cycles::aircraft::sweep_cycles_with_progress(
            m,
            &mo,
            &u,
            &so,
            &r,
            &co,
            &mut report,
        )
        .map_err(|e| js_error(&e))?;
        to_js(&CyclesResult {
            sweep: SweepReport::new(&u, &r),
            envelopes: Envelopes {
                p_radps: cycle_series(&c, CycleVar::P),
                alpha_deg: cycle_series(&c, CycleVar::Alpha),
                beta_deg: cycle_series(&c, CycleVar::Beta),
            },
            cycles: c,
        })
    }
}

#[derive(Serialize)]
struct CyclesResult {
    sweep: SweepReport,
    cycles: crate::cycles::aircraft::CyclesReport,
    envelopes: Envelopes,
}

/// Plot series of the orbit envelopes for the branch diagram's three plots
/// (src/plot/cycles.rs), keyed like the sweep points' fields.
#[derive(Serialize)]
struct Envelopes {
    p_radps: Vec<crate::plot::Series>,
    alpha_deg: Vec<crate::plot::Series>,
    beta_deg: Vec<crate::plot::Series>,
}
