// The critical-control map panel (issue 8): where the basic solution exists
// over two controls, the PSS counts per cell, and the fold (jump) and Hopf
// boundaries continued exactly. Runs on the batch worker with progress.
import { $, setStatus, fmt, num, numTag, panelJob } from "./dom.js";
import { PlotView } from "./plots.js";
import { plotExports, mapCsv, mapCurvesCsv, json } from "./exports.js";

const NAMES = { da: "\u03b4a", de: "\u03b4e", dr: "\u03b4r" };
const WORDS = { da: "aileron", de: "elevator", dr: "rudder" };
const PAIRS = { da_de: ["da", "de", "dr"], da_dr: ["da", "dr", "de"], de_dr: ["de", "dr", "da"] };

/** Shade of a cell and the legend text of each shade. */
const SHADE = {
  onlyBasic: [2, "basic solution, the only stable PSS"],
  basicAndOthers: [1, "basic solution; other stable PSS too"],
  basicUnstable: [3, "basic solution exists but is unstable"],
  jump: [4, "no basic solution: jumps to a stable PSS"],
  nothing: [6, "no basic solution and no stable PSS"],
  exists: [2, "basic solution exists"],
  absent: [0, "no basic solution"],
};

function classify(c) {
  if (c.count == null) return c.basic_exists ? SHADE.exists : SHADE.absent;
  if (c.basic_exists) return c.stable_count === 0 ? SHADE.basicUnstable : c.stable_count === 1 ? SHADE.onlyBasic : SHADE.basicAndOthers;
  return c.stable_count > 0 ? SHADE.jump : SHADE.nothing;
}

/** A map's settings for file names, e.g. "da_de_0-30_m12-6_dr0". */
function mapTag(a) {
  if (!a) return "";
  const r = (c) => (c ? `${numTag(c.from_deg)}-${numTag(c.to_deg)}` : "");
  const fixed = Object.keys(a).find((k) => /^d[aer]_deg$/.test(k));
  return [a.pair, r(a.c1), r(a.c2), fixed ? `${fixed.slice(0, 2)}${numTag(a[fixed])}` : "", a.qr_term ? "qr" : ""].filter(Boolean).join("_");
}

export class MapPanel {
  constructor(app) {
    this.app = app;
    this.env = null;
    this.args = null;
    this.view = new PlotView($("map-plot"), { name: "map", onPointer: (e) => this.pointer(e) });
    plotExports($("map-exports"), () => [this.app.label(), "map", mapTag(this.args)], [["map", this.view]], [
      { label: "grid CSV", make: () => this.env && { suffix: "-grid.csv", text: mapCsv(this.env), type: "text/csv" } },
      { label: "boundary CSV", make: () => this.env && { suffix: "-boundary.csv", text: mapCurvesCsv(this.env), type: "text/csv" } },
      { label: "JSON", make: () => this.env && { suffix: ".json", text: json({ settings: this.args, result: this.env }), type: "application/json" } },
    ]);
    $("map-pair").addEventListener("change", () => this.names());
    $("map-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.run();
    });
    $("map-cancel").addEventListener("click", () => this.app.batch.cancel());
    this.names();
  }

  names() {
    const [c1, c2, fixed] = PAIRS[$("map-pair").value] ?? PAIRS.da_de;
    $("map-c1-name").textContent = NAMES[c1];
    $("map-c2-name").textContent = NAMES[c2];
    $("map-fixed-name").textContent = NAMES[fixed];
  }

  /**
   * The form as the map request's own fields (`api::EnvelopeRequest`, the
   * workspace's "envelope" section without the branch form's qr term,
   * gravity and alpha range): the third control under its own name, left
   * out at 0.
   */
  settings() {
    const pair = $("map-pair").value;
    const [, , fixed] = PAIRS[pair] ?? PAIRS.da_de;
    const s = {
      pair,
      c1: { from_deg: num("map-c1-from"), to_deg: num("map-c1-to"), step_deg: num("map-c1-step") },
      c2: { from_deg: num("map-c2-from"), to_deg: num("map-c2-to"), step_deg: num("map-c2-step") },
      grid_counts: $("map-counts").checked,
    };
    const f = num("map-fixed", 0);
    if (f !== 0) s[`${fixed}_deg`] = f;
    return s;
  }

  /** Set the form from a map request (a workspace's section): an absent third control is 0. */
  applySettings(s) {
    const set = (id, v) => {
      if (v !== undefined && v !== null) $(id).value = String(v);
    };
    set("map-pair", s.pair);
    for (const k of ["c1", "c2"]) {
      if (!s[k]) continue;
      set(`map-${k}-from`, s[k].from_deg);
      set(`map-${k}-to`, s[k].to_deg);
      set(`map-${k}-step`, s[k].step_deg);
    }
    const [, , fixed] = PAIRS[$("map-pair").value] ?? PAIRS.da_de;
    set("map-fixed", s[`${fixed}_deg`] ?? 0);
    if (typeof s.grid_counts === "boolean") $("map-counts").checked = s.grid_counts;
    this.names();
  }

  async run() {
    if (!this.app.hasAircraft()) return;
    const s = this.settings();
    const b = this.app.branch.sweepArgs();
    const args = { ...s, qr_term: b.qr_term, alpha_range_deg: b.alpha_range_deg };
    if (b.gravity) args.gravity = b.gravity; // sweepArgs() leaves out the file default
    const bar = $("map-progress");
    bar.hidden = false;
    bar.value = 0;
    const t0 = performance.now();
    const onProgress = (done, total, label) => {
      bar.max = total;
      bar.value = done;
      setStatus("map-status", "busy", [`Computing the map: ${label}, ${done} of ${total}\u2026`]);
    };
    const env = await panelJob(
      { status: "map-status", run: "map-run", cancel: "map-cancel" },
      { busy: "Computing the map\u2026", failed: "Map failed", cancelled: "Map cancelled." },
      () => this.app.batch.run("envelope", args, { onProgress }),
    );
    bar.hidden = true;
    if (!env) return;
    this.env = env;
    this.args = args;
    this.draw();
    const jumps = env.rows.filter((r) => r.upper_end === "fold").length;
    setStatus("map-status", "ok", [
      `${env.grid.length} cells, ${env.fold_curves.length} fold curve(s), ${env.hopf_curves.length} Hopf curve(s); ` +
        `the basic solution folds on ${jumps} of ${env.rows.length} rows. ${Math.round(performance.now() - t0)} ms.` +
        (env.warnings.length ? ` Warnings: ${env.warnings.join("; ")}` : ""),
    ]);
    document.body.dataset.map = String(env.grid.length);
    this.app.changed();
  }

  draw() {
    const env = this.env;
    const a = this.args;
    const [k1, k2] = [`${env.c1}_deg`, `${env.c2}_deg`];
    const used = new Map();
    const cells = env.grid.map((c) => {
      const [shade, name] = classify(c);
      used.set(shade, name);
      return { x: c[k1], y: c[k2], w: a.c1.step_deg, h: a.c2.step_deg, shade };
    });
    const series = [];
    env.fold_curves.forEach((c, i) => {
      series.push({ name: i === 0 ? "fold: the basic solution ends (jump)" : "", points: c.points.map((p) => [p[k1], p[k2]]), style: "solid", colour: 6 });
    });
    env.hopf_curves.forEach((c, i) => {
      series.push({ name: i === 0 ? "Hopf: oscillatory instability sets in" : "", points: c.points.map((p) => [p[k1], p[k2]]), style: "dashed", colour: 1 });
    });
    const h = 0.5;
    this.view.render({
      title: `${this.app.label()}: jump-free region over ${WORDS[env.c1]} and ${WORDS[env.c2]}`,
      x_label: `${WORDS[env.c1]} ${NAMES[env.c1]} (deg)`,
      y_label: `${WORDS[env.c2]} ${NAMES[env.c2]} (deg)`,
      width: 900,
      height: 560,
      x_range: [a.c1.from_deg - h * a.c1.step_deg, a.c1.to_deg + h * a.c1.step_deg],
      y_range: [a.c2.from_deg - h * a.c2.step_deg, a.c2.to_deg + h * a.c2.step_deg],
      cells,
      shade_names: [...used].map(([shade, name]) => ({ shade, name })),
      series,
    });
  }

  pointer(e) {
    const box = $("map-readout");
    if (!e || !this.env) {
      box.hidden = true;
      this.view.mark(null);
      return;
    }
    const env = this.env;
    const [k1, k2] = [`${env.c1}_deg`, `${env.c2}_deg`];
    let cell = null;
    for (const c of env.grid) {
      const d = Math.abs(c[k1] - e.x) / this.args.c1.step_deg + Math.abs(c[k2] - e.y) / this.args.c2.step_deg;
      if (!cell || d < cell.d) cell = { d, c };
    }
    let row = null;
    for (const r of env.rows) if (!row || Math.abs(r[k2] - e.y) < Math.abs(row[k2] - e.y)) row = r;
    const parts = [];
    if (cell) {
      const c = cell.c;
      parts.push(
        `${NAMES[env.c1]} = ${fmt(c[k1])}, ${NAMES[env.c2]} = ${fmt(c[k2])} deg: ${c.basic_exists ? "the basic solution exists" : "no basic solution"}` +
          (c.count != null ? `; ${c.count} PSS, ${c.stable_count} stable.` : "."),
      );
    }
    if (row) {
      const up = row[`upper_${env.c1}_deg`];
      parts.push(
        ` At ${NAMES[env.c2]} = ${fmt(row[k2])} deg the critical ${WORDS[env.c1]} is ` +
          (row.upper_end === "fold" ? `${fmt(up, 3)} deg (the basic solution ends: jump).` : `beyond the range (the basic solution reaches ${fmt(up)} deg: ${row.upper_end.replaceAll("_", " ")}).`),
      );
    }
    box.hidden = false;
    box.textContent = parts.join("");
    if (cell) this.view.mark(cell.c[k1], cell.c[k2]);
  }
}
