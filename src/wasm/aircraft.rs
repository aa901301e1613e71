//! The `Aircraft` class: loading (JSON, CSV), summary, derivatives.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{check_keys, from_js, js_error, preset_text, to_js};
use crate::Error;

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
    pub(super) inner: crate::Aircraft,
    /// The alpha samples and coefficients of the last search (they depend on the
    /// aircraft and the alpha range / step only): reused while those stay the same.
    pub(super) scan: std::cell::RefCell<Option<crate::pss::AlphaScan>>,
}

impl JsAircraft {
    fn new(inner: crate::Aircraft) -> JsAircraft {
        JsAircraft {
            inner,
            scan: Default::default(),
        }
    }
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// Parse and validate a `jumpcalc-aircraft/1` JSON text (throws on any error).
    pub fn parse(text: &str) -> Result<JsAircraft, JsValue> {
        crate::parse_aircraft(text)
            .map(JsAircraft::new)
            .map_err(|e| js_error(&e))
    }

    /// Build an aircraft from a CSV coefficient table (an `alpha` column plus
    /// named coefficient columns) and a metadata object with the geometry,
    /// mass, inertia and flight condition (the fields of
    /// `tests/fixtures/aircraft/*.meta.json`, docs/aircraft-format.md).
    #[wasm_bindgen(js_name = fromCsv)]
    pub fn from_csv(text: &str, meta: JsValue) -> Result<JsAircraft, JsValue> {
        check_keys(&meta, "csv meta", crate::aircraft::CSV_META_FIELDS)?;
        let meta: crate::aircraft::CsvMeta = from_js("csv meta", meta)?;
        crate::aircraft::parse_coefficient_csv(text, &meta)
            .map(JsAircraft::new)
            .map_err(|e| js_error(&e))
    }

    /// A configuration variant: a copy with one curve (a name from
    /// `parameterNames()`, e.g. "n.b" for Cn_beta's dimensional derivative,
    /// or "jx", "jz") multiplied by `factor`; its name says so.
    pub fn scaled(&self, parameter: &str, factor: f64) -> Result<JsAircraft, JsValue> {
        let model = crate::envelope::scale_parameter(&self.inner.model, parameter, factor)
            .map_err(|e| js_error(&e))?;
        let mut inner = self.inner.clone();
        inner.model = model;
        inner.name = format!("{} ({parameter} x {factor})", inner.name);
        Ok(JsAircraft::new(inner))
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

/// Derivatives sampled across the alpha range, one array per name:
/// `{ alphaDeg, l_b, l_da, ... }`, the names in sorted order (as the
/// `BTreeMap` with `#[serde(flatten)]` this replaces gave them, without its
/// B-tree and flatten code).
struct DerivativeSamples {
    alpha_deg: Vec<f64>,
    values: Vec<(&'static str, Vec<f64>)>,
}

impl Serialize for DerivativeSamples {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("alphaDeg", &self.alpha_deg)?;
        for (name, v) in &self.values {
            m.serialize_entry(name, v)?;
        }
        m.end()
    }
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
        let mut alpha_deg = Vec::with_capacity(samples);
        let mut values: Vec<(&'static str, Vec<f64>)> = Vec::new();
        for i in 0..samples {
            let a = lo + (hi - lo) * i as f64 / (samples - 1) as f64;
            let c = self.inner.model.coeffs(a * crate::model::DEG);
            alpha_deg.push(a);
            // sorted by name (the order of the object's keys)
            let row = [
                ("l_b", c.l_b),
                ("l_da", c.l_da),
                ("l_dr", c.l_dr),
                ("l_p", c.l_p),
                ("l_q", c.l_q),
                ("l_r", c.l_r),
                ("m0", c.m0),
                ("m_ad", c.m_ad),
                ("m_de", c.m_de),
                ("m_q", c.m_q),
                ("n_b", c.n_b),
                ("n_da", c.n_da),
                ("n_dr", c.n_dr),
                ("n_p", c.n_p),
                ("n_q", c.n_q),
                ("n_r", c.n_r),
                ("y_b", c.y_b),
                ("y_da", c.y_da),
                ("y_dr", c.y_dr),
                ("y_p", c.y_p),
                ("y_r", c.y_r),
                ("z0", c.z0),
                ("z_de", c.z_de),
            ];
            if values.is_empty() {
                values = row
                    .iter()
                    .map(|(name, _)| (*name, Vec::with_capacity(samples)))
                    .collect();
            }
            for ((_, col), (_, v)) in values.iter_mut().zip(row) {
                col.push(v);
            }
        }
        let out = DerivativeSamples { alpha_deg, values };
        to_js(&out)
    }
}

/// Parse and validate an aircraft text and return its summary (see
/// `Aircraft.summary`) without keeping it.
#[wasm_bindgen(js_name = aircraftSummary)]
pub fn aircraft_summary(text: &str) -> Result<JsValue, JsValue> {
    JsAircraft::parse(text)?.summary()
}
