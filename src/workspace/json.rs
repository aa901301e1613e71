//! The workspace file: the writer (`Serialize`, every field) and the strict
//! reader (duplicate keys refused, numbers exact, unknown fields named with
//! their path, missing ones defaulted).

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;
use serde_json::{Map, Value};

use super::settings::Named;
use super::{
    shorten, AircraftRef, CompareSettings, EnvelopeSettings, SimSettings, SweepSettings,
    ViewSettings, Workspace, DEFAULT_FILE_NAME, FORMAT, MAX_JSON_BYTES, VERSION,
};
use crate::aircraft::{from_str_seed, ExactNumbers};
use crate::envelope::Range;
use crate::{Error, Result};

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
/// The fields a section may have: its struct's, from serde
/// (`api::fields`), in their declaration order.
pub(super) fn keys<'de, T: serde::Deserialize<'de>>() -> &'static [&'static str] {
    crate::api::fields::<T>()
}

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
    let o = Obj::new(v, path, keys::<Range>())?;
    Ok(Range::new(
        o.num("from_deg", d.from_deg)?,
        o.num("to_deg", d.to_deg)?,
        o.num("step_deg", d.step_deg)?,
    ))
}

/// `format` and `version` (required when `header` is set). Checked before
/// anything else: a newer file's new fields deserve "newer", not "unknown".
fn check_header(v: &Value, header: bool) -> Result<()> {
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
    Ok(())
}

/// The workspace of a JSON tree; `format` and `version` are required when
/// `header` is set (files) and checked when present otherwise (page objects).
pub(super) fn from_tree(v: &Value, header: bool) -> Result<Workspace> {
    check_header(v, header)?;
    let top = Obj::new(v, "", TOP_KEYS)?;
    let d = Workspace::default();
    let aircraft = match top.section("aircraft") {
        None => d.aircraft,
        Some(a) => aircraft_from(a)?,
    };
    let sweep = match top.section("sweep") {
        None => d.sweep,
        Some(s) => {
            let o = Obj::new(s, "sweep", keys::<SweepSettings>())?;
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
                cycles: o.boolean("cycles", d.cycles)?,
            }
        }
    };
    let sim = match top.section("sim") {
        None => d.sim,
        Some(s) => {
            let o = Obj::new(s, "sim", keys::<SimSettings>())?;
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
            let o = Obj::new(s, "envelope", keys::<EnvelopeSettings>())?;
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
            let o = Obj::new(s, "compare", keys::<CompareSettings>())?;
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
            let o = Obj::new(s, "view", keys::<ViewSettings>())?;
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
