//! DAVE-ML 2.0 (AIAA S-119) models: read, evaluate, self-check.
//!
//! [`DaveModel::parse`] reads a `DAVEfunc` document: `variableDef`s (initial
//! values, MathML-2 calculations, min/max limits), `breakpointDef`s,
//! `griddedTableDef`s and `ungriddedTableDef`s (points on a grid as a gridded
//! table, scattered points on a Delaunay triangulation ([`scatter`], two
//! inputs) or simplicial decomposition ([`simplex`], three to six)),
//! `function`s with their interpolation ([`table::Interp`], [`spline`]) and
//! extrapolation attributes, and `checkData`. Variables are evaluated in dependency order;
//! cycles and undefined references are errors. Every element the reader does
//! not know is refused with an [`crate::Error::Xml`] naming it and its line;
//! documentation elements are accepted and not interpreted, and uncertainty
//! descriptions are read past with a note.
//!
//! [`DaveModel::run_checks`] runs every `checkData` static shot. The
//! aerodynamic wrapper for the PSS reduction is [`aero::DaveAero`].

pub mod aero;
mod check;
pub mod mathml;
mod read;
pub mod scatter;
pub mod simplex;
pub mod spline;
pub mod table;
mod xml;

pub use check::{CheckReport, ShotResult};

use crate::{Error, Result};
use mathml::Expr;
use table::Table;

/// How a variable gets its value.
#[derive(Debug, Clone, PartialEq)]
pub enum Producer {
    /// An input or a constant: its `initialValue`, or what the caller sets.
    Free,
    /// A MathML calculation.
    Calc(Expr),
    /// The output of a function table (index into the model's tables).
    Table(usize),
}

/// One `variableDef`.
#[derive(Debug, Clone, PartialEq)]
pub struct VarDef {
    pub id: String,
    pub name: String,
    pub units: String,
    /// The `sign` attribute (e.g. "trailing edge down", "left roll").
    pub sign: Option<String>,
    pub initial: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub is_input: bool,
    pub is_output: bool,
    pub producer: Producer,
    /// 1-based line of the `variableDef`.
    pub line: usize,
}

/// One `checkData` signal: a variable (by index) and a value.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub var: usize,
    pub value: f64,
    pub tol: Option<f64>,
}

/// One `staticShot`.
#[derive(Debug, Clone, PartialEq)]
pub struct Shot {
    pub name: String,
    pub inputs: Vec<Signal>,
    pub outputs: Vec<Signal>,
    pub internals: Vec<Signal>,
}

/// A parsed DAVE-ML model.
#[derive(Debug, Clone, PartialEq)]
pub struct DaveModel {
    /// `fileHeader@name` (or "").
    pub title: String,
    pub vars: Vec<VarDef>,
    pub tables: Vec<Table>,
    /// Evaluation order (every variable after the ones it reads).
    pub order: Vec<usize>,
    pub shots: Vec<Shot>,
    /// What the reader assumed or read past, in words.
    pub notes: Vec<String>,
}

impl DaveModel {
    /// Parse and validate a DAVE-ML text.
    pub fn parse(text: &str) -> Result<DaveModel> {
        read::parse(text)
    }

    /// Index of a variable by `varID` (trimmed).
    pub fn var_index(&self, id: &str) -> Option<usize> {
        let id = id.trim();
        self.vars.iter().position(|v| v.id == id)
    }

    /// Index of a variable by `varID` or, failing that, by `name`.
    pub fn find(&self, key: &str) -> Option<usize> {
        let k = key.trim();
        self.var_index(k)
            .or_else(|| self.vars.iter().position(|v| v.name.trim() == k))
    }

    /// Variables the caller may set: inputs and constants (no calculation, no table).
    pub fn is_free(&self, i: usize) -> bool {
        self.vars
            .get(i)
            .is_some_and(|v| matches!(v.producer, Producer::Free))
    }

    /// Evaluate every variable. `set` gives values of free variables (index,
    /// value); free variables not set take their `initialValue`, and one with
    /// none is an error naming it.
    pub fn evaluate(&self, set: &[(usize, f64)]) -> Result<Vec<f64>> {
        let mut vals = vec![f64::NAN; self.vars.len()];
        for &i in &self.order {
            let Some(v) = self.vars.get(i) else { continue };
            let raw = match &v.producer {
                Producer::Free => match set.iter().rev().find(|(k, _)| *k == i) {
                    Some((_, x)) => *x,
                    None => v.initial.ok_or_else(|| {
                        Error::option(
                            v.id.clone(),
                            format!(
                                "the model's input `{}` ({}, units {}) has no value: give one",
                                v.id, v.name, v.units
                            ),
                        )
                    })?,
                },
                Producer::Calc(e) => e.eval(&vals),
                Producer::Table(t) => self.tables.get(*t).map_or(f64::NAN, |t| t.eval(&vals)),
            };
            let mut x = raw;
            if let Some(lo) = v.min {
                x = x.max(lo);
            }
            if let Some(hi) = v.max {
                x = x.min(hi);
            }
            if let Some(slot) = vals.get_mut(i) {
                *slot = x;
            }
        }
        Ok(vals)
    }

    /// Run every static shot of the file's `checkData`.
    pub fn run_checks(&self) -> CheckReport {
        check::run(self)
    }

    /// Breakpoints of every table axis that reads variable `var`, merged and sorted.
    pub fn breakpoints_of(&self, var: usize) -> Vec<f64> {
        let mut out: Vec<f64> = Vec::new();
        for t in &self.tables {
            for ax in &t.axes {
                if ax.var == var {
                    out.extend_from_slice(&ax.bp);
                }
            }
        }
        out.sort_by(f64::total_cmp);
        out.dedup();
        out
    }
}
