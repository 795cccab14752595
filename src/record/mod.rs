//! Headless Rerun recordings (`.rrd`, feature `record`): the [`crate::overlay`] drawing
//! of each model [`Solution`] and its [`crate::overlay::Readouts`], logged as they come,
//! on the timeline `sim_time` (s) or, for a speed-limit sweep, `sweep_speed_mm_per_s`.
//!
//! Nothing is computed here beyond converting to `f32` at the boundary: the geometry is
//! the overlay's, the numbers the model's. The static part (view coordinates, ground,
//! hull box, series names and colours, the scene text and the program version) is logged
//! once when the [`Recorder`] is made; every step then logs the hull's `Transform3D`, the
//! boxes, points, arrows, bars and the scalars. A file recording is flushed to disk at
//! least every [`FLUSH_INTERVAL`] of wall time, so an interrupted run leaves a readable
//! prefix.

pub mod blueprint;
pub mod figures;
pub mod live;
mod log;
pub mod paths;
pub mod plots;
pub mod readback;
pub mod run;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::model::{Model, Solution};
use crate::overlay::{GroundOverlay, Look};

/// Application id of every recording.
pub const APP_ID: &str = "tracksteer";
/// Version of the Rerun SDK the recordings are written with (the viewer to open them).
pub const RERUN_VERSION: &str = "0.36.3";
/// Longest wall time between two flushes of a file recording.
pub const FLUSH_INTERVAL: Duration = Duration::from_millis(500);

/// A recording could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The output file could not be created.
    #[error("cannot create the recording {}: {source}", path.display())]
    Create {
        /// The path asked for.
        path: PathBuf,
        /// Why.
        source: rerun::RecordingStreamError,
    },
    /// Data could not be logged.
    #[error("cannot log to the recording: {0}")]
    Log(#[from] rerun::RecordingStreamError),
    /// Data could not be written out.
    #[error("cannot write the recording: {0}")]
    Flush(#[from] rerun::sink::SinkFlushError),
}

/// What a recording says about itself (logged as static text).
#[derive(Clone, Debug, Default)]
pub struct About {
    /// The scene's name.
    pub name: String,
    /// The scene's description.
    pub description: String,
    /// The scene as TOML.
    pub scene_toml: String,
    /// How the recording was made (the command line).
    pub command: String,
}

/// Which timeline the steps go on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Timeline {
    /// `sim_time`, s: a transient run or one steady state (at its time, 0).
    SimTime,
    /// `sweep_speed_mm_per_s`: a speed-limit sweep, one step per steady state.
    SweepSpeed,
}

impl Timeline {
    /// The timeline's name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::SimTime => paths::SIM_TIME,
            Self::SweepSpeed => paths::SWEEP_SPEED,
        }
    }
}

/// A recording stream to the file at `path`, with the default layout for `timeline`.
///
/// # Errors
/// [`RecordError::Create`] when the file cannot be created.
pub fn to_file(path: &Path, timeline: Timeline) -> Result<RecordingStream, RecordError> {
    file_with_layout(path, blueprint::layout(timeline.name()))
}

/// A recording stream to the file at `path` that carries the default layout `layout`.
///
/// # Errors
/// [`RecordError::Create`] when the file cannot be created.
pub fn file_with_layout(
    path: &Path,
    layout: rerun::blueprint::Blueprint,
) -> Result<RecordingStream, RecordError> {
    RecordingStreamBuilder::new(APP_ID)
        .with_default_blueprint(layout)
        .save(path)
        .map_err(|source| RecordError::Create {
            path: path.to_path_buf(),
            source,
        })
}

/// Logs the drawing of one solution (and, with `trajectory`, extends the CG path), then
/// flushes the stream if [`FLUSH_INTERVAL`] has passed since `last_flush`.
fn log_solution(
    rec: &RecordingStream,
    model: &Model,
    look: &Look,
    sol: &Solution,
    trajectory: Option<&mut log::Trajectory>,
    last_flush: &mut Instant,
) -> Result<(), RecordError> {
    let o = log::step(rec, model, look, sol)?;
    if let Some(t) = trajectory {
        t.extend(rec, o.cg_ground)?;
    }
    if last_flush.elapsed() >= FLUSH_INTERVAL {
        rec.flush_blocking()?;
        *last_flush = Instant::now();
    }
    Ok(())
}

/// Flushes everything and finishes the file: its footer is written now, even if another
/// clone of the stream (such as an interrupt handler's) lives on.
fn finish_stream(rec: &RecordingStream) -> Result<(), RecordError> {
    rec.flush_blocking()?;
    rec.finalize_deferred_sinks();
    Ok(())
}

/// Logs solutions of one model to a recording stream.
pub struct Recorder<'a> {
    rec: RecordingStream,
    model: &'a Model,
    look: Look,
    timeline: Timeline,
    steps: usize,
    trajectory: log::Trajectory,
    last_flush: Instant,
}

impl<'a> Recorder<'a> {
    /// Logs the static part of the recording to `rec`.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn new(
        rec: RecordingStream,
        model: &'a Model,
        timeline: Timeline,
        about: &About,
    ) -> Result<Self, RecordError> {
        let look = Look::for_model(model);
        log::statics(&rec, model, &look, &GroundOverlay::new(model, &look), about)?;
        Ok(Self {
            rec,
            model,
            look,
            timeline,
            steps: 0,
            trajectory: log::Trajectory::default(),
            last_flush: Instant::now(),
        })
    }

    /// Logs one solution: on `sim_time` at its time (extending the CG path), or on the
    /// sweep timeline at its speed.
    ///
    /// # Errors
    /// [`RecordError`] when the stream refuses data or a flush fails.
    pub fn log(&mut self, sol: &Solution) -> Result<(), RecordError> {
        match self.timeline {
            Timeline::SimTime => self.rec.set_duration_secs(paths::SIM_TIME, sol.time),
            Timeline::SweepSpeed => {
                #[allow(clippy::cast_possible_truncation)]
                let mm = (sol.speed() * 1e3).round() as i64;
                self.rec.set_time_sequence(paths::SWEEP_SPEED, mm);
            }
        }
        let path = (self.timeline == Timeline::SimTime).then_some(&mut self.trajectory);
        log_solution(
            &self.rec,
            self.model,
            &self.look,
            sol,
            path,
            &mut self.last_flush,
        )?;
        self.steps += 1;
        Ok(())
    }

    /// Logs a static text document at `path` (markdown).
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn note(&self, path: &str, markdown: &str) -> Result<(), RecordError> {
        self.rec
            .log_static(path, &rerun::TextDocument::from_markdown(markdown))?;
        Ok(())
    }

    /// Steps logged so far.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Flushes everything to the sink and finishes a file (its footer is written now, even
    /// if another clone of the stream, such as an interrupt handler's, lives on).
    ///
    /// # Errors
    /// [`RecordError::Flush`] when the data cannot be written.
    pub fn finish(self) -> Result<usize, RecordError> {
        finish_stream(&self.rec)?;
        Ok(self.steps)
    }
}

#[cfg(test)]
mod tests;
