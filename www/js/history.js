// The time-history panel: a control schedule from the symmetric trim,
// integrated with the full equations (A1)-(A7) in the worker; the predicted
// PSS levels at the final controls overlaid; optionally the prediction-
// versus-simulation verdict; the trajectory handed to the branch diagram.
import { $, el, setStatus, errorParts, fmt, num, numTag } from "./dom.js";
import { PlotView } from "./plots.js";
import { plotExports, historyCsv, json } from "./exports.js";

const SCENARIOS = {
  fig7: { de_deg: 4, schedule: "0:da=18;5:da=24", t_end_s: 30, gravity: "varying" },
  step: { schedule: "1:da=25", t_end_s: 20 },
  ramp: { schedule: "1:da=0..30@30", t_end_s: 32 },
};

const MAX_OVERLAY_POINTS = 4000;

/** The (x, y) pairs of two sample columns, flat, at most `max` of them. */
function pairs(xs, ys, max = Infinity) {
  const n = xs.length;
  const stride = Math.max(1, Math.ceil(n / max));
  const out = [];
  for (let i = 0; i < n; i += stride) out.push(xs[i], ys[i]);
  if (n && (n - 1) % stride) out.push(xs[n - 1], ys[n - 1]);
  return new Float64Array(out); // x, y pairs: the plot binding reads them in one copy
}

/** A run's settings for file names, e.g. "de4_1-da-25_t20". */
function historyTag(a) {
  if (!a) return "";
  return [`de${numTag(a.de_deg)}`, a.schedule, `t${numTag(a.t_end_s)}`, a.qr_term ? "qr" : "", a.gravity ? `g-${a.gravity}` : ""].filter(Boolean).join("_");
}

export class HistoryPanel {
  constructor(app) {
    this.app = app;
    this.run_ = null;
    this.args = null;
    this.views = {
      p: new PlotView($("history-plot"), { name: "history-p" }),
      angles: new PlotView($("history-plot-2"), { name: "history-angles" }),
      more: new PlotView($("history-plot-3"), { name: "history-more" }),
      attitude: new PlotView($("history-plot-4"), { name: "history-attitude" }),
    };
    plotExports(
      $("history-exports"),
      () => [this.app.label(), "history", historyTag(this.args)],
      [["p", this.views.p], ["angles", this.views.angles], ["rates", this.views.more], ["attitude", this.views.attitude]],
      [
        { label: "CSV", make: () => this.run_ && { suffix: ".csv", text: historyCsv(this.run_), type: "text/csv" } },
        { label: "JSON", make: () => this.run_ && { suffix: ".json", text: json({ settings: this.args, result: this.run_ }), type: "application/json" } },
      ],
    );
    $("sim-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.run();
    });
    $("sim-cancel").addEventListener("click", () => this.app.batch.cancel());
    $("sim-fig7").addEventListener("click", () => this.scenario("fig7"));
    $("sim-step").addEventListener("click", () => this.scenario("step"));
    $("sim-ramp").addEventListener("click", () => this.scenario("ramp"));
    $("sim-overlay").addEventListener("change", () => this.overlay());
  }

  scenario(name) {
    this.applySettings(SCENARIOS[name]);
    this.run();
  }

  /**
   * The form as the time-history request (`api::SimulateRequest`; the
   * workspace's "sim" section but for `verify`): gravity left out for the
   * aircraft file's.
   */
  settings() {
    const s = {
      de_deg: num("sim-de"),
      schedule: $("sim-schedule").value,
      t_end_s: num("sim-end"),
      qr_term: $("sim-qr").checked,
      verify: $("sim-verify").checked,
    };
    if ($("sim-gravity").value !== "file") s.gravity = $("sim-gravity").value;
    return s;
  }

  /** Set the form from a request (a scenario, a paper case, a workspace's section): absent fields keep their inputs. */
  applySettings(s) {
    if (s.de_deg !== undefined) $("sim-de").value = String(s.de_deg);
    if (typeof s.schedule === "string") $("sim-schedule").value = s.schedule;
    if (s.t_end_s !== undefined) $("sim-end").value = String(s.t_end_s);
    if (s.gravity) $("sim-gravity").value = s.gravity;
    if (typeof s.qr_term === "boolean") $("sim-qr").checked = s.qr_term;
    if (typeof s.verify === "boolean") $("sim-verify").checked = s.verify;
  }

  async run() {
    if (!this.app.hasAircraft()) return;
    const s = this.settings();
    const args = s;
    setStatus("history-status", "busy", [s.verify ? "Simulating and comparing with the PSS\u2026" : "Simulating\u2026"]);
    $("sim-cancel").disabled = false;
    const t0 = performance.now();
    let run;
    let finalPss;
    try {
      // The batch lane: a long run must not hold up the live branch diagram.
      run = await this.app.batch.run("simulate", args);
      // The PSS of the final controls: the verification has them already.
      finalPss = run.verification ? run.verification.final_pss : await this.app.batch.run("findAll", this.finalControls(run, s.qr_term));
    } catch (err) {
      $("sim-cancel").disabled = true;
      if (err.name === "Cancelled") setStatus("history-status", "info", ["Simulation cancelled."]);
      else setStatus("history-status", "error", errorParts("Simulation failed", err));
      return;
    }
    $("sim-cancel").disabled = true;
    this.run_ = run;
    this.args = args;
    this.draw(run, finalPss, s);
    const ms = performance.now() - t0;
    const stable = finalPss.states.filter((x) => x.stability === "stable");
    const trim = run.trim ? ` Trim: \u03b1 = ${fmt(run.trim.alpha_deg)} deg.` : "";
    setStatus("history-status", run.status === "finished" ? "ok" : "error", [
      `Run ${run.status.replaceAll("_", " ")} at t = ${fmt(run.t_stop_s)} s (${run.stats.steps} steps, ${Math.round(ms)} ms).${trim} ` +
        `${finalPss.count} PSS at the final controls, ${stable.length} stable.`,
    ]);
    this.renderVerification(run.verification);
    document.body.dataset.sim = run.status;
    this.overlay();
    this.app.changed();
  }

  /** The controls at the end of a run, as `findAll` arguments. */
  finalControls(run, qr_term) {
    const n = run.samples.t_s.length;
    const last = (k) => (n ? run.samples[k][n - 1] : 0);
    return { de_deg: last("de_deg"), da_deg: last("da_deg"), dr_deg: last("dr_deg"), qr_term };
  }

  draw(run, finalPss, s) {
    const smp = run.samples;
    const col = (k) => pairs(smp.t_s, smp[k]);
    const stable = finalPss.states.filter((x) => x.stability === "stable");
    const what = `\u03b4e = ${s.de_deg} deg, ${s.schedule}${s.gravity === "constant" ? ", constant gravity" : ""}`;
    this.views.p.render({
      title: `Roll rate: ${what}`,
      x_label: "time (s)",
      y_label: "roll rate p (rad/s)",
      width: 900,
      height: 320,
      series: [{ name: "p", points: col("p_radps"), style: "solid", colour: 0 }],
      ref_lines: stable.slice(0, 8).map((x) => ({ y: x.p_radps, label: `stable PSS p = ${fmt(x.p_radps)}` })),
    });
    this.views.angles.render({
      title: `Angles: ${what}`,
      x_label: "time (s)",
      y_label: "angle (deg)",
      width: 900,
      height: 320,
      series: [
        { name: "alpha", points: col("alpha_deg"), style: "solid", colour: 1 },
        { name: "beta", points: col("beta_deg"), style: "dashed", colour: 2 },
        { name: "aileron", points: col("da_deg"), style: "dotted", colour: 6 },
      ],
      ref_lines: stable.slice(0, 4).map((x) => ({ y: x.alpha_deg, label: `stable PSS \u03b1 = ${fmt(x.alpha_deg, 1)}` })),
    });
    // The attitude has a plot of its own: phi/100 on the rates' axis flattened them.
    this.views.more.render({
      title: `Pitch and yaw rates, load factor: ${what}`,
      x_label: "time (s)",
      y_label: "q, r (rad/s); n_z (g)",
      width: 900,
      height: 320,
      series: [
        { name: "q (rad/s)", points: col("q_radps"), style: "solid", colour: 3 },
        { name: "r (rad/s)", points: col("r_radps"), style: "dashed", colour: 4 },
        { name: "n_z (g)", points: col("nz_g"), style: "dotted", colour: 6 },
      ],
      ref_lines: [{ y: 0 }],
    });
    this.views.attitude.render({
      title: `Attitude: ${what}`,
      x_label: "time (s)",
      y_label: "angle (deg)",
      width: 900,
      height: 320,
      series: [
        { name: "bank \u03c6 (deg)", points: col("phi_deg"), style: "solid", colour: 5 },
        { name: "pitch \u03b8 (deg)", points: col("theta_deg"), style: "dashed", colour: 0 },
      ],
      ref_lines: [{ y: 0 }],
    });
  }

  /** Redraw the verification's prediction (the diagram it refers to has changed). */
  refreshPrediction() {
    if (this.run_ && this.run_.verification) this.renderVerification(this.run_.verification);
  }

  renderVerification(v) {
    const box = $("history-verify");
    if (!v) {
      box.hidden = true;
      return;
    }
    const outcome = {
      near_pss: "settled near a PSS of the final controls",
      not_near_pss: "settled, but not near any PSS of the final controls",
      oscillating: "bounded but not settled (oscillating)",
      diverging: "diverging, or stopped on an event",
    };
    const predicted = this.app.branch.predictedJump(this.args);
    const rows = [
      ["PSS prediction", predicted],
      ["Simulation", outcome[v.outcome] ?? v.outcome_label],
      ["Jump time", v.jump_time_s != null ? `${fmt(v.jump_time_s)} s` : "no jump"],
      ["Settled on", v.settled ? `p = ${fmt(v.settled.p_radps, 3)} rad/s, \u03b1 = ${fmt(v.settled.alpha_deg)} deg, \u03b2 = ${fmt(v.settled.beta_deg)} deg (${v.settled.stability})` : "no PSS (still moving at the end)"],
      ["Stayed on the starting branch", v.settled_on_starting_branch ? "yes: no jump" : "no"],
      ["PSS at the final controls", `${v.final_pss.count}, of which ${v.final_pss.stable_count} stable`],
    ];
    // a periodic end state and the limit cycle shot from it (src/sim/periodic.rs)
    if (v.cycle_text) rows.push(["Limit cycle", v.cycle_text]);
    box.hidden = false;
    box.replaceChildren(
      el("h3", { textContent: "Prediction versus simulation" }),
      el("dl", {}, ...rows.flatMap(([k, t]) => [el("dt", { textContent: k }), el("dd", { textContent: t })])),
    );
    box.dataset.outcome = v.outcome;
    box.dataset.cycle = v.cycle ? (v.cycle.agrees ? "agrees" : "disagrees") : "";
  }

  /** Hand the trajectory (swept control against p, alpha, beta) to the branch diagram. */
  overlay() {
    const on = $("sim-overlay").checked && this.run_;
    if (!on) {
      this.app.branch.setTrajectory(null);
      return;
    }
    const smp = this.run_.samples;
    const control = this.app.branch.report ? this.app.branch.report.swept_control : "da";
    const range = (k) => {
      const col = smp[`${k}_deg`];
      let lo = Infinity;
      let hi = -Infinity;
      for (const v of col) {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
      return col.length ? [lo, hi] : [NaN, NaN];
    };
    this.app.branch.setTrajectory({
      control,
      // the controls' ranges over the run: the diagram draws it only where
      // every control but its swept one was held at the diagram's value
      held: { da: range("da"), de: range("de"), dr: range("dr") },
      qr_term: this.args.qr_term,
      what: `\u03b4e = ${this.args.de_deg} deg, ${this.args.schedule}`,
      points: (key) => pairs(smp[`${control}_deg`], smp[key], MAX_OVERLAY_POINTS),
    });
  }
}
