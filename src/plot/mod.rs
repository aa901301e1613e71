//! Plots drawn in Rust with plotters into SVG strings.
//!
//! The page inserts the strings as images, so every figure (branch diagrams,
//! time histories) is one call of [`line_plot_svg`] on a [`PlotSpec`].
//!
//! On wasm32 plotters measures text through the browser's DOM: call this on
//! the page's main thread only (never in Node or a Web Worker, where a chart
//! with text traps). Natively, without the `ttf` feature, plotters estimates
//! text widths, which is fine for SVG.
//!
//! Nothing here panics on input: non-finite points split a curve into
//! separate pieces (use `NaN` to break a branch), empty or degenerate data
//! get a unit range, and sizes and counts are bounded.

use plotters::coord::Shift;
use plotters::element::{DashedPathElement, DottedPathElement};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use crate::Error;

/// The Okabe-Ito colour-blind-safe palette, in the order series use it
/// (blue, vermillion, bluish green, orange, reddish purple, sky blue, black,
/// yellow).
pub const PALETTE: [(u8, u8, u8); 8] = [
    (0x00, 0x72, 0xB2),
    (0xD5, 0x5E, 0x00),
    (0x00, 0x9E, 0x73),
    (0xE6, 0x9F, 0x00),
    (0xCC, 0x79, 0xA7),
    (0x56, 0xB4, 0xE9),
    (0x00, 0x00, 0x00),
    (0xF0, 0xE4, 0x42),
];

/// Smallest and largest accepted plot side, pixels.
pub const MIN_SIDE: u32 = 120;
pub const MAX_SIDE: u32 = 4000;
/// Bounds on the work one plot may ask for.
pub const MAX_SERIES: usize = 64;
pub const MAX_POINTS: usize = 200_000;
pub const MAX_REF_LINES: usize = 32;

/// How a series is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineStyle {
    #[default]
    Solid,
    Dashed,
    Dotted,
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
}

/// A horizontal reference line (e.g. a commanded value or zero).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefLine {
    pub y: f64,
    #[serde(default)]
    pub label: Option<String>,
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

/// Draw `spec` as a standalone SVG document.
pub fn line_plot_svg(spec: &PlotSpec) -> Result<String, Error> {
    spec.validate()?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (spec.width, spec.height)).into_drawing_area();
        draw(spec, &root)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

fn draw(spec: &PlotSpec, root: &DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), Error> {
    root.fill(&WHITE).map_err(plot_error)?;
    let all = || spec.series.iter().flat_map(|s| s.points.iter());
    let x_range = spec
        .x_range
        .unwrap_or_else(|| auto_range(all().map(|p| p.0)));
    let y_range = spec.y_range.unwrap_or_else(|| {
        auto_range(
            all()
                .filter(|p| usable(p.0))
                .map(|p| p.1)
                .chain(spec.ref_lines.iter().map(|r| r.y)),
        )
    });

    let mut chart = ChartBuilder::on(root)
        .caption(&spec.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(60)
        .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(spec.x_label.as_str())
        .y_desc(spec.y_label.as_str())
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(RGBColor(0xEE, 0xEE, 0xEE))
        .draw()
        .map_err(plot_error)?;

    for r in &spec.ref_lines {
        if !(usable(r.y) && r.y >= y_range.0 && r.y <= y_range.1) {
            continue;
        }
        let grey = RGBColor(0x77, 0x77, 0x77);
        chart
            .draw_series(DashedLineSeries::new(
                [(x_range.0, r.y), (x_range.1, r.y)],
                6,
                4,
                grey.stroke_width(1),
            ))
            .map_err(plot_error)?;
        if let Some(label) = &r.label {
            chart
                .draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (x_range.0, r.y),
                    ("sans-serif", 12).into_font().color(&grey),
                )))
                .map_err(plot_error)?;
        }
    }

    let mut any_legend = false;
    for (i, s) in spec.series.iter().enumerate() {
        let colour = series_colour(i, s.colour);
        let style = colour.stroke_width(2);
        let parts = pieces(&s.points);
        for (k, piece) in parts.iter().enumerate() {
            let anno = match s.style {
                LineStyle::Solid => {
                    chart.draw_series(LineSeries::new(piece.iter().copied(), style))
                }
                LineStyle::Dashed => {
                    chart.draw_series(DashedLineSeries::new(piece.iter().copied(), 8, 5, style))
                }
                LineStyle::Dotted => chart.draw_series(DottedLineSeries::new(
                    piece.iter().copied(),
                    0,
                    6,
                    move |c| Circle::new(c, 1.5, colour.filled()),
                )),
            }
            .map_err(plot_error)?;
            if k == 0 && !s.name.is_empty() {
                any_legend = true;
                let kind = s.style;
                anno.label(s.name.as_str()).legend(move |(x, y)| {
                    let seg = vec![(x, y), (x + 22, y)];
                    match kind {
                        LineStyle::Solid => PathElement::new(seg, style).into_dyn(),
                        LineStyle::Dashed => {
                            DashedPathElement::new(seg.into_iter(), 6, 4, style).into_dyn()
                        }
                        LineStyle::Dotted => {
                            DottedPathElement::new(seg.into_iter(), 0, 6, move |c| {
                                Circle::new(c, 1.5, colour.filled())
                            })
                            .into_dyn()
                        }
                    }
                });
            }
        }
        if let Some(label) = &s.label {
            // Put the curve label at the middle point of the longest piece.
            if let Some(piece) = parts.iter().max_by_key(|p| p.len()) {
                if let Some(&at) = piece.get(piece.len() / 2) {
                    chart
                        .draw_series(std::iter::once(Text::new(
                            label.clone(),
                            at,
                            ("sans-serif", 13).into_font().color(&colour),
                        )))
                        .map_err(plot_error)?;
                }
            }
        }
    }
    if any_legend {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(0xBB, 0xBB, 0xBB))
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(plot_error)?;
    }
    Ok(())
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
            label: Some("1".into()),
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
        });
        s.series.push(Series {
            name: "dotted".into(),
            points: vec![(0.0, -2.0), (19.0, -2.5)],
            style: LineStyle::Dotted,
            colour: None,
            label: None,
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
            "fill=\"#0072B2\">\n1\n</text>",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        assert!(svg.contains("#0072B2"), "palette colour of series 0");
        assert!(svg.contains("#D55E00"), "palette colour of series 1");
        // Dotted series are drawn as circles.
        assert!(svg.contains("<circle"));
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
            }];
            let svg = line_plot_svg(&s).expect("plot");
            out.push((
                svg.matches("#0072B2").count(),
                svg.matches("<circle").count(),
            ));
        }
        // Solid: one polyline; dashed: many; dotted: circles.
        assert!(out[1].0 > out[0].0 + 5, "{out:?}");
        assert!(out[2].1 > 5, "{out:?}");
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
        s.series = (0..100)
            .map(|_| Series {
                name: String::new(),
                points: vec![],
                style: LineStyle::Solid,
                colour: None,
                label: None,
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
}
