// Headless-Chromium tests of the page, served (http://127.0.0.1) and offline (file://).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile, stat } from "node:fs/promises";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { ROOT, WWW, serve, launch, openPage, waitReady, screenshot, plotSvgText, sameOrigin, assertClean } from "./harness.mjs";

let server;
let browser;
const OFFLINE = path.join(WWW, "dist", "jumpcalc.html");

before(async () => {
  server = await serve();
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});



async function presetText(name) {
  return readFile(path.join(ROOT, "presets", `${name}.json`), "utf8");
}

/** Choose a file through the page's <input type=file>. */
async function chooseFile(page, name, text) {
  await page.setInputFiles("#file", { name, mimeType: "application/json", buffer: Buffer.from(text) });
}

/** Drop a file onto the page as a drag-and-drop would. */
async function dropFile(page, name, text) {
  await page.evaluate(
    ([n, t]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([t], n, { type: "application/json" }));
      for (const type of ["dragenter", "dragover", "drop"]) {
        document.body.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
      }
    },
    [name, text],
  );
}

async function statusOf(page) {
  return page.evaluate(() => ({
    state: document.getElementById("status").dataset.state,
    text: document.getElementById("status").textContent,
    errName: document.querySelector("#status .err-name")?.textContent ?? null,
    aircraft: document.getElementById("ac-name").textContent,
    ready: document.body.dataset.ready,
  }));
}

/** Checks shared by the served and the offline page. */
async function checkDefaultAircraft(page, problems) {
  assert.equal(await waitReady(page), "1", "app started");
  const s = await statusOf(page);
  assert.equal(s.state, "ok", s.text);
  assert.match(s.aircraft, /Young-Schy-Johnson/, "default aircraft is the paper fighter");
  assert.equal(await page.inputValue("#preset"), "paper-fighter");
  assert.match(await page.textContent("#version"), /^v\d+\.\d+\.\d+/);
  const options = await page.$$eval("#preset option", (os) => os.map((o) => o.value));
  assert.ok(options.includes("f16"), String(options));
  // A text-bearing plot drawn by plotters on the main thread.
  const svg = await plotSvgText(page, "derivs-plot");
  assert.ok(svg && svg.startsWith("<svg"), `derivative plot SVG: ${svg && svg.slice(0, 60)}`);
  for (const t of ["angle of attack (deg)", "l_beta (dihedral effect)", "n_beta (weathercock)"]) {
    assert.ok(svg.includes(t), `plot text ${t}`);
  }
  // The branch diagram of the default case (de = 4 deg: the paper's jump near da = 20 deg).
  await page.waitForFunction(() => document.body.dataset.sweep);
  const branch = await plotSvgText(page, "branch-plot");
  assert.ok(branch && branch.startsWith("<svg"), "branch diagram SVG");
  for (const t of ["roll rate p (rad/s)", "aileron deflection", ">1</text>", ">stable</text>"]) {
    assert.ok(branch.includes(t), `branch plot text ${t}`);
  }
  const critical = await page.textContent("#branch-critical");
  assert.match(critical, /Jump at \u03b4a = (1[5-9]|2[0-4])\.\d+ deg/, critical);
  assert.equal(await page.getAttribute("#branch-status", "data-state"), "ok");
  // The default time history (de = 4, da = 25 deg at 1 s) with the stable PSS marked.
  await page.waitForFunction(() => document.body.dataset.sim);
  const hist = await plotSvgText(page, "history-plot");
  for (const t of ["time (s)", "roll rate p (rad/s)", "stable PSS p = "]) {
    assert.ok(hist && hist.includes(t), `time-history text ${t}`);
  }
  const angles = await plotSvgText(page, "history-plot-2");
  assert.ok(angles && angles.includes(">alpha</text>") && angles.includes(">beta</text>"));
  assert.match(await page.textContent("#history-status"), /Run finished at t = 20\.00 s/);
  assertClean(problems);
}

async function checkBadFileKeepsAircraft(page, load, problems) {
  const before = (await statusOf(page)).aircraft;
  await load(page, "broken.json", '{ "format": "jumpcalc-aircraft/1", "name": ');
  await page.waitForFunction(() => document.getElementById("status").dataset.state === "error");
  let s = await statusOf(page);
  assert.equal(s.errName, "SyntaxError", s.text);
  assert.match(s.text, /broken\.json/, "names the file");
  assert.match(s.text, /line \d+, column \d+/, "says where");
  assert.match(s.text, /Still using the previous aircraft/);
  assert.equal(s.aircraft, before, "previous aircraft still shown");

  const good = JSON.parse(await presetText("paper-fighter"));
  good.wingspan_typo = 1;
  await load(page, "typo.json", JSON.stringify(good));
  await page.waitForFunction(() => /typo\.json/.test(document.getElementById("status").textContent));
  s = await statusOf(page);
  assert.equal(s.state, "error");
  assert.equal(s.errName, "UnknownField", s.text);
  assert.match(s.text, /wingspan_typo/);
  assert.equal(s.aircraft, before);
  // Errors are expected output, not console errors.
  assertClean(problems);
}

test("served page: default aircraft, plot, no foreign requests, clean console", async () => {
  const origin = server.url.replace(/\/$/, "");
  const { page, problems } = await openPage(browser.context, server.url, sameOrigin(origin));
  await checkDefaultAircraft(page, problems);
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  // own files, the inline early start by its hash, and wasm compilation; nothing else
  assert.match(csp, /script-src 'self' 'sha256-[A-Za-z0-9+/]{43}=' 'wasm-unsafe-eval';/);
  assert.doesNotMatch(csp, /'unsafe-eval'|'unsafe-inline'/);
  await screenshot(page, "served-default");
  await page.close();
});

test("served page: preset switch, file open, drag-and-drop, bad files keep the aircraft", async () => {
  const origin = server.url.replace(/\/$/, "");
  const { page, problems } = await openPage(browser.context, server.url, sameOrigin(origin));
  assert.equal(await waitReady(page), "1");

  await page.selectOption("#preset", "f16");
  await page.waitForFunction(() => /F-16/i.test(document.getElementById("ac-name").textContent));
  assert.equal((await statusOf(page)).state, "ok");
  // the aircraft's own alpha search range, as on the command line: the F-16 file's [-10, 45],
  // rotated to principal axes (about -1.05 deg), shown to 6 decimals
  const alphaBoxes = () => page.evaluate(() => [document.getElementById("sw-amin").value, document.getElementById("sw-amax").value]);
  const own = await page.evaluate(() => window.jumpcalc.app.current.summary.alphaRangeDeg);
  const boxes = (await alphaBoxes()).map(Number);
  assert.ok(own[0] < -11 && own[0] > -11.1 && own[1] > 43.9 && own[1] < 44, `F-16 range ${own}`);
  for (const i of [0, 1]) assert.ok(Math.abs(boxes[i] - own[i]) < 1e-6, `${boxes} vs ${own}`);

  const custom = JSON.parse(await presetText("paper-fighter"));
  custom.name = "Custom <b>test</b> aircraft";
  await chooseFile(page, "custom.json", JSON.stringify(custom));
  await page.waitForFunction(() => /Custom/.test(document.getElementById("ac-name").textContent));
  const s = await statusOf(page);
  assert.equal(s.state, "ok", s.text);
  assert.equal(s.aircraft, "Custom <b>test</b> aircraft", "shown as text, not markup");
  assert.equal(await page.$$eval("#ac-name b", (b) => b.length), 0);
  assert.deepEqual(await alphaBoxes(), ["-30", "60"]);

  await checkBadFileKeepsAircraft(page, chooseFile, problems);
  await screenshot(page, "served-error");

  // Branch diagram inputs: a 1-g case without a jump, then an invalid input.
  await page.selectOption("#preset", "paper-fighter");
  await page.waitForFunction(() => /Young-Schy-Johnson/.test(document.getElementById("ac-name").textContent));
  await page.fill("#sw-de", "-2.8");
  await page.click("#sw-run");
  await page.waitForFunction(() => /No jump/.test(document.getElementById("branch-critical").textContent));
  assert.match(await page.getAttribute("#branch-plot svg", "aria-label"), /\u03b4e = -2\.8 deg/);
  await page.fill("#sw-step", "");
  await page.click("#sw-run");
  await page.waitForFunction(() => document.getElementById("branch-status").dataset.state === "error");
  const bs = await page.textContent("#branch-status");
  assert.match(bs, /InvalidValue/, bs); // the request's range check (src/api/range.rs)
  assert.match(bs, /step_deg/, bs);
  await page.fill("#sw-step", "0.5");
  await page.click("#sw-run");
  await page.waitForFunction(() => document.getElementById("branch-status").dataset.state === "ok");

  // Time-history inputs: a bad end time is a clear error; a good one redraws.
  await page.fill("#sim-end", "0");
  await page.click("#sim-run");
  await page.waitForFunction(() => document.getElementById("history-status").dataset.state === "error");
  assert.match(await page.textContent("#history-status"), /Simulation failed: InvalidValue/);
  await page.fill("#sim-end", "5");
  await page.click("#sim-run");
  await page.waitForFunction(() => /Run finished at t = 5\.00 s/.test(document.getElementById("history-status").textContent));

  custom.name = "Dropped aircraft";
  await dropFile(page, "dropped.json", JSON.stringify(custom));
  await page.waitForFunction(() => document.getElementById("ac-name").textContent === "Dropped aircraft");
  assert.equal((await statusOf(page)).state, "ok");
  await checkBadFileKeepsAircraft(page, dropFile, problems);
  assertClean(problems);
  await page.close();
});

test("offline single file works from file:// with no network", async () => {
  const st = await stat(OFFLINE);
  assert.ok(st.size > 100000, "offline file built");
  const html = await readFile(OFFLINE, "utf8");
  assert.doesNotMatch(html, /'unsafe-eval'|'unsafe-inline'/);
  const url = pathToFileURL(OFFLINE).href;
  const { page, problems } = await openPage(browser.context, url, (u) => u === url || u.startsWith("data:") || u.startsWith("blob:"));
  await checkDefaultAircraft(page, problems);
  assert.equal(await page.evaluate(() => window.jumpcalc.workers()), true, "Blob-URL workers run from file://");
  // Exports work from file:// too (a PNG needs an untainted canvas).
  const [dl] = await Promise.all([
    page.waitForEvent("download"),
    page.locator("#branch-exports button", { hasText: /^p PNG$/ }).click(),
  ]);
  const png = await readFile(await dl.path());
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47], "PNG signature");
  await page.selectOption("#preset", "f16");
  await page.waitForFunction(() => /F-16/i.test(document.getElementById("ac-name").textContent));
  await checkBadFileKeepsAircraft(page, chooseFile, problems);
  await screenshot(page, "offline");
  await page.close();
});

test("negative control: the detectors catch foreign requests and console errors", async () => {
  const origin = server.url.replace(/\/$/, "");
  const { page, problems } = await openPage(browser.context, server.url, sameOrigin(origin));
  assert.equal(await waitReady(page), "1");
  await page.evaluate(() => {
    console.error("deliberate error");
    const img = new Image();
    img.src = "http://192.0.2.1/pixel.png"; // TEST-NET-1: blocked by CSP before any connection
  });
  await page.waitForTimeout(300);
  assert.ok(problems.console.some((m) => m.includes("deliberate error")), JSON.stringify(problems.console));
  assert.ok(problems.csp.length > 0 || problems.foreign.length > 0, JSON.stringify(problems));
  assert.throws(() => assertClean(problems));
  await page.close();
});
