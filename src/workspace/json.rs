//! The workspace file: the writer (`Serialize`, every field) and the strict
//! reader (duplicate keys refused, numbers exact, unknown fields named with
//! their path, missing ones defaulted).

use serde::de::DeserializeOwned;
use serde::ser::{SerializeStruct, Serializer};
use serde::Serialize;
use serde_json::{Map, Value};

use super::settings::{Fields, ENVELOPE, SIM, SWEEP};
use super::{
    shorten, AircraftRef, CompareSettings, ViewSettings, Workspace, DEFAULT_FILE_NAME, FORMAT,
    MAX_JSON_BYTES, VERSION,
};
use crate::aircraft::{join, parse_value};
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

/// An object whose keys have been checked against a list.
pub(super) struct Obj<'a> {
    pub path: &'a str,
    pub map: &'a Map<String, Value>,
}

impl<'a> Obj<'a> {
    pub fn new(v: &'a Value, path: &'a str, allowed: &[&str]) -> Result<Obj<'a>> {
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

    pub fn get(&self, k: &str) -> Option<&'a Value> {
        self.map.get(k)
    }

    fn wrong(&self, k: &str, want: &str, v: &Value) -> Error {
        Error::invalid(
            join(self.path, k),
            None,
            format!("expected {want}, found {}", describe(v)),
        )
    }

    pub fn num(&self, k: &str, default: f64) -> Result<f64> {
        match self.get(k) {
            None => Ok(default),
            Some(v) => v.as_f64().ok_or_else(|| self.wrong(k, "a number", v)),
        }
    }

    pub fn string(&self, k: &str) -> Result<Option<&'a str>> {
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

/// `format` and `version` (required when `header` is set); the version (1 or
/// 2; absent: 2). Checked before anything else: a newer file's new fields
/// deserve "newer", not "unknown".
fn check_header(v: &Value, header: bool) -> Result<u64> {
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
        None if header => Err(Error::MissingField {
            field: "version".into(),
        }),
        None => Ok(VERSION),
        Some(x) => match x.as_u64() {
            Some(n @ 1..=VERSION) => Ok(n),
            n => Err(Error::invalid(
                "version",
                x.as_f64(),
                if n.is_some_and(|n| n > VERSION) {
                    format!("this build reads versions 1 to {VERSION}; the file is newer")
                } else {
                    format!("expected the integer 1 or {VERSION}, found {}", describe(x))
                },
            )),
        },
    }
}

/// A section: the file's fields over the default's (an object member of
/// both, such as a map's range, member by member), then decoded by serde.
/// Unknown fields are `UnknownField`, `null` where the section has no
/// absent value and values serde refuses are `InvalidValue`s naming the
/// field.
fn section<T: Serialize + DeserializeOwned + Clone>(
    v: Option<&Value>,
    path: &str,
    fields: &Fields,
    default: &T,
) -> Result<T> {
    let Some(v) = v else {
        return Ok(default.clone());
    };
    let o = Obj::new(v, path, fields.fields)?;
    let mut merged = match serde_json::to_value(default) {
        Ok(Value::Object(m)) => m,
        _ => Map::new(), // not reached: sections serialize as objects
    };
    for (k, x) in o.map {
        if x.is_null() && !fields.optional.contains(&k.as_str()) {
            return Err(Error::invalid(
                join(path, k),
                None,
                "is null; leave the field out for its default",
            ));
        }
        match (merged.get_mut(k), x) {
            (Some(Value::Object(base)), Value::Object(m)) => {
                base.extend(m.iter().map(|(a, b)| (a.clone(), b.clone())));
            }
            _ => {
                merged.insert(k.clone(), x.clone());
            }
        }
    }
    match serde_json::from_value::<T>(Value::Object(merged.clone())) {
        Ok(t) => Ok(t),
        Err(e) => {
            // which field: every field has a default, so each decodes alone
            let bad = o.map.keys().find(|k| {
                let one = Map::from_iter(
                    merged
                        .get_key_value(*k)
                        .map(|(a, b)| (a.clone(), b.clone())),
                );
                serde_json::from_value::<T>(Value::Object(one)).is_err()
            });
            let field = bad.map_or_else(|| path.to_string(), |k| join(path, k));
            Err(Error::invalid(field, None, e.to_string()))
        }
    }
}

/// The section fields of a struct that is all the page keeps (compare, view).
fn all_of<'de, T: serde::Deserialize<'de>>() -> Fields {
    Fields {
        fields: keys::<T>(),
        optional: &[],
    }
}

/// The workspace of a JSON tree; `format` and `version` are required when
/// `header` is set (files) and checked when present otherwise (page objects).
pub(super) fn from_tree(v: &Value, header: bool) -> Result<Workspace> {
    let upgraded;
    let v = if check_header(v, header)? == 1 {
        upgraded = super::v1::upgrade(v)?;
        &upgraded
    } else {
        v
    };
    let top = Obj::new(v, "", TOP_KEYS)?;
    let d = Workspace::default();
    let aircraft = match top.get("aircraft") {
        None => d.aircraft,
        Some(a) => aircraft_from(a)?,
    };
    if let Some(Value::Object(m)) = top.get("envelope") {
        for k in ["c1", "c2"] {
            if let Some(r) = m.get(k) {
                Obj::new(r, &format!("envelope.{k}"), keys::<Range>())?;
            }
        }
    }
    let w = Workspace {
        aircraft,
        sweep: section(top.get("sweep"), "sweep", &SWEEP, &d.sweep)?,
        sim: section(top.get("sim"), "sim", &SIM, &d.sim)?,
        envelope: section(top.get("envelope"), "envelope", &ENVELOPE, &d.envelope)?,
        compare: section(
            top.get("compare"),
            "compare",
            &all_of::<CompareSettings>(),
            &d.compare,
        )?,
        view: section(top.get("view"), "view", &all_of::<ViewSettings>(), &d.view)?,
    };
    w.validate()?;
    Ok(w)
}

impl Workspace {
    /// Load a workspace file (`{"format": "jumpcalc-workspace", "version": 2, ...}`,
    /// or a version 1 file of earlier builds; missing sections and fields
    /// take their defaults). A leading byte-order mark is ignored.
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
        let v = parse_value(text)?;
        from_tree(&v, true)
    }

    /// A workspace from a plain object (the page's state, as the binding
    /// receives it): the JSON file's rules, but `format` and `version` may be
    /// left out.
    pub fn from_value(value: serde_json::Value) -> Result<Workspace> {
        from_tree(&value, false)
    }

    /// The workspace file text (pretty JSON, every field given; absent ones left out).
    pub fn to_json(&self) -> String {
        // Cannot fail: only strings, numbers and booleans, string keys.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
