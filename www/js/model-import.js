// Model files in the page: a DAVE-ML file (.dml, or .xml with a DAVEfunc root)
// opened or dropped is inspected by the wasm module (its check cases run, the
// geometry it gives and the inputs it lacks listed), then a small form asks
// for the flight condition, mass and inertia and whatever else the file lacks.
// Import reduces it (the same reduction as `jumpcalc import`) to an aircraft
// file, which loads like any JSON aircraft; a file that fails at any step
// leaves the previous aircraft as it was. The form is built here (no markup in
// index.html), with textContent only.
import { $, el, setStatus, download } from "./dom.js";
import { jc } from "./wasm.js";

/** [option name, label, placeholder]; the names are ImportOptions' (and the CLI's, `-` for `_`). */
const FIELDS = [
  ["v_fps", "V (ft/s)", "or Mach"],
  ["mach", "Mach", "or V"],
  ["h_ft", "Altitude (ft)", "or q\u0304"],
  ["qbar_psf", "q\u0304 (lb/ft\u00b2)", "or altitude"],
  ["weight_lb", "Weight (lb)", "required"],
  ["g_fps2", "g (ft/s\u00b2)", "32.174"],
  ["Ix_slugft2", "Ix (slug ft\u00b2)", "required"],
  ["Iy_slugft2", "Iy (slug ft\u00b2)", "required"],
  ["Iz_slugft2", "Iz (slug ft\u00b2)", "required"],
  ["Ixz_slugft2", "Ixz (slug ft\u00b2)", "0"],
  ["S_ft2", "S (ft\u00b2)", "required"],
  ["b_ft", "b (ft)", "required"],
  ["cbar_ft", "c\u0304 (ft)", "required"],
];

/** True when the file is a model file the importers read. */
export function isModelFile(name, text) {
  return /\.(dml|xml)$/i.test(name) && jc.isModelFile(name, text);
}

export class ModelImport {
  /** `panel`: the aircraft panel (its `app`, `error`). */
  constructor(panel) {
    this.panel = panel;
    this.pending = null;
    this.form = null;
    const input = $("file");
    if (!/\.dml/.test(input.accept)) input.accept = `${input.accept},.dml,.xml`;
  }

  /** Inspect a model file and show the form (errors keep the previous aircraft). */
  open(text, name) {
    let info;
    try {
      info = jc.inspectModel(text, name);
    } catch (err) {
      this.panel.error(`Could not read model file "${name}"`, err);
      return;
    }
    this.pending = { text, name, info };
    this.show(info);
    const check = info.notes.find((n) => n.includes("self-check")) || "";
    setStatus("status", info.warnings.length ? "error" : "info", [
      `${name} is a ${info.format} model${check ? ` (${check.replace(/^DAVE-ML self-check: /, "")})` : ""}: give the flight condition, mass and what the file lacks below, then Import.`,
      ...info.warnings.map((w) => `\nWARNING: ${w}`),
    ]);
  }

  build() {
    const form = el("form", { id: "model-form", className: "csv-form", noValidate: true });
    form.addEventListener("submit", (e) => {
      e.preventDefault();
      this.submit();
    });
    $("csv-form").after(form);
    this.form = form;
    return form;
  }

  show(info) {
    const form = this.form || this.build();
    const known = info.known || {};
    const fields = FIELDS.map(([key, label, hint]) => {
      const v = known[key];
      const input = el("input", { id: `model-${key}`, type: "number", step: "any", placeholder: hint });
      if (typeof v === "number") {
        input.value = String(v);
        input.title = "from the file";
      }
      return el("label", {}, `${label} `, input);
    });
    const de0 = el("input", { id: "model-de0_deg", type: "text", value: "trim", size: 6, title: "elevator (deg) at which CZ, Cm and the slopes are taken, or trim (1-g level)" });
    const inputs = info.unsetInputs.map((u) =>
      el("label", { title: u.name }, `${u.id} (${u.units || "nd"}) `, el("input", { type: "number", step: "any", required: true, dataset: { setInput: u.id } })),
    );
    const notes = el("details", {}, el("summary", { textContent: `Reader notes (${info.notes.length})` }), el("ul", {}, ...info.notes.map((n) => el("li", { textContent: n }))));
    form.replaceChildren(
      el("h3", {}, "Import ", el("span", { textContent: info.name })),
      el("p", { className: "hint", textContent: `${info.source}. Alpha rows: ${info.alphaBreakpointsDeg.length} breakpoints of the model. Derivatives by central differences at beta = 0 (every assumption is listed in the loader notes).` }),
      ...info.warnings.map((w) => el("p", { className: "status error", textContent: `WARNING: ${w}` })),
      el(
        "div",
        { className: "params" },
        el("label", {}, "Name ", el("input", { id: "model-name", type: "text", maxLength: 200, value: info.name })),
        ...fields,
        el("label", {}, "Elevator of the linearisation ", de0),
        ...inputs,
        el("button", { id: "model-import", type: "submit", textContent: "Import" }),
        el("button", { id: "model-cancel", type: "button", className: "secondary", textContent: "Cancel", on: { click: () => this.hide() } }),
      ),
      notes,
    );
    form.hidden = false;
    $("model-v_fps").focus();
  }

  /** A button that saves the reduced aircraft as a jumpcalc aircraft file. */
  offerSave(text, fileName, name) {
    let bar = document.getElementById("model-save");
    if (!bar) {
      bar = el("p", { id: "model-save", className: "hint" });
      (this.form || $("csv-form")).after(bar);
    }
    bar.replaceChildren(
      el("button", { id: "model-save-button", type: "button", className: "secondary", textContent: "Save aircraft file", on: { click: () => download(fileName, text, "application/json") } }),
      ` the reduced "${name}" (jumpcalc-aircraft/1 JSON, with every assumption in its notes)`,
    );
    bar.hidden = false;
  }

  hide() {
    this.pending = null;
    if (this.form) this.form.hidden = true;
  }

  options() {
    const o = { set: {} };
    for (const [key] of FIELDS) {
      const v = $(`model-${key}`).valueAsNumber;
      if (Number.isFinite(v)) o[key] = v;
    }
    const name = $("model-name").value.trim();
    if (name) o.name = name;
    const de0 = $("model-de0_deg").value.trim();
    if (de0 && de0 !== "trim") o.de0_deg = Number(de0);
    for (const input of this.form.querySelectorAll("input[data-set-input]")) {
      if (Number.isFinite(input.valueAsNumber)) o.set[input.dataset.setInput] = input.valueAsNumber;
    }
    return o;
  }

  async submit() {
    if (!this.pending) return;
    const { text, name } = this.pending;
    let r;
    try {
      r = jc.importModel(text, name, this.options());
    } catch (err) {
      this.panel.error(`Could not import ${name}`, err);
      return;
    }
    const fileName = name.replace(/\.(dml|xml)$/i, ".json");
    const ok = await this.panel.app.load({ text: r.aircraftText, file_name: fileName }, `model "${name}"`);
    if (!ok) return;
    this.hide();
    $("preset").value = "";
    this.offerSave(r.aircraftText, fileName, r.name);
    if (r.warnings.length) setStatus("status", "error", [`Loaded ${r.name} with warnings:`, ...r.warnings.map((w) => `\nWARNING: ${w}`)]);
  }
}
