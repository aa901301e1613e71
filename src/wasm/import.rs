//! Model files (DAVE-ML; JSBSim when its importer is built): inspect what a
//! file gives and lacks, and import it at a flight condition and mass into
//! an aircraft file the page then loads like any other.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::{check_keys, from_js, js_error, to_js};
use crate::import::{import_option_fields, ImportOptions};

/// True when `file_name` (and for `.xml` its root element) names a model file.
#[wasm_bindgen(js_name = isModelFile)]
pub fn is_model_file(file_name: &str, text: &str) -> bool {
    crate::import::detect(file_name, text).is_some()
}

/// `{ format, name, source, known: { S_ft2, b_ft, ... }, unsetInputs: [{ id, name, units }],
/// alphaBreakpointsDeg, notes, warnings }` (throws a named error for a bad file).
#[wasm_bindgen(js_name = inspectModel)]
pub fn inspect_model(text: &str, file_name: &str) -> Result<JsValue, JsValue> {
    let i = crate::import::inspect_model(file_name, text).map_err(|e| js_error(&e))?;
    to_js(&i)
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Imported<'a> {
    /// The reduced `jumpcalc-aircraft/1` JSON text.
    aircraft_text: String,
    name: &'a str,
    notes: &'a [String],
    warnings: &'a [String],
    trim_deg: Option<(f64, f64)>,
}

/// Import a model file with options `{ v_fps, h_ft | qbar_psf, mach, weight_lb | mass_slug,
/// g_fps2, Ix_slugft2, Iy_slugft2, Iz_slugft2, Ixz_slugft2, S_ft2, b_ft, cbar_ft,
/// de0_deg (number or "trim"), theta0_deg, alpha_grid_deg, name, map: {role: varID},
/// set: {varID: value} }`: `{ aircraftText, name, notes, warnings, trimDeg: [alpha, de] | null }`.
#[wasm_bindgen(js_name = importModel)]
pub fn import_model(text: &str, file_name: &str, options: JsValue) -> Result<JsValue, JsValue> {
    check_keys(&options, "import options", &import_option_fields())?;
    let opts: ImportOptions = from_js("import options", options)?;
    let red = crate::import::import_model(file_name, text, &opts)
        .map_err(|e| js_error(&e))?
        .ok_or_else(|| {
            js_error(&crate::Error::option(
                "file",
                format!("`{file_name}` is not a model file (.dml, .xml)"),
            ))
        })?;
    to_js(&Imported {
        aircraft_text: red.file_text(),
        name: &red.aircraft.name,
        notes: &red.aircraft.notes,
        warnings: &red.warnings,
        trim_deg: red.trim_deg,
    })
}
