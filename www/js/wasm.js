// The wasm module for the page's main thread (parsing, summaries, plots).
// The offline build (scripts/build-offline.py) replaces exactly the next line.
import init, * as jc from "../pkg/jumpcalc.js";

export { init, jc };

/** The wasm bytes inlined by the offline build, or the module's URL. */
function wasmSource() {
  const inline = document.getElementById("jumpcalc-wasm");
  if (inline) {
    const bin = atob(inline.textContent.replace(/\s+/g, ""));
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }
  return new URL("../pkg/jumpcalc_bg.wasm", import.meta.url);
}

/** Compile the module once; the page and its workers instantiate it. The
 * served page's js/boot.js has usually started the compile already. */
export async function compileWasm() {
  const boot = window.jumpcalcBoot;
  if (boot && boot.module) return boot.module;
  window.jumpcalcBoot = { module: null, worker: null }; // too late: boot.js stands down
  const src = wasmSource();
  if (src instanceof Uint8Array) return WebAssembly.compile(src);
  const resp = await fetch(src);
  if (!resp.ok) throw new Error(`could not load ${src}: HTTP ${resp.status}`);
  return WebAssembly.compileStreaming
    ? WebAssembly.compileStreaming(resp)
    : WebAssembly.compile(await resp.arrayBuffer());
}
