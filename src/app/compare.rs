//! A/B comparison: a state pinned as the reference (its model, solution and trail), shown
//! beside the current one in the info panel (value, reference, difference) and drawn as a
//! translucent ghost at its own pose in the 3D view. It is view state, not simulation:
//! pinning or clearing it changes nothing the model computes.

use crate::model::{Model, Solution};

/// The pinned reference state.
#[derive(Clone, Debug)]
pub struct Reference {
    /// What it was: the scene's name and, in a transient run, the time.
    pub label: String,
    /// The model it was solved with (its own soil, slope, vehicle).
    pub model: Model,
    /// Its solution.
    pub solution: Solution,
    /// Its CG path, world, m.
    pub trail: Vec<[f64; 3]>,
}

impl Reference {
    /// The state `sim` shows now.
    #[must_use]
    pub fn of(sim: &super::Sim) -> Self {
        let label = match sim.mode() {
            super::Mode::Steady => format!("{} (steady)", sim.scene_name()),
            super::Mode::Transient => format!("{} at t = {:.2} s", sim.scene_name(), sim.time()),
        };
        Self {
            label,
            model: sim.model().clone(),
            solution: sim.solution().clone(),
            trail: sim.trail().to_vec(),
        }
    }
}
