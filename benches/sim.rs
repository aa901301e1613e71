//! Standard workload W4 (issue "performance"): a 30 s time history of the
//! paper's Fig. 7 schedule (de = +4, da = 18 deg for 5 s then 24 deg, varying
//! gravity, default tolerances rtol 1e-8 / atol 1e-10, samples every 0.05 s)
//! on the default aircraft, from the trim (the trim's PSS search included).
//! A second benchmark adds the PSS verification. Run `cargo bench --bench sim`.

use criterion::{criterion_group, criterion_main, Criterion};
use jumpcalc::model::{Controls, Gravity, ModelOptions};
use jumpcalc::pss::PssOptions;
use jumpcalc::sim::verify::{verify, VerifyOptions};
use jumpcalc::sim::{simulate, Initial, Scenario, Schedule, SimOptions, Theta0};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").expect("preset"))
        .expect("preset parses");
    let po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let mo = ModelOptions {
        gravity: Gravity::Varying,
        ..ac.defaults
    };
    let sc = Scenario {
        base: Controls::from_deg(4.0, 0.0, 0.0),
        schedule: Schedule::parse("0:da=18;5:da=24").expect("schedule"),
        initial: Initial::Trim(Theta0::Level),
    };
    let so = SimOptions {
        t_end: 30.0,
        ..Default::default()
    };
    c.bench_function(
        "W4 simulate Fig. 7 schedule 30 s (de=+4, 0:da=18;5:da=24, varying g)",
        |b| b.iter(|| simulate(&ac, &mo, black_box(&sc), &po, &so).expect("run")),
    );
    c.bench_function("W4 part: the trim alone (PSS search at da = 0)", |b| {
        b.iter(|| {
            jumpcalc::sim::trim(
                &ac.model,
                &mo,
                black_box(4.0f64.to_radians()),
                &po,
                Theta0::Level,
            )
            .expect("trim")
        })
    });
    c.bench_function(
        "W4+verify (final PSS set, branch continuation, jump time)",
        |b| {
            b.iter(|| {
                let r = simulate(&ac, &mo, black_box(&sc), &po, &so).expect("run");
                verify(&ac, &po, &r, &VerifyOptions::default()).expect("verify")
            })
        },
    );
}

criterion_group!(sim, benches);
criterion_main!(sim);
