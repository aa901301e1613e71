//! The aircraft's five rate equations as a [`Field`], and the limit-cycle
//! families of every Hopf point of a sweep, in user units.
//!
//! The equations are (A1)-(A5) with phi = 0 and theta = theta0 frozen in the
//! g/V terms (as the PSS assume; `Gravity::None` drops them), the alpha-dot
//! coupling of the pitch equation and the q r product always kept: the
//! equations whose Jacobian is the exact stability matrix (Eq. 13), so a Hopf
//! point of the sweep is a Hopf point of this field.

use super::{family, CycleOptions, EventKind, Family, FamilyEnd, Field};
use crate::branch::{StabilityChangeKind, SweepResult, Swept};
use crate::model::equations::{jacobian_at, rates7_from, JacobianKind};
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
}

impl<'a> AircraftField<'a> {
    pub fn new(model: &'a Model, mopts: &ModelOptions, base: Controls, swept: Swept) -> Self {
        let gravity = match mopts.gravity {
            Gravity::None => Gravity::None,
            _ => Gravity::Constant,
        };
        AircraftField {
            src: CoeffSource::plain(model),
            opts: ModelOptions { gravity, ..*mopts },
            base,
            swept,
            alpha_range: (-90.0 * DEG, 90.0 * DEG),
            p_max: 20.0,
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

impl Field for AircraftField<'_> {
    fn rhs(&self, x: &[f64; 5], lambda: f64) -> [f64; 5] {
        let x7 = [x[0], x[1], x[2], x[3], x[4], 0.0, 0.0];
        let r = rates7_from(&self.src, &self.opts, &x7, &self.controls(lambda));
        [r[0], r[1], r[2], r[3], r[4]]
    }
    fn jac(&self, x: &[f64; 5], lambda: f64) -> [[f64; 5]; 5] {
        let (c, d) = self.src.coeffs_with_slopes(x[2]);
        let s = State5::from_array(*x);
        let u = self.controls(lambda);
        jacobian_at(self.src.model, &self.opts, &c, &d, &s, &u, JacobianKind::Exact)
    }
    /// The rates are affine in the controls (linear control derivatives, also
    /// through the alpha-dot term), so a unit difference is exact up to rounding.
    fn d_lambda(&self, x: &[f64; 5], lambda: f64) -> [f64; 5] {
        let (a, b) = (self.rhs(x, lambda + 1.0), self.rhs(x, lambda));
        std::array::from_fn(|i| a[i] - b[i])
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
    f.alpha_range = (so.pss.alpha_range_deg.0 * DEG, so.pss.alpha_range_deg.1 * DEG);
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
    let field = field_of_sweep(model, mopts, base, so);
    let co = CycleOptions {
        lambda_min: co.lambda_min.max(so.from_deg * DEG),
        lambda_max: co.lambda_max.min(so.to_deg * DEG),
        ..*co
    };
    co.validate()?;
    let mut out = CyclesReport {
        families: Vec::new(),
        warnings: Vec::new(),
    };
    for sc in &r.critical.stability_changes {
        if sc.kind != StabilityChangeKind::Hopf {
            continue;
        }
        let s = &sc.state;
        let x = [
            s.r_radps,
            s.q_radps,
            s.alpha_deg * DEG,
            s.beta_deg * DEG,
            s.p_radps,
        ];
        match family(&field, &x, sc.control_deg * DEG, &co) {
            Ok(f) => out.families.push(FamilyReport::new(sc.curve, &f)),
            Err(e) => out.warnings.push(format!(
                "Hopf point on curve {} at {:.4} deg: no orbit family ({}: {e})",
                sc.curve,
                sc.control_deg,
                e.kind()
            )),
        }
    }
    Ok(out)
}
