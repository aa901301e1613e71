use jumpcalc::model::{Controls, ModelOptions};
use jumpcalc::pss::{find_all, PssOptions};
fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let mo = ModelOptions::default();
    let po = PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    for (de, da) in [
        (-2.8, 0.0),
        (-2.8, 15.0),
        (4.0, 0.0),
        (4.0, 10.0),
        (4.0, 18.0),
        (4.0, 22.0),
        (-10.8, 3.0),
        (-10.8, 6.0),
    ] {
        let t = std::time::Instant::now();
        let s = find_all(&ac.model, &mo, &Controls::from_deg(de, da, 0.0), &po).unwrap();
        println!(
            "de {de} da {da}: {} PSS ({} samples, {} evals, {:?})",
            s.states.len(),
            s.alpha_samples,
            s.resultant_evals,
            t.elapsed()
        );
        for p in &s.states {
            let x = p.state;
            println!(
                "   p {:8.4} alpha {:8.3} beta {:8.3} q {:8.4} r {:8.4}  {:?} {:.1e} maxre {:.3}",
                x.p,
                x.alpha.to_degrees(),
                x.beta.to_degrees(),
                x.q,
                x.r,
                p.stability,
                p.residual,
                p.max_real_part
            );
        }
    }
}
