//! User-facing views of results: degrees for angles and controls, rad/s for
//! rates, the unit in every field name. Shared by the CLI (JSON) and the
//! browser binding, so both speak the same schema.

use crate::model::{Controls, DEG};
use crate::pss::{Pss, PssSet, Stability};
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Eigenvalue {
    pub re_per_s: f64,
    pub im_radps: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PssReport {
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub residual: f64,
    pub stability: Stability,
    pub potential_attractor: bool,
    pub max_real_part_per_s: f64,
    pub eigenvalues: Vec<Eigenvalue>,
}

impl From<&Pss> for PssReport {
    fn from(p: &Pss) -> Self {
        let x = p.state;
        PssReport {
            p_radps: x.p,
            q_radps: x.q,
            r_radps: x.r,
            alpha_deg: x.alpha / DEG,
            beta_deg: x.beta / DEG,
            residual: p.residual,
            stability: p.stability,
            potential_attractor: p.potential_attractor,
            max_real_part_per_s: p.max_real_part,
            eigenvalues: p
                .eigenvalues
                .iter()
                .map(|z| Eigenvalue {
                    re_per_s: z.0,
                    im_radps: z.1,
                })
                .collect(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ControlsReport {
    pub de_deg: f64,
    pub da_deg: f64,
    pub dr_deg: f64,
}

impl From<&Controls> for ControlsReport {
    fn from(u: &Controls) -> Self {
        ControlsReport {
            de_deg: u.de_rad / DEG,
            da_deg: u.da_rad / DEG,
            dr_deg: u.dr_rad / DEG,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PssSetReport {
    pub controls: ControlsReport,
    pub count: usize,
    pub stable_count: usize,
    pub states: Vec<PssReport>,
    pub alpha_samples: usize,
}

impl PssSetReport {
    pub fn new(u: &Controls, s: &PssSet) -> Self {
        PssSetReport {
            controls: u.into(),
            count: s.states.len(),
            stable_count: s
                .states
                .iter()
                .filter(|p| p.stability == Stability::Stable)
                .count(),
            states: s.states.iter().map(PssReport::from).collect(),
            alpha_samples: s.alpha_samples,
        }
    }
}

/// One point of a branch curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPointReport {
    pub control_deg: f64,
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub stability: Stability,
    pub potential_attractor: bool,
    pub max_real_part_per_s: f64,
    pub residual: f64,
    pub eigenvalues: Vec<Eigenvalue>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchReport {
    pub number: usize,
    pub basic: bool,
    pub points: Vec<BranchPointReport>,
}

/// A whole sweep: curves, critical inputs, seed-set sizes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepReport {
    /// "da", "de" or "dr": what `control_deg` means.
    pub swept_control: &'static str,
    pub fixed_controls: ControlsReport,
    pub curves: Vec<BranchReport>,
    pub critical: crate::branch::Critical,
    pub seeds: Vec<crate::branch::SeedSet>,
    pub warnings: Vec<String>,
}

impl SweepReport {
    pub fn new(base: &Controls, r: &crate::branch::SweepResult) -> Self {
        let name = match r.swept {
            crate::branch::Swept::Aileron => "da",
            crate::branch::Swept::Elevator => "de",
            crate::branch::Swept::Rudder => "dr",
        };
        SweepReport {
            swept_control: name,
            fixed_controls: base.into(),
            curves: r
                .branches
                .iter()
                .map(|b| BranchReport {
                    number: b.number,
                    basic: b.basic,
                    points: b
                        .points
                        .iter()
                        .map(|p| BranchPointReport {
                            control_deg: p.control_deg,
                            p_radps: p.state.p,
                            q_radps: p.state.q,
                            r_radps: p.state.r,
                            alpha_deg: p.state.alpha / DEG,
                            beta_deg: p.state.beta / DEG,
                            stability: p.stability,
                            potential_attractor: p.potential_attractor,
                            max_real_part_per_s: p.max_real_part,
                            residual: p.residual,
                            eigenvalues: p
                                .eigenvalues
                                .iter()
                                .map(|z| Eigenvalue {
                                    re_per_s: z.0,
                                    im_radps: z.1,
                                })
                                .collect(),
                        })
                        .collect(),
                })
                .collect(),
            critical: r.critical.clone(),
            seeds: r.seeds.clone(),
            warnings: r.warnings.clone(),
        }
    }
}
