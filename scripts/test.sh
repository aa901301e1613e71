#!/usr/bin/env bash
# THE test command: native tests, wasm build, Node tests of the wasm API,
# offline single-file build, headless-Chromium tests (served and file://).
# Prints each runner's summary lines and per-stage timings; full logs are in
# target/test-logs/. Exits non-zero if anything failed.
set -euo pipefail
cd "$(dirname "$0")/.."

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
run cargo-test '^ +(Running|Doc-tests) |^test result:|^failures:|^    [a-z_:]+$|panicked at' cargo test --no-fail-fast || true
if run build-wasm 'build-wasm:' ./scripts/build-wasm.sh; then
  run node-tests "$node_summary" node --test tests/node/ || true
  if run build-offline 'build-offline:' env SKIP_WASM_BUILD=1 ./scripts/build-offline.sh; then
    run browser-tests "$node_summary" node --test tests/browser/ || true
  else
    failed+=("browser-tests (not run)")
  fi
else
  failed+=("node-tests (not run)" "build-offline (not run)" "browser-tests (not run)")
fi

echo
echo "=== stage timings (s):"
for k in cargo-test build-wasm node-tests build-offline browser-tests; do
  [[ -n "${took[$k]:-}" ]] && printf '  %-14s %4d\n' "$k" "${took[$k]}"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "=== FAILED: ${failed[*]}"
  exit 1
fi
echo "=== all tests passed"
