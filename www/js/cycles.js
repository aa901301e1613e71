// Limit cycles on the branch diagram (issue 23, docs/cycles.md): with the
// "limit cycles" box ticked the live sweep runs the worker's `cycles` job
// (Aircraft.cycles: the sweep plus the orbit family of every Hopf point),
// the plots get the orbit envelopes (series drawn in Rust, src/plot/cycles.rs)
// and a list says what each family does.
import { $, el, fmt } from "./dom.js";
import { csv } from "./exports.js";

/** Whether the "limit cycles" box is ticked. */
export function cyclesOn() {
  const box = document.getElementById("sw-cycles");
  return Boolean(box && box.checked);
}

/** The worker job of a branch diagram: "cycles" when the box is ticked, else "sweep". */
export function sweepMethod() {
  return cyclesOn() ? "cycles" : "sweep";
}

/**
 * The sweep report and the cycles (or null) of a job's result: "cycles"
 * returns { sweep, cycles, envelopes }, "sweep" the report itself.
 */
export function splitResult(result) {
  if (result && result.sweep && result.cycles) {
    return { report: result.sweep, cycles: { ...result.cycles, envelopes: result.envelopes } };
  }
  return { report: result, cycles: null };
}

/** The envelope series of one plot (key = "p_radps", "alpha_deg" or "beta_deg"). */
export function cycleSeries(cycles, key) {
  return (cycles && cycles.envelopes && cycles.envelopes[key]) || [];
}

const EVENT_NAME = {
  fold: "fold of cycles",
  period_doubling: "period doubling",
  neimark_sacker: "torus (Neimark-Sacker) bifurcation",
  branch_point: "branch point of cycles",
};
const END_NAME = {
  control_limit: "leaves the swept range",
  state_bounds: "leaves the state bounds",
  period_unbounded: "period grows without bound (homoclinic approach)",
  returned_to_hopf: "returns to another Hopf point",
  max_orbits: "orbit limit reached",
  step_too_small: "continuation stalled",
};

/** Where along the control the orbits of one stability are: "a to b deg" pieces. */
function spans(orbits, stable) {
  const out = [];
  let run = null;
  for (const o of orbits) {
    if (o.stable === stable) {
      if (!run) out.push((run = { lo: o.control_deg, hi: o.control_deg }));
      run.lo = Math.min(run.lo, o.control_deg);
      run.hi = Math.max(run.hi, o.control_deg);
    } else run = null;
  }
  return out.map((r) => `${fmt(r.lo)} to ${fmt(r.hi)}`);
}

/** One line of text per family (and per warning), `sym` the swept control's symbol (e.g. "δa"). */
export function cyclesText(cycles, sym) {
  if (!cycles) return [];
  const lines = [];
  if (cycles.families.length === 0 && cycles.warnings.length === 0) lines.push("Limit cycles: no Hopf point in this range.");
  for (const f of cycles.families) {
    const n = f.orbits.length;
    const periods = f.orbits.map((o) => o.period_s);
    const tLo = Math.min(...periods);
    const tHi = Math.max(...periods);
    const st = spans(f.orbits, true);
    const un = spans(f.orbits, false);
    const parts = [
      `Limit cycles from the Hopf point on curve ${f.curve} at ${sym} = ${fmt(f.hopf_control_deg)} deg (${f.criticality}): ${n} orbit${n === 1 ? "" : "s"}`,
      n ? `, period ${fmt(tLo, 3)} to ${fmt(tHi, 3)} s` : "",
      st.length ? `; stable for ${sym} ${st.join(", ")} deg` : "; no stable orbit",
      un.length ? `; unstable for ${sym} ${un.join(", ")} deg` : "",
      f.events.length ? `; ${f.events.map((e) => `${EVENT_NAME[e.kind] ?? e.kind} at ${sym} = ${fmt(e.control_deg)} deg`).join(", ")}` : "; no bifurcation of cycles",
      `; the family ${END_NAME[f.end] ?? f.end}.`,
    ];
    lines.push(parts.join(""));
    for (const w of f.warnings) lines.push(`Limit-cycle warning: ${w}`);
  }
  for (const w of cycles.warnings) lines.push(`Limit-cycle warning: ${w}`);
  return lines;
}

/**
 * The stable limit cycles named as the destination of jump `index` (the
 * result's `jump_destinations`, src/cycles/jumps.rs) as text to append to that
 * jump's line of the critical-inputs list, or "" when there is none.
 */
export function jumpCycleText(cycles, index, sym) {
  const named = ((cycles && cycles.jump_destinations) || []).filter((d) => d.jump === index);
  return named
    .map(
      (d) =>
        `; the motion can settle on the stable limit cycle of the family from the Hopf point at ${sym} = ${fmt(d.hopf_control_deg)} deg ` +
        `(period ${fmt(d.period_s, 3)} s, p ${fmt(d.p_min_radps, 3)} to ${fmt(d.p_max_radps, 3)} rad/s, ` +
        `amplitude ${fmt(d.p_amplitude_radps, 3)} rad/s in p, ${fmt(d.alpha_amplitude_deg)} deg in \u03b1, ${fmt(d.beta_amplitude_deg)} deg in \u03b2)`,
    )
    .join("");
}

/** Fill the list under the diagram (#branch-cycles); hidden when the box is off. */
export function renderCycles(cycles, sym) {
  const box = $("branch-cycles");
  const lines = cyclesText(cycles, sym);
  box.hidden = lines.length === 0;
  box.replaceChildren(...lines.map((t) => el("li", { textContent: t })));
  document.body.dataset.cycles = cycles ? String(cycles.families.length) : "";
}

/**
 * The orbit whose envelope point (max or min of `key`) is nearest the
 * pointer in `view`'s pixels: { d, family, orbit, p } with `p` the hit
 * side's max or min of every plotted state (for the markers), or null.
 */
export function nearestOrbit(cycles, key, view, e) {
  if (!cycles) return null;
  const base = key.replace(/_(radps|deg)$/, "");
  let best = null;
  for (const family of cycles.families) {
    for (const orbit of family.orbits) {
      for (const side of ["max", "min"]) {
        const q = view.toPixels(orbit.control_deg, orbit[`${base}_${side}_${key.endsWith("radps") ? "radps" : "deg"}`]);
        const d = Math.hypot(q.px - e.px, q.py - e.py);
        if (!best || d < best.d) best = { d, family, orbit, side };
      }
    }
  }
  if (!best) return null;
  const o = best.orbit;
  const s = best.side;
  best.p = { control_deg: o.control_deg, p_radps: o[`p_${s}_radps`], alpha_deg: o[`alpha_${s}_deg`], beta_deg: o[`beta_${s}_deg`] };
  return best;
}

/** The readout of an orbit hit by nearestOrbit, `sym` the swept control's symbol. */
export function orbitReadout(hit, sym) {
  const o = hit.orbit;
  const mu = o.multipliers
    .map((m) => (Math.abs(m.im) < 1e-9 ? fmt(m.re, 4) : `${fmt(m.re, 4)} ${m.im < 0 ? "\u2212" : "+"} ${fmt(Math.abs(m.im), 4)}i`))
    .join(", ");
  return [
    el("strong", { textContent: `Limit cycle from the Hopf point at ${sym} = ${fmt(hit.family.hopf_control_deg)} deg, orbit at ${sym} = ${fmt(o.control_deg)} deg: ` }),
    `period ${fmt(o.period_s, 3)} s; p ${fmt(o.p_min_radps, 3)} to ${fmt(o.p_max_radps, 3)} rad/s, \u03b1 ${fmt(o.alpha_min_deg)} to ${fmt(o.alpha_max_deg)} deg, ` +
      `\u03b2 ${fmt(o.beta_min_deg)} to ${fmt(o.beta_max_deg)} deg; ${o.stable ? "stable" : `unstable (${o.unstable_multipliers} multiplier${o.unstable_multipliers === 1 ? "" : "s"} outside the unit circle)`}. ` +
      `Floquet multipliers: ${mu}.`,
  ];
}

/**
 * The orbit families as CSV, one row per orbit (the branch panel's "limit
 * cycles CSV" export): family, its curve and Hopf point, the orbit's control
 * (`swept` the sweep's control name, e.g. "da"), period, extremes of p, alpha
 * and beta, stability, the largest multiplier modulus and |mu_1 - 1|.
 */
export function cyclesCsv(cycles, swept) {
  const rows = [];
  cycles.families.forEach((f, i) => {
    f.orbits.forEach((o, k) => {
      const mu = o.multipliers.reduce((m, z) => Math.max(m, z.modulus), 0);
      rows.push([
        i + 1, f.curve, f.hopf_control_deg, f.criticality, k, o.control_deg, o.period_s,
        o.p_min_radps, o.p_max_radps, o.alpha_min_deg, o.alpha_max_deg, o.beta_min_deg, o.beta_max_deg,
        o.stable ? "stable" : "unstable", mu, o.trivial_multiplier_error,
      ]);
    });
  });
  return csv(
    [
      "family", "curve", `hopf_${swept}_deg`, "criticality", "orbit", `${swept}_deg`, "period_s",
      "p_min_radps", "p_max_radps", "alpha_min_deg", "alpha_max_deg", "beta_min_deg", "beta_max_deg",
      "stability", "max_multiplier_modulus", "trivial_multiplier_error",
    ],
    rows,
  );
}
