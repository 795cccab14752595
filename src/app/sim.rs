//! The simulation the sandbox shows: the model, the drive controls, the last solution and
//! the transient run. Changed only by [`Sim::apply`] (commands) and [`Sim::tick`] (time),
//! both called from `App::logic`.

use std::path::{Path, PathBuf};

use super::command::{Command, Control, Mode, RATES};
use super::history::History;
use super::messages::Messages;
use crate::model::drive::{Drive, History as SpeedHistory};
use crate::model::steady::{self, Steady, SteadyDrive, SteadyError};
use crate::model::transient::{Integrator, TransientError, TransientOptions};
use crate::model::{Ground, Model, Solution, State, TensionRule, Turn};
use crate::overlay::Look;
use crate::overlay::trail;
use crate::scene::{Scene, SceneDrive, SceneError, TransientDrive};
use crate::units::System;

/// The default scene, built into the binary so that the sandbox starts from any folder.
pub const DEFAULT_SCENE: &str = include_str!("../../scenes/m113_redwood_7b.toml");
/// The name the default scene's messages carry.
pub const DEFAULT_SCENE_PATH: &str = "scenes/m113_redwood_7b.toml";
/// Simulated time of one "step", s.
pub const STEP_S: f64 = 0.05;
/// Longest real frame time turned into simulated time (a stalled frame does not jump), s.
/// Software rendering draws a frame in 0.1-0.3 s; the model costs well under 1 ms per
/// frame, so playback keeps real time up to this frame time.
pub const MAX_FRAME_S: f64 = 0.5;
/// Simulated time of the run kept for the scrubber, s (10 minutes; older samples are
/// dropped).
pub const SCRUB_KEEP_S: f64 = 600.0;

/// One kept moment of a transient run (for the scrubber and step back).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The state at that moment.
    pub state: State,
    /// Trail points up to it.
    trail_len: usize,
    /// Integrator steps taken and rejected up to it (the counts shown when scrubbed to it).
    counts: (usize, usize),
}
/// At most this many trail points are kept.
const MAX_TRAIL: usize = 20_000;

/// How the last solution was found.
#[derive(Clone, Debug, PartialEq)]
pub enum Convergence {
    /// A converged steady state.
    Steady {
        /// Newton iterations.
        iterations: usize,
        /// Scaled residual.
        residual: f64,
    },
    /// The steady solver did not converge; the best state is shown.
    NotConverged {
        /// Scaled residual of the best state.
        residual: f64,
        /// Iterations taken.
        iterations: usize,
    },
    /// A transient run's state.
    Transient {
        /// Accepted integrator steps so far.
        steps: usize,
        /// Rejected steps so far.
        rejected: usize,
    },
}

/// The transient run.
#[derive(Clone, Debug, PartialEq)]
pub struct Transient {
    /// Where the run starts (and `Reset` returns to).
    pub start: State,
    /// The current state.
    pub state: State,
    /// Time runs.
    pub playing: bool,
    /// Requested simulated seconds per real second.
    pub rate: f64,
    /// Measured simulated seconds per real second (smoothed), when playing.
    pub achieved_rate: Option<f64>,
    /// The scene's own track-speed histories drive the run (until a control is moved).
    pub scene_drive: bool,
}

/// Everything the sandbox simulates.
#[derive(Clone, Debug)]
pub struct Sim {
    /// Scene name (from the file).
    scene_name: String,
    /// Scene file (the default scene's name when built in).
    scene_path: PathBuf,
    /// The model in use (the scene's, with the current ground and tension rule).
    model: Model,
    /// Sizes and scales of the drawing.
    look: Look,
    /// Drive controls.
    control: Control,
    /// Steady or transient.
    mode: Mode,
    scene_drive: Option<TransientDrive>,
    /// Track speeds of the controls (for ratio controls, of their steady state), m/s.
    drive_speeds: [f64; 2],
    /// The last steady result (converged, or the best state), for continuation.
    steady: Option<Steady>,
    /// What is shown.
    solution: Solution,
    /// How `solution` was found.
    convergence: Convergence,
    /// The transient run.
    transient: Transient,
    /// CG path, world, m.
    trail: Vec<[f64; 3]>,
    /// Time histories (transient).
    history: History,
    /// Messages for the user (bad values, solver failures), in both systems of units; the
    /// state stays usable.
    warnings: Messages,
    /// Bumped whenever `solution` changes.
    revision: u64,
    /// Bumped by `App::replace_sim` whenever a new simulation replaces this one (caches
    /// key on generation and revision).
    generation: u64,
    /// The scene as loaded (or last saved): the base that "save as" writes over and the
    /// unsaved-changes marker compares with.
    scene: Scene,
    /// The controls the scene started with.
    scene_control: Control,
    /// The transient integrator, kept between frames (its step size and last step carry
    /// over); `None` until the next advance rebuilds it from the model, the drive and
    /// `transient.state` (after a command changed one of them).
    integrator: Option<Integrator<'static>>,
    /// Fields whose last value was refused, with the reason in SI and in US units (marked
    /// in their panels).
    refusals: Vec<(&'static str, String, String)>,
    /// The system of units the user works in (set by the app each frame): what an edit is
    /// recorded in.
    units: System,
    /// Scene keys (or key prefixes, `drive.`) edited here and the system of units shown
    /// then, the newest last: "save as" writes an edited value in that system.
    edit_units: Vec<(String, System)>,
    /// Length of a run (the scene's `drive.duration`, or its Fourier period), s: a run
    /// stops there, as `simulate` does; `None` runs on.
    duration: Option<f64>,
    /// The kept moments of the run (the last [`SCRUB_KEEP_S`] of simulated time).
    samples: Vec<Sample>,
    /// The scene's `[uncertainty]` (about the scene's values; [`Sim::uncertainty`] moves it
    /// to the current model).
    uncertainty: crate::uncertainty::Uncertainty,
    /// Where the current drive began in the run: the state, the drive and the model's
    /// parameters then (the fan of sample paths starts here); `None` until the run's
    /// first advance.
    anchor: Option<Anchor>,
    /// The sample shown while scrubbed back (`None`: the live end of the run).
    scrub: Option<usize>,
    /// The vehicle and soil sections picked from the library since the scene was loaded
    /// (`use = <file>` with its values inherited): what "save as" writes in place of the
    /// scene's own.
    picks: Picks,
}

/// The library files picked in the sandbox ([`Command::UseLibrary`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Picks {
    /// The picked `[vehicle]`: `use = <file>`, the file's values inherited.
    pub vehicle: Option<crate::scene::spec::VehicleSpec>,
    /// The picked `[soil]`.
    pub soil: Option<crate::scene::spec::SoilSpec>,
    /// The `[ground]` with the soils chosen for the tracks and patches
    /// ([`Command::EditGround`]).
    pub ground: Option<crate::scene::spec::GroundSpec>,
}

/// Where the drive of a transient run last changed (the fan of sample paths starts there).
#[derive(Clone, Debug, PartialEq)]
pub struct Anchor {
    /// The state then.
    pub state: State,
    /// The drive from then on.
    pub drive: Drive,
    /// The model's parameters from then on.
    pub params: crate::model::Parameters,
}

/// Options of the sandbox's transient runs (the defaults with a per-frame step budget).
#[must_use]
pub fn transient_options() -> TransientOptions {
    TransientOptions {
        max_steps: 20_000,
        ..TransientOptions::default()
    }
}

fn finite(sol: &Solution) -> bool {
    sol.velocity
        .iter()
        .chain(sol.pose.iter())
        .all(|v| v.is_finite())
        && sol.yaw_rate.is_finite()
        && sol
            .tracks
            .iter()
            .all(|t| t.power.is_finite() && t.tension.is_finite() && t.normal_load.is_finite())
}

/// Why a scene did not become a simulation.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The scene does not read or compile: the scene's own error, placed at its file,
    /// line, column and field.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// A radius scene whose turn has no steady state at all (the solver's message).
    #[error("{0}")]
    NoSteadyState(String),
}

impl LoadError {
    /// The dotted field the error concerns, if any (`vehicle.weight`).
    #[must_use]
    pub fn field(&self) -> Option<&str> {
        match self {
            Self::Scene(e) => e.field.as_deref(),
            Self::NoSteadyState(_) => Some("drive.radius"),
        }
    }
}

impl Sim {
    /// The built-in default scene.
    ///
    /// # Errors
    /// Only if the built-in scene does not load (a test checks that it does).
    pub fn default_scene() -> Result<Self, LoadError> {
        let scene = Scene::parse(DEFAULT_SCENE, Path::new(DEFAULT_SCENE_PATH), &[])?;
        Self::from_scene(&scene, PathBuf::from(DEFAULT_SCENE_PATH))
    }

    /// A scene file.
    ///
    /// # Errors
    /// The scene's own error (file, line, column, field).
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        let scene = Scene::load(path, &[])?;
        Self::from_scene(&scene, path.to_path_buf())
    }

    /// A parsed scene: steady scenes open in steady mode at their drive (a radius scene at
    /// the track speeds of its turn), transient scenes in transient mode, paused at their
    /// start, driven by their own histories.
    ///
    /// # Errors
    /// The scene does not compile, or a radius scene has no steady state at all.
    #[expect(
        clippy::too_many_lines,
        reason = "every field of a new simulation set once, from the scene, in one place"
    )]
    pub fn from_scene(scene: &Scene, path: PathBuf) -> Result<Self, LoadError> {
        let c = scene.compile()?;
        let (duration, uncertainty) = (
            c.duration.filter(|d| d.is_finite() && *d > 0.0),
            c.uncertainty,
        );
        let model = c.model;
        let mut seed = None;
        let (control, mode, scene_drive) = match &c.drive {
            SceneDrive::Steady(SteadyDrive::Tracks { left, right }) => (
                Control::Tracks {
                    left: *left,
                    right: *right,
                },
                Mode::Steady,
                None,
            ),
            SceneDrive::Steady(SteadyDrive::Ratio { ratio, speed, turn }) => (
                Control::Ratio {
                    ratio: *ratio,
                    speed: *speed,
                    turn: *turn,
                },
                Mode::Steady,
                None,
            ),
            SceneDrive::Steady(
                d @ SteadyDrive::Radius {
                    radius,
                    speed,
                    turn,
                },
            ) => {
                // A radius with no steady state at all is refused here; a converged one
                // is where the first solve continues from.
                match steady::solve(&model, d, None) {
                    Ok(s) => seed = Some(s),
                    Err(e) => {
                        e.best()
                            .ok_or_else(|| LoadError::NoSteadyState(e.to_string()))?;
                    }
                }
                (
                    Control::Radius {
                        radius: *radius,
                        speed: *speed,
                        turn: *turn,
                    },
                    Mode::Steady,
                    None,
                )
            }
            SceneDrive::Transient(td) => {
                let [left, right] = td.drive.speeds(td.initial.time);
                (
                    Control::Tracks { left, right },
                    Mode::Transient,
                    Some(td.clone()),
                )
            }
        };
        // A transient scene without `drive.initial_speed` starts in the steady state of its
        // starting track speeds (the given state when that has none).
        let start = scene_drive.as_ref().map_or_else(State::default, |t| {
            t.initial_state(&model).unwrap_or(t.initial)
        });
        let mut sim = Self {
            scene_name: scene.spec.name.clone(),
            scene_path: path,
            look: Look::for_model(&model),
            model,
            control,
            mode: Mode::Steady,
            scene_drive,
            drive_speeds: [0.0; 2],
            steady: seed,
            solution: Solution::default(),
            convergence: Convergence::Steady {
                iterations: 0,
                residual: 0.0,
            },
            transient: Transient {
                start,
                state: start,
                playing: false,
                rate: 1.0,
                achieved_rate: None,
                scene_drive: false,
            },
            trail: Vec::new(),
            history: History::default(),
            warnings: Messages::default(),
            revision: 0,
            generation: 0,
            scene: scene.clone(),
            scene_control: control,
            integrator: None,
            refusals: Vec::new(),
            units: System::Si,
            edit_units: Vec::new(),
            duration,
            samples: Vec::new(),
            scrub: None,
            uncertainty,
            anchor: None,
            picks: Picks::default(),
        };
        sim.solve_steady();
        if mode == Mode::Transient {
            sim.transient.scene_drive = true;
            sim.enter_transient();
        }
        Ok(sim)
    }

    /// Adds a message for the user (once), the same in both systems of units.
    pub(crate) fn warn(&mut self, message: impl Into<String>) {
        let m = message.into();
        self.warnings.push(m.clone(), m);
    }

    /// Adds a message that carries quantities: `si` in SI, `us` in US units.
    pub(crate) fn warn_in(&mut self, si: String, us: String) {
        self.warnings.push(si, us);
    }

    /// The scene's `[uncertainty]` about the current model's values (an edited value moves
    /// the centre of its distribution, as `--set` does): `None` when the scene declares
    /// nothing, `Some(Err)` when the declaration no longer fits the edited values (e.g. a
    /// declared range that excludes the value).
    #[must_use]
    pub fn uncertainty(
        &self,
    ) -> Option<Result<crate::uncertainty::Uncertainty, crate::uncertainty::UncertaintyError>> {
        if self.uncertainty.entries().is_empty() {
            return None;
        }
        Some(self.uncertainty.about(&self.model.parameters()))
    }

    /// Where the current drive of the transient run began (state, drive, parameters).
    #[must_use]
    pub fn anchor(&self) -> Option<&Anchor> {
        self.anchor.as_ref()
    }

    /// Scene name (from the file).
    #[must_use]
    pub fn scene_name(&self) -> &str {
        &self.scene_name
    }

    /// Scene file (the default scene's name when built in).
    #[must_use]
    pub fn scene_path(&self) -> &Path {
        &self.scene_path
    }

    /// The model in use (the scene's, with the current ground and tension rule).
    #[must_use]
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Sizes and scales of the drawing.
    #[must_use]
    pub fn look(&self) -> &Look {
        &self.look
    }

    /// Drive controls.
    #[must_use]
    pub fn control(&self) -> Control {
        self.control
    }

    /// Steady or transient.
    #[must_use]
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Track speeds of the controls (for ratio controls, of their steady state), m/s.
    #[must_use]
    pub fn drive_speeds(&self) -> [f64; 2] {
        self.drive_speeds
    }

    /// The last steady result (converged, or the best state), for continuation.
    #[must_use]
    pub fn steady(&self) -> Option<&Steady> {
        self.steady.as_ref()
    }

    /// What is shown.
    #[must_use]
    pub fn solution(&self) -> &Solution {
        &self.solution
    }

    /// When the state shown is the first instant of a run from a given state (a scene's
    /// `drive.initial_speed`: from rest, not in equilibrium), how the run started ("from
    /// rest"); `None` otherwise (a run from a steady state starts in equilibrium).
    #[must_use]
    pub fn at_given_start(&self) -> Option<String> {
        let given = matches!(&self.scene_drive, Some(t) if self.transient.scene_drive
            && t.start == crate::model::transient::Start::Given);
        // The start's time (the state there carries the solved tensions, not the given ones).
        let at_start = self.transient.state.time == self.transient.start.time;
        (self.mode == Mode::Transient && given && at_start)
            .then(|| crate::model::transient::Start::Given.describe(&self.transient.start))
    }

    /// How the solution shown was found.
    #[must_use]
    pub fn convergence(&self) -> &Convergence {
        &self.convergence
    }

    /// The transient run.
    #[must_use]
    pub fn transient(&self) -> &Transient {
        &self.transient
    }

    /// CG path, world, m.
    #[must_use]
    pub fn trail(&self) -> &[[f64; 3]] {
        match self.scrub.and_then(|i| self.samples.get(i)) {
            Some(s) => &self.trail[..s.trail_len.min(self.trail.len())],
            None => &self.trail,
        }
    }

    /// Length of a run, s (the scene's), if it has one.
    #[must_use]
    pub fn duration(&self) -> Option<f64> {
        self.duration
    }

    /// The end time of the run, s (start + duration), if it has one.
    #[must_use]
    pub fn end_time(&self) -> Option<f64> {
        self.duration.map(|d| self.transient.start.time + d)
    }

    /// The kept moments of the run (the scrubber's range).
    #[must_use]
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// The sample shown while scrubbed back, `None` at the live end.
    #[must_use]
    pub fn scrubbed(&self) -> Option<usize> {
        self.scrub
    }

    /// Time histories (transient).
    #[must_use]
    pub fn history(&self) -> &History {
        &self.history
    }

    /// Messages for the user (bad values, solver failures), in SI; the state stays usable.
    #[must_use]
    pub fn warnings(&self) -> &[String] {
        self.warnings.si()
    }

    /// The messages with their quantities in `system`'s units (the status line).
    #[must_use]
    pub fn messages(&self, system: System) -> &[String] {
        self.warnings.shown(system)
    }

    /// Bumped whenever the solution changes.
    #[must_use]
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Which simulation this is since the app started (`App::replace_sim` counts).
    #[must_use]
    pub fn generation(&self) -> u64 {
        self.generation
    }

    pub(crate) fn set_generation(&mut self, g: u64) {
        self.generation = g;
    }

    /// The scene as loaded (or last saved): the base that "save as" writes over and the
    /// unsaved-changes marker compares with.
    #[must_use]
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The controls the scene started with.
    #[must_use]
    pub fn scene_control(&self) -> Control {
        self.scene_control
    }

    /// The library files picked since the scene was loaded.
    #[must_use]
    pub fn picks(&self) -> &Picks {
        &self.picks
    }

    /// The library file the vehicle (`vehicle`) or the soil (`soil`) comes from now: the
    /// one picked, or the scene's own `use`.
    #[must_use]
    pub fn library_use(&self, section: &str) -> Option<&str> {
        match section {
            "vehicle" => self
                .picks
                .vehicle
                .as_ref()
                .map_or(self.scene.spec.vehicle.text("use"), |v| v.text("use")),
            "soil" => self
                .picks
                .soil
                .as_ref()
                .map_or(self.scene.spec.soil.text("use"), |v| v.text("use")),
            _ => None,
        }
    }

    /// Takes the vehicle or the soil of library file `path` (a soil brings its
    /// shear-box correction: off for a Mohr-Coulomb soil, as its scene would have it).
    fn use_library(&mut self, path: &str) {
        let entry = match crate::scene::library::entry(path) {
            Ok(e) => e,
            Err(e) => {
                self.warn(format!("not taken: {e}"));
                return;
            }
        };
        let from = &entry.compiled.model;
        let m = match entry.kind {
            crate::scene::library::Kind::Vehicle => self.model.with_vehicle(from.vehicle.clone()),
            crate::scene::library::Kind::Soil => {
                let options = crate::model::Options {
                    shear_box_correction: from.options.shear_box_correction,
                    ..self.model.options.clone()
                };
                self.model
                    .with_options(options)
                    .and_then(|m| m.with_soil(from.soil.clone()))
            }
        };
        match m {
            Ok(m) => {
                match entry.kind {
                    crate::scene::library::Kind::Vehicle => {
                        self.picks.vehicle = Some(entry.spec.vehicle);
                    }
                    crate::scene::library::Kind::Soil => {
                        self.picks.soil = Some(entry.spec.soil);
                    }
                }
                self.clear_refusals(|_| true);
                self.set_model(m);
            }
            Err(e) => self.refuse_in(e.field, e.message(), e.message_in(System::Us)),
        }
    }

    /// Applies a change of the ground that varies ([`Command::EditGround`]): the scene's
    /// `[ground]` edited and its terrain compiled again, the rest of the model kept. A
    /// change the scene cannot take (an unknown soil, a missing heightfield file) is
    /// refused with the compiler's message and changes nothing.
    fn edit_ground(&mut self, edit: &super::command::GroundEdit) {
        let mut ground = self
            .picks
            .ground
            .clone()
            .unwrap_or_else(|| self.scene.spec.ground.clone());
        if let Err(e) = super::ground_edit::apply(&mut ground, edit) {
            self.warn(format!("not taken: {e}"));
            return;
        }
        let mut scene = self.scene.clone();
        scene.spec.ground = ground.clone();
        let compiled = match scene.compile() {
            Ok(c) => c,
            Err(e) => {
                self.warn(format!("not taken: {e}"));
                return;
            }
        };
        // The plane's slope is the scene's after a heightfield change (a heightfield has
        // none); other edits keep the slope set here.
        let plane = match edit {
            super::command::GroundEdit::Heightfield(_) => compiled.model.ground.clone(),
            _ => self.model.ground.clone(),
        };
        let m = self
            .model
            .clone()
            .with_ground(plane)
            .and_then(|m| m.with_track_soils(compiled.model.track_soils.clone()))
            .and_then(|m| m.with_terrain(compiled.model.terrain.clone()));
        match m {
            Ok(m) => {
                self.picks.ground = Some(ground);
                for n in compiled.notes {
                    self.warn(n);
                }
                self.set_model(m);
            }
            Err(e) => self.warn(format!("not taken: {}", e.message())),
        }
    }

    /// Stops time (an undone state is shown paused).
    pub(crate) fn pause(&mut self) {
        self.transient.playing = false;
        self.transient.achieved_rate = None;
    }

    /// Folds a measured simulated-per-real-time rate into the smoothed one shown.
    pub(crate) fn measured_rate(&mut self, r: f64) {
        let a = &mut self.transient.achieved_rate;
        *a = Some(a.map_or(r, |old| 0.9 * old + 0.1 * r));
    }

    /// Uses `rate` simulated seconds per real second (a reloaded scene keeps the rate the
    /// user chose).
    pub(crate) fn keep_rate(&mut self, rate: f64) {
        self.transient.rate = rate;
    }

    /// The setup was saved as `scene` in `path`: it becomes the scene compared with (and
    /// watched); a steady setup's controls become the scene's.
    pub(crate) fn saved_as(&mut self, scene: Scene, path: PathBuf, scene_drive_active: bool) {
        self.scene = scene;
        self.scene_path = path;
        self.scene_name.clone_from(&self.scene.spec.name);
        if !scene_drive_active {
            self.scene_control = self.control;
        }
    }

    /// The current ground (slope and heading).
    #[must_use]
    pub fn ground(&self) -> &Ground {
        &self.model.ground
    }

    /// Sets the system of units the user works in: later edits are recorded in it.
    pub fn set_units(&mut self, units: System) {
        self.units = units;
    }

    /// The system of units scene key `key` was last edited in here, if it was.
    #[must_use]
    pub fn edit_system(&self, key: &str) -> Option<System> {
        self.edit_units
            .iter()
            .rev()
            .find(|(k, _)| key == k || (k.ends_with('.') && key.starts_with(k.as_str())))
            .map(|(_, u)| *u)
    }

    /// Records that the keys under `key` (a key, or a prefix ending in `.`) were edited in
    /// the current system of units.
    fn note_edit(&mut self, key: &str) {
        self.edit_units.retain(|(k, _)| k != key);
        self.edit_units.push((key.to_owned(), self.units));
    }

    /// Applies one command.
    #[expect(
        clippy::too_many_lines,
        reason = "one match arm per command; the arms are the list of what a command does"
    )]
    pub fn apply(&mut self, cmd: Command) {
        let edited = match &cmd {
            Command::SetControl(_) => Some("drive."),
            Command::SetGround { .. } => Some("ground."),
            Command::SetTension(_) | Command::SetOptions(_) => Some("solver."),
            Command::SetSoil(_) => Some("soil."),
            Command::SetVehicle(_) => Some("vehicle."),
            Command::SetParam { key, .. } => Some(*key),
            _ => None,
        };
        if let Some(k) = edited {
            self.note_edit(k);
        }
        match cmd {
            Command::SetControl(c) => self.set_control(c),
            Command::SetGround {
                slope_rad,
                heading_rad,
            } => {
                let ground = Ground {
                    slope: slope_rad,
                    aspect: heading_rad,
                };
                match self.model.with_ground(ground) {
                    Ok(m) => self.set_model(m),
                    Err(e) => self.refuse_in(e.field, e.message(), e.message_in(System::Us)),
                }
            }
            Command::SetTension(rule) => {
                let opts = crate::model::Options {
                    tension: rule,
                    ..self.model.options.clone()
                };
                match self.model.with_options(opts) {
                    Ok(m) => self.set_model(m),
                    Err(e) => self.refuse_in(e.field, e.message(), e.message_in(System::Us)),
                }
            }
            Command::SetMode(Mode::Steady) => {
                self.mode = Mode::Steady;
                self.transient.playing = false;
                self.transient.achieved_rate = None;
                self.solve_steady();
            }
            Command::SetMode(Mode::Transient) => {
                if self.mode != Mode::Transient {
                    self.enter_transient();
                }
            }
            Command::Play => {
                if self.mode == Mode::Transient {
                    if self.at_end() {
                        // A run that reached its duration starts again.
                        self.restart_transient();
                    }
                    self.transient.playing = true;
                }
            }
            Command::Seek(t) => self.seek(t),
            Command::StepBack => {
                if self.mode == Mode::Transient {
                    self.transient.playing = false;
                    self.transient.achieved_rate = None;
                    self.seek(self.time() - STEP_S);
                }
            }
            // The app's own (undo, the discard prompt); nothing for the simulation.
            Command::Undo | Command::Redo | Command::ConfirmLoad | Command::CancelLoad => {}
            Command::Pause => {
                self.transient.playing = false;
                self.transient.achieved_rate = None;
            }
            Command::Step => {
                if self.mode == Mode::Transient {
                    self.transient.playing = false;
                    self.transient.achieved_rate = None;
                    if !self.at_end() {
                        self.advance(STEP_S);
                    }
                }
            }
            Command::Reset => {
                if self.mode == Mode::Transient {
                    self.transient.playing = false;
                    self.restart_transient();
                }
            }
            Command::SetRate(r) => {
                if RATES.contains(&r) {
                    self.transient.rate = r;
                } else {
                    self.warn(format!("refused: rate {r} (offered: {RATES:?})"));
                }
            }
            Command::LoadScene(path) => match Self::load(&path) {
                Ok(s) => *self = s,
                Err(e) => self.not_loaded(&e, "scene not loaded"),
            },
            Command::LoadDefaultScene => match Self::default_scene() {
                Ok(s) => *self = s,
                Err(e) => self.not_loaded(&e, "scene not loaded"),
            },
            Command::DismissWarnings => {
                self.warnings.clear();
                self.refusals.clear();
            }
            Command::SetSoil(soil) => {
                let m = self.model.with_soil(soil);
                if self.rebuild(m) {
                    self.clear_refusals(|_| true);
                }
            }
            Command::SetVehicle(vehicle) => {
                let m = self.model.with_vehicle(vehicle);
                if self.rebuild(m) {
                    self.clear_refusals(|_| true);
                }
            }
            Command::UseLibrary(path) => self.use_library(&path),
            Command::EditGround(edit) => self.edit_ground(&edit),
            Command::SetOptions(options) => {
                let m = self.model.with_options(options);
                if self.rebuild(m) {
                    self.clear_refusals(|_| true);
                }
            }
            Command::SetParam { key, value } => {
                let mut p = self.model.parameters();
                if p.set(key, value) {
                    if self.rebuild(Model::from_parameters(p)) {
                        self.clear_refusals(|k| k == key);
                    }
                } else {
                    self.warn(format!("refused: {key}: not a parameter"));
                }
            }
            Command::Refuse { key, reason } => self.refuse(key, reason),
            Command::ClearRefusal(key) => self.clear_refusals(|k| k == key),
            Command::Warn(w) => self.warn(w),
        }
    }

    /// A scene that did not load: warns "`what`: error" and, when the error names a
    /// parameter, marks that field in its panel with the scene's message (file, line).
    pub(crate) fn not_loaded(&mut self, e: &LoadError, what: &str) {
        self.warn(format!("{what}: {e}"));
        let key = e.field().and_then(crate::model::registry::key);
        if let Some(key) = key {
            let m = e.to_string();
            self.mark(key, m.clone(), m);
        }
    }

    fn mark(&mut self, key: &'static str, si: String, us: String) {
        self.refusals.retain(|(k, ..)| *k != key);
        self.refusals.push((key, si, us));
    }

    /// Unmarks the refused fields whose key satisfies `cleared` (a good value was set) and
    /// drops their "refused: key: ..." messages with them, so that a corrected field leaves
    /// no stale refusal in the status line.
    fn clear_refusals(&mut self, cleared: impl Fn(&str) -> bool) {
        let gone: Vec<&'static str> = self
            .refusals
            .iter()
            .filter(|(k, ..)| cleared(k))
            .map(|(k, ..)| *k)
            .collect();
        if gone.is_empty() {
            return;
        }
        self.refusals.retain(|(k, ..)| !cleared(k));
        self.warnings.retain(|w| {
            !gone.iter().any(|k| {
                w.strip_prefix("refused: ")
                    .is_some_and(|r| r.starts_with(&format!("{k}:")))
            })
        });
    }

    /// Warns "refused: key: reason" and marks the field `key` until it is set again (a
    /// reason without quantities, or in the units it was typed in).
    fn refuse(&mut self, key: &'static str, reason: String) {
        self.refuse_in(key, reason.clone(), reason);
    }

    /// [`Self::refuse`] with the reason in SI (`si`) and in US units (`us`).
    fn refuse_in(&mut self, key: &'static str, si: String, us: String) {
        self.warn_in(
            format!("refused: {key}: {si}"),
            format!("refused: {key}: {us}"),
        );
        self.mark(key, si, us);
    }

    /// Why the last value given for parameter `key` was refused, while it is marked (SI).
    #[must_use]
    pub fn refusal(&self, key: &str) -> Option<&str> {
        self.refusal_in(key, System::Si)
    }

    /// [`Self::refusal`] with its quantities in `system`'s units.
    #[must_use]
    pub fn refusal_in(&self, key: &str, system: System) -> Option<&str> {
        self.refusals
            .iter()
            .find(|(k, ..)| *k == key)
            .map(|(_, si, us)| match system {
                System::Si => si.as_str(),
                System::Us => us.as_str(),
            })
    }

    /// Uses a rebuilt model, or keeps the last good one, says which field was refused and
    /// why ("refused: soil.a: -1 Pa is out of range: must be > 0 Pa") and marks it. A
    /// transient run shows the current state under the new model at once (paused or not).
    /// Whether the model was accepted.
    fn rebuild(&mut self, m: Result<Model, crate::model::ParamError>) -> bool {
        match m {
            Ok(m) => {
                self.set_model(m);
                if self.mode == Mode::Transient {
                    self.advance(0.0);
                }
                true
            }
            Err(e) => {
                self.refuse_in(e.field, e.message(), e.message_in(System::Us));
                false
            }
        }
    }

    fn set_control(&mut self, c: Control) {
        if let Err(e) = c.validate() {
            self.refuse_in(e.key, e.text_in(System::Si), e.text_in(System::Us));
            return;
        }
        // The radii a scene file accepts (so that "save as" writes a scene that loads).
        if let Control::Radius { radius, .. } = c
            && let Err(e) = crate::model::limits::check_radius(&self.model, radius)
        {
            let us = crate::model::limits::radius_refusal(&self.model, radius, System::Us);
            self.refuse_in("drive.radius", e, us);
            return;
        }
        self.commit_scrub();
        self.clear_refusals(|k| k.starts_with("drive."));
        self.control = c;
        self.transient.scene_drive = false;
        self.integrator = None;
        self.solve_steady();
    }

    fn set_model(&mut self, m: Model) {
        self.commit_scrub();
        self.clear_refusals(|k| k.starts_with("ground."));
        self.look = Look::for_model(&m);
        self.model = m;
        self.integrator = None;
        self.solve_steady();
    }

    /// Solves the steady state of the controls from the last one (continuation); shows it
    /// in steady mode. A failure keeps the best state (or the last good one) and says so.
    fn solve_steady(&mut self) {
        if let Control::Tracks { left, right } = self.control {
            self.drive_speeds = [left, right];
        }
        let drive = self.control;
        let start = self.steady.as_ref().map(|s| &s.solution);
        // On a terrain: the steady state on the plane and soils under the vehicle where a
        // run starts (docs/model.md section 14), shown standing there.
        let local = self
            .model
            .terrain
            .is_some()
            .then(|| crate::model::transient::local_model(&self.model, [0.0; 3]).ok())
            .flatten();
        let solved =
            steady::solve(local.as_ref().unwrap_or(&self.model), &drive, start).map(|mut s| {
                s.solution.contact =
                    crate::model::transient::contact_at(&self.model, s.solution.pose);
                s
            });
        let (sol, conv, keep) = match solved {
            Ok(s) => {
                let c = Convergence::Steady {
                    iterations: s.iterations,
                    residual: s.residual,
                };
                (s.solution.clone(), c, Some(s))
            }
            Err(SteadyError::NotConverged(n)) if finite(&n.best.solution) => {
                let c = Convergence::NotConverged {
                    residual: n.residual,
                    iterations: n.iterations,
                };
                (n.best.solution, c, None)
            }
            Err(e) => {
                self.warn(format!("no steady state shown: {e}"));
                return;
            }
        };
        // A state that did not converge is shown but not continued from.
        self.steady = keep;
        self.drive_speeds = [sol.tracks[0].speed, sol.tracks[1].speed];
        if self.mode == Mode::Steady {
            self.trail = trail::steady_trail(&self.model, &sol, 6.0, 80);
            self.solution = sol;
            self.convergence = conv;
            self.revision += 1;
        } else if let Convergence::NotConverged { residual, .. } = conv {
            self.warn(format!(
                "the steady state of these controls did not converge (residual {residual:.2e}); its best track speeds drive the run"
            ));
        }
    }

    /// The track-speed histories of the run: the scene's, or constant at the controls.
    #[must_use]
    pub fn drive(&self) -> Drive {
        match &self.scene_drive {
            Some(t) if self.transient.scene_drive => t.drive.clone(),
            _ => Drive {
                tracks: self.drive_speeds.map(SpeedHistory::Constant),
            },
        }
    }

    /// Starts a transient run: a transient scene from its initial state, otherwise from
    /// the steady state shown (the vehicle is in its turn; moving a control then shows
    /// how it gets to the next one).
    fn enter_transient(&mut self) {
        self.mode = Mode::Transient;
        self.transient.start = match &self.scene_drive {
            Some(t) if self.transient.scene_drive => {
                t.initial_state(&self.model).unwrap_or(t.initial)
            }
            _ => State::of_steady(&self.solution, 0.0),
        };
        self.restart_transient();
    }

    fn restart_transient(&mut self) {
        self.scrub = None;
        self.anchor = None;
        self.samples.clear();
        self.integrator = None;
        self.transient.state = self.transient.start;
        self.transient.achieved_rate = None;
        self.history.clear();
        self.trail.clear();
        self.convergence = Convergence::Transient {
            steps: 0,
            rejected: 0,
        };
        // The solution at the start (consistent accelerations and tensions).
        self.advance(0.0);
    }

    /// Advances the run by `dt` simulated seconds with the kept integrator (rebuilt first
    /// when a command changed the model, the drive or the state). A failure pauses the run,
    /// keeps the last good state and says why.
    fn advance(&mut self, dt: f64) {
        self.commit_scrub();
        let mut dt = dt;
        if let Some(end) = self.end_time() {
            dt = dt.min(end - self.transient.state.time).max(0.0);
        }
        let stale = self
            .integrator
            .as_ref()
            .is_none_or(|i| i.state() != self.transient.state);
        if stale {
            match Integrator::owned(
                self.model.clone(),
                self.drive(),
                &self.transient.state,
                transient_options(),
            ) {
                Ok(i) => {
                    let params = self.model.parameters();
                    let drive = self.drive();
                    if self
                        .anchor
                        .as_ref()
                        .is_none_or(|a| a.drive != drive || a.params != params)
                    {
                        self.anchor = Some(Anchor {
                            state: self.transient.state,
                            drive,
                            params,
                        });
                    }
                    self.integrator = Some(i);
                }
                Err(e) => {
                    self.integrator = None;
                    self.transient.playing = false;
                    if let TransientError::NoSolution { state, .. } = &e {
                        self.transient.state = **state;
                    }
                    self.warn(format!("run paused: {e}"));
                    return;
                }
            }
        }
        let Some(i) = self.integrator.as_mut() else {
            return;
        };
        let (steps0, rejected0) = (i.steps, i.rejected);
        let result = i.advance_to(i.time() + dt);
        let (next, steps, rejected) = (i.state(), i.steps - steps0, i.rejected - rejected0);
        let sol = result.map(|()| i.solution());
        match sol {
            Ok(sol) if finite(&sol) => {
                self.transient.state = next;
                if let Convergence::Transient {
                    steps: s,
                    rejected: r,
                } = &mut self.convergence
                {
                    *s += steps;
                    *r += rejected;
                }
                let p = trail::ground_point(&self.model, &sol);
                if self
                    .trail
                    .last()
                    .is_none_or(|q| (p[0] - q[0]).hypot(p[1] - q[1]) > 0.05)
                {
                    self.trail.push(p);
                    if self.trail.len() > MAX_TRAIL {
                        self.trail.drain(..MAX_TRAIL / 10);
                    }
                }
                self.history
                    .push(&self.model, &sol, self.look.plot_radius_max);
                self.keep_sample(next);
                self.solution = sol;
                self.revision += 1;
                if self.at_end() && self.transient.playing {
                    self.transient.playing = false;
                    self.transient.achieved_rate = None;
                }
            }
            Ok(_) => {
                self.integrator = None;
                self.transient.playing = false;
                self.warn("the run produced a non-finite state; paused at the last good one");
            }
            Err(e) => {
                // The integrator keeps its last good state; continue from there with a
                // fresh one (first step size again).
                self.integrator = None;
                self.transient.playing = false;
                self.transient.state = next;
                self.warn(format!("run paused: {e}"));
            }
        }
    }

    /// Whether the run reached its duration (a run without one never does).
    #[must_use]
    pub fn at_end(&self) -> bool {
        self.mode == Mode::Transient
            && self
                .end_time()
                .is_some_and(|end| self.transient.state.time >= end - 1e-9)
    }

    /// Keeps `state` for the scrubber (drops what is older than [`SCRUB_KEEP_S`]).
    fn keep_sample(&mut self, state: State) {
        if self
            .samples
            .last()
            .is_some_and(|s| s.state.time >= state.time)
        {
            return;
        }
        let counts = match self.convergence {
            Convergence::Transient { steps, rejected } => (steps, rejected),
            _ => (0, 0),
        };
        self.samples.push(Sample {
            state,
            trail_len: self.trail.len(),
            counts,
        });
        let oldest = state.time - SCRUB_KEEP_S;
        let drop = self
            .samples
            .iter()
            .take_while(|s| s.state.time < oldest)
            .count();
        if drop > self.samples.len() / 10 {
            self.samples.drain(..drop);
        }
    }

    /// Shows the run at the kept sample nearest before `t` (s), paused.
    fn seek(&mut self, t: f64) {
        if self.mode != Mode::Transient || self.samples.is_empty() {
            return;
        }
        let i = self
            .samples
            .iter()
            .rposition(|s| s.state.time <= t + 1e-9)
            .unwrap_or(0);
        let Sample { state, counts, .. } = self.samples[i];
        match Integrator::owned(
            self.model.clone(),
            self.drive(),
            &state,
            transient_options(),
        ) {
            Ok(integ) => {
                self.transient.playing = false;
                self.transient.achieved_rate = None;
                self.solution = integ.solution();
                self.transient.state = state;
                self.integrator = Some(integ);
                self.revision += 1;
                self.scrub = (i + 1 < self.samples.len()).then_some(i);
                // The steps taken up to the moment shown, not the run's total.
                self.convergence = Convergence::Transient {
                    steps: counts.0,
                    rejected: counts.1,
                };
            }
            Err(e) => self.warn(format!("cannot show t = {t:.2} s: {e}")),
        }
    }

    /// Continuing from a scrubbed-back moment: the later part of the run is discarded.
    fn commit_scrub(&mut self) {
        let Some(i) = self.scrub.take() else {
            return;
        };
        let Some(s) = self.samples.get(i).copied() else {
            return;
        };
        self.samples.truncate(i + 1);
        self.trail.truncate(s.trail_len);
        self.history.truncate_after(s.state.time);
    }

    /// Lets `frame_s` real seconds pass: a playing run advances by `frame_s x rate`
    /// (`frame_s` capped at [`MAX_FRAME_S`]).
    pub fn tick(&mut self, frame_s: f64) {
        if self.mode == Mode::Transient && self.transient.playing && frame_s > 0.0 {
            self.advance(frame_s.min(MAX_FRAME_S) * self.transient.rate);
        }
    }

    /// Simulated time, s.
    #[must_use]
    pub fn time(&self) -> f64 {
        match self.mode {
            Mode::Steady => 0.0,
            Mode::Transient => self.transient.state.time,
        }
    }

    /// The controls' turn direction (for the ratio and radius controls).
    #[must_use]
    pub fn turn(&self) -> Turn {
        match self.control {
            Control::Ratio { turn, .. } | Control::Radius { turn, .. } => turn,
            Control::Tracks { .. } => {
                if self.solution.yaw_rate > 0.0 {
                    Turn::Left
                } else {
                    Turn::Right
                }
            }
        }
    }

    /// The tension rule in use.
    #[must_use]
    pub fn tension(&self) -> TensionRule {
        self.model.options.tension
    }
}
