//! Time histories of a transient run for the live plots (SI, except power in kW).

use egui_plot::PlotPoint;

use crate::model::{Model, Solution};

/// At most this many samples per series; the oldest tenth is dropped beyond it.
pub const MAX_SAMPLES: usize = 20_000;

/// `(time s, value)` series of a run, stored as the plots draw them (borrowed, not copied,
/// each frame).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct History {
    /// CG speed, m/s.
    pub speed: Vec<PlotPoint>,
    /// Lateral acceleration, g.
    pub lateral_g: Vec<PlotPoint>,
    /// Total power `PT` (A61), kW.
    pub power_kw: Vec<PlotPoint>,
    /// Radius of the CG path, m (left out when straight or above `radius_max`).
    pub radius: Vec<PlotPoint>,
}

impl History {
    /// Forgets everything.
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// Appends one solution; a time not after the last sample replaces nothing and is
    /// skipped (a paused run adds no points).
    pub fn push(&mut self, model: &Model, sol: &Solution, radius_max: f64) {
        let t = sol.time;
        if self.speed.last().is_some_and(|p| p.x >= t) {
            return;
        }
        self.speed.push(PlotPoint::new(t, sol.speed()));
        self.lateral_g.push(PlotPoint::new(
            t,
            sol.lateral_accel_g(model.options.gravity),
        ));
        self.power_kw
            .push(PlotPoint::new(t, sol.power_total() / 1e3));
        if let Some(r) = sol.radius().filter(|r| *r <= radius_max) {
            self.radius.push(PlotPoint::new(t, r));
        }
        for s in [
            &mut self.speed,
            &mut self.lateral_g,
            &mut self.power_kw,
            &mut self.radius,
        ] {
            if s.len() > MAX_SAMPLES {
                s.drain(..MAX_SAMPLES / 10);
            }
        }
    }

    /// Drops the samples after time `t`, s (a run continued from a moment scrubbed back to).
    pub fn truncate_after(&mut self, t: f64) {
        for s in [
            &mut self.speed,
            &mut self.lateral_g,
            &mut self.power_kw,
            &mut self.radius,
        ] {
            s.retain(|p| p.x <= t);
        }
    }

    /// Number of samples in the speed series.
    #[must_use]
    pub fn len(&self) -> usize {
        self.speed.len()
    }

    /// No samples yet.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.speed.is_empty()
    }
}
