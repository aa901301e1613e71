//! Body of the `pss_const_model` target: the PSS search
//! (`jumpcalc::pss::find_all`) on random constant-derivative models: every
//! derivative, J factor and g/V typical, scaled, uniform in +-50 or any finite
//! f64 within 1e4 (see `value`), with arbitrary finite controls, model options
//! and valid PSS options. Errors are fine; a panic is a finding, and so is a returned PSS
//! whose residual fails the solver's tolerance (`common::check_set`).

use crate::common::{self, Input};
use jumpcalc::model::{AlphaDerivs, BetaDerivs, Curve, Model, PitchDerivs, RollDerivs, YawDerivs};
use jumpcalc::pss::find_all;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Inputs that reached `find_all` (valid options): counted by the smoke test.
pub static REACHED: AtomicUsize = AtomicUsize::new(0);

/// Typical values (midpoints of the plausible ranges of tests/properties.rs),
/// in the order jx, jy, jz, g/V, then the curves as in `Model`.
const TYPICAL: [f64; 29] = [
    0.75, 0.89, 0.65, 0.05, -17.5, -1.7, 0.0, 0.75, 16.0, 2.5, 0.0, -5.0, -0.65, -0.1, -7.5, 3.75,
    0.0, 0.0, -0.35, 0.25, -2.25, 0.0, -0.55, -0.05, -0.125, 0.0, 0.005, 0.005, 0.015,
];

/// Value of field `i`: chosen by a tag byte among the typical value (also
/// for an exhausted input), the typical value scaled by [-1, 3], uniform in
/// +-50, or a raw f64 (any finite value within 1e4: 0, -0.0, subnormals...).
/// All-zero models are reachable but not the default: they make every alpha
/// a root of the resultant and take about a second per input.
fn value(u: &mut Input, i: usize) -> f64 {
    let t = TYPICAL[i];
    match common::byte(u) % 4 {
        0 => t,
        1 => t * common::in_range(u, -1.0, 3.0),
        2 => common::in_range(u, -50.0, 50.0),
        _ => common::finite_within(u, 1e4),
    }
}

pub fn run(data: &[u8]) {
    let mut u = Input::new(data);
    let mut i = 3;
    let mut c = || {
        i += 1;
        Curve::Const(value(&mut u, i))
    };
    let model = Model {
        jx: 0.0,
        jy: 0.0,
        jz: 0.0,
        g_over_v: 0.0,
        roll: RollDerivs {
            beta: c(),
            p: c(),
            q: c(),
            r: c(),
            da: c(),
            dr: c(),
        },
        pitch: PitchDerivs {
            constant: c(),
            alpha: c(),
            q: c(),
            alphadot: c(),
            de: c(),
        },
        yaw: YawDerivs {
            beta: c(),
            p: c(),
            q: c(),
            r: c(),
            da: c(),
            dr: c(),
        },
        alpha: AlphaDerivs {
            constant: c(),
            alpha: c(),
            de: c(),
        },
        beta: BetaDerivs {
            beta: c(),
            p: c(),
            r: c(),
            da: c(),
            dr: c(),
        },
    };
    let model = Model {
        jx: value(&mut u, 0),
        jy: value(&mut u, 1),
        jz: value(&mut u, 2),
        g_over_v: value(&mut u, 3),
        ..model
    };
    let controls = common::controls(&mut u);
    let mopts = common::model_options(&mut u);
    let po = common::pss_options(&mut u, (-30.0, 60.0));
    if po.validate().is_err() {
        return;
    }
    REACHED.fetch_add(1, Ordering::Relaxed);
    if let Ok(set) = find_all(&model, &mopts, &controls, &po) {
        common::check_set(&model, &mopts, &controls, &po, &set);
    }
}
