// The JS half of src/tape.rs (www/js/tape.js) on hand-written tapes, and the
// module's results built with it.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";

import { decodeTape } from "../../www/js/tape.js";
import { loadWasm } from "./support.mjs";

// The op codes as src/tape.rs defines them (`pub mod op`), read from its source, so
// that the hand-written tapes below use the Rust definitions; the Rust unit test
// tape::tests::the_js_decoder_has_the_same_op_codes holds www/js/tape.js to them.
const rustSource = readFileSync(new URL("../../src/tape.rs", import.meta.url), "utf8");
const opBlock = rustSource.slice(rustSource.indexOf("pub mod op {"));
const OP = Object.fromEntries(
  [...opBlock.slice(0, opBlock.indexOf("}")).matchAll(/pub const (\w+): u32 = (\d+);/g)].map((m) => [m[1], Number(m[2])]),
);
const { NULL, TRUE, FALSE, NUMBER, STRING, ARRAY, OBJECT } = OP;
assert.ok(rustSource.includes("pub const END: u32 = u32::MAX;"), "src/tape.rs: END is u32::MAX");
const END = 0xffffffff;
assert.deepEqual(Object.keys(OP), ["NULL", "TRUE", "FALSE", "NUMBER", "STRING", "ARRAY", "OBJECT"]);

/** A tape of `ops`, `nums` and the strings `strs` (as src/tape.rs writes them). */
function tape(ops, nums, strs) {
  const spans = [];
  let at = 0;
  for (const s of strs) {
    spans.push(at, s.length);
    at += s.length;
  }
  return [Uint32Array.from(ops), Float64Array.from(nums), strs.join(""), Uint32Array.from(spans)];
}

let jc;
before(async () => {
  jc = await loadWasm();
});

test("objects in field order, arrays, strings, numbers, null and booleans", () => {
  // strings: 0 "p_radps", 1 "ok", 2 "list", 3 "δa → α", 4 "none"
  const t = tape(
    [OBJECT, 0, NUMBER, 1, TRUE, 2, ARRAY, NUMBER, STRING, 3, OBJECT, END, ARRAY, END, FALSE, END, 4, NULL, END],
    [1.5, -2],
    ["p_radps", "ok", "list", "δa → α", "none"],
  );
  const v = decodeTape(...t);
  assert.deepEqual(v, { p_radps: 1.5, ok: true, list: [-2, "δa → α", {}, [], false], none: null });
  assert.deepEqual(Object.keys(v), ["p_radps", "ok", "list", "none"]);
  assert.equal(Object.getPrototypeOf(v), Object.prototype, "a plain object");
});

test("a key named __proto__ is an own property, the prototype stays Object.prototype", () => {
  const v = decodeTape(...tape([OBJECT, 0, NUMBER, 1, STRING, 2, END], [7], ["__proto__", "b", "x"]));
  assert.equal(Object.getPrototypeOf(v), Object.prototype);
  assert.deepEqual(Object.keys(v), ["__proto__", "b"]);
  assert.equal(Object.getOwnPropertyDescriptor(v, "__proto__").value, 7);
  assert.equal(v.b, "x");
});

test("NaN, infinities and -0 come through as numbers", () => {
  const v = decodeTape(...tape([ARRAY, NUMBER, NUMBER, NUMBER, NUMBER, END], [NaN, Infinity, -Infinity, -0], []));
  assert.ok(Number.isNaN(v[0]));
  assert.deepEqual(v.slice(1, 3), [Infinity, -Infinity]);
  assert.ok(Object.is(v[3], -0));
});

test("a malformed tape is an error, not a wrong value", () => {
  assert.throws(() => decodeTape(...tape([9], [], [])), /unknown op 9/);
  assert.throws(() => decodeTape(...tape([NULL, NULL], [], [])), /left over/);
  assert.throws(() => decodeTape(...tape([NUMBER, NUMBER], [1, 2], [])), /left over/);
});

test("the module's results are plain values: nested objects, arrays, null, enum names", () => {
  const a = jc.Aircraft.preset("paper-fighter");
  try {
    const set = a.findAll({ de_deg: 4, da_deg: 18 });
    assert.deepEqual(Object.keys(set), ["controls", "count", "stable_count", "states", "alpha_samples"]);
    assert.equal(set.states.length, set.count);
    const s = set.states[0];
    assert.equal(typeof s.p_radps, "number");
    assert.ok(["stable", "divergent", "oscillatory"].includes(s.stability), s.stability);
    assert.equal(typeof s.potential_attractor, "boolean");
    assert.equal(s.eigenvalues.length, 5);
    assert.deepEqual(Object.keys(s.eigenvalues[0]), ["re_per_s", "im_radps"]);
    // the same call twice gives equal values (the tape is written afresh each time)
    assert.deepEqual(a.findAll({ de_deg: 4, da_deg: 18 }), set);
  } finally {
    a.free();
  }
});
