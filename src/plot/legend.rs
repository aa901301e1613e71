//! Where the legend, the title and the curve labels go (issue 25 "Readable
//! plots"): a legend below the plot area by default (it never covers data),
//! or inside in the corner with the fewest curve points; a long title on two
//! lines before it is shortened; curve labels placed along their curve where
//! they do not touch another label ("1 6" must not read as "16").

use plotters::style::{RGBColor, WHITE};
use serde::{Deserialize, Serialize};

use super::shape::{Dash, Shape};
use super::text::{fit, text_width, TextItem};
use super::LineStyle;

/// Where a plot's legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LegendPlace {
    /// In rows under the x axis label, outside the plot area (the default).
    #[default]
    Below,
    /// Inside the plot area, in the corner with the fewest curve points under it.
    Inside,
}

/// One legend entry: text, line style (None: a filled swatch of a map shade), colour.
pub(super) type Entry<'a> = (&'a str, Option<LineStyle>, RGBColor);

const ROW: i32 = 18;
const FONT: u32 = 12;
/// Sample line (and gap) before each entry's text, pixels.
const SAMPLE_W: i32 = 38;
const GAP: i32 = 18;

fn entry_width(name: &str) -> i32 {
    SAMPLE_W + text_width(name, FONT)
}

/// The entries of a legend below a plot `width` px wide, in rows (indices).
pub(super) fn rows(entries: &[Entry<'_>], width: i32) -> Vec<Vec<usize>> {
    let avail = (width - 24).max(60);
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut used = 0;
    for (i, (name, _, _)) in entries.iter().enumerate() {
        let w = entry_width(name).min(avail);
        match out.last_mut() {
            Some(row) if used + GAP + w <= avail => {
                row.push(i);
                used += GAP + w;
            }
            _ => {
                out.push(vec![i]);
                used = w;
            }
        }
    }
    out
}

/// Height a legend below the plot takes (0 when there is none).
pub(super) fn below_height(rows: &[Vec<usize>]) -> i32 {
    if rows.is_empty() {
        0
    } else {
        4 + ROW * rows.len() as i32
    }
}

fn sample(shapes: &mut Vec<Shape>, kind: Option<LineStyle>, colour: RGBColor, x: i32, y: i32) {
    let seg = [(x, y), (x + 24, y)];
    shapes.push(match kind {
        None => Shape::Rect {
            a: (x + 4, y - 6),
            b: (x + 20, y + 6),
            fill: Some((colour, 1.0)),
            stroke: Some(RGBColor(0x99, 0x99, 0x99)),
        },
        Some(LineStyle::Solid) => Shape::line(seg, colour, 2, Dash::Solid),
        Some(LineStyle::Dashed) => Shape::line(seg, colour, 2, Dash::Dashed { on: 6, off: 4 }),
        Some(LineStyle::Dotted) => Shape::line(seg, colour, 3, Dash::Dotted { every: 6 }),
    });
}

/// Draw a legend in rows starting at `top` (pixels), left-aligned at `left`.
pub(super) fn draw_below(
    entries: &[Entry<'_>],
    rows: &[Vec<usize>],
    left: i32,
    top: i32,
    width: i32,
    shapes: &mut Vec<Shape>,
    texts: &mut Vec<TextItem>,
) {
    let avail = (width - 24).max(60);
    for (k, row) in rows.iter().enumerate() {
        let y = top + ROW / 2 + ROW * k as i32;
        let mut x = left;
        for &i in row {
            let Some(&(name, kind, colour)) = entries.get(i) else {
                continue;
            };
            sample(shapes, kind, colour, x, y);
            let text = fit(name, FONT, avail - SAMPLE_W);
            texts.push(TextItem::new(x + SAMPLE_W - 8, y + 4, &text, FONT, "start"));
            x += entry_width(&text) + GAP;
        }
    }
}

/// Draw a legend box inside the plot area (`area`: left, top, right, bottom),
/// in the corner where the fewest of `samples` (pixel points of the curves) lie.
pub(super) fn draw_inside(
    entries: &[Entry<'_>],
    area: (i32, i32, i32, i32),
    samples: &[(i32, i32)],
    shapes: &mut Vec<Shape>,
    texts: &mut Vec<TextItem>,
) {
    let (left, top, right, bottom) = area;
    let text_w = entries
        .iter()
        .map(|(n, _, _)| text_width(n, FONT))
        .max()
        .unwrap_or(0);
    let box_w = (text_w + 44).min(right - left - 16).max(40);
    let box_h = 8 + ROW * entries.len() as i32;
    let corners = [
        (right - 8 - box_w, top + 8),
        (left + 8, top + 8),
        (right - 8 - box_w, bottom - 8 - box_h),
        (left + 8, bottom - 8 - box_h),
    ];
    let covered = |&(cx, cy): &(i32, i32)| {
        samples
            .iter()
            .filter(|&&(bx, by)| bx >= cx && bx <= cx + box_w && by >= cy && by <= cy + box_h)
            .count()
    };
    let (x0, y0) = corners
        .iter()
        .copied()
        .min_by_key(|c| covered(c))
        .unwrap_or(corners[0]);
    shapes.push(Shape::Rect {
        a: (x0, y0),
        b: (x0 + box_w, y0 + box_h),
        fill: Some((WHITE, 0.9)),
        stroke: Some(RGBColor(0xBB, 0xBB, 0xBB)),
    });
    for (k, &(name, kind, colour)) in entries.iter().enumerate() {
        let y = y0 + 4 + ROW / 2 + ROW * k as i32;
        sample(shapes, kind, colour, x0 + 8, y);
        texts.push(TextItem::new(x0 + 38, y + 4, name, FONT, "start"));
    }
}

/// The title in at most two lines that fit `max_w` px at `size`: split at the
/// word boundary nearest the middle (after ": " or ", " preferred), and
/// shortened with an ellipsis only when two lines are not enough.
pub(super) fn title_lines(title: &str, size: u32, max_w: i32) -> Vec<String> {
    if text_width(title, size) <= max_w {
        return vec![title.to_string()];
    }
    let chars: Vec<char> = title.chars().collect();
    let mid = chars.len() / 2;
    // Splits where both lines fit come first, then those after punctuation,
    // then the one nearest the middle.
    let mut best: Option<((bool, bool, usize), usize)> = None; // (score, split index)
    for (i, c) in chars.iter().enumerate() {
        if *c != ' ' {
            continue;
        }
        let after_punct = i > 0 && matches!(chars[i - 1], ':' | ',' | ';');
        let first: String = chars[..i].iter().collect();
        let second: String = chars[i + 1..].iter().collect();
        let fits = text_width(&first, size) <= max_w && text_width(&second, size) <= max_w;
        let score = (!fits, !after_punct, i.abs_diff(mid));
        if best.map_or(true, |(s, _)| score < s) {
            best = Some((score, i));
        }
    }
    let Some((_, i)) = best else {
        return vec![fit(title, size, max_w)];
    };
    let first: String = chars[..i].iter().collect();
    let second: String = chars[i + 1..].iter().collect();
    vec![fit(&first, size, max_w), fit(&second, size, max_w)]
}

/// Places short curve labels so that no two overlap.
pub(super) struct LabelPlacer {
    area: (i32, i32, i32, i32),
    taken: Vec<(i32, i32, i32, i32)>,
}

impl LabelPlacer {
    pub(super) fn new(area: (i32, i32, i32, i32)) -> Self {
        LabelPlacer {
            area,
            taken: Vec::new(),
        }
    }

    fn free(&self, b: (i32, i32, i32, i32)) -> bool {
        let (l, t, r, bo) = self.area;
        b.0 >= l
            && b.2 <= r
            && b.1 >= t
            && b.3 <= bo
            && self
                .taken
                .iter()
                .all(|o| b.2 + 3 <= o.0 || o.2 + 3 <= b.0 || b.3 + 2 <= o.1 || o.3 + 2 <= b.1)
    }

    /// The text position (start anchor, baseline) of `label` near one of
    /// `points` (pixel points along its curve, preferred first): the first
    /// free spot above-right, below-right or left of a point; else the first.
    pub(super) fn place(
        &mut self,
        label: &str,
        size: u32,
        points: &[(i32, i32)],
    ) -> Option<(i32, i32)> {
        let w = text_width(label, size);
        let h = size as i32;
        let spot = |(x, y): (i32, i32), k: usize| match k {
            0 => (x + 4, y - 5),
            1 => (x + 4, y + h + 3),
            2 => (x - 4 - w, y - 5),
            _ => (x - 4 - w, y + h + 3),
        };
        let bx = |(x, y): (i32, i32)| (x, y - h + 2, x + w, y + 3);
        let first = points.first().map(|&p| spot(p, 0))?;
        let chosen = points
            .iter()
            .flat_map(|&p| (0..4).map(move |k| (p, k)))
            .map(|(p, k)| spot(p, k))
            .find(|&s| self.free(bx(s)))
            .unwrap_or(first);
        self.taken.push(bx(chosen));
        Some(chosen)
    }
}

/// Points of a piece to try a label at: the middle first, then outwards.
pub(super) fn label_candidates(piece: &[(i32, i32)]) -> Vec<(i32, i32)> {
    let n = piece.len();
    if n == 0 {
        return Vec::new();
    }
    [
        0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9, 0.42, 0.58, 0.27, 0.73, 0.05, 0.95,
    ]
    .iter()
    .filter_map(|f| piece.get(((n - 1) as f64 * f).round() as usize).copied())
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_titles_wrap_at_a_colon() {
        let t = "A long aircraft name of the reconstructed fighter: \u{3b4}e = 4 deg, qr term kept";
        let lines = title_lines(t, 16, 480);
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert!(lines[0].ends_with("fighter:"), "{lines:?}");
        assert!(lines
            .iter()
            .all(|l| text_width(l, 16) <= 480 && !l.contains('\u{2026}')));
        assert_eq!(title_lines("short", 16, 400), vec!["short".to_string()]);
    }

    #[test]
    fn labels_do_not_overlap() {
        let mut p = LabelPlacer::new((0, 0, 500, 500));
        // Two curves crossing at the same point: the second label moves.
        let a = p.place("1", 13, &[(100, 100)]).expect("a");
        let b = p.place("6", 13, &[(100, 100), (150, 120)]).expect("b");
        assert_ne!(a, b);
        let (wa, wb) = (text_width("1", 13), text_width("6", 13));
        let apart = b.0 >= a.0 + wa + 3 || a.0 >= b.0 + wb + 3 || (a.1 - b.1).abs() >= 15;
        assert!(apart, "{a:?} {b:?}");
    }

    #[test]
    fn legend_rows_wrap() {
        let c = RGBColor(0, 0, 0);
        let e: Vec<Entry<'_>> = (0..6)
            .map(|_| ("a legend entry", Some(LineStyle::Solid), c))
            .collect();
        let r = rows(&e, 400);
        assert!(r.len() >= 2, "{r:?}");
        assert_eq!(r.iter().map(Vec::len).sum::<usize>(), 6);
        assert_eq!(below_height(&[]), 0);
    }
}
