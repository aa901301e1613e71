// Time to the first branch diagram in fresh headless browsers, alternating
// between page variants so that a drifting machine load hits them alike.
// usage: node scripts/first-diagram.mjs [--runs N] [--marks] [--no-settle] [LABEL=served:WWW_DIR | LABEL=offline:HTML_FILE ...]
// Without variants: this tree's served page (www/) and offline file (www/dist/jumpcalc.html).
// Prints each variant's median and runs (ms after navigation start; with --marks,
// each run's jumpcalc:* start-up marks). Each browser settles (harness.mjs settle())
// before the timed load, as in the browser tests; --no-settle loads right after launch.
// Needs the README set-up and a built www/.
import path from "node:path";
import { pathToFileURL } from "node:url";
import { launch, settle, serve, openReady, waitForValue, WWW } from "../tests/browser/harness.mjs";

const args = process.argv.slice(2);
let runs = 7;
let marks = false;
let settled = true;
const specs = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === "--runs") runs = Number(args[++i]);
  else if (args[i] === "--marks") marks = true;
  else if (args[i] === "--no-settle") settled = false;
  else specs.push(args[i]);
}
if (!(runs >= 1)) throw new Error("--runs needs a positive number");
if (specs.length === 0) specs.push(`served=served:${WWW}`, `offline=offline:${path.join(WWW, "dist", "jumpcalc.html")}`);

const variants = [];
for (const s of specs) {
  const m = s.match(/^([^=]+)=(served|offline):(.+)$/);
  if (!m) throw new Error(`bad variant ${s}: expected LABEL=served:DIR or LABEL=offline:FILE`);
  const srv = m[2] === "served" ? await serve(path.resolve(m[3])) : null;
  variants.push({ label: m[1], url: srv ? srv.url : pathToFileURL(path.resolve(m[3])).href, srv, times: [], painted: [] });
}
try {
  for (let i = 0; i < runs; i++) {
    for (const v of variants) {
      const b = await launch();
      try {
        if (settled) await settle(b.context);
        const { page } = await openReady(b.context, v.url, () => true);
        await waitForValue(page, "document.body.dataset.firstPaintedMs");
        const t = await page.evaluate(() => ({
          first: Number(document.body.dataset.firstDiagramMs),
          painted: Number(document.body.dataset.firstPaintedMs),
          marks: performance.getEntriesByType("mark").map((m) => `${m.name.replace("jumpcalc:", "")} ${Math.round(m.startTime)}`),
        }));
        v.times.push(t.first);
        v.painted.push(t.painted);
        if (marks) console.log(`${v.label} ${t.first} ms (painted ${t.painted}): ${t.marks.join(", ")}`);
      } finally {
        await b.close();
      }
    }
  }
} finally {
  for (const v of variants) if (v.srv) await v.srv.stop();
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
for (const v of variants) {
  console.log(`${v.label}: median ${median(v.times)} ms; runs ${v.times.join(" ")}`);
  console.log(`${v.label} painted: median ${median(v.painted)} ms; runs ${v.painted.join(" ")}`);
}
