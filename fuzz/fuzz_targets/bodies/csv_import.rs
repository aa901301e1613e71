//! Body of the `csv_import` target: the coefficient-table CSV import
//! (`parse_coefficient_csv`) on arbitrary bytes (UTF-8-lossy) with the fixed,
//! valid metadata of the paper-fighter test fixture. Only a panic is a finding.

use jumpcalc::aircraft::{parse_coefficient_csv, CsvMeta};
use std::sync::OnceLock;

static META: OnceLock<CsvMeta> = OnceLock::new();

fn meta() -> &'static CsvMeta {
    META.get_or_init(|| {
        CsvMeta::from_json(include_str!(
            "../../../tests/fixtures/aircraft/paper-fighter.meta.json"
        ))
        .expect("fixture metadata is valid")
    })
}

pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(a) = parse_coefficient_csv(&text, meta()) {
        for k in 0..=8 {
            let deg = -40.0 + 110.0 * k as f64 / 8.0;
            let _ = a.model.coeffs_with_slopes(deg * jumpcalc::model::DEG);
        }
    }
}
