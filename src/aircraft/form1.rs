//! Form 1 (nondimensional coefficients, also the CSV import) -> [`Aircraft`], in steps:
//! geometry and flight condition, inertia, coefficient conventions (CL, per degree,
//! aileron sign), the rotation to principal axes, the dimensional factors and the curves.

use super::coef::{Coef, CoefMap};
use super::convert::{
    check_rigid_body, common_checks, curve, finish, inertia_warnings, model_of, AngleUnit, Common,
    Form1, AILERON, G_DEFAULT, PER_ANGLE, STANDARD,
};
use super::json::{check_number, join};
use super::principal::{principal_axes, rotate, shift_poly, GridMixer, Lateral};
use super::Aircraft;
use crate::model::{Curve, ModelOptions, DEG};
use crate::{Error, Result};

/// Geometry, mass and flight condition of form 1 (ft, lb, ft/s^2, ft/s, psf).
struct Flight {
    s: f64,
    b: f64,
    cbar: f64,
    weight: f64,
    g: f64,
    v: f64,
    qbar: f64,
}

/// Where the rotation to principal axes leaves the file's data.
struct Axes {
    /// The alpha grid in principal-axis alpha (deg).
    grid_deg: Option<Vec<f64>>,
    ix: f64,
    iz: f64,
    range: Option<(f64, f64)>,
    rotation_deg: Option<f64>,
    options: ModelOptions,
}

/// The dimensional factors of form 1: moment and force scales, the rate
/// nondimensionalisations b/2V and cbar/2V, Jx, Jy, Jz and g/V.
struct Factors {
    kl: f64,
    km: f64,
    kn: f64,
    kf: f64,
    lat_rate: f64,
    lon_rate: f64,
    jx: f64,
    jy: f64,
    jz: f64,
    g_over_v: f64,
}

fn take(map: &mut CoefMap<&'static str>, name: &str) -> Coef {
    map.remove(name).unwrap_or(Coef::Const(0.0))
}

/// Form 1 (and CSV) -> [`Aircraft`].
pub(crate) fn build_form1(common: Common, f: Form1) -> Result<Aircraft> {
    let mut notes: Vec<String> = Vec::new();
    let (sign, range) = common_checks(&common)?;
    let (fl, unit) = flight_condition(&f, &mut notes)?;
    let (ix0, iy, iz0) = body_inertia(&f)?;
    let (mut co, missing) = coefficients(&f, unit, sign, &mut notes)?;
    let ax = principal(
        &f,
        &mut co,
        (ix0, iy, iz0),
        range,
        common.options,
        &mut notes,
    )?;
    let (ix, iz) = (ax.ix, ax.iz);
    let which = if ax.rotation_deg.is_some_and(|e| e != 0.0) {
        "principal "
    } else {
        ""
    };
    // Any inertia set a rigid body can have: each principal moment at most the
    // sum of the other two (with equality only for a flat body). The plain
    // dimensional equations need no ordering: Jx, Jy, Jz only change sign.
    check_rigid_body(which, ix, iy, iz)?;
    notes.extend(inertia_warnings(which, ix, iy, iz));
    if !missing.is_empty() {
        notes.push(format!("taken as zero (not given): {}", missing.join(", ")));
    }
    let k = factors(&f, &fl, ix, iy, iz)?;
    let curves = form1_curves(&f, &co, &k, ax.grid_deg.as_deref(), &common)?;
    let model = model_of(k.jx, k.jy, k.jz, k.g_over_v, curves);
    finish(
        common,
        model,
        ax.range,
        ax.grid_deg.as_deref(),
        ax.options,
        ax.rotation_deg,
        notes,
    )
}

/// Geometry, mass, flight condition and the angle unit.
fn flight_condition(f: &Form1, notes: &mut Vec<String>) -> Result<(Flight, AngleUnit)> {
    let p = |n: &str| join(&f.prefix, n);
    let s = positive(f.s, &p("S_ft2"), "wing area", None)?;
    let b = positive(f.b, &p("b_ft"), "wing span", None)?;
    let cbar = positive(f.cbar, &p("cbar_ft"), "mean chord", None)?;
    let weight = positive(f.weight, &p("weight_lb"), "weight", None)?;
    let g = match f.g {
        None => {
            notes.push(format!("g_fps2 not given: g = {G_DEFAULT} ft/s^2"));
            G_DEFAULT
        }
        Some(g) => positive(Some(g), &p("g_fps2"), "gravity", Some(1000.0))?,
    };
    let v = positive(f.v, &p("V_fps"), "airspeed", Some(5000.0))?;
    let qbar = positive(f.qbar, &p("qbar_psf"), "dynamic pressure", Some(5000.0))?;
    let rho = 2.0 * qbar / (v * v);
    if !(1e-5..=3e-3).contains(&rho) {
        notes.push(format!(
            "warning: qbar and V imply an air density of {rho:.3e} slug/ft^3 (sea level is 2.377e-3); check the units"
        ));
    }
    let unit = f.angle_unit.ok_or_else(|| Error::MissingField {
        field: p("angle_unit"),
    })?;
    let fl = Flight {
        s,
        b,
        cbar,
        weight,
        g,
        v,
        qbar,
    };
    Ok((fl, unit))
}

/// A positive, finite geometry/flight value.
fn positive(v: Option<f64>, field: &str, what: &str, max: Option<f64>) -> Result<f64> {
    let x = v.ok_or_else(|| Error::MissingField {
        field: field.into(),
    })?;
    let x = check_number(x, field, None)?;
    if x <= 0.0 {
        return Err(Error::invalid(
            field,
            Some(x),
            format!("{what} must be positive"),
        ));
    }
    if let Some(m) = max {
        if x > m {
            return Err(Error::invalid(
                field,
                Some(x),
                format!("{what} above {m} is absurd for this method (check the units)"),
            ));
        }
    }
    Ok(x)
}

fn bad_inertia(reason: String, ix: f64, iy: f64, iz: f64) -> Error {
    Error::InvalidInertia { reason, ix, iy, iz }
}

/// Body-axis Ix, Iy, Iz: given, finite and positive.
fn body_inertia(f: &Form1) -> Result<(f64, f64, f64)> {
    let p = |n: &str| join(&f.prefix, n);
    let (ix0, iy, iz0) = (
        f.ix.ok_or_else(|| Error::MissingField {
            field: p("Ix_slugft2"),
        })?,
        f.iy.ok_or_else(|| Error::MissingField {
            field: p("Iy_slugft2"),
        })?,
        f.iz.ok_or_else(|| Error::MissingField {
            field: p("Iz_slugft2"),
        })?,
    );
    for (name, x) in [("Ix_slugft2", ix0), ("Iy_slugft2", iy), ("Iz_slugft2", iz0)] {
        check_number(x, &p(name), None)?;
        if x <= 0.0 {
            return Err(bad_inertia(
                format!("{} = {x} must be positive", p(name)),
                ix0,
                iy,
                iz0,
            ));
        }
    }
    Ok((ix0, iy, iz0))
}

/// The coefficients in the paper's conventions: CZ from CL, per radian, the
/// paper's aileron sign; and the standard names the file does not give.
fn coefficients(
    f: &Form1,
    unit: AngleUnit,
    sign: f64,
    notes: &mut Vec<String>,
) -> Result<(CoefMap<&'static str>, Vec<&'static str>)> {
    let cp = |n: &str| join(&f.coef_prefix, n);
    let mut co = f.coeffs.clone();
    let missing: Vec<&str> = STANDARD
        .iter()
        .copied()
        .filter(|n| !(co.contains_key(n) || (*n == "CZ" && co.contains_key("CL"))))
        .collect();
    if let Some(cl) = co.remove("CL") {
        if co.contains_key("CZ") {
            return Err(Error::invalid(
                cp("CL"),
                None,
                "give either CZ or CL, not both",
            ));
        }
        co.insert("CZ", cl.scaled(-1.0));
        notes.push(
            "CZ = -CL (the file gives CL; CZ is the body-axis normal force, positive down)".into(),
        );
    }
    if unit == AngleUnit::Deg {
        notes.push(format!(
            "angle_unit \"deg\": beta and control derivatives converted from per degree to per radian (x 180/pi): {}",
            scale_named(&mut co, PER_ANGLE, 1.0 / DEG)
        ));
    }
    if sign < 0.0 {
        notes.push(format!(
            "aileron_sign -1: aileron derivatives negated to the paper's convention (positive aileron, positive roll rate): {}",
            scale_named(&mut co, AILERON, -1.0)
        ));
    }
    Ok((co, missing))
}

/// Multiply the coefficients `names` that are given by `k`; the list of them for a note.
fn scale_named(co: &mut CoefMap<&'static str>, names: &[&'static str], k: f64) -> String {
    let mut done = Vec::new();
    for n in names {
        if let Some(c) = co.get_mut(n) {
            *c = c.scaled(k);
            done.push(*n);
        }
    }
    if done.is_empty() {
        "none given".to_string()
    } else {
        done.join(", ")
    }
}

/// With an Ixz: check it, rotate the coefficients, the grid, the alpha range and
/// theta0 to the principal axis nearest body x (see `principal`); without one, CX
/// (used only by the rotation) is dropped.
fn principal(
    f: &Form1,
    co: &mut CoefMap<&'static str>,
    (ix0, iy, iz0): (f64, f64, f64),
    range: Option<(f64, f64)>,
    options: ModelOptions,
    notes: &mut Vec<String>,
) -> Result<Axes> {
    let mut ax = Axes {
        grid_deg: f.alpha_deg.clone(),
        ix: ix0,
        iz: iz0,
        range,
        rotation_deg: None,
        options,
    };
    let has_cx = co.contains_key("CX");
    let Some(ixz) = f.ixz else {
        co.remove("CX");
        return Ok(ax);
    };
    check_ixz(f, ixz, ix0, iy, iz0)?;
    let (eps, ixp, izp) = principal_axes(ix0, iz0, ixz);
    ax.rotation_deg = Some(eps / DEG);
    if ixz == 0.0 {
        return Ok(ax);
    }
    let eps_deg = eps / DEG;
    let (any_table, any_poly) = rotate_coefficients(co, eps, ax.grid_deg.as_deref());
    if let Some(gd) = ax.grid_deg.as_mut() {
        for a in gd.iter_mut() {
            *a -= eps_deg;
        }
    }
    if let Some((lo, hi)) = ax.range {
        ax.range = Some((lo - eps_deg, hi - eps_deg));
    }
    // theta0 is the pitch attitude of the x axis: the principal x axis is eps lower.
    ax.options.theta0_deg -= eps_deg;
    notes.push(format!(
        "rotated to principal axes by {eps_deg:.4} deg (Ixz = {ixz}; principal x axis {} body x): Ix = {ixp:.6}, Iz = {izp:.6} slug-ft^2; every alpha (tables, alpha_range_deg, results) and theta0_deg now refer to the principal x axis: alpha = body alpha - ({eps_deg:.4}) deg",
        if eps > 0.0 { "below" } else { "above" }
    ));
    if !has_cx {
        notes.push(format!(
            "CX not given: the CX sin(eps) part of the principal-axis CZ was neglected (eps = {eps_deg:.4} deg, sin eps = {:.3e}); CZ and CZde were multiplied by cos(eps)",
            eps.sin()
        ));
    } else {
        notes.push("CZde has no CX partner: only its cos(eps) part was kept".into());
    }
    if any_table && any_poly {
        notes.push(
            "polynomial coefficients that mix with tabulated ones in the rotation were sampled at the alpha_deg grid"
                .into(),
        );
    }
    if eps_deg.abs() > 10.0 {
        notes.push(format!(
            "warning: a principal-axis angle of {eps_deg:.2} deg is unusually large; check the sign convention of Ixz (Stevens & Lewis: Ix p' - Ixz r' = L)"
        ));
    }
    ax.ix = ixp;
    ax.iz = izp;
    Ok(ax)
}

/// An Ixz that has principal axes near the body axes.
fn check_ixz(f: &Form1, ixz: f64, ix0: f64, iy: f64, iz0: f64) -> Result<()> {
    let p = |n: &str| join(&f.prefix, n);
    check_number(ixz, &p("Ixz_slugft2"), None)?;
    if ix0 == iz0 && ixz != 0.0 {
        return Err(bad_inertia(
            format!(
                "with {} = {ixz} and Ix = Iz the principal axes are 45 deg from the body axes: \
                 neither is the body x axis rotated a little",
                p("Ixz_slugft2")
            ),
            ix0,
            iy,
            iz0,
        ));
    }
    if ix0 * iz0 - ixz * ixz <= 0.0 {
        return Err(bad_inertia(
            format!("{} = {ixz}: Ix Iz - Ixz^2 must be positive (a real inertia tensor is positive definite)", p("Ixz_slugft2")),
            ix0,
            iy,
            iz0,
        ));
    }
    Ok(())
}

/// Rotate the lateral coefficients (and CZ, CZde with CX) by `eps` and re-index the
/// polynomials in principal alpha; returns whether any mixed one was a table, a polynomial.
fn rotate_coefficients(
    co: &mut CoefMap<&'static str>,
    eps: f64,
    grid_deg: Option<&[f64]>,
) -> (bool, bool) {
    let grid_rad: Vec<f64> = grid_deg.unwrap_or(&[]).iter().map(|a| a * DEG).collect();
    let mixer = GridMixer {
        alpha_rad: &grid_rad,
    };
    let names_mixed = [
        "Clb", "Cnb", "Clda", "Cnda", "Cldr", "Cndr", "Clq", "Cnq", "Clp", "Clr", "Cnp", "Cnr",
        "CYp", "CYr", "CZ", "CZde", "CX",
    ];
    let any_table = names_mixed
        .iter()
        .any(|n| matches!(co.get(n), Some(Coef::Table(_))));
    let any_poly = names_mixed
        .iter()
        .any(|n| matches!(co.get(n), Some(Coef::Poly(_))));
    let cx = co.remove("CX");
    let lat = Lateral {
        clb: take(co, "Clb"),
        cnb: take(co, "Cnb"),
        clda: take(co, "Clda"),
        cnda: take(co, "Cnda"),
        cldr: take(co, "Cldr"),
        cndr: take(co, "Cndr"),
        clq: take(co, "Clq"),
        cnq: take(co, "Cnq"),
        clp: take(co, "Clp"),
        clr: take(co, "Clr"),
        cnp: take(co, "Cnp"),
        cnr: take(co, "Cnr"),
        cyp: take(co, "CYp"),
        cyr: take(co, "CYr"),
        cz: take(co, "CZ"),
        czde: take(co, "CZde"),
        cx,
    };
    let r = rotate(&mixer, &lat, eps);
    for (n, c) in [
        ("Clb", r.clb),
        ("Cnb", r.cnb),
        ("Clda", r.clda),
        ("Cnda", r.cnda),
        ("Cldr", r.cldr),
        ("Cndr", r.cndr),
        ("Clq", r.clq),
        ("Cnq", r.cnq),
        ("Clp", r.clp),
        ("Clr", r.clr),
        ("Cnp", r.cnp),
        ("Cnr", r.cnr),
        ("CYp", r.cyp),
        ("CYr", r.cyr),
        ("CZ", r.cz),
        ("CZde", r.czde),
    ] {
        co.insert(n, c);
    }
    // Re-index in principal alpha: C'(alpha_p) = C(alpha_p + eps).
    for c in co.values_mut() {
        if let Coef::Poly(pc) = c {
            *pc = shift_poly(pc, eps);
        }
    }
    (any_table, any_poly)
}

/// The dimensional factors, each finite.
fn factors(f: &Form1, fl: &Flight, ix: f64, iy: f64, iz: f64) -> Result<Factors> {
    let Flight {
        s,
        b,
        cbar,
        weight,
        g,
        v,
        qbar,
    } = *fl;
    let mass = weight / g;
    let (kl, km, kn, kf) = (
        qbar * s * b / ix,
        qbar * s * cbar / iy,
        qbar * s * b / iz,
        qbar * s / (mass * v),
    );
    let (lat_rate, lon_rate) = (b / (2.0 * v), cbar / (2.0 * v));
    let (jx, jy, jz) = ((iz - iy) / ix, (iz - ix) / iy, (iy - ix) / iz);
    let g_over_v = g / v;
    for (name, x) in [
        ("qbar S b / Ix", kl),
        ("qbar S cbar / Iy", km),
        ("qbar S b / Iz", kn),
        ("qbar S / (m V)", kf),
        ("Jx", jx),
        ("Jy", jy),
        ("Jz", jz),
    ] {
        if !x.is_finite() {
            return Err(Error::invalid(
                &f.prefix,
                None,
                format!("{name} is not finite: the geometry, mass or inertia values are absurd"),
            ));
        }
    }
    Ok(Factors {
        kl,
        km,
        kn,
        kf,
        lat_rate,
        lon_rate,
        jx,
        jy,
        jz,
        g_over_v,
    })
}

/// The 25 curves of [`model_of`] from the coefficients and factors (pitch.alpha and
/// alpha.alpha are zero in form 1: Cm and CZ carry the alpha dependence).
fn form1_curves(
    f: &Form1,
    co: &CoefMap<&'static str>,
    k: &Factors,
    grid_deg: Option<&[f64]>,
    common: &Common,
) -> Result<[Curve; 25]> {
    let cp = |n: &str| join(&f.coef_prefix, n);
    let grid_field = join(&f.prefix, "alpha_deg");
    let grid_rad: Option<Vec<f64>> = grid_deg.map(|g| g.iter().map(|a| a * DEG).collect());
    let (interp, extrap) = (common.interpolation, common.extrapolation);
    let mk = |name: &str, k: f64| -> Result<Curve> {
        let c = co.get(name).cloned().unwrap_or(Coef::Const(0.0));
        curve(
            &c,
            k,
            grid_rad.as_deref(),
            interp,
            extrap,
            &cp(name),
            &grid_field,
        )
    };
    let Factors {
        kl,
        km,
        kn,
        kf,
        lat_rate,
        lon_rate,
        ..
    } = *k;
    // One loop, one error path (23 `mk(..)?` in a struct literal expanded 23 calls
    // with their drop paths: most of this function's wasm). None: a zero curve.
    let specs = [
        Some(("Clb", kl)),
        Some(("Clp", kl * lat_rate)),
        Some(("Clq", kl * lon_rate)),
        Some(("Clr", kl * lat_rate)),
        Some(("Clda", kl)),
        Some(("Cldr", kl)),
        Some(("Cm", km)),
        None,
        Some(("Cmq", km * lon_rate)),
        Some(("Cmadot", km * lon_rate)),
        Some(("Cmde", km)),
        Some(("Cnb", kn)),
        Some(("Cnp", kn * lat_rate)),
        Some(("Cnq", kn * lon_rate)),
        Some(("Cnr", kn * lat_rate)),
        Some(("Cnda", kn)),
        Some(("Cndr", kn)),
        Some(("CZ", kf)),
        None,
        Some(("CZde", kf)),
        Some(("CYb", kf)),
        Some(("CYp", kf * lat_rate)),
        Some(("CYr", kf * lat_rate)),
        Some(("CYda", kf)),
        Some(("CYdr", kf)),
    ];
    let mut curves = [const { Curve::Const(0.0) }; 25];
    for (slot, spec) in curves.iter_mut().zip(specs) {
        if let Some((name, k)) = spec {
            *slot = mk(name, k)?;
        }
    }
    Ok(curves)
}
