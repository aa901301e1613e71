//! The basic solution at one value of the second control: followed by
//! pseudo-arclength continuation in the first control from its zero-control
//! trim (the smallest-|p| PSS at c1 = 0, stable preferred: the rule of
//! `branch::sweep`), both ways, up to the first fold in each direction; the
//! folds located exactly, and the Hopf points (a complex pair crossing the
//! imaginary axis) on the way.

use super::system::{pack7, Hold, Solved, Sys, Vector7};
use crate::branch::continuation::{scale, Bounds, PathEnd, Problem};
use crate::model::DEG;
use crate::pss::stability::eigenvalues;
use crate::pss::{self, PssOptions};
use crate::Result;
use nalgebra::Vector6;
use serde::Serialize;

/// How the basic solution ends in one direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BasicEnd {
    /// A fold: the basic solution disappears (a jump is certain).
    Fold,
    /// The edge of the map: it exists all the way.
    RangeEnd,
    /// The continuation stopped for another reason (alpha or |p| limit, step failure).
    Lost,
}

/// One end of the basic solution.
#[derive(Debug, Clone)]
pub struct RowEnd {
    pub kind: BasicEnd,
    /// c1 where it ends (rad).
    pub c1: f64,
    /// The fold point, exact (with the mode it satisfies), when `kind == Fold`.
    pub fold: Option<Solved>,
}

/// A Hopf point on the basic solution.
#[derive(Debug, Clone)]
pub struct RowHopf {
    pub y: Vector7,
    pub frequency_radps: f64,
    /// The pair becomes unstable as c1 increases.
    pub destabilising_up: bool,
    /// Polished by Newton on the Hopf system (else bisection only).
    pub exact: bool,
}

pub struct Row {
    pub c2: f64,
    /// None: no PSS at c1 = 0 to start from.
    pub lower: Option<RowEnd>,
    pub upper: Option<RowEnd>,
    pub hopf: Vec<RowHopf>,
}

impl Row {
    pub fn basic_exists(&self, c1: f64) -> bool {
        match (&self.lower, &self.upper) {
            (Some(l), Some(u)) => c1 >= l.c1 - 1e-12 && c1 <= u.c1 + 1e-12,
            _ => false,
        }
    }
}

/// A point of the basic path with its tangent and unstable counts.
type PrevPoint = (Vector6<f64>, Vector6<f64>, (usize, usize));

/// (unstable real count, unstable complex count).
fn counts(sys: &Sys, pb: &Problem, y: &Vector6<f64>) -> Option<(usize, usize)> {
    let (x, l) = Problem::state(y);
    let ev = eigenvalues(pb.model, pb.opts, &x, &pb.controls(l), &sys.stab)?;
    let tol = sys.stab.real_tol_per_s;
    let real = ev
        .iter()
        .filter(|z| z.1.abs() <= tol * (1.0 + z.0.abs()) && z.0 >= 0.0)
        .count();
    Some((
        real,
        ev.len() - real - ev.iter().filter(|z| z.0 < 0.0).count(),
    ))
}

/// The basic solution's zero-control seed at this c2.
pub fn basic_seed(pb: &Problem, po: &PssOptions) -> Result<Option<Vector6<f64>>> {
    let set = pss::find_all(pb.model, pb.opts, &pb.controls(0.0), po)?.states;
    Ok(crate::branch::basic_of(pb, &set).map(|p| Problem::pack(&p.state, 0.0)))
}

/// Follow the basic solution at `c2` over c1 in `c1_range` (rad, containing 0 after widening).
pub fn basic_row(
    sys: &Sys,
    c2: f64,
    c1_range: (f64, f64),
    po: &PssOptions,
    h_max: f64,
    max_steps: usize,
) -> Result<Row> {
    let mut base = sys.base;
    super::system::set_control(&mut base, sys.c2, c2);
    let pb = Problem {
        model: sys.model,
        opts: sys.opts,
        base,
        swept: sys.c1,
        fast: None,
    };
    let mut row = Row {
        c2,
        lower: None,
        upper: None,
        hopf: Vec::new(),
    };
    let Some(y0) = basic_seed(&pb, po)? else {
        return Ok(row);
    };
    let Some(t0) = pb.initial_tangent(&y0, 1.0) else {
        return Ok(row);
    };
    let b = Bounds {
        lambda: (c1_range.0.min(0.0), c1_range.1.max(0.0)),
        alpha: (po.alpha_range_deg.0 * DEG, po.alpha_range_deg.1 * DEG),
        p_max: po.p_max_radps,
        h_max,
        max_steps,
    };
    for dir in [1.0f64, -1.0] {
        let path = pb.trace(y0, t0 * dir, &b);
        let n = path.points.len();
        // up to the first fold
        let mut stop = n.saturating_sub(1);
        let mut fold_between = None;
        for i in 0..n.saturating_sub(1) {
            if path.tangents[i][5] * path.tangents[i + 1][5] < 0.0 {
                stop = i;
                fold_between = Some(i);
                break;
            }
        }
        // Hopf points on [0, stop]
        let mut prev: Option<PrevPoint> = None;
        for i in 0..=stop.min(n.saturating_sub(1)) {
            let (y, t) = (path.points[i], path.tangents[i]);
            let Some(c) = counts(sys, &pb, &y) else {
                continue;
            };
            if let Some((yp, tp, cp)) = prev {
                if cp.0 == c.0 && cp.1 != c.1 {
                    let len = (scale(&y) - scale(&yp)).norm();
                    if let Some(ym) = pb.bisect_along(&yp, &tp, len, &mut |ym| {
                        counts(sys, &pb, ym).map(|cm| cm.1 != cp.1)
                    }) {
                        let (x, l) = Problem::state(&ym);
                        let guess = pack7(&x, l, c2);
                        let (yh, exact) = match sys.solve_hopf(&guess, &Hold::Control(6)) {
                            Some(s) if (s.y[5] - l).abs() < 1e-3 * DEG => (s.y, true),
                            _ => (guess, false),
                        };
                        let freq = sys.critical_pair(&yh).map(|p| p.1).unwrap_or(f64::NAN);
                        let up = (c.1 > cp.1) == (y[5] > yp[5]);
                        row.hopf.push(RowHopf {
                            y: yh,
                            frequency_radps: freq,
                            destabilising_up: up,
                            exact,
                        });
                    }
                }
            }
            prev = Some((y, t, c));
        }
        let end = if let Some(i) = fold_between {
            let (y, t) = (path.points[i], path.tangents[i]);
            let len = (scale(&path.points[i + 1]) - scale(&y)).norm();
            let s0 = t[5].signum();
            let yb = pb
                .bisect_along(&y, &t, len, &mut |ym| {
                    let tm = pb.tangent(ym, &t)?;
                    Some(tm[5].signum() != s0)
                })
                .unwrap_or(path.points[i + 1]);
            let (x, l) = Problem::state(&yb);
            let guess = pack7(&x, l, c2);
            let fold = sys
                .solve_fold(&guess, &Hold::Control(6), 2.0 * DEG)
                .filter(|s| (s.y[5] - l).abs() < 1e-6 * DEG)
                .unwrap_or(Solved {
                    y: guess,
                    mode: super::system::Mode::SmoothFold,
                    iterations: 0,
                });
            RowEnd {
                kind: BasicEnd::Fold,
                c1: fold.y[5],
                fold: Some(fold),
            }
        } else {
            let last = path.points.last().map(|y| y[5]).unwrap_or(0.0);
            RowEnd {
                kind: if path.end == PathEnd::ControlLimit {
                    BasicEnd::RangeEnd
                } else {
                    BasicEnd::Lost
                },
                c1: last,
                fold: None,
            }
        };
        if dir > 0.0 {
            row.upper = Some(end);
        } else {
            row.lower = Some(end);
        }
    }
    crate::sort::sort_by(&mut row.hopf, |a, b| a.y[5].total_cmp(&b.y[5]));
    Ok(row)
}
