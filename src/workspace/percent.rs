//! The text of a permalink's values: percent-decoding (with the column of a
//! bad escape), percent-encoding, and numbers in their shortest exact form.

use super::shorten;
use crate::{Error, Result};

pub(super) fn query_syntax(column: usize, message: String) -> Error {
    Error::Syntax {
        format: "query",
        // One line; the column is the byte offset + 1.
        line: 1,
        column,
        message,
    }
}

pub(super) fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Percent-decode one key or value (`+` is a space, as in HTML forms);
/// `at` is its 0-based byte offset in the query, for messages.
pub(super) fn percent_decode(s: &str, at: usize) -> Result<String> {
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
pub(super) fn percent_encode(s: &str) -> String {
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

pub(super) fn fmt_bool(b: bool) -> &'static str {
    if b {
        "1"
    } else {
        "0"
    }
}
