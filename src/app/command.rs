//! What the user asked for: the UI (and the tests) push [`Command`]s, and
//! [`Sim::apply`](super::sim::Sim::apply) runs them in `App::logic`, between frames. Widget
//! code never touches the simulation.

use std::path::PathBuf;

use crate::model::steady::SteadyDrive;
use crate::model::{Options, Soil, TensionRule, Vehicle};

/// One change of the ground that varies ([`Command::EditGround`]).
#[derive(Clone, Debug, PartialEq)]
pub enum GroundEdit {
    /// Put the scene's soil (a `[soils.NAME]`; `""`: `[soil]`, tracks only) at a place.
    Soil {
        /// Where.
        place: SoilPlace,
        /// The name of a `[soils.NAME]` table, or `""`.
        soil: String,
    },
    /// A new patch of soil `soil`: the rectangle `[x0, y0, x1, y1]`, m, blended over
    /// `blend` m.
    AddPatch {
        /// The name of a `[soils.NAME]` table.
        soil: String,
        /// `[x0, y0, x1, y1]`, m.
        rect: [f64; 4],
        /// Blend width, m.
        blend: f64,
    },
    /// Remove the patch of this index.
    RemovePatch(usize),
    /// The blend width of a patch, m.
    Blend {
        /// The patch's index.
        patch: usize,
        /// Blend width, m (>= 0).
        blend: f64,
    },
    /// The heightfield (its file relative to the scene's folder, and how it lies), or
    /// none (the plane).
    Heightfield(Option<HeightfieldEdit>),
}

/// A heightfield as the Ground panel sets it ([`GroundEdit::Heightfield`]); the keys of
/// docs/scene.md, in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightfieldEdit {
    /// The file, relative to the scene's folder (`.png` or `.csv`).
    pub file: String,
    /// `size`: first sample's centre to the last's, x and y, m.
    pub size: [f64; 2],
    /// `height_range` of a PNG (black, white), m; `None` for a CSV.
    pub height_range: Option<[f64; 2]>,
    /// `origin`: the first sample's map position, m; `None`: centred on the origin.
    pub origin: Option<[f64; 2]>,
}

/// Where a soil of the terrain lies ([`GroundEdit::Soil`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SoilPlace {
    /// Under a track, outside every patch (`ground.soil_left`, `ground.soil_right`).
    Track(crate::model::Side),
    /// The patch of this index (`[[ground.patch]]`, from 0).
    Patch(usize),
}

/// How the steady turn (and the transient drive) is set: the model's own steady drive
/// (track speeds; steering ratio, CG speed and direction; radius, CG speed and direction).
pub type Control = SteadyDrive;

/// Steady state (solved at once) or transient (time runs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The model solves for the steady turn on every change.
    Steady,
    /// The equations of motion are integrated in time.
    Transient,
}

/// Simulation speeds offered: simulated seconds per real second.
pub const RATES: [f64; 5] = [0.1, 0.25, 0.5, 1.0, 2.0];

/// One request from the UI.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// New drive controls.
    SetControl(Control),
    /// Slope of the ground (rad, 0 = level) and the vehicle's heading on it: the angle
    /// from the up-slope direction to the vehicle's x axis at the start, counter-clockwise
    /// (rad).
    SetGround {
        /// Slope, rad.
        slope_rad: f64,
        /// Heading from up-slope, rad.
        heading_rad: f64,
    },
    /// Tension relief rule.
    SetTension(TensionRule),
    /// Steady or transient.
    SetMode(Mode),
    /// Let time run (transient).
    Play,
    /// Stop time.
    Pause,
    /// Advance by [`STEP_S`](super::sim::STEP_S) of simulated time and pause.
    Step,
    /// Back to the start of the transient run.
    Reset,
    /// Show the run as it was at this simulated time, s (the scrubber): the nearest kept
    /// sample at or before it. Playing, stepping or changing anything from there discards
    /// the later part of the run.
    Seek(f64),
    /// Show the kept sample [`STEP_S`](super::sim::STEP_S) before the one shown (step back).
    StepBack,
    /// Undo the last change of model, drive, ground, options, control mode, tension rule
    /// or scene (the app's; restores the earlier simulation exactly).
    Undo,
    /// Redo what was undone.
    Redo,
    /// Load the scene the user was asked about (unsaved changes discarded).
    ConfirmLoad,
    /// Keep the unsaved changes: do not load the scene asked about.
    CancelLoad,
    /// Requested simulated seconds per real second.
    SetRate(f64),
    /// Load a scene file from disk.
    LoadScene(PathBuf),
    /// Load the built-in default scene.
    LoadDefaultScene,
    /// Clear the warnings shown.
    DismissWarnings,
    /// New soil constants (A1-A4), SI; validated, refused with the field and reason.
    SetSoil(Soil),
    /// New vehicle parameters, SI; validated, refused with the field and reason.
    SetVehicle(Vehicle),
    /// New solver options (docs/model.md sections 4 and 6); validated likewise.
    SetOptions(Options),
    /// Take the vehicle (or the soil) from a library file (`vehicles/m113_chrono.toml`,
    /// [`crate::scene::library`]): its values replace the model's, and a saved scene
    /// `use`s the file.
    UseLibrary(String),
    /// Change the scene's ground that varies (docs/scene.md, "Ground that varies"): the
    /// soil under a track or of a patch, the patch list, the heightfield file. The scene's
    /// `[ground]` is edited and its terrain compiled again; a saved scene writes it.
    EditGround(GroundEdit),
    /// Set the registry parameter `key` to `value` (SI); validated like the others, a
    /// refusal marks the field.
    SetParam {
        /// Dotted registry key (`vehicle.tread`).
        key: &'static str,
        /// New value, SI.
        value: f64,
    },
    /// Input for the parameter `key` that a panel could not read (text that is not a
    /// number, a unit of another dimension): warned about and the field marked; nothing
    /// else changes.
    Refuse {
        /// Dotted registry key.
        key: &'static str,
        /// Why, in words.
        reason: String,
    },
    /// Show a warning (input the panels could not read, e.g. typed text that is not a
    /// number); nothing else changes.
    Warn(String),
    /// The refused text of field `key` was dropped (Escape): unmark the field and drop its
    /// refusal message; the value stays.
    ClearRefusal(String),
}
