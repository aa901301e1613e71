//! The page's whole state as a saved workspace (JSON) and as a permalink
//! (URL query string). Contract, defaults, units and the query keys:
//! `docs/workspace.md`.
//!
//! Both forms are validated like aircraft files: any text gives either a
//! valid [`Workspace`] or an [`Error`] naming the field (JSON path, or query
//! key and path) and the value. Every number is finite and within its bound,
//! every string bounded in length; unknown JSON fields, duplicate JSON keys,
//! unknown and repeated query keys are errors (a file or link from a newer
//! version says what this one did not understand).
//!
//! The aircraft of a permalink is either a preset name or an opaque packed
//! string (`acz`: the page deflates the file text and base64url-encodes it in
//! JavaScript); Rust only checks its alphabet and length and never inflates it.

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;
use serde_json::{Map, Value};

use crate::aircraft::{from_str_seed, ExactNumbers};
use crate::branch::{SweepOptions, Swept};
use crate::envelope::{
    ControlPair, EnvelopeOptions, Range, MAX_GRID_CELLS, MAX_GRID_CELLS_NO_COUNTS, MAX_GRID_LINE,
};
use crate::model::{Controls, Gravity, ModelOptions};
use crate::pss::PssOptions;
use crate::sim::Schedule;
use crate::{Error, Result};

/// Value of the `format` field of a workspace file.
pub const FORMAT: &str = "jumpcalc-workspace";
/// The workspace format version this build reads and writes.
pub const VERSION: u64 = 1;
/// Largest workspace JSON text, bytes (an inline aircraft of 5 MiB, escaped).
pub const MAX_JSON_BYTES: usize = 16 * 1024 * 1024;
/// Largest inline aircraft text, bytes (the page's file limit).
pub const MAX_INLINE_BYTES: usize = 5 * 1024 * 1024;
/// Longest aircraft file name, characters.
pub const MAX_FILE_NAME_CHARS: usize = 255;
/// Longest packed (deflated, base64url) aircraft, characters.
pub const MAX_PACKED_CHARS: usize = 64 * 1024;
/// Longest schedule text, bytes.
pub const MAX_SCHEDULE_BYTES: usize = 4096;
/// Longest query string, bytes (a full packed aircraft plus every other key).
pub const MAX_QUERY_BYTES: usize = 96 * 1024;
/// Longest number in a query value, characters.
pub const MAX_NUMBER_CHARS: usize = 64;
/// Largest |deflection| and |alpha|, degrees.
pub const MAX_ANGLE_DEG: f64 = 90.0;
/// Most steps of a sweep ((to - from) / step).
pub const MAX_SWEEP_STEPS: f64 = 2000.0;
/// Longest simulated time, s (20 000 samples at the page's 0.05 s).
pub const MAX_T_END_S: f64 = 1000.0;
/// File name of an inline or packed aircraft when none is given.
pub const DEFAULT_FILE_NAME: &str = "aircraft.json";
/// The page's default schedule: aileron 25 deg from t = 1 s.
pub const DEFAULT_SCHEDULE: &str = "1:da=25";

/// Where the aircraft comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AircraftRef {
    /// A built-in aircraft (`crate::presets`).
    Preset { name: String },
    /// The text of an aircraft file (not parsed here: the page loads it and
    /// reports its own errors).
    Inline { text: String, file_name: String },
    /// A CSV coefficient table and its metadata object (the fields of
    /// `aircraft::CsvMeta`: geometry, mass, inertia, flight condition), as the
    /// page's import form builds them. The metadata is validated here; the
    /// table is loaded (and its errors reported) by the page.
    Csv {
        text: String,
        meta: Value,
        file_name: String,
    },
    /// The file text deflated (raw) and base64url-encoded by the page, as a
    /// permalink carries it; opaque to Rust.
    Packed { data: String, file_name: String },
}

/// Gravity setting of an analysis: the aircraft file's default or an override.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum GravitySetting {
    #[default]
    File,
    Varying,
    Constant,
    None,
}

impl GravitySetting {
    /// The gravity to use given the aircraft file's default.
    pub fn resolve(self, file: Gravity) -> Gravity {
        match self {
            GravitySetting::File => file,
            GravitySetting::Varying => Gravity::Varying,
            GravitySetting::Constant => Gravity::Constant,
            GravitySetting::None => Gravity::None,
        }
    }
}

/// Which view of the page is open.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Panel {
    Aircraft,
    #[default]
    Branch,
    History,
    Envelope,
    Derivatives,
    Cases,
    Sensitivity,
    Compare,
}

/// Branch-diagram settings (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepSettings {
    pub swept: Swept,
    /// Fixed controls (the swept one's value is ignored).
    pub de_deg: f64,
    pub da_deg: f64,
    pub dr_deg: f64,
    pub from_deg: f64,
    pub to_deg: f64,
    pub step_deg: f64,
    pub qr_term: bool,
    pub gravity: GravitySetting,
    /// PSS search range of alpha.
    pub alpha_min_deg: f64,
    pub alpha_max_deg: f64,
}

/// Time-history settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimSettings {
    /// Elevator of the starting trim, degrees.
    pub de_deg: f64,
    /// Control schedule in the CLI syntax (`docs/simulate.md`).
    pub schedule: String,
    pub t_end_s: f64,
    pub qr_term: bool,
    pub gravity: GravitySetting,
}

/// Critical-control map settings (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnvelopeSettings {
    pub pair: ControlPair,
    /// Range of c1 (aileron for da_de / da_dr, elevator for de_dr).
    pub c1: Range,
    /// Range of c2.
    pub c2: Range,
    /// The third control (rudder for da_de, elevator for da_dr, aileron for de_dr).
    pub fixed_deg: f64,
    /// Compute the complete PSS set in every cell.
    pub grid_counts: bool,
    pub qr_term: bool,
    pub gravity: GravitySetting,
}

/// What configuration B of a comparison is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CompareKind {
    /// The active aircraft with one parameter scaled.
    #[default]
    Scaled,
    /// A built-in aircraft.
    Preset,
}

/// Comparison settings (configuration B; A is the active aircraft).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareSettings {
    pub kind: CompareKind,
    /// A name of `envelope::parameter_names()` (scaled).
    pub parameter: String,
    /// Its scale factor (scaled), finite, |factor| <= 1000.
    pub factor: f64,
    /// A built-in aircraft (preset).
    pub preset: String,
}

impl Default for CompareSettings {
    fn default() -> Self {
        CompareSettings {
            kind: CompareKind::Scaled,
            parameter: "yaw.beta".into(),
            factor: 1.2,
            preset: crate::presets::DEFAULT_PRESET.into(),
        }
    }
}

impl CompareSettings {
    pub fn validate(&self) -> Result<()> {
        if !crate::envelope::parameter_names().contains(&self.parameter.as_str()) {
            return Err(Error::invalid(
                "compare.parameter",
                None,
                format!(
                    "`{}` is not one of: {}",
                    shorten(&self.parameter),
                    crate::envelope::parameter_names().join(", ")
                ),
            ));
        }
        if !(self.factor.is_finite() && self.factor.abs() <= 1000.0) {
            return Err(Error::invalid(
                "compare.factor",
                Some(self.factor),
                "must be finite, within +-1000".to_string(),
            ));
        }
        if crate::presets::preset(&self.preset).is_none() {
            return Err(Error::invalid(
                "compare.preset",
                None,
                format!(
                    "unknown preset `{}` (known: {})",
                    shorten(&self.preset),
                    crate::presets::preset_names().join(", ")
                ),
            ));
        }
        Ok(())
    }
}

/// What is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub struct ViewSettings {
    pub panel: Panel,
    /// Page shown without its chrome (for embedding).
    pub embed: bool,
}

/// The whole state of the page.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Workspace {
    pub aircraft: AircraftRef,
    pub sweep: SweepSettings,
    pub sim: SimSettings,
    pub envelope: EnvelopeSettings,
    pub compare: CompareSettings,
    pub view: ViewSettings,
}

impl Default for AircraftRef {
    fn default() -> Self {
        AircraftRef::Preset {
            name: crate::presets::DEFAULT_PRESET.to_string(),
        }
    }
}

impl Default for SweepSettings {
    fn default() -> Self {
        SweepSettings {
            swept: Swept::Aileron,
            de_deg: 4.0,
            da_deg: 0.0,
            dr_deg: 0.0,
            from_deg: 0.0,
            to_deg: 30.0,
            step_deg: 0.5,
            qr_term: false,
            gravity: GravitySetting::File,
            alpha_min_deg: -30.0,
            alpha_max_deg: 60.0,
        }
    }
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            de_deg: 4.0,
            schedule: DEFAULT_SCHEDULE.to_string(),
            t_end_s: 20.0,
            qr_term: false,
            gravity: GravitySetting::File,
        }
    }
}

impl Default for EnvelopeSettings {
    fn default() -> Self {
        EnvelopeSettings {
            pair: ControlPair::DaDe,
            c1: Range::new(0.0, 30.0, 1.0),
            c2: Range::new(-12.0, 6.0, 1.0),
            fixed_deg: 0.0,
            grid_counts: true,
            qr_term: false,
            gravity: GravitySetting::File,
        }
    }
}

// ---------------------------------------------------------------- names

/// Enums spelled the same way in JSON and in the query.
trait Named: Sized + Copy + PartialEq + 'static {
    const ALL: &'static [(&'static str, Self)];
    fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, v)| *v == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
    fn from_name(s: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == s).map(|(_, v)| *v)
    }
    fn names() -> String {
        Self::ALL
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl Named for Swept {
    const ALL: &'static [(&'static str, Self)] = &[
        ("aileron", Swept::Aileron),
        ("elevator", Swept::Elevator),
        ("rudder", Swept::Rudder),
    ];
}

impl Named for ControlPair {
    const ALL: &'static [(&'static str, Self)] = &[
        ("da_de", ControlPair::DaDe),
        ("da_dr", ControlPair::DaDr),
        ("de_dr", ControlPair::DeDr),
    ];
}

impl Named for GravitySetting {
    const ALL: &'static [(&'static str, Self)] = &[
        ("file", GravitySetting::File),
        ("varying", GravitySetting::Varying),
        ("constant", GravitySetting::Constant),
        ("none", GravitySetting::None),
    ];
}

impl Named for CompareKind {
    const ALL: &'static [(&'static str, Self)] = &[
        ("scaled", CompareKind::Scaled),
        ("preset", CompareKind::Preset),
    ];
}

impl Named for Panel {
    const ALL: &'static [(&'static str, Self)] = &[
        ("aircraft", Panel::Aircraft),
        ("branch", Panel::Branch),
        ("history", Panel::History),
        ("envelope", Panel::Envelope),
        ("derivatives", Panel::Derivatives),
        ("cases", Panel::Cases),
        ("sensitivity", Panel::Sensitivity),
        ("compare", Panel::Compare),
    ];
}

/// First 40 characters of user text, for messages (never echo a megabyte).
fn shorten(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().nth(40).is_some() {
        out.push_str("...");
    }
    out
}

// ---------------------------------------------------------------- validation

fn angle(field: &str, v: f64) -> Result<()> {
    if v.is_finite() && v.abs() <= MAX_ANGLE_DEG {
        Ok(())
    } else {
        Err(Error::invalid(
            field,
            Some(v),
            format!("must be finite and within +-{MAX_ANGLE_DEG} deg"),
        ))
    }
}

/// from < to within +-90 deg and step > 0; returns (to - from) / step.
fn range(prefix: &str, from: f64, to: f64, step: f64) -> Result<f64> {
    angle(&format!("{prefix}from_deg"), from)?;
    angle(&format!("{prefix}to_deg"), to)?;
    if to <= from {
        return Err(Error::invalid(
            format!("{prefix}to_deg"),
            Some(to),
            format!("must be greater than from_deg ({from})"),
        ));
    }
    if !(step.is_finite() && step > 0.0) {
        return Err(Error::invalid(
            format!("{prefix}step_deg"),
            Some(step),
            "must be positive and finite",
        ));
    }
    Ok((to - from) / step)
}

fn file_name(field: &str, name: &str) -> Result<()> {
    let n = name.chars().count();
    if n == 0 || n > MAX_FILE_NAME_CHARS {
        return Err(Error::invalid(
            field,
            None,
            format!("must have 1 to {MAX_FILE_NAME_CHARS} characters, has {n}"),
        ));
    }
    if name.chars().any(char::is_control) {
        return Err(Error::invalid(
            field,
            None,
            format!("`{}` contains a control character", shorten(name)),
        ));
    }
    Ok(())
}

fn is_base64url(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'-' || b == b'_'
}

impl AircraftRef {
    pub fn validate(&self) -> Result<()> {
        match self {
            AircraftRef::Preset { name } => {
                if crate::presets::preset(name).is_none() {
                    return Err(Error::invalid(
                        "aircraft.name",
                        None,
                        format!(
                            "unknown preset `{}` (known: {})",
                            shorten(name),
                            crate::presets::preset_names().join(", ")
                        ),
                    ));
                }
                Ok(())
            }
            AircraftRef::Csv {
                text,
                meta,
                file_name: f,
            } => {
                if text.is_empty() || text.len() > MAX_INLINE_BYTES {
                    return Err(Error::invalid(
                        "aircraft.text",
                        None,
                        format!(
                            "must have 1 to {MAX_INLINE_BYTES} bytes, has {}",
                            text.len()
                        ),
                    ));
                }
                if !meta.is_object() {
                    return Err(Error::invalid(
                        "aircraft.meta",
                        None,
                        "must be an object with the CSV metadata fields".to_string(),
                    ));
                }
                crate::aircraft::CsvMeta::from_value(meta)?;
                file_name("aircraft.file_name", f)
            }
            AircraftRef::Inline { text, file_name: f } => {
                if text.is_empty() || text.len() > MAX_INLINE_BYTES {
                    return Err(Error::invalid(
                        "aircraft.text",
                        None,
                        format!(
                            "must have 1 to {MAX_INLINE_BYTES} bytes, has {}",
                            text.len()
                        ),
                    ));
                }
                file_name("aircraft.file_name", f)
            }
            AircraftRef::Packed { data, file_name: f } => {
                let n = data.len();
                if n == 0 || n > MAX_PACKED_CHARS {
                    return Err(Error::invalid(
                        "aircraft.data",
                        None,
                        format!("must have 1 to {MAX_PACKED_CHARS} characters, has {n}"),
                    ));
                }
                if let Some(i) = data.bytes().position(|b| !is_base64url(b)) {
                    return Err(Error::invalid(
                        "aircraft.data",
                        None,
                        format!(
                            "not base64url (A-Z a-z 0-9 - _, no padding) at character {}",
                            i + 1
                        ),
                    ));
                }
                // One leftover character never encodes a byte.
                if n % 4 == 1 {
                    return Err(Error::invalid(
                        "aircraft.data",
                        None,
                        format!("{n} characters is not a base64url length"),
                    ));
                }
                file_name("aircraft.file_name", f)
            }
        }
    }
}

impl SweepSettings {
    pub fn validate(&self) -> Result<()> {
        angle("sweep.de_deg", self.de_deg)?;
        angle("sweep.da_deg", self.da_deg)?;
        angle("sweep.dr_deg", self.dr_deg)?;
        let n = range("sweep.", self.from_deg, self.to_deg, self.step_deg)?;
        if n > MAX_SWEEP_STEPS {
            return Err(Error::invalid(
                "sweep.step_deg",
                Some(self.step_deg),
                format!(
                    "gives {n:.0} steps over {}..{} deg; the limit is {MAX_SWEEP_STEPS}",
                    self.from_deg, self.to_deg
                ),
            ));
        }
        angle("sweep.alpha_min_deg", self.alpha_min_deg)?;
        angle("sweep.alpha_max_deg", self.alpha_max_deg)?;
        if self.alpha_max_deg <= self.alpha_min_deg {
            return Err(Error::invalid(
                "sweep.alpha_max_deg",
                Some(self.alpha_max_deg),
                format!(
                    "must be greater than alpha_min_deg ({})",
                    self.alpha_min_deg
                ),
            ));
        }
        Ok(())
    }

    /// The fixed controls.
    pub fn controls(&self) -> Controls {
        Controls::from_deg(self.de_deg, self.da_deg, self.dr_deg)
    }

    /// Model options: the aircraft file's defaults with this qr term and gravity.
    pub fn model_options(&self, file: ModelOptions) -> ModelOptions {
        ModelOptions {
            qr_term: self.qr_term,
            gravity: self.gravity.resolve(file.gravity),
            ..file
        }
    }

    /// Sweep options (default PSS options except the alpha range).
    pub fn sweep_options(&self) -> SweepOptions {
        SweepOptions {
            swept: self.swept,
            from_deg: self.from_deg,
            to_deg: self.to_deg,
            step_deg: self.step_deg,
            pss: PssOptions {
                alpha_range_deg: (self.alpha_min_deg, self.alpha_max_deg),
                ..Default::default()
            },
            ..Default::default()
        }
    }
}

impl SimSettings {
    pub fn validate(&self) -> Result<()> {
        angle("sim.de_deg", self.de_deg)?;
        self.parsed_schedule()?;
        let t = self.t_end_s;
        if !(t.is_finite() && t > 0.0 && t <= MAX_T_END_S) {
            return Err(Error::invalid(
                "sim.t_end_s",
                Some(t),
                format!("must be positive and at most {MAX_T_END_S} s"),
            ));
        }
        Ok(())
    }

    /// The schedule, parsed (errors name `sim.schedule` and its text).
    pub fn parsed_schedule(&self) -> Result<Schedule> {
        if self.schedule.len() > MAX_SCHEDULE_BYTES {
            return Err(Error::invalid(
                "sim.schedule",
                None,
                format!(
                    "has {} bytes; the limit is {MAX_SCHEDULE_BYTES}",
                    self.schedule.len()
                ),
            ));
        }
        Schedule::parse(&self.schedule).map_err(|e| {
            Error::invalid(
                "sim.schedule",
                None,
                format!("`{}`: {e}", shorten(&self.schedule)),
            )
        })
    }

    /// Model options: the aircraft file's defaults with this qr term and gravity.
    pub fn model_options(&self, file: ModelOptions) -> ModelOptions {
        ModelOptions {
            qr_term: self.qr_term,
            gravity: self.gravity.resolve(file.gravity),
            ..file
        }
    }
}

impl EnvelopeSettings {
    pub fn validate(&self) -> Result<()> {
        let mut lens = [0usize; 2];
        for (k, (prefix, r)) in [("envelope.c1.", self.c1), ("envelope.c2.", self.c2)]
            .into_iter()
            .enumerate()
        {
            let n = range(prefix, r.from_deg, r.to_deg, r.step_deg)?;
            // Range::values' own limit, checked here with the field name.
            if n.floor() + 1.0 > MAX_GRID_LINE as f64 {
                return Err(Error::invalid(
                    format!("{prefix}step_deg"),
                    Some(r.step_deg),
                    format!(
                        "gives more than {MAX_GRID_LINE} values over {}..{} deg",
                        r.from_deg, r.to_deg
                    ),
                ));
            }
            lens[k] = r.values(prefix)?.len();
        }
        let cells = lens[0] * lens[1];
        let limit = if self.grid_counts {
            MAX_GRID_CELLS
        } else {
            MAX_GRID_CELLS_NO_COUNTS
        };
        if cells > limit {
            return Err(Error::invalid(
                "envelope.c2",
                None,
                format!(
                    "{} x {} = {cells} grid cells; the limit is {limit}{}",
                    lens[0],
                    lens[1],
                    if self.grid_counts {
                        " with grid_counts"
                    } else {
                        ""
                    }
                ),
            ));
        }
        angle("envelope.fixed_deg", self.fixed_deg)
    }

    /// Controls with the third one at `fixed_deg` (c1 and c2 zero).
    pub fn controls(&self) -> Controls {
        let f = self.fixed_deg;
        match self.pair {
            ControlPair::DaDe => Controls::from_deg(0.0, 0.0, f),
            ControlPair::DaDr => Controls::from_deg(f, 0.0, 0.0),
            ControlPair::DeDr => Controls::from_deg(0.0, f, 0.0),
        }
    }

    /// Envelope options with the given PSS options.
    pub fn options(&self, pss: PssOptions) -> EnvelopeOptions {
        EnvelopeOptions {
            grid_counts: self.grid_counts,
            ..EnvelopeOptions::new(self.pair, self.c1, self.c2, pss)
        }
    }

    /// Model options: the aircraft file's defaults with this qr term and gravity.
    pub fn model_options(&self, file: ModelOptions) -> ModelOptions {
        ModelOptions {
            qr_term: self.qr_term,
            gravity: self.gravity.resolve(file.gravity),
            ..file
        }
    }
}

impl Workspace {
    /// Check every field (the parsers call this; fields are public, so a
    /// hand-built workspace can be checked too). Errors name the JSON path.
    pub fn validate(&self) -> Result<()> {
        self.aircraft.validate()?;
        self.sweep.validate()?;
        self.sim.validate()?;
        self.envelope.validate()?;
        self.compare.validate()
    }
}

// ---------------------------------------------------------------- JSON

impl Serialize for Workspace {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Workspace", 8)?;
        st.serialize_field("format", FORMAT)?;
        st.serialize_field("version", &VERSION)?;
        st.serialize_field("aircraft", &self.aircraft)?;
        st.serialize_field("sweep", &self.sweep)?;
        st.serialize_field("sim", &self.sim)?;
        st.serialize_field("envelope", &self.envelope)?;
        st.serialize_field("compare", &self.compare)?;
        st.serialize_field("view", &self.view)?;
        st.end()
    }
}

/// A serde_json value that refuses duplicate object keys (`{"de_deg": 4,
/// "de_deg": 5}` must not silently mean 5), with every number exactly as
/// written (see [`ExactNumbers`]).
#[derive(Clone, Copy)]
struct Strict<'n, 'a>(&'n ExactNumbers<'a>);

impl<'de> de::DeserializeSeed<'de> for Strict<'_, '_> {
    type Value = Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> std::result::Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Strict<'_, '_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> std::result::Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> std::result::Result<Value, E> {
        self.0.int();
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> std::result::Result<Value, E> {
        self.0.int();
        Ok(Value::from(v))
    }
    fn visit_f64<E>(self, v: f64) -> std::result::Result<Value, E> {
        Ok(Value::from(self.0.float(v)))
    }
    fn visit_str<E>(self, v: &str) -> std::result::Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> std::result::Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> std::result::Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Value, A::Error> {
        let mut v = Vec::new();
        while let Some(x) = seq.next_element_seed(self)? {
            v.push(x);
        }
        Ok(Value::Array(v))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> std::result::Result<Value, A::Error> {
        let mut m = Map::new();
        while let Some(k) = map.next_key::<String>()? {
            if m.contains_key(&k) {
                return Err(de::Error::custom(format!(
                    "duplicate field `{}`",
                    shorten(&k)
                )));
            }
            let x = map.next_value_seed(self)?;
            m.insert(k, x);
        }
        Ok(Value::Object(m))
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string {:?}", shorten(s)),
        Value::Array(_) => "an array".into(),
        Value::Object(_) => "an object".into(),
    }
}

fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

/// An object whose keys have been checked against a list.
struct Obj<'a> {
    path: &'a str,
    map: &'a Map<String, Value>,
}

impl<'a> Obj<'a> {
    fn new(v: &'a Value, path: &'a str, allowed: &[&str]) -> Result<Obj<'a>> {
        let Value::Object(map) = v else {
            return Err(Error::invalid(
                if path.is_empty() { "(top level)" } else { path },
                None,
                format!("expected an object, found {}", describe(v)),
            ));
        };
        if let Some(k) = map.keys().find(|k| !allowed.contains(&k.as_str())) {
            return Err(Error::UnknownField {
                field: join(path, &shorten(k)),
                expected: allowed.join(", "),
            });
        }
        Ok(Obj { path, map })
    }

    fn get(&self, k: &str) -> Option<&'a Value> {
        self.map.get(k)
    }

    fn wrong(&self, k: &str, want: &str, v: &Value) -> Error {
        Error::invalid(
            join(self.path, k),
            None,
            format!("expected {want}, found {}", describe(v)),
        )
    }

    fn num(&self, k: &str, default: f64) -> Result<f64> {
        match self.get(k) {
            None => Ok(default),
            Some(v) => v.as_f64().ok_or_else(|| self.wrong(k, "a number", v)),
        }
    }

    fn boolean(&self, k: &str, default: bool) -> Result<bool> {
        match self.get(k) {
            None => Ok(default),
            Some(v) => v.as_bool().ok_or_else(|| self.wrong(k, "true or false", v)),
        }
    }

    fn string(&self, k: &str) -> Result<Option<&'a str>> {
        match self.get(k) {
            None => Ok(None),
            Some(v) => v
                .as_str()
                .map(Some)
                .ok_or_else(|| self.wrong(k, "a string", v)),
        }
    }

    fn req_string(&self, k: &str) -> Result<&'a str> {
        self.string(k)?.ok_or_else(|| Error::MissingField {
            field: join(self.path, k),
        })
    }

    fn named<T: Named>(&self, k: &str, default: T) -> Result<T> {
        match self.string(k)? {
            None => Ok(default),
            Some(s) => T::from_name(s).ok_or_else(|| {
                Error::invalid(
                    join(self.path, k),
                    None,
                    format!("`{}` is not one of: {}", shorten(s), T::names()),
                )
            }),
        }
    }

    fn section(&self, k: &str) -> Option<&'a Value> {
        self.get(k)
    }
}

const TOP_KEYS: &[&str] = &[
    "format", "version", "aircraft", "sweep", "sim", "envelope", "compare", "view",
];
const SWEEP_KEYS: &[&str] = &[
    "swept",
    "de_deg",
    "da_deg",
    "dr_deg",
    "from_deg",
    "to_deg",
    "step_deg",
    "qr_term",
    "gravity",
    "alpha_min_deg",
    "alpha_max_deg",
];
const SIM_KEYS: &[&str] = &["de_deg", "schedule", "t_end_s", "qr_term", "gravity"];
const ENVELOPE_KEYS: &[&str] = &[
    "pair",
    "c1",
    "c2",
    "fixed_deg",
    "grid_counts",
    "qr_term",
    "gravity",
];
const RANGE_KEYS: &[&str] = &["from_deg", "to_deg", "step_deg"];
const VIEW_KEYS: &[&str] = &["panel", "embed"];
const COMPARE_KEYS: &[&str] = &["kind", "parameter", "factor", "preset"];

fn aircraft_from(v: &Value) -> Result<AircraftRef> {
    let kind = Obj::new(
        v,
        "aircraft",
        &["kind", "name", "text", "data", "meta", "file_name"],
    )?
    .req_string("kind")?;
    let fname = |o: &Obj| -> Result<String> {
        Ok(o.string("file_name")?
            .unwrap_or(DEFAULT_FILE_NAME)
            .to_string())
    };
    match kind {
        "preset" => {
            let o = Obj::new(v, "aircraft", &["kind", "name"])?;
            Ok(AircraftRef::Preset {
                name: o.req_string("name")?.to_string(),
            })
        }
        "inline" => {
            let o = Obj::new(v, "aircraft", &["kind", "text", "file_name"])?;
            Ok(AircraftRef::Inline {
                text: o.req_string("text")?.to_string(),
                file_name: fname(&o)?,
            })
        }
        "csv" => {
            let o = Obj::new(v, "aircraft", &["kind", "text", "meta", "file_name"])?;
            let Some(meta) = v.get("meta") else {
                return Err(Error::MissingField {
                    field: "aircraft.meta".into(),
                });
            };
            Ok(AircraftRef::Csv {
                text: o.req_string("text")?.to_string(),
                meta: meta.clone(),
                file_name: fname(&o)?,
            })
        }
        "packed" => {
            let o = Obj::new(v, "aircraft", &["kind", "data", "file_name"])?;
            Ok(AircraftRef::Packed {
                data: o.req_string("data")?.to_string(),
                file_name: fname(&o)?,
            })
        }
        other => Err(Error::invalid(
            "aircraft.kind",
            None,
            format!(
                "`{}` is not one of: preset, inline, csv, packed",
                shorten(other)
            ),
        )),
    }
}

fn range_from(v: Option<&Value>, path: &str, d: Range) -> Result<Range> {
    let Some(v) = v else { return Ok(d) };
    let o = Obj::new(v, path, RANGE_KEYS)?;
    Ok(Range::new(
        o.num("from_deg", d.from_deg)?,
        o.num("to_deg", d.to_deg)?,
        o.num("step_deg", d.step_deg)?,
    ))
}

/// The workspace of a JSON tree; `format` and `version` are required when
/// `header` is set (files) and checked when present otherwise (page objects).
fn from_tree(v: &Value, header: bool) -> Result<Workspace> {
    // The header first: a newer file's new fields deserve "newer", not "unknown".
    let Value::Object(map) = v else {
        return Err(Error::invalid(
            "(top level)",
            None,
            format!("expected an object, found {}", describe(v)),
        ));
    };
    let header_of = |k: &str| map.get(k);
    match header_of("format") {
        None if header => {
            return Err(Error::MissingField {
                field: "format".into(),
            })
        }
        None => {}
        Some(Value::String(s)) if s == FORMAT => {}
        Some(other) => {
            return Err(Error::invalid(
                "format",
                None,
                format!("expected \"{FORMAT}\", found {}", describe(other)),
            ))
        }
    }
    match header_of("version") {
        None if header => {
            return Err(Error::MissingField {
                field: "version".into(),
            })
        }
        None => {}
        Some(x) if x.as_u64() == Some(VERSION) => {}
        Some(x) => {
            let newer = x.as_u64().is_some_and(|n| n > VERSION);
            return Err(Error::invalid(
                "version",
                x.as_f64(),
                if newer {
                    format!("this build reads version {VERSION}; the file is newer")
                } else {
                    format!("expected the integer {VERSION}, found {}", describe(x))
                },
            ));
        }
    }
    let top = Obj::new(v, "", TOP_KEYS)?;
    let d = Workspace::default();
    let aircraft = match top.section("aircraft") {
        None => d.aircraft,
        Some(a) => aircraft_from(a)?,
    };
    let sweep = match top.section("sweep") {
        None => d.sweep,
        Some(s) => {
            let o = Obj::new(s, "sweep", SWEEP_KEYS)?;
            let d = d.sweep;
            SweepSettings {
                swept: o.named("swept", d.swept)?,
                de_deg: o.num("de_deg", d.de_deg)?,
                da_deg: o.num("da_deg", d.da_deg)?,
                dr_deg: o.num("dr_deg", d.dr_deg)?,
                from_deg: o.num("from_deg", d.from_deg)?,
                to_deg: o.num("to_deg", d.to_deg)?,
                step_deg: o.num("step_deg", d.step_deg)?,
                qr_term: o.boolean("qr_term", d.qr_term)?,
                gravity: o.named("gravity", d.gravity)?,
                alpha_min_deg: o.num("alpha_min_deg", d.alpha_min_deg)?,
                alpha_max_deg: o.num("alpha_max_deg", d.alpha_max_deg)?,
            }
        }
    };
    let sim = match top.section("sim") {
        None => d.sim,
        Some(s) => {
            let o = Obj::new(s, "sim", SIM_KEYS)?;
            let d = d.sim;
            SimSettings {
                de_deg: o.num("de_deg", d.de_deg)?,
                schedule: match o.string("schedule")? {
                    Some(t) => t.to_string(),
                    None => d.schedule,
                },
                t_end_s: o.num("t_end_s", d.t_end_s)?,
                qr_term: o.boolean("qr_term", d.qr_term)?,
                gravity: o.named("gravity", d.gravity)?,
            }
        }
    };
    let envelope = match top.section("envelope") {
        None => d.envelope,
        Some(s) => {
            let o = Obj::new(s, "envelope", ENVELOPE_KEYS)?;
            let d = d.envelope;
            EnvelopeSettings {
                pair: o.named("pair", d.pair)?,
                c1: range_from(o.get("c1"), "envelope.c1", d.c1)?,
                c2: range_from(o.get("c2"), "envelope.c2", d.c2)?,
                fixed_deg: o.num("fixed_deg", d.fixed_deg)?,
                grid_counts: o.boolean("grid_counts", d.grid_counts)?,
                qr_term: o.boolean("qr_term", d.qr_term)?,
                gravity: o.named("gravity", d.gravity)?,
            }
        }
    };
    let compare = match top.section("compare") {
        None => d.compare.clone(),
        Some(s) => {
            let o = Obj::new(s, "compare", COMPARE_KEYS)?;
            let d = d.compare.clone();
            CompareSettings {
                kind: o.named("kind", d.kind)?,
                parameter: o
                    .string("parameter")?
                    .map(str::to_string)
                    .unwrap_or(d.parameter),
                factor: o.num("factor", d.factor)?,
                preset: o.string("preset")?.map(str::to_string).unwrap_or(d.preset),
            }
        }
    };
    let view = match top.section("view") {
        None => d.view,
        Some(s) => {
            let o = Obj::new(s, "view", VIEW_KEYS)?;
            ViewSettings {
                panel: o.named("panel", d.view.panel)?,
                embed: o.boolean("embed", d.view.embed)?,
            }
        }
    };
    let w = Workspace {
        aircraft,
        sweep,
        sim,
        envelope,
        compare,
        view,
    };
    w.validate()?;
    Ok(w)
}

impl Workspace {
    /// Load a workspace file (`{"format": "jumpcalc-workspace", "version": 1, ...}`;
    /// missing sections and fields take their defaults). A leading byte-order
    /// mark is ignored.
    pub fn from_json(text: &str) -> Result<Workspace> {
        if text.len() > MAX_JSON_BYTES {
            return Err(Error::LimitExceeded {
                what: "workspace JSON bytes",
                limit: MAX_JSON_BYTES,
                requested: text.len(),
            });
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.trim().is_empty() {
            return Err(Error::Syntax {
                format: "JSON",
                line: 0,
                column: 0,
                message: "the workspace file is empty".into(),
            });
        }
        let nums = ExactNumbers::new(text);
        let v = from_str_seed(text, Strict(&nums))
            .map_err(|e| crate::aircraft::json_syntax(text, &e))?;
        from_tree(&v, true)
    }

    /// A workspace from a plain object (the page's state, as the binding
    /// receives it): the JSON file's rules, but `format` and `version` may be
    /// left out.
    pub fn from_value(value: serde_json::Value) -> Result<Workspace> {
        from_tree(&value, false)
    }

    /// The workspace file text (pretty JSON, every field written).
    pub fn to_json(&self) -> String {
        // Cannot fail: only strings, numbers and booleans, string keys.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

// ---------------------------------------------------------------- query

/// Query keys, in the order `to_query` writes them (docs/workspace.md).
pub const QUERY_KEYS: &[&str] = &[
    "ac", "acz", "acn", "sw", "de", "da", "dr", "sr", "qr", "g", "al", "sde", "ss", "st", "sqr",
    "sg", "ep", "e1", "e2", "ef", "egc", "eqr", "eg", "ck", "cp", "cf", "cb", "v", "embed",
];

/// The query key of a JSON path (for messages).
fn query_key_of(path: &str) -> Option<&'static str> {
    const MAP: &[(&str, &str)] = &[
        ("aircraft.name", "ac"),
        ("aircraft.data", "acz"),
        ("aircraft.file_name", "acn"),
        ("sweep.swept", "sw"),
        ("sweep.de_deg", "de"),
        ("sweep.da_deg", "da"),
        ("sweep.dr_deg", "dr"),
        ("sweep.from_deg", "sr"),
        ("sweep.to_deg", "sr"),
        ("sweep.step_deg", "sr"),
        ("sweep.qr_term", "qr"),
        ("sweep.gravity", "g"),
        ("sweep.alpha_min_deg", "al"),
        ("sweep.alpha_max_deg", "al"),
        ("sim.de_deg", "sde"),
        ("sim.schedule", "ss"),
        ("sim.t_end_s", "st"),
        ("sim.qr_term", "sqr"),
        ("sim.gravity", "sg"),
        ("envelope.pair", "ep"),
        ("envelope.c1", "e1"),
        ("envelope.c2", "e2"),
        ("envelope.fixed_deg", "ef"),
        ("envelope.grid_counts", "egc"),
        ("envelope.qr_term", "eqr"),
        ("envelope.gravity", "eg"),
        ("compare.kind", "ck"),
        ("compare.parameter", "cp"),
        ("compare.factor", "cf"),
        ("compare.preset", "cb"),
    ];
    MAP.iter()
        .find(|(p, _)| path == *p || path.strip_prefix(p).is_some_and(|r| r.starts_with('.')))
        .map(|(_, k)| *k)
}

fn query_syntax(column: usize, message: String) -> Error {
    Error::Syntax {
        format: "query",
        // One line; the column is the byte offset + 1.
        line: 1,
        column,
        message,
    }
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Percent-decode one key or value (`+` is a space, as in HTML forms);
/// `at` is its 0-based byte offset in the query, for messages.
fn percent_decode(s: &str, at: usize) -> Result<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'%' => {
                let pair = b
                    .get(i + 1)
                    .copied()
                    .and_then(hex)
                    .zip(b.get(i + 2).copied().and_then(hex));
                let Some((h, l)) = pair else {
                    return Err(query_syntax(
                        at + i + 1,
                        format!(
                            "`%` must be followed by two hex digits, found `{}`",
                            s.get(i..(i + 3).min(b.len())).unwrap_or("%")
                        ),
                    ));
                };
                out.push(h * 16 + l);
                i += 3;
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    String::from_utf8(out).map_err(|_| {
        query_syntax(
            at + 1,
            format!("`{}` does not decode to UTF-8 text", shorten(s)),
        )
    })
}

/// Keep unreserved characters and the separators the page's values use;
/// everything else becomes %XX.
fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~:@,".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Shortest text that parses back to exactly `v` (no 300-digit decimals).
fn fmt_num(v: f64) -> String {
    let s = format!("{v}");
    if s.len() <= 24 {
        s
    } else {
        format!("{v:e}")
    }
}

fn fmt_bool(b: bool) -> &'static str {
    if b {
        "1"
    } else {
        "0"
    }
}

/// A query value, decoded, with its key for messages.
struct QVal<'a> {
    key: &'static str,
    text: &'a str,
}

impl QVal<'_> {
    fn bad(&self, reason: String) -> Error {
        Error::invalid(self.key, None, reason)
    }

    fn num_of(&self, s: &str) -> Result<f64> {
        if s.chars().count() > MAX_NUMBER_CHARS {
            return Err(self.bad(format!(
                "`{}` is longer than {MAX_NUMBER_CHARS} characters",
                shorten(s)
            )));
        }
        s.trim()
            .parse::<f64>()
            .map_err(|_| self.bad(format!("`{}` is not a number", shorten(s))))
    }

    fn num(&self) -> Result<f64> {
        self.num_of(self.text)
    }

    /// `n` numbers separated by `:`.
    fn nums<const N: usize>(&self, form: &str) -> Result<[f64; N]> {
        let parts: Vec<&str> = self.text.splitn(N + 1, ':').collect();
        if parts.len() != N {
            return Err(self.bad(format!("`{}` is not {form}", shorten(self.text))));
        }
        let mut out = [0.0; N];
        for (o, p) in out.iter_mut().zip(parts) {
            *o = self.num_of(p)?;
        }
        Ok(out)
    }

    fn boolean(&self) -> Result<bool> {
        match self.text {
            "1" | "true" => Ok(true),
            "0" | "false" => Ok(false),
            other => Err(self.bad(format!("`{}` is not 0 or 1", shorten(other)))),
        }
    }

    fn named<T: Named>(&self) -> Result<T> {
        T::from_name(self.text).ok_or_else(|| {
            self.bad(format!(
                "`{}` is not one of: {}",
                shorten(self.text),
                T::names()
            ))
        })
    }
}

impl Workspace {
    /// A workspace from a permalink's query string (with or without the
    /// leading `?`); absent keys take their defaults. Unknown or repeated keys
    /// are errors naming the key.
    pub fn from_query(query: &str) -> Result<Workspace> {
        if query.len() > MAX_QUERY_BYTES {
            return Err(Error::LimitExceeded {
                what: "query bytes",
                limit: MAX_QUERY_BYTES,
                requested: query.len(),
            });
        }
        let (q, base) = match query.strip_prefix('?') {
            Some(rest) => (rest, 1),
            None => (query, 0),
        };
        let mut vals: Vec<Option<String>> = vec![None; QUERY_KEYS.len()];
        let mut at = base;
        for part in q.split('&') {
            let start = at;
            at += part.len() + 1;
            if part.is_empty() {
                continue;
            }
            let Some((k, v)) = part.split_once('=') else {
                return Err(query_syntax(
                    start + 1,
                    format!("`{}`: expected KEY=VALUE", shorten(part)),
                ));
            };
            let key = percent_decode(k, start)?;
            let Some(i) = QUERY_KEYS.iter().position(|n| *n == key) else {
                return Err(Error::UnknownField {
                    field: shorten(&key),
                    expected: QUERY_KEYS.join(", "),
                });
            };
            let value = percent_decode(v, start + k.len() + 1)?;
            let slot = &mut vals[i];
            if slot.is_some() {
                return Err(Error::invalid(QUERY_KEYS[i], None, "given more than once"));
            }
            *slot = Some(value);
        }
        let get = |key: &'static str| -> Option<QVal> {
            let i = QUERY_KEYS.iter().position(|n| *n == key)?;
            vals[i].as_deref().map(|text| QVal { key, text })
        };

        let mut w = Workspace::default();
        match (get("ac"), get("acz"), get("acn")) {
            (Some(_), Some(_), _) => {
                return Err(Error::option(
                    "ac, acz",
                    "give a preset name (ac) or a packed aircraft (acz), not both",
                ))
            }
            (_, None, Some(_)) => {
                return Err(Error::option(
                    "acn",
                    "a file name needs a packed aircraft (acz)",
                ))
            }
            (Some(a), None, None) => {
                w.aircraft = AircraftRef::Preset {
                    name: a.text.to_string(),
                }
            }
            (None, Some(z), n) => {
                w.aircraft = AircraftRef::Packed {
                    data: z.text.to_string(),
                    file_name: n.map(|n| n.text).unwrap_or(DEFAULT_FILE_NAME).to_string(),
                }
            }
            (None, None, None) => {}
        }
        let s = &mut w.sweep;
        if let Some(v) = get("sw") {
            s.swept = v.named()?;
        }
        if let Some(v) = get("de") {
            s.de_deg = v.num()?;
        }
        if let Some(v) = get("da") {
            s.da_deg = v.num()?;
        }
        if let Some(v) = get("dr") {
            s.dr_deg = v.num()?;
        }
        if let Some(v) = get("sr") {
            [s.from_deg, s.to_deg, s.step_deg] = v.nums("FROM:TO:STEP")?;
        }
        if let Some(v) = get("qr") {
            s.qr_term = v.boolean()?;
        }
        if let Some(v) = get("g") {
            s.gravity = v.named()?;
        }
        if let Some(v) = get("al") {
            [s.alpha_min_deg, s.alpha_max_deg] = v.nums("MIN:MAX")?;
        }
        let s = &mut w.sim;
        if let Some(v) = get("sde") {
            s.de_deg = v.num()?;
        }
        if let Some(v) = get("ss") {
            s.schedule = v.text.to_string();
        }
        if let Some(v) = get("st") {
            s.t_end_s = v.num()?;
        }
        if let Some(v) = get("sqr") {
            s.qr_term = v.boolean()?;
        }
        if let Some(v) = get("sg") {
            s.gravity = v.named()?;
        }
        let e = &mut w.envelope;
        if let Some(v) = get("ep") {
            e.pair = v.named()?;
        }
        if let Some(v) = get("e1") {
            let [a, b, h] = v.nums("FROM:TO:STEP")?;
            e.c1 = Range::new(a, b, h);
        }
        if let Some(v) = get("e2") {
            let [a, b, h] = v.nums("FROM:TO:STEP")?;
            e.c2 = Range::new(a, b, h);
        }
        if let Some(v) = get("ef") {
            e.fixed_deg = v.num()?;
        }
        if let Some(v) = get("egc") {
            e.grid_counts = v.boolean()?;
        }
        if let Some(v) = get("eqr") {
            e.qr_term = v.boolean()?;
        }
        if let Some(v) = get("eg") {
            e.gravity = v.named()?;
        }
        let c = &mut w.compare;
        if let Some(v) = get("ck") {
            c.kind = v.named()?;
        }
        if let Some(v) = get("cp") {
            c.parameter = v.text.to_string();
        }
        if let Some(v) = get("cf") {
            c.factor = v.num()?;
        }
        if let Some(v) = get("cb") {
            c.preset = v.text.to_string();
        }
        if let Some(v) = get("v") {
            w.view.panel = v.named()?;
        }
        if let Some(v) = get("embed") {
            w.view.embed = v.boolean()?;
        }
        w.validate().map_err(|e| match e {
            // Name the query key as well as the field.
            Error::InvalidValue {
                field,
                row,
                value,
                reason,
            } => Error::InvalidValue {
                field: match query_key_of(&field) {
                    Some(k) => format!("{k} ({field})"),
                    None => field,
                },
                row,
                value,
                reason,
            },
            other => other,
        })?;
        Ok(w)
    }

    /// The permalink query (without `?`): only the settings that differ from
    /// the defaults, in a fixed key order, so equal states give equal links.
    /// An inline aircraft has to be packed by the page first
    /// ([`AircraftRef::Packed`]): that is an error here.
    pub fn to_query(&self) -> Result<String> {
        let mut kv: Vec<(&str, String)> = Vec::new();
        let d = Workspace::default();
        match &self.aircraft {
            AircraftRef::Preset { name } => {
                if self.aircraft != d.aircraft {
                    kv.push(("ac", name.clone()));
                }
            }
            AircraftRef::Packed { data, file_name } => {
                kv.push(("acz", data.clone()));
                if file_name != DEFAULT_FILE_NAME {
                    kv.push(("acn", file_name.clone()));
                }
            }
            AircraftRef::Inline { .. } | AircraftRef::Csv { .. } => {
                return Err(Error::option(
                    "aircraft",
                    "an inline aircraft goes into a permalink packed (deflate-raw, base64url: AircraftRef::Packed)",
                ))
            }
        }
        let (s, ds) = (&self.sweep, &d.sweep);
        if s.swept != ds.swept {
            kv.push(("sw", s.swept.name().into()));
        }
        for (k, v, dv) in [
            ("de", s.de_deg, ds.de_deg),
            ("da", s.da_deg, ds.da_deg),
            ("dr", s.dr_deg, ds.dr_deg),
        ] {
            if v != dv {
                kv.push((k, fmt_num(v)));
            }
        }
        if (s.from_deg, s.to_deg, s.step_deg) != (ds.from_deg, ds.to_deg, ds.step_deg) {
            kv.push((
                "sr",
                format!(
                    "{}:{}:{}",
                    fmt_num(s.from_deg),
                    fmt_num(s.to_deg),
                    fmt_num(s.step_deg)
                ),
            ));
        }
        if s.qr_term != ds.qr_term {
            kv.push(("qr", fmt_bool(s.qr_term).into()));
        }
        if s.gravity != ds.gravity {
            kv.push(("g", s.gravity.name().into()));
        }
        if (s.alpha_min_deg, s.alpha_max_deg) != (ds.alpha_min_deg, ds.alpha_max_deg) {
            kv.push((
                "al",
                format!("{}:{}", fmt_num(s.alpha_min_deg), fmt_num(s.alpha_max_deg)),
            ));
        }
        let (s, ds) = (&self.sim, &d.sim);
        if s.de_deg != ds.de_deg {
            kv.push(("sde", fmt_num(s.de_deg)));
        }
        if s.schedule != ds.schedule {
            kv.push(("ss", s.schedule.clone()));
        }
        if s.t_end_s != ds.t_end_s {
            kv.push(("st", fmt_num(s.t_end_s)));
        }
        if s.qr_term != ds.qr_term {
            kv.push(("sqr", fmt_bool(s.qr_term).into()));
        }
        if s.gravity != ds.gravity {
            kv.push(("sg", s.gravity.name().into()));
        }
        let (e, de) = (&self.envelope, &d.envelope);
        if e.pair != de.pair {
            kv.push(("ep", e.pair.name().into()));
        }
        for (k, r, dr) in [("e1", e.c1, de.c1), ("e2", e.c2, de.c2)] {
            if r != dr {
                kv.push((
                    k,
                    format!(
                        "{}:{}:{}",
                        fmt_num(r.from_deg),
                        fmt_num(r.to_deg),
                        fmt_num(r.step_deg)
                    ),
                ));
            }
        }
        if e.fixed_deg != de.fixed_deg {
            kv.push(("ef", fmt_num(e.fixed_deg)));
        }
        if e.grid_counts != de.grid_counts {
            kv.push(("egc", fmt_bool(e.grid_counts).into()));
        }
        if e.qr_term != de.qr_term {
            kv.push(("eqr", fmt_bool(e.qr_term).into()));
        }
        if e.gravity != de.gravity {
            kv.push(("eg", e.gravity.name().into()));
        }
        let (c, dc) = (&self.compare, &d.compare);
        if c.kind != dc.kind {
            kv.push(("ck", c.kind.name().into()));
        }
        if c.parameter != dc.parameter {
            kv.push(("cp", c.parameter.clone()));
        }
        if c.factor != dc.factor {
            kv.push(("cf", fmt_num(c.factor)));
        }
        if c.preset != dc.preset {
            kv.push(("cb", c.preset.clone()));
        }
        if self.view.panel != d.view.panel {
            kv.push(("v", self.view.panel.name().into()));
        }
        if self.view.embed != d.view.embed {
            kv.push(("embed", fmt_bool(self.view.embed).into()));
        }
        Ok(kv
            .iter()
            .map(|(k, v)| format!("{k}={}", percent_encode(v)))
            .collect::<Vec<_>>()
            .join("&"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kind(r: Result<Workspace>) -> (&'static str, String) {
        match r {
            Ok(w) => panic!("accepted: {w:?}"),
            Err(e) => (e.kind(), e.to_string()),
        }
    }

    #[test]
    fn default_is_valid_and_round_trips() {
        let w = Workspace::default();
        w.validate().unwrap();
        assert_eq!(Workspace::from_json(&w.to_json()).unwrap(), w);
        assert_eq!(w.to_query().unwrap(), "");
        assert_eq!(Workspace::from_query("").unwrap(), w);
        assert_eq!(Workspace::from_query("?").unwrap(), w);
        let v = serde_json::to_value(&w).unwrap();
        assert_eq!(Workspace::from_value(v).unwrap(), w);
        // The page's object may leave the header out.
        assert_eq!(
            Workspace::from_value(serde_json::json!({"sweep": {"de_deg": 4}})).unwrap(),
            w
        );
    }

    #[test]
    fn enum_names_match_serde() {
        fn check<T: Named + Serialize>() {
            for (n, v) in T::ALL {
                assert_eq!(serde_json::to_value(v).unwrap(), Value::from(*n));
            }
        }
        check::<Swept>();
        check::<ControlPair>();
        check::<GravitySetting>();
        check::<Panel>();
    }

    #[test]
    fn every_path_has_a_query_key() {
        for (section, keys) in [
            ("sweep", SWEEP_KEYS),
            ("sim", SIM_KEYS),
            ("envelope", ENVELOPE_KEYS),
        ] {
            for k in keys {
                let p = format!("{section}.{k}");
                let q = query_key_of(&p).unwrap_or_else(|| panic!("{p}"));
                assert!(QUERY_KEYS.contains(&q), "{q}");
            }
        }
        assert_eq!(query_key_of("envelope.c1.step_deg"), Some("e1"));
        assert_eq!(query_key_of("sweep.de_degx"), None);
    }

    #[test]
    fn query_round_trip_and_encoding() {
        let mut w = Workspace {
            aircraft: AircraftRef::Packed {
                data: "q1Y-_w".into(),
                file_name: "my plane (v2).json".into(),
            },
            ..Default::default()
        };
        w.sweep.swept = Swept::Rudder;
        w.sweep.de_deg = -2.5;
        w.sweep.from_deg = -10.0;
        w.sweep.to_deg = 1e-300;
        w.sweep.step_deg = 0.1;
        w.sim.schedule = "0:da=18;5:da=0..30@2".into();
        w.envelope.pair = ControlPair::DeDr;
        w.envelope.c1 = Range::new(-12.0, 6.0, 0.5);
        w.envelope.c2 = Range::new(-10.0, 10.0, 1.0);
        w.view.embed = true;
        let q = w.to_query().unwrap();
        assert!(q.contains("sr=-10:1e-300:0.1"), "{q}");
        assert!(q.contains("ss=0:da%3D18%3B5:da%3D0..30@2"), "{q}");
        assert!(q.contains("acn=my%20plane%20%28v2%29.json"), "{q}");
        assert_eq!(Workspace::from_query(&q).unwrap(), w);
        assert_eq!(Workspace::from_query(&format!("?{q}")).unwrap(), w);
        // + is a space, %xx in either case
        let w2 = Workspace::from_query("acz=q1Y-_w&acn=my+plane+%28v2%29.json").unwrap();
        assert_eq!(w2.aircraft, w.aircraft);
    }

    #[test]
    fn query_errors_name_the_key() {
        let (k, m) = kind(Workspace::from_query("de=4&zz=1"));
        assert_eq!(k, "UnknownField");
        assert!(m.contains("`zz`"), "{m}");
        let (k, m) = kind(Workspace::from_query("de=4&de=5"));
        assert_eq!(k, "InvalidValue");
        assert!(m.contains("`de`") && m.contains("more than once"), "{m}");
        let (k, m) = kind(Workspace::from_query("sr=0:30:0"));
        assert_eq!(k, "InvalidValue");
        assert!(
            m.contains("sr (sweep.step_deg)") && m.contains("= 0"),
            "{m}"
        );
        let (k, m) = kind(Workspace::from_query("de=%zz"));
        assert_eq!(k, "SyntaxError");
        assert!(m.contains("column 4"), "{m}");
        let (k, _) = kind(Workspace::from_query("de=%"));
        assert_eq!(k, "SyntaxError");
        let (k, m) = kind(Workspace::from_query("acn=%FF"));
        assert_eq!(k, "SyntaxError");
        assert!(m.contains("UTF-8"), "{m}");
        let (_, m) = kind(Workspace::from_query("de=NaN"));
        assert!(m.contains("de (sweep.de_deg)") && m.contains("NaN"), "{m}");
    }

    #[test]
    fn json_rejects_duplicates_unknown_fields_and_bad_headers() {
        let (k, m) = kind(Workspace::from_json(
            r#"{"format":"jumpcalc-workspace","version":1,"sweep":{"de_deg":4,"de_deg":5}}"#,
        ));
        assert_eq!(k, "SyntaxError");
        assert!(m.contains("duplicate field `de_deg`"), "{m}");
        let (k, m) = kind(Workspace::from_json(
            r#"{"format":"jumpcalc-workspace","version":1,"sweep":{"de":4}}"#,
        ));
        assert_eq!(k, "UnknownField");
        assert!(m.contains("sweep.de"), "{m}");
        let (k, _) = kind(Workspace::from_json(r#"{"version":1}"#));
        assert_eq!(k, "MissingField");
        let (_, m) = kind(Workspace::from_json(
            r#"{"format":"jumpcalc-workspace","version":2}"#,
        ));
        assert!(m.contains("newer"), "{m}");
    }

    #[test]
    fn helpers_build_valid_options() {
        let w = Workspace::default();
        w.sweep.sweep_options().validate().unwrap();
        w.sim.parsed_schedule().unwrap();
        let e = w.envelope.options(PssOptions::default());
        assert_eq!(e.pair, ControlPair::DaDe);
        assert!(e.grid_counts);
        let mo = w.sweep.model_options(ModelOptions {
            gravity: Gravity::None,
            ..Default::default()
        });
        assert_eq!(mo.gravity, Gravity::None);
        assert_eq!(
            GravitySetting::Constant.resolve(Gravity::None),
            Gravity::Constant
        );
    }

    #[test]
    fn numbers_print_short() {
        assert_eq!(fmt_num(4.0), "4");
        assert_eq!(fmt_num(-0.5), "-0.5");
        assert_eq!(fmt_num(1e-300), "1e-300");
        for v in [0.1 + 0.2, 1e-7, 89.99999999999999, -1e-320, 5e-324] {
            assert_eq!(fmt_num(v).parse::<f64>().unwrap(), v);
        }
    }
}
