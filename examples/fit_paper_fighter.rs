//! Refit the lateral tables of the reconstructed paper fighter with the project's own solver.
//!
//! ```text
//! cargo run --release --example fit_paper_fighter -- [options]
//!   --in PATH        start table (default data/paper_fighter/coefficients.csv)
//!   --out PATH       write the fitted table here (default: do not write)
//!   --measure        only measure --in (no smoothing, no fitting) and print the targets table
//!   --seconds S      time box of the search (default 180)
//!   --fit LIST       comma-separated curves to tune (default Clb,Clr,Cnb,Clda,Cnda,Cnp,Clp,Cnr)
//!   --rough W        weight of the roughness penalty (default 6)
//!   --step D         aileron step of the sweeps during the search (default 0.5)
//!   --raw-start      start from the input's values at the control points as they are
//!                    (for restarting from a fitted table; CYb is still made monotone)
//!   --seed-counts    count PSS in find_all's sets, not on the traced curves (the objective
//!                    that produced version 2 of the data; see data/paper_fighter/README.md)
//!   --json-out PATH  also write the aircraft JSON (the preset with the fitted table), for the CLI
//! ```
//!
//! Version 2 of the data (data/paper_fighter/coefficients.csv) is reproduced exactly by
//! (each run ends by convergence, well inside its time box):
//! ```text
//! cargo run --release --example fit_paper_fighter -- --seed-counts --raw-start \
//!     --in data/paper_fighter/coefficients_v2_stage2.csv --seconds 300 --out /tmp/stage3.csv
//! cargo run --release --example fit_paper_fighter -- --seed-counts --raw-start \
//!     --in /tmp/stage3.csv --seconds 300 --out data/paper_fighter/coefficients.csv
//! python3 data/paper_fighter/make_preset.py
//! ```
//!
//! Method (deterministic, std only):
//! 1. Every lateral curve (CYb, Clb, Clp, Clr, Clda, Cnb, Cnp, Cnr, Cnda) is replaced by a
//!    monotone cubic (PCHIP, Fritsch-Carlson) through seven control points at alpha = -20, -10,
//!    0, ..., 40 deg, sampled back onto the 5-deg grid of the table. The starting control values
//!    are the input table's values there, except where the input itself has a bump at a control
//!    point (see `start_controls`). This alone removes the bumps the data README lists.
//! 2. Coordinate search over the control values of the curves in `--fit` (step halving per
//!    parameter, fixed order, no randomness), minimising an objective built from the paper's
//!    statements (see `objective`) plus a roughness penalty (squared second differences of the
//!    5-deg table, scaled per curve) and plausibility bounds (signs of the F-4-like curves).
//! 3. Longitudinal columns (CZ, Cm, ...) are never touched, so the three p = 0 trims stay exact
//!    (at p = 0 the lateral equations are satisfied by beta = r = 0 whatever the lateral tables).
//!
//! The objective uses `jumpcalc::branch::sweep` (aileron 0..30 step 1 during the search, 0.5 for
//! the final measurement) at the three elevators of the paper: -2.8 (1 g), +4 (-0.65 g) and
//! -10.8 deg (2.1 g).

use jumpcalc::branch::{sweep, FoldKind, SweepOptions, SweepResult};
use jumpcalc::model::{Controls, ModelOptions, DEG};
use jumpcalc::pss::{PssOptions, Stability};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// `--seed-counts`: count PSS in find_all's seed sets (the objective that produced version 2 of
/// the data) instead of on the traced curves (the default, not fooled by find_all's misses).
static SEED_COUNTS: AtomicBool = AtomicBool::new(false);

const ALPHA: [f64; 13] = [
    -20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0,
];
/// Control points (indices into ALPHA): every 10 deg.
const CTRL: [usize; 7] = [0, 2, 4, 6, 8, 10, 12];
/// Lateral curves that are re-shaped, with a typical size (for the roughness scale) and the
/// allowed sign (-1: must stay <= 0, +1: >= 0, 0: free).
/// The last number is how many interior extrema (local max or min of the 5-deg table) a plausible
/// F-4-like curve may have; every further one is penalised by its size.
const LATERAL: [(&str, f64, i32, usize); 9] = [
    ("CYb", 0.5, -1, 1),
    ("Clb", 0.1, -1, 1),
    ("Clp", 0.2, -1, 1),
    ("Clr", 0.2, 1, 1),
    ("Clda", 0.03, 1, 1),
    ("Cnb", 0.1, 0, 1),
    ("Cnp", 0.04, 0, 1),
    ("Cnr", 0.3, -1, 1),
    ("Cnda", 0.015, 0, 1),
];

// ---------------------------------------------------------------- table I/O

struct Table {
    header: Vec<String>,
    cols: Vec<Vec<f64>>,
}

impl Table {
    fn read(path: &str) -> Table {
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header: Vec<String> = lines
            .next()
            .expect("empty CSV")
            .split(',')
            .map(|s| s.trim().to_string())
            .collect();
        let mut cols = vec![Vec::new(); header.len()];
        for l in lines {
            for (k, c) in l.split(',').enumerate() {
                cols[k].push(c.trim().parse::<f64>().expect("number"));
            }
        }
        assert_eq!(cols[0], ALPHA.to_vec(), "alpha grid must be -20..40 step 5");
        Table { header, cols }
    }
    fn col(&self, name: &str) -> &Vec<f64> {
        let k = self.header.iter().position(|h| h == name).expect(name);
        &self.cols[k]
    }
    fn col_mut(&mut self, name: &str) -> &mut Vec<f64> {
        let k = self.header.iter().position(|h| h == name).expect(name);
        &mut self.cols[k]
    }
    fn to_csv(&self) -> String {
        let mut s = self.header.join(",");
        s.push('\n');
        for i in 0..ALPHA.len() {
            let row: Vec<String> = self.cols.iter().map(|c| fmt6(c[i])).collect();
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    }
    /// The preset JSON with this table's coefficients, parsed by the project's loader.
    fn aircraft(&self, preset: &serde_json::Value) -> jumpcalc::Aircraft {
        let mut v = preset.clone();
        let coefs = v["model"]["coefficients"]
            .as_object_mut()
            .expect("coefficients");
        for (k, h) in self.header.iter().enumerate().skip(1) {
            let vals: Vec<serde_json::Value> = self.cols[k]
                .iter()
                .map(|x| serde_json::json!(round6(*x)))
                .collect();
            coefs.insert(h.clone(), serde_json::Value::Array(vals));
        }
        jumpcalc::parse_aircraft(&v.to_string()).expect("fitted table must load")
    }
}

/// Six significant digits, as the shipped CSV.
fn round6(x: f64) -> f64 {
    format!("{x:.5e}").parse().unwrap_or(x)
}

fn fmt6(x: f64) -> String {
    let r = round6(x);
    if r == 0.0 {
        "0".into()
    } else {
        format!("{r}")
    }
}

// ---------------------------------------------------------------- shapes

/// Fritsch-Carlson PCHIP through (xs, ys), evaluated at x (inside xs).
fn pchip(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    let h: Vec<f64> = (0..n - 1).map(|i| xs[i + 1] - xs[i]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (ys[i + 1] - ys[i]) / h[i]).collect();
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        if d[i - 1] * d[i] > 0.0 {
            let (w1, w2) = (2.0 * h[i] + h[i - 1], h[i] + 2.0 * h[i - 1]);
            m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    m[0] = end(h[0], h[1], d[0], d[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
    let i = (0..n - 1).find(|&i| x <= xs[i + 1]).unwrap_or(n - 2);
    let t = (x - xs[i]) / h[i];
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * ys[i]
        + (t3 - 2.0 * t2 + t) * h[i] * m[i]
        + (-2.0 * t3 + 3.0 * t2) * ys[i + 1]
        + (t3 - t2) * h[i] * m[i + 1]
}

fn shape(ctrl: &[f64]) -> Vec<f64> {
    let xs: Vec<f64> = CTRL.iter().map(|&i| ALPHA[i]).collect();
    ALPHA.iter().map(|&a| pchip(&xs, ctrl, a)).collect()
}

/// Starting control values: the input table at the control alphas, except where the input
/// has a bump at a control point itself (the data README's "wart" list).
fn start_controls(t: &Table, name: &str, smooth_start: bool) -> Vec<f64> {
    let c = t.col(name);
    let mut v: Vec<f64> = CTRL.iter().map(|&i| c[i]).collect();
    if name == "CYb" {
        // the input's CYb wiggles by +-0.02 (-10 and 20..30 deg): a monotone F-4-like curve
        // of the same size (kept even when starting from an already fitted table)
        let smooth = [-0.76, -0.75, -0.745, -0.73, -0.66, -0.58, -0.5];
        if v.windows(3)
            .filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0)
            .count()
            > 0
        {
            v = smooth.to_vec();
        }
    }
    if smooth_start {
        match name {
            // Clb -0.067 at 20 between -0.100 (10) and -0.118 (30): dihedral effect kept
            // growing to 20, easing off at high alpha (F-4-like)
            "Clb" => v[4] = -0.105,
            // Clda 0.007 at -20 (and 0.032 at -10 above 0.024-0.025 at -5..0): a smooth
            // loss of effectiveness at negative alpha
            "Clda" => {
                v[0] = 0.018;
                v[1] = 0.022;
            }
            _ => {}
        }
    }
    v
}

/// Size (in curve scales) of the smallest extra wiggles: interior extrema beyond `allowed`,
/// each measured by the smaller of its two adjacent steps.
fn wiggles(vals: &[f64], scale: f64, allowed: usize) -> f64 {
    let mut sizes: Vec<f64> = vals
        .windows(3)
        .filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0)
        .map(|w| (w[1] - w[0]).abs().min((w[2] - w[1]).abs()) / scale)
        .collect();
    sizes.sort_by(|a, b| a.total_cmp(b));
    let extra = sizes.len().saturating_sub(allowed);
    sizes[..extra].iter().sum()
}

fn roughness(vals: &[f64], scale: f64) -> f64 {
    vals.windows(3)
        .map(|w| ((w[0] - 2.0 * w[1] + w[2]) / scale).powi(2))
        .sum()
}

// ---------------------------------------------------------------- targets

#[derive(Debug, Clone, Default)]
struct Metrics {
    // 1 g
    g1_counts: Vec<(f64, usize, usize)>, // on the traced curves
    g1_seed_counts: Vec<(f64, usize, usize)>, // find_all's sets
    ng_seed_counts: Vec<(f64, usize, usize)>,
    pg_counts: Vec<(f64, usize, usize)>,
    g1_fold: Option<f64>,
    g1_other_stable_max: f64, // largest da range (deg) where a non-basic PSS is stable (0 = none)
    g1_basic_end: (f64, f64, f64), // p, alpha, beta at the last da
    // -0.65 g
    ng_counts: Vec<(f64, usize, usize)>,
    ng_fold: Option<f64>,
    ng_second_stable_from: Option<f64>, // smallest da below the fold with a stable non-basic PSS
    ng_dest: Option<(f64, f64)>,        // stable destination p, alpha
    ng_beyond_stable_ok: bool,          // a stable PSS with alpha > 0 at every 1-deg bin beyond
    // 2.1 g
    pg_fold: Option<f64>,
    pg_reversal_max_p: f64, // largest p on the basic curve for 0.5 < da < fold (want < 0)
    pg_slope: f64,          // dp/dda near 2 deg, rad/s per deg
    pg_stable_beyond: bool,
    objective_parts: Vec<(&'static str, f64)>,
}

fn run(ac: &jumpcalc::Aircraft, de: f64, to: f64, step: f64) -> Option<SweepResult> {
    let so = SweepOptions {
        from_deg: 0.0,
        to_deg: to,
        step_deg: step,
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    sweep(
        &ac.model,
        &ModelOptions::default(),
        &Controls::from_deg(de, 0.0, 0.0),
        &so,
    )
    .ok()
}

/// (da, number of PSS, number stable) at every seed aileron, counted on the traced curves
/// (`jumpcalc::cases::curve_counts`, the counting of tests/paper.rs and `jumpcalc cases`).
fn curve_counts(r: &SweepResult) -> Vec<(f64, usize, usize)> {
    jumpcalc::cases::curve_counts(r)
        .into_iter()
        .map(|c| (c.da_deg, c.count, c.stable_count))
        .collect()
}

fn basic_fold(r: &SweepResult) -> Option<f64> {
    r.critical.jumps.first().map(|j| j.control_deg)
}

/// (da, min max_real_part) per 1-deg bin over non-basic points with `keep(da, alpha_deg)`.
fn bins(r: &SweepResult, keep: &dyn Fn(f64, f64) -> bool) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for b in r.branches.iter().filter(|b| !b.basic) {
        for p in &b.points {
            if !keep(p.control_deg, p.state.alpha / DEG) {
                continue;
            }
            let k = p.control_deg.round();
            match out.iter_mut().find(|(d, _)| *d == k) {
                Some(e) => e.1 = e.1.min(p.max_real_part),
                None => out.push((k, p.max_real_part)),
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Target measurements and the objective (smaller is better).
fn evaluate(ac: &jumpcalc::Aircraft, step: f64) -> (f64, Metrics) {
    let mut m = Metrics::default();
    let mut parts: Vec<(&'static str, f64)> = Vec::new();
    let bad = 1e6;
    let (Some(r1), Some(rn), Some(rp)) = (
        run(ac, -2.8, 30.0, step),
        run(ac, 4.0, 30.0, step),
        run(ac, -10.8, 30.0, step),
    ) else {
        return (bad, m);
    };

    // ---- 1 g: five PSS everywhere, only the basic stable, no fold
    m.g1_counts = curve_counts(&r1);
    m.g1_seed_counts = r1
        .seeds
        .iter()
        .map(|s| (s.control_deg, s.count, s.stable_count))
        .collect();
    m.g1_fold = basic_fold(&r1);
    let seed_counts = SEED_COUNTS.load(Ordering::Relaxed);
    let obj_g1 = if seed_counts {
        &m.g1_seed_counts
    } else {
        &m.g1_counts
    };
    let miss = obj_g1.iter().filter(|s| s.1 != 5).count() as f64;
    // continuous part: the da extent of every non-basic curve that begins or ends inside the
    // range (at a fold, or where two curves meet at a table breakpoint)
    let extent: f64 = r1
        .branches
        .iter()
        .filter(|b| !b.basic)
        .map(|b| {
            let (lo, hi) = b.control_range_deg();
            let mut e = 0.0;
            if hi < 30.0 - 1e-6 {
                e += hi - lo;
            }
            if lo > 1e-6 {
                e += hi - lo;
            }
            e.min(30.0)
        })
        .sum::<f64>()
        / 2.0;
    // (with --seed-counts: the da extent of every pair born or dying at a fold inside the range)
    let extent = if seed_counts {
        r1.critical
            .folds
            .iter()
            .filter(|f| f.curves.0 != 1 && f.curves.1 != 1)
            .map(|f| match f.kind {
                FoldKind::DisappearAbove => f.control_deg,
                FoldKind::AppearAbove => 30.0 - f.control_deg,
            })
            .sum()
    } else {
        extent
    };
    parts.push(("1g count", 3.0 * miss + 1.0 * extent));
    let b1 = bins(&r1, &|_, _| true);
    let st1: f64 = b1.iter().map(|(_, x)| (0.02 - x).max(0.0)).sum();
    m.g1_other_stable_max = b1.iter().filter(|(_, x)| *x < 0.0).count() as f64;
    parts.push(("1g stable", 200.0 * st1));
    parts.push(("1g fold", if m.g1_fold.is_some() { 100.0 } else { 0.0 }));
    if let Some(l) = r1
        .branches
        .iter()
        .find(|b| b.basic)
        .and_then(|b| b.points.last())
    {
        m.g1_basic_end = (l.state.p, l.state.alpha / DEG, l.state.beta / DEG);
        // basic stable everywhere
        let uns = r1
            .branches
            .iter()
            .find(|b| b.basic)
            .map(|b| {
                b.points
                    .iter()
                    .map(|p| p.max_real_part.max(-0.01) + 0.01)
                    .sum::<f64>()
            })
            .unwrap_or(0.0);
        parts.push(("1g basic", 100.0 * uns));
    }

    // ---- -0.65 g: fold near 20, only the basic stable below it, one stable branch (alpha > 0)
    //      beyond; counts 5 below 15, 7 from 16 to the fold, 5 beyond
    m.ng_counts = curve_counts(&rn);
    m.ng_seed_counts = rn
        .seeds
        .iter()
        .map(|s| (s.control_deg, s.count, s.stable_count))
        .collect();
    m.ng_fold = basic_fold(&rn);
    let f = m.ng_fold.unwrap_or(30.0);
    parts.push((
        "-0.65g fold",
        if m.ng_fold.is_some() {
            3.0 * (f - 20.0).powi(2)
        } else {
            100.0
        },
    ));
    let obj_ng = if seed_counts {
        &m.ng_seed_counts
    } else {
        &m.ng_counts
    };
    let cmiss = obj_ng
        .iter()
        .filter(|s| {
            let want = if s.0 < 15.75 || s.0 > f { 5 } else { 7 };
            s.1 != want
        })
        .count() as f64;
    parts.push(("-0.65g count", 1.0 * cmiss));
    let below = bins(&rn, &|d, _| d < f - 0.5);
    m.ng_second_stable_from = below.iter().find(|(_, x)| *x < 0.0).map(|(d, _)| *d);
    let stn: f64 = below.iter().map(|(_, x)| (0.02 - x).max(0.0)).sum();
    parts.push(("-0.65g stable below", 50.0 * stn));
    let beyond = bins(&rn, &|d, a| d > f + 0.5 && a > 0.0);
    let nb = ((30.0 - f).floor()).max(0.0);
    let missing_bins = (nb - beyond.len() as f64).max(0.0);
    let stb: f64 = beyond.iter().map(|(_, x)| (x + 0.01).max(0.0)).sum();
    m.ng_beyond_stable_ok = missing_bins == 0.0 && beyond.iter().all(|(_, x)| *x < 0.0);
    parts.push(("-0.65g stable beyond", 200.0 * stb + 10.0 * missing_bins));
    m.ng_dest = rn.critical.jumps.first().and_then(|j| {
        j.destinations
            .iter()
            .find(|d| d.1.stability == Stability::Stable)
            .map(|d| (d.1.state.p, d.1.state.alpha / DEG))
    });
    if m.ng_fold.is_some() && m.ng_dest.is_none() {
        parts.push(("-0.65g no destination", 100.0));
    }

    // ---- 2.1 g: roll reversal, fold near 4, nothing stable beyond
    m.pg_fold = basic_fold(&rp);
    m.pg_counts = curve_counts(&rp);
    let fp = m.pg_fold.unwrap_or(12.0);
    parts.push((
        "2.1g fold",
        if m.pg_fold.is_some() {
            3.0 * (fp - 4.0).powi(2)
        } else {
            100.0
        },
    ));
    if let Some(b) = rp.branches.iter().find(|b| b.basic) {
        let pts: Vec<_> = b
            .points
            .iter()
            .filter(|p| p.control_deg > 0.5 && p.control_deg < fp)
            .collect();
        m.pg_reversal_max_p = pts
            .iter()
            .map(|p| p.state.p)
            .fold(f64::NEG_INFINITY, f64::max);
        let near2 = b.points.iter().min_by(|a, c| {
            (a.control_deg - 2.0)
                .abs()
                .total_cmp(&(c.control_deg - 2.0).abs())
        });
        if let Some(p) = near2 {
            m.pg_slope = p.state.p / p.control_deg.max(1e-9);
        }
    }
    parts.push((
        "2.1g reversal",
        200.0 * (m.pg_reversal_max_p + 0.02).max(0.0),
    ));
    let bp = bins(&rp, &|d, _| d > fp + 0.3);
    m.pg_stable_beyond = bp.iter().any(|(_, x)| *x < 0.0);
    parts.push((
        "2.1g stable beyond",
        200.0 * bp.iter().map(|(_, x)| (0.01 - x).max(0.0)).sum::<f64>(),
    ));

    let total = parts.iter().map(|p| p.1).sum();
    m.objective_parts = parts;
    (total, m)
}

fn count_ranges(c: &[(f64, usize, usize)]) -> String {
    // "5 (0..30)" style run-length summary of (count / stable count)
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let mut j = i;
        while j + 1 < c.len() && c[j + 1].1 == c[i].1 && c[j + 1].2 == c[i].2 {
            j += 1;
        }
        out.push(format!(
            "{} PSS/{} stable at da {:.1}..{:.1}",
            c[i].1, c[i].2, c[i].0, c[j].0
        ));
        i = j + 1;
    }
    out.join("; ")
}

fn print_metrics(title: &str, m: &Metrics) {
    let o = |x: Option<f64>| x.map_or("none".to_string(), |v| format!("{v:.2}"));
    println!("== {title}");
    println!(
        "1 g   counts on the traced curves: {}",
        count_ranges(&m.g1_counts)
    );
    println!(
        "1 g   counts of find_all's sets: {}",
        count_ranges(&m.g1_seed_counts)
    );
    println!(
        "1 g   basic fold: {}; non-basic stable in {} 1-deg bins; basic at da 30: p {:.3} rad/s, alpha {:.2}, beta {:.2} deg",
        o(m.g1_fold),
        m.g1_other_stable_max,
        m.g1_basic_end.0,
        m.g1_basic_end.1,
        m.g1_basic_end.2
    );
    println!(
        "-0.65 counts on the traced curves: {}",
        count_ranges(&m.ng_counts)
    );
    println!(
        "-0.65 counts of find_all's sets: {}",
        count_ranges(&m.ng_seed_counts)
    );
    println!(
        "-0.65 basic fold: {}; second stable PSS below the fold from da: {}; stable destination (p, alpha): {:?}; stable alpha>0 PSS at every da beyond: {}",
        o(m.ng_fold),
        o(m.ng_second_stable_from),
        m.ng_dest.map(|(p, a)| (format!("{p:.2}"), format!("{a:.2}"))),
        m.ng_beyond_stable_ok
    );
    println!(
        "2.1 g counts on the traced curves: {}",
        count_ranges(&m.pg_counts)
    );
    println!(
        "2.1 g basic fold: {}; max p on basic for 0.5 < da < fold: {:.3} rad/s; p/da at 2 deg: {:.3} rad/s/deg; stable PSS beyond the fold: {}",
        o(m.pg_fold),
        m.pg_reversal_max_p,
        m.pg_slope,
        m.pg_stable_beyond
    );
    let parts: Vec<String> = m
        .objective_parts
        .iter()
        .map(|(n, v)| format!("{n} {v:.3}"))
        .collect();
    println!("objective parts: {}", parts.join(", "));
}

// ---------------------------------------------------------------- search

struct Problem {
    base: Table,
    preset: serde_json::Value,
    fit: Vec<usize>,      // indices into LATERAL
    ctrl: Vec<Vec<f64>>,  // per LATERAL curve
    ctrl0: Vec<Vec<f64>>, // the smoothed start
    rough_w: f64,
    step: f64,
}

impl Problem {
    fn table(&self, ctrl: &[Vec<f64>]) -> Table {
        let mut t = Table {
            header: self.base.header.clone(),
            cols: self.base.cols.clone(),
        };
        for (k, (name, _, _, _)) in LATERAL.iter().enumerate() {
            *t.col_mut(name) = shape(&ctrl[k]).into_iter().map(round6).collect();
        }
        t
    }
    fn penalty(&self, ctrl: &[Vec<f64>]) -> f64 {
        let mut s = 0.0;
        for (k, (_, scale, sign, allowed)) in LATERAL.iter().enumerate() {
            let v = shape(&ctrl[k]);
            let v0 = shape(&self.ctrl0[k]);
            s += self.rough_w * roughness(&v, *scale);
            s += 1000.0 * wiggles(&v, *scale, *allowed);
            // a weak pull towards the smoothed F-4-like starting shape
            s += 0.5
                * v.iter()
                    .zip(&v0)
                    .map(|(a, b)| ((a - b) / scale).powi(2))
                    .sum::<f64>();
            if *sign != 0 {
                s += 1e3
                    * v.iter()
                        .map(|x| (-x * *sign as f64).max(0.0) / scale)
                        .sum::<f64>();
            }
        }
        s
    }
    fn score(&self, ctrl: &[Vec<f64>]) -> (f64, Metrics) {
        let (o, m) = evaluate(&self.table(ctrl).aircraft(&self.preset), self.step);
        (o + self.penalty(ctrl), m)
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |k: &str| {
        args.iter()
            .position(|a| a == k)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let input = get("--in").unwrap_or("data/paper_fighter/coefficients.csv".into());
    let out = get("--out");
    let seconds: f64 = get("--seconds").map_or(180.0, |s| s.parse().expect("--seconds"));
    let rough_w: f64 = get("--rough").map_or(6.0, |s| s.parse().expect("--rough"));
    let fit_list = get("--fit").unwrap_or("Clb,Clr,Cnb,Clda,Cnda,Cnp,Clp,Cnr".into());
    let measure_only = args.iter().any(|a| a == "--measure");
    SEED_COUNTS.store(args.iter().any(|a| a == "--seed-counts"), Ordering::Relaxed);
    let preset: serde_json::Value =
        serde_json::from_str(jumpcalc::presets::preset("paper-fighter").expect("preset"))
            .expect("preset JSON");
    let base = Table::read(&input);

    if measure_only {
        let t0 = Instant::now();
        let (obj, m) = evaluate(&base.aircraft(&preset), 0.5);
        print_metrics(&format!("{input} (sweep step 0.5 deg)"), &m);
        let r: f64 = LATERAL
            .iter()
            .map(|(n, s, _, _)| roughness(base.col(n), *s))
            .sum();
        println!(
            "targets objective {obj:.3}; lateral roughness (sum of squared scaled 2nd differences) {r:.3}; {:.1} s",
            t0.elapsed().as_secs_f64()
        );
        for (n, s, _, a) in LATERAL {
            println!(
                "  roughness {n:5} {:.3}, extra wiggles {:.3}",
                roughness(base.col(n), s),
                wiggles(base.col(n), s, a)
            );
        }
        return;
    }

    let fit: Vec<usize> = fit_list
        .split(',')
        .map(|n| {
            LATERAL
                .iter()
                .position(|l| l.0 == n.trim())
                .unwrap_or_else(|| panic!("--fit: unknown curve {n}"))
        })
        .collect();
    let ctrl: Vec<Vec<f64>> = LATERAL
        .iter()
        .map(|(n, _, _, _)| start_controls(&base, n, !args.iter().any(|a| a == "--raw-start")))
        .collect();
    let mut pb = Problem {
        base,
        preset,
        fit,
        ctrl0: ctrl.clone(),
        ctrl,
        rough_w,
        step: get("--step").map_or(0.5, |s| s.parse().expect("--step")),
    };
    let t0 = Instant::now();
    let (mut best, m0) = pb.score(&pb.ctrl);
    print_metrics("smoothed start (PCHIP through the control points)", &m0);
    println!(
        "start objective {best:.4} (penalty {:.4})",
        pb.penalty(&pb.ctrl)
    );

    // coordinate search: each parameter has its own step (a fraction of the curve scale)
    let params: Vec<(usize, usize)> = pb
        .fit
        .iter()
        .flat_map(|&k| (0..CTRL.len()).map(move |j| (k, j)))
        .collect();
    let mut steps: Vec<f64> = params.iter().map(|&(k, _)| 0.25 * LATERAL[k].1).collect();
    let min_step: Vec<f64> = params.iter().map(|&(k, _)| 0.01 * LATERAL[k].1).collect();
    let mut evals = 1usize;
    let mut sweep_no = 0;
    'outer: loop {
        sweep_no += 1;
        let mut improved_any = false;
        for (i, &(k, j)) in params.iter().enumerate() {
            if steps[i] < min_step[i] {
                continue;
            }
            let mut moved = false;
            for dir in [1.0, -1.0] {
                if t0.elapsed().as_secs_f64() > seconds {
                    break 'outer;
                }
                let mut c = pb.ctrl.clone();
                c[k][j] += dir * steps[i];
                let (s, _) = pb.score(&c);
                evals += 1;
                if s < best - 1e-9 {
                    best = s;
                    pb.ctrl = c;
                    moved = true;
                    println!(
                        "[{:6.1} s] pass {sweep_no} {}@{:+} deg {:+.4} -> {:.5}  objective {best:.4}",
                        t0.elapsed().as_secs_f64(),
                        LATERAL[k].0,
                        ALPHA[CTRL[j]],
                        dir * steps[i],
                        pb.ctrl[k][j]
                    );
                    break;
                }
            }
            if moved {
                improved_any = true;
                steps[i] *= 1.5;
            } else {
                steps[i] *= 0.5;
            }
        }
        if !improved_any && steps.iter().zip(&min_step).all(|(s, m)| s < m) {
            break;
        }
    }
    println!(
        "search done: {evals} evaluations, {:.1} s, objective {best:.4}",
        t0.elapsed().as_secs_f64()
    );
    let t = pb.table(&pb.ctrl);
    let (obj, m) = evaluate(&t.aircraft(&pb.preset), 0.5);
    print_metrics("fitted (sweep step 0.5 deg)", &m);
    println!(
        "targets objective {obj:.3}, penalty {:.3}",
        pb.penalty(&pb.ctrl)
    );
    for (n, s, _, a) in LATERAL {
        println!(
            "  roughness {n:5} {:.3}, extra wiggles {:.3}",
            roughness(t.col(n), s),
            wiggles(t.col(n), s, a)
        );
    }
    for (n, _, _, _) in LATERAL {
        let v: Vec<String> = t.col(n).iter().map(|x| fmt6(*x)).collect();
        println!("  {n:5} {}", v.join(" "));
    }
    if let Some(path) = get("--json-out") {
        let mut v = pb.preset.clone();
        let coefs = v["model"]["coefficients"]
            .as_object_mut()
            .expect("coefficients");
        for (k, h) in t.header.iter().enumerate().skip(1) {
            coefs.insert(h.clone(), serde_json::json!(t.cols[k]));
        }
        let text = serde_json::to_string_pretty(&v).expect("JSON");
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{path}: {e}"));
        println!("wrote {path}");
    }
    if let Some(path) = out {
        std::fs::write(&path, t.to_csv()).unwrap_or_else(|e| panic!("{path}: {e}"));
        println!("wrote {path}");
    }
}
