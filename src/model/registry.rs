//! The parameter registry: every parameter of the vehicle, the soil, the ground and the
//! solver options, once, with its dotted key (as in scene files and `--set`), symbol,
//! report equation, dimension, display units, valid range, description and accessors.
//!
//! Everything that lists parameters reads this table: validation ([`validate`], called by
//! [`super::Model::new`]), the scene compiler and writer (`crate::scene`), the sandbox's
//! panels, `--set`, the F2 text. Adding a parameter is one entry in [`PARAMS`] plus its
//! field in [`Vehicle`] (or [`Soil`], ...) and its use in the physics.
//!
//! The core owns the [`Dimension`]; parsing and formatting units stays at the edge
//! (`crate::units`). Messages here use SI base units, angles in degrees.

use super::dimension::Dimension;
use super::params::{Ground, Options, ParamError, STANDARD_GRAVITY, Soil, TensionRule, Vehicle};
use crate::units::System;

/// All of the model's parameters as one value (the snapshot that [`super::Model::new`]
/// validates and the registry's accessors read and write).
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The soil.
    pub soil: Soil,
    /// The ground.
    pub ground: Ground,
    /// Solver options.
    pub options: Options,
    /// A soil of its own under each track (left, right), or `None` (not a registry key:
    /// [`crate::model::Model::with_track_soils`]).
    pub track_soils: Option<[Soil; 2]>,
    /// Ground that varies (not a registry key: [`crate::model::Model::with_terrain`]).
    pub terrain: Option<std::sync::Arc<crate::model::terrain::Terrain>>,
}

impl Parameters {
    /// Every numeric value zero (the vehicle and soil), the level ground and the default
    /// options: the base the scene compiler writes a scene's values onto.
    #[must_use]
    pub fn blank() -> Self {
        Self {
            vehicle: Vehicle {
                weight: 0.0,
                contact_length: 0.0,
                track_width: 0.0,
                tread: 0.0,
                road_wheel_spacing: 0.0,
                cg_height: 0.0,
                cg_offset: 0.0,
                yaw_inertia: 0.0,
                approach_angle: 0.0,
                departure_angle: 0.0,
                sprocket_power: 0.0,
                rolling_resistance: 0.0,
            },
            soil: Soil {
                a: 0.0,
                m: 0.0,
                n: 0.0,
                c_d: 0.0,
                lambda: 0.0,
                g: 0.0,
            },
            ground: Ground::default(),
            options: Options::default(),
            track_soils: None,
            terrain: None,
        }
    }

    /// The numeric parameter `key`, SI (the effective value for an `auto` parameter).
    #[must_use]
    pub fn get(&self, key: &str) -> Option<f64> {
        param(key).map(|p| (p.get)(self))
    }

    /// Sets the numeric parameter `key` (SI), without validation; `false` for an unknown
    /// key.
    pub fn set(&mut self, key: &str, value: f64) -> bool {
        param(key).map(|p| (p.set)(self, value)).is_some()
    }

    /// Checks every parameter, in registry order.
    ///
    /// # Errors
    /// The first parameter out of its valid range.
    pub fn validate(&self) -> Result<(), ParamError> {
        validate(self)
    }
}

/// The sections of a scene that hold parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Section {
    /// `[vehicle]`, [`Vehicle`].
    Vehicle,
    /// `[soil]`, [`Soil`].
    Soil,
    /// `[ground]`, [`Ground`].
    Ground,
    /// `[solver]`, [`Options`].
    Solver,
}

impl Section {
    /// Every section, in scene order.
    pub const ALL: [Self; 4] = [Self::Vehicle, Self::Soil, Self::Ground, Self::Solver];

    /// The section's name in scene files.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Vehicle => "vehicle",
            Self::Soil => "soil",
            Self::Ground => "ground",
            Self::Solver => "solver",
        }
    }

    /// The section called `name`.
    #[must_use]
    pub fn of(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// The section a dotted key belongs to and the key's name in it.
fn split(key: &'static str) -> (Option<Section>, &'static str) {
    match key.split_once('.') {
        Some((s, n)) => (Section::of(s), n),
        None => (None, key),
    }
}

/// A limit of a valid range: a number, or a multiple of another parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// A fixed value, SI.
    Value(f64),
    /// `factor` times the parameter `key`, written `symbol` in messages (`L/2`).
    Of {
        /// Dotted key of the other parameter.
        key: &'static str,
        /// The multiple of its value.
        factor: f64,
        /// How messages write the limit.
        symbol: &'static str,
    },
}

/// One end of a valid range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// No limit (any finite value).
    Free,
    /// The value may equal the limit.
    Closed(Limit),
    /// The value must differ from the limit.
    Open(Limit),
}

/// A valid range, with its basis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end.
    pub low: End,
    /// Upper end.
    pub high: End,
    /// Why the range is what it is: what real vehicles, soils and runs have, and what keeps
    /// the solvers' arithmetic finite (every parameter states one; a test checks that).
    pub basis: &'static str,
}

/// A range and its basis.
const fn within(low: End, high: End, basis: &'static str) -> Range {
    Range { low, high, basis }
}

/// `[low, high]`, fixed values (SI).
const fn closed(low: f64, high: f64, basis: &'static str) -> Range {
    within(
        End::Closed(Limit::Value(low)),
        End::Closed(Limit::Value(high)),
        basis,
    )
}

const ZERO: Limit = Limit::Value(0.0);
const HALF_L: Limit = Limit::Of {
    key: "vehicle.contact_length",
    factor: 0.5,
    symbol: "L/2",
};
const TRACK_ANGLE: Range = within(
    End::Closed(ZERO),
    End::Open(Limit::Value(std::f64::consts::FRAC_PI_2)),
    "a belt run between flat (0) and vertical (90 deg, where it would no longer press on \
     the ground); real vehicles have 15-45 deg",
);

/// The report's units, for the ranges' limits (the core does not read `crate::units`).
const INCH: f64 = 0.0254;
/// Pounds per square inch, Pa.
const PSI: f64 = 4.448_221_615_260_5 / (INCH * INCH);

/// Whether a parameter is a real number or an integer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Real,
    /// An integer (stored as a count; in scene files a TOML integer).
    Integer,
}

/// What holds when a scene does not give a parameter.
#[derive(Clone, Copy, Debug)]
pub enum Absent {
    /// The scene must give it.
    Required,
    /// This value, SI.
    Default(f64),
    /// The model's own choice, which the scene can also ask for by the word `auto`.
    Auto(Auto),
}

/// A parameter that may be left to the model (`solver.initial_displacement = "auto"`).
#[derive(Clone, Copy, Debug)]
pub struct Auto {
    /// The word in scene files.
    pub word: &'static str,
    /// What the model then uses, in words.
    pub meaning: &'static str,
    /// Whether the parameters leave it to the model.
    pub is_auto: fn(&Parameters) -> bool,
    /// Leaves it to the model.
    pub set_auto: fn(&mut Parameters),
}

/// Display units: one SI, one US customary (names `crate::units` accepts for the
/// parameter's dimension; a registry test checks that).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Units {
    /// Display unit in SI.
    pub si: &'static str,
    /// Display unit in US customary units.
    pub us: &'static str,
}

/// One numeric parameter.
#[derive(Clone, Copy, Debug)]
pub struct Param {
    /// Dotted key, as in scene files and `--set` (`vehicle.contact_length`).
    pub key: &'static str,
    /// The report's symbol (`L`).
    pub symbol: &'static str,
    /// Short label for panels (`contact length L`).
    pub label: &'static str,
    /// Where the report uses it (`A5, A6`).
    pub equation: &'static str,
    /// What it means, in a sentence or two.
    pub description: &'static str,
    /// Heading it is shown under in a panel (empty: none).
    pub group: &'static str,
    /// Its dimension.
    pub dimension: Dimension,
    /// Display units.
    pub units: Units,
    /// Valid range.
    pub range: Range,
    /// Real or integer.
    pub kind: Kind,
    /// What holds when a scene does not give it.
    pub absent: Absent,
    /// Reads it from the parameters, SI.
    pub get: fn(&Parameters) -> f64,
    /// Writes it into the parameters, SI (no validation).
    pub set: fn(&mut Parameters, f64),
}

impl Param {
    /// The section it belongs to.
    #[must_use]
    pub fn section(&self) -> Option<Section> {
        split(self.key).0
    }

    /// Its name in its section (`contact_length`).
    #[must_use]
    pub fn name(&self) -> &'static str {
        split(self.key).1
    }

    /// Whether the parameters leave it to the model (`auto`).
    #[must_use]
    pub fn is_auto(&self, p: &Parameters) -> bool {
        matches!(self.absent, Absent::Auto(a) if (a.is_auto)(p))
    }

    fn limit(l: Limit, p: &Parameters) -> f64 {
        match l {
            Limit::Value(v) => v,
            Limit::Of { key, factor, .. } => p.get(key).map_or(f64::NAN, |v| factor * v),
        }
    }

    /// Whether `value` (SI) is valid with the other parameters `p`.
    #[must_use]
    pub fn accepts(&self, value: f64, p: &Parameters) -> bool {
        let low = match self.range.low {
            End::Free => true,
            End::Closed(l) => value >= Self::limit(l, p),
            End::Open(l) => value > Self::limit(l, p),
        };
        let high = match self.range.high {
            End::Free => true,
            End::Closed(l) => value <= Self::limit(l, p),
            End::Open(l) => value < Self::limit(l, p),
        };
        let whole = self.kind == Kind::Real || value.fract() == 0.0;
        value.is_finite() && low && high && whole
    }

    /// Checks `value` (SI) against the range, the limits read from `p`.
    ///
    /// # Errors
    /// The value out of range, with the range in words.
    pub fn check(&self, value: f64, p: &Parameters) -> Result<(), ParamError> {
        if self.accepts(value, p) {
            Ok(())
        } else {
            Err(ParamError {
                field: self.key,
                value,
                dimension: self.dimension,
                requirement: self.requirement(p),
                requirement_us: self.requirement_in(p, System::Us),
            })
        }
    }

    /// The valid range in words, with the limits that depend on other parameters read
    /// from `p` ("must be in (0, L/2 = 1.3335] m"), in SI base units.
    #[must_use]
    pub fn requirement(&self, p: &Parameters) -> String {
        self.requirement_in(p, System::Si)
    }

    /// [`Self::requirement`] in `u`'s units: SI base units (degrees for angles), or the
    /// report's US units ("must be in (0, L/2 = 4.375] ft").
    #[must_use]
    pub fn requirement_in(&self, p: &Parameters, u: System) -> String {
        let unit = message_unit(self.dimension, u);
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        let text = |l: Limit| {
            let v = number(in_message_unit(Self::limit(l, p), self.dimension, u));
            match l {
                Limit::Value(_) => v,
                Limit::Of { symbol, .. } => format!("{symbol} = {v}"),
            }
        };
        let what = if self.kind == Kind::Integer {
            "an integer "
        } else {
            ""
        };
        let words = match (self.range.low, self.range.high) {
            (End::Free, End::Free) => "must be finite".to_owned(),
            (End::Open(l), End::Free) => format!("must be {what}> {}{unit}", text(l)),
            (End::Closed(l), End::Free) => format!("must be {what}>= {}{unit}", text(l)),
            (End::Free, End::Open(h)) => format!("must be {what}< {}{unit}", text(h)),
            (End::Free, End::Closed(h)) => format!("must be {what}<= {}{unit}", text(h)),
            (low, high) => {
                let (open, l) = bracket(low, '(', '[');
                let (close, h) = bracket(high, ')', ']');
                format!(
                    "must be {what}in {open}{}, {}{close}{unit}",
                    text(l),
                    text(h)
                )
            }
        };
        match self.absent {
            Absent::Auto(a) => format!("{words} (or \"{}\")", a.word),
            _ => words,
        }
    }
}

/// The bracket of a range end (`open` or `closed`) and its limit (0 for a free end, which
/// the caller has ruled out).
fn bracket(e: End, open: char, closed: char) -> (char, Limit) {
    match e {
        End::Open(l) => (open, l),
        End::Closed(l) => (closed, l),
        End::Free => (closed, ZERO),
    }
}

/// The unit messages use: SI base units or the US display units, degrees for angles.
fn message_unit(d: Dimension, u: System) -> &'static str {
    match (d, u) {
        (Dimension::Angle, _) => "deg",
        (_, System::Si) => d.si_unit(),
        (_, System::Us) => d.us_unit(),
    }
}

/// `si` in [`message_unit`].
fn in_message_unit(si: f64, d: Dimension, u: System) -> f64 {
    si / d.factor(message_unit(d, u)).unwrap_or(1.0)
}

/// `x` to 6 significant digits in its shortest form ("0.1", "1.3335", "1000000"), with an
/// exponent from 1e7 up and below 1e-4 ("2.71447e11", "1e-6").
fn number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{}", if x == 0.0 { 0.0 } else { x });
    }
    let rounded: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    if (1e-4..1e7).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

impl ParamError {
    /// The one wording of a refused parameter, without its key: "-1 N is out of range:
    /// must be > 0 N" (the key is [`ParamError::field`]; `Display` puts it in front).
    #[must_use]
    pub fn message(&self) -> String {
        self.message_in(System::Si)
    }

    /// [`Self::message`] in `u`'s units: "-0.000145038 psi is out of range: must be > 0
    /// psi" in US units.
    #[must_use]
    pub fn message_in(&self, u: System) -> String {
        let unit = message_unit(self.dimension, u);
        let sep = if unit.is_empty() { "" } else { " " };
        let requirement = match u {
            System::Si => &self.requirement,
            System::Us => &self.requirement_us,
        };
        format!(
            "{}{sep}{unit} is out of range: {requirement}",
            number(in_message_unit(self.value, self.dimension, u)),
        )
    }
}

/// An option with a few allowed words (`solver.tension`).
#[derive(Clone, Copy, Debug)]
pub struct Choice {
    /// Dotted key.
    pub key: &'static str,
    /// Short label for panels.
    pub label: &'static str,
    /// Where the report uses it.
    pub equation: &'static str,
    /// What it means.
    pub description: &'static str,
    /// The allowed words, the default first.
    pub values: &'static [&'static str],
    /// The current word.
    pub get: fn(&Parameters) -> &'static str,
    /// Sets it from an allowed word; `false` (and no change) for another word.
    pub set: fn(&mut Parameters, &str) -> bool,
}

impl Choice {
    /// Its name in its section.
    #[must_use]
    pub fn name(&self) -> &'static str {
        split(self.key).1
    }
    /// The section it belongs to.
    #[must_use]
    pub fn section(&self) -> Option<Section> {
        split(self.key).0
    }
}

/// An option that is on or off (`solver.shear_box_correction`).
#[derive(Clone, Copy, Debug)]
pub struct Flag {
    /// Dotted key.
    pub key: &'static str,
    /// Short label for panels.
    pub label: &'static str,
    /// Where the report uses it.
    pub equation: &'static str,
    /// What it means.
    pub description: &'static str,
    /// The value when a scene does not give it.
    pub default: bool,
    /// The current value.
    pub get: fn(&Parameters) -> bool,
    /// Sets it.
    pub set: fn(&mut Parameters, bool),
}

impl Flag {
    /// Its name in its section.
    #[must_use]
    pub fn name(&self) -> &'static str {
        split(self.key).1
    }
    /// The section it belongs to.
    #[must_use]
    pub fn section(&self) -> Option<Section> {
        split(self.key).0
    }
}

const LENGTH: Units = Units { si: "m", us: "in" };
const DEGREES: Units = Units {
    si: "deg",
    us: "deg",
};
const STRESS: Units = Units {
    si: "kPa",
    us: "psi",
};
const PURE: Units = Units { si: "", us: "" };

const fn length(
    key: &'static str,
    symbol: &'static str,
    label: &'static str,
    equation: &'static str,
    description: &'static str,
    group: &'static str,
) -> Param {
    Param {
        key,
        symbol,
        label,
        equation,
        description,
        group,
        dimension: Dimension::Length,
        units: LENGTH,
        range: closed(0.0, 0.0, ""),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |_| f64::NAN,
        set: |_, _| {},
    }
}

fn nodes_get(p: &Parameters) -> f64 {
    p.options.nodes_per_panel as f64
}

/// Rounds to the nearest count (negative values to 0); validation refuses a value that is
/// not a whole number in range before it is set.
fn nodes_set(p: &mut Parameters, x: f64) {
    p.options.nodes_per_panel = x.round().max(0.0) as usize;
}

/// Every numeric parameter, in scene order (vehicle, soil, ground, solver). Validation
/// reports the first refused parameter in this order.
pub const PARAMS: [Param; 24] = [
    Param {
        key: "vehicle.weight",
        symbol: "W",
        label: "weight W",
        equation: "A5, A6",
        description: "the vehicle's weight; the mass is W / g. It sets the normal stress under \
                      the tracks. A mass (\"14 t\", \"30000 lb\") is taken at standard \
                      gravity.",
        group: "mass",
        dimension: Dimension::Weight,
        units: Units {
            si: "kN",
            us: "lbf",
        },
        range: closed(
            200.0,
            1e6,
            "from a 20 kg tracked robot to a 100 t vehicle (the heaviest tanks weigh about \
             70 t, an M113 8 t)",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.weight,
        set: |p, x| p.vehicle.weight = x,
    },
    Param {
        range: closed(
            0.2,
            8.0,
            "from a small robot's 0.3 m to the 4-6 m of heavy tanks and tracked carriers, \
             with margin (M113: 2.67 m)",
        ),
        get: |p| p.vehicle.contact_length,
        set: |p, x| p.vehicle.contact_length = x,
        ..length(
            "vehicle.contact_length",
            "L",
            "contact length L",
            "Figure A4",
            "length of each track in contact with the ground; x = X / L.",
            "running gear",
        )
    },
    Param {
        range: closed(
            0.02,
            1.5,
            "from a robot's 2 cm belt to the 1-1.5 m tracks of swamp and snow vehicles \
             (M113: 0.38 m, tanks 0.6-0.7 m)",
        ),
        get: |p| p.vehicle.track_width,
        set: |p, x| p.vehicle.track_width = x,
        ..length(
            "vehicle.track_width",
            "D",
            "track width D",
            "A5, A6, A10",
            "width of each track; stresses act over D L.",
            "running gear",
        )
    },
    Param {
        range: within(
            End::Open(Limit::Of {
                key: "vehicle.track_width",
                factor: 1.0,
                symbol: "D",
            }),
            End::Closed(Limit::Value(5.0)),
            "wider than a track, so the tracks do not overlap, and at most 5 m (tanks \
             2.5-3 m centre to centre; M113: 2.16 m)",
        ),
        get: |p| p.vehicle.tread,
        set: |p, x| p.vehicle.tread = x,
        ..length(
            "vehicle.tread",
            "B",
            "tread B",
            "A37, A58",
            "centre-to-centre distance of the tracks (b = B / L); the tracks lie at \
             y = +-B/2. It must exceed the track width so the tracks do not overlap.",
            "running gear",
        )
    },
    Param {
        range: within(
            End::Closed(Limit::Of {
                key: "vehicle.contact_length",
                factor: 0.05,
                symbol: "L/20",
            }),
            End::Closed(HALF_L),
            "at least two road wheels along the contact and at most about twenty (M113: five, \
             l = L/4)",
        ),
        get: |p| p.vehicle.road_wheel_spacing,
        set: |p, x| p.vehicle.road_wheel_spacing = x,
        ..length(
            "vehicle.road_wheel_spacing",
            "l",
            "road-wheel spacing l",
            "A10-A24",
            "road-wheel spacing; the track-tension relief acts over one spacing at a \
             track end, beta = l / L.",
            "running gear",
        )
    },
    Param {
        range: closed(
            0.0,
            4.0,
            "from the ground to 4 m (tanks and carriers about 1 m; a CG much higher than the \
             tread tips any tracked vehicle over)",
        ),
        get: |p| p.vehicle.cg_height,
        set: |p, x| p.vehicle.cg_height = x,
        ..length(
            "vehicle.cg_height",
            "H",
            "CG height H",
            "A5, A6",
            "height of the centre of gravity above the ground (h = H / L); it sets the \
             load transfer between the tracks.",
            "centre of gravity",
        )
    },
    Param {
        range: within(
            End::Open(Limit::Of {
                key: "vehicle.contact_length",
                factor: -0.5,
                symbol: "-L/2",
            }),
            End::Open(HALF_L),
            "the CG over the contact, where the model's load distribution (A5, A6) keeps both \
             ends loaded",
        ),
        absent: Absent::Default(0.0),
        get: |p| p.vehicle.cg_offset,
        set: |p, x| p.vehicle.cg_offset = x,
        ..length(
            "vehicle.cg_offset",
            "C_X",
            "CG offset C_X",
            "A5, A6, A31",
            "position of the CG ahead of the centre of the contact (c_x = C_X / L); it \
             must lie within the contact.",
            "centre of gravity",
        )
    },
    Param {
        key: "vehicle.yaw_inertia",
        symbol: "I_z",
        label: "yaw inertia I_z",
        equation: "A46-A49",
        description: "moment of inertia about the vertical axis through the CG (the yaw \
                      equation of motion; transient only).",
        group: "mass",
        dimension: Dimension::Inertia,
        units: Units {
            si: "kg m^2",
            us: "slug ft^2",
        },
        range: closed(
            0.05,
            2e6,
            "about m (L^2 + B^2) / 12: from a 20 kg robot (about 0.2 kg m^2) to a 100 t \
             vehicle (about 1e6 kg m^2), with margin; M113: 2.5e4 kg m^2",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.yaw_inertia,
        set: |p, x| p.vehicle.yaw_inertia = x,
    },
    Param {
        key: "vehicle.approach_angle",
        symbol: "theta_a",
        label: "approach angle theta_a",
        equation: "A11-A13",
        description: "angle of the track run at the front; a tight front run presses down \
                      with T sin(theta_a).",
        group: "track ends",
        dimension: Dimension::Angle,
        units: DEGREES,
        range: TRACK_ANGLE,
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.approach_angle,
        set: |p, x| p.vehicle.approach_angle = x,
    },
    Param {
        key: "vehicle.departure_angle",
        symbol: "theta_d",
        label: "departure angle theta_d",
        equation: "A11-A13",
        description: "angle of the track run at the rear; a tight rear run presses down \
                      with T sin(theta_d).",
        group: "track ends",
        dimension: Dimension::Angle,
        units: DEGREES,
        range: TRACK_ANGLE,
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.departure_angle,
        set: |p, x| p.vehicle.departure_angle = x,
    },
    Param {
        key: "vehicle.sprocket_power",
        symbol: "P_s",
        label: "sprocket power",
        equation: "A61",
        description: "power available at the sprockets, both tracks together; the speed \
                      limit trips when the sprocket power sum T_j V_j exceeds it (PT of A61 \
                      on level ground, plus the work of climbing on a slope).",
        group: "power and resistance",
        dimension: Dimension::Power,
        units: Units { si: "kW", us: "hp" },
        range: closed(
            10.0,
            5e6,
            "from a small robot's motors (tens of W) to a 1500 hp tank engine (1.1 MW), with \
             margin",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.sprocket_power,
        set: |p, x| p.vehicle.sprocket_power = x,
    },
    Param {
        key: "vehicle.rolling_resistance",
        symbol: "f_r",
        label: "rolling resistance f_r",
        equation: "A46, A40",
        description: "rolling-resistance coefficient, a force f_r N_j against each track's \
                      motion; also the initial shear displacement Delta_I = f_r L unless \
                      set in the solver options.",
        group: "power and resistance",
        dimension: Dimension::Dimensionless,
        units: PURE,
        range: closed(
            0.0,
            0.5,
            "published track coefficients run from 0.02-0.05 on hard ground to 0.2-0.3 in \
             deep mud; 0.5 with margin (0 for the model's limit checks)",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.vehicle.rolling_resistance,
        set: |p, x| p.vehicle.rolling_resistance = x,
    },
    Param {
        key: "soil.a",
        symbol: "A",
        label: "A",
        equation: "A1",
        description: "the soil's shear strength at large normal stress (asymptote of the \
                      static envelope tau_M = A - M exp(-N sigma)).",
        group: "",
        dimension: Dimension::Pressure,
        units: STRESS,
        range: closed(
            0.1 * PSI,
            500.0 * PSI,
            "published clays and sands: 1-25 psi (Table 2: 5.4-24 psi); from a very soft \
             clay's 0.1 psi to a hard or frozen surface's few MPa",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.a,
        set: |p, x| p.soil.a = x,
    },
    Param {
        key: "soil.m",
        symbol: "M",
        label: "M",
        equation: "A1",
        description: "A - M is the static cohesion C, the strength at zero normal stress. \
                      M = A is a cohesionless soil; the cohesion cannot be negative.",
        group: "",
        dimension: Dimension::Pressure,
        units: STRESS,
        range: within(
            End::Closed(ZERO),
            End::Closed(Limit::Of {
                key: "soil.a",
                factor: 1.0,
                symbol: "A",
            }),
            "the static cohesion A - M cannot be negative; M = A is a cohesionless sand, M = 0 \
             a soil whose strength does not grow with load",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.m,
        set: |p, x| p.soil.m = x,
    },
    Param {
        key: "soil.n",
        symbol: "N",
        label: "N",
        equation: "A1",
        description: "how fast the static strength rises with normal stress, the curvature \
                      of the envelope. N = 0 is a purely cohesive soil.",
        group: "",
        dimension: Dimension::InversePressure,
        units: Units {
            si: "1/kPa",
            us: "1/psi",
        },
        range: closed(
            0.0,
            5.0 / PSI,
            "0 for a purely cohesive clay; published fits 0.004-0.25 1/psi (Table 2: \
             0.02-0.23 1/psi); 5 1/psi reaches A within a fraction of a psi",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.n,
        set: |p, x| p.soil.n = x,
    },
    Param {
        key: "soil.c_d",
        symbol: "C_d",
        label: "C_d",
        equation: "A2",
        description: "the gain in strength at high rates of shearing, the dynamic cohesion \
                      C_d [1 - exp(-Lambda w)].",
        group: "",
        dimension: Dimension::Pressure,
        units: STRESS,
        range: closed(
            0.0,
            100.0 * PSI,
            "the rate gain of strength: Table 2 has 0-2.6 psi; 100 psi, several times any \
             published soil's",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.c_d,
        set: |p, x| p.soil.c_d = x,
    },
    Param {
        key: "soil.lambda",
        symbol: "Lambda",
        label: "Lambda",
        equation: "A2",
        description: "rate constant of the dynamic cohesion; w is the slip speed. \
                      Lambda = 0 gives the static criterion A1.",
        group: "",
        dimension: Dimension::RateConstant,
        units: Units {
            si: "s/m",
            us: "s/in",
        },
        range: closed(
            0.0,
            1000.0 / INCH,
            "0 for the static criterion; Table 2 fits 10 s/in for every soil; up to 1000 s/in \
             (the gain then saturates at slips of a thousandth of an inch per second)",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.lambda,
        set: |p, x| p.soil.lambda = x,
    },
    Param {
        key: "soil.g",
        symbol: "G",
        label: "G",
        equation: "A3, A4, A7",
        description: "initial shear stiffness of Kondner's hyperbolic law \
                      tau = G tau_M Delta / (tau_M + G |Delta|), as measured in the 4 in \
                      shear box; the model uses G_e = G x 4 in / L (footnote to A7).",
        group: "",
        dimension: Dimension::Stiffness,
        units: Units {
            si: "MPa/m",
            us: "psi/in",
        },
        range: closed(
            0.1 * PSI / INCH,
            1e16,
            "measured shear-box stiffnesses: 50-500 psi/in for clays and sands (Table 2: \
             100-270 psi/in); from a remoulded mud's 0.1 psi/in up to 1e16 Pa/m (4e10 \
             psi/in), where the hyperbolic law is the rigid-plastic limit the model checks \
             use (1e15 Pa/m)",
        ),
        kind: Kind::Real,
        absent: Absent::Required,
        get: |p| p.soil.g,
        set: |p, x| p.soil.g = x,
    },
    Param {
        key: "ground.slope",
        symbol: "eta",
        label: "slope eta",
        equation: "A54, A55",
        description: "slope of the ground plane; steeper ground than 60 deg is outside the \
                      model's intent.",
        group: "",
        dimension: Dimension::Angle,
        units: DEGREES,
        range: within(
            End::Closed(ZERO),
            // 60 deg as a scene's "60 deg" reads (60 x pi/180, which is one ulp below
            // FRAC_PI_3), so that the open end refuses it.
            End::Open(Limit::Value(60.0 * (std::f64::consts::PI / 180.0))),
            "level ground up to 60 deg: no tracked vehicle climbs or traverses steeper \
             ground (the report's slopes go to about 30 deg)",
        ),
        kind: Kind::Real,
        absent: Absent::Default(0.0),
        get: |p| p.ground.slope,
        set: |p, x| p.ground.slope = x,
    },
    Param {
        key: "ground.aspect",
        symbol: "chi_0",
        label: "aspect chi_0",
        equation: "A54, A55",
        description: "counter-clockwise angle from the up-slope direction to the vehicle's \
                      x axis at psi = 0.",
        group: "",
        dimension: Dimension::Angle,
        units: DEGREES,
        range: closed(
            -4.0 * std::f64::consts::PI,
            4.0 * std::f64::consts::PI,
            "an angle: one turn either way gives every direction, two allow a direction \
             written either way round",
        ),
        kind: Kind::Real,
        absent: Absent::Default(0.0),
        get: |p| p.ground.aspect,
        set: |p, x| p.ground.aspect = x,
    },
    Param {
        key: "solver.slip_regularisation",
        symbol: "w_eps",
        label: "slip smoothing w_eps",
        equation: "A7-A9",
        description: "the shear stress points along the slip, \
                      tau (w_x, w_y) / sqrt(w^2 + w_eps^2) (docs/model.md section 6); in \
                      straight running it sets the predicted slip.",
        group: "",
        dimension: Dimension::Speed,
        units: Units {
            si: "m/s",
            us: "ft/s",
        },
        range: closed(
            1e-6,
            0.1,
            "below 1e-6 m/s the slip direction is a step no Newton solver follows (and w_eps^2 \
             underflows near 1e-154 m/s); above 0.1 m/s it changes the predicted slip and \
             forces",
        ),
        kind: Kind::Real,
        absent: Absent::Default(1e-4),
        get: |p| p.options.slip_regularisation,
        set: |p, x| p.options.slip_regularisation = x,
    },
    Param {
        key: "solver.initial_displacement",
        symbol: "Delta_I",
        label: "initial shear Delta_I",
        equation: "A40",
        description: "shear displacement of a belt element as it enters the contact; the \
                      report ties it to f_r L.",
        group: "",
        dimension: Dimension::Length,
        units: LENGTH,
        range: within(
            End::Closed(ZERO),
            End::Closed(Limit::Of {
                key: "vehicle.contact_length",
                factor: 1.0,
                symbol: "L",
            }),
            "an entering belt element carries at most a contact length of shear; the report's \
             f_r L is about a tenth of it",
        ),
        kind: Kind::Real,
        absent: Absent::Auto(Auto {
            word: "auto",
            meaning: "f_r L",
            is_auto: |p| p.options.initial_displacement.is_none(),
            set_auto: |p| p.options.initial_displacement = None,
        }),
        get: |p| {
            p.options
                .initial_displacement
                .unwrap_or(p.vehicle.rolling_resistance * p.vehicle.contact_length)
        },
        set: |p, x| p.options.initial_displacement = Some(x),
    },
    Param {
        key: "solver.gravity",
        symbol: "g",
        label: "gravity g",
        equation: "A46-A49",
        description: "gravitational acceleration; the mass is W / g.",
        group: "",
        dimension: Dimension::Acceleration,
        units: Units {
            si: "m/s^2",
            us: "ft/s^2",
        },
        range: closed(
            1.0,
            30.0,
            "from the Moon's 1.6 m/s^2 to beyond Jupiter's 25 m/s^2",
        ),
        kind: Kind::Real,
        absent: Absent::Default(STANDARD_GRAVITY),
        get: |p| p.options.gravity,
        set: |p, x| p.options.gravity = x,
    },
    Param {
        key: "solver.nodes_per_panel",
        symbol: "n",
        label: "nodes per panel",
        equation: "docs/model.md section 8",
        description: "Gauss-Legendre nodes per quadrature panel along each track; more \
                      nodes, smoother stress fields, slower solves.",
        group: "",
        dimension: Dimension::Dimensionless,
        units: PURE,
        range: closed(
            2.0,
            32.0,
            "2 nodes is the least rule that follows the stress along a panel; beyond 32 the \
             rule gains nothing but time",
        ),
        kind: Kind::Integer,
        absent: Absent::Default(6.0),
        get: nodes_get,
        set: nodes_set,
    },
];

/// The enumerated options.
pub const CHOICES: [Choice; 1] = [Choice {
    key: "solver.tension",
    label: "tension relief",
    equation: "A10-A24",
    description: "how track tension relieves the normal stress at the track ends \
                  (docs/model.md section 4): belt (a driving track is tight at the rear), paper \
                  (the rule as printed), off.",
    values: &["belt", "paper", "off"],
    get: |p| p.options.tension.as_str(),
    set: |p, w| match TensionRule::parse(w) {
        Some(t) => {
            p.options.tension = t;
            true
        }
        None => false,
    },
}];

/// The on/off options.
pub const FLAGS: [Flag; 1] = [Flag {
    key: "solver.shear_box_correction",
    label: "shear-box correction G_e = G x 4 in / L",
    equation: "A7 (footnote)",
    description: "the stiffness measured in the 4 in box, scaled to the track",
    default: true,
    get: |p| p.options.shear_box_correction,
    set: |p, b| p.options.shear_box_correction = b,
}];

/// The numeric parameter with dotted key `key`.
#[must_use]
pub fn param(key: &str) -> Option<&'static Param> {
    PARAMS.iter().find(|p| p.key == key)
}

/// The registry's own spelling of `key` (numeric, choice or flag), if it is one: a
/// `'static` key for a key known only at run time.
#[must_use]
pub fn key(key: &str) -> Option<&'static str> {
    let numbers = PARAMS.iter().map(|p| p.key);
    let choices = CHOICES.iter().map(|c| c.key);
    let flags = FLAGS.iter().map(|f| f.key);
    numbers.chain(choices).chain(flags).find(|k| *k == key)
}

/// The numeric parameters of one section, in order.
pub fn section(s: Section) -> impl Iterator<Item = &'static Param> {
    PARAMS.iter().filter(move |p| p.section() == Some(s))
}

/// Every key of a section (numeric, choices, flags), for the scene's list of valid keys.
#[must_use]
pub fn keys(s: Section) -> Vec<&'static str> {
    let numbers = section(s).map(Param::name);
    let choices = CHOICES
        .iter()
        .filter(move |c| c.section() == Some(s))
        .map(Choice::name);
    let flags = FLAGS
        .iter()
        .filter(move |f| f.section() == Some(s))
        .map(Flag::name);
    numbers.chain(choices).chain(flags).collect()
}

/// Checks the parameters of section `s` (in registry order; `auto` values are the model's
/// own and not checked).
///
/// # Errors
/// The first parameter out of range.
pub fn validate_section(s: Section, p: &Parameters) -> Result<(), ParamError> {
    for e in section(s) {
        if !e.is_auto(p) {
            e.check((e.get)(p), p)?;
        }
    }
    Ok(())
}

/// Checks every parameter, section by section in scene order.
///
/// # Errors
/// The first parameter out of range.
pub fn validate(p: &Parameters) -> Result<(), ParamError> {
    for s in Section::ALL {
        validate_section(s, p)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> Parameters {
        Parameters {
            vehicle: crate::presets::m113(),
            soil: crate::presets::soil_139_144(),
            ground: Ground::default(),
            options: Options::default(),
            track_soils: None,
            terrain: None,
        }
    }

    #[test]
    fn every_accessor_reads_back_what_it_wrote_and_nothing_else() {
        let base = example();
        for (k, e) in PARAMS.iter().enumerate() {
            let mut p = base.clone();
            let x = 1.0 + f64::from(u8::try_from(k).unwrap());
            (e.set)(&mut p, x);
            assert_eq!(p.get(e.key), Some(x), "{}", e.key);
            for other in &PARAMS {
                if other.key != e.key && !(other.is_auto(&p) || other.is_auto(&base)) {
                    assert_eq!(
                        (other.get)(&p),
                        (other.get)(&base),
                        "{} moved {}",
                        e.key,
                        other.key
                    );
                }
            }
        }
        for c in &CHOICES {
            for w in c.values {
                let mut p = base.clone();
                assert!((c.set)(&mut p, w));
                assert_eq!((c.get)(&p), *w);
            }
            assert!(!(c.set)(&mut base.clone(), "nonsense"));
        }
        for f in &FLAGS {
            let mut p = base.clone();
            (f.set)(&mut p, !f.default);
            assert_eq!((f.get)(&p), !f.default);
        }
    }

    #[test]
    fn keys_are_unique_sectioned_and_limits_name_real_parameters() {
        let mut all: Vec<&str> = PARAMS.iter().map(|p| p.key).collect();
        all.extend(CHOICES.iter().map(|c| c.key));
        all.extend(FLAGS.iter().map(|f| f.key));
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "duplicate key");
        for e in &PARAMS {
            assert!(e.section().is_some(), "{}", e.key);
            for end in [e.range.low, e.range.high] {
                if let End::Open(Limit::Of { key, .. }) | End::Closed(Limit::Of { key, .. }) = end {
                    assert!(param(key).is_some(), "{} refers to {key}", e.key);
                }
            }
        }
    }

    #[test]
    fn defaults_are_the_options_and_ground_defaults() {
        let mut p = example();
        for e in &PARAMS {
            match e.absent {
                Absent::Default(x) => (e.set)(&mut p, x),
                Absent::Auto(a) => (a.set_auto)(&mut p),
                Absent::Required => {}
            }
        }
        for c in &CHOICES {
            assert!((c.set)(&mut p, c.values[0]));
        }
        for f in &FLAGS {
            (f.set)(&mut p, f.default);
        }
        assert_eq!(p.options, Options::default());
        assert_eq!(p.ground, Ground::default());
        assert_eq!(p.vehicle.cg_offset, 0.0);
    }

    #[test]
    fn ranges_refuse_their_edges_as_stated_and_word_them() {
        let p = example();
        let e = param("vehicle.tread").unwrap();
        assert!(!e.accepts(p.vehicle.track_width, &p));
        assert!(e.accepts(p.vehicle.track_width * 1.01, &p));
        let m = param("soil.m").unwrap();
        assert!(m.accepts(p.soil.a, &p) && !m.accepts(p.soil.a * 1.001, &p));
        assert!(
            m.requirement(&p)
                .starts_with("must be in [0, A = 44815.9] Pa"),
            "{}",
            m.requirement(&p)
        );
        let n = param("solver.nodes_per_panel").unwrap();
        assert!(n.accepts(32.0, &p) && !n.accepts(33.0, &p) && !n.accepts(6.5, &p));
        assert_eq!(n.requirement(&p), "must be an integer in [2, 32]");
        let s = param("ground.slope").unwrap();
        assert_eq!(s.requirement(&p), "must be in [0, 60) deg");
        let err = s.check(1.1, &p).unwrap_err();
        assert_eq!(err.field, "ground.slope");
        assert!(
            err.message().starts_with("63.0254 deg is out of range"),
            "{}",
            err.message()
        );
        assert!(
            param("vehicle.weight")
                .unwrap()
                .check(f64::NAN, &p)
                .is_err()
        );
        let d = param("solver.initial_displacement").unwrap();
        assert_eq!(
            d.requirement(&p),
            "must be in [0, L = 2.667] m (or \"auto\")"
        );
        let w = param("vehicle.weight").unwrap();
        assert_eq!(w.requirement(&p), "must be in [200, 1000000] N");
        assert!(w.accepts(200.0, &p) && w.accepts(1e6, &p));
        assert!(!w.accepts(199.9, &p) && !w.accepts(1.0001e6, &p));
    }

    /// Every parameter has a plausibility range with a basis in words, bounded at both
    /// ends by finite limits, that holds the report's vehicle on its soil.
    #[test]
    fn every_range_is_bounded_has_its_basis_and_holds_the_report_vehicle() {
        let p = example();
        for e in &PARAMS {
            assert!(
                e.range.basis.len() > 20,
                "{}: no basis for its range",
                e.key
            );
            for end in [e.range.low, e.range.high] {
                let l = match end {
                    End::Free => panic!("{}: an open-ended range", e.key),
                    End::Closed(l) | End::Open(l) => Param::limit(l, &p),
                };
                assert!(l.is_finite(), "{}: limit {l}", e.key);
            }
            assert!(e.accepts((e.get)(&p), &p), "{}: the M113 is refused", e.key);
        }
    }
}
