// The wasm/native ratios measured in alternation: each round times every
// workload natively (examples/bench_server, one process for all rounds), in
// Node and in Chromium, one right after the other, so that a machine whose
// speed drifts between minutes slows all three alike. scripts/bench.mjs runs
// it after the separate runs, on warm instances.
import { spawn } from "node:child_process";
import { createInterface } from "node:readline";
import { timeFor, BATCH } from "./workloads.mjs";

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** The native timing server at `exe`: ask(id, ms) resolves to its median ms per call. */
export function nativeServer(exe) {
  const child = spawn(exe, [], { stdio: ["pipe", "pipe", "inherit"] });
  const lines = createInterface({ input: child.stdout });
  const waiting = [];
  lines.on("line", (l) => waiting.shift()?.(l));
  const failed = new Promise((_, reject) => {
    child.on("error", reject);
    child.on("exit", (code) => reject(new Error(`${exe} exited (${code})`)));
  });
  failed.catch(() => {});
  return {
    ask: (id, ms) =>
      Promise.race([
        failed,
        new Promise((resolve, reject) => {
          waiting.push((l) => (/^error/.test(l) ? reject(new Error(l)) : resolve(Number(l))));
          child.stdin.write(`${id} ${ms}\n`);
        }),
      ]),
    close: () => {
      child.stdin.end();
      child.kill();
    },
  };
}

/**
 * `rounds` rounds over `ids`: native via `ask`, Node via the workload closures
 * `w`, Chromium via `page`'s window.benchRunFor. One unrecorded round first.
 * Returns [{ id, native_ms, node_wasm_ms, chromium_wasm_ms, node_over_native,
 * chromium_over_native }]: medians over the rounds, the ratios per round.
 */
export async function interleaved({ ask, w, page, ids, rounds = 5, ms = 300 }) {
  const runs = Object.fromEntries(ids.map((id) => [id, { native: [], node: [], chromium: [] }]));
  for (let r = -1; r < rounds; r++) {
    for (const id of ids) {
      const native = await ask(id, ms);
      const node = timeFor(w[id], ms, BATCH[id] ?? 1);
      const chromium = await page.evaluate(([id, ms]) => window.benchRunFor(id, ms), [id, ms]);
      if (r < 0) continue;
      for (const [k, v] of Object.entries({ native, node, chromium })) runs[id][k].push(v);
    }
  }
  return ids.map((id) => {
    const x = runs[id];
    return {
      id,
      native_ms: median(x.native),
      node_wasm_ms: median(x.node),
      chromium_wasm_ms: median(x.chromium),
      node_over_native: median(x.node.map((v, i) => v / x.native[i])),
      chromium_over_native: median(x.chromium.map((v, i) => v / x.native[i])),
    };
  });
}
