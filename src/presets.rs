//! The report's vehicle and soils as built-in presets (values from `docs/data/`; each
//! marked printed, inferred or assumed in the scene files that ship them).

use crate::model::{Soil, Vehicle};
use crate::units::{DEG, IN, LBF, PSI};

/// The M113-like test vehicle (Table 3 lost): M113 track geometry, weight inferred from the
/// printed 5.71 psi ground pressure, CG height and yaw inertia estimated, angles, power and
/// rolling resistance assumed.
#[must_use]
pub fn m113() -> Vehicle {
    Vehicle {
        weight: 18_000.0 * LBF,
        contact_length: 105.0 * IN,
        track_width: 15.0 * IN,
        tread: 85.0 * IN,
        road_wheel_spacing: 26.3 * IN,
        cg_height: 0.95,
        cg_offset: 0.0,
        yaw_inertia: 25_000.0,
        approach_angle: 30.0 * DEG,
        departure_angle: 25.0 * DEG,
        sprocket_power: 145e3,
        rolling_resistance: 0.08,
    }
}

/// A soil from Table 2's units: `A, M, C_d` in psi, `N` in 1/psi, `Lambda` in s/in, `G` in
/// psi/in.
#[must_use]
pub fn soil_from_report(a: f64, m: f64, n: f64, c_d: f64, lambda: f64, g: f64) -> Soil {
    Soil {
        a: a * PSI,
        m: m * PSI,
        n: n / PSI,
        c_d: c_d * PSI,
        lambda: lambda / IN,
        g: g * PSI / IN,
    }
}

/// Table 2, series 131-134 (Redwood site 7A, plowed, CH clay).
#[must_use]
pub fn soil_131_134() -> Soil {
    soil_from_report(5.4, 3.65, 0.23, 2.14, 10.0, 125.0)
}

/// Table 2, series 139-144 (Redwood site 7B, natural ground, CH clay).
#[must_use]
pub fn soil_139_144() -> Soil {
    soil_from_report(6.5, 4.94, 0.09, 1.75, 10.0, 270.0)
}

/// Table 2, series 157-159 (WES site 8, hydraulic fill, CL clay).
#[must_use]
pub fn soil_157_159() -> Soil {
    soil_from_report(24.0, 19.94, 0.02, 2.64, 10.0, 250.0)
}

/// The default scene's model: [`m113`] on [`soil_139_144`], level ground, default options
/// (the model most tests and benchmarks start from).
///
/// # Panics
/// Never: the presets are within every parameter's valid range.
#[must_use]
pub fn m113_on_139_144() -> crate::model::Model {
    crate::model::Model::new(
        m113(),
        soil_139_144(),
        crate::model::Ground::default(),
        crate::model::Options::default(),
    )
    .expect("the presets are valid")
}

/// The default scene's steady turn: [`m113_on_139_144`] and its steady state at track
/// speeds 5 / 4 m/s (left / right), the state most view and drawing tests show.
///
/// # Panics
/// Never: this state converges (the reference tests check it).
#[must_use]
pub fn default_turn() -> (crate::model::Model, crate::model::Solution) {
    let m = m113_on_139_144();
    let drive = crate::model::steady::SteadyDrive::Tracks {
        left: 5.0,
        right: 4.0,
    };
    let sol = crate::model::steady::solve(&m, &drive, None)
        .expect("the default turn converges")
        .solution;
    (m, sol)
}
