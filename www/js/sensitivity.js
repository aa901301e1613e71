// Sensitivity of the critical input to every parameter (issue 8), ranked.
import { $, el, setStatus, fmt, panelJob } from "./dom.js";
import { PlotView } from "./plots.js";
import { plotExports, sensitivityCsv, json } from "./exports.js";
import { sweepTag } from "./branch.js";
import { paramLabel } from "./params.js";

const SHOWN = 12;

export class SensitivityPanel {
  constructor(app) {
    this.app = app;
    this.result = null;
    this.args = null;
    this.view = new PlotView($("sens-plot"), { name: "sensitivity" });
    plotExports($("sens-exports"), () => [this.app.label(), "sensitivity", sweepTag(this.args)], [["chart", this.view]], [
      { label: "CSV", make: () => this.result && { suffix: ".csv", text: sensitivityCsv(this.result), type: "text/csv" } },
      { label: "JSON", make: () => this.result && { suffix: ".json", text: json({ settings: this.args, result: this.result }), type: "application/json" } },
    ]);
    $("sens-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.run();
    });
    $("sens-cancel").addEventListener("click", () => this.app.batch.cancel());
  }

  async run() {
    if (!this.app.hasAircraft()) return;
    const args = this.app.branch.sweepArgs();
    const s = await panelJob(
      { status: "sens-status", run: "sens-run", cancel: "sens-cancel" },
      { busy: "Locating the fold and differentiating\u2026", failed: "Sensitivity failed" },
      () => this.app.batch.run("sensitivity", args),
    );
    if (!s) return;
    this.result = s;
    this.args = args;
    this.draw();
    setStatus("sens-status", "ok", [
      `Critical ${s.swept_control} = ${fmt(s.critical_deg, 3)} deg (fold of the basic solution at \u03b1 = ${fmt(s.alpha_at_fold_deg)} deg, p = ${fmt(s.p_at_fold_radps)} rad/s)` +
        `${s.fold_at_breakpoint ? "; the fold sits on a table breakpoint, so derivatives of curves with a kink there are one-sided" : ""}.`,
    ]);
    document.body.dataset.sensitivity = String(s.entries.length);
    this.app.changed();
  }

  draw() {
    const s = this.result;
    const top = s.entries.slice(0, SHOWN);
    const n = top.length;
    const cells = top.map((e, i) => ({ x: e.dcrit_deg_per_unit / 2, y: n - i, w: Math.abs(e.dcrit_deg_per_unit), h: 0.7, shade: e.dcrit_deg_per_unit >= 0 ? 1 : 3 }));
    const series = top.map((e, i) => ({ name: "", points: [[e.dcrit_deg_per_unit, n - i]], colour: 6, label: paramLabel(e.parameter) }));
    const m = Math.max(1e-9, ...top.map((e) => Math.abs(e.dcrit_deg_per_unit)));
    this.view.render({
      title: `d(critical ${s.swept_control})/d(ln parameter): the ${n} largest`,
      x_label: `change of the critical input (deg per unit relative change)`,
      y_label: "rank (top = largest)",
      width: 900,
      height: 80 + 28 * n,
      x_range: [-1.2 * m, 1.6 * m],
      y_range: [0.3, n + 0.7],
      cells,
      shade_names: [
        { shade: 1, name: "raises the critical input" },
        { shade: 3, name: "lowers it" },
      ],
      series,
    });
    const body = $("sens-table").tBodies[0];
    body.replaceChildren(
      ...s.entries.map((e) =>
        el("tr", {}, el("td", { textContent: paramLabel(e.parameter), title: e.parameter }), el("td", { textContent: fmt(e.dcrit_deg_per_unit, 4) }), el("td", { textContent: e.fd_dcrit_deg_per_unit == null ? "" : fmt(e.fd_dcrit_deg_per_unit, 4) })),
      ),
    );
    $("sens-table").hidden = false;
  }
}
