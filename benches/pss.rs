//! Standard workloads W1-W3, W5 and W6 (benches/common/workloads.rs) on the
//! default aircraft, and W7 (a 100-orbit limit-cycle family of the F-16). W4
//! (time history) is in benches/sim.rs.
//! Run `cargo bench --bench pss`.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

#[path = "common/workloads.rs"]
mod workloads;
use workloads::Setup;

fn benches(c: &mut Criterion) {
    let s = Setup::new();
    c.bench_function(
        "W1 all PSS de=+4 da=18 (with stability, prepared alpha scan)",
        |b| b.iter(|| workloads::w1(black_box(&s))),
    );
    c.bench_function("W1 cold (alpha scan built in the call)", |b| {
        b.iter(|| workloads::w1_cold(black_box(&s)))
    });
    for (name, qr) in [("W2", false), ("W3", true)] {
        c.bench_function(
            &format!("{name} aileron diagrams 0..30 step 0.5, three elevators"),
            |b| b.iter(|| workloads::diagrams(black_box(&s), qr)),
        );
    }
    let mut g = c.benchmark_group("W5");
    g.sample_size(10);
    g.bench_function("W5 40x40 (da, de) grid: stable PSS count", |b| {
        b.iter(|| workloads::w5(black_box(&s)))
    });
    g.finish();
    let mut g = c.benchmark_group("W6");
    g.sample_size(10);
    g.bench_function("W6 da-de map 31x19 with fold and Hopf curves", |b| {
        b.iter(|| workloads::w6(black_box(&s)))
    });
    g.finish();
    let cs = workloads::CyclesSetup::new();
    let mut g = c.benchmark_group("W7");
    g.sample_size(10);
    g.bench_function("W7 F-16 limit-cycle family, 100 orbits", |b| {
        b.iter(|| workloads::w7(black_box(&cs)))
    });
    g.finish();
}

criterion_group!(pss_benches, benches);
criterion_main!(pss_benches);
