// The JS half of src/tape.rs: the module's results arrive as a flat tape
// (op codes, numbers, a string table) and become plain JS values here, in one
// call from the module instead of one per field. wasm-bindgen copies this file
// into pkg/snippets/ and the glue imports it; it must stay self-contained.

const NULL = 0;
const TRUE = 1;
const FALSE = 2;
const NUMBER = 3;
const STRING = 4;
const ARRAY = 5;
const OBJECT = 6;
const END = 0xffffffff;

/**
 * The value encoded by src/tape.rs. `ops` (Uint32Array) and `nums`
 * (Float64Array) may be views of the module's memory: they are read here and
 * not kept. `spans` holds (start, length) pairs of `text`'s strings, in UTF-16 units.
 */
export function decodeTape(ops, nums, text, spans) {
  const strs = new Array(spans.length >> 1);
  for (let i = 0; i < strs.length; i++) strs[i] = text.slice(spans[2 * i], spans[2 * i] + spans[2 * i + 1]);
  let o = 0;
  let n = 0;
  const value = () => {
    const op = ops[o++];
    switch (op) {
      case NUMBER:
        return nums[n++];
      case OBJECT: {
        const obj = {};
        for (let k = ops[o++]; k !== END; k = ops[o++]) {
          const key = strs[k];
          // a map key "__proto__" (from a file) is data: an own property, not the prototype
          if (key === "__proto__") Object.defineProperty(obj, key, { value: value(), enumerable: true, writable: true, configurable: true });
          else obj[key] = value();
        }
        return obj;
      }
      case ARRAY: {
        const arr = [];
        while (ops[o] !== END) arr.push(value());
        o++;
        return arr;
      }
      case STRING:
        return strs[ops[o++]];
      case NULL:
        return null;
      case TRUE:
        return true;
      case FALSE:
        return false;
      default:
        throw new Error(`tape: unknown op ${op} at ${o - 1}`);
    }
  };
  const v = value();
  if (o !== ops.length || n !== nums.length) throw new Error(`tape: ${ops.length - o} ops and ${nums.length - n} numbers left over`);
  return v;
}
