//! Power (A59–A61), sprocket power and the power identity (docs/model.md section 8).

use super::forces::{Resultants, rolling_sign};
use super::{Model, Solution};

/// Power of track `j` (A59), W: slip dissipation plus rolling resistance,
/// `P_j = D ∫ (tau_x w_x + tau_y w_y) dX + f_r N_j |V_j|`.
///
/// `|V_j|` is taken as `V_j sgn(V_j)` with the same smoothed sign as the equations of
/// motion, so that `P_j - T_j V_j = f_r N_j sgn(V_j) w_x,j` holds exactly.
#[must_use]
pub fn track_power(model: &Model, res: &Resultants<f64>, speed: [f64; 2]) -> [f64; 2] {
    let w_eps = model.options.slip_regularisation;
    [0, 1].map(|j| {
        let t = &res.tracks[j];
        t.dissipation
            + model.vehicle.rolling_resistance
                * t.normal_load
                * speed[j]
                * rolling_sign(speed[j], w_eps)
    })
}

/// Residual of the power identity of docs/model.md section 8, W:
///
/// ```text
/// Σ T_j V_j - [Σ D ∫ tau·w + f_r Σ N_j sgn(V_j)(v_x - r s_j B/2) - W (g_x v_x + g_y v_y)
///   + m (v_x dv_x/dt + v_y dv_y/dt) + I_z r dr/dt]
/// ```
///
/// It vanishes whenever the three equations of motion hold, whatever the stress model: a
/// check of the bookkeeping of forces, moments and power.
#[must_use]
pub fn identity_residual(model: &Model, sol: &Solution) -> f64 {
    let veh = &model.vehicle;
    let [vx, vy] = sol.velocity;
    let r = sol.yaw_rate;
    // dv/dt from the body-frame accelerations (A44): a_x = dv_x/dt - r v_y, a_y = dv_y/dt + r v_x.
    let dvx = sol.acceleration[0] + r * vy;
    let dvy = sol.acceleration[1] - r * vx;
    let mut lhs = 0.0;
    let mut rhs = 0.0;
    for (j, t) in sol.tracks.iter().enumerate() {
        lhs += t.tension * t.speed;
        let side = super::Side::of(j).sign();
        rhs += t.dissipation + t.rolling_resistance * (vx - r * side * 0.5 * veh.tread);
    }
    let [gx, gy] = sol.slope_gravity;
    rhs += -veh.weight * (gx * vx + gy * vy)
        + model.mass * (vx * dvx + vy * dvy)
        + veh.yaw_inertia * r * sol.yaw_accel;
    lhs - rhs
}

/// The power the engine delivers to the sprockets, W: `Σ_j T_j V_j` (docs/model.md
/// section 8), what the speed limit's power criterion and the `power-over-available` flag
/// compare with the power available.
///
/// It counts what the equations of motion demand of the drive, the climb included: by the
/// power identity it is the slip dissipation plus the rolling resistance plus
/// `-W (g . v)`, the rate of lifting the vehicle (on level ground it equals `PT` of A61
/// within `f_r N_j w_x,j`, under 1 % in the report's cases). A braking track
/// (`T_j V_j < 0`) gives its power back to the other (regenerative steering: a controlled
/// or double differential carries the inner track's braking torque to the outer one); a
/// clutch-and-brake transmission would waste it instead, and would need
/// `Σ_j max(T_j V_j, 0)`. The project assumes the regenerative drive (the M113's
/// transmission steers through a differential).
#[must_use]
pub fn engine_power(_model: &Model, sol: &Solution) -> f64 {
    sol.sprocket_power_total()
}
