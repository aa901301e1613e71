//! Continuation of a boundary (fold or Hopf) curve in the plane of two
//! controls.
//!
//! Local-parameter continuation (Rheinboldt): the secant of the last two
//! points predicts the next one; the control that changes faster along the
//! secant is held at its predicted value and the square extended system
//! (6 equations in x and the other control) is solved by Newton. Holding the
//! faster control makes turning points of the curve in either control
//! harmless, like pseudo-arclength, while letting the solver switch between
//! the smooth fold condition and a corner (table-breakpoint) fold at every
//! step, which an arclength corrector on one smooth system cannot do.

use super::system::{scale7, unscale7, Hold, Mode, Solved, Sys, Vector7};
use serde::Serialize;

/// Why one end of a boundary curve ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CurveEnd {
    /// Reached the edge of the map.
    ControlLimit,
    /// Alpha left the analysis range.
    AlphaLimit,
    /// |p| exceeded the search limit.
    RollRateLimit,
    /// The condition could not be continued (a cusp, a Bogdanov-Takens
    /// point, or an end of validity of a corner fold with no smooth fold beyond).
    Terminated,
    /// Came back to its start.
    Closed,
    /// Step budget ran out.
    MaxSteps,
}

pub struct Limits {
    /// Ranges of c1 and c2 (rad).
    pub c1: (f64, f64),
    pub c2: (f64, f64),
    pub alpha: (f64, f64),
    pub p_max: f64,
    /// c2 values (rad) at which exact points are inserted.
    pub c2_grid: Vec<f64>,
    /// Largest step, scaled units (about degrees).
    pub h_max: f64,
    pub max_steps: usize,
}

pub struct TracedPoint {
    pub y: Vector7,
    pub mode: Mode,
    /// Solved with c2 held at a grid value exactly.
    pub at_grid: bool,
}

pub struct Traced {
    pub points: Vec<TracedPoint>,
    pub end: CurveEnd,
}

fn inside(l: &Limits, y: &Vector7) -> Result<(), CurveEnd> {
    if y[2] < l.alpha.0 || y[2] > l.alpha.1 {
        return Err(CurveEnd::AlphaLimit);
    }
    if y[4].abs() > l.p_max {
        return Err(CurveEnd::RollRateLimit);
    }
    Ok(())
}

fn in_box(l: &Limits, y: &Vector7) -> bool {
    let e = 1e-12;
    y[5] >= l.c1.0 - e && y[5] <= l.c1.1 + e && y[6] >= l.c2.0 - e && y[6] <= l.c2.1 + e
}

/// The condition solver of a curve: a guess and what is held -> the solved point.
type Solve<'a> = &'a dyn Fn(&Vector7, &Hold) -> Option<Solved>;

/// Trace from `start` in direction `dir` (+1 / -1: increasing or decreasing c2 first).
pub fn trace(sys: &Sys, solve: Solve, start: &Solved, dir: f64, l: &Limits) -> Traced {
    let _ = sys;
    let mut pts = vec![TracedPoint {
        y: start.y,
        mode: start.mode,
        at_grid: false,
    }];
    let Some(second) = first_step(solve, start, dir) else {
        return Traced {
            points: pts,
            end: CurveEnd::Terminated,
        };
    };
    let mut prev = scale7(&start.y);
    let mut cur = second;
    if !in_box(l, &cur.y) {
        return Traced {
            points: pts,
            end: CurveEnd::ControlLimit,
        };
    }
    if let Err(e) = inside(l, &cur.y) {
        return Traced {
            points: pts,
            end: e,
        };
    }
    pts.push(TracedPoint {
        y: cur.y,
        mode: cur.mode,
        at_grid: false,
    });
    let z_start = prev;
    let mut travelled = (scale7(&cur.y) - prev).norm();
    let mut h = (0.1f64).min(l.h_max);
    let h_min = 1e-6;
    let mut end = CurveEnd::MaxSteps;
    for _ in 0..l.max_steps {
        let z = scale7(&cur.y);
        let sec = z - prev;
        let n = sec.norm();
        if !(n > 0.0 && n.is_finite()) {
            end = CurveEnd::Terminated;
            break;
        }
        let d = sec / n;
        let Some(next) = next_point(solve, &z, &d, h) else {
            h *= 0.5;
            if h < h_min {
                end = CurveEnd::Terminated;
                break;
            }
            continue;
        };
        // the edge of the map: finish exactly on it
        if !in_box(l, &next.y) {
            let Some((s, k)) = land_on_edge(solve, l, &cur, &next, &z) else {
                // could not land on the edge: a shorter step
                h *= 0.5;
                if h < h_min {
                    end = CurveEnd::Terminated;
                    break;
                }
                continue;
            };
            insert_grid(solve, l, &cur.y, &s.y, &mut pts);
            pts.push(TracedPoint {
                y: s.y,
                mode: s.mode,
                at_grid: k == 6 && l.c2_grid.contains(&s.y[6]),
            });
            end = CurveEnd::ControlLimit;
            break;
        }
        if let Err(e) = inside(l, &next.y) {
            end = e;
            break;
        }
        insert_grid(solve, l, &cur.y, &next.y, &mut pts);
        travelled += (scale7(&next.y) - z).norm();
        pts.push(TracedPoint {
            y: next.y,
            mode: next.mode,
            at_grid: false,
        });
        let it = next.iterations;
        prev = z;
        cur = next;
        if travelled > 4.0 * l.h_max && (scale7(&cur.y) - z_start).norm() < 0.75 * h {
            end = CurveEnd::Closed;
            break;
        }
        h = if it <= 3 {
            (h * 1.6).min(l.h_max)
        } else if it >= 8 {
            h * 0.6
        } else {
            h
        };
    }
    Traced { points: pts, end }
}

/// The first step off `start`: c2 (then c1) held slightly off it, in direction `dir`.
fn first_step(solve: Solve, start: &Solved, dir: f64) -> Option<Solved> {
    let d0 = 1e-2;
    for fixed in [6usize, 5] {
        let mut g = start.y;
        g[fixed] += dir * d0 * super::system::SC7[fixed];
        if let Some(s) = solve(&g, &Hold::Control(fixed)) {
            if (scale7(&s.y) - scale7(&start.y)).norm() < 50.0 * d0 {
                return Some(s);
            }
        }
    }
    None
}

/// The next point from `z` (scaled) along the unit secant `d` with step `h`: the
/// predictor `z + d h` corrected with the faster control held, then by
/// pseudo-arclength (passes cusps of the curve in the control plane), then with the
/// other control held; None when none is accepted.
fn next_point(solve: Solve, z: &Vector7, d: &Vector7, h: f64) -> Option<Solved> {
    let first = if d[5].abs() >= d[6].abs() { 5 } else { 6 };
    let zp = z + d * h;
    let guess = unscale7(&zp);
    // Accept a point no farther than 2h (8h for small steps) that goes forward: a positive
    // projection on the secant in the full space (smooth pieces, cusps of
    // the curve in the control plane) or in the control plane (a kink
    // where a smooth fold meets a corner fold: the state's direction
    // changes by a finite angle there, the controls' much less). No bound
    // on the deviation from the predictor: at a kink it is proportional to h.
    let ok = |s: &Solved| {
        let zn = scale7(&s.y);
        let st = zn - z;
        let ctl = st[5] * d[5] + st[6] * d[6];
        let reach = if h < 0.05 { 8.0 } else { 2.0 };
        st.norm() < reach * h + 1e-9 && (st.dot(d) > 0.0 || ctl > 0.0)
    };
    let holds = [
        Hold::Control(first),
        Hold::Arclength(*d),
        Hold::Control(11 - first),
    ];
    holds
        .iter()
        .filter(|hd| match hd {
            Hold::Control(k) => d[*k].abs() > 1e-3,
            Hold::Arclength(_) => true,
        })
        .find_map(|hd| solve(&guess, hd).filter(|s| ok(s)))
}

/// The point where the step from `cur` to `next` (outside the map) crosses the map's
/// edge, solved with that control (index `k`, returned with it) held on the edge;
/// None when it does not land inside or lies farther from `z` (`cur` scaled) than `next`.
fn land_on_edge(
    solve: Solve,
    l: &Limits,
    cur: &Solved,
    next: &Solved,
    z: &Vector7,
) -> Option<(Solved, usize)> {
    let (k, lo, hi) = if next.y[5] < l.c1.0 || next.y[5] > l.c1.1 {
        (5, l.c1.0, l.c1.1)
    } else {
        (6, l.c2.0, l.c2.1)
    };
    let b = if next.y[k] < lo { lo } else { hi };
    let w = (b - cur.y[k]) / (next.y[k] - cur.y[k]);
    let mut g = cur.y + (next.y - cur.y) * w;
    g[k] = b;
    solve(&g, &Hold::Control(k))
        .filter(|s| {
            in_box(l, &s.y)
                && inside(l, &s.y).is_ok()
                && (scale7(&s.y) - z).norm() <= (scale7(&next.y) - z).norm() + 1e-9
        })
        .map(|s| (s, k))
}

/// Insert the exact points at every grid value of c2 strictly between a and b.
fn insert_grid(solve: Solve, l: &Limits, a: &Vector7, b: &Vector7, pts: &mut Vec<TracedPoint>) {
    let (lo, hi) = if a[6] < b[6] {
        (a[6], b[6])
    } else {
        (b[6], a[6])
    };
    let mut vals: Vec<f64> = l
        .c2_grid
        .iter()
        .copied()
        .filter(|g| *g > lo && *g < hi)
        .collect();
    if a[6] > b[6] {
        vals.reverse();
    }
    for g in vals {
        let w = (g - a[6]) / (b[6] - a[6]);
        let mut guess = a + (b - a) * w;
        guess[6] = g;
        if let Some(s) = solve(&guess, &Hold::Control(6)) {
            let za = scale7(a);
            let zb = scale7(b);
            let span = (zb - za).norm();
            let zs = scale7(&s.y);
            if (zs - za).norm() <= span + 1e-6 && (zs - zb).norm() <= span + 1e-6 {
                pts.push(TracedPoint {
                    y: s.y,
                    mode: s.mode,
                    at_grid: true,
                });
            }
        }
    }
}
