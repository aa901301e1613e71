//! Critical inputs along the traced paths: folds located exactly (bisection
//! on the sign of the control component of the tangent, each trial point
//! corrected onto the curve), stability changes (bisection on the counts of
//! unstable real and complex eigenvalues), the jump where the basic solution
//! ends and its candidate destinations, and the closest approach of the basic
//! solution to any other PSS.

use super::continuation::{scale, Path, Problem};
use super::{swept_name, Branch, BranchPoint, SweepOptions};
use crate::model::{State5, DEG};
use crate::pss::stability::eigenvalues_from_near;
use crate::pss::{self, Pss, Stability};
use crate::Result;
use nalgebra::Vector6;
use serde::Serialize;

/// A point or tangent of a path (scaled or not).
type Y6 = Vector6<f64>;

/// The previous point of [`curve_points`]: state, tangent, unstable counts,
/// its report, and how many halvings made it.
type Prev = (Y6, Y6, (usize, usize), BranchPoint, u8);

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FoldKind {
    /// Two solutions exist below the fold's control value and none above.
    DisappearAbove,
    /// Two solutions exist above it.
    AppearAbove,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FoldPoint {
    pub control_deg: f64,
    pub kind: FoldKind,
    /// Numbers of the two curves that meet here.
    pub curves: (usize, usize),
    pub state: Pss,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StabilityChangeKind {
    /// A real eigenvalue crosses zero.
    RealEigenvalue,
    /// A complex pair crosses the imaginary axis.
    Hopf,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityChange {
    pub curve: usize,
    pub control_deg: f64,
    pub kind: StabilityChangeKind,
    pub from: Stability,
    pub to: Stability,
    /// For a Hopf crossing: the frequency of the pair, rad/s.
    pub frequency_radps: Option<f64>,
    pub state: Pss,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Jump {
    /// The critical value of the swept control where the basic solution ends.
    pub control_deg: f64,
    /// The basic solution at the fold.
    pub basic_at_fold: Pss,
    /// PSS just beyond the fold that could attract the response (stable, or
    /// slightly unstable oscillatory), with their curve numbers (0 = not on a traced curve).
    pub destinations: Vec<(usize, Pss)>,
    pub probe_control_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosestApproach {
    pub control_deg: f64,
    /// sqrt((dp/p_scale)^2 + (dalpha/alpha_scale)^2 + (dbeta/beta_scale)^2).
    pub distance: f64,
    pub other_curve: usize,
    pub basic: Pss,
    pub other: Pss,
}

#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Critical {
    pub folds: Vec<FoldPoint>,
    pub stability_changes: Vec<StabilityChange>,
    /// Where the basic solution disappears (at most one per direction).
    pub jumps: Vec<Jump>,
    /// Closest approach of the basic solution to a PSS of another curve (fold partners excluded).
    pub closest_approach: Option<ClosestApproach>,
}

struct Seg {
    pts: Vec<Vector6<f64>>,
    tans: Vec<Vector6<f64>>,
    basic_path: bool,
    /// indices into `folds` of the folds at its start and end
    start_fold: Option<usize>,
    end_fold: Option<usize>,
}

/// The PSS at y with its stability; `near`: the eigenvalues of a close point
/// of the same curve (empty: none), from which they converge in a few steps.
fn report_of(
    pb: &Problem,
    so: &SweepOptions,
    y: &Vector6<f64>,
    near: &[(f64, f64)],
) -> (Pss, BranchPoint) {
    let (x, l) = Problem::state(y);
    let u = pb.controls(l);
    let p = pss::solve::make_pss_near(
        &pb.src(),
        pb.opts,
        &u,
        x,
        pb.residual(y),
        &so.pss.stability,
        near,
    );
    let bp = BranchPoint {
        control_deg: l / DEG,
        state: x,
        stability: p.stability,
        potential_attractor: p.potential_attractor,
        max_real_part: p.max_real_part,
        eigenvalues: p.eigenvalues.clone(),
        residual: p.residual,
    };
    (p, bp)
}

/// (unstable real count, unstable complex count) at y.
fn counts(
    pb: &Problem,
    so: &SweepOptions,
    y: &Vector6<f64>,
    near: &[(f64, f64)],
) -> Option<(usize, usize)> {
    let (x, l) = Problem::state(y);
    let (u, st) = (pb.controls(l), &so.pss.stability);
    let ev = eigenvalues_from_near(&pb.src(), pb.opts, &x, &u, st, near)?;
    Some(counts_of(&ev, so))
}

fn counts_of(ev: &[(f64, f64)], so: &SweepOptions) -> (usize, usize) {
    let tol = so.pss.stability.real_tol_per_s;
    let real = ev
        .iter()
        .filter(|z| z.1.abs() <= tol * (1.0 + z.0.abs()) && z.0 >= 0.0)
        .count();
    let cplx = ev
        .iter()
        .filter(|z| z.1.abs() > tol * (1.0 + z.0.abs()) && z.0 >= 0.0)
        .count();
    (real, cplx)
}

/// The points of one curve with their stability, the stability changes
/// between them (into `changes`) located exactly.
#[inline(never)]
fn curve_points(
    pb: &Problem,
    so: &SweepOptions,
    s: &Seg,
    num: usize,
    changes: &mut Vec<StabilityChange>,
) -> Vec<BranchPoint> {
    let mut pts: Vec<BranchPoint> = Vec::new();
    let mut prev: Option<Prev> = None;
    // the segment's points, with midpoints added where a pair of stability
    // changes could hide between two points of equal counts (depth <= 3)
    let mut todo: Vec<(Vector6<f64>, Vector6<f64>, u8)> = s
        .pts
        .iter()
        .zip(&s.tans)
        .rev()
        .map(|(y, t)| (*y, *t, 0))
        .collect();
    while let Some((y, t, depth)) = todo.pop() {
        let (y, t) = (&y, &t);
        let near = prev.as_ref().map_or(&[][..], |p| &p.3.eigenvalues[..]);
        let (_, bp) = report_of(pb, so, y, near);
        let c = if bp.eigenvalues.is_empty() {
            (5, 0)
        } else {
            counts_of(&bp.eigenvalues, so)
        };
        if let Some((yp, tp, cp, bpp, dp)) = &prev {
            // trial points on hyperplanes across the chord: each meets this
            // piece of curve once, even where it bends (next to a fold tip)
            let chord = scale(y) - scale(yp);
            let len = chord.norm();
            let u = chord / len;
            let d = depth.max(*dp);
            if *cp == c
                && d < 3
                && len > 0.1
                && may_hide_change(&bpp.eigenvalues, &bp.eigenvalues, len)
            {
                let mid = pb
                    .point_at(yp, &u, 0.5 * len)
                    .and_then(|ym| pb.tangent(&ym, tp).map(|tm| (ym, tm)));
                if let Some((ym, tm)) = mid {
                    todo.push((*y, *t, depth));
                    todo.push((ym, tm, d + 1));
                    continue;
                }
            }
            changes_between(pb, so, (yp, *cp, bpp), (y, c, &bp), num, changes, &mut pts);
        }
        prev = Some((*y, *t, c, bp.clone(), depth));
        pts.push(bp);
    }
    // A point can come twice, to 1e-9 (a stability change found at a fold
    // point, a fold on a table breakpoint): list it once, with its own report.
    let same = |a: &BranchPoint, b: &BranchPoint| {
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
        let (xa, xb) = (a.state.to_array(), b.state.to_array());
        close(a.control_deg, b.control_deg) && xa.iter().zip(&xb).all(|(x, y)| close(*x, *y))
    };
    let mut out: Vec<BranchPoint> = Vec::with_capacity(pts.len());
    for bp in pts {
        match out.last_mut() {
            Some(last) if same(last, &bp) => *last = bp,
            _ => out.push(bp),
        }
    }
    out
}

/// Every stability change of curve `num` between the previous point and this
/// one (each as state, unstable counts, report), in order, located by
/// bisection along the curve: each goes into `changes`, its point into `pts`.
#[inline(never)]
fn changes_between(
    pb: &Problem,
    so: &SweepOptions,
    (yp, cp, bpp): (&Y6, (usize, usize), &BranchPoint),
    (y, c, bp): (&Y6, (usize, usize), &BranchPoint),
    num: usize,
    changes: &mut Vec<StabilityChange>,
    pts: &mut Vec<BranchPoint>,
) {
    // Every change between the two points, in order: with long steps two
    // can fall between points (a Hopf and a real crossing 0.02 deg apart).
    let (mut ya, mut ca, mut from) = (*yp, cp, bpp.stability);
    for _ in 0..6 {
        if ca == c {
            break;
        }
        let chord = scale(y) - scale(&ya);
        let len = chord.norm();
        let c0 = ca;
        let near = &bpp.eigenvalues[..];
        let Some(ym) = pb.bisect_along(&ya, &(chord / len), len, &mut |ym| {
            counts(pb, so, ym, near).map(|cm| cm != c0)
        }) else {
            break;
        };
        let cm = counts(pb, so, &ym, near);
        // No change inside (the bisection's fallback point): the counts
        // jump at the end point itself, a point on a table breakpoint
        // where the Jacobian is discontinuous. The change is there.
        let at_end = cm == Some(c0);
        let (ym, cm) = if at_end { (*y, Some(c)) } else { (ym, cm) };
        let (rep, mut bpm) = report_of(pb, so, &ym, near);
        let kind = if cm.map(|cm| cm.0 != c0.0).unwrap_or(c.0 != c0.0) {
            StabilityChangeKind::RealEigenvalue
        } else {
            StabilityChangeKind::Hopf
        };
        let freq = (kind == StabilityChangeKind::Hopf).then(|| {
            bpm.eigenvalues
                .iter()
                .filter(|z| z.1.abs() > 1e-9)
                .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
                .map(|z| z.1.abs())
                .unwrap_or(f64::NAN)
        });
        // the last change ends in the end point's class (the point just
        // past a crossing has an eigenvalue at zero, to rounding)
        let last = cm.map_or(true, |cm| cm == c);
        if last {
            bpm.stability = bp.stability;
        }
        changes.push(StabilityChange {
            curve: num,
            control_deg: ym[5] / DEG,
            kind,
            from,
            to: bpm.stability,
            frequency_radps: freq,
            state: rep,
        });
        from = bpm.stability;
        if !at_end {
            pts.push(bpm); // (at the end point: that point follows)
        }
        let rest = (scale(y) - scale(&ym)).norm();
        match (last, cm) {
            (false, Some(cm)) if rest > 1e-9 => {
                (ya, ca) = (ym, cm);
            }
            _ => break,
        }
    }
}

/// Eigenvalue real parts (1/s) within this much per scaled unit of curve
/// length of zero, or a pair this close to merging or splitting on the real
/// axis right of -it, make an interval of equal counts worth halving.
const HIDE_PER_UNIT: f64 = 0.05;

/// Whether two stability changes (there and back) could hide between two
/// points `len` apart (scaled) with these eigenvalues.
fn may_hide_change(ea: &[(f64, f64)], eb: &[(f64, f64)], len: f64) -> bool {
    let tau = HIDE_PER_UNIT * len;
    [ea, eb].iter().any(|ev| {
        ev.iter().enumerate().any(|(i, z)| {
            z.0.abs() < tau
                || (z.0 > -tau
                    && if z.1 != 0.0 {
                        z.1.abs() < tau
                    } else {
                        ev.iter()
                            .enumerate()
                            .any(|(j, w)| j != i && w.1 == 0.0 && (w.0 - z.0).abs() < 2.0 * tau)
                    })
        })
    })
}

/// The paths cut into segments at their folds (each fold ends one segment and
/// starts the next), with the folds located on the curve.
#[inline(never)]
fn segments(pb: &Problem, paths: Vec<(Path, bool)>) -> (Vec<Seg>, Vec<(Y6, FoldKind)>) {
    let mut fold_pts: Vec<(Vector6<f64>, FoldKind)> = Vec::new();
    let kinks = pb.kinks();
    let mut segs: Vec<Seg> = Vec::new();
    for (path, basic) in paths {
        let mut cur = Seg {
            pts: Vec::new(),
            tans: Vec::new(),
            basic_path: basic,
            start_fold: None,
            end_fold: None,
        };
        let n = path.points.len();
        // the direction of travel on each side of point i (they differ on a
        // table breakpoint, where a path may turn back: a fold at the point)
        let chord = |i: usize| scale(&path.points[i + 1]) - scale(&path.points[i]);
        let before = |i: usize| match i {
            0 => path.tangents[0],
            _ => pb.side_tangent(
                &kinks,
                &path.points[i],
                &path.points[i - 1],
                &chord(i - 1),
                &path.tangents[i],
            ),
        };
        let after = |i: usize| match i + 1 < n {
            true => pb.side_tangent(
                &kinks,
                &path.points[i],
                &path.points[i + 1],
                &chord(i),
                &path.tangents[i],
            ),
            false => path.tangents[i],
        };
        // the tangent before point i + 1, computed in step i, is step i + 1's
        let mut next_before = (n > 0).then(|| before(0));
        for i in 0..n {
            cur.pts.push(path.points[i]);
            cur.tans.push(path.tangents[i]);
            let tb = next_before.take().unwrap_or_else(|| before(i));
            let ta = after(i);
            next_before = (i + 1 < n).then(|| before(i + 1));
            // a fold at point i itself (a turn on a breakpoint), then one inside
            // the interval (i, i + 1): (point, tangent before, tangent after, sign
            // of the control's direction before)
            let mut folds: [Option<(Y6, Y6, Y6, f64)>; 2] = [None, None];
            if i > 0 && i + 1 < n && tb[5] * ta[5] < 0.0 {
                cur.pts.pop();
                cur.tans.pop();
                folds[0] = Some((path.points[i], tb, ta, tb[5].signum()));
            }
            if next_before.is_some_and(|nb| ta[5] * nb[5] < 0.0) {
                let (y, yb) = (path.points[i], path.points[i + 1]);
                let len = chord(i).norm();
                let u = chord(i) / len;
                let s0 = ta[5].signum();
                // trial points on hyperplanes across the chord (one crossing each)
                let yf = pb
                    .bisect_along(&y, &u, len, &mut |ym| {
                        let tm = pb.tangent(ym, &u)?;
                        Some(tm[5].signum() != s0)
                    })
                    .unwrap_or(yb);
                let tf = pb.tangent(&yf, &u).unwrap_or(u);
                folds[1] = Some((yf, tf, tf, s0));
            }
            for (yf, t_end, t_start, s0) in folds.into_iter().flatten() {
                let kind = if s0 > 0.0 {
                    FoldKind::DisappearAbove
                } else {
                    FoldKind::AppearAbove
                };
                let fi = fold_pts.len();
                fold_pts.push((yf, kind));
                cur.pts.push(yf);
                cur.tans.push(t_end);
                cur.end_fold = Some(fi);
                let next = Seg {
                    pts: vec![yf],
                    tans: vec![t_start],
                    basic_path: basic,
                    start_fold: Some(fi),
                    end_fold: None,
                };
                segs.push(std::mem::replace(&mut cur, next));
            }
        }
        segs.push(cur);
    }
    (segs, fold_pts)
}

/// The curves and critical inputs of a sweep from its traced paths: the paths cut at
/// folds into segments inside the swept range `(lo, hi)` (rad), numbered (the basic
/// solution first), their points with stability; then the folds, the stability
/// changes, the jumps off the basic solution and its closest approach.
#[inline(never)]
pub(super) fn analyse(
    pb: &Problem,
    scan: &pss::AlphaScan,
    so: &SweepOptions,
    paths: Vec<(Path, bool)>,
    basic_seed: Option<Vector6<f64>>,
    (lo, hi): (f64, f64),
) -> Result<(Vec<Branch>, Critical)> {
    let mut crit = Critical::default();
    let (mut segs, fold_pts) = segments(pb, paths);
    clip_and_orient(&mut segs, (lo, hi));
    let basic_idx = basic_seed.and_then(|b| {
        segs.iter().position(|s| {
            s.basic_path && s.pts.iter().any(|y| (scale(y) - scale(&b)).norm() < 1e-6)
        })
    });
    let (order, number_of) = numbering(&segs, basic_idx);

    // points with stability, transitions refined
    let mut branches = Vec::new();
    for &i in &order {
        let num = number_of[i];
        let points = curve_points(pb, so, &segs[i], num, &mut crit.stability_changes);
        branches.push(Branch {
            number: num,
            basic: Some(i) == basic_idx,
            points,
        });
    }
    crit.folds = folds_of(pb, so, &segs, &fold_pts, &number_of);
    keep_stability_changes(&mut crit.stability_changes, &crit.folds);

    // the jump: where the basic segment ends at a fold
    if let Some(bi) = basic_idx {
        let basic = Curves {
            segs: &segs,
            fold_pts: &fold_pts,
            branches: &branches,
        };
        let partners = jumps_off_basic(pb, scan, so, &basic, bi, &mut crit.jumps)?;
        crit.closest_approach = closest(
            pb,
            so,
            &branches,
            number_of[bi],
            &partners.iter().map(|&j| number_of[j]).collect::<Vec<_>>(),
        );
    }
    let _ = swept_name;
    Ok((branches, crit))
}

/// The segments clipped to the swept range `(lo, hi)` (a clipped end is no fold), those
/// of fewer than two points dropped, and every one run in increasing control (they are
/// single-valued between folds).
fn clip_and_orient(segs: &mut Vec<Seg>, (lo, hi): (f64, f64)) {
    for s in segs.iter_mut() {
        let keep: Vec<usize> = (0..s.pts.len())
            .filter(|&i| s.pts[i][5] >= lo - 1e-12 && s.pts[i][5] <= hi + 1e-12)
            .collect();
        if keep.len() != s.pts.len() {
            if keep.first() != Some(&0) {
                s.start_fold = None;
            }
            if keep.last() != Some(&(s.pts.len().saturating_sub(1))) {
                s.end_fold = None;
            }
            s.pts = keep.iter().map(|&i| s.pts[i]).collect();
            s.tans = keep.iter().map(|&i| s.tans[i]).collect();
        }
    }
    segs.retain(|s| s.pts.len() >= 2);
    for s in segs.iter_mut() {
        if s.pts[0][5] > s.pts[s.pts.len() - 1][5] {
            s.pts.reverse();
            s.tans.reverse();
            for t in s.tans.iter_mut() {
                *t = -*t;
            }
            std::mem::swap(&mut s.start_fold, &mut s.end_fold);
        }
    }
}

/// The curve numbers: the basic segment first, then by start control value and p.
/// Returns the segments in curve order and the number (from 1) of every segment.
fn numbering(segs: &[Seg], basic_idx: Option<usize>) -> (Vec<usize>, Vec<usize>) {
    let mut order: Vec<usize> = (0..segs.len()).filter(|i| Some(*i) != basic_idx).collect();
    crate::sort::sort_by(&mut order, |&a, &b| {
        let ka = segs[a]
            .pts
            .iter()
            .map(|y| y[5])
            .fold(f64::INFINITY, f64::min);
        let kb = segs[b]
            .pts
            .iter()
            .map(|y| y[5])
            .fold(f64::INFINITY, f64::min);
        ka.total_cmp(&kb)
            .then(segs[a].pts[0][4].total_cmp(&segs[b].pts[0][4]))
    });
    if let Some(b) = basic_idx {
        order.insert(0, b);
    }
    let mut number_of = vec![0usize; segs.len()];
    for (k, &i) in order.iter().enumerate() {
        number_of[i] = k + 1;
    }
    (order, number_of)
}

/// The folds inside the swept range with the (numbers of the) curves that meet there,
/// in increasing control.
fn folds_of(
    pb: &Problem,
    so: &SweepOptions,
    segs: &[Seg],
    fold_pts: &[(Y6, FoldKind)],
    number_of: &[usize],
) -> Vec<FoldPoint> {
    let mut folds = Vec::new();
    for (fi, (yf, kind)) in fold_pts.iter().enumerate() {
        let at = |s: &Seg| s.end_fold == Some(fi) || s.start_fold == Some(fi);
        let a = segs.iter().position(at);
        let b = segs.iter().rposition(at).filter(|j| Some(*j) != a);
        if a.is_none() && b.is_none() {
            continue; // outside the swept range
        }
        let (rep, _) = report_of(pb, so, yf, &[]);
        folds.push(FoldPoint {
            control_deg: yf[5] / DEG,
            kind: *kind,
            curves: (
                a.map(|i| number_of[i]).unwrap_or(0),
                b.map(|i| number_of[i]).unwrap_or(0),
            ),
            state: rep,
        });
    }
    crate::sort::sort_by(&mut folds, |a, b| a.control_deg.total_cmp(&b.control_deg));
    folds
}

/// The stability changes that are not folds, by curve and control. A real eigenvalue
/// passes through zero at every fold: that is reported as the fold. Changes of the
/// unstable count that leave the class unchanged (a second divergent mode) are not
/// stability changes either.
fn keep_stability_changes(changes: &mut Vec<StabilityChange>, folds: &[FoldPoint]) {
    changes.retain(|c| {
        let at_fold = folds.iter().any(|f| {
            (f.curves.0 == c.curve || f.curves.1 == c.curve)
                && (f.control_deg - c.control_deg).abs() < 1e-5
        });
        !(c.kind == StabilityChangeKind::RealEigenvalue && (at_fold || c.from == c.to))
    });
    crate::sort::sort_by(changes, |a, b| {
        a.curve
            .cmp(&b.curve)
            .then(a.control_deg.total_cmp(&b.control_deg))
    });
}

/// The segments of a sweep, its folds and its curves (numbered), for the jumps.
struct Curves<'a> {
    segs: &'a [Seg],
    fold_pts: &'a [(Y6, FoldKind)],
    branches: &'a [Branch],
}

/// The jumps where the basic segment `bi` ends at a fold: the complete PSS set just
/// beyond it (on the side where the basic solution is gone), its potential attractors
/// with the curves they lie on. Pushed onto `jumps`; returns the segments that meet
/// the basic one at those folds.
fn jumps_off_basic(
    pb: &Problem,
    scan: &pss::AlphaScan,
    so: &SweepOptions,
    c: &Curves,
    bi: usize,
    jumps: &mut Vec<Jump>,
) -> Result<Vec<usize>> {
    let s = &c.segs[bi];
    let mut partners = Vec::new();
    for (fold, end_is_start) in [(s.start_fold, true), (s.end_fold, false)] {
        let Some(fi) = fold else { continue };
        let (yf, _) = c.fold_pts[fi];
        for (j, o) in c.segs.iter().enumerate() {
            if j != bi && (o.start_fold == Some(fi) || o.end_fold == Some(fi)) {
                partners.push(j);
            }
        }
        // direction away from the curve: the side where the basic solution is gone
        let inner = if end_is_start {
            s.pts.get(1)
        } else {
            s.pts.iter().rev().nth(1)
        };
        let dir = inner.map(|y| (yf[5] - y[5]).signum()).unwrap_or(1.0);
        let probe = yf[5] + dir * (0.02 * so.step_deg).max(1e-3) * DEG;
        let set = pss::find_all_in(scan, pb.model, pb.opts, &pb.controls(probe), &so.pss)?;
        let destinations = set
            .states
            .iter()
            .filter(|p| p.potential_attractor)
            .map(|p| {
                let y = Problem::pack(&p.state, probe);
                let curve = nearest_curve(c.branches, &y).unwrap_or(0);
                (curve, p.clone())
            })
            .collect();
        let (rep, _) = report_of(pb, so, &yf, &[]);
        jumps.push(Jump {
            control_deg: yf[5] / DEG,
            basic_at_fold: rep,
            destinations,
            probe_control_deg: probe / DEG,
        });
    }
    Ok(partners)
}

fn nearest_curve(branches: &[Branch], y: &Vector6<f64>) -> Option<usize> {
    let mut best = (f64::INFINITY, None);
    for b in branches {
        for p in &b.points {
            let d = (scale(&Problem::pack(&p.state, p.control_deg * DEG)) - scale(y)).norm();
            if d < best.0 {
                best = (d, Some(b.number));
            }
        }
    }
    (best.0 < 3.0).then_some(best.1).flatten()
}

fn distance(so: &SweepOptions, a: &State5, b: &State5) -> f64 {
    let dp = (a.p - b.p) / so.p_scale_radps;
    let da = (a.alpha - b.alpha) / (so.alpha_scale_deg * DEG);
    let db = (a.beta - b.beta) / (so.beta_scale_deg * DEG);
    (dp * dp + da * da + db * db).sqrt()
}

#[inline(never)]
fn closest(
    pb: &Problem,
    so: &SweepOptions,
    branches: &[Branch],
    basic: usize,
    exclude: &[usize],
) -> Option<ClosestApproach> {
    let b = branches.iter().find(|b| b.number == basic)?;
    let pack = |bp: &BranchPoint| Problem::pack(&bp.state, bp.control_deg * DEG);
    // The state of curve `o` at control `l` (degrees) by linear interpolation
    // between its points, on the window nearest to `near` if several cross `l`.
    let on_curve = |o: &Branch, l: f64, near: Option<&State5>| -> Option<State5> {
        let mut best: Option<(f64, State5)> = None;
        for w in o.points.windows(2) {
            let (p0, p1) = (&w[0], &w[1]);
            if (p0.control_deg - l) * (p1.control_deg - l) > 0.0 {
                continue;
            }
            let span = p1.control_deg - p0.control_deg;
            let s = if span.abs() > 0.0 {
                (l - p0.control_deg) / span
            } else {
                0.0
            };
            let a0 = p0.state.to_array();
            let a1 = p1.state.to_array();
            let x = State5::from_array(std::array::from_fn(|k| a0[k] + s * (a1[k] - a0[k])));
            let d = near.map(|n| distance(so, n, &x)).unwrap_or(0.0);
            if best.as_ref().map(|b| d < b.0).unwrap_or(true) {
                best = Some((d, x));
            }
        }
        best.map(|b| b.1)
    };
    // coarse: at the basic curve's points
    let mut best: Option<(f64, usize, State5, usize)> = None;
    for o in branches
        .iter()
        .filter(|o| o.number != basic && !exclude.contains(&o.number))
    {
        for (i, bp) in b.points.iter().enumerate() {
            for w in o.points.windows(2) {
                if (w[0].control_deg - bp.control_deg) * (w[1].control_deg - bp.control_deg) > 0.0 {
                    continue;
                }
                let Some(xo) = on_curve(o, bp.control_deg, Some(&bp.state)) else {
                    continue;
                };
                let d = distance(so, &bp.state, &xo);
                if best.as_ref().map(|x| d < x.0).unwrap_or(true) {
                    best = Some((d, i, xo, o.number));
                }
            }
        }
    }
    let (d0, i, xo0, num) = best?;
    let other = branches.iter().find(|o| o.number == num)?;
    // fine: minimise over the controls between the neighbouring basic points,
    // both states solved exactly at each control (not interpolated)
    let exact = |l: f64, near_o: &State5| -> Option<(f64, Vector6<f64>, Vector6<f64>)> {
        let xb = on_curve(b, l, Some(&b.points[i].state))?;
        let xo = on_curve(other, l, Some(near_o))?;
        let yb = pb.solve_at_lambda(&Problem::pack(&xb, l * DEG), l * DEG)?;
        let yo = pb.solve_at_lambda(&Problem::pack(&xo, l * DEG), l * DEG)?;
        let (sb, _) = Problem::state(&yb);
        let (sx, _) = Problem::state(&yo);
        Some((distance(so, &sb, &sx), yb, yo))
    };
    let lo = b.points[i.saturating_sub(1)].control_deg;
    let hi = b.points[(i + 1).min(b.points.len() - 1)].control_deg;
    // golden-section search, one new evaluation per step; the best value seen
    // is kept (the distance need not be unimodal over the bracket)
    let v =
        |f: &Option<(f64, Vector6<f64>, Vector6<f64>)>| f.as_ref().map_or(f64::INFINITY, |x| x.0);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut c) = (lo.min(hi), lo.max(hi));
    let mut found = exact(b.points[i].control_deg, &xo0);
    let (mut x1, mut x2) = (c - g * (c - a), a + g * (c - a));
    let (mut f1, mut f2) = (exact(x1, &xo0), exact(x2, &xo0));
    while c - a > 1e-7 {
        for f in [&f1, &f2] {
            if v(f) < v(&found) {
                found = *f;
            }
        }
        if v(&f1) <= v(&f2) {
            (c, x2, f2) = (x2, x1, f1);
            x1 = c - g * (c - a);
            f1 = exact(x1, &xo0);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (c - a);
            f2 = exact(x2, &xo0);
        }
    }
    let (d, yb, yo) = match found {
        Some(f) => f,
        // the exact solves failed (e.g. at a curve end): the coarse result
        _ => (
            d0,
            pack(&b.points[i]),
            Problem::pack(&xo0, b.points[i].control_deg * DEG),
        ),
    };
    Some(ClosestApproach {
        control_deg: yb[5] / DEG,
        distance: d,
        other_curve: num,
        basic: report_of(pb, so, &yb, &[]).0,
        other: report_of(pb, so, &yo, &[]).0,
    })
}
