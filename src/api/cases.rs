//! The paper's three cases (`crate::cases`, docs/cases.md).

use crate::cases::{self, Case};
use crate::Result;
use serde::{Deserialize, Serialize};

/// One of the paper's cases, or all three (`jumpcalc cases`, `paperCases`).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CasesRequest {
    /// "one-g", "negative-g" or "positive-g"; absent: all three (the
    /// binding's `paperCases` evaluates one and requires it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub case: Option<String>,
}

impl CasesRequest {
    pub fn validate(&self) -> Result<()> {
        self.resolve().map(|_| ())
    }

    /// The case definitions asked for.
    pub fn resolve(&self) -> Result<Vec<Case>> {
        match &self.case {
            Some(id) => Ok(vec![cases::by_id(id)?]),
            None => Ok(cases::all()),
        }
    }
}
