// Off-main-thread computation: a Lane is one Web Worker with its own copy of
// the aircraft. run() queues a job; cancel() terminates the worker (a wasm
// call cannot be interrupted) and starts a fresh one with the same aircraft.
// latest() coalesces: while a job of the same key runs, only the newest
// request waits (dragging a slider computes the current value, not every one).
// Without Worker support the jobs run on the main thread (same code, jobs.js).
import { jc } from "./wasm.js";
import { JOBS, makeAircraft, cancelled, canonical } from "./jobs.js";

/** { worker, ahead }: `ahead` is what index.html's early start asked the worker (or null). */
function createWorker() {
  // the worker index.html's early start made (once, for the first lane: the live one)
  const boot = window.jumpcalcBoot;
  if (boot && boot.worker) {
    const worker = boot.worker;
    const ahead = boot.ahead;
    boot.worker = null;
    boot.ahead = null;
    if (!boot.workerFailed) return { worker, ahead };
    worker.terminate();
  }
  const inline = document.getElementById("jumpcalc-worker-src");
  if (inline) {
    const url = URL.createObjectURL(new Blob([inline.textContent], { type: "text/javascript" }));
    // A classic worker: Chromium refuses module workers from a file:// page's blob: URLs.
    return { worker: new Worker(url, { name: "jumpcalc" }), ahead: null };
  }
  return { worker: new Worker(new URL("./worker.js", import.meta.url), { type: "module", name: "jumpcalc" }), ahead: null };
}

export class Lane {
  /** `module`: a compiled WebAssembly.Module, or a promise of one (the worker's
   * scripts then load while the wasm still compiles). With `deferred` the
   * worker starts at begin(), or at the first job or comparison aircraft it
   * is given; until then setAircraft("a", ...) only records the (page-
   * validated) active aircraft and resolves to null. */
  constructor(name, module, { deferred = false } = {}) {
    this.name = name;
    this.module = module;
    this.sources = { a: null, b: null };
    this.pending = new Map();
    this.nextId = 1;
    this.queued = new Map(); // key -> { method, args, opts, resolve, reject }
    this.running = new Map(); // key -> promise
    this.worker = null;
    this.inline = null; // main-thread fallback: { a, b } wasm aircraft
    this.isReady = false; // once true, run() posts synchronously (no await before it)
    // The early start's replies not yet taken over: { sourceKey, aircraft, runKey, run }
    // (the aircraft and run replies' promises, each null once taken).
    this.ahead = null;
    this.aheadResults = 0; // results the early start had asked for before the page did
    this.begun = !deferred;
    this.ready = deferred ? new Promise((resolve) => (this.startDeferred = resolve)).then(() => this.start()) : this.start();
  }

  /** Start a deferred lane (later calls do nothing). */
  begin() {
    if (this.begun) return;
    this.begun = true;
    this.startDeferred();
  }

  async start() {
    this.isReady = false;
    try {
      await this.startWorker();
    } finally {
      this.isReady = true;
    }
  }

  async startWorker() {
    try {
      const { worker, ahead } = createWorker();
      this.worker = worker;
      this.worker.onmessage = (e) => this.onMessage(e.data);
      this.worker.onerror = (e) => this.failAll({ name: "WorkerError", message: e.message || "the worker failed" });
      this.module = await this.module;
      const early = ahead ? await this.adopt(ahead.replies) : null;
      if (early) {
        await this.adopt(early.init);
        const runKey = canonical([ahead.method, ahead.args]);
        this.ahead = { sourceKey: canonical(ahead.source), aircraft: early.aircraft, runKey, run: early.sweep };
      } else {
        await this.post({ type: "init", module: this.module });
      }
      for (const slot of ["a", "b"]) {
        if (this.sources[slot]) await this.postAircraft(slot, this.sources[slot]);
      }
    } catch (err) {
      // No module workers here (or they failed to start): compute on the page.
      console.info(`jumpcalc: ${this.name} worker unavailable (${err && err.message}); computing on the main thread`);
      if (this.worker) this.worker.terminate();
      this.worker = null;
      this.inline = { a: null, b: null };
      for (const slot of ["a", "b"]) if (this.sources[slot]) this.inline[slot] = makeAircraft(jc, this.sources[slot]);
    }
  }

  get usesWorker() {
    return this.worker !== null;
  }

  /** A reply the early start asked for, settled like post()'s: failAll() rejects it. */
  adopt(reply) {
    const id = this.nextId++; // no message has this id: only failAll() or `reply` settle it
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      reply.then(
        (v) => this.pending.delete(id) && resolve(v),
        (e) => this.pending.delete(id) && reject(e),
      );
    });
  }

  /** Post an aircraft, or take over the early start's reply when it sent the same one. */
  postAircraft(slot, source) {
    const a = this.ahead;
    if (a && a.aircraft && slot === "a" && canonical(source) === a.sourceKey) {
      const reply = a.aircraft;
      a.aircraft = null;
      return this.adopt(reply);
    }
    this.ahead = null; // the worker's aircraft change: its early diagram is not of them
    return this.post({ type: "aircraft", slot, source });
  }

  post(msg, onProgress) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, onProgress });
      this.worker.postMessage({ ...msg, id });
    });
  }

  onMessage(m) {
    const p = this.pending.get(m.id);
    if (!p) return;
    if (m.type === "progress") {
      if (p.onProgress) p.onProgress(m.done, m.total, m.label);
      return;
    }
    this.pending.delete(m.id);
    if (m.type === "result") {
      p.resolve(m.value);
      return;
    }
    if (m.name === "RuntimeError") {
      // A wasm trap (there should be none): the instance may be inconsistent
      // after it, so this lane starts afresh with the same aircraft.
      p.reject(Object.assign(new Error(`internal error in the computation (${m.message}); it was restarted, please report this input`), { name: "InternalError" }));
      this.restart();
      return;
    }
    p.reject(Object.assign(new Error(m.message), { name: m.name }));
  }

  /** Terminate the worker and start a fresh one; pending jobs reject with `reason`. */
  restart(reason = cancelled()) {
    if (!this.worker) return;
    this.worker.terminate();
    this.worker = null;
    this.ahead = null;
    this.failAll(reason);
    this.ready = this.start();
  }

  failAll(err) {
    for (const p of this.pending.values()) p.reject(Object.assign(new Error(err.message), { name: err.name }));
    this.pending.clear();
  }

  /** Set (or clear, with null) the aircraft of a slot: "a" active, "b" comparison. */
  async setAircraft(slot, source) {
    if (!this.begun) {
      if (slot === "a") {
        this.sources.a = source; // posted when the lane starts
        return null;
      }
      this.begin();
    }
    await this.ready;
    this.sources[slot] = source;
    if (this.worker) return this.postAircraft(slot, source);
    const old = this.inline[slot];
    this.inline[slot] = source ? makeAircraft(jc, source) : null;
    if (old) old.free();
    return this.inline[slot] ? this.inline[slot].name : null;
  }

  /** Run a job; opts.onProgress(done, total, label). */
  async run(method, args, opts = {}) {
    if (!this.begun) this.begin();
    if (!this.isReady) await this.ready;
    if (this.worker) {
      const a = this.ahead;
      // the early start's diagram, once the page has confirmed its aircraft
      if (a && a.run && !a.aircraft && canonical([method, args]) === a.runKey) {
        const reply = a.run;
        a.run = null;
        this.aheadResults++;
        return this.adopt(reply);
      }
      return this.post({ type: "run", method, args }, opts.onProgress);
    }
    const job = JOBS[method];
    if (!this.inline.a) throw Object.assign(new Error("no aircraft loaded"), { name: "InvalidOption" });
    return job(this.inline.a, args, opts.onProgress || (() => {}), this.inline.b);
  }

  /**
   * Like run(), but while a job with this key runs, a newer request replaces
   * any waiting one; the replaced request rejects with name "Superseded".
   */
  latest(key, method, args, opts = {}) {
    return new Promise((resolve, reject) => {
      const prev = this.queued.get(key);
      if (prev) prev.reject(Object.assign(new Error("superseded"), { name: "Superseded" }));
      this.queued.set(key, { method, args, opts, resolve, reject });
      if (!this.running.has(key)) this.drain(key);
    });
  }

  async drain(key) {
    const next = this.queued.get(key);
    if (!next) return;
    this.queued.delete(key);
    const p = this.run(next.method, next.args, next.opts);
    this.running.set(key, p);
    try {
      next.resolve(await p);
    } catch (e) {
      next.reject(e);
    } finally {
      this.running.delete(key);
      this.drain(key);
    }
  }

  /** Stop whatever runs: every pending job rejects with name "Cancelled". */
  cancel() {
    for (const q of this.queued.values()) q.reject(cancelled());
    this.queued.clear();
    this.restart(); // main-thread jobs (no worker) cannot be interrupted
  }
}
