// DOM helpers. No HTML is ever built from strings: every text from a file,
// the URL or the wasm module reaches the page through textContent.

export const $ = (id) => {
  const el = document.getElementById(id);
  if (!el) throw new Error(`page is missing #${id}`);
  return el;
};

/** Create an element: el("li", { className: "x" }, "text", child, ...). */
export function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === "dataset") Object.assign(e.dataset, v);
    else if (k === "on") for (const [ev, f] of Object.entries(v)) e.addEventListener(ev, f);
    else e[k] = v;
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
}

/**
 * Show a status line: parts are strings or { cls, text } spans.
 * kind: "ok" | "error" | "busy" | "info".
 */
export function setStatus(target, kind, parts) {
  const node = typeof target === "string" ? $(target) : target;
  node.hidden = false;
  node.className = `status ${kind}`;
  node.dataset.state = kind;
  node.replaceChildren();
  for (const p of parts) {
    if (typeof p === "string") node.append(p);
    else node.append(el("span", { className: p.cls, textContent: p.text }));
  }
}

/** The parts of an error message: kind in bold, then the message. */
export function errorParts(what, err) {
  const name = err && typeof err.name === "string" ? err.name : "Error";
  const message = err && typeof err.message === "string" ? err.message : String(err);
  return [`${what}: `, { cls: "err-name", text: name }, " ", message];
}

export function shorten(text, n) {
  return text.length > n ? `${text.slice(0, n - 1)}\u2026` : text;
}

export function fmt(v, digits = 2) {
  return typeof v === "number" && Number.isFinite(v) ? v.toFixed(digits) : String(v);
}

/** Offer `data` (string or Blob) as a download named `name`. */
export function download(name, data, type = "text/plain") {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = el("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A file-name-safe version of a label, at most `max` characters. */
export function slug(text, max = 60) {
  return (
    String(text)
      .toLowerCase()
      .replace(/[^a-z0-9._+-]+/g, "-")
      .replace(/^[-_]+|[-_]+$/g, "")
      .slice(0, max)
      .replace(/[-_]+$/, "") || "jumpcalc"
  );
}

/**
 * A download's name that says aircraft, plot and setting (issue 25): each
 * part is shortened on its own (the aircraft to 40 characters), so a long
 * aircraft name never cuts off what follows. `parts`: [aircraft, ...rest].
 */
export function fileName(parts, ext) {
  const [aircraft, ...rest] = parts.filter((p) => p != null && p !== "");
  const names = [slug(aircraft ?? "jumpcalc", 40), ...rest.map((p) => slug(p, 60))];
  return `${names.join("_")}${ext}`;
}

/** A number for a file name: "-4" -> "m4" (the minus would read as a separator). */
export function numTag(v) {
  return typeof v === "number" && Number.isFinite(v) ? String(Number(v.toFixed(4))).replace("-", "m") : "x";
}

/** A number input's value, or `fallback` when it is empty or not a number. */
export function num(id, fallback = NaN) {
  const v = $(id).valueAsNumber;
  return Number.isFinite(v) ? v : fallback;
}

/**
 * Run `work()` as a panel's job: a busy status, the Run button disabled and
 * Cancel enabled meanwhile. On failure the status says why (a cancel is not
 * an error) and the result is null; the caller draws a non-null result.
 * ids: { status, run, cancel } element ids.
 */
export async function panelJob(ids, text, work) {
  setStatus(ids.status, "busy", [text.busy]);
  $(ids.cancel).disabled = false;
  $(ids.run).disabled = true;
  try {
    return await work();
  } catch (err) {
    if (err.name === "Cancelled") setStatus(ids.status, "info", [text.cancelled ?? "Cancelled."]);
    else setStatus(ids.status, "error", errorParts(text.failed, err));
    return null;
  } finally {
    $(ids.cancel).disabled = true;
    $(ids.run).disabled = false;
  }
}

/**
 * Resolves once the next frame has been painted (a task after its animation
 * frame), or after `maxMs` when no frame comes (a hidden tab draws none).
 */
export function afterPaint(maxMs = 100) {
  return new Promise((resolve) => {
    const timer = setTimeout(resolve, maxMs);
    requestAnimationFrame(() =>
      setTimeout(() => {
        clearTimeout(timer);
        resolve();
      }),
    );
  });
}
