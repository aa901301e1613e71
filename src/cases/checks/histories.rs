//! The time-history statements of Figs. 6-9 and the threshold scans of their text.

use super::*;

impl Ctx<'_> {
    /// Figs. 6 and 9: the run follows the basic solution.
    pub(super) fn follows(&self, id: &str, p_negative: bool) -> Checked {
        let (_, v) = self.run(id)?;
        let m = v.window_mean;
        if let Some(t) = v.jump_time_s {
            return Ok((
                Verdict::Disagrees,
                format!("jumps at t = {t:.2} s"),
                String::new(),
            ));
        }
        let on = v.outcome == Outcome::NearPss && v.settled_on_starting_branch;
        let sign_ok = !p_negative || m.0 < 0.0;
        let v = if !sign_ok {
            Verdict::Disagrees
        } else if on {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            v,
            format!(
                "no jump; {}: p = {:.3} rad/s, alpha = {:.2} deg, beta = {:.2} deg (mean of the last 5 s)",
                if on {
                    "settles on the basic PSS"
                } else {
                    "does not settle on the basic PSS"
                },
                m.0,
                m.1,
                m.2
            ),
            String::new(),
        ))
    }

    /// Text of Fig. 6: every aileron follows the basic solution.
    pub(super) fn all_follow(&self, id: &str) -> Checked {
        let s = self.scan(id)?;
        let n = s.runs.len();
        let jumped: Vec<f64> = s
            .runs
            .iter()
            .filter(|r| r.jumped)
            .map(|r| r.da_deg)
            .collect();
        let on = s
            .runs
            .iter()
            .filter(|r| {
                !r.jumped && r.outcome == Some(Outcome::NearPss) && r.settled_on_starting_branch
            })
            .count();
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (v, computed) = if !jumped.is_empty() {
            (
                Verdict::Disagrees,
                format!("a jump at da = {} deg", list(&jumped)),
            )
        } else if on == n {
            (
                Verdict::Agrees,
                format!("all {n} runs settle on the basic PSS, no jump"),
            )
        } else {
            (
                Verdict::Close,
                format!("no jump; {on} of {n} runs settle on the basic PSS"),
            )
        };
        Ok((v, computed, String::new()))
    }

    /// Fig. 7: on the basic PSS at 5 s.
    pub(super) fn on_basic_at(
        &self,
        id: &str,
        t_s: f64,
        da: f64,
        within: f64,
        close: f64,
    ) -> Checked {
        let (res, _) = self.run(id)?;
        let b = self.basic()?;
        let s = &res.samples;
        let i = s
            .t_s
            .iter()
            .rposition(|&t| t <= t_s + 1e-9)
            .ok_or("no sample")?;
        if (s.t_s[i] - t_s).abs() > 0.5 {
            return Ok((
                Verdict::Disagrees,
                format!("the run stopped at t = {:.2} s", res.t_stop),
                String::new(),
            ));
        }
        let near = b
            .points
            .iter()
            .min_by(|a, c| {
                (a.control_deg - da)
                    .abs()
                    .total_cmp(&(c.control_deg - da).abs())
            })
            .ok_or("the basic curve is empty")?;
        let u = Controls::from_deg(self.case.de_deg, da, 0.0);
        let x = if (near.control_deg - da).abs() > 1.0 {
            None
        } else {
            crate::pss::solve::newton(
                &self.ac.model,
                &self.mo,
                &u,
                near.state,
                self.po.residual_tol,
            )
            .map(|(x, _)| x)
        };
        let Some(x) = x else {
            return Ok((
                Verdict::Disagrees,
                format!("the basic solution does not reach da = {da} deg"),
                String::new(),
            ));
        };
        let run = (s.p_radps[i], s.alpha_deg[i], s.beta_deg[i]);
        let d = dist(run, pab(&x));
        let v = if d <= within {
            Verdict::Agrees
        } else if d <= close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            v,
            format!(
                "at t = {} s: p = {:.3} rad/s, alpha = {:.2} deg, beta = {:.2} deg; basic PSS at da = {da}: p = {:.3}, alpha = {:.2}, beta = {:.2} (distance {d:.2})",
                s.t_s[i], run.0, run.1, run.2, x.p, x.alpha / DEG, x.beta / DEG
            ),
            String::new(),
        ))
    }

    /// Fig. 7: when the jump happens.
    pub(super) fn jump_time(&self, id: &str, after: f64, want: f64, tol: f64) -> Checked {
        let (_, v) = self.run(id)?;
        let Some(t) = v.jump_time_s else {
            return Ok((Verdict::Disagrees, "no jump".into(), String::new()));
        };
        let verdict = if t <= after {
            Verdict::Disagrees
        } else if (t - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            verdict,
            format!("jump at t = {t:.2} s (paper: around {want} s)"),
            match v.branch_lost {
                Some(b) => format!(
                    "starting branch lost beyond da = {} deg",
                    deg(b.controls.da_rad / DEG)
                ),
                None => String::new(),
            },
        ))
    }

    /// Figs. 7 and 8: after the jump, near the stable positive-alpha PSS.
    pub(super) fn lands_near_stable(&self, id: &str, within: f64, close: f64) -> Checked {
        let (_, v) = self.run(id)?;
        let m = v.window_mean;
        let best = v
            .pss
            .states
            .iter()
            .filter(|p| p.stability == Stability::Stable && p.state.alpha > 0.0)
            .map(|p| (p, dist(m, pab(&p.state))))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some(t) = v.jump_time_s else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no jump: mean of the last 5 s p = {:.2} rad/s, alpha = {:.2} deg",
                    m.0, m.1
                ),
                String::new(),
            ));
        };
        let Some((p, d)) = best else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "jump at t = {t:.2} s, but no stable PSS at alpha > 0 at the final controls"
                ),
                String::new(),
            ));
        };
        let verdict = if d <= within {
            Verdict::Agrees
        } else if d <= close {
            Verdict::Close
        } else {
            Verdict::Disagrees
        };
        Ok((
            verdict,
            format!(
                "jump at t = {t:.2} s; mean of the last 5 s (p = {:.2} rad/s, alpha = {:.2} deg, beta = {:.2} deg) is {d:.2} from the stable PSS p = {:.2}, alpha = {:.2}, beta = {:.2}",
                m.0,
                m.1,
                m.2,
                p.state.p,
                p.state.alpha / DEG,
                p.state.beta / DEG
            ),
            format!(
                "{} (rms about the window mean {:.2})",
                v.outcome.label(),
                v.window_rms
            ),
        ))
    }

    /// Fig. 9: jumps with nothing stable to land on.
    pub(super) fn jumps_no_stable(&self, id: &str) -> Checked {
        let (_, v) = self.run(id)?;
        let stable = v
            .pss
            .states
            .iter()
            .filter(|p| p.stability == Stability::Stable)
            .count();
        let Some(t) = v.jump_time_s else {
            return Ok((Verdict::Disagrees, "no jump".into(), String::new()));
        };
        let verdict = if stable == 0 && v.outcome != Outcome::NearPss {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        Ok((
            verdict,
            format!(
                "jump at t = {t:.2} s; {stable} stable PSS at the final controls; {}",
                v.outcome.label()
            ),
            String::new(),
        ))
    }

    /// Text of Figs. 7 and 9: the aileron from which the runs jump.
    pub(super) fn threshold(&self, id: &str, want: f64, tol: f64) -> Checked {
        let s = self.scan(id)?;
        let first = s.runs.first().map(|r| r.da_deg);
        let last = s.runs.last().map(|r| r.da_deg);
        let Some(t) = s.threshold_da_deg else {
            return Ok((
                Verdict::Disagrees,
                format!(
                    "no jump at da = {} deg (the top of the scan, {}-s runs)",
                    last.map_or("?".into(), |x| x.to_string()),
                    s.t_end_s
                ),
                String::new(),
            ));
        };
        let below = s
            .runs
            .iter()
            .filter(|r| r.da_deg < t)
            .map(|r| r.da_deg)
            .reduce(f64::max);
        let verdict = if (t - want).abs() <= tol {
            Verdict::Agrees
        } else {
            Verdict::Close
        };
        let computed = match below {
            Some(b) => format!(
                "no jump at da = {b} deg, a jump at every scan aileron from {t} deg ({}-s runs)",
                s.t_end_s
            ),
            None => format!(
                "a jump at every scan aileron from {t} deg, the scan's start (the threshold may be lower)"
            ),
        };
        Ok((
            verdict,
            computed,
            format!(
                "scan {}..{} deg; paper {want}",
                first.unwrap_or(f64::NAN),
                last.unwrap_or(f64::NAN)
            ),
        ))
    }

    /// Text of Figs. 7 and 9: varying gravity needs more aileron.
    pub(super) fn threshold_order(&self, lower: &str, higher: &str) -> Checked {
        let (a, b) = (self.scan(lower)?, self.scan(higher)?);
        let name = |s: &ScanOutcome| match s.threshold_da_deg {
            Some(t) => format!("{t} deg"),
            None => "none on the scan".to_string(),
        };
        let computed = format!("thresholds: {} {}, {} {}", a.id, name(a), b.id, name(b));
        let v = match (a.threshold_da_deg, b.threshold_da_deg) {
            (Some(x), Some(y)) if y > x => Verdict::Agrees,
            (Some(x), Some(y)) if y == x => Verdict::Close,
            (Some(_), None) => Verdict::Close,
            _ => Verdict::Disagrees,
        };
        Ok((v, computed, String::new()))
    }

    /// Text of Fig. 9: the jump is slower with varying gravity.
    pub(super) fn slower_jump(&self, faster: &str, slower: &str) -> Checked {
        let (a, b) = (self.scan(faster)?, self.scan(slower)?);
        let pairs: Vec<(f64, f64, f64)> = a
            .runs
            .iter()
            .filter_map(|r| {
                let o = b.runs.iter().find(|q| (q.da_deg - r.da_deg).abs() < 1e-9)?;
                Some((r.da_deg, r.jump_time_s?, o.jump_time_s?))
            })
            .collect();
        let ok = pairs.iter().filter(|p| p.2 > p.1).count();
        let ex = pairs
            .iter()
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map(|p| format!(" (da = {}: {:.2} s vs {:.2} s)", p.0, p.2, p.1))
            .unwrap_or_default();
        Ok((
            by_fraction(ok, pairs.len()),
            format!(
                "{} jumps later than {} at {ok} of {} ailerons where both jump{ex}",
                b.id,
                a.id,
                pairs.len()
            ),
            String::new(),
        ))
    }
}
