#!/usr/bin/env bash
# Benchmarks of the standard workloads W1-W6: criterion natively, then the same
# workloads through the wasm API in Node and in headless Chromium. Prints a
# table and writes target/bench/summary.json. Needs the README set-up (wasm
# target, pinned wasm-bindgen, chromium, npm ci).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo bench --bench pss --bench sim -- --warm-up-time 1 --measurement-time 3
# the native side of the alternating rounds (tests/bench/interleaved.mjs)
cargo build --release --example bench_server
./scripts/build-wasm.sh
node scripts/bench.mjs
