//! Validation and conversion of the parsed file into an [`Aircraft`]:
//! form 1 (nondimensional coefficients, also used by the CSV import) and
//! form 2 (dimensional derivatives).

use std::borrow::Borrow;

use super::json::{check_number, join};
use super::principal::{principal_axes, rotate, shift_poly, GridMixer, Lateral};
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
const STANDARD: &[&str] = &[
    "CZ", "CZde", "Cm", "Cmde", "Cmq", "Cmadot", "CYb", "CYp", "CYr", "CYda", "CYdr", "Clb", "Clp",
    "Clr", "Clda", "Cldr", "Cnb", "Cnp", "Cnr", "Cnda", "Cndr",
];

/// Derivatives with respect to beta or a control: per degree with `angle_unit: "deg"`.
const PER_ANGLE: &[&str] = &[
    "CZde", "Cmde", "CYb", "CYda", "CYdr", "Clb", "Clda", "Cldr", "Cnb", "Cnda", "Cndr",
];

/// Aileron derivatives (negated with `aileron_sign: -1`).
const AILERON: &[&str] = &["CYda", "Clda", "Cnda"];

/// The coefficients of a file by name: a vector searched linearly (at most 25
/// entries, looked up by name, never iterated in key order). A `BTreeMap` here
/// instantiated the B-tree's insert/remove/clone code for each key type, ~10 kB of
/// the wasm module.
#[derive(Debug, Clone)]
pub(crate) struct CoefMap<K>(Vec<(K, Coef)>);

impl<K> Default for CoefMap<K> {
    fn default() -> Self {
        CoefMap(Vec::new())
    }
}

impl<K: PartialEq> CoefMap<K> {
    pub(crate) fn new() -> Self {
        Self::default()
    }

    fn position<Q: PartialEq + ?Sized>(&self, k: &Q) -> Option<usize>
    where
        K: Borrow<Q>,
    {
        self.0.iter().position(|(x, _)| x.borrow() == k)
    }

    /// Insert or replace (the old value is returned, like `BTreeMap::insert`).
    pub(crate) fn insert(&mut self, k: K, v: Coef) -> Option<Coef> {
        match self.position(&k) {
            Some(i) => Some(std::mem::replace(&mut self.0[i].1, v)),
            None => {
                self.0.push((k, v));
                None
            }
        }
    }

    pub(crate) fn get<Q: PartialEq + ?Sized>(&self, k: &Q) -> Option<&Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| &self.0[i].1)
    }

    pub(crate) fn get_mut<Q: PartialEq + ?Sized>(&mut self, k: &Q) -> Option<&mut Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| &mut self.0[i].1)
    }

    pub(crate) fn contains_key<Q: PartialEq + ?Sized>(&self, k: &Q) -> bool
    where
        K: Borrow<Q>,
    {
        self.position(k).is_some()
    }

    pub(crate) fn remove<Q: PartialEq + ?Sized>(&mut self, k: &Q) -> Option<Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| self.0.remove(i).1)
    }

    pub(crate) fn values_mut(&mut self) -> impl Iterator<Item = &mut Coef> {
        self.0.iter_mut().map(|(_, v)| v)
    }
}

/// One coefficient or derivative before it becomes a [`Curve`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Coef {
    Const(f64),
    /// c0 + c1 alpha + ..., alpha in radians.
    Poly(Vec<f64>),
    /// Values over the file's `alpha_deg` grid.
    Table(Vec<f64>),
}

impl Coef {
    /// Value at grid row `i` (alpha `a` in radians).
    pub(crate) fn at(&self, i: usize, a: f64) -> f64 {
        match self {
            Coef::Const(c) => *c,
            Coef::Poly(p) => p.iter().rev().fold(0.0, |acc, c| acc * a + c),
            Coef::Table(v) => v.get(i).copied().unwrap_or(0.0),
        }
    }

    fn scaled(&self, k: f64) -> Coef {
        match self {
            Coef::Const(c) => Coef::Const(c * k),
            Coef::Poly(p) => Coef::Poly(p.iter().map(|c| c * k).collect()),
            Coef::Table(v) => Coef::Table(v.iter().map(|c| c * k).collect()),
        }
    }
}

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

/// Validate `aileron_sign` and `alpha_range_deg`; returns (sign, range, range given?).
fn common_checks(c: &Common) -> Result<(f64, Option<(f64, f64)>)> {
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
                    if !(-90.0..=90.0).contains(*x) {
                        return Err(Error::InvalidValue {
                            field: field.clone(),
                            row: Some(i),
                            value: Some(**x),
                            reason: "must lie within -90..90 deg".into(),
                        });
                    }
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
fn curve(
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

fn take(map: &mut CoefMap<&'static str>, name: &str) -> Coef {
    map.remove(name).unwrap_or(Coef::Const(0.0))
}

/// Form 1 (and CSV) -> [`Aircraft`].
pub(crate) fn build_form1(common: Common, f: Form1) -> Result<Aircraft> {
    let mut notes: Vec<String> = Vec::new();
    let (sign, range) = common_checks(&common)?;
    let p = |n: &str| join(&f.prefix, n);
    let cp = |n: &str| join(&f.coef_prefix, n);
    let grid_field = p("alpha_deg");

    // Geometry, mass, flight condition.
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

    // Inertia.
    let ix_f = p("Ix_slugft2");
    let (ix0, iy, iz0) = (
        f.ix.ok_or_else(|| Error::MissingField {
            field: ix_f.clone(),
        })?,
        f.iy.ok_or_else(|| Error::MissingField {
            field: p("Iy_slugft2"),
        })?,
        f.iz.ok_or_else(|| Error::MissingField {
            field: p("Iz_slugft2"),
        })?,
    );
    let bad_inertia =
        |reason: String, ix: f64, iy: f64, iz: f64| Error::InvalidInertia { reason, ix, iy, iz };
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

    // Coefficients.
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
        let mut done = Vec::new();
        for n in PER_ANGLE {
            if let Some(c) = co.get_mut(n) {
                *c = c.scaled(1.0 / DEG);
                done.push(*n);
            }
        }
        notes.push(format!(
            "angle_unit \"deg\": beta and control derivatives converted from per degree to per radian (x 180/pi): {}",
            if done.is_empty() { "none given".to_string() } else { done.join(", ") }
        ));
    }
    if sign < 0.0 {
        let mut done = Vec::new();
        for n in AILERON {
            if let Some(c) = co.get_mut(n) {
                *c = c.scaled(-1.0);
                done.push(*n);
            }
        }
        notes.push(format!(
            "aileron_sign -1: aileron derivatives negated to the paper's convention (positive aileron, positive roll rate): {}",
            if done.is_empty() { "none given".to_string() } else { done.join(", ") }
        ));
    }

    // Principal axes.
    let mut grid_deg = f.alpha_deg.clone();
    let (mut ix, mut iz) = (ix0, iz0);
    let mut range = range;
    let mut rotation_deg = None;
    let mut options = common.options;
    let has_cx = co.contains_key("CX");
    if let Some(ixz) = f.ixz {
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
        let (eps, ixp, izp) = principal_axes(ix0, iz0, ixz);
        rotation_deg = Some(eps / DEG);
        if ixz != 0.0 {
            let eps_deg = eps / DEG;
            let grid_rad: Vec<f64> = grid_deg
                .as_deref()
                .unwrap_or(&[])
                .iter()
                .map(|a| a * DEG)
                .collect();
            let mixer = GridMixer {
                alpha_rad: &grid_rad,
            };
            let names_mixed = [
                "Clb", "Cnb", "Clda", "Cnda", "Cldr", "Cndr", "Clq", "Cnq", "Clp", "Clr", "Cnp",
                "Cnr", "CYp", "CYr", "CZ", "CZde", "CX",
            ];
            let any_table = names_mixed
                .iter()
                .any(|n| matches!(co.get(n), Some(Coef::Table(_))));
            let any_poly = names_mixed
                .iter()
                .any(|n| matches!(co.get(n), Some(Coef::Poly(_))));
            let cx = co.remove("CX");
            let lat = Lateral {
                clb: take(&mut co, "Clb"),
                cnb: take(&mut co, "Cnb"),
                clda: take(&mut co, "Clda"),
                cnda: take(&mut co, "Cnda"),
                cldr: take(&mut co, "Cldr"),
                cndr: take(&mut co, "Cndr"),
                clq: take(&mut co, "Clq"),
                cnq: take(&mut co, "Cnq"),
                clp: take(&mut co, "Clp"),
                clr: take(&mut co, "Clr"),
                cnp: take(&mut co, "Cnp"),
                cnr: take(&mut co, "Cnr"),
                cyp: take(&mut co, "CYp"),
                cyr: take(&mut co, "CYr"),
                cz: take(&mut co, "CZ"),
                czde: take(&mut co, "CZde"),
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
            if let Some(gd) = grid_deg.as_mut() {
                for a in gd.iter_mut() {
                    *a -= eps_deg;
                }
            }
            if let Some((lo, hi)) = range {
                range = Some((lo - eps_deg, hi - eps_deg));
            }
            // theta0 is the pitch attitude of the x axis: the principal x axis is eps lower.
            options.theta0_deg -= eps_deg;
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
            ix = ixp;
            iz = izp;
        }
    } else {
        co.remove("CX");
    }
    let which = if rotation_deg.is_some_and(|e| e != 0.0) {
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

    // Dimensional factors.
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

    let grid_rad: Option<Vec<f64>> = grid_deg
        .as_ref()
        .map(|g| g.iter().map(|a| a * DEG).collect());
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
    // One loop, one error path (23 `mk(..)?` in the struct literal expanded 23 calls
    // with their drop paths: most of this function's wasm).
    let specs = [
        ("Clb", kl),
        ("Clp", kl * lat_rate),
        ("Clq", kl * lon_rate),
        ("Clr", kl * lat_rate),
        ("Clda", kl),
        ("Cldr", kl),
        ("Cm", km),
        ("Cmq", km * lon_rate),
        ("Cmadot", km * lon_rate),
        ("Cmde", km),
        ("Cnb", kn),
        ("Cnp", kn * lat_rate),
        ("Cnq", kn * lon_rate),
        ("Cnr", kn * lat_rate),
        ("Cnda", kn),
        ("Cndr", kn),
        ("CZ", kf),
        ("CZde", kf),
        ("CYb", kf),
        ("CYp", kf * lat_rate),
        ("CYr", kf * lat_rate),
        ("CYda", kf),
        ("CYdr", kf),
    ];
    let mut curves = [const { Curve::Const(0.0) }; 23];
    for (slot, (name, k)) in curves.iter_mut().zip(specs) {
        *slot = mk(name, k)?;
    }
    let [clb, clp, clq, clr, clda, cldr, cm, cmq, cmadot, cmde, cnb, cnp, cnq, cnr, cnda, cndr, cz, czde, cyb, cyp, cyr, cyda, cydr] =
        curves;
    let model = Model {
        jx,
        jy,
        jz,
        g_over_v,
        roll: RollDerivs {
            beta: clb,
            p: clp,
            q: clq,
            r: clr,
            da: clda,
            dr: cldr,
        },
        pitch: PitchDerivs {
            constant: cm,
            alpha: Curve::Const(0.0),
            q: cmq,
            alphadot: cmadot,
            de: cmde,
        },
        yaw: YawDerivs {
            beta: cnb,
            p: cnp,
            q: cnq,
            r: cnr,
            da: cnda,
            dr: cndr,
        },
        alpha: AlphaDerivs {
            constant: cz,
            alpha: Curve::Const(0.0),
            de: czde,
        },
        beta: BetaDerivs {
            beta: cyb,
            p: cyp,
            r: cyr,
            da: cyda,
            dr: cydr,
        },
    };
    let (alpha_range_deg, table_limits_deg) = range_and_limits(
        range,
        &join(&common.prefix, "alpha_range_deg"),
        grid_deg.as_deref(),
        extrap,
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

/// Relative slack of the rigid-body (triangle) inequalities: rounding of data
/// given to a few digits.
const RIGID_BODY_SLACK: f64 = 1e-9;

/// Refuse principal moments of inertia that no rigid body has: each must be
/// at most the sum of the other two (Ix = sum of (y^2 + z^2) dm, and so on).
fn check_rigid_body(which: &str, ix: f64, iy: f64, iz: f64) -> Result<()> {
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
fn inertia_warnings(which: &str, ix: f64, iy: f64, iz: f64) -> Vec<String> {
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
    // One loop, one error path (as in build_form1).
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
    let [rb, rp, rq, rr, rda, rdr, pc, pa, pq, pad, pde, yb, yp, yq, yr, yda, ydr, ac, aa, ade, bb, bp, br, bda, bdr] =
        curves;
    let model = Model {
        jx: f.jx,
        jy: f.jy,
        jz: f.jz,
        g_over_v: f.g_over_v,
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
    };
    let (alpha_range_deg, table_limits_deg) = range_and_limits(
        range,
        &join(&common.prefix, "alpha_range_deg"),
        f.alpha_deg.as_deref(),
        extrap,
        &mut notes,
    )?;
    Ok(Aircraft {
        name: common.name,
        source: common.source,
        alpha_range_deg,
        model,
        defaults: common.options,
        notes,
        table_limits_deg,
        principal_axis_rotation_deg: None,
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
