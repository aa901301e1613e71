//! Where the aircraft of a workspace comes from, and its checks.

use serde::Serialize;
use serde_json::Value;

use super::{shorten, MAX_FILE_NAME_CHARS, MAX_INLINE_BYTES, MAX_PACKED_CHARS};
use crate::{Error, Result};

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

impl Default for AircraftRef {
    fn default() -> Self {
        AircraftRef::Preset {
            name: crate::presets::DEFAULT_PRESET.to_string(),
        }
    }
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

/// The text of an inline or CSV aircraft: 1 byte to the page's file limit.
fn inline_text(text: &str) -> Result<()> {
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
                inline_text(text)?;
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
                inline_text(text)?;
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
