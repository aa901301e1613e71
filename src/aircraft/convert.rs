//! Validation and conversion of the parsed file into an [`Aircraft`]:
//! form 1 (nondimensional coefficients, also used by the CSV import) and
//! form 2 (dimensional derivatives).

use super::coef::{Coef, CoefMap};
use super::json::{check_number, join};
use super::Aircraft;
use crate::model::curve::TableError;
use crate::model::{
    AlphaDerivs, BetaDerivs, Curve, Extrapolation, Interpolation, Model, ModelOptions, PitchDerivs,
    RollDerivs, Table, YawDerivs, DEG,
};
use crate::{Error, Result};

/// Standard gravity used when a file gives no `g_fps2`.
pub const G_DEFAULT: f64 = 32.174;

/// Default PSS search range when a file gives no `alpha_range_deg` (the paper's -30..60 deg).
pub const ALPHA_RANGE_DEFAULT: (f64, f64) = (-30.0, 60.0);

/// Every coefficient name form 1 and the CSV import accept.
pub const COEFFICIENT_NAMES: &[&str] = &[
    "CZ", "CL", "CX", "CZde", "Cm", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr",
    "Clb", "Clp", "Clq", "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnq", "Cnr", "Cnda", "Cndr",
];

/// The 21 coefficients of the spec; missing ones are reported in the notes.
pub(super) const STANDARD: &[&str] = &[
    "CZ", "CZde", "Cm", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr", "Clb", "Clp",
    "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnr", "Cnda", "Cndr",
];

/// Derivatives with respect to beta or a control: per degree with `angle_unit: "deg"`.
pub(super) const PER_ANGLE: &[&str] = &[
    "CZde", "Cmde", "CYb", "CYda", "CYdr", "Clb", "Clda", "Cldr", "Cnb", "Cnda", "Cndr",
];

/// Aileron derivatives (negated with `aileron_sign: -1`).
pub(super) const AILERON: &[&str] = &["CYda", "Clda", "Cnda"];

/// Units of beta and control derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    Rad,
    Deg,
}

/// Fields common to both forms (top level of the file, or the CSV metadata).
#[derive(Debug, Clone, Default)]
pub(crate) struct Common {
    pub name: String,
    pub source: String,
    /// Path of the object holding `aileron_sign`, `alpha_range_deg` ("" = top level).
    pub prefix: String,
    pub aileron_sign: Option<f64>,
    pub alpha_range_deg: Option<Vec<f64>>,
    pub interpolation: Interpolation,
    pub extrapolation: Extrapolation,
    pub options: ModelOptions,
    pub file_notes: Option<String>,
    pub provenance: Option<String>,
}

/// Form 1 (and CSV import) before validation.
#[derive(Debug, Clone, Default)]
pub(crate) struct Form1 {
    /// Path of the object holding the geometry etc. ("model" or "" for CSV metadata).
    pub prefix: String,
    /// How to name a coefficient in messages ("model.coefficients" or "CSV column").
    pub coef_prefix: String,
    pub s: Option<f64>,
    pub b: Option<f64>,
    pub cbar: Option<f64>,
    pub weight: Option<f64>,
    pub g: Option<f64>,
    pub ix: Option<f64>,
    pub iy: Option<f64>,
    pub iz: Option<f64>,
    pub ixz: Option<f64>,
    pub v: Option<f64>,
    pub qbar: Option<f64>,
    pub angle_unit: Option<AngleUnit>,
    /// Checked: finite, strictly increasing, at least two rows.
    pub alpha_deg: Option<Vec<f64>>,
    /// Coefficients by name (names from [`COEFFICIENT_NAMES`]); tables have the grid's length.
    pub coeffs: CoefMap<&'static str>,
}

/// Form 2 before validation.
#[derive(Debug, Clone, Default)]
pub(crate) struct Form2 {
    pub prefix: String,
    pub jx: f64,
    pub jy: f64,
    pub jz: f64,
    pub g_over_v: f64,
    pub alpha_deg: Option<Vec<f64>>,
    /// (equation, derivative) -> value; e.g. ("roll", "beta").
    pub derivs: CoefMap<(&'static str, &'static str)>,
}

/// The derivatives of form 2, by equation.
pub(crate) const FORM2_DERIVS: &[(&str, &[&str])] = &[
    ("roll", &["beta", "p", "q", "r", "da", "dr"]),
    ("pitch", &["alpha", "const", "q", "alphadot", "de"]),
    ("yaw", &["beta", "p", "q", "r", "da", "dr"]),
    ("alpha", &["const", "alpha", "de"]),
    ("beta", &["beta", "p", "r", "da", "dr"]),
];

/// Check an `alpha_deg` column: finite, sane, strictly increasing, >= 2 rows,
/// not radians by mistake. `row_text(i)` adds a location (e.g. a CSV line).
pub(crate) fn check_alpha_deg(
    alpha: &[f64],
    field: &str,
    row_text: &dyn Fn(usize) -> String,
) -> Result<()> {
    if alpha.len() < 2 {
        return Err(Error::invalid(
            field,
            None,
            format!("a table needs at least 2 rows, found {}", alpha.len()),
        ));
    }
    for (i, a) in alpha.iter().enumerate() {
        check_number(*a, field, Some(i))?;
        if a.abs() > 180.0 {
            return Err(Error::InvalidValue {
                field: field.into(),
                row: Some(i),
                value: Some(*a),
                reason: format!("angle of attack outside -180..180 deg{}", row_text(i)),
            });
        }
    }
    for (i, w) in alpha.windows(2).enumerate() {
        if let [prev, a] = w {
            if a == prev {
                return Err(Error::InvalidValue {
                    field: field.into(),
                    row: Some(i + 1),
                    value: Some(*a),
                    reason: format!(
                        "duplicate alpha (same as row {i}); alpha_deg must be strictly increasing{}",
                        row_text(i + 1)
                    ),
                });
            }
            if a < prev {
                return Err(Error::InvalidValue {
                    field: field.into(),
                    row: Some(i + 1),
                    value: Some(*a),
                    reason: format!(
                        "decreasing alpha (row {i} is {prev}); alpha_deg must be strictly increasing{}",
                        row_text(i + 1)
                    ),
                });
            }
        }
    }
    let lo = alpha.first().copied().unwrap_or(0.0);
    let hi = alpha.last().copied().unwrap_or(0.0);
    if alpha.len() > 3 && alpha.iter().all(|a| a.abs() < 1.6) && hi - lo < 3.2 {
        return Err(Error::InvalidValue {
            field: field.into(),
            row: None,
            value: None,
            reason: format!(
                "alpha_deg looks like radians (all values within +-1.6, range {lo}..{hi}); give degrees"
            ),
        });
    }
    Ok(())
}

/// Validate `aileron_sign` and `alpha_range_deg`; returns (sign, range, range given?).
pub(super) fn common_checks(c: &Common) -> Result<(f64, Option<(f64, f64)>)> {
    let sign = match c.aileron_sign {
        None => 1.0,
        Some(s) if s == 1.0 || s == -1.0 => s,
        Some(s) => {
            return Err(Error::invalid(
                join(&c.prefix, "aileron_sign"),
                Some(s),
                "must be 1 or -1",
            ))
        }
    };
    let field = join(&c.prefix, "alpha_range_deg");
    let range = match &c.alpha_range_deg {
        None => None,
        Some(v) => match v.as_slice() {
            [lo, hi] => {
                for (i, x) in [lo, hi].iter().enumerate() {
                    crate::range::angle_deg(&format!("{field}[{i}]"), **x)?;
                }
                if lo >= hi {
                    return Err(Error::invalid(
                        field,
                        None,
                        format!("must be two increasing numbers [min, max], found [{lo}, {hi}]"),
                    ));
                }
                Some((*lo, *hi))
            }
            _ => {
                return Err(Error::invalid(
                    field,
                    None,
                    format!("must be two numbers [min, max], found {} values", v.len()),
                ))
            }
        },
    };
    Ok((sign, range))
}

/// Turn a table error into an [`Error`] naming the field.
fn table_error(e: TableError, field: &str, grid_field: &str) -> Error {
    match e {
        TableError::TooShort => Error::invalid(grid_field, None, "a table needs at least 2 rows"),
        TableError::LengthMismatch { alpha, values } => Error::TableShape {
            field: field.into(),
            expected: alpha,
            found: values,
        },
        TableError::NotFinite { row, value } => Error::InvalidValue {
            field: field.into(),
            row: Some(row),
            value: Some(value),
            reason:
                "not finite after conversion to dimensional units (values or factors too large)"
                    .into(),
        },
        TableError::AlphaNotFinite { row, value } => Error::InvalidValue {
            field: grid_field.into(),
            row: Some(row),
            value: Some(value),
            reason: "not a finite number".into(),
        },
        TableError::NotIncreasing { row, .. } => Error::InvalidValue {
            field: grid_field.into(),
            row: Some(row),
            value: None,
            reason: "alpha must be strictly increasing".into(),
        },
    }
}

/// Build a curve: `k` times the coefficient, over `alpha_rad` when tabulated.
pub(super) fn curve(
    c: &Coef,
    k: f64,
    alpha_rad: Option<&[f64]>,
    interp: Interpolation,
    extrap: Extrapolation,
    field: &str,
    grid_field: &str,
) -> Result<Curve> {
    let out = match c {
        Coef::Const(x) => Curve::Const(x * k),
        Coef::Poly(p) => Curve::Poly(p.iter().map(|x| x * k).collect()),
        Coef::Table(v) => {
            let grid = alpha_rad.ok_or_else(|| Error::MissingField {
                field: grid_field.into(),
            })?;
            let t = Table::new(
                grid.to_vec(),
                v.iter().map(|x| x * k).collect(),
                interp,
                extrap,
            )
            .map_err(|e| table_error(e, field, grid_field))?;
            Curve::Table(t)
        }
    };
    let finite = match &out {
        Curve::Const(x) => x.is_finite(),
        Curve::Poly(p) => p.iter().all(|x| x.is_finite()),
        Curve::Table(_) => true,
    };
    if !finite {
        return Err(Error::invalid(
            field,
            None,
            "not finite after conversion to dimensional units (values or factors too large)",
        ));
    }
    Ok(out)
}

/// An alpha interval in degrees (min, max).
type Interval = (f64, f64);

/// Alpha range, table limits and their notes (shared by both forms).
fn range_and_limits(
    range: Option<(f64, f64)>,
    range_field: &str,
    grid_deg: Option<&[f64]>,
    extrap: Extrapolation,
    notes: &mut Vec<String>,
) -> Result<(Interval, Option<Interval>)> {
    let limits = match (extrap, grid_deg) {
        (Extrapolation::Error, Some(g)) => match (g.first(), g.last()) {
            (Some(a), Some(b)) => Some((*a, *b)),
            _ => None,
        },
        (Extrapolation::Error, None) => {
            notes.push(
                "extrapolation \"error\" has no effect: no coefficient is tabulated".to_string(),
            );
            None
        }
        _ => None,
    };
    let range = match range {
        Some(r) => r,
        None => {
            let r = limits.unwrap_or(ALPHA_RANGE_DEFAULT);
            notes.push(format!(
                "alpha_range_deg not given: searching alpha {} to {} deg",
                r.0, r.1
            ));
            r
        }
    };
    if let Some((lo, hi)) = limits {
        if range.0 < lo - 1e-9 || range.1 > hi + 1e-9 {
            return Err(Error::invalid(
                range_field,
                None,
                format!(
                    "[{}, {}] deg reaches outside the tables ({lo} to {hi} deg) and extrapolation is \"error\"",
                    range.0, range.1
                ),
            ));
        }
    }
    Ok((range, limits))
}

/// Relative slack of the rigid-body (triangle) inequalities: rounding of data
/// given to a few digits.
const RIGID_BODY_SLACK: f64 = 1e-9;

/// Refuse principal moments of inertia that no rigid body has: each must be
/// at most the sum of the other two (Ix = sum of (y^2 + z^2) dm, and so on).
pub(super) fn check_rigid_body(which: &str, ix: f64, iy: f64, iz: f64) -> Result<()> {
    for (name, x, rest) in [
        ("Ix", ix, iy + iz),
        ("Iy", iy, ix + iz),
        ("Iz", iz, ix + iy),
    ] {
        if x > rest * (1.0 + RIGID_BODY_SLACK) {
            return Err(Error::InvalidInertia {
                reason: format!(
                    "{which}{name} = {x} exceeds the sum of the other two ({rest}): no rigid body has these inertias"
                ),
                ix,
                iy,
                iz,
            });
        }
    }
    Ok(())
}

/// Notes for inertias that are possible but unusual for an airplane: the
/// ordering Ix < Iy < Iz of a conventional one does not hold (each coupling
/// factor Jx, Jy, Jz whose sign that flips is named), or the body is flat.
pub(super) fn inertia_warnings(which: &str, ix: f64, iy: f64, iz: f64) -> Vec<String> {
    let mut notes = Vec::new();
    if ix >= iy {
        notes.push(format!(
            "warning: {which}Ix >= Iy ({ix} >= {iy}): unusual for an airplane (a flying boat or a heavy fuselage load?); Jz = (Iy - Ix)/Iz = {:.4} is not positive",
            (iy - ix) / iz
        ));
    }
    if iy >= iz {
        notes.push(format!(
            "warning: {which}Iy >= Iz ({iy} >= {iz}): unusual for an airplane; Jx = (Iz - Iy)/Ix = {:.4} is not positive",
            (iz - iy) / ix
        ));
    }
    if ix >= iz {
        notes.push(format!(
            "warning: {which}Ix >= Iz: Jy = (Iz - Ix)/Iy = {:.4} is not positive",
            (iz - ix) / iy
        ));
    }
    if ix + iy <= iz * (1.0 + 1e-6) || ix + iz <= iy * (1.0 + 1e-6) || iy + iz <= ix * (1.0 + 1e-6)
    {
        notes.push(format!(
            "warning: the inertias ({ix}, {iy}, {iz}) are those of a flat body (one equals the sum of the other two); check them"
        ));
    }
    notes
}

/// Form 2 -> [`Aircraft`].
pub(crate) fn build_form2(common: Common, f: Form2) -> Result<Aircraft> {
    let options = common.options;
    let mut notes: Vec<String> = Vec::new();
    let (sign, range) = common_checks(&common)?;
    let p = |n: &str| join(&f.prefix, n);
    for (name, x) in [
        ("Jx", f.jx),
        ("Jy", f.jy),
        ("Jz", f.jz),
        ("g_over_V", f.g_over_v),
    ] {
        check_number(x, &p(name), None)?;
    }
    // Any rigid body: |Jx|, |Jy|, |Jz| <= 1 (the triangle inequalities of the
    // principal moments); the signs follow the ordering of Ix, Iy, Iz.
    for (name, x) in [("Jx", f.jx), ("Jy", f.jy), ("Jz", f.jz)] {
        if x.abs() > 1.0 + RIGID_BODY_SLACK {
            return Err(Error::invalid(
                p(name),
                Some(x),
                "|J| must be at most 1: Jx = (Iz - Iy)/Ix and the others are at most 1 in magnitude for a rigid body",
            ));
        }
    }
    for (name, x, meaning) in [
        ("Jx", f.jx, "Iy >= Iz"),
        ("Jy", f.jy, "Ix >= Iz"),
        ("Jz", f.jz, "Ix >= Iy"),
    ] {
        if x <= 0.0 {
            notes.push(format!(
                "warning: {name} = {x} is not positive ({meaning}): unusual for an airplane; the PSS equations hold for any sign"
            ));
        }
    }
    // Consistency: Jx, Jz determine Iy/Ix = a and Iz/Ix = a + Jx, hence Jy.
    let a = (1.0 + f.jz * f.jx) / (1.0 - f.jz);
    if f.jz < 1.0 && a > 0.0 && a + f.jx > 0.0 {
        let jy = (a + f.jx - 1.0) / a;
        if (jy - f.jy).abs() > 0.02 * f.jy.abs().max(0.05) {
            notes.push(format!(
                "warning: Jy = {} is inconsistent with Jx and Jz (which imply Jy = {jy:.4})",
                f.jy
            ));
        }
    } else {
        notes.push(format!(
            "warning: no positive inertias Ix, Iy, Iz give Jx = {} and Jz = {}; check the coupling factors",
            f.jx, f.jz
        ));
    }
    if f.g_over_v < 0.0 || f.g_over_v > 32.174 {
        return Err(Error::invalid(
            p("g_over_V"),
            Some(f.g_over_v),
            "must be between 0 and 32.174 1/s (g/V with V >= 1 ft/s)",
        ));
    }
    let mut d = f.derivs.clone();
    let mut missing = Vec::new();
    for (eq, names) in FORM2_DERIVS {
        for n in *names {
            if !d.contains_key(&(*eq, *n)) {
                missing.push(format!("{eq}.{n}"));
            }
        }
    }
    if sign < 0.0 {
        for eq in ["roll", "yaw", "beta"] {
            if let Some(c) = d.get_mut(&(eq, "da")) {
                *c = c.scaled(-1.0);
            }
        }
        notes.push("aileron_sign -1: roll.da, yaw.da, beta.da negated to the paper's convention (positive aileron, positive roll rate)".into());
    }
    if !missing.is_empty() {
        notes.push(format!("taken as zero (not given): {}", missing.join(", ")));
    }
    let grid_field = p("alpha_deg");
    let grid_rad: Option<Vec<f64>> = f
        .alpha_deg
        .as_ref()
        .map(|g| g.iter().map(|a| a * DEG).collect());
    let (interp, extrap) = (common.interpolation, common.extrapolation);
    let mk = |eq: &'static str, n: &'static str| -> Result<Curve> {
        let c = d.get(&(eq, n)).cloned().unwrap_or(Coef::Const(0.0));
        curve(
            &c,
            1.0,
            grid_rad.as_deref(),
            interp,
            extrap,
            &join(&p("derivatives"), &format!("{eq}.{n}")),
            &grid_field,
        )
    };
    // One loop, one error path (as in `form1`).
    let specs = [
        ("roll", "beta"),
        ("roll", "p"),
        ("roll", "q"),
        ("roll", "r"),
        ("roll", "da"),
        ("roll", "dr"),
        ("pitch", "const"),
        ("pitch", "alpha"),
        ("pitch", "q"),
        ("pitch", "alphadot"),
        ("pitch", "de"),
        ("yaw", "beta"),
        ("yaw", "p"),
        ("yaw", "q"),
        ("yaw", "r"),
        ("yaw", "da"),
        ("yaw", "dr"),
        ("alpha", "const"),
        ("alpha", "alpha"),
        ("alpha", "de"),
        ("beta", "beta"),
        ("beta", "p"),
        ("beta", "r"),
        ("beta", "da"),
        ("beta", "dr"),
    ];
    let mut curves = [const { Curve::Const(0.0) }; 25];
    for (slot, (eq, n)) in curves.iter_mut().zip(specs) {
        *slot = mk(eq, n)?;
    }
    let model = model_of(f.jx, f.jy, f.jz, f.g_over_v, curves);
    finish(
        common,
        model,
        range,
        f.alpha_deg.as_deref(),
        options,
        None,
        notes,
    )
}

/// The model from its 25 curves in the order roll (beta, p, q, r, da, dr), pitch
/// (const, alpha, q, alphadot, de), yaw (beta, p, q, r, da, dr), alpha (const, alpha, de),
/// beta (beta, p, r, da, dr).
pub(super) fn model_of(jx: f64, jy: f64, jz: f64, g_over_v: f64, curves: [Curve; 25]) -> Model {
    let [rb, rp, rq, rr, rda, rdr, pc, pa, pq, pad, pde, yb, yp, yq, yr, yda, ydr, ac, aa, ade, bb, bp, br, bda, bdr] =
        curves;
    Model {
        jx,
        jy,
        jz,
        g_over_v,
        roll: RollDerivs {
            beta: rb,
            p: rp,
            q: rq,
            r: rr,
            da: rda,
            dr: rdr,
        },
        pitch: PitchDerivs {
            constant: pc,
            alpha: pa,
            q: pq,
            alphadot: pad,
            de: pde,
        },
        yaw: YawDerivs {
            beta: yb,
            p: yp,
            q: yq,
            r: yr,
            da: yda,
            dr: ydr,
        },
        alpha: AlphaDerivs {
            constant: ac,
            alpha: aa,
            de: ade,
        },
        beta: BetaDerivs {
            beta: bb,
            p: bp,
            r: br,
            da: bda,
            dr: bdr,
        },
    }
}

/// The [`Aircraft`] of either form: alpha range and table limits checked, notes kept.
pub(super) fn finish(
    common: Common,
    model: Model,
    range: Option<(f64, f64)>,
    grid_deg: Option<&[f64]>,
    options: ModelOptions,
    rotation_deg: Option<f64>,
    mut notes: Vec<String>,
) -> Result<Aircraft> {
    let (alpha_range_deg, table_limits_deg) = range_and_limits(
        range,
        &join(&common.prefix, "alpha_range_deg"),
        grid_deg,
        common.extrapolation,
        &mut notes,
    )?;
    Ok(Aircraft {
        name: common.name,
        source: common.source,
        alpha_range_deg,
        model,
        defaults: options,
        notes,
        table_limits_deg,
        principal_axis_rotation_deg: rotation_deg,
        file_notes: common.file_notes,
        provenance: common.provenance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none(_: usize) -> String {
        String::new()
    }

    #[test]
    fn alpha_grid_checks() {
        assert!(check_alpha_deg(&[-10.0, 0.0, 10.0], "a", &none).is_ok());
        let e = check_alpha_deg(&[0.0, 5.0, 5.0], "a", &none).unwrap_err();
        assert!(
            matches!(e, Error::InvalidValue { row: Some(2), .. }),
            "{e:?}"
        );
        assert!(e.to_string().contains("duplicate"));
        let e = check_alpha_deg(&[0.0, 5.0, 4.0], "a", &none).unwrap_err();
        assert!(e.to_string().contains("decreasing"));
        let e = check_alpha_deg(&[-0.3, 0.0, 0.3, 0.6], "a", &none).unwrap_err();
        assert!(e.to_string().contains("looks like radians"));
        // Three small values are allowed (too few rows to tell).
        assert!(check_alpha_deg(&[-1.0, 0.0, 1.0], "a", &none).is_ok());
        assert!(check_alpha_deg(&[1.0], "a", &none).is_err());
        assert!(check_alpha_deg(&[0.0, f64::NAN], "a", &none).is_err());
    }

    #[test]
    fn coef_values_at_grid_rows() {
        assert_eq!(Coef::Const(2.0).at(5, 1.0), 2.0);
        assert_eq!(Coef::Poly(vec![1.0, 2.0, 3.0]).at(0, 2.0), 17.0);
        assert_eq!(Coef::Table(vec![1.0, 2.0]).at(1, 0.0), 2.0);
        assert_eq!(Coef::Table(vec![1.0]).at(7, 0.0), 0.0);
    }

    #[test]
    fn common_checks_sign_and_range() {
        let mut c = Common::default();
        assert_eq!(common_checks(&c).ok(), Some((1.0, None)));
        c.aileron_sign = Some(-1.0);
        c.alpha_range_deg = Some(vec![-30.0, 60.0]);
        assert_eq!(common_checks(&c).ok(), Some((-1.0, Some((-30.0, 60.0)))));
        c.aileron_sign = Some(0.5);
        assert!(common_checks(&c).is_err());
        c.aileron_sign = None;
        c.alpha_range_deg = Some(vec![10.0, 10.0]);
        assert!(common_checks(&c).is_err());
        c.alpha_range_deg = Some(vec![f64::NAN, 10.0]);
        assert!(common_checks(&c).is_err());
    }
}
