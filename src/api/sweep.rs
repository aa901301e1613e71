//! The sweep-based requests: a branch diagram (with its limit cycles), the
//! sensitivity of the critical input, and the comparison of two aircraft.

use super::range::{self, path};
use super::{request, Plan};
use crate::aircraft::Aircraft;
use crate::branch::SweepOptions;
use crate::cycles::CycleOptions;
use crate::envelope::{CompareOptions, SensitivityOptions};
use crate::Result;

request! {
    @sweep
    /// A branch diagram in one control (`jumpcalc sweep`, `sweep`; with
    /// `cycles`, also the limit-cycle families from its Hopf points).
    SweepRequest {
        /// Also continue the limit-cycle families from every Hopf point
        /// (docs/cycles.md). Default false.
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        cycles: bool = false,
        /// Most orbits of one family (default 100, 1..=10000).
        #[serde(skip_serializing_if = "Option::is_none")]
        max_orbits: Option<usize> = None,
    }
}

request! {
    @sweep
    /// Sensitivity of the critical input (the fold of the basic solution) to
    /// every parameter (`jumpcalc sensitivity`, `sensitivity`).
    SensitivityRequest {
        /// Which jump of the sweep (0: the first in increasing control); default 0, at most 99.
        #[serde(skip_serializing_if = "Option::is_none")]
        jump: Option<usize> = None,
        /// Relative step of the finite-difference check; 0 skips it. Default 1e-4.
        #[serde(skip_serializing_if = "Option::is_none")]
        fd_relative_step: Option<f64> = None,
    }
}

request! {
    @sweep
    /// Two aircraft (A and B, given by the caller: a second file, a preset
    /// or A with scaled parameters) swept alike (`jumpcalc compare`, `compare`).
    CompareRequest {}
}

/// The sweep fields' checks and options, shared by the three requests.
macro_rules! sweep_methods {
    ($name:ident) => {
        impl $name {
            /// The swept range with its defaults: (from, to, step), deg.
            pub fn sweep_range_deg(&self) -> (f64, f64, f64) {
                let d = SweepOptions::default();
                (
                    self.from_deg.unwrap_or(d.from_deg),
                    self.to_deg.unwrap_or(d.to_deg),
                    self.step_deg.unwrap_or(d.step_deg),
                )
            }

            fn validate_sweep(&self, prefix: &str) -> Result<()> {
                self.pss().validate_at(prefix, true)?;
                let (a, b, h) = self.sweep_range_deg();
                range::range_deg(prefix, a, b, h)?;
                Ok(())
            }

            fn resolve_sweep(&self, ac: &Aircraft, prefix: &str) -> Result<Plan<SweepOptions>> {
                self.validate_sweep(prefix)?;
                let p = self.pss().resolve_at(ac, prefix, true)?;
                let (from_deg, to_deg, step_deg) = self.sweep_range_deg();
                let so = SweepOptions {
                    swept: self.swept.unwrap_or_default(),
                    from_deg,
                    to_deg,
                    step_deg,
                    pss: p.options,
                    ..Default::default()
                };
                so.validate()?;
                Ok(Plan {
                    model: p.model,
                    controls: p.controls,
                    options: so,
                })
            }
        }
    };
}
sweep_methods!(SweepRequest);
sweep_methods!(SensitivityRequest);
sweep_methods!(CompareRequest);

impl SweepRequest {
    pub fn validate(&self) -> Result<()> {
        self.validate_at("")
    }

    /// The field checks (`max_orbits` is checked by `resolve`, with the
    /// cycle options: a `LimitExceeded`).
    pub fn validate_at(&self, prefix: &str) -> Result<()> {
        self.validate_sweep(prefix)
    }

    /// The sweep options; with `cycles`, also the cycle options.
    pub fn resolve(&self, ac: &Aircraft) -> Result<Plan<(SweepOptions, Option<CycleOptions>)>> {
        self.validate()?;
        let p = self.resolve_sweep(ac, "")?;
        let cycles = if self.cycles || self.max_orbits.is_some() {
            let mut co = CycleOptions::default();
            if let Some(n) = self.max_orbits {
                co.max_orbits = n;
            }
            co.validate()?;
            self.cycles.then_some(co)
        } else {
            None
        };
        Ok(Plan {
            model: p.model,
            controls: p.controls,
            options: (p.options, cycles),
        })
    }
}

impl SensitivityRequest {
    pub fn validate(&self) -> Result<()> {
        self.validate_at("")
    }

    pub fn validate_at(&self, prefix: &str) -> Result<()> {
        self.validate_sweep(prefix)?;
        if let Some(j) = self.jump {
            range::count(&path(prefix, "jump"), j, 0, 99)?;
        }
        if let Some(v) = self.fd_relative_step {
            range::within(&path(prefix, "fd_relative_step"), v, 0.0, 0.1)?;
        }
        Ok(())
    }

    pub fn resolve(&self, ac: &Aircraft) -> Result<Plan<SensitivityOptions>> {
        self.validate()?;
        let p = self.resolve_sweep(ac, "")?;
        let d = SensitivityOptions::default();
        Ok(Plan {
            model: p.model,
            controls: p.controls,
            options: SensitivityOptions {
                sweep: p.options,
                jump: self.jump.unwrap_or(d.jump),
                fd_relative_step: self.fd_relative_step.unwrap_or(d.fd_relative_step),
            },
        })
    }
}

impl CompareRequest {
    pub fn validate(&self) -> Result<()> {
        self.validate_sweep("")
    }

    /// The options of both sweeps (model options: A's file defaults with the overrides).
    pub fn resolve(&self, ac: &Aircraft) -> Result<Plan<CompareOptions>> {
        let p = self.resolve_sweep(ac, "")?;
        Ok(Plan {
            model: p.model,
            controls: p.controls,
            options: CompareOptions { sweep: p.options },
        })
    }
}
