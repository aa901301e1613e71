// Headless-Chromium test of the model-file import: a DAVE-ML file opened in
// the page shows the form, a missing value is a named error, the import loads
// the reduced aircraft, and a hostile file keeps it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { ROOT, openReady, sameOrigin, assertClean, startServed, stopServed } from "./harness.mjs";

let server;
let browser;
let allowed;

before(async () => ({ server, browser, allowed } = await startServed()));
after(() => stopServed({ server, browser }));

const stateOf = (page, id) => page.getAttribute(`#${id}`, "data-state");
const waitState = (page, id, state, timeout = 60000) =>
  page.waitForFunction(([i, s]) => document.getElementById(i).dataset.state === s, [id, state], { timeout });

test("a DAVE-ML file opened in the page: form, named errors, import, hostile file keeps the aircraft", async () => {
  const { page, problems } = await openReady(browser.context, server.url, allowed);
  const dml = await readFile(path.join(ROOT, "tests/fixtures/daveml/tiny_aero.dml"));
  await page.setInputFiles("#file", { name: "tiny_aero.dml", mimeType: "application/xml", buffer: dml });
  await page.waitForFunction(() => document.getElementById("model-form") && !document.getElementById("model-form").hidden);
  assert.match(await page.textContent("#status"), /2 of 2 check cases reproduced/);
  // the file gives S, b and cbar: prefilled
  assert.equal(await page.inputValue("#model-S_ft2"), "300");
  // import without V: a named error, the aircraft stays
  const before = await page.textContent("#ac-name");
  await page.click("#model-import");
  await waitState(page, "status", "error");
  assert.match(await page.textContent("#status"), /MissingField.*v_fps/);
  assert.equal(await page.textContent("#ac-name"), before);
  for (const [k, v] of [["v_fps", 500], ["qbar_psf", 200], ["weight_lb", 20000], ["Ix_slugft2", 10000], ["Iy_slugft2", 50000], ["Iz_slugft2", 58000]]) {
    await page.fill(`#model-${k}`, String(v));
  }
  await page.fill("#model-de0_deg", "0");
  await page.fill("#model-name", "Tiny imported model");
  await page.click("#model-import");
  await page.waitForFunction(() => document.getElementById("ac-name").textContent === "Tiny imported model");
  assert.equal(await stateOf(page, "status"), "ok");
  assert.equal(await page.isVisible("#model-form"), false);
  // the reduced aircraft can be saved as an aircraft file
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#model-save-button")]);
  assert.equal(dl.suggestedFilename(), "tiny_aero.json");
  const saved = JSON.parse(await readFile(await dl.path(), "utf8"));
  assert.equal(saved.format, "jumpcalc-aircraft/1");
  assert.equal(saved.name, "Tiny imported model");
  // a dependency cycle: named, and the imported aircraft stays
  const cycle = '<DAVEfunc><variableDef name="a" varID="a" units="nd"><calculation><math><ci>a</ci></math></calculation></variableDef></DAVEfunc>';
  await page.setInputFiles("#file", { name: "cycle.dml", mimeType: "application/xml", buffer: Buffer.from(cycle) });
  await waitState(page, "status", "error");
  const text = await page.textContent("#status");
  assert.match(text, /XmlError.*cycle/);
  assert.match(text, /Still using the previous aircraft: Tiny imported model/);
  assert.equal(await page.textContent("#ac-name"), "Tiny imported model");
  assertClean(problems);
  await page.close();
});
