// One definition of every request (src/api): the same malformed request gives
// the same error kind and message through the wasm API and through the
// command line (`target/debug/jumpcalc`, built by `cargo test` before the Node
// stage of scripts/test.sh).
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdtempSync, writeFileSync, rmSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { loadWasm, repoText } from "./support.mjs";

const jc = await loadWasm();
const exe = fileURLToPath(new URL("../../target/debug/jumpcalc", import.meta.url));
const haveCli = existsSync(exe);

/** The error of the wasm call f as { kind, message }. */
function jsError(f) {
  try {
    f();
  } catch (e) {
    assert.ok(e instanceof Error, `not an Error: ${e}`);
    return { kind: e.name, message: e.message };
  }
  assert.fail("the wasm call did not throw");
}

/** The error of the command line: "jumpcalc: KIND: message" on stderr, exit 2. */
function cliError(argv) {
  try {
    execFileSync(exe, argv, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
  } catch (e) {
    assert.equal(e.status, 2, `exit status of ${argv.join(" ")}: ${e.stderr}`);
    const line = e.stderr.trim();
    assert.equal(line.split("\n").length, 1, `one line: ${line}`);
    const m = /^jumpcalc: ([A-Za-z]+): (.*)$/.exec(line);
    assert.ok(m, `stderr format: ${line}`);
    return { kind: m[1], message: m[2] };
  }
  assert.fail(`jumpcalc ${argv.join(" ")} did not fail`);
}

const paper = jc.Aircraft.preset("paper-fighter");

// [what, wasm call, CLI arguments]: the same request, malformed.
const SAME = [
  ["angle out of range", () => paper.findAll({ de_deg: 100, da_deg: 0 }), ["pss", "--de", "100", "--da", "0"]],
  ["NaN angle", () => paper.findAll({ de_deg: 4, da_deg: NaN }), ["pss", "--de", "4", "--da", "NaN"]],
  ["wrong type", () => paper.findAll({ de_deg: "x", da_deg: 0 }), ["pss", "--de", "x", "--da", "0"]],
  ["unknown name", () => paper.sweep({ de_deg: 4, gravity: "sideways" }), ["sweep", "--de", "4", "--gravity", "sideways"]],
  ["de required", () => paper.sweep({ from_deg: 0, to_deg: 30, step_deg: 1 }), ["sweep", "--da", "0:30:1"]],
  ["zero step", () => paper.sweep({ de_deg: 4, from_deg: 0, to_deg: 30, step_deg: 0 }), ["sweep", "--de", "4", "--da", "0:30:0"]],
  ["empty range", () => paper.sweep({ de_deg: 4, from_deg: 5, to_deg: 5, step_deg: 1 }), ["sweep", "--de", "4", "--da", "5:5:1"]],
  ["range beyond 90 deg", () => paper.sweep({ de_deg: 4, from_deg: 0, to_deg: 95, step_deg: 1 }), ["sweep", "--de", "4", "--da", "0:95:1"]],
  ["too many sweep points", () => paper.sweep({ de_deg: 4, from_deg: 0, to_deg: 30, step_deg: 1e-4 }), ["sweep", "--de", "4", "--da", "0:30:0.0001"]],
  [
    "reversed alpha range",
    () => paper.findAll({ de_deg: 4, da_deg: 0, alpha_range_deg: [10, -10] }),
    ["pss", "--de", "4", "--da", "0", "--alpha-min", "10", "--alpha-max", "-10"],
  ],
  ["negative slight growth", () => paper.findAll({ de_deg: 4, da_deg: 0, slight_growth_per_s: -1 }), ["pss", "--de", "4", "--da", "0", "--slight-growth", "-1"]],
  ["zero p_max", () => paper.findAll({ de_deg: 4, da_deg: 0, p_max_radps: 0 }), ["pss", "--de", "4", "--da", "0", "--p-max", "0"]],
  [
    "map range step",
    () => paper.envelope({ pair: "da_de", c1: { from_deg: 0, to_deg: 30, step_deg: 0 }, c2: { from_deg: -4, to_deg: 4, step_deg: 4 } }),
    ["envelope", "--da", "0:30:0", "--de", "-4:4:4"],
  ],
  [
    "map step budget",
    () => paper.envelope({ c1: { from_deg: 0, to_deg: 30, step_deg: 10 }, c2: { from_deg: -4, to_deg: 4, step_deg: 4 }, max_steps: 0 }),
    ["envelope", "--da", "0:30:10", "--de", "-4:4:4", "--max-steps", "0"],
  ],
  ["fractional jump", () => paper.sensitivity({ de_deg: 4, jump: 1.5 }), ["sensitivity", "--de", "4", "--jump", "1.5"]],
  ["zero dt", () => paper.simulate({ de_deg: 4, schedule: "0:da=18", dt_s: 0 }), ["simulate", "--de", "4", "--schedule", "0:da=18", "--dt", "0"]],
  ["schedule deflection", () => paper.simulate({ de_deg: 4, schedule: "0:da=100" }), ["simulate", "--de", "4", "--schedule", "0:da=100"]],
  ["unknown controller", () => paper.simulate({ de_deg: 4, schedule: "0:da=18", step_control: "fast" }), ["simulate", "--de", "4", "--schedule", "0:da=18", "--control", "fast"]],
  ["negative window", () => paper.simulate({ de_deg: 4, schedule: "0:da=18", verify: true, window_s: -1 }), ["simulate", "--de", "4", "--schedule", "0:da=18", "--window", "-1"]],
  ["unknown case", () => paper.paperCases({ case: "zero-g" }), ["cases", "--case", "zero-g"]],
];

for (const [what, js, argv] of SAME) {
  test(`same error through the wasm API and the CLI: ${what}`, { skip: !haveCli && "target/debug/jumpcalc not built (cargo test builds it)" }, () => {
    const a = jsError(js);
    const b = cliError(argv);
    assert.deepEqual(b, a, `jumpcalc ${argv.join(" ")}`);
  });
}

test("table limits: checked for the page as for the command line", { skip: !haveCli && "target/debug/jumpcalc not built" }, async () => {
  // the paper fighter with tables that may not be extrapolated (they span alpha -20..40 deg)
  const text = (await repoText("presets/paper-fighter.json"))
    .replace('"extrapolation": "linear"', '"extrapolation": "error"')
    .replace('"alpha_range_deg": [-30, 60]', '"alpha_range_deg": [-20, 40]');
  assert.ok(text.includes('"extrapolation": "error"'));
  const dir = mkdtempSync(join(tmpdir(), "jumpcalc-requests-"));
  try {
    const file = join(dir, "limited.json");
    writeFileSync(file, text);
    const ac = jc.Aircraft.parse(text);
    const a = jsError(() => ac.findAll({ de_deg: 4, da_deg: 0, alpha_range_deg: [-20, 50] }));
    const b = cliError(["pss", "--aircraft", file, "--de", "4", "--da", "0", "--alpha-max", "50"]);
    assert.deepEqual(b, a);
    assert.equal(a.kind, "InvalidValue");
    assert.match(a.message, /tables cover alpha -20\.\.40 deg/);
    // inside the tables both accept it
    assert.ok(ac.findAll({ de_deg: 4, da_deg: 0, alpha_range_deg: [-20, 40] }).count >= 1);
    ac.free();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("unknown keys: an UnknownField naming the key through both", { skip: !haveCli && "target/debug/jumpcalc not built" }, () => {
  const a = jsError(() => paper.findAll({ de_deg: 4, da_deg: 0, bogus: 1 }));
  const b = cliError(["pss", "--de", "4", "--da", "0", "--bogus", "1"]);
  assert.equal(a.kind, "UnknownField");
  assert.equal(b.kind, "UnknownField");
  assert.match(a.message, /unknown field `findAll\.bogus`/);
  assert.match(b.message, /unknown field `--bogus`/);
});

test("the messages name the field and the value", () => {
  const e = jsError(() => paper.findAll({ de_deg: 100, da_deg: 0 }));
  assert.deepEqual(e, { kind: "InvalidValue", message: "`de_deg` = 100: must be finite and within +-90 deg" });
  assert.deepEqual(jsError(() => paper.findAll({ de_deg: "x" })), {
    kind: "InvalidOption",
    message: 'option `de_deg`: invalid type: string "x", expected f64',
  });
  assert.deepEqual(jsError(() => paper.sweep({ de_deg: 4, from_deg: 10, to_deg: 0 })), {
    kind: "InvalidValue",
    message: "`to_deg` = 0: must be greater than from_deg (10)",
  });
  if (!haveCli) console.log("skipped (CLI half): target/debug/jumpcalc not built");
});
