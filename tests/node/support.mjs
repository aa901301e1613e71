// Shared by the Node tests: load the web-target wasm package, and error checks.
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";

const pkg = new URL("../../www/pkg/", import.meta.url);

/** Import www/pkg/jumpcalc.js and initialise it from the .wasm bytes. */
export async function loadWasm() {
  const jc = await import(new URL("jumpcalc.js", pkg));
  const bytes = await readFile(new URL("jumpcalc_bg.wasm", pkg));
  await jc.default({ module_or_path: bytes });
  return jc;
}

/** Call f, expect it to throw a JS Error with the given name; return the error. */
export function throwsKind(f, name) {
  let err;
  try {
    f();
  } catch (e) {
    err = e;
  }
  assert.ok(err instanceof Error, `expected an Error to be thrown, got ${err}`);
  assert.equal(err.name, name, `error name (message: ${err.message})`);
  assert.ok(err.message.length > 0, "error has a message");
  return err;
}

/** Read a repository file as text (path relative to the repository root). */
export function repoText(path) {
  return readFile(new URL(`../../${path}`, import.meta.url), "utf8");
}
