//! Byte decoders shared by the solver targets. Every decoder is total: an
//! exhausted input yields zeros, which decode to the defaults.
//!
//! `Input` reads integers exactly as `arbitrary::Unstructured` does
//! (little-endian, zero-padded when the data run out), so corpora grown with
//! it decode the same; it is here so that the bodies also build in the main
//! crate's `tests/fuzz_smoke.rs` without the `arbitrary` crate.

#![allow(dead_code)]

use jumpcalc::model::{Controls, Gravity, Kinematics, Model, ModelOptions};
use jumpcalc::pss::{PssOptions, PssSet, StabilityOptions};
use std::sync::atomic::{AtomicUsize, Ordering};

/// PSS whose residual `check_set` recomputed (all solver targets).
pub static CHECKED: AtomicUsize = AtomicUsize::new(0);

/// The unread rest of a fuzz input.
pub struct Input<'a> {
    data: &'a [u8],
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Input { data }
    }

    /// The next N bytes, zero-padded past the end.
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut buf = [0u8; N];
        let n = N.min(self.data.len());
        buf[..n].copy_from_slice(&self.data[..n]);
        self.data = &self.data[n..];
        buf
    }

    pub fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }

    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }

    pub fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
}

pub fn byte(u: &mut Input) -> u8 {
    u.u8()
}

/// Uniform in [lo, hi] from 32 bits.
pub fn in_range(u: &mut Input, lo: f64, hi: f64) -> f64 {
    let k = u.u32();
    lo + (hi - lo) * (k as f64 / u32::MAX as f64)
}

/// Log-uniform in [lo, hi] (both > 0).
pub fn log_range(u: &mut Input, lo: f64, hi: f64) -> f64 {
    let t = in_range(u, 0.0, 1.0);
    (lo.ln() + t * (hi.ln() - lo.ln())).exp().clamp(lo, hi)
}

/// A finite value in [-bound, bound]: the raw f64 of the next 8 bytes when it
/// is finite and within the bound (so -0.0, subnormals, 1e-300 and exact
/// edge values occur), otherwise the bits mapped uniformly onto the interval.
pub fn finite_within(u: &mut Input, bound: f64) -> f64 {
    let bits = u.u64();
    let x = f64::from_bits(bits);
    if x.is_finite() && x.abs() <= bound {
        x
    } else {
        let t = (bits >> 11) as f64 / (1u64 << 53) as f64;
        (-bound + 2.0 * bound * t).clamp(-bound, bound)
    }
}

/// Elevator, aileron and rudder, each finite within +-90 deg.
pub fn controls(u: &mut Input) -> Controls {
    let de = finite_within(u, 90.0);
    let da = finite_within(u, 90.0);
    let dr = finite_within(u, 90.0);
    Controls::from_deg(de, da, dr)
}

pub fn model_options(u: &mut Input) -> ModelOptions {
    let flags = byte(u);
    ModelOptions {
        qr_term: flags & 1 != 0,
        kinematics: if flags & 2 != 0 {
            Kinematics::SmallAngle
        } else {
            Kinematics::Exact
        },
        gravity: match (flags >> 2) % 3 {
            0 => Gravity::Varying,
            1 => Gravity::Constant,
            _ => Gravity::None,
        },
        theta0_deg: if flags & 32 != 0 {
            finite_within(u, 180.0)
        } else {
            0.0
        },
    }
}

/// PSS options over the whole valid domain, weighted towards usable values.
/// The alpha step is kept >= 0.01 deg (at most 18 000 samples) so that one
/// input stays in the millisecond range; smaller steps only repeat the same
/// code with more samples. The caller still checks `validate()`.
pub fn pss_options(u: &mut Input, default_range: (f64, f64)) -> PssOptions {
    let flags = byte(u);
    let mut po = PssOptions {
        alpha_range_deg: default_range,
        ..Default::default()
    };
    if flags & 1 != 0 {
        let a = finite_within(u, 90.0);
        let b = finite_within(u, 90.0);
        po.alpha_range_deg = (a.min(b), a.max(b));
    }
    if flags & 2 != 0 {
        po.alpha_step_deg = log_range(u, 0.01, 180.0);
    }
    if flags & 4 != 0 {
        po.p_max_radps = log_range(u, 1e-3, 1e3);
    }
    if flags & 8 != 0 {
        po.residual_tol = log_range(u, 1e-16, 1.0);
    }
    if flags & 16 != 0 {
        po.stability = StabilityOptions {
            paper_matrix: flags & 32 != 0,
            slight_growth_per_s: finite_within(u, 10.0),
            real_tol_per_s: log_range(u, 1e-15, 1.0),
        };
    }
    po
}

/// Every PSS `find_all` returns: finite, its reported scaled residual below
/// the tolerance it was asked for, and the residual recomputed from the model
/// (`jumpcalc::pss::solve::scaled_residual`, plain curve evaluation instead of
/// the search's fast tables) the same to within a factor 2 (1e-9 with the
/// default tolerance). A failure panics: a finding.
pub fn check_set(model: &Model, mopts: &ModelOptions, u: &Controls, po: &PssOptions, set: &PssSet) {
    for s in &set.states {
        let x = s.state;
        assert!(
            x.to_array().iter().all(|v| v.is_finite()),
            "non-finite PSS {x:?}"
        );
        assert!(
            s.residual < po.residual_tol,
            "reported residual {} >= tolerance {} at {x:?}",
            s.residual,
            po.residual_tol
        );
        let r = jumpcalc::pss::solve::scaled_residual(model, mopts, &x, u);
        assert!(
            r < 2.0 * po.residual_tol,
            "recomputed residual {r} (reported {}) >= 2 x tolerance {} at {x:?}",
            s.residual,
            po.residual_tol
        );
        CHECKED.fetch_add(1, Ordering::Relaxed);
    }
}
