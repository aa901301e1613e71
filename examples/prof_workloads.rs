//! Profiling driver for the standard workloads of benches/pss.rs and
//! benches/sim.rs, one run each, for callgrind instruction counts:
//!   valgrind --tool=callgrind target/release/examples/prof_workloads w2
//! Arguments: w1 (prepared alpha scan), w1cold, w2, w3, w4, w5. Prints a
//! checksum of the results so that the work cannot be optimised away.
use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::model::{Controls, Gravity, ModelOptions};
use jumpcalc::pss::{find_all, find_all_in, AlphaScan, PssOptions, Stability};
use jumpcalc::sim::{simulate, Initial, Scenario, Schedule, SimOptions, Theta0};

fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let mo = ModelOptions::default();
    let which = std::env::args().nth(1).unwrap_or_else(|| "w2".into());
    let out: usize = match which.as_str() {
        "w1" => {
            let scan = AlphaScan::new(&ac.model, &po).unwrap();
            find_all_in(
                &scan,
                &ac.model,
                &mo,
                &Controls::from_deg(4.0, 18.0, 0.0),
                &po,
            )
            .unwrap()
            .states
            .len()
        }
        "w1cold" => find_all(&ac.model, &mo, &Controls::from_deg(4.0, 18.0, 0.0), &po)
            .unwrap()
            .states
            .len(),
        "w2" | "w3" => {
            let mo = ModelOptions {
                qr_term: which == "w3",
                ..Default::default()
            };
            let so = SweepOptions {
                pss: po,
                ..Default::default()
            };
            let mut n = 0;
            for de in [-2.8, 4.0, -10.8] {
                let r = sweep(&ac.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so).unwrap();
                n += r.branches.iter().map(|b| b.points.len()).sum::<usize>();
                n += r.critical.folds.len();
            }
            n
        }
        "w4" => {
            let mo = ModelOptions {
                gravity: Gravity::Varying,
                ..ac.defaults
            };
            let sc = Scenario {
                base: Controls::from_deg(4.0, 0.0, 0.0),
                schedule: Schedule::parse("0:da=18;5:da=24").unwrap(),
                initial: Initial::Trim(Theta0::Level),
            };
            let so = SimOptions {
                t_end: 30.0,
                ..Default::default()
            };
            simulate(&ac, &mo, &sc, &po, &so).unwrap().samples.t_s.len()
        }
        "w5" => {
            let scan = AlphaScan::new(&ac.model, &po).unwrap();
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
        }
        w => panic!("unknown workload {w}"),
    };
    println!("{which}: {out}");
}
