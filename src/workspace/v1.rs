//! Files of format version 1 (saved by the page before the sections became
//! the analysis requests of `crate::api`): their fields checked against
//! version 1's, then renamed into a version 2 tree that the one reader reads.
//!
//! | version 1 | version 2 |
//! |---|---|
//! | `sweep.alpha_min_deg`, `alpha_max_deg` | `sweep.alpha_range_deg: [min, max]` (one given: the other -30 or 60; neither: absent, the aircraft's own) |
//! | `gravity: "file"` (sweep, sim, envelope) | absent |
//! | `envelope.fixed_deg` | the pair's third control: `dr_deg` (da_de), `de_deg` (da_dr), `da_deg` (de_dr) |

use serde_json::{Map, Value};

use super::json::Obj;
use super::settings::{fixed_field, Fields, Named, ENVELOPE, SIM, SWEEP};
use crate::envelope::ControlPair;
use crate::Result;

/// Version 1's fields of a section: version 2's without `new`, with `old`.
fn fields(v2: &Fields, new: &[&str], old: &[&'static str]) -> Vec<&'static str> {
    let kept = v2.fields.iter().filter(|f| !new.contains(f));
    kept.chain(old).copied().collect()
}

/// The version 2 tree of a version 1 file (its header already checked).
pub(super) fn upgrade(v: &Value) -> Result<Value> {
    let Value::Object(top) = v else {
        return Ok(v.clone()); // not reached: the header check wants an object
    };
    let mut top = top.clone();
    if let Some(s) = top.get_mut("sweep") {
        let v1 = fields(
            &SWEEP,
            &["alpha_range_deg"],
            &["alpha_min_deg", "alpha_max_deg"],
        );
        let o = Obj::new(s, "sweep", &v1)?;
        let given = o.get("alpha_min_deg").is_some() || o.get("alpha_max_deg").is_some();
        let (lo, hi) = (
            o.num("alpha_min_deg", -30.0)?,
            o.num("alpha_max_deg", 60.0)?,
        );
        let mut m = renamed(o.map);
        m.remove("alpha_min_deg");
        m.remove("alpha_max_deg");
        if given {
            m.insert("alpha_range_deg".into(), Value::from(vec![lo, hi]));
        }
        *s = Value::Object(m);
    }
    if let Some(s) = top.get_mut("sim") {
        let o = Obj::new(s, "sim", SIM.fields)?;
        *s = Value::Object(renamed(o.map));
    }
    if let Some(s) = top.get_mut("envelope") {
        let v1 = fields(&ENVELOPE, &["de_deg", "da_deg", "dr_deg"], &["fixed_deg"]);
        let o = Obj::new(s, "envelope", &v1)?;
        let pair = o
            .string("pair")
            .ok()
            .flatten()
            .and_then(ControlPair::from_name)
            .unwrap_or_default();
        let mut m = renamed(o.map);
        if let Some(f) = m.remove("fixed_deg") {
            m.insert(fixed_field(pair).into(), f);
        }
        *s = Value::Object(m);
    }
    Ok(Value::Object(top))
}

/// A section's fields with `gravity: "file"` left out (version 2's absent).
fn renamed(m: &Map<String, Value>) -> Map<String, Value> {
    let mut m = m.clone();
    if m.get("gravity").and_then(Value::as_str) == Some("file") {
        m.remove("gravity");
    }
    m
}
