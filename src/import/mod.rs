//! A model file of any supported format -> [`AeroModel`] -> reduced aircraft,
//! with one options object shared by the CLI, the wasm binding and the page
//! (the names are the aircraft file's and the CLI's, with `-` as `_`).
//!
//! Adding a format is one variant of [`ModelFormat`], one line in
//! [`detect`] and one match arm in [`read_model`].

pub use crate::aeromodel::{
    reduce, AeroModel, AeroState, BodyCoeffs, Condition, Elevator, MassGeometry, ModelInfo,
    ReduceOptions, Reduced, Steps, MAX_GRID,
};
use crate::daveml::aero::{DaveAero, DaveOptions};
use crate::jsbsim::aero::{Condition as JsbsimCondition, JsbsimAero};
use crate::{Error, Result};
use serde::Deserialize;
use std::collections::BTreeMap;

/// The model-file formats the importers read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ModelFormat {
    #[serde(rename = "DAVE-ML")]
    DaveMl,
    #[serde(rename = "JSBSim")]
    JsBSim,
}

/// The format of a model file, from its name (`.dml`; `.xml` by its root
/// element), or None when it is not a model file.
pub fn detect(file_name: &str, text: &str) -> Option<ModelFormat> {
    let lower = file_name.to_ascii_lowercase();
    if lower.ends_with(".dml") {
        return Some(ModelFormat::DaveMl);
    }
    if lower.ends_with(".xml") {
        let head: String = text.chars().take(8192).collect();
        if head.contains("<DAVEfunc") {
            return Some(ModelFormat::DaveMl);
        }
        return Some(ModelFormat::JsBSim);
    }
    None
}

/// The elevator of the linearisation: degrees or "trim".
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum De0 {
    Deg(f64),
    Word(String),
}

/// Everything the user gives an import. Every field is optional; what the
/// model file lacks must be given (the error names the field and the CLI option).
///
/// The mass and geometry are one [`MassGeometry`], flattened: the keys stay
/// flat (`S_ft2`, `weight_lb`, ...). serde documents `flatten` with
/// `deny_unknown_fields` as unsupported; with a struct (not a map) flattened
/// it refuses unknown keys, and the tests below pin that.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImportOptions {
    pub v_fps: Option<f64>,
    pub h_ft: Option<f64>,
    pub qbar_psf: Option<f64>,
    pub mach: Option<f64>,
    /// Geometry, weight and inertia (the aircraft file's names).
    #[serde(flatten)]
    pub mass: MassGeometry,
    /// Mass instead of weight (weight = mass * g).
    pub mass_slug: Option<f64>,
    /// Elevator of the linearisation (deg) or "trim" (default).
    pub de0_deg: Option<De0>,
    pub theta0_deg: Option<f64>,
    pub alpha_grid_deg: Option<Vec<f64>>,
    pub name: Option<String>,
    /// role -> model variable (`-id` negates); roles: see `daveml::aero`.
    #[serde(default)]
    pub map: BTreeMap<String, String>,
    /// model input -> value.
    #[serde(default)]
    pub set: BTreeMap<String, f64>,
}

/// The keys of [`ImportOptions`] besides those of [`MassGeometry`].
const IMPORT_OWN_FIELDS: &[&str] = &[
    "v_fps",
    "h_ft",
    "qbar_psf",
    "mach",
    "mass_slug",
    "de0_deg",
    "theta0_deg",
    "alpha_grid_deg",
    "name",
    "map",
    "set",
];

/// Every key of [`ImportOptions`] (for key checks in the binding).
pub fn import_option_fields() -> Vec<&'static str> {
    let mut f = IMPORT_OWN_FIELDS.to_vec();
    f.extend_from_slice(crate::api::fields::<MassGeometry>());
    f
}

impl ImportOptions {
    /// Read from JSON text with precise errors.
    pub fn from_json(text: &str) -> Result<ImportOptions> {
        serde_json::from_str(text).map_err(|e| Error::Syntax {
            format: "JSON",
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })
    }

    /// The reduction's options.
    pub fn reduce_options(&self) -> Result<ReduceOptions> {
        let mut mass = self.mass;
        if let Some(m) = self.mass_slug {
            if mass.weight_lb.is_some() {
                return Err(Error::option(
                    "mass_slug",
                    "give mass_slug or weight_lb, not both",
                ));
            }
            mass.weight_lb = Some(m * mass.g_fps2.unwrap_or(crate::aircraft::G_DEFAULT));
        }
        let elevator = match &self.de0_deg {
            None => Elevator::Trim,
            Some(De0::Word(w)) if w == "trim" => Elevator::Trim,
            Some(De0::Word(w)) => {
                return Err(Error::option(
                    "de0_deg",
                    format!("`{w}`: a number (deg) or \"trim\""),
                ))
            }
            Some(De0::Deg(d)) if d.is_finite() => Elevator::Deg(*d),
            Some(De0::Deg(d)) => {
                return Err(Error::option("de0_deg", format!("{d} is not finite")))
            }
        };
        // Without v_fps, Mach and altitude give it: V = M a(h).
        let v = match (self.v_fps, self.mach, self.h_ft) {
            (Some(v), _, _) => v,
            (None, Some(m), Some(h)) => m * crate::atmosphere::standard(h)?.sound_fps,
            _ => {
                return Err(Error::MissingField {
                    field: "v_fps (true airspeed of the flight condition; CLI --v-fps, or --mach with --h-ft)".into(),
                })
            }
        };
        Ok(ReduceOptions {
            condition: Condition {
                v_fps: v,
                h_ft: self.h_ft,
                qbar_psf: self.qbar_psf,
                mach: self.mach,
            },
            mass,
            elevator,
            alpha_grid_deg: self.alpha_grid_deg.clone(),
            theta0_deg: self.theta0_deg,
            name: self.name.clone(),
            ..ReduceOptions::default()
        })
    }

    /// The JSBSim reader's condition: altitude `h_ft` (default 0) with
    /// `qbar_psf` and `v_fps`, or Mach (default V / a(h)); `set` holds input
    /// properties, `map` names the control positions (elevator|de,
    /// aileron|da, rudder|dr -> property), `weight_lb` replaces the loaded weight.
    fn jsbsim(&self, file_name: &str) -> Result<JsbsimCondition> {
        let h = self.h_ft.unwrap_or(0.0);
        let mut c = JsbsimCondition {
            altitude_ft: h,
            weight_lbs: self.mass.weight_lb,
            file_name: file_name.to_string(),
            inputs: self.set.iter().map(|(k, v)| (k.clone(), *v)).collect(),
            ..JsbsimCondition::default()
        };
        match (self.v_fps, self.qbar_psf, self.mach) {
            (Some(v), Some(q), _) => {
                c.v_fps = Some(v);
                c.qbar_psf = Some(q);
            }
            (_, _, Some(m)) => c.mach = Some(m),
            (Some(v), None, None) => {
                c.mach = Some(v / crate::atmosphere::at(h, &crate::atmosphere::JSBSIM)?.sound_fps)
            }
            (None, _, None) => {
                return Err(Error::MissingField {
                    field: "mach (a JSBSim aircraft needs mach with h_ft, or v_fps; CLI --mach)"
                        .into(),
                })
            }
        }
        for (k, v) in &self.map {
            let slot = match k.as_str() {
                "elevator" | "de" => &mut c.elevator,
                "aileron" | "da" => &mut c.aileron,
                "rudder" | "dr" => &mut c.rudder,
                _ => {
                    return Err(Error::option(
                        "map",
                        format!("`{k}`: a JSBSim control is elevator, aileron or rudder"),
                    ))
                }
            };
            *slot = Some(v.clone());
        }
        Ok(c)
    }

    fn dave(&self, file_name: &str) -> DaveOptions {
        DaveOptions {
            map: self
                .map
                .iter()
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect(),
            set: self.set.iter().map(|(k, v)| (k.clone(), *v)).collect(),
            file_name: file_name.to_string(),
        }
    }
}

/// The importer of each format: one match arm per format.
pub fn read_model(
    format: ModelFormat,
    text: &str,
    file_name: &str,
    opts: &ImportOptions,
) -> Result<Box<dyn AeroModel>> {
    match format {
        ModelFormat::DaveMl => Ok(Box::new(DaveAero::from_text(text, &opts.dave(file_name))?)),
        ModelFormat::JsBSim => {
            let file = crate::jsbsim::parse(text, file_name)?;
            Ok(Box::new(JsbsimAero::new(file, &opts.jsbsim(file_name)?)?))
        }
    }
}

/// Read a model file and reduce it (None when `file_name` is not a model file).
pub fn import_model(file_name: &str, text: &str, opts: &ImportOptions) -> Result<Option<Reduced>> {
    let Some(format) = detect(file_name, text) else {
        return Ok(None);
    };
    let model = read_model(format, text, file_name, opts)?;
    reduce(model.as_ref(), &opts.reduce_options()?).map(Some)
}

/// What a model file gives and lacks, for the page's import form (camelCase
/// field names, like the binding's aircraft summary; `known` keeps the
/// aircraft file's names).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Inspection {
    pub format: ModelFormat,
    pub name: String,
    pub source: String,
    /// Geometry and mass the file gives.
    pub known: MassGeometry,
    /// Model inputs without a value (DAVE-ML), to be given in `set`.
    pub unset_inputs: Vec<crate::daveml::aero::UnsetInput>,
    pub alpha_breakpoints_deg: Vec<f64>,
    pub notes: Vec<String>,
    pub warnings: Vec<String>,
}

/// Read a model file without reducing it.
pub fn inspect_model(file_name: &str, text: &str) -> Result<Inspection> {
    let Some(format) = detect(file_name, text) else {
        return Err(Error::option(
            "file",
            format!("`{file_name}` is not a model file (.dml, .xml)"),
        ));
    };
    let mut opts = ImportOptions::default();
    let mut unset_inputs = Vec::new();
    if format == ModelFormat::DaveMl {
        let m = crate::daveml::DaveModel::parse(text)?;
        unset_inputs = crate::daveml::aero::unset_inputs(&m, &opts.dave(file_name));
        for u in &unset_inputs {
            // a placeholder so that the model can be mapped; never used for numbers
            opts.set.insert(u.id.clone(), 0.0);
        }
    }
    if format == ModelFormat::JsBSim {
        // a placeholder condition for the reader (its notes say it); the
        // import itself uses the user's
        opts.mach = Some(0.5);
        opts.h_ft = Some(10_000.0);
    }
    let model = read_model(format, text, file_name, &opts)?;
    let info = model.info();
    Ok(Inspection {
        format,
        name: info.name,
        source: info.source,
        known: info.known,
        unset_inputs,
        alpha_breakpoints_deg: model
            .alpha_breakpoints_rad()
            .iter()
            .map(|a| a / crate::model::DEG)
            .collect(),
        notes: info.notes,
        warnings: info.warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keys_stay_flat_and_unknown_ones_are_refused() {
        let o = ImportOptions::from_json(
            r#"{"v_fps": 500, "S_ft2": 300, "weight_lb": 2e4, "Ixz_slugft2": 9, "mass_slug": null, "set": {"x": 1}}"#,
        )
        .unwrap();
        assert_eq!(o.v_fps, Some(500.0));
        assert_eq!(o.mass.s_ft2, Some(300.0));
        assert_eq!(o.mass.weight_lb, Some(2e4));
        assert_eq!(o.mass.ixz_slugft2, Some(9.0));
        assert_eq!(o.set.get("x"), Some(&1.0));
        for bad in [
            r#"{"v_fsp": 1}"#,
            r#"{"mass": {"S_ft2": 1}}"#,
            r#"{"S_ft2": 1, "s_ft2": 2}"#,
        ] {
            let e = ImportOptions::from_json(bad).unwrap_err();
            assert!(e.to_string().contains("unknown field"), "{bad}: {e}");
        }
        // every listed key is one the struct takes (a null is "absent" for each)
        for k in import_option_fields() {
            let v = match k {
                "map" | "set" => "{}",
                _ => "null",
            };
            let text = format!("{{\"{k}\": {v}}}");
            assert!(ImportOptions::from_json(&text).is_ok(), "{k}");
        }
        assert_eq!(import_option_fields().len(), 20);
    }
}
