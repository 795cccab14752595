//! Rotations as unit quaternions `[x, y, z, w]` (the order Rerun and glam use), and the
//! frames of a drawing: world (z up, gravity along -z), the ground plane tilted by the
//! slope, and the body on it.

use crate::model::Ground;

/// A unit quaternion `[x, y, z, w]`.
pub type Quat = [f64; 4];

/// The identity rotation.
pub const IDENTITY: Quat = [0.0, 0.0, 0.0, 1.0];

/// Rotation by `angle` (rad, right-handed) about the unit `axis`.
#[must_use]
pub fn axis_angle(axis: [f64; 3], angle: f64) -> Quat {
    let (s, c) = (0.5 * angle).sin_cos();
    [axis[0] * s, axis[1] * s, axis[2] * s, c]
}

/// The rotation `a` after `b` (`a * b`).
#[must_use]
pub fn mul(a: Quat, b: Quat) -> Quat {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// `v` rotated by the unit quaternion `q`.
#[must_use]
pub fn rotate(q: Quat, v: [f64; 3]) -> [f64; 3] {
    let [x, y, z, w] = q;
    // v' = v + 2 w (u × v) + 2 u × (u × v), u = (x, y, z).
    let t = [
        2.0 * (y * v[2] - z * v[1]),
        2.0 * (z * v[0] - x * v[2]),
        2.0 * (x * v[1] - y * v[0]),
    ];
    [
        v[0] + w * t[0] + (y * t[2] - z * t[1]),
        v[1] + w * t[1] + (z * t[0] - x * t[2]),
        v[2] + w * t[2] + (x * t[1] - y * t[0]),
    ]
}

/// `a + b`.
#[must_use]
pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `s a`.
#[must_use]
pub fn scale(s: f64, a: [f64; 3]) -> [f64; 3] {
    [s * a[0], s * a[1], s * a[2]]
}

/// A rigid transform: `p_world = rotation * p_local + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Translation, m.
    pub translation: [f64; 3],
    /// Rotation, unit quaternion `[x, y, z, w]`.
    pub rotation: Quat,
}

impl Pose {
    /// A local point in the parent frame.
    #[must_use]
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        add(rotate(self.rotation, p), self.translation)
    }
    /// A local direction in the parent frame.
    #[must_use]
    pub fn direction(&self, v: [f64; 3]) -> [f64; 3] {
        rotate(self.rotation, v)
    }
}

/// Up-slope unit direction in the ground plane's own coordinates (the frame the model's
/// pose `(x, y, psi)` lives in). The model's aspect `chi_0` is the counter-clockwise angle
/// from up-slope to the body x axis at `psi = 0`, so up-slope lies at `-chi_0` from plane x.
#[must_use]
pub fn up_slope_in_plane(ground: &Ground) -> [f64; 2] {
    let (s, c) = ground.aspect.sin_cos();
    [c, -s]
}

/// World from the ground plane: the plane's x, y span the slope and its z is the plane
/// normal; the plane is tilted by the slope `eta` so that up-slope rises (identity on level
/// ground). Rotation about the level axis `u × z` (u the up-slope direction) by `eta`.
#[must_use]
pub fn world_from_plane(ground: &Ground) -> Quat {
    let [ux, uy] = up_slope_in_plane(ground);
    axis_angle([uy, -ux, 0.0], ground.slope)
}

/// World from the body frame at pose `(x, y, psi)` of the CG on the plane; the body origin
/// is the geometric centre of the contact, `cg_offset` behind the CG.
#[must_use]
pub fn world_from_body(ground: &Ground, pose: [f64; 3], cg_offset: f64) -> Pose {
    let tilt = world_from_plane(ground);
    let yaw = axis_angle([0.0, 0.0, 1.0], pose[2]);
    let rotation = mul(tilt, yaw);
    let (s, c) = pose[2].sin_cos();
    let origin_in_plane = [pose[0] - c * cg_offset, pose[1] - s * cg_offset, 0.0];
    Pose {
        translation: rotate(tilt, origin_in_plane),
        rotation,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() < 1e-12)
    }

    #[test]
    fn quarter_turn_about_z_takes_x_to_y() {
        let q = axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2);
        assert!(close(rotate(q, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
        let two = mul(q, q);
        assert!(close(rotate(two, [1.0, 0.0, 0.0]), [-1.0, 0.0, 0.0]));
    }

    #[test]
    fn slope_raises_the_up_slope_direction() {
        // Aspect 90 deg: the body x axis at psi = 0 points 90 deg counter-clockwise from
        // up-slope, so up-slope is plane -y, which must rise by sin(eta).
        let eta = 0.2_f64;
        let g = Ground {
            slope: eta,
            aspect: std::f64::consts::FRAC_PI_2,
        };
        let up = rotate(world_from_plane(&g), [0.0, -1.0, 0.0]);
        assert!((up[2] - eta.sin()).abs() < 1e-12, "{up:?}");
        // The body x axis at psi = 0 runs across the slope: level.
        let across = rotate(world_from_plane(&g), [1.0, 0.0, 0.0]);
        assert!(across[2].abs() < 1e-12);
    }

    #[test]
    fn body_gravity_matches_the_model_along_slope_gravity() {
        // The world's -z expressed in the body frame, projected on body x, y, must be the
        // model's slope gravity per unit weight (A54, A55): g_x = -sin eta cos chi,
        // g_y = sin eta sin chi, chi = chi_0 + psi.
        let g = Ground {
            slope: 0.3,
            aspect: 0.7,
        };
        let psi = -1.1;
        let pose = world_from_body(&g, [3.0, -2.0, psi], 0.0);
        let down = [0.0, 0.0, -1.0];
        let [x, y, z, w] = pose.rotation;
        let inv = [-x, -y, -z, w];
        let in_body = rotate(inv, down);
        let (gx, gy) = crate::model::normal::slope_gravity(g.slope, g.aspect + psi);
        assert!((in_body[0] - gx).abs() < 1e-12, "{in_body:?} vs {gx}");
        assert!((in_body[1] - gy).abs() < 1e-12, "{in_body:?} vs {gy}");
    }

    #[test]
    fn body_origin_sits_cg_offset_behind_the_cg() {
        let pose = world_from_body(&Ground::default(), [10.0, 5.0, 0.5], 0.3);
        let cg = pose.apply([0.3, 0.0, 0.0]);
        assert!(close(cg, [10.0, 5.0, 0.0]));
    }
}
