//! The machine checks of the paper's statements: one verdict, the computed value and a detail
//! for each [`Check`] of a case, from the case's sweep, time histories and threshold scans.
//! The sweep statements (Figs. 3-5) are here, the time-history ones (Figs. 6-9) in `histories`.

mod histories;

use super::eval::{dist, pab, CurveCount, ScanOutcome, ScanRunOutcome, ScenarioRun};
use super::{Case, Check, CountSpan, Until, Verdict};
use crate::branch::SweepResult;
use crate::model::{Controls, ModelOptions, State5, DEG};
use crate::pss::{PssOptions, Stability};
use crate::sim::verify::Outcome;
use crate::sim::verify::Verification;
use crate::sim::SimResult;
use crate::Aircraft;

type Checked = std::result::Result<(Verdict, String, String), String>;

pub(super) struct Ctx<'a> {
    pub(super) case: &'a Case,
    pub(super) ac: &'a Aircraft,
    pub(super) mo: ModelOptions,
    pub(super) po: PssOptions,
    pub(super) sweep: Option<&'a SweepResult>,
    pub(super) counts: &'a [CurveCount],
    pub(super) runs: &'a [ScenarioRun],
    pub(super) scans: &'a [ScanOutcome],
}

/// Agrees when every item is ok, close when at least half are, else disagrees.
fn by_fraction(ok: usize, n: usize) -> Verdict {
    if n > 0 && ok == n {
        Verdict::Agrees
    } else if n > 0 && 2 * ok >= n {
        Verdict::Close
    } else {
        Verdict::Disagrees
    }
}

fn deg(x: f64) -> String {
    format!("{x:.2}")
}

/// "7 at da 0-19.5, 5 at 20-30" from per-seed counts.
fn describe_counts(c: &[CurveCount]) -> String {
    let mut parts: Vec<(usize, f64, f64)> = Vec::new();
    for x in c {
        match parts.last_mut() {
            Some(l) if l.0 == x.count => l.2 = x.da_deg,
            _ => parts.push((x.count, x.da_deg, x.da_deg)),
        }
    }
    parts
        .iter()
        .map(|(n, a, b)| {
            if a == b {
                format!("{n} at {a}")
            } else {
                format!("{n} at {a}-{b}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

impl Ctx<'_> {
    fn sweep(&self) -> std::result::Result<&SweepResult, String> {
        self.sweep
            .ok_or_else(|| "the sweep failed (see errors)".to_string())
    }

    fn fold(&self) -> Option<f64> {
        self.sweep
            .and_then(|r| r.critical.jumps.first())
            .map(|j| j.control_deg)
    }

    fn end(&self) -> f64 {
        self.case.sweep.da_to_deg
    }

    fn until(&self, u: Until) -> f64 {
        match u {
            Until::Deg(x) => x,
            Until::Fold => self.fold().unwrap_or(self.end() + 1e-9),
            Until::End => self.end() + 1e-9,
        }
    }

    fn run(&self, id: &str) -> std::result::Result<&(SimResult, Verification), String> {
        match self.runs.iter().find(|r| r.id == id) {
            None => Err(format!("no time history `{id}` in the case")),
            Some(r) => r
                .result
                .as_ref()
                .map_err(|e| format!("time history {id}: {}: {e}", e.kind())),
        }
    }

    /// A scan whose runs all ran (a failed run makes the check not computable).
    fn scan(&self, id: &str) -> std::result::Result<&ScanOutcome, String> {
        let s = self
            .scans
            .iter()
            .find(|s| s.id == id)
            .ok_or_else(|| format!("no scan `{id}` in the case"))?;
        let failed: Vec<&ScanRunOutcome> = s.runs.iter().filter(|r| r.error.is_some()).collect();
        match failed.first().and_then(|r| r.error.as_ref()) {
            Some(e) => Err(format!(
                "scan {id}: {} of {} runs failed, e.g. {e}",
                failed.len(),
                s.runs.len()
            )),
            None => Ok(s),
        }
    }

    fn basic(&self) -> std::result::Result<&crate::branch::Branch, String> {
        self.sweep()?
            .branches
            .iter()
            .find(|b| b.basic)
            .ok_or_else(|| "no PSS at da = 0, so no basic solution (no trim)".to_string())
    }

    pub(super) fn check(&self, c: &Check) -> Checked {
        match c {
            Check::Trim { alpha_deg, tol_deg } => self.trim(*alpha_deg, *tol_deg),
            Check::Counts { spans } => self.counts(spans),
            Check::OnlyBasicStable {
                until,
                tol_deg,
                close_deg,
            } => self.only_basic_stable(*until, *tol_deg, *close_deg),
            Check::BasicPersists => self.basic_persists(),
            Check::FarApart {
                min_distance,
                close_distance,
            } => self.far_apart(*min_distance, *close_distance),
            Check::Fold { da_deg, tol_deg } => self.fold_check(*da_deg, *tol_deg),
            Check::StableDestination => self.stable_destination(),
            Check::OneStableBeyondFold => self.beyond_fold(true),
            Check::NoStableBeyondFold => self.beyond_fold(false),
            Check::RollReversal { from_da_deg } => self.roll_reversal(*from_da_deg),
            Check::Follows {
                scenario,
                p_negative,
            } => self.follows(scenario, *p_negative),
            Check::AllFollow { scan } => self.all_follow(scan),
            Check::OnBasicAt {
                scenario,
                t_s,
                da_deg,
                within,
                close_within,
            } => self.on_basic_at(scenario, *t_s, *da_deg, *within, *close_within),
            Check::JumpTime {
                scenario,
                after_s,
                t_s,
                tol_s,
            } => self.jump_time(scenario, *after_s, *t_s, *tol_s),
            Check::LandsNearStable {
                scenario,
                within,
                close_within,
            } => self.lands_near_stable(scenario, *within, *close_within),
            Check::JumpsNoStable { scenario } => self.jumps_no_stable(scenario),
            Check::Threshold {
                scan,
                da_deg,
                tol_deg,
            } => self.threshold(scan, *da_deg, *tol_deg),
            Check::ThresholdOrder { lower, higher } => self.threshold_order(lower, higher),
            Check::SlowerJump { faster, slower } => self.slower_jump(faster, slower),
        }
    }

    /// Figs. 6, 7, 9 captions: the trim alpha0.
    fn trim(&self, alpha_deg: f64, tol: f64) -> Checked {
        let b = self.basic()?;
        let p = b
            .points
            .iter()
            .min_by(|a, c| a.control_deg.abs().total_cmp(&c.control_deg.abs()))
            .ok_or("the basic curve is empty")?;
        let x = p.state;
        let symmetric = p.control_deg.abs() < 1e-9 && x.p.abs() < 1e-6 && x.beta.abs() < 1e-6;
        let stable = p.stability == Stability::Stable;
        let a = x.alpha / DEG;
        if !symmetric {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no symmetric trim: the basic PSS at da = 0 has p = {:.3} rad/s, alpha = {} deg",
                    x.p,
                    deg(a)
                ),
                String::new(),
            ));
        }
        let v = if !stable {
            Verdict::Disagrees
        } else if (a - alpha_deg).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "trim alpha = {a:.3} deg ({}), paper {alpha_deg}",
                if stable { "stable" } else { "unstable" }
            ),
            String::new(),
        ))
    }

    /// Figs. 3 and 4: numbers of PSS on the traced curves.
    fn counts(&self, spans: &[CountSpan]) -> Checked {
        self.sweep()?;
        let (mut ok, mut n) = (0, 0);
        for s in spans {
            let to = self.until(s.to);
            let inc = matches!(s.to, Until::End);
            let sel: Vec<&CurveCount> = self
                .counts
                .iter()
                .filter(|c| {
                    c.da_deg >= s.from_da_deg - 1e-9 && (c.da_deg < to || inc && c.da_deg <= to)
                })
                .collect();
            if sel.is_empty() {
                n += 1; // an empty span: the paper's range does not exist here
            }
            n += sel.len();
            ok += sel.iter().filter(|c| c.count == s.count).count();
        }
        Ok((
            by_fraction(ok, n),
            format!("PSS on the traced curves: {}", describe_counts(self.counts)),
            format!("the paper's count at {ok} of {n} seed ailerons in its ranges"),
        ))
    }

    /// Figs. 3 and 4: the basic solution is the only stable PSS (until the fold).
    fn only_basic_stable(&self, until: Until, tol: f64, close: f64) -> Checked {
        let r = self.sweep()?;
        let u = self.until(until);
        let bad_seed = self
            .counts
            .iter()
            .filter(|c| c.da_deg < u)
            .find(|c| !(c.stable_count == 1 && c.basic_stable() == Some(true)));
        let others: Vec<(usize, f64)> = r
            .branches
            .iter()
            .filter(|b| !b.basic)
            .flat_map(|b| b.points.iter().map(move |p| (b.number, p)))
            .filter(|(_, p)| p.stability == Stability::Stable && p.control_deg < u)
            .map(|(n, p)| (n, p.control_deg))
            .collect();
        let other = others.iter().map(|o| o.1).reduce(f64::min).map(|lo| {
            // every curve stable there (two curves share a fold point)
            let mut n: Vec<usize> = others
                .iter()
                .filter(|o| o.1 <= lo + 1e-6)
                .map(|o| o.0)
                .collect();
            crate::sort::sort_by(&mut n, usize::cmp); // not sort_unstable: one more std sort instance
            n.dedup();
            (n, lo)
        });
        let first_bad = [bad_seed.map(|c| c.da_deg), other.as_ref().map(|o| o.1)]
            .into_iter()
            .flatten()
            .reduce(f64::min);
        let upto = match until {
            Until::Fold if self.fold().is_some() => format!("the fold at {} deg", deg(u)),
            _ => format!("{} deg", deg(u.min(self.end()))),
        };
        let Some(fb) = first_bad else {
            return Ok((
                Verdict::Agrees,
                format!("only the basic solution stable at every aileron up to {upto}"),
                String::new(),
            ));
        };
        let what = match (&other, bad_seed) {
            (Some((n, lo)), _) if *lo <= fb + 1e-12 => {
                let n: Vec<String> = n.iter().map(|x| x.to_string()).collect();
                format!(
                    "a second stable PSS from da = {} deg (curve {})",
                    deg(*lo),
                    n.join("/")
                )
            }
            (_, Some(c)) => format!(
                "at da = {} deg {} stable PSS, basic {}",
                c.da_deg,
                c.stable_count,
                match c.basic_stable() {
                    Some(true) => "stable",
                    Some(false) => "unstable",
                    None => "absent",
                }
            ),
            _ => format!("a second stable PSS from da = {}", deg(fb)),
        };
        let v = if fb >= u - tol {
            Verdict::Agrees
        } else if fb >= u - close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!("{what}, {} deg before {upto}", deg(u.min(self.end()) - fb)),
            String::new(),
        ))
    }

    /// Fig. 3: no jump at 1 g.
    fn basic_persists(&self) -> Checked {
        let r = self.sweep()?;
        if let Some(j) = r.critical.jumps.first() {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "the basic solution ends at da = {} deg (a jump)",
                    deg(j.control_deg)
                ),
                String::new(),
            ));
        }
        let b = self.basic()?;
        let hi = b
            .points
            .iter()
            .max_by(|a, c| a.control_deg.total_cmp(&c.control_deg))
            .ok_or("the basic curve is empty")?;
        let all_stable = b.points.iter().all(|p| p.stability == Stability::Stable);
        let reaches = hi.control_deg >= self.end() - 1e-9;
        let (p, a, be) = pab(&hi.state);
        let v = if all_stable && reaches {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "no fold of the basic solution; {} to da = {}: p = {p:.2} rad/s, alpha = {a:.1} deg, beta = {be:.1} deg",
                if all_stable { "stable" } else { "not stable everywhere" },
                deg(hi.control_deg)
            ),
            String::new(),
        ))
    }

    /// Fig. 3: the basic solution stays far from the other curves.
    fn far_apart(&self, min_d: f64, close_d: f64) -> Checked {
        let r = self.sweep()?;
        self.basic()?;
        let Some(ca) = &r.critical.closest_approach else {
            return Ok((
                Verdict::Agrees,
                "no other curve to approach".into(),
                String::new(),
            ));
        };
        let d = ca.distance;
        let v = if d > min_d {
            Verdict::Agrees
        } else if d > close_d {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!(
                "closest approach {d:.2} (to curve {} at da = {} deg)",
                ca.other_curve,
                deg(ca.control_deg)
            ),
            String::new(),
        ))
    }

    /// Figs. 4 and 5: where the basic solution ends.
    fn fold_check(&self, want: f64, tol: f64) -> Checked {
        self.sweep()?;
        let Some(f) = self.fold() else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "the basic solution does not end in da 0-{} deg (no jump)",
                    self.end()
                ),
                String::new(),
            ));
        };
        let v = if (f - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!("the basic solution ends at da = {f:.2} deg (paper {want})"),
            String::new(),
        ))
    }

    /// Fig. 4: the jump lands on the stable positive-alpha curve 4.
    fn stable_destination(&self) -> Checked {
        let r = self.sweep()?;
        let Some(j) = r.critical.jumps.first() else {
            return Ok((
                Verdict::Disagrees,
                "no jump, so no destination".into(),
                String::new(),
            ));
        };
        let p0 = j.basic_at_fold.state.p.abs();
        let good = j.destinations.iter().find(|d| {
            d.1.stability == Stability::Stable && d.1.state.alpha > 0.0 && d.1.state.p.abs() > p0
        });
        let any = good
            .or_else(|| {
                j.destinations
                    .iter()
                    .find(|d| d.1.stability == Stability::Stable)
            })
            .or_else(|| j.destinations.first());
        let Some(d) = any else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no stable or slightly unstable PSS beyond the fold at da = {}",
                    deg(probe(j))
                ),
                String::new(),
            ));
        };
        let v = if good.is_some() {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "destination (curve {}) at da = {}: p = {:.2} rad/s, alpha = {:.2} deg, beta = {:.2} deg ({})",
                d.0,
                deg(probe(j)),
                d.1.state.p,
                d.1.state.alpha / DEG,
                d.1.state.beta / DEG,
                stability_name(d.1.stability)
            ),
            format!("basic at the fold: p = {:.2} rad/s", j.basic_at_fold.state.p),
        ))
    }

    /// Figs. 4 and 5: what is stable beyond the fold.
    fn beyond_fold(&self, one_positive: bool) -> Checked {
        let r = self.sweep()?;
        let Some(f) = self.fold() else {
            return Ok((
                Verdict::Disagrees,
                "the basic solution does not end, so there is no 'beyond the fold'".into(),
                String::new(),
            ));
        };
        let sel: Vec<&CurveCount> = self.counts.iter().filter(|c| c.da_deg > f + 1e-9).collect();
        if sel.is_empty() {
            return Ok((
                Verdict::Disagrees,
                format!("no seed aileron beyond the fold at {}", deg(f)),
                String::new(),
            ));
        }
        let stable_states = |c: &CurveCount| -> Vec<State5> {
            c.members
                .iter()
                .filter(|m| m.stability == Stability::Stable)
                .map(|m| m.state)
                .collect()
        };
        let range = format!("da {}-{}", sel[0].da_deg, sel[sel.len() - 1].da_deg);
        if one_positive {
            let ok = sel
                .iter()
                .filter(|c| {
                    let s = stable_states(c);
                    s.len() == 1 && s[0].alpha > 0.0
                })
                .count();
            let all: Vec<State5> = sel.iter().flat_map(|c| stable_states(c)).collect();
            let lo_hi = |f: &dyn Fn(&State5) -> f64| {
                let v: Vec<f64> = all.iter().map(f).collect();
                (
                    v.iter().copied().fold(f64::INFINITY, f64::min),
                    v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            let computed = if all.is_empty() {
                format!("no stable PSS at {range} deg")
            } else {
                let (p0, p1) = lo_hi(&|x| x.p);
                let (a0, a1) = lo_hi(&|x| x.alpha / DEG);
                format!(
                    "one stable PSS at alpha > 0 at {ok} of {} seed ailerons ({range} deg); stable PSS there: p {p0:.2} to {p1:.2} rad/s, alpha {a0:.1} to {a1:.1} deg",
                    sel.len()
                )
            };
            Ok((by_fraction(ok, sel.len()), computed, String::new()))
        } else {
            let ok = sel.iter().filter(|c| c.stable_count == 0).count();
            let stable_dest = r.critical.jumps.first().is_some_and(|j| {
                j.destinations
                    .iter()
                    .any(|d| d.1.stability == Stability::Stable)
            });
            let mut v = by_fraction(ok, sel.len());
            if stable_dest && v == Verdict::Agrees {
                v = Verdict::Close;
            }
            Ok((
                v,
                format!(
                    "no stable PSS at {ok} of {} seed ailerons ({range} deg){}",
                    sel.len(),
                    if stable_dest {
                        "; a stable destination just beyond the fold"
                    } else {
                        ""
                    }
                ),
                String::new(),
            ))
        }
    }

    /// Fig. 5: roll reversal on the basic curve.
    fn roll_reversal(&self, from: f64) -> Checked {
        let b = self.basic()?;
        let u = self.until(Until::Fold);
        let pts: Vec<_> = b
            .points
            .iter()
            .filter(|p| p.control_deg > from && p.control_deg < u)
            .collect();
        if pts.is_empty() {
            return Ok((
                Verdict::Disagrees,
                format!("no basic-curve point with {from} < da < {}", deg(u)),
                String::new(),
            ));
        }
        let neg = pts.iter().filter(|p| p.state.p < 0.0).count();
        let last = pts
            .iter()
            .max_by(|a, c| a.control_deg.total_cmp(&c.control_deg))
            .ok_or("no point")?;
        Ok((
            if neg == pts.len() {
                Verdict::Agrees
            } else if 2 * neg > pts.len() {
                Verdict::Close
            } else {
                Verdict::Disagrees
            },
            format!(
                "p < 0 at {neg} of {} basic-curve points with {from} < da < {} deg (p = {:.3} rad/s at da = {})",
                pts.len(),
                deg(u.min(self.end())),
                last.state.p,
                deg(last.control_deg)
            ),
            String::new(),
        ))
    }
}

fn probe(j: &crate::branch::Jump) -> f64 {
    j.probe_control_deg
}

fn stability_name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Divergent => "divergent",
        Stability::Oscillatory => "oscillatory",
    }
}
