//! Validated parameters: the vehicle, the soil, the ground and the solver options.
//!
//! Everything is SI and radians. The report's own units (psi, in, ft/s, s/in, psi/in) are
//! converted at the edges (see [`crate::units`]).

use std::fmt;

/// Standard gravity, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Length of the direct-shear box (4 in), m: the `G` correction of the footnote to (A7).
pub const SHEAR_BOX_LENGTH: f64 = 0.1016;

/// The tracked vehicle (the report's Table 3, lost; see `docs/data.md`).
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    /// Weight `W`, N.
    pub weight: f64,
    /// Track–ground contact length `L`, m.
    pub contact_length: f64,
    /// Track width `D`, m.
    pub track_width: f64,
    /// Tread `B` (centre to centre of the tracks), m.
    pub tread: f64,
    /// Road-wheel spacing `l`, m (the tension relief acts over one spacing, `beta = l/L`).
    pub road_wheel_spacing: f64,
    /// Height of the centre of gravity above the ground `H`, m.
    pub cg_height: f64,
    /// Offset of the CG ahead of the geometric centre of the contact `C_X`, m.
    pub cg_offset: f64,
    /// Yaw moment of inertia about the CG `I_z`, kg m^2.
    pub yaw_inertia: f64,
    /// Approach angle of the track at the front `theta_a`, rad.
    pub approach_angle: f64,
    /// Departure angle of the track at the rear `theta_d`, rad.
    pub departure_angle: f64,
    /// Power available at the sprockets (both tracks together), W.
    pub sprocket_power: f64,
    /// Rolling-resistance coefficient `f_r` (A46), dimensionless.
    pub rolling_resistance: f64,
}

/// The six soil constants of (A1)–(A4).
#[derive(Clone, Debug, PartialEq)]
pub struct Soil {
    /// `A`, Pa: strength at large normal stress (static envelope asymptote).
    pub a: f64,
    /// `M`, Pa: `A - M` is the static cohesion `C`.
    pub m: f64,
    /// `N`, 1/Pa: curvature of the static envelope.
    pub n: f64,
    /// `C_d`, Pa: gain in cohesion at high rate of shearing.
    pub c_d: f64,
    /// `Lambda`, s/m: rate constant of the dynamic cohesion.
    pub lambda: f64,
    /// `G`, Pa/m: initial shear stiffness measured in the 4 in shear box.
    pub g: f64,
}

/// The ground plane (A54, A55).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Ground {
    /// Slope `eta` of the plane, rad.
    pub slope: f64,
    /// Aspect `chi_0`: counter-clockwise angle from the up-slope direction to the vehicle's
    /// x axis at `psi = 0`, rad.
    pub aspect: f64,
}

/// How track tension relieves the normal stress at the track ends (docs/model.md section 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TensionRule {
    /// A driving track is tight at the rear, a braking track at the front (default).
    #[default]
    Belt,
    /// The paper's rule as printed (A11–A13): outer at the rear, inner by the sign of `xi`.
    Paper,
    /// No tension relief.
    Off,
}

impl TensionRule {
    /// The spelling used in scene files.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Belt => "belt",
            Self::Paper => "paper",
            Self::Off => "off",
        }
    }
}

impl fmt::Display for TensionRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Solver options: the choices the report leaves open.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Tension relief rule.
    pub tension: TensionRule,
    /// Slip-direction regularisation `w_eps`, m/s (docs/model.md section 6).
    pub slip_regularisation: f64,
    /// Initial shear displacement `Delta_I`, m; `None` means the report's `f_r L`.
    pub initial_displacement: Option<f64>,
    /// Apply the shear-box size correction `G_e = G * 4 in / L` (footnote to A7).
    pub shear_box_correction: bool,
    /// Gravitational acceleration, m/s^2.
    pub gravity: f64,
    /// Gauss–Legendre nodes per quadrature panel.
    pub nodes_per_panel: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            tension: TensionRule::Belt,
            slip_regularisation: 1e-4,
            initial_displacement: None,
            shear_box_correction: true,
            gravity: STANDARD_GRAVITY,
            nodes_per_panel: 6,
        }
    }
}

/// A parameter outside its valid range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field} = {value} {unit} is out of range: {requirement}")]
pub struct ParamError {
    /// Dotted name of the parameter, as in scene files (`vehicle.contact_length`).
    pub field: &'static str,
    /// The offending value, SI.
    pub value: f64,
    /// Its SI unit.
    pub unit: &'static str,
    /// The valid range, in words.
    pub requirement: String,
}

fn check(
    field: &'static str,
    value: f64,
    unit: &'static str,
    ok: bool,
    requirement: impl Into<String>,
) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError {
            field,
            value,
            unit,
            requirement: requirement.into(),
        })
    }
}

fn positive(field: &'static str, value: f64, unit: &'static str) -> Result<(), ParamError> {
    check(
        field,
        value,
        unit,
        value > 0.0,
        "must be a finite number > 0",
    )
}

impl Vehicle {
    /// Checks every field for physical sense.
    ///
    /// # Errors
    /// The first parameter out of range, with the range in words.
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("vehicle.weight", self.weight, "N")?;
        positive("vehicle.contact_length", self.contact_length, "m")?;
        positive("vehicle.track_width", self.track_width, "m")?;
        check(
            "vehicle.tread",
            self.tread,
            "m",
            self.tread > self.track_width,
            format!(
                "must exceed the track width ({} m) so the tracks do not overlap",
                self.track_width
            ),
        )?;
        check(
            "vehicle.road_wheel_spacing",
            self.road_wheel_spacing,
            "m",
            self.road_wheel_spacing > 0.0 && self.road_wheel_spacing <= 0.5 * self.contact_length,
            format!(
                "must be > 0 and at most half the contact length ({} m)",
                0.5 * self.contact_length
            ),
        )?;
        check(
            "vehicle.cg_height",
            self.cg_height,
            "m",
            self.cg_height >= 0.0,
            "must be >= 0",
        )?;
        check(
            "vehicle.cg_offset",
            self.cg_offset,
            "m",
            self.cg_offset.abs() < 0.5 * self.contact_length,
            format!(
                "must lie within the contact, |C_X| < L/2 = {} m",
                0.5 * self.contact_length
            ),
        )?;
        positive("vehicle.yaw_inertia", self.yaw_inertia, "kg m^2")?;
        let right = std::f64::consts::FRAC_PI_2;
        check(
            "vehicle.approach_angle",
            self.approach_angle,
            "rad",
            (0.0..right).contains(&self.approach_angle),
            "must be in [0, 90) deg",
        )?;
        check(
            "vehicle.departure_angle",
            self.departure_angle,
            "rad",
            (0.0..right).contains(&self.departure_angle),
            "must be in [0, 90) deg",
        )?;
        positive("vehicle.sprocket_power", self.sprocket_power, "W")?;
        check(
            "vehicle.rolling_resistance",
            self.rolling_resistance,
            "",
            (0.0..1.0).contains(&self.rolling_resistance),
            "must be in [0, 1)",
        )
    }
}

impl Soil {
    /// Checks the constants: all non-negative, `A >= M`, `G > 0`.
    ///
    /// # Errors
    /// The first constant out of range.
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("soil.a", self.a, "Pa")?;
        check(
            "soil.m",
            self.m,
            "Pa",
            self.m >= 0.0 && self.m <= self.a,
            format!(
                "must be in [0, A] = [0, {} Pa] (the static cohesion A - M cannot be negative)",
                self.a
            ),
        )?;
        check("soil.n", self.n, "1/Pa", self.n >= 0.0, "must be >= 0")?;
        check("soil.c_d", self.c_d, "Pa", self.c_d >= 0.0, "must be >= 0")?;
        check(
            "soil.lambda",
            self.lambda,
            "s/m",
            self.lambda >= 0.0,
            "must be >= 0",
        )?;
        positive("soil.g", self.g, "Pa/m")
    }

    /// Static cohesion `C = A - M`, Pa.
    #[must_use]
    pub fn cohesion(&self) -> f64 {
        self.a - self.m
    }
}

impl Ground {
    /// Checks the slope: `0 <= eta < 60 deg` (steeper ground is outside the model's intent).
    ///
    /// # Errors
    /// The slope or aspect out of range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(
            "ground.slope",
            self.slope,
            "rad",
            (0.0..std::f64::consts::FRAC_PI_3).contains(&self.slope),
            "must be in [0, 60) deg",
        )?;
        check("ground.aspect", self.aspect, "rad", true, "must be finite")
    }
}

impl Options {
    /// Checks the options.
    ///
    /// # Errors
    /// The first option out of range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check(
            "solver.slip_regularisation",
            self.slip_regularisation,
            "m/s",
            self.slip_regularisation > 0.0 && self.slip_regularisation <= 0.1,
            "must be in (0, 0.1] m/s",
        )?;
        if let Some(d) = self.initial_displacement {
            check(
                "solver.initial_displacement",
                d,
                "m",
                d >= 0.0,
                "must be >= 0 (or \"auto\")",
            )?;
        }
        check(
            "solver.gravity",
            self.gravity,
            "m/s^2",
            self.gravity > 0.0,
            "must be > 0",
        )?;
        #[allow(clippy::cast_precision_loss)]
        let n = self.nodes_per_panel as f64;
        check(
            "solver.nodes_per_panel",
            n,
            "",
            (2..=32).contains(&self.nodes_per_panel),
            "must be an integer in [2, 32]",
        )
    }
}
