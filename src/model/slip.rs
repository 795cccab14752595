//! Kinematics and slip (A25–A39), in the signed frame of docs/model.md section 5.
//!
//! | code | report | unit |
//! |---|---|---|
//! | `slip_long(j)` | `w_x,j = V_j - (v_x - r s_j B/2)` (A37) | m/s |
//! | `slip_lat(X)` | `w_y = -(v_y + r (X - C_X))` (A34, A36) | m/s |
//! | `pivot_offset` | `P = X_I - C_X = -v_y / r` (A31) | m |
//! | `icr_offset(j)` | `C_j = w_x,j / |r|` (A33, A38) | m |
//!
//! Slip velocities stay finite through straight running; the quantities that divide by `r`
//! are display quantities and are `None` there.

use super::{Real, Side};

/// Below this |yaw rate| (rad/s) the motion counts as straight for display quantities.
pub const STRAIGHT_YAW_RATE: f64 = 1e-9;

/// Longitudinal slip velocity of track `j` (A37), m/s: `V_j - (v_x - r s_j B/2)`.
#[inline]
pub fn slip_long<T: Real>(speed: T, v_x: T, r: T, side: f64, tread: f64) -> T {
    speed - v_x + r * (side * 0.5 * tread)
}

/// Lateral slip velocity at `X` (A34, A36), m/s: `-(v_y + r (X - C_X))`, the same for both
/// tracks.
#[inline]
pub fn slip_lat<T: Real>(v_y: T, r: T, x: T, cg_offset: f64) -> T {
    -(v_y + r * (x - cg_offset))
}

/// Display quantities of a motion that divide by the yaw rate; `None` in straight running.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Centres {
    /// Hull ICR in the body frame `(X_I, Y_I)` from the contact centre, m.
    pub hull: [f64; 2],
    /// Pivot offset `P = X_I - C_X`, m (A31).
    pub pivot_offset: f64,
    /// Track ICRs in the body frame, `[left, right]`, m: `(X_I, y_j + w_x,j / r)`.
    pub tracks: [[f64; 2]; 2],
    /// Track ICR offsets `C_j = w_x,j / |r|`, m (A33, A38).
    pub icr_offset: [f64; 2],
}

/// Centres of rotation of a motion (A31–A38), or `None` when `|r| < STRAIGHT_YAW_RATE`.
#[must_use]
pub fn centres(
    v_x: f64,
    v_y: f64,
    r: f64,
    slip: [f64; 2],
    tread: f64,
    cg_offset: f64,
) -> Option<Centres> {
    if r.abs() < STRAIGHT_YAW_RATE || !r.is_finite() {
        return None;
    }
    let x_i = cg_offset - v_y / r;
    let y_i = v_x / r;
    // Track point (X, s B/2) has ground velocity u_x = v_x - r s B/2 - V (belt) = -w_x; the
    // belt's instantaneous centre lies where u_x vanishes: y = y_j + w_x / r... measured
    // from the belt velocity field u_x(y) = -w_x - r (y - y_j).
    let tracks = [0, 1].map(|j| [x_i, Side::of(j).sign() * 0.5 * tread - slip[j] / r]);
    Some(Centres {
        hull: [x_i, y_i],
        pivot_offset: x_i - cg_offset,
        tracks,
        icr_offset: slip.map(|w| w / r.abs()),
    })
}
