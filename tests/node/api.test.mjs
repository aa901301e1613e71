// Node tests of the wasm API (www/pkg, built by scripts/build-wasm.sh).
// Plot rendering with text needs the DOM; it is tested in the browser tests.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";

import { loadWasm, throwsKind } from "./support.mjs";

let jc;

before(async () => {
  jc = await loadWasm();
});

test("version matches Cargo.toml", async () => {
  const toml = await readFile(new URL("../../Cargo.toml", import.meta.url), "utf8");
  const m = toml.match(/^version = "([^"]+)"/m);
  assert.ok(m);
  assert.equal(jc.version(), m[1]);
});

test("presets: names, default first, texts parse", () => {
  const names = jc.presetNames();
  assert.ok(Array.isArray(names));
  assert.ok(names.includes("paper-fighter") && names.includes("f16"), String(names));
  assert.equal(jc.defaultPreset(), names[0]);
  for (const n of names) {
    const text = jc.presetText(n);
    assert.equal(typeof text, "string");
    JSON.parse(text);
    const s = jc.aircraftSummary(text);
    assert.equal(typeof s.name, "string");
    assert.ok(s.name.length > 0);
  }
});

test("unknown preset is an InvalidOption error naming the known ones", () => {
  const err = throwsKind(() => jc.presetText("no-such-plane"), "InvalidOption");
  assert.match(err.message, /no-such-plane/);
  assert.match(err.message, /paper-fighter/);
  throwsKind(() => jc.Aircraft.preset("nope"), "InvalidOption");
});

test("aircraft summary has the documented shape", () => {
  const s = jc.aircraftSummary(jc.presetText(jc.defaultPreset()));
  assert.equal(s.constructor, Object, "plain object, not a Map");
  const [lo, hi] = s.alphaRangeDeg;
  assert.ok(Number.isFinite(lo) && Number.isFinite(hi) && lo < hi, `${lo}..${hi}`);
  assert.ok(Array.isArray(s.notes));
  for (const n of s.notes) assert.equal(typeof n, "string");
  assert.ok("source" in s && "tableLimitsDeg" in s && "principalAxisRotationDeg" in s);
  // The F-16 file gives Ixz and the opposite aileron sign: the loader says so.
  const f = jc.aircraftSummary(jc.presetText("f16"));
  assert.ok(f.notes.length > 0);
});

test("Aircraft handle: parse, name, summary, derivatives, free", () => {
  const a = jc.Aircraft.parse(jc.presetText("paper-fighter"));
  assert.equal(a.name, a.summary().name);
  const d = a.derivatives(11);
  assert.equal(d.alphaDeg.length, 11);
  // alphaDeg, then the 23 derivatives by name in sorted order
  const names = Object.keys(d).slice(1);
  assert.equal(Object.keys(d)[0], "alphaDeg");
  assert.equal(names.length, 23);
  assert.deepEqual(names, [...names].sort());
  for (const k of ["l_b", "n_b", "l_p", "n_r", "m_q", "z0", "y_b"]) {
    assert.equal(d[k].length, 11, k);
    for (const v of d[k]) assert.ok(Number.isFinite(v), `${k}: ${v}`);
  }
  const [lo, hi] = a.summary().alphaRangeDeg;
  assert.equal(d.alphaDeg[0], lo);
  assert.equal(d.alphaDeg[10], hi);
  throwsKind(() => a.derivatives(1), "InvalidOption");
  throwsKind(() => a.derivatives(100000), "InvalidOption");
  a.free();
});

test("malformed aircraft texts throw named errors, never crash the module", () => {
  const good = JSON.parse(jc.presetText("paper-fighter"));
  const cases = [
    ["", "SyntaxError"],
    ["{", "SyntaxError"],
    ["not json at all", "SyntaxError"],
    ["[]", null],
    ["{}", null],
    [JSON.stringify({ ...good, format: "something-else/9" }), null],
    [JSON.stringify({ ...good, bogus_field: 1 }), "UnknownField"],
    ["\u0000\uffff", "SyntaxError"],
    ["[".repeat(100000), null],
  ];
  for (const [text, kind] of cases) {
    let err;
    try {
      jc.Aircraft.parse(text);
    } catch (e) {
      err = e;
    }
    assert.ok(err instanceof Error, `no error for ${text.slice(0, 40)}`);
    assert.ok(typeof err.name === "string" && err.name !== "Error" && err.name !== "RuntimeError",
      `${text.slice(0, 40)}: ${err.name}: ${err.message}`);
    if (kind) assert.equal(err.name, kind, `${text.slice(0, 40)}: ${err.message}`);
  }
  // The module still works after all those errors.
  assert.ok(jc.Aircraft.parse(jc.presetText("f16")).name.length > 0);
});

test("plotSvg rejects bad specs with named errors (before any text is drawn)", () => {
  throwsKind(() => jc.plotSvg({ title: "t", x_label: "x", y_label: "y", width: 5 }), "InvalidOption");
  throwsKind(() => jc.plotSvg({ title: "t" }), "InvalidOption");
  throwsKind(() => jc.plotSvg({ title: "t", x_label: "x", y_label: "y", nonsense: 1 }), "UnknownField");
  throwsKind(() => jc.plotSvg({ title: "t", x_label: "x", y_label: "y", series: [{ name: "a", points: [], colour_: 1 }] }), "UnknownField");
  throwsKind(() => jc.plotSvg({ title: "t", x_label: "x", y_label: "y", series: [{ name: "a", points: [], style: "wavy" }] }), "InvalidOption");
  throwsKind(() => jc.plotSvg("not an object"), "InvalidOption");
  throwsKind(() => jc.plotSvg({ title: "t", x_label: "x", y_label: "y", x_range: [2, 1] }), "InvalidOption");
});

test("plotSvg draws text-bearing plots in Node too (text is laid out in Rust)", () => {
  const svg = jc.plotSvg({
    title: "Roll rate <p>",
    x_label: "aileron (deg)",
    y_label: "p (deg/s)",
    width: 500,
    height: 300,
    series: [
      { name: "stable", points: [[0, 0], [5, 40], [10, 80]], style: "solid", label: "1" },
      { name: "unstable", points: [[0, 100], [NaN, NaN], [5, 60], [10, 20]], style: "dashed", colour: 1 },
      { name: "other", points: [[0, -10], [10, -20]], style: "dotted" },
    ],
    ref_lines: [{ y: 0, label: "p = 0" }],
  });
  assert.ok(svg.startsWith("<svg"));
  for (const t of ["Roll rate &lt;p&gt;", "aileron (deg)", "p (deg/s)", "stable", "unstable", "other", "p = 0"]) {
    assert.ok(svg.includes(t), t);
  }
  assert.ok(!svg.includes("<p>"), "text is escaped");
  assert.ok(svg.includes("#0072B2") && svg.includes("#D55E00"), "Okabe-Ito colours");
  assert.ok(svg.includes('stroke-dasharray="0 6"'), "dotted series drawn as a line of dots");
  assert.ok(svg.includes('stroke-dasharray="8 5"'), "dashed series drawn with a dash pattern");
  // The module keeps working afterwards.
  assert.equal(typeof jc.version(), "string");
});

test("plot points may be a Float64Array of x, y pairs: the same picture as [x, y] arrays", () => {
  const pairs = [[0, 1], [2.5, -3], [NaN, NaN], [4, 0.25], [7, 8]];
  const spec = (points, extra = {}) => ({
    title: "t",
    x_label: "x",
    y_label: "y",
    series: [
      { name: "arrays", points: [[0, 0], [1, 1]], style: "solid", ...extra },
      { name: "typed", points, style: "dotted", label: "A" },
    ],
  });
  const typed = jc.plot(spec(Float64Array.from(pairs.flat())));
  const arrays = jc.plot(spec(pairs));
  assert.equal(typed.svg, arrays.svg);
  assert.deepEqual(typed.frame, arrays.frame);
  const odd = new Float64Array([0, 1, 2]);
  const e = throwsKind(() => jc.plotSvg(spec(odd)), "InvalidOption");
  assert.match(e.message, /plot\.series\[1\]\.points.*even length, not 3/);
  // the checks of the other fields still apply to a spec with typed points
  throwsKind(() => jc.plotSvg(spec(new Float64Array(4), { colour_: 1 })), "UnknownField");
});

test("findAll: every PSS at fixed controls, in the report schema", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  const r = a.findAll({ de_deg: 4, da_deg: 10 });
  assert.deepEqual(r.controls, { de_deg: 4, da_deg: 10, dr_deg: 0 });
  assert.equal(r.count, r.states.length);
  assert.ok(r.count >= 1);
  assert.equal(r.stable_count, r.states.filter((s) => s.stability === "stable").length);
  for (const s of r.states) {
    for (const k of ["p_radps", "q_radps", "r_radps", "alpha_deg", "beta_deg", "residual", "max_real_part_per_s"]) {
      assert.ok(Number.isFinite(s[k]), `${k} = ${s[k]}`);
    }
    assert.ok(["stable", "oscillatory", "divergent"].includes(s.stability), s.stability);
    assert.equal(s.eigenvalues.length, 5);
    assert.ok(s.residual < 1e-6);
  }
  a.free();
});

test("sweep: paper fighter at de = 4 deg jumps near da = 20 deg", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  const r = a.sweep({ de_deg: 4, swept: "aileron", from_deg: 0, to_deg: 30, step_deg: 1 });
  assert.equal(r.swept_control, "da");
  assert.ok(r.curves.length >= 2);
  const basic = r.curves.filter((c) => c.basic);
  assert.equal(basic.length, 1);
  assert.equal(basic[0].number, 1);
  for (const c of r.curves) {
    assert.ok(c.points.length > 1);
    for (const p of c.points) assert.ok(Number.isFinite(p.control_deg) && Number.isFinite(p.p_radps));
  }
  assert.ok(r.critical.jumps.length >= 1, "a jump");
  const j = r.critical.jumps[0];
  assert.ok(j.control_deg > 15 && j.control_deg < 25, `jump at ${j.control_deg}`);
  assert.ok(Array.isArray(r.seeds) && Array.isArray(r.warnings));
  a.free();
});

test("findAll/sweep reject bad options with named errors", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  throwsKind(() => a.findAll({}), "InvalidOption"); // de_deg is required
  throwsKind(() => a.findAll({ de_deg: 0, da: 5 }), "UnknownField");
  throwsKind(() => a.findAll({ de_deg: NaN }), "InvalidValue"); // out of range: the field and the value
  throwsKind(() => a.findAll({ de_deg: 1e300 }), "InvalidValue");
  throwsKind(() => a.findAll({ de_deg: 0, alpha_step_deg: 0 }), "InvalidValue");
  throwsKind(() => a.findAll({ de_deg: 0, swept: "aileron" }), "UnknownField");
  throwsKind(() => a.sweep({ de_deg: 0, swept: "flaps" }), "InvalidOption"); // unknown name: a decode error
  throwsKind(() => a.sweep({ de_deg: 0, from_deg: 10, to_deg: 0 }), "InvalidValue");
  throwsKind(() => a.sweep({ de_deg: 0, step_deg: -1 }), "InvalidValue");
  throwsKind(() => a.sweep({ de_deg: 0, from_deg: 0, to_deg: 30, step_deg: 1e-9 }), "LimitExceeded");
  throwsKind(() => a.sweep("de=4"), "InvalidOption");
  // Still usable.
  assert.ok(a.findAll({ de_deg: 0, da_deg: 0 }).count >= 1);
  a.free();
});

test("simulate: a time history from the trim, columns of equal length", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  const r = a.simulate({ de_deg: -2.8, da_deg: 20, t_step_s: 1, t_end_s: 5, dt_s: 0.1 });
  assert.equal(r.status, "finished");
  assert.ok(Math.abs(r.t_stop_s - 5) < 1e-9);
  const n = r.samples.t_s.length;
  assert.ok(n >= 50 && n <= 52, `${n} samples`);
  for (const k of ["p_radps", "q_radps", "r_radps", "alpha_deg", "beta_deg", "phi_deg", "theta_deg", "da_deg", "de_deg", "dr_deg", "nz_g"]) {
    assert.equal(r.samples[k].length, n, k);
  }
  assert.equal(r.samples.da_deg[0], 0);
  assert.equal(r.samples.da_deg[n - 1], 20);
  assert.ok(Math.abs(r.samples.p_radps[0]) < 1e-9, "starts from the symmetric trim");
  assert.ok(r.samples.p_radps[n - 1] > 0.5, "rolls with positive aileron");
  assert.ok(r.trim && r.trim.stable);
  assert.equal(r.verification, null);
  a.free();
});

test("simulate: the paper's Fig. 7 schedule jumps after the aileron step to 24 deg", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  const r = a.simulate({ de_deg: 4, schedule: "0:da=18;5:da=24", t_end_s: 30, dt_s: 0.05 });
  assert.equal(r.status, "finished");
  const t = r.samples.t_s;
  const i5 = t.findIndex((x) => x >= 4.99);
  assert.equal(r.samples.da_deg[i5 - 1], 18);
  assert.equal(r.samples.da_deg[t.length - 1], 24);
  // before 5 s on the basic branch (p about 1.5 rad/s), after the jump a high roll rate
  assert.ok(r.samples.p_radps[i5] > 1.0 && r.samples.p_radps[i5] < 2.2, `${r.samples.p_radps[i5]}`);
  const late = r.samples.p_radps.slice(-100);
  assert.ok(late.reduce((x, y) => x + y, 0) / late.length > 2.4, "jumped to a high roll rate");
  throwsKind(() => a.simulate({ de_deg: 4, schedule: "5:da=24;0:da=18" }), "InvalidValue");
  a.free();
});

test("simulate rejects bad runs with named errors", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  throwsKind(() => a.simulate({ de_deg: 0 }), "InvalidOption"); // da_deg required
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 10, t_end: 5 }), "UnknownField");
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 10, dt_s: 0 }), "InvalidValue");
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 10, t_end_s: 1e6, dt_s: 0.001 }), "LimitExceeded");
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 1000 }), "InvalidValue");
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 10, ramp_s: -1 }), "InvalidValue");
  throwsKind(() => a.simulate({ de_deg: 0, da_deg: 10, t_step_s: NaN }), "InvalidValue");
  a.free();
});

test("the loader's malformed corpus crosses the binding with the expected kinds and messages", async () => {
  const dir = new URL("../fixtures/malformed/", import.meta.url);
  const tsv = await readFile(new URL("EXPECTED.tsv", dir), "utf8");
  const meta = JSON.parse(await readFile(new URL("../aircraft/paper-fighter.meta.json", dir), "utf8"));
  let checked = 0;
  let csvs = 0;
  for (const line of tsv.split("\n")) {
    if (!line.trim() || line.startsWith("#")) continue;
    const [file, kind, substring] = line.split("\t");
    const text = await readFile(new URL(file, dir), "utf8");
    const isCsv = file.endsWith(".csv");
    csvs += isCsv ? 1 : 0;
    const err = throwsKind(() => (isCsv ? jc.Aircraft.fromCsv(text, meta) : jc.Aircraft.parse(text)), kind);
    if (substring) assert.ok(err.message.includes(substring), `${file}: ${err.message} lacks ${substring}`);
    checked++;
  }
  assert.ok(checked > 60 && csvs > 15, `${checked} files, ${csvs} CSV`);
});
