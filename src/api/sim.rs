//! A time history of (A1)-(A7) under a control schedule (docs/simulate.md).

use super::range::{self, path};
use super::{request, Plan};
use crate::aircraft::Aircraft;
use crate::model::{Controls, DEG};
use crate::pss::PssOptions;
use crate::sim::schedule::{Action, ScheduleItem, Surface};
use crate::sim::verify::VerifyOptions;
use crate::sim::{Initial, Scenario, Schedule, SimOptions, StepControl, Theta0};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// The integrator's step-size controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepControlName {
    /// Gustafsson / Hairer PI controller (the default).
    Pi,
    /// The classic controller.
    Standard,
}

/// An explicit starting state instead of the trim (absent fields 0; theta
/// defaults to `theta0_deg` or 0).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StartState {
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    pub alpha_deg: f64,
    pub beta_deg: f64,
    pub phi_deg: f64,
    pub theta_deg: Option<f64>,
}

request! {
    /// A time history (`jumpcalc simulate`, `simulate`): from the symmetric
    /// trim at `de_deg` (da = dr = 0; theta0 level unless `theta0_deg`), either
    /// a `schedule` or one step (or ramp) of `da_deg` (and `dr_deg`) at `t_step_s`.
    SimulateRequest {
        /// A control schedule in the CLI syntax ("0:da=18;5:da=24", see
        /// docs/simulate.md); replaces da_deg / dr_deg / t_step_s / ramp_s.
        #[serde(skip_serializing_if = "Option::is_none")]
        schedule: Option<String> = None,
        /// Time of the single step, s (default 1).
        #[serde(skip_serializing_if = "Option::is_none")]
        t_step_s: Option<f64> = None,
        /// Duration of its ramp, s (default 0: a step).
        #[serde(skip_serializing_if = "Option::is_none")]
        ramp_s: Option<f64> = None,
        /// End time, s (default 20; the command line's `--t-end` default is 30).
        #[serde(skip_serializing_if = "Option::is_none")]
        t_end_s: Option<f64> = None,
        /// Sample interval, s (default 0.05).
        #[serde(skip_serializing_if = "Option::is_none")]
        dt_s: Option<f64> = None,
        /// Compare the end of the run with the PSS of the final controls
        /// (continues the starting branch: can take many seconds). Default false.
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        verify: bool = false,
        /// Also record every accepted integrator step. Default false.
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        raw: bool = false,
        /// Integrator tolerances (default 1e-8 and 1e-10), largest step, s
        /// (default 0.25), most step attempts (default 1000000), controller
        /// (default "pi").
        #[serde(skip_serializing_if = "Option::is_none")]
        rtol: Option<f64> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        atol: Option<f64> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        h_max_s: Option<f64> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        max_steps: Option<usize> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        step_control: Option<StepControlName> = None,
        /// The run stops beyond these, deg (default 90 and 60).
        #[serde(skip_serializing_if = "Option::is_none")]
        alpha_limit_deg: Option<f64> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        beta_limit_deg: Option<f64> = None,
        /// An explicit starting state instead of the trim.
        #[serde(skip_serializing_if = "Option::is_none")]
        start: Option<StartState> = None,
        /// Verification: final window, s (default 5), and the distance from
        /// the starting branch that counts as a jump (default 0.75).
        #[serde(skip_serializing_if = "Option::is_none")]
        window_s: Option<f64> = None,
        #[serde(skip_serializing_if = "Option::is_none")]
        jump_distance: Option<f64> = None,
    }
}

/// What a time-history request resolves to.
#[derive(Debug, Clone, PartialEq)]
pub struct SimPlan {
    pub scenario: Scenario,
    pub pss: PssOptions,
    pub sim: SimOptions,
    /// With `verify`.
    pub verify: Option<VerifyOptions>,
}

impl SimulateRequest {
    pub fn validate(&self) -> Result<()> {
        self.validate_at("")
    }

    pub fn validate_at(&self, prefix: &str) -> Result<()> {
        self.pss().validate_at(prefix, true)?;
        let f = |name: &str| path(prefix, name);
        if self.schedule.is_none() && self.da_deg.is_none() {
            return Err(Error::option(
                f("schedule"),
                "give da_deg (a step) or schedule (e.g. \"0:da=18;5:da=24\")",
            ));
        }
        for (name, v) in [("t_step_s", self.t_step_s), ("ramp_s", self.ramp_s)] {
            if let Some(v) = v {
                range::non_negative(&f(name), v)?;
            }
        }
        for (name, v) in [
            ("t_end_s", self.t_end_s),
            ("dt_s", self.dt_s),
            ("rtol", self.rtol),
            ("atol", self.atol),
            ("h_max_s", self.h_max_s),
            ("alpha_limit_deg", self.alpha_limit_deg),
            ("beta_limit_deg", self.beta_limit_deg),
            ("window_s", self.window_s),
            ("jump_distance", self.jump_distance),
        ] {
            if let Some(v) = v {
                range::positive(&f(name), v)?;
            }
        }
        if let Some(n) = self.max_steps {
            range::count(&f("max_steps"), n, 1, 1_000_000_000)?;
        }
        if let Some(s) = &self.start {
            for (name, v) in [
                ("start.p_radps", s.p_radps),
                ("start.q_radps", s.q_radps),
                ("start.r_radps", s.r_radps),
            ] {
                range::within(&f(name), v, -100.0, 100.0)?;
            }
            for (name, v) in [
                ("start.alpha_deg", Some(s.alpha_deg)),
                ("start.beta_deg", Some(s.beta_deg)),
                ("start.phi_deg", Some(s.phi_deg)),
                ("start.theta_deg", s.theta_deg),
            ] {
                if let Some(v) = v {
                    range::within(&f(name), v, -360.0, 360.0)?;
                }
            }
        }
        Ok(())
    }

    /// The control schedule: `schedule`, or the single step.
    fn schedule(&self) -> Result<Schedule> {
        if let Some(text) = &self.schedule {
            return Schedule::parse(text);
        }
        let (t, ramp) = (self.t_step_s.unwrap_or(1.0), self.ramp_s.unwrap_or(0.0));
        let action = |to: f64| {
            if ramp > 0.0 {
                Action::Ramp {
                    from: None,
                    to,
                    duration: ramp,
                }
            } else {
                Action::Set(to)
            }
        };
        let mut items = vec![ScheduleItem {
            t,
            surface: Surface::Da,
            action: action(self.da_deg.unwrap_or(0.0)),
        }];
        match self.dr_deg {
            Some(dr) if dr != 0.0 => items.push(ScheduleItem {
                t,
                surface: Surface::Dr,
                action: action(dr),
            }),
            _ => {}
        }
        Schedule::new(items)
    }

    pub fn resolve(&self, ac: &Aircraft) -> Result<Plan<SimPlan>> {
        self.validate()?;
        let p = self.pss().resolve_at(ac, "", true)?;
        let mut so = SimOptions::default();
        so.t_end = self.t_end_s.unwrap_or(20.0);
        so.dt = self.dt_s.unwrap_or(so.dt);
        so.raw = self.raw;
        so.alpha_limit_deg = self.alpha_limit_deg.unwrap_or(so.alpha_limit_deg);
        so.beta_limit_deg = self.beta_limit_deg.unwrap_or(so.beta_limit_deg);
        let io = &mut so.integrator;
        io.rtol = self.rtol.unwrap_or(io.rtol);
        io.atol = self.atol.unwrap_or(io.atol);
        io.h_max = self.h_max_s.unwrap_or(io.h_max);
        io.max_steps = self.max_steps.unwrap_or(io.max_steps);
        if let Some(c) = self.step_control {
            io.control = match c {
                StepControlName::Pi => StepControl::Pi,
                StepControlName::Standard => StepControl::Standard,
            };
        }
        so.validate()?;
        let verify = self.verify.then(|| {
            let mut vo = VerifyOptions::default();
            vo.window_s = self.window_s.unwrap_or(vo.window_s);
            vo.jump_distance = self.jump_distance.unwrap_or(vo.jump_distance);
            vo
        });
        let theta0 = self.theta0_deg;
        let initial = match &self.start {
            Some(s) => Initial::State([
                s.r_radps,
                s.q_radps,
                s.alpha_deg * DEG,
                s.beta_deg * DEG,
                s.p_radps,
                s.phi_deg * DEG,
                s.theta_deg.or(theta0).unwrap_or(0.0) * DEG,
            ]),
            None => Initial::Trim(theta0.map_or(Theta0::Level, Theta0::Deg)),
        };
        let scenario = Scenario {
            base: Controls::from_deg(self.de_deg.unwrap_or(0.0), 0.0, 0.0),
            schedule: self.schedule()?,
            initial,
        };
        Ok(Plan {
            model: p.model,
            controls: scenario.base,
            options: SimPlan {
                scenario,
                pss: p.options,
                sim: so,
                verify,
            },
        })
    }
}
