//! The speed limit on the current turn's radius ("speed limit on this radius: X
//! (criterion), margin Y"), searched on a background thread ([`limits::speed_limit`]) when
//! the model, the radius (to three significant digits) or the turn direction changes; the
//! UI thread only collects the result. At most one search runs; a key that changed
//! meanwhile is searched next.

use std::sync::mpsc::{Receiver, TryRecvError, channel};

use crate::model::limits::{self, Criterion, LimitOptions};
use crate::model::{Model, Parameters, Turn};

/// What the readout depends on.
#[derive(Clone, Debug, PartialEq)]
pub struct Key {
    params: Parameters,
    /// Radius of the CG path, m (rounded to three significant digits).
    pub radius: f64,
    /// Direction of the turn.
    pub turn: Turn,
}

impl Key {
    /// The key of `model` turning `turn` on `radius` (m); `None` for a radius that is not
    /// finite and positive (straight running has no speed limit of a turn).
    #[must_use]
    pub fn new(model: &Model, radius: f64, turn: Turn) -> Option<Self> {
        if !(radius.is_finite() && radius > 0.0) {
            return None;
        }
        let scale = 10f64.powi(radius.log10().floor() as i32 - 2);
        Some(Self {
            params: model.parameters(),
            radius: (radius / scale).round() * scale,
            turn,
        })
    }
}

/// A finished search: the limit speed (m/s) and its criterion, or why there is none.
pub type Limit = Result<(f64, Criterion), String>;

/// The last finished search and the one under way.
#[derive(Default)]
pub struct LimitReadout {
    /// The newest finished result and its key.
    pub result: Option<(Key, Limit)>,
    pending: Option<(Key, Receiver<Limit>)>,
}

impl LimitReadout {
    /// Collects a finished search; then starts one for `key` unless the newest result is
    /// for it or a search is under way. Returns whether a search is under way.
    pub fn update(&mut self, model: &Model, key: Option<Key>) -> bool {
        if let Some((k, rx)) = &self.pending {
            match rx.try_recv() {
                Ok(r) => {
                    self.result = Some((k.clone(), r));
                    self.pending = None;
                }
                Err(TryRecvError::Empty) => return true,
                Err(TryRecvError::Disconnected) => self.pending = None,
            }
        }
        let Some(key) = key else {
            return false;
        };
        if self.result.as_ref().is_some_and(|(k, _)| *k == key) {
            return false;
        }
        let (tx, rx) = channel();
        let m = model.clone();
        let (radius, turn) = (key.radius, key.turn);
        std::thread::spawn(move || {
            let r = limits::speed_limit(&m, radius, turn, &LimitOptions::default())
                .map(|l| (l.speed, l.governing))
                .map_err(|e| e.to_string());
            // The receiver may be gone (the app closed); nothing to do then.
            let _ = tx.send(r);
        });
        self.pending = Some((key, rx));
        true
    }

    /// The result for `key`, if the newest finished search is for it.
    #[must_use]
    pub fn for_key(&self, key: Option<&Key>) -> Option<&Limit> {
        let key = key?;
        self.result
            .as_ref()
            .filter(|(k, _)| k == key)
            .map(|(_, r)| r)
    }

    /// Whether a search is under way.
    #[must_use]
    pub fn pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Waits for the search under way (tests).
    pub fn wait(&mut self) {
        if let Some((k, rx)) = self.pending.take()
            && let Ok(r) = rx.recv()
        {
            self.result = Some((k, r));
        }
    }
}

/// The radius and turn the readout is for: the radius control's own, else the solution's
/// radius, m, and the direction it turns.
#[must_use]
pub fn current(sim: &super::Sim) -> Option<(f64, Turn)> {
    use super::command::Control;
    match sim.control() {
        Control::Radius { radius, turn, .. } if sim.mode() == super::Mode::Steady => {
            Some((radius, turn))
        }
        _ => {
            let r = sim.solution().radius()?;
            let straight = super::ui::info_ui::is_straight(sim.model(), Some(r));
            (!straight).then(|| (r, sim.turn()))
        }
    }
}
