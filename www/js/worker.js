// The compute worker: holds its own copy of the active aircraft (and of the
// comparison aircraft) and runs jobs.js on request, posting progress.
// Messages in: { id, type: "init", module } | { id, type: "aircraft", slot: "a" | "b", source }
//            | { id, type: "run", method, args, keep? }.
// Messages out: { id, type: "result", value, kept? } | { id, type: "error", name, message }
//             | { id, type: "progress", done, total, label }.
// A run with `keep` (index.html's early start computing the default diagram
// before the page has asked) keeps its result; the same run on the same
// aircraft, asked next, gets it at once, marked `kept`.
// The offline build replaces exactly the next line.
import init, * as jc from "../pkg/jumpcalc.js";
import { JOBS, makeAircraft } from "./jobs.js";

const slots = { a: null, b: null };
const sourceKey = { a: null, b: null };
let kept = null; // { key, value }: a `keep` run's result, until the next run or aircraft change

/** The same text for equal plain objects, whatever their keys' order. */
function canonical(v) {
  if (Array.isArray(v)) return `[${v.map(canonical).join(",")}]`;
  if (v && typeof v === "object") {
    return `{${Object.keys(v)
      .sort()
      .map((k) => `${JSON.stringify(k)}:${canonical(v[k])}`)
      .join(",")}}`;
  }
  return JSON.stringify(v);
}

function reply(msg) {
  self.postMessage(msg);
}

/** The reply's fields for message `m`: { value } or, for a kept result, { value, kept: true }. */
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
      kept = null;
      if (old) old.free();
      return { value: next ? next.name : null };
    }
    case "run": {
      const job = JOBS[m.method];
      if (!job) throw Object.assign(new Error(`unknown job ${m.method}`), { name: "InvalidOption" });
      if (!slots.a) throw Object.assign(new Error("no aircraft loaded"), { name: "InvalidOption" });
      // (the key only when there is a kept result to match or one to keep: not per slider step)
      const key = kept || m.keep ? canonical([m.method, m.args]) : null;
      const hit = kept && kept.key === key ? kept.value : null;
      kept = null;
      if (hit) return { value: hit, kept: true };
      const progress = (done, total, label) => reply({ id: m.id, type: "progress", done, total, label });
      const value = job(slots.a, m.args, progress, slots.b);
      if (m.keep) kept = { key, value };
      return { value };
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
