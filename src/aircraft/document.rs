//! The `jumpcalc-aircraft/1` JSON document: top level, form 1, form 2.

use super::coef::{Coef, CoefMap};
use super::convert::{
    build_form2, check_alpha_deg, AngleUnit, Common, Form1, Form2, COEFFICIENT_NAMES, FORM2_DERIVS,
};
use super::form1::build_form1;
use super::json::{self, join, number, number_array, Json, Obj};
use super::Aircraft;
use crate::model::{Extrapolation, Gravity, Interpolation, Kinematics, ModelOptions};
use crate::{Error, Result};

/// The only format tag this version reads.
pub const FORMAT_TAG: &str = "jumpcalc-aircraft/1";

/// Most polynomial coefficients accepted in `{"poly": [...]}`.
pub const MAX_POLY_TERMS: usize = 16;

const TOP: &[&str] = &[
    "format",
    "name",
    "source",
    "aileron_sign",
    "alpha_range_deg",
    "interpolation",
    "extrapolation",
    "model",
    "notes",
    "provenance",
    "qr_term",
    "kinematics",
    "gravity",
    "theta0_deg",
];

const OPTION_FIELDS: &[&str] = &["qr_term", "kinematics", "gravity", "theta0_deg"];

const FORM1: &[&str] = &[
    "kind",
    "S_ft2",
    "b_ft",
    "cbar_ft",
    "weight_lb",
    "g_fps2",
    "Ix_slugft2",
    "Iy_slugft2",
    "Iz_slugft2",
    "Ixz_slugft2",
    "V_fps",
    "qbar_psf",
    "angle_unit",
    "alpha_deg",
    "coefficients",
    "qr_term",
    "kinematics",
    "gravity",
    "theta0_deg",
];

const FORM2: &[&str] = &[
    "kind",
    "Jx",
    "Jy",
    "Jz",
    "g_over_V",
    "alpha_deg",
    "derivatives",
    "qr_term",
    "kinematics",
    "gravity",
    "theta0_deg",
];

/// Parse and convert a whole aircraft file.
pub(crate) fn parse_document(text: &str) -> Result<Aircraft> {
    let root = json::parse(text)?;
    let top = Obj::new(&root, "", TOP)?;
    let format = top.string_req("format")?;
    if format != FORMAT_TAG {
        return Err(Error::invalid(
            "format",
            None,
            format!(
                "must be \"{FORMAT_TAG}\", found {:?}",
                json::shorten(format)
            ),
        ));
    }
    let mut common = read_common(&top)?;
    let model_v = top.req("model")?;
    let kind_probe = match model_v {
        Json::Obj(fields) => fields.iter().find(|(k, _)| k == "kind").map(|(_, v)| v),
        other => {
            return Err(Error::invalid(
                "model",
                None,
                format!("expected an object, found {}", other.describe()),
            ))
        }
    };
    let kind = match kind_probe {
        None => {
            return Err(Error::MissingField {
                field: "model.kind".into(),
            })
        }
        Some(Json::Str(s)) => s.as_str(),
        Some(other) => {
            return Err(Error::invalid(
                "model.kind",
                None,
                format!("expected a string, found {}", other.describe()),
            ))
        }
    };
    match kind {
        "nondimensional" => {
            let m = Obj::new(model_v, "model", FORM1)?;
            common.options = merge_options(&top, &m)?;
            build_form1(common, read_form1(&m)?)
        }
        "dimensional" => {
            let m = Obj::new(model_v, "model", FORM2)?;
            common.options = merge_options(&top, &m)?;
            build_form2(common, read_form2(&m)?)
        }
        other => Err(Error::invalid(
            "model.kind",
            None,
            format!(
                "unknown keyword {:?}; expected \"nondimensional\" or \"dimensional\"",
                json::shorten(other)
            ),
        )),
    }
}

fn read_common(top: &Obj) -> Result<Common> {
    let name = top.string_req("name")?;
    if name.trim().is_empty() {
        return Err(Error::invalid("name", None, "must not be empty"));
    }
    let interpolation = match top.keyword("interpolation", &["linear", "pchip"])? {
        Some(1) => Interpolation::Pchip,
        _ => Interpolation::Linear,
    };
    let extrapolation = match top.keyword("extrapolation", &["linear", "clamp", "error"])? {
        Some(1) => Extrapolation::Clamp,
        Some(2) => Extrapolation::Error,
        _ => Extrapolation::Linear,
    };
    let alpha_range_deg = match top.get("alpha_range_deg") {
        None => None,
        Some(v) => Some(number_array(v, "alpha_range_deg")?),
    };
    Ok(Common {
        name: name.to_string(),
        source: top.string("source")?.unwrap_or("").to_string(),
        prefix: String::new(),
        aileron_sign: top.num("aileron_sign")?,
        alpha_range_deg,
        interpolation,
        extrapolation,
        options: ModelOptions::default(),
        file_notes: top.string("notes")?.map(str::to_string),
        provenance: top.string("provenance")?.map(str::to_string),
    })
}

/// Analysis defaults, given at the top level or in `model` (not both).
fn merge_options(top: &Obj, model: &Obj) -> Result<ModelOptions> {
    for f in OPTION_FIELDS {
        if top.has(f) && model.has(f) {
            return Err(Error::invalid(
                model.path_of(f),
                None,
                format!("given twice (also at the top level as `{f}`); keep one"),
            ));
        }
    }
    let mut o = ModelOptions::default();
    for obj in [top, model] {
        read_options(obj, &mut o)?;
    }
    Ok(o)
}

/// Read `qr_term`, `kinematics`, `gravity`, `theta0_deg` from `obj` into `o`.
pub(crate) fn read_options(obj: &Obj, o: &mut ModelOptions) -> Result<()> {
    if let Some(b) = obj.boolean("qr_term")? {
        o.qr_term = b;
    }
    if let Some(k) = obj.keyword("kinematics", &["exact", "small_angle"])? {
        o.kinematics = if k == 1 {
            Kinematics::SmallAngle
        } else {
            Kinematics::Exact
        };
    }
    if let Some(g) = obj.keyword("gravity", &["varying", "constant", "none"])? {
        o.gravity = match g {
            1 => Gravity::Constant,
            2 => Gravity::None,
            _ => Gravity::Varying,
        };
    }
    if let Some(t) = obj.num("theta0_deg")? {
        o.theta0_deg = check_theta0(t, &obj.path_of("theta0_deg"))?;
    }
    Ok(())
}

pub(crate) fn check_theta0(t: f64, field: &str) -> Result<f64> {
    crate::range::angle_deg(field, t)?;
    Ok(t)
}

/// `alpha_deg` of a model object, checked.
fn read_alpha(m: &Obj) -> Result<Option<Vec<f64>>> {
    match m.get("alpha_deg") {
        None => Ok(None),
        Some(v) => {
            let field = m.path_of("alpha_deg");
            let a = number_array(v, &field)?;
            check_alpha_deg(&a, &field, &|_| String::new())?;
            Ok(Some(a))
        }
    }
}

/// One coefficient value: number, array over alpha_deg, or {"poly": [...]}.
fn read_coef(v: &Json, field: &str, alpha: Option<&[f64]>, grid_field: &str) -> Result<Coef> {
    match v {
        Json::Num(_) => Ok(Coef::Const(number(v, field, None)?)),
        Json::Arr(_) => {
            let values = number_array(v, field)?;
            let grid = alpha.ok_or_else(|| Error::MissingField {
                field: grid_field.into(),
            })?;
            if values.len() != grid.len() {
                return Err(Error::TableShape {
                    field: field.into(),
                    expected: grid.len(),
                    found: values.len(),
                });
            }
            Ok(Coef::Table(values))
        }
        Json::Obj(_) => {
            let o = Obj::new(v, field, &["poly"])?;
            let pf = o.path_of("poly");
            let c = number_array(o.req("poly")?, &pf)?;
            if c.is_empty() || c.len() > MAX_POLY_TERMS {
                return Err(Error::invalid(
                    pf,
                    None,
                    format!(
                        "needs 1 to {MAX_POLY_TERMS} coefficients [c0, c1, ...], found {}",
                        c.len()
                    ),
                ));
            }
            Ok(Coef::Poly(c))
        }
        other => Err(Error::invalid(
            field,
            None,
            format!(
                "expected a number, an array over alpha_deg or {{\"poly\": [...]}}, found {}",
                other.describe()
            ),
        )),
    }
}

fn read_form1(m: &Obj) -> Result<Form1> {
    let alpha = read_alpha(m)?;
    let grid_field = m.path_of("alpha_deg");
    let coef_path = m.path_of("coefficients");
    let cobj = Obj::new(m.req("coefficients")?, &coef_path, COEFFICIENT_NAMES)?;
    let mut coeffs = CoefMap::new();
    for name in COEFFICIENT_NAMES {
        if let Some(v) = cobj.get(name) {
            let c = read_coef(v, &cobj.path_of(name), alpha.as_deref(), &grid_field)?;
            coeffs.insert(*name, c);
        }
    }
    let angle_unit = match m.keyword("angle_unit", &["rad", "deg"])? {
        None => None,
        Some(1) => Some(AngleUnit::Deg),
        Some(_) => Some(AngleUnit::Rad),
    };
    Ok(Form1 {
        prefix: m.path.clone(),
        coef_prefix: coef_path,
        s: m.num("S_ft2")?,
        b: m.num("b_ft")?,
        cbar: m.num("cbar_ft")?,
        weight: m.num("weight_lb")?,
        g: m.num("g_fps2")?,
        ix: m.num("Ix_slugft2")?,
        iy: m.num("Iy_slugft2")?,
        iz: m.num("Iz_slugft2")?,
        ixz: m.num("Ixz_slugft2")?,
        v: m.num("V_fps")?,
        qbar: m.num("qbar_psf")?,
        angle_unit,
        alpha_deg: alpha,
        coeffs,
    })
}

fn read_form2(m: &Obj) -> Result<Form2> {
    let alpha = read_alpha(m)?;
    let grid_field = m.path_of("alpha_deg");
    let dpath = m.path_of("derivatives");
    let eqs: Vec<&str> = FORM2_DERIVS.iter().map(|(e, _)| *e).collect();
    let dobj = Obj::new(m.req("derivatives")?, &dpath, &eqs)?;
    let mut derivs = CoefMap::new();
    for (eq, names) in FORM2_DERIVS {
        if let Some(ev) = dobj.get(eq) {
            let eobj = Obj::new(ev, &join(&dpath, eq), names)?;
            for n in *names {
                if let Some(v) = eobj.get(n) {
                    let c = read_coef(v, &eobj.path_of(n), alpha.as_deref(), &grid_field)?;
                    derivs.insert((*eq, *n), c);
                }
            }
        }
    }
    Ok(Form2 {
        prefix: m.path.clone(),
        jx: m.num_req("Jx")?,
        jy: m.num_req("Jy")?,
        jz: m.num_req("Jz")?,
        g_over_v: m.num_req("g_over_V")?,
        alpha_deg: alpha,
        derivs,
    })
}
