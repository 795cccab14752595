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

/// The rotation whose columns are the unit vectors `x`, `y`, `z` (a right-handed
/// orthonormal frame).
#[must_use]
pub fn quat_from_axes(x: [f64; 3], y: [f64; 3], z: [f64; 3]) -> Quat {
    let (m00, m11, m22) = (x[0], y[1], z[2]);
    let trace = m00 + m11 + m22;
    let q = if trace > 0.0 {
        let s = 2.0 * (trace + 1.0).sqrt();
        [
            (y[2] - z[1]) / s,
            (z[0] - x[2]) / s,
            (x[1] - y[0]) / s,
            0.25 * s,
        ]
    } else if m00 > m11 && m00 > m22 {
        let s = 2.0 * (1.0 + m00 - m11 - m22).sqrt();
        [
            0.25 * s,
            (y[0] + x[1]) / s,
            (z[0] + x[2]) / s,
            (y[2] - z[1]) / s,
        ]
    } else if m11 > m22 {
        let s = 2.0 * (1.0 + m11 - m00 - m22).sqrt();
        [
            (y[0] + x[1]) / s,
            0.25 * s,
            (z[1] + y[2]) / s,
            (z[0] - x[2]) / s,
        ]
    } else {
        let s = 2.0 * (1.0 + m22 - m00 - m11).sqrt();
        [
            (z[0] + x[2]) / s,
            (z[1] + y[2]) / s,
            0.25 * s,
            (x[1] - y[0]) / s,
        ]
    };
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    q.map(|c| c / n)
}

/// World from the body frame on a height grid's local plane of map gradient `gradient`,
/// the plane `height` high under the CG at map pose `(x, y, psi)` (`psi` the heading seen
/// from above; docs/model.md section 14): the hull pitched and rolled onto the plane.
#[must_use]
pub fn world_from_body_on_grid(
    gradient: [f64; 2],
    height: f64,
    pose: [f64; 3],
    cg_offset: f64,
) -> Pose {
    let f = crate::model::terrain::Frame::new(gradient, pose[2]);
    let rotation = quat_from_axes(f.e, f.l, f.n);
    let cg = [pose[0], pose[1], height];
    Pose {
        translation: add(cg, scale(-cg_offset, f.e)),
        rotation,
    }
}

/// World from the body frame of a solution: on its terrain contact's plane when it has
/// one ([`world_from_body_on_grid`]), else on the model's plane ([`world_from_body`]).
#[must_use]
pub fn world_from_body_of(model: &crate::model::Model, sol: &crate::model::Solution) -> Pose {
    let cg = model.vehicle.cg_offset;
    match sol.contact.and_then(|c| c.gradient.map(|g| (g, c.height))) {
        Some((g, h)) => world_from_body_on_grid(g, h, sol.pose, cg),
        None => world_from_body(&model.ground, sol.pose, cg),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() < 1e-12)
    }

    #[test]
    fn axes_to_quaternion_and_back() {
        let f = crate::model::terrain::Frame::new([0.2, -0.1], 0.7);
        let q = quat_from_axes(f.e, f.l, f.n);
        for (axis, want) in [
            ([1.0, 0.0, 0.0], f.e),
            ([0.0, 1.0, 0.0], f.l),
            ([0.0, 0.0, 1.0], f.n),
        ] {
            assert!(close(rotate(q, axis), want), "{axis:?}");
        }
        // A frame turned far about each axis takes the other branches.
        for a in [2.5, -2.9] {
            for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
                let r = axis_angle(axis, a);
                let (x, y, z) = (
                    rotate(r, [1.0, 0.0, 0.0]),
                    rotate(r, [0.0, 1.0, 0.0]),
                    rotate(r, [0.0, 0.0, 1.0]),
                );
                let q = quat_from_axes(x, y, z);
                assert!(close(
                    rotate(q, [0.3, -0.2, 0.9]),
                    rotate(r, [0.3, -0.2, 0.9])
                ));
            }
        }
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
