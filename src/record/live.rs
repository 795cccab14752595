//! A recording that follows an interactive session (the sandbox's "record" toggle): it
//! owns its model, so the model may change while it runs, and logs each solution shown on
//! the sequence timeline [`STEP`] (one row per solution, in the order shown) as well as
//! on `sim_time` (the solution's own time: 0 for steady states).

use std::path::Path;

use super::{About, Core, FileOptions, RecordError, Timeline, log};
use crate::model::{Model, Solution};
use crate::overlay::{GroundOverlay, Look};

/// Timeline of a session recording: the number of the solution shown (a sequence).
pub const STEP: &str = "step";

/// A session recording to a file.
pub struct LiveRecorder {
    core: Core,
    model: Model,
    about: About,
}

impl LiveRecorder {
    /// Creates the file at `path` and logs the static part for `model`.
    ///
    /// # Errors
    /// [`RecordError::Create`] when the file cannot be created, [`RecordError::Log`] when
    /// the stream refuses data.
    pub fn create(path: &Path, model: &Model, about: About) -> Result<Self, RecordError> {
        let rec = super::to_file(
            path,
            &FileOptions {
                name: about.name.clone(),
                log_time: false,
            },
        )?;
        Ok(Self {
            core: Core::new(rec, model, Timeline::Session, &about)?,
            model: model.clone(),
            about,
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
        self.core.look = Look::for_model(model);
        log::statics(
            &self.core.rec,
            &self.model,
            &self.core.look,
            &GroundOverlay::new(&self.model, &self.core.look),
            &self.about,
        )
    }

    /// Logs one solution at the next [`STEP`] and at its time on `sim_time`; a transient
    /// solution (`transient`) also extends the CG path.
    ///
    /// # Errors
    /// [`RecordError`] when the stream refuses data or a flush fails.
    pub fn log(&mut self, sol: &Solution, transient: bool) -> Result<(), RecordError> {
        self.core.log(&self.model, sol, transient)
    }

    /// Solutions logged so far.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.core.steps
    }

    /// Sends the final layout, flushes and finishes the file (footer written). Returns the
    /// solutions logged.
    ///
    /// # Errors
    /// [`RecordError::Flush`] when the data cannot be written.
    pub fn finish(self) -> Result<usize, RecordError> {
        self.core.finish()
    }
}
