//! A recording that follows an interactive session (the sandbox's "record" toggle): it
//! owns its model, so the model may change while it runs, and logs each solution shown on
//! the sequence timeline [`STEP`] (one row per solution, in the order shown) as well as
//! on `sim_time` (the solution's own time: 0 for steady states).

use std::path::Path;
use std::time::Instant;

use rerun::RecordingStream;

use super::{About, RecordError, blueprint, log, paths};
use crate::model::{Model, Solution};
use crate::overlay::{GroundOverlay, Look};

/// Timeline of a session recording: the number of the solution shown (a sequence).
pub const STEP: &str = "step";

/// A session recording to a file.
pub struct LiveRecorder {
    rec: RecordingStream,
    model: Model,
    look: Look,
    about: About,
    steps: i64,
    trajectory: log::Trajectory,
    last_flush: Instant,
}

impl LiveRecorder {
    /// Creates the file at `path` and logs the static part for `model`.
    ///
    /// # Errors
    /// [`RecordError::Create`] when the file cannot be created, [`RecordError::Log`] when
    /// the stream refuses data.
    pub fn create(path: &Path, model: &Model, about: About) -> Result<Self, RecordError> {
        let rec = super::file_with_layout(path, blueprint::layout(STEP))?;
        let look = Look::for_model(model);
        log::statics(
            &rec,
            model,
            &look,
            &GroundOverlay::new(model, &look),
            &about,
        )?;
        Ok(Self {
            rec,
            model: model.clone(),
            look,
            about,
            steps: 0,
            trajectory: log::Trajectory::default(),
            last_flush: Instant::now(),
        })
    }

    /// The model the recording draws with.
    #[must_use]
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Switches to a changed model (ground, vehicle, soil) described by `about`: the static
    /// part is logged again (static data is replaced, so the viewer shows the last model's
    /// ground, hull and scene text).
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn set_model(&mut self, model: &Model, about: About) -> Result<(), RecordError> {
        self.model = model.clone();
        self.about = about;
        self.look = Look::for_model(model);
        log::statics(
            &self.rec,
            &self.model,
            &self.look,
            &GroundOverlay::new(&self.model, &self.look),
            &self.about,
        )
    }

    /// Logs one solution at the next [`STEP`] and at its time on `sim_time`; a transient
    /// solution (`transient`) also extends the CG path.
    ///
    /// # Errors
    /// [`RecordError`] when the stream refuses data or a flush fails.
    pub fn log(&mut self, sol: &Solution, transient: bool) -> Result<(), RecordError> {
        self.rec.set_time_sequence(STEP, self.steps);
        self.rec.set_duration_secs(paths::SIM_TIME, sol.time);
        super::log_solution(
            &self.rec,
            &self.model,
            &self.look,
            sol,
            transient.then_some(&mut self.trajectory),
            &mut self.last_flush,
        )?;
        self.steps += 1;
        Ok(())
    }

    /// Solutions logged so far.
    #[must_use]
    pub fn steps(&self) -> usize {
        usize::try_from(self.steps).unwrap_or(0)
    }

    /// Flushes and finishes the file (footer written). Returns the solutions logged.
    ///
    /// # Errors
    /// [`RecordError::Flush`] when the data cannot be written.
    pub fn finish(self) -> Result<usize, RecordError> {
        super::finish_stream(&self.rec)?;
        Ok(self.steps())
    }
}
