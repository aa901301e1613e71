//! One-dimensional splines of DAVE-ML's `interpolate="cubicSpline"` and
//! `"quadraticSpline"` (DAVE-ML 2.0 reference, section 6.3, leaves the
//! algorithm to the implementer and suggests these choices):
//!
//! - cubic: the natural spline (zero second derivative) at an end the input
//!   is held at (`extrapolate` neither, or the other side), and at an end that
//!   extrapolates the clamped spline whose end slope is the secant of the last
//!   two points, continued as that straight line beyond the end;
//! - quadratic: the C1 piecewise quadratic with knots at the breakpoints whose
//!   one free slope minimises the squared deviation from the piecewise-linear
//!   interpolant, integrated over the breakpoints (each interval contributes
//!   (m_i - d_i)^2 h_i^3 / 30, m_i its left slope, d_i its secant, h_i its
//!   width); beyond an extrapolating end, the straight line with the end slope.
//!
//! Both are linear in the data; with two breakpoints both are the straight line.

use super::table::Extrap;

/// Which spline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    Quadratic,
    Cubic,
}

/// The input held at the breakpoints' ends where the table does not extrapolate.
fn limit(bp: &[f64], x: f64, ex: Extrap) -> f64 {
    let (first, last) = (bp[0], bp[bp.len() - 1]);
    if x < first && !ex.below {
        first
    } else if x > last && !ex.above {
        last
    } else {
        x
    }
}

/// The value of the spline through (bp, y) at x. `bp` increases strictly
/// (checked by the reader) and has the length of `y`.
pub fn eval(kind: Kind, bp: &[f64], y: &[f64], x: f64, ex: Extrap) -> f64 {
    let n = bp.len().min(y.len());
    if n == 0 || x.is_nan() {
        return f64::NAN;
    }
    if n == 1 {
        return y[0];
    }
    let (bp, y) = (&bp[..n], &y[..n]);
    let x = limit(bp, x, ex);
    // exactly the data on a breakpoint
    if let Some(k) = bp.iter().position(|&b| b == x) {
        return y[k];
    }
    match kind {
        Kind::Cubic => cubic(bp, y, x, ex),
        Kind::Quadratic => quadratic(bp, y, x),
    }
}

/// Index of the interval holding x (end intervals extend outward).
fn interval(bp: &[f64], x: f64) -> usize {
    let n = bp.len();
    match bp.iter().position(|&b| b > x) {
        None => n - 2,
        Some(0) => 0,
        Some(k) => (k - 1).min(n - 2),
    }
}

fn cubic(bp: &[f64], y: &[f64], x: f64, ex: Extrap) -> f64 {
    let n = bp.len();
    let h: Vec<f64> = bp.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if x < bp[0] {
        return y[0] + d[0] * (x - bp[0]);
    }
    if x > bp[n - 1] {
        return y[n - 1] + d[n - 2] * (x - bp[n - 1]);
    }
    // second derivatives M: a tridiagonal system (sub a, diagonal b, super c, rhs r)
    let mut a = vec![0.0; n];
    let mut b = vec![1.0; n];
    let mut c = vec![0.0; n];
    let mut r = vec![0.0; n];
    if ex.below {
        // clamped, end slope = d[0]: 2 h0 M0 + h0 M1 = 6 (d0 - s0) = 0
        b[0] = 2.0 * h[0];
        c[0] = h[0];
    }
    for i in 1..n - 1 {
        a[i] = h[i - 1];
        b[i] = 2.0 * (h[i - 1] + h[i]);
        c[i] = h[i];
        r[i] = 6.0 * (d[i] - d[i - 1]);
    }
    if ex.above {
        a[n - 1] = h[n - 2];
        b[n - 1] = 2.0 * h[n - 2];
    }
    // Thomas algorithm (the matrix is diagonally dominant)
    for i in 1..n {
        let w = a[i] / b[i - 1];
        b[i] -= w * c[i - 1];
        r[i] -= w * r[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = r[n - 1] / b[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (r[i] - c[i] * m[i + 1]) / b[i];
    }
    let i = interval(bp, x);
    let t = x - bp[i];
    let hi = h[i];
    y[i] + (d[i] - hi * (2.0 * m[i] + m[i + 1]) / 6.0) * t
        + m[i] / 2.0 * t * t
        + (m[i + 1] - m[i]) / (6.0 * hi) * t * t * t
}

fn quadratic(bp: &[f64], y: &[f64], x: f64) -> f64 {
    let n = bp.len();
    let h: Vec<f64> = bp.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // left slopes m_i = s_i m0 + c_i with m_{i+1} = 2 d_i - m_i
    let (mut s, mut c) = (1.0f64, 0.0f64);
    let (mut num, mut den) = (0.0, 0.0);
    let mut sc = Vec::with_capacity(n);
    for i in 0..n - 1 {
        sc.push((s, c));
        let w = h[i] * h[i] * h[i];
        num += w * s * (c - d[i]);
        den += w;
        c = 2.0 * d[i] - c;
        s = -s;
    }
    sc.push((s, c));
    let m0 = if den > 0.0 { -num / den } else { 0.0 };
    let slope = |i: usize| sc[i].0 * m0 + sc[i].1;
    if x < bp[0] {
        return y[0] + slope(0) * (x - bp[0]);
    }
    if x > bp[n - 1] {
        return y[n - 1] + slope(n - 1) * (x - bp[n - 1]);
    }
    let i = interval(bp, x);
    let t = x - bp[i];
    let mi = slope(i);
    y[i] + mi * t + (d[i] - mi) / h[i] * t * t
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOLD: Extrap = Extrap {
        below: false,
        above: false,
    };
    const BOTH: Extrap = Extrap {
        below: true,
        above: true,
    };

    #[test]
    fn splines_pass_through_the_data_and_reproduce_what_they_should() {
        let bp = [1.0, 3.0, 4.0, 6.0, 7.5];
        let y = [2.0, 5.0, -1.0, 0.5, 4.0];
        for kind in [Kind::Cubic, Kind::Quadratic] {
            for ex in [HOLD, BOTH] {
                for (b, v) in bp.iter().zip(&y) {
                    assert!((eval(kind, &bp, &y, *b, ex) - v).abs() < 1e-12);
                }
            }
            // a straight line is reproduced exactly, inside and (extrapolating) outside
            let line: Vec<f64> = bp.iter().map(|b| 3.0 - 2.0 * b).collect();
            for x in [0.0, 1.5, 3.3, 5.0, 7.0, 9.0] {
                let v = eval(kind, &bp, &line, x, BOTH);
                assert!((v - (3.0 - 2.0 * x)).abs() < 1e-12, "{kind:?} {x} {v}");
            }
            // held beyond the ends without extrapolation
            assert_eq!(eval(kind, &bp, &y, -5.0, HOLD), 2.0);
            assert_eq!(eval(kind, &bp, &y, 50.0, HOLD), 4.0);
        }
        // a natural cubic spline reproduces no parabola, but its second
        // derivative is zero at the ends: on 3 equal intervals of y = x^2 ...
        // (hand-computed: M1 = M2 = 12/5 for bp 0,1,2,3 and y 0,1,4,9)
        let v = eval(
            Kind::Cubic,
            &[0.0, 1.0, 2.0, 3.0],
            &[0.0, 1.0, 4.0, 9.0],
            0.5,
            HOLD,
        );
        // on [0,1]: y = (1 - 2.4/6) t + 0 + (2.4/6) t^3 -> 0.6 * 0.5 + 0.4 * 0.125
        assert!((v - 0.35).abs() < 1e-14, "{v}");
        // on an even number of equal intervals the quadratic spline reproduces a
        // parabola (the slope error alternates, and the exact slopes minimise it)
        let bp = [0.0, 1.0, 2.0, 3.0, 4.0];
        let par: Vec<f64> = bp.iter().map(|x| x * x).collect();
        for x in [0.25, 1.5, 2.9, 3.7] {
            let v = eval(Kind::Quadratic, &bp, &par, x, HOLD);
            assert!((v - x * x).abs() < 1e-12, "{x} {v}");
        }
    }
}
