//! The 1976 U.S. Standard Atmosphere from -5,000 ft to 65,000 ft geometric
//! altitude (troposphere and the isothermal layer above it): density and
//! speed of sound for turning an altitude into qbar and Mach. The same
//! constants as the F-16 preset's derivation (`tests/f16_derivation.rs`).

use crate::{Error, Result};

const R0_M: f64 = 6_356_766.0; // earth radius for geopotential altitude
const G0: f64 = 9.806_65;
const R_AIR: f64 = 287.052_87; // J/(kg K)
const T0_K: f64 = 288.15;
const P0_PA: f64 = 101_325.0;
const LAPSE: f64 = -0.0065; // K/m
const GAMMA: f64 = 1.4;
const KG_M3_PER_SLUG_FT3: f64 = 515.378_818;
const FT: f64 = 0.3048;

/// Highest geometric altitude (ft) of this model.
pub const H_MAX_FT: f64 = 65_000.0;

/// Density (slug/ft^3) and speed of sound (ft/s) at a geometric altitude (ft).
pub fn standard(h_ft: f64) -> Result<(f64, f64)> {
    if !(-5000.0..=H_MAX_FT).contains(&h_ft) {
        return Err(Error::invalid(
            "h_ft",
            Some(h_ft),
            format!("the standard atmosphere here covers -5000..{H_MAX_FT} ft: give qbar_psf and mach instead"),
        ));
    }
    let z = h_ft * FT;
    let h = R0_M * z / (R0_M + z);
    let expo = -G0 / (LAPSE * R_AIR);
    let (t, p) = if h <= 11_000.0 {
        let t = T0_K + LAPSE * h;
        (t, P0_PA * (t / T0_K).powf(expo))
    } else {
        let t11 = T0_K + LAPSE * 11_000.0;
        let p11 = P0_PA * (t11 / T0_K).powf(expo);
        (t11, p11 * (-G0 * (h - 11_000.0) / (R_AIR * t11)).exp())
    };
    let rho = p / (R_AIR * t) / KG_M3_PER_SLUG_FT3;
    let a = (GAMMA * R_AIR * t).sqrt() / FT;
    Ok((rho, a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_10000_and_40000_ft() {
        let (rho0, a0) = standard(0.0).unwrap();
        assert!((rho0 - 2.3769e-3).abs() < 1e-7, "{rho0}");
        assert!((a0 - 1116.45).abs() < 0.1, "{a0}");
        // the F-16 preset's density at 10,000 ft (DERIVATION.md)
        let (rho, _) = standard(10_000.0).unwrap();
        assert!((rho - 1.755550e-3).abs() < 1e-9, "{rho}");
        let (rho40, a40) = standard(40_000.0).unwrap();
        assert!((rho40 - 5.8727e-4).abs() < 1e-7, "{rho40}");
        assert!((a40 - 968.08).abs() < 0.1, "{a40}");
        assert!(standard(1e6).is_err());
        assert!(standard(f64::NAN).is_err());
    }
}
