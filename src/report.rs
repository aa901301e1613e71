//! User-facing views of results: degrees for angles and controls, rad/s for
//! rates, the unit in every field name. Shared by the CLI (JSON) and the
//! browser binding, so both speak the same schema.

use crate::branch::{
    ClosestApproach, Critical, FoldKind, FoldPoint, Jump, StabilityChange, StabilityChangeKind,
};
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
    pub critical: CriticalReport,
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
            critical: (&r.critical).into(),
            seeds: r.seeds.clone(),
            warnings: r.warnings.clone(),
        }
    }
}

/// A fold of a sweep with the PSS there in user units ([`FoldPoint`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FoldPointReport {
    pub control_deg: f64,
    pub kind: FoldKind,
    /// Numbers of the two curves that meet here.
    pub curves: (usize, usize),
    pub state: PssReport,
}

/// A stability change along a curve ([`StabilityChange`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityChangeReport {
    pub curve: usize,
    pub control_deg: f64,
    pub kind: StabilityChangeKind,
    pub from: Stability,
    pub to: Stability,
    /// For a Hopf crossing: the frequency of the pair, rad/s.
    pub frequency_radps: Option<f64>,
    pub state: PssReport,
}

/// Where the basic solution ends and where it may go ([`Jump`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JumpReport {
    pub control_deg: f64,
    pub basic_at_fold: PssReport,
    /// With their curve numbers (0 = not on a traced curve).
    pub destinations: Vec<(usize, PssReport)>,
    pub probe_control_deg: f64,
}

/// The closest approach of the basic solution to another curve ([`ClosestApproach`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosestApproachReport {
    pub control_deg: f64,
    /// sqrt((dp/p_scale)^2 + (dalpha/alpha_scale)^2 + (dbeta/beta_scale)^2).
    pub distance: f64,
    pub other_curve: usize,
    pub basic: PssReport,
    pub other: PssReport,
}

/// The critical inputs of a sweep ([`Critical`]) in user units.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct CriticalReport {
    pub folds: Vec<FoldPointReport>,
    pub stability_changes: Vec<StabilityChangeReport>,
    pub jumps: Vec<JumpReport>,
    pub closest_approach: Option<ClosestApproachReport>,
}

impl From<&Critical> for CriticalReport {
    fn from(c: &Critical) -> Self {
        CriticalReport {
            folds: c.folds.iter().map(FoldPointReport::from).collect(),
            stability_changes: c.stability_changes.iter().map(Into::into).collect(),
            jumps: c.jumps.iter().map(JumpReport::from).collect(),
            closest_approach: c.closest_approach.as_ref().map(Into::into),
        }
    }
}

impl From<&FoldPoint> for FoldPointReport {
    fn from(f: &FoldPoint) -> Self {
        FoldPointReport {
            control_deg: f.control_deg,
            kind: f.kind,
            curves: f.curves,
            state: (&f.state).into(),
        }
    }
}

impl From<&StabilityChange> for StabilityChangeReport {
    fn from(t: &StabilityChange) -> Self {
        StabilityChangeReport {
            curve: t.curve,
            control_deg: t.control_deg,
            kind: t.kind,
            from: t.from,
            to: t.to,
            frequency_radps: t.frequency_radps,
            state: (&t.state).into(),
        }
    }
}

impl From<&Jump> for JumpReport {
    fn from(j: &Jump) -> Self {
        JumpReport {
            control_deg: j.control_deg,
            basic_at_fold: (&j.basic_at_fold).into(),
            destinations: j.destinations.iter().map(|(n, p)| (*n, p.into())).collect(),
            probe_control_deg: j.probe_control_deg,
        }
    }
}

impl From<&ClosestApproach> for ClosestApproachReport {
    fn from(a: &ClosestApproach) -> Self {
        ClosestApproachReport {
            control_deg: a.control_deg,
            distance: a.distance,
            other_curve: a.other_curve,
            basic: (&a.basic).into(),
            other: (&a.other).into(),
        }
    }
}
