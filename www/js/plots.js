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
    this.marker = el("div", { className: "marker", hidden: true });
  }

  /** Draw `spec` (a PlotSpec). On failure the panel says why; returns false. */
  render(spec) {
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
    const wrap = el("div", { className: "plot-wrap" }, pic, this.marker);
    this.marker.hidden = true;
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
    if (x == null || !this.frame || !this.picture) {
      this.marker.hidden = true;
      return;
    }
    const { px, py } = this.toPixels(x, y);
    this.marker.hidden = false;
    this.marker.style.left = `${(100 * px) / this.frame.width}%`;
    this.marker.style.top = `${(100 * py) / this.frame.height}%`;
  }

  exportSvg(base) {
    if (this.svg) download(`${slug(base || this.name)}.svg`, this.svg, "image/svg+xml");
  }

  /** Rasterise at twice the size (sharp on print and high-DPI screens). */
  async exportPng(base) {
    if (!this.svg) return;
    const blob = await svgToPng(this.svg, this.frame.width * 2, this.frame.height * 2);
    download(`${slug(base || this.name)}.png`, blob);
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
