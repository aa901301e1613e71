// Headless-Chromium tests of the analysis views: workers, hover readout,
// live elevator, exports, prediction versus simulation, maps, sensitivity,
// comparison, cancel, CSV import, and a sample of the malformed corpus.
// Screenshots go to tests/browser/screenshots/.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, mkdir, writeFile } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { ROOT, WWW, serve, launch, settle, SETTLE_MS, openReady, waitForValue, screenshot, plotSvgText, sameOrigin, assertClean } from "./harness.mjs";

let server;
let browser;
let origin;
let allowed;

before(async () => {
  server = await serve();
  browser = await launch();
  await settle(browser.context); // the first test times a page load
  origin = server.url.replace(/\/$/, "");
  allowed = sameOrigin(origin);
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});



function fresh() {
  return openReady(browser.context, server.url, allowed);
}

const stateOf = (page, id) => page.getAttribute(`#${id}`, "data-state");
const waitState = (page, id, state, timeout = 60000) =>
  page.waitForFunction(([i, s]) => document.getElementById(i).dataset.state === s, [id, state], { timeout });

/** Click an export button (by its text) in a panel's export bar; resolves to { name, bytes }. */
async function exportOf(page, barId, label) {
  const [dl] = await Promise.all([
    page.waitForEvent("download"),
    page.locator(`#${barId} button`, { hasText: new RegExp(`^${label}$`) }).click(),
  ]);
  const file = await dl.path();
  return { name: dl.suggestedFilename(), bytes: await readFile(file) };
}

/** Log the first diagram's time after navigation with the start-up marks, and write them to target/bench/`file`. */
async function recordFirstDiagram(page, label, file) {
  await waitForValue(page, "document.body.dataset.firstPaintedMs");
  const t = await page.evaluate(() => ({
    first: Number(document.body.dataset.firstDiagramMs),
    painted: Number(document.body.dataset.firstPaintedMs),
    dcl: Math.round(performance.getEntriesByType("navigation")[0].domContentLoadedEventEnd),
    marks: performance.getEntriesByType("mark").map((m) => `${m.name.replace("jumpcalc:", "")} ${Math.round(m.startTime)}`),
  }));
  assert.ok(t.first > 0, "the first diagram's time is recorded");
  assert.ok(t.painted >= t.first, "its frame is painted after it is in the page");
  console.log(`${label}: first branch diagram on screen ${t.first} ms after navigation start, painted ${t.painted} ms (fresh profile, browser settled ${SETTLE_MS} ms; DOMContentLoaded ${t.dcl} ms; ${t.marks.join(", ")})`);
  await mkdir(path.join(ROOT, "target", "bench"), { recursive: true });
  await writeFile(path.join(ROOT, "target", "bench", file), JSON.stringify({ first_diagram_ms: t.first, first_painted_ms: t.painted, settle_ms: SETTLE_MS, marks: t.marks }) + "\n");
}

/** index.html's inline early start began the compile, the live worker and its default diagram before app.js ran, and the page took them over. */
async function assertTookOverEarlyStart(page) {
  assert.equal(
    await page.evaluate(() => window.jumpcalcBoot.module instanceof Promise && window.jumpcalcBoot.worker === null && !window.jumpcalcBoot.workerFailed),
    true,
    "the page took over the early start's compile and worker",
  );
  // ... and the worker had started the default diagram before the page asked for it
  assert.equal(await page.evaluate(() => window.jumpcalc.app.live.aheadResults), 1, "the first diagram is the one the early start asked for");
}

test("computation runs in workers; the first diagram's time after load is recorded", async () => {
  const { page, problems } = await fresh();
  assert.equal(await page.evaluate(() => window.jumpcalc.workers()), true, "both lanes use a Web Worker");
  await assertTookOverEarlyStart(page);
  await recordFirstDiagram(page, "served page", "page-load.json");
  assertClean(problems);
  await page.close();
});

test("the offline single file's first diagram time in a fresh browser is recorded", async () => {
  // Its own browser: Chromium shares compiled wasm between pages of one
  // process, so a page opened after others would start warm.
  const own = await launch();
  try {
    await settle(own.context);
    const url = pathToFileURL(path.join(WWW, "dist", "jumpcalc.html")).href;
    const { page, problems } = await openReady(own.context, url, (u) => u === url || u.startsWith("data:") || u.startsWith("blob:"));
    await assertTookOverEarlyStart(page);
    await recordFirstDiagram(page, "offline file", "page-load-offline.json");
    assertClean(problems);
  } finally {
    await own.close();
  }
});

test("hover shows a PSS with its eigenvalues; the elevator slider redraws live; exports download", async () => {
  const { page, problems } = await fresh();
  // Point at the middle of the basic curve.
  await page.locator("#branch-plot svg").scrollIntoViewIfNeeded();
  const at = await page.evaluate(() => {
    const b = window.jumpcalc.app.branch;
    const basic = b.report.curves.find((c) => c.basic);
    const p = basic.points[Math.floor(basic.points.length / 2)];
    const view = b.views[0];
    const { px, py } = view.toPixels(p.control_deg, p.p_radps);
    const r = view.picture.getBoundingClientRect();
    return { x: r.left + (px * r.width) / view.frame.width, y: r.top + (py * r.height) / view.frame.height };
  });
  await page.mouse.move(at.x, at.y);
  await page.waitForFunction(() => !document.getElementById("branch-readout").hidden);
  const readout = await page.textContent("#branch-readout");
  assert.match(readout, /Curve 1 \(basic\) at \u03b4a = /, readout);
  assert.match(readout, /Eigenvalues \(1\/s\): /, readout);
  assert.match(readout, /stable/, readout);

  // Drag the elevator slider to the 1-g case: the last value is drawn (no jump there).
  await page.evaluate(() => {
    const s = document.getElementById("sw-de-slider");
    for (const v of [3, 2, 1, 0, -1, -2, -2.8]) {
      s.value = String(v);
      s.dispatchEvent(new Event("input", { bubbles: true }));
    }
  });
  await page.waitForFunction(() => /\u03b4e = -2\.8 deg/.test(document.querySelector("#branch-plot svg")?.getAttribute("aria-label") ?? ""));
  await waitState(page, "branch-status", "ok");
  assert.equal(await page.inputValue("#sw-de"), "-2.8");
  assert.match(await page.textContent("#branch-critical"), /No jump/);

  const curves = await exportOf(page, "branch-exports", "curves CSV");
  assert.match(curves.name, /\.csv$/);
  const lines = curves.bytes.toString("utf8").trim().split("\n");
  assert.equal(lines[0], "curve,basic,da_deg,p_radps,q_radps,r_radps,alpha_deg,beta_deg,stability,max_real_part_per_s,residual");
  assert.ok(lines.length > 100, `${lines.length} lines`);
  const svg = await exportOf(page, "branch-exports", "p SVG");
  assert.ok(svg.bytes.toString("utf8").startsWith("<svg"));
  const png = await exportOf(page, "branch-exports", "p PNG");
  assert.deepEqual([...png.bytes.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], "PNG signature");
  const crit = await exportOf(page, "branch-exports", "critical inputs CSV");
  assert.match(crit.bytes.toString("utf8"), /^what,da_deg,curve/);

  // An elevator sweep at a fixed aileron: the aileron input appears and is used.
  assert.equal(await page.isVisible("#sw-da"), false);
  await page.selectOption("#sw-swept", "elevator");
  assert.equal(await page.isVisible("#sw-da"), true);
  await page.fill("#sw-from", "-12");
  await page.fill("#sw-to", "6");
  await page.fill("#sw-da", "10");
  await page.click("#sw-run");
  await page.waitForFunction(() => /\u03b4a = 10 deg/.test(document.querySelector("#branch-plot svg")?.getAttribute("aria-label") ?? ""));
  await waitState(page, "branch-status", "ok");
  assert.ok((await plotSvgText(page, "branch-plot")).includes("elevator deflection"));
  assertClean(problems);
  await page.close();
});

test("the Fig. 7 scenario: schedule, prediction versus simulation, trajectory on the diagram", async () => {
  const { page, problems } = await fresh();
  await page.check("#sim-verify");
  await page.click("#sim-fig7");
  await page.waitForFunction(() => !document.getElementById("history-verify").hidden, null, { timeout: 60000 });
  assert.equal(await page.inputValue("#sim-schedule"), "0:da=18;5:da=24");
  const v = await page.textContent("#history-verify");
  assert.match(v, /the basic solution ends at \u03b4a = (1[8-9]|2[0-2])\.\d\d deg: a jump/, v);
  assert.match(v, /Jump time(1[0-3])\.\d\d s/, v);
  const branch = await plotSvgText(page, "branch-plot");
  assert.ok(branch.includes("simulated trajectory"), "trajectory overlaid");
  const csv = await exportOf(page, "history-exports", "CSV");
  assert.match(csv.bytes.toString("utf8"), /^t_s,p_radps,q_radps,r_radps,alpha_deg,beta_deg,phi_deg,theta_deg,da_deg,de_deg,dr_deg,nz_g\n/);
  await page.locator("#history-more summary").click();
  await screenshot(page, "history-fig7");
  // A schedule that goes back in time is refused with its position.
  await page.fill("#sim-schedule", "5:da=10;2:da=5");
  await page.click("#sim-run");
  await waitState(page, "history-status", "error");
  assert.match(await page.textContent("#history-status"), /Simulation failed: \w+/);
  assertClean(problems);
  await page.close();
});

test("da-de map with boundary, sensitivity ranking, comparison; cancel keeps the page working", async () => {
  const { page, problems } = await fresh();
  for (const [id, v] of [["map-c1-from", 0], ["map-c1-to", 30], ["map-c1-step", 2], ["map-c2-from", -12], ["map-c2-to", 6], ["map-c2-step", 2]]) {
    await page.fill(`#${id}`, String(v));
  }
  await page.click("#map-run");
  await waitState(page, "map-status", "ok", 120000);
  assert.equal(await page.evaluate(() => document.body.dataset.map), String(16 * 10));
  const map = await plotSvgText(page, "map-plot");
  assert.ok(map.includes("fold: the basic solution ends (jump)"), "fold boundary drawn");
  assert.ok(map.includes("basic solution, the only stable PSS"), "grid legend");
  await page.locator("#map-plot svg").scrollIntoViewIfNeeded();
  const box = await page.locator("#map-plot svg").boundingBox();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.5);
  await page.waitForFunction(() => !document.getElementById("map-readout").hidden);
  assert.match(await page.textContent("#map-readout"), /the critical aileron is/);
  await page.locator("#map-panel").screenshot({ path: path.join(ROOT, "tests/browser/screenshots/map-da-de.png") });
  const grid = await exportOf(page, "map-exports", "grid CSV");
  assert.equal(grid.bytes.toString("utf8").split("\n")[0], "da_deg,de_deg,basic_exists,pss_count,stable_count");

  await page.click("#sens-run");
  await waitState(page, "sens-status", "ok", 120000);
  assert.ok(Number(await page.evaluate(() => document.body.dataset.sensitivity)) >= 10);
  assert.match(await page.textContent("#sens-status"), /Critical da = (1[8-9]|2[0-2])\.\d+ deg/);
  assert.ok((await page.$$("#sens-table tbody tr")).length >= 10);
  await page.locator("#sens-panel").screenshot({ path: path.join(ROOT, "tests/browser/screenshots/sensitivity.png") });

  await page.click("#cmp-run");
  await waitState(page, "cmp-status", "ok", 120000);
  const rows = await page.$$eval("#cmp-table tbody tr", (trs) => trs.map((t) => t.textContent));
  assert.ok(rows.some((r) => /^jump/.test(r)), rows.join("\n"));
  await page.locator("#compare-panel").screenshot({ path: path.join(ROOT, "tests/browser/screenshots/compare.png") });

  // A fine map, cancelled while it runs: the page stays usable and the next job works.
  await page.fill("#map-c1-step", "0.25");
  await page.fill("#map-c2-step", "0.25");
  await page.click("#map-run");
  await page.waitForFunction(() => /Computing the map/.test(document.getElementById("map-status").textContent));
  await page.click("#map-cancel");
  await page.waitForFunction(() => /cancelled/.test(document.getElementById("map-status").textContent));
  await page.click("#sim-run");
  await waitState(page, "history-status", "ok");

  // A wasm trap in a worker (there is none to trigger; it is simulated) restarts
  // that worker with the same aircraft instead of leaving a broken instance.
  const trap = await page.evaluate(async () => {
    const lane = window.jumpcalc.app.batch;
    await lane.ready;
    const p = lane.post({ type: "run", method: "findAll", args: { de_deg: 4 } });
    lane.onMessage({ id: lane.nextId - 1, type: "error", name: "RuntimeError", message: "unreachable (simulated)" });
    const err = await p.catch((e) => e);
    const after = await lane.run("findAll", { de_deg: 4, da_deg: 18 });
    return { name: err.name, message: err.message, count: after.count, worker: lane.usesWorker };
  });
  assert.equal(trap.name, "InternalError", trap.message);
  assert.match(trap.message, /restarted/);
  assert.ok(trap.count >= 1 && trap.worker, JSON.stringify(trap));
  assertClean(problems);
  await page.close();
});

test("CSV import through the form; malformed files from the corpus are refused and keep the aircraft", async () => {
  const { page, problems } = await fresh();
  const meta = JSON.parse(await readFile(path.join(ROOT, "tests/fixtures/aircraft/paper-fighter.meta.json"), "utf8"));
  const csv = await readFile(path.join(ROOT, "data/paper_fighter/coefficients.csv"));
  await page.setInputFiles("#file", { name: "table.csv", mimeType: "text/csv", buffer: csv });
  await page.waitForFunction(() => !document.getElementById("csv-form").hidden);
  // Import with a field missing: a clear error, nothing changes.
  await page.click("#csv-import");
  await waitState(page, "status", "error");
  assert.match(await page.textContent("#status"), /MissingField.*S_ft2/);
  await page.fill("#csv-name", "CSV imported fighter");
  for (const f of ["S_ft2", "b_ft", "cbar_ft", "weight_lb", "Ix_slugft2", "Iy_slugft2", "Iz_slugft2", "V_fps", "qbar_psf"]) {
    await page.fill(`#csv-${f}`, String(meta[f]));
  }
  await page.selectOption("#csv-angle_unit", meta.angle_unit);
  await page.click("#csv-import");
  await page.waitForFunction(() => document.getElementById("ac-name").textContent === "CSV imported fighter");
  assert.equal(await stateOf(page, "status"), "ok");
  await waitState(page, "branch-status", "ok");
  assert.match(await page.textContent("#branch-critical"), /Jump at \u03b4a = (1[8-9]|2[0-2])\.\d+ deg/);

  const dir = path.join(ROOT, "tests/fixtures/malformed");
  const expected = (await readFile(path.join(dir, "EXPECTED.tsv"), "utf8"))
    .split("\n")
    .filter((l) => l.trim() && !l.startsWith("#"))
    .map((l) => l.split("\t"));
  const sample = expected.filter((_, i) => i % 9 === 0).filter(([f]) => f.endsWith(".json"));
  assert.ok(sample.length >= 6, `${sample.length} files`);
  for (const [file, kind] of sample) {
    await page.setInputFiles("#file", { name: file, mimeType: "application/json", buffer: await readFile(path.join(dir, file)) });
    await page.waitForFunction((f) => document.getElementById("status").textContent.includes(f), file);
    const s = await page.evaluate(() => ({ state: document.getElementById("status").dataset.state, name: document.querySelector("#status .err-name")?.textContent, text: document.getElementById("status").textContent, ac: document.getElementById("ac-name").textContent }));
    assert.equal(s.state, "error", `${file}: ${s.text}`);
    assert.equal(s.name, kind, `${file}: ${s.text}`);
    assert.match(s.text, /Still using the previous aircraft: CSV imported fighter/);
    assert.equal(s.ac, "CSV imported fighter");
  }
  assertClean(problems);
  await page.close();
});
