//! Multiple shooting for periodic orbits of a five-state vector field.
//!
//! Unknowns X = (x_0, ..., x_{M-1}, T, lambda): the start points of M segments
//! of equal duration T / M, the period T and the control lambda. Equations:
//!
//! - matching: Phi(x_i, T / M, lambda) - x_{i+1 mod M} = 0 (5 M rows),
//! - phase: <x_0 - x_ref, d_ref> = 0 (a Poincare section through the previous
//!   orbit's start, normal to the flow there),
//! - pseudo-arclength: <X - X_prev, tau>_W = ds (Keller), or lambda fixed.
//!
//! Phi is a fixed-step classical Runge-Kutta (RK4) map integrated together with
//! its variational equations Y' = J Y (Y = dPhi/dx_i) and z' = J z + f_lambda
//! (z = dPhi/dlambda), so the Newton matrix is the exact derivative of the
//! discrete map and Newton converges quadratically. The monodromy matrix is
//! the product of the segments' Y; its eigenvalues are the Floquet multipliers.

use super::Field;
use nalgebra::{DMatrix, DVector, Matrix5};

pub type Mat5 = [[f64; 5]; 5];

/// One integrated segment.
#[derive(Debug, Clone)]
pub struct Segment {
    /// End point.
    pub x: [f64; 5],
    /// dPhi/dx0.
    pub y: Mat5,
    /// dPhi/dlambda.
    pub z: [f64; 5],
    /// Smallest and largest value of each state at the RK step points.
    pub lo: [f64; 5],
    pub hi: [f64; 5],
}

/// Discretisation of the shooting problem.
#[derive(Debug, Clone, Copy)]
pub struct Mesh {
    /// Number of segments M.
    pub segments: usize,
    /// RK4 steps per segment.
    pub steps: usize,
}

impl Mesh {
    /// Unknown count 5 M + 2.
    pub fn unknowns(&self) -> usize {
        5 * self.segments + 2
    }
}

fn matvec(a: &Mat5, v: &[f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| (0..5).map(|k| a[i][k] * v[k]).sum())
}

fn matmul(a: &Mat5, b: &Mat5) -> Mat5 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Which side of a kink the Jacobian of a step's stages is taken on: the
/// Jacobian jumps across a table breakpoint, and a stage point that rounding
/// or the landing puts on the wrong side of it would give the variational
/// equations an O(h) error (a stage weight times the jump).
#[derive(Clone, Copy)]
struct Side {
    /// The state index, the kink, and +1 / -1 for the side above / below it.
    state: usize,
    kink: f64,
    sign: f64,
}

impl Side {
    /// `x` with the kinked state moved just onto this side when it is not on it.
    #[inline]
    fn place(&self, x: &[f64; 5]) -> [f64; 5] {
        let mut y = *x;
        let v = x[self.state];
        if (v - self.kink) * self.sign <= 0.0 {
            y[self.state] = self.kink + self.sign * 1e-12 * (1.0 + self.kink.abs());
        }
        y
    }
}

/// Right-hand side of the augmented (state, Y, z) system.
#[inline]
fn aug<F: Field>(
    f: &F,
    x: &[f64; 5],
    y: &Mat5,
    z: &[f64; 5],
    l: f64,
    side: Option<Side>,
) -> ([f64; 5], Mat5, [f64; 5]) {
    let (fx, j, fl) = match side {
        Some(s) => f.aug_terms(x, &s.place(x), l),
        None => f.aug_terms(x, x, l),
    };
    let jz = matvec(&j, z);
    (fx, matmul(&j, y), std::array::from_fn(|i| jz[i] + fl[i]))
}

fn axpy5(x: &[f64; 5], h: f64, k: &[f64; 5]) -> [f64; 5] {
    std::array::from_fn(|i| x[i] + h * k[i])
}

fn axpy25(x: &Mat5, h: f64, k: &Mat5) -> Mat5 {
    std::array::from_fn(|i| std::array::from_fn(|j| x[i][j] + h * k[i][j]))
}

/// One RK4 step of the augmented system; `side` as in [`aug`] for every stage.
fn rk4<F: Field>(
    f: &F,
    x: &[f64; 5],
    y: &Mat5,
    z: &[f64; 5],
    l: f64,
    h: f64,
    side: [Option<Side>; 4],
) -> ([f64; 5], Mat5, [f64; 5]) {
    let (k1x, k1y, k1z) = aug(f, x, y, z, l, side[0]);
    let (k2x, k2y, k2z) = aug(
        f,
        &axpy5(x, h / 2.0, &k1x),
        &axpy25(y, h / 2.0, &k1y),
        &axpy5(z, h / 2.0, &k1z),
        l,
        side[1],
    );
    let (k3x, k3y, k3z) = aug(
        f,
        &axpy5(x, h / 2.0, &k2x),
        &axpy25(y, h / 2.0, &k2y),
        &axpy5(z, h / 2.0, &k2z),
        l,
        side[2],
    );
    let (k4x, k4y, k4z) = aug(
        f,
        &axpy5(x, h, &k3x),
        &axpy25(y, h, &k3y),
        &axpy5(z, h, &k3z),
        l,
        side[3],
    );
    let xn =
        std::array::from_fn(|i| x[i] + h / 6.0 * (k1x[i] + 2.0 * k2x[i] + 2.0 * k3x[i] + k4x[i]));
    let zn =
        std::array::from_fn(|i| z[i] + h / 6.0 * (k1z[i] + 2.0 * k2z[i] + 2.0 * k3z[i] + k4z[i]));
    let yn = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            y[i][j] + h / 6.0 * (k1y[i][j] + 2.0 * k2y[i][j] + 2.0 * k3y[i][j] + k4y[i][j])
        })
    });
    (xn, yn, zn)
}

/// One RK4 step of the state alone.
fn rk4_state<F: Field>(f: &F, x: &[f64; 5], l: f64, h: f64) -> [f64; 5] {
    let k1 = f.rhs(x, l);
    let k2 = f.rhs(&axpy5(x, h / 2.0, &k1), l);
    let k3 = f.rhs(&axpy5(x, h / 2.0, &k2), l);
    let k4 = f.rhs(&axpy5(x, h, &k3), l);
    std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// The first kink of `kinks` strictly between a and b, nearest to a.
fn kink_between(kinks: &[f64], a: f64, b: f64) -> Option<f64> {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    let mut best: Option<f64> = None;
    for &k in kinks {
        if k > lo && k < hi && best.map_or(true, |x| (k - a).abs() < (x - a).abs()) {
            best = Some(k);
        }
    }
    best
}

/// Integrate one segment of duration `t` from `x0` with `n` RK4 steps, with the
/// variational equations. A step over a kink of the field (a table breakpoint
/// in the state [`Field::kinks`] names) is split where it meets it (the linear
/// interpolant of that state, then one secant correction of the split), so
/// that RK4 keeps its order there: the Jacobian jumps, f does not, so the flow
/// stays C1 and the split costs no saltation term. The split step's stages take
/// the Jacobian on the near side of the kink and the next step's first stage on
/// the far side, so that the variational equations stay the derivative of the
/// flow (the stage weight times the jump otherwise: errors of 1e-2 on the F-16).
/// None when a value becomes non-finite or the kinks need more than 4 n steps.
pub fn flow<F: Field>(f: &F, x0: &[f64; 5], lambda: f64, t: f64, n: usize) -> Option<Segment> {
    integrate(f, x0, lambda, t, n, true)
}

/// [`flow`] without the variational equations (`y` and `z` stay the identity
/// and zero): the same steps and the same end point, about a quarter of the work.
pub fn flow_state<F: Field>(
    f: &F,
    x0: &[f64; 5],
    lambda: f64,
    t: f64,
    n: usize,
) -> Option<Segment> {
    integrate(f, x0, lambda, t, n, false)
}

fn integrate<F: Field>(
    f: &F,
    x0: &[f64; 5],
    lambda: f64,
    t: f64,
    n: usize,
    variational: bool,
) -> Option<Segment> {
    let n = n.max(1);
    let h = t / n as f64;
    let mut x = *x0;
    let mut y: Mat5 = std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
    let mut z = [0.0; 5];
    let (mut lo, mut hi) = (x, x);
    let (ks, kinks) = f.kinks();
    let ks = ks.min(4);
    let mut done = 0.0;
    let mut steps = 0usize;
    // the side of the kink just landed on, for the next step's first stage
    let mut after: Option<Side> = None;
    while done < t {
        steps += 1;
        if steps > 4 * n + 8 {
            return None;
        }
        let hs = h.min(t - done);
        let last = hs == t - done;
        let first = [after, None, None, None];
        let step = |h: f64, sides: [Option<Side>; 4]| {
            if variational {
                rk4(f, &x, &y, &z, lambda, h, sides)
            } else {
                (rk4_state(f, &x, lambda, h), y, z)
            }
        };
        let (mut xn, mut yn, mut zn) = step(hs, first);
        let mut taken = hs;
        after = None;
        if let Some(k) = kink_between(kinks, x[ks], xn[ks]) {
            let th = (k - x[ks]) / (xn[ks] - x[ks]);
            if th > 1e-3 && th < 1.0 - 1e-3 {
                let sign = if xn[ks] > x[ks] { 1.0 } else { -1.0 };
                let near = Some(Side {
                    state: ks,
                    kink: k,
                    sign: -sign,
                });
                let sides = [first[0], near, near, near];
                // two secant steps on the landing point's distance from the kink
                let mut tk = th * hs;
                for _ in 0..2 {
                    let land = rk4_state(f, &x, lambda, tk);
                    let rate = (land[ks] - x[ks]) / tk;
                    let tc = tk - (land[ks] - k) / rate;
                    if !(tc.is_finite() && tc > 1e-3 * hs && tc < (1.0 - 1e-3) * hs) {
                        break;
                    }
                    tk = tc;
                }
                taken = tk;
                (xn, yn, zn) = step(taken, sides);
                after = Some(Side {
                    state: ks,
                    kink: k,
                    sign,
                });
            }
        }
        (x, y, z) = (xn, yn, zn);
        done = if last && taken == hs { t } else { done + taken };
        for i in 0..5 {
            lo[i] = lo[i].min(x[i]);
            hi[i] = hi[i].max(x[i]);
        }
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    if !(y.iter().flatten().all(|v| v.is_finite()) && z.iter().all(|v| v.is_finite())) {
        return None;
    }
    Some(Segment { x, y, z, lo, hi })
}

/// The phase condition <x_0 - x_ref, d_ref> = 0.
#[derive(Debug, Clone, Copy)]
pub struct Phase {
    pub x_ref: [f64; 5],
    pub d_ref: [f64; 5],
}

/// The last equation: arclength or fixed control.
pub enum Closure<'a> {
    /// <W (X - prev), tau> = ds with the weights `w`.
    Arclength {
        prev: &'a DVector<f64>,
        tau: &'a DVector<f64>,
        w: &'a DVector<f64>,
        ds: f64,
    },
    /// lambda = the value in X (its row is e_lambda, residual 0).
    FixedLambda,
}

/// Residual, Jacobian and segments at X.
pub struct System {
    pub r: DVector<f64>,
    pub j: DMatrix<f64>,
    pub segs: Vec<Segment>,
}

/// Evaluate the shooting system at `xv`.
pub fn system<F: Field>(
    f: &F,
    mesh: &Mesh,
    xv: &DVector<f64>,
    ph: &Phase,
    cl: &Closure,
) -> Option<System> {
    let m = mesh.segments;
    let n = mesh.unknowns();
    let t = xv[5 * m];
    let l = xv[5 * m + 1];
    if !(t.is_finite() && t > 0.0) {
        return None;
    }
    let mut r = DVector::zeros(n);
    let mut j = DMatrix::zeros(n, n);
    let mut segs = Vec::with_capacity(m);
    for i in 0..m {
        let x0: [f64; 5] = std::array::from_fn(|k| xv[5 * i + k]);
        let s = flow(f, &x0, l, t / m as f64, mesh.steps)?;
        let nxt = (i + 1) % m;
        let fe = f.rhs(&s.x, l);
        for a in 0..5 {
            r[5 * i + a] = s.x[a] - xv[5 * nxt + a];
            for b in 0..5 {
                j[(5 * i + a, 5 * i + b)] += s.y[a][b];
            }
            j[(5 * i + a, 5 * nxt + a)] -= 1.0;
            j[(5 * i + a, 5 * m)] = fe[a] / m as f64;
            j[(5 * i + a, 5 * m + 1)] = s.z[a];
        }
        segs.push(s);
    }
    let pr = 5 * m;
    r[pr] = (0..5).map(|k| (xv[k] - ph.x_ref[k]) * ph.d_ref[k]).sum();
    for k in 0..5 {
        j[(pr, k)] = ph.d_ref[k];
    }
    let ar = pr + 1;
    match cl {
        Closure::Arclength { prev, tau, w, ds } => {
            let mut s = 0.0;
            for k in 0..n {
                s += w[k] * (xv[k] - prev[k]) * tau[k];
                j[(ar, k)] = w[k] * tau[k];
            }
            r[ar] = s - ds;
        }
        Closure::FixedLambda => {
            j[(ar, n - 1)] = 1.0;
        }
    }
    Some(System { r, j, segs })
}

/// Result of a converged corrector.
pub struct Converged {
    pub x: DVector<f64>,
    /// The system at the last iterate before `x` (within the tolerance of it:
    /// Newton converges quadratically, so its segments, Jacobian and extremes
    /// are those of `x` to that accuracy, and no extra integration is needed).
    pub sys: System,
    pub iterations: usize,
}

/// Newton on the shooting system from `x0`. `tol` bounds the last update
/// (infinity norm) and, times 1e3, the residual it was computed from.
pub fn newton<F: Field>(
    f: &F,
    mesh: &Mesh,
    x0: DVector<f64>,
    ph: &Phase,
    cl: &Closure,
    tol: f64,
    max_iter: usize,
) -> Option<Converged> {
    let mut x = x0;
    for it in 0..max_iter {
        let sys = system(f, mesh, &x, ph, cl)?;
        let dx = sys.j.clone().lu().solve(&sys.r)?;
        if !dx.iter().all(|v| v.is_finite()) {
            return None;
        }
        x -= &dx;
        let scale = 1.0 + x.amax();
        if dx.amax() <= tol * scale && sys.r.amax() <= 1e3 * tol * scale {
            return Some(Converged {
                x,
                sys,
                iterations: it + 1,
            });
        }
    }
    None
}

/// Unit tangent (in the W norm) of the solution curve at a converged point,
/// oriented along `prev_tau`: the null vector of the matching and phase rows.
pub fn tangent(sys: &System, prev_tau: &DVector<f64>, w: &DVector<f64>) -> Option<DVector<f64>> {
    let n = sys.j.nrows();
    let mut a = sys.j.clone();
    for k in 0..n {
        a[(n - 1, k)] = w[k] * prev_tau[k];
    }
    let mut rhs = DVector::zeros(n);
    rhs[n - 1] = 1.0;
    let t = a.lu().solve(&rhs)?;
    let norm = t
        .iter()
        .zip(w.iter())
        .map(|(v, wk)| wk * v * v)
        .sum::<f64>()
        .sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    Some(t / norm)
}

/// Monodromy matrix Y_{M-1} ... Y_0 (from x_0 around the orbit).
pub fn monodromy(segs: &[Segment]) -> Mat5 {
    let mut p: Mat5 = std::array::from_fn(|i| std::array::from_fn(|j| f64::from(u8::from(i == j))));
    for s in segs {
        p = matmul(&s.y, &p);
    }
    p
}

/// Monodromy matrix by central differences of the discrete map (the M segments
/// from `x0` in turn). Where RK4 steps cross table breakpoints the variational
/// equations are only O(h) accurate derivatives of the discrete map (their
/// trivial multiplier misses 1 by up to 0.1 on the F-16), while the map itself
/// is smooth enough for differences to give it to about 1e-5.
pub fn fd_monodromy<F: Field>(
    f: &F,
    mesh: &Mesh,
    x0: &[f64; 5],
    period: f64,
    lambda: f64,
) -> Option<Mat5> {
    let run = |x: [f64; 5]| -> Option<[f64; 5]> {
        let mut x = x;
        for _ in 0..mesh.segments {
            x = flow_state(f, &x, lambda, period / mesh.segments as f64, mesh.steps)?.x;
        }
        Some(x)
    };
    let mut m = [[0.0; 5]; 5];
    for j in 0..5 {
        let d = 1e-7 * (1.0 + x0[j].abs());
        let (mut a, mut b) = (*x0, *x0);
        a[j] += d;
        b[j] -= d;
        let (ya, yb) = (run(a)?, run(b)?);
        for i in 0..5 {
            m[i][j] = (ya[i] - yb[i]) / (2.0 * d);
        }
    }
    Some(m)
}

/// Eigenvalues (re, im) of a 5x5 matrix by nalgebra's real Schur form.
pub fn eigenvalues(a: &Mat5) -> Option<Vec<(f64, f64)>> {
    let m = Matrix5::from_fn(|i, j| a[i][j]);
    if !m.iter().all(|v| v.is_finite()) {
        return None;
    }
    let schur = m.try_schur(f64::EPSILON, 10_000)?;
    Some(
        schur
            .complex_eigenvalues()
            .iter()
            .map(|c| (c.re, c.im))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x' = A x with a fixed A and x'-dependence on lambda: checks the variational parts.
    struct Lin;
    impl Field for Lin {
        fn rhs(&self, x: &[f64; 5], l: f64) -> [f64; 5] {
            [
                -x[1] + 0.1 * x[0] * x[0],
                x[0] - 0.2 * x[1] + l,
                -x[2] + x[0] * x[1],
                -2.0 * x[3] + l * x[4],
                -0.5 * x[4] + x[2].sin(),
            ]
        }
        fn jac(&self, x: &[f64; 5], l: f64) -> Mat5 {
            [
                [0.2 * x[0], -1.0, 0.0, 0.0, 0.0],
                [1.0, -0.2, 0.0, 0.0, 0.0],
                [x[1], x[0], -1.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, -2.0, l],
                [0.0, 0.0, x[2].cos(), 0.0, -0.5],
            ]
        }
        fn d_lambda(&self, x: &[f64; 5], _l: f64) -> [f64; 5] {
            [0.0, 1.0, 0.0, x[4], 0.0]
        }
    }

    /// A rotation in (x0, x2) whose x2-column jumps at x2 = 0.1 (f continuous,
    /// the Jacobian not), as a table breakpoint in alpha does.
    struct Kinked;
    const KINKS: [f64; 1] = [0.1];
    impl Field for Kinked {
        fn rhs(&self, x: &[f64; 5], l: f64) -> [f64; 5] {
            let k = 3.0 * (x[2] - 0.1).max(0.0);
            [
                -x[2] - k + 0.1 * x[1],
                -x[1] + l * x[0],
                x[0] - 0.05 * x[2],
                -x[3] + x[2] * x[0],
                -0.3 * x[4] + k,
            ]
        }
        fn jac(&self, x: &[f64; 5], l: f64) -> Mat5 {
            let dk = if x[2] > 0.1 { 3.0 } else { 0.0 };
            [
                [0.0, 0.1, -1.0 - dk, 0.0, 0.0],
                [l, -1.0, 0.0, 0.0, 0.0],
                [1.0, 0.0, -0.05, 0.0, 0.0],
                [x[2], 0.0, x[0], -1.0, 0.0],
                [0.0, 0.0, dk, 0.0, -0.3],
            ]
        }
        fn d_lambda(&self, x: &[f64; 5], _l: f64) -> [f64; 5] {
            [0.0, x[0], 0.0, 0.0, 0.0]
        }
        fn kinks(&self) -> (usize, &[f64]) {
            (2, &KINKS)
        }
    }

    #[test]
    fn variational_equations_stay_the_derivative_across_a_kink() {
        // the orbit crosses x2 = 0.1 several times; the stages taken on the
        // wrong side of it once gave errors of the order of h times the jump
        let x0 = [0.4, 0.1, 0.0, 0.2, 0.1];
        let (l, t, n) = (0.5, 6.0, 150);
        let s = flow(&Kinked, &x0, l, t, n).unwrap();
        let st = flow_state(&Kinked, &x0, l, t, n).unwrap();
        assert_eq!(s.x, st.x, "the state-only flow takes the same steps");
        let h = 1e-6;
        let mut worst = 0.0f64;
        for j in 0..5 {
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += h;
            xm[j] -= h;
            let (a, b) = (
                flow_state(&Kinked, &xp, l, t, n).unwrap(),
                flow_state(&Kinked, &xm, l, t, n).unwrap(),
            );
            for i in 0..5 {
                let fd = (a.x[i] - b.x[i]) / (2.0 * h);
                worst = worst.max((fd - s.y[i][j]).abs() / (1.0 + fd.abs()));
            }
        }
        assert!(worst < 1e-6, "worst relative error of Y {worst:.3e}");
    }

    #[test]
    fn variational_equations_match_finite_differences_of_the_flow() {
        let x0 = [0.3, -0.2, 0.1, 0.4, -0.3];
        let (l, t, n) = (0.7, 1.3, 50);
        let s = flow(&Lin, &x0, l, t, n).unwrap();
        let h = 1e-6;
        for j in 0..5 {
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += h;
            xm[j] -= h;
            let (a, b) = (
                flow(&Lin, &xp, l, t, n).unwrap(),
                flow(&Lin, &xm, l, t, n).unwrap(),
            );
            for i in 0..5 {
                let fd = (a.x[i] - b.x[i]) / (2.0 * h);
                assert!(
                    (fd - s.y[i][j]).abs() < 1e-8,
                    "Y[{i}][{j}] {} vs {fd}",
                    s.y[i][j]
                );
            }
        }
        let (a, b) = (
            flow(&Lin, &x0, l + h, t, n).unwrap(),
            flow(&Lin, &x0, l - h, t, n).unwrap(),
        );
        for i in 0..5 {
            let fd = (a.x[i] - b.x[i]) / (2.0 * h);
            assert!((fd - s.z[i]).abs() < 1e-8, "z[{i}] {} vs {fd}", s.z[i]);
        }
    }
}
