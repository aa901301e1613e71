//! The properties a JSBSim aerodynamics section reads: a name registry, the
//! ones this reader derives from the flight state (as JSBSim's
//! `FGAuxiliary`, `FGAerodynamics` and `FGAircraft` define them), and the
//! rest, which are inputs held at a stated default.

use std::collections::HashMap;

/// Names <-> indices of leaf properties.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Props {
    names: Vec<String>,
    map: HashMap<String, usize>,
}

impl Props {
    /// Index of `name`, registering it if new.
    pub fn index(&mut self, name: &str) -> usize {
        if let Some(&i) = self.map.get(name) {
            return i;
        }
        let i = self.names.len();
        self.names.push(name.to_string());
        self.map.insert(name.to_string(), i);
        i
    }

    pub fn get(&self, name: &str) -> Option<usize> {
        self.map.get(name).copied()
    }

    pub fn name(&self, i: usize) -> &str {
        self.names.get(i).map(String::as_str).unwrap_or("")
    }

    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    pub fn names(&self) -> &[String] {
        &self.names
    }
}

/// The primary flight state from which the derived properties follow.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlightState {
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub vt_fps: f64,
    pub qbar_psf: f64,
    pub rho_slugft3: f64,
    pub mach: f64,
    pub h_sl_ft: f64,
    /// Body rates relative to the air (no wind: also the plain body rates).
    pub p_radps: f64,
    pub q_radps: f64,
    pub r_radps: f64,
    pub alphadot_radps: f64,
    pub betadot_radps: f64,
    pub weight_lbs: f64,
}

/// Reference geometry the derived properties use.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Geometry {
    pub s_ft2: f64,
    pub b_ft: f64,
    pub cbar_ft: f64,
    pub incidence_rad: f64,
    pub sh_ft2: f64,
    pub lh_ft: f64,
    pub sv_ft2: f64,
    pub lv_ft: f64,
}

/// Value of a property this reader derives, or `None` for an input.
pub fn derived(name: &str, s: &FlightState, g: &Geometry) -> Option<f64> {
    let (ca, sa) = (s.alpha_rad.cos(), s.alpha_rad.sin());
    let (cb, sb) = (s.beta_rad.cos(), s.beta_rad.sin());
    // FGAuxiliary: b/(2V), cbar/(2V), zero at (near) zero speed.
    let twovel = 2.0 * s.vt_fps;
    let (bi2vel, ci2vel) = if s.vt_fps > 0.001 {
        (g.b_ft / twovel, g.cbar_ft / twovel)
    } else {
        (0.0, 0.0)
    };
    let deg = 180.0 / std::f64::consts::PI;
    Some(match name {
        "aero/alpha-rad" => s.alpha_rad,
        "aero/alpha-deg" => s.alpha_rad * deg,
        "aero/mag-alpha-rad" => s.alpha_rad.abs(),
        "aero/beta-rad" => s.beta_rad,
        "aero/beta-deg" => s.beta_rad * deg,
        "aero/mag-beta-rad" => s.beta_rad.abs(),
        "aero/mag-beta-deg" => s.beta_rad.abs() * deg,
        "aero/alpha-wing-rad" => s.alpha_rad + g.incidence_rad,
        "aero/alphadot-rad_sec" => s.alphadot_radps,
        "aero/alphadot-deg_sec" => s.alphadot_radps * deg,
        "aero/betadot-rad_sec" => s.betadot_radps,
        "aero/betadot-deg_sec" => s.betadot_radps * deg,
        "aero/qbar-psf" => s.qbar_psf,
        "aero/qbar-area" => s.qbar_psf * g.s_ft2,
        "aero/bi2vel" => bi2vel,
        "aero/ci2vel" => ci2vel,
        "atmosphere/rho-slugs_ft3" => s.rho_slugft3,
        "velocities/vt-fps" => s.vt_fps,
        "velocities/mach" => s.mach,
        "velocities/p-aero-rad_sec" | "velocities/p-rad_sec" => s.p_radps,
        "velocities/q-aero-rad_sec" | "velocities/q-rad_sec" => s.q_radps,
        "velocities/r-aero-rad_sec" | "velocities/r-rad_sec" => s.r_radps,
        "velocities/u-aero-fps" | "velocities/u-fps" => s.vt_fps * ca * cb,
        "velocities/v-aero-fps" | "velocities/v-fps" => s.vt_fps * sb,
        "velocities/w-aero-fps" | "velocities/w-fps" => s.vt_fps * sa * cb,
        "position/h-sl-ft" => s.h_sl_ft,
        "inertia/weight-lbs" => s.weight_lbs,
        "metrics/Sw-sqft" => g.s_ft2,
        "metrics/bw-ft" => g.b_ft,
        "metrics/cbarw-ft" => g.cbar_ft,
        "metrics/iw-rad" => g.incidence_rad,
        "metrics/iw-deg" => g.incidence_rad * deg,
        "metrics/Sh-sqft" => g.sh_ft2,
        "metrics/lh-ft" => g.lh_ft,
        "metrics/Sv-sqft" => g.sv_ft2,
        "metrics/lv-ft" => g.lv_ft,
        _ => return None,
    })
}

/// Default of an input property (one the reader does not derive) and why;
/// the loader notes list every input with its value.
pub fn input_default(name: &str, h_sl_ft: f64, b_ft: f64) -> (f64, &'static str) {
    match name {
        // Out of ground effect: height over span at the condition's altitude.
        "aero/h_b-mac-ft" | "aero/h_b-cg-ft" if b_ft > 0.0 => (
            h_sl_ft.max(0.0) / b_ft,
            "altitude over span (terrain at sea level)",
        ),
        n if n.starts_with("gear/") => (0.0, "gear up"),
        n if n.contains("flap") => (0.0, "flaps up"),
        n if n.contains("speedbrake") || n.contains("spoiler") => (0.0, "retracted"),
        "aero/stall-hyst-norm" => (0.0, "not stalled"),
        _ => (0.0, "held at 0"),
    }
}
