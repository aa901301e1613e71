#!/usr/bin/env bash
# Run every cargo-fuzz target of fuzz/ for SECONDS each, one after another.
#
#   scripts/fuzz.sh [SECONDS]      default 60; CI smoke: scripts/fuzz.sh 10
#
# Works with the stable toolchain as is: cargo-fuzz needs nightly-only rustc
# flags (-Z) only for sanitizers, and the targets are built without one
# (`--sanitizer none`: the code is safe Rust and a finding is a panic), with
# debug assertions and overflow checks on. No RUSTC_BOOTSTRAP is needed (and
# changing it between runs forces a rebuild). Installs the pinned cargo-fuzz when it is missing.
# Prints the executions of each target; exits non-zero when a target
# crashes (panic, timeout, out of memory); the crashing input is in
# fuzz/artifacts/TARGET/. Corpora grow in fuzz/corpus/TARGET (git-ignored),
# starting from the committed seeds in fuzz/seeds/TARGET. See docs/fuzzing.md.
set -uo pipefail

secs="${1:-60}"
case "$secs" in
'' | *[!0-9]*)
    echo "usage: $0 [SECONDS]" >&2
    exit 2
    ;;
esac

CARGO_FUZZ_VERSION="0.13.2"
TARGETS=(aircraft_json csv_import schedule pss_preset pss_const_model workspace)
# One input may take this long (s) before libFuzzer reports a timeout (a hang).
PER_INPUT_TIMEOUT=20

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root/fuzz" || exit 2

if ! cargo fuzz --version 2>/dev/null | grep -q " $CARGO_FUZZ_VERSION"; then
    echo "== installing cargo-fuzz $CARGO_FUZZ_VERSION"
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked || exit 2
fi

FLAGS=(--sanitizer none --debug-assertions)
echo "== building ${#TARGETS[@]} targets"
cargo fuzz build "${FLAGS[@]}" || exit 2

logdir="$(mktemp -d)"
trap 'rm -rf "$logdir"' EXIT
fail=0
summary=()
for t in "${TARGETS[@]}"; do
    mkdir -p "corpus/$t"
    dirs=("corpus/$t")
    [ -d "seeds/$t" ] && dirs+=("seeds/$t")
    echo "== $t: ${secs} s"
    start=$(date +%s)
    cargo fuzz run "${FLAGS[@]}" "$t" "${dirs[@]}" -- \
        -max_total_time="$secs" -timeout="$PER_INPUT_TIMEOUT" \
        -print_final_stats=1 >"$logdir/$t.log" 2>&1
    rc=$?
    took=$(($(date +%s) - start))
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logdir/$t.log" | tail -1)
    cov=$(grep -o 'cov: [0-9]*' "$logdir/$t.log" | tail -1 | sed 's/cov: //')
    corpus=$(find "corpus/$t" -type f | wc -l)
    if [ "$rc" -ne 0 ]; then
        fail=1
        tail -n 60 "$logdir/$t.log"
        echo "!! $t FAILED (exit $rc); reproducer(s) in fuzz/artifacts/$t/:"
        ls "artifacts/$t" 2>/dev/null | sed 's/^/   /'
        summary+=("$(printf '%-16s FAILED   execs %-10s %4ss' "$t" "${execs:-?}" "$took")")
    else
        summary+=("$(printf '%-16s ok       execs %-10s %4ss  cov %-6s corpus %s' \
            "$t" "${execs:-?}" "$took" "${cov:-?}" "$corpus")")
    fi
done

echo "== fuzz summary (${secs} s per target)"
printf '%s\n' "${summary[@]}"
exit "$fail"
