// Compare the active aircraft (A) with a variant or another aircraft (B) on
// the same axes, and list the change of every critical input (issue 8).
import { $, el, setStatus, fmt, numTag, shorten, panelJob } from "./dom.js";
import { jc } from "./wasm.js";
import { PlotView } from "./plots.js";
import { branchSeries, sweepTag, CONTROL_NAME } from "./branch.js";
import { plotExports, comparisonCsv, json } from "./exports.js";
import { paramLabel } from "./params.js";

/** B's curves: indigo, a colour the A curves never use (branch.js CURVE_COLOURS). */
const B_COLOUR = 8;

export class ComparePanel {
  constructor(app) {
    this.app = app;
    this.result = null;
    this.args = null;
    this.view = new PlotView($("cmp-plot"), { name: "compare" });
    plotExports($("cmp-exports"), () => [this.app.label(), "compare", sweepTag(this.args), this.bTag()], [["diagram", this.view]], [
      { label: "changes CSV", make: () => this.result && { suffix: ".csv", text: comparisonCsv(this.result.comparison), type: "text/csv" } },
      { label: "JSON", make: () => this.result && { suffix: ".json", text: json({ settings: this.args, result: this.result }), type: "application/json" } },
    ]);
    const params = $("cmp-param");
    params.replaceChildren(...jc.parameterNames().map((n) => el("option", { value: n, textContent: paramLabel(n) })));
    params.value = "yaw.beta";
    $("cmp-preset").replaceChildren(...jc.presetNames().map((n) => el("option", { value: n, textContent: n })));
    $("cmp-kind").addEventListener("change", () => this.kind());
    $("cmp-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.run();
    });
    $("cmp-cancel").addEventListener("click", () => this.app.batch.cancel());
    this.kind();
  }

  /** What B is, for file names and the legend: "yaw.beta-x1.2" or the preset's name. */
  bTag() {
    const b = this.args && this.args.b;
    if (!b) return "";
    return b.scaled ? `${b.scaled.parameter}-x${numTag(b.scaled.factor)}` : b.preset;
  }

  kind() {
    const scaled = $("cmp-kind").value === "scaled";
    $("cmp-param-box").hidden = !scaled;
    $("cmp-factor-box").hidden = !scaled;
    $("cmp-preset-box").hidden = scaled;
  }

  settings() {
    return { kind: $("cmp-kind").value, parameter: $("cmp-param").value, factor: $("cmp-factor").valueAsNumber, preset: $("cmp-preset").value };
  }

  applySettings(s) {
    if (s.kind) $("cmp-kind").value = s.kind;
    if (s.parameter) $("cmp-param").value = s.parameter;
    if (Number.isFinite(s.factor)) $("cmp-factor").value = String(s.factor);
    if (s.preset) $("cmp-preset").value = s.preset;
    this.kind();
  }

  async run() {
    if (!this.app.hasAircraft()) return;
    const s = this.settings();
    const source =
      s.kind === "scaled" ? { ...this.app.source(), scale: { parameter: s.parameter, factor: s.factor } } : { preset: s.preset };
    const args = this.app.branch.sweepArgs();
    let nameB;
    const r = await panelJob(
      { status: "cmp-status", run: "cmp-run", cancel: "cmp-cancel" },
      { busy: "Computing both diagrams\u2026", failed: "Comparison failed" },
      async () => {
        nameB = await this.app.batch.setAircraft("b", source);
        return this.app.batch.run("compare", args);
      },
    );
    if (!r) return;
    this.result = { ...r, name_a: this.app.label(), name_b: nameB };
    this.args = { ...args, b: source.scale ? { scaled: source.scale } : { preset: s.preset } };
    this.draw();
    const c = r.comparison;
    setStatus("cmp-status", "ok", [`A: ${c.curves_a} curves, B: ${c.curves_b} curves.${c.warnings.length ? ` Warnings: ${c.warnings.join("; ")}` : ""}`]);
    document.body.dataset.compare = String(c.jumps.length);
    this.app.changed();
  }

  draw() {
    const { a, b, comparison: c, name_a: na, name_b: nb } = this.result;
    // A in colours, B in indigo; both keep their stability's line style
    // (solid stable, dashed oscillatory, dotted divergent), so B's stability shows.
    const bs = this.args.b && this.args.b.scaled;
    const what = bs ? `${paramLabel(bs.parameter)} \u00d7 ${bs.factor}` : "";
    const series = [
      ...branchSeries(a, "p_radps", { noLegend: true, prefix: "A" }),
      ...branchSeries(b, "p_radps", { noLegend: true, colour: B_COLOUR, prefix: "B" }),
      { name: `A: ${shorten(na, 40)}`, points: [], style: "solid", colour: 0 },
      { name: `B: ${shorten(nb, 40)}${what ? `, ${what}` : ""}`, points: [], style: "solid", colour: B_COLOUR },
      ...branchSeries({ curves: [...a.curves, ...b.curves] }, "p_radps").filter((s) => s.name),
    ];
    const sc = a.swept_control;
    this.view.render({
      title: `A against B at \u03b4e = ${this.args.de_deg} deg`,
      x_label: `${CONTROL_NAME[sc]} deflection (deg)`,
      y_label: "roll rate p (rad/s)",
      width: 900,
      height: 440,
      series,
      ref_lines: [{ y: 0 }],
    });
    const rows = [];
    for (const list of [c.jumps, c.folds, c.stability_changes]) {
      for (const x of list) {
        rows.push(el("tr", {}, el("td", { textContent: x.what }), el("td", { textContent: x.a_deg == null ? "\u2014" : fmt(x.a_deg, 3) }), el("td", { textContent: x.b_deg == null ? "\u2014" : fmt(x.b_deg, 3) }), el("td", { textContent: x.change_deg == null ? "" : fmt(x.change_deg, 3) })));
      }
    }
    $("cmp-table").tBodies[0].replaceChildren(...rows);
    $("cmp-table").hidden = rows.length === 0;
  }
}
