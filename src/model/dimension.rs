//! Physical dimensions of the model's parameters, owned by the core so that the parameter
//! registry ([`super::registry`]) can state them without depending on unit parsing or
//! formatting (which stay at the edge, in `crate::units`).

/// The physical dimension a quantity has. The units accepted for each, their parsing and
/// their formatting live in `crate::units`; the core knows only the SI unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dimension {
    /// A pure number (plain number only, or `%`).
    Dimensionless,
    /// Length, m.
    Length,
    /// Force, N.
    Force,
    /// Mass, kg.
    Mass,
    /// Pressure or stress, Pa.
    Pressure,
    /// Inverse pressure, 1/Pa (the soil constant `N`).
    InversePressure,
    /// Speed, m/s.
    Speed,
    /// Time, s.
    Time,
    /// Rate constant, s/m (the soil constant `Lambda`).
    RateConstant,
    /// Stiffness per unit length, Pa/m (the soil constant `G`).
    Stiffness,
    /// Angle, rad.
    Angle,
    /// Power, W.
    Power,
    /// Moment of inertia, kg m^2.
    Inertia,
    /// Acceleration, m/s^2.
    Acceleration,
    /// Frequency, Hz (1/s).
    Frequency,
    /// Area, m^2 (a shear-box cross-section).
    Area,
    /// A weight, N: a force, or a mass taken at standard gravity (`"14 t"` is
    /// 14000 kg x 9.80665 m/s^2 = 137.293 kN; the vehicle's `W`).
    Weight,
}

impl Dimension {
    /// The name of the dimension in words ("length", "inverse pressure").
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Dimensionless => "pure number",
            Self::Length => "length",
            Self::Force => "force",
            Self::Mass => "mass",
            Self::Pressure => "pressure",
            Self::InversePressure => "inverse pressure",
            Self::Speed => "speed",
            Self::Time => "time",
            Self::RateConstant => "rate constant",
            Self::Stiffness => "stiffness",
            Self::Angle => "angle",
            Self::Power => "power",
            Self::Inertia => "moment of inertia",
            Self::Acceleration => "acceleration",
            Self::Frequency => "frequency",
            Self::Area => "area",
            Self::Weight => "weight",
        }
    }

    /// The SI unit that a plain number is taken in ("m", "Pa", "" for a pure number).
    #[must_use]
    pub fn si_unit(self) -> &'static str {
        match self {
            Self::Dimensionless => "",
            Self::Length => "m",
            Self::Force | Self::Weight => "N",
            Self::Mass => "kg",
            Self::Pressure => "Pa",
            Self::InversePressure => "1/Pa",
            Self::Speed => "m/s",
            Self::Time => "s",
            Self::RateConstant => "s/m",
            Self::Stiffness => "Pa/m",
            Self::Angle => "rad",
            Self::Power => "W",
            Self::Inertia => "kg m^2",
            Self::Acceleration => "m/s^2",
            Self::Frequency => "Hz",
            Self::Area => "m^2",
        }
    }
}

impl std::fmt::Display for Dimension {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
