// Headless-Chromium tests of issue 25, the page for first-time users: the
// marker on every plot, no foreign trajectory, unique export names, the
// case's prediction, out-of-range input, the first screen at 1400x900, a
// 390x844 phone and an 800x600 embed (screenshots in tests/browser/screenshots/),
// CSV import without traps, every *aircraft*.json of the repository, the
// help, dark and print styles.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, mkdir } from "node:fs/promises";
import { execFileSync } from "node:child_process";
import path from "node:path";
import { ROOT, SCREENSHOTS, waitForValue, sameOrigin, assertClean, startServed, stopServed } from "./harness.mjs";

let server;
let browser;
let allowed;

before(async () => ({ server, browser, allowed } = await startServed()));
after(() => stopServed({ server, browser }));

/** A page of `url` at a viewport of w x h, recording problems like harness.openPage; started, with diagram and time history drawn. */
async function openAt(url, w = 1400, h = 900, { colorScheme } = {}) {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: w, height: h });
  if (colorScheme) await page.emulateMedia({ colorScheme });
  const problems = { console: [], pageErrors: [], foreign: [], csp: [], failed: [] };
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") problems.console.push(`${m.type()}: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.pageErrors.push(String(e)));
  page.on("request", (r) => {
    if (!allowed(r.url())) problems.foreign.push(r.url());
  });
  page.on("requestfailed", (r) => problems.failed.push(`${r.url()}: ${r.failure() && r.failure().errorText}`));
  await page.goto(url);
  // generous: 2 cores shared with other work (a loaded machine took over 20 s)
  assert.equal(await waitForValue(page, "document.body && document.body.dataset.ready", 90000), "1");
  await waitForValue(page, "document.body.dataset.sweep && document.body.dataset.sim", 60000);
  return { page, problems };
}

async function shot(page, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.screenshot({ path: path.join(SCREENSHOTS, `${name}.png`) }); // the first screen only
}

const waitState = (page, id, state, timeout = 60000) =>
  page.waitForFunction(([i, s]) => document.getElementById(i).dataset.state === s, [id, state], { timeout });

/** Set a number input as a user types it (input event). */
async function typeValue(page, id, value) {
  await page.fill(`#${id}`, String(value));
}

/** Wait for a new branch diagram (the live lane) after `action`. */
async function newSweep(page, action) {
  const before = await page.evaluate(() => window.jumpcalc.app.branch.report);
  await page.evaluate(() => (window.__lastReport = window.jumpcalc.app.branch.report));
  await action();
  await page.waitForFunction(() => window.jumpcalc.app.branch.report !== window.__lastReport && document.getElementById("branch-status").dataset.state === "ok", null, { timeout: 60000 });
  return before;
}

/**
 * Where a data point of the view showing `panelId` is on the screen,
 * from its frame and the picture's box (independent of the page's marker code).
 */
function screenOf(page, panelId, x, y) {
  return page.evaluate(
    ([id, x, y]) => {
      const app = window.jumpcalc.app;
      const view = [...app.branch.views].find((v) => v.container.id === id);
      const f = view.frame;
      const r = view.picture.getBoundingClientRect();
      const px = f.left + ((x - f.x_min) / (f.x_max - f.x_min)) * (f.right - f.left);
      const py = f.bottom - ((y - f.y_min) / (f.y_max - f.y_min)) * (f.bottom - f.top);
      return { x: r.left + (px * r.width) / f.width, y: r.top + (py * r.height) / f.height };
    },
    [panelId, x, y],
  );
}

/** The centre of the marker of a plot on the screen, or null when hidden. */
function markerOf(page, panelId) {
  return page.evaluate((id) => {
    const m = document.querySelector(`#${id} svg circle.marker`);
    if (!m || m.getAttribute("visibility") !== "visible") return null;
    const r = m.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2, dx: Number(m.dataset.x), dy: Number(m.dataset.y) };
  }, panelId);
}

/** The basic curve's point nearest to aileron `da`. */
function basicPointAt(page, da) {
  return page.evaluate((da) => {
    const c = window.jumpcalc.app.branch.report.curves.find((k) => k.number === 1);
    return c.points.reduce((a, b) => (Math.abs(b.control_deg - da) < Math.abs(a.control_deg - da) ? b : a));
  }, da);
}

const PLOTS = [
  ["branch-plot", "p_radps"],
  ["branch-plot-alpha", "alpha_deg"],
  ["branch-plot-beta", "beta_deg"],
];

async function assertMarkersAt(page, pt, what) {
  for (const [id, key] of PLOTS) {
    const want = await screenOf(page, id, pt.control_deg, pt[key]);
    const got = await markerOf(page, id);
    assert.ok(got, `${what}: marker shown on ${id}`);
    const d = Math.hypot(got.x - want.x, got.y - want.y);
    assert.ok(d <= 2, `${what}: marker on ${id} is ${d.toFixed(1)} px from the point (${JSON.stringify(got)} vs ${JSON.stringify(want)})`);
  }
}

test("the hover and pinned markers sit on the point on every plot (within 2 px)", async () => {
  const { page, problems } = await openAt(server.url);
  const at10 = await basicPointAt(page, 10);
  assert.ok(Math.abs(at10.control_deg - 10) < 0.6, `a basic point near 10 deg: ${at10.control_deg}`);
  const pos = await screenOf(page, "branch-plot", at10.control_deg, at10.p_radps);
  await page.mouse.move(pos.x, pos.y);
  await page.waitForFunction(() => !document.getElementById("branch-readout").hidden);
  assert.match(await page.textContent("#branch-readout"), new RegExp(`Curve 1 \\(basic\\) at \u03b4a = ${at10.control_deg.toFixed(2)} deg`));
  await assertMarkersAt(page, at10, "hover at 10 deg");
  // the readout is on screen while pointing (it was some 300 px below the plot)
  const ro = await page.evaluate(() => document.getElementById("branch-readout").getBoundingClientRect().toJSON());
  assert.ok(ro.top >= 0 && ro.bottom <= 900, `readout on screen: ${JSON.stringify(ro)}`);

  // (the issue's pinned point was at 25 deg; the basic curve ends near 20, so one before its end)
  const at25 = await basicPointAt(page, 19);
  const pos25 = await screenOf(page, "branch-plot", at25.control_deg, at25.p_radps);
  await page.mouse.click(pos25.x, pos25.y);
  await page.mouse.move(5, 5); // leave the plot: the pinned point stays
  await assertMarkersAt(page, at25, `pinned at ${at25.control_deg} deg`);
  assert.match(await page.textContent("#branch-readout"), /kept/);
  assertClean(problems);
  await page.close();
});

test("pointing at a curve and leaving it moves no plot, and the export bars sit right under the plots", async () => {
  const { page, problems } = await openAt(server.url);
  const tops = () =>
    page.evaluate(() => ["branch-plot-alpha", "branch-plot-beta", "branch-exports"].map((id) => document.getElementById(id).getBoundingClientRect().top));
  const before = await tops();
  const at10 = await basicPointAt(page, 10);
  const pos = await screenOf(page, "branch-plot", at10.control_deg, at10.p_radps);
  await page.mouse.move(pos.x, pos.y);
  await page.waitForFunction(() => !document.getElementById("branch-readout").hidden);
  assert.deepEqual(await tops(), before, "showing the readout moved a plot");
  await page.mouse.move(5, 5);
  await page.waitForFunction(() => document.getElementById("branch-readout").hidden);
  assert.deepEqual(await tops(), before, "hiding the readout moved a plot");
  // each export bar follows its last plot, before any status, list or verdict whose text changes
  const order = await page.evaluate(() =>
    ["branch-plot-beta:branch-exports", "history-plot-4:history-exports", "map-plot:map-exports", "sens-plot:sens-exports", "cmp-plot:cmp-exports"].map((pair) => {
      const [plot, bar] = pair.split(":");
      const last = document.getElementById(plot);
      const next = (last.closest("details") || last.closest(".plot-row") || last).nextElementSibling;
      return `${pair} ${next && next.id}`;
    }),
  );
  for (const o of order) assert.equal(o.split(" ")[1], o.split(":")[1].split(" ")[0], o);
  assertClean(problems);
  await page.close();
});

test("the time history's trajectory is drawn only on a diagram of its own settings, never in an embed", async () => {
  const { page, problems } = await openAt(server.url);
  // default: the run (de = 4, aileron step) belongs on the default diagram (de = 4, aileron swept)
  await page.waitForFunction(() => document.body.dataset.trajectoryShown === "1");
  assert.match(await page.evaluate(() => window.jumpcalc.svgOf("branch-plot")), /simulated trajectory \(\u03b4e = 4 deg/);
  await newSweep(page, () => typeValue(page, "sw-de", -2));
  assert.equal(await page.evaluate(() => document.body.dataset.trajectoryShown), "0");
  for (const [id] of PLOTS) {
    const svg = await page.evaluate((i) => window.jumpcalc.svgOf(i), id);
    assert.doesNotMatch(svg, /simulated trajectory/, `${id}: no foreign trajectory`);
  }
  assert.equal(await page.isVisible("#branch-trajectory-note"), true);
  assert.match(await page.textContent("#branch-trajectory-note"), /\u03b4e differs/);
  // the export has no foreign trajectory either (it is the SVG text above)
  await newSweep(page, () => typeValue(page, "sw-de", 4));
  assert.equal(await page.evaluate(() => document.body.dataset.trajectoryShown), "1");

  // an embed of the branch panel never shows it
  // the URL follows the state (debounced); back at the default state the link is empty
  await page.waitForFunction(() => typeof document.body.dataset.permalink === "string" && !document.body.dataset.permalink.includes("de=-2"));
  const q = await page.evaluate(() => document.body.dataset.permalink);
  const embed = await openAt(`${server.url}#${q ? `${q}&` : ""}embed=1`, 800, 600);
  await embed.page.waitForFunction(() => document.body.dataset.trajectoryShown !== undefined);
  assert.equal(await embed.page.evaluate(() => document.body.dataset.trajectoryShown), "0");
  assert.doesNotMatch(await embed.page.evaluate(() => window.jumpcalc.svgOf("branch-plot")), /simulated trajectory/);
  assertClean(problems);
  assertClean(embed.problems);
  await embed.page.close();
  await page.close();
});

/** Click every export button of a bar; resolves to the suggested file names. */
async function exportNames(page, barId) {
  const names = [];
  const buttons = await page.locator(`#${barId} button:visible`).all();
  for (const b of buttons) {
    // The history panel's first PNG often gives no download (open bug). The page does its
    // part: the PNG blob is made and download() called about 35 ms after the click. But
    // Chromium starts no download when it comes right after the previous one: with 1 s
    // between clicks a scratch loop saw no miss in 4 rounds, against 4 in 8 without the gap.
    // A data: URL for the image and moving the export bars did not change it. One retry,
    // reported, so the names are still checked and the bug shows in the log.
    let dl = await Promise.all([page.waitForEvent("download", { timeout: 10000 }), b.click()]).then(([d]) => d, () => null);
    if (!dl) {
      console.log(`# ${barId} "${await b.textContent()}": no download on the first click; retried`);
      [dl] = await Promise.all([page.waitForEvent("download"), b.click()]);
    }
    names.push(dl.suggestedFilename());
  }
  return names;
}

test("export names say aircraft, plot and setting, and are unique", async () => {
  const { page, problems } = await openAt(server.url);
  assert.equal(await page.isVisible("#branch-export-cycles"), false, "no limit-cycles CSV without cycles");
  const branch = await exportNames(page, "branch-exports");
  const history = await exportNames(page, "history-exports");
  await newSweep(page, () => typeValue(page, "sw-de", 2));
  const branch2 = await exportNames(page, "branch-exports");
  const all = [...branch, ...history, ...branch2];
  assert.equal(new Set(all).size, all.length, `unique: ${all.join(" ")}`);
  for (const n of all) assert.match(n, /^young-schy-johnson-1978-fighter/, n); // the aircraft
  assert.ok(branch.includes("young-schy-johnson-1978-fighter-reconstr_branch_p_da0-30_de4.svg"), branch.join(" "));
  assert.ok(branch.some((n) => /_branch_alpha_da0-30_de4\.png$/.test(n)), branch.join(" "));
  assert.ok(branch.some((n) => /_branch_da0-30_de4_curves\.csv$/.test(n)), branch.join(" "));
  assert.ok(branch2.some((n) => /_branch_p_da0-30_de2\.svg$/.test(n)), branch2.join(" "));
  assert.ok(history.some((n) => /_history_p_de4_1-da-25_t20\.svg$/.test(n)), history.join(" "));
  assertClean(problems);
  await page.close();
});

test("a paper case shows its own prediction, is marked active, scrolls to its diagram and names the paper's curves", async () => {
  const { page, problems } = await openAt(server.url);
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  const id = await page.evaluate(() => window.jumpcalc.api.paperCaseList()[0].id);
  await page.click(`#case-${id}`);
  await page.waitForFunction(() => document.body.dataset.case !== undefined, null, { timeout: 120000 });
  await page.waitForFunction(() => !document.getElementById("history-verify").hidden && document.getElementById("branch-status").dataset.state === "ok", null, { timeout: 60000 });
  await page.waitForFunction(() => !/compute the aileron branch diagram/.test(document.getElementById("history-verify").textContent), null, { timeout: 10000 });
  assert.match(await page.textContent("#history-verify"), /PSS prediction.*(the basic solution ends at \u03b4a = [\d.]+ deg|no jump of the basic solution)/);
  assert.equal(await page.getAttribute(`#case-${id}`, "aria-pressed"), "true");
  const top = await page.evaluate(() => document.getElementById("branch-plot").getBoundingClientRect().toJSON());
  assert.ok(top.top >= 0 && top.top < 900, `the case's diagram is in view: ${JSON.stringify(top)}`);

  // the case at the default diagram's elevator names the paper's curve 4 (the jump's destination)
  const neg = await page.evaluate(() => window.jumpcalc.api.paperCaseList().find((c) => c.de_deg === 4).id);
  await page.evaluate(() => delete document.body.dataset.case);
  await page.click(`#case-${neg}`);
  await page.waitForFunction(() => document.body.dataset.case !== undefined, null, { timeout: 120000 });
  await page.waitForFunction(() => window.jumpcalc.app.branch.paperCurves !== null, null, { timeout: 30000 });
  const map = await page.evaluate(() => window.jumpcalc.app.branch.paperCurves.map);
  const here = Object.keys(map).find((k) => map[k] === 4);
  assert.ok(here, `the paper's curve 4 found among this diagram's curves: ${JSON.stringify(map)}`);
  assert.equal(await page.getAttribute(`#case-${neg}`, "aria-pressed"), "true");
  assert.equal(await page.getAttribute(`#case-${id}`, "aria-pressed"), "false");
  if (here !== "4") {
    assert.match(await page.textContent("#cases-result"), new RegExp(`curve ${here} here is the paper's curve 4`));
    const labels = await page.evaluate(() => [...document.querySelectorAll("#branch-plot svg text")].map((t) => t.textContent));
    assert.ok(labels.includes(`${here} (paper's 4)`), labels.join(" | "));
  }
  assertClean(problems);
  await page.close();
});

test("an out-of-range elevator is refused with a message; the slider's range is the box's", async () => {
  const { page, problems } = await openAt(server.url);
  assert.deepEqual(
    await page.evaluate(() => [document.getElementById("sw-de-slider").min, document.getElementById("sw-de-slider").max]),
    await page.evaluate(() => [document.getElementById("sw-de").min, document.getElementById("sw-de").max]),
  );
  await typeValue(page, "sw-de", 40);
  await waitState(page, "branch-status", "error");
  const text = await page.textContent("#branch-status");
  assert.match(text, /OutOfRange.*Elevator.*40 is outside -30 to 30/, text);
  assert.equal(await page.getAttribute("#sw-de", "aria-invalid"), "true");
  assert.equal(await page.evaluate(() => window.jumpcalc.app.branch.args.de_deg), 4, "the diagram keeps its last accepted settings");
  await newSweep(page, () => typeValue(page, "sw-de", 3));
  assert.equal(await page.getAttribute("#sw-de", "aria-invalid"), "false");
  assertClean(problems);
  await page.close();
});

/** The layout facts of a page: document and viewport width, the branch plot's box, the smallest plot text on screen (px). */
function layout(page) {
  return page.evaluate(() => {
    const plot = document.querySelector("#branch-plot svg").getBoundingClientRect();
    const form = document.getElementById("sweep-form").getBoundingClientRect();
    let minText = Infinity;
    for (const svg of document.querySelectorAll("#branch-plot svg")) {
      const scale = svg.getBoundingClientRect().width / Number(svg.getAttribute("width"));
      for (const t of svg.querySelectorAll("text")) minText = Math.min(minText, Number(t.getAttribute("font-size") || 12) * scale);
    }
    return {
      docWidth: document.documentElement.scrollWidth,
      viewWidth: window.innerWidth,
      viewHeight: window.innerHeight,
      plot: plot.toJSON(),
      form: form.toJSON(),
      minText,
    };
  });
}

test("1400x900: the branch diagram and its controls are on the first screen, the aircraft details a compact summary", async () => {
  const { page, problems } = await openAt(server.url, 1400, 900);
  const l = await layout(page);
  assert.equal(l.docWidth, l.viewWidth, "nothing wider than the screen");
  assert.ok(l.plot.top >= 0 && l.plot.bottom <= 900, `diagram on the first screen: ${JSON.stringify(l.plot)}`);
  assert.ok(l.form.top >= 0 && l.form.bottom <= 900, `its controls too: ${JSON.stringify(l.form)}`);
  assert.equal(await page.evaluate(() => document.getElementById("aircraft-summary").open), false, "aircraft details folded");
  await page.click("#aircraft-summary > summary");
  assert.equal(await page.isVisible("#ac-source"), true, "and they expand");
  await page.click("#aircraft-summary > summary");
  await shot(page, "page-1400x900");
  assertClean(problems);
  await page.close();
});

test("390x844 phone: no wider than the screen, readable plot text, the diagram on the first screen", async () => {
  const { page, problems } = await openAt(server.url, 390, 844);
  const l = await layout(page);
  assert.equal(l.docWidth, 390, "document width equals the viewport's");
  assert.ok(l.minText >= 9, `plot text at least 9 px on screen, found ${l.minText.toFixed(1)}`);
  assert.ok(l.plot.top >= 0 && l.plot.bottom <= 844, `diagram on the first screen: ${JSON.stringify(l.plot)}`);
  assert.ok(l.plot.right <= 390, "not cut off");
  await shot(page, "page-390x844");
  assertClean(problems);
  await page.close();
});

test("800x600 iframe embed of the branch panel: plot first, settings folded, nothing cut off", async () => {
  const { page, problems } = await openAt(server.url);
  const hash = `#${await page.evaluate(() => window.jumpcalc.app.workspace.urlState())}`;
  await page.close();
  const host = await browser.context.newPage();
  await host.setViewportSize({ width: 840, height: 640 });
  const src = `${server.url}${hash}&embed=1`;
  await host.setContent(`<!doctype html><body style="margin:20px"><iframe src="${src}" width="800" height="600" style="border:0"></iframe></body>`);
  const frame = await (await host.waitForSelector("iframe")).contentFrame();
  await frame.waitForFunction(() => document.body && document.body.dataset.sweep, null, { timeout: 60000 });
  const l = await frame.evaluate(() => {
    const plot = document.querySelector("#branch-plot svg").getBoundingClientRect();
    return { docWidth: document.documentElement.scrollWidth, w: innerWidth, h: innerHeight, plot: plot.toJSON() };
  });
  assert.equal(l.w, 800);
  assert.equal(l.docWidth, 800, "document width equals the iframe's");
  assert.ok(l.plot.top >= 0 && l.plot.bottom <= 600 && l.plot.right <= 800, `the whole diagram in the iframe: ${JSON.stringify(l.plot)}`);
  assert.equal(await frame.isVisible("#sw-de"), false, "settings folded");
  assert.equal(await frame.isVisible("#sw-settings-toggle"), true);
  await host.screenshot({ path: path.join(SCREENSHOTS, "embed-800x600.png") });
  await frame.click("#sw-settings-toggle");
  assert.equal(await frame.isVisible("#sw-de"), true, "and they open");
  assertClean(problems);
  await host.close();
});

test("CSV import without traps: checked on choice, the sample loads, a missing Cm warns, the form takes the new name", async () => {
  const { page, problems } = await openAt(server.url);
  assert.doesNotMatch(await page.textContent("#csv-form .hint"), /alpha_rad/, "the hint says what the loader accepts");
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#sample-csv")]);
  const sample = await readFile(await dl.path());
  assert.match(dl.suggestedFilename(), /\.csv$/);

  // a table the loader refuses is refused at once, before the form
  const rad = Buffer.from(sample.toString().replace("alpha_deg,", "alpha_rad,"));
  await page.setInputFiles("#file", { name: "radians.csv", mimeType: "text/csv", buffer: rad });
  await waitState(page, "status", "error");
  assert.match(await page.textContent("#status"), /radians\.csv cannot be imported.*alpha_deg/s);
  assert.equal(await page.isVisible("#csv-form"), false);

  // the sample: checked fine, then imported with the values of its comment lines
  await page.setInputFiles("#file", { name: dl.suggestedFilename(), mimeType: "text/csv", buffer: sample });
  await page.waitForFunction(() => !document.getElementById("csv-form").hidden);
  assert.equal(await page.getAttribute("#csv-check", "data-state"), "ok");
  const values = { S_ft2: 530, b_ft: 38.67, cbar_ft: 16.04, weight_lb: 38894, Ix_slugft2: 24960, Iy_slugft2: 122186, Iz_slugft2: 139800, V_fps: 870, qbar_psf: 175 };
  for (const [k, v] of Object.entries(values)) assert.match(sample.toString(), new RegExp(`${String(v).replace(".", "\\.")}`), `${k} in the comments`);
  for (const [k, v] of Object.entries(values)) await page.fill(`#csv-${k}`, String(v));
  await page.click("#csv-import");
  await waitState(page, "status", "ok");
  assert.match(await page.textContent("#ac-name"), /jumpcalc-sample-paper-fighter/);
  await waitState(page, "branch-status", "ok");

  // a table without Cm: a visible warning when chosen and after the import
  const lines = sample.toString().split("\n");
  const head = lines.findIndex((l) => l.startsWith("alpha_deg"));
  const cm = lines[head].split(",").indexOf("Cm");
  const noCm = lines.map((l, i) => (i < head || !l ? l : l.split(",").filter((_, j) => j !== cm).join(","))).join("\n");
  await page.setInputFiles("#file", { name: "no-cm.csv", mimeType: "text/csv", buffer: Buffer.from(noCm) });
  await page.waitForFunction(() => document.getElementById("csv-file-name").textContent === "no-cm.csv");
  assert.equal(await page.inputValue("#csv-name"), "no-cm", "the form takes the new file's name");
  assert.equal(await page.getAttribute("#csv-check", "data-state"), "warn");
  assert.match(await page.textContent("#csv-check"), /Cm/);
  await page.click("#csv-import");
  await waitState(page, "status", "warn");
  assert.match(await page.textContent("#status"), /Loaded .*no-cm.*missing coefficients.*Cm/s);
  assertClean(problems);
  await page.close();
});

test("every file named *aircraft*.json in the repository loads (and the aircraft fixtures and presets)", async () => {
  const tracked = execFileSync("git", ["ls-files"], { cwd: ROOT, encoding: "utf8" }).split("\n");
  const named = tracked.filter((f) => /aircraft[^/]*\.json$/i.test(path.basename(f)));
  // none since data/paper_fighter/aircraft.json became paper_facts.json; the
  // files that are aircraft files load too (the CSV meta file is not one)
  const files = [
    ...named,
    ...tracked.filter((f) => /^tests\/fixtures\/aircraft\/[^/]+\.json$/.test(f) && !f.endsWith(".meta.json")),
    ...tracked.filter((f) => /^presets\/[^/]+\.json$/.test(f)),
  ];
  assert.ok(files.length >= 5, files.join(" "));
  const { page, problems } = await openAt(server.url);
  for (const f of files) {
    await page.setInputFiles("#file", { name: path.basename(f), mimeType: "application/json", buffer: await readFile(path.join(ROOT, f)) });
    await page.waitForFunction((n) => document.getElementById("status").textContent.includes(n) && document.getElementById("status").dataset.state !== "busy", path.basename(f));
    const s = await page.evaluate(() => ({ state: document.getElementById("status").dataset.state, text: document.getElementById("status").textContent }));
    assert.notEqual(s.state, "error", `${f}: ${s.text}`);
  }
  console.log(`*aircraft*.json files in the repository: ${files.length} (${files.join(", ") || "none"})`);
  assertClean(problems);
  await page.close();
});

test("orientation: help links, a dark scheme that follows the system, a clean print", async () => {
  const { page, problems } = await openAt(server.url, 1400, 900, { colorScheme: "dark" });
  for (const a of ["help-diagram", "help-equations", "help-format"]) {
    assert.equal(await page.locator(`header a[href="#${a}"]`).count(), 1, a);
  }
  assert.match(await page.textContent("#help-diagram"), /fold[\s\S]*jump[\s\S]*Hopf[\s\S]*potential attractor/);
  assert.match(await page.textContent("#help-equations"), /\(5\)/);
  const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  const [r, g, b] = bg.match(/\d+/g).map(Number);
  assert.ok(r + g + b < 150, `dark background: ${bg}`);
  await page.emulateMedia({ media: "print", colorScheme: "light" });
  const print = await page.evaluate(() => ({
    form: getComputedStyle(document.getElementById("sweep-form")).display,
    toolbar: getComputedStyle(document.querySelector(".toolbar")).display,
    plot: document.querySelector("#branch-plot svg").getBoundingClientRect().width > 0,
    critical: getComputedStyle(document.getElementById("branch-critical")).display,
  }));
  assert.deepEqual(print, { form: "none", toolbar: "none", plot: true, critical: "block" });
  await page.emulateMedia({ media: "screen" });
  assertClean(problems);
  await page.close();
});

test("readable plots: legend off the data, a dozen curve colours, A and B told apart with B's stability, the attitude on its own plot", async () => {
  const { page, problems } = await openAt(server.url);
  // the legend is below the plot area (it covered data)
  const legend = await page.evaluate(() => {
    const v = window.jumpcalc.app.branch.views[0];
    const t = [...v.picture.querySelectorAll("text")].find((x) => x.textContent === "stable");
    return { y: Number(t.getAttribute("y")), bottom: v.frame.bottom };
  });
  assert.ok(legend.y > legend.bottom + 20, `legend below the plot area: ${JSON.stringify(legend)}`);
  // curve labels do not overlap
  const boxes = await page.evaluate(() =>
    [...document.querySelectorAll("#branch-plot svg text")].filter((t) => /^\d+( \(paper's \d+\))?$/.test(t.textContent)).map((t) => { const b = t.getBBox(); return { x: b.x, y: b.y, width: b.width, height: b.height }; }),
  );
  assert.ok(boxes.length >= 5, `${boxes.length} curve labels`);
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, b] = [boxes[i], boxes[j]];
      const apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
      assert.ok(apart, `labels ${i} and ${j} overlap: ${JSON.stringify(a)} ${JSON.stringify(b)}`);
    }
  }
  // curve colours: a dozen distinct ones
  const colours = await page.evaluate(async () => (await import("./js/branch.js")).CURVE_COLOURS);
  assert.ok(new Set(colours).size >= 12, `${colours.length} colours`);
  // the comparison: B's name says what B is; its curves keep their stability's line style
  await page.click("#cmp-run");
  await waitState(page, "cmp-status", "ok", 120000);
  const cmp = await page.evaluate(() => window.jumpcalc.svgOf("cmp-plot"));
  assert.match(cmp, /B: Young-Schy-Johnson[^<]*\u00d7 1\.2/);
  const bLines = [...cmp.matchAll(/<polyline fill="none" stroke="#332288"[^>]*>/g)].map((m) => m[0]);
  assert.ok(bLines.some((l) => !/dasharray/.test(l)) && bLines.some((l) => /dasharray/.test(l)), "B has stable (solid) and unstable (dashed or dotted) pieces");
  // the attitude has its own plot (phi/100 flattened the rates)
  await page.locator("#history-more summary").click();
  const att = await page.evaluate(() => window.jumpcalc.svgOf("history-plot-4"));
  assert.match(att, /bank \u03c6 \(deg\)/);
  assert.doesNotMatch(await page.evaluate(() => window.jumpcalc.svgOf("history-plot-3")), /phi \/ 100/);
  assertClean(problems);
  await page.close();
});
