//! Plots drawn in Rust with plotters into SVG strings.
//!
//! The page places the strings inline, so every figure (branch diagrams,
//! time histories) is one call of [`line_plot_svg`] on a [`PlotSpec`].
//!
//! plotters draws the background, map cells, grid and axes; the curves,
//! reference lines and legend are written by this module (one element per
//! curve, with an SVG dash pattern, see `shape.rs`), and so is the text (title,
//! axis labels, ticks, legend, curve labels) as SVG `<text>` elements, because
//! on wasm32 plotters measures every text through the DOM with an inline
//! `style` attribute: that traps in Node and Web Workers and is blocked by
//! the page's CSP (`style-src 'self'`). So this works the same natively, in
//! Node, in a Worker and on the page, with identical output.
//!
//! Nothing here panics on input: non-finite points split a curve into
//! separate pieces (use `NaN` to break a branch), empty or degenerate data
//! get a unit range, and sizes and counts are bounded.

pub mod cycles;
mod legend;
mod shape;

pub use legend::LegendPlace;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use shape::{Dash, Shape};

use crate::Error;

/// Colour-blind-safe colours in the order series use them: the Okabe-Ito
/// palette (blue, vermillion, bluish green, orange, reddish purple, sky blue,
/// black, yellow), then Paul Tol's "muted" colours that are not too close to
/// those (indigo, rose, green, wine, olive, teal, sand, purple), so that a
/// diagram of a dozen curves does not repeat a colour.
pub const PALETTE: [(u8, u8, u8); 16] = [
    (0x00, 0x72, 0xB2),
    (0xD5, 0x5E, 0x00),
    (0x00, 0x9E, 0x73),
    (0xE6, 0x9F, 0x00),
    (0xCC, 0x79, 0xA7),
    (0x56, 0xB4, 0xE9),
    (0x00, 0x00, 0x00),
    (0xF0, 0xE4, 0x42),
    (0x33, 0x22, 0x88),
    (0xCC, 0x66, 0x77),
    (0x11, 0x77, 0x33),
    (0x88, 0x22, 0x55),
    (0x99, 0x99, 0x33),
    (0x44, 0xAA, 0x99),
    (0xDD, 0xCC, 0x77),
    (0xAA, 0x44, 0x99),
];

/// Smallest and largest accepted plot side, pixels.
pub const MIN_SIDE: u32 = 120;
pub const MAX_SIDE: u32 = 4000;
/// Bounds on the work one plot may ask for.
pub const MAX_SERIES: usize = 256; // a sweep's curves plus the limit-cycle envelopes (two per stability run)
pub const MAX_POINTS: usize = 200_000;
pub const MAX_REF_LINES: usize = 32;
pub const MAX_CELLS: usize = 250_000;
pub const MAX_SHADES: usize = 8;

/// Light fills for map cells (categories of a grid), colour-blind-safe and
/// pale enough that the palette's curves stay readable on top: light grey,
/// pale blue, pale green, pale orange, pale purple, pale sky, mid grey, pale yellow.
pub const SHADES: [(u8, u8, u8); MAX_SHADES] = [
    (0xEE, 0xEE, 0xEE),
    (0xB9, 0xD3, 0xEA),
    (0xB3, 0xE0, 0xD3),
    (0xF7, 0xD9, 0x9F),
    (0xEB, 0xC6, 0xDB),
    (0xCF, 0xE8, 0xF8),
    (0xBD, 0xBD, 0xBD),
    (0xFA, 0xF4, 0xB8),
];

/// How a series is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineStyle {
    #[default]
    Solid,
    Dashed,
    Dotted,
}

/// A marker drawn at every point of a series (limit-cycle envelopes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Marker {
    /// A filled disc (stable orbits).
    Filled,
    /// A white disc with the series' colour as its outline (unstable orbits).
    Open,
}

/// One curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points; a non-finite point breaks the curve.
    pub points: Vec<(f64, f64)>,
    #[serde(default)]
    pub style: LineStyle,
    /// Index into [`PALETTE`] (taken modulo its length); default: the series' position.
    #[serde(default)]
    pub colour: Option<usize>,
    /// Short text drawn next to the curve (e.g. a curve number "3").
    #[serde(default)]
    pub label: Option<String>,
    /// A marker at each point, drawn over the line (default none).
    #[serde(default)]
    pub marker: Option<Marker>,
}

/// A horizontal reference line (e.g. a commanded value or zero).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefLine {
    pub y: f64,
    #[serde(default)]
    pub label: Option<String>,
}

/// A filled rectangle of a map (one grid cell), in data coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cell {
    /// Centre.
    pub x: f64,
    pub y: f64,
    /// Full width and height.
    pub w: f64,
    pub h: f64,
    /// Index into [`SHADES`].
    pub shade: usize,
}

/// A legend entry for a shade of the cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadeName {
    pub shade: usize,
    pub name: String,
}

/// Where the plot area sits in the picture and which data range it shows,
/// so that the page can map a pointer position to data coordinates
/// (`x = x_min + (px - left) / (right - left) * (x_max - x_min)`, y upwards from `bottom`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub left: i32,
    pub right: i32,
    pub top: i32,
    pub bottom: i32,
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
}

/// Everything one line plot needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    pub title: String,
    /// Axis labels, with units, e.g. "aileron deflection (deg)".
    pub x_label: String,
    pub y_label: String,
    #[serde(default = "default_width")]
    pub width: u32,
    #[serde(default = "default_height")]
    pub height: u32,
    #[serde(default)]
    pub series: Vec<Series>,
    #[serde(default)]
    pub ref_lines: Vec<RefLine>,
    /// Fixed axis ranges; default: the data's range with a margin.
    #[serde(default)]
    pub x_range: Option<(f64, f64)>,
    #[serde(default)]
    pub y_range: Option<(f64, f64)>,
    /// Filled cells drawn under the grid lines and curves (maps).
    #[serde(default)]
    pub cells: Vec<Cell>,
    /// Legend entries of the cell shades.
    #[serde(default)]
    pub shade_names: Vec<ShadeName>,
    /// Where the legend goes (default: below the plot area, off the data).
    #[serde(default)]
    pub legend: LegendPlace,
}

fn default_width() -> u32 {
    640
}
fn default_height() -> u32 {
    420
}

impl PlotSpec {
    /// An empty plot of the default size.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        PlotSpec {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            width: default_width(),
            height: default_height(),
            series: Vec::new(),
            ref_lines: Vec::new(),
            x_range: None,
            y_range: None,
            cells: Vec::new(),
            shade_names: Vec::new(),
            legend: LegendPlace::default(),
        }
    }

    fn validate(&self) -> Result<(), Error> {
        for (name, v) in [("plot.width", self.width), ("plot.height", self.height)] {
            if !(MIN_SIDE..=MAX_SIDE).contains(&v) {
                return Err(Error::option(
                    name,
                    format!("{v} px is outside {MIN_SIDE}..={MAX_SIDE}"),
                ));
            }
        }
        if self.series.len() > MAX_SERIES {
            return Err(Error::LimitExceeded {
                what: "plot series",
                limit: MAX_SERIES,
                requested: self.series.len(),
            });
        }
        let points: usize = self.series.iter().map(|s| s.points.len()).sum();
        if points > MAX_POINTS {
            return Err(Error::LimitExceeded {
                what: "plot points",
                limit: MAX_POINTS,
                requested: points,
            });
        }
        if self.ref_lines.len() > MAX_REF_LINES {
            return Err(Error::LimitExceeded {
                what: "plot reference lines",
                limit: MAX_REF_LINES,
                requested: self.ref_lines.len(),
            });
        }
        if self.cells.len() > MAX_CELLS {
            return Err(Error::LimitExceeded {
                what: "plot cells",
                limit: MAX_CELLS,
                requested: self.cells.len(),
            });
        }
        if self.shade_names.len() > MAX_SHADES {
            return Err(Error::LimitExceeded {
                what: "plot shade names",
                limit: MAX_SHADES,
                requested: self.shade_names.len(),
            });
        }
        for (name, r) in [
            ("plot.x_range", self.x_range),
            ("plot.y_range", self.y_range),
        ] {
            if let Some((a, b)) = r {
                if !(usable(a) && usable(b) && widen(a, b) == (a, b)) {
                    return Err(Error::option(
                        name,
                        format!(
                            "({a}, {b}) is not an increasing range within +-{MAX_COORD:e} \
                             wide enough to draw"
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The palette colour for a series at `position` with an optional explicit index.
pub fn series_colour(position: usize, colour: Option<usize>) -> RGBColor {
    let (r, g, b) = PALETTE[colour.unwrap_or(position) % PALETTE.len()];
    RGBColor(r, g, b)
}

/// The pieces of a curve between non-finite points (pieces with one point are kept).
fn pieces(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for &(x, y) in points {
        if usable(x) && usable(y) {
            cur.push((x, y));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Largest coordinate magnitude drawn; points beyond it break the curve
/// (plotters' tick generation misbehaves near the f64 limits).
pub const MAX_COORD: f64 = 1e15;

fn usable(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_COORD
}

/// Widen `(lo, hi)` so that its span is resolvable (at least 1e-9 of its
/// magnitude and 1e-12 absolute).
fn widen(lo: f64, hi: f64) -> (f64, f64) {
    let min_span = (lo.abs().max(hi.abs()) * 1e-9).max(1e-12);
    if hi - lo >= min_span {
        return (lo, hi);
    }
    let mid = 0.5 * (lo + hi);
    let pad = if mid.abs() > 1e-9 {
        mid.abs() * 0.05
    } else {
        1.0
    };
    (mid - pad, mid + pad)
}

/// A finite increasing range covering the usable `values` with a 4 % margin.
fn auto_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| usable(*v)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (0.0, 1.0);
    }
    let m = (hi - lo) * 0.04;
    widen(lo - m, hi + m)
}

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::option("plot", format!("drawing failed: {e}"))
}

/// Ticks at 1-2-5 steps covering `(lo, hi)`, about `target` of them, and the step.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, f64) {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) || target == 0 {
        return (Vec::new(), 0.0);
    }
    let raw = span / target as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|st| span / st <= target as f64 + 0.5)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil();
    let mut ticks = Vec::new();
    let mut k = first;
    while ticks.len() < 4 * target + 4 {
        let v = k * step;
        if v > hi + step * 1e-9 {
            break;
        }
        // Snap values that are zero up to rounding.
        ticks.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        k += 1.0;
    }
    (ticks, step)
}

/// Tick label text for `v` on an axis with tick spacing `step`.
pub fn tick_label(v: f64, step: f64) -> String {
    let big = v.abs().max(step.abs());
    if big >= 1e6 || (step.abs() < 1e-4 && step != 0.0) {
        let s = format!("{v:.2e}");
        return s.replace("e0", "").replace(".00e", "e");
    }
    let decimals = if step > 0.0 {
        (-(step.log10().floor()) as i64).clamp(0, 6) as usize + usize::from(is_quarter(step))
    } else {
        0
    };
    format!("{v:.decimals$}")
}

fn is_quarter(step: f64) -> bool {
    let mag = 10f64.powf(step.log10().floor());
    ((step / mag) - 2.5).abs() < 1e-9
}

/// Escape text for SVG character data and attribute values.
fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Text drawn by this module (not by plotters: on wasm32 plotters measures
/// text through the DOM with inline styles, which traps outside a page and
/// breaks under a strict CSP). Widths are estimated; anchors do the aligning.
struct TextItem {
    x: i32,
    y: i32,
    text: String,
    size: u32,
    anchor: &'static str,
    colour: RGBColor,
    bold: bool,
    rotate: bool,
    halo: bool,
}

impl TextItem {
    fn new(x: i32, y: i32, text: &str, size: u32, anchor: &'static str) -> Self {
        TextItem {
            x,
            y,
            text: text.to_string(),
            size,
            anchor,
            colour: RGBColor(0x22, 0x22, 0x22),
            bold: false,
            rotate: false,
            halo: false,
        }
    }

    fn svg(&self) -> String {
        let mut s = format!(
            "<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" text-anchor=\"{}\" fill=\"{}\"",
            self.x,
            self.y,
            self.size,
            self.anchor,
            shape::hex(self.colour)
        );
        if self.bold {
            s.push_str(" font-weight=\"bold\"");
        }
        if self.rotate {
            s.push_str(&format!(
                " transform=\"rotate(-90, {}, {})\"",
                self.x, self.y
            ));
        }
        if self.halo {
            s.push_str(" stroke=\"#FFFFFF\" stroke-width=\"3\" paint-order=\"stroke\"");
        }
        s.push('>');
        s.push_str(&xml_escape(&self.text));
        s.push_str("</text>\n");
        s
    }
}

/// Rough width of `text` at `size` px in a sans-serif font.
fn text_width(text: &str, size: u32) -> i32 {
    (text.chars().count() as f64 * size as f64 * 0.56).ceil() as i32
}

/// `text`, shortened with an ellipsis to about `max_w` px at `size`.
fn fit(text: &str, size: u32, max_w: i32) -> String {
    if text_width(text, size) <= max_w {
        return text.to_string();
    }
    let keep = ((max_w as f64 / (size as f64 * 0.56)).floor() as usize).saturating_sub(1);
    let mut s: String = text.chars().take(keep).collect();
    s.push('\u{2026}');
    s
}

/// Clip the segment a-b to the box; `None` when it lies outside (Liang-Barsky).
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    xr: (f64, f64),
    yr: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - xr.0),
        (dx, xr.1 - a.0),
        (-dy, a.1 - yr.0),
        (dy, yr.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// The visible pieces of a piece of curve inside the axis box.
fn clip_piece(piece: &[(f64, f64)], xr: (f64, f64), yr: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: (f64, f64)| p.0 >= xr.0 && p.0 <= xr.1 && p.1 >= yr.0 && p.1 <= yr.1;
    if piece.iter().all(|&p| inside(p)) {
        return vec![piece.to_vec()];
    }
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    if piece.len() == 1 && inside(piece[0]) {
        return vec![piece.to_vec()];
    }
    for w in piece.windows(2) {
        match clip_segment(w[0], w[1], xr, yr) {
            Some((p, q)) => {
                if cur.last() != Some(&p) {
                    if !cur.is_empty() {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.push(p);
                }
                cur.push(q);
            }
            None => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Draw `spec` as a standalone SVG document.
pub fn line_plot_svg(spec: &PlotSpec) -> Result<String, Error> {
    line_plot(spec).map(|(svg, _)| svg)
}

/// [`line_plot_svg`] and the plot's [`Frame`].
pub fn line_plot(spec: &PlotSpec) -> Result<(String, Frame), Error> {
    spec.validate()?;
    let mut svg = String::new();
    let (Drawn { texts, shapes }, frame) = {
        let root = SVGBackend::with_string(&mut svg, (spec.width, spec.height)).into_drawing_area();
        let drawn = draw(spec, &root)?;
        root.present().map_err(plot_error)?;
        drawn
    };
    let Some(end) = svg.rfind("</svg>") else {
        return Err(plot_error("the SVG backend wrote no closing tag"));
    };
    let mut layer = String::new();
    for s in &shapes {
        s.write_svg(&mut layer);
    }
    layer.push_str("<g class=\"text\">\n");
    for t in &texts {
        layer.push_str(&t.svg());
    }
    layer.push_str("</g>\n");
    svg.insert_str(end, &layer);
    Ok((svg, frame))
}

const GRID: RGBColor = RGBColor(0xE4, 0xE4, 0xE4);
const AXIS: RGBColor = RGBColor(0x44, 0x44, 0x44);
const REF: RGBColor = RGBColor(0x77, 0x77, 0x77);

/// What [`draw`] leaves to be written after plotters' part, in drawing order.
struct Drawn {
    shapes: Vec<Shape>,
    texts: Vec<TextItem>,
}

fn draw(
    spec: &PlotSpec,
    root: &DrawingArea<SVGBackend<'_>, Shift>,
) -> Result<(Drawn, Frame), Error> {
    let mut texts = Vec::new();
    let mut shapes = Vec::new();
    root.fill(&WHITE).map_err(plot_error)?;
    let cell_corners: Vec<(f64, f64)> = spec
        .cells
        .iter()
        .flat_map(|c| {
            [
                (c.x - 0.5 * c.w, c.y - 0.5 * c.h),
                (c.x + 0.5 * c.w, c.y + 0.5 * c.h),
            ]
        })
        .collect();
    let all = || {
        spec.series
            .iter()
            .flat_map(|s| s.points.iter())
            .chain(cell_corners.iter())
    };
    let x_range = spec
        .x_range
        .unwrap_or_else(|| auto_range(all().filter(|p| usable(p.1)).map(|p| p.0)));
    let y_range = spec.y_range.unwrap_or_else(|| {
        auto_range(
            all()
                .filter(|p| usable(p.0))
                .map(|p| p.1)
                .chain(spec.ref_lines.iter().map(|r| r.y)),
        )
    });
    let (w, h) = (spec.width as i32, spec.height as i32);
    let title = legend::title_lines(&spec.title, 16, w - 16);
    let title_h = match title.len() {
        0 => 12,
        1 if spec.title.is_empty() => 12,
        1 => 34,
        _ => 52,
    };
    let entries = legend_entries(spec);
    let below = if spec.legend == LegendPlace::Below {
        legend::rows(&entries, w)
    } else {
        Vec::new()
    };
    let below_h = legend::below_height(&below);
    let chart = ChartBuilder::on(root)
        .margin_top(title_h)
        .margin_right(18)
        .margin_left(6)
        .margin_bottom(6 + below_h as u32)
        .x_label_area_size(42)
        .y_label_area_size(64)
        .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)
        .map_err(plot_error)?;
    let area = chart.plotting_area();
    let (px, py) = area.get_pixel_range();
    let at = |x: f64, y: f64| chart.backend_coord(&(x, y));
    let frame = Frame {
        width: spec.width,
        height: spec.height,
        left: px.start,
        right: px.end,
        top: py.start,
        bottom: py.end,
        x_min: x_range.0,
        x_max: x_range.1,
        y_min: y_range.0,
        y_max: y_range.1,
    };

    // Map cells, clipped to the plot area.
    for c in &spec.cells {
        let (x0, x1) = (c.x - 0.5 * c.w, c.x + 0.5 * c.w);
        let (y0, y1) = (c.y - 0.5 * c.h, c.y + 0.5 * c.h);
        if !([x0, x1, y0, y1].iter().all(|v| usable(*v)) && x1 > x0 && y1 > y0) {
            continue;
        }
        let (x0, x1) = (x0.max(x_range.0), x1.min(x_range.1));
        let (y0, y1) = (y0.max(y_range.0), y1.min(y_range.1));
        if x1 <= x0 || y1 <= y0 {
            continue;
        }
        let (r, g, b) = SHADES[c.shade % MAX_SHADES];
        root.draw(&Rectangle::new(
            [at(x0, y1), at(x1, y0)],
            RGBColor(r, g, b).filled(),
        ))
        .map_err(plot_error)?;
    }

    // Grid, ticks and tick labels.
    let (xt, xstep) = nice_ticks(x_range.0, x_range.1, ((w - 90) / 80).clamp(2, 10) as usize);
    let (yt, ystep) = nice_ticks(y_range.0, y_range.1, ((h - 90) / 45).clamp(2, 10) as usize);
    for &x in &xt {
        let (bx, _) = at(x, y_range.0);
        root.draw(&PathElement::new(vec![(bx, py.start), (bx, py.end)], GRID))
            .map_err(plot_error)?;
        root.draw(&PathElement::new(
            vec![(bx, py.end), (bx, py.end + 5)],
            AXIS,
        ))
        .map_err(plot_error)?;
        texts.push(TextItem::new(
            bx,
            py.end + 18,
            &tick_label(x, xstep),
            12,
            "middle",
        ));
    }
    for &y in &yt {
        let (_, by) = at(x_range.0, y);
        root.draw(&PathElement::new(vec![(px.start, by), (px.end, by)], GRID))
            .map_err(plot_error)?;
        root.draw(&PathElement::new(
            vec![(px.start - 5, by), (px.start, by)],
            AXIS,
        ))
        .map_err(plot_error)?;
        texts.push(TextItem::new(
            px.start - 8,
            by + 4,
            &tick_label(y, ystep),
            12,
            "end",
        ));
    }
    root.draw(&Rectangle::new(
        [(px.start, py.start), (px.end, py.end)],
        AXIS.stroke_width(1),
    ))
    .map_err(plot_error)?;

    // Title and axis labels.
    if !spec.title.is_empty() {
        for (k, line) in title.iter().enumerate() {
            let mut t = TextItem::new(w / 2, 22 + 18 * k as i32, line, 16, "middle");
            t.bold = true;
            texts.push(t);
        }
    }
    texts.push(TextItem::new(
        (px.start + px.end) / 2,
        h - 10 - below_h,
        &spec.x_label,
        14,
        "middle",
    ));
    let mut yl = TextItem::new(18, (py.start + py.end) / 2, &spec.y_label, 14, "middle");
    yl.rotate = true;
    texts.push(yl);

    // Reference lines.
    for r in &spec.ref_lines {
        if !(usable(r.y) && r.y >= y_range.0 && r.y <= y_range.1) {
            continue;
        }
        let (_, by) = at(x_range.0, r.y);
        shapes.push(Shape::line(
            [(px.start, by), (px.end, by)],
            REF,
            1,
            Dash::Dashed { on: 6, off: 4 },
        ));
        if let Some(label) = &r.label {
            let mut t = TextItem::new(px.start + 6, by - 4, label, 12, "start");
            t.colour = REF;
            t.halo = true;
            texts.push(t);
        }
    }

    // Series.
    let mut labels = legend::LabelPlacer::new((px.start, py.start, px.end, py.end));
    for (i, s) in spec.series.iter().enumerate() {
        let colour = series_colour(i, s.colour);
        let visible: Vec<Vec<(f64, f64)>> = pieces(&s.points)
            .iter()
            .flat_map(|p| clip_piece(p, x_range, y_range))
            .collect();
        for piece in &visible {
            if let [p] = piece[..] {
                shapes.push(Shape::Dot {
                    at: at(p.0, p.1),
                    r: 2,
                    colour,
                });
                continue;
            }
            let path = piece.iter().map(|&(x, y)| at(x, y));
            shapes.push(match s.style {
                LineStyle::Solid => Shape::line(path, colour, 2, Dash::Solid),
                LineStyle::Dashed => Shape::line(path, colour, 2, Dash::Dashed { on: 8, off: 5 }),
                LineStyle::Dotted => Shape::line(path, colour, 3, Dash::Dotted { every: 6 }),
            });
        }
        if let Some(m) = s.marker {
            for &(x, y) in visible.iter().flatten() {
                shapes.push(match m {
                    Marker::Filled => Shape::Dot {
                        at: at(x, y),
                        r: 3,
                        colour,
                    },
                    Marker::Open => Shape::Ring {
                        at: at(x, y),
                        r: 3,
                        colour,
                    },
                });
            }
        }
        if let Some(label) = &s.label {
            // Along the longest visible piece, where no other label is.
            if let Some(piece) = visible.iter().max_by_key(|p| p.len()) {
                let pix: Vec<(i32, i32)> = piece.iter().map(|&(x, y)| at(x, y)).collect();
                if let Some((bx, by)) = labels.place(label, 13, &legend::label_candidates(&pix)) {
                    let mut t = TextItem::new(bx, by, label, 13, "start");
                    t.colour = colour;
                    t.bold = true;
                    t.halo = true;
                    texts.push(t);
                }
            }
        }
    }

    if !below.is_empty() {
        legend::draw_below(
            &entries,
            &below,
            px.start,
            h - below_h,
            w,
            &mut shapes,
            &mut texts,
        );
    } else if !entries.is_empty() {
        let samples = curve_samples(spec, x_range, y_range, &at);
        let area = (px.start, py.start, px.end, py.end);
        legend::draw_inside(&entries, area, &samples, &mut shapes, &mut texts);
    }
    Ok((Drawn { shapes, texts }, frame))
}

/// The legend's entries: the shades of the cells, then the named series.
fn legend_entries(spec: &PlotSpec) -> Vec<legend::Entry<'_>> {
    let mut out: Vec<legend::Entry<'_>> = spec
        .shade_names
        .iter()
        .map(|n| {
            let (r, g, b) = SHADES[n.shade % MAX_SHADES];
            (n.name.as_str(), None, RGBColor(r, g, b))
        })
        .collect();
    for (i, s) in spec.series.iter().enumerate() {
        if !s.name.is_empty() {
            out.push((s.name.as_str(), Some(s.style), series_colour(i, s.colour)));
        }
    }
    out
}

/// Pixel samples along every drawn curve (every ~6 px of each segment).
fn curve_samples(
    spec: &PlotSpec,
    x_range: (f64, f64),
    y_range: (f64, f64),
    at: &dyn Fn(f64, f64) -> (i32, i32),
) -> Vec<(i32, i32)> {
    let mut samples: Vec<(i32, i32)> = Vec::new();
    for sr in &spec.series {
        for piece in pieces(&sr.points) {
            for piece in clip_piece(&piece, x_range, y_range) {
                let px_pts: Vec<(i32, i32)> = piece.iter().map(|&(x, y)| at(x, y)).collect();
                samples.extend(px_pts.first().copied());
                for w in px_pts.windows(2) {
                    let (dx, dy) = ((w[1].0 - w[0].0) as f64, (w[1].1 - w[0].1) as f64);
                    let n = ((dx.hypot(dy) / 6.0).ceil() as usize).clamp(1, 400);
                    for k in 1..=n {
                        let t = k as f64 / n as f64;
                        samples.push((
                            w[0].0 + (dx * t).round() as i32,
                            w[0].1 + (dy * t).round() as i32,
                        ));
                    }
                }
            }
        }
    }
    samples
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> PlotSpec {
        let mut s = PlotSpec::new("Roll rate vs aileron", "aileron (deg)", "p (deg/s)");
        s.series.push(Series {
            name: "stable branch".into(),
            points: (0..20).map(|i| (i as f64, (i as f64).sin())).collect(),
            style: LineStyle::Solid,
            colour: None,
            label: Some("C1".into()),
            marker: None,
        });
        s.series.push(Series {
            name: "unstable branch".into(),
            points: vec![
                (0.0, 2.0),
                (5.0, 3.0),
                (f64::NAN, f64::NAN),
                (8.0, 1.0),
                (12.0, -1.0),
            ],
            style: LineStyle::Dashed,
            colour: Some(1),
            label: None,
            marker: None,
        });
        s.series.push(Series {
            name: "dotted".into(),
            points: vec![(0.0, -2.0), (19.0, -2.5)],
            style: LineStyle::Dotted,
            colour: None,
            label: None,
            marker: None,
        });
        s.ref_lines.push(RefLine {
            y: 0.0,
            label: Some("zero".into()),
        });
        s
    }

    #[test]
    fn svg_contains_title_labels_and_series() {
        let svg = line_plot_svg(&spec()).expect("plot");
        assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
        for text in [
            "Roll rate vs aileron",
            "aileron (deg)",
            "p (deg/s)",
            "stable branch",
            "unstable branch",
            "dotted",
            "zero",
            ">C1</text>",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        assert!(svg.contains("#0072B2"), "palette colour of series 0");
        assert!(svg.contains("#D55E00"), "palette colour of series 1");
        // Dotted series are one line of round dots.
        assert!(svg.contains("stroke-linecap=\"round\" stroke-dasharray=\"0 6\""));
        assert!(!svg.contains("<circle"));
        // The curve label is in its series' colour; all text is in the text layer.
        let label = svg
            .lines()
            .find(|l| l.ends_with(">C1</text>"))
            .expect("label");
        assert!(label.contains("fill=\"#0072B2\""), "{label}");
        let layer = svg.find("<g class=\"text\">").expect("text layer");
        assert!(!svg[..layer].contains("<text"), "plotters drew text itself");
        assert!(svg.trim_end().ends_with("</svg>"));
        // Tick labels of the x axis (0..19 with a 4 % margin).
        for t in [">0</text>", ">5</text>", ">10</text>", ">15</text>"] {
            assert!(svg.contains(t), "missing tick {t}");
        }
    }

    #[test]
    fn long_titles_are_shortened_and_legend_avoids_data() {
        let mut s = PlotSpec::new(&"very long title ".repeat(20), "x", "y");
        s.width = 300;
        s.legend = LegendPlace::Inside;
        s.series.push(Series {
            name: "upper right data".into(),
            points: (0..=40).map(|i| (10.0 + i as f64 * 0.25, 10.0)).collect(),
            style: LineStyle::Solid,
            colour: None,
            label: None,
            marker: None,
        });
        s.series.push(Series {
            name: String::new(),
            points: vec![(0.0, 0.0)],
            style: LineStyle::Solid,
            colour: None,
            label: None,
            marker: None,
        });
        let svg = line_plot_svg(&s).expect("plot");
        assert!(svg.contains('\u{2026}'), "title shortened");
        let legend = svg
            .lines()
            .find(|l| l.ends_with(">upper right data</text>"))
            .expect("legend text");
        // Data fill the top and the bottom-left corner: the legend goes bottom right.
        let y: i32 = legend
            .split(" y=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .and_then(|v| v.parse().ok())
            .expect("y");
        assert!(y > 250, "{legend}");
    }

    #[test]
    fn ticks_are_nice() {
        let (t, step) = nice_ticks(-0.3, 10.2, 5);
        assert_eq!(step, 2.0);
        assert_eq!(t, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let (t, step) = nice_ticks(0.0, 1.0, 4);
        assert_eq!(step, 0.25);
        assert_eq!(tick_label(t[1], step), "0.25");
        assert_eq!(tick_label(-0.0000001, 0.5), "-0.0");
        assert_eq!(tick_label(3.0, 1.0), "3");
        assert_eq!(tick_label(2.5e7, 1e7), "2.50e7");
        assert!(nice_ticks(1.0, 1.0, 5).0.is_empty());
        assert!(nice_ticks(f64::NAN, 1.0, 5).0.is_empty());
        let (t, _) = nice_ticks(-1e15, 1e15, 10);
        assert!(t.len() <= 44);
    }

    #[test]
    fn curves_are_clipped_to_fixed_ranges() {
        let xr = (0.0, 1.0);
        let yr = (0.0, 1.0);
        assert_eq!(
            clip_segment((-1.0, 0.5), (2.0, 0.5), xr, yr),
            Some(((0.0, 0.5), (1.0, 0.5)))
        );
        assert_eq!(clip_segment((-1.0, 2.0), (-0.5, 3.0), xr, yr), None);
        let p = clip_piece(&[(0.5, 0.5), (0.5, 2.0), (0.6, 2.0), (0.6, 0.5)], xr, yr);
        assert_eq!(
            p,
            vec![vec![(0.5, 0.5), (0.5, 1.0)], vec![(0.6, 1.0), (0.6, 0.5)]]
        );
    }

    #[test]
    fn user_text_is_escaped() {
        let mut s = PlotSpec::new("<script>alert(1)</script>", "a & b", "\"q\"");
        s.series.push(Series {
            name: "<img src=x>".into(),
            points: vec![(0.0, 0.0), (1.0, 1.0)],
            style: LineStyle::Solid,
            colour: None,
            label: Some("</text>".into()),
            marker: None,
        });
        let svg = line_plot_svg(&s).expect("plot");
        assert!(
            !svg.contains("<script") && !svg.contains("<img") && !svg.contains("</text></text>")
        );
        assert!(svg.contains("&lt;script&gt;") && svg.contains("a &amp; b"));
    }

    #[test]
    fn line_styles_differ() {
        let mut s = PlotSpec::new("t", "x", "y");
        let pts: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, i as f64)).collect();
        let mut out = Vec::new();
        for style in [LineStyle::Solid, LineStyle::Dashed, LineStyle::Dotted] {
            s.series = vec![Series {
                name: String::new(),
                points: pts.clone(),
                style,
                colour: None,
                label: None,
                marker: None,
            }];
            let svg = line_plot_svg(&s).expect("plot");
            out.push((
                svg.matches("stroke=\"#0072B2\"").count(),
                svg.matches("stroke-dasharray=\"8 5\"").count(),
                svg.matches("stroke-dasharray=\"0 6\"").count(),
            ));
        }
        // Each style is one polyline, with its own dash pattern.
        assert_eq!(out, [(1, 0, 0), (1, 1, 0), (1, 0, 1)]);
    }

    #[test]
    fn degenerate_input_does_not_panic() {
        let mut s = PlotSpec::new("", "", "");
        assert!(line_plot_svg(&s).is_ok());
        s.series.push(Series {
            name: "nan".into(),
            points: vec![
                (f64::NAN, 1.0),
                (f64::INFINITY, f64::NEG_INFINITY),
                (1.0, 1.0),
            ],
            style: LineStyle::Dotted,
            colour: Some(usize::MAX),
            label: Some("x".into()),
            marker: None,
        });
        s.ref_lines.push(RefLine {
            y: f64::NAN,
            label: None,
        });
        assert!(line_plot_svg(&s).is_ok());
        s.series[0].points = vec![(1e308, -1e308), (-1e308, 1e308), (0.0, 1.0)];
        assert!(line_plot_svg(&s).is_ok());
        s.series[0].points = vec![(1e14, -1e14), (-1e14, 1e14)];
        assert!(line_plot_svg(&s).is_ok());
        s.series[0].points = vec![(1.0, 1e-300), (1.0 + 1e-15, 2e-300)];
        assert!(line_plot_svg(&s).is_ok());
        s.series[0].points = vec![(5e14, 3.0), (5e14 + 1.0, 3.0)];
        assert!(line_plot_svg(&s).is_ok());
    }

    #[test]
    fn bad_sizes_and_ranges_are_errors() {
        let mut s = PlotSpec::new("t", "x", "y");
        s.width = 10;
        assert_eq!(
            line_plot_svg(&s).map_err(|e| e.kind()),
            Err("InvalidOption")
        );
        s.width = 600;
        s.x_range = Some((1.0, 1.0));
        assert_eq!(
            line_plot_svg(&s).map_err(|e| e.kind()),
            Err("InvalidOption")
        );
        s.x_range = None;
        s.series = (0..=MAX_SERIES)
            .map(|_| Series {
                name: String::new(),
                points: vec![],
                style: LineStyle::Solid,
                colour: None,
                label: None,
                marker: None,
            })
            .collect();
        assert_eq!(
            line_plot_svg(&s).map_err(|e| e.kind()),
            Err("LimitExceeded")
        );
    }

    #[test]
    fn spec_deserialises_from_json() {
        let s: PlotSpec = serde_json::from_str(
            r#"{"title":"t","x_label":"x (s)","y_label":"y","series":[{"name":"a","points":[[0,1],[1,2]],"style":"dashed"}],"ref_lines":[{"y":0}]}"#,
        )
        .expect("json");
        assert_eq!(s.width, 640);
        assert_eq!(s.series[0].style, LineStyle::Dashed);
    }

    #[test]
    fn frame_maps_data_to_pixels_and_cells_are_filled() {
        let mut s = PlotSpec::new("map", "da (deg)", "de (deg)");
        s.x_range = Some((0.0, 10.0));
        s.y_range = Some((-5.0, 5.0));
        s.cells.push(Cell {
            x: 2.0,
            y: 0.0,
            w: 1.0,
            h: 1.0,
            shade: 1,
        });
        s.shade_names.push(ShadeName {
            shade: 1,
            name: "basic exists".into(),
        });
        let (svg, f) = line_plot(&s).expect("plot");
        assert!(f.left < f.right && f.top < f.bottom, "{f:?}");
        assert_eq!((f.x_min, f.x_max, f.y_min, f.y_max), (0.0, 10.0, -5.0, 5.0));
        assert!(f.right <= s.width as i32 && f.bottom <= s.height as i32);
        assert!(svg.to_uppercase().contains("#B9D3EA"), "no cell fill");
        assert!(svg.contains("basic exists"));
        // a cell outside the range is clipped away entirely
        s.cells[0].x = 50.0;
        let (svg, _) = line_plot(&s).expect("plot");
        let fills = svg.to_uppercase().matches("#B9D3EA").count();
        assert_eq!(fills, 1, "only the legend swatch remains");
    }
}
