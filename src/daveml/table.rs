//! DAVE-ML function tables: breakpoint sets, gridded tables (the last
//! breakpoint set changes fastest; per-input linear, discrete, floor,
//! ceiling or spline lookup) and ungridded tables (on a grid, or scattered:
//! [`super::scatter`], [`super::simplex`]).

use crate::{Error, Result};

/// Most dimensions of one table.
pub const MAX_DIMS: usize = 10;
/// Most points of one table.
pub const MAX_POINTS: usize = 4_000_000;

/// How one input is looked up between breakpoints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Interp {
    Linear,
    /// The value at the breakpoint at or below the input.
    Floor,
    /// The value at the breakpoint at or above the input.
    Ceiling,
    /// The value at the nearest breakpoint; an input midway takes the upper one
    /// ("rounded in the positive direction").
    Discrete,
    /// A spline through the values along this input ([`super::spline`]).
    Spline(super::spline::Kind),
}

/// Which ends of the breakpoints the table may be extrapolated beyond
/// (`extrapolate`: neither, min, max, both); elsewhere the input is held at the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extrap {
    pub below: bool,
    pub above: bool,
}

/// One independent variable of a function, with its limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub var: usize,
    pub bp: Vec<f64>,
    pub interp: Interp,
    pub extrap: Extrap,
    /// `min` / `max` of the `independentVarRef`: the input is limited to them first.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// A gridded table over its axes (row-major, last axis fastest).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub axes: Vec<Axis>,
    pub data: Vec<f64>,
    /// An ungridded table off any grid: interpolated on its triangulation or
    /// simplicial decomposition (`data` is then empty).
    pub simplices: Option<Box<super::simplex::Simplices>>,
}

/// Checks breakpoints: at least one, strictly increasing.
pub fn check_breakpoints(bp: &[f64]) -> std::result::Result<(), String> {
    if bp.is_empty() {
        return Err("no breakpoints".into());
    }
    for (i, w) in bp.windows(2).enumerate() {
        if w[1] <= w[0] {
            return Err(format!(
                "breakpoints must increase: value {} ({}) after {}",
                i + 1,
                w[1],
                w[0]
            ));
        }
    }
    Ok(())
}

/// Product of the axis lengths, bounded.
pub fn grid_size(lens: &[usize]) -> Result<usize> {
    if lens.len() > MAX_DIMS {
        return Err(Error::LimitExceeded {
            what: "dimensions of a DAVE-ML table",
            limit: MAX_DIMS,
            requested: lens.len(),
        });
    }
    let mut n: usize = 1;
    for &l in lens {
        n = n.saturating_mul(l);
    }
    if n > MAX_POINTS {
        return Err(Error::LimitExceeded {
            what: "points of a DAVE-ML table",
            limit: MAX_POINTS,
            requested: n,
        });
    }
    Ok(n)
}

/// Index of the lower breakpoint and the fraction towards the next one for
/// input `x` (already limited): (i, t), with t outside 0..1 only when extrapolating.
fn locate(ax: &Axis, x: f64) -> (usize, f64) {
    let bp = &ax.bp;
    let n = bp.len();
    if n < 2 {
        return (0, 0.0);
    }
    let first = bp[0];
    let last = bp[n - 1];
    let x = if x < first && !ax.extrap.below {
        first
    } else if x > last && !ax.extrap.above {
        last
    } else {
        x
    };
    // the interval [bp[i], bp[i+1]] holding x (end intervals extend outward)
    let i = match bp.iter().position(|&b| b > x) {
        None => n - 2,
        Some(0) => 0,
        Some(k) => (k - 1).min(n - 2),
    };
    let t = (x - bp[i]) / (bp[i + 1] - bp[i]);
    match ax.interp {
        Interp::Linear => (i, t),
        Interp::Floor => {
            if t >= 1.0 {
                (i, 1.0)
            } else {
                (i, 0.0)
            }
        }
        Interp::Ceiling => {
            if t <= 0.0 {
                (i, 0.0)
            } else {
                (i, 1.0)
            }
        }
        Interp::Discrete => {
            if t >= 0.5 {
                (i, 1.0)
            } else {
                (i, 0.0)
            }
        }
        // evaluated in `Table::eval_spline`; never reached with a spline axis
        Interp::Spline(_) => (i, t),
    }
}

impl Table {
    /// Multilinear interpolation (per-axis floor/ceiling where asked) at `vals`.
    pub fn eval(&self, vals: &[f64]) -> f64 {
        let limited = |ax: &Axis| {
            let mut x = vals.get(ax.var).copied().unwrap_or(f64::NAN);
            if let Some(lo) = ax.min {
                x = x.max(lo);
            }
            if let Some(hi) = ax.max {
                x = x.min(hi);
            }
            x
        };
        if let Some(s) = &self.simplices {
            let x: Vec<f64> = self.axes.iter().map(limited).collect();
            let ex: Vec<Extrap> = self.axes.iter().map(|a| a.extrap).collect();
            return s.eval(&x, &ex);
        }
        if self
            .axes
            .iter()
            .any(|a| matches!(a.interp, Interp::Spline(_)))
        {
            let x: Vec<f64> = self.axes.iter().map(limited).collect();
            let mut stride = vec![1usize; self.axes.len()];
            for d in (0..self.axes.len().saturating_sub(1)).rev() {
                stride[d] = stride[d + 1] * self.axes[d + 1].bp.len();
            }
            return self.eval_spline(0, 0, &x, &stride);
        }
        let nd = self.axes.len();
        let mut idx = [0usize; MAX_DIMS];
        let mut frac = [0.0f64; MAX_DIMS];
        let mut stride = [1usize; MAX_DIMS];
        for (d, ax) in self.axes.iter().enumerate() {
            let mut x = vals.get(ax.var).copied().unwrap_or(f64::NAN);
            if let Some(lo) = ax.min {
                x = x.max(lo);
            }
            if let Some(hi) = ax.max {
                x = x.min(hi);
            }
            let (i, t) = locate(ax, x);
            idx[d] = i;
            frac[d] = t;
        }
        for d in (0..nd.saturating_sub(1)).rev() {
            stride[d] = stride[d + 1] * self.axes[d + 1].bp.len();
        }
        let mut sum = 0.0;
        for corner in 0..(1usize << nd) {
            let mut w = 1.0;
            let mut k = 0;
            for d in 0..nd {
                let up = (corner >> d) & 1 == 1;
                let single = self.axes[d].bp.len() < 2;
                if single && up {
                    w = 0.0;
                    break;
                }
                let t = frac[d];
                let wd = if single {
                    1.0
                } else if up {
                    t
                } else {
                    1.0 - t
                };
                if wd == 0.0 {
                    w = 0.0;
                    break;
                }
                w *= wd;
                k += (idx[d] + usize::from(up)) * stride[d];
            }
            if w != 0.0 {
                sum += w * self.data.get(k).copied().unwrap_or(f64::NAN);
            }
        }
        sum
    }
}

impl Table {
    /// Tensor-product evaluation, one axis at a time (used when an axis is a
    /// spline): the sub-table values along axis `d` at `base`, combined by
    /// that axis's rule. `x` holds the limited inputs.
    fn eval_spline(&self, d: usize, base: usize, x: &[f64], stride: &[usize]) -> f64 {
        let Some(ax) = self.axes.get(d) else {
            return self.data.get(base).copied().unwrap_or(f64::NAN);
        };
        let xd = x.get(d).copied().unwrap_or(f64::NAN);
        let sd = stride.get(d).copied().unwrap_or(1);
        let n = ax.bp.len();
        if n < 2 {
            return self.eval_spline(d + 1, base, x, stride);
        }
        match ax.interp {
            Interp::Spline(kind) => {
                let vals: Vec<f64> = (0..n)
                    .map(|j| self.eval_spline(d + 1, base + j * sd, x, stride))
                    .collect();
                super::spline::eval(kind, &ax.bp, &vals, xd, ax.extrap)
            }
            _ => {
                let (i, t) = locate(ax, xd);
                let mut v = 0.0;
                if t != 1.0 {
                    v += (1.0 - t) * self.eval_spline(d + 1, base + i * sd, x, stride);
                }
                if t != 0.0 {
                    v += t * self.eval_spline(d + 1, base + (i + 1) * sd, x, stride);
                }
                v
            }
        }
    }
}

/// An ungridded table (points with one coordinate per axis and a value) as a
/// gridded one, when its points fill a full grid exactly once. Returns the
/// per-axis breakpoints and the data, or a reason.
pub fn grid_from_points(
    points: &[(Vec<f64>, f64)],
    dims: usize,
) -> std::result::Result<(Vec<Vec<f64>>, Vec<f64>), String> {
    let mut bps: Vec<Vec<f64>> = vec![Vec::new(); dims];
    for (coords, _) in points {
        for (d, &c) in coords.iter().enumerate() {
            if let Some(bp) = bps.get_mut(d) {
                if !bp.contains(&c) {
                    bp.push(c);
                }
            }
        }
    }
    for bp in &mut bps {
        bp.sort_by(f64::total_cmp);
    }
    let lens: Vec<usize> = bps.iter().map(Vec::len).collect();
    let n = grid_size(&lens).map_err(|e| e.to_string())?;
    if n != points.len() {
        return Err(format!(
            "its {} points do not fill a grid ({} distinct values per input make {n}); \
             scattered-data interpolation is not supported",
            points.len(),
            lens.iter()
                .map(|l| l.to_string())
                .collect::<Vec<_>>()
                .join(" x ")
        ));
    }
    let mut data = vec![f64::NAN; n];
    let mut seen = vec![false; n];
    for (coords, v) in points {
        let mut k = 0;
        for (d, c) in coords.iter().enumerate() {
            let i = bps[d].iter().position(|b| b == c).unwrap_or(0);
            k = k * lens[d] + i;
        }
        if seen[k] {
            return Err(format!("two points at the same inputs {coords:?}"));
        }
        seen[k] = true;
        data[k] = *v;
    }
    Ok((bps, data))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(var: usize, bp: &[f64], extrap: bool) -> Axis {
        Axis {
            var,
            bp: bp.to_vec(),
            interp: Interp::Linear,
            extrap: Extrap {
                below: extrap,
                above: extrap,
            },
            min: None,
            max: None,
        }
    }

    #[test]
    fn bilinear_clamp_and_extrapolate() {
        let t = Table {
            axes: vec![
                axis(0, &[0.0, 1.0], false),
                axis(1, &[0.0, 10.0, 20.0], false),
            ],
            data: vec![0.0, 1.0, 2.0, 10.0, 11.0, 12.0],
            simplices: None,
        };
        assert_eq!(t.eval(&[0.5, 5.0]), 0.5 * 0.5 + 0.5 * 10.5);
        assert_eq!(t.eval(&[2.0, 25.0]), 12.0); // held at the ends
        let mut e = t.clone();
        e.axes[1].extrap.above = true;
        assert!((e.eval(&[0.0, 30.0]) - 3.0).abs() < 1e-15);
        let mut f = t.clone();
        f.axes[1].interp = Interp::Floor;
        assert_eq!(f.eval(&[0.0, 19.0]), 1.0);
    }

    #[test]
    fn points_on_a_grid_become_a_table() {
        let pts = vec![
            (vec![1.0, 0.0], 1.0),
            (vec![0.0, 1.0], 2.0),
            (vec![0.0, 0.0], 0.0),
            (vec![1.0, 1.0], 3.0),
        ];
        let (bp, d) = grid_from_points(&pts, 2).unwrap();
        assert_eq!(bp, vec![vec![0.0, 1.0], vec![0.0, 1.0]]);
        assert_eq!(d, vec![0.0, 2.0, 1.0, 3.0]);
        assert!(grid_from_points(&pts[..3], 2).is_err());
    }
}
