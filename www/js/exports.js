// Export buttons and the CSV writers of every result the page shows.
import { el, download, fileName } from "./dom.js";

/** Fill `container` with buttons: items [{ label, title, run, id, hidden }]. */
export function exportButtons(container, items) {
  container.replaceChildren(
    el("span", { className: "exports-label", textContent: "Export:" }),
    ...items.map((it) =>
      el("button", {
        ...(it.id ? { id: it.id } : {}),
        hidden: !!it.hidden,
        type: "button",
        className: "link",
        textContent: it.label,
        title: it.title || "",
        on: { click: () => Promise.resolve(it.run()).catch((e) => console.info(`jumpcalc: export failed: ${e.message}`)) },
      }),
    ),
  );
}

/**
 * The export buttons of a set of plots plus data files. `base()` gives the
 * name's parts: [aircraft, panel, setting] (the setting may be empty); each
 * plot adds its own name and each data file its suffix, e.g.
 * `paper-fighter_branch_p_de4-da0-30.svg`, `..._branch_de4-da0-30-curves.csv`.
 */
export function plotExports(container, base, plots, data) {
  const items = [];
  const parts = () => {
    const b = base();
    return Array.isArray(b) ? b : [b];
  };
  for (const [label, view] of plots) {
    const name = (ext) => {
      const [aircraft, panel, ...setting] = parts();
      return fileName([aircraft, panel, label, ...setting], ext);
    };
    items.push({ label: `${label} SVG`, run: () => view.exportSvg(name(".svg")) });
    items.push({ label: `${label} PNG`, run: () => view.exportPng(name(".png")) });
  }
  for (const d of data) {
    items.push({
      id: d.id,
      hidden: d.hidden,
      label: d.label,
      run: () => {
        const f = d.make();
        if (!f) return;
        const p = parts();
        // the suffix ("-curves.csv", ".json") goes after the setting
        const dot = f.suffix.lastIndexOf(".");
        const what = f.suffix.slice(0, dot).replace(/^-/, "");
        download(fileName([...p, what], f.suffix.slice(dot)), f.text, f.type);
      },
    });
  }
  exportButtons(container, items);
}

function cell(v) {
  if (v == null) return "";
  if (typeof v === "number") return Number.isFinite(v) ? String(v) : "";
  const s = String(v);
  return /[",\n\r]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
}

export function csv(header, rows) {
  return [header.join(","), ...rows.map((r) => r.map(cell).join(","))].join("\n") + "\n";
}

export function json(value) {
  return JSON.stringify(value, (_k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v), 2) + "\n";
}

/** Every point of every curve of a sweep report. */
export function sweepCsv(r) {
  const c = r.swept_control;
  const rows = [];
  for (const curve of r.curves) {
    for (const p of curve.points) {
      rows.push([curve.number, curve.basic ? 1 : 0, p.control_deg, p.p_radps, p.q_radps, p.r_radps, p.alpha_deg, p.beta_deg, p.stability, p.max_real_part_per_s, p.residual]);
    }
  }
  return csv(["curve", "basic", `${c}_deg`, "p_radps", "q_radps", "r_radps", "alpha_deg", "beta_deg", "stability", "max_real_part_per_s", "residual"], rows);
}

/** The critical inputs of a sweep: jumps, folds, stability changes, closest approach. */
export function criticalCsv(r) {
  const k = r.critical;
  const rows = [];
  for (const j of k.jumps) {
    const dest = j.destinations.map(([n, s]) => `curve ${n} p=${s.p_radps.toFixed(4)} ${s.stability}`).join("; ");
    rows.push(["jump", j.control_deg, 1, "", j.basic_at_fold.p_radps, j.basic_at_fold.alpha_deg, j.basic_at_fold.beta_deg, dest]);
  }
  for (const f of k.folds) rows.push([`fold ${f.kind}`, f.control_deg, f.curves[0], f.curves[1], "", "", "", ""]);
  for (const s of k.stability_changes) {
    rows.push([`${s.kind} ${s.from}->${s.to}`, s.control_deg, s.curve, "", s.state.p_radps, s.state.alpha_deg, s.state.beta_deg, s.frequency_radps ?? ""]);
  }
  const ca = k.closest_approach;
  if (ca) rows.push(["closest approach", ca.control_deg, 1, ca.other_curve, ca.basic.p_radps, ca.basic.alpha_deg, ca.basic.beta_deg, `distance ${ca.distance}`]);
  return csv(["what", `${r.swept_control}_deg`, "curve", "other_curve", "p_radps", "alpha_deg", "beta_deg", "detail"], rows);
}

/** The samples' columns in the binding's order (that of `jumpcalc simulate --csv`). */
export function historyCsv(run) {
  const s = run.samples;
  const cols = Object.keys(s);
  const rows = [];
  for (let i = 0; i < s.t_s.length; i++) rows.push(cols.map((c) => s[c][i]));
  return csv(cols, rows);
}

export function mapCsv(env) {
  const [c1, c2] = [`${env.c1}_deg`, `${env.c2}_deg`];
  const rows = env.grid.map((g) => [g[c1], g[c2], g.basic_exists ? 1 : 0, g.count ?? "", g.stable_count ?? ""]);
  return csv([c1, c2, "basic_exists", "pss_count", "stable_count"], rows);
}

export function mapCurvesCsv(env) {
  const [c1, c2] = [`${env.c1}_deg`, `${env.c2}_deg`];
  const rows = [];
  env.fold_curves.forEach((c, i) => c.points.forEach((p) => rows.push(["fold", i + 1, p[c1], p[c2], p.basic ?? ""])));
  env.hopf_curves.forEach((c, i) => c.points.forEach((p) => rows.push(["hopf", i + 1, p[c1], p[c2], p.basic ?? ""])));
  return csv(["kind", "curve", c1, c2, "basic"], rows);
}

export function sensitivityCsv(s) {
  return csv(
    ["parameter", "dcrit_deg_per_unit", "fd_dcrit_deg_per_unit"],
    s.entries.map((e) => [e.parameter, e.dcrit_deg_per_unit, e.fd_dcrit_deg_per_unit]),
  );
}

export function comparisonCsv(c) {
  const rows = [];
  for (const [kind, list] of [["jump", c.jumps], ["fold", c.folds], ["stability change", c.stability_changes]]) {
    for (const x of list) rows.push([kind, x.what, x.a_deg, x.b_deg, x.change_deg]);
  }
  return csv(["kind", "what", "a_deg", "b_deg", "change_deg"], rows);
}
