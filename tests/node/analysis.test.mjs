// Node tests of the analysis entry points of the wasm API: maps, sensitivity,
// comparison, CSV import, plot frames. The same checks as tests/envelope.rs
// and tests/aircraft.rs, through the binding.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { loadWasm, throwsKind, repoText } from "./support.mjs";

let jc;
let paper;

before(async () => {
  jc = await loadWasm();
  paper = jc.Aircraft.preset("paper-fighter");
});

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (tol ${tol})`);

test("da-de map: the fold curve of the basic solution meets a one-parameter sweep at each elevator to 1e-6", () => {
  const env = paper.envelope({
    pair: "da_de",
    c1: { from_deg: 0, to_deg: 30, step_deg: 2 },
    c2: { from_deg: 3, to_deg: 5, step_deg: 1 },
  });
  assert.equal(env.grid.length, 16 * 3);
  for (const de of [3, 4, 5]) {
    const r = paper.sweep({ de_deg: de, from_deg: 0, to_deg: 30, step_deg: 2 });
    assert.ok(r.critical.jumps.length >= 1, `a jump at de ${de}`);
    const jump = r.critical.jumps[0].control_deg;
    const on = env.fold_curves
      .flatMap((c) => c.points)
      .filter((p) => p.at_grid && Math.abs(p.de_deg - de) < 1e-9 && p.basic === true)
      .map((p) => p.da_deg);
    assert.equal(on.length, 1, `de ${de}: ${on}`);
    near(on[0], jump, 1e-6, `de ${de} fold`);
    const row = env.rows.find((x) => x.de_deg === de);
    near(row.upper_da_deg, jump, 1e-6, `de ${de} row end`);
    for (const c of env.grid.filter((g) => g.de_deg === de)) {
      assert.equal(c.basic_exists, c.da_deg <= row.upper_da_deg, JSON.stringify(c));
      assert.ok(c.count >= c.stable_count);
    }
  }
});

test("map options are validated like the CLI's", () => {
  const c = { from_deg: 0, to_deg: 30, step_deg: 1 };
  throwsKind(() => paper.envelope({ pair: "da_de", c1: c }), "InvalidOption"); // c2 missing
  throwsKind(() => paper.envelope({ pair: "da_xx", c1: c, c2: c }), "InvalidOption");
  throwsKind(() => paper.envelope({ pair: "da_de", c1: c, c2: c, grid: true }), "UnknownField");
  throwsKind(
    () => paper.envelope({ pair: "da_de", c1: { from_deg: 0, to_deg: 30, step_deg: 1e-4 }, c2: c }),
    "LimitExceeded",
  );
  throwsKind(() => paper.envelope({ pair: "da_de", c1: { from_deg: 5, to_deg: 1, step_deg: 1 }, c2: c }), "InvalidValue");
});

test("sensitivity of the critical aileron: ranked, and the implicit derivative agrees with finite differences", () => {
  const s = paper.sensitivity({ de_deg: 4 });
  const r = paper.sweep({ de_deg: 4 });
  near(s.critical_deg, r.critical.jumps[0].control_deg, 1e-6, "critical aileron");
  const names = jc.parameterNames();
  assert.ok(s.entries.length >= 10 && s.entries.length <= names.length, `${s.entries.length} entries`);
  for (const e of s.entries) assert.ok(names.includes(e.parameter), e.parameter);
  const mags = s.entries.map((e) => Math.abs(e.dcrit_deg_per_unit));
  for (let i = 1; i < mags.length; i++) assert.ok(mags[i - 1] >= mags[i], "ranked by magnitude");
  for (const e of s.entries.slice(0, 5)) {
    assert.ok(Number.isFinite(e.fd_dcrit_deg_per_unit), e.parameter);
    near(e.dcrit_deg_per_unit, e.fd_dcrit_deg_per_unit, 0.02 * Math.abs(e.fd_dcrit_deg_per_unit) + 1e-3, e.parameter);
  }
});

test("compare: a scaled Cn_beta moves the jump, and the change is B - A", () => {
  const b = paper.scaled("yaw.beta", 1.2);
  try {
    assert.match(b.name, /yaw\.beta x 1\.2/);
    const r = paper.compare(b, { de_deg: 4 });
    const c = r.comparison;
    const ja = paper.sweep({ de_deg: 4 }).critical.jumps[0].control_deg;
    const jb = b.sweep({ de_deg: 4 }).critical.jumps[0].control_deg;
    // the two diagrams that were compared come with the comparison
    assert.equal(r.a.curves.length, c.curves_a);
    assert.equal(r.b.curves.length, c.curves_b);
    near(r.a.critical.jumps[0].control_deg, ja, 1e-9, "A's diagram");
    near(r.b.critical.jumps[0].control_deg, jb, 1e-9, "B's diagram");
    assert.equal(c.jumps.length, 1, JSON.stringify(c.jumps));
    near(c.jumps[0].a_deg, ja, 1e-9, "A's jump");
    near(c.jumps[0].b_deg, jb, 1e-9, "B's jump");
    near(c.jumps[0].change_deg, jb - ja, 1e-9, "change");
    assert.ok(Math.abs(jb - ja) > 0.05, `the jump moved: ${ja} -> ${jb}`);
  } finally {
    b.free();
  }
  throwsKind(() => paper.scaled("yaw.nope", 2), "InvalidOption");
  throwsKind(() => paper.scaled("yaw.beta", NaN), "InvalidOption");
});

test("CSV import: the v1 table with its metadata gives the v1 aircraft's PSS; bad metadata names the field", async () => {
  const meta = JSON.parse(await repoText("tests/fixtures/aircraft/paper-fighter.meta.json"));
  const csv = await repoText("data/paper_fighter/coefficients_v1.csv");
  const v1 = jc.Aircraft.parse(await repoText("tests/fixtures/aircraft/paper-fighter-v1.json"));
  const fromCsv = jc.Aircraft.fromCsv(csv, meta);
  try {
    const a = v1.findAll({ de_deg: 4, da_deg: 18 });
    const b = fromCsv.findAll({ de_deg: 4, da_deg: 18 });
    assert.equal(b.count, a.count);
    a.states.forEach((s, i) => near(b.states[i].p_radps, s.p_radps, 1e-9, `p of PSS ${i}`));
  } finally {
    v1.free();
    fromCsv.free();
  }
  const err = throwsKind(() => jc.Aircraft.fromCsv(csv, { ...meta, Ix: 1 }), "UnknownField");
  assert.match(err.message, /Ix/);
  throwsKind(() => jc.Aircraft.fromCsv(csv, { ...meta, Ix_slugft2: -5 }), "InvalidInertia");
  throwsKind(() => jc.Aircraft.fromCsv("alpha_deg;Clb\n0;1\n", meta), "SyntaxError");
});

test("gravity and alpha range options reach the solver", () => {
  const all = paper.findAll({ de_deg: 4, da_deg: 18 });
  const narrow = paper.findAll({ de_deg: 4, da_deg: 18, alpha_range_deg: [-10, 10] });
  assert.ok(narrow.count < all.count, `${narrow.count} < ${all.count}`);
  for (const s of narrow.states) assert.ok(s.alpha_deg >= -10 - 1e-9 && s.alpha_deg <= 10 + 1e-9);
  throwsKind(() => paper.findAll({ de_deg: 4, alpha_range_deg: [10, -10] }), "InvalidValue");
  throwsKind(() => paper.findAll({ de_deg: 4, gravity: "sideways" }), "InvalidOption");
  const run = paper.simulate({ de_deg: 4, da_deg: 20, t_end_s: 5, gravity: "constant" });
  assert.equal(run.status, "finished");
  assert.ok(run.samples.t_s instanceof Float64Array && run.samples.nz_g instanceof Float64Array, "bulk series are typed arrays");
  assert.equal(run.samples.p_radps.length, run.samples.t_s.length);
});

test("plot returns the SVG and the frame that maps pixels to data", () => {
  const { svg, frame } = jc.plot({
    title: "map",
    x_label: "da (deg)",
    y_label: "de (deg)",
    width: 400,
    height: 300,
    x_range: [0, 30],
    y_range: [-12, 6],
    cells: [{ x: 1, y: 0, w: 2, h: 1, shade: 2 }],
    shade_names: [{ shade: 2, name: "basic solution exists" }],
    series: [{ name: "fold", points: [[0, 0], [30, 5]] }],
  });
  assert.ok(svg.startsWith("<svg"));
  assert.match(svg, /basic solution exists/);
  assert.deepEqual([frame.x_min, frame.x_max, frame.y_min, frame.y_max], [0, 30, -12, 6]);
  assert.ok(frame.left > 0 && frame.right < 400 && frame.top > 0 && frame.bottom < 300);
  throwsKind(() => jc.plot({ title: "", x_label: "", y_label: "", cells: [{ x: 0, y: 0, w: 1, h: 1 }] }), "InvalidOption");
  throwsKind(() => jc.plot({ title: "", x_label: "", y_label: "", cells: [{ x: 0, y: 0, w: 1, h: 1, shade: 0, fill: 1 }] }), "UnknownField");
});

test("the page's chunked map job (www/js/jobs.js) gives the same map as one call, with progress to the end", async () => {
  const { JOBS } = await import("../../www/js/jobs.js");
  const args = { pair: "da_de", c1: { from_deg: 0, to_deg: 30, step_deg: 5 }, c2: { from_deg: -12, to_deg: 6, step_deg: 2 } };
  const whole = paper.envelope(args);
  const seen = [];
  const chunked = JOBS.envelope(paper, args, (done, total) => seen.push([done, total]));
  assert.equal(whole.rows.length, 10);
  assert.ok(seen.length > 2, `progress reports: ${JSON.stringify(seen)}`);
  const [lastDone, lastTotal] = seen[seen.length - 1];
  assert.equal(lastDone, lastTotal);
  for (let i = 1; i < seen.length; i++) assert.ok(seen[i][0] >= seen[i - 1][0], "progress only grows");
  assert.equal(chunked.grid.length, whole.grid.length);
  whole.grid.forEach((c, i) => {
    const d = chunked.grid[i];
    near(d.da_deg, c.da_deg, 1e-9, "da");
    near(d.de_deg, c.de_deg, 1e-9, "de");
    assert.deepEqual([d.basic_exists, d.count, d.stable_count], [c.basic_exists, c.count, c.stable_count], `cell ${i}`);
  });
  assert.deepEqual(chunked.fold_curves, whole.fold_curves);
  // a map without PSS counts is the outline itself
  const plain = JOBS.envelope(paper, { ...args, grid_counts: false }, () => {});
  assert.deepEqual(plain, paper.envelope({ ...args, grid_counts: false }));
});

test("wasm against native: the jump at de = 4 deg equals the native build's within 1e-9", async () => {
  // tests/fixtures/native/fold-de4.json is pinned to the native build by
  // tests/branch.rs (native_reference_for_the_wasm_check) to 1e-12
  const want = JSON.parse(await repoText("tests/fixtures/native/fold-de4.json"));
  const j = paper.sweep({ de_deg: 4 }).critical.jumps[0];
  near(j.control_deg, want.control_deg, 1e-9, "control_deg");
  near(j.basic_at_fold.p_radps, want.p_radps, 1e-9, "p_radps");
  near(j.basic_at_fold.alpha_deg, want.alpha_deg, 1e-9, "alpha_deg");
  near(j.basic_at_fold.beta_deg, want.beta_deg, 1e-9, "beta_deg");
});
