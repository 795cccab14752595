//! From the spec to a validated [`Model`] and a drive. Conversion and validation only: no
//! physics here (the ranges are the model's own, [`Model::new`] and
//! [`SteadyDrive::validate`]).

use std::path::Path;

use super::error::{ErrorKind, SceneError};
use super::quantity::Quantity;
use super::source::Origin;
use super::spec::{DriveMode, DriveSpec, SceneSpec, StepSpec, Value};
use super::table;
use crate::model::drive::{Drive, FourierSeries, History, Samples, Steps};
use crate::model::limits;
use crate::model::registry::{self, Absent};
use crate::model::steady::{SteadyDrive, SteadyError};
use crate::model::transient::{self, Start};
use crate::model::{Model, ParamError, Parameters, Soil, State};
use crate::uncertainty::Uncertainty;
use crate::units::{Dimension, tidy_number};

/// Output rate of time histories when `[run] rate` is absent, Hz.
pub const DEFAULT_RATE: f64 = 10.0;
/// Duration of a smooth step when `[drive] ramp` is absent, s.
pub const DEFAULT_RAMP: f64 = 0.5;

/// A transient drive: track-speed histories and the state to start from.
#[derive(Clone, Debug, PartialEq)]
pub struct TransientDrive {
    /// Left and right track-speed histories.
    pub drive: Drive,
    /// Initial state: at the world origin heading along world x, moving straight ahead at
    /// `drive.initial_speed` (with [`Start::Given`]), or the guess for the steady state.
    pub initial: State,
    /// How the run starts: [`Start::Steady`] (the steady state of the track speeds at
    /// `t = 0`) unless the scene gives `drive.initial_speed` ([`Start::Given`]).
    pub start: Start,
}

impl TransientDrive {
    /// The state the run starts from on `model` (the scene's, or a sample of its
    /// uncertainty): [`TransientDrive::initial`] for a given start, the steady state of the
    /// starting track speeds otherwise.
    ///
    /// # Errors
    /// The steady solver's, when a steady start has no steady state.
    pub fn initial_state(&self, model: &Model) -> Result<State, SteadyError> {
        match self.start {
            Start::Given => Ok(self.initial),
            Start::Steady => transient::steady_start(model, &self.drive, self.initial.time),
        }
    }
}

/// How a compiled scene is driven.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneDrive {
    /// A steady state (modes tracks, radius, ratio).
    Steady(SteadyDrive),
    /// A transient run (modes fourier, csv, steps).
    Transient(TransientDrive),
}

impl SceneDrive {
    /// The steady drive, if this is one.
    #[must_use]
    pub fn steady(&self) -> Option<&SteadyDrive> {
        match self {
            Self::Steady(s) => Some(s),
            Self::Transient(_) => None,
        }
    }

    /// The transient drive, if this is one.
    #[must_use]
    pub fn transient(&self) -> Option<&TransientDrive> {
        match self {
            Self::Transient(t) => Some(t),
            Self::Steady(_) => None,
        }
    }
}

/// A scene ready to run.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The validated model.
    pub model: Model,
    /// The drive.
    pub drive: SceneDrive,
    /// Length of a transient run, s (`drive.duration`; for fourier `period`, for csv the
    /// last sample, if absent).
    pub duration: Option<f64>,
    /// Initial forward speed given in the scene, m/s (`drive.initial_speed`).
    pub initial_speed: Option<f64>,
    /// Output rate of time histories, Hz.
    pub rate: f64,
    /// Radii for a speed-limit table, m (`run.radii`).
    pub radii: Vec<f64>,
    /// The measured track speeds a Fourier drive was fitted from (`drive.measured`).
    pub measured: Option<Measured>,
    /// The uncertain parameters (`[uncertainty]`) about the model's values.
    pub uncertainty: Uncertainty,
    /// What reading the scene noted that is not an error (an 8-bit heightfield's height
    /// step), for the user.
    pub notes: Vec<String>,
}

/// Measured track speeds named by `drive.measured`.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The file, as found from the scene's folder.
    pub path: std::path::PathBuf,
    /// Its samples, times from its first sample (as `fourier-fit` measures them), s and m/s.
    pub samples: table::SpeedSamples,
}

fn measured(c: &Ctx<'_>, d: &DriveSpec) -> Result<Option<Measured>, SceneError> {
    let Some(rel) = d.measured.as_deref() else {
        return Ok(None);
    };
    let path = c.base_dir.join(rel);
    let mut samples = table::read_samples(&path, None).map_err(|e| {
        c.origin
            .error("drive.measured", ErrorKind::Table, e.to_string())
    })?;
    let t0 = samples.times.first().copied().unwrap_or(0.0);
    for t in &mut samples.times {
        *t -= t0;
    }
    Ok(Some(Measured { path, samples }))
}

/// A finite number > 0.
fn positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

/// Converts the quantities of one scene, with errors placed by `origin`.
struct Ctx<'a> {
    origin: &'a Origin,
    base_dir: &'a Path,
}

impl Ctx<'_> {
    fn q(&self, field: &str, q: &Quantity, dim: Dimension) -> Result<f64, SceneError> {
        q.si(dim)
            .map_err(|e| self.origin.error(field, ErrorKind::Unit, e.to_string()))
    }

    fn opt(
        &self,
        field: &str,
        q: Option<&Quantity>,
        dim: Dimension,
    ) -> Result<Option<f64>, SceneError> {
        q.map(|q| self.q(field, q, dim)).transpose()
    }

    fn need<'q>(
        &self,
        field: &str,
        q: Option<&'q Quantity>,
        mode: DriveMode,
    ) -> Result<&'q Quantity, SceneError> {
        q.ok_or_else(|| self.missing(field, mode))
    }

    fn missing(&self, field: &str, mode: DriveMode) -> SceneError {
        SceneError {
            file: self.origin.file.clone(),
            place: self.origin.key_place("drive.mode"),
            field: Some(field.to_owned()),
            kind: ErrorKind::Drive,
            message: format!(
                "mode = \"{}\" needs `{}`",
                mode.as_str(),
                field.trim_start_matches("drive.")
            ),
        }
    }

    fn param(&self, e: &ParamError) -> SceneError {
        self.origin.error(e.field, ErrorKind::Value, e.message())
    }
}

/// The model's parameters from the scene: every registry entry converted from what the
/// scene wrote, or its default when absent.
fn parameters(c: &Ctx<'_>, s: &SceneSpec) -> Result<Parameters, SceneError> {
    let mut p = Parameters::blank();
    for e in &registry::PARAMS {
        let key = e.key;
        match (s.value(key), e.absent) {
            (None, Absent::Default(x)) => (e.set)(&mut p, x),
            (None, Absent::Auto(a)) => (a.set_auto)(&mut p),
            (None, Absent::Required) => {
                let message = format!("missing key `{}`", e.name());
                return Err(c.origin.error(key, ErrorKind::MissingKey, message));
            }
            (Some(Value::Quantity(q)), Absent::Auto(a)) if q.is_word(a.word) => {
                (a.set_auto)(&mut p);
            }
            (Some(Value::Quantity(q)), _) => (e.set)(&mut p, c.q(key, q, e.dimension)?),
            (Some(Value::Integer(n)), _) => {
                let x = *n as f64;
                // Checked before it is stored as a count (a negative count cannot be).
                e.check(x, &p).map_err(|err| c.param(&err))?;
                (e.set)(&mut p, x);
            }
            (Some(other), _) => {
                return Err(c.origin.error(
                    key,
                    ErrorKind::Type,
                    format!("expected a number, got {other:?}"),
                ));
            }
        }
    }
    for ch in &registry::CHOICES {
        if let Some(Value::Word(w)) = s.value(ch.key) {
            (ch.set)(&mut p, w);
        }
    }
    for f in &registry::FLAGS {
        match s.value(f.key) {
            Some(Value::Flag(b)) => (f.set)(&mut p, *b),
            _ => (f.set)(&mut p, f.default),
        }
    }
    Ok(p)
}

/// The soil `[soils.NAME]` converted and validated (errors placed at its keys).
fn named_soil(c: &Ctx<'_>, name: &str, spec: &super::spec::SoilSpec) -> Result<Soil, SceneError> {
    let mut p = Parameters::blank();
    for e in registry::section(registry::Section::Soil) {
        let field = format!("soils.{name}.{}", e.name());
        match spec.get(e.name()) {
            Some(Value::Quantity(q)) => (e.set)(&mut p, c.q(&field, q, e.dimension)?),
            Some(other) => {
                return Err(c.origin.error(
                    &field,
                    ErrorKind::Type,
                    format!("expected a number, got {other:?}"),
                ));
            }
            None => {
                let place = c.origin.key_place(&format!("soils.{name}"));
                return Err(SceneError {
                    file: c.origin.file.clone(),
                    place,
                    field: Some(field),
                    kind: ErrorKind::MissingKey,
                    message: format!("missing key `{}` in [soils.{name}]", e.name()),
                });
            }
        }
    }
    p.soil.validate().map_err(|e| {
        let field = format!("soils.{name}.{}", e.field.trim_start_matches("soil."));
        c.origin.error(&field, ErrorKind::Value, e.message())
    })?;
    Ok(p.soil)
}

/// The soil under each track from `ground.soil_left` / `ground.soil_right` (names of
/// `[soils.NAME]`; an absent one is `[soil]`), or `None` when neither is given. Every
/// named soil is checked, used or not.
fn track_soils(
    c: &Ctx<'_>,
    spec: &SceneSpec,
    model: &Model,
    named: &std::collections::BTreeMap<&str, Soil>,
) -> Result<Option<[Soil; 2]>, SceneError> {
    let pick = |key: &str| -> Result<Soil, SceneError> {
        let Some(name) = spec.ground.text(key) else {
            return Ok(model.soil.clone());
        };
        named.get(name).cloned().ok_or_else(|| {
            let have: Vec<&str> = named.keys().copied().collect();
            let hint = if have.is_empty() {
                "the scene has no [soils.NAME] table; add one, e.g. [soils.mud]".to_owned()
            } else {
                format!("the scene's soils: {}", have.join(", "))
            };
            c.origin.error(
                &format!("ground.{key}"),
                ErrorKind::Value,
                format!("unknown soil `{name}`; {hint}"),
            )
        })
    };
    if spec.ground.text("soil_left").is_none() && spec.ground.text("soil_right").is_none() {
        return Ok(None);
    }
    Ok(Some([pick("soil_left")?, pick("soil_right")?]))
}

/// The keys a drive mode takes (beyond `mode`), required first.
fn mode_keys(mode: DriveMode) -> (&'static [&'static str], &'static [&'static str]) {
    match mode {
        DriveMode::Tracks => (&["left", "right"], &["duration", "initial_speed", "source"]),
        DriveMode::Radius => (&["radius", "speed", "turn"], &["source"]),
        DriveMode::Ratio => (&["ratio", "speed", "turn"], &["source"]),
        DriveMode::Fourier => (
            &["table", "outer", "period"],
            &[
                "period_range",
                "period_basis",
                "units",
                "duration",
                "initial_speed",
                "source",
                "measured",
            ],
        ),
        DriveMode::Csv => (&["file"], &["units", "duration", "initial_speed", "source"]),
        DriveMode::Steps => (
            &["left", "right", "steps"],
            &["ramp", "duration", "initial_speed", "source"],
        ),
    }
}

/// The drive keys that are set, by name.
fn given(d: &DriveSpec) -> Vec<&'static str> {
    let all = [
        ("left", d.left.is_some()),
        ("right", d.right.is_some()),
        ("radius", d.radius.is_some()),
        ("ratio", d.ratio.is_some()),
        ("speed", d.speed.is_some()),
        ("turn", d.turn.is_some()),
        ("table", d.table.is_some()),
        ("outer", d.outer.is_some()),
        ("period", d.period.is_some()),
        ("period_range", d.period_range.is_some()),
        ("period_basis", d.period_basis.is_some()),
        ("units", d.units.is_some()),
        ("file", d.file.is_some()),
        ("ramp", d.ramp.is_some()),
        ("duration", d.duration.is_some()),
        ("initial_speed", d.initial_speed.is_some()),
        ("source", d.source.is_some()),
        ("measured", d.measured.is_some()),
        ("steps", d.steps.is_some()),
    ];
    all.into_iter()
        .filter(|(_, g)| *g)
        .map(|(n, _)| n)
        .collect()
}

fn check_mode_keys(c: &Ctx<'_>, d: &DriveSpec) -> Result<(), SceneError> {
    let (required, optional) = mode_keys(d.mode);
    for key in given(d) {
        if !required.contains(&key) && !optional.contains(&key) {
            let field = format!("drive.{key}");
            let takes: Vec<&str> = required.iter().chain(optional).copied().collect();
            return Err(SceneError {
                place: c.origin.key_place(&field),
                ..c.origin.error(
                    &field,
                    ErrorKind::Drive,
                    format!(
                        "`{key}` is not used with mode = \"{}\" (it takes {})",
                        d.mode.as_str(),
                        takes.join(", ")
                    ),
                )
            });
        }
    }
    let have = given(d);
    for key in required {
        if !have.contains(key) {
            return Err(c.missing(&format!("drive.{key}"), d.mode));
        }
    }
    Ok(())
}

fn steady_error(c: &Ctx<'_>, e: &crate::model::steady::DriveError) -> SceneError {
    c.origin.error(
        e.key,
        ErrorKind::Value,
        format!(
            "{} is out of range: {}",
            tidy_number(e.value),
            e.requirement
        ),
    )
}

/// The length unit per second of a Fourier table or CSV, `ft/s` by default (the report's).
fn per_second_unit(c: &Ctx<'_>, d: &DriveSpec) -> Result<f64, SceneError> {
    let unit = d.units.as_deref().unwrap_or("ft/s").trim();
    let length = unit.strip_suffix("/s").map(str::trim);
    let factor = length.and_then(|l| Dimension::Length.factor(l));
    factor.ok_or_else(|| {
        c.origin.error(
            "drive.units",
            ErrorKind::Unit,
            format!("`{unit}` is not accepted: the table's A_i are lengths and its speeds that length per second; accepted: m/s, ft/s, in/s, mm/s, cm/s"),
        )
    })
}

fn fourier(c: &Ctx<'_>, d: &DriveSpec) -> Result<Drive, SceneError> {
    let mode = DriveMode::Fourier;
    let rel = d
        .table
        .as_deref()
        .ok_or_else(|| c.missing("drive.table", mode))?;
    let outer = d.outer.ok_or_else(|| c.missing("drive.outer", mode))?;
    let period = c.q(
        "drive.period",
        c.need("drive.period", d.period.as_ref(), mode)?,
        Dimension::Time,
    )?;
    if !positive(period) {
        return Err(c.origin.error(
            "drive.period",
            ErrorKind::Value,
            format!("{} s is out of range: must be > 0", tidy_number(period)),
        ));
    }
    if let Some(range) = &d.period_range {
        let mut vals = Vec::with_capacity(2);
        for (i, q) in range.iter().enumerate() {
            vals.push(
                c.q(&format!("drive.period_range.{i}"), q, Dimension::Time)
                    .map_err(|e| SceneError {
                        field: Some("drive.period_range".into()),
                        ..e
                    })?,
            );
        }
        if !matches!(vals.as_slice(), [lo, hi] if *lo > 0.0 && lo <= hi) {
            return Err(c.origin.error(
                "drive.period_range",
                ErrorKind::Value,
                "must be [low, high] with 0 < low <= high",
            ));
        }
    }
    let unit = per_second_unit(c, d)?;
    let path = c.base_dir.join(rel);
    let t = table::read_fourier(&path).map_err(|e| {
        c.origin
            .error("drive.table", ErrorKind::Table, e.to_string())
    })?;
    let bad = |e: &str| {
        c.origin.error(
            "drive.table",
            ErrorKind::Table,
            format!("{}: {e}", path.display()),
        )
    };
    let outer_s = FourierSeries::from_table(&t.outer_a, &t.outer_b, unit, period)
        .ok_or_else(|| bad("outer columns unusable"))?;
    let inner_s = FourierSeries::from_table(&t.inner_a, &t.inner_b, unit, period)
        .ok_or_else(|| bad("inner columns unusable"))?;
    let (o, i) = (History::Fourier(outer_s), History::Fourier(inner_s));
    let tracks = if outer == crate::model::Side::Left {
        [o, i]
    } else {
        [i, o]
    };
    Ok(Drive { tracks })
}

fn samples(c: &Ctx<'_>, d: &DriveSpec) -> Result<(Drive, f64), SceneError> {
    let rel = d
        .file
        .as_deref()
        .ok_or_else(|| c.missing("drive.file", DriveMode::Csv))?;
    if let Some(u) = &d.units {
        crate::units::unit_factor(u, Dimension::Speed).map_err(|e| {
            c.origin
                .error("drive.units", ErrorKind::Unit, e.to_string())
        })?;
    }
    let path = c.base_dir.join(rel);
    let s = table::read_samples(&path, d.units.as_deref()).map_err(|e| {
        c.origin
            .error("drive.file", ErrorKind::Table, e.to_string())
    })?;
    let end = s.times.last().copied().unwrap_or(0.0);
    let bad = || {
        c.origin.error(
            "drive.file",
            ErrorKind::Table,
            format!("{}: unusable samples", path.display()),
        )
    };
    let left = Samples::new(s.times.clone(), s.left).ok_or_else(bad)?;
    let right = Samples::new(s.times, s.right).ok_or_else(bad)?;
    Ok((
        Drive {
            tracks: [History::Samples(left), History::Samples(right)],
        },
        end,
    ))
}

fn steps(c: &Ctx<'_>, d: &DriveSpec) -> Result<Drive, SceneError> {
    let mode = DriveMode::Steps;
    let mut level = [
        c.q(
            "drive.left",
            c.need("drive.left", d.left.as_ref(), mode)?,
            Dimension::Speed,
        )?,
        c.q(
            "drive.right",
            c.need("drive.right", d.right.as_ref(), mode)?,
            Dimension::Speed,
        )?,
    ];
    let ramp = c
        .opt("drive.ramp", d.ramp.as_ref(), Dimension::Time)?
        .unwrap_or(DEFAULT_RAMP);
    if !(ramp.is_finite() && ramp >= 0.0) {
        return Err(c.origin.error(
            "drive.ramp",
            ErrorKind::Value,
            format!("{} s is out of range: must be >= 0", tidy_number(ramp)),
        ));
    }
    let list: &[StepSpec] = d.steps.as_deref().unwrap_or(&[]);
    let mut times = Vec::with_capacity(list.len());
    let mut values = [vec![level[0]], vec![level[1]]];
    for (i, st) in list.iter().enumerate() {
        let at_field = format!("drive.steps.{i}.at");
        let at = c.q(&at_field, &st.at, Dimension::Time)?;
        if times.last().is_some_and(|&t| at <= t) {
            return Err(c
                .origin
                .error(&at_field, ErrorKind::Value, "step times must increase"));
        }
        times.push(at);
        for (k, (q, name)) in [(&st.left, "left"), (&st.right, "right")]
            .into_iter()
            .enumerate()
        {
            if let (Some(q), Some(l)) = (q, level.get_mut(k)) {
                *l = c.q(&format!("drive.steps.{i}.{name}"), q, Dimension::Speed)?;
            }
        }
        for (vals, l) in values.iter_mut().zip(level) {
            vals.push(l);
        }
    }
    let [l, r] = values;
    let make = |values| {
        History::Steps(Steps {
            times: times.clone(),
            values,
            ramp,
        })
    };
    Ok(Drive {
        tracks: [make(l), make(r)],
    })
}

/// Compiles `spec` (with errors placed by `origin`, data files relative to `base_dir`).
///
/// # Errors
/// The first quantity that cannot be read, the first value out of range (placed at its
/// key), a drive key the mode does not use or lacks, or a data file that cannot be read.
#[expect(
    clippy::too_many_lines,
    reason = "one block per scene section, each validated in place"
)]
pub fn compile(spec: &SceneSpec, origin: &Origin, base_dir: &Path) -> Result<Compiled, SceneError> {
    let c = Ctx { origin, base_dir };
    let model = Model::from_parameters(parameters(&c, spec)?).map_err(|e| c.param(&e))?;
    let mut named = std::collections::BTreeMap::new();
    for (name, s) in &spec.soils {
        named.insert(name.as_str(), named_soil(&c, name, s)?);
    }
    let split = track_soils(&c, spec, &model, &named)?;
    let model = model.with_track_soils(split).map_err(|e| c.param(&e))?;
    let base = |key: &str| {
        spec.ground.text(key).map_or_else(
            || spec.soil.text("name").unwrap_or("[soil]").to_owned(),
            str::to_owned,
        )
    };
    let found = super::ground::terrain(
        origin,
        base_dir,
        spec,
        &named,
        [base("soil_left"), base("soil_right")],
    )?;
    let model = model
        .with_terrain(found.terrain.map(std::sync::Arc::new))
        .map_err(|e| c.param(&e))?;
    let uncertainty =
        super::uncertainty::compile(spec.uncertainty.as_ref(), origin, &model.parameters())?;

    let d = &spec.drive;
    check_mode_keys(&c, d)?;
    let mut duration = c.opt("drive.duration", d.duration.as_ref(), Dimension::Time)?;
    if let Some(t) = duration.filter(|t| !positive(*t)) {
        return Err(origin.error(
            "drive.duration",
            ErrorKind::Value,
            format!("{} s is out of range: must be > 0", tidy_number(t)),
        ));
    }
    let initial_speed = c.opt(
        "drive.initial_speed",
        d.initial_speed.as_ref(),
        Dimension::Speed,
    )?;
    let mode = d.mode;
    let speed = |c: &Ctx<'_>| {
        c.q(
            "drive.speed",
            c.need("drive.speed", d.speed.as_ref(), mode)?,
            Dimension::Speed,
        )
    };
    let turn = || d.turn.ok_or_else(|| c.missing("drive.turn", mode));
    let transient = |drive: Drive| {
        let v0 =
            initial_speed.unwrap_or_else(|| 0.5 * (drive.speeds(0.0)[0] + drive.speeds(0.0)[1]));
        SceneDrive::Transient(TransientDrive {
            drive,
            initial: State::straight(v0),
            start: if initial_speed.is_some() {
                Start::Given
            } else {
                Start::Steady
            },
        })
    };
    let drive = match mode {
        DriveMode::Tracks => SceneDrive::Steady(SteadyDrive::Tracks {
            left: c.q(
                "drive.left",
                c.need("drive.left", d.left.as_ref(), mode)?,
                Dimension::Speed,
            )?,
            right: c.q(
                "drive.right",
                c.need("drive.right", d.right.as_ref(), mode)?,
                Dimension::Speed,
            )?,
        }),
        DriveMode::Radius => SceneDrive::Steady(SteadyDrive::Radius {
            radius: c.q(
                "drive.radius",
                c.need("drive.radius", d.radius.as_ref(), mode)?,
                Dimension::Length,
            )?,
            speed: speed(&c)?,
            turn: turn()?,
        }),
        DriveMode::Ratio => SceneDrive::Steady(SteadyDrive::Ratio {
            ratio: c.q(
                "drive.ratio",
                c.need("drive.ratio", d.ratio.as_ref(), mode)?,
                Dimension::Dimensionless,
            )?,
            speed: speed(&c)?,
            turn: turn()?,
        }),
        DriveMode::Fourier => {
            let drive = fourier(&c, d)?;
            if duration.is_none() {
                duration = drive.tracks.iter().find_map(|h| match h {
                    History::Fourier(f) => Some(f.period),
                    _ => None,
                });
            }
            transient(drive)
        }
        DriveMode::Csv => {
            let (drive, end) = samples(&c, d)?;
            if duration.is_none() && end > 0.0 {
                duration = Some(end);
            }
            transient(drive)
        }
        DriveMode::Steps => transient(steps(&c, d)?),
    };
    // A steady state on a terrain: on the plane and soils under the vehicle at the origin
    // (docs/scene.md, "Ground that varies").
    let model = if drive.steady().is_some() && model.terrain.is_some() {
        transient::local_model(&model, [0.0, 0.0, 0.0]).map_err(|e| {
            let key = if model.heights().is_some() {
                "ground.heightfield"
            } else {
                "ground.patch"
            };
            origin.error(
                key,
                ErrorKind::Value,
                format!(
                    "the ground under the vehicle at the origin: {}",
                    e.message()
                ),
            )
        })?
    } else {
        model
    };
    if let SceneDrive::Steady(s) = &drive {
        s.validate().map_err(|e| steady_error(&c, &e))?;
        let range = match *s {
            SteadyDrive::Radius { radius, .. } => {
                limits::check_radius(&model, radius).map_err(|m| ("drive.radius", m))
            }
            // A ratio of 1 (straight running) is a steady state; `limit` refuses it.
            SteadyDrive::Ratio { .. } | SteadyDrive::Tracks { .. } => Ok(()),
        };
        if let Err((key, m)) = range {
            return Err(origin.error(key, ErrorKind::Value, m));
        }
    }
    let rate = c
        .opt("run.rate", spec.run.rate.as_ref(), Dimension::Frequency)?
        .unwrap_or(DEFAULT_RATE);
    if !positive(rate) {
        return Err(origin.error(
            "run.rate",
            ErrorKind::Value,
            format!("{} Hz is out of range: must be > 0", tidy_number(rate)),
        ));
    }
    let mut radii = Vec::new();
    for (i, q) in spec.run.radii.iter().flatten().enumerate() {
        let r = c.q(&format!("run.radii.{i}"), q, Dimension::Length)?;
        if let Err(m) = limits::check_radius(&model, r) {
            return Err(origin.error(&format!("run.radii.{i}"), ErrorKind::Value, m));
        }
        radii.push(r);
    }
    let measured = measured(&c, d)?;
    Ok(Compiled {
        model,
        drive,
        duration,
        initial_speed,
        rate,
        radii,
        measured,
        uncertainty,
        notes: found.notes,
    })
}
