// Node tests of JSBSim aircraft files in the wasm API (the same inspectModel /
// importModel as DAVE-ML): the hand-written fixture, hostile XML, and the F-16
// of the shared JSBSim files when present (JUMPCALC_SHARED, ../shared,
// /work/shared), skipped, saying so, when absent.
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

function sharedJsbsim(rel) {
  const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
  const roots = [process.env.JUMPCALC_SHARED, path.join(repo, "../shared"), "/work/shared"].filter(Boolean);
  for (const r of roots) {
    const p = path.join(r, "data/jsbsim", rel);
    if (existsSync(p)) return p;
  }
  return null;
}

test("a JSBSim file is recognised, inspected with its own mass and imported", async () => {
  const text = await repoText("tests/fixtures/jsbsim_tiny.xml");
  assert.equal(jc.isModelFile("tiny.xml", text), true);
  const info = jc.inspectModel(text, "tiny.xml");
  assert.equal(info.format, "JSBSim");
  assert.equal(info.known.S_ft2, 200);
  assert.equal(info.known.weight_lb, 15000);
  assert.ok(Math.abs(info.known.Ixz_slugft2 - 300) < 1e-9, String(info.known.Ixz_slugft2));
  assert.equal(info.alphaBreakpointsDeg.length, 3);
  assert.ok(info.notes.some((n) => /test\/de-coef = 0/.test(n)), info.notes.join("\n"));
  const r = jc.importModel(text, "tiny.xml", { v_fps: 500, h_ft: 10000, set: { "test/de-coef": -1 } });
  assert.ok(r.trimDeg, "trimmed");
  const a = jc.Aircraft.parse(r.aircraftText);
  try {
    assert.equal(a.name, r.name);
  } finally {
    a.free();
  }
});

test("malformed and hostile JSBSim XML are named errors", async () => {
  const text = await repoText("tests/fixtures/jsbsim_tiny.xml");
  const opts = { v_fps: 500, h_ft: 10000 };
  throwsKind(() => jc.inspectModel(text.slice(0, text.length / 2), "cut.xml"), "XmlError");
  throwsKind(() => jc.inspectModel(`${"<a>".repeat(200)}${"</a>".repeat(200)}`, "deep.xml"), "XmlError");
  const dtd = '<?xml version="1.0"?><!DOCTYPE x [<!ENTITY a "aaaa">]><fdm_config/>';
  throwsKind(() => jc.inspectModel(dtd, "dtd.xml"), "XmlError");
  throwsKind(() => jc.importModel(text.replace("<sum>", "<integral>").replace("</sum>", "</integral>"), "odd.xml", opts), "XmlError");
  throwsKind(() => jc.importModel(text, "tiny.xml", { ...opts, set: { "no/such": 1 } }), "InvalidOption");
});

test("the F-16 of the shared JSBSim files imports and trims", async (t) => {
  const p = sharedJsbsim("f16/f16.xml");
  if (!p) {
    t.skip("skipped: not present (shared JSBSim f16.xml)");
    return;
  }
  const text = await readFile(p, "utf8");
  const r = jc.importModel(text, "f16.xml", { v_fps: 500, h_ft: 10000 });
  const [alpha, de] = r.trimDeg;
  assert.ok(alpha > 2 && alpha < 6 && de < 0, `${alpha} ${de}`);
});
