//! Pseudo-arclength continuation of PSS in one control (Keller's method).
//!
//! Unknowns y = (r, q, alpha, beta, p, lambda) with lambda the swept control
//! (rad). The curve F(y) = 0 (the five PSS equations) is followed in scaled
//! coordinates z = y / SCALE so that a unit step means about one degree of
//! alpha, beta or control, or 0.1 rad/s of a rate. Turning points (folds) in
//! lambda are passed without special treatment: that is the point of
//! arclength parametrisation.

use crate::model::equations::{jacobian_at, pss_residual_at, JacobianKind};
use crate::model::{CoeffSource, Coeffs, Controls, FastCoeffs, Model, ModelOptions, State5, DEG};
use crate::pss::solve::{residuals_at, scaled_residual_from};
use nalgebra::{Matrix5, Matrix6, SMatrix, Vector5, Vector6};
use serde::{Deserialize, Serialize};

/// Which control is swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Swept {
    #[default]
    Aileron,
    Elevator,
    Rudder,
}

/// Scale of each unknown (r, q, alpha, beta, p, lambda).
pub const SCALE: [f64; 6] = [0.1, 0.1, DEG, DEG, 0.1, DEG];

/// The problem: model, options, fixed controls and the swept one.
#[derive(Clone, Copy)]
pub struct Problem<'a> {
    pub model: &'a Model,
    pub opts: &'a ModelOptions,
    pub base: Controls,
    pub swept: Swept,
    /// The model's curves in fast form (same values), when the caller has them.
    pub fast: Option<&'a FastCoeffs>,
}

/// Why a traced path ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PathEnd {
    /// Reached the end of the swept range.
    ControlLimit,
    /// Left the alpha range.
    AlphaLimit,
    /// |p| exceeded the search limit.
    RollRateLimit,
    /// Came back to its start: a closed curve.
    Closed,
    /// The corrector failed even at the smallest step.
    StepTooSmall,
    /// The step budget ran out.
    MaxSteps,
}

/// A traced path: points and unit tangents (scaled coordinates).
#[derive(Debug, Clone)]
pub struct Path {
    pub points: Vec<Vector6<f64>>,
    pub tangents: Vec<Vector6<f64>>,
    pub end: PathEnd,
}

/// Limits of a trace.
#[derive(Debug, Clone, Copy)]
pub struct Bounds {
    pub lambda: (f64, f64),
    pub alpha: (f64, f64),
    pub p_max: f64,
    /// Largest step (scaled units).
    pub h_max: f64,
    pub max_steps: usize,
}

impl<'a> Problem<'a> {
    pub fn controls(&self, lambda: f64) -> Controls {
        let mut u = self.base;
        match self.swept {
            Swept::Aileron => u.da_rad = lambda,
            Swept::Elevator => u.de_rad = lambda,
            Swept::Rudder => u.dr_rad = lambda,
        }
        u
    }

    pub fn lambda_of(&self, u: &Controls) -> f64 {
        match self.swept {
            Swept::Aileron => u.da_rad,
            Swept::Elevator => u.de_rad,
            Swept::Rudder => u.dr_rad,
        }
    }

    pub fn state(y: &Vector6<f64>) -> (State5, f64) {
        (State5::from_array([y[0], y[1], y[2], y[3], y[4]]), y[5])
    }

    pub fn pack(x: &State5, lambda: f64) -> Vector6<f64> {
        let a = x.to_array();
        Vector6::new(a[0], a[1], a[2], a[3], a[4], lambda)
    }

    /// The model's table breakpoints (precomputed with the fast form).
    pub fn kinks(&self) -> std::borrow::Cow<'a, [f64]> {
        match self.fast {
            Some(f) => std::borrow::Cow::Borrowed(f.breakpoints()),
            None => std::borrow::Cow::Owned(self.model.breakpoints()),
        }
    }

    /// Where the coefficients come from.
    pub fn src(&self) -> CoeffSource<'a> {
        CoeffSource {
            model: self.model,
            fast: self.fast,
        }
    }

    fn f(&self, y: &Vector6<f64>) -> Vector5<f64> {
        let (x, l) = Self::state(y);
        let c = self.src().coeffs(x.alpha);
        Vector5::from(pss_residual_at(self.model, self.opts, &c, &x, &self.controls(l)).0)
    }

    pub fn residual(&self, y: &Vector6<f64>) -> f64 {
        let (x, l) = Self::state(y);
        scaled_residual_from(&self.src(), self.opts, &x, &self.controls(l))
    }

    /// dF/dy (5 x 6): the PSS Jacobian and the control column.
    pub fn jac(&self, y: &Vector6<f64>) -> SMatrix<f64, 5, 6> {
        let (x, _) = Self::state(y);
        let (c, d) = self.src().coeffs_with_slopes(x.alpha);
        self.jac_with(y, &c, &d)
    }

    /// [`Problem::jac`] with the coefficients and slopes at y's alpha given.
    fn jac_with(&self, y: &Vector6<f64>, c: &Coeffs, d: &Coeffs) -> SMatrix<f64, 5, 6> {
        let (x, l) = Self::state(y);
        let u = self.controls(l);
        let j = jacobian_at(self.model, self.opts, c, d, &x, &u, JacobianKind::Pss);
        let col = match self.swept {
            Swept::Aileron => [c.n_da, 0.0, 0.0, c.y_da, c.l_da],
            Swept::Elevator => [0.0, c.m_de, c.z_de, 0.0, 0.0],
            Swept::Rudder => [c.n_dr, 0.0, 0.0, c.y_dr, c.l_dr],
        };
        SMatrix::<f64, 5, 6>::from_fn(|i, k| if k < 5 { j[i][k] } else { col[i] })
    }

    /// The Jacobian in scaled coordinates.
    fn jac_z(&self, y: &Vector6<f64>) -> SMatrix<f64, 5, 6> {
        let j = self.jac(y);
        Self::scale_jac(j)
    }

    fn scale_jac(mut j: SMatrix<f64, 5, 6>) -> SMatrix<f64, 5, 6> {
        for k in 0..6 {
            for i in 0..5 {
                j[(i, k)] *= SCALE[k];
            }
        }
        j
    }

    /// Unit tangent (scaled) at y, oriented along `prev`.
    pub fn tangent(&self, y: &Vector6<f64>, prev: &Vector6<f64>) -> Option<Vector6<f64>> {
        let j = self.jac_z(y);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<5, 6>(0, 0).copy_from(&j);
        m.fixed_view_mut::<1, 6>(5, 0).copy_from(&prev.transpose());
        let mut rhs = Vector6::zeros();
        rhs[5] = 1.0;
        let t = crate::linalg::solve_mat(&m, &rhs)?;
        let n = t.norm();
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        let t = t / n;
        Some(if t.dot(prev) < 0.0 { -t } else { t })
    }

    /// A tangent with no previous direction: the null vector of the 5x6
    /// Jacobian. With J of rank 5 it solves [J; e_k] t = e_6 for each unit
    /// vector e_k and keeps the shortest solution (the best conditioned: the
    /// null vector's largest component is k); where none is usable (J of
    /// lower rank) the eigenvector of J^T J with the smallest eigenvalue.
    pub fn initial_tangent(&self, y: &Vector6<f64>, lambda_dir: f64) -> Option<Vector6<f64>> {
        let j = self.jac_z(y);
        let mut best: Option<Vector6<f64>> = None;
        for k in 0..6 {
            let mut m = Matrix6::zeros();
            m.fixed_view_mut::<5, 6>(0, 0).copy_from(&j);
            m[(5, k)] = 1.0;
            let mut rhs = Vector6::zeros();
            rhs[5] = 1.0;
            if let Some(t) = crate::linalg::solve_mat(&m, &rhs) {
                if best.map_or(true, |b| t.norm() < b.norm()) {
                    best = Some(t);
                }
            }
        }
        // |t| <= sqrt(6) when k is the largest component; far above that the
        // solves were all ill-conditioned (a rank-deficient J)
        if let Some(t) = best.filter(|t| t.norm() < 1e6) {
            let t = t / t.norm();
            if (j * t).norm() <= 1e-9 * j.norm() {
                return Some(if t[5] * lambda_dir < 0.0 { -t } else { t });
            }
        }
        // null space of J (5x6): the eigenvector of J^T J with the smallest eigenvalue
        let jtj = j.transpose() * j;
        let eig = nalgebra::linalg::SymmetricEigen::try_new(jtj, f64::EPSILON, 10_000)?;
        let (imin, _) = eig
            .eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))?;
        let t: Vector6<f64> = eig.eigenvectors.column(imin).into_owned();
        let t = t / t.norm();
        Some(if t[5] * lambda_dir < 0.0 { -t } else { t })
    }

    /// Newton corrector from `zp` on F = 0 and t . (z - zp) = c. Returns y.
    pub fn correct(&self, zp: &Vector6<f64>, t: &Vector6<f64>) -> Option<(Vector6<f64>, usize)> {
        let mut z = *zp;
        let mut last_step = f64::INFINITY;
        for it in 0..10 {
            let y = unscale(&z);
            // one coefficient evaluation for the residual and the Jacobian
            let (x, l) = Self::state(&y);
            let u = self.controls(l);
            let (c, d) = self.src().coeffs_with_slopes(x.alpha);
            let (f, res) = residuals_at(self.model, self.opts, &c, &x, &u);
            let f = Vector5::from(f);
            if f.iter().any(|v| !v.is_finite()) {
                return None;
            }
            // Newton converges quadratically here: after a step under 1e-6 the
            // next is ~1e-12, below the 1e-11 that ends the loop, so the point
            // is accepted on its residual without it (counted as that step).
            if last_step < 1e-6 && res < 1e-10 {
                return Some((y, it + 1));
            }
            let j = Self::scale_jac(self.jac_with(&y, &c, &d));
            let mut m = Matrix6::zeros();
            m.fixed_view_mut::<5, 6>(0, 0).copy_from(&j);
            m.fixed_view_mut::<1, 6>(5, 0).copy_from(&t.transpose());
            let mut rhs = Vector6::zeros();
            for i in 0..5 {
                rhs[i] = -f[i];
            }
            rhs[5] = -t.dot(&(z - zp));
            let dz = crate::linalg::solve_mat(&m, &rhs)?;
            z += dz;
            last_step = dz.norm();
            if last_step < 1e-11 {
                let y = unscale(&z);
                if self.residual(&y) < 1e-10 {
                    return Some((y, it + 1));
                }
            }
        }
        let y = unscale(&z);
        if self.residual(&y) < 1e-10 {
            Some((y, 10))
        } else {
            None
        }
    }

    /// Solve F(x, lambda) = 0 for x at fixed lambda (Newton, 5x5), from `y0`.
    pub fn solve_at_lambda(&self, y0: &Vector6<f64>, lambda: f64) -> Option<Vector6<f64>> {
        let mut y = *y0;
        y[5] = lambda;
        for _ in 0..30 {
            let f = self.f(&y);
            if self.residual(&y) < 1e-12 {
                return Some(y);
            }
            let (x, l) = Self::state(&y);
            let (c, d) = self.src().coeffs_with_slopes(x.alpha);
            let j = jacobian_at(
                self.model,
                self.opts,
                &c,
                &d,
                &x,
                &self.controls(l),
                JacobianKind::Pss,
            );
            let jm = Matrix5::from_fn(|i, k| j[i][k]);
            let dx = crate::linalg::solve_mat(&jm, &(-f))?;
            if dx.iter().any(|v| !v.is_finite()) {
                return None;
            }
            for k in 0..5 {
                y[k] += dx[k];
            }
            if dx.amax() < 1e-15 {
                break;
            }
        }
        (self.residual(&y) < 1e-9).then_some(y)
    }

    /// Follow the curve from `y0` with initial tangent `t0` until a bound is hit.
    ///
    /// The curve is smooth between table breakpoints and has a corner on each
    /// (the coefficients are piecewise linear in alpha), where it may even turn
    /// back in the control (a fold on the breakpoint). So no step crosses a
    /// breakpoint: a step that would is cut to land on it (the corrector on the
    /// hyperplane alpha = breakpoint), and the path leaves it with the tangent
    /// of the far side's piece; a step from a breakpoint must end on that side.
    /// The turn and distance checks then only ever see smooth pieces.
    pub fn trace(&self, y0: Vector6<f64>, t0: Vector6<f64>, b: &Bounds) -> Path {
        let mut pts = vec![y0];
        let mut tans = vec![t0];
        let h_min = 1e-7;
        let mut h = (0.25 * b.h_max).min(b.h_max);
        let mut end = PathEnd::MaxSteps;
        let z0 = scale(&y0);
        let mut travelled = 0.0;
        let mut corner_restarts = 0;
        let kinks: Vec<f64> = self
            .kinks()
            .iter()
            .copied()
            .filter(|k| *k > b.alpha.0 && *k < b.alpha.1)
            .collect();
        for _ in 0..b.max_steps {
            let (y, t) = match (pts.last(), tans.last()) {
                (Some(y), Some(t)) => (*y, *t),
                _ => break,
            };
            let z = scale(&y);
            let zp = z + t * h;
            // the breakpoint y sits on (just landed there), left into side sign(t_alpha)
            let on = kinks.iter().copied().find(|k| (k - y[2]).abs() < 1e-9);
            let step = 'step: {
                let yp = unscale(&zp);
                if let Some(k) = kink_between(&kinks, y[2], yp[2]) {
                    break 'step self.land_on_kink(&y, &t, &yp, k);
                }
                let Some((yn, it)) = self.correct(&zp, &t) else {
                    break 'step None;
                };
                // from a breakpoint: never back across it (onto the incoming piece)
                if on.is_some_and(|k| t[2].abs() > 1e-6 && (yn[2] - k) * t[2] < -1e-12) {
                    break 'step None;
                }
                if let Some(k) = kink_between(&kinks, y[2], yn[2]) {
                    break 'step self.land_on_kink(&y, &t, &yn, k);
                }
                let Some(tn) = self.tangent(&yn, &t) else {
                    break 'step None;
                };
                // A sharp turn means the corrector jumped to another branch: refuse.
                // With small steps a turn is a kink of the interpolant (one not at a
                // listed breakpoint): orient by the secant.
                let sec = scale(&yn) - z;
                let small = h < 2e-2;
                let tn = if small && tn.dot(&sec) < 0.0 { -tn } else { tn };
                let turn_ok = tn.dot(&t) > 0.94 || (small && tn.dot(&sec) > 0.0);
                (turn_ok && sec.norm() < 2.0 * h + 1e-12).then_some((yn, tn, it, false))
            };
            let Some((yn, tn, it, landed)) = step else {
                h *= 0.5;
                if h < h_min {
                    // Stalled on a table breakpoint: the curve has a corner there and
                    // may turn back sharply (a turning point at the kink). Restart on
                    // the far side with the tangent of that side's smooth piece.
                    if corner_restarts < 20 {
                        if let Some(tk) = self.tangent_across_kink(&y, &t) {
                            corner_restarts += 1;
                            if let Some(last) = tans.last_mut() {
                                *last = tk;
                            }
                            h = 1e-4;
                            continue;
                        }
                    }
                    end = PathEnd::StepTooSmall;
                    break;
                }
                continue;
            };
            // bounds
            let (lo, hi) = b.lambda;
            if yn[5] < lo || yn[5] > hi {
                let lb = if yn[5] < lo { lo } else { hi };
                let w = (lb - y[5]) / (yn[5] - y[5]);
                let guess = y + (yn - y) * w;
                // (a path that starts on the limit is already there: no second copy)
                if y[5] != lb {
                    if let Some(ye) = self.solve_at_lambda(&guess, lb) {
                        if let Some(te) = self.tangent(&ye, &t) {
                            pts.push(ye);
                            tans.push(te);
                        }
                    }
                }
                end = PathEnd::ControlLimit;
                break;
            }
            if yn[2] < b.alpha.0 || yn[2] > b.alpha.1 {
                let bound = yn[2].clamp(b.alpha.0, b.alpha.1);
                if let Some(e) = self.crossing(&y, &yn, &t, 2, bound) {
                    pts.push(e.0);
                    tans.push(e.1);
                }
                end = PathEnd::AlphaLimit;
                break;
            }
            if yn[4].abs() > b.p_max {
                if let Some(e) = self.crossing(&y, &yn, &t, 4, b.p_max.copysign(yn[4])) {
                    pts.push(e.0);
                    tans.push(e.1);
                }
                end = PathEnd::RollRateLimit;
                break;
            }
            travelled += (scale(&yn) - z).norm();
            pts.push(yn);
            tans.push(tn);
            if travelled > 4.0 * b.h_max && (scale(&yn) - z0).norm() < 0.75 * h {
                end = PathEnd::Closed;
                break;
            }
            // Step control by the corrector's iterations, the turn of the tangent
            // and how far the corrector moved off the predictor: the step grows
            // only where the curve is nearly straight (under ~6 deg of turn) and
            // the corrector converged fast (the longest step is then about 1 deg
            // of alpha or control), and shrinks where the curve bends (over
            // ~11 deg), so plotted curves stay smooth and close branches of the
            // F-16 are not bridged (tests/branch.rs: the sweeps where
            // longer steps once did, and a dense resampling of the curves).
            let bend = tn.dot(&t);
            let off = (scale(&yn) - zp).norm() / h;
            h = if landed {
                h
            } else if it <= 3 && bend > 0.995 && off < 0.05 {
                (h * 1.6).min(b.h_max)
            } else if it >= 5 || bend < 0.98 || off > 0.2 {
                h * 0.6
            } else {
                h
            };
        }
        Path {
            points: pts,
            tangents: tans,
            end,
        }
    }

    /// The point of the curve between the points `y` and `yn` (tangent `t` at
    /// `y`) where unknown `k` equals `v`, and its tangent: so that a path ending
    /// at the alpha or roll-rate limit reaches it instead of stopping up to a
    /// step short.
    fn crossing(
        &self,
        y: &Vector6<f64>,
        yn: &Vector6<f64>,
        t: &Vector6<f64>,
        k: usize,
        v: f64,
    ) -> Option<(Vector6<f64>, Vector6<f64>)> {
        let (ye, _) = self.crossing_point(y, yn, k, v)?;
        self.tangent(&ye, t).map(|te| (ye, te))
    }

    /// The corrector on the hyperplane y_k = v from the chord y-yn's point
    /// there; it must be this chord's crossing, not another branch's.
    fn crossing_point(
        &self,
        y: &Vector6<f64>,
        yn: &Vector6<f64>,
        k: usize,
        v: f64,
    ) -> Option<(Vector6<f64>, usize)> {
        let w = (v - y[k]) / (yn[k] - y[k]);
        if !(w.is_finite() && (0.0..=1.0).contains(&w)) {
            return None;
        }
        let mut zp = scale(&(y + (yn - y) * w));
        zp[k] = v / SCALE[k];
        let mut e = Vector6::zeros();
        e[k] = 1.0;
        let (ye, it) = self.correct(&zp, &e)?;
        let reach = (scale(yn) - scale(y)).norm();
        ((scale(&ye) - scale(y)).norm() <= 1.5 * reach + 1e-9).then_some((ye, it))
    }

    /// The step from `y` (tangent `t`) towards `target` cut at the breakpoint
    /// `k` between them: the curve's point on alpha = k, still on y's smooth
    /// piece (the chord from y turns less than about 37 deg from t), with the
    /// tangent of the piece beyond the breakpoint.
    fn land_on_kink(
        &self,
        y: &Vector6<f64>,
        t: &Vector6<f64>,
        target: &Vector6<f64>,
        k: f64,
    ) -> Option<(Vector6<f64>, Vector6<f64>, usize, bool)> {
        let (ye, it) = self.crossing_point(y, target, 2, k)?;
        let sec = scale(&ye) - scale(y);
        if sec.dot(t) <= 0.8 * sec.norm() {
            return None;
        }
        let tk = self
            .tangent_across_kink(&ye, t)
            .or_else(|| self.tangent(&ye, t))?;
        Some((ye, tk, it, true))
    }

    /// The unit tangent at `y` of the curve's piece towards the point `other`
    /// (its neighbour on the path), oriented along `travel`, the chord between
    /// them in the path's order, when y is on a table breakpoint (where the two
    /// sides' tangents differ); elsewhere `stored`, y's tangent along the path.
    pub fn side_tangent(
        &self,
        kinks: &[f64],
        y: &Vector6<f64>,
        other: &Vector6<f64>,
        travel: &Vector6<f64>,
        stored: &Vector6<f64>,
    ) -> Vector6<f64> {
        if other[2] == y[2] || !kinks.iter().any(|k| (k - y[2]).abs() < 1e-9) {
            return *stored;
        }
        let mut probe = *y;
        probe[2] += (other[2] - y[2]).signum() * 1e-9;
        self.tangent(&probe, travel).unwrap_or(*stored)
    }

    /// At a point on a table breakpoint, the unit tangent of the smooth piece on
    /// the far side of the breakpoint (in the direction `t` was crossing it),
    /// oriented to move away from the breakpoint into that side.
    fn tangent_across_kink(&self, y: &Vector6<f64>, t: &Vector6<f64>) -> Option<Vector6<f64>> {
        let a = y[2];
        let on_kink = self.kinks().iter().any(|k| (k - a).abs() < 1e-7);
        if !on_kink || t[2] == 0.0 {
            return None;
        }
        let side = t[2].signum();
        let mut probe = *y;
        probe[2] += side * 1e-8;
        let tk = self.initial_tangent(&probe, 1.0)?;
        let tk = if tk[2] * side < 0.0 { -tk } else { tk };
        // it must not simply retrace the incoming piece
        (tk.dot(t) > -0.999).then_some(tk)
    }

    /// Bisection along the curve from `y` (tangent `t`) over arclength (0, len]
    /// for the first point where `pred` differs from its value at 0; every trial
    /// point is corrected onto the curve.
    pub fn bisect_along(
        &self,
        y: &Vector6<f64>,
        t: &Vector6<f64>,
        len: f64,
        pred: &mut dyn FnMut(&Vector6<f64>) -> Option<bool>,
    ) -> Option<Vector6<f64>> {
        let (mut a, mut b) = (0.0, len);
        let mut best = None;
        for _ in 0..60 {
            if b - a < 1e-10 {
                break;
            }
            let m = 0.5 * (a + b);
            let ym = self.point_at(y, t, m)?;
            if pred(&ym)? {
                b = m;
                best = Some(ym);
            } else {
                a = m;
            }
        }
        best.or_else(|| self.point_at(y, t, b))
    }

    /// The point at arclength `sigma` from `y` along `t` (scaled), on the curve.
    pub fn point_at(&self, y: &Vector6<f64>, t: &Vector6<f64>, sigma: f64) -> Option<Vector6<f64>> {
        let zp = scale(y) + t * sigma;
        self.correct(&zp, t).map(|r| r.0)
    }
}

/// The breakpoint nearest to `a0` strictly between `a0` and `a1` (one that
/// `a0` sits on does not count).
fn kink_between(kinks: &[f64], a0: f64, a1: f64) -> Option<f64> {
    kinks
        .iter()
        .copied()
        .filter(|k| (k - a0).abs() > 1e-9 && (k - a0) * (a1 - k) > 0.0)
        .min_by(|x, y| (x - a0).abs().total_cmp(&(y - a0).abs()))
}

pub fn scale(y: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| y[i] / SCALE[i])
}

pub fn unscale(z: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| z[i] * SCALE[i])
}
