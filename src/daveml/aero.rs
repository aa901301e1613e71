//! A DAVE-ML model as an [`AeroModel`]: the model's inputs and outputs mapped
//! to the aerodynamic state and the six body-axis coefficients.
//!
//! Inputs are found by the standard AIAA S-119 variable names
//! (`angleOfAttack`, `bodyAngularRate_Roll`, `elevatorDeflection`, ...; the
//! pre-2.0 names `rollBodyRate`, ... too), converted from their `units`, and
//! the control signs read from the `sign` attribute (a "left roll" aileron is
//! negated to the paper's right-roll sign). Every mapping can be overridden
//! (`role=varID`, `role=-varID` to negate). Other inputs without an
//! `initialValue` must be given a value (e.g. the F-16's `xcg`).

use super::DaveModel;
use crate::aeromodel::{AeroModel, AeroState, BodyCoeffs, MassGeometry, ModelInfo};
use crate::model::DEG;
use crate::{Error, Result};

/// The state components a model input can be mapped to.
pub const INPUT_ROLES: [&str; 12] = [
    "alpha", "beta", "p", "q", "r", "alphadot", "de", "da", "dr", "v", "mach", "h",
];
/// The outputs (body-axis coefficients).
pub const OUTPUT_ROLES: [&str; 6] = ["cx", "cy", "cz", "cl", "cm", "cn"];

/// Standard names per role (compared case-insensitively; a trailing unit
/// suffix such as `_d`, `_deg`, `_r`, `_rad` is allowed).
fn standard_names(role: &str) -> &'static [&'static str] {
    match role {
        "alpha" => &["angleOfAttack"],
        "beta" => &["angleOfSideslip"],
        "p" => &["bodyAngularRate_Roll", "rollBodyRate"],
        "q" => &["bodyAngularRate_Pitch", "pitchBodyRate"],
        "r" => &["bodyAngularRate_Yaw", "yawBodyRate"],
        "alphadot" => &["angleOfAttackRate"],
        "de" => &["elevatorDeflection"],
        "da" => &["aileronDeflection"],
        "dr" => &["rudderDeflection"],
        "v" => &["trueAirspeed"],
        "mach" => &["mach", "machNumber"],
        "h" => &["altitudeMSL", "pressureAltitude", "geometricAltitude"],
        "cx" => &["aeroBodyForceCoefficient_X", "aeroXBodyForceCoefficient"],
        "cy" => &["aeroBodyForceCoefficient_Y", "aeroYBodyForceCoefficient"],
        "cz" => &["aeroBodyForceCoefficient_Z", "aeroZBodyForceCoefficient"],
        "cl" => &[
            "aeroBodyMomentCoefficient_Roll",
            "aeroRollBodyMomentCoefficient",
        ],
        "cm" => &[
            "aeroBodyMomentCoefficient_Pitch",
            "aeroPitchBodyMomentCoefficient",
        ],
        "cn" => &[
            "aeroBodyMomentCoefficient_Yaw",
            "aeroYawBodyMomentCoefficient",
        ],
        _ => &[],
    }
}

fn name_matches(name: &str, std: &str) -> bool {
    let n = name.trim();
    if n.eq_ignore_ascii_case(std) {
        return true;
    }
    ["_d", "_deg", "_r", "_rad", "_fps", "_f_s"]
        .iter()
        .any(|suf| {
            n.len() == std.len() + suf.len()
                && n[..std.len()].eq_ignore_ascii_case(std)
                && n[std.len()..].eq_ignore_ascii_case(suf)
        })
}

/// Multiplier from the core unit of `role` to the file's `units`.
fn unit_factor(role: &str, units: &str) -> Option<f64> {
    let u = units.trim();
    let angle = || match u {
        "deg" | "d" | "degree" | "degrees" => Some(1.0 / DEG),
        "rad" | "r" | "radian" | "radians" => Some(1.0),
        _ => None,
    };
    let rate = || match u {
        "rad_s" | "rs-1" | "rad/s" | "r_s" => Some(1.0),
        "deg_s" | "ds-1" | "deg/s" | "d_s" => Some(1.0 / DEG),
        _ => None,
    };
    match role {
        "alpha" | "beta" | "de" | "da" | "dr" => angle(),
        "p" | "q" | "r" | "alphadot" => rate(),
        "v" => match u {
            "f_s" | "fs-1" | "ft_s" | "ft/s" | "fps" => Some(1.0),
            "m_s" | "ms-1" | "m/s" => Some(0.3048),
            "kt" | "kts" | "knot" | "knots" => Some(3600.0 / 6_076.115_49),
            _ => None,
        },
        "h" => match u {
            "f" | "ft" | "feet" => Some(1.0),
            "m" => Some(0.3048),
            _ => None,
        },
        _ => match u {
            "nd" | "ND" | "" | "-" => Some(1.0),
            _ => None,
        },
    }
}

/// The sign of a control relative to jumpcalc's, from the `sign` attribute.
fn control_sign(role: &str, sign: Option<&str>) -> Option<f64> {
    let s = sign?.trim().to_ascii_lowercase();
    let s = s.trim_start_matches('+');
    let pos: &[&str] = match role {
        "de" => &["trailing edge down", "ted", "nose down"],
        "da" => &["right roll", "right wing down", "rwd", "roll right"],
        "dr" => &["trailing edge left", "tel", "nose left", "left yaw"],
        _ => return Some(1.0),
    };
    let neg: &[&str] = match role {
        "de" => &["trailing edge up", "teu", "nose up"],
        "da" => &["left roll", "left wing down", "lwd", "roll left"],
        _ => &["trailing edge right", "ter", "nose right", "right yaw"],
    };
    if pos.contains(&s) {
        Some(1.0)
    } else if neg.contains(&s) {
        Some(-1.0)
    } else {
        None
    }
}

/// User choices for one DAVE-ML file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DaveOptions {
    /// `(role, varID)` overrides; a varID written `-id` is negated.
    pub map: Vec<(String, String)>,
    /// Values of model inputs (by varID or name) that are not mapped.
    pub set: Vec<(String, f64)>,
    /// File name, for the source text.
    pub file_name: String,
}

#[derive(Debug, Clone)]
struct Input {
    role: usize,
    var: usize,
    /// file value = core value * factor
    factor: f64,
}

/// A DAVE-ML model mapped for the reduction.
#[derive(Debug, Clone)]
pub struct DaveAero {
    pub model: DaveModel,
    inputs: Vec<Input>,
    fixed: Vec<(usize, f64)>,
    outputs: [Option<usize>; 6],
    alpha_bp_rad: Vec<f64>,
    info: ModelInfo,
}

fn xml_err(message: String) -> Error {
    Error::Xml {
        file_kind: super::xml::KIND,
        element: String::new(),
        line: 0,
        message,
    }
}

impl DaveAero {
    /// Parse, self-check and map a DAVE-ML text.
    pub fn from_text(text: &str, opts: &DaveOptions) -> Result<DaveAero> {
        DaveAero::new(DaveModel::parse(text)?, opts)
    }

    pub fn new(model: DaveModel, opts: &DaveOptions) -> Result<DaveAero> {
        let (mut notes, warnings) = self_check(&model);
        check_roles(opts)?;
        let inputs = map_inputs(&model, opts, &mut notes)?;
        let outputs = map_outputs(&model, opts, &mut notes)?;
        let fixed = fixed_inputs(&model, opts, &inputs, &mut notes)?;
        let alpha_bp_rad = alpha_breakpoints(&model, &inputs);
        let known = probe_geometry(&model, &inputs, &fixed, outputs, &mut notes);
        notes.push(
            "moments as the model gives them (about its moment reference, moved by the model's own cg input if it has one)"
                .into(),
        );
        let info = model_info(&model, opts, known, notes, warnings);
        Ok(DaveAero {
            model,
            inputs,
            fixed,
            outputs,
            alpha_bp_rad,
            info,
        })
    }

    fn values(&self, s: &AeroState) -> Result<Vec<f64>> {
        let core = [
            s.alpha_rad,
            s.beta_rad,
            s.p_radps,
            s.q_radps,
            s.r_radps,
            s.alphadot_radps,
            s.de_rad,
            s.da_rad,
            s.dr_rad,
            s.v_fps,
            s.mach,
            s.altitude_ft,
        ];
        let mut set = self.fixed.clone();
        for x in &self.inputs {
            set.push((x.var, core.get(x.role).copied().unwrap_or(0.0) * x.factor));
        }
        self.model.evaluate(&set)
    }
}

/// The model's own check cases run: their summary as a note, a failure as a
/// warning naming the shots. Returns (notes, warnings).
fn self_check(model: &DaveModel) -> (Vec<String>, Vec<String>) {
    let mut notes: Vec<String> = model.notes.clone();
    let mut warnings = Vec::new();
    let rep = model.run_checks();
    notes.push(format!("DAVE-ML self-check: {}", rep.summary()));
    if !rep.all_passed() {
        warnings.push(format!(
            "the model does not reproduce its own check cases: {}",
            rep.problems().join("; ")
        ));
    } else {
        notes.extend(rep.problems());
    }
    (notes, warnings)
}

/// Every role of the user's map is one the importer knows.
fn check_roles(opts: &DaveOptions) -> Result<()> {
    for (role, _) in &opts.map {
        if !INPUT_ROLES.contains(&role.as_str()) && !OUTPUT_ROLES.contains(&role.as_str()) {
            return Err(Error::option(
                "map",
                format!(
                    "unknown role `{role}` (use {} or {})",
                    INPUT_ROLES.join(", "),
                    OUTPUT_ROLES.join(", ")
                ),
            ));
        }
    }
    Ok(())
}

/// The variable of a role: the user's mapping (`role=VARID`, `-VARID` negated)
/// or the one variable with the role's standard AIAA name. (variable, sign,
/// given by the user).
fn find_role(
    model: &DaveModel,
    opts: &DaveOptions,
    role: &str,
) -> Result<Option<(usize, f64, bool)>> {
    if let Some((_, id)) = opts.map.iter().rev().find(|(r, _)| r == role) {
        let (neg, id) = match id.trim().strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, id.trim()),
        };
        let i = model.find(id).ok_or_else(|| {
            Error::option(
                "map",
                format!("{role}={id}: the model has no variable `{id}`"),
            )
        })?;
        return Ok(Some((i, if neg { -1.0 } else { 1.0 }, true)));
    }
    let stds = standard_names(role);
    let hits: Vec<usize> = (0..model.vars.len())
        .filter(|&i| stds.iter().any(|s| name_matches(&model.vars[i].name, s)))
        .collect();
    match hits.as_slice() {
        [] => Ok(None),
        [i] => Ok(Some((*i, 1.0, false))),
        many => Err(Error::option(
            "map",
            format!(
                "{} variables have the standard name of `{role}` ({}): choose one with {role}=VARID",
                many.len(),
                many.iter().map(|&i| model.vars[i].id.clone()).collect::<Vec<_>>().join(", ")
            ),
        )),
    }
}

/// The model's inputs for the core's state and controls (their unit factors
/// and signs), with a note of the mapping and of the roles it has no input for.
fn map_inputs(
    model: &DaveModel,
    opts: &DaveOptions,
    notes: &mut Vec<String>,
) -> Result<Vec<Input>> {
    let mut inputs = Vec::new();
    let mut absent = Vec::new();
    let mut mapped_text = Vec::new();
    for (k, role) in INPUT_ROLES.iter().enumerate() {
        let Some((var, user_sign, by_user)) = find_role(model, opts, role)? else {
            absent.push(*role);
            continue;
        };
        let v = &model.vars[var];
        if !model.is_free(var) {
            return Err(xml_err(format!(
                "`{}` ({}) is mapped to {role} but the model computes it (line {}): map an input",
                v.id, v.name, v.line
            )));
        }
        let f = unit_factor(role, &v.units).ok_or_else(|| {
            xml_err(format!(
                "input `{}` ({}, line {}) for {role} has units `{}` the importer does not know",
                v.id, v.name, v.line, v.units
            ))
        })?;
        let sign = if by_user {
            user_sign
        } else if !matches!(*role, "de" | "da" | "dr") {
            1.0
        } else {
            match control_sign(role, v.sign.as_deref()) {
                Some(s) => s,
                None => {
                    notes.push(format!(
                        "{role}: the sign of `{}` ({}) is not stated in a form the importer reads; taken as jumpcalc's (override with {role}=-{})",
                        v.id,
                        v.sign.as_deref().unwrap_or("no sign attribute"),
                        v.id
                    ));
                    1.0
                }
            }
        };
        mapped_text.push(format!(
            "{role} = {}`{}` [{}]{}",
            if sign < 0.0 { "-" } else { "" },
            v.id,
            v.units,
            if by_user { " (given)" } else { "" }
        ));
        inputs.push(Input {
            role: k,
            var,
            factor: f * sign,
        });
    }
    notes.push(format!("DAVE-ML inputs: {}", mapped_text.join(", ")));
    if !absent.is_empty() {
        notes.push(format!(
            "the model has no input for {}: they do not enter its coefficients",
            absent.join(", ")
        ));
    }
    Ok(inputs)
}

/// The model's body-axis coefficient outputs (absent ones: zero, noted).
fn map_outputs(
    model: &DaveModel,
    opts: &DaveOptions,
    notes: &mut Vec<String>,
) -> Result<[Option<usize>; 6]> {
    let mut outputs = [None; 6];
    let mut missing_out = Vec::new();
    for (k, role) in OUTPUT_ROLES.iter().enumerate() {
        match find_role(model, opts, role)? {
            Some((var, s, _)) => {
                if s < 0.0 {
                    return Err(Error::option(
                        "map",
                        format!("{role}: outputs cannot be negated"),
                    ));
                }
                let v = &model.vars[var];
                if unit_factor(role, &v.units).is_none() {
                    return Err(xml_err(format!(
                        "output `{}` ({}) has units `{}`, not nondimensional",
                        v.id, v.name, v.units
                    )));
                }
                outputs[k] = Some(var);
            }
            None => missing_out.push(*role),
        }
    }
    if missing_out.len() == 6 {
        return Err(xml_err(
            "the model has none of the body-axis coefficients (aeroBodyForceCoefficient_X/_Y/_Z, aeroBodyMomentCoefficient_Roll/_Pitch/_Yaw): map them with cx=VARID, ..."
                .into(),
        ));
    }
    if !missing_out.is_empty() {
        notes.push(format!(
            "the model has no output for {}: taken as zero",
            missing_out.join(", ")
        ));
    }
    Ok(outputs)
}

/// The model's other free inputs: the user's values (`--set`); every free
/// input without one must have an initial value.
fn fixed_inputs(
    model: &DaveModel,
    opts: &DaveOptions,
    inputs: &[Input],
    notes: &mut Vec<String>,
) -> Result<Vec<(usize, f64)>> {
    let mut fixed = Vec::new();
    for (key, val) in &opts.set {
        let i = model.find(key).ok_or_else(|| {
            Error::option("set", format!("{key}: the model has no variable `{key}`"))
        })?;
        if !model.is_free(i) {
            return Err(Error::option(
                "set",
                format!("{key}: the model computes it"),
            ));
        }
        if inputs.iter().any(|x| x.var == i) {
            return Err(Error::option(
                "set",
                format!(
                    "{key} is the model's {}: it is set by the flight condition",
                    INPUT_ROLES[inputs.iter().find(|x| x.var == i).map_or(0, |x| x.role)]
                ),
            ));
        }
        fixed.push((i, *val));
        notes.push(format!("model input `{key}` = {val} (given)"));
    }
    for (i, v) in model.vars.iter().enumerate() {
        if model.is_free(i)
            && v.initial.is_none()
            && !inputs.iter().any(|x| x.var == i)
            && !fixed.iter().any(|(k, _)| *k == i)
        {
            return Err(Error::option(
                "set",
                format!(
                    "the model's input `{}` ({}, units {}) has no value: give one (CLI --set {}=VALUE)",
                    v.id, v.name, v.units, v.id
                ),
            ));
        }
    }
    Ok(fixed)
}

/// The alpha input's breakpoints in radians, sorted (none without an alpha input).
fn alpha_breakpoints(model: &DaveModel, inputs: &[Input]) -> Vec<f64> {
    match inputs.iter().find(|x| x.role == 0) {
        Some(a) => {
            let mut bp: Vec<f64> = model
                .breakpoints_of(a.var)
                .iter()
                .map(|x| x / a.factor)
                .collect();
            bp.sort_by(f64::total_cmp);
            bp
        }
        None => Vec::new(),
    }
}

/// Reference chord, span and area where the model has them (evaluated once
/// at 500 ft/s), converted to feet, with a note of each.
fn probe_geometry(
    model: &DaveModel,
    inputs: &[Input],
    fixed: &[(usize, f64)],
    outputs: [Option<usize>; 6],
    notes: &mut Vec<String>,
) -> MassGeometry {
    let mut known = MassGeometry::default();
    let probe = DaveAero {
        model: model.clone(),
        inputs: inputs.to_vec(),
        fixed: fixed.to_vec(),
        outputs,
        alpha_bp_rad: Vec::new(),
        info: ModelInfo::default(),
    };
    let geo = [
        ("referenceWingChord", 0usize),
        ("referenceWingSpan", 1),
        ("referenceWingArea", 2),
    ];
    if let Ok(vals) = probe.values(&AeroState {
        v_fps: 500.0,
        ..AeroState::default()
    }) {
        for (std, slot) in geo {
            if let Some(i) = model.vars.iter().position(|v| name_matches(&v.name, std)) {
                let v = &model.vars[i];
                let x = vals.get(i).copied().unwrap_or(f64::NAN);
                let f = match (slot, v.units.trim()) {
                    (0 | 1, "f" | "ft" | "feet") | (2, "f2" | "ft2" | "ft_2" | "f_2" | "ft^2") => {
                        1.0
                    }
                    (0 | 1, "m") => 1.0 / 0.3048,
                    (2, "m2" | "m_2" | "m^2") => 1.0 / (0.3048 * 0.3048),
                    _ => {
                        notes.push(format!(
                            "`{}` ({}) has units `{}`: not used",
                            v.id, v.name, v.units
                        ));
                        continue;
                    }
                };
                if x.is_finite() && x > 0.0 {
                    let y = Some(x * f);
                    match slot {
                        0 => known.cbar_ft = y,
                        1 => known.b_ft = y,
                        _ => known.s_ft2 = y,
                    }
                    notes.push(format!(
                        "{} = {} ft{} from the file (`{}`)",
                        ["cbar", "b", "S"][slot],
                        x * f,
                        if slot == 2 { "^2" } else { "" },
                        v.id
                    ));
                }
            }
        }
    }
    known
}

/// The reduced aircraft's name, source, known geometry, notes and warnings.
fn model_info(
    model: &DaveModel,
    opts: &DaveOptions,
    known: MassGeometry,
    notes: Vec<String>,
    warnings: Vec<String>,
) -> ModelInfo {
    let title = if model.title.is_empty() {
        "DAVE-ML model".to_string()
    } else {
        model.title.clone()
    };
    ModelInfo {
        name: format!("{title} (DAVE-ML import)"),
        source: format!(
            "DAVE-ML file {}{}, reduced by jumpcalc import",
            if opts.file_name.is_empty() {
                "(unnamed)".to_string()
            } else {
                format!("`{}`", opts.file_name)
            },
            if model.title.is_empty() {
                String::new()
            } else {
                format!(" ({})", model.title)
            }
        ),
        known,
        notes,
        warnings,
    }
}

impl AeroModel for DaveAero {
    fn coeffs(&self, s: &AeroState) -> Result<BodyCoeffs> {
        let vals = self.values(s)?;
        let get = |k: usize| {
            self.outputs[k]
                .and_then(|i| vals.get(i).copied())
                .unwrap_or(0.0)
        };
        Ok(BodyCoeffs {
            cx: get(0),
            cy: get(1),
            cz: get(2),
            cl: get(3),
            cm: get(4),
            cn: get(5),
        })
    }

    fn alpha_breakpoints_rad(&self) -> Vec<f64> {
        self.alpha_bp_rad.clone()
    }

    fn info(&self) -> ModelInfo {
        self.info.clone()
    }
}

/// A model input the user must give a value (no `initialValue`, not one of
/// the mapped roles).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnsetInput {
    pub id: String,
    pub name: String,
    pub units: String,
}

/// The inputs of `model` that [`DaveAero::new`] with `opts` would ask values for.
pub fn unset_inputs(model: &DaveModel, opts: &DaveOptions) -> Vec<UnsetInput> {
    let mapped_by_user: Vec<&str> = opts
        .map
        .iter()
        .map(|(_, v)| v.trim().trim_start_matches('-'))
        .collect();
    let mut out = Vec::new();
    for (i, v) in model.vars.iter().enumerate() {
        if !model.is_free(i) || v.initial.is_some() {
            continue;
        }
        let is_role = INPUT_ROLES
            .iter()
            .any(|r| standard_names(r).iter().any(|s| name_matches(&v.name, s)));
        let given = opts.set.iter().any(|(k, _)| model.find(k) == Some(i));
        if !is_role && !given && !mapped_by_user.iter().any(|m| model.find(m) == Some(i)) {
            out.push(UnsetInput {
                id: v.id.clone(),
                name: v.name.clone(),
                units: v.units.clone(),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signs_and_units() {
        assert_eq!(control_sign("da", Some("left roll")), Some(-1.0));
        assert_eq!(control_sign("da", Some("+RWD")), Some(1.0));
        assert_eq!(control_sign("de", Some("trailing edge down")), Some(1.0));
        assert_eq!(control_sign("dr", Some("TEL")), Some(1.0));
        assert_eq!(control_sign("dr", Some("sideways")), None);
        assert!((unit_factor("alpha", "deg").unwrap() - 57.29577951308232).abs() < 1e-12);
        assert_eq!(unit_factor("p", "rad_s"), Some(1.0));
        assert_eq!(unit_factor("v", "furlong"), None);
        assert!(name_matches("angleOfAttack_d", "angleOfAttack"));
        assert!(!name_matches("angleOfAttackRate", "angleOfAttack"));
    }
}
