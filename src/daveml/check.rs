//! `checkData`: every static shot run against the model.
//!
//! A shot is reproduced when every `checkOutputs` signal agrees within its own
//! `tol` (absolute; 1e-6 where the file gives none, noted). `internalValues`
//! are compared too, with the shot's smallest output tolerance; a
//! disagreement there is reported but does not fail the shot (the file's
//! check outputs are what it promises).

use super::DaveModel;
use serde::Serialize;

/// Tolerance used for a check output without `tol`.
pub const DEFAULT_TOL: f64 = 1e-6;

/// The outcome of one static shot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShotResult {
    pub name: String,
    pub passed: bool,
    /// The output with the largest error / tolerance: (varID, expected, computed, tol).
    pub worst: Option<(String, f64, f64, f64)>,
    /// An evaluation error (e.g. an input with no value), as text.
    pub error: Option<String>,
    /// internalValues that disagree: (varID, expected, computed).
    pub internal_mismatches: Vec<(String, f64, f64)>,
}

/// All shots.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckReport {
    pub shots: Vec<ShotResult>,
    pub passed: usize,
    /// Largest |computed - expected| over all outputs (the one with the
    /// largest error / tolerance ratio), and its tolerance.
    pub worst_error: f64,
    pub worst_tol: f64,
    /// Outputs given without `tol`.
    pub missing_tol: usize,
}

impl CheckReport {
    /// True when there is no check case or every one was reproduced.
    pub fn all_passed(&self) -> bool {
        self.passed == self.shots.len()
    }

    /// "N of M check cases reproduced (worst error E against tolerance T)".
    pub fn summary(&self) -> String {
        if self.shots.is_empty() {
            return "the file has no check cases (checkData): the model is not self-checked".into();
        }
        let mut s = format!(
            "{} of {} check cases reproduced (worst error {:.3e} against tolerance {:.1e})",
            self.passed,
            self.shots.len(),
            self.worst_error,
            self.worst_tol
        );
        if self.missing_tol > 0 {
            s.push_str(&format!(
                "; {} outputs without tol compared with {DEFAULT_TOL:e}",
                self.missing_tol
            ));
        }
        s
    }

    /// One line per failing shot, naming it and its worst output; and one per
    /// shot whose internalValues disagree.
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (k, s) in self.shots.iter().enumerate() {
            if let Some(e) = &s.error {
                out.push(format!(
                    "check case {} \"{}\" could not run: {e}",
                    k + 1,
                    s.name
                ));
            } else if !s.passed {
                if let Some((v, want, got, tol)) = &s.worst {
                    out.push(format!(
                        "check case {} \"{}\" NOT reproduced: {v} = {got} but the file expects {want} (tol {tol:e})",
                        k + 1,
                        s.name
                    ));
                }
            }
            if !s.internal_mismatches.is_empty() {
                let list: Vec<String> = s
                    .internal_mismatches
                    .iter()
                    .take(4)
                    .map(|(v, want, got)| format!("{v} = {got} (file: {want})"))
                    .collect();
                out.push(format!(
                    "check case {} \"{}\": {} internalValues disagree with the model: {}{}",
                    k + 1,
                    s.name,
                    s.internal_mismatches.len(),
                    list.join(", "),
                    if s.internal_mismatches.len() > 4 {
                        ", ..."
                    } else {
                        ""
                    }
                ));
            }
        }
        out
    }
}

pub fn run(m: &DaveModel) -> CheckReport {
    let mut rep = CheckReport {
        shots: Vec::new(),
        passed: 0,
        worst_error: 0.0,
        worst_tol: DEFAULT_TOL,
        missing_tol: 0,
    };
    let mut worst_ratio = -1.0;
    for shot in &m.shots {
        let set: Vec<(usize, f64)> = shot.inputs.iter().map(|s| (s.var, s.value)).collect();
        let mut res = ShotResult {
            name: shot.name.clone(),
            passed: false,
            worst: None,
            error: None,
            internal_mismatches: Vec::new(),
        };
        let bad_input = shot.inputs.iter().find(|s| !m.is_free(s.var));
        if let Some(s) = bad_input {
            let id = m.vars.get(s.var).map_or("?", |v| v.id.as_str());
            res.error = Some(format!(
                "check input `{id}` is computed by the model, not an input"
            ));
            rep.shots.push(res);
            continue;
        }
        let vals = match m.evaluate(&set) {
            Ok(v) => v,
            Err(e) => {
                res.error = Some(e.to_string());
                rep.shots.push(res);
                continue;
            }
        };
        let mut ok = true;
        let mut shot_ratio = -1.0;
        let mut min_tol = f64::INFINITY;
        for o in &shot.outputs {
            let tol = o.tol.unwrap_or_else(|| {
                rep.missing_tol += 1;
                DEFAULT_TOL
            });
            min_tol = min_tol.min(tol);
            let got = vals.get(o.var).copied().unwrap_or(f64::NAN);
            let e = (got - o.value).abs();
            let pass = e <= tol;
            ok &= pass;
            let ratio = if e.is_nan() {
                f64::INFINITY
            } else {
                e / tol.max(f64::MIN_POSITIVE)
            };
            let id = m.vars.get(o.var).map_or(String::new(), |v| v.id.clone());
            if ratio > shot_ratio {
                shot_ratio = ratio;
                res.worst = Some((id, o.value, got, tol));
            }
            if ratio > worst_ratio {
                worst_ratio = ratio;
                rep.worst_error = if e.is_nan() { f64::INFINITY } else { e };
                rep.worst_tol = tol;
            }
        }
        let itol = if min_tol.is_finite() {
            min_tol
        } else {
            DEFAULT_TOL
        };
        for s in &shot.internals {
            let got = vals.get(s.var).copied().unwrap_or(f64::NAN);
            if (got - s.value).abs() > itol || got.is_nan() {
                let id = m.vars.get(s.var).map_or(String::new(), |v| v.id.clone());
                res.internal_mismatches.push((id, s.value, got));
            }
        }
        res.passed = ok;
        if ok {
            rep.passed += 1;
        }
        rep.shots.push(res);
    }
    rep
}
