#!/usr/bin/env bash
# Build the browser module: www/pkg/{jumpcalc.js, jumpcalc_bg.wasm}.
# Needs the wasm32 target and the pinned wasm-bindgen CLI (scripts/setup.sh installs both).
set -euo pipefail
cd "$(dirname "$0")/.."

want=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [[ -z "$have" ]]; then
  echo "build-wasm: wasm-bindgen CLI not found; run ./scripts/setup.sh (it installs the pinned one), or:" >&2
  echo "  cargo install --locked --path tools/wasm-bindgen-cli" >&2
  exit 1
fi
if [[ "$have" != "$want" ]]; then
  echo "build-wasm: wasm-bindgen CLI is $have but Cargo.lock has $want; run ./scripts/setup.sh, or:" >&2
  echo "  cargo install --locked --force --path tools/wasm-bindgen-cli" >&2
  exit 1
fi

cargo build --lib --target wasm32-unknown-unknown --profile wasm
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
wasm="$target_dir/wasm32-unknown-unknown/wasm/jumpcalc.wasm"

rm -rf www/pkg
wasm-bindgen --target web --no-typescript --remove-name-section --out-dir www/pkg "$wasm"

# A module without the binding (e.g. `pub mod wasm;` missing from src/lib.rs) builds fine but is empty.
if ! grep -q '^export function version' www/pkg/jumpcalc.js; then
  echo "build-wasm: www/pkg/jumpcalc.js exports no version(): is \`#[cfg(target_arch = \"wasm32\")] pub mod wasm;\` in src/lib.rs?" >&2
  exit 1
fi

# The JS snippets the glue imports (#[wasm_bindgen(module = ...)]) are fetched
# after it; index.html preloads them. Their folder's name hashes the crate's
# name and version, so a version bump renames it.
for snippet in $(cd www && find pkg/snippets -name '*.js' 2>/dev/null | sort); do
  if ! grep -qF "<link rel=\"modulepreload\" href=\"$snippet\">" www/index.html; then
    echo "build-wasm: www/index.html does not preload $snippet; add <link rel=\"modulepreload\" href=\"$snippet\">" >&2
    exit 1
  fi
done

# wasm-opt from npm's binaryen (package.json devDependency; Debian's binaryen breaks the
# module). -O3, not -Oz: on the opt-level-3 module -O3 gave both the smaller gzip and
# 4-10% faster workloads in Node (one machine's A/B runs, see README "Benchmarks").
# Skipped when node_modules is missing (run `npm ci`).
# -ocimfs 400: binaryen inlines a function with one caller only when it is small,
# so the sweep's analysis and the per-setting PSS search stay separate functions
# (the Rust side marks them #[inline(never)]). V8 compiles each hot function
# with TurboFan while the first sweep runs, and that compile is what makes the
# first sweep slow; one 40 kB function was the worst of it. Bytes tiered up in
# the first sweeps 198 -> 171 kB; served first diagram, 9 alternating runs,
# median 625 -> 548 ms; Node W2/W3 unchanged (21/47 ms).
npm_wasm_opt=node_modules/.bin/wasm-opt
if [[ -x "$npm_wasm_opt" ]]; then
  # The features Rust's wasm32-unknown-unknown target enables by default.
  "$npm_wasm_opt" -O3 -ocimfs 400 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    www/pkg/jumpcalc_bg.wasm -o www/pkg/jumpcalc_bg.opt.wasm
  mv www/pkg/jumpcalc_bg.opt.wasm www/pkg/jumpcalc_bg.wasm
  echo "build-wasm: optimised with $("$npm_wasm_opt" --version)"
fi
echo "build-wasm: www/pkg/jumpcalc_bg.wasm $(wc -c < www/pkg/jumpcalc_bg.wasm) bytes"
