//! Native side of the interleaved benchmark (`tests/bench/interleaved.mjs`):
//! reads lines `W1 300` on stdin, runs that workload (benches/common/workloads.rs)
//! for about that many milliseconds, and answers with the median time per call
//! in ms. The same process serves every round, so the rounds alternate with
//! the wasm runs of the same workloads without a process start between.
//! (An example, not the library: the core has no clocks.)

#[path = "../benches/common/workloads.rs"]
mod workloads;

use std::hint::black_box;
use std::io::{BufRead, Write};
use std::time::Instant;

/// Calls per timed sample, as the wasm runs (tests/bench/workloads.mjs BATCH).
fn batch(id: &str) -> usize {
    if id == "W1" {
        20
    } else {
        1
    }
}

fn run(s: &workloads::Setup, id: &str) -> Option<usize> {
    Some(match id {
        "W1" => workloads::w1(s),
        "W2" => workloads::diagrams(s, false),
        "W3" => workloads::diagrams(s, true),
        "W4" => workloads::w4(s),
        "W5" => workloads::w5(s),
        "W6" => workloads::w6(s),
        _ => return None,
    })
}

fn main() {
    let s = workloads::Setup::new();
    let mut out = std::io::stdout().lock();
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        let mut words = line.split_whitespace();
        let (Some(id), Some(ms)) = (
            words.next(),
            words.next().and_then(|w| w.parse::<f64>().ok()),
        ) else {
            let _ = writeln!(out, "error: expected `ID MS`, got {line:?}");
            let _ = out.flush();
            continue;
        };
        if black_box(run(&s, id)).is_none() {
            let _ = writeln!(out, "error: unknown workload {id}");
            let _ = out.flush();
            continue;
        }
        let mut times = Vec::new();
        let start = Instant::now();
        while times.len() < 3 || start.elapsed().as_secs_f64() * 1e3 < ms {
            let t = Instant::now();
            for _ in 0..batch(id) {
                black_box(run(&s, id));
            }
            times.push(t.elapsed().as_secs_f64() * 1e3 / batch(id) as f64);
        }
        times.sort_by(f64::total_cmp);
        let _ = writeln!(out, "{}", times[times.len() / 2]);
        let _ = out.flush();
    }
}
