// The paper's three cases (issue 5), one click away: each sets the branch
// diagram and the time history to the case, evaluates the paper's statements
// on the active aircraft (in the batch worker) and shows them beside the
// computed results with a verdict.
import { $, el, setStatus, panelJob, download, fileName } from "./dom.js";
import { jc } from "./wasm.js";
import { exportButtons, json } from "./exports.js";
import { sweepTag } from "./branch.js";

/** The one curve number other than the basic curve 1 that `text` names, or null. */
function otherCurve(text) {
  const ns = [...String(text).matchAll(/curve (\d+)/g)].map((m) => Number(m[1])).filter((n) => n !== 1);
  return new Set(ns).size === 1 ? ns[0] : null;
}

/**
 * The paper's curve numbers beside the tool's (issue 25: the paper's
 * "curve 4" is the tool's curve 9): { toolCurve: paperCurve } from the
 * statements where both the paper and the computed result name one curve.
 */
export function paperCurveMap(report) {
  const map = {};
  for (const s of report.statements) {
    const paper = otherCurve(s.paper);
    const here = otherCurve(s.computed);
    if (paper != null && here != null) map[here] = paper;
  }
  return map;
}

function curveNote(s) {
  const paper = otherCurve(s.paper);
  const here = otherCurve(s.computed);
  return paper != null && here != null && paper !== here ? ` [curve ${here} here is the paper's curve ${paper}]` : "";
}

const MARK = { agrees: "\u2713 agrees", close: "\u2248 close", disagrees: "\u2717 disagrees" };

export class CasesPanel {
  constructor(app) {
    this.app = app;
    this.cases = jc.paperCaseList();
    this.report = null;
    const buttons = this.cases.map((c) =>
      el("button", {
        type: "button",
        className: "case-button",
        id: `case-${c.id}`,
        textContent: `${c.title} (Figs. ${c.figures.join(", ")})`,
        on: { click: () => this.open(c.id) },
      }),
    );
    $("case-buttons").replaceChildren(...buttons);
    $("cases-cancel").addEventListener("click", () => this.app.batch.cancel());
  }

  byId(id) {
    return this.cases.find((c) => c.id === id);
  }

  /** Set the page to case `id`, draw it and check the paper's statements. */
  async open(id) {
    const c = this.byId(id);
    if (!c || !this.app.hasAircraft()) return;
    this.app.branch.applySettings({
      swept: "aileron",
      de_deg: c.de_deg,
      dr_deg: 0,
      from_deg: c.sweep.da_from_deg,
      to_deg: c.sweep.da_to_deg,
      step_deg: c.sweep.da_step_deg,
      qr_term: c.sweep.qr_term,
      alpha_range_deg: c.sweep.alpha_range_deg,
    });
    this.active = id;
    for (const other of this.cases) {
      const b = $(`case-${other.id}`);
      b.classList.toggle("active", other.id === id);
      b.setAttribute("aria-pressed", other.id === id ? "true" : "false");
    }
    document.body.dataset.activeCase = id;
    this.app.branch.paperCurves = null; // until the verdicts say which curve is the paper's
    this.app.branch.run();
    if (c.scenarios.length) this.scenario(c, c.scenarios[0], { scroll: false });
    // bring what the click produces into view: the diagram it sets
    $("branch-panel").scrollIntoView({ block: "start" });
    const report = await panelJob(
      { status: "cases-status", run: `case-${id}`, cancel: "cases-cancel" },
      { busy: `Checking the paper's statements for ${c.title}\u2026`, failed: "Case evaluation failed" },
      () => this.app.batch.run("cases", { ids: [id] }),
    );
    if (!report) return;
    this.report = report[0];
    this.render(c, this.report);
    const map = paperCurveMap(this.report);
    if (Object.keys(map).length) {
      this.app.branch.paperCurves = { tag: sweepTag(this.app.branch.sweepArgs()), map };
      if (this.app.branch.report) this.app.branch.draw();
    }
    document.body.dataset.case = id;
    this.app.changed();
  }

  /** The case whose elevator is `de_deg` (a permalink to the cases view), if any. */
  openMatching(de_deg) {
    const c = this.cases.find((x) => Math.abs(x.de_deg - de_deg) < 1e-9);
    if (c) this.open(c.id);
  }

  scenario(c, s, { scroll = true } = {}) {
    this.app.history.applySettings({ de_deg: c.de_deg, schedule: s.schedule, t_end_s: s.t_end_s, gravity: s.gravity, qr_term: false, verify: true });
    this.app.history.run();
    if (scroll) $("history-panel").scrollIntoView({ block: "start" });
  }

  render(c, r) {
    const t = r.tally;
    setStatus("cases-status", t.disagrees === 0 && t.close === 0 ? "ok" : "info", [
      `${r.title} on ${r.aircraft}: ${t.agrees} of the paper's statements agree, ${t.close} close, ${t.disagrees} disagree.` +
        (r.errors.length ? ` Could not compute: ${r.errors.join("; ")}` : ""),
    ]);
    const head = el("tr", {}, ...["", "figure", "the paper says", "computed here", "verdict"].map((h) => el("th", { textContent: h })));
    const rows = r.statements.map((s) =>
      el(
        "tr",
        { dataset: { verdict: s.verdict, statement: s.id } },
        el("td", { textContent: s.id }),
        el("td", { textContent: s.figure }),
        el("td", { className: "quote", textContent: s.paper }),
        el("td", { textContent: s.computed + curveNote(s), title: s.detail || "" }),
        el("td", { className: `verdict ${s.verdict}`, textContent: MARK[s.verdict] ?? s.verdict }),
      ),
    );
    const table = el("table", { className: "table cases-table" }, el("thead", {}, head), el("tbody", {}, ...rows));
    const scen = el(
      "p",
      { className: "hint" },
      "The paper's time histories: ",
      ...c.scenarios.map((s) =>
        el("button", { type: "button", className: "link", textContent: `Fig. ${s.figure}: ${s.title}`, on: { click: () => this.scenario(c, s) } }),
      ),
    );
    const bar = el("div", { className: "exports" });
    exportButtons(bar, [{ label: "verdicts JSON", run: () => download(fileName([r.aircraft, "case", c.id, "verdicts"], ".json"), json(r), "application/json") }]);
    $("cases-result").replaceChildren(
      el("p", { className: "hint", textContent: "The default aircraft is a reconstruction of the paper's fighter: \u201cagrees\u201d means the reconstruction reproduces the statement within the stated tolerance (hover a computed result for the detail)." }),
      table,
      scen,
      bar,
    );
  }
}
