//! PSS at one control setting, branch diagrams, two-control maps, the
//! sensitivity of the critical input, and comparisons of two aircraft.
//!
//! Every method takes one options object; absent settings take the aircraft
//! file's defaults (model options) or the core's documented defaults.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::{check_keys, from_js, js_error, to_js, JsAircraft};
use crate::branch::{SweepOptions, Swept};
use crate::envelope::{
    compare_sweeps, envelope, envelope_json, sensitivity, ControlPair, EnvelopeOptions, Range,
    SensitivityOptions,
};
use crate::model::{Controls, Gravity, ModelOptions};
use crate::pss::PssOptions;
use crate::report::{PssSetReport, SweepReport};
use crate::Error;

/// The union of every analysis method's options (degrees, seconds).
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct AnalysisArgs {
    #[serde(default)]
    pub de_deg: Option<f64>,
    #[serde(default)]
    pub da_deg: f64,
    #[serde(default)]
    pub dr_deg: f64,
    #[serde(default)]
    pub qr_term: Option<bool>,
    #[serde(default)]
    pub gravity: Option<Gravity>,
    #[serde(default)]
    pub theta0_deg: Option<f64>,
    #[serde(default)]
    pub alpha_range_deg: Option<(f64, f64)>,
    #[serde(default)]
    pub alpha_step_deg: Option<f64>,
    #[serde(default)]
    pub p_max_radps: Option<f64>,
    #[serde(default)]
    pub paper_matrix: Option<bool>,
    // sweep, sensitivity, compare
    #[serde(default)]
    pub swept: Option<Swept>,
    #[serde(default)]
    pub from_deg: Option<f64>,
    #[serde(default)]
    pub to_deg: Option<f64>,
    #[serde(default)]
    pub step_deg: Option<f64>,
    // sensitivity
    #[serde(default)]
    pub jump: Option<usize>,
    #[serde(default)]
    pub fd_relative_step: Option<f64>,
    // envelope
    #[serde(default)]
    pub pair: Option<ControlPair>,
    #[serde(default)]
    pub c1: Option<Range>,
    #[serde(default)]
    pub c2: Option<Range>,
    #[serde(default)]
    pub grid_counts: Option<bool>,
    #[serde(default)]
    pub fold_curves: Option<bool>,
    #[serde(default)]
    pub hopf_curves: Option<bool>,
    // cycles
    #[serde(default)]
    pub max_orbits: Option<usize>,
}

const PSS_KEYS: &[&str] = &[
    "de_deg",
    "da_deg",
    "dr_deg",
    "qr_term",
    "gravity",
    "theta0_deg",
    "alpha_range_deg",
    "alpha_step_deg",
    "p_max_radps",
    "paper_matrix",
];
pub(super) const SWEEP_KEYS: &[&str] = &["swept", "from_deg", "to_deg", "step_deg"];
const SENSITIVITY_KEYS: &[&str] = &["jump", "fd_relative_step"];
pub(super) const CYCLE_KEYS: &[&str] = &["max_orbits"];
const ENVELOPE_KEYS: &[&str] = &[
    "pair",
    "c1",
    "c2",
    "grid_counts",
    "fold_curves",
    "hopf_curves",
];

impl JsAircraft {
    /// Decode `args` allowing the PSS keys plus `extra` key groups.
    pub(super) fn args(
        &self,
        what: &str,
        args: JsValue,
        extra: &[&[&str]],
    ) -> Result<AnalysisArgs, JsValue> {
        let mut allowed = PSS_KEYS.to_vec();
        for group in extra {
            allowed.extend_from_slice(group);
        }
        check_keys(&args, what, &allowed)?;
        from_js(what, args)
    }

    /// Model options, PSS options and controls of `a`; `need_de` makes
    /// `de_deg` required.
    pub(super) fn options(
        &self,
        a: &AnalysisArgs,
        need_de: bool,
    ) -> Result<(ModelOptions, PssOptions, Controls), JsValue> {
        let ac = &self.inner;
        let mut mo = ac.defaults;
        if let Some(q) = a.qr_term {
            mo.qr_term = q;
        }
        if let Some(g) = a.gravity {
            mo.gravity = g;
        }
        if let Some(t) = a.theta0_deg {
            mo.theta0_deg = t;
        }
        let mut po = PssOptions {
            alpha_range_deg: a.alpha_range_deg.unwrap_or(ac.alpha_range_deg),
            ..Default::default()
        };
        if let Some(v) = a.alpha_step_deg {
            po.alpha_step_deg = v;
        }
        if let Some(v) = a.p_max_radps {
            po.p_max_radps = v;
        }
        if let Some(v) = a.paper_matrix {
            po.stability.paper_matrix = v;
        }
        po.validate().map_err(|e| js_error(&e))?;
        let de = match a.de_deg {
            Some(v) => v,
            None if need_de => {
                return Err(js_error(&Error::option(
                    "de_deg",
                    "is required (elevator, deg)",
                )))
            }
            None => 0.0,
        };
        for (name, v) in [("de_deg", de), ("da_deg", a.da_deg), ("dr_deg", a.dr_deg)] {
            if !(v.is_finite() && v.abs() <= 90.0) {
                return Err(js_error(&Error::option(
                    name,
                    format!("{v} is not within +-90 deg"),
                )));
            }
        }
        Ok((mo, po, Controls::from_deg(de, a.da_deg, a.dr_deg)))
    }

    pub(super) fn sweep_options(a: &AnalysisArgs, po: PssOptions) -> SweepOptions {
        let d = SweepOptions::default();
        SweepOptions {
            swept: a.swept.unwrap_or(d.swept),
            from_deg: a.from_deg.unwrap_or(d.from_deg),
            to_deg: a.to_deg.unwrap_or(d.to_deg),
            step_deg: a.step_deg.unwrap_or(d.step_deg),
            pss: po,
            ..d
        }
    }
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// Every PSS at fixed controls: `findAll({ de_deg, da_deg, dr_deg, qr_term,
    /// gravity, theta0_deg, alpha_range_deg, alpha_step_deg, p_max_radps,
    /// paper_matrix })` (only `de_deg` is required) -> `{ controls, count,
    /// stable_count, states: [...], alpha_samples }`.
    #[wasm_bindgen(js_name = findAll)]
    pub fn find_all(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let a = self.args("findAll", args, &[])?;
        let (mo, po, u) = self.options(&a, true)?;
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
        let a = self.args("sweep", args, &[SWEEP_KEYS])?;
        let (mo, po, u) = self.options(&a, true)?;
        let so = Self::sweep_options(&a, po);
        let r = crate::branch::sweep(&self.inner.model, &mo, &u, &so).map_err(|e| js_error(&e))?;
        to_js(&SweepReport::new(&u, &r))
    }

    /// A critical-control map over two controls (docs/envelope.md): the PSS
    /// settings (the fixed third control among de_deg / da_deg / dr_deg) plus
    /// `pair` ("da_de", "da_dr", "de_dr"), `c1` and `c2` ({ from_deg, to_deg,
    /// step_deg }), `grid_counts`, `fold_curves`, `hopf_curves` (default true)
    /// -> the JSON of `jumpcalc envelope --json`.
    pub fn envelope(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let a = self.args("envelope", args, &[ENVELOPE_KEYS])?;
        let (mo, po, u) = self.options(&a, false)?;
        let pair = a.pair.unwrap_or_default();
        let need = |r: Option<Range>, name: &str| {
            r.ok_or_else(|| {
                js_error(&Error::option(
                    name,
                    "is required: { from_deg, to_deg, step_deg }",
                ))
            })
        };
        let mut eo = EnvelopeOptions::new(pair, need(a.c1, "c1")?, need(a.c2, "c2")?, po);
        if let Some(v) = a.grid_counts {
            eo.grid_counts = v;
        }
        if let Some(v) = a.fold_curves {
            eo.fold_curves = v;
        }
        if let Some(v) = a.hopf_curves {
            eo.hopf_curves = v;
        }
        let e = envelope(&self.inner.model, &mo, &u, &eo).map_err(|e| js_error(&e))?;
        to_js(&envelope_json(&e).map_err(|e| js_error(&e))?)
    }

    /// Sensitivity of the critical input (the fold of the basic solution) to
    /// every parameter: the `sweep` settings plus `jump` (which jump, default 0)
    /// and `fd_relative_step` (finite-difference check, default 1e-4; 0 skips
    /// it) -> `{ swept_control, critical_deg, entries: [{ parameter,
    /// dcrit_deg_per_unit, fd_dcrit_deg_per_unit }], ... }` ranked.
    pub fn sensitivity(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let a = self.args("sensitivity", args, &[SWEEP_KEYS, SENSITIVITY_KEYS])?;
        let (mo, po, u) = self.options(&a, true)?;
        let d = SensitivityOptions::default();
        let so = SensitivityOptions {
            sweep: Self::sweep_options(&a, po),
            jump: a.jump.unwrap_or(d.jump),
            fd_relative_step: a.fd_relative_step.unwrap_or(d.fd_relative_step),
        };
        let s = sensitivity(&self.inner.model, &mo, &u, &so).map_err(|e| js_error(&e))?;
        to_js(&s)
    }

    /// This aircraft (A) against `other` (B) with the same `sweep` settings
    /// (the model options are A's file defaults unless given) -> `{ comparison:
    /// { jumps, folds, stability_changes: [{ what, a_deg, b_deg, change_deg }],
    /// curves_a, curves_b, warnings }, a, b }` with `a` and `b` the two sweeps
    /// (as `sweep` returns them), so that the page draws what was compared.
    pub fn compare(&self, other: &JsAircraft, args: JsValue) -> Result<JsValue, JsValue> {
        let a = self.args("compare", args, &[SWEEP_KEYS])?;
        let (mo, po, u) = self.options(&a, true)?;
        let so = Self::sweep_options(&a, po);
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
