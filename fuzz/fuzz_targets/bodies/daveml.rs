//! Body of the `daveml` target: the DAVE-ML reader (`DaveModel::parse`) on
//! arbitrary bytes (UTF-8-lossy); a model that parses runs its check cases,
//! and one that maps to an aero model (unset inputs given 0) is reduced at a
//! fixed condition and mass. Any `Err` is fine; only a panic is a finding.

use jumpcalc::daveml::aero::{unset_inputs, DaveAero, DaveOptions};
use jumpcalc::daveml::DaveModel;
use jumpcalc::import::{reduce, Condition, Elevator, MassGeometry, ReduceOptions};

pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let Ok(m) = DaveModel::parse(&text) else {
        return;
    };
    let _ = m.run_checks().summary();
    let mut opts = DaveOptions::default();
    for u in unset_inputs(&m, &opts) {
        opts.set.push((u.id, 0.0));
    }
    let Ok(aero) = DaveAero::new(m, &opts) else {
        return;
    };
    let ro = ReduceOptions {
        condition: Condition {
            v_fps: 500.0,
            qbar_psf: Some(200.0),
            ..Condition::default()
        },
        mass: MassGeometry {
            s_ft2: Some(300.0),
            b_ft: Some(30.0),
            cbar_ft: Some(10.0),
            weight_lb: Some(20_000.0),
            ix_slugft2: Some(10_000.0),
            iy_slugft2: Some(50_000.0),
            iz_slugft2: Some(58_000.0),
            ..MassGeometry::default()
        },
        elevator: Elevator::Deg(0.0),
        alpha_grid_deg: Some(vec![-10.0, 0.0, 10.0, 20.0]),
        ..ReduceOptions::default()
    };
    let _ = reduce(&aero, &ro);
}
