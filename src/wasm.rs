//! The browser binding (wasm32 only): the one module that names
//! wasm-bindgen, js-sys and serde-wasm-bindgen.
//!
//! Conventions, for every exported function:
//! - inputs are plain JS values (strings, numbers, plain objects), decoded
//!   with serde-wasm-bindgen; outputs are plain JS objects or strings;
//! - every failure is thrown as a JS `Error` whose `name` is
//!   [`Error::kind`] and whose `message` is the error's `Display`;
//! - nothing here unwraps: no input can cause a panic.
//!
//! Adding a solver entry point is one function: decode the options with
//! [`from_js`], call the core, return [`to_js`] of the result.

use serde::{de::DeserializeOwned, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use serde::Deserialize;

use crate::branch::{SweepOptions, Swept};
use crate::model::{Controls, ModelOptions};
use crate::plot::{line_plot_svg, PlotSpec};
use crate::pss::PssOptions;
use crate::report::{PssReport, PssSetReport, SweepReport};
use crate::sim::schedule::{Action, Schedule, ScheduleItem, Surface};
use crate::sim::{Initial, Scenario, SimOptions, Theta0};
use crate::{presets, Error};

/// A `jumpcalc::Error` as a JS `Error` (name = kind, message = Display).
fn js_error(e: &Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    err.set_name(e.kind());
    err.into()
}

/// Decode a JS value into a Rust type; a shape mismatch is an `InvalidOption`.
fn from_js<T: DeserializeOwned>(what: &str, value: JsValue) -> Result<T, JsValue> {
    serde_wasm_bindgen::from_value(value).map_err(|e| js_error(&Error::option(what, e.to_string())))
}

/// serde-wasm-bindgen ignores `deny_unknown_fields`, so typos in option
/// objects are caught here: every own key of `value` (when it is a plain
/// object) must be in `allowed`.
fn check_keys(value: &JsValue, path: &str, allowed: &[&str]) -> Result<(), JsValue> {
    let Some(obj) = value.dyn_ref::<js_sys::Object>() else {
        return Ok(()); // not an object: the decoder reports the type error
    };
    if js_sys::Array::is_array(value) {
        return Ok(());
    }
    for key in js_sys::Object::keys(obj).iter() {
        let key = key.as_string().unwrap_or_default();
        if !allowed.contains(&key.as_str()) {
            return Err(js_error(&Error::UnknownField {
                field: format!("{path}.{key}"),
                expected: allowed.join(", "),
            }));
        }
    }
    Ok(())
}

/// [`check_keys`] on every element of the array `obj[field]`, if it is one.
fn check_array_keys(
    obj: &JsValue,
    path: &str,
    field: &str,
    allowed: &[&str],
) -> Result<(), JsValue> {
    let Ok(items) = js_sys::Reflect::get(obj, &JsValue::from_str(field)) else {
        return Ok(());
    };
    if !js_sys::Array::is_array(&items) {
        return Ok(());
    }
    for (i, item) in js_sys::Array::from(&items).iter().enumerate() {
        check_keys(&item, &format!("{path}.{field}[{i}]"), allowed)?;
    }
    Ok(())
}

/// Encode a Rust value as a plain JS object (maps as objects, not `Map`).
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let ser = serde_wasm_bindgen::Serializer::json_compatible();
    value
        .serialize(&ser)
        .map_err(|e| js_error(&Error::option("result", e.to_string())))
}

/// The crate version, e.g. "0.1.0".
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Names of the built-in aircraft, the default first.
#[wasm_bindgen(js_name = presetNames)]
pub fn preset_names() -> Vec<String> {
    presets::preset_names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// Name of the default built-in aircraft.
#[wasm_bindgen(js_name = defaultPreset)]
pub fn default_preset() -> String {
    presets::DEFAULT_PRESET.to_string()
}

/// The JSON text of a built-in aircraft (throws `InvalidOption` for an unknown name).
#[wasm_bindgen(js_name = presetText)]
pub fn preset_text(name: &str) -> Result<String, JsValue> {
    presets::preset(name).map(str::to_string).ok_or_else(|| {
        js_error(&Error::option(
            "preset",
            format!(
                "no built-in aircraft named {name:?} (known: {})",
                presets::preset_names().join(", ")
            ),
        ))
    })
}

/// What the page shows about a loaded aircraft.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct AircraftSummary<'a> {
    name: &'a str,
    source: &'a str,
    alpha_range_deg: (f64, f64),
    table_limits_deg: Option<(f64, f64)>,
    principal_axis_rotation_deg: Option<f64>,
    /// What the loader assumed or converted, in words.
    notes: &'a [String],
    file_notes: Option<&'a str>,
    provenance: Option<&'a str>,
}

/// A parsed, validated aircraft, kept on the Rust side. Solver entry points
/// are methods of this class (one binding each).
#[wasm_bindgen(js_name = Aircraft)]
pub struct JsAircraft {
    inner: crate::Aircraft,
    /// The alpha samples and coefficients of the last search (they depend on the
    /// aircraft and the alpha range / step only): reused while those stay the same.
    scan: std::cell::RefCell<Option<crate::pss::AlphaScan>>,
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// Parse and validate a `jumpcalc-aircraft/1` JSON text (throws on any error).
    pub fn parse(text: &str) -> Result<JsAircraft, JsValue> {
        crate::parse_aircraft(text)
            .map(|inner| JsAircraft {
                inner,
                scan: Default::default(),
            })
            .map_err(|e| js_error(&e))
    }

    /// Load a built-in aircraft by name.
    pub fn preset(name: &str) -> Result<JsAircraft, JsValue> {
        JsAircraft::parse(&preset_text(name)?)
    }

    /// The aircraft's name.
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// `{ name, source, alphaRangeDeg: [min, max], tableLimitsDeg, principalAxisRotationDeg,
    /// notes: [...], fileNotes, provenance }`.
    pub fn summary(&self) -> Result<JsValue, JsValue> {
        let a = &self.inner;
        to_js(&AircraftSummary {
            name: &a.name,
            source: &a.source,
            alpha_range_deg: a.alpha_range_deg,
            table_limits_deg: a.table_limits_deg,
            principal_axis_rotation_deg: a.principal_axis_rotation_deg,
            notes: &a.notes,
            file_notes: a.file_notes.as_deref(),
            provenance: a.provenance.as_deref(),
        })
    }
}

/// Most samples [`JsAircraft::derivatives`] returns.
pub const MAX_DERIVATIVE_SAMPLES: usize = 2001;

/// Derivatives sampled across the alpha range, one array per name.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct DerivativeSamples {
    alpha_deg: Vec<f64>,
    #[serde(flatten)]
    values: std::collections::BTreeMap<&'static str, Vec<f64>>,
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// `samples` points (2..=2001) across the alpha range:
    /// `{ alphaDeg: [...], l_b: [...], n_b: [...], ... }` with every plain dimensional
    /// derivative of the model (1/s^2 for moments, 1/s for forces; per radian).
    pub fn derivatives(&self, samples: usize) -> Result<JsValue, JsValue> {
        if !(2..=MAX_DERIVATIVE_SAMPLES).contains(&samples) {
            return Err(js_error(&Error::option(
                "samples",
                format!("{samples} is outside 2..={MAX_DERIVATIVE_SAMPLES}"),
            )));
        }
        let (lo, hi) = self.inner.alpha_range_deg;
        let mut out = DerivativeSamples {
            alpha_deg: Vec::with_capacity(samples),
            values: Default::default(),
        };
        for i in 0..samples {
            let a = lo + (hi - lo) * i as f64 / (samples - 1) as f64;
            let c = self.inner.model.coeffs(a * crate::model::DEG);
            out.alpha_deg.push(a);
            for (name, v) in [
                ("l_b", c.l_b),
                ("l_p", c.l_p),
                ("l_q", c.l_q),
                ("l_r", c.l_r),
                ("l_da", c.l_da),
                ("l_dr", c.l_dr),
                ("m0", c.m0),
                ("m_q", c.m_q),
                ("m_ad", c.m_ad),
                ("m_de", c.m_de),
                ("n_b", c.n_b),
                ("n_p", c.n_p),
                ("n_q", c.n_q),
                ("n_r", c.n_r),
                ("n_da", c.n_da),
                ("n_dr", c.n_dr),
                ("z0", c.z0),
                ("z_de", c.z_de),
                ("y_b", c.y_b),
                ("y_p", c.y_p),
                ("y_r", c.y_r),
                ("y_da", c.y_da),
                ("y_dr", c.y_dr),
            ] {
                out.values.entry(name).or_default().push(v);
            }
        }
        to_js(&out)
    }
}

/// Controls and analysis settings shared by `findAll` and `sweep` (degrees;
/// absent settings take the aircraft file's defaults).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AnalysisArgs {
    de_deg: f64,
    #[serde(default)]
    da_deg: f64,
    #[serde(default)]
    dr_deg: f64,
    #[serde(default)]
    qr_term: Option<bool>,
    #[serde(default)]
    theta0_deg: Option<f64>,
    #[serde(default)]
    alpha_step_deg: Option<f64>,
    #[serde(default)]
    p_max_radps: Option<f64>,
    #[serde(default)]
    paper_matrix: Option<bool>,
    // sweep only
    #[serde(default)]
    swept: Option<Swept>,
    #[serde(default)]
    from_deg: Option<f64>,
    #[serde(default)]
    to_deg: Option<f64>,
    #[serde(default)]
    step_deg: Option<f64>,
}

const PSS_KEYS: &[&str] = &[
    "de_deg",
    "da_deg",
    "dr_deg",
    "qr_term",
    "theta0_deg",
    "alpha_step_deg",
    "p_max_radps",
    "paper_matrix",
];
const SWEEP_KEYS: &[&str] = &["swept", "from_deg", "to_deg", "step_deg"];

impl JsAircraft {
    fn analysis_args(
        &self,
        what: &str,
        args: JsValue,
        sweep: bool,
    ) -> Result<AnalysisArgs, JsValue> {
        let mut allowed = PSS_KEYS.to_vec();
        if sweep {
            allowed.extend_from_slice(SWEEP_KEYS);
        }
        check_keys(&args, what, &allowed)?;
        from_js(what, args)
    }

    fn options(&self, a: &AnalysisArgs) -> Result<(ModelOptions, PssOptions, Controls), JsValue> {
        let ac = &self.inner;
        let mut mo = ac.defaults;
        if let Some(q) = a.qr_term {
            mo.qr_term = q;
        }
        if let Some(t) = a.theta0_deg {
            mo.theta0_deg = t;
        }
        let mut po = PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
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
        for (name, v) in [
            ("de_deg", a.de_deg),
            ("da_deg", a.da_deg),
            ("dr_deg", a.dr_deg),
        ] {
            if !(v.is_finite() && v.abs() <= 90.0) {
                return Err(js_error(&Error::option(
                    name,
                    format!("{v} is not within +-90 deg"),
                )));
            }
        }
        Ok((mo, po, Controls::from_deg(a.de_deg, a.da_deg, a.dr_deg)))
    }
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// Every PSS at fixed controls: `findAll({ de_deg, da_deg, dr_deg, qr_term,
    /// theta0_deg, alpha_step_deg, p_max_radps, paper_matrix })` (only `de_deg`
    /// is required) -> `{ controls, count, stable_count, states: [...], alpha_samples }`.
    #[wasm_bindgen(js_name = findAll)]
    pub fn find_all(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let a = self.analysis_args("findAll", args, false)?;
        let (mo, po, u) = self.options(&a)?;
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
        let a = self.analysis_args("sweep", args, true)?;
        let (mo, po, u) = self.options(&a)?;
        let d = SweepOptions::default();
        let so = SweepOptions {
            swept: a.swept.unwrap_or(d.swept),
            from_deg: a.from_deg.unwrap_or(d.from_deg),
            to_deg: a.to_deg.unwrap_or(d.to_deg),
            step_deg: a.step_deg.unwrap_or(d.step_deg),
            pss: po,
            ..d
        };
        let r = crate::branch::sweep(&self.inner.model, &mo, &u, &so).map_err(|e| js_error(&e))?;
        to_js(&SweepReport::new(&u, &r))
    }
}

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
struct SimReport<'a> {
    status: &'static str,
    t_stop_s: f64,
    samples: &'a crate::sim::Samples,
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
                "verify", "schedule",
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
            de_deg: a.de_deg,
            da_deg: 0.0,
            dr_deg: 0.0,
            qr_term: a.qr_term,
            theta0_deg: None,
            alpha_step_deg: None,
            p_max_radps: None,
            paper_matrix: None,
            swept: None,
            from_deg: None,
            to_deg: None,
            step_deg: None,
        };
        let (mo, po, base) = self.options(&base_args)?;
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
            })
        } else {
            None
        };
        to_js(&SimReport {
            status: res.status.name(),
            t_stop_s: res.t_stop,
            samples: &res.samples,
            trim: res.trim.as_ref().map(|t| TrimReport {
                alpha_deg: t.state.alpha / crate::model::DEG,
                theta0_deg: t.theta0_deg,
                stable: t.stable,
                candidates: t.candidates,
            }),
            stats: res.stats,
            verification,
        })
    }
}

/// Parse and validate an aircraft text and return its summary (see
/// `Aircraft.summary`) without keeping it.
#[wasm_bindgen(js_name = aircraftSummary)]
pub fn aircraft_summary(text: &str) -> Result<JsValue, JsValue> {
    JsAircraft::parse(text)?.summary()
}

/// Draw a line plot (a `PlotSpec` object: title, x_label, y_label, width,
/// height, series [{name, points: [[x, y], ...], style, colour, label}],
/// ref_lines [{y, label}], x_range, y_range) as an SVG string.
///
/// Text is measured through the DOM: call it on the page's main thread.
#[wasm_bindgen(js_name = plotSvg)]
pub fn plot_svg(spec: JsValue) -> Result<String, JsValue> {
    check_keys(
        &spec,
        "plot",
        &[
            "title",
            "x_label",
            "y_label",
            "width",
            "height",
            "series",
            "ref_lines",
            "x_range",
            "y_range",
        ],
    )?;
    check_array_keys(
        &spec,
        "plot",
        "series",
        &["name", "points", "style", "colour", "label"],
    )?;
    check_array_keys(&spec, "plot", "ref_lines", &["y", "label"])?;
    let spec: PlotSpec = from_js("plot", spec)?;
    line_plot_svg(&spec).map_err(|e| js_error(&e))
}
