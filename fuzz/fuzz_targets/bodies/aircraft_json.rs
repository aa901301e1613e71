//! Body of the `aircraft_json` target: the aircraft JSON loader
//! (`jumpcalc::parse_aircraft`) on arbitrary bytes, read as UTF-8 with invalid
//! sequences replaced. Any `Err` is fine; only a panic is a finding. A file
//! that loads has its curves evaluated across and beyond its alpha range
//! (table look-up, PCHIP, extrapolation).

pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(a) = jumpcalc::parse_aircraft(&text) {
        let (lo, hi) = a.alpha_range_deg;
        for k in 0..=8 {
            let deg = lo - 10.0 + (hi - lo + 20.0) * k as f64 / 8.0;
            let _ = a.model.coeffs_with_slopes(deg * jumpcalc::model::DEG);
        }
        let _ = a.model.breakpoints();
    }
}
