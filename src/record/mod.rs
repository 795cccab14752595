//! Headless Rerun recordings (`.rrd`, feature `record`): the [`crate::overlay`] drawing
//! of each model [`Solution`] and its [`crate::overlay::Readouts`], logged as they come,
//! on the timeline `sim_time` (s) or, for a speed-limit sweep, `sweep_step`.
//!
//! Nothing is computed here beyond converting to `f32` at the boundary: the geometry is
//! the overlay's, the numbers the model's. The static part (view coordinates, ground,
//! hull mesh, series names and colours, the scene text, the drawing scales and the program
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
pub mod ranges;
pub mod readback;
pub mod run;
pub mod sweep_figures;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::model::{Model, Side, Solution};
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
    /// Where the hull started, world m (the top view's framing before any path).
    start: Option<[f64; 3]>,
    /// The fine grid's centre last logged (plane x, y, whole metres).
    fine_grid: Option<[i64; 2]>,
    /// The soil under each track's contact centre at the last step (on a terrain).
    soils: Option<[u16; 2]>,
    /// Every step's place on the timeline and plotted values (the final layout chooses
    /// each plot's range and legend corner from them).
    steps_logged: plots::Steps,
    /// What the right-hand column shows instead of the time-series plots, if anything (a
    /// steady state's texts, a sweep's figures).
    panel: PanelKind,
    /// The criteria that tripped (a sweep), in order.
    marks: Vec<sweep_figures::Mark>,
    /// Where the last step stands on the timeline, in words (`12.30 s`, `step 4 (7.500
    /// m/s)`): the place of the events logged after it.
    at: String,
    /// The warning events logged so far, in order.
    warnings: Vec<Noted>,
}

/// What the right-hand column of the layout shows.
enum PanelKind {
    /// The time-series plots.
    Plots,
    /// The texts, with a steady state's table.
    Texts,
    /// Other views in tabs (a sweep's figures), made when the layout is sent.
    Views(fn() -> Vec<(String, Vec<blueprint::View>)>),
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

/// Points of one lap of a steady turn (a sweep step's path).
pub const LAP_POINTS: usize = 121;

/// Distance of the follow view's eye from the hull, m.
pub const FOLLOW_DISTANCE: f64 = 8.0;

/// The follow view's default eye, in the hull's frame ([`blueprint::Eye::follow`] at
/// [`FOLLOW_DISTANCE`]): the labels are placed for it.
#[must_use]
pub fn follow_eye() -> blueprint::Eye {
    blueprint::Eye::follow(FOLLOW_DISTANCE)
}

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
            fine_grid: None,
            soils: None,
            steps_logged: plots::Steps::default(),
            panel: if timeline == Timeline::SweepStep {
                PanelKind::Views(sweep_figures::views)
            } else {
                PanelKind::Plots
            },
            marks: Vec::new(),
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

    /// The layout; `fitted`: each plot's range and legend corner chosen from the run
    /// (known only at the end; the first layout leaves every plot to the viewer's fit).
    fn root(&self, fitted: bool) -> blueprint::Container {
        let hull = self.start.unwrap_or([0.0; 3]);
        let follow = follow_eye();
        let (lo, hi) = self
            .bounds
            .unwrap_or(([hull[0], hull[1]], [hull[0], hull[1]]));
        let top = blueprint::Eye::top(lo, hi, TOP_MIN_HALF);
        let panel = match &self.panel {
            PanelKind::Texts => blueprint::Panel::Texts,
            PanelKind::Views(f) => blueprint::Panel::Views(f()),
            PanelKind::Plots => blueprint::Panel::Plots(plots::tabs(
                fitted.then(|| (&self.steps_logged, self.start_up_end())),
                self.look.plot_radius_max,
            )),
        };
        blueprint::vehicle(&follow, &top, panel)
    }

    /// The first step after the start-up of a run (0 for sweeps and sessions).
    fn start_up_end(&self) -> usize {
        if self.timeline == Timeline::SimTime {
            self.steps_logged.start_up_end()
        } else {
            0
        }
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
        let (o, values) = log::step(&self.rec, model, &self.look, sol, &follow_eye())?;
        let centre = [0, 1].map(|k| sol.pose[k].round() as i64);
        if self.fine_grid != Some(centre) && model.heights().is_none() {
            log::fine_grid(&self.rec, model, centre)?;
            self.fine_grid = Some(centre);
        }
        log::soils(&self.rec, model, sol)?;
        let at = match self.timeline {
            Timeline::SimTime => sol.time,
            Timeline::SweepStep => sol.speed(),
            Timeline::Session => self.steps as f64,
        };
        self.steps_logged.push(at, values);
        if self.timeline == Timeline::SweepStep {
            // Each step's path: one lap of its steady turn.
            match crate::overlay::trail::steady_lap(model, sol, LAP_POINTS) {
                Some(lap) => {
                    log::lap(&self.rec, &lap)?;
                    for p in &lap {
                        self.include(*p);
                    }
                }
                None => self.rec.log(paths::STEADY_CIRCLE, &rerun::Clear::flat())?,
            }
        }
        if path && let Some(t) = &mut self.trajectory {
            t.extend(&self.rec, o.cg_ground)?;
        }
        self.include(o.cg_ground);
        for e in self.events.check(sol) {
            self.event(e)?;
        }
        if let (Some(c), Some(t)) = (sol.contact, model.terrain.as_deref()) {
            for j in Side::BOTH {
                let now = c.soils[j.index()];
                if self.soils.is_some_and(|last| last[j.index()] != now) {
                    self.event(events::Event::info(format!(
                        "{} track onto {}",
                        j.name(),
                        t.soil_name(usize::from(now))
                    )))?;
                }
            }
            self.soils = Some(c.soils);
        }
        if self.layout.is_none() {
            self.event(events::Event::info(format!(
                "recording starts; events: a track locks below {:.0} % of the mean track speed ({:.3} m/s here), reverses, loses contact at an end (least normal stress < 0), the track speeds cross; the model's validity flags; the total of rejected integrator steps; tripped criteria",
                100.0 * events::LOCK_FRACTION,
                self.events.lock_speed(sol) / events::LOCK_FRACTION
            )))?;
            self.start = Some(o.hull.center);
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

    /// Sends the layout again with the top view framing everything drawn and the plots'
    /// ranges chosen from the run (over a default layout that leaves them to the
    /// viewer's fit: a double-click on a plot shows all its data), then finishes.
    fn finish(&self) -> Result<usize, RecordError> {
        if self.timeline == Timeline::SweepStep {
            sweep_figures::log(&self.rec, &self.steps_logged, &self.marks)?;
        }
        if let Some(l) = &self.layout {
            l.replaced(self.root(true))
                .send_over_default(&self.rec, &self.root(false), 1)?;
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

    /// The recording holds one steady state: no plot on a time axis; the texts, with the
    /// state's table ([`paths::INFO_STATE`]), take the plots' place in the layout.
    pub fn one_state(&mut self) {
        self.core.panel = PanelKind::Texts;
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

    /// Marks, at the current step of a sweep, that `criterion` tripped at `speed` m/s
    /// (`governs`: it sets the limit): a marker in every figure of the sweep and in the
    /// speed plot.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the stream refuses data.
    pub fn mark_tripped(
        &mut self,
        criterion: &str,
        speed: f64,
        governs: bool,
    ) -> Result<(), RecordError> {
        self.core.marks.push(sweep_figures::Mark {
            criterion: criterion.into(),
            speed,
            governs,
        });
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

    /// How the plots' ranges were chosen, for the summary: from which time on (a
    /// start-up from rest is left out), the quantities shown over quantiles, and that a
    /// double-click shows all the data.
    #[must_use]
    pub fn plot_ranges_note(&self) -> String {
        let c = &self.core;
        let from = c.start_up_end();
        let start = match c.steps_logged.at.get(from) {
            Some(t) if from > 0 => format!(
                "from {t:.2} s on: the start-up before it (the hull running backward or sideways, beyond {:.0} deg of side slip, or a track running backward, in the run's first quarter) is left out",
                ranges::MAX_STARTUP_SLIP_DEG
            ),
            _ => "from the whole run".into(),
        };
        format!(
            "Plot ranges: chosen {start}; the turning radius and the steering ratio over their {:.0} % to {:.0} % quantiles; each with at least three labelled ticks at the viewer's default window. Double-click a plot to see all its data.",
            100.0 * plots::QUANTILE,
            100.0 * (1.0 - plots::QUANTILE)
        )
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
