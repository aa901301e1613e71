// Start-up's two slow parts begin here, before the page's module graph (app.js
// and the 17 modules it imports) has loaded: the wasm compile, and the live
// worker with its own scripts. app.js takes both over (js/wasm.js, js/compute.js).
// A module without imports, loaded `async`, so it runs as soon as it arrives.
// The offline build drops it (everything is inline there already).
if (!window.jumpcalcBoot) {
  const boot = { module: null, worker: null, workerFailed: false };
  boot.module = (async () => {
    const url = new URL("../pkg/jumpcalc_bg.wasm", import.meta.url);
    const resp = await fetch(url);
    if (!resp.ok) throw new Error(`could not load ${url}: HTTP ${resp.status}`);
    return WebAssembly.compileStreaming ? WebAssembly.compileStreaming(resp) : WebAssembly.compile(await resp.arrayBuffer());
  })();
  boot.module.catch(() => {}); // app.js reports it
  try {
    boot.worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module", name: "jumpcalc" });
    // an error before app.js listens (its scripts failed to load) must not be lost
    boot.worker.addEventListener("error", () => (boot.workerFailed = true), { once: true });
  } catch {
    boot.worker = null;
  }
  window.jumpcalcBoot = boot;
}
