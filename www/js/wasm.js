// The wasm module for the page's main thread (parsing, summaries, plots).
// The offline build (scripts/build-offline.py) replaces exactly the next line.
import init, * as jc from "../pkg/jumpcalc.js";

export { init, jc };

/** Compile the module once; the page and its workers instantiate it. The
 * early-start script of index.html (also in the offline file) has started the
 * compile already; without it (app.js embedded in another page) it starts here. */
export async function compileWasm() {
  const boot = window.jumpcalcBoot;
  if (boot && boot.module) return boot.module;
  window.jumpcalcBoot = { module: null, worker: null }; // too late: the early start stands down
  const src = new URL("../pkg/jumpcalc_bg.wasm", import.meta.url);
  const resp = await fetch(src);
  if (!resp.ok) throw new Error(`could not load ${src}: HTTP ${resp.status}`);
  return WebAssembly.compileStreaming
    ? WebAssembly.compileStreaming(resp)
    : WebAssembly.compile(await resp.arrayBuffer());
}
