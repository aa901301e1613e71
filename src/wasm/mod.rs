//! The browser binding (wasm32 only): the one module that names
//! wasm-bindgen, js-sys and serde-wasm-bindgen.
//!
//! Conventions, for every exported function:
//! - inputs are plain JS values (strings, numbers, plain objects), decoded
//!   with serde-wasm-bindgen; outputs are plain JS objects or strings
//!   (written as a [`crate::tape`] and built by `www/js/tape.js`);
//! - every failure is thrown as a JS `Error` whose `name` is
//!   [`Error::kind`] and whose `message` is the error's `Display`;
//! - nothing here unwraps: no input can cause a panic.
//!
//! Adding a solver entry point is one function: decode the options with
//! [`from_js`], call the core, return [`to_js`] of the result.
//!
//! Submodules: `aircraft` (the `Aircraft` class: loading, summary,
//! derivatives, CSV import, parameter scaling), `analysis` (PSS, sweeps,
//! maps, sensitivity, comparison), `cycles` (limit-cycle families), `sim` (time histories), `plot` (SVG),
//! `cases` (the paper's three cases), `state` (workspace files, permalinks),
//! `import` (model files: DAVE-ML).

mod aircraft;
mod analysis;
mod cases;
mod cycles;
mod import;
mod plot;
mod sim;
mod state;

pub use aircraft::JsAircraft;

use serde::{de::DeserializeOwned, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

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

/// Decode an analysis request (`crate::api`): its keys checked against the
/// request's own fields (an `UnknownField` naming the key), then decoded; a
/// value of the wrong type or an unknown name is an `InvalidOption` naming
/// its key, with serde's message, as the command line reports the same flag.
fn request<T: DeserializeOwned>(what: &str, value: JsValue) -> Result<T, JsValue> {
    check_keys(&value, what, crate::api::fields::<T>())?;
    let e = match serde_wasm_bindgen::from_value(value.clone()) {
        Ok(v) => return Ok(v),
        Err(e) => e,
    };
    // which key: every field has a default, so an object with only the
    // faulty key fails alone
    if let Some(obj) = value.dyn_ref::<js_sys::Object>() {
        for key in js_sys::Object::keys(obj).iter() {
            let one = js_sys::Object::new();
            let v = js_sys::Reflect::get(obj, &key)?;
            js_sys::Reflect::set(&one, &key, &v)?;
            if let Err(e) = serde_wasm_bindgen::from_value::<T>(one.into()) {
                let key = key.as_string().unwrap_or_default();
                return Err(js_error(&crate::api::range::decode_error(
                    &key,
                    serde_message(&e),
                )));
            }
        }
    }
    Err(js_error(&Error::option(what, serde_message(&e))))
}

/// serde's message of a decode error (its JS `Error` shows as "Error: ...").
fn serde_message(e: &serde_wasm_bindgen::Error) -> String {
    let s = e.to_string();
    match s.strip_prefix("Error: ") {
        Some(m) => m.to_string(),
        None => s,
    }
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

#[wasm_bindgen(module = "/www/js/tape.js")]
extern "C" {
    /// Build the JS value of a tape (`ops` and `nums` are read, not kept).
    #[wasm_bindgen(js_name = decodeTape, catch)]
    fn decode_tape(
        ops: &[u32],
        nums: &[f64],
        text: &str,
        spans: &[u32],
    ) -> Result<JsValue, JsValue>;
}

/// Encode a Rust value as a plain JS value, as serde-wasm-bindgen's
/// `json_compatible()` would (objects, not `Map`; `None` as null), but with
/// one call into JS instead of one per field and number.
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let t = crate::tape::encode(value).map_err(|e| js_error(&e))?;
    decode_tape(&t.ops, &t.nums, &t.text, &t.spans)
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
