//! The one definition of every analysis request, shared by the command line
//! (`src/cli`: flags mapped onto these structs), the browser binding
//! (`src/wasm`: the option objects decode into them) and the workspace.
//!
//! Each request is a flat, serde-derived struct (`deny_unknown_fields`,
//! every field optional with a documented default, units in the names) with
//!
//! - `validate()`: the field checks (`range`: one helper and one message
//!   format per kind of check), the same for every caller;
//! - `resolve(&Aircraft)`: `validate()`, then the solver's option structs
//!   (`ModelOptions` from the aircraft file's defaults and the overrides,
//!   `PssOptions` checked against the aircraft's table limits, the
//!   analysis's own options, each also checked by the core's `validate`).
//!
//! Every request starts with the fields of [`PssRequest`] (the controls, the
//! model options and the PSS search); the sweep-based ones (sweep,
//! sensitivity, comparison) then have the sweep fields of [`SweepRequest`].
//! The structs are written by the `request!` macro so that these shared
//! fields are spelled once; [`fields`] lists a request's keys from serde
//! itself (the binding's unknown-key check, the workspace's key table).
//!
//! | request | CLI | binding |
//! |---|---|---|
//! | [`PssRequest`] | `pss` | `findAll` |
//! | [`SweepRequest`] | `sweep` (`--cycles`) | `sweep`, `cycles` |
//! | [`SimulateRequest`] | `simulate` | `simulate` |
//! | [`EnvelopeRequest`] | `envelope` | `envelope` |
//! | [`SensitivityRequest`] | `sensitivity` | `sensitivity` |
//! | [`CompareRequest`] | `compare` | `compare` |
//! | [`CasesRequest`] | `cases` | `paperCases` |

pub mod range;

mod cases;
mod envelope;
mod sim;
mod sweep;

pub use cases::CasesRequest;
pub use envelope::EnvelopeRequest;
pub use sim::{SimPlan, SimulateRequest, StartState, StepControlName};
pub use sweep::{CompareRequest, SensitivityRequest, SweepRequest};

use crate::aircraft::Aircraft;
use crate::model::{Controls, ModelOptions};
use crate::pss::PssOptions;
use crate::Result;
use range::path;

/// Defines a request struct: the shared fields of [`PssRequest`], then (with
/// `@sweep`) the sweep fields, then its own fields `name: Type = default`.
/// Generates `Default` and `pss()` (the shared fields as a [`PssRequest`]).
macro_rules! request {
    (@sweep $(#[$m:meta])* $name:ident { $($rest:tt)* }) => {
        request! {
            $(#[$m])*
            $name {
                /// The swept control: "aileron" (default), "elevator" or "rudder".
                #[serde(skip_serializing_if = "Option::is_none")]
                swept: Option<crate::branch::Swept> = None,
                /// Swept range, deg (default 0..30 step 0.5: the paper's aileron range);
                /// the step also spaces the complete PSS sets that seed the curves.
                #[serde(skip_serializing_if = "Option::is_none")]
                from_deg: Option<f64> = None,
                #[serde(skip_serializing_if = "Option::is_none")]
                to_deg: Option<f64> = None,
                #[serde(skip_serializing_if = "Option::is_none")]
                step_deg: Option<f64> = None,
                $($rest)*
            }
        }
    };
    ($(#[$m:meta])* $name:ident { $($(#[$fm:meta])* $f:ident : $t:ty = $d:expr,)* }) => {
        $(#[$m])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(default, deny_unknown_fields)]
        pub struct $name {
            /// Elevator, deg. Required (except by the envelope map, where it is
            /// the fixed third control of the da-dr map, default 0).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub de_deg: Option<f64>,
            /// Aileron, deg (default 0; the step's aileron of a time history).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub da_deg: Option<f64>,
            /// Rudder, deg (default 0).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub dr_deg: Option<f64>,
            /// Keep the q r term of the roll equation (Eq. 12 instead of 11);
            /// default the aircraft file's.
            #[serde(skip_serializing_if = "Option::is_none")]
            pub qr_term: Option<bool>,
            /// "exact" or "small_angle"; default the aircraft file's.
            #[serde(skip_serializing_if = "Option::is_none")]
            pub kinematics: Option<$crate::model::Kinematics>,
            /// "varying", "constant" or "none"; default the aircraft file's.
            #[serde(skip_serializing_if = "Option::is_none")]
            pub gravity: Option<$crate::model::Gravity>,
            /// Pitch attitude of the PSS g/V term (and of a time history's
            /// start), deg; default the aircraft file's (a time history: level).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub theta0_deg: Option<f64>,
            /// PSS search interval of alpha [lo, hi], deg; default the aircraft's.
            #[serde(skip_serializing_if = "Option::is_none")]
            pub alpha_range_deg: Option<(f64, f64)>,
            /// Alpha sample spacing of the search, deg (default 0.25).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub alpha_step_deg: Option<f64>,
            /// Largest |p| searched, rad/s (default 10).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub p_max_radps: Option<f64>,
            /// Stability from the matrix as printed in the paper (default false).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub paper_matrix: Option<bool>,
            /// Growth rate up to which an oscillatory PSS is a potential
            /// attractor, 1/s (default 0.1).
            #[serde(skip_serializing_if = "Option::is_none")]
            pub slight_growth_per_s: Option<f64>,
            $($(#[$fm])* pub $f: $t,)*
        }

        impl Default for $name {
            fn default() -> Self {
                $name {
                    de_deg: None,
                    da_deg: None,
                    dr_deg: None,
                    qr_term: None,
                    kinematics: None,
                    gravity: None,
                    theta0_deg: None,
                    alpha_range_deg: None,
                    alpha_step_deg: None,
                    p_max_radps: None,
                    paper_matrix: None,
                    slight_growth_per_s: None,
                    $($f: $d,)*
                }
            }
        }

        impl $name {
            /// This request with the shared fields of `p` and the rest default.
            #[allow(clippy::needless_update)] // PssRequest has no other fields
            pub fn from_pss(p: $crate::api::PssRequest) -> Self {
                $name {
                    de_deg: p.de_deg,
                    da_deg: p.da_deg,
                    dr_deg: p.dr_deg,
                    qr_term: p.qr_term,
                    kinematics: p.kinematics,
                    gravity: p.gravity,
                    theta0_deg: p.theta0_deg,
                    alpha_range_deg: p.alpha_range_deg,
                    alpha_step_deg: p.alpha_step_deg,
                    p_max_radps: p.p_max_radps,
                    paper_matrix: p.paper_matrix,
                    slight_growth_per_s: p.slight_growth_per_s,
                    ..Default::default()
                }
            }

            /// The shared fields (controls, model options, PSS search).
            pub fn pss(&self) -> $crate::api::PssRequest {
                $crate::api::PssRequest {
                    de_deg: self.de_deg,
                    da_deg: self.da_deg,
                    dr_deg: self.dr_deg,
                    qr_term: self.qr_term,
                    kinematics: self.kinematics,
                    gravity: self.gravity,
                    theta0_deg: self.theta0_deg,
                    alpha_range_deg: self.alpha_range_deg,
                    alpha_step_deg: self.alpha_step_deg,
                    p_max_radps: self.p_max_radps,
                    paper_matrix: self.paper_matrix,
                    slight_growth_per_s: self.slight_growth_per_s,
                }
            }
        }
    };
}
pub(crate) use request;

request! {
    /// Every PSS at one control setting (`jumpcalc pss`, `findAll`): the
    /// controls, the model options and the PSS search, shared by every request.
    PssRequest {}
}

/// What a request resolves to on an aircraft: the model options, the
/// controls (absent ones 0) and the analysis's options.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan<O> {
    pub model: ModelOptions,
    pub controls: Controls,
    pub options: O,
}

/// What the shared fields resolve to (their options: the PSS search).
pub type Resolved = Plan<PssOptions>;

impl PssRequest {
    /// The field checks, `de_deg` required.
    pub fn validate(&self) -> Result<()> {
        self.validate_at("", true)
    }

    /// The field checks with field paths under `prefix`; `need_de`: `de_deg`
    /// is required.
    pub fn validate_at(&self, prefix: &str, need_de: bool) -> Result<()> {
        if need_de {
            range::required(&path(prefix, "de_deg"), self.de_deg, "elevator, deg")?;
        }
        for (name, v) in [
            ("de_deg", self.de_deg),
            ("da_deg", self.da_deg),
            ("dr_deg", self.dr_deg),
            ("theta0_deg", self.theta0_deg),
        ] {
            if let Some(v) = v {
                range::angle_deg(&path(prefix, name), v)?;
            }
        }
        if let Some(r) = self.alpha_range_deg {
            range::alpha_range_deg(&path(prefix, "alpha_range_deg"), r)?;
        }
        if let Some(v) = self.alpha_step_deg {
            range::positive(&path(prefix, "alpha_step_deg"), v)?;
        }
        if let Some(v) = self.p_max_radps {
            range::positive(&path(prefix, "p_max_radps"), v)?;
        }
        if let Some(v) = self.slight_growth_per_s {
            range::non_negative(&path(prefix, "slight_growth_per_s"), v)?;
        }
        Ok(())
    }

    /// [`validate`](Self::validate), then the options on `ac`.
    pub fn resolve(&self, ac: &Aircraft) -> Result<Resolved> {
        self.resolve_at(ac, "", true)
    }

    /// [`validate_at`](Self::validate_at), then the model options (the file's
    /// defaults with the overrides), the PSS options (inside the aircraft's
    /// table limits) and the controls (absent ones 0).
    pub fn resolve_at(&self, ac: &Aircraft, prefix: &str, need_de: bool) -> Result<Resolved> {
        self.validate_at(prefix, need_de)?;
        let mut model = ac.defaults;
        if let Some(v) = self.qr_term {
            model.qr_term = v;
        }
        if let Some(v) = self.kinematics {
            model.kinematics = v;
        }
        if let Some(v) = self.gravity {
            model.gravity = v;
        }
        if let Some(v) = self.theta0_deg {
            model.theta0_deg = v;
        }
        let mut pss = PssOptions {
            alpha_range_deg: self.alpha_range_deg.unwrap_or(ac.alpha_range_deg),
            ..Default::default()
        };
        if let Some(v) = self.alpha_step_deg {
            pss.alpha_step_deg = v;
        }
        if let Some(v) = self.p_max_radps {
            pss.p_max_radps = v;
        }
        if let Some(v) = self.paper_matrix {
            pss.stability.paper_matrix = v;
        }
        if let Some(v) = self.slight_growth_per_s {
            pss.stability.slight_growth_per_s = v;
        }
        range::within_tables(
            &path(prefix, "alpha_range_deg"),
            pss.alpha_range_deg,
            ac.table_limits_deg,
        )?;
        pss.validate()?;
        let controls = Controls::from_deg(
            self.de_deg.unwrap_or(0.0),
            self.da_deg.unwrap_or(0.0),
            self.dr_deg.unwrap_or(0.0),
        );
        Ok(Plan {
            model,
            controls,
            options: pss,
        })
    }
}

/// The keys of a request (or any struct deriving `Deserialize`), from serde
/// itself: what the binding accepts in an option object.
pub fn fields<'de, T: serde::Deserialize<'de>>() -> &'static [&'static str] {
    struct Probe(Option<&'static [&'static str]>);
    #[derive(Debug)]
    struct Stop;
    impl std::fmt::Display for Stop {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("field probe")
        }
    }
    impl std::error::Error for Stop {}
    impl serde::de::Error for Stop {
        fn custom<M: std::fmt::Display>(_: M) -> Self {
            Stop
        }
    }
    impl<'de> serde::Deserializer<'de> for &mut Probe {
        type Error = Stop;
        fn deserialize_any<V: serde::de::Visitor<'de>>(
            self,
            _: V,
        ) -> std::result::Result<V::Value, Stop> {
            Err(Stop)
        }
        fn deserialize_struct<V: serde::de::Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> std::result::Result<V::Value, Stop> {
            self.0 = Some(fields);
            Err(Stop)
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
            bytes byte_buf option unit unit_struct newtype_struct seq tuple
            tuple_struct map enum identifier ignored_any
        }
    }
    let mut p = Probe(None);
    let _ = T::deserialize(&mut p);
    p.0.unwrap_or(&[])
}

#[cfg(test)]
mod tests;
