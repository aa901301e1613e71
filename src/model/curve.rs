//! Coefficient curves: functions of angle of attack with their alpha-slope.
//!
//! A curve is a constant, a polynomial in alpha (radians), or a table over
//! alpha breakpoints with linear or monotone-cubic (PCHIP, Fritsch-Carlson)
//! interpolation and an explicit extrapolation policy. Every evaluation
//! returns the value and d/d(alpha), because the stability matrix (paper,
//! Eq. 13, column 3) needs the slopes of the interpolant actually used.

use serde::{Deserialize, Serialize};

/// How a table is interpolated between breakpoints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Piecewise linear (the paper's tables). Slope is discontinuous at breakpoints.
    #[default]
    Linear,
    /// Monotone piecewise cubic Hermite (Fritsch-Carlson): continuous slope, no overshoot.
    Pchip,
}

/// What a table does outside its alpha range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Extrapolation {
    /// Continue with the end slope (the paper: "extrapolated linearly").
    #[default]
    Linear,
    /// Hold the end value (slope zero).
    Clamp,
    /// Outside the table is not allowed: the analysis range is restricted to the
    /// table and simulations stop when alpha leaves it. Numerically behaves as `Clamp`.
    Error,
}

/// A coefficient as a function of alpha (radians).
#[derive(Debug, Clone, PartialEq)]
pub enum Curve {
    Const(f64),
    /// c0 + c1 alpha + c2 alpha^2 + ..., alpha in radians.
    Poly(Vec<f64>),
    Table(Table),
}

/// A tabulated curve. Construct with [`Table::new`], which checks its input.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    alpha: Vec<f64>,
    values: Vec<f64>,
    /// Node slopes for PCHIP (empty for linear).
    node_slopes: Vec<f64>,
    interp: Interpolation,
    extrap: Extrapolation,
    /// Spacing when the breakpoints are uniform (the usual wind-tunnel grid):
    /// the interval is then found by division instead of a search.
    uniform_step: Option<f64>,
}

impl Default for Curve {
    fn default() -> Self {
        Curve::Const(0.0)
    }
}

impl Curve {
    /// Zero everywhere.
    pub const ZERO: Curve = Curve::Const(0.0);

    /// Value and alpha-slope at `alpha` (radians).
    #[inline]
    pub fn eval(&self, alpha: f64) -> (f64, f64) {
        match self {
            Curve::Const(c) => (*c, 0.0),
            Curve::Poly(c) => {
                // Horner for value and derivative together.
                let mut v = 0.0;
                let mut d = 0.0;
                for &ck in c.iter().rev() {
                    d = d * alpha + v;
                    v = v * alpha + ck;
                }
                (v, d)
            }
            Curve::Table(t) => t.eval(alpha),
        }
    }

    /// Value only.
    #[inline]
    pub fn value(&self, alpha: f64) -> f64 {
        self.eval(alpha).0
    }

    /// Multiply by a constant (used when converting coefficients to dimensional derivatives).
    pub fn scaled(&self, k: f64) -> Curve {
        match self {
            Curve::Const(c) => Curve::Const(c * k),
            Curve::Poly(c) => Curve::Poly(c.iter().map(|x| x * k).collect()),
            Curve::Table(t) => Curve::Table(t.scaled(k)),
        }
    }

    /// True when the curve is identically zero.
    pub fn is_zero(&self) -> bool {
        match self {
            Curve::Const(c) => *c == 0.0,
            Curve::Poly(c) => c.iter().all(|x| *x == 0.0),
            Curve::Table(t) => t.values.iter().all(|x| *x == 0.0),
        }
    }

    /// Table breakpoints (radians), empty for constants and polynomials.
    pub fn breakpoints(&self) -> &[f64] {
        match self {
            Curve::Table(t) => &t.alpha,
            _ => &[],
        }
    }
}

/// Why a table was rejected by [`Table::new`]; the caller turns it into an
/// [`crate::Error`] naming the field.
#[derive(Debug, Clone, PartialEq)]
pub enum TableError {
    TooShort,
    LengthMismatch { alpha: usize, values: usize },
    NotFinite { row: usize, value: f64 },
    AlphaNotFinite { row: usize, value: f64 },
    NotIncreasing { row: usize, prev: f64, value: f64 },
}

impl Table {
    /// A table over strictly increasing `alpha` (radians). At least two rows.
    pub fn new(
        alpha: Vec<f64>,
        values: Vec<f64>,
        interp: Interpolation,
        extrap: Extrapolation,
    ) -> Result<Table, TableError> {
        if alpha.len() != values.len() {
            return Err(TableError::LengthMismatch {
                alpha: alpha.len(),
                values: values.len(),
            });
        }
        if alpha.len() < 2 {
            return Err(TableError::TooShort);
        }
        for (i, a) in alpha.iter().enumerate() {
            if !a.is_finite() {
                return Err(TableError::AlphaNotFinite { row: i, value: *a });
            }
            if i > 0 && *a <= alpha[i - 1] {
                return Err(TableError::NotIncreasing {
                    row: i,
                    prev: alpha[i - 1],
                    value: *a,
                });
            }
        }
        for (i, v) in values.iter().enumerate() {
            if !v.is_finite() {
                return Err(TableError::NotFinite { row: i, value: *v });
            }
        }
        let node_slopes = match interp {
            Interpolation::Linear => Vec::new(),
            Interpolation::Pchip => pchip_slopes(&alpha, &values),
        };
        let n = alpha.len();
        let h = (alpha[n - 1] - alpha[0]) / (n - 1) as f64;
        let uniform_step = alpha
            .iter()
            .enumerate()
            .all(|(i, a)| (a - (alpha[0] + h * i as f64)).abs() <= 1e-12 * (1.0 + a.abs()))
            .then_some(h);
        Ok(Table {
            alpha,
            values,
            node_slopes,
            interp,
            extrap,
            uniform_step,
        })
    }

    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }
    pub fn values(&self) -> &[f64] {
        &self.values
    }
    pub fn interpolation(&self) -> Interpolation {
        self.interp
    }
    pub fn extrapolation(&self) -> Extrapolation {
        self.extrap
    }

    fn scaled(&self, k: f64) -> Table {
        Table {
            alpha: self.alpha.clone(),
            values: self.values.iter().map(|v| v * k).collect(),
            node_slopes: self.node_slopes.iter().map(|v| v * k).collect(),
            interp: self.interp,
            extrap: self.extrap,
            uniform_step: self.uniform_step,
        }
    }

    /// Slope of the interpolant at the first (`end = false`) or last node.
    fn end_slope(&self, last: bool) -> f64 {
        let n = self.alpha.len();
        match self.interp {
            Interpolation::Pchip => self.node_slopes[if last { n - 1 } else { 0 }],
            Interpolation::Linear => {
                let (i, j) = if last { (n - 2, n - 1) } else { (0, 1) };
                (self.values[j] - self.values[i]) / (self.alpha[j] - self.alpha[i])
            }
        }
    }

    /// Value and slope at `a` (radians).
    pub fn eval(&self, a: f64) -> (f64, f64) {
        let n = self.alpha.len();
        let (a0, an) = (self.alpha[0], self.alpha[n - 1]);
        if a < a0 || a > an {
            let last = a > an;
            let (ae, ve) = if last {
                (an, self.values[n - 1])
            } else {
                (a0, self.values[0])
            };
            return match self.extrap {
                Extrapolation::Linear => {
                    let s = self.end_slope(last);
                    (ve + s * (a - ae), s)
                }
                Extrapolation::Clamp | Extrapolation::Error => (ve, 0.0),
            };
        }
        // Interval i with alpha[i] <= a < alpha[i+1]; the last node belongs to the last interval.
        let i = match self.uniform_step {
            Some(h) => {
                let mut i = (((a - a0) / h) as usize).min(n - 2);
                // exactly at a node, belong to the interval on its right (as the search does)
                while i + 2 < n && a >= self.alpha[i + 1] {
                    i += 1;
                }
                while i > 0 && a < self.alpha[i] {
                    i -= 1;
                }
                i
            }
            None => self.alpha.partition_point(|x| *x <= a).clamp(1, n - 1) - 1,
        };
        let (x0, x1) = (self.alpha[i], self.alpha[i + 1]);
        let (y0, y1) = (self.values[i], self.values[i + 1]);
        let h = x1 - x0;
        match self.interp {
            Interpolation::Linear => {
                let s = (y1 - y0) / h;
                (y0 + s * (a - x0), s)
            }
            Interpolation::Pchip => {
                let (d0, d1) = (self.node_slopes[i], self.node_slopes[i + 1]);
                let t = (a - x0) / h;
                let t2 = t * t;
                let t3 = t2 * t;
                let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
                let h10 = t3 - 2.0 * t2 + t;
                let h01 = -2.0 * t3 + 3.0 * t2;
                let h11 = t3 - t2;
                let v = h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1;
                let dh00 = (6.0 * t2 - 6.0 * t) / h;
                let dh10 = 3.0 * t2 - 4.0 * t + 1.0;
                let dh01 = (-6.0 * t2 + 6.0 * t) / h;
                let dh11 = 3.0 * t2 - 2.0 * t;
                let d = dh00 * y0 + dh10 * d0 + dh01 * y1 + dh11 * d1;
                (v, d)
            }
        }
    }
}

/// Fritsch-Carlson node slopes (as in SciPy's PchipInterpolator): harmonic mean of
/// neighbouring secants where they agree in sign, zero at local extrema, and a
/// shape-preserving three-point formula at the ends.
fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = (0..n - 1).map(|i| x[i + 1] - x[i]).collect();
    let del: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if n == 2 {
        return vec![del[0], del[0]];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        if del[k - 1] * del[k] > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            d[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
        }
    }
    let end = |h0: f64, h1: f64, m0: f64, m1: f64| -> f64 {
        let mut dd = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
        if dd * m0 <= 0.0 {
            dd = 0.0;
        } else if m0 * m1 < 0.0 && dd.abs() > 3.0 * m0.abs() {
            dd = 3.0 * m0;
        }
        dd
    };
    d[0] = end(h[0], h[1], del[0], del[1]);
    d[n - 1] = end(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(interp: Interpolation, extrap: Extrapolation) -> Table {
        Table::new(
            vec![0.0, 1.0, 2.0, 4.0],
            vec![0.0, 1.0, 1.5, 1.0],
            interp,
            extrap,
        )
        .unwrap()
    }

    #[test]
    fn linear_hits_nodes_and_extrapolates_with_end_slope() {
        let t = table(Interpolation::Linear, Extrapolation::Linear);
        assert_eq!(t.eval(1.0).0, 1.0);
        assert_eq!(t.eval(4.0).0, 1.0);
        assert!((t.eval(1.5).0 - 1.25).abs() < 1e-15);
        assert!((t.eval(5.0).0 - 0.75).abs() < 1e-15);
        assert!((t.eval(-1.0).0 + 1.0).abs() < 1e-15);
        let c = table(Interpolation::Linear, Extrapolation::Clamp);
        assert_eq!(c.eval(9.0), (1.0, 0.0));
    }

    #[test]
    fn pchip_interpolates_is_c1_and_preserves_monotonicity() {
        let t = table(Interpolation::Pchip, Extrapolation::Linear);
        for (a, v) in [(0.0, 0.0), (1.0, 1.0), (2.0, 1.5), (4.0, 1.0)] {
            assert!((t.eval(a).0 - v).abs() < 1e-14);
        }
        // continuous slope across a node
        let e = 1e-9;
        let (l, r) = (t.eval(1.0 - e).1, t.eval(1.0 + e).1);
        assert!((l - r).abs() < 1e-6, "{l} {r}");
        // monotone on the rising part: no overshoot above 1.5 on [1, 2]
        for k in 0..=100 {
            let a = 1.0 + k as f64 / 100.0;
            assert!(t.eval(a).0 <= 1.5 + 1e-12);
        }
        // slope consistent with finite differences inside an interval
        let a = 2.7;
        let fd = (t.eval(a + 1e-6).0 - t.eval(a - 1e-6).0) / 2e-6;
        assert!((fd - t.eval(a).1).abs() < 1e-6);
    }

    #[test]
    fn uniform_fast_path_matches_the_search() {
        let alpha: Vec<f64> = (0..13)
            .map(|k| (-20.0 + 5.0 * k as f64).to_radians())
            .collect();
        let values: Vec<f64> = alpha.iter().map(|a| (3.0 * a).sin()).collect();
        let mut uneven = alpha.clone();
        uneven[5] += 1e-3;
        for interp in [Interpolation::Linear, Interpolation::Pchip] {
            let t =
                Table::new(alpha.clone(), values.clone(), interp, Extrapolation::Linear).unwrap();
            assert!(t.uniform_step.is_some());
            let mut slow = t.clone();
            slow.uniform_step = None;
            for k in 0..=2000 {
                let a = (-25.0 + 0.035 * k as f64).to_radians();
                assert_eq!(t.eval(a), slow.eval(a), "{a}");
            }
            for &a in &alpha {
                assert_eq!(t.eval(a), slow.eval(a), "node {a}");
            }
            let u = Table::new(
                uneven.clone(),
                values.clone(),
                interp,
                Extrapolation::Linear,
            )
            .unwrap();
            assert!(u.uniform_step.is_none());
        }
    }

    #[test]
    fn poly_value_and_slope() {
        let p = Curve::Poly(vec![1.0, -2.0, 3.0]);
        let (v, d) = p.eval(2.0);
        assert_eq!(v, 1.0 - 4.0 + 12.0);
        assert_eq!(d, -2.0 + 12.0);
    }

    #[test]
    fn rejects_bad_tables() {
        use Extrapolation::Linear as L;
        use Interpolation::Linear as I;
        assert_eq!(
            Table::new(vec![0.0, 0.0], vec![1.0, 2.0], I, L),
            Err(TableError::NotIncreasing {
                row: 1,
                prev: 0.0,
                value: 0.0
            })
        );
        assert!(matches!(
            Table::new(vec![0.0, 1.0], vec![1.0], I, L),
            Err(TableError::LengthMismatch { .. })
        ));
        assert!(matches!(
            Table::new(vec![0.0, 1.0], vec![1.0, f64::NAN], I, L),
            Err(TableError::NotFinite { row: 1, .. })
        ));
    }
}
