// Shared helpers for the browser tests: a static server on 127.0.0.1 and a
// headless Debian Chromium driven by playwright-core (no downloaded browsers).
import { spawn } from "node:child_process";
import { mkdtemp, rm, mkdir } from "node:fs/promises";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import assert from "node:assert/strict";
import { chromium } from "playwright-core";

export const ROOT = fileURLToPath(new URL("../../", import.meta.url));
export const WWW = path.join(ROOT, "www");
export const SCREENSHOTS = path.join(ROOT, "tests", "browser", "screenshots");

export const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
export const CHROMIUM_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
];

/** Serve `dir` with python3 -m http.server on a free port; resolves to { url, stop }. */
export function serve(dir = WWW) {
  return new Promise((resolve, reject) => {
    const child = spawn("python3", ["-u", "-m", "http.server", "--bind", "127.0.0.1", "0", "-d", dir], {
      stdio: ["ignore", "pipe", "pipe"],
    });
    let out = "";
    const timer = setTimeout(() => {
      child.kill();
      reject(new Error(`http.server did not start: ${out}`));
    }, 10000);
    child.on("error", (e) => {
      clearTimeout(timer);
      reject(e);
    });
    child.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`http.server exited (${code}): ${out}`));
    });
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/port (\d+)/);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: `http://127.0.0.1:${m[1]}/`,
          stop: () =>
            new Promise((res) => {
              if (child.exitCode !== null) return res();
              child.once("exit", () => res());
              child.kill();
            }),
        });
      }
    });
    child.stderr.on("data", () => {}); // request log
  });
}

/** Launch Chromium with a fresh user-data dir; resolves to { context, close }. */
export async function launch() {
  const userDataDir = await mkdtemp(path.join(tmpdir(), "jumpcalc-chromium-"));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_FLAGS,
    viewport: { width: 1200, height: 900 },
  });
  return {
    context,
    close: async () => {
      await context.close();
      await rm(userDataDir, { recursive: true, force: true });
    },
  };
}

/** How long `settle` lets a just-launched browser run before a timed page load. */
export const SETTLE_MS = 1500;

/**
 * Let a just-launched browser finish its own start (its other processes and
 * services start after launch() returns) before a timed navigation, so that
 * the time is a page load in a running browser with an empty profile. Loads
 * right after launch shared the 2 cores with that start: same build, 12
 * alternating loads, first diagram median 460 ms right after launch and 318
 * ms after 1.5 s on about:blank (3 s: no further change).
 */
export async function settle(context, ms = SETTLE_MS) {
  const page = context.pages()[0] ?? (await context.newPage());
  await page.goto("about:blank");
  await new Promise((resolve) => setTimeout(resolve, ms));
}

/**
 * Open `url` in a new page that records console errors, page errors, CSP
 * violations and every request. `allowed(url)` decides which requests are fine.
 */
export async function openPage(context, url, allowed) {
  const page = await context.newPage();
  const problems = { console: [], pageErrors: [], foreign: [], csp: [], failed: [] };
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") problems.console.push(`${m.type()}: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.pageErrors.push(String(e)));
  page.on("request", (r) => {
    if (!allowed(r.url())) problems.foreign.push(r.url());
  });
  page.on("requestfailed", (r) => problems.failed.push(`${r.url()}: ${r.failure() && r.failure().errorText}`));
  await page.exposeFunction("__cspViolation", (s) => problems.csp.push(s));
  await page.addInitScript(() => {
    document.addEventListener("securitypolicyviolation", (e) =>
      window.__cspViolation(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
  await page.goto(url);
  return { page, problems };
}

/**
 * Poll `expression` in the page's main world until it is truthy; resolves to
 * its value. It polls through a CDP session with Runtime.evaluate, not with
 * page.waitForFunction or page.evaluate: those first inject Playwright's
 * scripts into the page, which in a trace of a cold load was a 43 ms task on
 * the main thread while the first sweep ran, inside the first-diagram time
 * the tests measure.
 */
export async function waitForValue(page, expression, timeoutMs = 20000) {
  const cdp = await page.context().newCDPSession(page);
  const until = Date.now() + timeoutMs;
  let lastError = null; // e.g. while a navigation replaces the context
  try {
    for (;;) {
      const r = await cdp.send("Runtime.evaluate", { expression, returnByValue: true }).catch((err) => {
        lastError = err;
        return null;
      });
      if (r && r.exceptionDetails) throw new Error(`${expression}: ${r.exceptionDetails.exception?.description ?? r.exceptionDetails.text}`);
      if (r && r.result.value) return r.result.value;
      if (Date.now() > until) {
        throw new Error(`timed out after ${timeoutMs} ms waiting for ${expression}${lastError ? ` (last CDP error: ${lastError.message})` : ""}`);
      }
      await new Promise((resolve) => setTimeout(resolve, 20));
    }
  } finally {
    await cdp.detach().catch(() => {});
  }
}

/** Wait until the app has started (or failed to); resolves to `data-ready`. */
export function waitReady(page) {
  return waitForValue(page, "document.body && document.body.dataset.ready");
}

export async function screenshot(page, name) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.screenshot({ path: path.join(SCREENSHOTS, `${name}.png`), fullPage: true });
}

/**
 * The SVG text of a plot panel, or null when it shows none; "" when the
 * picture on the page has no size or the text is not a well-formed SVG
 * document (as the SVG export saves it).
 */
export function plotSvgText(page, panelId) {
  return page.evaluate((id) => {
    const pic = document.querySelector(`#${id} svg`);
    if (!pic) return null;
    const text = window.jumpcalc.svgOf(id) ?? null;
    if (text === null) return null;
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    const r = pic.getBoundingClientRect();
    if (doc.querySelector("parsererror") || doc.documentElement.localName !== "svg" || !(r.width > 0 && r.height > 0)) return "";
    return text;
  }, panelId);
}

/** Requests a page may make: its own origin, data: and blob: URLs. */
export const sameOrigin = (origin) => (u) => u.startsWith(origin) || u.startsWith("data:") || u.startsWith("blob:");

/** No page errors, console errors or warnings, CSP violations or foreign requests. */
export function assertClean(problems, { failed = true } = {}) {
  assert.deepEqual(problems.pageErrors, [], "uncaught page errors");
  assert.deepEqual(problems.console, [], "console errors/warnings");
  assert.deepEqual(problems.csp, [], "CSP violations");
  assert.deepEqual(problems.foreign, [], "requests to another origin");
  if (failed) assert.deepEqual(problems.failed, [], "failed requests");
}

/** A fresh page of `url`, started, with its default diagram and time history drawn. */
export async function openReady(context, url, allowed) {
  const { page, problems } = await openPage(context, url, allowed);
  assert.equal(await waitReady(page), "1");
  await waitForValue(page, "document.body.dataset.sweep && document.body.dataset.sim", 60000);
  return { page, problems };
}

/**
 * The usual set-up of a test file: the page served from www/ and a fresh
 * browser; resolves to { server, browser, allowed } (`allowed` = the
 * server's own origin). Use in `before`, and `stopServed` in `after`.
 */
export async function startServed(dir = WWW) {
  const server = await serve(dir);
  const browser = await launch();
  return { server, browser, allowed: sameOrigin(server.url.replace(/\/$/, "")) };
}

/** Close what `startServed` opened (either may be missing if it failed). */
export async function stopServed({ server, browser }) {
  if (browser) await browser.close();
  if (server) await server.stop();
}
