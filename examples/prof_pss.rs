//! Per-call timings of the PSS kernels (coefficient lookup, the elimination
//! of (q, r, beta) by eqs. (6)-(12), the deflated resultant) on the paper fighter, for
//! finding which kernel a solver change moves:
//!   cargo run --release --example prof_pss
//! Wall-clock numbers of one machine; compare builds back to back.
use jumpcalc::model::{Controls, ModelOptions};
use jumpcalc::pss::elimination::eliminate;
use jumpcalc::pss::resultant::deflated_resultant;
use std::hint::black_box;
fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let m = &ac.model;
    let mo = ModelOptions::default();
    let u = Controls::from_deg(4.0, 18.0, 0.0);
    let n = 200_000;
    let t = std::time::Instant::now();
    let mut s = 0.0;
    for i in 0..n {
        let a = -0.5 + (i % 1000) as f64 * 0.0015;
        s += m.coeffs(black_box(a)).l_b;
    }
    println!("coeffs: {:.0} ns", t.elapsed().as_nanos() as f64 / n as f64);
    let c = m.coeffs(0.1);
    let t = std::time::Instant::now();
    for i in 0..n {
        let a = 0.1 + (i % 7) as f64 * 1e-3;
        let e = eliminate(m, &mo, black_box(&c), a, &u);
        s += e.a.coef(0);
    }
    println!(
        "eliminate: {:.0} ns",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let e = eliminate(m, &mo, &c, 0.1, &u);
    let t = std::time::Instant::now();
    for _ in 0..n {
        s += deflated_resultant(black_box(&e.a), &e.b, e.a0_free, e.b0_free);
    }
    println!(
        "resultant: {:.0} ns",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let po = jumpcalc::pss::PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let k = 200;
    for _ in 0..k {
        s += jumpcalc::pss::find_all(m, &mo, &u, &po)
            .unwrap()
            .states
            .len() as f64;
    }
    println!(
        "find_all: {:.0} us",
        t.elapsed().as_micros() as f64 / k as f64
    );
    let x = jumpcalc::pss::find_all(m, &mo, &u, &po).unwrap().states[0].state;
    let t = std::time::Instant::now();
    for _ in 0..20000 {
        s += jumpcalc::pss::stability::eigenvalues(m, &mo, black_box(&x), &u, &Default::default())
            .unwrap()[0]
            .0;
    }
    println!("eigen: {:.0} ns", t.elapsed().as_nanos() as f64 / 20000.0);
    let t = std::time::Instant::now();
    for _ in 0..20000 {
        s += jumpcalc::pss::solve::newton(m, &mo, &u, black_box(x), 1e-9)
            .unwrap()
            .1;
    }
    println!(
        "newton (converged start): {:.0} ns",
        t.elapsed().as_nanos() as f64 / 20000.0
    );
    println!("{s}");
}
