//! Stable limit cycles as jump destinations (issue 23): where the basic
//! solution ends at a fold and every PSS the sweep names beyond it is unstable
//! (or there is none), the aircraft cannot settle on a PSS there; when a
//! stable orbit family exists at that control, the motion can settle on that
//! limit cycle, and it is named as the destination (family, period, amplitude).
//!
//! The orbits of a family are discrete points in the control: a family exists
//! at a control c where two neighbouring orbits lie on either side of c; their
//! period and extremes are interpolated linearly, and the pair counts as stable
//! only when both orbits are stable (a stability change between them is not
//! resolved, so no cycle is named there).

use super::aircraft::{FamilyReport, OrbitReport};
use crate::branch::Jump;
use crate::pss::Stability;
use serde::Serialize;

/// Why a cycle is named for a jump.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DestinationReason {
    /// The sweep found no PSS beyond the fold.
    NoPss,
    /// Every PSS the sweep names beyond the fold is unstable (oscillatory or divergent).
    PssUnstable,
}

/// A stable limit cycle at the control just past a jump.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JumpDestination {
    /// Index of the jump in the sweep's `critical.jumps`.
    pub jump: usize,
    /// The jump's critical control (the fold) and the control just beyond it
    /// where the destinations are looked for (the sweep's probe).
    pub jump_control_deg: f64,
    pub control_deg: f64,
    pub reason: DestinationReason,
    /// Index of the family in `families`, its curve and Hopf point.
    pub family: usize,
    pub family_curve: usize,
    pub hopf_control_deg: f64,
    /// Interpolated between orbits `after_orbit` and `after_orbit + 1`.
    pub after_orbit: usize,
    pub period_s: f64,
    pub p_min_radps: f64,
    pub p_max_radps: f64,
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
    pub beta_min_deg: f64,
    pub beta_max_deg: f64,
    /// Half the peak-to-peak ranges.
    pub p_amplitude_radps: f64,
    pub alpha_amplitude_deg: f64,
    pub beta_amplitude_deg: f64,
}

fn lerp(a: f64, b: f64, u: f64) -> f64 {
    a + u * (b - a)
}

/// The stable cycles of `families` at control `c` (deg): (family, after, u).
fn stable_at(families: &[FamilyReport], c: f64) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for (fi, f) in families.iter().enumerate() {
        for (k, w) in f.orbits.windows(2).enumerate() {
            let (a, b) = (&w[0], &w[1]);
            let (lo, hi) = if a.control_deg <= b.control_deg {
                (a.control_deg, b.control_deg)
            } else {
                (b.control_deg, a.control_deg)
            };
            if !(a.stable && b.stable) || c < lo || c > hi {
                continue;
            }
            let d = b.control_deg - a.control_deg;
            let u = if d.abs() > 0.0 {
                (c - a.control_deg) / d
            } else {
                0.0
            };
            out.push((fi, k, u.clamp(0.0, 1.0)));
        }
    }
    out
}

/// The named cycle of one jump at family `fi`, orbits `k` and `k + 1`, fraction `u`.
fn destination(
    jump: (usize, &Jump),
    reason: DestinationReason,
    families: &[FamilyReport],
    (fi, k, u): (usize, usize, f64),
) -> JumpDestination {
    let f = &families[fi];
    let (a, b): (&OrbitReport, &OrbitReport) = (&f.orbits[k], &f.orbits[k + 1]);
    let i = |g: fn(&OrbitReport) -> f64| lerp(g(a), g(b), u);
    let (p0, p1) = (i(|o| o.p_min_radps), i(|o| o.p_max_radps));
    let (a0, a1) = (i(|o| o.alpha_min_deg), i(|o| o.alpha_max_deg));
    let (b0, b1) = (i(|o| o.beta_min_deg), i(|o| o.beta_max_deg));
    JumpDestination {
        jump: jump.0,
        jump_control_deg: jump.1.control_deg,
        control_deg: jump.1.probe_control_deg,
        reason,
        family: fi,
        family_curve: f.curve,
        hopf_control_deg: f.hopf_control_deg,
        after_orbit: k,
        period_s: i(|o| o.period_s),
        p_min_radps: p0,
        p_max_radps: p1,
        alpha_min_deg: a0,
        alpha_max_deg: a1,
        beta_min_deg: b0,
        beta_max_deg: b1,
        p_amplitude_radps: 0.5 * (p1 - p0),
        alpha_amplitude_deg: 0.5 * (a1 - a0),
        beta_amplitude_deg: 0.5 * (b1 - b0),
    }
}

/// For every jump whose PSS destinations are all unstable (or absent), the
/// stable cycles of `families` at its probe control.
pub fn jump_destinations(jumps: &[Jump], families: &[FamilyReport]) -> Vec<JumpDestination> {
    let mut out = Vec::new();
    for (j, jump) in jumps.iter().enumerate() {
        let reason = if jump.destinations.is_empty() {
            DestinationReason::NoPss
        } else if jump
            .destinations
            .iter()
            .all(|(_, d)| d.stability != Stability::Stable)
        {
            DestinationReason::PssUnstable
        } else {
            continue;
        };
        for hit in stable_at(families, jump.probe_control_deg) {
            out.push(destination((j, jump), reason, families, hit));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycles::{Criticality, FamilyEnd};

    fn orbit(c: f64, t: f64, amp: f64, stable: bool) -> OrbitReport {
        OrbitReport {
            control_deg: c,
            period_s: t,
            p_min_radps: 1.0 - amp,
            p_max_radps: 1.0 + amp,
            alpha_min_deg: 10.0 - 10.0 * amp,
            alpha_max_deg: 10.0 + 10.0 * amp,
            beta_min_deg: -amp,
            beta_max_deg: amp,
            stable,
            unstable_multipliers: usize::from(!stable),
            multipliers: Vec::new(),
            trivial_multiplier_error: 0.0,
        }
    }

    fn family(orbits: Vec<OrbitReport>) -> FamilyReport {
        FamilyReport {
            curve: 2,
            hopf_control_deg: 20.0,
            hopf_frequency_radps: 3.0,
            hopf_p_radps: 1.0,
            hopf_alpha_deg: 10.0,
            hopf_beta_deg: 0.0,
            criticality: Criticality::Supercritical,
            end: FamilyEnd::ControlLimit,
            orbits,
            events: Vec::new(),
            warnings: Vec::new(),
        }
    }

    fn jump(probe: f64, dest: Vec<Stability>) -> Jump {
        let pss = |s: Stability| crate::pss::Pss {
            state: crate::model::State5 {
                r: 0.0,
                q: 0.0,
                alpha: 5.0_f64.to_radians(),
                beta: 0.0,
                p: 2.0,
            },
            residual: 0.0,
            eigenvalues: Vec::new(),
            stability: s,
            max_real_part: 0.0,
            potential_attractor: false,
        };
        Jump {
            control_deg: probe - 0.1,
            basic_at_fold: pss(Stability::Stable),
            destinations: dest.into_iter().map(|s| (3, pss(s))).collect(),
            probe_control_deg: probe,
        }
    }

    #[test]
    fn a_stable_cycle_is_named_only_where_no_pss_destination_is_stable() {
        let fams = vec![family(vec![
            orbit(20.0, 2.0, 0.0, true),
            orbit(21.0, 2.2, 0.2, true),
            orbit(22.0, 2.4, 0.4, true),
            orbit(23.0, 2.6, 0.6, false),
        ])];
        let jumps = vec![
            jump(21.5, vec![Stability::Oscillatory]),
            jump(21.5, vec![Stability::Stable]),
            jump(21.25, vec![]),
            // between a stable and an unstable orbit: not resolved, nothing named
            jump(22.5, vec![Stability::Divergent]),
        ];
        let d = jump_destinations(&jumps, &fams);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(
            (d[0].jump, d[0].reason),
            (0, DestinationReason::PssUnstable)
        );
        assert_eq!(d[0].after_orbit, 1);
        assert!((d[0].period_s - 2.3).abs() < 1e-12);
        assert!((d[0].p_amplitude_radps - 0.3).abs() < 1e-12);
        assert!((d[0].alpha_amplitude_deg - 3.0).abs() < 1e-12);
        assert!((d[0].control_deg - 21.5).abs() < 1e-12);
        assert_eq!((d[1].jump, d[1].reason), (2, DestinationReason::NoPss));
        assert!((d[1].period_s - 2.25).abs() < 1e-12);
        // a family that turns back covers the control twice: both stable crossings count
        let fams = vec![family(vec![
            orbit(20.0, 2.0, 0.1, true),
            orbit(22.0, 2.2, 0.2, true),
            orbit(21.0, 2.4, 0.3, true),
        ])];
        let d = jump_destinations(&[jump(21.5, vec![])], &fams);
        assert_eq!(d.len(), 2);
    }
}
