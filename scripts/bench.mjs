// Prints the benchmark table and writes target/bench/summary.json: the median
// time per workload natively (criterion's estimates from `cargo bench`), in
// wasm under Node and in headless Chromium, the wasm/native ratio, peak wasm
// memory, the shipped wasm + JS size raw and gzipped, and the page's live
// redraw (one elevator-slider step to the frame that paints the new branch
// diagram, tests/bench/live-redraw.mjs). Run via scripts/bench.sh.
import { readFile, readdir, mkdir, writeFile, access } from "node:fs/promises";
import { gzipSync } from "node:zlib";
import path from "node:path";
import { ROOT, serve, launch } from "../tests/browser/harness.mjs";
import { runWorkloads, workloads } from "../tests/bench/workloads.mjs";
import { nativeServer, interleaved } from "../tests/bench/interleaved.mjs";
import { measureLiveRedraw } from "../tests/bench/live-redraw.mjs";

const ids = ["W1", "W2", "W3", "W4", "W5", "W6"];

async function nativeMs() {
  // criterion ids start with the workload name ("W1 all PSS ...", "W5/W5 ...")
  const dir = path.join(ROOT, "target", "criterion");
  const out = {};
  let names = [];
  try {
    names = await readdir(dir);
  } catch {
    return out;
  }
  for (const id of ids) {
    // the current benches' ids (W1: with a prepared alpha scan, as the page keeps one)
    const cands = names.filter((n) => n.startsWith(id + " ") && !n.includes("cold") && !n.includes("part") && !n.includes("verify"));
    const name = cands.find((n) => n.includes("prepared")) || cands[0] || names.find((n) => n === id);
    if (!name) continue;
    let est = path.join(dir, name, "new", "estimates.json");
    if (name === id) {
      const sub = (await readdir(path.join(dir, name))).find((n) => n.startsWith(id));
      if (!sub) continue;
      est = path.join(dir, name, sub, "new", "estimates.json");
    }
    try {
      const e = JSON.parse(await readFile(est, "utf8"));
      out[id] = e.median.point_estimate / 1e6; // ns -> ms
    } catch {}
  }
  return out;
}

const pkg = path.join(ROOT, "www", "pkg");
const jc = await import(path.join(pkg, "jumpcalc.js"));
const wasmBytes = await readFile(path.join(pkg, "jumpcalc_bg.wasm"));
const wasm = await jc.default({ module_or_path: wasmBytes });
const node = runWorkloads(jc);
const nodeMem = wasm.memory.buffer.byteLength;

const server = await serve(ROOT);
const { context, close } = await launch();
let chrome = {};
let chromeMem = null;
let live = null;
let alternating = null;
// examples/bench_server, built by scripts/bench.sh (cargo build --release --example bench_server)
const serverExe = path.join(ROOT, "target", "release", "examples", "bench_server");
const haveServer = await access(serverExe).then(
  () => true,
  () => false,
);
try {
  const page = await context.newPage();
  await page.goto(server.url + "tests/bench/bench.html");
  await page.waitForFunction(() => window.benchResult, null, { timeout: 300000 });
  const r = await page.evaluate(() => window.benchResult);
  chrome = r.ms;
  chromeMem = r.memory_bytes;
  if (haveServer) {
    const native = nativeServer(serverExe);
    try {
      const w = workloads(jc.Aircraft.preset("paper-fighter"));
      alternating = await interleaved({ ask: native.ask, w, page, ids });
    } finally {
      native.close();
    }
  } else {
    console.log(`(no ${serverExe}: the alternating rounds are skipped; ./scripts/bench.sh builds it)`);
  }
  await page.close();
  live = await measureLiveRedraw(context, server.url + "www/");
} finally {
  await close();
  await server.stop();
}

const native = await nativeMs();
// Everything the page loads that is wasm or JS: the module, its bindings, app.js, every
// module of www/js (earlier tables counted app.js alone and missed www/js, ~27 kB gzipped;
// js/tape.js stands for its copy in pkg/snippets, which is what the page loads)
// and index.html's inline early-start script.
const jsDir = path.join(ROOT, "www", "js");
const jsFiles = [path.join(pkg, "jumpcalc.js"), path.join(ROOT, "www", "app.js")].concat(
  (await readdir(jsDir)).filter((n) => n.endsWith(".js")).sort().map((n) => path.join(jsDir, n)),
);
const html = await readFile(path.join(ROOT, "www", "index.html"), "utf8");
const inlineJs = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => Buffer.from(m[1]));
const shipped = Buffer.concat([wasmBytes, ...(await Promise.all(jsFiles.map((f) => readFile(f)))), ...inlineJs]);
const rows = ids.map((id) => ({
  id,
  native_ms: native[id] ?? null,
  node_wasm_ms: node[id] ?? null,
  chromium_wasm_ms: chrome[id] ?? null,
  chromium_over_native: native[id] && chrome[id] ? chrome[id] / native[id] : null,
}));
const summary = {
  workloads: rows,
  peak_wasm_memory_bytes: { node: nodeMem, chromium: chromeMem },
  live_redraw: live,
  // the same workloads timed natively, in Node and in Chromium one after the other,
  // five rounds (tests/bench/interleaved.mjs): ratios taken per round
  alternating,
  shipped_bytes: { raw: shipped.length, gzip: gzipSync(shipped, { level: 9 }).length, js_files: jsFiles.length, inline_scripts: inlineJs.length },
  wasm_bytes: { raw: wasmBytes.length, gzip: gzipSync(wasmBytes, { level: 9 }).length },
};
await mkdir(path.join(ROOT, "target", "bench"), { recursive: true });
await writeFile(path.join(ROOT, "target", "bench", "summary.json"), JSON.stringify(summary, null, 2) + "\n");

const f = (x) => (x == null ? "-" : x < 1 ? x.toFixed(3) : x.toFixed(1));
console.log("workload   native ms   node-wasm ms   chromium-wasm ms   chromium/native");
for (const r of rows) {
  console.log(
    `${r.id.padEnd(8)} ${f(r.native_ms).padStart(11)} ${f(r.node_wasm_ms).padStart(14)} ${f(r.chromium_wasm_ms).padStart(18)} ${r.chromium_over_native == null ? "-" : r.chromium_over_native.toFixed(2).padStart(17)}`,
  );
}
if (alternating) {
  console.log("alternating rounds (native, Node, Chromium one after the other; medians of 5 rounds, ratios per round):");
  console.log("workload   native ms   node-wasm ms   chromium-wasm ms   node/native   chromium/native");
  for (const r of alternating) {
    console.log(
      `${r.id.padEnd(8)} ${f(r.native_ms).padStart(11)} ${f(r.node_wasm_ms).padStart(14)} ${f(r.chromium_wasm_ms).padStart(18)} ${r.node_over_native.toFixed(2).padStart(13)} ${r.chromium_over_native.toFixed(2).padStart(17)}`,
    );
  }
}
console.log(`peak wasm memory: node ${nodeMem} B, chromium ${chromeMem} B`);
console.log(
  `live redraw (elevator slider step to the frame that paints the branch diagram, served page, Chromium): median ${live.median_ms.toFixed(1)} ms, p90 ${live.p90_ms.toFixed(1)} ms over ${live.steps} steps`,
);
console.log(`shipped wasm + JS (${jsFiles.length} JS files and ${inlineJs.length} inline script): ${summary.shipped_bytes.raw} B raw, ${summary.shipped_bytes.gzip} B gzipped`);
console.log("wrote target/bench/summary.json");
