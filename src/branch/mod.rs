//! Branch diagrams: PSS against one swept control, connected into numbered
//! curves by pseudo-arclength continuation seeded by complete PSS sets (so
//! disconnected branches are never missed), with the critical inputs: folds
//! (where solutions appear or vanish, in particular where the basic solution
//! ends: the jump), stability changes, and the closest approach of the basic
//! solution to any other PSS.

pub mod continuation;
mod critical;

pub use continuation::Swept;
pub use critical::{
    ClosestApproach, Critical, FoldKind, FoldPoint, Jump, StabilityChange, StabilityChangeKind,
};

use crate::model::{Controls, Model, ModelOptions, State5, DEG};
use crate::pss::{self, PssOptions, Stability};
use crate::{range, Result};
use continuation::{scale, Bounds, Path, Problem, SCALE};
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

/// Options of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SweepOptions {
    /// The swept control. Default aileron.
    pub swept: Swept,
    /// Swept range and the spacing of the complete PSS sets that seed the curves, degrees.
    /// Default 0..30 step 0.5 (the paper's aileron range).
    pub from_deg: f64,
    pub to_deg: f64,
    pub step_deg: f64,
    pub pss: PssOptions,
    /// Normalisation of the closest-approach distance: rad/s for p, degrees for alpha and beta.
    /// Defaults 1 rad/s, 10 deg, 10 deg.
    pub p_scale_radps: f64,
    pub alpha_scale_deg: f64,
    pub beta_scale_deg: f64,
    /// Step budget per traced path. Default 20000.
    pub max_steps_per_path: usize,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            swept: Swept::Aileron,
            from_deg: 0.0,
            to_deg: 30.0,
            step_deg: 0.5,
            pss: PssOptions::default(),
            p_scale_radps: 1.0,
            alpha_scale_deg: 10.0,
            beta_scale_deg: 10.0,
            max_steps_per_path: 20_000,
        }
    }
}

/// Most seed sets one sweep may compute.
pub const MAX_SWEEP_POINTS: usize = 20_000;

/// One point of a curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// Value of the swept control, degrees.
    pub control_deg: f64,
    #[serde(skip)]
    pub state: State5,
    pub stability: Stability,
    pub potential_attractor: bool,
    pub max_real_part: f64,
    #[serde(skip)]
    pub eigenvalues: Vec<(f64, f64)>,
    pub residual: f64,
}

/// A numbered curve, single-valued in the swept control (paths are split at folds).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    pub number: usize,
    /// Curve 1: the basic solution (smallest roll rate at zero swept control, stable preferred; see `basic_of`).
    pub basic: bool,
    pub points: Vec<BranchPoint>,
}

impl Branch {
    /// The swept-control interval the curve covers, degrees (min, max);
    /// (inf, -inf) for a curve without points.
    pub fn control_range_deg(&self) -> (f64, f64) {
        self.points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.control_deg), hi.max(p.control_deg))
            })
    }
}

/// Size of one complete PSS set of the seeding grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeedSet {
    pub control_deg: f64,
    pub count: usize,
    pub stable_count: usize,
}

/// The result of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepResult {
    pub swept: Swept,
    pub branches: Vec<Branch>,
    pub critical: Critical,
    pub seeds: Vec<SeedSet>,
    /// Things the user should know (e.g. a path that could not be continued).
    pub warnings: Vec<String>,
}

impl SweepOptions {
    /// The PSS options' checks, then the crate's range checks ([`crate::range`])
    /// of the swept range (`from_deg` < `to_deg`, both angles, `step_deg` > 0,
    /// at most [`MAX_SWEEP_POINTS`] seed sets) and of the positive scales.
    /// Returns the number of seed sets on the grid from, from + step, ...
    pub fn validate(&self) -> Result<usize> {
        self.pss.validate()?;
        let steps = range::range_deg("", self.from_deg, self.to_deg, self.step_deg)?;
        let n = steps.floor() + 1.0;
        range::at_most("sweep points", n, MAX_SWEEP_POINTS)?;
        for (name, v) in [
            ("p_scale_radps", self.p_scale_radps),
            ("alpha_scale_deg", self.alpha_scale_deg),
            ("beta_scale_deg", self.beta_scale_deg),
        ] {
            range::positive(name, v)?;
        }
        Ok(n as usize)
    }
}

/// Sweep one control with the others fixed at `base` (the swept field of `base` is ignored).
pub fn sweep(
    model: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    so: &SweepOptions,
) -> Result<SweepResult> {
    let n = so.validate()?;
    let scan = pss::AlphaScan::new(model, &so.pss)?;
    let src = scan.coeff_source(model);
    let pb = Problem {
        model,
        opts: mopts,
        base: *base,
        swept: so.swept,
        fast: src.fast,
    };
    let lam = seed_grid(so, n);
    let mut warnings = Vec::new();
    let sets = seed_sets(&pb, &scan, so, &lam)?;
    let seeds: Vec<SeedSet> = lam
        .iter()
        .zip(&sets)
        .map(|(l, s)| SeedSet {
            control_deg: l / DEG,
            count: s.len(),
            stable_count: s
                .iter()
                .filter(|p| p.stability == Stability::Stable)
                .count(),
        })
        .collect();
    let lo = so.from_deg * DEG;
    let hi = so.to_deg * DEG;
    let basic_seed = basic_seed(&pb, &scan, so, &lam, &sets, &mut warnings)?;
    let paths = trace_all(&pb, so, &lam, &sets, basic_seed, (lo, hi), &mut warnings);
    let (branches, critical) = critical::analyse(&pb, &scan, so, paths, basic_seed, (lo, hi))?;
    Ok(SweepResult {
        swept: so.swept,
        branches,
        critical,
        seeds,
        warnings,
    })
}

/// The swept-control values of the complete PSS sets (rad): the `n` values from,
/// from + step, ... and `to_deg` when the step does not divide the range.
fn seed_grid(so: &SweepOptions, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| (so.from_deg + so.step_deg * k as f64).min(so.to_deg) * DEG)
        .chain(
            ((so.to_deg - so.from_deg) / so.step_deg)
                .fract()
                .abs()
                .gt(&1e-9)
                .then_some(so.to_deg * DEG),
        )
        .collect()
}

/// The complete PSS set at every value of `lam`, the scan function of every setting
/// sampled at once (interpolated in the swept control), each search seeded by the
/// previous set.
fn seed_sets(
    pb: &Problem,
    scan: &pss::AlphaScan,
    so: &SweepOptions,
    lam: &[f64],
) -> Result<Vec<Vec<pss::Pss>>> {
    let (model, mopts) = (pb.model, pb.opts);
    let mut sets = Vec::with_capacity(lam.len());
    let pre = pss::solve::presample_sweep(scan, model, mopts, lam, &|l| pb.controls(l));
    for (&l, pre) in lam.iter().zip(pre) {
        let u = pb.controls(l);
        let prev: &[pss::Pss] = sets.last().map_or(&[], |s: &Vec<pss::Pss>| s.as_slice());
        let set = pss::solve::find_all_presampled(scan, model, mopts, &u, &so.pss, pre, prev)?;
        sets.push(set.states);
    }
    Ok(sets)
}

/// The basic solution's start (packed, at zero swept control): the smallest |p|,
/// stable preferred (`basic_of`). Warns when an aircraft with mirror-symmetric
/// equations has no symmetric trim there, or an unstable one.
fn basic_seed(
    pb: &Problem,
    scan: &pss::AlphaScan,
    so: &SweepOptions,
    lam: &[f64],
    sets: &[Vec<pss::Pss>],
    warnings: &mut Vec<String>,
) -> Result<Option<Vector6<f64>>> {
    let zero_set = match lam.iter().position(|l| *l == 0.0) {
        Some(k) => sets[k].clone(),
        None => pss::find_all_in(scan, pb.model, pb.opts, &pb.controls(0.0), &so.pss)?.states,
    };
    let basic = basic_of(pb, &zero_set);
    if pss::solve::is_mirror_symmetric(pb.model, &pb.controls(0.0)) {
        let at = format!("{} = 0", swept_name(so.swept));
        match basic {
            None => warnings.push(format!(
                "no symmetric trim (p = r = beta = 0) at {at} in alpha [{}, {}] deg: no curve is \
                 the basic solution and no jump is reported",
                so.pss.alpha_range_deg.0, so.pss.alpha_range_deg.1
            )),
            Some(b) if b.stability != Stability::Stable => warnings.push(format!(
                "the trim at {at} (alpha = {:.2} deg) is unstable ({:?}): the basic solution \
                 starts at an unstable trim",
                b.state.alpha / DEG,
                b.stability
            )),
            Some(_) => {}
        }
    }
    Ok(basic.map(|p| Problem::pack(&p.state, 0.0)))
}

/// The traced paths (with "is the basic path"): first the basic solution's over the
/// swept range widened to zero, then one from every seed PSS (the sets `sets` at the
/// values `lam`) that no path has passed yet.
fn trace_all(
    pb: &Problem,
    so: &SweepOptions,
    lam: &[f64],
    sets: &[Vec<pss::Pss>],
    basic_seed: Option<Vector6<f64>>,
    (lo, hi): (f64, f64),
    warnings: &mut Vec<String>,
) -> Vec<(Path, bool)> {
    let mut paths: Vec<(Path, bool)> = Vec::new();
    let mut covered: Vec<Vec<bool>> = sets.iter().map(|s| vec![false; s.len()]).collect();
    if let Some(y0) = basic_seed {
        let lr = (lo.min(0.0), hi.max(0.0));
        if let Some(p) = trace_both(pb, so, y0, lr, warnings) {
            mark_covered(pb, &p, lam, sets, &mut covered);
            paths.push((p, true));
        }
    }
    for k in 0..sets.len() {
        for j in 0..sets[k].len() {
            if covered[k][j] {
                continue;
            }
            covered[k][j] = true;
            let y0 = Problem::pack(&sets[k][j].state, lam[k]);
            if let Some(p) = trace_both(pb, so, y0, (lo, hi), warnings) {
                mark_covered(pb, &p, lam, sets, &mut covered);
                paths.push((p, false));
            }
        }
    }
    paths
}

/// The path through `y0` traced both ways within the swept-control interval `lr`
/// (rad), joined into one (a closed forward path alone); warns where a direction
/// could not be continued or left the roll-rate or alpha bound.
fn trace_both(
    pb: &Problem,
    so: &SweepOptions,
    y0: Vector6<f64>,
    lr: (f64, f64),
    warnings: &mut Vec<String>,
) -> Option<Path> {
    let bounds = Bounds {
        lambda: lr,
        alpha: (
            so.pss.alpha_range_deg.0 * DEG,
            so.pss.alpha_range_deg.1 * DEG,
        ),
        p_max: so.pss.p_max_radps,
        h_max: so.step_deg.clamp(0.05, 1.0) * 2.0,
        max_steps: so.max_steps_per_path,
    };
    let tp = pb.initial_tangent(&y0, 1.0)?;
    let fwd = pb.trace(y0, tp, &bounds);
    let bwd = pb.trace(y0, -tp, &bounds);
    for (p, d) in [(&fwd, "forward"), (&bwd, "backward")] {
        if matches!(
            p.end,
            continuation::PathEnd::StepTooSmall | continuation::PathEnd::MaxSteps
        ) {
            warnings.push(format!(
                "a curve could not be continued {d} beyond {} = {:.4} deg ({:?})",
                swept_name(so.swept),
                p.points.last().map(|y| y[5] / DEG).unwrap_or(f64::NAN),
                p.end
            ));
        }
        if let Some(w) = limit_warning(so, p) {
            if !warnings.contains(&w) {
                warnings.push(w);
            }
        }
    }
    if fwd.end == continuation::PathEnd::Closed {
        return Some(fwd);
    }
    let mut points: Vec<_> = bwd.points.iter().rev().copied().collect();
    let mut tangents: Vec<_> = bwd.tangents.iter().rev().map(|t| -t).collect();
    points.pop();
    tangents.pop();
    points.extend(fwd.points.iter().copied());
    tangents.extend(fwd.tangents.iter().copied());
    Some(Path {
        points,
        tangents,
        end: fwd.end,
    })
}

/// A curve that ends on the roll-rate bound or an end of the alpha range goes
/// on beyond it (the PSS are only cut off there): say so, with the option
/// that moves the bound.
fn limit_warning(so: &SweepOptions, p: &continuation::Path) -> Option<String> {
    let y = p.points.last()?;
    let at = format!(
        "{} = {:.2} deg (p = {:.3} rad/s, alpha = {:.2} deg)",
        swept_name(so.swept),
        y[5] / DEG,
        y[4],
        y[2] / DEG
    );
    match p.end {
        continuation::PathEnd::RollRateLimit => Some(format!(
            "a curve leaves the roll-rate bound |p| = {} rad/s at {at} and is not drawn beyond it \
             (raise the bound: option p_max_radps, CLI --p-max)",
            so.pss.p_max_radps
        )),
        continuation::PathEnd::AlphaLimit => Some(format!(
            "a curve leaves the alpha range [{}, {}] deg at {at} and is not drawn beyond it \
             (widen it: option alpha_range_deg, CLI --alpha-min / --alpha-max)",
            so.pss.alpha_range_deg.0, so.pss.alpha_range_deg.1
        )),
        _ => None,
    }
}

/// The basic solution among the PSS at zero swept control: stable preferred,
/// then the smallest |p| (the paper's curve 1 starts at p = 0, da = 0). The
/// two members of a mirror pair tie up to rounding; then the one that rolls
/// with the swept control (|p| grows as it increases along the curve) is
/// taken, and if that does not decide, the one with p > 0: the choice never
/// depends on the last bits.
///
/// When the controls at zero swept control are mirror symmetric (no lateral
/// control acts there), the basic solution is the branch from the trim: only a
/// symmetric trim p = r = beta = 0 can start it (stable preferred, then the
/// smallest |alpha|). With no trim there is no basic solution (None), even if
/// autorotations exist; [`sweep`] says so in its warnings.
pub fn basic_of<'s>(pb: &Problem, states: &'s [pss::Pss]) -> Option<&'s pss::Pss> {
    if pss::solve::is_mirror_symmetric(pb.model, &pb.controls(0.0)) {
        return states
            .iter()
            .filter(|s| is_symmetric_trim(&s.state))
            .min_by(|a, b| {
                (a.stability != Stability::Stable)
                    .cmp(&(b.stability != Stability::Stable))
                    .then(a.state.alpha.abs().total_cmp(&b.state.alpha.abs()))
            });
    }
    let key = |s: &pss::Pss| (s.stability != Stability::Stable, s.state.p.abs());
    let best = states
        .iter()
        .map(key)
        .min_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)))?;
    let tie = 1e-9 * (1.0 + best.1);
    let rolls_with = |s: &pss::Pss| {
        let t = pb.initial_tangent(&Problem::pack(&s.state, 0.0), 1.0);
        t.is_some_and(|t| t[4] * s.state.p > 0.0)
    };
    let ties: Vec<&pss::Pss> = states
        .iter()
        .filter(|s| key(s).0 == best.0 && key(s).1 <= best.1 + tie)
        .collect();
    if ties.len() == 1 {
        return ties.first().copied();
    }
    ties.into_iter()
        .map(|s| (rolls_with(s), s))
        .max_by(|a, b| a.0.cmp(&b.0).then(a.1.state.p.total_cmp(&b.1.state.p)))
        .map(|(_, s)| s)
}

/// p = r = beta = 0 (to rounding): a symmetric (longitudinal) trim.
fn is_symmetric_trim(x: &crate::model::State5) -> bool {
    x.p.abs() < 1e-9 && x.r.abs() < 1e-9 && x.beta.abs() < 1e-9
}

pub(crate) fn swept_name(s: Swept) -> &'static str {
    match s {
        Swept::Aileron => "da",
        Swept::Elevator => "de",
        Swept::Rudder => "dr",
    }
}

/// Mark every seed that lies on `path`. A seed at a control value near some
/// segment of the path, and close to that segment's chord, is on the path
/// when the continuation corrector from its projection on the chord (on the
/// hyperplane through the seed normal to the chord) lands on it. The
/// corrector is well conditioned at folds, where the two PSS of a control
/// value near the turning point are close together and Newton at fixed
/// control cannot tell them apart.
#[inline(never)]
fn mark_covered(
    pb: &Problem,
    path: &Path,
    lam: &[f64],
    sets: &[Vec<pss::Pss>],
    covered: &mut [Vec<bool>],
) {
    for w in path.points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (za, zb) = (scale(&a), scale(&b));
        let c = zb - za;
        let len = c.norm();
        if len.is_nan() || len == 0.0 {
            continue;
        }
        let t = c / len;
        // a fold's tip can lie between two points, beyond both ends' control
        // values: look one chord length (scaled units: ~1 deg) further
        let pad = len * SCALE[5];
        let (l0, l1) = (a[5].min(b[5]) - pad, a[5].max(b[5]) + pad);
        for (k, &l) in lam.iter().enumerate() {
            if l < l0 || l > l1 {
                continue;
            }
            for (j, p) in sets[k].iter().enumerate() {
                if covered[k][j] {
                    continue;
                }
                let zs = scale(&Problem::pack(&p.state, l));
                let u = (zs - za).dot(&t);
                let zp = za + t * u;
                if u < -0.25 * len || u > 1.25 * len || (zs - zp).norm() > 0.5 * len + 1e-9 {
                    continue;
                }
                if let Some((y, _)) = pb.correct(&zp, &t) {
                    if (scale(&y) - zs).norm() < 1e-5 {
                        covered[k][j] = true;
                    }
                }
            }
        }
    }
}
