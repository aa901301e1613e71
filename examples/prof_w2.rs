use jumpcalc::branch::{sweep, SweepOptions};
use jumpcalc::model::{Controls, ModelOptions};
fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let so = SweepOptions {
        pss: jumpcalc::pss::PssOptions {
            alpha_range_deg: ac.alpha_range_deg,
            ..Default::default()
        },
        ..Default::default()
    };
    let r = sweep(
        &ac.model,
        &ModelOptions::default(),
        &Controls::from_deg(4.0, 0.0, 0.0),
        &so,
    )
    .unwrap();
    println!("{}", r.branches.len());
}
