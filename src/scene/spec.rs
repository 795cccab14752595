//! The scene as the user writes it (serde): the shape of a scene file. Values are kept as
//! written ([`Quantity`]); [`super::Scene::compile`] converts and validates them.

use std::fmt;

use serde::de;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::quantity::Quantity;
pub use super::section::{GroundKeys, Params, SoilKeys, SolverKeys, Value, VehicleKeys};
use crate::model::registry::Section;
use crate::model::{Side, Turn};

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
    /// Named soils, `[soils.NAME]` (the keys of `[soil]`), for `ground.soil_left` and
    /// `ground.soil_right`.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub soils: std::collections::BTreeMap<String, SoilSpec>,
    /// Uncertain parameters, `[uncertainty]`: registry key to distribution, and an
    /// optional `correlation` table; read by [`super::uncertainty::compile`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<toml::Table>,
}

/// `[vehicle]`: the parameters of [`crate::model::Vehicle`] (keys from the registry) and
/// `name`.
pub type VehicleSpec = Params<VehicleKeys>;
/// `[soil]`: the six constants of (A1)-(A4) (keys from the registry), `name` and `source`.
pub type SoilSpec = Params<SoilKeys>;
/// `[ground]`: the ground plane (keys from the registry; each 0 if absent).
pub type GroundSpec = Params<GroundKeys>;
/// `[solver]`: the choices the report leaves open (keys from the registry); each defaults
/// to [`crate::model::Options::default`].
pub type SolverSpec = Params<SolverKeys>;

impl SceneSpec {
    /// The value written for the registry key `key` (`vehicle.weight`), if given.
    #[must_use]
    pub fn value(&self, key: &str) -> Option<&Value> {
        let (section, name) = key.split_once('.')?;
        match Section::of(section)? {
            Section::Vehicle => self.vehicle.get(name),
            Section::Soil => self.soil.get(name),
            Section::Ground => self.ground.get(name),
            Section::Solver => self.solver.get(name),
        }
    }

    /// Sets (or with `None` removes) the value of registry key `key`; `false` for a key
    /// that is not a parameter.
    pub fn put(&mut self, key: &str, value: Option<Value>) -> bool {
        let Some((section, name)) = key.split_once('.') else {
            return false;
        };
        match Section::of(section) {
            Some(Section::Vehicle) => self.vehicle.put(name, value),
            Some(Section::Soil) => self.soil.put(name, value),
            Some(Section::Ground) => self.ground.put(name, value),
            Some(Section::Solver) => self.solver.put(name, value),
            None => false,
        }
    }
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

/// Reads one of `words` (the derive's "unknown variant" message otherwise) and maps it.
struct Words<T: 'static> {
    words: &'static [&'static str],
    values: &'static [T],
}

impl<T: Copy> de::Visitor<'_> for Words<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "one of {}", self.words.join(", "))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<T, E> {
        self.words
            .iter()
            .position(|w| *w == v)
            .and_then(|i| self.values.get(i).copied())
            .ok_or_else(|| E::unknown_variant(v, self.words))
    }
}

/// A track in scenes (`drive.outer`): `"left"` or `"right"` ([`Side::name`]).
impl Serialize for Side {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Side {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_str(Words {
            words: &["left", "right"],
            values: &Side::BOTH,
        })
    }
}

/// A turn direction in scenes (`drive.turn`): `"left"` or `"right"` ([`Turn::as_str`]).
impl Serialize for Turn {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for Turn {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_str(Words {
            words: &["left", "right"],
            values: &[Turn::Left, Turn::Right],
        })
    }
}

/// `[drive]`: which keys apply depends on `mode` (see docs/scene.md, the `[drive]` section).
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
    pub turn: Option<Turn>,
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
