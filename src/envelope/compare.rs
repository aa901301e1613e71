//! Two aircraft (or one aircraft and a modified copy) swept with the same
//! options, and the change of every critical input: jumps (where the basic
//! solution folds), folds of any curve, stability changes.

use crate::branch::{sweep, StabilityChangeKind, SweepOptions, SweepResult};
use crate::model::{Controls, Model, ModelOptions};
use crate::pss::Stability;
use crate::report::ControlsReport;
use crate::Result;
use serde::{Deserialize, Serialize};

/// Options of [`compare`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct CompareOptions {
    pub sweep: SweepOptions,
}

/// One critical input in A and in B (None: it exists in one only).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalChange {
    /// What it is, e.g. "jump", "fold (disappear_above)", "hopf on the basic curve: stable -> oscillatory".
    pub what: String,
    pub a_deg: Option<f64>,
    pub b_deg: Option<f64>,
    /// b_deg - a_deg.
    pub change_deg: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// "da", "de" or "dr".
    pub swept_control: &'static str,
    pub fixed_controls: ControlsReport,
    pub jumps: Vec<CriticalChange>,
    pub folds: Vec<CriticalChange>,
    pub stability_changes: Vec<CriticalChange>,
    /// Curves in A and B.
    pub curves_a: usize,
    pub curves_b: usize,
    pub warnings: Vec<String>,
}

fn lower(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Divergent => "divergent",
        Stability::Oscillatory => "oscillatory",
    }
}

/// Greedy nearest pairing of (key, value) lists with equal keys.
fn pair_up(a: Vec<(String, f64)>, b: Vec<(String, f64)>) -> Vec<CriticalChange> {
    let mut used = vec![false; b.len()];
    let mut out = Vec::new();
    for (ka, va) in &a {
        let best = b
            .iter()
            .enumerate()
            .filter(|(i, (kb, _))| !used[*i] && kb == ka)
            .min_by(|x, y| (x.1 .1 - va).abs().total_cmp(&(y.1 .1 - va).abs()))
            .map(|(i, _)| i);
        match best {
            Some(i) => {
                used[i] = true;
                out.push(CriticalChange {
                    what: ka.clone(),
                    a_deg: Some(*va),
                    b_deg: Some(b[i].1),
                    change_deg: Some(b[i].1 - va),
                });
            }
            None => out.push(CriticalChange {
                what: ka.clone(),
                a_deg: Some(*va),
                b_deg: None,
                change_deg: None,
            }),
        }
    }
    for (i, (kb, vb)) in b.iter().enumerate() {
        if !used[i] {
            out.push(CriticalChange {
                what: kb.clone(),
                a_deg: None,
                b_deg: Some(*vb),
                change_deg: None,
            });
        }
    }
    crate::sort::sort_by(&mut out, |x, y| {
        x.what.cmp(&y.what).then(
            x.a_deg
                .or(x.b_deg)
                .unwrap_or(0.0)
                .total_cmp(&y.a_deg.or(y.b_deg).unwrap_or(0.0)),
        )
    });
    out
}

fn items(r: &SweepResult) -> [Vec<(String, f64)>; 3] {
    let jumps = r
        .critical
        .jumps
        .iter()
        .map(|j| ("jump".to_string(), j.control_deg))
        .collect();
    let folds = r
        .critical
        .folds
        .iter()
        .map(|f| {
            let kind = match f.kind {
                crate::branch::FoldKind::DisappearAbove => "disappear_above",
                crate::branch::FoldKind::AppearAbove => "appear_above",
            };
            let basic = if f.curves.0 == 1 || f.curves.1 == 1 {
                ", basic curve"
            } else {
                ""
            };
            (format!("fold ({kind}{basic})"), f.control_deg)
        })
        .collect();
    let changes = r
        .critical
        .stability_changes
        .iter()
        .map(|c| {
            let kind = match c.kind {
                StabilityChangeKind::Hopf => "hopf",
                StabilityChangeKind::RealEigenvalue => "real eigenvalue",
            };
            let on = if c.curve == 1 {
                "on the basic curve"
            } else {
                "on another curve"
            };
            (
                format!("{kind} {on}: {} -> {}", lower(c.from), lower(c.to)),
                c.control_deg,
            )
        })
        .collect();
    [jumps, folds, changes]
}

/// Sweep `a` and `b` with the same options and pair their critical inputs.
pub fn compare(
    a: &Model,
    b: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    opts: &CompareOptions,
) -> Result<Comparison> {
    let ra = sweep(a, mopts, base, &opts.sweep)?;
    let rb = sweep(b, mopts, base, &opts.sweep)?;
    Ok(compare_sweeps(&ra, &rb, base, &opts.sweep))
}

/// Pair the critical inputs of two sweeps made with the same options `so`
/// at the fixed controls `base` (for a caller that also draws the sweeps).
pub fn compare_sweeps(
    ra: &SweepResult,
    rb: &SweepResult,
    base: &Controls,
    so: &SweepOptions,
) -> Comparison {
    let [ja, fa, sa] = items(ra);
    let [jb, fb, sb] = items(rb);
    let mut warnings: Vec<String> = ra.warnings.iter().map(|w| format!("A: {w}")).collect();
    warnings.extend(rb.warnings.iter().map(|w| format!("B: {w}")));
    Comparison {
        swept_control: crate::branch::swept_name(so.swept),
        fixed_controls: base.into(),
        jumps: pair_up(ja, jb),
        folds: pair_up(fa, fb),
        stability_changes: pair_up(sa, sb),
        curves_a: ra.branches.len(),
        curves_b: rb.branches.len(),
        warnings,
    }
}
