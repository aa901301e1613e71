import init, * as jc from "./pkg/jumpcalc.js";
// ^ The offline build (scripts/build-offline.py) replaces exactly this import line.
//
// jumpcalc page shell: no framework, no HTML built from strings. Every
// value from a file or from the wasm module reaches the page through
// textContent or an <img> of an SVG blob.
//
// Adding a solver view = one wasm method on `Aircraft` + one render function
// below that turns its result into a PlotSpec for `jc.plotSvg`.

const MAX_FILE_BYTES = 5 * 1024 * 1024;

const $ = (id) => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`page is missing #${id}`);
  return el;
};

/** The active aircraft (a wasm `Aircraft` handle) and where it came from. */
const state = { aircraft: null, label: "", objectUrls: new Map(), svgs: new Map() };

/** The wasm bytes inlined by the offline build, or the module's URL. */
function wasmSource() {
  const inline = document.getElementById("jumpcalc-wasm");
  if (inline) {
    const bin = atob(inline.textContent.replace(/\s+/g, ""));
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }
  return new URL("./pkg/jumpcalc_bg.wasm", import.meta.url);
}

// ---------------------------------------------------------------- status

function setStatus(kind, parts) {
  const el = $("status");
  el.className = `status ${kind}`;
  el.dataset.state = kind;
  el.replaceChildren();
  for (const p of parts) {
    if (typeof p === "string") {
      el.append(p);
    } else {
      const span = document.createElement("span");
      span.className = p.cls;
      span.textContent = p.text;
      el.append(span);
    }
  }
}

/** Show an error (a JS Error from the wasm binding: name = kind, message = Display). */
function showError(what, err) {
  const name = err && typeof err.name === "string" ? err.name : "Error";
  const message = err && typeof err.message === "string" ? err.message : String(err);
  const parts = [`${what}: `, { cls: "err-name", text: name }, message];
  if (state.aircraft) {
    parts.push(`\nStill using the previous aircraft: ${state.label}.`);
  }
  setStatus("error", parts);
  console.info(`jumpcalc: ${what}: ${name}: ${message}`);
}

// ---------------------------------------------------------------- plots

/** Put an SVG string into a panel as an <img> (no markup parsing in the page). */
function showSvg(panelId, svg, alt) {
  const old = state.objectUrls.get(panelId);
  if (old) URL.revokeObjectURL(old);
  const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  state.objectUrls.set(panelId, url);
  state.svgs.set(panelId, svg);
  const img = document.createElement("img");
  img.src = url;
  img.alt = alt;
  $(panelId).replaceChildren(img);
}

function renderPlot(panelId, spec) {
  try {
    showSvg(panelId, jc.plotSvg(spec), spec.title);
  } catch (err) {
    const p = document.createElement("p");
    p.className = "status error";
    p.textContent = `Plot failed: ${err.name}: ${err.message}`;
    $(panelId).replaceChildren(p);
  }
}

function renderDerivatives(aircraft, summary) {
  const d = aircraft.derivatives(121);
  const pts = (ys) => d.alphaDeg.map((a, i) => [a, ys[i]]);
  renderPlot("derivs-plot", {
    title: `${summary.name}: lateral-directional stability`,
    x_label: "angle of attack (deg)",
    y_label: "derivative (1/s^2)",
    width: 520,
    height: 340,
    series: [
      { name: "l_beta (dihedral effect)", points: pts(d.l_b), style: "solid" },
      { name: "n_beta (weathercock)", points: pts(d.n_b), style: "dashed" },
    ],
    ref_lines: [{ y: 0 }],
  });
}

// ---------------------------------------------------------------- aircraft

function renderSummary(s) {
  $("ac-name").textContent = s.name;
  $("ac-source").textContent = s.source || "(not given)";
  const [lo, hi] = s.alphaRangeDeg;
  $("ac-alpha").textContent = `${lo} to ${hi} deg` +
    (s.tableLimitsDeg ? ` (tables cover ${s.tableLimitsDeg[0]} to ${s.tableLimitsDeg[1]} deg)` : "");
  const ul = $("ac-notes");
  ul.replaceChildren();
  const notes = [...s.notes];
  if (s.fileNotes) notes.unshift(`File notes: ${s.fileNotes}`);
  if (s.provenance) notes.unshift(`Provenance: ${s.provenance}`);
  for (const n of notes) {
    const li = document.createElement("li");
    li.textContent = n;
    ul.append(li);
  }
  $("ac-notes-count").textContent = String(notes.length);
  $("aircraft-summary").hidden = false;
}

/**
 * Parse and activate an aircraft text. On any error the previous aircraft
 * stays active and the error is shown. Returns true on success.
 */
function loadAircraftText(text, label) {
  let aircraft;
  let summary;
  try {
    aircraft = jc.Aircraft.parse(text);
    summary = aircraft.summary();
  } catch (err) {
    if (aircraft) aircraft.free();
    showError(`Could not load ${label}`, err);
    return false;
  }
  const previous = state.aircraft;
  state.aircraft = aircraft;
  state.label = `${summary.name} (${label})`;
  if (previous) previous.free();
  renderSummary(summary);
  renderDerivatives(aircraft, summary);
  setStatus("ok", [`Loaded ${state.label}.`]);
  document.body.dataset.aircraft = summary.name;
  return true;
}

function loadPreset(name) {
  let text;
  try {
    text = jc.presetText(name);
  } catch (err) {
    showError(`Could not load preset ${name}`, err);
    return false;
  }
  return loadAircraftText(text, `built-in "${name}"`);
}

async function loadFile(file) {
  if (!file) return;
  const label = `file "${file.name}"`;
  if (file.size > MAX_FILE_BYTES) {
    showError(`Could not load ${label}`, {
      name: "FileTooLarge",
      message: `${file.size} bytes; the limit is ${MAX_FILE_BYTES} bytes`,
    });
    return;
  }
  let text;
  try {
    text = await file.text();
  } catch (err) {
    showError(`Could not read ${label}`, { name: "FileReadError", message: String(err && err.message) });
    return;
  }
  if (loadAircraftText(text, label)) {
    $("preset").value = "";
  }
}

// ---------------------------------------------------------------- wiring

function wireControls() {
  const select = $("preset");
  select.replaceChildren();
  const custom = document.createElement("option");
  custom.value = "";
  custom.textContent = "(from file)";
  custom.disabled = true;
  select.append(custom);
  for (const name of jc.presetNames()) {
    const opt = document.createElement("option");
    opt.value = name;
    opt.textContent = name;
    select.append(opt);
  }
  select.addEventListener("change", () => {
    if (select.value) loadPreset(select.value);
  });

  const input = $("file");
  input.addEventListener("change", async () => {
    const f = input.files && input.files[0];
    await loadFile(f);
    input.value = "";
  });

  let depth = 0;
  document.addEventListener("dragenter", (e) => {
    e.preventDefault();
    depth++;
    document.body.classList.add("dragging");
  });
  document.addEventListener("dragleave", () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) document.body.classList.remove("dragging");
  });
  document.addEventListener("dragover", (e) => e.preventDefault());
  document.addEventListener("drop", (e) => {
    e.preventDefault();
    depth = 0;
    document.body.classList.remove("dragging");
    const f = e.dataTransfer && e.dataTransfer.files && e.dataTransfer.files[0];
    loadFile(f);
  });

  select.disabled = false;
  input.disabled = false;
}

async function main() {
  try {
    await init({ module_or_path: wasmSource() });
  } catch (err) {
    setStatus("error", ["The calculator module failed to start: ", { cls: "err-name", text: String(err && err.name) }, String(err && err.message)]);
    document.body.dataset.ready = "failed";
    return;
  }
  $("version").textContent = `v${jc.version()}`;
  wireControls();
  const def = jc.defaultPreset();
  $("preset").value = def;
  loadPreset(def);
  // For the console and the tests: the wasm API and the SVG shown in a panel.
  window.jumpcalc = Object.freeze({
    api: jc,
    svgOf: (panelId) => state.svgs.get(panelId),
    aircraft: () => state.aircraft,
  });
  document.body.dataset.ready = "1";
}

main();
