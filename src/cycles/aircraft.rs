//! The aircraft's five rate equations as a [`Field`], and the limit-cycle
//! families of every Hopf point of a sweep, in user units.
//!
//! The equations are (A1)-(A5) with phi = 0 and theta = theta0 frozen in the
//! g/V terms (as the PSS assume; `Gravity::None` drops them), the alpha-dot
//! coupling of the pitch equation kept, and the q r product of (A5) kept or
//! dropped with `ModelOptions::qr_term`, so that the field's equilibria are
//! exactly the PSS of Eqs. (1)-(5). Its Jacobian is the exact stability matrix
//! (Eq. 13) with the qr term: then a Hopf point of the sweep is one of the
//! field. Without it (the paper's PSS) the sweep's stability matrix still
//! keeps the qr partials, so the field's Hopf point is slightly elsewhere
//! (0.3 deg of aileron on the paper fighter at de = -6 deg).

use super::{family_with_progress, CycleOptions, EventKind, Family, FamilyEnd, Field};
use crate::branch::{StabilityChangeKind, SweepResult, Swept};
use crate::model::equations::{jacobian_at, rates5_at, JacobianKind};
use crate::model::{CoeffSource, Controls, Gravity, Model, ModelOptions, State5, DEG};
use serde::Serialize;

/// The five rate equations at controls `base` with the `swept` one = lambda (rad).
pub struct AircraftField<'a> {
    pub src: CoeffSource<'a>,
    opts: ModelOptions,
    pub base: Controls,
    pub swept: Swept,
    /// Orbits must stay inside this alpha range (rad) and below this |p| (rad/s).
    pub alpha_range: (f64, f64),
    pub p_max: f64,
    /// The model's table breakpoints in alpha, rad.
    breakpoints: Vec<f64>,
    /// g/V cos(theta0) in (A3) (0 without gravity), as `rates7_from` computes it.
    gz: f64,
}

impl<'a> AircraftField<'a> {
    pub fn new(model: &'a Model, mopts: &ModelOptions, base: Controls, swept: Swept) -> Self {
        let gravity = match mopts.gravity {
            Gravity::None => Gravity::None,
            _ => Gravity::Constant,
        };
        let gz = match gravity {
            Gravity::None => 0.0,
            _ => model.g_over_v * (mopts.theta0_deg * DEG).cos(),
        };
        AircraftField {
            src: CoeffSource::plain(model),
            gz,
            opts: ModelOptions { gravity, ..*mopts },
            base,
            swept,
            alpha_range: (-90.0 * DEG, 90.0 * DEG),
            p_max: 20.0,
            breakpoints: model.breakpoints(),
        }
    }

    pub fn controls(&self, lambda: f64) -> Controls {
        let mut u = self.base;
        match self.swept {
            Swept::Aileron => u.da_rad = lambda,
            Swept::Elevator => u.de_rad = lambda,
            Swept::Rudder => u.dr_rad = lambda,
        }
        u
    }

    /// The model options the field integrates (gravity frozen).
    pub fn model_options(&self) -> &ModelOptions {
        &self.opts
    }
}

impl AircraftField<'_> {
    /// The rates at `x` with the coefficients `c` at its alpha.
    #[inline]
    fn rates_with(&self, c: &crate::model::Coeffs, x: &[f64; 5], u: &Controls) -> [f64; 5] {
        let s = State5::from_array(*x);
        let r = rates5_at(self.src.model, &self.opts, c, &s, u, self.gz);
        // (A5) always has -Jx q r; the PSS without the qr term do not
        let qr = if self.opts.qr_term {
            0.0
        } else {
            self.src.model.jx * x[1] * x[0]
        };
        [r[0], r[1], r[2], r[3], r[4] + qr]
    }

    /// The Jacobian at `x` from the coefficients and slopes at its alpha.
    fn jac_with(
        &self,
        c: &crate::model::Coeffs,
        d: &crate::model::Coeffs,
        x: &[f64; 5],
        u: &Controls,
    ) -> [[f64; 5]; 5] {
        let s = State5::from_array(*x);
        let mut a = jacobian_at(self.src.model, &self.opts, c, d, &s, u, JacobianKind::Exact);
        if !self.opts.qr_term {
            let jx = self.src.model.jx;
            a[4][0] += jx * x[1];
            a[4][1] += jx * x[0];
        }
        a
    }

    /// The rates are affine in the controls (linear control derivatives, also
    /// through the alpha-dot term), so a unit difference is exact up to rounding.
    #[inline]
    fn d_lambda_with(&self, c: &crate::model::Coeffs, x: &[f64; 5], lambda: f64) -> [f64; 5] {
        let a = self.rates_with(c, x, &self.controls(lambda + 1.0));
        let b = self.rates_with(c, x, &self.controls(lambda));
        std::array::from_fn(|i| a[i] - b[i])
    }
}

impl Field for AircraftField<'_> {
    fn rhs(&self, x: &[f64; 5], lambda: f64) -> [f64; 5] {
        self.rates_with(&self.src.coeffs(x[2]), x, &self.controls(lambda))
    }
    fn jac(&self, x: &[f64; 5], lambda: f64) -> [[f64; 5]; 5] {
        let (c, d) = self.src.coeffs_with_slopes(x[2]);
        self.jac_with(&c, &d, x, &self.controls(lambda))
    }
    fn d_lambda(&self, x: &[f64; 5], lambda: f64) -> [f64; 5] {
        self.d_lambda_with(&self.src.coeffs(x[2]), x, lambda)
    }
    fn rhs_and_d_lambda(&self, x: &[f64; 5], lambda: f64) -> ([f64; 5], [f64; 5]) {
        let c = self.src.coeffs(x[2]);
        let f = self.rates_with(&c, x, &self.controls(lambda));
        let a = self.rates_with(&c, x, &self.controls(lambda + 1.0));
        (f, std::array::from_fn(|i| a[i] - f[i]))
    }
    fn aug_terms(
        &self,
        x: &[f64; 5],
        xj: &[f64; 5],
        lambda: f64,
    ) -> ([f64; 5], [[f64; 5]; 5], [f64; 5]) {
        let u = self.controls(lambda);
        let (c, d) = self.src.coeffs_with_slopes(xj[2]);
        let cx = if xj[2] == x[2] {
            c
        } else {
            self.src.coeffs(x[2])
        };
        let f = self.rates_with(&cx, x, &u);
        let a = self.rates_with(&cx, x, &self.controls(lambda + 1.0));
        (
            f,
            self.jac_with(&c, &d, xj, &u),
            std::array::from_fn(|i| a[i] - f[i]),
        )
    }
    fn kinks(&self) -> (usize, &[f64]) {
        (2, &self.breakpoints)
    }
    fn out_of_bounds(&self, lo: &[f64; 5], hi: &[f64; 5]) -> bool {
        lo[2] < self.alpha_range.0
            || hi[2] > self.alpha_range.1
            || hi[4] > self.p_max
            || lo[4] < -self.p_max
    }
}

/// A Floquet multiplier.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiplierReport {
    pub re: f64,
    pub im: f64,
    pub modulus: f64,
}

/// One orbit in user units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrbitReport {
    pub control_deg: f64,
    pub period_s: f64,
    pub p_min_radps: f64,
    pub p_max_radps: f64,
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    pub beta_min_deg: f64,
    pub beta_max_deg: f64,
    pub stable: bool,
    /// Non-trivial multipliers outside the unit circle.
    pub unstable_multipliers: usize,
    /// All five, by modulus descending (one of them is the trivial multiplier).
    pub multipliers: Vec<MultiplierReport>,
    /// |mu - 1| of the trivial multiplier.
    pub trivial_multiplier_error: f64,
}

/// A bifurcation of the family.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EventReport {
    pub kind: EventKind,
    pub control_deg: f64,
    pub period_s: f64,
    /// Between orbits `after_orbit` and `after_orbit + 1` (0-based).
    pub after_orbit: usize,
}

/// The orbit family of one Hopf point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamilyReport {
    /// The curve of the sweep the Hopf point is on.
    pub curve: usize,
    pub hopf_control_deg: f64,
    pub hopf_frequency_radps: f64,
    pub hopf_p_radps: f64,
    pub hopf_alpha_deg: f64,
    pub hopf_beta_deg: f64,
    pub criticality: super::Criticality,
    pub end: FamilyEnd,
    pub orbits: Vec<OrbitReport>,
    pub events: Vec<EventReport>,
    pub warnings: Vec<String>,
}

/// All families of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CyclesReport {
    pub families: Vec<FamilyReport>,
    /// Stable limit cycles named as the destinations of the sweep's jumps
    /// whose PSS destinations are all unstable or absent (src/cycles/jumps.rs).
    pub jump_destinations: Vec<super::jumps::JumpDestination>,
    /// Hopf points whose family could not be started, with the reason.
    pub warnings: Vec<String>,
}

impl FamilyReport {
    pub fn new(curve: usize, f: &Family) -> Self {
        let h = &f.hopf;
        FamilyReport {
            curve,
            hopf_control_deg: h.lambda / DEG,
            hopf_frequency_radps: h.omega,
            hopf_p_radps: h.x[4],
            hopf_alpha_deg: h.x[2] / DEG,
            hopf_beta_deg: h.x[3] / DEG,
            criticality: f.criticality,
            end: f.end,
            orbits: f
                .orbits
                .iter()
                .map(|o| OrbitReport {
                    control_deg: o.lambda / DEG,
                    period_s: o.period_s,
                    p_min_radps: o.min[4],
                    p_max_radps: o.max[4],
                    alpha_min_deg: o.min[2] / DEG,
                    alpha_max_deg: o.max[2] / DEG,
                    beta_min_deg: o.min[3] / DEG,
                    beta_max_deg: o.max[3] / DEG,
                    stable: o.stable(),
                    unstable_multipliers: o.floquet.unstable,
                    multipliers: o
                        .floquet
                        .multipliers
                        .iter()
                        .map(|m| MultiplierReport {
                            re: m.0,
                            im: m.1,
                            modulus: m.0.hypot(m.1),
                        })
                        .collect(),
                    trivial_multiplier_error: o.floquet.trivial_error,
                })
                .collect(),
            events: f
                .events
                .iter()
                .map(|e| EventReport {
                    kind: e.kind,
                    control_deg: e.lambda / DEG,
                    period_s: e.period_s,
                    after_orbit: e.after,
                })
                .collect(),
            warnings: f.warnings.clone(),
        }
    }
}

/// The field of a sweep's problem, bounded by the sweep's alpha range and roll-rate limit.
pub fn field_of_sweep<'a>(
    model: &'a Model,
    mopts: &ModelOptions,
    base: &Controls,
    so: &crate::branch::SweepOptions,
) -> AircraftField<'a> {
    let mut f = AircraftField::new(model, mopts, *base, so.swept);
    f.alpha_range = (
        so.pss.alpha_range_deg.0 * DEG,
        so.pss.alpha_range_deg.1 * DEG,
    );
    f.p_max = so.pss.p_max_radps;
    f
}

/// Continue the orbit family of every Hopf point of `r` within the swept range of `so`.
pub fn sweep_cycles(
    model: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    so: &crate::branch::SweepOptions,
    r: &SweepResult,
    co: &CycleOptions,
) -> crate::Result<CyclesReport> {
    sweep_cycles_with_progress(model, mopts, base, so, r, co, &mut |_| {})
}

/// Where [`sweep_cycles_with_progress`] is: family `family` (0-based) of
/// `families` (the sweep's Hopf points), `orbits` of it done (at most `max_orbits`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CyclesProgress {
    pub family: usize,
    pub families: usize,
    pub orbits: usize,
    pub max_orbits: usize,
}

/// [`sweep_cycles`], calling `progress` at the start of every family and
/// after every orbit (the page's worker posts it; the core does no I/O).
pub fn sweep_cycles_with_progress(
    model: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    so: &crate::branch::SweepOptions,
    r: &SweepResult,
    co: &CycleOptions,
    progress: &mut dyn FnMut(CyclesProgress),
) -> crate::Result<CyclesReport> {
    // the piecewise-linear fast form of the curves: the same numbers, one interval search per alpha
    let fast = crate::model::FastCoeffs::new(model);
    let mut field = field_of_sweep(model, mopts, base, so);
    field.src = CoeffSource::new(model, &fast);
    let co = CycleOptions {
        lambda_min: co.lambda_min.max(so.from_deg * DEG),
        lambda_max: co.lambda_max.min(so.to_deg * DEG),
        ..*co
    };
    co.validate()?;
    let mut out = CyclesReport {
        families: Vec::new(),
        jump_destinations: Vec::new(),
        warnings: Vec::new(),
    };
    let hopfs: Vec<_> = r
        .critical
        .stability_changes
        .iter()
        .filter(|sc| sc.kind == StabilityChangeKind::Hopf)
        .collect();
    let families = hopfs.len();
    for (fi, sc) in hopfs.into_iter().enumerate() {
        let at = |orbits| CyclesProgress {
            family: fi,
            families,
            orbits,
            max_orbits: co.max_orbits,
        };
        progress(at(0));
        let s = &sc.state.state;
        let x = [s.r, s.q, s.alpha, s.beta, s.p];
        match family_with_progress(&field, &x, sc.control_deg * DEG, &co, &mut |k| {
            progress(at(k))
        }) {
            Ok(f) => out.families.push(FamilyReport::new(sc.curve, &f)),
            Err(e) => out.warnings.push(format!(
                "Hopf point on curve {} at {:.4} deg: no orbit family ({}: {e})",
                sc.curve,
                sc.control_deg,
                e.kind()
            )),
        }
    }
    out.jump_destinations = super::jumps::jump_destinations(&r.critical.jumps, &out.families);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::equations::{pss_residual, rates7_from, tests::wiggly_model};

    #[test]
    fn field_rates_are_the_seven_state_rates_at_phi_zero_bit_for_bit() {
        let m = wiggly_model();
        for (qr, gravity) in [
            (true, Gravity::Constant),
            (true, Gravity::None),
            (false, Gravity::Varying),
        ] {
            let mo = ModelOptions {
                qr_term: qr,
                gravity,
                theta0_deg: 7.0,
                ..Default::default()
            };
            let f = AircraftField::new(&m, &mo, Controls::from_deg(2.0, 0.0, 3.0), Swept::Aileron);
            let x = [0.3, -0.1, 0.2, 0.05, 1.2];
            let l = 10.0 * DEG;
            let x7 = [x[0], x[1], x[2], x[3], x[4], 0.0, 0.0];
            let r = rates7_from(&f.src, f.model_options(), &x7, &f.controls(l));
            let qr_add = if qr { 0.0 } else { m.jx * x[1] * x[0] };
            let want = [r[0], r[1], r[2], r[3], r[4] + qr_add];
            assert_eq!(f.rhs(&x, l), want);
            let (a, b) = (f.rhs_and_d_lambda(&x, l), f.aug_terms(&x, &x, l));
            assert_eq!(a.0, want);
            assert_eq!(b.0, want);
            assert_eq!(a.1, f.d_lambda(&x, l));
            assert_eq!(b.2, a.1);
            assert_eq!(b.1, f.jac(&x, l));
        }
    }

    #[test]
    fn field_jacobian_matches_finite_differences_and_equilibria_are_pss() {
        let m = wiggly_model();
        for qr in [false, true] {
            let mo = ModelOptions {
                qr_term: qr,
                theta0_deg: 5.0,
                ..Default::default()
            };
            let f = AircraftField::new(&m, &mo, Controls::from_deg(2.0, 0.0, 3.0), Swept::Aileron);
            let x = [0.3, -0.1, 0.2, 0.05, 1.2];
            let l = 10.0 * DEG;
            let e = super::super::derivative_error(&f, &x, l, 1e-6);
            assert!(e < 1e-6, "qr {qr}: relative derivative error {e:.3e}");
            // where the PSS residual (1)-(5) is r, the rates are r too, except
            // q' which adds m_ad alpha' (so r_q + m_ad r_alpha)
            let s = State5::from_array(x);
            let res = pss_residual(&m, &mo, &s, &f.controls(l));
            let rates = f.rhs(&x, l);
            let m_ad = m.coeffs(x[2]).m_ad;
            for i in [0, 2, 3, 4] {
                assert!((res[i] - rates[i]).abs() < 1e-12, "qr {qr} eq {i}");
            }
            assert!((res[1] + m_ad * res[2] - rates[1]).abs() < 1e-12);
        }
    }
}
