//! Beyond the paper: maps over two controls, sensitivities of the critical
//! input, and comparisons of two aircraft.
//!
//! - [`envelope`]: for a grid of two controls (c1, c2), the number of PSS,
//!   the number of stable PSS and whether the basic solution exists; the
//!   boundary curves: folds of the basic solution (where it disappears, i.e.
//!   the critical control input as a function of the other control) and Hopf
//!   points on it (onset of oscillatory instability), each continued in the
//!   two controls. c1 is the control along which the basic solution is
//!   followed (aileron for da-de and da-dr, elevator for de-dr), c2 the other.
//! - [`sensitivity`]: d(c1*)/d(ln theta) at the fold of the basic solution for
//!   every coefficient curve and inertia ratio (implicit differentiation,
//!   checked by finite differences).
//! - [`compare`]: two sweeps and the change of every critical input.
//!
//! Method and options: `docs/envelope.md`.

mod compare;
mod rows;
mod sensitivity;
pub mod system;
mod trace;

pub use compare::{compare, compare_sweeps, CompareOptions, Comparison, CriticalChange};
pub use rows::BasicEnd;
pub use sensitivity::{
    parameter_names, scale_parameter, sensitivity, Sensitivity, SensitivityEntry,
    SensitivityOptions,
};
pub use trace::CurveEnd;

use crate::branch::{FoldKind, Swept};
use crate::model::{Controls, Model, ModelOptions, DEG};
use crate::pss::{self, PssOptions, Stability};
use crate::report::ControlsReport;
use crate::{range, Error, Result};
use serde::{Deserialize, Serialize};
use system::{Hold, Mode, Solved, Sys, Vector7};

/// The two controls of a map: (c1, c2). The basic solution is followed along c1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ControlPair {
    /// c1 = aileron, c2 = elevator (rudder fixed).
    #[default]
    DaDe,
    /// c1 = aileron, c2 = rudder (elevator fixed).
    DaDr,
    /// c1 = elevator, c2 = rudder (aileron fixed).
    DeDr,
}

impl ControlPair {
    pub fn controls(self) -> (Swept, Swept) {
        match self {
            ControlPair::DaDe => (Swept::Aileron, Swept::Elevator),
            ControlPair::DaDr => (Swept::Aileron, Swept::Rudder),
            ControlPair::DeDr => (Swept::Elevator, Swept::Rudder),
        }
    }
    pub fn names(self) -> (&'static str, &'static str) {
        match self {
            ControlPair::DaDe => ("da", "de"),
            ControlPair::DaDr => ("da", "dr"),
            ControlPair::DeDr => ("de", "dr"),
        }
    }
}

/// A range of one control, degrees: from, from + step, ..., and `to_deg`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Range {
    pub from_deg: f64,
    pub to_deg: f64,
    pub step_deg: f64,
}

impl Range {
    pub fn new(from_deg: f64, to_deg: f64, step_deg: f64) -> Range {
        Range {
            from_deg,
            to_deg,
            step_deg,
        }
    }

    /// The grid values (radians) of the control `name` ("c1", "c2"), after
    /// the crate's range checks ([`crate::range::range_deg`], fields
    /// `{name}.from_deg` ...) and at most [`MAX_GRID_LINE`] values.
    pub fn values(&self, name: &str) -> Result<Vec<f64>> {
        let (a, b, h) = (self.from_deg, self.to_deg, self.step_deg);
        let steps = range::range_deg(&format!("{name}."), a, b, h)?;
        let n = steps.floor() + 1.0;
        range::at_most("grid values of one control", n, MAX_GRID_LINE)?;
        let n = n as usize;
        let mut v: Vec<f64> = (0..n).map(|k| (a + h * k as f64).min(b) * DEG).collect();
        if v.last().map(|l| (l / DEG - b).abs() > 1e-9).unwrap_or(true) {
            v.push(b * DEG);
        }
        Ok(v)
    }
}

/// Most values of one control in a map.
pub const MAX_GRID_LINE: usize = 2_000;
/// Most cells of a map whose PSS sets are computed (`grid_counts`).
pub const MAX_GRID_CELLS: usize = 40_000;
/// Most cells of a map without PSS sets (existence of the basic solution only).
pub const MAX_GRID_CELLS_NO_COUNTS: usize = 250_000;
/// Most boundary curves traced per kind.
pub const MAX_CURVES: usize = 64;

/// Options of [`envelope`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeOptions {
    pub pair: ControlPair,
    /// Range of c1 (the control the basic solution is followed along).
    pub c1: Range,
    /// Range of c2.
    pub c2: Range,
    pub pss: PssOptions,
    /// Compute the complete PSS set in every cell (count, stable count).
    /// Default true. Without it the grid reports only `basic_exists`.
    pub grid_counts: bool,
    /// Continue the folds of the basic solution in two controls. Default true.
    pub fold_curves: bool,
    /// Continue the Hopf points of the basic solution in two controls. Default true.
    pub hopf_curves: bool,
    /// Step budget per traced curve (each direction) and per basic-solution path.
    pub max_steps: usize,
}

impl EnvelopeOptions {
    pub fn new(pair: ControlPair, c1: Range, c2: Range, pss: PssOptions) -> Self {
        EnvelopeOptions {
            pair,
            c1,
            c2,
            pss,
            grid_counts: true,
            fold_curves: true,
            hopf_curves: true,
            max_steps: 5_000,
        }
    }
}

/// One cell of the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridCell {
    pub c1_deg: f64,
    pub c2_deg: f64,
    /// Number of PSS (None without `grid_counts`).
    pub count: Option<usize>,
    pub stable_count: Option<usize>,
    /// The basic solution, followed from its zero-c1 trim at this c2, reaches c1 without a fold.
    pub basic_exists: bool,
}

/// A Hopf point on the basic solution at one grid value of c2.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HopfPoint {
    pub c1_deg: f64,
    pub frequency_radps: f64,
    /// The pair becomes unstable as c1 increases (else as it decreases).
    pub destabilising_with_increasing_c1: bool,
    /// Solved on the Hopf system (else located by bisection only).
    pub exact: bool,
}

/// The basic solution at one grid value of c2.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BasicRow {
    pub c2_deg: f64,
    /// Where it ends below and above c1 = 0 (None: no PSS at c1 = 0).
    pub lower_c1_deg: Option<f64>,
    pub lower_end: Option<BasicEnd>,
    pub upper_c1_deg: Option<f64>,
    pub upper_end: Option<BasicEnd>,
    /// At a fold: was it at a table breakpoint (a kink of linear tables)?
    pub lower_fold_at_breakpoint: bool,
    pub upper_fold_at_breakpoint: bool,
    pub hopf: Vec<HopfPoint>,
}

/// A point of a boundary curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvePoint {
    pub c1_deg: f64,
    pub c2_deg: f64,
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    /// A fold at a table breakpoint (alpha on the breakpoint, the curve turns at the kink).
    pub at_breakpoint: bool,
    /// Solved with c2 held at a grid value exactly.
    pub at_grid: bool,
    /// For Hopf curves: the frequency of the critical pair.
    pub frequency_radps: Option<f64>,
    /// For fold curves: `disappear_above` (solutions exist for c1 below the
    /// fold: a maximum of c1 along the solution curve at fixed c2) or `appear_above`.
    pub fold_kind: Option<FoldKind>,
    /// At grid points of fold curves: is this the fold where the basic solution ends
    /// (the row's fold, to 1e-6 deg)?
    pub basic: Option<bool>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryCurve {
    pub points: Vec<CurvePoint>,
    /// Why the first and the last point end the curve.
    pub first_end: CurveEnd,
    pub last_end: CurveEnd,
}

/// The result of [`envelope`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Envelope {
    /// Names of c1 and c2 ("da", "de", "dr").
    pub c1: &'static str,
    pub c2: &'static str,
    /// The controls held fixed (c1 and c2 fields are ignored).
    pub fixed_controls: ControlsReport,
    pub grid: Vec<GridCell>,
    pub rows: Vec<BasicRow>,
    /// Folds of the basic solution continued in (c1, c2).
    pub fold_curves: Vec<BoundaryCurve>,
    /// Hopf points of the basic solution continued in (c1, c2).
    pub hopf_curves: Vec<BoundaryCurve>,
    pub warnings: Vec<String>,
}

pub(crate) fn make_sys<'a>(
    model: &'a Model,
    mopts: &'a ModelOptions,
    base: &Controls,
    c1: Swept,
    c2: Swept,
    po: &PssOptions,
) -> Sys<'a> {
    Sys {
        model,
        opts: mopts,
        base: *base,
        c1,
        c2,
        stab: po.stability,
        breakpoints: model.breakpoints(),
    }
}

fn curve_point(sys: &Sys, y: &Vector7, mode: Mode, at_grid: bool) -> CurvePoint {
    let fold_kind = match mode {
        Mode::Hopf => None,
        _ => sys
            .fold_is_c1_max(&Solved {
                y: *y,
                mode,
                iterations: 0,
            })
            .map(|m| {
                if m {
                    FoldKind::DisappearAbove
                } else {
                    FoldKind::AppearAbove
                }
            }),
    };
    CurvePoint {
        fold_kind,
        basic: None,
        c1_deg: y[5] / DEG,
        c2_deg: y[6] / DEG,
        p_radps: y[4],
        q_radps: y[1],
        r_radps: y[0],
        alpha_deg: y[2] / DEG,
        beta_deg: y[3] / DEG,
        at_breakpoint: matches!(mode, Mode::CornerFold(_)),
        at_grid,
        frequency_radps: (mode == Mode::Hopf)
            .then(|| sys.critical_pair(y).map(|p| p.1))
            .flatten(),
    }
}

/// Distance (degrees, in the control plane) from (c1, c2) to a polyline.
fn distance_to_curve(c: &BoundaryCurve, c1: f64, c2: f64) -> f64 {
    let mut best = f64::INFINITY;
    for w in c.points.windows(2) {
        let (ax, ay) = (w[0].c1_deg, w[0].c2_deg);
        let (bx, by) = (w[1].c1_deg, w[1].c2_deg);
        let (dx, dy) = (bx - ax, by - ay);
        let l2 = dx * dx + dy * dy;
        let s = if l2 > 0.0 {
            (((c1 - ax) * dx + (c2 - ay) * dy) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (px, py) = (ax + s * dx - c1, ay + s * dy - c2);
        best = best.min((px * px + py * py).sqrt());
    }
    if let [p] = c.points.as_slice() {
        best = ((p.c1_deg - c1).powi(2) + (p.c2_deg - c2).powi(2)).sqrt();
    }
    best
}

/// Trace one boundary curve both ways from `seed`.
fn trace_both(
    sys: &Sys,
    solve: &dyn Fn(&Vector7, &Hold) -> Option<Solved>,
    seed: &Solved,
    lim: &trace::Limits,
) -> BoundaryCurve {
    let fwd = trace::trace(sys, solve, seed, 1.0, lim);
    let bwd = trace::trace(sys, solve, seed, -1.0, lim);
    let mut pts: Vec<CurvePoint> = bwd
        .points
        .iter()
        .skip(1)
        .rev()
        .map(|p| curve_point(sys, &p.y, p.mode, p.at_grid))
        .collect();
    pts.push(curve_point(
        sys,
        &seed.y,
        seed.mode,
        lim.c2_grid.contains(&seed.y[6]),
    ));
    pts.extend(
        fwd.points
            .iter()
            .skip(1)
            .map(|p| curve_point(sys, &p.y, p.mode, p.at_grid)),
    );
    BoundaryCurve {
        points: pts,
        first_end: bwd.end,
        last_end: fwd.end,
    }
}

/// Maps over two controls: see the module documentation. `base` holds the
/// fixed control (its c1 and c2 fields are ignored).
pub fn envelope(
    model: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    opts: &EnvelopeOptions,
) -> Result<Envelope> {
    opts.pss.validate()?;
    let (n1, n2) = opts.pair.names();
    let c1v = opts.c1.values("c1")?;
    let c2v = opts.c2.values("c2")?;
    let cells = c1v.len() * c2v.len();
    let limit = if opts.grid_counts {
        MAX_GRID_CELLS
    } else {
        MAX_GRID_CELLS_NO_COUNTS
    };
    range::at_most("map cells", cells as f64, limit)?;
    range::count("max_steps", opts.max_steps, 1, 1_000_000)?;
    let (s1, s2) = opts.pair.controls();
    let sys = make_sys(model, mopts, base, s1, s2, &opts.pss);
    let c1_range = (opts.c1.from_deg * DEG, opts.c1.to_deg * DEG);
    let c2_range = (opts.c2.from_deg * DEG, opts.c2.to_deg * DEG);
    let step_min = opts.c1.step_deg.min(opts.c2.step_deg);
    let h_max = step_min.clamp(0.05, 1.0) * 2.0;
    let mut warnings = Vec::new();

    // the basic solution along c1 at every grid c2
    let mut rows = Vec::with_capacity(c2v.len());
    for &c2 in &c2v {
        rows.push(rows::basic_row(
            &sys,
            c2,
            c1_range,
            &opts.pss,
            h_max,
            opts.max_steps,
        )?);
    }
    let grid = grid_cells(&sys, opts, &rows, &c1v)?;

    let lim = trace::Limits {
        c1: c1_range,
        c2: c2_range,
        alpha: (
            opts.pss.alpha_range_deg.0 * DEG,
            opts.pss.alpha_range_deg.1 * DEG,
        ),
        p_max: opts.pss.p_max_radps,
        c2_grid: c2v.clone(),
        h_max,
        max_steps: opts.max_steps,
    };
    let mut fold_curves = Vec::new();
    if opts.fold_curves {
        fold_curves = fold_curves_of(&sys, &rows, &lim, (n1, n2), &mut warnings);
    }
    mark_basic_folds(&mut fold_curves, &rows);
    let mut hopf_curves = Vec::new();
    if opts.hopf_curves {
        hopf_curves = hopf_curves_of(&sys, &rows, &lim, &mut warnings);
    }
    let rows: Vec<BasicRow> = rows.iter().map(basic_row_report).collect();
    for r in &rows {
        if r.lower_end.is_none() {
            warnings.push(format!(
                "no PSS at {n1} = 0, {n2} = {} deg: no basic solution",
                r.c2_deg
            ));
        }
    }
    Ok(Envelope {
        c1: n1,
        c2: n2,
        fixed_controls: base.into(),
        grid,
        rows,
        fold_curves,
        hopf_curves,
        warnings,
    })
}

/// The grid cells, row by row (c2) and c1 within a row: whether the basic solution
/// reaches the cell and, with `grid_counts`, the complete PSS set's size there.
fn grid_cells(
    sys: &Sys,
    opts: &EnvelopeOptions,
    rows: &[rows::Row],
    c1v: &[f64],
) -> Result<Vec<GridCell>> {
    let mut grid = Vec::with_capacity(rows.len() * c1v.len());
    for row in rows {
        for &c1 in c1v {
            let (count, stable) = if opts.grid_counts {
                let mut u = sys.base;
                system::set_control(&mut u, sys.c1, c1);
                system::set_control(&mut u, sys.c2, row.c2);
                let set = pss::find_all(sys.model, sys.opts, &u, &opts.pss)?;
                let st = set
                    .states
                    .iter()
                    .filter(|p| p.stability == Stability::Stable)
                    .count();
                (Some(set.states.len()), Some(st))
            } else {
                (None, None)
            };
            grid.push(GridCell {
                c1_deg: c1 / DEG,
                c2_deg: row.c2 / DEG,
                count,
                stable_count: stable,
                basic_exists: row.basic_exists(c1),
            });
        }
    }
    Ok(grid)
}

/// A seed of a boundary curve at `y`: its (c1, c2), deg; None when it lies outside the
/// rows' c1 range or on a curve already traced.
fn new_seed(curves: &[BoundaryCurve], lim: &trace::Limits, y: &Vector7) -> Option<(f64, f64)> {
    if !(y[5] >= lim.c1.0 - 1e-12 && y[5] <= lim.c1.1 + 1e-12) {
        return None;
    }
    let (c1, c2) = (y[5] / DEG, y[6] / DEG);
    let traced = curves.iter().any(|c| distance_to_curve(c, c1, c2) < 1e-4);
    (!traced).then_some((c1, c2))
}

/// Room for one more curve of a kind (`what`: "fold", "Hopf"): false, with a warning,
/// when there are [`MAX_CURVES`].
fn room_for(curves: &[BoundaryCurve], what: &str, warnings: &mut Vec<String>) -> bool {
    if curves.len() >= MAX_CURVES {
        warnings.push(format!(
            "more than {MAX_CURVES} {what} curves: the rest not traced"
        ));
        return false;
    }
    true
}

/// The fold curves in two controls, each seeded by a fold where a row's basic solution
/// ends (not one already on a traced curve), at most [`MAX_CURVES`]. `names`: the
/// controls' names for the warnings.
fn fold_curves_of(
    sys: &Sys,
    rows: &[rows::Row],
    lim: &trace::Limits,
    (n1, n2): (&str, &str),
    warnings: &mut Vec<String>,
) -> Vec<BoundaryCurve> {
    let mut fold_curves: Vec<BoundaryCurve> = Vec::new();
    let fold_solve = |g: &Vector7, k: &Hold| sys.solve_fold(g, k, 1.5 * DEG);
    for row in rows {
        for end in [&row.lower, &row.upper].into_iter().flatten() {
            let Some(seed) = &end.fold else { continue };
            let Some((c1, c2)) = new_seed(&fold_curves, lim, &seed.y) else {
                continue;
            };
            if !room_for(&fold_curves, "fold", warnings) {
                break;
            }
            let c = trace_both(sys, &fold_solve, seed, lim);
            for e in [c.first_end, c.last_end] {
                if e == CurveEnd::MaxSteps {
                    warnings.push(format!(
                        "a fold curve through {n1} = {c1:.4}, {n2} = {c2:.4} deg ran out of steps"
                    ));
                }
            }
            fold_curves.push(c);
        }
    }
    fold_curves
}

/// Marks the fold curves' points on grid rows: whether the row's basic solution ends
/// (at a fold) there.
fn mark_basic_folds(fold_curves: &mut [BoundaryCurve], rows: &[rows::Row]) {
    for c in fold_curves.iter_mut() {
        for p in c.points.iter_mut().filter(|p| p.at_grid) {
            let Some(row) = rows.iter().find(|r| (r.c2 / DEG - p.c2_deg).abs() < 1e-9) else {
                continue;
            };
            let hit = [&row.lower, &row.upper]
                .into_iter()
                .flatten()
                .any(|e| e.kind == BasicEnd::Fold && (e.c1 / DEG - p.c1_deg).abs() < 1e-6);
            p.basic = Some(hit);
        }
    }
}

/// The Hopf curves in two controls, each seeded by an exact Hopf point of a row's
/// basic solution (not one already on a traced curve), at most [`MAX_CURVES`].
fn hopf_curves_of(
    sys: &Sys,
    rows: &[rows::Row],
    lim: &trace::Limits,
    warnings: &mut Vec<String>,
) -> Vec<BoundaryCurve> {
    let mut hopf_curves: Vec<BoundaryCurve> = Vec::new();
    let hopf_solve = |g: &Vector7, k: &Hold| sys.solve_hopf(g, k);
    'rows: for row in rows {
        for h in row.hopf.iter().filter(|h| h.exact) {
            if new_seed(&hopf_curves, lim, &h.y).is_none() {
                continue;
            }
            if !room_for(&hopf_curves, "Hopf", warnings) {
                break 'rows;
            }
            let seed = Solved {
                y: h.y,
                mode: Mode::Hopf,
                iterations: 0,
            };
            hopf_curves.push(trace_both(sys, &hopf_solve, &seed, lim));
        }
    }
    hopf_curves
}

/// The result's view of one row: where its basic solution ends and its Hopf points (deg).
fn basic_row_report(r: &rows::Row) -> BasicRow {
    let corner = |e: &Option<rows::RowEnd>| {
        e.as_ref()
            .and_then(|e| e.fold.as_ref())
            .map(|f| matches!(f.mode, Mode::CornerFold(_)))
            .unwrap_or(false)
    };
    BasicRow {
        c2_deg: r.c2 / DEG,
        lower_c1_deg: r.lower.as_ref().map(|e| e.c1 / DEG),
        lower_end: r.lower.as_ref().map(|e| e.kind),
        upper_c1_deg: r.upper.as_ref().map(|e| e.c1 / DEG),
        upper_end: r.upper.as_ref().map(|e| e.kind),
        lower_fold_at_breakpoint: corner(&r.lower),
        upper_fold_at_breakpoint: corner(&r.upper),
        hopf: r
            .hopf
            .iter()
            .map(|h| HopfPoint {
                c1_deg: h.y[5] / DEG,
                frequency_radps: h.frequency_radps,
                destabilising_with_increasing_c1: h.destabilising_up,
                exact: h.exact,
            })
            .collect(),
    }
}

/// The envelope as JSON with the generic names replaced by the controls'
/// (`c1_deg` -> `da_deg`, `c2_deg` -> `de_deg`, ...).
pub fn envelope_json(e: &Envelope) -> Result<serde_json::Value> {
    let v = serde_json::to_value(e)
        .map_err(|err| Error::option("output", format!("cannot serialise: {err}")))?;
    let names = [
        ("c1_deg", format!("{}_deg", e.c1)),
        ("c2_deg", format!("{}_deg", e.c2)),
        ("lower_c1_deg", format!("lower_{}_deg", e.c1)),
        ("upper_c1_deg", format!("upper_{}_deg", e.c1)),
        (
            "destabilising_with_increasing_c1",
            format!("destabilising_with_increasing_{}", e.c1),
        ),
    ];
    Ok(rename_keys(v, &names, 0))
}

fn rename_keys(v: serde_json::Value, names: &[(&str, String)], depth: usize) -> serde_json::Value {
    use serde_json::Value;
    if depth > 16 {
        return v;
    }
    match v {
        Value::Object(m) => Value::Object(
            m.into_iter()
                .map(|(k, x)| {
                    let k = names
                        .iter()
                        .find(|(a, _)| *a == k)
                        .map(|(_, b)| b.clone())
                        .unwrap_or(k);
                    (k, rename_keys(x, names, depth + 1))
                })
                .collect(),
        ),
        Value::Array(a) => Value::Array(
            a.into_iter()
                .map(|x| rename_keys(x, names, depth + 1))
                .collect(),
        ),
        x => x,
    }
}
