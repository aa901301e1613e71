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

mod axis;
pub mod cycles;
mod legend;
mod shape;
mod text;

use axis::*;
pub use legend::LegendPlace;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use shape::{Dash, Shape};
use text::*;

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

    draw_cells(spec, root, &at, x_range, y_range)?;

    draw_grid(root, &at, &frame, &mut texts)?;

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

    draw_series(spec, &at, &frame, &mut shapes, &mut texts);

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

/// Data -> pixel coordinates of the chart.
type At<'a> = &'a dyn Fn(f64, f64) -> (i32, i32);

/// The map cells, clipped to the plot area.
fn draw_cells(
    spec: &PlotSpec,
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    at: At<'_>,
    x_range: (f64, f64),
    y_range: (f64, f64),
) -> Result<(), Error> {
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
    Ok(())
}

/// Grid, ticks, tick labels and the frame of the plot area.
fn draw_grid(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    at: At<'_>,
    fr: &Frame,
    texts: &mut Vec<TextItem>,
) -> Result<(), Error> {
    let (w, h) = (fr.width as i32, fr.height as i32);
    let (x_range, y_range) = ((fr.x_min, fr.x_max), (fr.y_min, fr.y_max));
    let (px, py) = (fr.left..fr.right, fr.top..fr.bottom);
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
    Ok(())
}

/// The series: curves clipped to the plot area, markers, and labels along them.
fn draw_series(
    spec: &PlotSpec,
    at: At<'_>,
    fr: &Frame,
    shapes: &mut Vec<Shape>,
    texts: &mut Vec<TextItem>,
) {
    let (x_range, y_range) = ((fr.x_min, fr.x_max), (fr.y_min, fr.y_max));
    let (px, py) = (fr.left..fr.right, fr.top..fr.bottom);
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
mod tests;
