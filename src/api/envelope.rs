//! The critical-control map over two controls (docs/envelope.md).

use super::range::{self, path};
use super::{request, Plan};
use crate::aircraft::Aircraft;
use crate::envelope::{ControlPair, EnvelopeOptions, Range};
use crate::{Error, Result};

request! {
    /// A critical-control map (`jumpcalc envelope`, `envelope`): the shared
    /// fields (the third control among de_deg / da_deg / dr_deg, default 0;
    /// `de_deg` is not required) plus the two ranges.
    EnvelopeRequest {
        /// "da_de" (default: c1 aileron, c2 elevator), "da_dr" or "de_dr".
        #[serde(skip_serializing_if = "Option::is_none")]
        pair: Option<ControlPair> = None,
        /// Range of c1 (the control the basic solution is followed along):
        /// `{ from_deg, to_deg, step_deg }`. Required.
        #[serde(skip_serializing_if = "Option::is_none")]
        c1: Option<Range> = None,
        /// Range of c2. Required.
        #[serde(skip_serializing_if = "Option::is_none")]
        c2: Option<Range> = None,
        /// The complete PSS set in every cell (default true; else only where
        /// the basic solution exists).
        #[serde(skip_serializing_if = "Option::is_none")]
        grid_counts: Option<bool> = None,
        /// Continue the folds of the basic solution in two controls (default true).
        #[serde(skip_serializing_if = "Option::is_none")]
        fold_curves: Option<bool> = None,
        /// Continue its Hopf points in two controls (default true).
        #[serde(skip_serializing_if = "Option::is_none")]
        hopf_curves: Option<bool> = None,
        /// Step budget per traced curve and basic-solution path (default 5000, 1..=1000000).
        #[serde(skip_serializing_if = "Option::is_none")]
        max_steps: Option<usize> = None,
    }
}

impl EnvelopeRequest {
    pub fn validate(&self) -> Result<()> {
        self.validate_at("")
    }

    pub fn validate_at(&self, prefix: &str) -> Result<()> {
        self.pss().validate_at(prefix, false)?;
        for (name, r) in [("c1", self.c1), ("c2", self.c2)] {
            let r = Self::need(prefix, name, r)?;
            range::range_deg(
                &path(prefix, &format!("{name}.")),
                r.from_deg,
                r.to_deg,
                r.step_deg,
            )?;
        }
        if let Some(n) = self.max_steps {
            range::count(&path(prefix, "max_steps"), n, 1, 1_000_000)?;
        }
        Ok(())
    }

    fn need(prefix: &str, name: &str, r: Option<Range>) -> Result<Range> {
        r.ok_or_else(|| {
            Error::option(
                path(prefix, name),
                "is required: { from_deg, to_deg, step_deg }",
            )
        })
    }

    pub fn resolve(&self, ac: &Aircraft) -> Result<Plan<EnvelopeOptions>> {
        self.validate()?;
        let p = self.pss().resolve_at(ac, "", false)?;
        let (c1, c2) = (
            Self::need("", "c1", self.c1)?,
            Self::need("", "c2", self.c2)?,
        );
        let mut eo = EnvelopeOptions::new(self.pair.unwrap_or_default(), c1, c2, p.options);
        if let Some(v) = self.grid_counts {
            eo.grid_counts = v;
        }
        if let Some(v) = self.fold_curves {
            eo.fold_curves = v;
        }
        if let Some(v) = self.hopf_curves {
            eo.hopf_curves = v;
        }
        if let Some(v) = self.max_steps {
            eo.max_steps = v;
        }
        Ok(Plan {
            model: p.model,
            controls: p.controls,
            options: eo,
        })
    }
}
