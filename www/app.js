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
    title: `${shorten(summary.name, 40)}: lateral-directional`,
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

// ---------------------------------------------------------------- branch diagram

const STYLE_OF = { stable: "solid", oscillatory: "dashed", divergent: "dotted" };
const LEGEND_OF = {
  stable: "stable",
  oscillatory: "oscillatory (unstable)",
  divergent: "divergent (unstable)",
};
const CONTROL_NAME = { da: "aileron", de: "elevator", dr: "rudder" };

/**
 * Split each curve into runs of equal stability, one plot series per run
 * (colour = curve, line style = stability), plus point-less black series
 * that only make the legend of the three styles.
 */
function branchSeries(report) {
  const series = [];
  const seen = new Set();
  report.curves.forEach((curve, ci) => {
    let run = null;
    const runs = [];
    for (const pt of curve.points) {
      const xy = [pt.control_deg, pt.p_radps];
      seen.add(pt.stability);
      if (!run || run.stability !== pt.stability) {
        if (run) run.points.push(xy); // join the runs at the change
        run = { stability: pt.stability, points: [xy] };
        runs.push(run);
      } else {
        run.points.push(xy);
      }
    }
    const longest = runs.reduce((a, b) => (!a || b.points.length > a.points.length ? b : a), null);
    for (const r of runs) {
      series.push({
        name: "",
        points: r.points,
        style: STYLE_OF[r.stability] ?? "solid",
        colour: ci,
        label: r === longest ? String(curve.number) : null,
      });
    }
  });
  for (const st of ["stable", "oscillatory", "divergent"]) {
    if (seen.has(st)) series.push({ name: LEGEND_OF[st], points: [], style: STYLE_OF[st], colour: 6 });
  }
  return series;
}

function branchStatus(kind, parts) {
  panelStatus("branch-status", kind, parts);
}

function panelStatus(id, kind, parts) {
  const el = $(id);
  el.hidden = false;
  el.className = `status ${kind}`;
  el.dataset.state = kind;
  el.replaceChildren();
  for (const p of parts) {
    if (typeof p === "string") el.append(p);
    else {
      const span = document.createElement("span");
      span.className = p.cls;
      span.textContent = p.text;
      el.append(span);
    }
  }
}

function shorten(text, n) {
  return text.length > n ? `${text.slice(0, n - 1)}\u2026` : text;
}

function fmt(v, digits = 2) {
  return Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

function renderCritical(report) {
  const c = CONTROL_NAME[report.swept_control] ?? report.swept_control;
  const sym = `\u03b4${report.swept_control.slice(1)}`;
  const items = [];
  for (const j of report.critical.jumps) {
    const dests = j.destinations
      .map(([n, s]) => `curve ${n} (p = ${fmt(s.p_radps)} rad/s, \u03b1 = ${fmt(s.alpha_deg, 1)} deg, ${s.stability})`)
      .join("; ");
    items.push(
      `Jump at ${sym} = ${fmt(j.control_deg)} deg: the basic solution ends (p = ${fmt(j.basic_at_fold.p_radps)} rad/s)` +
        (dests ? `; candidate destinations: ${dests}` : "; no stable destination found"),
    );
  }
  if (report.critical.jumps.length === 0) items.push(`No jump of the basic solution in this ${c} range.`);
  const ca = report.critical.closest_approach;
  if (ca) {
    items.push(`Closest approach of the basic solution to another PSS: curve ${ca.other_curve} at ${sym} = ${fmt(ca.control_deg)} deg (distance ${fmt(ca.distance, 3)}).`);
  }
  for (const f of report.critical.folds) {
    items.push(`Fold at ${sym} = ${fmt(f.control_deg)} deg (curves ${f.curves[0]} and ${f.curves[1]}, ${f.kind.replaceAll("_", " ")}).`);
  }
  for (const w of report.warnings) items.push(`Warning: ${w}`);
  const ul = $("branch-critical");
  ul.replaceChildren();
  for (const t of items) {
    const li = document.createElement("li");
    li.textContent = t;
    ul.append(li);
  }
}

function sweepArgs() {
  const num = (id) => $(id).valueAsNumber;
  return {
    de_deg: num("sw-de"),
    swept: $("sw-swept").value,
    from_deg: num("sw-from"),
    to_deg: num("sw-to"),
    step_deg: num("sw-step"),
    qr_term: $("sw-qr").checked,
  };
}

/** Let the browser paint a "Computing" status before a blocking computation. */
function nextPaint() {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}

/** Compute and draw the branch diagram of the active aircraft. */
async function runSweep() {
  branchStatus("busy", ["Computing the branch diagram\u2026"]);
  await nextPaint();
  const aircraft = state.aircraft; // taken after the pause: always the live one
  if (!aircraft) return;
  const args = sweepArgs();
  let report;
  const t0 = performance.now();
  try {
    report = aircraft.sweep(args);
  } catch (err) {
    const name = err && typeof err.name === "string" ? err.name : "Error";
    branchStatus("error", ["Branch diagram failed: ", { cls: "err-name", text: name }, String(err && err.message)]);
    $("branch-critical").replaceChildren();
    return;
  }
  const ms = performance.now() - t0;
  const c = report.swept_control;
  renderPlot("branch-plot", {
    title: `${shorten(document.body.dataset.aircraft ?? "", 60)}: ` +
      (c === "de" ? `\u03b4a = 0 deg` : `\u03b4e = ${args.de_deg} deg`) +
      (args.qr_term ? ", qr term kept" : ""),
    x_label: `${CONTROL_NAME[c] ?? c} deflection \u03b4${c.slice(1)} (deg)`,
    y_label: "roll rate p (rad/s)",
    width: 900,
    height: 480,
    series: branchSeries(report),
    ref_lines: [{ y: 0 }],
  });
  renderCritical(report);
  const curves = report.curves.length;
  branchStatus("ok", [`${curves} curve${curves === 1 ? "" : "s"}, ${report.critical.jumps.length} jump(s); computed in ${Math.round(ms)} ms.`]);
  document.body.dataset.sweep = String(curves);
}

// ---------------------------------------------------------------- time history

function simArgs() {
  const num = (id) => $(id).valueAsNumber;
  return {
    de_deg: num("sim-de"),
    da_deg: num("sim-da"),
    t_step_s: num("sim-t"),
    ramp_s: num("sim-ramp"),
    t_end_s: num("sim-end"),
    qr_term: $("sim-qr").checked,
  };
}

/** Simulate a roll manoeuvre of the active aircraft and draw it. */
async function runSimulation() {
  panelStatus("history-status", "busy", ["Simulating\u2026"]);
  await nextPaint();
  const aircraft = state.aircraft; // taken after the pause: always the live one
  if (!aircraft) return;
  const args = simArgs();
  let run;
  let finalPss;
  const t0 = performance.now();
  try {
    run = aircraft.simulate(args);
    finalPss = aircraft.findAll({ de_deg: args.de_deg, da_deg: args.da_deg, qr_term: args.qr_term });
  } catch (err) {
    const name = err && typeof err.name === "string" ? err.name : "Error";
    panelStatus("history-status", "error", ["Simulation failed: ", { cls: "err-name", text: name }, String(err && err.message)]);
    return;
  }
  const ms = performance.now() - t0;
  const s = run.samples;
  const col = (ys) => s.t_s.map((t, i) => [t, ys[i]]);
  const stable = finalPss.states.filter((x) => x.stability === "stable");
  const manoeuvre = `\u03b4e = ${args.de_deg} deg, \u03b4a = ${args.da_deg} deg at ${args.t_step_s} s`;
  renderPlot("history-plot", {
    title: `Roll rate: ${manoeuvre}`,
    x_label: "time (s)",
    y_label: "roll rate p (rad/s)",
    width: 900,
    height: 320,
    series: [{ name: "p", points: col(s.p_radps), style: "solid", colour: 0 }],
    ref_lines: stable.slice(0, 8).map((x) => ({ y: x.p_radps, label: `stable PSS p = ${fmt(x.p_radps)}` })),
  });
  renderPlot("history-plot-2", {
    title: `Angles: ${manoeuvre}`,
    x_label: "time (s)",
    y_label: "angle (deg)",
    width: 900,
    height: 320,
    series: [
      { name: "alpha", points: col(s.alpha_deg), style: "solid", colour: 1 },
      { name: "beta", points: col(s.beta_deg), style: "dashed", colour: 2 },
      { name: "aileron", points: col(s.da_deg), style: "dotted", colour: 6 },
    ],
    ref_lines: [{ y: 0 }],
  });
  const trim = run.trim ? ` Trim: \u03b1 = ${fmt(run.trim.alpha_deg)} deg.` : "";
  panelStatus("history-status", run.status === "finished" ? "ok" : "error", [
    `Run ${run.status.replaceAll("_", " ")} at t = ${fmt(run.t_stop_s)} s (${run.stats.steps} steps, ${Math.round(ms)} ms).${trim} ` +
      `${finalPss.count} PSS at the final controls, ${stable.length} stable.`,
  ]);
  document.body.dataset.sim = run.status;
}

// ---------------------------------------------------------------- aircraft

function renderSummary(s) {
  $("ac-name").textContent = s.name;
  $("ac-source").textContent = s.source || "(not given)";
  const [lo, hi] = s.alphaRangeDeg;
  const n = (v) => String(Number(v.toFixed(3)));
  $("ac-alpha").textContent = `${n(lo)} to ${n(hi)} deg` +
    (s.tableLimitsDeg ? ` (tables cover ${n(s.tableLimitsDeg[0])} to ${n(s.tableLimitsDeg[1])} deg)` : "") +
    (s.principalAxisRotationDeg != null ? `; principal axes ${n(s.principalAxisRotationDeg)} deg from body x` : "");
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
  runSweep();
  runSimulation();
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

  $("sweep-form").addEventListener("submit", (e) => {
    e.preventDefault();
    runSweep();
  });
  $("sim-form").addEventListener("submit", (e) => {
    e.preventDefault();
    runSimulation();
  });

  select.disabled = false;
  input.disabled = false;
  $("sw-run").disabled = false;
  $("sim-run").disabled = false;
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
