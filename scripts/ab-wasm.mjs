// A/B of two wasm builds in one Node process: the calls alternate (A, B, A, B...),
// so that a machine whose speed drifts (it does, by 1.5x within an hour, on the
// machines this was written on) slows both alike. Prints each build's median and
// the median of the per-round ratios B/A, for each workload asked for.
// usage: node scripts/ab-wasm.mjs PKG_A PKG_B [W1 W2 ...] [--secs S] [--check]
// PKG_* are directories holding jumpcalc.js and jumpcalc_bg.wasm (as www/pkg after
// ./scripts/build-wasm.sh; copy one away before building the other).
// --check: first compare each workload's results between the builds (all sweeps and
// PSS sets: deepStrictEqual, and the same JSON text, key order, NaN and -0 included);
// the exit code is 1 if any differ.
import { readFileSync } from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { isDeepStrictEqual } from "node:util";
import { workloads, BATCH } from "../tests/bench/workloads.mjs";

const args = process.argv.slice(2);
let secs = 8;
let check = false;
const rest = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === "--secs") secs = Number(args[++i]);
  else if (args[i] === "--check") check = true;
  else rest.push(args[i]);
}
const [dirA, dirB, ...ids] = rest;
if (!dirA || !dirB || !(secs > 0)) {
  console.error("usage: node scripts/ab-wasm.mjs PKG_A PKG_B [W1 W2 ...] [--secs S] [--check]");
  process.exit(2);
}

async function load(dir) {
  const jc = await import(pathToFileURL(path.resolve(dir, "jumpcalc.js")).href);
  jc.initSync({ module: readFileSync(path.resolve(dir, "jumpcalc_bg.wasm")) });
  const a = jc.Aircraft.preset("paper-fighter");
  return [workloads(a), workloads(a, { keep: true })];
}

// JSON text that keeps what JSON.stringify loses (NaN, infinities, -0)
const text = (v) =>
  JSON.stringify(v, (k, x) => (typeof x === "number" && (!Number.isFinite(x) || Object.is(x, -0)) ? `#${Object.is(x, -0) ? "-0" : x}` : x));
/** The first path where `a` and `b` differ, or null. */
function firstDiff(a, b, at = "") {
  if (isDeepStrictEqual(a, b)) return null;
  if (typeof a !== "object" || typeof b !== "object" || a === null || b === null) return `${at || "."}: ${text(a)?.slice(0, 80)} vs ${text(b)?.slice(0, 80)}`;
  for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
    if (!(k in a) || !(k in b)) return `${at}.${k}: only in ${k in a ? "A" : "B"}`;
    const d = firstDiff(a[k], b[k], `${at}.${k}`);
    if (d) return d;
  }
  return `${at || "."}: same keys and values, another prototype`;
}

const [[wa, ka], [wb, kb]] = [await load(dirA), await load(dirB)];
const median = (xs) => [...xs].sort((p, q) => p - q)[xs.length >> 1];
let differ = 0;
for (const id of ids.length ? ids : ["W1", "W2", "W4"]) {
  if (!wa[id]) throw new Error(`unknown workload ${id}`);
  if (check) {
    const [ra, rb] = [ka[id](), kb[id]()];
    const d = firstDiff(ra, rb) ?? (text(ra) === text(rb) ? null : "the same values in another key order");
    console.log(`${id}: results ${d ? `DIFFER at ${d}` : `equal (${text(ra).length} characters of JSON)`}`);
    if (d) differ++;
  }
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
if (differ) process.exit(1);
