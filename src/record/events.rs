//! Events found in a sequence of solutions, logged as a text log on the timeline: a track
//! locking or released, a track reversing, a track losing contact at an end or regaining
//! it, the two track speeds crossing, and each validity flag of the model
//! ([`crate::model::Warning`]: power over the available, pivot beyond the contact, lift-off
//! by load transfer, CG faster than the tracks, off the branch) raised or cleared. Each is
//! reported once, when it starts (edge-triggered); the thresholds are constants here and
//! stated in docs/guide/recordings.md ("Events").

use crate::model::Side;
use crate::model::Solution;

/// A track is locked below this fraction of the run's mean track speed.
pub const LOCK_FRACTION: f64 = 0.01;

/// The level of a warning event (`rerun::TextLogLevel`'s name).
pub const WARN: &str = "WARN";
/// The level of an informative event.
pub const INFO: &str = "INFO";
/// How the text of a validity flag's event starts (`flag lift-off: ...`,
/// `flag lift-off cleared`).
pub const FLAG: &str = "flag ";

/// One event: its level (`INFO`, `WARN`) and text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Event {
    /// `rerun::TextLogLevel` name.
    pub level: &'static str,
    /// What happened.
    pub text: String,
}

impl Event {
    /// An `INFO` event.
    #[must_use]
    pub fn info(text: impl Into<String>) -> Self {
        Self {
            level: INFO,
            text: text.into(),
        }
    }

    /// A `WARN` event.
    #[must_use]
    pub fn warn(text: impl Into<String>) -> Self {
        Self {
            level: WARN,
            text: text.into(),
        }
    }

    /// Whether this is a validity flag raised or cleared (its text starts with [`FLAG`]).
    #[must_use]
    pub fn is_flag(&self) -> bool {
        self.text.starts_with(FLAG)
    }
}

#[derive(Clone, Copy, Debug)]
struct Last {
    locked: [bool; 2],
    /// Sign of each track's speed when it last ran outside the locking band.
    direction: [f64; 2],
    lifted: [bool; 2],
    /// Sign of `V_left - V_right` when last non-zero.
    order: f64,
}

/// Watches solutions for events.
#[derive(Clone, Debug, Default)]
pub struct Events {
    mean_track_speed: Option<f64>,
    last: Option<Last>,
    /// The codes of the validity flags of the last solution.
    flags: Vec<&'static str>,
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl Events {
    /// Events of a run whose mean track speed (the time mean of `(|V_L| + |V_R|) / 2`) is
    /// `mean_track_speed` m/s; `None` takes each solution's own mean track speed (a
    /// steady state or a sweep step).
    #[must_use]
    pub fn new(mean_track_speed: Option<f64>) -> Self {
        Self {
            mean_track_speed,
            last: None,
            flags: Vec::new(),
        }
    }

    /// The speed below which a track counts as locked for `sol`, m/s.
    #[must_use]
    pub fn lock_speed(&self, sol: &Solution) -> f64 {
        let own = 0.5 * (sol.tracks[0].speed.abs() + sol.tracks[1].speed.abs());
        LOCK_FRACTION * self.mean_track_speed.unwrap_or(own)
    }

    /// The events that start at `sol` (the first solution reports the states it starts
    /// in: a locked or lifted track).
    pub fn check(&mut self, sol: &Solution) -> Vec<Event> {
        let lock = self.lock_speed(sol);
        let v = [sol.tracks[0].speed, sol.tracks[1].speed];
        let locked = v.map(|x| x.abs() < lock);
        let lifted = [0, 1].map(|j| sol.tracks[j].min_normal_stress < 0.0);
        let mut out = Vec::new();
        let prev = self.last.unwrap_or(Last {
            locked: [false; 2],
            direction: v.map(sign),
            lifted: [false; 2],
            order: sign(v[0] - v[1]),
        });
        let mut direction = prev.direction;
        for j in 0..2 {
            let side = Side::of(j).name();
            if locked[j] && !prev.locked[j] {
                out.push(Event::warn(format!(
                    "{side} track locked: |V| = {:.4} m/s, below {:.0} % of the mean track speed ({:.3} m/s)",
                    v[j].abs(),
                    100.0 * LOCK_FRACTION,
                    lock / LOCK_FRACTION
                )));
            } else if !locked[j] && prev.locked[j] {
                out.push(Event::info(format!(
                    "{side} track released: V = {:.3} m/s",
                    v[j]
                )));
            }
            if !locked[j] {
                let d = sign(v[j]);
                if d != 0.0 && prev.direction[j] != 0.0 && d != prev.direction[j] {
                    out.push(Event::warn(format!(
                        "{side} track reverses: now running {} (V = {:.3} m/s)",
                        if d > 0.0 { "forward" } else { "backward" },
                        v[j]
                    )));
                }
                if d != 0.0 {
                    direction[j] = d;
                }
            }
            if lifted[j] && !prev.lifted[j] {
                out.push(Event::warn(format!(
                    "{side} track loses contact at an end: least normal stress {:.2} kPa < 0",
                    1e-3 * sol.tracks[j].min_normal_stress
                )));
            } else if !lifted[j] && prev.lifted[j] {
                out.push(Event::info(format!("{side} track in full contact again")));
            }
        }
        let o = sign(v[0] - v[1]);
        let mut order = prev.order;
        if o != 0.0 {
            if prev.order != 0.0 && o != prev.order {
                out.push(Event::info(format!(
                    "the track speeds cross: the {} track is now the faster (V_L = {:.3}, V_R = {:.3} m/s)",
                    if o > 0.0 { "left" } else { "right" },
                    v[0],
                    v[1]
                )));
            }
            order = o;
        }
        self.last = Some(Last {
            locked,
            direction,
            lifted,
            order,
        });
        // The model's validity flags, raised and cleared.
        let flags: Vec<&'static str> = sol
            .warnings
            .iter()
            .map(crate::model::Warning::code)
            .collect();
        for w in &sol.warnings {
            if !self.flags.contains(&w.code()) {
                out.push(Event::warn(format!("{FLAG}{}: {w}", w.code())));
            }
        }
        for code in &self.flags {
            if !flags.contains(code) {
                out.push(Event::info(format!("{FLAG}{code} cleared")));
            }
        }
        self.flags = flags;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::TrackSolution;

    fn sol(left: f64, right: f64, min_left: f64) -> Solution {
        let mut s = Solution::default();
        s.tracks[0] = TrackSolution {
            speed: left,
            min_normal_stress: min_left,
            ..TrackSolution::default()
        };
        s.tracks[1] = TrackSolution {
            speed: right,
            min_normal_stress: 1.0,
            ..TrackSolution::default()
        };
        s
    }

    #[test]
    fn each_event_is_reported_once_when_it_starts() {
        let mut e = Events::new(Some(4.0));
        assert!(e.check(&sol(5.0, 3.0, 1.0)).is_empty());
        // 0.03 m/s is below 1 % of 4 m/s: locked, once.
        let ev = e.check(&sol(5.0, 0.03, 1.0));
        assert_eq!(ev.len(), 1, "{ev:?}");
        assert!(ev[0].text.starts_with("right track locked"), "{ev:?}");
        assert!(e.check(&sol(5.0, 0.02, 1.0)).is_empty());
        // Out of the band backwards: released and reversed.
        let ev = e.check(&sol(5.0, -0.5, 1.0));
        assert_eq!(ev.len(), 2, "{ev:?}");
        assert!(
            ev.iter()
                .any(|x| x.text.starts_with("right track reverses"))
        );
        // 0.05 m/s is above the band (0.04 m/s): not locked.
        let mut e = Events::new(Some(4.0));
        e.check(&sol(5.0, 3.0, 1.0));
        assert!(e.check(&sol(5.0, 0.05, 1.0)).is_empty());
    }

    #[test]
    fn validity_flags_are_reported_when_raised_and_cleared() {
        use crate::model::Warning;
        let mut e = Events::new(None);
        let mut s = sol(5.0, 3.0, 1.0);
        assert!(e.check(&s).is_empty());
        s.warnings = vec![Warning::PowerOverAvailable {
            power: 150e3,
            available: 145e3,
        }];
        let ev = e.check(&s);
        assert_eq!(ev.len(), 1, "{ev:?}");
        assert!(
            ev[0].text.starts_with("flag power-over-available"),
            "{ev:?}"
        );
        assert!(e.check(&s).is_empty(), "reported once");
        s.warnings.clear();
        assert_eq!(
            e.check(&s),
            [Event::info("flag power-over-available cleared")]
        );
    }

    #[test]
    fn crossing_and_lift_off() {
        let mut e = Events::new(None);
        e.check(&sol(5.0, 3.0, 1.0));
        let ev = e.check(&sol(3.0, 5.0, -10.0));
        assert_eq!(ev.len(), 2, "{ev:?}");
        assert!(ev.iter().any(|x| x.text.contains("cross")));
        assert!(
            ev.iter()
                .any(|x| x.text.starts_with("left track loses contact"))
        );
        let ev = e.check(&sol(3.0, 5.0, 2.0));
        assert_eq!(ev, [Event::info("left track in full contact again")]);
        // Equal speeds do not count as a crossing; the next change of sign does.
        assert!(e.check(&sol(4.0, 4.0, 2.0)).is_empty());
        assert!(e.check(&sol(3.0, 5.0, 2.0)).is_empty());
        assert_eq!(e.check(&sol(5.0, 3.0, 2.0)).len(), 1);
    }
}
