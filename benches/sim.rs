//! Standard workload W4 (issue "performance"): a 30 s time history of the
//! paper's Fig. 7 schedule (de = +4, da = 18 deg for 5 s then 24 deg, varying
//! gravity, default tolerances rtol 1e-8 / atol 1e-10, samples every 0.05 s)
//! on the default aircraft, from the trim (the trim's PSS search included).
//! A second benchmark adds the PSS verification. Run `cargo bench --bench sim`.

use criterion::{criterion_group, criterion_main, Criterion};
use jumpcalc::sim::verify::{verify, VerifyOptions};
use jumpcalc::sim::{simulate, Theta0};
use std::hint::black_box;

#[path = "common/workloads.rs"]
mod workloads;

fn benches(c: &mut Criterion) {
    let s = workloads::Setup::new();
    let (ac, po) = (&s.ac, &s.po);
    let (mo, sc, so) = workloads::w4_inputs(&s);
    c.bench_function(
        "W4 simulate Fig. 7 schedule 30 s (de=+4, 0:da=18;5:da=24, varying g)",
        |b| b.iter(|| simulate(ac, &mo, black_box(&sc), po, &so).expect("run")),
    );
    c.bench_function("W4 part: the trim alone (PSS search at da = 0)", |b| {
        b.iter(|| {
            jumpcalc::sim::trim(
                &ac.model,
                &mo,
                black_box(4.0f64.to_radians()),
                po,
                Theta0::Level,
            )
            .expect("trim")
        })
    });
    c.bench_function(
        "W4+verify (final PSS set, branch continuation, jump time)",
        |b| {
            b.iter(|| {
                let r = simulate(ac, &mo, black_box(&sc), po, &so).expect("run");
                verify(ac, po, &r, &VerifyOptions::default()).expect("verify")
            })
        },
    );
}

criterion_group!(sim, benches);
criterion_main!(sim);
