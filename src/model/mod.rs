//! The aircraft model in the form the solver uses: plain dimensional
//! derivatives as functions of alpha (the aircraft-file "form 2"), the
//! inertia-coupling factors, and g/V.
//!
//! Form 1 files (nondimensional coefficients) are converted to this once, at
//! load time (see `crate::aircraft`). Working with plain (non-caret)
//! derivatives and the J factors, rather than dividing by J to get caret
//! derivatives, keeps every equation finite when an inertia difference is
//! zero; the caret forms of the spec are the same equations divided by J.

pub mod curve;
pub mod equations;
pub mod fast;

pub use curve::{Curve, Extrapolation, Interpolation, Table};
pub use fast::{CoeffSource, FastCoeffs};

/// Number of coefficient curves of a [`Model`].
pub(crate) const NSLOTS: usize = 25;

use serde::{Deserialize, Serialize};

/// Degrees to radians.
pub const DEG: f64 = std::f64::consts::PI / 180.0;

/// Roll equation (A5): p' = -Jx q r + roll.beta beta + roll.p p + roll.q q + roll.r r + roll.da da + roll.dr dr.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RollDerivs {
    pub beta: Curve,
    pub p: Curve,
    pub q: Curve,
    pub r: Curve,
    pub da: Curve,
    pub dr: Curve,
}

/// Pitch equation (A2): q' = Jy p r + const + alpha*alpha + q*q + alphadot*alpha' + de*de.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PitchDerivs {
    pub constant: Curve,
    pub alpha: Curve,
    pub q: Curve,
    pub alphadot: Curve,
    pub de: Curve,
}

/// Yaw equation (A1): r' = -Jz p q + yaw.beta beta + yaw.p p + yaw.q q + yaw.r r + yaw.da da + yaw.dr dr.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct YawDerivs {
    pub beta: Curve,
    pub p: Curve,
    pub q: Curve,
    pub r: Curve,
    pub da: Curve,
    pub dr: Curve,
}

/// Alpha equation (A3): alpha' = q - p beta + const + alpha*alpha + de*de + (g/V) cos(theta) cos(phi).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AlphaDerivs {
    pub constant: Curve,
    pub alpha: Curve,
    pub de: Curve,
}

/// Sideslip equation (A4): beta' = -r cos(alpha) + p sin(alpha) + beta*beta + p*p + r*r + da*da + dr*dr + (g/V) cos(theta) sin(phi).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BetaDerivs {
    pub beta: Curve,
    pub p: Curve,
    pub r: Curve,
    pub da: Curve,
    pub dr: Curve,
}

/// Plain dimensional model, principal axes, radians and seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// (Iz - Iy) / Ix
    pub jx: f64,
    /// (Iz - Ix) / Iy
    pub jy: f64,
    /// (Iy - Ix) / Iz
    pub jz: f64,
    /// g / V (1/s)
    pub g_over_v: f64,
    pub roll: RollDerivs,
    pub pitch: PitchDerivs,
    pub yaw: YawDerivs,
    pub alpha: AlphaDerivs,
    pub beta: BetaDerivs,
}

/// All derivatives evaluated at one alpha. `m0` and `z0` are the total
/// alpha-dependent pitch and normal-force terms (const + alpha-coefficient * alpha).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Coeffs {
    pub l_b: f64,
    pub l_p: f64,
    pub l_q: f64,
    pub l_r: f64,
    pub l_da: f64,
    pub l_dr: f64,
    pub m0: f64,
    pub m_q: f64,
    pub m_ad: f64,
    pub m_de: f64,
    pub n_b: f64,
    pub n_p: f64,
    pub n_q: f64,
    pub n_r: f64,
    pub n_da: f64,
    pub n_dr: f64,
    pub z0: f64,
    pub z_de: f64,
    pub y_b: f64,
    pub y_p: f64,
    pub y_r: f64,
    pub y_da: f64,
    pub y_dr: f64,
}

impl Model {
    /// The curves in slot order: the 21 plain derivatives in the field order
    /// of [`Coeffs`] (without m0, z0), then pitch.constant, pitch.alpha,
    /// alpha.constant, alpha.alpha (see [`Model::assemble`]).
    pub(crate) fn slot_curves(&self) -> [&Curve; NSLOTS] {
        [
            &self.roll.beta,
            &self.roll.p,
            &self.roll.q,
            &self.roll.r,
            &self.roll.da,
            &self.roll.dr,
            &self.pitch.q,
            &self.pitch.alphadot,
            &self.pitch.de,
            &self.yaw.beta,
            &self.yaw.p,
            &self.yaw.q,
            &self.yaw.r,
            &self.yaw.da,
            &self.yaw.dr,
            &self.alpha.de,
            &self.beta.beta,
            &self.beta.p,
            &self.beta.r,
            &self.beta.da,
            &self.beta.dr,
            &self.pitch.constant,
            &self.pitch.alpha,
            &self.alpha.constant,
            &self.alpha.alpha,
        ]
    }

    /// Coefficients from the values `v` and slopes `d` of the slot curves.
    #[inline]
    pub(crate) fn assemble(v: &[f64; NSLOTS], d: &[f64; NSLOTS], alpha: f64) -> (Coeffs, Coeffs) {
        let mut cd = Self::from_slots(d);
        let (dc, k, dk) = (d[21], v[22], d[22]);
        cd.m0 = dc + k + dk * alpha;
        let (dc, k, dk) = (d[23], v[24], d[24]);
        cd.z0 = dc + k + dk * alpha;
        (Self::assemble_values(v, alpha), cd)
    }

    /// The values half of [`Model::assemble`].
    #[inline]
    pub(crate) fn assemble_values(v: &[f64; NSLOTS], alpha: f64) -> Coeffs {
        let mut cv = Self::from_slots(v);
        // Totals with an explicit alpha-proportional part: f = c(a) + k(a) a.
        cv.m0 = v[21] + v[22] * alpha;
        cv.z0 = v[23] + v[24] * alpha;
        cv
    }

    #[inline]
    fn from_slots(x: &[f64; NSLOTS]) -> Coeffs {
        Coeffs {
            l_b: x[0],
            l_p: x[1],
            l_q: x[2],
            l_r: x[3],
            l_da: x[4],
            l_dr: x[5],
            m0: 0.0,
            m_q: x[6],
            m_ad: x[7],
            m_de: x[8],
            n_b: x[9],
            n_p: x[10],
            n_q: x[11],
            n_r: x[12],
            n_da: x[13],
            n_dr: x[14],
            z0: 0.0,
            z_de: x[15],
            y_b: x[16],
            y_p: x[17],
            y_r: x[18],
            y_da: x[19],
            y_dr: x[20],
        }
    }

    /// Values and alpha-slopes of every derivative at `alpha` (radians).
    pub fn coeffs_with_slopes(&self, alpha: f64) -> (Coeffs, Coeffs) {
        let curves = self.slot_curves();
        let mut v = [0.0; NSLOTS];
        let mut d = [0.0; NSLOTS];
        for k in 0..NSLOTS {
            (v[k], d[k]) = curves[k].eval(alpha);
        }
        Self::assemble(&v, &d, alpha)
    }

    /// Values only at `alpha` (radians).
    pub fn coeffs(&self, alpha: f64) -> Coeffs {
        self.coeffs_with_slopes(alpha).0
    }

    /// Every table breakpoint of every curve (radians), sorted, deduplicated.
    /// Sampling in alpha includes these so that kinks are never straddled.
    pub fn breakpoints(&self) -> Vec<f64> {
        let curves: [&Curve; 23] = [
            &self.roll.beta,
            &self.roll.p,
            &self.roll.q,
            &self.roll.r,
            &self.roll.da,
            &self.roll.dr,
            &self.pitch.constant,
            &self.pitch.alpha,
            &self.pitch.q,
            &self.pitch.alphadot,
            &self.pitch.de,
            &self.yaw.beta,
            &self.yaw.p,
            &self.yaw.q,
            &self.yaw.r,
            &self.yaw.da,
            &self.yaw.dr,
            &self.alpha.constant,
            &self.alpha.alpha,
            &self.alpha.de,
            &self.beta.beta,
            &self.beta.p,
            &self.beta.r,
        ];
        let mut v: Vec<f64> = curves
            .iter()
            .flat_map(|c| c.breakpoints().iter().copied())
            .chain(self.beta.da.breakpoints().iter().copied())
            .chain(self.beta.dr.breakpoints().iter().copied())
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        v
    }
}

/// Gravity in the force equations (spec section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Gravity {
    /// g/V cos(theta) cos(phi) etc. with theta, phi integrated (the paper's time histories).
    #[default]
    Varying,
    /// phi = 0 and theta = theta0 frozen in the g/V terms (what the PSS assumes).
    Constant,
    /// g/V = 0.
    None,
}

/// Kinematic terms of the sideslip equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Kinematics {
    /// -r cos(alpha) + p sin(alpha).
    #[default]
    Exact,
    /// cos(alpha) -> 1, sin(alpha) -> alpha (Schy & Hannah's linear setting).
    SmallAngle,
}

/// Options of the model equations shared by PSS, stability and simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelOptions {
    /// Keep the q r product in the PSS roll equation (5) (Eq. 12 instead of Eq. 11). Default false
    /// (the paper). Time histories always include it.
    pub qr_term: bool,
    /// Default exact.
    pub kinematics: Kinematics,
    /// Gravity in time histories. PSS always freeze phi = 0, theta = theta0 (or g/V = 0 with `None`).
    /// Default varying.
    pub gravity: Gravity,
    /// Pitch attitude frozen in the PSS g/V term, degrees. Default 0 (the paper's analysis settings).
    pub theta0_deg: f64,
}

impl Default for ModelOptions {
    fn default() -> Self {
        ModelOptions {
            qr_term: false,
            kinematics: Kinematics::Exact,
            gravity: Gravity::Varying,
            theta0_deg: 0.0,
        }
    }
}

impl ModelOptions {
    /// g/V cos(theta0) as used by the PSS equations (zero when gravity is off).
    pub fn pss_gravity(&self, model: &Model) -> f64 {
        match self.gravity {
            Gravity::None => 0.0,
            _ => model.g_over_v * (self.theta0_deg * DEG).cos(),
        }
    }
}

/// Control deflections, radians, in the paper's sign convention (positive
/// aileron gives positive roll rate on the basic branch; negative elevator is nose up).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Controls {
    pub de_rad: f64,
    pub da_rad: f64,
    pub dr_rad: f64,
}

impl Controls {
    pub fn from_deg(de_deg: f64, da_deg: f64, dr_deg: f64) -> Self {
        Controls {
            de_rad: de_deg * DEG,
            da_rad: da_deg * DEG,
            dr_rad: dr_deg * DEG,
        }
    }
}

/// The five PSS / short-period state variables in the paper's order (r, q, alpha, beta, p).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct State5 {
    pub r: f64,
    pub q: f64,
    pub alpha: f64,
    pub beta: f64,
    pub p: f64,
}

impl State5 {
    pub fn to_array(self) -> [f64; 5] {
        [self.r, self.q, self.alpha, self.beta, self.p]
    }
    pub fn from_array(a: [f64; 5]) -> Self {
        State5 {
            r: a[0],
            q: a[1],
            alpha: a[2],
            beta: a[3],
            p: a[4],
        }
    }
}
