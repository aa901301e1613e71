// A plot panel: an SVG drawn by the wasm module (plotters), placed inline,
// with pointer mapping to data coordinates and SVG / PNG export.
import { jc } from "./wasm.js";
import { el, download, slug } from "./dom.js";

/**
 * Draw a small plot with every line style, a legend and a label, and drop it:
 * V8 compiles each wasm function at its first call, and the first diagram's
 * plots were the first calls of the plotting code on the main thread. Called
 * while the worker computes the first sweep, it takes that compile off the
 * first diagram's path (no DOM: empty axes placed in the page cost layout
 * and paint that competed with the sweep). Never throws.
 */
export function warmPlots() {
  try {
    const line = (style, colour, xy) => ({ name: style, points: new Float64Array(xy), style, colour, label: String(colour) });
    jc.plot({
      title: "warm-up",
      x_label: "x (deg)",
      y_label: "y (rad/s)",
      width: 160,
      height: 120,
      series: [line("solid", 0, [0, 0, 1, 1]), line("dashed", 1, [0, 1, 1, 0]), line("dotted", 2, [0, 0.5, 1, 0.5])],
      ref_lines: [{ y: 0 }],
    });
  } catch {
    // the real plots report their own errors
  }
}

export class PlotView {
  /**
   * @param {HTMLElement} container where the picture goes
   * @param {object} opts name (file names), onPointer({x, y, px, py, click}) hover/click in data coordinates
   */
  constructor(container, opts = {}) {
    this.container = container;
    this.name = opts.name || container.id;
    this.onPointer = opts.onPointer || null;
    this.svg = null;
    this.frame = null;
    this.spec = null;
    this.picture = null; // the <svg> element on the page
    this.marker = null; // a <circle> inside it (mark)
  }

  /**
   * The size to draw `spec` at: on a screen narrower than the plot it is
   * drawn at the container's width (so that its text stays about 12-16 px,
   * not scaled down to 5 px on a phone), and in an embed no higher than the
   * window leaves (the diagram must fit an 800x600 iframe).
   */
  fitted(spec) {
    const avail = Math.floor(this.container.clientWidth || spec.width);
    let { width, height } = spec;
    if (avail >= 200 && avail < width) {
      height = Math.round(height * Math.max(0.75, avail / width));
      width = avail;
    }
    if (document.body.classList.contains("embed") && this.container.dataset.fitHeight !== undefined) {
      const room = Math.floor(window.innerHeight - 120);
      if (room >= 200 && room < height) {
        width = Math.min(width, Math.round(width * Math.max(0.8, room / height)));
        height = room;
      }
    }
    return width === spec.width && height === spec.height ? spec : { ...spec, width, height };
  }

  /** Draw `spec` (a PlotSpec). On failure the panel says why; returns false. */
  render(spec) {
    spec = this.fitted(spec);
    let drawn;
    try {
      drawn = jc.plot(spec);
    } catch (err) {
      this.container.replaceChildren(
        el("p", { className: "status error", textContent: `Plot failed: ${err.name}: ${err.message}` }),
      );
      return false;
    }
    // Inline rather than an <img> of a Blob URL: every SVG image is an isolated
    // document of its own, and loading the branch diagram's three was the
    // largest part of each live redraw (README "Benchmarks"). The markup is
    // the module's own (plot/shape.rs; text is escaped there), and a <template>
    // parses it inert; the CSP forbids inline scripts and event handlers besides.
    const tpl = document.createElement("template");
    tpl.innerHTML = drawn.svg;
    const pic = tpl.content.firstElementChild;
    if (!(pic instanceof SVGSVGElement)) {
      this.container.replaceChildren(el("p", { className: "status error", textContent: "Plot failed: the module returned no SVG" }));
      return false;
    }
    this.svg = drawn.svg;
    this.frame = drawn.frame;
    this.spec = spec;
    pic.setAttribute("role", "img");
    pic.setAttribute("aria-label", spec.title || this.name);
    this.picture = pic;
    if (this.onPointer) {
      const send = (e, click) => {
        const d = this.toData(e);
        if (d) this.onPointer({ ...d, click });
      };
      pic.addEventListener("pointermove", (e) => send(e, false));
      pic.addEventListener("click", (e) => send(e, true));
      pic.addEventListener("pointerleave", () => this.onPointer(null));
    }
    // The marker lives in the SVG's own coordinates, so it sits on the point
    // whatever the picture's size on the page (issue 25: it was placed in
    // percent of the wrapper, which is wider than the picture).
    const ns = "http://www.w3.org/2000/svg";
    this.marker = document.createElementNS(ns, "circle");
    this.marker.setAttribute("class", "marker");
    this.marker.setAttribute("r", "6");
    this.marker.setAttribute("fill", "rgba(255,255,255,0.4)");
    this.marker.setAttribute("stroke", "#000");
    this.marker.setAttribute("stroke-width", "2");
    this.marker.setAttribute("pointer-events", "none");
    this.marker.setAttribute("visibility", "hidden");
    pic.append(this.marker);
    const wrap = el("div", { className: "plot-wrap" }, pic);
    this.container.replaceChildren(wrap);
    return true;
  }

  /** Pointer event -> data coordinates of the plot area, or null outside it. */
  toData(e) {
    const f = this.frame;
    if (!f || !this.picture) return null;
    const r = this.picture.getBoundingClientRect();
    const px = ((e.clientX - r.left) * f.width) / r.width;
    const py = ((e.clientY - r.top) * f.height) / r.height;
    if (px < f.left || px > f.right || py < f.top || py > f.bottom) return null;
    return {
      x: f.x_min + ((px - f.left) / (f.right - f.left)) * (f.x_max - f.x_min),
      y: f.y_min + ((f.bottom - py) / (f.bottom - f.top)) * (f.y_max - f.y_min),
      px,
      py,
    };
  }

  /** Data -> picture pixels (of the SVG's own size). */
  toPixels(x, y) {
    const f = this.frame;
    return {
      px: f.left + ((x - f.x_min) / (f.x_max - f.x_min)) * (f.right - f.left),
      py: f.bottom - ((y - f.y_min) / (f.y_max - f.y_min)) * (f.bottom - f.top),
    };
  }

  /** Put the marker on a data point (null hides it). */
  mark(x, y) {
    if (!this.marker) return;
    if (x == null || !this.frame || !this.picture || !Number.isFinite(x) || !Number.isFinite(y)) {
      this.marker.setAttribute("visibility", "hidden");
      this.marker.dataset.x = "";
      return;
    }
    const { px, py } = this.toPixels(x, y);
    this.marker.setAttribute("cx", px.toFixed(2));
    this.marker.setAttribute("cy", py.toFixed(2));
    this.marker.setAttribute("visibility", "visible");
    // the data point, for the tests (marker within 2 px of it)
    this.marker.dataset.x = String(x);
    this.marker.dataset.y = String(y);
  }

  /** `name`: the file's whole name (exports.js plotExports). */
  exportSvg(name) {
    if (this.svg) download(name || `${slug(this.name)}.svg`, this.svg, "image/svg+xml");
  }

  /** Rasterise at twice the size (sharp on print and high-DPI screens). */
  async exportPng(name) {
    if (!this.svg) return;
    const blob = await svgToPng(this.svg, this.frame.width * 2, this.frame.height * 2);
    download(name || `${slug(this.name)}.png`, blob);
  }
}

function svgToPng(svg, width, height) {
  return new Promise((resolve, reject) => {
    const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
    const img = new Image();
    img.onload = () => {
      const c = el("canvas", { width, height });
      const g = c.getContext("2d");
      g.fillStyle = "#fff";
      g.fillRect(0, 0, width, height);
      g.drawImage(img, 0, 0, width, height);
      URL.revokeObjectURL(url);
      c.toBlob((b) => (b ? resolve(b) : reject(new Error("PNG encoding failed"))), "image/png");
    };
    img.onerror = () => {
      URL.revokeObjectURL(url);
      reject(new Error("the SVG could not be rasterised"));
    };
    img.src = url;
  });
}
