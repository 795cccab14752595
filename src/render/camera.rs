//! Cameras: an orbit camera about a target, and a top-down orthographic view for teaching.
//! World frame z up, metres.

use glam::camera::rh::{proj::directx as proj, view::look_at_mat4};
use glam::{Mat4, Vec3, Vec4};

/// How the view is projected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Perspective orbit: yaw (rad, counter-clockwise from world +x to the camera, seen
    /// from above), pitch (rad above the horizon), distance from the target (m), vertical
    /// field of view (rad).
    Orbit {
        /// Azimuth of the camera about the target, rad.
        yaw: f32,
        /// Elevation above the horizon, rad.
        pitch: f32,
        /// Distance from the target, m.
        distance: f32,
        /// Vertical field of view, rad.
        fov_y: f32,
    },
    /// Orthographic, looking straight down, world +x to the right and +y up the image;
    /// `half_height` (m) of ground shown above and below the target.
    Top {
        /// Half the height of the view, m.
        half_height: f32,
    },
}

/// A camera looking at `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Point looked at, m (the vehicle's CG when following).
    pub target: Vec3,
    /// The projection.
    pub projection: Projection,
}

impl Camera {
    /// The default orbit view: from behind and to the left of a vehicle heading along
    /// `heading` (rad), 35 deg above the horizon, 12 m away.
    #[must_use]
    pub fn orbit_behind(target: Vec3, heading: f32) -> Self {
        Self {
            target,
            projection: Projection::Orbit {
                yaw: heading + std::f32::consts::PI + 0.6,
                pitch: 0.62,
                distance: 12.0,
                fov_y: 0.8,
            },
        }
    }

    /// A top view centred on `target` showing `half_height` m above and below it.
    #[must_use]
    pub fn top(target: Vec3, half_height: f32) -> Self {
        Self {
            target,
            projection: Projection::Top { half_height },
        }
    }

    /// Camera position, m.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        match self.projection {
            Projection::Orbit {
                yaw,
                pitch,
                distance,
                ..
            } => {
                let (sy, cy) = yaw.sin_cos();
                let (sp, cp) = pitch.sin_cos();
                self.target + distance * Vec3::new(cp * cy, cp * sy, sp)
            }
            Projection::Top { half_height } => {
                self.target + Vec3::new(0.0, 0.0, 4.0 * half_height + 50.0)
            }
        }
    }

    /// World to clip (wgpu depth range 0..1) for an image of `aspect` = width / height.
    #[must_use]
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let eye = self.eye();
        match self.projection {
            Projection::Orbit {
                fov_y, distance, ..
            } => {
                let view = look_at_mat4(eye, self.target, Vec3::Z);
                let near = (0.02 * distance).max(0.05);
                let far = 50.0 * distance + 500.0;
                proj::perspective(fov_y, aspect, near, far) * view
            }
            Projection::Top { half_height } => {
                let view = look_at_mat4(eye, self.target, Vec3::Y);
                let h = half_height;
                let depth = (eye - self.target).length();
                proj::orthographic(-h * aspect, h * aspect, -h, h, 0.1, 2.0 * depth + 100.0) * view
            }
        }
    }

    /// Pixel coordinates (x right, y down, origin at the top-left corner) of a world point
    /// in a `width` x `height` image; `None` behind the camera.
    #[must_use]
    pub fn project(&self, p: Vec3, width: u32, height: u32) -> Option<[f32; 2]> {
        let (w, h) = (width as f32, height as f32);
        let c = self.view_proj(w / h) * Vec4::new(p.x, p.y, p.z, 1.0);
        if c.w <= 0.0 {
            return None;
        }
        let ndc = c.truncate() / c.w;
        Some([(ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h])
    }

    /// Rotates an orbit camera by a drag of `dx, dy` pixels (no effect on the top view).
    pub fn drag(&mut self, dx: f32, dy: f32) {
        if let Projection::Orbit { yaw, pitch, .. } = &mut self.projection {
            *yaw -= dx * 0.008;
            *pitch = (*pitch + dy * 0.008).clamp(0.05, 1.55);
        }
    }

    /// Zooms by `factor` (> 1 moves away).
    pub fn zoom(&mut self, factor: f32) {
        match &mut self.projection {
            Projection::Orbit { distance, .. } => {
                *distance = (*distance * factor).clamp(2.0, 2000.0);
            }
            Projection::Top { half_height } => {
                *half_height = (*half_height * factor).clamp(1.0, 2000.0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_projects_to_the_image_centre() {
        for cam in [
            Camera::orbit_behind(Vec3::new(3.0, -2.0, 1.0), 0.7),
            Camera::top(Vec3::new(3.0, -2.0, 0.0), 10.0),
        ] {
            let p = cam.project(cam.target, 640, 480).expect("in front");
            assert!(
                (p[0] - 320.0).abs() < 1e-2 && (p[1] - 240.0).abs() < 1e-2,
                "{p:?}"
            );
        }
    }

    #[test]
    fn top_view_has_x_right_and_y_up() {
        let cam = Camera::top(Vec3::ZERO, 10.0);
        let c = cam.project(Vec3::ZERO, 400, 400).expect("visible");
        let east = cam
            .project(Vec3::new(5.0, 0.0, 0.0), 400, 400)
            .expect("visible");
        let north = cam
            .project(Vec3::new(0.0, 5.0, 0.0), 400, 400)
            .expect("visible");
        assert!((east[0] - c[0] - 100.0).abs() < 1e-3 && (east[1] - c[1]).abs() < 1e-3);
        assert!((c[1] - north[1] - 100.0).abs() < 1e-3 && (north[0] - c[0]).abs() < 1e-3);
    }

    #[test]
    fn orbit_camera_sits_behind_the_heading() {
        let cam = Camera::orbit_behind(Vec3::ZERO, 0.0);
        let e = cam.eye();
        assert!(e.x < 0.0 && e.z > 0.0, "{e:?}");
    }
}
