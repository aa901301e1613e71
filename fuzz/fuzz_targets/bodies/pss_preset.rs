//! Body of the `pss_preset` target: the PSS search (`jumpcalc::pss::find_all`)
//! on the paper-fighter preset, built once, with arbitrary finite controls
//! within +-90 deg, arbitrary model options and arbitrary PSS options that
//! pass `validate()`. Errors are fine; only a panic is a finding.

use crate::common::{self, Input};
use jumpcalc::pss::find_all;
use jumpcalc::Aircraft;
use std::sync::OnceLock;

static AIRCRAFT: OnceLock<Aircraft> = OnceLock::new();

fn aircraft() -> &'static Aircraft {
    AIRCRAFT.get_or_init(|| {
        let text = jumpcalc::presets::preset("paper-fighter").expect("preset exists");
        jumpcalc::parse_aircraft(text).expect("preset loads")
    })
}

pub fn run(data: &[u8]) {
    let a = aircraft();
    let mut u = Input::new(data);
    let controls = common::controls(&mut u);
    let mut mopts = a.defaults;
    if common::byte(&mut u) & 1 != 0 {
        mopts = common::model_options(&mut u);
    }
    let po = common::pss_options(&mut u, a.alpha_range_deg);
    if po.validate().is_err() {
        return;
    }
    let _ = find_all(&a.model, &mopts, &controls, &po);
}
