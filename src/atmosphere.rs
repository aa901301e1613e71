//! The 1976 U.S. Standard Atmosphere, layers up to 71 km geopotential
//! (about 232,940 ft geometric), in English units: temperature, pressure,
//! density and speed of sound at a geometric altitude, for turning an
//! altitude into qbar and Mach.
//!
//! One algorithm with two sets of constants:
//! - [`US1976`]: the standard's own SI constants converted exactly (the F-16
//!   preset's derivation, `tests/f16_derivation.rs`, uses them); the importers'
//!   flight condition.
//! - [`JSBSIM`]: the English constants of JSBSim's `FGStandardAtmosphere`
//!   (its own rounding of the same standard, a few parts in 10^6 apart in
//!   density), so that a JSBSim aircraft's condition is the one JSBSim itself
//!   computes (the peer check in `tests/jsbsim.rs` agrees to about 1e-14).

use crate::{Error, Result};

/// The constants of one rendering of the standard.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constants {
    /// Sea-level temperature, Rankine.
    pub t0_r: f64,
    /// Sea-level pressure, lbf/ft^2.
    pub p0_psf: f64,
    /// Specific gas constant of air, ft lbf / (slug R).
    pub r_air: f64,
    /// Standard gravity, ft/s^2.
    pub g0_fps2: f64,
    /// Earth radius of the geopotential altitude, ft.
    pub earth_radius_ft: f64,
    /// Layer base geopotential altitudes (ft) and lapse rates (R/ft).
    pub layers: [(f64, f64); 7],
}

const FT: f64 = 0.3048; // m
const RANKINE_PER_K: f64 = 1.8;
const PA_PER_PSF: f64 = 4.448_221_615_260_5 / (FT * FT);

/// The layer table in SI (base geopotential altitude m, lapse K/m), converted.
const fn layers_from_si(si: [(f64, f64); 7]) -> [(f64, f64); 7] {
    let mut out = [(0.0, 0.0); 7];
    let mut i = 0;
    while i < 7 {
        out[i] = (si[i].0 / FT, si[i].1 * RANKINE_PER_K * FT);
        i += 1;
    }
    out
}

/// The 1976 standard's SI constants (T0 288.15 K, p0 101,325 Pa,
/// R 287.05287 J/(kg K), g0 9.80665 m/s^2, r0 6,356,766 m), in English units.
pub const US1976: Constants = Constants {
    t0_r: 288.15 * RANKINE_PER_K,
    p0_psf: 101_325.0 / PA_PER_PSF,
    r_air: 287.052_87 / (FT * FT) / RANKINE_PER_K,
    g0_fps2: 9.806_65 / FT,
    earth_radius_ft: 6_356_766.0 / FT,
    layers: layers_from_si([
        (0.0, -0.0065),
        (11_000.0, 0.0),
        (20_000.0, 0.001),
        (32_000.0, 0.0028),
        (47_000.0, 0.0),
        (51_000.0, -0.0028),
        (71_000.0, -0.002),
    ]),
};

/// JSBSim's `FGStandardAtmosphere` constants.
pub const JSBSIM: Constants = Constants {
    t0_r: 518.67,
    p0_psf: 2116.228,
    r_air: 1716.557,
    g0_fps2: 32.174_049,
    earth_radius_ft: 20_855_531.5,
    layers: [
        (0.0, -0.003_566_16),
        (36_089.239, 0.0),
        (65_616.798, 0.000_548_64),
        (104_986.877, 0.001_536_192),
        (154_199.475, 0.0),
        (167_322.835, -0.001_536_192),
        (232_939.633, -0.001_097_28),
    ],
};

/// Lowest geometric altitude (ft) accepted.
pub const H_MIN_FT: f64 = -5_000.0;
/// Highest geometric altitude (ft) accepted (just below the 71 km layer top).
pub const H_MAX_FT: f64 = 232_000.0;
const GAMMA: f64 = 1.4;

/// Standard-day temperature, pressure, density and speed of sound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Atmosphere {
    pub temperature_r: f64,
    pub pressure_psf: f64,
    pub rho_slugft3: f64,
    pub sound_fps: f64,
}

/// The 1976 standard ([`US1976`]) at geometric altitude `h_ft`.
pub fn standard(h_ft: f64) -> Result<Atmosphere> {
    at(h_ft, &US1976)
}

/// The standard with constants `c` at geometric altitude `h_ft`
/// ([`H_MIN_FT`] to [`H_MAX_FT`]; the error names `h_ft`).
pub fn at(h_ft: f64, c: &Constants) -> Result<Atmosphere> {
    if !(H_MIN_FT..=H_MAX_FT).contains(&h_ft) {
        return Err(Error::invalid(
            "h_ft",
            Some(h_ft),
            "the standard atmosphere here covers -5,000 to 232,000 ft: give qbar_psf and mach instead",
        ));
    }
    let hg = h_ft * c.earth_radius_ft / (c.earth_radius_ft + h_ft);
    let (mut t, mut p) = (c.t0_r, c.p0_psf);
    for (i, &(base, lapse)) in c.layers.iter().enumerate() {
        let top = c.layers.get(i + 1).map(|l| l.0).unwrap_or(f64::INFINITY);
        let dh = hg.min(top) - base;
        if dh <= 0.0 && i > 0 {
            break;
        }
        let t1 = t + lapse * dh;
        p = if lapse == 0.0 {
            p * (-c.g0_fps2 * dh / (c.r_air * t)).exp()
        } else {
            p * (t1 / t).powf(-c.g0_fps2 / (c.r_air * lapse))
        };
        t = t1;
        if hg <= top {
            break;
        }
    }
    Ok(Atmosphere {
        temperature_r: t,
        pressure_psf: p,
        rho_slugft3: p / (c.r_air * t),
        sound_fps: (GAMMA * c.r_air * t).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The SI formulas of the troposphere and the layer above it, as the
    /// importers had them (an independent reference for [`US1976`]).
    fn si_reference(h_ft: f64) -> (f64, f64) {
        const R0: f64 = 6_356_766.0;
        const G0: f64 = 9.806_65;
        const R: f64 = 287.052_87;
        let z = h_ft * FT;
        let h = R0 * z / (R0 + z);
        let expo = -G0 / (-0.0065 * R);
        let (t, p) = if h <= 11_000.0 {
            let t = 288.15 - 0.0065 * h;
            (t, 101_325.0 * (t / 288.15).powf(expo))
        } else {
            let t11: f64 = 288.15 - 0.0065 * 11_000.0;
            let p11 = 101_325.0 * (t11 / 288.15).powf(expo);
            (t11, p11 * (-G0 * (h - 11_000.0) / (R * t11)).exp())
        };
        (p / (R * t) / 515.378_818_4, (1.4 * R * t).sqrt() / FT)
    }

    #[test]
    fn us1976_sea_level_10000_and_40000_ft() {
        let a = standard(0.0).unwrap();
        assert!((a.rho_slugft3 - 2.3769e-3).abs() < 1e-7, "{a:?}");
        assert!((a.sound_fps - 1116.45).abs() < 0.1, "{a:?}");
        // the F-16 preset's density at 10,000 ft (DERIVATION.md)
        let rho = standard(10_000.0).unwrap().rho_slugft3;
        assert!((rho - 1.755550e-3).abs() < 1e-9, "{rho}");
        let a = standard(40_000.0).unwrap();
        assert!((a.rho_slugft3 - 5.8727e-4).abs() < 1e-7, "{a:?}");
        assert!((a.sound_fps - 968.08).abs() < 0.1, "{a:?}");
        for h in [-5000.0, 0.0, 10_000.0, 36_000.0, 50_000.0, 65_000.0] {
            let (rho, snd) = si_reference(h);
            let a = standard(h).unwrap();
            assert!(
                (a.rho_slugft3 / rho - 1.0).abs() < 1e-10,
                "{h}: {a:?} {rho}"
            );
            assert!((a.sound_fps / snd - 1.0).abs() < 1e-10, "{h}: {a:?} {snd}");
        }
        // 1976 tables: 30 km geometric 1.8410e-2 kg/m^3, 60 km 3.0968e-4 kg/m^3
        for (km, kgm3) in [(30.0, 1.8410e-2), (60.0, 3.0968e-4)] {
            let rho = standard(km * 1000.0 / FT).unwrap().rho_slugft3 * 515.378_818_4;
            assert!((rho / kgm3 - 1.0).abs() < 5e-4, "{km} km: {rho}");
        }
    }

    #[test]
    fn jsbsim_sea_level_and_tropopause() {
        let a = at(0.0, &JSBSIM).unwrap();
        assert!((a.rho_slugft3 - 0.002_376_9).abs() < 1e-7, "{a:?}");
        assert!((a.sound_fps - 1116.45).abs() < 0.1, "{a:?}");
        // 1976 tables: 36,089 ft geopotential -> 389.97 R, 472.68 psf
        let r = JSBSIM.earth_radius_ft;
        let h = 36_089.239 * r / (r - 36_089.239);
        let a = at(h, &JSBSIM).unwrap();
        assert!((a.temperature_r - 389.97).abs() < 0.01, "{a:?}");
        assert!((a.pressure_psf - 472.68).abs() < 0.1, "{a:?}");
        // 65,617 ft geopotential: 114.34 psf
        let h = 65_616.798 * r / (r - 65_616.798);
        assert!((at(h, &JSBSIM).unwrap().pressure_psf - 114.34).abs() < 0.05);
        // the two renderings of the standard agree to a few parts in 10^6
        for h in [0.0, 20_000.0, 100_000.0, 200_000.0] {
            let (a, b) = (standard(h).unwrap(), at(h, &JSBSIM).unwrap());
            assert!(
                (a.rho_slugft3 / b.rho_slugft3 - 1.0).abs() < 2e-5,
                "{h}: {a:?} {b:?}"
            );
            assert!(
                (a.sound_fps / b.sound_fps - 1.0).abs() < 2e-6,
                "{h}: {a:?} {b:?}"
            );
        }
    }

    #[test]
    fn outside_the_layers_is_refused() {
        for h in [300_000.0, -6000.0, f64::NAN, f64::INFINITY] {
            let e = standard(h).unwrap_err();
            assert_eq!(e.kind(), "InvalidValue", "{e}");
            assert!(e.to_string().contains("h_ft"), "{e}");
        }
    }
}
