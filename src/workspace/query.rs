//! The permalink: the workspace as a URL query string (only what differs
//! from the defaults), and its reader.
//!
//! Both come from one table, [`KEYS`]: each query key with the JSON paths
//! it stands for and how its value is written. The writer reads those paths
//! in the workspace's JSON form and leaves out what equals the default
//! workspace's; the reader turns the values back into a JSON object and hands
//! it to the file's reader (`json::from_tree`), so a link is checked by
//! exactly the rules of a file, and an error names the key and the path.

use serde_json::{Map, Value};

use super::json::from_tree;
use super::percent::{fmt_bool, fmt_num, percent_decode, percent_encode, query_syntax};
use super::settings::Named;
use super::{
    shorten, AircraftRef, Workspace, DEFAULT_FILE_NAME, MAX_NUMBER_CHARS, MAX_QUERY_BYTES,
};
use crate::branch::Swept;
use crate::envelope::ControlPair;
use crate::{Error, Result};

use super::settings::{fixed_field, CompareKind, Panel};
use crate::model::Gravity;

/// How a query value is read and written.
#[derive(Clone, Copy)]
pub(super) enum Kind {
    /// A number.
    Num,
    /// One number per path, separated by `:` (the form, for messages).
    Nums(&'static str),
    /// Numbers separated by `:`, as one JSON array at the one path (the form).
    Array(&'static str),
    /// A gravity override by name, or `file`: absent (the aircraft file's).
    Gravity,
    /// A number at the path of the map's third control (the paths are the
    /// three controls'; which one follows `envelope.pair`).
    Third,
    /// `0` or `1` (`false`, `true` accepted).
    Bool,
    /// Text as it is.
    Text,
    /// The name of an enum value, checked here so that the message names the
    /// key: `Ok` or the list of names.
    Name(fn(&str) -> std::result::Result<(), String>),
}

/// One query key.
pub(super) struct Key {
    pub key: &'static str,
    /// The JSON paths of its value(s).
    pub paths: &'static [&'static str],
    pub kind: Kind,
    /// Its value where the default workspace has none (the file name of a
    /// packed aircraft); elsewhere the default is `Workspace::default()`'s.
    pub absent: Option<&'static str>,
}

const fn key(key: &'static str, paths: &'static [&'static str], kind: Kind) -> Key {
    Key {
        key,
        paths,
        kind,
        absent: None,
    }
}

fn name_of<T: Named>(s: &str) -> std::result::Result<(), String> {
    match T::from_name(s) {
        Some(_) => Ok(()),
        None => Err(T::names()),
    }
}

const RANGE: Kind = Kind::Nums("FROM:TO:STEP");
const GRAVITY: Kind = Kind::Gravity;
/// The paths of the map's three controls (`Kind::Third`).
const CONTROLS: &[&str] = &["envelope.de_deg", "envelope.da_deg", "envelope.dr_deg"];

/// Every query key, in the order `to_query` writes them (docs/workspace.md).
pub(super) const KEYS: &[Key] = &[
    key("ac", &["aircraft.name"], Kind::Text),
    key("acz", &["aircraft.data"], Kind::Text),
    Key {
        absent: Some(DEFAULT_FILE_NAME),
        ..key("acn", &["aircraft.file_name"], Kind::Text)
    },
    key("sw", &["sweep.swept"], Kind::Name(name_of::<Swept>)),
    key("de", &["sweep.de_deg"], Kind::Num),
    key("da", &["sweep.da_deg"], Kind::Num),
    key("dr", &["sweep.dr_deg"], Kind::Num),
    key(
        "sr",
        &["sweep.from_deg", "sweep.to_deg", "sweep.step_deg"],
        RANGE,
    ),
    key("qr", &["sweep.qr_term"], Kind::Bool),
    key("g", &["sweep.gravity"], GRAVITY),
    key("al", &["sweep.alpha_range_deg"], Kind::Array("MIN:MAX")),
    key("cy", &["sweep.cycles"], Kind::Bool),
    key("sde", &["sim.de_deg"], Kind::Num),
    key("ss", &["sim.schedule"], Kind::Text),
    key("st", &["sim.t_end_s"], Kind::Num),
    key("sqr", &["sim.qr_term"], Kind::Bool),
    key("sg", &["sim.gravity"], GRAVITY),
    key("ep", &["envelope.pair"], Kind::Name(name_of::<ControlPair>)),
    key(
        "e1",
        &[
            "envelope.c1.from_deg",
            "envelope.c1.to_deg",
            "envelope.c1.step_deg",
        ],
        RANGE,
    ),
    key(
        "e2",
        &[
            "envelope.c2.from_deg",
            "envelope.c2.to_deg",
            "envelope.c2.step_deg",
        ],
        RANGE,
    ),
    key("ef", CONTROLS, Kind::Third),
    key("egc", &["envelope.grid_counts"], Kind::Bool),
    key("eqr", &["envelope.qr_term"], Kind::Bool),
    key("eg", &["envelope.gravity"], GRAVITY),
    key("ck", &["compare.kind"], Kind::Name(name_of::<CompareKind>)),
    key("cp", &["compare.parameter"], Kind::Text),
    key("cf", &["compare.factor"], Kind::Num),
    key("cb", &["compare.preset"], Kind::Text),
    key("v", &["view.panel"], Kind::Name(name_of::<Panel>)),
    key("embed", &["view.embed"], Kind::Bool),
];

/// The query keys, in the order `to_query` writes them.
pub fn query_keys() -> impl Iterator<Item = &'static str> {
    KEYS.iter().map(|k| k.key)
}

/// The query key of a JSON path (for messages): the key whose path is the
/// field, lies under it (`envelope.c2` for e2) or above it.
pub(super) fn query_key_of(field: &str) -> Option<&'static str> {
    // `a` lies under `b`: a member (`.`) or an element (`[`) of it
    let under = |a: &str, b: &str| {
        a.strip_prefix(b)
            .is_some_and(|r| r.starts_with('.') || r.starts_with('['))
    };
    KEYS.iter()
        .find(|k| {
            k.paths
                .iter()
                .any(|p| *p == field || under(field, p) || under(p, field))
        })
        .map(|k| k.key)
}

fn pointer(path: &str) -> String {
    format!("/{}", path.replace('.', "/"))
}

/// Put `v` at the dotted `path` of the object `root`, making the objects on the way.
fn insert(root: &mut Map<String, Value>, path: &str, v: Value) {
    let mut names = path.split('.').peekable();
    let mut at = root;
    while let Some(n) = names.next() {
        if names.peek().is_none() {
            at.insert(n.to_string(), v);
            return;
        }
        let next = at
            .entry(n.to_string())
            .or_insert_with(|| Value::Object(Map::new()));
        match next {
            Value::Object(m) => at = m,
            _ => return, // not reached: every path of KEYS ends in a leaf
        }
    }
}

/// A query value, decoded, with its key for messages.
struct QVal<'a> {
    key: &'static Key,
    text: &'a str,
}

impl QVal<'_> {
    fn bad(&self, reason: String) -> Error {
        Error::invalid(self.key.key, None, reason)
    }

    fn num_of(&self, s: &str, path: &str) -> Result<Value> {
        if s.chars().count() > MAX_NUMBER_CHARS {
            return Err(self.bad(format!(
                "`{}` is longer than {MAX_NUMBER_CHARS} characters",
                shorten(s)
            )));
        }
        let v = s
            .trim()
            .parse::<f64>()
            .map_err(|_| self.bad(format!("`{}` is not a number", shorten(s))))?;
        // JSON has no NaN or infinity: refused here, named like the file's errors.
        serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| {
                Error::invalid(
                    format!("{} ({path})", self.key.key),
                    Some(v),
                    "must be finite",
                )
            })
    }

    /// The value(s) of the key, one per path (`Kind::Third`: one, for the
    /// path [`third_path`] picks).
    fn values(&self) -> Result<Vec<Value>> {
        let paths = self.key.paths;
        Ok(match self.key.kind {
            Kind::Num | Kind::Third => vec![self.num_of(self.text, paths[0])?],
            Kind::Array(form) => {
                let parts: Vec<&str> = self.text.splitn(3, ':').collect();
                if parts.len() != 2 {
                    return Err(self.bad(format!("`{}` is not {form}", shorten(self.text))));
                }
                let mut out = Vec::with_capacity(2);
                for p in parts {
                    out.push(self.num_of(p, paths[0])?);
                }
                vec![Value::Array(out)]
            }
            Kind::Gravity => match self.text {
                "file" => vec![Value::Null],
                t => {
                    name_of::<Gravity>(t).map_err(|names| {
                        self.bad(format!("`{}` is not one of: file, {names}", shorten(t)))
                    })?;
                    vec![Value::from(t)]
                }
            },
            Kind::Nums(form) => {
                let parts: Vec<&str> = self.text.splitn(paths.len() + 1, ':').collect();
                if parts.len() != paths.len() {
                    return Err(self.bad(format!("`{}` is not {form}", shorten(self.text))));
                }
                let mut out = Vec::with_capacity(parts.len());
                for (p, path) in parts.into_iter().zip(paths) {
                    out.push(self.num_of(p, path)?);
                }
                out
            }
            Kind::Bool => match self.text {
                "1" | "true" => vec![Value::Bool(true)],
                "0" | "false" => vec![Value::Bool(false)],
                other => return Err(self.bad(format!("`{}` is not 0 or 1", shorten(other)))),
            },
            Kind::Text => vec![Value::from(self.text)],
            Kind::Name(check) => {
                check(self.text).map_err(|names| {
                    self.bad(format!("`{}` is not one of: {names}", shorten(self.text)))
                })?;
                vec![Value::from(self.text)]
            }
        })
    }
}

/// The decoded value of every key given (indexed like [`KEYS`]); unknown and
/// repeated keys are errors.
fn split(q: &str, base: usize) -> Result<Vec<Option<String>>> {
    let mut vals: Vec<Option<String>> = vec![None; KEYS.len()];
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
        let Some(i) = KEYS.iter().position(|n| n.key == key) else {
            return Err(Error::UnknownField {
                field: shorten(&key),
                expected: query_keys().collect::<Vec<_>>().join(", "),
            });
        };
        let value = percent_decode(v, start + k.len() + 1)?;
        if vals[i].is_some() {
            return Err(Error::invalid(KEYS[i].key, None, "given more than once"));
        }
        vals[i] = Some(value);
    }
    Ok(vals)
}

/// The `kind` of the aircraft object the aircraft keys make, if any.
fn aircraft_kind(given: impl Fn(&str) -> bool) -> Result<Option<&'static str>> {
    match (given("ac"), given("acz"), given("acn")) {
        (true, true, _) => Err(Error::option(
            "ac, acz",
            "give a preset name (ac) or a packed aircraft (acz), not both",
        )),
        (_, false, true) => Err(Error::option(
            "acn",
            "a file name needs a packed aircraft (acz)",
        )),
        (true, false, false) => Ok(Some("preset")),
        (false, true, _) => Ok(Some("packed")),
        (false, false, false) => Ok(None),
    }
}

/// A validation error of the file's reader, with the query key named too.
fn name_the_key(e: Error) -> Error {
    match e {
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
        let vals = split(q, base)?;
        let mut root = Map::new();
        for (key, text) in KEYS.iter().zip(&vals) {
            let Some(text) = text else { continue };
            let values = QVal { key, text }.values()?;
            if let Kind::Third = key.kind {
                let path = third_path(root.get("envelope"));
                values.into_iter().for_each(|v| insert(&mut root, path, v));
                continue;
            }
            for (path, v) in key.paths.iter().zip(values) {
                insert(&mut root, path, v);
            }
        }
        let given = |k: &str| {
            KEYS.iter()
                .zip(&vals)
                .any(|(n, v)| n.key == k && v.is_some())
        };
        if let Some(kind) = aircraft_kind(given)? {
            insert(&mut root, "aircraft.kind", Value::from(kind));
        }
        from_tree(&Value::Object(root), false).map_err(name_the_key)
    }

    /// The permalink query (without `?`): only the settings that differ from
    /// the defaults, in a fixed key order, so equal states give equal links.
    /// An inline aircraft has to be packed by the page first
    /// ([`AircraftRef::Packed`]): that is an error here.
    pub fn to_query(&self) -> Result<String> {
        if matches!(
            self.aircraft,
            AircraftRef::Inline { .. } | AircraftRef::Csv { .. }
        ) {
            return Err(Error::option(
                "aircraft",
                "an inline aircraft goes into a permalink packed (deflate-raw, base64url: AircraftRef::Packed)",
            ));
        }
        let (w, d) = (tree(self)?, tree(&Workspace::default())?);
        let mut kv: Vec<String> = Vec::new();
        let third = [third_path(w.get("envelope"))];
        for k in KEYS {
            let paths = match k.kind {
                Kind::Third => &third[..],
                _ => k.paths,
            };
            let at = |t: &Value| -> Vec<Value> {
                paths
                    .iter()
                    .filter_map(|p| t.pointer(&pointer(p)).cloned())
                    .collect()
            };
            let (mine, default) = (at(&w), at(&d));
            if mine.len() != paths.len() {
                continue; // not in this workspace (the other kind of aircraft, an absent field)
            }
            let text = write(&mine);
            let changed = if default.len() == mine.len() {
                mine != default
            } else {
                k.absent != Some(text.as_str())
            };
            if changed {
                kv.push(format!("{}={}", k.key, percent_encode(&text)));
            }
        }
        Ok(kv.join("&"))
    }
}

/// The workspace's JSON form (the file's object).
fn tree(w: &Workspace) -> Result<Value> {
    serde_json::to_value(w).map_err(|e| Error::option("workspace", e.to_string()))
}

/// The path of the map's third control, given the envelope section of a
/// workspace's JSON form (or of the tree a query makes): the control its
/// pair does not map.
fn third_path(envelope: Option<&Value>) -> &'static str {
    let pair = envelope
        .and_then(|e| e.get("pair"))
        .and_then(Value::as_str)
        .and_then(ControlPair::from_name)
        .unwrap_or_default();
    match fixed_field(pair) {
        "de_deg" => CONTROLS[0],
        "da_deg" => CONTROLS[1],
        _ => CONTROLS[2],
    }
}

/// The query text of the value(s) at a key's paths (an array: its numbers).
fn write(vals: &[Value]) -> String {
    fn one(v: &Value) -> String {
        match v {
            Value::Bool(b) => fmt_bool(*b).to_string(),
            Value::String(s) => s.clone(),
            Value::Array(a) => a.iter().map(one).collect::<Vec<_>>().join(":"),
            v => v.as_f64().map(fmt_num).unwrap_or_default(),
        }
    }
    vals.iter().map(one).collect::<Vec<_>>().join(":")
}
