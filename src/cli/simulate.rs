//! `jumpcalc simulate` (being written).
use jumpcalc::{Error, Result};
pub fn run(_argv: &[String]) -> Result<String> {
    Err(Error::option("simulate", "not available yet"))
}
