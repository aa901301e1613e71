#!/usr/bin/env bash
# Build www/dist/jumpcalc.html: one self-contained file (JS, CSS, wasm and the
# built-in aircraft inlined) that works from file:// with no network.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${SKIP_WASM_BUILD:-}" != 1 ]]; then
  ./scripts/setup.sh
  ./scripts/build-wasm.sh
fi
python3 scripts/build-offline.py www www/dist/jumpcalc.html
