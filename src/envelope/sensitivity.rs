//! Sensitivity of the critical input (the control value where the basic
//! solution folds) to every coefficient curve and inertia ratio.
//!
//! At a smooth fold, with w the left null vector of F_x,
//! d(lambda*)/d(theta) = -(w . F_theta) / (w . F_lambda). At a corner fold
//! (alpha on a table breakpoint) alpha stays on the breakpoint and the
//! square system F = 0 in (r, q, beta, p, lambda) is differentiated instead.
//! theta multiplies one curve (or one inertia ratio, or g/V): at theta = 1
//! F_theta is that curve's term of the PSS equations, so the derivative is per
//! unit relative change, d(lambda*)/d(ln theta).

use super::system::{pack7, set_control, Hold, Mode, Solved, Sys};
use crate::branch::{sweep, SweepOptions, Swept};
use crate::model::{Controls, Curve, Model, ModelOptions, State5, DEG};
use crate::report::ControlsReport;
use crate::{range, Error, Result};
use nalgebra::{Matrix5, Vector5};
use serde::{Deserialize, Serialize};

/// Every parameter name that [`scale_parameter`] accepts.
pub fn parameter_names() -> &'static [&'static str] {
    &[
        "roll.beta",
        "roll.p",
        "roll.q",
        "roll.r",
        "roll.da",
        "roll.dr",
        "pitch.constant",
        "pitch.alpha",
        "pitch.q",
        "pitch.alphadot",
        "pitch.de",
        "yaw.beta",
        "yaw.p",
        "yaw.q",
        "yaw.r",
        "yaw.da",
        "yaw.dr",
        "alpha.constant",
        "alpha.alpha",
        "alpha.de",
        "beta.beta",
        "beta.p",
        "beta.r",
        "beta.da",
        "beta.dr",
        "jx",
        "jy",
        "jz",
        "g_over_v",
    ]
}

fn curve_mut<'a>(m: &'a mut Model, name: &str) -> Option<&'a mut Curve> {
    Some(match name {
        "roll.beta" => &mut m.roll.beta,
        "roll.p" => &mut m.roll.p,
        "roll.q" => &mut m.roll.q,
        "roll.r" => &mut m.roll.r,
        "roll.da" => &mut m.roll.da,
        "roll.dr" => &mut m.roll.dr,
        "pitch.constant" => &mut m.pitch.constant,
        "pitch.alpha" => &mut m.pitch.alpha,
        "pitch.q" => &mut m.pitch.q,
        "pitch.alphadot" => &mut m.pitch.alphadot,
        "pitch.de" => &mut m.pitch.de,
        "yaw.beta" => &mut m.yaw.beta,
        "yaw.p" => &mut m.yaw.p,
        "yaw.q" => &mut m.yaw.q,
        "yaw.r" => &mut m.yaw.r,
        "yaw.da" => &mut m.yaw.da,
        "yaw.dr" => &mut m.yaw.dr,
        "alpha.constant" => &mut m.alpha.constant,
        "alpha.alpha" => &mut m.alpha.alpha,
        "alpha.de" => &mut m.alpha.de,
        "beta.beta" => &mut m.beta.beta,
        "beta.p" => &mut m.beta.p,
        "beta.r" => &mut m.beta.r,
        "beta.da" => &mut m.beta.da,
        "beta.dr" => &mut m.beta.dr,
        _ => return None,
    })
}

/// A copy of `model` with one curve (or Jx, Jy, Jz, g/V) multiplied by `k`.
pub fn scale_parameter(model: &Model, name: &str, k: f64) -> Result<Model> {
    if !k.is_finite() {
        return Err(Error::option(name, "scale factor must be finite"));
    }
    let mut m = model.clone();
    match name {
        "jx" => m.jx *= k,
        "jy" => m.jy *= k,
        "jz" => m.jz *= k,
        "g_over_v" => m.g_over_v *= k,
        _ => {
            let Some(c) = curve_mut(&mut m, name) else {
                return Err(Error::option(
                    name,
                    format!(
                        "unknown parameter; use one of {}",
                        parameter_names().join(", ")
                    ),
                ));
            };
            *c = c.scaled(k);
        }
    }
    Ok(m)
}

/// dF/d(ln theta) at (x, u): the parameter's term in each PSS equation
/// (order r', q', alpha', beta', p'). None when the parameter does not enter
/// the PSS equations (zero curve, alpha-dot derivative, Jx without the qr term).
fn f_theta(
    model: &Model,
    mopts: &ModelOptions,
    name: &str,
    x: &State5,
    u: &Controls,
) -> Option<Vector5<f64>> {
    let a = x.alpha;
    let mut f = Vector5::zeros();
    let (r, q, b, p) = (x.r, x.q, x.beta, x.p);
    let (de, da, dr) = (u.de_rad, u.da_rad, u.dr_rad);
    match name {
        "jx" => {
            if !mopts.qr_term || model.jx == 0.0 {
                return None;
            }
            f[4] = -model.jx * q * r;
            return Some(f);
        }
        "jy" => {
            f[1] = model.jy * p * r;
            return (model.jy != 0.0).then_some(f);
        }
        "jz" => {
            f[0] = -model.jz * p * q;
            return (model.jz != 0.0).then_some(f);
        }
        "g_over_v" => {
            f[2] = mopts.pss_gravity(model);
            return (f[2] != 0.0).then_some(f);
        }
        "pitch.alphadot" => return None,
        _ => {}
    }
    let mut mm = model.clone();
    let c = curve_mut(&mut mm, name)?;
    if c.is_zero() {
        return None;
    }
    let v = c.value(a);
    let (eq, val) = match name {
        "roll.beta" => (4, v * b),
        "roll.p" => (4, v * p),
        "roll.q" => (4, v * q),
        "roll.r" => (4, v * r),
        "roll.da" => (4, v * da),
        "roll.dr" => (4, v * dr),
        "pitch.constant" => (1, v),
        "pitch.alpha" => (1, v * a),
        "pitch.q" => (1, v * q),
        "pitch.de" => (1, v * de),
        "yaw.beta" => (0, v * b),
        "yaw.p" => (0, v * p),
        "yaw.q" => (0, v * q),
        "yaw.r" => (0, v * r),
        "yaw.da" => (0, v * da),
        "yaw.dr" => (0, v * dr),
        "alpha.constant" => (2, v),
        "alpha.alpha" => (2, v * a),
        "alpha.de" => (2, v * de),
        "beta.beta" => (3, v * b),
        "beta.p" => (3, v * p),
        "beta.r" => (3, v * r),
        "beta.da" => (3, v * da),
        "beta.dr" => (3, v * dr),
        _ => return None,
    };
    f[eq] = val;
    Some(f)
}

/// Options of [`sensitivity`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensitivityOptions {
    /// The sweep that finds the fold of the basic solution (its swept control is lambda).
    pub sweep: SweepOptions,
    /// Which jump of the sweep (0: the first, in increasing control). Default 0.
    pub jump: usize,
    /// Relative step of the finite-difference check; 0 skips it. Default 1e-4.
    pub fd_relative_step: f64,
}

impl Default for SensitivityOptions {
    fn default() -> Self {
        SensitivityOptions {
            sweep: SweepOptions::default(),
            jump: 0,
            fd_relative_step: 1e-4,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityEntry {
    pub parameter: String,
    /// d(critical control, deg) / d(ln theta): degrees per unit relative change.
    pub dcrit_deg_per_unit: f64,
    /// The same by central finite differences of the re-located fold.
    pub fd_dcrit_deg_per_unit: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// "da", "de" or "dr": the critical control.
    pub swept_control: &'static str,
    pub fixed_controls: ControlsReport,
    /// The critical input (fold of the basic solution), degrees.
    pub critical_deg: f64,
    /// The fold sits on a table breakpoint (a kink of linear tables).
    pub fold_at_breakpoint: bool,
    pub alpha_at_fold_deg: f64,
    pub p_at_fold_radps: f64,
    /// Ranked by |dcrit_deg_per_unit|, largest first.
    pub entries: Vec<SensitivityEntry>,
}

fn other_control(s: Swept) -> Swept {
    match s {
        Swept::Elevator => Swept::Aileron,
        _ => Swept::Elevator,
    }
}

/// Derivative of the fold's control value (rad) per unit relative change of `name`.
fn implicit(sys: &Sys, fold: &Solved, name: &str) -> Option<f64> {
    let y = &fold.y;
    let x = super::system::state_of(y);
    let u = sys.controls(y);
    let ft = f_theta(sys.model, sys.opts, name, &x, &u)?;
    let j = sys.jac7_scaled(y, None);
    // unscaled control column of c1
    let fl = Vector5::from_fn(|i, _| j[(i, 5)] / super::system::SC7[5]);
    match fold.mode {
        Mode::CornerFold(_) => {
            let cols = [0usize, 1, 3, 4];
            let m = Matrix5::from_fn(|i, c| {
                if c < 4 {
                    j[(i, cols[c])] / super::system::SC7[cols[c]]
                } else {
                    fl[i]
                }
            });
            let d = crate::linalg::solve_mat(&m, &(-ft))?;
            Some(d[4])
        }
        _ => {
            let (_, w) = sys.null_vectors(y)?;
            let den = w.dot(&fl);
            let v = -w.dot(&ft) / den;
            v.is_finite().then_some(v)
        }
    }
}

/// Sensitivities of the basic solution's fold (the `opts.jump`-th jump of the sweep).
pub fn sensitivity(
    model: &Model,
    mopts: &ModelOptions,
    base: &Controls,
    opts: &SensitivityOptions,
) -> Result<Sensitivity> {
    // the request's check (crate::range), before the sweep
    range::within("fd_relative_step", opts.fd_relative_step, 0.0, 0.1)?;
    let so = &opts.sweep;
    let r = sweep(model, mopts, base, so)?;
    let name = crate::branch::swept_name(so.swept);
    let Some(j) = r.critical.jumps.get(opts.jump) else {
        return Err(Error::option(
            "sensitivity",
            format!(
                "the basic solution has no fold (jump {}) for {name} in {}..{} deg",
                opts.jump, so.from_deg, so.to_deg
            ),
        ));
    };
    let c2s = other_control(so.swept);
    let sys = super::make_sys(model, mopts, base, so.swept, c2s, &so.pss);
    let x = j.basic_at_fold.state;
    let c2v = super::system::get_control(base, c2s);
    let guess = pack7(&x, j.control_deg * DEG, c2v);
    let fold = sys
        .solve_fold(&guess, &Hold::Control(6), 1.5 * DEG)
        .filter(|f| (f.y[5] - guess[5]).abs() < 1e-5 * DEG)
        .ok_or(Error::NoConvergence {
            what: "fold of the basic solution (extended system)",
            iterations: 30,
            residual: f64::NAN,
            alpha_deg: Some(x.alpha / DEG),
        })?;
    let eps = opts.fd_relative_step;
    let mut entries = Vec::new();
    for &p in parameter_names() {
        let Some(d) = implicit(&sys, &fold, p) else {
            continue;
        };
        let fd = if eps > 0.0 {
            let at = |k: f64| -> Option<f64> {
                let m = scale_parameter(model, p, k).ok()?;
                let mut b2 = *base;
                set_control(&mut b2, c2s, c2v);
                let s2 = super::make_sys(&m, mopts, &b2, so.swept, c2s, &so.pss);
                let f = s2.solve_fold(&fold.y, &Hold::Control(6), 1.5 * DEG)?;
                Some(f.y[5])
            };
            match (at(1.0 + eps), at(1.0 - eps)) {
                (Some(a), Some(b)) => Some((a - b) / (2.0 * eps) / DEG),
                _ => None,
            }
        } else {
            None
        };
        entries.push(SensitivityEntry {
            parameter: p.to_string(),
            dcrit_deg_per_unit: d / DEG,
            fd_dcrit_deg_per_unit: fd,
        });
    }
    crate::sort::sort_by(&mut entries, |a, b| {
        b.dcrit_deg_per_unit
            .abs()
            .total_cmp(&a.dcrit_deg_per_unit.abs())
    });
    Ok(Sensitivity {
        swept_control: name,
        fixed_controls: base.into(),
        critical_deg: fold.y[5] / DEG,
        fold_at_breakpoint: matches!(fold.mode, Mode::CornerFold(_)),
        alpha_at_fold_deg: fold.y[2] / DEG,
        p_at_fold_radps: fold.y[4],
        entries,
    })
}
