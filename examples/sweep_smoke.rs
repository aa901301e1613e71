use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::model::{Controls, ModelOptions};
use jumpcalc::pss::PssOptions;
fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let mo = ModelOptions::default();
    let so = SweepOptions {
        pss: PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    for de in [-2.8, 4.0, -10.8] {
        let t = std::time::Instant::now();
        let r = sweep(&ac.model, &mo, &Controls::from_deg(de, 0.0, 0.0), &so).unwrap();
        println!(
            "de {de}: {} curves in {:?}; warnings {:?}",
            r.branches.len(),
            t.elapsed(),
            r.warnings
        );
        for b in &r.branches {
            let f = b.points.first().unwrap();
            let l = b.points.last().unwrap();
            println!(
                "  curve {} basic {} pts {} da {:.3}..{:.3} p {:.3}..{:.3} alpha {:.2}..{:.2}",
                b.number,
                b.basic,
                b.points.len(),
                f.control_deg,
                l.control_deg,
                f.state.p,
                l.state.p,
                f.state.alpha.to_degrees(),
                l.state.alpha.to_degrees()
            );
        }
        for f in &r.critical.folds {
            println!(
                "  fold da {:.6} {:?} curves {:?} p {:.3} alpha {:.2}",
                f.control_deg, f.kind, f.curves, f.state.p_radps, f.state.alpha_deg
            );
        }
        for j in &r.critical.jumps {
            println!(
                "  JUMP da {:.6}: dest {:?}",
                j.control_deg,
                j.destinations
                    .iter()
                    .map(|d| (d.0, d.1.p_radps, d.1.alpha_deg))
                    .collect::<Vec<_>>()
            );
        }
        for s in &r.critical.stability_changes {
            println!(
                "  stab curve {} da {:.4} {:?} {:?}->{:?}",
                s.curve, s.control_deg, s.kind, s.from, s.to
            );
        }
        if let Some(c) = &r.critical.closest_approach {
            println!(
                "  closest: da {:.2} dist {:.3} curve {}",
                c.control_deg, c.distance, c.other_curve
            );
        }
        println!(
            "  seeds: {:?}",
            r.seeds.iter().map(|s| s.count).collect::<Vec<_>>()
        );
    }
}
