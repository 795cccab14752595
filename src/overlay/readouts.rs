//! The numbers plotted beside the drawing, read off a [`Solution`] (SI units); the turn's
//! geometry (radius, `P`, `xi`) is left out in straight running ([`super::is_straight`]).

use crate::model::limits::mean_slip_speed;
use crate::model::{Model, Solution};

/// The plotted quantities of one solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readouts {
    /// Speed of the CG, m/s.
    pub speed: f64,
    /// Lateral acceleration of the CG (body y, left positive), g.
    pub lateral_accel_g: f64,
    /// Total power `PT` (A61), W.
    pub power_total: f64,
    /// Power `P_j` of `[left, right]` (A59), W.
    pub power: [f64; 2],
    /// Radius of curvature of the CG path (A29), m; `None` when straight
    /// ([`super::is_straight`]).
    pub radius: Option<f64>,
    /// Pivot offset `P` (A31), m; `None` when straight ([`super::is_straight`]).
    pub pivot_offset: Option<f64>,
    /// `xi_j = C_j / L` of `[left, right]`; `None` when straight ([`super::is_straight`]).
    pub xi: Option<[f64; 2]>,
    /// Steering ratio `V_outer / V_inner`; `None` with the inner track locked.
    pub steering_ratio: Option<f64>,
    /// Track speeds `V_j` of `[left, right]`, m/s.
    pub track_speed: [f64; 2],
    /// Contact-averaged slip speed of `[left, right]`, m/s (the quantity of criterion (a)).
    pub slip_speed: [f64; 2],
    /// Yaw rate `r`, rad/s (counter-clockwise positive).
    pub yaw_rate: f64,
    /// Side-slip angle `atan2(v_y, v_x)`, rad.
    pub side_slip: f64,
    /// Heading `psi` (yaw angle in the ground plane), rad.
    pub heading: f64,
    /// Track tension `T_j` of `[left, right]` (A10), N.
    pub tension: [f64; 2],
    /// Normal load `N_j` of `[left, right]`, N.
    pub normal_load: [f64; 2],
    /// Least normal stress along `[left, right]` before clamping, Pa (negative: lift-off).
    pub min_pressure: [f64; 2],
    /// Power available at the sprockets, W.
    pub power_available: f64,
    /// Half the contact length `L/2`, m: the pivot offset at which criterion (b) trips.
    pub half_contact_length: f64,
}

impl Readouts {
    /// The readouts of `sol`.
    #[must_use]
    pub fn new(model: &Model, sol: &Solution) -> Self {
        let centres = super::turn_centres(model, sol);
        let l = model.vehicle.contact_length;
        Self {
            speed: sol.speed(),
            lateral_accel_g: sol.lateral_accel_g(model.options.gravity),
            power_total: sol.power_total(),
            power: [sol.tracks[0].power, sol.tracks[1].power],
            radius: sol.radius().filter(|_| centres.is_some()),
            pivot_offset: centres.map(|c| c.pivot_offset),
            xi: centres.map(|c| c.icr_offset.map(|o| o / l)),
            steering_ratio: sol.steering_ratio(),
            track_speed: [sol.tracks[0].speed, sol.tracks[1].speed],
            slip_speed: mean_slip_speed(sol),
            yaw_rate: sol.yaw_rate,
            side_slip: sol.side_slip(),
            heading: sol.pose[2],
            tension: [sol.tracks[0].tension, sol.tracks[1].tension],
            normal_load: [sol.tracks[0].normal_load, sol.tracks[1].normal_load],
            min_pressure: [
                sol.tracks[0].min_normal_stress,
                sol.tracks[1].min_normal_stress,
            ],
            power_available: model.vehicle.sprocket_power,
            half_contact_length: 0.5 * model.vehicle.contact_length,
        }
    }
}
