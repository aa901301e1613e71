// The whole page state as a workspace (issue 4 "Share and keep"): saved to
// and opened from a JSON file, and kept in the URL (permalink). Both are
// validated by the core (src/workspace/) like aircraft files; a state that
// fails to load changes nothing. The state lives in the URL's fragment (#...),
// which browsers never send to a server: a reload does not hand the user's
// aircraft to the static host. An aircraft from a file travels in the link
// deflated and base64url-encoded (`acz`); Rust only checks the encoding, the
// page inflates it with a size limit and loads it like any file.
import { $, el, setStatus, errorParts, download, slug } from "./dom.js";
import { jc } from "./wasm.js";
import { MAX_FILE_BYTES } from "./aircraft.js";
import { cyclesOn } from "./cycles.js";

/** Largest packed aircraft a link carries (src/workspace/mod.rs MAX_PACKED_CHARS). */
const MAX_PACKED_CHARS = 65536;

const PANEL_OF_SECTION = {
  "aircraft-panel": "aircraft",
  "cases-panel": "cases",
  "branch-panel": "branch",
  "history-panel": "history",
  "map-panel": "envelope",
  "sens-panel": "sensitivity",
  "compare-panel": "compare",
  "derivs-panel": "derivatives",
};
const SECTION_OF_PANEL = Object.fromEntries(Object.entries(PANEL_OF_SECTION).map(([s, p]) => [p, s]));

function bytesToBase64url(bytes) {
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replaceAll("+", "-").replaceAll("/", "_").replace(/=+$/, "");
}

function base64urlToBytes(s) {
  const b64 = s.replaceAll("-", "+").replaceAll("_", "/") + "===".slice((s.length + 3) % 4);
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

async function pack(text) {
  const stream = new Blob([text]).stream().pipeThrough(new CompressionStream("deflate-raw"));
  return bytesToBase64url(new Uint8Array(await new Response(stream).arrayBuffer()));
}

/** Inflate a packed aircraft, refusing more than the page's file limit (no zip bombs). */
async function unpack(data) {
  const reader = new Blob([base64urlToBytes(data)]).stream().pipeThrough(new DecompressionStream("deflate-raw")).getReader();
  const parts = [];
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    n += value.length;
    if (n > MAX_FILE_BYTES) {
      await reader.cancel();
      throw Object.assign(new Error(`the packed aircraft inflates beyond ${MAX_FILE_BYTES} bytes`), { name: "LimitExceeded" });
    }
    parts.push(value);
  }
  return new TextDecoder("utf-8", { fatal: true }).decode(await new Blob(parts).arrayBuffer());
}

/** Drop non-finite numbers (empty inputs): the core fills in its defaults. */
function finite(obj) {
  const out = {};
  for (const [k, v] of Object.entries(obj)) {
    if (typeof v === "number" && !Number.isFinite(v)) continue;
    out[k] = v && typeof v === "object" && !Array.isArray(v) ? finite(v) : v;
  }
  return out;
}

export class Workspace {
  constructor(app) {
    this.app = app;
    this.panel = "branch";
    this.embed = false;
    this.timer = null;
    this.starting = true;
    document.addEventListener("focusin", (e) => this.track(e.target));
    document.addEventListener("pointerdown", (e) => this.track(e.target));
    $("ws-save").addEventListener("click", () => this.save());
    $("ws-link").addEventListener("click", () => this.copyLink());
    // A permalink pasted into this tab changes only the fragment: no reload, so apply it here.
    window.addEventListener("hashchange", () => {
      const q = location.hash.replace(/^#/, "");
      if (q === this.written) return;
      // the pasted link wins over a URL write still pending from the previous state
      clearTimeout(this.timer);
      this.openLink(q);
    });
    const input = $("ws-open");
    input.addEventListener("change", async () => {
      await this.openFile(input.files && input.files[0]);
      input.value = "";
    });
  }

  track(target) {
    const section = target && target.closest && target.closest("main > section");
    if (section && PANEL_OF_SECTION[section.id]) this.panel = PANEL_OF_SECTION[section.id];
  }

  /** The page's state as a workspace object (the aircraft unpacked). */
  snapshot() {
    const src = this.app.source();
    let aircraft;
    if (!src || src.preset) aircraft = { kind: "preset", name: src ? src.preset : jc.defaultPreset() };
    else if (typeof src.csv === "string") aircraft = { kind: "csv", text: src.csv, meta: src.meta, file_name: src.file_name || "table.csv" };
    else aircraft = { kind: "inline", text: src.text, file_name: src.file_name || "aircraft.json" };
    // The sections are the analysis requests the panels run (src/workspace:
    // format version 2); what is the default (the aircraft's own alpha range,
    // the file's gravity, a third control of 0) is left out.
    const b = this.app.branch.settings();
    const sweep = { ...b, cycles: cyclesOn() }; // the branch diagram's "limit cycles" switch
    if (this.app.branch.ownAlphaRange() || !b.alpha_range_deg.every(Number.isFinite)) delete sweep.alpha_range_deg;
    const { verify: _, ...sim } = this.app.history.settings(); // a workspace keeps no verify switch
    const envelope = { ...this.app.map.settings(), qr_term: b.qr_term };
    if (b.gravity) envelope.gravity = b.gravity;
    return finite({
      aircraft,
      sweep,
      sim,
      envelope,
      compare: this.app.compare.settings(),
      view: { panel: this.panel, embed: this.embed },
    });
  }

  /** The permalink query of the current state, or throws (e.g. aircraft too large). */
  async query() {
    const w = this.snapshot();
    if (w.aircraft.kind !== "preset") {
      const payload = w.aircraft.kind === "csv" ? JSON.stringify({ csv: w.aircraft.text, meta: w.aircraft.meta }) : w.aircraft.text;
      let name = w.aircraft.file_name;
      if (w.aircraft.kind === "csv" && !/\.csv$/i.test(name)) name += ".csv";
      if (w.aircraft.kind === "inline" && /\.csv$/i.test(name)) name += ".json";
      const data = await pack(payload);
      if (data.length > MAX_PACKED_CHARS) {
        throw Object.assign(new Error(`this aircraft packs to ${data.length} characters, more than a link carries (${MAX_PACKED_CHARS}); save the workspace as a file instead`), { name: "LimitExceeded" });
      }
      w.aircraft = { kind: "packed", data, file_name: name };
    }
    return jc.workspaceToQuery(w);
  }

  link(query) {
    const base = location.href.split(/[?#]/)[0];
    return query ? `${base}#${query}` : base;
  }

  /** Keep the URL in step with the state (debounced; never adds history entries). */
  changed() {
    if (this.starting) return;
    clearTimeout(this.timer);
    this.timer = setTimeout(async () => {
      try {
        const q = await this.query();
        this.written = q;
        history.replaceState(null, "", this.link(q));
        document.body.dataset.permalink = q;
      } catch (err) {
        // A too-large aircraft or a file:// page where the URL cannot change: the button still reports.
        document.body.dataset.permalink = "";
      }
    }, 250);
  }

  async copyLink() {
    let url;
    try {
      url = this.link(await this.query());
    } catch (err) {
      setStatus("ws-status", "error", errorParts("No permalink", err));
      return;
    }
    const shown = el("input", { type: "text", readOnly: true, value: url, className: "link-field", ariaLabel: "permalink" });
    const embedUrl = url + (url.includes("#") ? "&" : "#") + "embed=1";
    let copied = false;
    try {
      await navigator.clipboard.writeText(url);
      copied = true;
    } catch {
      // No clipboard (file:// page, permissions): the link is shown to copy by hand.
    }
    setStatus("ws-status", "ok", [copied ? "Permalink copied: " : "Permalink (copy it): "]);
    $("ws-status").append(shown, el("span", { className: "hint", textContent: ` For an iframe in course pages add embed=1: ${embedUrl.length > 120 ? "\u2026&embed=1" : embedUrl}` }));
    shown.select();
  }

  async save() {
    let text;
    try {
      text = jc.workspaceToJson(this.snapshot());
    } catch (err) {
      setStatus("ws-status", "error", errorParts("Could not save the workspace", err));
      return;
    }
    download(`${slug(this.app.label())}.jumpcalc.json`, text, "application/json");
    setStatus("ws-status", "ok", ["Workspace saved (aircraft, settings and view); open it again with Open workspace."]);
  }

  async openFile(file) {
    if (!file) return;
    let text;
    try {
      if (file.size > 2 * MAX_FILE_BYTES) throw Object.assign(new Error(`${file.size} bytes`), { name: "FileTooLarge" });
      text = await file.text();
      const w = jc.workspaceFromJson(text);
      if (await this.apply(w, `workspace "${file.name}"`)) setStatus("ws-status", "ok", [`Opened workspace ${file.name}.`]);
    } catch (err) {
      setStatus("ws-status", "error", [...errorParts(`Could not open workspace ${file.name}`, err), "\nNothing was changed."]);
    }
  }

  /** The aircraft source of a workspace object (inflating a packed one). */
  async source(a) {
    switch (a.kind) {
      case "preset":
        return [{ preset: a.name }, `built-in "${a.name}"`];
      case "inline":
        return [{ text: a.text, file_name: a.file_name }, `file "${a.file_name}"`];
      case "csv":
        return [{ csv: a.text, meta: a.meta, file_name: a.file_name }, `table "${a.file_name}"`];
      case "packed": {
        const text = await unpack(a.data);
        if (/\.csv$/i.test(a.file_name)) {
          const o = JSON.parse(text);
          if (!o || typeof o.csv !== "string" || typeof o.meta !== "object") {
            throw Object.assign(new Error("a packed CSV aircraft needs { csv, meta }"), { name: "InvalidValue" });
          }
          return [{ csv: o.csv, meta: o.meta, file_name: a.file_name }, `table "${a.file_name}" from the link`];
        }
        return [{ text, file_name: a.file_name }, `file "${a.file_name}" from the link`];
      }
      default:
        throw Object.assign(new Error(`unknown aircraft kind ${a.kind}`), { name: "InvalidValue" });
    }
  }

  /**
   * Load a validated workspace object: the aircraft first (on failure nothing
   * changes), then the settings; then draw. Resolves to true on success.
   */
  async apply(w, label) {
    const [src, what] = await this.source(w.aircraft);
    const app = this.app;
    if (!(await app.load(src, what, { run: false }))) return false;
    $("preset").value = src.preset || "";
    // The sections are the panels' requests; an absent gravity is the file's
    // and an absent alpha range the aircraft's own (load() has set it).
    app.branch.applySettings(w.sweep);
    $("sw-cycles").checked = w.sweep.cycles === true; // runViews then draws the diagram with (or without) them
    app.history.applySettings({ gravity: "file", ...w.sim });
    app.map.applySettings(w.envelope);
    app.compare.applySettings(w.compare);
    this.panel = w.view.panel;
    this.setEmbed(w.view.embed);
    app.runViews();
    const jobs = { envelope: () => app.map.run(), sensitivity: () => app.sensitivity.run(), compare: () => app.compare.run(), cases: () => app.cases.openMatching(w.sweep.de_deg) };
    if (jobs[this.panel]) jobs[this.panel]();
    if (!this.embed && this.panel !== "branch") $(SECTION_OF_PANEL[this.panel]).scrollIntoView();
    document.body.dataset.workspace = label;
    return true;
  }

  setEmbed(on) {
    this.embed = on;
    document.body.classList.toggle("embed", on);
    for (const [section, panel] of Object.entries(PANEL_OF_SECTION)) $(section).classList.toggle("embed-shown", on && panel === this.panel);
    $("embed-bar").hidden = !on;
    if (on) {
      $("embed-title").textContent = `jumpcalc: ${this.app.label()}`;
      const q = this.urlState().split("&").filter((kv) => kv && !/^embed=/.test(kv)).join("&");
      $("embed-open").href = this.link(q);
    }
  }

  async openLink(q) {
    try {
      const w = jc.workspaceFromQuery(q);
      if (await this.apply(w, "link")) {
        // The URL shows this state now: a later hash change back to the previous link must
        // not be taken for the page's own (debounced, up to 250 ms late) write.
        this.written = q;
        setStatus("ws-status", "ok", ["Opened the link."]);
      }
    } catch (err) {
      setStatus("ws-status", "error", [...errorParts("This link could not be opened", err), "\nNothing was changed."]);
    }
  }

  /** The state part of the URL: the fragment, or (links made by hand) the query. */
  urlState() {
    return location.hash.replace(/^#/, "") || location.search.replace(/^\?/, "");
  }

  /** Start-up: the URL's state, or the default aircraft. A bad link is reported, not fatal. */
  async start() {
    const q = this.urlState();
    try {
      if (q) {
        const w = jc.workspaceFromQuery(q);
        if (await this.apply(w, "link")) return;
        throw Object.assign(new Error("its aircraft could not be loaded (see above)"), { name: "InvalidValue" });
      }
      const name = jc.defaultPreset();
      $("preset").value = name;
      await this.app.load({ preset: name }, `built-in "${name}"`);
    } catch (err) {
      setStatus("ws-status", "error", [...errorParts("This link could not be opened", err), "\nShowing the default aircraft instead."]);
      if (!this.app.hasAircraft()) {
        const name = jc.defaultPreset();
        $("preset").value = name;
        await this.app.load({ preset: name }, `built-in "${name}"`);
      }
    } finally {
      this.starting = false;
      for (const id of ["ws-save", "ws-link", "ws-open"]) $(id).disabled = false;
      this.changed();
    }
  }
}
