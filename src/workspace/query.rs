//! The permalink: the workspace as a URL query string (only what differs
//! from the defaults), and its reader.

use super::settings::Named;
use super::{
    shorten, AircraftRef, Workspace, DEFAULT_FILE_NAME, MAX_NUMBER_CHARS, MAX_QUERY_BYTES,
};
use crate::envelope::Range;
use crate::{Error, Result};

/// Query keys, in the order `to_query` writes them (docs/workspace.md).
pub const QUERY_KEYS: &[&str] = &[
    "ac", "acz", "acn", "sw", "de", "da", "dr", "sr", "qr", "g", "al", "sde", "ss", "st", "sqr",
    "sg", "ep", "e1", "e2", "ef", "egc", "eqr", "eg", "ck", "cp", "cf", "cb", "v", "embed",
];

/// The query key of a JSON path (for messages).
pub(super) fn query_key_of(path: &str) -> Option<&'static str> {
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
pub(super) fn fmt_num(v: f64) -> String {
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
