// Static hosting as users do it (docs/hosting.md): the folder written by
// scripts/build-site.sh, served by a plain static server, loads in Chromium
// (the page and the single file beside it), and the iframe snippet of the doc
// works in a course page served from another origin.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { mkdtemp, readFile, writeFile, rm, readdir, stat } from "node:fs/promises";
import { tmpdir } from "node:os";
import path from "node:path";
import { ROOT, serve, launch, openPage, openReady, screenshot, sameOrigin, assertClean } from "./harness.mjs";

const SITE = path.join(ROOT, "site");
let site;
let course;
let courseDir;
let browser;

before(async () => {
  await stat(path.join(SITE, "index.html")).catch(() => {
    throw new Error("site/ is missing: run ./scripts/build-site.sh first (scripts/test.sh does)");
  });
  site = await serve(SITE);
  courseDir = await mkdtemp(path.join(tmpdir(), "jumpcalc-course-"));
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (site) await site.stop();
  if (course) await course.stop();
  if (courseDir) await rm(courseDir, { recursive: true, force: true });
});

/** Every file under `dir`, as paths relative to it. */
async function files(dir, prefix = "") {
  const out = [];
  for (const e of await readdir(dir, { withFileTypes: true })) {
    const rel = prefix ? `${prefix}/${e.name}` : e.name;
    if (e.isDirectory()) out.push(...(await files(path.join(dir, e.name), rel)));
    else out.push(rel);
  }
  return out;
}

test("site/ holds the page, its modules, the wasm and the single file, and nothing of the build", async () => {
  const all = await files(SITE);
  for (const f of ["index.html", "app.js", "style.css", "jumpcalc.html", "pkg/jumpcalc.js", "pkg/jumpcalc_bg.wasm"]) {
    assert.ok(all.includes(f), `site/${f} missing (have: ${all.join(", ")})`);
  }
  assert.ok(!all.some((f) => f.startsWith("dist/")), "site/ must not carry www/dist");
  // every module index.html and app.js import is in the folder
  for (const f of all.filter((f) => f.endsWith(".js") || f.endsWith(".html"))) {
    const text = await readFile(path.join(SITE, f), "utf8");
    for (const m of text.matchAll(/(?:from|import\()\s*["'](\.{1,2}\/[^"']+)["']/g)) {
      const target = path.posix.normalize(path.posix.join(path.posix.dirname(f), m[1]));
      assert.ok(all.includes(target), `site/${f} imports ${m[1]}, which is not in site/`);
    }
  }
});

test("the hosted page draws its first diagram from a plain static server", async () => {
  const allowed = sameOrigin(site.url.replace(/\/$/, ""));
  const { page, problems } = await openReady(browser.context, site.url, allowed);
  assert.equal(await page.locator("#branch-panel svg").count() > 0, true, "branch diagram drawn");
  assertClean(problems);
  await page.close();
});

test("the single file beside it loads from the same host", async () => {
  const allowed = sameOrigin(site.url.replace(/\/$/, ""));
  const { page, problems } = await openReady(browser.context, site.url + "jumpcalc.html", allowed);
  assertClean(problems);
  await page.close();
});

test("docs/hosting.md's iframe snippet works in a course page on another origin", async () => {
  const doc = await readFile(path.join(ROOT, "docs", "hosting.md"), "utf8");
  const snippet = doc.match(/<iframe[\s\S]*?<\/iframe>/);
  assert.ok(snippet, "docs/hosting.md has an <iframe> snippet");
  const src = snippet[0].match(/src="([^"]+)"/)[1];
  assert.match(src, /#.*embed=1/, "the snippet's link is a permalink in embed mode");
  // the doc's link with its host replaced by the local one
  const local = src.replace(/^https?:\/\/[^/]+\/[^#]*/, site.url);
  const html = `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>Course page</title>
<h1>Lecture 7: roll coupling</h1><p>Move the elevator slider and watch the jump.</p>
${snippet[0].replace(src, local)}`;
  await writeFile(path.join(courseDir, "index.html"), html);
  course = await serve(courseDir);
  assert.notEqual(new URL(course.url).origin, new URL(site.url).origin, "the course page is on another origin");
  const siteOrigin = site.url.replace(/\/$/, "");
  const courseOrigin = course.url.replace(/\/$/, "");
  const allowed = (u) => sameOrigin(siteOrigin)(u) || sameOrigin(courseOrigin)(u);
  const { page, problems } = await openPage(browser.context, course.url, allowed);
  const frameHandle = await page.waitForSelector("iframe");
  const frame = await frameHandle.contentFrame();
  await frame.waitForFunction(() => document.body && document.body.dataset.ready === "1", null, { timeout: 60000 });
  await frame.waitForFunction(() => document.body.dataset.sweep, null, { timeout: 60000 });
  assert.equal(await frame.evaluate(() => document.body.classList.contains("embed")), true, "embed mode in the iframe");
  assert.equal(await frame.isVisible("#branch-panel"), true, "the branch panel is shown");
  assert.equal(await frame.isVisible("#embed-bar"), true, "the embed bar is shown");
  assert.equal(await frame.inputValue("#sw-de"), "4", "the permalink's elevator");
  const href = await frame.getAttribute("#embed-open", "href");
  assert.ok(!href.includes("embed="), `the full-page link leaves embed mode: ${href}`);
  assertClean(problems);
  await screenshot(page, "hosting-iframe");
  await page.close();
});
