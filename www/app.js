// jumpcalc page entry: starts the wasm module on the page (parsing, plots)
// and in two workers (live: the branch diagram while controls move; batch:
// time histories, maps, sensitivities, comparisons, the paper's cases), then
// wires the panels. No framework, no HTML built from strings.
import { init, jc, compileWasm } from "./js/wasm.js";
import { $, setStatus, errorParts, afterPaint } from "./js/dom.js";
import { Lane } from "./js/compute.js";
import { AircraftPanel } from "./js/aircraft.js";
import { BranchPanel } from "./js/branch.js";
import { HistoryPanel } from "./js/history.js";
import { MapPanel } from "./js/envelope.js";
import { SensitivityPanel } from "./js/sensitivity.js";
import { ComparePanel } from "./js/compare.js";
import { CasesPanel } from "./js/cases.js";
import { Workspace } from "./js/state.js";

/** The header's "The paper" link: a search of NASA's technical reports server for the paper's title. */
const PAPER_URL = "https://ntrs.nasa.gov/search?q=Prediction%20of%20Jump%20Phenomena%20in%20Aircraft%20Maneuvers";

/** At start-up the aircraft panel waits at most this long for the first diagram. */
const FIRST_PANEL_WAIT_MS = 400;

class App {
  /** `lanes`: the two compute lanes, started before the page's own module. */
  constructor(module, lanes) {
    this.module = module;
    this.current = null; // { source, summary, label }
    this.loadToken = 0;
    this.live = lanes.live;
    this.batch = lanes.batch;
    this.aircraft = new AircraftPanel(this);
    this.branch = new BranchPanel(this);
    this.history = new HistoryPanel(this);
    this.map = new MapPanel(this);
    this.sensitivity = new SensitivityPanel(this);
    this.compare = new ComparePanel(this);
    this.cases = new CasesPanel(this);
    this.workspace = new Workspace(this);
  }

  hasAircraft() {
    return this.current !== null;
  }
  label() {
    return this.current ? this.current.summary.name : "";
  }
  fullLabel() {
    return this.current ? `${this.current.summary.name} (${this.current.label})` : "";
  }
  /** The active aircraft's source: { preset } | { text, file_name } | { csv, meta, file_name }. */
  source() {
    return this.current ? this.current.source : null;
  }

  /**
   * Validate `source` on the page, then hand it to both workers and redraw.
   * On any error the previous aircraft stays active. Resolves to true on success.
   */
  async load(source, label, opts = {}) {
    const token = ++this.loadToken;
    let checked;
    try {
      checked = AircraftPanel.validate(source);
    } catch (err) {
      this.aircraft.error(`Could not load ${label}`, err);
      return false;
    }
    try {
      await Promise.all([this.live.setAircraft("a", source), this.batch.setAircraft("a", source)]);
    } catch (err) {
      checked.aircraft.free();
      this.aircraft.error(`Could not start the computation for ${label}`, err);
      return false;
    }
    performance.mark("jumpcalc:workers-have-aircraft");
    if (token !== this.loadToken) {
      checked.aircraft.free();
      return false; // a newer load won
    }
    this.current = { source, summary: checked.summary, label };
    // A newly chosen aircraft brings its own alpha search range (the file's
    // alpha_range_deg, or its table limits with extrapolation "error"), as on
    // the command line; a workspace or link that has its own sets it after this.
    const range = checked.summary.alphaRangeDeg;
    if (Array.isArray(range)) this.branch.setAlphaRange(range);
    // The sweep is posted first. The first time, the aircraft panel waits for
    // the diagram to be painted (on two cores its plots would compete with the
    // sweep, and drawn at once they would hold that frame back), but not for
    // long: a permalink's fine sweep must not leave the panel empty.
    const first = opts.run !== false && this.branch.first;
    const drawn = opts.run !== false ? this.runViews() : null;
    if (first) {
      await Promise.race([drawn.then(() => afterPaint()), new Promise((resolve) => setTimeout(resolve, FIRST_PANEL_WAIT_MS))]);
      if (token !== this.loadToken) {
        checked.aircraft.free();
        return false; // a newer load came while the first diagram computed
      }
    }
    this.aircraft.show(checked.aircraft, checked.summary);
    checked.aircraft.free();
    if (!this.aircraft.warnMissing(checked.summary, this.fullLabel())) setStatus("status", "ok", [`Loaded ${this.fullLabel()}.`]);
    document.body.dataset.aircraft = checked.summary.name;
    this.changed();
    return true;
  }

  /**
   * Draw the branch diagram and the time history. Until the first diagram is
   * painted the time history waits for it, so that on a machine with few
   * cores the first diagram does not share them with the simulation, nor
   * with the batch worker's start. Returns the diagram's run (it reports its own errors).
   */
  runViews() {
    if (!this.branch.first) {
      const drawn = this.branch.run();
      this.history.run();
      return drawn;
    }
    const drawn = this.branch.run(); // it reports its own errors
    const painted = () => afterPaint();
    drawn.then(painted, painted).then(() => {
      this.batch.begin();
      this.history.run();
    });
    return drawn;
  }

  /** Something the workspace holds changed: refresh the permalink. */
  changed() {
    this.workspace.changed();
  }
}

function wireDrop(app) {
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
    if (!f) return;
    if (/\.jumpcalc\.json$|workspace/i.test(f.name)) app.workspace.openFile(f);
    else app.aircraft.openFile(f);
  });
}

async function main() {
  let module;
  // The live worker starts now: its scripts load while the wasm compiles. The
  // batch worker waits for the first diagram (App.runViews), so that on a
  // machine with few cores its start does not delay that diagram.
  const compiled = compileWasm();
  compiled.catch(() => {}); // reported below
  const lanes = { live: new Lane("live", compiled), batch: new Lane("batch", compiled, { deferred: true }) };
  try {
    module = await compiled;
    performance.mark("jumpcalc:compiled");
    await init({ module_or_path: module });
    performance.mark("jumpcalc:started");
  } catch (err) {
    setStatus("status", "error", errorParts("The calculator module failed to start", err));
    document.body.dataset.ready = "failed";
    return;
  }
  $("version").textContent = `v${jc.version()}`;
  // A link, not a resource: set here, since the offline build allows no external URL in its markup.
  $("paper-link").href = PAPER_URL;
  const app = new App(module, lanes);
  app.aircraft.enable();
  wireDrop(app);
  for (const id of ["sw-run", "sim-run", "map-run", "sens-run", "cmp-run"]) $(id).disabled = false;
  // For the console and the tests.
  window.jumpcalc = Object.freeze({
    api: jc,
    app,
    svgOf: (panelId) => {
      for (const p of [app.branch, app.history, app.map, app.sensitivity, app.compare, app.aircraft]) {
        for (const v of p.views ? Object.values(p.views) : [p.view]) if (v && v.container.id === panelId) return v.svg;
      }
      return undefined;
    },
    workers: () => app.live.usesWorker && app.batch.usesWorker,
  });
  await app.workspace.start(); // the URL's state, or the default aircraft
  if (!app.hasAircraft()) lanes.batch.begin(); // no first diagram to wait for
  document.body.dataset.ready = "1";
}

main();
