//! PSS at one control setting, branch diagrams, two-control maps, the
//! sensitivity of the critical input, and comparisons of two aircraft.
//!
//! Every method takes one options object; absent settings take the aircraft
//! file's defaults (model options) or the core's documented defaults.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{js_error, request, to_js, JsAircraft};
use crate::api::{CompareRequest, EnvelopeRequest, PssRequest, SensitivityRequest, SweepRequest};
use crate::envelope::{compare_sweeps, envelope, envelope_json, sensitivity};
use crate::report::{PssSetReport, SweepReport};
use crate::Error;

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// Every PSS at fixed controls: `findAll({ de_deg, da_deg, dr_deg, qr_term,
    /// gravity, theta0_deg, alpha_range_deg, alpha_step_deg, p_max_radps,
    /// paper_matrix })` (only `de_deg` is required) -> `{ controls, count,
    /// stable_count, states: [...], alpha_samples }`.
    #[wasm_bindgen(js_name = findAll)]
    pub fn find_all(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let req: PssRequest = request("findAll", args)?;
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, po, u) = (p.model, p.options, p.controls);
        let m = &self.inner.model;
        let mut cache = self.scan.borrow_mut();
        if !cache.as_ref().is_some_and(|sc| sc.matches(&po)) {
            *cache = Some(crate::pss::AlphaScan::new(m, &po).map_err(|e| js_error(&e))?);
        }
        let Some(sc) = cache.as_ref() else {
            return Err(js_error(&Error::option("findAll", "no alpha scan")));
        };
        let set = crate::pss::find_all_in(sc, m, &mo, &u, &po).map_err(|e| js_error(&e))?;
        to_js(&PssSetReport::new(&u, &set))
    }

    /// A branch diagram: the `findAll` settings plus `swept` ("aileron",
    /// "elevator" or "rudder"; default aileron), `from_deg`, `to_deg`, `step_deg`
    /// (default 0..30 step 0.5) -> `{ swept_control, fixed_controls, curves:
    /// [{ number, basic, points: [...] }], critical, seeds, warnings }`.
    pub fn sweep(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let req: SweepRequest = request("sweep", args)?;
        if req.cycles {
            return Err(js_error(&Error::option(
                "cycles",
                "the limit cycles of a sweep come from the `cycles` method",
            )));
        }
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, u, (so, _)) = (p.model, p.controls, p.options);
        let r = crate::branch::sweep(&self.inner.model, &mo, &u, &so).map_err(|e| js_error(&e))?;
        to_js(&SweepReport::new(&u, &r))
    }

    /// A critical-control map over two controls (docs/envelope.md): the PSS
    /// settings (the fixed third control among de_deg / da_deg / dr_deg) plus
    /// `pair` ("da_de", "da_dr", "de_dr"), `c1` and `c2` ({ from_deg, to_deg,
    /// step_deg }), `grid_counts`, `fold_curves`, `hopf_curves` (default true)
    /// -> the JSON of `jumpcalc envelope --json`.
    pub fn envelope(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let req: EnvelopeRequest = request("envelope", args)?;
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, u, eo) = (p.model, p.controls, p.options);
        let e = envelope(&self.inner.model, &mo, &u, &eo).map_err(|e| js_error(&e))?;
        to_js(&envelope_json(&e).map_err(|e| js_error(&e))?)
    }

    /// Sensitivity of the critical input (the fold of the basic solution) to
    /// every parameter: the `sweep` settings plus `jump` (which jump, default 0)
    /// and `fd_relative_step` (finite-difference check, default 1e-4; 0 skips
    /// it) -> `{ swept_control, critical_deg, entries: [{ parameter,
    /// dcrit_deg_per_unit, fd_dcrit_deg_per_unit }], ... }` ranked.
    pub fn sensitivity(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let req: SensitivityRequest = request("sensitivity", args)?;
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, u, so) = (p.model, p.controls, p.options);
        let s = sensitivity(&self.inner.model, &mo, &u, &so).map_err(|e| js_error(&e))?;
        to_js(&s)
    }

    /// This aircraft (A) against `other` (B) with the same `sweep` settings
    /// (the model options are A's file defaults unless given) -> `{ comparison:
    /// { jumps, folds, stability_changes: [{ what, a_deg, b_deg, change_deg }],
    /// curves_a, curves_b, warnings }, a, b }` with `a` and `b` the two sweeps
    /// (as `sweep` returns them), so that the page draws what was compared.
    pub fn compare(&self, other: &JsAircraft, args: JsValue) -> Result<JsValue, JsValue> {
        let req: CompareRequest = request("compare", args)?;
        let p = req.resolve(&self.inner).map_err(|e| js_error(&e))?;
        let (mo, u, so) = (p.model, p.controls, p.options.sweep);
        let err = |e: Error| js_error(&e);
        let ra = crate::branch::sweep(&self.inner.model, &mo, &u, &so).map_err(err)?;
        let rb = crate::branch::sweep(&other.inner.model, &mo, &u, &so).map_err(err)?;
        to_js(&CompareReport {
            comparison: compare_sweeps(&ra, &rb, &u, &so),
            a: SweepReport::new(&u, &ra),
            b: SweepReport::new(&u, &rb),
        })
    }
}

#[derive(Serialize)]
struct CompareReport {
    comparison: crate::envelope::Comparison,
    a: SweepReport,
    b: SweepReport,
}

/// Names accepted by `Aircraft.scaled` and reported by `sensitivity`.
#[wasm_bindgen(js_name = parameterNames)]
pub fn parameter_names() -> Vec<String> {
    crate::envelope::parameter_names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}
