//! Body of the `pss_preset` target: the PSS search (`jumpcalc::pss::find_all`)
//! on the paper-fighter preset, built once, with arbitrary finite controls
//! within +-90 deg, arbitrary model options and arbitrary PSS options that
//! pass `validate()`. Errors are fine; a panic is a finding, and so is a returned PSS
//! whose residual fails the solver's tolerance (`common::check_set`).

use crate::common::{self, Input};
use jumpcalc::pss::find_all;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Inputs that reached `find_all` (valid options): counted by the smoke test.
pub static REACHED: AtomicUsize = AtomicUsize::new(0);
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
    REACHED.fetch_add(1, Ordering::Relaxed);
    if let Ok(set) = find_all(&a.model, &mopts, &controls, &po) {
        common::check_set(&a.model, &mopts, &controls, &po, &set);
    }
}
