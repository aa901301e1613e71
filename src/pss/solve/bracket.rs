//! The bracketing of a scalar function of alpha: a grid with every table breakpoint,
//! cubic Hermite checks of each interval, bisection, Brent and golden-section refinement.

use super::*;

/// Sample points: uniform in [lo, hi] plus every table breakpoint inside.
pub(super) fn alpha_grid(model: &Model, lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).ceil().max(1.0) as usize;
    let mut g: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    g.extend(
        model
            .breakpoints()
            .into_iter()
            .filter(|a| *a > lo && *a < hi),
    );
    g.sort_by(f64::total_cmp);
    g.dedup_by(|a, b| (*a - *b).abs() < 1e-10);
    g
}

/// All zeros of a continuous scalar function sampled on `grid` (values `v`).
///
/// On every interval the cubic Hermite interpolant of the sampled values and
/// one-sided slopes (forward / backward differences, so that table kinks at
/// grid points are respected) predicts the function. The interval is accepted
/// as it is (one zero for a sign change, none otherwise) only when that cubic
/// agrees: no extra sign changes, and for equal signs no dip towards zero.
/// Otherwise the interval is bisected with real evaluations (depth-limited)
/// and, at the finest level, minimised: so pairs and triples of zeros closer
/// than the grid, and tangencies (folds), are found. Cubic Hermite data are
/// exact for the local cubic shape of three merging zeros; a pair beside a
/// zero that the cubic does not show is found by deflating the zero
/// ([`refine_beside`]).
pub(crate) fn scan(
    f: &mut dyn FnMut(f64) -> f64,
    grid: &[f64],
    v: &[f64],
    g_r: &[f64],
    g_l: &[f64],
) -> Vec<f64> {
    let n = grid.len().min(v.len()).min(g_r.len()).min(g_l.len());
    let mut out = Vec::new();
    if n == 0 {
        return out;
    }
    for i in 0..n {
        if v[i] == 0.0 {
            out.push(grid[i]);
        }
    }
    for i in 0..n.saturating_sub(1) {
        if !(v[i].is_finite() && v[i + 1].is_finite()) {
            continue;
        }
        let iv = Interval {
            a: grid[i],
            b: grid[i + 1],
            fa: v[i],
            fb: v[i + 1],
            ga: g_r[i],
            gb: g_l[i + 1],
        };
        refine(f, iv, 6, &mut out);
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|x, y| (*x - *y).abs() < 1e-13);
    out
}

/// Finite-difference step for the slopes (radians).
pub(super) fn slope_step(a: f64) -> f64 {
    1e-7 * (1.0 + a.abs())
}

#[derive(Clone, Copy)]
pub(super) struct Interval {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) fa: f64,
    pub(super) fb: f64,
    pub(super) ga: f64,
    pub(super) gb: f64,
}

/// Sign changes of the cubic Hermite interpolant on the interval, and the
/// minimum of sign(fa) * H (meaningful when fa and fb share a sign).
pub(super) fn hermite_check(iv: &Interval) -> (usize, f64) {
    let h = iv.b - iv.a;
    let sgn = iv.fa.signum();
    let mut changes = 0;
    let mut prev = iv.fa;
    let mut hmin = f64::INFINITY;
    const K: usize = 24;
    for k in 1..=K {
        let t = k as f64 / K as f64;
        let t2 = t * t;
        let t3 = t2 * t;
        let val = if k == K {
            iv.fb
        } else {
            (2.0 * t3 - 3.0 * t2 + 1.0) * iv.fa
                + (t3 - 2.0 * t2 + t) * h * iv.ga
                + (-2.0 * t3 + 3.0 * t2) * iv.fb
                + (t3 - t2) * h * iv.gb
        };
        if val * prev < 0.0 {
            changes += 1;
        }
        if val != 0.0 {
            prev = val;
        }
        hmin = hmin.min(sgn * val);
    }
    (changes, hmin)
}

/// For ends of equal sign: true when the Hermite cubic provably stays above half
/// the smaller end value in magnitude, so that [`hermite_check`] would find no
/// sign change and a minimum above `0.5 * small`. With the basis functions
/// h00 + h01 = 1 (both in [0, 1]) and |h10|, |h11| <= 4/27 on [0, 1],
/// sign(fa) H >= small - (4/27) h (|ga| + |gb|).
#[inline]
pub(super) fn hermite_surely_clean(iv: &Interval, small: f64) -> bool {
    let bound = (4.0 / 27.0) * (iv.b - iv.a) * (iv.ga.abs() + iv.gb.abs());
    iv.fa * iv.fb > 0.0 && bound * (1.0 + 1e-6) < 0.5 * small
}

pub(super) fn refine(f: &mut dyn FnMut(f64) -> f64, iv: Interval, depth: u32, out: &mut Vec<f64>) {
    let opposite = iv.fa * iv.fb < 0.0;
    let small = iv.fa.abs().min(iv.fb.abs());
    // A dip can also hide next to an end where the function is small and
    // heading towards zero: the tangent line there reaches zero inside the
    // interval (the Hermite cubic of the whole interval can be too stiff to show it).
    let h = iv.b - iv.a;
    let tangent_dips =
        (iv.ga * iv.fa < 0.0 && -iv.fa / iv.ga < h) || (iv.gb * iv.fb > 0.0 && iv.fb / iv.gb < h);
    let clean = if opposite {
        hermite_check(&iv).0 <= 1
    } else if tangent_dips {
        false
    } else if hermite_surely_clean(&iv, small) {
        true
    } else {
        let (changes, hmin) = hermite_check(&iv);
        changes == 0 && hmin > 0.5 * small
    };
    if clean || depth == 0 {
        if opposite {
            let x = brent_root(f, iv.a, iv.b, iv.fa, iv.fb);
            out.push(x);
            refine_beside(f, &iv, x, depth, out);
        } else if !clean {
            let s = iv.fa.signum();
            let (xm, fm) = golden_min(&mut |x| s * f(x), iv.a, iv.b);
            if fm < 0.0 {
                let fmv = s * fm;
                out.push(brent_root(f, iv.a, xm, iv.fa, fmv));
                out.push(brent_root(f, xm, iv.b, fmv, iv.fb));
            } else if fm < 0.1 * small {
                // possible tangency: Newton on the full equations decides
                out.push(xm);
            }
        }
        return;
    }
    let m = 0.5 * (iv.a + iv.b);
    let fm = f(m);
    if !fm.is_finite() {
        return;
    }
    if fm == 0.0 {
        out.push(m);
    }
    let hs = slope_step(m);
    let gm = (f(m + hs) - fm) / hs;
    let left = Interval {
        b: m,
        fb: fm,
        gb: gm,
        ..iv
    };
    let right = Interval {
        a: m,
        fa: fm,
        ga: gm,
        ..iv
    };
    refine(f, left, depth - 1, out);
    refine(f, right, depth - 1, out);
}

/// After the zero `x` of an interval whose ends have opposite signs: two
/// more zeros beside it (a pair of PSS close to a fold a few hundredths of a
/// degree from a third PSS, or three PSS within 0.08 deg: the regressions
/// 0e95... and cb24... of tests/properties.rs) leave the ends' signs as they
/// are and need not show in the interval's cubic. f / (alpha - x) has no zero
/// at x, ends of equal sign, and the pair's zeros: [`refine`]'s checks for
/// equal signs (a dip towards zero) find them. The check uses the interval's
/// data only; it evaluates f only where it flags the interval.
pub(super) fn refine_beside(
    f: &mut dyn FnMut(f64) -> f64,
    iv: &Interval,
    x: f64,
    depth: u32,
    out: &mut Vec<f64>,
) {
    let (da, db) = (iv.a - x, iv.b - x);
    if !(da < 0.0 && db > 0.0) {
        return;
    }
    let (fa, fb) = (iv.fa / da, iv.fb / db);
    // (f / (alpha - x))' = (f' - f / (alpha - x)) / (alpha - x)
    let g = Interval {
        fa,
        fb,
        ga: (iv.ga - fa) / da,
        gb: (iv.gb - fb) / db,
        ..*iv
    };
    if ![g.fa, g.fb, g.ga, g.gb].iter().all(|v| v.is_finite()) {
        return;
    }
    let mut deflated = |y: f64| {
        let d = y - x;
        if d == 0.0 {
            f64::NAN
        } else {
            f(y) / d
        }
    };
    refine(&mut deflated, g, depth, out);
}

/// Brent's root finder on a bracket with f(a) f(b) < 0.
pub(super) fn brent_root(
    f: &mut dyn FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    mut fb: f64,
) -> f64 {
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc) = (a, fa);
    let mut mflag = true;
    let mut d = 0.0;
    for _ in 0..200 {
        // Newton on the five equations polishes afterwards: 1e-10 rad is plenty
        if fb == 0.0 || (b - a).abs() < 1e-10 * (1.0 + b.abs()) {
            break;
        }
        let mut s = if fa != fc && fb != fc {
            a * fb * fc / ((fa - fb) * (fa - fc))
                + b * fa * fc / ((fb - fa) * (fb - fc))
                + c * fa * fb / ((fc - fa) * (fc - fb))
        } else {
            b - fb * (b - a) / (fb - fa)
        };
        let q = (3.0 * a + b) / 4.0;
        let cond1 = !((s > q.min(b)) && (s < q.max(b)));
        let cond2 = mflag && (s - b).abs() >= (b - c).abs() / 2.0;
        let cond3 = !mflag && (s - b).abs() >= (c - d).abs() / 2.0;
        if cond1 || cond2 || cond3 || !s.is_finite() {
            s = 0.5 * (a + b);
            mflag = true;
        } else {
            mflag = false;
        }
        let fs = f(s);
        // An interpolation step this short means b is already that close to
        // the root (superlinear convergence); waiting for the bracket itself
        // to shrink costs several more evaluations when one end stays put.
        let tiny = !mflag && (s - b).abs() < 1e-11 * (1.0 + b.abs());
        d = c;
        c = b;
        fc = fb;
        if fa * fs < 0.0 {
            b = s;
            fb = fs;
        } else {
            a = s;
            fa = fs;
        }
        if fa.abs() < fb.abs() {
            std::mem::swap(&mut a, &mut b);
            std::mem::swap(&mut fa, &mut fb);
        }
        if tiny {
            break;
        }
    }
    b
}

/// Minimum of f on [a, b] by Brent's method (golden section with parabolic
/// steps), stopping early as soon as a negative value is seen (then a sign
/// change is bracketed and that is all the caller needs).
pub(super) fn golden_min(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let cg = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + cg * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e): (f64, f64) = (0.0, 0.0);
    for _ in 0..100 {
        if fx < 0.0 {
            break;
        }
        let m = 0.5 * (a + b);
        let tol = 1e-10 * (1.0 + x.abs());
        if (x - m).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            let q0 = (x - v) * (fx - fw);
            let mut p = (x - v) * q0 - (x - w) * r;
            let mut q = 2.0 * (q0 - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    d = if x < m { tol } else { -tol };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = cg * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if fu <= fv || v == x || v == w {
                v = u;
                fv = fu;
            }
        }
    }
    (x, fx)
}
