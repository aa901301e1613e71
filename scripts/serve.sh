#!/usr/bin/env bash
# Set up what is missing (first run only), build the wasm module and serve the
# page on http://127.0.0.1:${PORT:-8000}/ with the default aircraft.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build-wasm.sh
port=${PORT:-8000}
echo "serving http://127.0.0.1:$port/ (Ctrl-C to stop)"
exec python3 -m http.server --bind 127.0.0.1 "$port" -d www
