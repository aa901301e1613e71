//! The critical-control map section: an
//! [`api::EnvelopeRequest`](EnvelopeRequest) with the page's defaults and
//! its limits on the grid.

use super::{Fields, Named};
use crate::api::EnvelopeRequest;
use crate::envelope::{
    ControlPair, Range, MAX_GRID_CELLS, MAX_GRID_CELLS_NO_COUNTS, MAX_GRID_LINE,
};
use crate::{Error, Result};

/// The request fields a workspace keeps (the page's map form). The third
/// control (rudder for da_de, elevator for da_dr, aileron for de_dr) is its
/// own field, absent for 0; the pair's two controls are never given (their
/// ranges are c1 and c2).
pub(crate) const FIELDS: Fields = Fields {
    fields: &[
        "pair",
        "c1",
        "c2",
        "de_deg",
        "da_deg",
        "dr_deg",
        "grid_counts",
        "qr_term",
        "gravity",
    ],
    optional: &["de_deg", "da_deg", "dr_deg", "gravity"],
};

/// The request field of the third control of `pair`.
pub(crate) fn fixed_field(pair: ControlPair) -> &'static str {
    match pair {
        ControlPair::DaDe => "dr_deg",
        ControlPair::DaDr => "de_deg",
        ControlPair::DeDr => "da_deg",
    }
}

/// The page's first map: aileron 0..30 deg by elevator -12..6 deg, steps of
/// 1 deg, rudder 0, every cell's PSS counted.
pub fn default_request() -> EnvelopeRequest {
    EnvelopeRequest {
        pair: Some(ControlPair::DaDe),
        c1: Some(Range::new(0.0, 30.0, 1.0)),
        c2: Some(Range::new(-12.0, 6.0, 1.0)),
        grid_counts: Some(true),
        qr_term: Some(false),
        ..Default::default()
    }
}

/// The pair's own controls absent, the request's checks (paths under
/// `envelope.`), then the page's limits on the grid.
pub(crate) fn validate(r: &EnvelopeRequest) -> Result<()> {
    let pair = r.pair.unwrap_or_default();
    let fixed = fixed_field(pair);
    for (name, v) in [
        ("de_deg", r.de_deg),
        ("da_deg", r.da_deg),
        ("dr_deg", r.dr_deg),
    ] {
        if name != fixed && v.is_some() {
            return Err(Error::invalid(
                format!("envelope.{name}"),
                v,
                format!(
                    "is swept by the map of the pair {}; only its third control ({fixed}) is a setting",
                    pair.name()
                ),
            ));
        }
    }
    r.validate_at("envelope.")?;
    let mut lens = [0usize; 2];
    for (k, (prefix, r)) in [("envelope.c1.", r.c1), ("envelope.c2.", r.c2)]
        .into_iter()
        .enumerate()
    {
        let Some(r) = r else { continue }; // validate_at requires both
        let n = (r.to_deg - r.from_deg) / r.step_deg;
        // Range::values' own limit, checked here with the field name.
        if n.floor() + 1.0 > MAX_GRID_LINE as f64 {
            return Err(Error::invalid(
                format!("{prefix}step_deg"),
                Some(r.step_deg),
                format!(
                    "gives more than {MAX_GRID_LINE} values over {}..{} deg",
                    r.from_deg, r.to_deg
                ),
            ));
        }
        lens[k] = r.values(prefix)?.len();
    }
    let counts = r.grid_counts.unwrap_or(true);
    let cells = lens[0] * lens[1];
    let limit = if counts {
        MAX_GRID_CELLS
    } else {
        MAX_GRID_CELLS_NO_COUNTS
    };
    if cells > limit {
        return Err(Error::invalid(
            "envelope.c2",
            None,
            format!(
                "{} x {} = {cells} grid cells; the limit is {limit}{}",
                lens[0],
                lens[1],
                if counts { " with grid_counts" } else { "" }
            ),
        ));
    }
    Ok(())
}
