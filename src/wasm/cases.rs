//! The paper's three cases (`crate::cases`): their definitions and their
//! evaluation on the active aircraft.

use serde::Deserialize;
use wasm_bindgen::prelude::*;

use super::{check_keys, from_js, js_error, to_js, JsAircraft};

/// The three cases as data: `[{ id, title, figures, de_deg, sweep, scenarios:
/// [{ id, figure, title, schedule, t_end_s, gravity }], scans, statements }]`.
#[wasm_bindgen(js_name = paperCaseList)]
pub fn paper_case_list() -> Result<JsValue, JsValue> {
    to_js(&crate::cases::all())
}

#[derive(Deserialize)]
struct CaseArgs {
    case: String,
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// One case evaluated on this aircraft: `paperCases({ case: "one-g" |
    /// "negative-g" | "positive-g" })` -> the case report of `jumpcalc cases
    /// --json` (statements with the paper's quote, the computed result and a
    /// verdict "agrees" | "close" | "disagrees"; scenario outcomes; sweep summary).
    #[wasm_bindgen(js_name = paperCases)]
    pub fn paper_cases(&self, args: JsValue) -> Result<JsValue, JsValue> {
        check_keys(&args, "paperCases", &["case"])?;
        let a: CaseArgs = from_js("paperCases", args)?;
        let case = crate::cases::by_id(&a.case).map_err(|e| js_error(&e))?;
        let r = crate::cases::evaluate(&case, &self.inner).map_err(|e| js_error(&e))?;
        to_js(&r)
    }
}
