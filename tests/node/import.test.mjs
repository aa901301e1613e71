// Node tests of the model-file import in the wasm API: inspectModel, importModel.
// The NASA F-16 file is read from the shared folder (JUMPCALC_SHARED, ../shared,
// /work/shared) and skipped, saying so, when absent.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

import { loadWasm, throwsKind, repoText } from "./support.mjs";

let jc;
before(async () => {
  jc = await loadWasm();
});

const TINY_OPTS = { v_fps: 500, qbar_psf: 200, weight_lb: 20000, Ix_slugft2: 10000, Iy_slugft2: 50000, Iz_slugft2: 58000, de0_deg: 0 };

function sharedFile(rel) {
  const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
  const roots = [process.env.JUMPCALC_SHARED, path.join(repo, "../shared"), "/work/shared"].filter(Boolean);
  for (const r of roots) {
    const p = path.join(r, "data/daveml", rel);
    if (existsSync(p)) return p;
  }
  return null;
}

test("a DAVE-ML file is recognised, inspected and imported into a loadable aircraft", async () => {
  const text = await repoText("tests/fixtures/daveml/tiny_aero.dml");
  assert.equal(jc.isModelFile("tiny_aero.dml", text), true);
  assert.equal(jc.isModelFile("plane.json", "{}"), false);
  const info = jc.inspectModel(text, "tiny_aero.dml");
  assert.equal(info.constructor, Object);
  assert.equal(info.format, "DAVE-ML");
  assert.equal(info.known.S_ft2, 300);
  assert.equal(info.known.b_ft, 30);
  assert.deepEqual(info.unsetInputs, []);
  assert.deepEqual(info.alphaBreakpointsDeg.map((a) => Math.round(a * 1e9) / 1e9), [-10, 0, 10, 20, 30]);
  assert.ok(info.notes.some((n) => /2 of 2 check cases reproduced/.test(n)), info.notes.join("\n"));
  const r = jc.importModel(text, "tiny_aero.dml", TINY_OPTS);
  assert.equal(typeof r.aircraftText, "string");
  assert.equal(r.trimDeg, null);
  const a = jc.Aircraft.parse(r.aircraftText);
  try {
    assert.equal(a.name, r.name);
    assert.deepEqual(a.summary().alphaRangeDeg, [-10, 30]);
  } finally {
    a.free();
  }
  const file = JSON.parse(r.aircraftText);
  assert.ok(Math.abs(file.model.coefficients.Clp[0] + 0.4) < 1e-8, String(file.model.coefficients.Clp[0]));
});

test("bad model files and options are named errors", async () => {
  const text = await repoText("tests/fixtures/daveml/tiny_aero.dml");
  throwsKind(() => jc.importModel(text, "tiny_aero.dml", { ...TINY_OPTS, v_fsp: 1 }), "UnknownField");
  const { v_fps, ...noV } = TINY_OPTS;
  assert.equal(v_fps, 500);
  throwsKind(() => jc.importModel(text, "tiny_aero.dml", noV), "MissingField");
  throwsKind(() => jc.importModel(text, "tiny_aero.dml", { ...TINY_OPTS, map: { zeta: "x" } }), "InvalidOption");
  const cycle = '<DAVEfunc><variableDef name="a" varID="a" units="nd"><calculation><math><ci>a</ci></math></calculation></variableDef></DAVEfunc>';
  const e = throwsKind(() => jc.inspectModel(cycle, "cycle.dml"), "XmlError");
  assert.match(e.message, /cycle/);
  let dtd = '<!DOCTYPE DAVEfunc [<!ENTITY a0 "lol">';
  for (let k = 1; k <= 9; k++) dtd += `<!ENTITY a${k} "${`&a${k - 1};`.repeat(10)}">`;
  dtd += "]>";
  throwsKind(() => jc.inspectModel(`${dtd}<DAVEfunc><fileHeader name="&a9;"/></DAVEfunc>`, "bomb.dml"), "XmlError");
  throwsKind(() => jc.importModel("<DAVEfunc>", "broken.dml", TINY_OPTS), "XmlError");
});

test("the NASA F-16 model imports to the F-16 preset's aircraft", async (t) => {
  const p = sharedFile("Demos/F16_aero.dml");
  if (!p) {
    t.skip("skipped: not present (shared DAVE-ML F16_aero.dml)");
    return;
  }
  const text = await readFile(p, "utf8");
  const info = jc.inspectModel(text, "F16_aero.dml");
  assert.deepEqual(info.unsetInputs.map((u) => u.id), ["xcg"]);
  assert.ok(info.notes.some((n) => /17 of 17 check cases reproduced/.test(n)));
  const r = jc.importModel(text, "F16_aero.dml", {
    v_fps: 500, h_ft: 10000, weight_lb: 25000, g_fps2: 32.17, Ix_slugft2: 9496, Iy_slugft2: 55814,
    Iz_slugft2: 63100, Ixz_slugft2: 982, S_ft2: 300, set: { xcg: 0.35 },
  });
  assert.ok(Math.abs(r.trimDeg[0] - 4.476) < 1e-3 && Math.abs(r.trimDeg[1] + 0.565) < 1e-3, String(r.trimDeg));
  const a = jc.aircraftSummary(r.aircraftText);
  const b = jc.aircraftSummary(jc.presetText("f16"));
  assert.deepEqual(a.alphaRangeDeg, b.alphaRangeDeg);
  assert.ok(Math.abs(a.principalAxisRotationDeg - b.principalAxisRotationDeg) < 1e-12);
});
