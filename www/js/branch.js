// The branch-diagram panel: p, alpha and beta of every PSS against the swept
// control (the paper's Figs. 3-5), the critical inputs, a readout of the
// state and eigenvalues under the pointer, and the simulated trajectory.
import { $, el, setStatus, errorParts, fmt, shorten, num, numTag, afterPaint } from "./dom.js";
import { PlotView, warmPlots } from "./plots.js";
import { plotExports, sweepCsv, criticalCsv, json } from "./exports.js";
import { sweepMethod, splitResult, cycleSeries, renderCycles, nearestOrbit, orbitReadout, jumpCycleText, cyclesCsv } from "./cycles.js";

const STYLE_OF = { stable: "solid", oscillatory: "dashed", divergent: "dotted" };
const LEGEND_OF = { stable: "stable", oscillatory: "oscillatory (unstable)", divergent: "divergent (unstable)" };
export const CONTROL_NAME = { da: "aileron", de: "elevator", dr: "rudder" };
/**
 * Curve colours: 12 of the plot palette's 16 (src/plot/mod.rs PALETTE), so a
 * dozen curves never repeat one; not reddish purple (4, the simulated
 * trajectory), black (6, the legend's line styles), yellow (7, too light) or
 * indigo (8, curves B of the comparison).
 */
export const CURVE_COLOURS = [0, 1, 2, 3, 5, 9, 10, 11, 12, 13, 14, 15];
const TRAJECTORY_COLOUR = 4;
const VARS = [
  { key: "p_radps", plot: "branch-plot", label: "roll rate p (rad/s)", name: "p", height: 420, width: 900 },
  { key: "alpha_deg", plot: "branch-plot-alpha", label: "angle of attack \u03b1 (deg)", name: "alpha", height: 300, width: 520 },
  { key: "beta_deg", plot: "branch-plot-beta", label: "sideslip \u03b2 (deg)", name: "beta", height: 300, width: 520 },
];

/**
 * Split each curve into runs of equal stability, one plot series per run
 * (colour = curve, line style = stability), plus point-less series that
 * only make the legend of the three styles.
 */
export function branchSeries(report, key, opts = {}) {
  const series = [];
  const seen = new Set();
  report.curves.forEach((curve, ci) => {
    let run = null;
    const runs = [];
    for (const pt of curve.points) {
      const x = pt.control_deg;
      const y = pt[key];
      seen.add(pt.stability);
      if (!run || run.stability !== pt.stability) {
        if (run) run.xy.push(x, y); // join the runs at the change
        run = { stability: pt.stability, xy: [x, y] };
        runs.push(run);
      } else {
        run.xy.push(x, y);
      }
    }
    const longest = runs.reduce((a, b) => (!a || b.xy.length > a.xy.length ? b : a), null);
    for (const r of runs) {
      series.push({
        name: "",
        points: new Float64Array(r.xy), // x, y pairs: the module reads them in one copy
        style: opts.style ?? STYLE_OF[r.stability] ?? "solid",
        colour: opts.colour ?? CURVE_COLOURS[ci % CURVE_COLOURS.length],
        label: r === longest ? `${opts.prefix ?? ""}${curve.number}${opts.paperCurves && opts.paperCurves[curve.number] ? ` (paper's ${opts.paperCurves[curve.number]})` : ""}` : null,
      });
    }
  });
  if (!opts.noLegend) {
    for (const st of ["stable", "oscillatory", "divergent"]) {
      if (seen.has(st)) series.push({ name: LEGEND_OF[st], points: [], style: STYLE_OF[st], colour: 6 });
    }
  }
  return series;
}

const SWEPT_SHORT = { aileron: "da", elevator: "de", rudder: "dr" };

/**
 * The settings of a sweep (binding arguments) for file names, e.g.
 * "da0-30_de4" or "de-10-5_dam2_dr1_qr" (issue 25: names say the setting).
 */
export function sweepTag(a) {
  if (!a) return "";
  const c = SWEPT_SHORT[a.swept] ?? a.swept;
  const parts = [`${c}${numTag(a.from_deg)}-${numTag(a.to_deg)}`];
  if (c !== "de") parts.push(`de${numTag(a.de_deg)}`);
  if (c !== "da" && a.da_deg) parts.push(`da${numTag(a.da_deg)}`);
  if (c !== "dr" && a.dr_deg) parts.push(`dr${numTag(a.dr_deg)}`);
  if (a.qr_term) parts.push("qr");
  if (a.gravity) parts.push(`g-${a.gravity}`);
  return parts.join("_");
}

function eigenText(ev) {
  return ev
    .map((e) => (Math.abs(e.im_radps) < 1e-12 ? fmt(e.re_per_s, 3) : `${fmt(e.re_per_s, 3)} ${e.im_radps < 0 ? "\u2212" : "+"} ${fmt(Math.abs(e.im_radps), 3)}i`))
    .join(", ");
}

export class BranchPanel {
  constructor(app) {
    this.app = app;
    this.report = null;
    this.args = null;
    this.trajectory = null;
    this.pinned = null;
    this.paperCurves = null; // { tag, map }: the active case's curve numbers in the paper (cases.js)
    this.first = true;
    this.views = VARS.map(
      (v) => new PlotView($(v.plot), { name: `branch-${v.name}`, onPointer: (e) => this.pointer(v, e) }),
    );
    plotExports(
      $("branch-exports"),
      () => [this.app.label(), "branch", sweepTag(this.args)],
      VARS.map((v, i) => [v.name, this.views[i]]),
      [
        { label: "curves CSV", make: () => this.report && { suffix: "-curves.csv", text: sweepCsv(this.report), type: "text/csv" } },
        { label: "critical inputs CSV", make: () => this.report && { suffix: "-critical.csv", text: criticalCsv(this.report), type: "text/csv" } },
        { id: "branch-export-cycles", hidden: true, label: "limit cycles CSV", make: () => this.report && this.cycles && { suffix: "-cycles.csv", text: cyclesCsv(this.cycles, this.report.swept_control), type: "text/csv" } },
        { label: "JSON", make: () => this.report && { suffix: ".json", text: json({ settings: this.args, result: this.report, ...(this.cycles ? { cycles: this.cycles } : {}) }), type: "application/json" } },
      ],
    );
    // Posted at once, not at the next frame: Lane.latest() already runs only
    // the newest of the requests that arrive while a sweep computes.
    const live = () => this.run();
    const de = $("sw-de");
    const slider = $("sw-de-slider");
    // the slider's range is the box's (it stopped at 10 while the box took 30)
    slider.min = de.min;
    slider.max = de.max;
    slider.addEventListener("input", () => {
      de.value = slider.value;
      live();
    });
    de.addEventListener("input", () => {
      if (Number.isFinite(de.valueAsNumber)) slider.value = String(de.valueAsNumber);
      live();
    });
    $("sw-dr").addEventListener("input", live);
    $("sw-da").addEventListener("input", live);
    $("sw-swept").addEventListener("change", () => this.fixedInputs());
    for (const id of ["sw-swept", "sw-qr", "sw-gravity", "sw-cycles"]) $(id).addEventListener("change", () => this.run());
    $("sweep-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.run();
    });
    $("sw-cancel").addEventListener("click", () => this.app.live.cancel());
    // In an embed the form is folded behind this button (style.css), plot first.
    $("sw-settings-toggle").addEventListener("click", () => {
      const open = $("sweep-form").classList.toggle("open");
      $("sw-settings-toggle").setAttribute("aria-expanded", String(open));
    });
  }

  /** A fixed aileron input only when another control is swept. */
  fixedInputs() {
    $("sw-da-box").hidden = $("sw-swept").value === "aileron";
  }

  /**
   * The form as the sweep request (`api::SweepRequest`, the workspace's
   * "sweep" section): gravity left out for the aircraft file's.
   */
  settings() {
    const s = {
      swept: $("sw-swept").value,
      de_deg: num("sw-de"),
      da_deg: num("sw-da", 0),
      dr_deg: num("sw-dr", 0),
      from_deg: num("sw-from"),
      to_deg: num("sw-to"),
      step_deg: num("sw-step"),
      qr_term: $("sw-qr").checked,
      alpha_range_deg: [num("sw-amin"), num("sw-amax")],
    };
    if ($("sw-gravity").value !== "file") s.gravity = $("sw-gravity").value;
    return s;
  }

  /**
   * Set the form from a sweep request (a workspace's section, a paper case):
   * absent fields keep their inputs, except gravity (absent: the file's).
   */
  applySettings(s) {
    const set = (id, v) => {
      if (v !== undefined && v !== null) $(id).value = String(v);
    };
    set("sw-swept", s.swept);
    set("sw-de", s.de_deg);
    set("sw-de-slider", s.de_deg);
    set("sw-dr", s.dr_deg);
    set("sw-da", s.da_deg);
    set("sw-from", s.from_deg);
    set("sw-to", s.to_deg);
    set("sw-step", s.step_deg);
    set("sw-gravity", s.gravity ?? "file");
    if (Array.isArray(s.alpha_range_deg)) {
      set("sw-amin", s.alpha_range_deg[0]);
      set("sw-amax", s.alpha_range_deg[1]);
    }
    if (typeof s.qr_term === "boolean") $("sw-qr").checked = s.qr_term;
    this.fixedInputs();
  }

  /**
   * The PSS search range of alpha, [lo, hi] in degrees (a new aircraft's own).
   * Shown to 6 decimals, rounded inwards: a range rotated to principal axes
   * (F-16: -11.04916235521023) stays readable and inside a table that forbids
   * extrapolation.
   */
  setAlphaRange([lo, hi]) {
    $("sw-amin").value = String(Math.ceil(lo * 1e6 - 1e-6) / 1e6);
    $("sw-amax").value = String(Math.floor(hi * 1e6 + 1e-6) / 1e6);
    this.ownAlpha = [$("sw-amin").value, $("sw-amax").value];
  }

  /** The alpha range is the aircraft's own (as setAlphaRange showed it). */
  ownAlphaRange() {
    return !!this.ownAlpha && $("sw-amin").value === this.ownAlpha[0] && $("sw-amax").value === this.ownAlpha[1];
  }

  /** The binding's sweep arguments of the current settings (the swept control's fixed value 0). */
  sweepArgs() {
    const s = this.settings();
    if (s.swept === "aileron") s.da_deg = 0;
    return s;
  }

  /**
   * Inputs of the sweep form outside their box's range (issue 25: an
   * elevator of 40 deg was taken silently): [{ input, label, min, max }].
   */
  outOfRange() {
    const bad = [];
    for (const input of $("sweep-form").querySelectorAll("input[type=number]")) {
      if (input.closest("[hidden]")) continue;
      const v = input.valueAsNumber;
      const min = input.min === "" ? -Infinity : Number(input.min);
      const max = input.max === "" ? Infinity : Number(input.max);
      const wrong = input.validity.badInput || (Number.isFinite(v) && (v < min || v > max));
      input.setAttribute("aria-invalid", wrong ? "true" : "false");
      if (wrong) bad.push({ input, label: input.parentElement.textContent.trim(), value: input.value, min, max });
    }
    return bad;
  }

  async run() {
    if (!this.app.hasAircraft()) return;
    const bad = this.outOfRange();
    if (bad.length) {
      const shown = this.args ? " The diagram still shows the last accepted settings." : "";
      setStatus("branch-status", "error", [
        { cls: "err-name", text: "OutOfRange" },
        ` ${bad.map((b) => `${b.label} = ${b.value || "(not a number)"} is outside ${b.min} to ${b.max}`).join("; ")}: not computed.${shown}`,
      ]);
      return;
    }
    const args = this.sweepArgs();
    setStatus("branch-status", "busy", ["Computing the branch diagram\u2026"]);
    $("sw-cancel").disabled = false;
    if (this.first) warmPlots(); // while the worker computes (plots.js)
    const t0 = performance.now();
    let report;
    let cycles;
    try {
      ({ report, cycles } = splitResult(await this.app.live.latest("sweep", sweepMethod(), args)));
    } catch (err) {
      if (err.name === "Superseded") return;
      $("sw-cancel").disabled = true;
      if (err.name === "Cancelled") {
        setStatus("branch-status", "info", ["Cancelled; the diagram shows the last completed computation."]);
        return;
      }
      setStatus("branch-status", "error", errorParts("Branch diagram failed", err));
      return;
    }
    $("sw-cancel").disabled = true;
    if (this.first) performance.mark("jumpcalc:first-sweep-computed");
    this.report = report;
    this.cycles = cycles; // limit cycles (cycles.js), or null
    $("branch-export-cycles").hidden = !cycles; // shown only when there are cycles to export
    this.args = args;
    this.pinned = null;
    this.draw();
    this.app.history.refreshPrediction(); // a run that finished first (a case) said "compute ..."
    const ms = performance.now() - t0;
    const n = report.curves.length;
    setStatus("branch-status", "ok", [
      `${n} curve${n === 1 ? "" : "s"}, ${report.critical.jumps.length} jump(s); computed in ${Math.round(ms)} ms.`,
    ]);
    document.body.dataset.sweep = String(n);
    if (this.first) {
      this.first = false;
      document.body.dataset.firstDiagramMs = String(Math.round(performance.now()));
      // ... and once the frame that shows it is painted (style, layout, raster)
      afterPaint().then(() => (document.body.dataset.firstPaintedMs = String(Math.round(performance.now()))));
    }
    this.app.changed();
  }

  /** What the current diagram predicts for a run at `sim` (its elevator must match). */
  predictedJump(sim) {
    const r = this.report;
    if (!r || r.swept_control !== "da" || !sim || Math.abs(this.args.de_deg - sim.de_deg) > 1e-9 || this.args.qr_term !== sim.qr_term) {
      return "compute the aileron branch diagram at this elevator for a prediction";
    }
    const j = r.critical.jumps[0];
    if (!j) return `no jump of the basic solution for δa in ${this.args.from_deg}..${this.args.to_deg} deg`;
    const stable = j.destinations.filter(([, s]) => s.stability === "stable").map(([n, s]) => `curve ${n}, p = ${fmt(s.p_radps)} rad/s`);
    return `the basic solution ends at δa = ${fmt(j.control_deg)} deg: a jump when the aileron passes it` + (stable.length ? `, to ${stable.join(" or ")}` : ", with no stable destination");
  }

  setTrajectory(t) {
    this.trajectory = t;
    if (this.report) this.draw();
  }

  /**
   * Whether trajectory `t` belongs on the current diagram (issue 25: the
   * time history's run at another elevator read as an extra branch): not in
   * an embed, and only when the run held every control but the swept one at
   * the diagram's value, with the same qr term. Returns null or why not.
   */
  foreignTrajectory(t) {
    const a = this.args;
    const c = this.report.swept_control;
    if (this.app.workspace && this.app.workspace.embed) return "embed";
    if (!t || !t.held || t.qr_term !== a.qr_term) return "settings";
    for (const k of ["da", "de", "dr"]) {
      if (k === c) continue;
      const want = a[`${k}_deg`] ?? 0;
      const [lo, hi] = t.held[k];
      if (Math.abs(lo - want) > 1e-9 || Math.abs(hi - want) > 1e-9) return `${k}`;
    }
    return null;
  }

  draw() {
    const r = this.report;
    const a = this.args;
    const c = r.swept_control;
    const fixed = c === "de" ? `\u03b4a = ${a.da_deg} deg` : `\u03b4e = ${a.de_deg} deg${c === "dr" && a.da_deg ? `, \u03b4a = ${a.da_deg} deg` : ""}`;
    const extra = `${a.dr_deg && c !== "dr" ? `, \u03b4r = ${a.dr_deg} deg` : ""}${a.qr_term ? ", qr term kept" : ""}`;
    VARS.forEach((v, i) => {
      const pc = this.paperCurves && this.paperCurves.tag === sweepTag(a) ? this.paperCurves.map : null;
      const series = branchSeries(r, v.key, { paperCurves: pc }).concat(cycleSeries(this.cycles, v.key));
      const t = this.trajectory;
      if (t && t.control === c && !this.foreignTrajectory(t)) {
        series.push({ name: `simulated trajectory (${t.what})`, points: t.points(v.key), style: "solid", colour: TRAJECTORY_COLOUR });
      }
      this.views[i].render({
        title: i === 0 ? `${shorten(this.app.label(), 120)}: ${fixed}${extra}` : `${v.name} against ${CONTROL_NAME[c]}`,
        x_label: `${CONTROL_NAME[c] ?? c} deflection \u03b4${c.slice(1)} (deg)`,
        y_label: v.label,
        width: v.width,
        height: v.height,
        series,
        ref_lines: [{ y: 0 }],
      });
    });
    this.renderCritical();
    const t = this.trajectory;
    const why = t && t.control === c ? this.foreignTrajectory(t) : null;
    const note = $("branch-trajectory-note");
    note.hidden = !why || why === "embed";
    if (!note.hidden) {
      note.textContent = `The time history (${t.what}) is not drawn here: it was run at other settings than this diagram's${why.length === 2 ? ` (\u03b4${why.slice(1)} differs)` : ""}.`;
    }
    document.body.dataset.trajectoryShown = t && t.control === c && !why ? "1" : "0";
  }

  /** Nearest branch point (in pixels of view i) to the pointer, or null. */
  nearest(v, view, e) {
    let best = null;
    for (const curve of this.report.curves) {
      for (const p of curve.points) {
        const q = view.toPixels(p.control_deg, p[v.key]);
        const d = Math.hypot(q.px - e.px, q.py - e.py);
        if (!best || d < best.d) best = { d, curve, p };
      }
    }
    const orbit = nearestOrbit(this.cycles, v.key, view, e);
    if (orbit && (!best || orbit.d < best.d)) best = orbit;
    return best && best.d < 25 ? best : null;
  }

  pointer(v, e) {
    if (!this.report) return;
    const view = this.views[VARS.indexOf(v)];
    if (!e) {
      if (!this.pinned) this.showPoint(null);
      return;
    }
    const hit = this.nearest(v, view, e);
    if (e.click) this.pinned = hit;
    if (e.click || !this.pinned) this.showPoint(hit);
  }

  showPoint(hit) {
    const box = $("branch-readout");
    VARS.forEach((v, i) => this.views[i].mark(hit ? hit.p.control_deg : null, hit ? hit.p[v.key] : null));
    if (!hit) {
      box.hidden = true;
      return;
    }
    const p = hit.p;
    const c = this.report.swept_control;
    box.hidden = false;
    if (hit.orbit) return box.replaceChildren(...orbitReadout(hit, `\u03b4${c.slice(1)}`));
    box.replaceChildren(
      el("strong", { textContent: `Curve ${hit.curve.number}${hit.curve.basic ? " (basic)" : ""} at \u03b4${c.slice(1)} = ${fmt(p.control_deg)} deg: ` }),
      `p = ${fmt(p.p_radps, 3)}, q = ${fmt(p.q_radps, 3)}, r = ${fmt(p.r_radps, 3)} rad/s; \u03b1 = ${fmt(p.alpha_deg)} deg, \u03b2 = ${fmt(p.beta_deg)} deg; ${p.stability}` +
        `${p.potential_attractor ? " (potential attractor)" : ""}. Eigenvalues (1/s): ${eigenText(p.eigenvalues)}.` +
        `${this.pinned ? " (kept; click elsewhere to release)" : ""}`,
    );
  }

  renderCritical() {
    const report = this.report;
    const c = CONTROL_NAME[report.swept_control] ?? report.swept_control;
    const sym = `\u03b4${report.swept_control.slice(1)}`;
    const items = [];
    report.critical.jumps.forEach((j, index) => {
      const dests = j.destinations
        .map(([n, s]) => `curve ${n} (p = ${fmt(s.p_radps)} rad/s, \u03b1 = ${fmt(s.alpha_deg, 1)} deg, ${s.stability})`)
        .join("; ");
      const cycle = jumpCycleText(this.cycles, index, sym); // a stable limit cycle there (cycles.js)
      items.push(
        `Jump at ${sym} = ${fmt(j.control_deg)} deg: the basic solution ends (p = ${fmt(j.basic_at_fold.p_radps)} rad/s)` +
          (dests ? `; candidate destinations: ${dests}` : cycle ? "" : "; no stable destination found") +
          cycle,
      );
    });
    if (report.critical.jumps.length === 0) items.push(`No jump of the basic solution in this ${c} range.`);
    const ca = report.critical.closest_approach;
    if (ca) {
      items.push(`Closest approach of the basic solution to another PSS: curve ${ca.other_curve} at ${sym} = ${fmt(ca.control_deg)} deg (distance ${fmt(ca.distance, 3)}).`);
    }
    for (const s of report.critical.stability_changes) {
      items.push(`Stability change on curve ${s.curve} at ${sym} = ${fmt(s.control_deg)} deg: ${s.from} \u2192 ${s.to}${s.frequency_radps ? ` (${fmt(s.frequency_radps)} rad/s)` : ""}.`);
    }
    for (const f of report.critical.folds) {
      items.push(`Fold at ${sym} = ${fmt(f.control_deg)} deg (curves ${f.curves[0]} and ${f.curves[1]}, ${f.kind.replaceAll("_", " ")}).`);
    }
    for (const w of report.warnings) items.push(`Warning: ${w}`);
    $("branch-critical").replaceChildren(...items.map((t) => el("li", { textContent: t })));
    renderCycles(this.cycles, sym);
  }

  clear() {
    this.report = null;
    $("branch-critical").replaceChildren();
  }
}

