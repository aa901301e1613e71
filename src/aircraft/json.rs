//! A small JSON tree and a walker that gives every error a full field path.
//!
//! The tree is built by serde_json (so syntax errors carry its line and
//! column) but, unlike `serde_json::Value`, it keeps the keys in file order
//! and refuses duplicate keys: `{"V_fps": 870, "V_fps": 87}` is an error, not
//! a silent "last one wins".

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};

use crate::{Error, Result};

/// Largest magnitude accepted for any number in an aircraft file.
pub(crate) const ABSURD: f64 = 1e12;

/// A parsed JSON value.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Json {
    Null,
    Bool(bool),
    Num(f64),
    Str(String),
    Arr(Vec<Json>),
    Obj(Vec<(String, Json)>),
}

impl Json {
    /// What the value is, for messages ("a string", "an array", ...).
    pub(crate) fn describe(&self) -> String {
        match self {
            Json::Null => "null".into(),
            Json::Bool(b) => format!("the boolean {b}"),
            Json::Num(x) => format!("the number {x}"),
            Json::Str(s) => format!("the string {:?}", shorten(s)),
            Json::Arr(_) => "an array".into(),
            Json::Obj(_) => "an object".into(),
        }
    }
}

/// First 40 characters of `s` (for messages that quote user text).
pub(crate) fn shorten(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().count() > 40 {
        out.push_str("...");
    }
    out
}

/// Exact numbers for serde_json's parser. serde_json without its
/// `float_roundtrip` feature (which costs ~37 kB of wasm) may round a decimal
/// with a fraction or an exponent one unit in the last place off; the
/// visitors here take the number's own text instead and parse it with
/// `f64::from_str` (correctly rounded). serde_json calls the visitor once per
/// number, in text order, so the n-th numeric visit is the n-th number token
/// of the text (for text that parses at all: strings are skipped; outside
/// them `-` and digits only occur in numbers). One difference remains: serde_json
/// decides "number out of range" itself, so a literal less than half a unit
/// above f64::MAX (e.g. 1.7976931348623158e308, which rounds to MAX) is that
/// syntax error rather than MAX (which every reader then refuses as too large).
pub(crate) struct ExactNumbers<'a> {
    text: &'a str,
    pos: std::cell::Cell<usize>,
}

impl<'a> ExactNumbers<'a> {
    pub(crate) fn new(text: &'a str) -> Self {
        ExactNumbers {
            text,
            pos: std::cell::Cell::new(0),
        }
    }

    /// The next number token of the text (empty at the end).
    fn next_token(&self) -> &'a str {
        let b = self.text.as_bytes();
        let mut i = self.pos.get();
        while i < b.len() {
            match b[i] {
                b'"' => {
                    i += 1;
                    while i < b.len() && b[i] != b'"' {
                        i += if b[i] == b'\\' { 2 } else { 1 };
                    }
                    i += 1;
                }
                b'-' | b'0'..=b'9' => {
                    let start = i;
                    while i < b.len()
                        && matches!(b[i], b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9')
                    {
                        i += 1;
                    }
                    self.pos.set(i);
                    return self.text.get(start..i).unwrap_or("");
                }
                _ => i += 1,
            }
        }
        self.pos.set(i);
        ""
    }

    /// An integer visit (serde_json's own value is exact): skip its token.
    pub(crate) fn int(&self) {
        self.next_token();
    }

    /// A float visit: the correctly rounded value of its token (`v` if the
    /// token cannot be read, which valid JSON does not give).
    pub(crate) fn float(&self, v: f64) -> f64 {
        self.next_token().parse().unwrap_or(v)
    }
}

/// Parse JSON text with `seed` as serde_json::from_str does (the whole text,
/// trailing characters are an error).
pub(crate) fn from_str_seed<'de, S: de::DeserializeSeed<'de>>(
    text: &'de str,
    seed: S,
) -> std::result::Result<S::Value, serde_json::Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let v = seed.deserialize(&mut de)?;
    de.end()?;
    Ok(v)
}

#[derive(Clone, Copy)]
struct JsonSeed<'n, 'a>(&'n ExactNumbers<'a>);

impl<'de> de::DeserializeSeed<'de> for JsonSeed<'_, '_> {
    type Value = Json;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> std::result::Result<Json, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for JsonSeed<'_, '_> {
    type Value = Json;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> std::result::Result<Json, E> {
        Ok(Json::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> std::result::Result<Json, E> {
        self.0.int();
        Ok(Json::Num(v as f64))
    }
    fn visit_u64<E>(self, v: u64) -> std::result::Result<Json, E> {
        self.0.int();
        Ok(Json::Num(v as f64))
    }
    fn visit_f64<E>(self, v: f64) -> std::result::Result<Json, E> {
        Ok(Json::Num(self.0.float(v)))
    }
    fn visit_str<E>(self, v: &str) -> std::result::Result<Json, E> {
        Ok(Json::Str(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> std::result::Result<Json, E> {
        Ok(Json::Str(v))
    }
    fn visit_unit<E>(self) -> std::result::Result<Json, E> {
        Ok(Json::Null)
    }
    fn visit_none<E>(self) -> std::result::Result<Json, E> {
        Ok(Json::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Json, A::Error> {
        let mut v = Vec::new();
        while let Some(x) = seq.next_element_seed(self)? {
            v.push(x);
        }
        Ok(Json::Arr(v))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> std::result::Result<Json, A::Error> {
        let mut v: Vec<(String, Json)> = Vec::new();
        while let Some(k) = map.next_key::<String>()? {
            if v.iter().any(|(name, _)| *name == k) {
                return Err(de::Error::custom(format!(
                    "duplicate field `{}`",
                    shorten(&k)
                )));
            }
            let x = map.next_value_seed(self)?;
            v.push((k, x));
        }
        Ok(Json::Obj(v))
    }
}

/// Parse JSON text (a leading UTF-8 byte-order mark is ignored).
pub(crate) fn parse(text: &str) -> Result<Json> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::Syntax {
            format: "JSON",
            line: 0,
            column: 0,
            message: "the file is empty".into(),
        });
    }
    let nums = ExactNumbers::new(text);
    from_str_seed(text, JsonSeed(&nums)).map_err(|e| json_syntax(text, &e))
}

/// JSON text as a serde_json value by the strict reader of [`parse`]
/// (duplicate keys refused, every number exactly as written; whole numbers
/// as integers, as serde_json reads them): the workspace files' reader.
pub(crate) fn parse_value(text: &str) -> Result<serde_json::Value> {
    fn to_value(j: Json) -> serde_json::Value {
        use serde_json::Value;
        match j {
            Json::Null => Value::Null,
            Json::Bool(b) => Value::Bool(b),
            // |x| < 2^53: the integer serde_json would have read
            Json::Num(x) if x.fract() == 0.0 && x.abs() < 9.007_199_254_740_992e15 => {
                if x == 0.0 && x.is_sign_negative() {
                    Value::from(x)
                } else {
                    Value::from(x as i64)
                }
            }
            Json::Num(x) => Value::from(x),
            Json::Str(s) => Value::String(s),
            Json::Arr(a) => Value::Array(a.into_iter().map(to_value).collect()),
            Json::Obj(m) => Value::Object(m.into_iter().map(|(k, x)| (k, to_value(x))).collect()),
        }
    }
    parse(text).map(to_value)
}

/// A serde_json value as a tree (what parsing its text would give, without
/// printing and re-reading it: keys in the map's order, numbers as `as_f64`).
pub(crate) fn from_value(v: &serde_json::Value) -> Json {
    use serde_json::Value;
    match v {
        Value::Null => Json::Null,
        Value::Bool(b) => Json::Bool(*b),
        Value::Number(n) => Json::Num(n.as_f64().unwrap_or(f64::NAN)),
        Value::String(s) => Json::Str(s.clone()),
        Value::Array(a) => Json::Arr(a.iter().map(from_value).collect()),
        Value::Object(m) => Json::Obj(m.iter().map(|(k, x)| (k.clone(), from_value(x))).collect()),
    }
}

/// A serde_json error as a `Syntax` error with line, column and a hint for
/// the usual mistakes (NaN / Infinity, numbers beyond f64). Shared by every
/// JSON input (aircraft files, CSV metadata, workspaces).
pub(crate) fn json_syntax(text: &str, e: &serde_json::Error) -> Error {
    let full = e.to_string();
    // serde_json appends " at line L column C"; the line and column have their own fields.
    let message = match full.rfind(" at line ") {
        Some(i) => full.get(..i).unwrap_or(&full).to_string(),
        None => full.clone(),
    };
    let message = if message.contains("number out of range") {
        format!("{message} (a number too large for a 64-bit float)")
    } else if message.contains("expected value") && at_non_finite(text, e.line(), e.column()) {
        format!("{message}: JSON has no NaN or Infinity; give a finite number")
    } else {
        message
    };
    Error::Syntax {
        format: "JSON",
        line: e.line(),
        column: e.column(),
        message,
    }
}

/// Does the text at (1-based line, column) start with NaN or Infinity?
fn at_non_finite(text: &str, line: usize, column: usize) -> bool {
    let rest = text
        .lines()
        .nth(line.saturating_sub(1))
        .and_then(|l| l.get(column.saturating_sub(1)..))
        .unwrap_or("");
    ["NaN", "nan", "Infinity", "-Infinity", "inf", "-inf"]
        .iter()
        .any(|t| rest.starts_with(t))
}

/// Join a path and a field name: `model` + `S_ft2` -> `model.S_ft2`.
pub(crate) fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

/// A JSON object whose field names have been checked against a list.
pub(crate) struct Obj<'a> {
    pub(crate) path: String,
    fields: &'a [(String, Json)],
}

impl<'a> Obj<'a> {
    /// `value` must be an object whose keys are all in `allowed`.
    pub(crate) fn new(value: &'a Json, path: &str, allowed: &[&str]) -> Result<Obj<'a>> {
        let fields = match value {
            Json::Obj(f) => f,
            other => {
                return Err(Error::invalid(
                    if path.is_empty() { "(top level)" } else { path },
                    None,
                    format!("expected an object, found {}", other.describe()),
                ))
            }
        };
        for (k, _) in fields {
            if !allowed.contains(&k.as_str()) {
                return Err(Error::UnknownField {
                    field: join(path, &shorten(k)),
                    expected: allowed.join(", "),
                });
            }
        }
        Ok(Obj {
            path: path.to_string(),
            fields,
        })
    }

    pub(crate) fn path_of(&self, name: &str) -> String {
        join(&self.path, name)
    }

    pub(crate) fn get(&self, name: &str) -> Option<&'a Json> {
        self.fields.iter().find(|(k, _)| k == name).map(|(_, v)| v)
    }

    pub(crate) fn has(&self, name: &str) -> bool {
        self.get(name).is_some()
    }

    pub(crate) fn req(&self, name: &str) -> Result<&'a Json> {
        self.get(name).ok_or_else(|| Error::MissingField {
            field: self.path_of(name),
        })
    }

    pub(crate) fn num(&self, name: &str) -> Result<Option<f64>> {
        match self.get(name) {
            None => Ok(None),
            Some(v) => number(v, &self.path_of(name), None).map(Some),
        }
    }

    pub(crate) fn num_req(&self, name: &str) -> Result<f64> {
        number(self.req(name)?, &self.path_of(name), None)
    }

    pub(crate) fn string(&self, name: &str) -> Result<Option<&'a str>> {
        match self.get(name) {
            None => Ok(None),
            Some(Json::Str(s)) => Ok(Some(s.as_str())),
            Some(other) => Err(Error::invalid(
                self.path_of(name),
                None,
                format!("expected a string, found {}", other.describe()),
            )),
        }
    }

    pub(crate) fn string_req(&self, name: &str) -> Result<&'a str> {
        self.req(name)?;
        self.string(name)?.ok_or_else(|| Error::MissingField {
            field: self.path_of(name),
        })
    }

    pub(crate) fn boolean(&self, name: &str) -> Result<Option<bool>> {
        match self.get(name) {
            None => Ok(None),
            Some(Json::Bool(b)) => Ok(Some(*b)),
            Some(other) => Err(Error::invalid(
                self.path_of(name),
                None,
                format!("expected true or false, found {}", other.describe()),
            )),
        }
    }

    /// A string that must be one of `choices`; returns its index.
    pub(crate) fn keyword(&self, name: &str, choices: &[&str]) -> Result<Option<usize>> {
        match self.string(name)? {
            None => Ok(None),
            Some(s) => keyword_index(s, choices, &self.path_of(name)).map(Some),
        }
    }
}

/// Index of `s` in `choices`, or an error listing them.
pub(crate) fn keyword_index(s: &str, choices: &[&str], field: &str) -> Result<usize> {
    choices.iter().position(|c| *c == s).ok_or_else(|| {
        let list: Vec<String> = choices.iter().map(|c| format!("\"{c}\"")).collect();
        Error::invalid(
            field,
            None,
            format!(
                "unknown keyword {:?}; expected one of {}",
                shorten(s),
                list.join(", ")
            ),
        )
    })
}

/// A finite number of sane magnitude (|x| <= 1e12).
pub(crate) fn number(v: &Json, field: &str, row: Option<usize>) -> Result<f64> {
    match v {
        Json::Num(x) => check_number(*x, field, row),
        Json::Str(s) if s.trim().parse::<f64>().is_ok() => Err(Error::InvalidValue {
            field: field.to_string(),
            row,
            value: None,
            reason: format!(
                "expected a number, found the string {:?} (remove the quotes)",
                shorten(s)
            ),
        }),
        other => Err(Error::InvalidValue {
            field: field.to_string(),
            row,
            value: None,
            reason: format!("expected a number, found {}", other.describe()),
        }),
    }
}

/// Finite and not absurdly large.
pub(crate) fn check_number(x: f64, field: &str, row: Option<usize>) -> Result<f64> {
    if !x.is_finite() {
        return Err(Error::InvalidValue {
            field: field.to_string(),
            row,
            value: Some(x),
            reason: "not a finite number".into(),
        });
    }
    if x.abs() > ABSURD {
        return Err(Error::InvalidValue {
            field: field.to_string(),
            row,
            value: None,
            reason: format!("{x:e} is an absurd magnitude (more than {ABSURD:e})"),
        });
    }
    Ok(x)
}

/// An array of numbers, each checked with its row.
pub(crate) fn number_array(v: &Json, field: &str) -> Result<Vec<f64>> {
    match v {
        Json::Arr(items) => items
            .iter()
            .enumerate()
            .map(|(i, x)| number(x, field, Some(i)))
            .collect(),
        other => Err(Error::invalid(
            field,
            None,
            format!("expected an array of numbers, found {}", other.describe()),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicate_keys_are_syntax_errors_with_position() {
        let e = parse("{\n \"a\": 1,\n \"a\": 2\n}").unwrap_err();
        match e {
            Error::Syntax { line, message, .. } => {
                assert!(message.contains("duplicate field `a`"), "{message}");
                assert!(line >= 2, "{line}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn numbers_are_exact_as_written() {
        // serde_json without `float_roundtrip` misrounds some of these by one
        // unit in the last place; the tokens are parsed by f64::from_str.
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut vals = Vec::new();
        for _ in 0..4000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() && v.abs() < 1e300 {
                vals.push(v);
            }
        }
        vals.extend([0.1, 0.3, f64::MIN_POSITIVE, f64::MAX, 5e-324, -0.0]);
        let text = |form: usize| {
            let items: Vec<String> = vals
                .iter()
                .map(|v| match form {
                    0 => format!("{v:?}"),
                    1 => format!("{v:e}"),
                    _ => format!("{v:.17e}"),
                })
                .collect();
            // strings with digits, minus signs and escaped quotes between the numbers
            format!(
                "{{\"a\\\"-1\": [{}], \"b-2e5\": [7, -3, 18446744073709551616]}}",
                items.join(", \"9.5\", ")
            )
        };
        for form in 0..3 {
            let j = parse(&text(form)).unwrap();
            let Json::Obj(f) = &j else { panic!() };
            let Json::Arr(items) = &f[0].1 else { panic!() };
            let nums: Vec<f64> = items
                .iter()
                .filter_map(|x| match x {
                    Json::Num(n) => Some(*n),
                    _ => None,
                })
                .collect();
            assert_eq!(nums.len(), vals.len());
            for (a, b) in nums.iter().zip(&vals) {
                assert_eq!(a.to_bits(), b.to_bits(), "{b:e} read as {a:e}");
            }
            assert_eq!(
                f[1].1,
                Json::Arr(vec![
                    Json::Num(7.0),
                    Json::Num(-3.0),
                    Json::Num(18446744073709551616.0)
                ])
            );
        }
        // hard cases as written in a file: each reads as f64::from_str reads it
        let texts = [
            "2.2250738585072011e-308",
            "2.2250738585072012e-308",
            "9007199254740993.0",
            "0.1000000000000000055511151231257827",
            "1.00000000000000011102230246251565404236316680908203125",
            "7.3177701707893310e+15",
            "4.9406564584124654e-324",
            "1e-400",
        ];
        let j = parse(&format!("[{}]", texts.join(", "))).unwrap();
        let want: Vec<Json> = texts
            .iter()
            .map(|t| Json::Num(t.parse().unwrap()))
            .collect();
        assert_eq!(j, Json::Arr(want));
    }

    #[test]
    fn nan_and_overflow_are_syntax_errors() {
        assert_eq!(parse("[NaN]").unwrap_err().kind(), "SyntaxError");
        let e = parse("[1e400]").unwrap_err();
        assert!(e.to_string().contains("out of range"), "{e}");
        assert_eq!(parse("  \n").unwrap_err().kind(), "SyntaxError");
    }

    #[test]
    fn walker_names_paths_and_rejects_unknown_fields() {
        let v = parse(r#"{"x": {"S_ft2": "530", "b": 1}}"#).unwrap();
        let top = Obj::new(&v, "", &["x"]).unwrap();
        let e = Obj::new(top.req("x").unwrap(), "x", &["S_ft2"])
            .err()
            .unwrap();
        assert_eq!(e.kind(), "UnknownField");
        assert!(e.to_string().contains("`x.b`"), "{e}");
        let x = Obj::new(top.req("x").unwrap(), "x", &["S_ft2", "b"]).unwrap();
        let e = x.num_req("S_ft2").unwrap_err();
        assert!(e.to_string().contains("x.S_ft2") && e.to_string().contains("quotes"));
        assert_eq!(
            x.num_req("c").unwrap_err(),
            Error::MissingField {
                field: "x.c".into()
            }
        );
        assert!(check_number(1e308, "f", None).is_err());
    }
}
