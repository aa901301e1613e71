//! The PSS equations in two controls, and the extended systems whose
//! solutions are the boundaries of the maps:
//!
//! - smooth fold: F(x, c1, c2) = 0 and g = 0, with g the minimally augmented
//!   (bordered) test function of F_x: [F_x b; c^T 0] [v; g] = [0; 1], zero
//!   exactly where F_x is singular (b, c: approximate left/right null vectors,
//!   fixed during one Newton solve);
//! - corner fold: F = 0 and alpha = a table breakpoint, valid where the
//!   solution curve at fixed c2, parametrised by alpha, has c1-slopes of
//!   opposite sign on the two sides (linear tables put folds at kinks);
//! - Hopf: F = 0 and det(2A (.) I) = 0 (bialternate product of the stability
//!   matrix A; its eigenvalues are the pairwise sums lambda_i + lambda_j),
//!   accepted only where a complex pair (not a real pair +-lambda) is on the
//!   imaginary axis.
//!
//! Unknowns y = (r, q, alpha, beta, p, c1, c2), radians, scaled by `SC7` for
//! the linear algebra. Each extended system has 6 equations; with one control
//! fixed (the local parameter of the tracer) or a pseudo-arclength equation
//! it is square.

use crate::branch::continuation::SCALE;
use crate::branch::Swept;
use crate::model::equations::{jacobian, pss_residual, JacobianKind};
use crate::model::{Controls, Model, ModelOptions, State5, DEG};
use crate::pss::solve::scaled_residual;
use crate::pss::stability::{eig5, StabilityOptions};
use nalgebra::{DMatrix, DVector, Matrix5, Matrix6, SMatrix, SVector, Vector5, Vector6};

pub type Vector7 = SVector<f64, 7>;

/// Scale of each unknown (r, q, alpha, beta, p, c1, c2): about one degree or 0.1 rad/s.
pub const SC7: [f64; 7] = [SCALE[0], SCALE[1], SCALE[2], SCALE[3], SCALE[4], DEG, DEG];

pub fn scale7(y: &Vector7) -> Vector7 {
    Vector7::from_fn(|i, _| y[i] / SC7[i])
}

pub fn unscale7(z: &Vector7) -> Vector7 {
    Vector7::from_fn(|i, _| z[i] * SC7[i])
}

/// Which extended condition a boundary point satisfies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// det(F_x) = 0 (bordered test function).
    SmoothFold,
    /// alpha sits on this table breakpoint (radians) and the curve turns there.
    CornerFold(f64),
    /// A complex pair of the stability matrix on the imaginary axis.
    Hopf,
}

/// The two-control problem.
pub struct Sys<'a> {
    pub model: &'a Model,
    pub opts: &'a ModelOptions,
    pub base: Controls,
    pub c1: Swept,
    pub c2: Swept,
    pub stab: StabilityOptions,
    pub breakpoints: Vec<f64>,
}

pub fn set_control(u: &mut Controls, s: Swept, v: f64) {
    match s {
        Swept::Aileron => u.da_rad = v,
        Swept::Elevator => u.de_rad = v,
        Swept::Rudder => u.dr_rad = v,
    }
}

pub fn get_control(u: &Controls, s: Swept) -> f64 {
    match s {
        Swept::Aileron => u.da_rad,
        Swept::Elevator => u.de_rad,
        Swept::Rudder => u.dr_rad,
    }
}

pub fn state_of(y: &Vector7) -> State5 {
    State5::from_array([y[0], y[1], y[2], y[3], y[4]])
}

pub fn pack7(x: &State5, c1: f64, c2: f64) -> Vector7 {
    let a = x.to_array();
    Vector7::from_column_slice(&[a[0], a[1], a[2], a[3], a[4], c1, c2])
}

/// What closes the extended system (6 equations, 7 unknowns).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Hold {
    /// `y[k]` fixed: 5 = c1, 6 = c2.
    Control(usize),
    /// Pseudo-arclength: t . (z - z_guess) = 0, t a unit tangent in scaled coordinates.
    Arclength(Vector7),
}

/// Result of one Newton solve.
#[derive(Debug, Clone)]
pub struct Solved {
    pub y: Vector7,
    pub mode: Mode,
    pub iterations: usize,
}

impl<'a> Sys<'a> {
    pub fn controls(&self, y: &Vector7) -> Controls {
        let mut u = self.base;
        set_control(&mut u, self.c1, y[5]);
        set_control(&mut u, self.c2, y[6]);
        u
    }

    pub fn f(&self, y: &Vector7) -> Vector5<f64> {
        Vector5::from(pss_residual(
            self.model,
            self.opts,
            &state_of(y),
            &self.controls(y),
        ))
    }

    pub fn residual(&self, y: &Vector7) -> f64 {
        scaled_residual(self.model, self.opts, &state_of(y), &self.controls(y))
    }

    fn control_column(&self, alpha: f64, s: Swept) -> [f64; 5] {
        let c = self.model.coeffs(alpha);
        match s {
            Swept::Aileron => [c.n_da, 0.0, 0.0, c.y_da, c.l_da],
            Swept::Elevator => [0.0, c.m_de, c.z_de, 0.0, 0.0],
            Swept::Rudder => [c.n_dr, 0.0, 0.0, c.y_dr, c.l_dr],
        }
    }

    /// dF/dy (5 x 7), scaled columns. `alpha_eval` replaces alpha in the
    /// coefficient evaluation (one-sided Jacobians at a breakpoint).
    pub fn jac7_scaled(&self, y: &Vector7, alpha_eval: Option<f64>) -> SMatrix<f64, 5, 7> {
        let mut x = state_of(y);
        if let Some(a) = alpha_eval {
            x.alpha = a;
        }
        let u = self.controls(y);
        let j = jacobian(self.model, self.opts, &x, &u, JacobianKind::Pss);
        let k1 = self.control_column(x.alpha, self.c1);
        let k2 = self.control_column(x.alpha, self.c2);
        SMatrix::<f64, 5, 7>::from_fn(|i, k| {
            let v = match k {
                0..=4 => j[i][k],
                5 => k1[i],
                _ => k2[i],
            };
            v * SC7[k]
        })
    }

    /// Scaled F_x (5 x 5).
    fn fx_scaled(&self, y: &Vector7) -> Matrix5<f64> {
        let j = self.jac7_scaled(y, None);
        Matrix5::from_fn(|i, k| j[(i, k)])
    }

    /// Approximate right (v) and left (w) null vectors of F_x at y (SVD).
    pub fn null_vectors(&self, y: &Vector7) -> Option<(Vector5<f64>, Vector5<f64>)> {
        let m = self.fx_scaled(y);
        let svd = nalgebra::linalg::SVD::try_new(m, true, true, f64::EPSILON, 1000)?;
        let (imin, _) = svd
            .singular_values
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))?;
        let u = svd.u?;
        let vt = svd.v_t?;
        let w: Vector5<f64> = u.column(imin).into_owned();
        let v: Vector5<f64> = vt.row(imin).transpose();
        Some((v, w))
    }

    /// Bordered test function g at y with borders b (column) and c (row).
    fn fold_g(&self, y: &Vector7, b: &Vector5<f64>, c: &Vector5<f64>) -> Option<f64> {
        let j = self.fx_scaled(y);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<5, 5>(0, 0).copy_from(&j);
        m.fixed_view_mut::<5, 1>(0, 5).copy_from(b);
        m.fixed_view_mut::<1, 5>(5, 0).copy_from(&c.transpose());
        let mut rhs = Vector6::zeros();
        rhs[5] = 1.0;
        let s = crate::linalg::solve_mat(&m, &rhs)?;
        s[5].is_finite().then_some(s[5])
    }

    /// Stability matrix (exact or the paper's, per the stability options).
    pub fn stability_matrix(&self, y: &Vector7) -> [[f64; 5]; 5] {
        let kind = self.stab.jacobian_kind();
        jacobian(self.model, self.opts, &state_of(y), &self.controls(y), kind)
    }

    fn hopf_h(&self, y: &Vector7) -> Option<f64> {
        let a = self.stability_matrix(y);
        let b = bialternate(&a);
        // normalise by the size of A so that the function is O(1)-scaled
        let n = a
            .iter()
            .flatten()
            .map(|v| v.abs())
            .fold(0.0, f64::max)
            .max(1e-12);
        let d = (b / n).determinant();
        d.is_finite().then_some(d)
    }

    /// The complex pair closest to the imaginary axis: (re, |im|).
    pub fn critical_pair(&self, y: &Vector7) -> Option<(f64, f64)> {
        let ev = eig5(&self.stability_matrix(y))?;
        let tol = self.stab.real_tol_per_s;
        ev.iter()
            .filter(|z| z.1.abs() > tol * (1.0 + z.0.abs()))
            .map(|z| (z.0, z.1.abs()))
            .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
    }

    /// Newton on the square system F = 0, condition = 0, plus what `hold`
    /// says: y[k] held (k = 5 for c1, 6 for c2), or the pseudo-arclength
    /// equation t . (z - z0) = 0 with z0 the scaled guess (all 7 unknowns).
    /// `borders` for the smooth fold.
    fn newton(
        &self,
        y0: &Vector7,
        hold: &Hold,
        mode: Mode,
        borders: Option<&(Vector5<f64>, Vector5<f64>)>,
    ) -> Option<Solved> {
        let idx: Vec<usize> = match hold {
            Hold::Control(k) => (0..7).filter(|i| i != k).collect(),
            Hold::Arclength(_) => (0..7).collect(),
        };
        let n = idx.len();
        let cond = |y: &Vector7| -> Option<f64> {
            match mode {
                Mode::SmoothFold => {
                    let (v, w) = borders?;
                    self.fold_g(y, w, v)
                }
                Mode::CornerFold(ab) => Some((y[2] - ab) / DEG),
                Mode::Hopf => self.hopf_h(y),
            }
        };
        let z0 = scale7(y0);
        let mut z = z0;
        for it in 0..30 {
            let y = unscale7(&z);
            let f = self.f(&y);
            let g = cond(&y)?;
            if f.iter().any(|v| !v.is_finite()) {
                return None;
            }
            let j = self.jac7_scaled(&y, None);
            let mut m = DMatrix::<f64>::zeros(n, n);
            for (c, &k) in idx.iter().enumerate() {
                for i in 0..5 {
                    m[(i, c)] = j[(i, k)];
                }
            }
            match mode {
                Mode::CornerFold(_) => {
                    if let Some(c) = idx.iter().position(|&k| k == 2) {
                        m[(5, c)] = 1.0;
                    }
                }
                _ => {
                    let hs = 1e-6;
                    for (c, &k) in idx.iter().enumerate() {
                        let mut zp = z;
                        let mut zm = z;
                        zp[k] += hs;
                        zm[k] -= hs;
                        let gp = cond(&unscale7(&zp))?;
                        let gm = cond(&unscale7(&zm))?;
                        m[(5, c)] = (gp - gm) / (2.0 * hs);
                    }
                }
            }
            let mut rhs = DVector::<f64>::zeros(n);
            for i in 0..5 {
                rhs[i] = -f[i];
            }
            rhs[5] = -g;
            if let Hold::Arclength(t) = hold {
                for c in 0..7 {
                    m[(6, c)] = t[c];
                }
                rhs[6] = -t.dot(&(z - z0));
            }
            let mut dz = m.lu().solve(&rhs)?;
            if dz.iter().any(|v| !v.is_finite()) {
                return None;
            }
            // damp huge steps (a Newton step should be small near a solution)
            let nn = dz.norm();
            if nn > 2.0 {
                dz *= 2.0 / nn;
            }
            for (c, &k) in idx.iter().enumerate() {
                z[k] += dz[c];
            }
            if nn < 1e-10 {
                let y = unscale7(&z);
                if self.residual(&y) < 1e-10 {
                    return Some(Solved {
                        y,
                        mode,
                        iterations: it + 1,
                    });
                }
            }
        }
        let y = unscale7(&z);
        let g = cond(&y)?;
        (self.residual(&y) < 1e-10 && g.abs() < 1e-9).then_some(Solved {
            y,
            mode,
            iterations: 30,
        })
    }

    /// The c1-component sign of the tangent of the curve at fixed c2,
    /// oriented with alpha increasing, using coefficients at `alpha_eval`.
    fn c1_slope_sign(&self, y: &Vector7, alpha_eval: f64) -> Option<f64> {
        let j = self.jac7_scaled(y, Some(alpha_eval));
        // tangent t of [F_x F_c1] (5x6): fix t_alpha = 1, solve the rest
        let cols = [0usize, 1, 3, 4, 5];
        let m = Matrix5::from_fn(|i, c| j[(i, cols[c])]);
        let rhs = Vector5::from_fn(|i, _| -j[(i, 2)]);
        let t = crate::linalg::solve_mat(&m, &rhs)?;
        let s = t[4];
        s.is_finite().then_some(s.signum())
    }

    /// Is this corner point a turning point of the curve at fixed c2 in c1?
    pub fn corner_turns(&self, y: &Vector7, ab: f64) -> bool {
        let e = 1e-9;
        match (self.c1_slope_sign(y, ab - e), self.c1_slope_sign(y, ab + e)) {
            (Some(a), Some(b)) => a * b < 0.0,
            _ => false,
        }
    }

    /// Is this fold a maximum of c1 along the solution curve at fixed c2
    /// (solutions exist below it: they disappear as c1 increases)? None when
    /// undecided.
    pub fn fold_is_c1_max(&self, s: &Solved) -> Option<bool> {
        match s.mode {
            Mode::CornerFold(ab) => {
                let e = 1e-9;
                let l = self.c1_slope_sign(&s.y, ab - e)?;
                let r = self.c1_slope_sign(&s.y, ab + e)?;
                (l * r < 0.0).then_some(l > 0.0)
            }
            Mode::SmoothFold => {
                let mut base = self.base;
                set_control(&mut base, self.c2, s.y[6]);
                let pb = crate::branch::continuation::Problem {
                    model: self.model,
                    opts: self.opts,
                    base,
                    swept: self.c1,
                    fast: None,
                };
                let (v, _) = self.null_vectors(&s.y)?;
                let t = Vector6::new(v[0], v[1], v[2], v[3], v[4], 0.0);
                let t = t / t.norm();
                let y6 = Vector6::new(s.y[0], s.y[1], s.y[2], s.y[3], s.y[4], s.y[5]);
                let sig = 1e-2;
                let a = pb.point_at(&y6, &t, sig)?;
                let b = pb.point_at(&y6, &(-t), sig)?;
                let (da, db) = (a[5] - s.y[5], b[5] - s.y[5]);
                if da < 0.0 && db < 0.0 {
                    Some(true)
                } else if da > 0.0 && db > 0.0 {
                    Some(false)
                } else {
                    None
                }
            }
            Mode::Hopf => None,
        }
    }

    fn near_breakpoint(&self, alpha: f64) -> bool {
        self.breakpoints.iter().any(|b| (alpha - b).abs() < 1e-9)
    }

    /// A fold point near `guess` with `y[fixed] = guess[fixed]`: the smooth fold
    /// and the corner folds at breakpoints within `corner_window` (rad) of
    /// the guess's alpha are tried; the valid solution nearest the guess wins.
    pub fn solve_fold(&self, guess: &Vector7, hold: &Hold, corner_window: f64) -> Option<Solved> {
        let mut cands: Vec<Solved> = Vec::new();
        if let Some(b) = self.null_vectors(guess) {
            if let Some(s) = self.newton(guess, hold, Mode::SmoothFold, Some(&b)) {
                if !self.near_breakpoint(s.y[2]) {
                    cands.push(s);
                }
            }
        }
        let a0 = guess[2];
        let mut bps: Vec<f64> = self
            .breakpoints
            .iter()
            .copied()
            .filter(|b| (b - a0).abs() <= corner_window)
            .collect();
        crate::sort::sort_by(&mut bps, |a, b| (a - a0).abs().total_cmp(&(b - a0).abs()));
        for ab in bps.into_iter().take(3) {
            let mut g = *guess;
            g[2] = ab;
            if let Some(s) = self.newton(&g, hold, Mode::CornerFold(ab), None) {
                if self.corner_turns(&s.y, ab) {
                    cands.push(s);
                }
            }
        }
        let zg = scale7(guess);
        cands.into_iter().min_by(|a, b| {
            (scale7(&a.y) - zg)
                .norm()
                .total_cmp(&(scale7(&b.y) - zg).norm())
        })
    }

    /// A Hopf point near `guess` with `y[fixed]` held.
    pub fn solve_hopf(&self, guess: &Vector7, hold: &Hold) -> Option<Solved> {
        let s = self.newton(guess, hold, Mode::Hopf, None)?;
        let (re, im) = self.critical_pair(&s.y)?;
        (re.abs() < 1e-7 * (1.0 + im) && im > 1e-4).then_some(s)
    }
}

/// The bialternate product 2A (.) I of a 5x5 matrix (10 x 10): its eigenvalues
/// are lambda_i + lambda_j, i < j, so its determinant vanishes at a Hopf point
/// (and at a neutral saddle, which callers exclude).
pub fn bialternate(a: &[[f64; 5]; 5]) -> SMatrix<f64, 10, 10> {
    let mut pairs = [(0usize, 0usize); 10];
    let mut k = 0;
    for p in 1..5 {
        for q in 0..p {
            pairs[k] = (p, q);
            k += 1;
        }
    }
    SMatrix::<f64, 10, 10>::from_fn(|i, j| {
        let (p, q) = pairs[i];
        let (r, s) = pairs[j];
        if r == q {
            -a[p][s]
        } else if r != p && s == q {
            a[p][r]
        } else if r == p && s == q {
            a[p][p] + a[q][q]
        } else if r == p && s != q {
            a[q][s]
        } else if s == p {
            -a[q][r]
        } else {
            0.0
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bialternate_determinant_is_the_product_of_pairwise_eigenvalue_sums() {
        let a = [
            [-1.0, 2.0, 0.3, 0.1, -0.4],
            [-2.5, -0.7, 0.2, 0.0, 0.5],
            [0.1, 1.0, -3.0, 0.7, 0.2],
            [0.4, -0.3, 0.6, -0.2, 1.1],
            [0.0, 0.8, -0.5, -1.4, -2.0],
        ];
        let ev = eig5(&a).unwrap();
        let mut prod = (1.0f64, 0.0f64);
        for i in 0..5 {
            for j in (i + 1)..5 {
                let s = (ev[i].0 + ev[j].0, ev[i].1 + ev[j].1);
                prod = (prod.0 * s.0 - prod.1 * s.1, prod.0 * s.1 + prod.1 * s.0);
            }
        }
        let d = bialternate(&a).determinant();
        assert!((d - prod.0).abs() < 1e-9 * (1.0 + d.abs()), "{d} {prod:?}");
        assert!(prod.1.abs() < 1e-9 * (1.0 + d.abs()));
    }
}
