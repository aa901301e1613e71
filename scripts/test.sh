#!/usr/bin/env bash
# THE test command: set-up (scripts/setup.sh --test, nothing when all is
# there), the lint gates (fastest first, so a formatting slip fails in
# seconds), native tests, wasm build, Node tests of the wasm API, offline
# single-file build and static-hosting folder, headless-Chromium tests (served,
# file:// and inside an iframe). Prints each runner's summary lines and
# per-stage timings; full logs are in target/test-logs/. Exits non-zero if
# anything failed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --test

logs=target/test-logs
mkdir -p "$logs"
failed=()
declare -A took

# run NAME SUMMARY_REGEX COMMAND...: run a stage with its output in a log,
# print its summary lines (and the log's tail on failure).
run() {
  local name=$1 summary=$2
  shift 2
  local log="$logs/$name.log" start=$SECONDS rc=0
  echo "--- $name: $*"
  "$@" >"$log" 2>&1 || rc=$?
  took[$name]=$((SECONDS - start))
  if [[ -n "$summary" ]]; then
    grep -E "$summary" "$log" || true
  fi
  if [[ $rc -ne 0 ]]; then
    echo "--- $name FAILED (exit $rc) after ${took[$name]} s; last 60 lines of $log:"
    tail -n 60 "$log"
    failed+=("$name")
    return 1
  fi
  echo "--- $name ok (${took[$name]} s)"
}

node_summary='^# (tests|pass|fail|cancelled|skipped) |^not ok '
# Lint gates. A failing gate is reported like a failing test; the tests still
# run, so one push shows everything that is wrong.
run fmt '^Diff in' cargo fmt --all -- --check || true
run clippy '^(warning|error)' cargo clippy --all-targets --locked -- -D warnings || true
run clippy-wasm '^(warning|error)' cargo clippy --lib --locked --target wasm32-unknown-unknown -- -D warnings || true
run doc '^(warning|error)' env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --locked || true
run cargo-test '^ +(Running|Doc-tests) |^test result:|^failures:|^    [a-z_:]+$|panicked at' cargo test --no-fail-fast || true
if run build-wasm 'build-wasm:' ./scripts/build-wasm.sh; then
  run node-tests "$node_summary" node --test tests/node/ || true
  if run build-offline 'build-offline:' env SKIP_WASM_BUILD=1 ./scripts/build-offline.sh; then
    run build-site 'build-site:' env SKIP_WASM_BUILD=1 ./scripts/build-site.sh || true
    run browser-tests "$node_summary" node --test tests/browser/ || true
  else
    failed+=("browser-tests (not run)")
  fi
else
  failed+=("node-tests (not run)" "build-offline (not run)" "browser-tests (not run)")
fi

echo
echo "=== stage timings (s):"
for k in fmt clippy clippy-wasm doc cargo-test build-wasm node-tests build-offline build-site browser-tests; do
  [[ -n "${took[$k]:-}" ]] && printf '  %-14s %4d\n' "$k" "${took[$k]}"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "=== FAILED: ${failed[*]}"
  exit 1
fi
echo "=== all tests passed"
