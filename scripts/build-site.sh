#!/usr/bin/env bash
# Write site/: a folder to upload as it is to any static host (GitHub Pages,
# Netlify, a university web space, a USB stick with a local server). It holds
# the page (index.html and its modules), the wasm module, and the single-file
# build jumpcalc.html beside it. See docs/hosting.md.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-site}
if [[ "${SKIP_WASM_BUILD:-}" != 1 ]]; then
  ./scripts/setup.sh
  ./scripts/build-wasm.sh
  SKIP_WASM_BUILD=1 ./scripts/build-offline.sh
fi
[[ -f www/pkg/jumpcalc_bg.wasm && -f www/dist/jumpcalc.html ]] ||
  { echo "build-site: www/pkg or www/dist/jumpcalc.html missing (run without SKIP_WASM_BUILD=1)" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out"
# Everything the page loads, and nothing generated for the build itself.
tar -C www --exclude=./dist -cf - . | tar -C "$out" -xf -
cp www/dist/jumpcalc.html "$out/jumpcalc.html"
files=$(find "$out" -type f | wc -l)
size=$(du -sk "$out" | awk '{print $1}')
echo "build-site: $out/ ($files files, $size KiB): upload the folder as it is; docs/hosting.md"
