//! Profiling driver for the standard workloads (benches/common/workloads.rs),
//! one run each, for callgrind instruction counts:
//!   valgrind --tool=callgrind target/release/examples/prof_workloads w2
//! Arguments: w1 (prepared alpha scan), w1cold, w2, w3, w4, w5, w6, w7 (limit
//! cycles; its sweep is set up outside the timed part). Prints a checksum of
//! the results so that the work cannot be optimised away, and the time of the
//! workload itself.

#[path = "../benches/common/workloads.rs"]
mod workloads;

fn main() {
    let s = workloads::Setup::new();
    let which = std::env::args().nth(1).unwrap_or_else(|| "w2".into());
    if which == "w7" {
        let c = workloads::CyclesSetup::new();
        let t = std::time::Instant::now();
        let out = workloads::w7(&c);
        println!("w7: {out} orbits in {:?}", t.elapsed());
        return;
    }
    let out = match which.as_str() {
        "w1" => workloads::w1(&s),
        "w1cold" => workloads::w1_cold(&s),
        "w2" => workloads::diagrams(&s, false),
        "w3" => workloads::diagrams(&s, true),
        "w4" => workloads::w4(&s),
        "w5" => workloads::w5(&s),
        "w6" => workloads::w6(&s),
        w => {
            eprintln!("unknown workload {w}: give w1, w1cold, w2, w3, w4, w5, w6 or w7");
            std::process::exit(2);
        }
    };
    println!("{which}: {out}");
}
