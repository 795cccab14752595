//! Headless Rerun recordings (`.rrd`, feature `record`): the [`crate::overlay`] drawing
//! of each model [`Solution`] and its [`crate::overlay::Readouts`], logged as they come,
//! on the timeline `sim_time` (s) or, for a speed-limit sweep, `sweep_step`.
//!
//! Nothing is computed here beyond converting to `f32` at the boundary: the geometry is
//! the overlay's, the numbers the model's. The static part (view coordinates, ground,
//! hull box, series names and colours, the scene text, the drawing scales and the program
//! version) is logged once when the [`Recorder`] is made; every step then logs the hull's
//! `Transform3D`, the boxes, points, arrows, bars, the scalars and the events. The default
//! layout ([`blueprint`]) is sent with the first step (the views framing the start) and
//! again when the recording is finished (the top view framing the whole path). A file
//! recording is flushed to disk at least every [`FLUSH_INTERVAL`] of wall time, so an
//! interrupted run leaves a readable prefix.

pub mod blueprint;
pub mod events;
pub mod figures;
pub mod live;
mod log;
pub use log::Band;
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
    /// The output file could not be created (the cause as text, so that it is printed
    /// once and not again as the error's source).
    #[error("cannot create the recording {}: {reason}", path.display())]
    Create {
        /// The path asked for.
        path: PathBuf,
        /// Why.
        reason: String,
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
    /// `sweep_step`: a speed-limit sweep, one step per steady state.
    SweepStep,
    /// `step` (a session recording): one step per solution shown.
    Session,
}

impl Timeline {
    /// The timeline's name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::SimTime => paths::SIM_TIME,
            Self::SweepStep => paths::SWEEP_STEP,
            Self::Session => live::STEP,
        }
    }
}

/// How a recording file is opened.
#[derive(Clone, Debug, Default)]
pub struct FileOptions {
    /// The recording's name in the viewer (the scene's name).
    pub name: String,
    /// Keep the SDK's wall-clock timeline `log_time` (off by default: it is the time of
    /// writing, not of the model).
    pub log_time: bool,
}

/// A recording stream to the file at `path` named `opts.name`. The layout is sent later
/// (see [`Recorder`]), so the viewer shows it as soon as the first step is there.
///
/// # Errors
/// [`RecordError::Create`] when the file cannot be created.
pub fn to_file(path: &Path, opts: &FileOptions) -> Result<RecordingStream, RecordError> {
    let mut b = RecordingStreamBuilder::new(APP_ID);
    if !opts.name.is_empty() {
        b = b.recording_name(opts.name.clone());
    }
    let rec = b.save(path).map_err(|e| RecordError::Create {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    rec.set_log_time_enabled(opts.log_time);
    Ok(rec)
}

/// Flushes everything and finishes the file: its footer is written now, even if another
/// clone of the stream (such as an interrupt handler's) lives on.
fn finish_stream(rec: &RecordingStream) -> Result<(), RecordError> {
    rec.flush_blocking()?;
    rec.finalize_deferred_sinks();
    Ok(())
}

/// What a recording of solutions keeps between steps, whatever owns the model: the drawing
/// scales, the CG path, the events, the layout and its framing.
struct Core {
    rec: RecordingStream,
    look: Look,
    timeline: Timeline,
    steps: usize,
    trajectory: Option<log::Trajectory>,
    events: events::Events,
    last_flush: Instant,
    /// The layout, once sent (with the first step).
    layout: Option<blueprint::Layout>,
    /// Bounds of what the top view should show (world x, y), m.
    bounds: Option<([f64; 2], [f64; 2])>,
    /// Where the hull started and its heading (the follow view's first framing).
    start: Option<([f64; 3], f64)>,
    /// The range of each plot's data so far (the final layout fixes the value axis of a
    /// plot whose data are nearly constant).
    extents: plots::Extents,
    /// Where the last step stands on the timeline, in words (`12.30 s`, `step 4 (7.500
    /// m/s)`): the place of the events logged after it.
    at: String,
    /// The warning events logged so far, in order.
    warnings: Vec<Noted>,
}

/// A warning event of a recording and where on the timeline it was logged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Noted {
    /// The place on the timeline in words: the time of a run (`12.30 s`), a sweep's step
    /// and its speed (`step 4 (7.500 m/s)`), a session's step; `start` before the first.
    pub at: String,
    /// The event.
    pub event: events::Event,
}

/// Distance of the follow view's eye from the hull, m.
const FOLLOW_DISTANCE: f64 = 8.0;

/// Half-extent the top view shows at least, m.
const TOP_MIN_HALF: f64 = 8.0;

impl Core {
    fn new(
        rec: RecordingStream,
        model: &Model,
        timeline: Timeline,
        about: &About,
    ) -> Result<Self, RecordError> {
        let look = Look::for_model(model);
        log::statics(&rec, model, &look, &GroundOverlay::new(model, &look), about)?;
        Ok(Self {
            rec,
            look,
            timeline,
            steps: 0,
            trajectory: (timeline != Timeline::SweepStep).then(log::Trajectory::default),
            events: events::Events::default(),
            last_flush: Instant::now(),
            layout: None,
            bounds: None,
            start: None,
            extents: plots::Extents::default(),
            at: "start".into(),
            warnings: Vec::new(),
        })
    }

    /// Logs an event at the current time and keeps it if it is a warning.
    fn event(&mut self, e: events::Event) -> Result<(), RecordError> {
        log::event(&self.rec, &e)?;
        if e.level == events::WARN {
            self.warnings.push(Noted {
                at: self.at.clone(),
                event: e,
            });
        }
        Ok(())
    }

    fn include(&mut self, p: [f64; 3]) {
        let (lo, hi) = self.bounds.get_or_insert(([p[0], p[1]], [p[0], p[1]]));
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }

    /// The layout; `final_ranges`: with the value ranges of nearly constant plots, known
    /// only at the end (the first layout leaves every plot to the viewer's fit).
    fn root(&self, final_ranges: bool) -> blueprint::Container {
        let (hull, psi) = self.start.unwrap_or(([0.0; 3], 0.0));
        let follow = blueprint::Eye::follow(hull, psi, FOLLOW_DISTANCE);
        let (lo, hi) = self
            .bounds
            .unwrap_or(([hull[0], hull[1]], [hull[0], hull[1]]));
        let top = blueprint::Eye::top(lo, hi, TOP_MIN_HALF);
        blueprint::vehicle(
            &follow,
            &top,
            &plots::tabs(self.timeline == Timeline::SweepStep),
            &|origin| {
                final_ranges
                    .then(|| self.extents.fixed_range(origin))
                    .flatten()
            },
        )
    }

    fn log(&mut self, model: &Model, sol: &Solution, path: bool) -> Result<(), RecordError> {
        match self.timeline {
            Timeline::SimTime => {
                self.rec.set_duration_secs(paths::SIM_TIME, sol.time);
                self.at = format!("{:.2} s", sol.time);
            }
            Timeline::SweepStep | Timeline::Session => {
                let step = i64::try_from(self.steps).unwrap_or(i64::MAX);
                self.rec.set_time_sequence(self.timeline.name(), step);
                if self.timeline == Timeline::Session {
                    self.rec.set_duration_secs(paths::SIM_TIME, sol.time);
                    self.at = format!("step {step}");
                } else {
                    self.at = format!("step {step} ({:.3} m/s)", sol.speed());
                }
            }
        }
        let (o, values) = log::step(&self.rec, model, &self.look, sol)?;
        self.extents.include(&values);
        if path && let Some(t) = &mut self.trajectory {
            t.extend(&self.rec, o.cg_ground)?;
        }
        self.include(o.cg_ground);
        for e in self.events.check(sol) {
            self.event(e)?;
        }
        if self.layout.is_none() {
            self.event(events::Event::info(format!(
                "recording starts; events: a track locks below {:.0} % of the mean track speed ({:.3} m/s here), reverses, loses contact at an end (least normal stress < 0), the track speeds cross; the model's validity flags; the total of rejected integrator steps; tripped criteria",
                100.0 * events::LOCK_FRACTION,
                self.events.lock_speed(sol) / events::LOCK_FRACTION
            )))?;
            self.start = Some((o.hull.center, sol.pose[2]));
            let layout = blueprint::Layout::new(self.root(false), Some(self.timeline.name()));
            layout.send(&self.rec, 0)?;
            self.layout = Some(layout);
        }
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.rec.flush_blocking()?;
            self.last_flush = Instant::now();
        }
        self.steps += 1;
        Ok(())
    }

    /// Sends the layout again with the top view framing everything drawn, then finishes.
    fn finish(&self) -> Result<usize, RecordError> {
        if let Some(l) = &self.layout {
            l.replaced(self.root(true)).send(&self.rec, 1)?;
        }
        finish_stream(&self.rec)?;
        Ok(self.steps)
    }
}

/// Logs solutions of one model to a recording stream.
pub struct Recorder<'a> {
    core: Core,
    model: &'a Model,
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
        Ok(Self {
            core: Core::new(rec, model, timeline, about)?,
            model,
        })
    }

    /// The events of the steps to come are judged against a run whose mean track speed is
    /// `mean` m/s (`None`: each step's own).
    pub fn set_mean_track_speed(&mut self, mean: Option<f64>) {
        self.core.events = events::Events::new(mean);
    }

    /// Logs one solution: on `sim_time` at its time (extending the CG path), or on the
    /// sweep timeline as the next step.
    ///
    /// # Errors
    /// [`RecordError`] when the stream refuses data or a flush fails.
    pub fn log(&mut self, sol: &Solution) -> Result<(), RecordError> {
        let path = self.core.timeline == Timeline::SimTime;
        self.core.log(self.model, sol, path)
    }

    /// Logs an event at the current time of the timeline (after the last step logged); a
    /// warning is also kept for [`Recorder::warnings`].
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn event(&mut self, e: &events::Event) -> Result<(), RecordError> {
        self.core.event(e.clone())
    }

    /// The warning events logged so far (a track locked, reversing or losing contact at an
    /// end, a validity flag raised, a criterion tripped, a run stopped early), in order,
    /// each with its place on the timeline: the summary opens with them.
    #[must_use]
    pub fn warnings(&self) -> &[Noted] {
        &self.core.warnings
    }

    /// Draws every series with markers too (a recording of one state has one point per
    /// plot, which a line does not show).
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn with_markers(&self) -> Result<(), RecordError> {
        log::markers(&self.core.rec)
    }

    /// Logs one lap of the steady turn (static, closed) and frames the top view on it.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn steady_lap(&mut self, lap: &[[f64; 3]]) -> Result<(), RecordError> {
        log::steady_lap(&self.core.rec, lap)?;
        for p in lap {
            self.core.include(*p);
        }
        Ok(())
    }

    /// Logs measured track speeds `[left, right]` at `times` (s) on `sim_time`, as points
    /// beside the drive's lines in the track-speed plot.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn measured(
        &self,
        times: &[f64],
        speeds: [&[f64]; 2],
        source: &str,
    ) -> Result<(), RecordError> {
        log::measured(&self.core.rec, times, speeds, source)
    }

    /// Marks, at the current step of a sweep, that `criterion` tripped at `speed` m/s.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn mark_tripped(&self, criterion: &str, speed: f64) -> Result<(), RecordError> {
        log::tripped(&self.core.rec, criterion, speed)
    }

    /// Logs a static text document at `path` (markdown).
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn note(&self, path: &str, markdown: &str) -> Result<(), RecordError> {
        self.core
            .rec
            .log_static(path, &rerun::TextDocument::from_markdown(markdown))?;
        Ok(())
    }

    /// Replaces the text panel's summary with `markdown` (the drawing scales follow it).
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn summary(&self, markdown: &str) -> Result<(), RecordError> {
        log::summary(&self.core.rec, &self.core.look, markdown)
    }

    /// The drawing scales of the recording.
    #[must_use]
    pub fn look(&self) -> &Look {
        &self.core.look
    }

    /// The model drawn.
    #[must_use]
    pub fn model(&self) -> &'a Model {
        self.model
    }

    /// Steps logged so far.
    #[must_use]
    pub fn steps(&self) -> usize {
        self.core.steps
    }

    /// The bands and sample paths of `record --samples`, drawn faint (see [`Band`]).
    ///
    /// # Errors
    /// The stream refuses a log call.
    pub fn bands(
        &self,
        times: &[f64],
        bands: &[Band<'_>],
        sample_paths: &[Vec<[f64; 3]>],
    ) -> Result<(), RecordError> {
        log::bands(&self.core.rec, times, bands, sample_paths)
    }

    /// Sends the final layout (the top view framing the whole path), flushes everything to
    /// the sink and finishes a file (its footer is written now, even if another clone of
    /// the stream, such as an interrupt handler's, lives on).
    ///
    /// # Errors
    /// [`RecordError::Flush`] when the data cannot be written.
    pub fn finish(self) -> Result<usize, RecordError> {
        self.core.finish()
    }
}

#[cfg(test)]
mod tests;
