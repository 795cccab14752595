//! The CG's path for drawing: of a steady turn in closed form, of a run from its samples.

use super::frame as of;
use crate::model::{Model, Solution};

/// The CG's ground points (world, m) over the `seconds` before a steady state `sol` (whose
/// pose is where the path ends), `n` points: in steady state the body velocity and yaw rate
/// are constant, so the path is a circle (a line in straight running).
#[must_use]
pub fn steady_trail(model: &Model, sol: &Solution, seconds: f64, n: usize) -> Vec<[f64; 3]> {
    let [vx, vy] = sol.velocity;
    let r = sol.yaw_rate;
    let [x0, y0, psi0] = sol.pose;
    let tilt = of::world_from_plane(&model.ground);
    let n = n.max(2);
    (0..n)
        .map(|k| {
            let t = -seconds * (1.0 - k as f64 / (n - 1) as f64);
            // Displacement in the body frame at the end, then rotated into the plane.
            let (bx, by) = if r.abs() > 1e-9 {
                let (s, c) = (r * t).sin_cos();
                ((vx * s + vy * (c - 1.0)) / r, (vx * (1.0 - c) + vy * s) / r)
            } else {
                (vx * t, vy * t)
            };
            // The path so far ends at the current pose with heading psi0 at t = 0.
            let (s0, c0) = psi0.sin_cos();
            let p = [x0 + c0 * bx - s0 * by, y0 + s0 * bx + c0 * by, 0.0];
            of::rotate(tilt, p)
        })
        .collect()
}

/// One lap of a steady turn `sol` as a closed path of `n` points (the first and the last
/// the same point, the pose of `sol`); `None` in straight running (`|r| < 1e-9 rad/s`),
/// which has no lap.
#[must_use]
pub fn steady_lap(model: &Model, sol: &Solution, n: usize) -> Option<Vec<[f64; 3]>> {
    let r = sol.yaw_rate;
    (r.abs() >= 1e-9).then(|| {
        let mut pts = steady_trail(model, sol, std::f64::consts::TAU / r.abs(), n);
        // Closed exactly: the lap ends where it began.
        if let (Some(first), Some(last)) = (pts.first().copied(), pts.last_mut()) {
            *last = first;
        }
        pts
    })
}

/// The CG's ground point of a solution (world, m).
#[must_use]
pub fn ground_point(model: &Model, sol: &Solution) -> [f64; 3] {
    if let Some(c) = sol.contact.filter(|c| c.gradient.is_some()) {
        return [sol.pose[0], sol.pose[1], c.height];
    }
    of::rotate(
        of::world_from_plane(&model.ground),
        [sol.pose[0], sol.pose[1], 0.0],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_trail_is_a_circle_of_the_turning_radius() {
        let m = crate::presets::m113_on_139_144();
        let sol = Solution {
            velocity: [4.0, 0.3],
            yaw_rate: -0.5,
            ..Solution::default()
        };
        let pts = steady_trail(&m, &sol, 3.0, 30);
        let last = pts.last().expect("points");
        assert!(last[0].abs() < 1e-12 && last[1].abs() < 1e-12);
        // Centre of the circle: at the hull ICR, (X_I - C_X, Y_I) = (-v_y/r, v_x/r).
        let c: [f64; 2] = [-0.3 / -0.5, 4.0 / -0.5];
        let radius = (c[0] * c[0] + c[1] * c[1]).sqrt();
        for p in &pts {
            let d = ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt();
            assert!((d - radius).abs() < 1e-9, "{d} vs {radius}");
        }
        // It comes from behind: the first point is behind the vehicle.
        assert!(pts[0][0] < 0.0);
        // One lap is closed and stays on the circle.
        let lap = steady_lap(&m, &sol, 60).expect("a turn has a lap");
        assert_eq!(lap.len(), 60);
        assert_eq!(lap.first(), lap.last());
        let far = lap
            .iter()
            .map(|p| (p[0] * p[0] + p[1] * p[1]).sqrt())
            .fold(0.0, f64::max);
        assert!(
            (far - 2.0 * radius).abs() < 0.05 * radius,
            "{far} vs {radius}"
        );
        let straight = Solution {
            velocity: [4.0, 0.0],
            ..Solution::default()
        };
        assert!(steady_lap(&m, &straight, 60).is_none());
    }
}
