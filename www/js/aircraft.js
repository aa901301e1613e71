// The aircraft panel: presets, JSON and CSV files (open or drop), the CSV
// metadata form, the summary and the derivative plots (the paper's Figs. 1-2).
// A file that fails to load changes nothing: the previous aircraft stays.
import { $, el, setStatus, errorParts, shorten, download } from "./dom.js";
import { SAMPLE_CSV, SAMPLE_NAME, SAMPLE_META } from "./sample.js";
import { jc } from "./wasm.js";
import { makeAircraft } from "./jobs.js";
import { PlotView } from "./plots.js";
import { plotExports, csv } from "./exports.js";

export const MAX_FILE_BYTES = 5 * 1024 * 1024;

const GROUPS = {
  lateral: [["l_b", "l_beta (dihedral effect)"], ["n_b", "n_beta (weathercock)"]],
  roll: [["l_b", "l_beta"], ["l_p", "l_p (roll damping)"], ["l_r", "l_r"], ["l_da", "l_da (aileron power)"]],
  yaw: [["n_b", "n_beta"], ["n_p", "n_p"], ["n_r", "n_r (yaw damping)"], ["n_da", "n_da (adverse yaw)"]],
  pitch: [["m0", "m0 (pitching moment at zero rates)"], ["m_q", "m_q"], ["m_de", "m_de"]],
  force: [["z0", "z0"], ["z_de", "z_de"], ["y_b", "y_beta"]],
};
const UNITS = { lateral: "1/s^2", roll: "1/s^2 and 1/s", yaw: "1/s^2 and 1/s", pitch: "1/s^2 and 1/s", force: "1/s" };

/**
 * Coefficients the analysis cannot do without: trim needs CZ (or CL), Cm and
 * Cmde, the PSS roll and yaw balance Clb, Clp, Cnb, Cnr and the aileron's
 * Clda. A file without one loads with it as zero; the page says so at once.
 */
const NEEDED = ["CZ", "Cm", "Cmde", "Cmq", "Clb", "Clp", "Cnb", "Cnr", "Clda", "pitch.m0", "pitch.de", "pitch.q", "roll.beta", "roll.p", "roll.da", "yaw.beta", "yaw.r"];

/** The needed coefficients a summary's notes say were taken as zero. */
export function missingNeeded(summary) {
  const out = [];
  for (const n of summary.notes || []) {
    const m = /^taken as zero \(not given\): (.*)$/.exec(n);
    if (m) for (const name of m[1].split(/,\s*/)) if (NEEDED.includes(name)) out.push(name);
  }
  return out;
}

/**
 * Geometry for checking a table as soon as it is chosen, before the form is
 * filled: any physically valid values do (the checks of the table's own
 * columns and rows do not depend on them).
 */
const CHECK_META = { S_ft2: 530, b_ft: 38.67, cbar_ft: 16.04, weight_lb: 38894, Ix_slugft2: 24960, Iy_slugft2: 122186, Iz_slugft2: 139800, V_fps: 870, qbar_psf: 175 };

const CSV_FIELDS = ["S_ft2", "b_ft", "cbar_ft", "weight_lb", "Ix_slugft2", "Iy_slugft2", "Iz_slugft2", "Ixz_slugft2", "V_fps", "qbar_psf"];

export class AircraftPanel {
  constructor(app) {
    this.app = app;
    this.pendingCsv = null;
    this.derivs = null;
    this.view = new PlotView($("derivs-plot"), { name: "derivatives" });
    plotExports($("derivs-exports"), () => [this.app.label(), "derivatives", $("derivs-group").value], [["plot", this.view]], [
      { label: "CSV", make: () => this.derivs && { suffix: ".csv", text: this.derivativesCsv(), type: "text/csv" } },
    ]);
    $("derivs-group").addEventListener("change", () => this.drawDerivatives());

    const select = $("preset");
    select.replaceChildren(
      el("option", { value: "", textContent: "(from file)", disabled: true }),
      ...jc.presetNames().map((n) => el("option", { value: n, textContent: n })),
    );
    select.addEventListener("change", () => {
      if (select.value) this.app.load({ preset: select.value }, `built-in "${select.value}"`);
    });
    const input = $("file");
    input.addEventListener("change", async () => {
      await this.openFile(input.files && input.files[0]);
      input.value = "";
    });
    $("csv-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.importCsv();
    });
    $("csv-cancel").addEventListener("click", () => {
      this.pendingCsv = null;
      $("csv-form").hidden = true;
    });
    for (const id of ["sample-csv", "help-sample-csv"]) $(id).addEventListener("click", () => download(SAMPLE_NAME, SAMPLE_CSV, "text/csv"));
    $("sample-csv-load").addEventListener("click", () => {
      if (!this.showCsvForm(SAMPLE_CSV, SAMPLE_NAME)) return;
      for (const [k, v] of Object.entries(SAMPLE_META)) $(`csv-${k}`).value = String(v);
    });
  }

  enable() {
    $("preset").disabled = false;
    $("file").disabled = false;
  }

  /** A file from the picker or a drop: JSON aircraft, or CSV (then the form). */
  async openFile(file) {
    if (!file) return;
    const label = `file "${file.name}"`;
    if (file.size > MAX_FILE_BYTES) {
      this.error(`Could not load ${label}`, { name: "FileTooLarge", message: `${file.size} bytes; the limit is ${MAX_FILE_BYTES} bytes` });
      return;
    }
    let text;
    try {
      text = await file.text();
    } catch (err) {
      this.error(`Could not read ${label}`, { name: "FileReadError", message: String(err && err.message) });
      return;
    }
    const looksCsv = /\.csv$/i.test(file.name) || (!/^\s*[{[]/.test(text) && /^[\s\ufeff]*#?[^\n]*alpha/i.test(text));
    if (looksCsv) {
      this.showCsvForm(text, file.name);
      return;
    }
    if (await this.app.load({ text, file_name: file.name }, label)) $("preset").value = "";
  }

  /**
   * Check the table at once (issue 25: errors came only after the form was
   * filled), then show the form for its geometry. Returns whether it showed.
   */
  showCsvForm(text, name) {
    let checked;
    try {
      checked = AircraftPanel.validate({ csv: text, meta: { name, angle_unit: $("csv-angle_unit").value, ...CHECK_META } });
    } catch (err) {
      this.pendingCsv = null;
      $("csv-form").hidden = true;
      this.error(`${name} cannot be imported`, err);
      return false;
    }
    checked.aircraft.free();
    this.pendingCsv = { text, name };
    $("csv-file-name").textContent = name;
    // the form's name is this file's, never the previous one's
    $("csv-name").value = name.replace(/\.csv$/i, "");
    $("csv-form").hidden = false;
    const missing = missingNeeded(checked.summary);
    const check = $("csv-check");
    check.hidden = false;
    if (missing.length) {
      setStatus(check, "warn", [
        { cls: "err-name", text: "Missing coefficients" },
        ` ${missing.join(", ")} ${missing.length === 1 ? "is" : "are"} not in the table and would be taken as zero; the trim and the branch diagram need ${missing.length === 1 ? "it" : "them"}.`,
      ]);
    } else {
      setStatus(check, "ok", ["The table reads: its columns and rows are fine."]);
    }
    setStatus("status", "info", [`${name} is a coefficient table: give its geometry, mass, inertia and flight condition below, then Import.`]);
    $("csv-name").focus();
    return true;
  }

  csvMeta() {
    const meta = {
      name: $("csv-name").value.trim() || "imported aircraft",
      source: `CSV import of ${this.pendingCsv ? this.pendingCsv.name : "a table"} in the jumpcalc page`,
      angle_unit: $("csv-angle_unit").value,
      aileron_sign: Number($("csv-aileron_sign").value),
      interpolation: $("csv-interpolation").value,
    };
    for (const f of CSV_FIELDS) {
      const v = $(`csv-${f}`).valueAsNumber;
      if (Number.isFinite(v)) meta[f] = v;
    }
    return meta;
  }

  async importCsv() {
    if (!this.pendingCsv) return;
    const missing = CSV_FIELDS.filter((f) => f !== "Ixz_slugft2" && !Number.isFinite($(`csv-${f}`).valueAsNumber));
    if (missing.length) {
      this.error(`Could not import ${this.pendingCsv.name}`, { name: "MissingField", message: `give ${missing.join(", ")}` });
      return;
    }
    const meta = this.csvMeta();
    const ok = await this.app.load({ csv: this.pendingCsv.text, meta, file_name: this.pendingCsv.name }, `table "${this.pendingCsv.name}"`);
    if (ok) {
      $("csv-form").hidden = true;
      this.pendingCsv = null;
      $("preset").value = "";
    }
  }

  error(what, err) {
    const parts = errorParts(what, err);
    if (this.app.hasAircraft()) parts.push(`\nStill using the previous aircraft: ${this.app.fullLabel()}.`);
    setStatus("status", "error", parts);
    console.info(`jumpcalc: ${what}: ${err.name}: ${err.message}`);
  }

  /** Validate a source on the main thread: { aircraft, summary } or throws. */
  static validate(source) {
    const aircraft = makeAircraft(jc, source);
    try {
      return { aircraft, summary: aircraft.summary() };
    } catch (err) {
      aircraft.free();
      throw err;
    }
  }

  /** After a load: a missing needed coefficient is a visible warning, not a note in a closed list. */
  warnMissing(summary, label) {
    const missing = missingNeeded(summary);
    if (!missing.length) return false;
    setStatus("status", "warn", [
      `Loaded ${label}, but `,
      { cls: "err-name", text: "missing coefficients" },
      `: ${missing.join(", ")} ${missing.length === 1 ? "is" : "are"} not given and taken as zero; the trim and the branch diagram need ${missing.length === 1 ? "it" : "them"}.`,
    ]);
    return true;
  }

  show(aircraft, summary) {
    $("ac-name").textContent = summary.name;
    $("ac-source").textContent = summary.source || "(not given)";
    const [lo, hi] = summary.alphaRangeDeg;
    const n = (v) => String(Number(v.toFixed(3)));
    $("ac-alpha").textContent =
      `${n(lo)} to ${n(hi)} deg` +
      (summary.tableLimitsDeg ? ` (tables cover ${n(summary.tableLimitsDeg[0])} to ${n(summary.tableLimitsDeg[1])} deg)` : "") +
      (summary.principalAxisRotationDeg != null ? `; principal axes ${n(summary.principalAxisRotationDeg)} deg from body x` : "");
    const notes = [...summary.notes];
    if (summary.fileNotes) notes.unshift(`File notes: ${summary.fileNotes}`);
    if (summary.provenance) notes.unshift(`Provenance: ${summary.provenance}`);
    $("ac-notes").replaceChildren(...notes.map((t) => el("li", { textContent: t })));
    $("ac-notes-count").textContent = String(notes.length);
    $("aircraft-summary").hidden = false;
    this.derivs = aircraft.derivatives(181);
    this.drawDerivatives();
  }

  drawDerivatives() {
    const d = this.derivs;
    if (!d) return;
    const group = $("derivs-group").value;
    const styles = ["solid", "dashed", "dotted", "solid"];
    this.view.render({
      title: `${shorten(this.app.label(), 120)}: ${$("derivs-group").selectedOptions[0].textContent}`,
      x_label: "angle of attack (deg)",
      y_label: `dimensional derivative (${UNITS[group]})`,
      width: 900,
      height: 380,
      series: GROUPS[group].map(([k, name], i) => ({ name, points: d.alphaDeg.map((a, j) => [a, d[k][j]]), style: styles[i], colour: i })),
      ref_lines: [{ y: 0 }],
    });
  }

  derivativesCsv() {
    const d = this.derivs;
    const keys = Object.keys(d).filter((k) => k !== "alphaDeg");
    return csv(["alpha_deg", ...keys], d.alphaDeg.map((a, i) => [a, ...keys.map((k) => d[k][i])]));
  }
}
