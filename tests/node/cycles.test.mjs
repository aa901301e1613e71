// Node tests of Aircraft.cycles, the limit-cycle families of a sweep: the
// same case as tests/cycles.rs (paper fighter, de = -6 deg, qr term kept,
// a Hopf point on the basic curve near da = 25 deg), through the binding.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { loadWasm, throwsKind } from "./support.mjs";

let jc;
let paper;

before(async () => {
  jc = await loadWasm();
  paper = jc.Aircraft.preset("paper-fighter");
});

const CASE = { de_deg: -6, qr_term: true, swept: "aileron", from_deg: 0, to_deg: 30, step_deg: 0.5 };

test("cycles: a family from every Hopf point of the sweep, orbits in user units", () => {
  const r = paper.cycles(CASE);
  const hopf = r.sweep.critical.stability_changes.filter((s) => s.kind === "hopf");
  assert.ok(hopf.length >= 1, "a Hopf point in the sweep");
  assert.equal(r.cycles.families.length + r.cycles.warnings.length, hopf.length);
  const f = r.cycles.families[0];
  assert.ok(Math.abs(f.hopf_control_deg - 25) < 1, `Hopf at ${f.hopf_control_deg}`);
  assert.ok(f.orbits.length >= 5, `${f.orbits.length} orbits`);
  assert.ok(["supercritical", "subcritical", "undetermined"].includes(f.criticality), f.criticality);
  // the first orbit starts at the Hopf point with the period 2 pi / omega
  const t0 = (2 * Math.PI) / f.hopf_frequency_radps;
  assert.ok(Math.abs(f.orbits[0].period_s - t0) < 0.05 * t0, `T ${f.orbits[0].period_s} vs ${t0}`);
  for (const o of f.orbits) {
    assert.ok(o.control_deg >= -1e-9 && o.control_deg <= 30 + 1e-9, `control ${o.control_deg}`);
    assert.ok(o.p_min_radps <= o.p_max_radps && o.alpha_min_deg <= o.alpha_max_deg && o.beta_min_deg <= o.beta_max_deg);
    assert.equal(o.multipliers.length, 5);
    assert.equal(typeof o.stable, "boolean");
    assert.ok(o.trivial_multiplier_error < 1e-2, `|mu_1 - 1| ${o.trivial_multiplier_error}`);
  }
  // the same sweep as Aircraft.sweep
  assert.deepEqual(r.sweep.critical, paper.sweep(CASE).critical);
});

test("cycles: max_orbits bounds the family; bad options throw Errors named by kind", () => {
  const r = paper.cycles({ ...CASE, max_orbits: 3 });
  for (const f of r.cycles.families) assert.ok(f.orbits.length <= 3, `${f.orbits.length} orbits`);
  throwsKind(() => paper.cycles({ ...CASE, max_orbits: 0 }), "LimitExceeded");
  throwsKind(() => paper.cycles({ ...CASE, cycle: true }), "UnknownField");
  throwsKind(() => paper.cycles({ ...CASE, de_deg: undefined }), "InvalidOption");
});

test("cycles: envelope series for the three plots draw with markers and the legend", () => {
  const r = paper.cycles(CASE);
  const f = r.cycles.families[0];
  for (const key of ["p_radps", "alpha_deg", "beta_deg"]) {
    const s = r.envelopes[key];
    const drawn = s.filter((x) => x.points.length > 0);
    const n = drawn.reduce((k, x) => k + x.points.length, 0);
    // every orbit on the max and the min series, plus one joint per change of stability
    assert.ok(n >= 2 * f.orbits.length, `${key}: ${n} points for ${f.orbits.length} orbits`);
    assert.ok(drawn.every((x) => (x.marker === "filled") === (x.style === "solid")), key);
    const legend = s.filter((x) => x.name).map((x) => x.name);
    assert.ok(legend.every((t) => /^limit cycle \((un)?stable\)$/.test(t)), legend.join());
    const svg = jc.plotSvg({ title: "", x_label: "da", y_label: key, series: s });
    assert.ok(svg.includes("limit cycle ("), "legend drawn");
  }
  const top = r.envelopes.p_radps.find((x) => x.points.length > 0);
  assert.ok(Math.abs(top.points[0][1] - f.orbits[0].p_max_radps) < 1e-12);
});

test("cycles: a stable limit cycle is named as the destination of a jump whose PSS destinations are unstable", () => {
  // the F-104 preset at de = +2 deg with the qr term (tests/cycles.rs): the jump
  // near da = 15.6 deg has only an oscillatory PSS beyond it
  const f104 = jc.Aircraft.preset("f104-jsbsim");
  const r = f104.cycles({ de_deg: 2, qr_term: true, swept: "aileron", from_deg: 0, to_deg: 20, step_deg: 0.5 });
  const j = r.sweep.critical.jumps[0];
  assert.ok(j.destinations.every(([, d]) => d.stability !== "stable"));
  const named = r.cycles.jump_destinations;
  assert.equal(named.length, 1);
  const d = named[0];
  assert.equal(d.jump, 0);
  assert.equal(d.reason, "pss_unstable");
  assert.ok(Math.abs(d.period_s - 18.36) < 0.1, `T ${d.period_s}`);
  assert.ok(d.p_amplitude_radps > 0.3, `${d.p_amplitude_radps}`);
  const fam = r.cycles.families[d.family];
  assert.ok(fam.orbits[d.after_orbit].stable && fam.orbits[d.after_orbit + 1].stable);
});

test("simulate: a periodic end state is checked against the limit cycle shot from it", () => {
  const f104 = jc.Aircraft.preset("f104-jsbsim");
  const r = f104.simulate({ de_deg: 2, da_deg: 16, t_step_s: 1, t_end_s: 200, gravity: "constant", verify: true });
  const c = r.verification.cycle;
  assert.ok(c, "a cycle check");
  assert.equal(c.agrees, true);
  assert.ok(Math.abs(c.predicted.period_s - 14.89) < 0.05, `T ${c.predicted.period_s}`);
  assert.equal(c.predicted.stable, true);
  assert.match(r.verification.cycle_text, /^settles on a limit cycle: period/);
});

test("cycles: the optional progress function is called per orbit, ending at the orbit count", () => {
  const calls = [];
  const r = paper.cycles({ ...CASE, max_orbits: 5 }, (done, total, label) => calls.push({ done, total, label }));
  const fams = r.cycles.families.length + r.cycles.warnings.length;
  const orbits = r.cycles.families.reduce((k, f) => k + f.orbits.length, 0);
  assert.ok(calls.length >= orbits + fams, `${calls.length} calls for ${orbits} orbits`);
  assert.ok(calls.every((c) => c.total === 5 * fams && c.done <= c.total));
  assert.match(calls[calls.length - 1].label, /^family \d+ of \d+, orbit \d+$/);
  // done never goes back
  assert.ok(calls.every((c, i) => i === 0 || c.done >= calls[i - 1].done));
  // without the function: the same result
  assert.deepEqual(paper.cycles({ ...CASE, max_orbits: 5 }).cycles, r.cycles);
});
