//! A JSBSim aircraft at one flight condition as an [`AeroModel`]: the state
//! and controls become the file's properties, every other input is held at a
//! stated default (overridable), and forces and moments become body-axis
//! coefficients about the cg.

use super::mass::MassState;
use super::props::{derived, input_default, FlightState};
use super::JsbsimFile;
use crate::aeromodel::{AeroModel, AeroState, BodyCoeffs, MassGeometry, ModelInfo};
use crate::atmosphere;
use crate::{Error, Result};

/// The flight condition a user chooses.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Condition {
    /// Mach number (with `altitude_ft`, standard atmosphere).
    pub mach: Option<f64>,
    pub altitude_ft: f64,
    /// True airspeed and dynamic pressure instead of Mach (both or neither).
    pub v_fps: Option<f64>,
    pub qbar_psf: Option<f64>,
    /// Weight instead of the file's loaded weight (cg and inertia as loaded).
    pub weight_lbs: Option<f64>,
    /// Input properties held at other values than the defaults.
    pub inputs: Vec<(String, f64)>,
    /// The file's name, for the provenance (`source`) of a reduced aircraft.
    pub file_name: String,
    /// Control position properties instead of the detected ones.
    pub elevator: Option<String>,
    pub aileron: Option<String>,
    pub rudder: Option<String>,
}

/// Speeds and air of a resolved condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    pub v_fps: f64,
    pub mach: f64,
    pub rho_slugft3: f64,
    pub qbar_psf: f64,
    pub altitude_ft: f64,
}

impl Condition {
    pub fn air(&self) -> Result<Air> {
        let atm = atmosphere::at(self.altitude_ft, &atmosphere::JSBSIM)?;
        match (self.mach, self.v_fps, self.qbar_psf) {
            (Some(m), None, None) => {
                if !(m > 0.0 && m < 30.0) {
                    return Err(Error::invalid("mach", Some(m), "must be in (0, 30)"));
                }
                let v = m * atm.sound_fps;
                Ok(Air {
                    v_fps: v,
                    mach: m,
                    rho_slugft3: atm.rho_slugft3,
                    qbar_psf: 0.5 * atm.rho_slugft3 * v * v,
                    altitude_ft: self.altitude_ft,
                })
            }
            (None, Some(v), Some(q)) => {
                if !(v > 0.0 && v.is_finite() && q > 0.0 && q.is_finite()) {
                    return Err(Error::invalid(
                        "v_fps",
                        Some(v),
                        "V and qbar must be positive",
                    ));
                }
                Ok(Air {
                    v_fps: v,
                    mach: v / atm.sound_fps,
                    rho_slugft3: 2.0 * q / (v * v),
                    qbar_psf: q,
                    altitude_ft: self.altitude_ft,
                })
            }
            _ => Err(Error::InvalidOption {
                option: "condition".into(),
                reason: "give either Mach (with altitude) or both V and qbar".into(),
            }),
        }
    }
}

/// One control and the properties it sets.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlMap {
    /// (property index, factor) pairs: property = factor * control angle.
    pub targets: Vec<(usize, f64)>,
    /// |angle| properties (`fcs/mag-elevator-pos-rad`).
    pub magnitude: Vec<usize>,
    /// The file's sign relative to jumpcalc's (+1 or -1).
    pub sign: f64,
    pub name: String,
}

/// The aircraft at one condition.
#[derive(Debug, Clone)]
pub struct JsbsimAero {
    pub file: JsbsimFile,
    pub air: Air,
    pub mass: MassState,
    base: Vec<f64>,
    clsq: Option<usize>,
    pub elevator: ControlMap,
    pub aileron: ControlMap,
    pub rudder: ControlMap,
    /// Loader notes: every input and its value, every assumption.
    pub notes: Vec<String>,
    /// What the user must see (control positions the reader cannot set).
    pub warnings: Vec<String>,
    file_name: String,
}

const ELEVATOR: [&str; 1] = ["fcs/elevator-pos-rad"];
const AILERON: [&str; 2] = ["fcs/left-aileron-pos-rad", "fcs/aileron-pos-rad"];
const RUDDER: [&str; 1] = ["fcs/rudder-pos-rad"];

fn control(
    file: &JsbsimFile,
    what: &str,
    chosen: &Option<String>,
    candidates: &[&str],
    notes: &mut Vec<String>,
) -> Result<ControlMap> {
    let mut targets = Vec::new();
    let mut magnitude = Vec::new();
    let mut used = Vec::new();
    match chosen {
        Some(p) => {
            let i = file.props.get(p).ok_or_else(|| Error::InvalidOption {
                option: what.into(),
                reason: format!("the aerodynamics do not read `{p}`"),
            })?;
            targets.push((i, 1.0));
            used.push(p.clone());
        }
        None => {
            for c in candidates {
                if let Some(i) = file.props.get(c) {
                    targets.push((i, 1.0));
                    used.push(c.to_string());
                }
            }
            if what == "aileron" {
                // JSBSim's FCS moves the right aileron opposite to the left.
                if let Some(i) = file.props.get("fcs/right-aileron-pos-rad") {
                    targets.push((i, -1.0));
                    used.push("-fcs/right-aileron-pos-rad".into());
                }
            }
            if what == "elevator" {
                if let Some(i) = file.props.get("fcs/mag-elevator-pos-rad") {
                    magnitude.push(i);
                    used.push("|fcs/mag-elevator-pos-rad|".into());
                }
            }
        }
    }
    if used.is_empty() {
        notes.push(format!(
            "{what}: the aerodynamics read none of {candidates:?}; it has no effect"
        ));
    } else {
        notes.push(format!("{what}: {}", used.join(", ")));
    }
    Ok(ControlMap {
        targets,
        magnitude,
        sign: 1.0,
        name: what.into(),
    })
}

impl JsbsimAero {
    pub fn new(file: JsbsimFile, cond: &Condition) -> Result<Self> {
        let air = cond.air()?;
        let mut mass = file.mass.total();
        let mut notes = vec![format!(
            "JSBSim aircraft `{}`: aerodynamics evaluated as JSBSim 1.3 does (tables clamped at their ends); moments moved from the AERORP to the loaded cg ({:.3}, {:.3}, {:.3}) in",
            file.name, mass.cg_in[0], mass.cg_in[1], mass.cg_in[2]
        )];
        notes.push(format!(
            "condition: V {:.3} ft/s, Mach {:.4}, altitude {} ft, density {:.6e} slug/ft^3",
            air.v_fps, air.mach, air.altitude_ft, air.rho_slugft3
        ));
        notes.extend(file.notes.iter().cloned());
        if let Some(w) = cond.weight_lbs {
            if !(w > 0.0 && w.is_finite()) {
                return Err(Error::invalid("weight_lbs", Some(w), "must be positive"));
            }
            notes.push(format!(
                "weight {w} lb instead of the file's {:.1} lb; cg and inertia as loaded",
                mass.weight_lbs
            ));
            mass.weight_lbs = w;
        }
        let mut notes_c = Vec::new();
        let elevator = control(&file, "elevator", &cond.elevator, &ELEVATOR, &mut notes_c)?;
        let aileron = control(&file, "aileron", &cond.aileron, &AILERON, &mut notes_c)?;
        let rudder = control(&file, "rudder", &cond.rudder, &RUDDER, &mut notes_c)?;
        let g = &file.metrics.geometry;
        let mut base = vec![0.0; file.props.len()];
        let clsq = file.props.get("aero/cl-squared");
        let controlled: Vec<usize> = [&elevator, &aileron, &rudder]
            .iter()
            .flat_map(|c| {
                c.targets
                    .iter()
                    .map(|t| t.0)
                    .chain(c.magnitude.iter().copied())
            })
            .collect();
        let probe = FlightState::default();
        let mut warnings = Vec::new();
        for (i, name) in file.props.names().iter().enumerate() {
            let control_like = ["elevator", "aileron", "rudder"]
                .iter()
                .any(|c| name.contains(c))
                && name.starts_with("fcs/")
                && !name.ends_with("-pos-rad");
            if control_like && !controlled.contains(&i) {
                warnings.push(format!(
                    "the aerodynamics read `{name}`, a control position in other units that the reader cannot derive from the surface angle (it depends on the file's FCS limits): held at its input value (--set {name}=VALUE), so that part of the control's effect is not in the derivatives"
                ));
            }
        }
        for (i, name) in file.props.names().iter().enumerate() {
            if derived(name, &probe, g).is_some() || Some(i) == clsq || controlled.contains(&i) {
                continue;
            }
            let declared = file.declared.iter().find(|d| d.0 == i).map(|d| d.1);
            let (v, why) = match (cond.inputs.iter().find(|(n, _)| n == name), declared) {
                (Some((_, v)), _) => (*v, "set by the user"),
                (None, Some(v)) => (v, "declared by the file"),
                (None, None) => input_default(name, air.altitude_ft, g.b_ft),
            };
            base[i] = v;
            notes.push(format!("input {name} = {v} ({why})"));
        }
        for (n, _) in &cond.inputs {
            if file.props.get(n).is_none() {
                return Err(Error::InvalidOption {
                    option: "input".into(),
                    reason: format!("the aerodynamics do not read `{n}`"),
                });
            }
        }
        if clsq.is_some() {
            notes.push("aero/cl-squared: the square of this state's own lift coefficient (JSBSim uses the previous time step's)".into());
        }
        notes.extend(notes_c);
        let mut me = JsbsimAero {
            file,
            air,
            mass,
            base,
            clsq,
            elevator,
            aileron,
            rudder,
            notes,
            warnings,
            file_name: cond.file_name.clone(),
        };
        me.detect_signs()?;
        let all = me.all_alpha_breakpoints();
        let lim = ALPHA_ROW_LIMIT_DEG.to_radians();
        if all.iter().any(|a| a.abs() > lim) {
            me.notes.push(format!(
                "alpha breakpoints beyond +-{ALPHA_ROW_LIMIT_DEG} deg (the file's reach {:.1}..{:.1} deg) replaced by rows at +-{ALPHA_ROW_LIMIT_DEG} deg",
                all.first().copied().unwrap_or(0.0).to_degrees(),
                all.last().copied().unwrap_or(0.0).to_degrees()
            ));
        }
        Ok(me)
    }

    /// Forces and moments (lbf, lbf ft, body axes, about the cg) at a state.
    pub fn forces(&self, s: &AeroState) -> Result<super::AeroForces> {
        let v = if s.v_fps > 0.0 {
            s.v_fps
        } else {
            self.air.v_fps
        };
        let fs = FlightState {
            alpha_rad: s.alpha_rad,
            beta_rad: s.beta_rad,
            vt_fps: v,
            qbar_psf: 0.5 * self.air.rho_slugft3 * v * v,
            rho_slugft3: self.air.rho_slugft3,
            mach: if s.mach > 0.0 {
                s.mach
            } else {
                self.air.mach * v / self.air.v_fps
            },
            h_sl_ft: self.air.altitude_ft,
            p_radps: s.p_radps,
            q_radps: s.q_radps,
            r_radps: s.r_radps,
            alphadot_radps: s.alphadot_radps,
            betadot_radps: 0.0,
            weight_lbs: self.mass.weight_lbs,
        };
        let g = &self.file.metrics.geometry;
        let mut vals = self.base.clone();
        for (i, name) in self.file.props.names().iter().enumerate() {
            if let Some(x) = derived(name, &fs, g) {
                vals[i] = x;
            }
        }
        for (c, angle) in [
            (&self.elevator, s.de_rad),
            (&self.aileron, s.da_rad),
            (&self.rudder, s.dr_rad),
        ] {
            for &(i, k) in &c.targets {
                vals[i] = k * c.sign * angle;
            }
            for &i in &c.magnitude {
                vals[i] = angle.abs();
            }
        }
        let qs = fs.qbar_psf * g.s_ft2;
        let cg = self.mass.cg_in;
        let mut f = self.file.evaluate(&vals, s.alpha_rad, s.beta_rad, &cg);
        if let Some(ci) = self.clsq {
            // Fixed point of cl-squared = (L / qS)^2; one pass when the lift
            // does not read cl-squared itself.
            let mut converged = false;
            for _ in 0..50 {
                let cl = if qs > 0.0 { f.lift_lbs / qs } else { 0.0 };
                vals[ci] = cl * cl;
                let next = self.file.evaluate(&vals, s.alpha_rad, s.beta_rad, &cg);
                let same =
                    (next.lift_lbs - f.lift_lbs).abs() <= 1e-14 * f.lift_lbs.abs().max(1e-300);
                f = next;
                if same {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(Error::NoConvergence {
                    what: "JSBSim aero/cl-squared fixed point",
                    iterations: 50,
                    residual: f.lift_lbs,
                    alpha_deg: Some(s.alpha_rad.to_degrees()),
                });
            }
        }
        for x in f.force_lbs.iter().chain(f.moment_lbsft.iter()) {
            if !x.is_finite() {
                return Err(Error::invalid(
                    "JSBSim aerodynamics",
                    Some(*x),
                    format!(
                        "a force or moment is not finite at alpha {} rad",
                        s.alpha_rad
                    ),
                ));
            }
        }
        Ok(f)
    }

    /// Choose each control's sign so that positive elevator pitches nose
    /// down, positive aileron rolls right and positive rudder yaws nose left
    /// (jumpcalc's convention), from the file's own moments at alpha 2 deg.
    fn detect_signs(&mut self) -> Result<()> {
        let base = AeroState {
            alpha_rad: 2f64.to_radians(),
            v_fps: self.air.v_fps,
            mach: self.air.mach,
            altitude_ft: self.air.altitude_ft,
            ..AeroState::default()
        };
        let d = 2f64.to_radians();
        let c0 = self.coeffs(&base)?;
        let mut notes = Vec::new();
        for (k, axis, want_negative) in [(0usize, 4usize, true), (1, 3, false), (2, 5, true)] {
            let mut st = base;
            match k {
                0 => st.de_rad = d,
                1 => st.da_rad = d,
                _ => st.dr_rad = d,
            }
            let c1 = self.coeffs(&st)?;
            let get = |c: &BodyCoeffs| [c.cl, c.cm, c.cn][axis - 3];
            let slope = get(&c1) - get(&c0);
            let ctl = match k {
                0 => &mut self.elevator,
                1 => &mut self.aileron,
                _ => &mut self.rudder,
            };
            if ctl.targets.is_empty() {
                continue;
            }
            if slope != 0.0 && (slope < 0.0) != want_negative {
                ctl.sign = -1.0;
                notes.push(format!(
                    "{}: the file's positive deflection has the opposite moment to jumpcalc's convention; converted (sign -1)",
                    ctl.name
                ));
            } else {
                notes.push(format!("{}: same sign as jumpcalc's convention", ctl.name));
            }
        }
        self.notes.extend(notes);
        Ok(())
    }
}

impl AeroModel for JsbsimAero {
    fn info(&self) -> ModelInfo {
        let g = &self.file.metrics.geometry;
        let m = &self.mass;
        let name = if self.file.name.is_empty() {
            "JSBSim aircraft".to_string()
        } else {
            self.file.name.clone()
        };
        ModelInfo {
            name: format!("{name} (JSBSim import)"),
            source: format!(
                "JSBSim aircraft file {}, reduced by jumpcalc import",
                if self.file_name.is_empty() {
                    "(unnamed)".to_string()
                } else {
                    format!("`{}`", self.file_name)
                }
            ),
            known: MassGeometry {
                s_ft2: Some(g.s_ft2),
                b_ft: Some(g.b_ft),
                cbar_ft: Some(g.cbar_ft),
                weight_lb: Some(m.weight_lbs),
                g_fps2: None,
                ix_slugft2: Some(m.j[0][0]),
                iy_slugft2: Some(m.j[1][1]),
                iz_slugft2: Some(m.j[2][2]),
                ixz_slugft2: Some(m.ixz()),
            },
            notes: self.notes.clone(),
            warnings: self.warnings.clone(),
        }
    }

    fn coeffs(&self, s: &AeroState) -> Result<BodyCoeffs> {
        let f = self.forces(s)?;
        let g = &self.file.metrics.geometry;
        let v = if s.v_fps > 0.0 {
            s.v_fps
        } else {
            self.air.v_fps
        };
        let qs = 0.5 * self.air.rho_slugft3 * v * v * g.s_ft2;
        Ok(BodyCoeffs {
            cx: f.force_lbs[0] / qs,
            cy: f.force_lbs[1] / qs,
            cz: f.force_lbs[2] / qs,
            cl: f.moment_lbsft[0] / (qs * g.b_ft),
            cm: f.moment_lbsft[1] / (qs * g.cbar_ft),
            cn: f.moment_lbsft[2] / (qs * g.b_ft),
        })
    }

    fn alpha_breakpoints_rad(&self) -> Vec<f64> {
        self.alpha_rows()
    }
}

/// Largest |alpha| of the reduced rows (deg): the PSS model's alpha range
/// stays inside +-90 deg, also after a principal-axis rotation.
pub const ALPHA_ROW_LIMIT_DEG: f64 = 80.0;

impl JsbsimAero {
    /// The file's alpha breakpoints (on `aero/alpha-rad`, `aero/alpha-deg`,
    /// `aero/alpha-wing-rad`) inside +-80 deg, with +-80 deg added where a
    /// table reaches beyond.
    pub fn alpha_rows(&self) -> Vec<f64> {
        let mut out = self.all_alpha_breakpoints();
        let lim = ALPHA_ROW_LIMIT_DEG.to_radians();
        let beyond_lo = out.iter().any(|&a| a < -lim);
        let beyond_hi = out.iter().any(|&a| a > lim);
        out.retain(|a| a.abs() <= lim);
        if beyond_lo {
            out.insert(0, -lim);
        }
        if beyond_hi {
            out.push(lim);
        }
        out
    }

    fn all_alpha_breakpoints(&self) -> Vec<f64> {
        let p = &self.file.props;
        let mut out = Vec::new();
        if let Some(i) = p.get("aero/alpha-rad") {
            out.extend(self.file.breakpoints_of(i));
        }
        if let Some(i) = p.get("aero/alpha-deg") {
            out.extend(self.file.breakpoints_of(i).iter().map(|d| d.to_radians()));
        }
        if let Some(i) = p.get("aero/alpha-wing-rad") {
            let iw = self.file.metrics.geometry.incidence_rad;
            out.extend(self.file.breakpoints_of(i).iter().map(|a| a - iw));
        }
        out.retain(|x| x.is_finite());
        out.sort_by(f64::total_cmp);
        out.dedup();
        out
    }
}
