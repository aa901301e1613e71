//! The branch-diagram section: an [`api::SweepRequest`](SweepRequest) with
//! the page's defaults and its limit on the number of steps.

use super::Fields;
use crate::api::SweepRequest;
use crate::branch::Swept;
use crate::workspace::MAX_SWEEP_STEPS;
use crate::{Error, Result};

/// The request fields a workspace keeps (the page's branch-diagram form):
/// `gravity` and `alpha_range_deg` may be absent (the aircraft file's
/// gravity, the aircraft's own alpha range).
pub(crate) const FIELDS: Fields = Fields {
    fields: &[
        "swept",
        "de_deg",
        "da_deg",
        "dr_deg",
        "from_deg",
        "to_deg",
        "step_deg",
        "qr_term",
        "gravity",
        "alpha_range_deg",
        "cycles",
    ],
    optional: &["gravity", "alpha_range_deg"],
};

/// The page's first branch diagram: the aileron 0..30 deg step 0.5 at
/// de = 4 deg (Fig. 3 of the paper), without the qr term.
pub fn default_request() -> SweepRequest {
    SweepRequest {
        swept: Some(Swept::Aileron),
        de_deg: Some(4.0),
        da_deg: Some(0.0),
        dr_deg: Some(0.0),
        from_deg: Some(0.0),
        to_deg: Some(30.0),
        step_deg: Some(0.5),
        qr_term: Some(false),
        ..Default::default()
    }
}

/// The request's checks (paths under `sweep.`) and the page's limit on the
/// number of steps.
pub(crate) fn validate(r: &SweepRequest) -> Result<()> {
    r.validate_at("sweep.")?;
    let (from, to, step) = r.sweep_range_deg();
    let n = (to - from) / step;
    if n > MAX_SWEEP_STEPS {
        return Err(Error::invalid(
            "sweep.step_deg",
            Some(step),
            format!("gives {n:.0} steps over {from}..{to} deg; the limit is {MAX_SWEEP_STEPS}"),
        ));
    }
    Ok(())
}
