//! 1976 U.S. Standard Atmosphere in English units, for the flight condition
//! (Mach and altitude -> V, density, qbar). Geopotential altitude as JSBSim's
//! `FGStandardAtmosphere` computes it; layers up to 71 km (about 232,940 ft).

use crate::{Error, Result};

const T0_R: f64 = 518.67;
const P0_PSF: f64 = 2116.228;
/// Specific gas constant of air, ft lbf / (slug R).
const R_AIR: f64 = 1716.557;
const GAMMA: f64 = 1.4;
const G0_FPS2: f64 = 32.174_049;
/// Earth radius used for geopotential altitude (ft).
const EARTH_RADIUS_FT: f64 = 20_855_531.5;

/// Layer base geopotential altitudes (ft) and lapse rates (R/ft).
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.003_566_16),
    (36_089.239, 0.0),
    (65_616.798, 0.000_548_64),
    (104_986.877, 0.001_536_192),
    (154_199.475, 0.0),
    (167_322.835, -0.001_536_192),
    (232_939.633, -0.001_097_28),
];

/// Standard-day temperature, pressure, density and speed of sound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    pub temperature_r: f64,
    pub pressure_psf: f64,
    pub rho_slugft3: f64,
    pub sound_fps: f64,
}

/// The standard atmosphere at geometric altitude `h_ft` (-5,000 to 232,000 ft).
pub fn standard(h_ft: f64) -> Result<Atmosphere> {
    if !(-5_000.0..=232_000.0).contains(&h_ft) {
        return Err(Error::invalid(
            "altitude_ft",
            Some(h_ft),
            "the standard atmosphere here covers -5,000 to 232,000 ft",
        ));
    }
    let hg = h_ft * EARTH_RADIUS_FT / (EARTH_RADIUS_FT + h_ft);
    let (mut t, mut p) = (T0_R, P0_PSF);
    for (i, &(base, lapse)) in LAYERS.iter().enumerate() {
        let top = LAYERS.get(i + 1).map(|l| l.0).unwrap_or(f64::INFINITY);
        let dh = hg.min(top) - base;
        if dh <= 0.0 && i > 0 {
            break;
        }
        let t1 = t + lapse * dh;
        p = if lapse == 0.0 {
            p * (-G0_FPS2 * dh / (R_AIR * t)).exp()
        } else {
            p * (t1 / t).powf(-G0_FPS2 / (R_AIR * lapse))
        };
        t = t1;
        if hg <= top {
            break;
        }
    }
    Ok(Atmosphere {
        temperature_r: t,
        pressure_psf: p,
        rho_slugft3: p / (R_AIR * t),
        sound_fps: (GAMMA * R_AIR * t).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_and_tropopause() {
        let a = standard(0.0).unwrap();
        assert!((a.rho_slugft3 - 0.002_376_9).abs() < 1e-7, "{a:?}");
        assert!((a.sound_fps - 1116.45).abs() < 0.1, "{a:?}");
        // 1976 tables: 36,089 ft geopotential -> 389.97 R, 472.68 psf
        let h = 36_089.239 * EARTH_RADIUS_FT / (EARTH_RADIUS_FT - 36_089.239);
        let a = standard(h).unwrap();
        assert!((a.temperature_r - 389.97).abs() < 0.01, "{a:?}");
        assert!((a.pressure_psf - 472.68).abs() < 0.1, "{a:?}");
        // 65,617 ft geopotential: 114.34 psf
        let h = 65_616.798 * EARTH_RADIUS_FT / (EARTH_RADIUS_FT - 65_616.798);
        assert!((standard(h).unwrap().pressure_psf - 114.34).abs() < 0.05);
        assert!(standard(300_000.0).is_err());
    }
}
