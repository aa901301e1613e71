// Headless-Chromium tests of the paper's three cases (one click each, with
// screenshots of each diagram and time history) and of sharing: permalinks
// (preset and packed file aircraft), embed mode, saved workspaces, and bad
// links or workspace files that change nothing.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import path from "node:path";
import { ROOT, serve, launch, openReady, screenshot, sameOrigin, assertClean } from "./harness.mjs";

let server;
let browser;
let origin;
let allowed;

before(async () => {
  server = await serve();
  browser = await launch();
  origin = server.url.replace(/\/$/, "");
  allowed = sameOrigin(origin);
});

after(async () => {
  if (browser) await browser.close();
  if (server) await server.stop();
});



function open(query = "") {
  return openReady(browser.context, server.url + query, allowed);
}

const waitState = (page, id, state, timeout = 120000) =>
  page.waitForFunction(([i, s]) => document.getElementById(i).dataset.state === s, [id, state], { timeout });

/** Verdicts of the cases table: { statement id: verdict }. */
const verdicts = (page) =>
  page.$$eval("#cases-result tbody tr", (trs) => Object.fromEntries(trs.map((t) => [t.dataset.statement, t.dataset.verdict])));

const CASES = [
  // id, elevator, the paper's key statements with the verdicts tests/cases.rs pins
  ["one-g", "-2.8", { "only-basic-stable": "agrees", "no-jump": "agrees", "five-pss": "close" }, /No jump/],
  ["negative-g", "4", { fold: "agrees", destination: "agrees", "fig7-jump-time": "agrees", counts: "disagrees" }, /Jump at \u03b4a = (1[8-9]|2[0-1])\.\d+ deg/],
  ["positive-g", "-10.8", { fold: "agrees", "roll-reversal": "agrees", "nothing-stable-beyond": "agrees" }, /Jump at \u03b4a = [3-5]\.\d+ deg/],
];

test("the paper's three cases, one click each: diagram, time history, statements with verdicts", async () => {
  const { page, problems } = await open();
  for (const [id, de, want, critical] of CASES) {
    await page.click(`#case-${id}`);
    await page.waitForFunction((c) => document.body.dataset.case === c, id, { timeout: 120000 });
    await page.waitForFunction((d) => document.getElementById("sw-de").value === d && document.getElementById("branch-status").dataset.state === "ok", de);
    await waitState(page, "history-status", "ok");
    assert.match(await page.textContent("#branch-critical"), critical, `${id} critical inputs`);
    assert.equal(await page.inputValue("#sim-de"), de);
    const v = await verdicts(page);
    for (const [k, verdict] of Object.entries(want)) assert.equal(v[k], verdict, `${id}: ${k}`);
    const status = await page.textContent("#cases-status");
    assert.match(status, /\d+ of the paper's statements agree/, status);
    for (const [panel, name] of [["branch-panel", "diagram"], ["history-panel", "history"], ["cases-panel", "statements"]]) {
      await page.locator(`#${panel}`).screenshot({ path: path.join(ROOT, "tests/browser/screenshots", `case-${id}-${name}.png`) });
    }
  }
  // Another of the positive-g case's time histories from its link under the table.
  const links = page.locator("#cases-result button", { hasText: /^Fig\. 9/ });
  assert.ok((await links.count()) >= 2);
  const before = await page.inputValue("#sim-schedule");
  await links.nth(1).click();
  await page.waitForFunction((b) => document.getElementById("sim-schedule").value !== b, before);
  await waitState(page, "history-status", "ok");
  assertClean(problems);
  await page.close();
});

test("permalink: the state goes into the URL and a fresh page restores it", async () => {
  const { page, problems } = await open();
  await page.fill("#sw-de", "-2.8");
  await page.click("#sw-run");
  await page.waitForFunction(() => /\u03b4e = -2\.8 deg/.test(document.querySelector("#branch-plot svg")?.getAttribute("aria-label") ?? ""));
  await page.fill("#sim-schedule", "0:da=18;5:da=24");
  await page.fill("#sim-end", "12");
  await page.click("#sim-run");
  await page.waitForFunction(() => /de=-2\.8/.test(location.hash) && /st=12/.test(location.hash));
  assert.equal(new URL(page.url()).search, "", "the state is in the fragment, never sent to a server");
  const url = page.url();
  const fresh = await open(url.slice(server.url.length));
  assert.equal(await fresh.page.inputValue("#sw-de"), "-2.8");
  assert.equal(await fresh.page.inputValue("#sim-schedule"), "0:da=18;5:da=24");
  assert.equal(await fresh.page.inputValue("#sim-end"), "12");
  assert.match(await fresh.page.textContent("#branch-critical"), /No jump/);
  assert.equal(await fresh.page.evaluate(() => window.jumpcalc.app.live.aheadResults), 0, "no default diagram computed ahead of a permalink's");
  // A permalink pasted into the same tab (only the fragment changes) is applied too.
  await fresh.page.evaluate(() => {
    location.hash = location.hash.replace("de=-2.8", "de=-10.8");
  });
  await fresh.page.waitForFunction(() => document.getElementById("sw-de").value === "-10.8");
  await fresh.page.waitForFunction(() => /\u03b4e = -10\.8 deg/.test(document.querySelector("#branch-plot svg")?.getAttribute("aria-label") ?? ""));
  await fresh.page.evaluate(() => {
    location.hash = location.hash.replace("de=-10.8", "de=-2.8");
  });
  await fresh.page.waitForFunction(() => document.getElementById("sw-de").value === "-2.8");
  await fresh.page.click("#ws-link");
  await fresh.page.waitForFunction(() => document.getElementById("ws-status").dataset.state === "ok");
  assert.equal(await fresh.page.inputValue("#ws-status input"), url);
  assertClean(problems);
  assertClean(fresh.problems);
  await page.close();
  await fresh.page.close();
});

test("permalink of a file aircraft (packed) and embed mode for iframes", async () => {
  const { page, problems } = await open();
  const custom = JSON.parse(await readFile(path.join(ROOT, "presets", "paper-fighter.json"), "utf8"));
  custom.name = "Linked <i>custom</i> fighter";
  await page.setInputFiles("#file", { name: "linked.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(custom)) });
  await page.waitForFunction(() => /Linked/.test(document.getElementById("ac-name").textContent));
  await page.waitForFunction(() => /acz=/.test(location.hash), null, { timeout: 20000 });
  const q = new URL(page.url()).hash;
  assert.match(q, /acn=linked\.json/);
  const fresh = await open(q);
  assert.equal(await fresh.page.textContent("#ac-name"), "Linked <i>custom</i> fighter");
  assert.match(await fresh.page.textContent("#status"), /linked\.json" from the link/);
  await fresh.page.close();

  // Embed: only the branch diagram panel, with a link to the full page.
  const embed = await open(`${q}&embed=1`);
  assert.equal(await embed.page.isVisible("#branch-panel"), true);
  for (const hidden of ["#aircraft-panel", "#history-panel", "#map-panel", "header"]) {
    assert.equal(await embed.page.isVisible(hidden), false, `${hidden} hidden in embed mode`);
  }
  assert.equal(await embed.page.isVisible("#embed-bar"), true);
  const href = await embed.page.getAttribute("#embed-open", "href");
  assert.ok(href.includes("acz=") && !href.includes("embed="), href);
  await embed.page.setViewportSize({ width: 960, height: 720 });
  await screenshot(embed.page, "embed-branch");
  assertClean(problems);
  assertClean(embed.problems);
  await embed.page.close();
  await page.close();
});

test("permalink with the limit-cycles switch on: the box is ticked and the diagram has the families", async () => {
  // tests/browser/cycles.test.mjs's case: paper fighter, de = -6 deg, qr term kept, a Hopf point near da = 25 deg
  const { page, problems } = await open("#de=-6&qr=1&cy=1");
  await page.waitForFunction(() => Number(document.body.dataset.cycles) >= 1, null, { timeout: 120000 });
  assert.equal(await page.isChecked("#sw-cycles"), true);
  assert.equal(await page.isChecked("#sw-qr"), true);
  assert.equal(await page.inputValue("#sw-de"), "-6");
  assert.equal(await page.isVisible("#branch-cycles"), true);
  assert.match(await page.textContent("#branch-cycles"), /Limit cycles from the Hopf point on curve \d+/);
  // Switching it off takes it out of the link (cy is left out at its default).
  await page.uncheck("#sw-cycles");
  await page.waitForFunction(() => !/(^#|&)cy=/.test(location.hash) && /de=-6/.test(location.hash), null, { timeout: 120000 });
  await page.check("#sw-cycles");
  await page.waitForFunction(() => /(^#|&)cy=1(&|$)/.test(location.hash), null, { timeout: 120000 });
  assertClean(problems);
  await page.close();
});

test("a link without an alpha range searches the aircraft's own; one with it, that range; the map's third control follows its pair", async () => {
  // workspace format 2: the sections are the requests, and an absent alpha range is the aircraft's own
  const { page, problems } = await open("#ac=f16&de=-2&sde=-2");
  await waitState(page, "branch-status", "ok");
  const boxes = () => page.evaluate(() => [document.getElementById("sw-amin").value, document.getElementById("sw-amax").value].map(Number));
  const own = await boxes();
  assert.ok(own[0] < -11 && own[0] > -11.1 && own[1] > 43.9 && own[1] < 44, `F-16 range ${own}`);
  assert.doesNotMatch(await page.evaluate(() => location.hash), /(^#|&)al=/, "the own range stays out of the link");
  const set = await open("#ac=f16&de=-2&sde=-2&al=-5:40&ep=da_dr&ef=-3&v=envelope");
  await waitState(set.page, "map-status", "ok");
  assert.deepEqual(await set.page.evaluate(() => [document.getElementById("sw-amin").value, document.getElementById("sw-amax").value]), ["-5", "40"]);
  assert.equal(await set.page.inputValue("#map-fixed"), "-3");
  // the page writes the same state back
  await set.page.waitForFunction(() => /al=-5:40/.test(location.hash) && /ef=-3/.test(location.hash) && /ep=da_dr/.test(location.hash), null, { timeout: 60000 });
  assertClean(problems);
  assertClean(set.problems);
  await page.close();
  await set.page.close();
});

test("a map permalink computes the map; bad links and bad workspace files change nothing", async () => {
  // a hand-made link may use the query instead of the fragment
  const { page, problems } = await open("?ep=da_de&e1=0:30:3&e2=-12:6:3&v=envelope");
  await waitState(page, "map-status", "ok");
  assert.equal(await page.evaluate(() => document.body.dataset.map), String(11 * 7));

  const bad = await open("#de=1e999&zz=1");
  const s = await bad.page.textContent("#ws-status");
  assert.match(s, /This link could not be opened: (InvalidValue|UnknownField)/, s);
  assert.match(s, /Showing the default aircraft/);
  assert.match(await bad.page.textContent("#ac-name"), /Young-Schy-Johnson/);
  const packedBomb = await open("#acz=" + "A".repeat(100) + "&acn=x.json");
  assert.match(await packedBomb.page.textContent("#ws-status"), /could not be opened/);
  assert.match(await packedBomb.page.textContent("#ac-name"), /Young-Schy-Johnson/);
  await bad.page.close();
  await packedBomb.page.close();

  // A comparison permalink: B is Cn_beta x 1.3, computed on opening.
  const cmp = await open("#ck=scaled&cp=yaw.beta&cf=1.3&v=compare");
  await waitState(cmp.page, "cmp-status", "ok");
  assert.equal(await cmp.page.inputValue("#cmp-factor"), "1.3");
  const rows = await cmp.page.$$eval("#cmp-table tbody tr", (trs) => trs.map((t) => t.textContent));
  assert.ok(rows.some((r) => /^jump/.test(r)), rows.join("\n"));
  assertClean(cmp.problems);
  await cmp.page.close();

  // Save the workspace, change things, open the saved file: everything is back.
  await page.fill("#sw-de", "-10.8");
  await page.click("#sw-run");
  await waitState(page, "branch-status", "ok");
  const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#ws-save")]);
  assert.match(dl.suggestedFilename(), /\.jumpcalc\.json$/);
  const saved = await readFile(await dl.path(), "utf8");
  assert.equal(JSON.parse(saved).format, "jumpcalc-workspace");
  await page.selectOption("#preset", "f16");
  await page.waitForFunction(() => /F-16/i.test(document.getElementById("ac-name").textContent));
  await page.fill("#sw-de", "1");
  await page.setInputFiles("#ws-open", { name: "saved.jumpcalc.json", mimeType: "application/json", buffer: Buffer.from(saved) });
  await page.waitForFunction(() => /Opened workspace/.test(document.getElementById("ws-status").textContent));
  assert.match(await page.textContent("#ac-name"), /Young-Schy-Johnson/);
  assert.equal(await page.inputValue("#sw-de"), "-10.8");
  assert.equal(await page.inputValue("#map-c1-step"), "3");

  // A workspace file that fails validation: a clear message, nothing changes.
  const broken = JSON.parse(saved);
  broken.sweep.step_deg = 0;
  await page.setInputFiles("#ws-open", { name: "broken.jumpcalc.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(broken)) });
  await page.waitForFunction(() => document.getElementById("ws-status").dataset.state === "error");
  const err = await page.textContent("#ws-status");
  assert.match(err, /Could not open workspace broken\.jumpcalc\.json: InvalidValue/, err);
  assert.match(err, /step_deg/);
  assert.match(err, /Nothing was changed/);
  assert.equal(await page.inputValue("#sw-de"), "-10.8");
  assertClean(problems);
  await page.close();
});
