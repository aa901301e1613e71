//! The PSS search (`jumpcalc::pss::find_all`) on random constant-derivative
//! models: every derivative, J factor and g/V an arbitrary finite value
//! (raw f64 within 1e4 when the bytes give one, else uniform in +-50), with
//! arbitrary finite controls, model options and valid PSS options. Errors
//! are fine; only a panic is a finding.
#![no_main]

mod common;

use arbitrary::Unstructured;
use jumpcalc::model::{AlphaDerivs, BetaDerivs, Curve, Model, PitchDerivs, RollDerivs, YawDerivs};
use jumpcalc::pss::find_all;
use libfuzzer_sys::fuzz_target;

fn value(u: &mut Unstructured) -> f64 {
    let bits: u64 = u.arbitrary().unwrap_or(0);
    let x = f64::from_bits(bits);
    if x.is_finite() && x.abs() <= 1e4 {
        x
    } else {
        -50.0 + 100.0 * ((bits >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let mut c = || Curve::Const(value(&mut u));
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
        jx: value(&mut u),
        jy: value(&mut u),
        jz: value(&mut u),
        g_over_v: value(&mut u),
        ..model
    };
    let controls = common::controls(&mut u);
    let mopts = common::model_options(&mut u);
    let po = common::pss_options(&mut u, (-30.0, 60.0));
    if po.validate().is_err() {
        return;
    }
    let _ = find_all(&model, &mopts, &controls, &po);
});
