//! Standard workloads W1-W3, W5 and W6 (issues "performance" and "beyond the
//! paper") on the default aircraft. W4 (time history) is in benches/sim.rs.
//! Run `cargo bench --bench pss`.

use criterion::{criterion_group, criterion_main, Criterion};
use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::envelope::{envelope, ControlPair, EnvelopeOptions, Range};
use jumpcalc::model::{Controls, ModelOptions};
use jumpcalc::pss::{find_all, find_all_in, AlphaScan, PssOptions, Stability};
use std::hint::black_box;

fn aircraft() -> jumpcalc::Aircraft {
    jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").expect("preset"))
        .expect("preset parses")
}

fn pss_options(ac: &jumpcalc::Aircraft) -> PssOptions {
    PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    }
}

fn benches(c: &mut Criterion) {
    let ac = aircraft();
    let po = pss_options(&ac);
    let mo = ModelOptions::default();
    let scan = AlphaScan::new(&ac.model, &po).unwrap();
    c.bench_function(
        "W1 all PSS de=+4 da=18 (with stability, prepared alpha scan)",
        |b| {
            b.iter(|| {
                find_all_in(
                    &scan,
                    &ac.model,
                    &mo,
                    &Controls::from_deg(4.0, 18.0, 0.0),
                    black_box(&po),
                )
                .unwrap()
            })
        },
    );
    c.bench_function("W1 cold (alpha scan built in the call)", |b| {
        b.iter(|| {
            find_all(
                &ac.model,
                &mo,
                &Controls::from_deg(4.0, 18.0, 0.0),
                black_box(&po),
            )
            .unwrap()
        })
    });
    for (name, qr) in [("W2", false), ("W3", true)] {
        let mo = ModelOptions {
            qr_term: qr,
            ..Default::default()
        };
        let so = SweepOptions {
            pss: po,
            ..Default::default()
        };
        c.bench_function(
            &format!("{name} aileron diagrams 0..30 step 0.5, three elevators"),
            |b| {
                b.iter(|| {
                    for de in [-2.8, 4.0, -10.8] {
                        black_box(
                            sweep(&ac.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so).unwrap(),
                        );
                    }
                })
            },
        );
    }
    let mut g = c.benchmark_group("W5");
    g.sample_size(10);
    g.bench_function("W5 40x40 (da, de) grid: stable PSS count", |b| {
        b.iter(|| {
            let mut n = 0;
            for i in 0..40 {
                for j in 0..40 {
                    let u = Controls::from_deg(
                        -12.0 + 18.0 * j as f64 / 39.0,
                        30.0 * i as f64 / 39.0,
                        0.0,
                    );
                    let s = find_all_in(&scan, &ac.model, &mo, &u, &po).unwrap();
                    n += s
                        .states
                        .iter()
                        .filter(|p| p.stability == Stability::Stable)
                        .count();
                }
            }
            n
        })
    });
    g.finish();
    // W6: the page's default da-de map: grid counts plus the fold and Hopf
    // boundaries continued exactly (tests/bench/workloads.mjs has the same).
    let mut g = c.benchmark_group("W6");
    g.sample_size(10);
    let eo = EnvelopeOptions::new(
        ControlPair::DaDe,
        Range::new(0.0, 30.0, 1.0),
        Range::new(-12.0, 6.0, 1.0),
        po,
    );
    g.bench_function("W6 da-de map 31x19 with fold and Hopf curves", |b| {
        b.iter(|| {
            let e = envelope(&ac.model, &mo, &Controls::default(), &eo).unwrap();
            black_box(e.grid.len() + e.fold_curves.len())
        })
    });
    g.finish();
}

criterion_group!(pss_benches, benches);
criterion_main!(pss_benches);
