//! A small, strict command-line parser: `--name value` and `--flag`.
//! Unknown options and missing values are errors (exit code 2).

use jumpcalc::{Error, Result};
use std::collections::BTreeMap;

/// Parsed options of one subcommand.
pub struct Args {
    values: BTreeMap<String, String>,
    flags: Vec<String>,
    used: std::cell::RefCell<Vec<String>>,
}

impl Args {
    /// `flags` are the options that take no value; every other `--x` takes one.
    pub fn parse(argv: &[String], flags: &[&str]) -> Result<Args> {
        let mut values = BTreeMap::new();
        let mut fl = Vec::new();
        let mut i = 0;
        while i < argv.len() {
            let a = &argv[i];
            let Some(name) = a.strip_prefix("--") else {
                return Err(Error::option(
                    a.clone(),
                    "unexpected argument (options start with --)",
                ));
            };
            let (name, inline) = match name.split_once('=') {
                Some((n, v)) => (n.to_string(), Some(v.to_string())),
                None => (name.to_string(), None),
            };
            if flags.contains(&name.as_str()) {
                if inline.is_some() {
                    return Err(Error::option(format!("--{name}"), "takes no value"));
                }
                fl.push(name);
                i += 1;
                continue;
            }
            let v = match inline {
                Some(v) => v,
                None => {
                    i += 1;
                    match argv.get(i) {
                        Some(v) => v.clone(),
                        None => return Err(Error::option(format!("--{name}"), "needs a value")),
                    }
                }
            };
            if values.insert(name.clone(), v).is_some() {
                return Err(Error::option(format!("--{name}"), "given twice"));
            }
            i += 1;
        }
        Ok(Args {
            values,
            flags: fl,
            used: Default::default(),
        })
    }

    pub fn flag(&self, name: &str) -> bool {
        self.used.borrow_mut().push(name.to_string());
        self.flags.iter().any(|f| f == name)
    }

    pub fn get(&self, name: &str) -> Option<&str> {
        self.used.borrow_mut().push(name.to_string());
        self.values.get(name).map(|s| s.as_str())
    }

    pub fn require(&self, name: &str) -> Result<&str> {
        self.get(name)
            .ok_or_else(|| Error::option(format!("--{name}"), "is required"))
    }

    /// A finite number.
    pub fn number(&self, name: &str) -> Result<Option<f64>> {
        match self.get(name) {
            None => Ok(None),
            Some(s) => parse_number(name, s).map(Some),
        }
    }

    /// Error for any option given but never asked for (typos must not pass
    /// silently): an `UnknownField`, as the binding reports an unknown key,
    /// listing the options this command asked for.
    pub fn finish(&self) -> Result<()> {
        let used = self.used.borrow();
        for k in self.values.keys().chain(self.flags.iter()) {
            if !used.iter().any(|u| u == k) {
                let mut known: Vec<String> = used.iter().map(|u| format!("--{u}")).collect();
                known.sort();
                known.dedup();
                return Err(Error::UnknownField {
                    field: format!("--{k}"),
                    expected: known.join(", "),
                });
            }
        }
        Ok(())
    }
}

pub fn parse_number(name: &str, s: &str) -> Result<f64> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::option(
            format!("--{name}"),
            format!("`{s}` is not a finite number"),
        )),
    }
}

/// `FROM:TO:STEP` (degrees).
pub fn parse_range(name: &str, s: &str) -> Result<(f64, f64, f64)> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(Error::option(
            format!("--{name}"),
            format!("`{s}` is not FROM:TO:STEP"),
        ));
    }
    let a = parse_number(name, parts[0])?;
    let b = parse_number(name, parts[1])?;
    let h = parse_number(name, parts[2])?;
    if h <= 0.0 {
        return Err(Error::option(format!("--{name}"), "STEP must be positive"));
    }
    if a == b {
        return Err(Error::option(
            format!("--{name}"),
            "FROM and TO must differ",
        ));
    }
    Ok((a, b, h))
}
