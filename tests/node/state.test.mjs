// Node tests of the workspace (saved files, permalinks) and paper-case
// entry points of the wasm API, against the same fixtures as tests/workspace.rs
// and the verdicts of tests/cases.rs.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { loadWasm, throwsKind, repoText } from "./support.mjs";

let jc;

before(async () => {
  jc = await loadWasm();
});

test("workspace: a saved file and a permalink round-trip through the binding", async () => {
  const every = jc.workspaceFromJson(await repoText("tests/fixtures/workspace/good/everything.json"));
  const again = jc.workspaceFromJson(jc.workspaceToJson(every));
  assert.deepEqual(again, every);
  const q = jc.workspaceToQuery(every);
  assert.deepEqual(jc.workspaceFromQuery(q), every);
  assert.deepEqual(jc.workspaceFromQuery("?" + q), every);
  const d = jc.workspaceDefault();
  assert.equal(jc.workspaceToQuery(d), "", "defaults make an empty query");
  assert.deepEqual(d.aircraft, { kind: "preset", name: "paper-fighter" });
  assert.equal(d.sweep.de_deg, 4);
  assert.notEqual(d.sweep.cycles, true, "the limit-cycles switch is off by default");
  // the sections are the analysis requests: absent gravity and alpha range (the file's, the aircraft's own)
  assert.equal(d.sweep.gravity, undefined);
  assert.equal(d.sweep.alpha_range_deg, undefined);
  assert.deepEqual(every.sweep.alpha_range_deg, [-20, 45]);
  assert.equal(every.envelope.de_deg, -2, "the third control of da_dr");
  assert.equal(every.sweep.cycles, true);
  assert.match(q, /(^|&)cy=1(&|$)/);
  // a partial object from the page takes the defaults
  const p = jc.workspaceFromQuery(jc.workspaceToQuery({ sweep: { de_deg: -2.8 }, view: { panel: "cases", embed: true } }));
  assert.equal(p.sweep.de_deg, -2.8);
  assert.equal(p.view.panel, "cases");
  assert.equal(p.view.embed, true);
  // the limit-cycles switch: its own short key, and a file saved before it existed loads with it off
  assert.equal(jc.workspaceToQuery({ sweep: { cycles: true } }), "cy=1");
  assert.equal(jc.workspaceFromQuery("cy=1").sweep.cycles, true);
  assert.notEqual(jc.workspaceFromQuery("cy=0").sweep.cycles, true);
  // a version 1 file (alpha_min_deg / alpha_max_deg, fixed_deg, "file" gravity) loads as version 2
  const old = jc.workspaceFromJson(await repoText("tests/fixtures/workspace/good/saved-v1.json"));
  assert.notEqual(old.sweep.cycles, true);
  assert.deepEqual(old.sweep.alpha_range_deg, [-20, 45]);
  assert.equal(old.envelope.de_deg, -2);
  // the branch form's request runs as it is stored
  const ac = jc.Aircraft.preset("paper-fighter");
  const s = jc.workspaceFromJson(jc.workspaceToJson({ sweep: { de_deg: -2.8, alpha_range_deg: [-10, 40] } })).sweep;
  const { cycles: _, ...req } = s;
  assert.ok(ac.sweep(req).curves.length > 0);
  ac.free();
});

test("workspace: hostile input is refused with the field named", async () => {
  throwsKind(() => jc.workspaceFromQuery("de=1e999"), "InvalidValue");
  throwsKind(() => jc.workspaceFromQuery("de=NaN"), "InvalidValue");
  throwsKind(() => jc.workspaceFromQuery("zz=1"), "UnknownField");
  throwsKind(() => jc.workspaceFromQuery("cy=yes"), "InvalidValue");
  throwsKind(() => jc.workspaceToJson({ sweep: { cycles: "on" } }), "InvalidValue");
  throwsKind(() => jc.workspaceFromQuery("ac=no-such-plane"), "InvalidValue");
  throwsKind(() => jc.workspaceFromQuery("ss=5:da%3D10;2:da%3D5"), "InvalidValue");
  throwsKind(() => jc.workspaceFromQuery("de=%zz"), "SyntaxError");
  throwsKind(() => jc.workspaceFromJson("{"), "SyntaxError");
  throwsKind(() => jc.workspaceFromJson('{"format":"jumpcalc-workspace","version":1,"sweep":{"step_deg":0}}'), "InvalidValue");
  throwsKind(() => jc.workspaceToJson({ sweep: { de_deg: null } }), "InvalidValue");
  throwsKind(() => jc.workspaceToQuery({ aircraft: { kind: "inline", text: "{}", file_name: "a.json" } }), "InvalidOption");
  const csv = jc.workspaceFromJson(await repoText("tests/fixtures/workspace/good/csv.json"));
  assert.equal(csv.aircraft.kind, "csv");
  assert.equal(csv.aircraft.meta.S_ft2, 530);
});

test("paper cases: the list, and the default aircraft's verdicts of tests/cases.rs", () => {
  const list = jc.paperCaseList();
  assert.deepEqual(list.map((c) => [c.id, c.de_deg]), [["one-g", -2.8], ["negative-g", 4], ["positive-g", -10.8]]);
  assert.ok(list[1].scenarios.some((s) => s.schedule === "0:da=18;5:da=24"), "Fig. 7 scenario");
  const a = jc.Aircraft.preset("paper-fighter");
  const neg = a.paperCases({ case: "negative-g" });
  const v = Object.fromEntries(neg.statements.map((s) => [s.id, s.verdict]));
  assert.equal(v.fold, "agrees");
  assert.equal(v.counts, "disagrees");
  assert.equal(v["only-basic-stable"], "close");
  assert.equal(v["fig7-jump-time"], "agrees");
  assert.ok(Math.abs(neg.sweep.fold_da_deg - 20) < 1.5, `${neg.sweep.fold_da_deg}`);
  for (const s of neg.statements) assert.ok(s.paper.length > 10 && s.computed.length > 5, s.id);
  throwsKind(() => a.paperCases({ case: "zero-g" }), "InvalidOption");
  throwsKind(() => a.paperCases({ case: "one-g", fast: true }), "UnknownField");
  a.free();
});
