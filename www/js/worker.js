// The compute worker: holds its own copy of the active aircraft (and of the
// comparison aircraft) and runs jobs.js on request, posting progress.
// Messages in: { id, type: "init", module } | { id, type: "aircraft", slot: "a" | "b", source }
//            | { id, type: "run", method, args }.
// Messages out: { id, type: "result", value } | { id, type: "error", name, message }
//             | { id, type: "progress", done, total, label }.
// Messages are handled in order. Ids < 0 are index.html's early start, whose
// replies js/compute.js takes over.
// The offline build replaces exactly the next line.
import init, * as jc from "../pkg/jumpcalc.js";
import { JOBS, makeAircraft, canonical } from "./jobs.js";

const slots = { a: null, b: null };
const sourceKey = { a: null, b: null };

function reply(msg) {
  self.postMessage(msg);
}

/** The reply's fields for message `m`: { value }. */
async function handle(m) {
  switch (m.type) {
    case "init":
      // A compiled Module instantiates synchronously in about a millisecond;
      // the async path took 40-70 ms more in Node (V8).
      if (m.module instanceof WebAssembly.Module) jc.initSync({ module: m.module });
      else await init({ module_or_path: m.module });
      return { value: jc.version() };
    case "aircraft": {
      const key = m.source ? canonical(m.source) : null;
      if (key !== null && key === sourceKey[m.slot]) return { value: slots[m.slot].name }; // the same aircraft again
      const next = m.source ? makeAircraft(jc, m.source) : null;
      const old = slots[m.slot];
      slots[m.slot] = next;
      sourceKey[m.slot] = key;
      if (old) old.free();
      return { value: next ? next.name : null };
    }
    case "run": {
      const job = JOBS[m.method];
      if (!job) throw Object.assign(new Error(`unknown job ${m.method}`), { name: "InvalidOption" });
      if (!slots.a) throw Object.assign(new Error("no aircraft loaded"), { name: "InvalidOption" });
      const progress = (done, total, label) => reply({ id: m.id, type: "progress", done, total, label });
      return { value: job(slots.a, m.args, progress, slots.b) };
    }
    default:
      throw Object.assign(new Error(`unknown message ${m.type}`), { name: "InvalidOption" });
  }
}

self.onmessage = async (e) => {
  const m = e.data;
  try {
    reply({ id: m.id, type: "result", ...(await handle(m)) });
  } catch (err) {
    reply({ id: m.id, type: "error", name: (err && err.name) || "Error", message: (err && err.message) || String(err) });
  }
};
