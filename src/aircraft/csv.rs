//! CSV import of form-1 coefficient tables: a header row `alpha_deg,<names...>`
//! and one row per alpha, plus a [`CsvMeta`] with everything that is not a table.

use serde::{Deserialize, Serialize};

use super::coef::{Coef, CoefMap};
use super::convert::{check_alpha_deg, AngleUnit, Common, Form1, COEFFICIENT_NAMES};
use super::document::{check_theta0, read_options};
use super::form1::build_form1;
use super::json::{self, check_number, number_array, shorten, Obj};
use super::Aircraft;
use crate::model::{Extrapolation, Gravity, Interpolation, Kinematics, ModelOptions};
use crate::{Error, Result};

/// Everything of a form-1 file except the tables, for [`parse_coefficient_csv`].
/// Field names are those of the JSON format (top-level fields and the
/// `model` fields of form 1, flattened into one object).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CsvMeta {
    pub name: String,
    #[serde(default)]
    pub source: String,
    #[serde(default)]
    pub aileron_sign: Option<f64>,
    #[serde(default)]
    pub alpha_range_deg: Option<Vec<f64>>,
    #[serde(default)]
    pub interpolation: Interpolation,
    #[serde(default)]
    pub extrapolation: Extrapolation,
    #[serde(rename = "S_ft2", default)]
    pub s_ft2: Option<f64>,
    #[serde(default)]
    pub b_ft: Option<f64>,
    #[serde(default)]
    pub cbar_ft: Option<f64>,
    #[serde(default)]
    pub weight_lb: Option<f64>,
    #[serde(default)]
    pub g_fps2: Option<f64>,
    #[serde(rename = "Ix_slugft2", default)]
    pub ix_slugft2: Option<f64>,
    #[serde(rename = "Iy_slugft2", default)]
    pub iy_slugft2: Option<f64>,
    #[serde(rename = "Iz_slugft2", default)]
    pub iz_slugft2: Option<f64>,
    #[serde(rename = "Ixz_slugft2", default)]
    pub ixz_slugft2: Option<f64>,
    #[serde(rename = "V_fps", default)]
    pub v_fps: Option<f64>,
    #[serde(default)]
    pub qbar_psf: Option<f64>,
    #[serde(default)]
    pub angle_unit: Option<AngleUnit>,
    #[serde(default)]
    pub qr_term: Option<bool>,
    #[serde(default)]
    pub kinematics: Option<Kinematics>,
    #[serde(default)]
    pub gravity: Option<Gravity>,
    #[serde(default)]
    pub theta0_deg: Option<f64>,
    #[serde(default)]
    pub notes: Option<String>,
    #[serde(default)]
    pub provenance: Option<String>,
}

/// The JSON field names of [`CsvMeta`].
pub const CSV_META_FIELDS: &[&str] = &[
    "name",
    "source",
    "aileron_sign",
    "alpha_range_deg",
    "interpolation",
    "extrapolation",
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
    "qr_term",
    "kinematics",
    "gravity",
    "theta0_deg",
    "notes",
    "provenance",
];

impl CsvMeta {
    /// Read a metadata object from JSON text with the loader's precise errors
    /// (unknown fields, wrong types, paths).
    pub fn from_json(text: &str) -> Result<CsvMeta> {
        Self::from_tree(&json::parse(text)?)
    }

    /// [`CsvMeta::from_json`] of a JSON value (a workspace's CSV aircraft).
    pub(crate) fn from_value(v: &serde_json::Value) -> Result<CsvMeta> {
        Self::from_tree(&json::from_value(v))
    }

    fn from_tree(root: &json::Json) -> Result<CsvMeta> {
        let o = Obj::new(root, "", CSV_META_FIELDS)?;
        let mut opts = ModelOptions::default();
        read_options(&o, &mut opts)?;
        let interpolation = match o.keyword("interpolation", &["linear", "pchip"])? {
            Some(1) => Interpolation::Pchip,
            _ => Interpolation::Linear,
        };
        let extrapolation = match o.keyword("extrapolation", &["linear", "clamp", "error"])? {
            Some(1) => Extrapolation::Clamp,
            Some(2) => Extrapolation::Error,
            _ => Extrapolation::Linear,
        };
        let angle_unit = match o.keyword("angle_unit", &["rad", "deg"])? {
            None => None,
            Some(1) => Some(AngleUnit::Deg),
            Some(_) => Some(AngleUnit::Rad),
        };
        Ok(CsvMeta {
            name: o.string_req("name")?.to_string(),
            source: o.string("source")?.unwrap_or("").to_string(),
            aileron_sign: o.num("aileron_sign")?,
            alpha_range_deg: match o.get("alpha_range_deg") {
                None => None,
                Some(v) => Some(number_array(v, "alpha_range_deg")?),
            },
            interpolation,
            extrapolation,
            s_ft2: o.num("S_ft2")?,
            b_ft: o.num("b_ft")?,
            cbar_ft: o.num("cbar_ft")?,
            weight_lb: o.num("weight_lb")?,
            g_fps2: o.num("g_fps2")?,
            ix_slugft2: o.num("Ix_slugft2")?,
            iy_slugft2: o.num("Iy_slugft2")?,
            iz_slugft2: o.num("Iz_slugft2")?,
            ixz_slugft2: o.num("Ixz_slugft2")?,
            v_fps: o.num("V_fps")?,
            qbar_psf: o.num("qbar_psf")?,
            angle_unit,
            qr_term: o.boolean("qr_term")?,
            kinematics: o.get("kinematics").map(|_| opts.kinematics),
            gravity: o.get("gravity").map(|_| opts.gravity),
            theta0_deg: o.num("theta0_deg")?,
            notes: o.string("notes")?.map(str::to_string),
            provenance: o.string("provenance")?.map(str::to_string),
        })
    }
}

fn syntax(line: usize, column: usize, message: String) -> Error {
    Error::Syntax {
        format: "CSV",
        line,
        column,
        message,
    }
}

/// Cells of one line with their 1-based start columns, trimmed, quotes removed.
fn cells(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut col = 1;
    for raw in line.split(',') {
        let lead = raw.chars().take_while(|c| c.is_whitespace()).count();
        let t = raw.trim();
        let t = t
            .strip_prefix('"')
            .and_then(|x| x.strip_suffix('"'))
            .unwrap_or(t);
        out.push((col + lead, t.trim()));
        col += raw.chars().count() + 1;
    }
    out
}

fn semicolon_check(line: &str, line_no: usize) -> Result<()> {
    if let Some(i) = line.find(';') {
        let col = line.get(..i).map_or(1, |s| s.chars().count() + 1);
        return Err(syntax(
            line_no,
            col,
            "looks like semicolon-separated; use commas and decimal points".into(),
        ));
    }
    Ok(())
}

/// Parse a coefficient table (CSV) and convert it with `meta` like a form-1 file.
pub fn parse_coefficient_csv(text: &str, meta: &CsvMeta) -> Result<Aircraft> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut rows = text
        .split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
        .filter(|(_, l)| {
            let t = l.trim();
            !t.is_empty() && !t.starts_with('#')
        });
    let (hline, header) = rows.next().ok_or_else(|| {
        syntax(
            0,
            0,
            "no header row (the file is empty or holds only comments)".into(),
        )
    })?;
    semicolon_check(header, hline)?;
    if header.contains('\t') && !header.contains(',') {
        return Err(syntax(
            hline,
            1,
            "looks like tab-separated; use commas and decimal points".into(),
        ));
    }
    let (hcells, names) = header_columns(header, hline)?;
    let (alpha, values, line_of) = data_rows(rows, &hcells, names.len())?;
    if alpha.is_empty() {
        return Err(syntax(hline, 0, "no data rows after the header".into()));
    }
    check_alpha_deg(&alpha, "alpha_deg", &|i| {
        line_of
            .get(i)
            .map_or(String::new(), |l| format!(" (CSV line {l})"))
    })?;
    if let Some(t) = meta.theta0_deg {
        check_theta0(t, "theta0_deg")?;
    }
    if meta.name.trim().is_empty() {
        return Err(Error::invalid("name", None, "must not be empty"));
    }
    let (common, form) = form1_of(meta, &names, alpha, values);
    build_form1(common, form)
}

/// The cells of a line with their columns (1-based, in characters).
type Cells<'a> = Vec<(usize, &'a str)>;

/// The header row: `alpha_deg` first, then known coefficient names, each once.
fn header_columns(header: &str, hline: usize) -> Result<(Cells<'_>, Vec<&'static str>)> {
    let hcells = cells(header);
    let mut names: Vec<&'static str> = Vec::new();
    for (k, (col, name)) in hcells.iter().enumerate() {
        if k == 0 {
            if *name != "alpha_deg" {
                return Err(syntax(
                    hline,
                    *col,
                    format!(
                        "the first column must be `alpha_deg` (angle of attack in degrees), found `{}`",
                        shorten(name)
                    ),
                ));
            }
            continue;
        }
        if name.is_empty() {
            return Err(syntax(
                hline,
                *col,
                format!("empty column name (column {})", k + 1),
            ));
        }
        if *name == "alpha_deg" || names.contains(name) {
            return Err(syntax(
                hline,
                *col,
                format!("duplicate column `{}` (column {})", shorten(name), k + 1),
            ));
        }
        match COEFFICIENT_NAMES.iter().find(|n| **n == *name) {
            Some(n) => names.push(n),
            None => {
                return Err(Error::UnknownField {
                    field: format!("{} (CSV line {hline}, column {})", shorten(name), k + 1),
                    expected: format!("alpha_deg first, then: {}", COEFFICIENT_NAMES.join(", ")),
                })
            }
        }
    }
    Ok((hcells, names))
}

/// The data rows: alpha, the values of each of the `ncoef` coefficient columns,
/// and the line of each row.
#[allow(clippy::type_complexity)] // three columns of one table
fn data_rows<'t>(
    rows: impl Iterator<Item = (usize, &'t str)>,
    hcells: &[(usize, &str)],
    ncoef: usize,
) -> Result<(Vec<f64>, Vec<Vec<f64>>, Vec<usize>)> {
    let ncol = hcells.len();
    let mut alpha = Vec::new();
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); ncoef];
    let mut line_of: Vec<usize> = Vec::new();
    for (line_no, line) in rows {
        semicolon_check(line, line_no)?;
        let cs = cells(line);
        if cs.len() < ncol {
            let missing: Vec<&str> = hcells.iter().skip(cs.len()).map(|(_, n)| *n).collect();
            return Err(syntax(
                line_no,
                line.chars().count() + 1,
                format!(
                    "missing cells: {} cells, the header has {ncol} (missing: {})",
                    cs.len(),
                    missing.join(", ")
                ),
            ));
        }
        if cs.len() > ncol {
            let col = cs.get(ncol).map_or(1, |(c, _)| *c);
            return Err(syntax(
                line_no,
                col,
                format!(
                    "extra cells: {} cells, the header has {ncol} (decimal commas? use decimal points)",
                    cs.len()
                ),
            ));
        }
        let row = alpha.len();
        for (k, (col, t)) in cs.iter().enumerate() {
            let name = hcells.get(k).map_or("?", |(_, n)| *n);
            if t.is_empty() {
                return Err(syntax(
                    line_no,
                    *col,
                    format!("empty cell in column `{name}`"),
                ));
            }
            let x: f64 = t.parse().map_err(|_| {
                syntax(
                    line_no,
                    *col,
                    format!("`{}` is not a number (column `{name}`)", shorten(t)),
                )
            })?;
            check_number(x, name, Some(row)).map_err(|e| match e {
                Error::InvalidValue {
                    field,
                    row,
                    value,
                    reason,
                } => Error::InvalidValue {
                    field,
                    row,
                    value,
                    reason: format!("{reason} (CSV line {line_no}, column {col})"),
                },
                other => other,
            })?;
            if k == 0 {
                alpha.push(x);
            } else if let Some(v) = values.get_mut(k - 1) {
                v.push(x);
            }
        }
        line_of.push(line_no);
    }
    Ok((alpha, values, line_of))
}

/// The parsed table and its metadata as form 1.
fn form1_of(
    meta: &CsvMeta,
    names: &[&'static str],
    alpha: Vec<f64>,
    values: Vec<Vec<f64>>,
) -> (Common, Form1) {
    let mut coeffs = CoefMap::new();
    for (n, v) in names.iter().zip(values) {
        coeffs.insert(*n, Coef::Table(v));
    }
    let d = ModelOptions::default();
    let common = Common {
        name: meta.name.clone(),
        source: meta.source.clone(),
        prefix: String::new(),
        aileron_sign: meta.aileron_sign,
        alpha_range_deg: meta.alpha_range_deg.clone(),
        interpolation: meta.interpolation,
        extrapolation: meta.extrapolation,
        options: ModelOptions {
            qr_term: meta.qr_term.unwrap_or(d.qr_term),
            kinematics: meta.kinematics.unwrap_or(d.kinematics),
            gravity: meta.gravity.unwrap_or(d.gravity),
            theta0_deg: meta.theta0_deg.unwrap_or(d.theta0_deg),
        },
        file_notes: meta.notes.clone(),
        provenance: meta.provenance.clone(),
    };
    let form = Form1 {
        prefix: String::new(),
        coef_prefix: String::new(),
        s: meta.s_ft2,
        b: meta.b_ft,
        cbar: meta.cbar_ft,
        weight: meta.weight_lb,
        g: meta.g_fps2,
        ix: meta.ix_slugft2,
        iy: meta.iy_slugft2,
        iz: meta.iz_slugft2,
        ixz: meta.ixz_slugft2,
        v: meta.v_fps,
        qbar: meta.qbar_psf,
        angle_unit: meta.angle_unit,
        alpha_deg: Some(alpha),
        coeffs,
    };
    (common, form)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_report_start_columns_and_strip_quotes() {
        let c = cells("alpha_deg, \"CZ\" ,Cm");
        assert_eq!(c, vec![(1, "alpha_deg"), (12, "CZ"), (18, "Cm")]);
        assert_eq!(cells(""), vec![(1, "")]);
    }

    #[test]
    fn semicolons_are_found_with_their_column() {
        match semicolon_check("a,b;c", 7) {
            Err(Error::Syntax { line, column, .. }) => assert_eq!((line, column), (7, 4)),
            other => panic!("{other:?}"),
        }
        assert!(semicolon_check("a,b", 1).is_ok());
    }

    #[test]
    fn meta_from_json_reads_every_field() {
        let m = CsvMeta::from_json(
            r#"{"name": "n", "S_ft2": 1, "V_fps": 2, "Ix_slugft2": 3, "angle_unit": "deg",
                "interpolation": "pchip", "extrapolation": "error", "gravity": "none",
                "kinematics": "small_angle", "qr_term": true, "theta0_deg": 2,
                "alpha_range_deg": [-5, 5]}"#,
        )
        .unwrap();
        assert_eq!(m.s_ft2, Some(1.0));
        assert_eq!(m.v_fps, Some(2.0));
        assert_eq!(m.ix_slugft2, Some(3.0));
        assert_eq!(m.angle_unit, Some(AngleUnit::Deg));
        assert_eq!(m.interpolation, Interpolation::Pchip);
        assert_eq!(m.extrapolation, Extrapolation::Error);
        assert_eq!(m.gravity, Some(Gravity::None));
        assert_eq!(m.kinematics, Some(Kinematics::SmallAngle));
        assert_eq!(m.qr_term, Some(true));
        assert_eq!(m.alpha_range_deg, Some(vec![-5.0, 5.0]));
        // serde gives the same struct.
        let s: CsvMeta = serde_json::from_str(
            r#"{"name": "n", "S_ft2": 1, "V_fps": 2, "Ix_slugft2": 3, "angle_unit": "deg",
                "interpolation": "pchip", "extrapolation": "error", "gravity": "none",
                "kinematics": "small_angle", "qr_term": true, "theta0_deg": 2,
                "alpha_range_deg": [-5, 5]}"#,
        )
        .unwrap();
        assert_eq!(s, m);
        assert_eq!(
            CsvMeta::from_json("{}").unwrap_err(),
            Error::MissingField {
                field: "name".into()
            }
        );
    }
}
