//! # tracksteer
//!
//! Predicts how a tracked vehicle turns on soft soil with the terrain–vehicle interaction
//! model of the US Army Waterways Experiment Station (Rohani & Baladi, technical report
//! GL-82-4, 1982, Appendix A; program AGIL): a rate-dependent soil strength with Kondner's
//! hyperbolic shear law, normal stress under each track with load transfer and track-tension
//! relief, slip velocities about each track's instantaneous centre of rotation, and the
//! equations of motion in steady state and in transient, on level or sloping ground.
//!
//! The physics lives in [`model`], which depends on no GUI, GPU or I/O crate; [`overlay`]
//! turns a model solution into world-frame geometry for every drawing; `record` (feature
//! `record`) logs it to a Rerun `.rrd` file. SI units and
//! radians throughout; [`units`] converts the report's psi, inches and ft/s at the edges.
//!
//! ```
//! use tracksteer::model::{steady, Ground, Model, Options, Soil, Vehicle};
//! use tracksteer::units::{IN, LBF, PSI};
//!
//! let vehicle = Vehicle {
//!     weight: 18_000.0 * LBF, contact_length: 105.0 * IN, track_width: 15.0 * IN,
//!     tread: 85.0 * IN, road_wheel_spacing: 26.3 * IN, cg_height: 0.95, cg_offset: 0.0,
//!     yaw_inertia: 25_000.0, approach_angle: 30f64.to_radians(),
//!     departure_angle: 25f64.to_radians(), sprocket_power: 145e3, rolling_resistance: 0.08,
//! };
//! // Redwood site 7B, series 139-144 (Table 2).
//! let soil = Soil { a: 6.5 * PSI, m: 4.94 * PSI, n: 0.09 / PSI, c_d: 1.75 * PSI,
//!                   lambda: 10.0 / IN, g: 270.0 * PSI / IN };
//! let model = Model::new(vehicle, soil, Ground::default(), Options::default()).unwrap();
//! let turn = steady::solve(&model, &steady::SteadyDrive::Tracks { left: 6.0, right: 4.0 }, None).unwrap();
//! // The faster left track turns the vehicle to the right (clockwise, r < 0).
//! assert!(turn.solution.yaw_rate < 0.0);
//! ```

#[cfg(feature = "gui")]
pub mod app;
pub mod calibrate;
#[cfg(feature = "cli")]
pub mod cli;
pub mod figure;
pub mod model;
pub mod overlay;
pub mod presets;
#[cfg(feature = "record")]
pub mod record;
#[cfg(feature = "gui")]
pub mod render;
pub mod scene;
pub mod uncertainty;
pub mod units;
