// A/B of two wasm builds in one Node process: the calls alternate (A, B, A, B...),
// so that a machine whose speed drifts (it does, by 1.5x within an hour, on the
// machines this was written on) slows both alike. Prints each build's median and
// the median of the per-round ratios B/A, for each workload asked for.
// usage: node scripts/ab-wasm.mjs PKG_A PKG_B [W1 W2 ...] [--secs S]
// PKG_* are directories holding jumpcalc.js and jumpcalc_bg.wasm (as www/pkg after
// ./scripts/build-wasm.sh; copy one away before building the other).
import { readFileSync } from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { workloads, BATCH } from "../tests/bench/workloads.mjs";

const args = process.argv.slice(2);
let secs = 8;
const rest = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === "--secs") secs = Number(args[++i]);
  else rest.push(args[i]);
}
const [dirA, dirB, ...ids] = rest;
if (!dirA || !dirB || !(secs > 0)) {
  console.error("usage: node scripts/ab-wasm.mjs PKG_A PKG_B [W1 W2 ...] [--secs S]");
  process.exit(2);
}

async function load(dir) {
  const jc = await import(pathToFileURL(path.resolve(dir, "jumpcalc.js")).href);
  jc.initSync({ module: readFileSync(path.resolve(dir, "jumpcalc_bg.wasm")) });
  return workloads(jc.Aircraft.preset("paper-fighter"));
}

const [wa, wb] = [await load(dirA), await load(dirB)];
const median = (xs) => [...xs].sort((p, q) => p - q)[xs.length >> 1];
for (const id of ids.length ? ids : ["W1", "W2", "W4"]) {
  if (!wa[id]) throw new Error(`unknown workload ${id}`);
  const batch = BATCH[id] ?? 1;
  const time = (f) => {
    const t0 = performance.now();
    for (let k = 0; k < batch; k++) f();
    return (performance.now() - t0) / batch;
  };
  // warm-up, about 2 s each: both tiered up (see time() in tests/bench/workloads.mjs)
  const w0 = performance.now();
  for (let k = 0; k < 3 || performance.now() - w0 < 4000; k++) {
    time(wa[id]);
    time(wb[id]);
  }
  const A = [];
  const B = [];
  const R = [];
  const t0 = performance.now();
  while (performance.now() - t0 < secs * 1000 || R.length < 5) {
    const a = time(wa[id]);
    const b = time(wb[id]);
    A.push(a);
    B.push(b);
    R.push(b / a);
  }
  const ms = (v) => (v < 1 ? v.toFixed(4) : v.toFixed(2));
  console.log(`${id}: A ${ms(median(A))} ms, B ${ms(median(B))} ms, B/A ${median(R).toFixed(3)} (${R.length} rounds)`);
}
