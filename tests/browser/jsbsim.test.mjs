// Headless-Chromium test of a JSBSim aircraft file in the page: opened, the
// model form shows the file's own geometry and mass, the import loads the
// reduced aircraft, and a hostile file is a named error that keeps it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { ROOT, openReady, sameOrigin, assertClean, plotSvgText, startServed, stopServed } from "./harness.mjs";

let server;
let browser;
let allowed;

before(async () => ({ server, browser, allowed } = await startServed()));
after(() => stopServed({ server, browser }));

const waitState = (page, id, state, timeout = 60000) =>
  page.waitForFunction(([i, s]) => document.getElementById(i).dataset.state === s, [id, state], { timeout });

test("a JSBSim file opened in the page: its mass prefilled, import, a hostile file keeps the aircraft", async () => {
  const { page, problems } = await openReady(browser.context, server.url, allowed);
  const xml = await readFile(path.join(ROOT, "tests/fixtures/jsbsim_tiny.xml"));
  await page.setInputFiles("#file", { name: "tiny.xml", mimeType: "application/xml", buffer: xml });
  await page.waitForFunction(() => document.getElementById("model-form") && !document.getElementById("model-form").hidden);
  assert.match(await page.textContent("#status"), /JSBSim/);
  assert.equal(await page.inputValue("#model-S_ft2"), "200");
  assert.equal(await page.inputValue("#model-weight_lb"), "15000");
  await page.fill("#model-v_fps", "500");
  await page.fill("#model-h_ft", "10000");
  await page.fill("#model-de0_deg", "0");
  await page.fill("#model-name", "Tiny JSBSim aircraft");
  await page.click("#model-import");
  await page.waitForFunction(() => document.getElementById("ac-name").textContent === "Tiny JSBSim aircraft");
  assert.equal(await page.isVisible("#model-form"), false);
  // the branch diagram of the imported aircraft
  await page.waitForFunction(
    () => document.getElementById("branch-status").dataset.state === "ok" && /Tiny JSBSim/.test(document.querySelector("#branch-plot svg")?.getAttribute("aria-label") || ""),
    null,
    { timeout: 60000 },
  );
  const branch = await plotSvgText(page, "branch-plot");
  assert.ok(branch && branch.startsWith("<svg"), "branch diagram SVG");
  const deep = `<fdm_config>${"<a>".repeat(200)}${"</a>".repeat(200)}</fdm_config>`;
  await page.setInputFiles("#file", { name: "deep.xml", mimeType: "application/xml", buffer: Buffer.from(deep) });
  await waitState(page, "status", "error");
  const text = await page.textContent("#status");
  assert.match(text, /XmlError.*nest deeper/);
  assert.equal(await page.textContent("#ac-name"), "Tiny JSBSim aircraft");
  assertClean(problems);
  await page.close();
});

test("a JSBSim file's flight condition as Mach and altitude (no V): V = M a(h) from the standard atmosphere", async () => {
  const { page, problems } = await openReady(browser.context, server.url, allowed);
  const xml = await readFile(path.join(ROOT, "tests/fixtures/jsbsim_tiny.xml"));
  await page.setInputFiles("#file", { name: "tiny.xml", mimeType: "application/xml", buffer: xml });
  await page.waitForFunction(() => document.getElementById("model-form") && !document.getElementById("model-form").hidden);
  await page.fill("#model-mach", "0.5");
  await page.fill("#model-h_ft", "10000");
  await page.fill("#model-de0_deg", "0");
  await page.fill("#model-name", "Tiny at Mach 0.5");
  await page.click("#model-import");
  await page.waitForFunction(() => document.getElementById("ac-name").textContent === "Tiny at Mach 0.5");
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#model-save-button")]);
  const chunks = [];
  for await (const c of await dl.createReadStream()) chunks.push(c);
  const saved = JSON.parse(Buffer.concat(chunks).toString("utf8"));
  const v = JSON.stringify(saved).match(/"V_fps":([0-9.e+-]+)/);
  assert.ok(v, "the saved aircraft has V_fps");
  // a(10,000 ft) = 1077.40 ft/s in the 1976 standard atmosphere
  assert.ok(Math.abs(Number(v[1]) - 0.5 * 1077.40) < 0.05, `V = ${v[1]} ft/s`);
  assertClean(problems);
  await page.close();
});
