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

/**
 * A two-control map: first its rows and boundary curves without the per-cell
 * PSS sets (one call, which also validates the request), then the grid in
 * chunks of rows with progress after each. The chunks' elevator (c2) values
 * are the rows' own, as the core computed them.
 */
function envelopeJob(ac, args, progress) {
  const c2 = args.c2 || {};
  const rowsAbout = Math.floor((c2.to_deg - c2.from_deg) / c2.step_deg) + 1; // only to choose the path
  if (args.grid_counts !== false && !(rowsAbout >= 2 * MAP_ROWS_PER_CHUNK)) {
    progress(0, 1, "map");
    const r = ac.envelope(args);
    progress(1, 1, "map");
    return r;
  }
  progress(0, 1, "boundary curves");
  const outline = ac.envelope({ ...args, grid_counts: false });
  if (args.grid_counts === false) {
    progress(1, 1, "map");
    return outline;
  }
  const values = outline.rows.map((r) => r[`${outline.c2}_deg`]);
  const chunks = [];
  for (let i = 0; i < values.length; i += MAP_ROWS_PER_CHUNK) chunks.push(values.slice(i, i + MAP_ROWS_PER_CHUNK));
  if (chunks.length > 1 && chunks[chunks.length - 1].length < 2) chunks[chunks.length - 2].push(...chunks.pop());
  const total = chunks.length + 1;
  progress(1, total, "grid");
  const grid = [];
  const warnings = [...outline.warnings];
  chunks.forEach((rows, k) => {
    const part = ac.envelope({
      ...args,
      c2: { from_deg: rows[0], to_deg: rows[rows.length - 1], step_deg: c2.step_deg },
      fold_curves: false,
      hopf_curves: false,
    });
    grid.push(...part.grid);
    for (const w of part.warnings) if (!warnings.includes(w)) warnings.push(w);
    progress(k + 2, total, "grid");
  });
  return { ...outline, grid, warnings };
}

/** The paper's three cases, one after another. */
function casesJob(ac, args, progress) {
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
  // { sweep, cycles, envelopes } (cycles.js); progress after every orbit ("family f of F, orbit k")
  cycles: (ac, args, progress) => ac.cycles(args, progress),
  simulate: (ac, args) => ac.simulate(args),
  sensitivity: (ac, args) => ac.sensitivity(args),
  envelope: envelopeJob,
  cases: casesJob,
  compare: (ac, args, _p, other) => {
    if (!other) throw Object.assign(new Error("no second aircraft to compare with"), { name: "InvalidOption" });
    return ac.compare(other, args); // { comparison, a, b }: the two diagrams come with it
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

/** The same text for equal plain objects, whatever their keys' order. */
export function canonical(v) {
  if (Array.isArray(v)) return `[${v.map(canonical).join(",")}]`;
  if (v && typeof v === "object") {
    return `{${Object.keys(v)
      .sort()
      .map((k) => `${JSON.stringify(k)}:${canonical(v[k])}`)
      .join(",")}}`;
  }
  return JSON.stringify(v);
}

export { cancelled };
