//! The one error type of jumpcalc.
//!
//! Every failure a user can cause is a value of [`Error`]; nothing a user
//! types or loads may panic. Each variant has a stable kind name
//! ([`Error::kind`]) that the CLI prints and the browser binding uses as the
//! JavaScript `Error.name`, and carries the numbers that explain it (which
//! field, which row, which alpha, which residual).

use std::fmt;

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong, with the facts a user needs to fix it.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The text is not valid JSON / CSV / schedule syntax at all.
    Syntax {
        /// "JSON", "CSV", "schedule", ...
        format: &'static str,
        /// 1-based line (0 when not applicable).
        line: usize,
        /// 1-based column (0 when not applicable).
        column: usize,
        message: String,
    },
    /// A required field is absent.
    MissingField { field: String },
    /// A field the format does not define (typos must not pass silently).
    UnknownField { field: String, expected: String },
    /// A field is present but its value is unacceptable.
    InvalidValue {
        field: String,
        /// 0-based row of a table, when the problem is in one row.
        row: Option<usize>,
        value: Option<f64>,
        reason: String,
    },
    /// Tables whose lengths disagree.
    TableShape {
        field: String,
        expected: usize,
        found: usize,
    },
    /// Moments of inertia that are impossible or make the caret factors divide by zero.
    InvalidInertia {
        reason: String,
        ix: f64,
        iy: f64,
        iz: f64,
    },
    /// A command-line or API option is invalid.
    InvalidOption { option: String, reason: String },
    /// A numerical method did not reach its tolerance.
    NoConvergence {
        what: &'static str,
        iterations: usize,
        residual: f64,
        alpha_deg: Option<f64>,
    },
    /// A bounded loop hit its bound (work that would be unreasonably large).
    LimitExceeded {
        what: &'static str,
        limit: usize,
        requested: usize,
    },
    /// An XML model file (DAVE-ML or JSBSim) that is not well-formed, uses an element or
    /// attribute the reader does not support, or whose model is inconsistent.
    Xml {
        /// "DAVE-ML" | "JSBSim"
        file_kind: &'static str,
        /// The element (or `element@attribute`) at fault; "" when not known.
        element: String,
        /// 1-based line of the file (0 when not known).
        line: usize,
        message: String,
    },
}

impl Error {
    /// Stable machine-readable kind name (also the JS `Error.name`).
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Syntax { .. } => "SyntaxError",
            Error::MissingField { .. } => "MissingField",
            Error::UnknownField { .. } => "UnknownField",
            Error::InvalidValue { .. } => "InvalidValue",
            Error::TableShape { .. } => "TableShape",
            Error::InvalidInertia { .. } => "InvalidInertia",
            Error::InvalidOption { .. } => "InvalidOption",
            Error::NoConvergence { .. } => "NoConvergence",
            Error::LimitExceeded { .. } => "LimitExceeded",
            Error::Xml { .. } => "XmlError",
        }
    }

    /// Shorthand for [`Error::InvalidValue`] without a row.
    pub fn invalid(
        field: impl Into<String>,
        value: Option<f64>,
        reason: impl Into<String>,
    ) -> Self {
        Error::InvalidValue {
            field: field.into(),
            row: None,
            value,
            reason: reason.into(),
        }
    }

    /// Shorthand for [`Error::InvalidOption`].
    pub fn option(option: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidOption {
            option: option.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Syntax {
                format,
                line,
                column,
                message,
            } => {
                if *line > 0 {
                    write!(
                        f,
                        "{format} syntax error at line {line}, column {column}: {message}"
                    )
                } else {
                    write!(f, "{format} syntax error: {message}")
                }
            }
            Error::MissingField { field } => write!(f, "missing field `{field}`"),
            Error::UnknownField { field, expected } => {
                write!(f, "unknown field `{field}`")?;
                if !expected.is_empty() {
                    write!(f, " (expected one of: {expected})")?;
                }
                Ok(())
            }
            Error::InvalidValue {
                field,
                row,
                value,
                reason,
            } => {
                write!(f, "`{field}`")?;
                if let Some(r) = row {
                    write!(f, " row {r}")?;
                }
                if let Some(v) = value {
                    write!(f, " = {v}")?;
                }
                write!(f, ": {reason}")
            }
            Error::TableShape {
                field,
                expected,
                found,
            } => write!(
                f,
                "`{field}` has {found} values but `alpha_deg` has {expected}"
            ),
            Error::InvalidInertia { reason, ix, iy, iz } => write!(
                f,
                "invalid inertia (Ix = {ix}, Iy = {iy}, Iz = {iz}): {reason}"
            ),
            Error::InvalidOption { option, reason } => write!(f, "option `{option}`: {reason}"),
            Error::NoConvergence {
                what,
                iterations,
                residual,
                alpha_deg,
            } => {
                write!(
                    f,
                    "{what} did not converge after {iterations} iterations (residual {residual:.3e}"
                )?;
                if let Some(a) = alpha_deg {
                    write!(f, ", alpha {a:.4} deg")?;
                }
                write!(f, ")")
            }
            Error::LimitExceeded {
                what,
                limit,
                requested,
            } => write!(f, "{what}: {requested} requested, the limit is {limit}"),
            Error::Xml {
                file_kind,
                element,
                line,
                message,
            } => {
                write!(f, "{file_kind} file")?;
                if *line > 0 {
                    write!(f, ", line {line}")?;
                }
                if !element.is_empty() {
                    write!(f, ", <{element}>")?;
                }
                write!(f, ": {message}")
            }
        }
    }
}

impl std::error::Error for Error {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_row_and_value() {
        let e = Error::InvalidValue {
            field: "model.alpha_deg".into(),
            row: Some(3),
            value: Some(5.0),
            reason: "not increasing".into(),
        };
        assert_eq!(e.kind(), "InvalidValue");
        let s = e.to_string();
        assert!(
            s.contains("model.alpha_deg") && s.contains("row 3") && s.contains("= 5"),
            "{s}"
        );
    }

    #[test]
    fn xml_error_names_kind_element_and_line() {
        let e = Error::Xml {
            file_kind: "DAVE-ML",
            element: "variableDef".into(),
            line: 12,
            message: "cycle".into(),
        };
        assert_eq!(e.kind(), "XmlError");
        let s = e.to_string();
        assert!(
            s.contains("DAVE-ML") && s.contains("line 12") && s.contains("<variableDef>"),
            "{s}"
        );
    }
}
