//! Limit-cycle envelopes on a branch diagram (issue 23, docs/cycles.md): the
//! largest and smallest roll rate, angle of attack or sideslip over each orbit
//! of a family against the swept control, stable orbits solid with filled
//! markers, unstable ones dashed with open markers, all in one colour.

use super::{LineStyle, Marker, Series};
use crate::cycles::aircraft::{CyclesReport, OrbitReport};

/// Palette index of the envelopes (indigo; the page's curve colours leave it free).
pub const CYCLE_COLOUR: usize = 8;
/// Legend text of the two kinds of orbit.
pub const LEGEND_STABLE: &str = "limit cycle (stable)";
pub const LEGEND_UNSTABLE: &str = "limit cycle (unstable)";

/// Which state a branch-diagram plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CycleVar {
    /// Roll rate, rad/s.
    P,
    /// Angle of attack, deg.
    Alpha,
    /// Sideslip, deg.
    Beta,
}

impl CycleVar {
    /// (min, max) of this state over orbit `o`, in the diagram's units.
    pub fn range(self, o: &OrbitReport) -> (f64, f64) {
        match self {
            CycleVar::P => (o.p_min_radps, o.p_max_radps),
            CycleVar::Alpha => (o.alpha_min_deg, o.alpha_max_deg),
            CycleVar::Beta => (o.beta_min_deg, o.beta_max_deg),
        }
    }
}

/// The series that draw the envelopes of every family of `c` for `var`:
/// each family split into runs of equal stability (adjacent runs share the
/// orbit where stability changes, so the envelope is unbroken), two series
/// per run (max and min), then one point-less series per kind present for
/// the legend.
pub fn cycle_series(c: &CyclesReport, var: CycleVar) -> Vec<Series> {
    let mut out = Vec::new();
    let (mut any_stable, mut any_unstable) = (false, false);
    for f in &c.families {
        let mut start = 0;
        while start < f.orbits.len() {
            let stable = f.orbits[start].stable;
            let mut end = start;
            while end + 1 < f.orbits.len() && f.orbits[end + 1].stable == stable {
                end += 1;
            }
            // include the first orbit of the next run as the joint
            let run = &f.orbits[start..(end + 2).min(f.orbits.len())];
            if stable {
                any_stable = true;
            } else {
                any_unstable = true;
            }
            for pick in [1, 0] {
                out.push(Series {
                    name: String::new(),
                    points: run
                        .iter()
                        .map(|o| {
                            let (lo, hi) = var.range(o);
                            (o.control_deg, if pick == 1 { hi } else { lo })
                        })
                        .collect(),
                    style: style(stable),
                    colour: Some(CYCLE_COLOUR),
                    label: None,
                    marker: Some(if stable { Marker::Filled } else { Marker::Open }),
                });
            }
            start = end + 1;
        }
    }
    for (present, stable, name) in [
        (any_stable, true, LEGEND_STABLE),
        (any_unstable, false, LEGEND_UNSTABLE),
    ] {
        if present {
            out.push(Series {
                name: name.into(),
                points: Vec::new(),
                style: style(stable),
                colour: Some(CYCLE_COLOUR),
                label: None,
                marker: None,
            });
        }
    }
    out
}

fn style(stable: bool) -> LineStyle {
    if stable {
        LineStyle::Solid
    } else {
        LineStyle::Dashed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycles::aircraft::FamilyReport;
    use crate::cycles::{Criticality, FamilyEnd};
    use crate::plot::{line_plot_svg, PlotSpec};

    fn orbit(control_deg: f64, amp: f64, stable: bool) -> OrbitReport {
        OrbitReport {
            control_deg,
            period_s: 2.0,
            p_min_radps: 1.0 - amp,
            p_max_radps: 1.0 + amp,
            alpha_min_deg: 10.0 - amp,
            alpha_max_deg: 10.0 + amp,
            beta_min_deg: -amp,
            beta_max_deg: amp,
            stable,
            unstable_multipliers: usize::from(!stable),
            multipliers: Vec::new(),
            trivial_multiplier_error: 0.0,
        }
    }

    fn report() -> CyclesReport {
        // unstable from the (subcritical) Hopf point, stable after a fold of cycles
        let orbits = vec![
            orbit(20.0, 0.0, false),
            orbit(19.0, 0.1, false),
            orbit(18.5, 0.2, false),
            orbit(19.0, 0.3, true),
            orbit(20.0, 0.4, true),
        ];
        CyclesReport {
            families: vec![FamilyReport {
                curve: 1,
                hopf_control_deg: 20.0,
                hopf_frequency_radps: 3.0,
                hopf_p_radps: 1.0,
                hopf_alpha_deg: 10.0,
                hopf_beta_deg: 0.0,
                criticality: Criticality::Subcritical,
                end: FamilyEnd::MaxOrbits,
                orbits,
                events: Vec::new(),
                warnings: Vec::new(),
            }],
            jump_destinations: Vec::new(),
            warnings: Vec::new(),
        }
    }

    #[test]
    fn envelopes_split_by_stability_joined_and_drawn_with_markers() {
        let s = cycle_series(&report(), CycleVar::Alpha);
        // two runs x (max, min) + two legend entries
        assert_eq!(s.len(), 6);
        let (unstable_max, unstable_min, stable_max) = (&s[0], &s[1], &s[2]);
        assert_eq!(unstable_max.style, LineStyle::Dashed);
        assert_eq!(unstable_max.marker, Some(Marker::Open));
        assert_eq!(stable_max.style, LineStyle::Solid);
        assert_eq!(stable_max.marker, Some(Marker::Filled));
        // the unstable run ends on the first stable orbit: no gap at the fold
        assert_eq!(unstable_max.points.len(), 4);
        assert_eq!(unstable_max.points[3], stable_max.points[0]);
        assert!((unstable_max.points[1].1 - 10.1).abs() < 1e-12);
        assert!((unstable_min.points[1].1 - 9.9).abs() < 1e-12);
        assert_eq!(s[4].name, LEGEND_STABLE);
        assert_eq!(s[5].name, LEGEND_UNSTABLE);
        assert!(s[4].points.is_empty() && s[5].points.is_empty());

        let mut spec = PlotSpec::new("", "aileron (deg)", "alpha (deg)");
        spec.series = s;
        let svg = line_plot_svg(&spec).expect("draws");
        // 2 runs: 4 + 2 orbits, each on the max and the min series
        let open = svg.matches("fill=\"#FFFFFF\" stroke=\"#332288\"").count();
        let filled = svg.matches("fill=\"#332288\"/>").count();
        assert_eq!(open, 8, "open markers");
        assert_eq!(filled, 4, "filled markers");
        assert!(svg.contains("stroke-dasharray=\"8 5\""));
        assert!(svg.contains(LEGEND_STABLE) && svg.contains(LEGEND_UNSTABLE));
    }

    #[test]
    fn no_families_no_series() {
        let c = CyclesReport {
            families: Vec::new(),
            jump_destinations: Vec::new(),
            warnings: vec!["x".into()],
        };
        assert!(cycle_series(&c, CycleVar::P).is_empty());
    }
}
