// The standard workloads W1-W6 (issue "performance") through the wasm API,
// shared by the Node and the Chromium runs of scripts/bench.mjs. Each entry
// returns the median wall time in ms over `reps` runs (performance.now()).

const PAPER = "paper-fighter";

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

// Each sample times `batch` calls: browsers coarsen performance.now() (to
// 0.1 ms without cross-origin isolation), too coarse for sub-ms workloads.
function time(reps, f, batch = 1) {
  // Warm-up: V8 compiles hot wasm functions with TurboFan in the background
  // during the first calls (criterion natively warms up too); at least three
  // calls and 2 s, so the medians are of optimised code: W1 in Node took up
  // to 0.25 ms a call in the first two seconds of some processes and
  // 0.140-0.157 from the third on (half a second was the warm-up before).
  const t0 = performance.now();
  for (let k = 0; k < 3 || performance.now() - t0 < 2000; k++) f();
  const t = [];
  for (let i = 0; i < reps; i++) {
    const t0 = performance.now();
    for (let k = 0; k < batch; k++) f();
    t.push((performance.now() - t0) / batch);
  }
  return median(t);
}

/**
 * The workloads on aircraft `a` (a wasm Aircraft): { W1: () => ..., ... }.
 * Shared by runWorkloads, the alternating rounds (interleaved.mjs, bench.html)
 * and scripts/ab-wasm.mjs. With `keep`, W2, W3 and W5 return all their results
 * (the sweeps, the sets) for comparing builds (ab-wasm --check); timed runs
 * leave it off, so that no result outlives its call.
 */
export function workloads(a, { keep = false } = {}) {
  // per the brief: the full aileron diagram for each of the paper's three elevators
  const diagram = (qr) => () => {
    const out = [];
    for (const de of [-2.8, 4, -10.8]) {
      const r = a.sweep({ de_deg: de, swept: "aileron", from_deg: 0, to_deg: 30, step_deg: 0.5, qr_term: qr });
      if (keep) out.push(r);
    }
    return keep ? out : undefined;
  };
  return {
    W1: () => a.findAll({ de_deg: 4, da_deg: 18 }),
    W2: diagram(false),
    W3: diagram(true),
    W4: () => a.simulate({ de_deg: 4, schedule: "0:da=18;5:da=24", t_end_s: 30, dt_s: 0.05 }),
    W5: () => {
      let stable = 0;
      const sets = [];
      for (let i = 0; i < 40; i++) {
        for (let j = 0; j < 40; j++) {
          const r = a.findAll({ de_deg: -12 + (18 * j) / 39, da_deg: (30 * i) / 39 });
          stable += r.stable_count;
          if (keep) sets.push(r);
        }
      }
      return keep ? sets : stable;
    },
    // W6 (issue "beyond the paper"): the page's default da-de map, grid counts plus the
    // fold and Hopf boundaries continued exactly.
    W6: () => a.envelope({ pair: "da_de", c1: { from_deg: 0, to_deg: 30, step_deg: 1 }, c2: { from_deg: -12, to_deg: 6, step_deg: 1 } }),
  };
}

/** Calls per timed sample (sub-ms workloads need several: see time()). */
export const BATCH = { W1: 20 };

/**
 * Median ms per call of `f` over about `ms` of calls (at least 3 samples of
 * `batch` calls), for the interleaved rounds (tests/bench/interleaved.mjs).
 */
export function timeFor(f, ms, batch = 1) {
  const t = [];
  const t0 = performance.now();
  while (t.length < 3 || performance.now() - t0 < ms) {
    const s = performance.now();
    for (let k = 0; k < batch; k++) f();
    t.push((performance.now() - s) / batch);
  }
  return median(t);
}

export function runWorkloads(jc, reps = 15) {
  const a = jc.Aircraft.preset(PAPER);
  const w = workloads(a);
  const out = {};
  out.W1 = time(reps * 2, w.W1, BATCH.W1);
  out.W2 = time(reps, w.W2);
  out.W3 = time(reps, w.W3);
  out.W4 = time(reps, w.W4);
  out.W5 = time(3, w.W5);
  out.W6 = time(3, w.W6);
  a.free();
  return out;
}
