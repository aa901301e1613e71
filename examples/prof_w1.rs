use jumpcalc::model::{Controls, ModelOptions};
fn main() {
    let ac = jumpcalc::parse_aircraft(jumpcalc::presets::preset("paper-fighter").unwrap()).unwrap();
    let po = jumpcalc::pss::PssOptions {
        alpha_range_deg: ac.alpha_range_deg,
        ..Default::default()
    };
    let mut n = 0;
    for _ in 0..50 {
        n += jumpcalc::pss::find_all(
            &ac.model,
            &ModelOptions::default(),
            &Controls::from_deg(4.0, 18.0, 0.0),
            &po,
        )
        .unwrap()
        .states
        .len();
    }
    println!("{n}");
}
