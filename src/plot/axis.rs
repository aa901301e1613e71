//! Ranges, ticks and clipping: curve pieces between non-finite points, automatic ranges,
//! "nice" tick steps and labels, and Liang-Barsky clipping of curve pieces to the plot box.

use super::*;

/// The pieces of a curve between non-finite points (pieces with one point are kept).
pub(super) fn pieces(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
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

pub(super) fn usable(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_COORD
}

/// Widen `(lo, hi)` so that its span is resolvable (at least 1e-9 of its
/// magnitude and 1e-12 absolute).
pub(super) fn widen(lo: f64, hi: f64) -> (f64, f64) {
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
pub(super) fn auto_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

pub(super) fn plot_error(e: impl std::fmt::Display) -> Error {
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

pub(super) fn is_quarter(step: f64) -> bool {
    let mag = 10f64.powf(step.log10().floor());
    ((step / mag) - 2.5).abs() < 1e-9
}

/// Clip the segment a-b to the box; `None` when it lies outside (Liang-Barsky).
pub(super) fn clip_segment(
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
pub(super) fn clip_piece(
    piece: &[(f64, f64)],
    xr: (f64, f64),
    yr: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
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
