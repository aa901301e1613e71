//! Control schedules: steps and linear ramps of aileron, elevator and rudder.
//!
//! Text syntax (degrees and seconds; see docs/simulate.md):
//!
//! ```text
//! schedule := entry (";" entry)*          entries in non-decreasing time
//! entry    := TIME ":" action ("," action)*
//! action   := CONTROL "=" VALUE            step: set the control at TIME
//!           | CONTROL "=" FROM ".." TO "@" DURATION   ramp FROM -> TO over DURATION s
//!           | CONTROL "=" TO "@" DURATION  ramp from the value just before TIME
//! CONTROL  := da | de | dr
//! ```
//!
//! Example: `0:da=18;5:da=24` (18 deg at t = 0, 24 deg from t = 5 s);
//! `0:da=0;2:da=0..30@20` (ramp from 0 to 30 deg between t = 2 and 22 s);
//! `0:da=18,dr=2`. Before the first entry every control keeps its base value
//! (the elevator of the trim, da = dr = 0). A later entry for the same control
//! overrides an earlier one (also a ramp in progress).

use crate::model::{Controls, DEG};
use crate::{Error, Result};

/// Largest |deflection| accepted, degrees.
pub const MAX_DEFLECTION_DEG: f64 = 90.0;
/// Most entries/actions in one schedule.
pub const MAX_ACTIONS: usize = 10_000;

/// Which control surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Surface {
    Da,
    De,
    Dr,
}

impl Surface {
    fn index(self) -> usize {
        match self {
            Surface::De => 0,
            Surface::Da => 1,
            Surface::Dr => 2,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Surface::Da => "da",
            Surface::De => "de",
            Surface::Dr => "dr",
        }
    }
}

/// What happens to one control at one time (degrees, seconds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    /// Step to the value.
    Set(f64),
    /// Linear ramp; `from: None` starts from the value just before the ramp.
    Ramp {
        from: Option<f64>,
        to: f64,
        duration: f64,
    },
}

/// One action of one control at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduleItem {
    pub t: f64,
    pub surface: Surface,
    pub action: Action,
}

/// A validated control schedule. Controls are right-continuous: at a step
/// time the new value applies.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Schedule {
    items: Vec<ScheduleItem>,
}

/// Resolved piece of one control: value = v0 + slope (t - t0), valid from t0.
#[derive(Debug, Clone, Copy)]
struct Piece {
    t0: f64,
    v0: f64,
    slope: f64,
    t_end: f64, // after t_end the value stays at v0 + slope (t_end - t0)
}

impl Piece {
    fn at(&self, t: f64) -> f64 {
        let tt = t.clamp(self.t0, self.t_end);
        self.v0 + self.slope * (tt - self.t0)
    }
}

impl Schedule {
    /// A schedule from items (validated: times finite, >= 0 and
    /// non-decreasing, values finite and within +-90 deg, ramp durations > 0).
    pub fn new(items: Vec<ScheduleItem>) -> Result<Schedule> {
        if items.len() > MAX_ACTIONS {
            return Err(Error::LimitExceeded {
                what: "schedule actions",
                limit: MAX_ACTIONS,
                requested: items.len(),
            });
        }
        let mut last_t = 0.0f64;
        for (i, it) in items.iter().enumerate() {
            let field = format!(
                "schedule entry {} ({} at t = {})",
                i + 1,
                it.surface.name(),
                it.t
            );
            if !it.t.is_finite() || it.t < 0.0 {
                return Err(Error::invalid(
                    field,
                    Some(it.t),
                    "time must be finite and >= 0",
                ));
            }
            if it.t < last_t {
                return Err(Error::invalid(
                    field,
                    Some(it.t),
                    format!("time goes back (previous entry at {last_t} s)"),
                ));
            }
            last_t = it.t;
            let check = |v: f64| -> Result<()> {
                if !v.is_finite() || v.abs() > MAX_DEFLECTION_DEG {
                    return Err(Error::invalid(
                        field.clone(),
                        Some(v),
                        format!("deflection must be finite and within +-{MAX_DEFLECTION_DEG} deg"),
                    ));
                }
                Ok(())
            };
            match it.action {
                Action::Set(v) => check(v)?,
                Action::Ramp { from, to, duration } => {
                    if let Some(f) = from {
                        check(f)?;
                    }
                    check(to)?;
                    if !(duration.is_finite() && duration > 0.0) {
                        return Err(Error::invalid(
                            field,
                            Some(duration),
                            "ramp duration must be positive and finite",
                        ));
                    }
                }
            }
        }
        Ok(Schedule { items })
    }

    /// Parse the text syntax (see the module documentation).
    pub fn parse(text: &str) -> Result<Schedule> {
        let mut items = Vec::new();
        let mut offset = 0usize;
        for (ei, raw) in text.split(';').enumerate() {
            let col = offset + 1;
            offset += raw.chars().count() + 1;
            let entry = raw.trim();
            if entry.is_empty() {
                continue;
            }
            let syn = |msg: String| Error::Syntax {
                format: "schedule",
                line: 0,
                column: col,
                message: format!("entry {} `{entry}`: {msg}", ei + 1),
            };
            let Some((ts, acts)) = entry.split_once(':') else {
                return Err(syn("expected TIME:CONTROL=VALUE".into()));
            };
            let t = num(ts).ok_or_else(|| syn(format!("time `{}` is not a number", ts.trim())))?;
            for act in acts.split(',') {
                let act = act.trim();
                let Some((name, val)) = act.split_once('=') else {
                    return Err(syn(format!("`{act}`: expected CONTROL=VALUE")));
                };
                let surface = match name.trim() {
                    "da" => Surface::Da,
                    "de" => Surface::De,
                    "dr" => Surface::Dr,
                    other => {
                        return Err(syn(format!("unknown control `{other}` (use da, de, dr)")))
                    }
                };
                let bad = |v: &str| syn(format!("`{act}`: `{}` is not a number", v.trim()));
                let action = if let Some((range, dur)) = val.split_once('@') {
                    let duration = num(dur).ok_or_else(|| bad(dur))?;
                    match range.split_once("..") {
                        Some((a, b)) => Action::Ramp {
                            from: Some(num(a).ok_or_else(|| bad(a))?),
                            to: num(b).ok_or_else(|| bad(b))?,
                            duration,
                        },
                        None => Action::Ramp {
                            from: None,
                            to: num(range).ok_or_else(|| bad(range))?,
                            duration,
                        },
                    }
                } else {
                    if val.contains("..") {
                        return Err(syn(format!("`{act}`: a ramp needs @DURATION")));
                    }
                    Action::Set(num(val).ok_or_else(|| bad(val))?)
                };
                items.push(ScheduleItem { t, surface, action });
                if items.len() > MAX_ACTIONS {
                    return Err(Error::LimitExceeded {
                        what: "schedule actions",
                        limit: MAX_ACTIONS,
                        requested: items.len(),
                    });
                }
            }
        }
        Schedule::new(items).map_err(|e| match e {
            Error::InvalidValue {
                field,
                row,
                value,
                reason,
            } => Error::InvalidValue {
                field: format!("--schedule: {field}"),
                row,
                value,
                reason,
            },
            other => other,
        })
    }

    pub fn items(&self) -> &[ScheduleItem] {
        &self.items
    }

    /// Times where a control is discontinuous or has a kink (entry times and
    /// ramp ends), sorted, deduplicated.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::new();
        for it in &self.items {
            v.push(it.t);
            if let Action::Ramp { duration, .. } = it.action {
                v.push(it.t + duration);
            }
        }
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    }

    /// The pieces of each control active at `t_piece` (right-continuous).
    fn pieces(&self, base: &Controls, t_piece: f64) -> [Piece; 3] {
        let b = [base.de_rad / DEG, base.da_rad / DEG, base.dr_rad / DEG];
        let mut p = b.map(|v| Piece {
            t0: 0.0,
            v0: v,
            slope: 0.0,
            t_end: 0.0,
        });
        for it in &self.items {
            if it.t > t_piece {
                break;
            }
            let k = it.surface.index();
            let before = p[k].at(it.t);
            p[k] = match it.action {
                Action::Set(v) => Piece {
                    t0: it.t,
                    v0: v,
                    slope: 0.0,
                    t_end: it.t,
                },
                Action::Ramp { from, to, duration } => {
                    let f = from.unwrap_or(before);
                    Piece {
                        t0: it.t,
                        v0: f,
                        slope: (to - f) / duration,
                        t_end: it.t + duration,
                    }
                }
            };
        }
        p
    }

    /// Controls at time `t` (new values apply at a step time).
    pub fn at(&self, base: &Controls, t: f64) -> Controls {
        self.piece_at(base, t, t)
    }

    /// Controls at time `t` using the pieces active at `t_piece`: inside an
    /// integration segment starting at `t_piece` this is smooth, also at the
    /// segment's right end (where [`Schedule::at`] would already jump).
    pub fn piece_at(&self, base: &Controls, t_piece: f64, t: f64) -> Controls {
        self.segment(base, t_piece).at(t)
    }

    /// The pieces active at `t_piece`, resolved once for a whole integration
    /// segment ([`Segment::at`] is [`Schedule::piece_at`] with this `t_piece`).
    pub fn segment(&self, base: &Controls, t_piece: f64) -> Segment {
        Segment(self.pieces(base, t_piece))
    }
}

/// The controls of one integration segment (see [`Schedule::segment`]).
#[derive(Debug, Clone, Copy)]
pub struct Segment([Piece; 3]);

impl Segment {
    /// Controls at time `t`.
    pub fn at(&self, t: f64) -> Controls {
        let p = &self.0;
        Controls {
            de_rad: p[0].at(t) * DEG,
            da_rad: p[1].at(t) * DEG,
            dr_rad: p[2].at(t) * DEG,
        }
    }
}

fn num(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deg(u: Controls) -> (f64, f64, f64) {
        (u.de_rad / DEG, u.da_rad / DEG, u.dr_rad / DEG)
    }

    #[test]
    fn steps_and_ramps() {
        let base = Controls::from_deg(4.0, 0.0, 0.0);
        let s = Schedule::parse("0:da=18;5:da=24").unwrap();
        assert_eq!(s.breakpoints(), vec![0.0, 5.0]);
        assert!((deg(s.at(&base, 4.999)).1 - 18.0).abs() < 1e-12);
        assert!((deg(s.at(&base, 5.0)).1 - 24.0).abs() < 1e-12);
        assert!((deg(s.piece_at(&base, 0.0, 5.0)).1 - 18.0).abs() < 1e-12);
        // a segment keeps its pieces up to and past its end; the next one has the new value
        let (seg0, seg5) = (s.segment(&base, 0.0), s.segment(&base, 5.0));
        assert_eq!(deg(seg0.at(0.0)), (4.0, 18.0, 0.0));
        assert_eq!(deg(seg0.at(5.0)), (4.0, 18.0, 0.0));
        assert_eq!(deg(seg5.at(5.0)), (4.0, 24.0, 0.0));
        assert!((deg(s.at(&base, 1.0)).0 - 4.0).abs() < 1e-12);

        let s = Schedule::parse(" 0:da=0 ; 2:da=0..30@20 ;").unwrap();
        assert_eq!(s.breakpoints(), vec![0.0, 2.0, 22.0]);
        assert!((deg(s.at(&base, 12.0)).1 - 15.0).abs() < 1e-12);
        assert!((deg(s.at(&base, 30.0)).1 - 30.0).abs() < 1e-12);
        let ramp = s.segment(&base, 2.0);
        assert!((deg(ramp.at(12.0)).1 - 15.0).abs() < 1e-12);
        assert!(
            (deg(ramp.at(23.0)).1 - 30.0).abs() < 1e-12,
            "held after the ramp"
        );

        let s = Schedule::parse("0:da=10,dr=2;1:da=20@2;2:de=-1").unwrap();
        let u = deg(s.at(&base, 2.0));
        assert!(
            (u.1 - 15.0).abs() < 1e-12 && (u.2 - 2.0).abs() < 1e-12 && (u.0 + 1.0).abs() < 1e-12
        );
        // before the first entry: base values
        let s = Schedule::parse("3:da=5").unwrap();
        assert_eq!(deg(s.at(&base, 1.0)), (4.0, 0.0, 0.0));
    }

    #[test]
    fn errors_name_the_entry() {
        for bad in [
            "0:da",
            "x:da=1",
            "0:dq=1",
            "0:da=1..2",
            "0:da=abc",
            "0da=1",
            "0:da=1@x",
        ] {
            match Schedule::parse(bad) {
                Err(Error::Syntax {
                    format: "schedule",
                    message,
                    ..
                }) => {
                    assert!(message.contains("entry"), "{bad}: {message}")
                }
                other => panic!("{bad}: {other:?}"),
            }
        }
        for bad in [
            "5:da=1;2:da=3",
            "0:da=91",
            "0:da=1..2@0",
            "0:da=nan",
            "-1:da=2",
            "0:da=inf",
        ] {
            let e = Schedule::parse(bad);
            assert!(
                matches!(
                    e,
                    Err(Error::InvalidValue { .. }) | Err(Error::Syntax { .. })
                ),
                "{bad}: {e:?}"
            );
        }
        match Schedule::parse("0:da=1;5:da=1;2:da=3") {
            Err(Error::InvalidValue { field, .. }) => assert!(field.contains("entry 3"), "{field}"),
            other => panic!("{other:?}"),
        }
    }
}
