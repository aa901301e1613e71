//! Text output of `jumpcalc sweep --cycles`.

use jumpcalc::cycles::aircraft::CyclesReport;
use std::fmt::Write;

/// Append one block per orbit family: its Hopf point, criticality, a few
/// orbits (first, every stability change, last), events and end.
pub fn write(s: &mut String, c: &CyclesReport, ctl: &str) {
    if c.families.is_empty() && c.warnings.is_empty() {
        let _ = writeln!(s, "limit cycles: no Hopf point in the range");
    }
    for f in &c.families {
        let _ = writeln!(
            s,
            "LIMIT CYCLES from the Hopf point on curve {} at {ctl} = {:.4} deg ({:?}, w = {:.4} rad/s, \
             T0 = {:.3} s): {} orbits, end {:?}",
            f.curve,
            f.hopf_control_deg,
            f.criticality,
            f.hopf_frequency_radps,
            2.0 * std::f64::consts::PI / f.hopf_frequency_radps,
            f.orbits.len(),
            f.end
        );
        let n = f.orbits.len();
        for (i, o) in f.orbits.iter().enumerate() {
            let change = i > 0 && f.orbits[i - 1].stable != o.stable;
            if !(i == 0 || i + 1 == n || change) {
                continue;
            }
            let mu = o.multipliers.iter().map(|m| m.modulus).fold(0.0, f64::max);
            let _ = writeln!(
                s,
                "  orbit {i:>3}: {ctl} {:>9.4} deg, T {:>8.4} s, p {:>7.3} .. {:>7.3} rad/s, alpha {:>6.2} .. {:>6.2} deg, \
                 beta {:>6.2} .. {:>6.2} deg, {}, max |mu| {mu:.4}, |mu_1 - 1| {:.1e}",
                o.control_deg,
                o.period_s,
                o.p_min_radps,
                o.p_max_radps,
                o.alpha_min_deg,
                o.alpha_max_deg,
                o.beta_min_deg,
                o.beta_max_deg,
                if o.stable { "stable" } else { "unstable" },
                o.trivial_multiplier_error
            );
        }
        for e in &f.events {
            let _ = writeln!(
                s,
                "  {:?} of cycles at {ctl} = {:.4} deg (T {:.4} s)",
                e.kind, e.control_deg, e.period_s
            );
        }
        for w in &f.warnings {
            let _ = writeln!(s, "  warning: {w}");
        }
    }
    for d in &c.jump_destinations {
        let why = match d.reason {
            jumpcalc::cycles::jumps::DestinationReason::NoPss => "no PSS beyond the fold",
            jumpcalc::cycles::jumps::DestinationReason::PssUnstable => {
                "every PSS beyond it unstable"
            }
        };
        let _ = writeln!(
            s,
            "JUMP at {ctl} = {:.4} deg ({why}): can settle on the STABLE LIMIT CYCLE of the family \
             from the Hopf point on curve {} at {:.4} deg: at {ctl} = {:.4} deg T {:.3} s, \
             p {:.3} .. {:.3} rad/s, alpha {:.2} .. {:.2} deg, beta {:.2} .. {:.2} deg",
            d.jump_control_deg,
            d.family_curve,
            d.hopf_control_deg,
            d.control_deg,
            d.period_s,
            d.p_min_radps,
            d.p_max_radps,
            d.alpha_min_deg,
            d.alpha_max_deg,
            d.beta_min_deg,
            d.beta_max_deg
        );
    }
    for w in &c.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
}
