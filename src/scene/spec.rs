//! The scene as the user writes it (serde): the shape of a scene file. Values are kept as
//! written ([`Quantity`]); [`super::Scene::compile`] converts and validates them.

use serde::{Deserialize, Serialize};

use super::quantity::Quantity;
use crate::model::{TensionRule, Turn};

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Short name of the scene.
    pub name: String,
    /// What the scene shows and where its values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The vehicle, `[vehicle]`.
    pub vehicle: VehicleSpec,
    /// The soil, `[soil]`.
    pub soil: SoilSpec,
    /// The ground plane, `[ground]` (level if absent).
    #[serde(default)]
    pub ground: GroundSpec,
    /// How the vehicle is driven, `[drive]`.
    pub drive: DriveSpec,
    /// Solver options, `[solver]` (the defaults of [`crate::model::Options`] if absent).
    #[serde(default)]
    pub solver: SolverSpec,
    /// Output settings of runs and sweeps, `[run]`.
    #[serde(default)]
    pub run: RunSpec,
}

/// `[vehicle]`: the quantities of [`crate::model::Vehicle`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Name of the vehicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Weight `W` (force).
    pub weight: Quantity,
    /// Track–ground contact length `L` (length).
    pub contact_length: Quantity,
    /// Track width `D` (length).
    pub track_width: Quantity,
    /// Tread `B`, centre to centre of the tracks (length).
    pub tread: Quantity,
    /// Road-wheel spacing (length).
    pub road_wheel_spacing: Quantity,
    /// CG height `H` (length).
    pub cg_height: Quantity,
    /// CG offset `C_X` forward of the contact centre (length); 0 if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cg_offset: Option<Quantity>,
    /// Yaw moment of inertia `I_z` (kg m^2).
    pub yaw_inertia: Quantity,
    /// Approach angle (angle).
    pub approach_angle: Quantity,
    /// Departure angle (angle).
    pub departure_angle: Quantity,
    /// Power available at the sprockets, both tracks (power).
    pub sprocket_power: Quantity,
    /// Rolling-resistance coefficient `f_r` (pure number).
    pub rolling_resistance: Quantity,
}

/// `[soil]`: the six constants of (A1)–(A4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SoilSpec {
    /// Name of the soil.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Where the constants come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// `A` (pressure).
    pub a: Quantity,
    /// `M` (pressure).
    pub m: Quantity,
    /// `N` (inverse pressure).
    pub n: Quantity,
    /// `C_d` (pressure).
    pub c_d: Quantity,
    /// `Lambda` (rate constant, s/m).
    pub lambda: Quantity,
    /// `G` as measured in the 4 in shear box (stiffness, Pa/m).
    pub g: Quantity,
}

/// `[ground]`: the ground plane.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundSpec {
    /// Slope `eta` (angle); 0 if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slope: Option<Quantity>,
    /// Aspect `chi_0`, counter-clockwise from up-slope to the vehicle's x axis (angle); 0 if
    /// absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aspect: Option<Quantity>,
}

/// How the vehicle is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DriveMode {
    /// Steady state at given track speeds (`left`, `right`).
    Tracks,
    /// Steady turn of given radius, speed and direction (`radius`, `speed`, `turn`).
    Radius,
    /// Steady turn at given steering ratio, speed and direction (`ratio`, `speed`, `turn`).
    Ratio,
    /// Transient driven by the report's Eq. 1 (`table`, `outer`, `period`, ...).
    Fourier,
    /// Transient driven by sampled track speeds from a CSV file (`file`).
    Csv,
    /// Transient driven by smooth steps between track speeds (`left`, `right`, `steps`).
    Steps,
}

impl DriveMode {
    /// The spelling in scene files.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Tracks => "tracks",
            Self::Radius => "radius",
            Self::Ratio => "ratio",
            Self::Fourier => "fourier",
            Self::Csv => "csv",
            Self::Steps => "steps",
        }
    }
}

/// A side of the vehicle, or a turn direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Left (a left turn: counter-clockwise seen from above).
    Left,
    /// Right (a right turn: clockwise seen from above).
    Right,
}

impl Side {
    /// As a turn direction.
    #[must_use]
    pub fn turn(self) -> Turn {
        match self {
            Self::Left => Turn::Left,
            Self::Right => Turn::Right,
        }
    }
    /// Index into `[left, right]` arrays.
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            Self::Left => crate::model::LEFT,
            Self::Right => crate::model::RIGHT,
        }
    }
}

/// `[drive]`: which keys apply depends on `mode` (see the README section "Scene files").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveSpec {
    /// The driving mode.
    pub mode: DriveMode,
    /// Left track speed (tracks; initial level for steps) (speed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left: Option<Quantity>,
    /// Right track speed (tracks; initial level for steps) (speed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right: Option<Quantity>,
    /// Turning radius of the CG (radius) (length).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<Quantity>,
    /// Steering ratio `V_outer / V_inner` (ratio) (pure number).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ratio: Option<Quantity>,
    /// Speed of the CG (radius, ratio; the starting guess of a speed-limit search) (speed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<Quantity>,
    /// Turn direction (radius, ratio).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turn: Option<Side>,
    /// Fourier coefficient table, a CSV path relative to the scene file (fourier).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<String>,
    /// Which track is the outer one of the field test (fourier).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer: Option<Side>,
    /// Event duration `T_t` of Eq. 1 (fourier) (time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<Quantity>,
    /// Range of plausible `T_t`, `[low, high]` (fourier; informational, checked) (time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period_range: Option<Vec<Quantity>>,
    /// How `T_t` was estimated (fourier; informational).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period_basis: Option<String>,
    /// Speed unit of the table or CSV values, a per-second unit such as `ft/s`
    /// (fourier, csv).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub units: Option<String>,
    /// Track-speed samples, a CSV path relative to the scene file (csv).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Duration of each smooth step (steps) (time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ramp: Option<Quantity>,
    /// Length of the run (fourier: `period` if absent; csv: the last sample; tracks, steps:
    /// required by `simulate`) (time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<Quantity>,
    /// Initial forward speed of the CG (transients; the mean track speed at t = 0 if
    /// absent) (speed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_speed: Option<Quantity>,
    /// Where the driving data come from (informational).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The measured track speeds the Fourier table was fitted from, a CSV path relative to
    /// the scene file in the `csv` drive format (fourier; written by `fourier-fit -o`,
    /// drawn beside the drive in recordings).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measured: Option<String>,
    /// The steps, `[[drive.steps]]` (steps).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<Vec<StepSpec>>,
}

/// One `[[drive.steps]]` entry: at time `at` both tracks move smoothly to new speeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepSpec {
    /// Start of the step (time).
    pub at: Quantity,
    /// New left track speed (speed); unchanged if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left: Option<Quantity>,
    /// New right track speed (speed); unchanged if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right: Option<Quantity>,
}

/// Tension relief rule, as spelled in scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TensionSpec {
    /// [`TensionRule::Belt`].
    Belt,
    /// [`TensionRule::Paper`].
    Paper,
    /// [`TensionRule::Off`].
    Off,
}

impl From<TensionSpec> for TensionRule {
    fn from(t: TensionSpec) -> Self {
        match t {
            TensionSpec::Belt => Self::Belt,
            TensionSpec::Paper => Self::Paper,
            TensionSpec::Off => Self::Off,
        }
    }
}

/// `[solver]`: the choices the report leaves open; each defaults to
/// [`crate::model::Options::default`].
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    /// Tension relief rule.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tension: Option<TensionSpec>,
    /// Slip-direction regularisation `w_eps` (speed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slip_regularisation: Option<Quantity>,
    /// Initial shear displacement `Delta_I` (length), or `"auto"` for `f_r L`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_displacement: Option<Quantity>,
    /// Gauss–Legendre nodes per quadrature panel, 2..=32.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nodes_per_panel: Option<i64>,
    /// Apply the shear-box correction `G_e = G * 4 in / L`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_box_correction: Option<bool>,
    /// Gravitational acceleration (acceleration).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<Quantity>,
}

/// `[run]`: output of transient runs and sweeps.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Output rate of time histories (frequency); 10 Hz if absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate: Option<Quantity>,
    /// Radii for a speed-limit table (`limit` without `--radius`) (lengths).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radii: Option<Vec<Quantity>>,
}
