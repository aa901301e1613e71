//! The paper's three cases (`crate::cases`): their definitions and their
//! evaluation on the active aircraft.

use wasm_bindgen::prelude::*;

use super::{js_error, request, to_js, JsAircraft};
use crate::api::CasesRequest;

/// The three cases as data: `[{ id, title, figures, de_deg, sweep, scenarios:
/// [{ id, figure, title, schedule, t_end_s, gravity }], scans, statements }]`.
#[wasm_bindgen(js_name = paperCaseList)]
pub fn paper_case_list() -> Result<JsValue, JsValue> {
    to_js(&crate::cases::all())
}

#[wasm_bindgen(js_class = Aircraft)]
impl JsAircraft {
    /// One case evaluated on this aircraft: `paperCases({ case: "one-g" |
    /// "negative-g" | "positive-g" })` -> the case report of `jumpcalc cases
    /// --json` (statements with the paper's quote, the computed result and a
    /// verdict "agrees" | "close" | "disagrees"; scenario outcomes; sweep summary).
    #[wasm_bindgen(js_name = paperCases)]
    pub fn paper_cases(&self, args: JsValue) -> Result<JsValue, JsValue> {
        let req: CasesRequest = request("paperCases", args)?;
        let err = |e: crate::Error| js_error(&e);
        crate::api::range::required("case", req.case.as_ref(), "one-g, negative-g or positive-g")
            .map_err(err)?;
        let cases = req.resolve().map_err(err)?;
        let Some(case) = cases.first() else {
            return Err(err(crate::Error::option("case", "no such case")));
        };
        let r = crate::cases::evaluate(case, &self.inner).map_err(err)?;
        to_js(&r)
    }
}
