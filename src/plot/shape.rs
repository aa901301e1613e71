//! Curves, dots and boxes that this module writes into the SVG itself,
//! after plotters' background, cells, grid and axes and before the text.
//!
//! A dashed or dotted curve is one `<polyline>` with a `stroke-dasharray`:
//! plotters has no dash patterns and draws one element per dash or dot (a
//! branch diagram had ~600 elements, ~470 of them dots), and the browser
//! parses, lays out and paints every one on each redraw of a live diagram.

use std::fmt::Write;

use plotters::style::RGBColor;

/// How a line is stroked, in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Dash {
    Solid,
    /// Dashes of `on` px with gaps of `off` px.
    Dashed {
        on: u32,
        off: u32,
    },
    /// Round dots of the line's width every `every` px.
    Dotted {
        every: u32,
    },
}

#[derive(Debug, Clone)]
pub(super) enum Shape {
    Line {
        points: Vec<(i32, i32)>,
        colour: RGBColor,
        width: u32,
        dash: Dash,
    },
    Dot {
        at: (i32, i32),
        r: u32,
        colour: RGBColor,
    },
    /// A circle outlined in `colour`, filled white (an open marker).
    Ring {
        at: (i32, i32),
        r: u32,
        colour: RGBColor,
    },
    /// An axis-aligned box between two corners: filled (with an opacity) or outlined.
    Rect {
        a: (i32, i32),
        b: (i32, i32),
        fill: Option<(RGBColor, f64)>,
        stroke: Option<RGBColor>,
    },
}

/// `#RRGGBB`.
pub(super) fn hex(RGBColor(r, g, b): RGBColor) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

impl Shape {
    /// A line through `points` (pixel coordinates), repeated points dropped.
    pub(super) fn line(
        points: impl IntoIterator<Item = (i32, i32)>,
        colour: RGBColor,
        width: u32,
        dash: Dash,
    ) -> Shape {
        let mut pts: Vec<(i32, i32)> = Vec::new();
        for p in points {
            if pts.last() != Some(&p) {
                pts.push(p);
            }
        }
        Shape::Line {
            points: pts,
            colour,
            width,
            dash,
        }
    }

    /// Append this shape's SVG element to `out`.
    pub(super) fn write_svg(&self, out: &mut String) {
        match self {
            Shape::Line {
                points,
                colour,
                width,
                dash,
            } => {
                if points.is_empty() {
                    return;
                }
                let _ = write!(
                    out,
                    "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{width}\"",
                    hex(*colour)
                );
                match dash {
                    Dash::Solid => {}
                    Dash::Dashed { on, off } => {
                        let _ = write!(out, " stroke-dasharray=\"{on} {off}\"");
                    }
                    Dash::Dotted { every } => {
                        let _ = write!(
                            out,
                            " stroke-linecap=\"round\" stroke-dasharray=\"0 {every}\""
                        );
                    }
                }
                out.push_str(" points=\"");
                for (k, (x, y)) in points.iter().enumerate() {
                    if k > 0 {
                        out.push(' ');
                    }
                    let _ = write!(out, "{x},{y}");
                }
                out.push_str("\"/>\n");
            }
            Shape::Dot { at, r, colour } => {
                let _ = writeln!(
                    out,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{r}\" fill=\"{}\"/>",
                    at.0,
                    at.1,
                    hex(*colour)
                );
            }
            Shape::Ring { at, r, colour } => {
                let _ = writeln!(
                    out,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{r}\" fill=\"#FFFFFF\" stroke=\"{}\" stroke-width=\"1.5\"/>",
                    at.0,
                    at.1,
                    hex(*colour)
                );
            }
            Shape::Rect { a, b, fill, stroke } => {
                let (x, y) = (a.0.min(b.0), a.1.min(b.1));
                let (w, h) = ((a.0 - b.0).abs(), (a.1 - b.1).abs());
                let _ = write!(
                    out,
                    "<rect x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\""
                );
                match fill {
                    Some((c, o)) if *o < 1.0 => {
                        let _ = write!(out, " fill=\"{}\" fill-opacity=\"{o}\"", hex(*c));
                    }
                    Some((c, _)) => {
                        let _ = write!(out, " fill=\"{}\"", hex(*c));
                    }
                    None => out.push_str(" fill=\"none\""),
                }
                if let Some(c) = stroke {
                    let _ = write!(out, " stroke=\"{}\" stroke-width=\"1\"", hex(*c));
                }
                out.push_str("/>\n");
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BLUE: RGBColor = RGBColor(0x00, 0x72, 0xB2);

    fn svg(s: &Shape) -> String {
        let mut out = String::new();
        s.write_svg(&mut out);
        out
    }

    #[test]
    fn lines_carry_their_dash_pattern_and_drop_repeated_points() {
        let pts = [(1, 2), (1, 2), (3, 4), (3, 4), (5, -6)];
        let solid = svg(&Shape::line(pts, BLUE, 2, Dash::Solid));
        assert_eq!(
            solid,
            "<polyline fill=\"none\" stroke=\"#0072B2\" stroke-width=\"2\" points=\"1,2 3,4 5,-6\"/>\n"
        );
        let dashed = svg(&Shape::line(pts, BLUE, 2, Dash::Dashed { on: 8, off: 5 }));
        assert!(
            dashed.contains(" stroke-dasharray=\"8 5\" points="),
            "{dashed}"
        );
        let dotted = svg(&Shape::line(pts, BLUE, 3, Dash::Dotted { every: 6 }));
        assert!(
            dotted.contains("stroke-width=\"3\" stroke-linecap=\"round\" stroke-dasharray=\"0 6\""),
            "{dotted}"
        );
        assert_eq!(svg(&Shape::line([], BLUE, 2, Dash::Solid)), "");
    }

    #[test]
    fn boxes_and_dots() {
        let r = Shape::Rect {
            a: (10, 40),
            b: (30, 20),
            fill: Some((RGBColor(255, 255, 255), 0.9)),
            stroke: None,
        };
        assert_eq!(
            svg(&r),
            "<rect x=\"10\" y=\"20\" width=\"20\" height=\"20\" fill=\"#FFFFFF\" fill-opacity=\"0.9\"/>\n"
        );
        let r = Shape::Rect {
            a: (0, 0),
            b: (5, 5),
            fill: None,
            stroke: Some(BLUE),
        };
        assert!(svg(&r).contains("fill=\"none\" stroke=\"#0072B2\" stroke-width=\"1\""));
        let d = Shape::Dot {
            at: (3, 4),
            r: 2,
            colour: BLUE,
        };
        assert_eq!(
            svg(&d),
            "<circle cx=\"3\" cy=\"4\" r=\"2\" fill=\"#0072B2\"/>\n"
        );
    }
}
