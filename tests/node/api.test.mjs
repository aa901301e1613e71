// Node tests of the wasm API (www/pkg, built by scripts/build-wasm.sh).
// Plot rendering with text needs the DOM; it is tested in the browser tests.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";

const pkg = new URL("../../www/pkg/", import.meta.url);
let jc;

before(async () => {
  jc = await import(new URL("jumpcalc.js", pkg));
  const bytes = await readFile(new URL("jumpcalc_bg.wasm", pkg));
  await jc.default({ module_or_path: bytes });
});

/** Call f, expect it to throw a JS Error with the given name; return the error. */
function throwsKind(f, name) {
  let err;
  try {
    f();
  } catch (e) {
    err = e;
  }
  assert.ok(err instanceof Error, `expected an Error to be thrown, got ${err}`);
  assert.equal(err.name, name, `error name (message: ${err.message})`);
  assert.ok(err.message.length > 0, "error has a message");
  return err;
}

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
  assert.ok(svg.includes("<circle"), "dotted series drawn as dots");
  // The module keeps working afterwards.
  assert.equal(typeof jc.version(), "string");
});
