// The computations the page runs off the main thread. Each job takes the
// active aircraft (a wasm `Aircraft`), the job's arguments, the comparison
// aircraft (or null) and a progress callback (done, total, label).
// Used by worker.js, and by compute.js on the main thread when Workers are
// unavailable.

/** Rows of a map per chunk: progress granularity versus per-call overhead. */
const MAP_ROWS_PER_CHUNK = 4;

function cancelled() {
  const e = new Error("cancelled");
  e.name = "Cancelled";
  return e;
}

/** The values of a range as the core computes them (src/envelope Range::values). */
function rangeValues(r) {
  const n = Math.floor((r.to_deg - r.from_deg) / r.step_deg) + 1;
  const v = [];
  for (let k = 0; k < n && k < 100_000; k++) v.push(Math.min(r.from_deg + r.step_deg * k, r.to_deg));
  if (!v.length || Math.abs(v[v.length - 1] - r.to_deg) > 1e-9) v.push(r.to_deg);
  return v;
}

/**
 * A two-control map in chunks of rows (progress after each), then the
 * boundary curves in one call without the per-cell PSS sets.
 */
function envelopeJob(ac, args, progress) {
  // Validate everything once, cheaply: the curves-only call below checks the
  // whole request; a bad range fails here before any chunk runs.
  const c2 = args.c2;
  const valid = c2 && Number.isFinite(c2.from_deg) && Number.isFinite(c2.to_deg) && c2.step_deg > 0 && c2.from_deg < c2.to_deg;
  const values = valid ? rangeValues(c2) : [];
  if (args.grid_counts === false || values.length < 2 * MAP_ROWS_PER_CHUNK) {
    progress(0, 1, "map");
    const r = ac.envelope(args);
    progress(1, 1, "map");
    return r;
  }
  const chunks = [];
  for (let i = 0; i < values.length; i += MAP_ROWS_PER_CHUNK) chunks.push(values.slice(i, i + MAP_ROWS_PER_CHUNK));
  if (chunks.length > 1 && chunks[chunks.length - 1].length < 2) {
    const last = chunks.pop();
    chunks[chunks.length - 1].push(...last);
  }
  const total = chunks.length + 1;
  progress(0, total, "grid");
  const outline = ac.envelope({ ...args, grid_counts: false }); // rows, boundary curves: validates args
  progress(1, total, "boundary curves");
  const grid = [];
  const warnings = [...(outline.warnings || [])];
  chunks.forEach((rows, k) => {
    const part = ac.envelope({
      ...args,
      c2: { from_deg: rows[0], to_deg: rows[rows.length - 1], step_deg: c2.step_deg },
      fold_curves: false,
      hopf_curves: false,
    });
    grid.push(...part.grid);
    for (const w of part.warnings || []) if (!warnings.includes(w)) warnings.push(w);
    progress(k + 2, total, "grid");
  });
  return { ...outline, grid, warnings };
}

/** The paper's three cases, one after another. */
function casesJob(ac, args, progress) {
  if (typeof ac.paperCases !== "function") throw Object.assign(new Error("this build has no paper cases"), { name: "Unsupported" });
  const ids = args.ids || ["one-g", "negative-g", "positive-g"];
  const out = [];
  ids.forEach((id, k) => {
    progress(k, ids.length, id);
    out.push(ac.paperCases({ case: id }));
  });
  progress(ids.length, ids.length, "done");
  return out.flat();
}

export const JOBS = {
  findAll: (ac, args) => ac.findAll(args),
  sweep: (ac, args) => ac.sweep(args),
  simulate: (ac, args) => ac.simulate(args),
  sensitivity: (ac, args) => ac.sensitivity(args),
  envelope: envelopeJob,
  cases: casesJob,
  compare: (ac, args, _p, other) => {
    if (!other) throw Object.assign(new Error("no second aircraft to compare with"), { name: "InvalidOption" });
    return { comparison: ac.compare(other, args), a: ac.sweep(args), b: other.sweep(args) };
  },
};

/**
 * Build a wasm Aircraft from a source description:
 * { text } | { csv, meta } | { preset }, optionally { scale: { parameter, factor } }.
 */
export function makeAircraft(jc, source) {
  let base;
  if (typeof source.text === "string") base = jc.Aircraft.parse(source.text);
  else if (typeof source.csv === "string") base = jc.Aircraft.fromCsv(source.csv, source.meta);
  else if (typeof source.preset === "string") base = jc.Aircraft.preset(source.preset);
  else throw Object.assign(new Error("no aircraft text, CSV or preset given"), { name: "InvalidOption" });
  if (!source.scale) return base;
  try {
    return base.scaled(source.scale.parameter, source.scale.factor);
  } finally {
    base.free();
  }
}

export { cancelled };
