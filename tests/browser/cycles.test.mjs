// Headless-Chromium test of issue 23 on the page: the "limit cycles" box of
// the branch panel runs the worker's cycles job, the diagram's three plots
// draw the orbit envelopes (stable solid with filled markers, unstable dashed
// with open ones; src/plot/cycles.rs), and a list names each family. The case
// is tests/cycles.rs's: paper fighter, de = -6 deg, qr term kept, a Hopf
// point on the basic curve near da = 25 deg.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { openReady, sameOrigin, assertClean, screenshot, startServed, stopServed } from "./harness.mjs";

let server;
let browser;
let allowed;

before(async () => ({ server, browser, allowed } = await startServed()));
after(() => stopServed({ server, browser }));

/** Where data point (x, y) of the branch view in `panelId` is on the screen (as page.test.mjs). */
function screenOf(page, panelId, x, y) {
  return page.evaluate(
    ([id, x, y]) => {
      const view = [...window.jumpcalc.app.branch.views].find((v) => v.container.id === id);
      const f = view.frame;
      const r = view.picture.getBoundingClientRect();
      const px = f.left + ((x - f.x_min) / (f.x_max - f.x_min)) * (f.right - f.left);
      const py = f.bottom - ((y - f.y_min) / (f.y_max - f.y_min)) * (f.bottom - f.top);
      return { x: r.left + (px * r.width) / f.width, y: r.top + (py * r.height) / f.height };
    },
    [panelId, x, y],
  );
}

/** Click export `label` of the bar `barId` and read the download (as views.test.mjs). */
async function exportOf(page, barId, label) {
  const [dl] = await Promise.all([
    page.waitForEvent("download"),
    page.locator(`#${barId} button`, { hasText: new RegExp(`^${label}$`) }).click(),
  ]);
  return { name: dl.suggestedFilename(), text: (await readFile(await dl.path())).toString("utf8") };
}

const PLOTS = ["branch-plot", "branch-plot-alpha", "branch-plot-beta"];
const svgOf = (page, id) => page.evaluate((i) => window.jumpcalc.svgOf(i), id);

/** Wait for a new completed branch diagram after `action`. */
async function newSweep(page, action) {
  await page.evaluate(() => (window.__lastReport = window.jumpcalc.app.branch.report));
  await action();
  await page.waitForFunction(
    () => window.jumpcalc.app.branch.report !== window.__lastReport && document.getElementById("branch-status").dataset.state === "ok",
    null,
    { timeout: 90000 },
  );
}

test("limit cycles: the switch draws the orbit envelopes and lists the family; off removes them", async () => {
  const { page, problems } = await openReady(browser.context, server.url, allowed);
  await newSweep(page, () => page.fill("#sw-de", "-6"));
  if (!(await page.isChecked("#sw-qr"))) await newSweep(page, () => page.check("#sw-qr"));
  for (const id of PLOTS) assert.doesNotMatch(await svgOf(page, id), /limit cycle/, `${id} before`);
  assert.equal(await page.isVisible("#branch-cycles"), false);

  await newSweep(page, () => page.check("#sw-cycles"));
  await page.waitForFunction(() => Number(document.body.dataset.cycles) >= 1, null, { timeout: 90000 });
  for (const id of PLOTS) {
    const svg = await svgOf(page, id);
    assert.match(svg, /limit cycle \((un)?stable\)/, `${id}: legend`);
    // envelope markers in the cycles' colour (indigo #332288): open (unstable) or filled (stable)
    const open = (svg.match(/fill="#FFFFFF" stroke="#332288"/g) || []).length;
    const filled = (svg.match(/<circle [^>]*fill="#332288"\/>/g) || []).length;
    assert.ok(open + filled >= 10, `${id}: ${open} open + ${filled} filled markers`);
  }
  assert.equal(await page.isVisible("#branch-cycles"), true);
  const text = await page.textContent("#branch-cycles");
  const m = text.match(/Limit cycles from the Hopf point on curve \d+ at \u03b4a = (\d+\.\d+) deg \((supercritical|subcritical|undetermined)\): \d+ orbits, period [\d.]+ to [\d.]+ s/);
  assert.ok(m, text);
  assert.ok(Math.abs(Number(m[1]) - 25) < 1, `Hopf at ${m[1]}`);
  assert.match(text, /the family [a-z]/);
  // pointing at the largest orbit's top of p gives its period and multipliers
  const o = await page.evaluate(() => {
    const f = window.jumpcalc.app.branch.cycles.families[0];
    return f.orbits.reduce((a, b) => (b.p_max_radps - b.p_min_radps > a.p_max_radps - a.p_min_radps ? b : a));
  });
  const at = await screenOf(page, "branch-plot", o.control_deg, o.p_max_radps);
  await page.mouse.move(at.x, at.y);
  await page.waitForFunction(() => /Limit cycle from the Hopf point/.test(document.getElementById("branch-readout").textContent));
  const readout = await page.textContent("#branch-readout");
  assert.match(readout, new RegExp(`period ${o.period_s.toFixed(3)} s`), readout);
  assert.match(readout, /Floquet multipliers: [-\d.]+/, readout);
  await screenshot(page, "limit-cycles");
  await page.mouse.move(5, 5);
  // the exports: a CSV row per orbit, and the JSON carries the families
  const n = await page.evaluate(() => window.jumpcalc.app.branch.cycles.families.reduce((k, f) => k + f.orbits.length, 0));
  const cyc = await exportOf(page, "branch-exports", "limit cycles CSV");
  assert.match(cyc.name, /cycles\.csv$/);
  const lines = cyc.text.trim().split("\n");
  assert.match(lines[0], /^family,curve,hopf_da_deg,criticality,orbit,da_deg,period_s,p_min_radps/);
  assert.equal(lines.length, n + 1);
  const js = JSON.parse((await exportOf(page, "branch-exports", "JSON")).text);
  assert.equal(js.cycles.families.length >= 1, true);

  await newSweep(page, () => page.uncheck("#sw-cycles"));
  for (const id of PLOTS) assert.doesNotMatch(await svgOf(page, id), /limit cycle/, `${id} after`);
  assert.equal(await page.isVisible("#branch-cycles"), false);
  assertClean(problems);
  await page.close();
});
