//! The workspace (`crate::workspace`): saved files and permalinks, validated
//! in Rust like aircraft files. JS objects cross as plain objects; a field
//! the page does not set is left out (null is a type error).

use wasm_bindgen::prelude::*;

use super::{from_js, js_error, to_js};
use crate::workspace::Workspace;

fn of_object(value: JsValue) -> Result<Workspace, JsValue> {
    let v: serde_json::Value = from_js("workspace", value)?;
    Workspace::from_value(v).map_err(|e| js_error(&e))
}

/// A saved workspace file's text -> the validated workspace object (defaults filled in).
#[wasm_bindgen(js_name = workspaceFromJson)]
pub fn workspace_from_json(text: &str) -> Result<JsValue, JsValue> {
    to_js(&Workspace::from_json(text).map_err(|e| js_error(&e))?)
}

/// A permalink's query string (with or without `?`) -> the workspace object.
#[wasm_bindgen(js_name = workspaceFromQuery)]
pub fn workspace_from_query(query: &str) -> Result<JsValue, JsValue> {
    to_js(&Workspace::from_query(query).map_err(|e| js_error(&e))?)
}

/// The page's state object -> the text of a workspace file (validated first).
#[wasm_bindgen(js_name = workspaceToJson)]
pub fn workspace_to_json(value: JsValue) -> Result<String, JsValue> {
    Ok(of_object(value)?.to_json())
}

/// The page's state object (aircraft preset or packed) -> a permalink query
/// without `?`, default values left out.
#[wasm_bindgen(js_name = workspaceToQuery)]
pub fn workspace_to_query(value: JsValue) -> Result<String, JsValue> {
    of_object(value)?.to_query().map_err(|e| js_error(&e))
}

/// The default workspace object.
#[wasm_bindgen(js_name = workspaceDefault)]
pub fn workspace_default() -> Result<JsValue, JsValue> {
    to_js(&Workspace::default())
}
