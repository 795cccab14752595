//! Picking in the 3D view: a ray from the camera through a point of the view, cast with
//! parry3d against the two tracks' contact belts (the boxes the view draws over each
//! contact patch, [`VehicleOverlay`]) and the ground: its plane, or a height grid as a
//! parry3d `HeightField` (docs/model.md section 14). A hit on a belt is reported at
//! the nearest quadrature node of that track (`Solution::tracks[j].nodes`). Pure geometry:
//! no egui here (the readout and the marker are in `pick_ui`).
//!
//! The shapes are placed relative to the body origin (the geometric centre of the contact)
//! so that the `f32` arithmetic of parry3d and the camera stays accurate far from the
//! world origin.

use glam::{Quat, Vec3, Vec4};
use parry3d::math::Pose;
use parry3d::query::{Ray, RayCast};
use parry3d::shape::{Cuboid, HalfSpace, HeightField};
use parry3d::utils::Array2;

use crate::model::{Model, Side, Solution};
use crate::overlay::{Look, OrientedBox, VehicleOverlay, frame};
use crate::render::Camera;

/// Farthest hit reported along a ray, m.
pub const MAX_PICK_DISTANCE_M: f64 = 1.0e4;

/// A ray in the world frame (z up), m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldRay {
    /// Start (on the camera's near plane), m.
    pub origin: [f64; 3],
    /// Unit direction.
    pub dir: [f64; 3],
}

/// The ray from `camera` through the point `pos` of a view of `size` (both in the same
/// units, e.g. egui points; x right, y down, origin at the view's top-left corner). `None`
/// for an empty view or a degenerate projection.
#[must_use]
pub fn camera_ray(camera: &Camera, pos: [f32; 2], size: [f32; 2]) -> Option<WorldRay> {
    let [w, h] = size;
    if !(w > 0.0 && h > 0.0 && pos.iter().all(|v| v.is_finite())) {
        return None;
    }
    let inv = camera.view_proj(w / h).inverse();
    let ndc_x = 2.0 * pos[0] / w - 1.0;
    let ndc_y = 1.0 - 2.0 * pos[1] / h;
    // wgpu depth runs 0 (near) to 1 (far); two points on the pixel's line of sight.
    let unproject = |z: f32| {
        let p = inv * Vec4::new(ndc_x, ndc_y, z, 1.0);
        (p.w.abs() > f32::EPSILON).then(|| p.truncate() / p.w)
    };
    let near = unproject(0.0)?;
    let far = unproject(0.5)?;
    let d = (far - near).normalize_or_zero();
    if d == Vec3::ZERO || !near.is_finite() {
        return None;
    }
    Some(WorldRay {
        origin: near.as_dvec3().to_array(),
        dir: d.as_dvec3().to_array(),
    })
}

/// The point of a view of `size` (x right, y down, from the top-left corner, in the units
/// of `size`) where the world point `p` (m) appears; `None` behind the camera. The inverse
/// of [`camera_ray`].
#[must_use]
pub fn project(camera: &Camera, p: [f64; 3], size: [f32; 2]) -> Option<[f32; 2]> {
    let [w, h] = size;
    if !(w > 0.0 && h > 0.0) {
        return None;
    }
    let q = v3(p);
    let c = camera.view_proj(w / h) * Vec4::new(q.x, q.y, q.z, 1.0);
    if c.w <= 0.0 {
        return None;
    }
    let ndc = c.truncate() / c.w;
    Some([(ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h])
}

/// What a ray hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hit {
    /// A track's contact belt, at its nearest quadrature node.
    Track(TrackHit),
    /// The ground plane.
    Ground {
        /// The point hit, world, m.
        point: [f64; 3],
    },
}

/// A hit on a track belt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackHit {
    /// [`Side::Left`] or [`Side::Right`].
    pub track: Side,
    /// Index of the nearest node in `Solution::tracks[track].nodes`.
    pub node: usize,
    /// Body-frame X of that node from the centre of the contact (forward positive), m.
    pub x: f64,
    /// Body-frame X of the point hit, m.
    pub x_hit: f64,
    /// The point hit, world, m.
    pub point: [f64; 3],
}

/// The ground's collision shape, placed about the body origin.
#[derive(Clone, Debug)]
enum GroundShape {
    /// The model's plane through the world origin.
    Plane(Pose, HalfSpace),
    /// A height grid: parry's heightfield has y up and its grid in x-z, centred on its
    /// pose; the pose turns it so that its y is world z and its z is world -y.
    Terrain(Pose, HeightField),
}

/// The parry3d heightfield of a height grid (world z up), and its pose about `origin`.
fn height_field(g: &crate::model::terrain::HeightGrid, origin: [f64; 3]) -> (Pose, HeightField) {
    let (nx, ny) = (g.nx, g.ny);
    let [x0, y0, x1, y1] = g.bounds();
    let centre = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0];
    // Column-major: parry row i runs along its z (world -y), from world y1 down to y0.
    let mut data = Vec::with_capacity(nx * ny);
    for j in 0..nx {
        for i in 0..ny {
            data.push(g.heights[(ny - 1 - i) * nx + j] as f32);
        }
    }
    let heights = Array2::new(ny, nx, data);
    let shape = HeightField::new(heights, Vec3::new((x1 - x0) as f32, 1.0, (y1 - y0) as f32));
    let turn = Quat::from_rotation_x(std::f32::consts::FRAC_PI_2);
    (Pose::from_parts(v3(sub(centre, origin)), turn), shape)
}

/// The collision shapes of one solution: the two contact belts and the ground plane.
#[derive(Clone, Debug)]
pub struct PickShapes {
    /// World position of the local origin the shapes are placed about (the body origin), m.
    origin: [f64; 3],
    world_from_body: frame::Pose,
    belts: [Option<(Pose, Cuboid)>; 2],
    ground: GroundShape,
    /// Body X of each track's nodes, m.
    node_x: [Vec<f64>; 2],
}

fn v3(p: [f64; 3]) -> Vec3 {
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

fn quat(q: frame::Quat) -> Quat {
    Quat::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32).normalize()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The inverse rotation of a unit quaternion.
fn conj(q: frame::Quat) -> frame::Quat {
    [-q[0], -q[1], -q[2], q[3]]
}

impl PickShapes {
    /// The shapes of `sol` drawn for `model` with `look` (the same boxes the view draws).
    #[must_use]
    pub fn new(model: &Model, look: &Look, sol: &Solution) -> Self {
        let overlay = VehicleOverlay::new(model, look, sol);
        let origin = overlay.world_from_body.translation;
        let belt = |b: &Option<OrientedBox>| {
            b.map(|b| {
                let pose = Pose::from_parts(v3(sub(b.center, origin)), quat(b.rotation));
                (pose, Cuboid::new(v3(b.half_size)))
            })
        };
        let ground = if let Some(g) = model.heights() {
            let (pose, shape) = height_field(g, origin);
            GroundShape::Terrain(pose, shape)
        } else {
            let tilt = frame::world_from_plane(&model.ground);
            let normal = frame::rotate(tilt, [0.0, 0.0, 1.0]);
            // The plane passes through the world origin.
            GroundShape::Plane(
                Pose::from_translation(v3(sub([0.0; 3], origin))),
                HalfSpace::new(v3(normal).normalize()),
            )
        };
        Self {
            origin,
            world_from_body: overlay.world_from_body,
            belts: [
                belt(&overlay.tracks[Side::Left].belt),
                belt(&overlay.tracks[Side::Right].belt),
            ],
            ground,
            node_x: Side::BOTH.map(|j| sol.tracks[j].nodes.iter().map(|n| n.x).collect()),
        }
    }

    /// The body-frame position of a world point, m.
    #[must_use]
    pub fn to_body(&self, p: [f64; 3]) -> [f64; 3] {
        frame::rotate(
            conj(self.world_from_body.rotation),
            sub(p, self.world_from_body.translation),
        )
    }

    /// The nearest hit along `ray` within [`MAX_PICK_DISTANCE_M`]: a track belt (reported
    /// at its nearest node; a track without nodes is not pickable) or the ground; `None`
    /// when the ray misses both (e.g. it points to the sky).
    #[must_use]
    pub fn cast(&self, ray: &WorldRay) -> Option<Hit> {
        let o = sub(ray.origin, self.origin);
        let r = Ray::new(v3(o), v3(ray.dir));
        let max = MAX_PICK_DISTANCE_M as f32;
        let at = |t: f32| {
            let t = f64::from(t);
            [0, 1, 2].map(|i| ray.origin[i] + t * ray.dir[i])
        };
        let mut best: Option<(f32, Hit)> = None;
        for j in Side::BOTH {
            let Some((pose, cuboid)) = &self.belts[j] else {
                continue;
            };
            let Some(t) = cuboid.cast_ray(pose, &r, max, true) else {
                continue;
            };
            if best.is_some_and(|(b, _)| b <= t) {
                continue;
            }
            let point = at(t);
            let x_hit = self.to_body(point)[0];
            let Some((node, x)) = nearest(&self.node_x[j], x_hit) else {
                continue;
            };
            best = Some((
                t,
                Hit::Track(TrackHit {
                    track: j,
                    node,
                    x,
                    x_hit,
                    point,
                }),
            ));
        }
        let ground = match &self.ground {
            GroundShape::Plane(pose, plane) => plane.cast_ray(pose, &r, max, true),
            GroundShape::Terrain(pose, field) => {
                // parry3d 0.31 misses some exactly vertical rays on a large heightfield (a
                // top view's rays): those are tilted by 1e-4 rad (1 cm at 100 m).
                let d = ray.dir;
                let r = if d[0].hypot(d[1]) < 1e-4 {
                    let t = [d[0] + 1e-4, d[1] + 0.7e-4, d[2]];
                    let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
                    Ray::new(v3(o), v3(t.map(|c| c / n)))
                } else {
                    r
                };
                field.cast_ray(pose, &r, max, true)
            }
        };
        if let Some(t) = ground
            && best.is_none_or(|(b, _)| t < b)
        {
            best = Some((t, Hit::Ground { point: at(t) }));
        }
        best.map(|(_, h)| h)
    }
}

/// Index and value of the element of `xs` nearest to `x`.
fn nearest(xs: &[f64], x: f64) -> Option<(usize, f64)> {
    xs.iter()
        .copied()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
}

/// The node of track `track` of `sol` nearest to body X `x` (m): index and the node. For a
/// pinned pick, which follows its place on the track as the solution changes.
#[must_use]
pub fn node_near(
    sol: &Solution,
    track: Side,
    x: f64,
) -> Option<(usize, &crate::model::NodeSample)> {
    let nodes = &sol.tracks[track].nodes;
    let xs: Vec<f64> = nodes.iter().map(|n| n.x).collect();
    nearest(&xs, x).map(|(i, _)| (i, &nodes[i]))
}

/// The world position of the point at body X `x` (m) on the ground under track `track`.
#[must_use]
pub fn track_point(model: &Model, sol: &Solution, track: Side, x: f64) -> [f64; 3] {
    let v = &model.vehicle;
    let body = frame::world_from_body_of(model, sol);
    body.apply([x, track.sign() * 0.5 * v.tread, 0.0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::steady::{self, SteadyDrive};
    use crate::model::{Ground, Side};
    use crate::render::default_camera;

    const SIZE: [f32; 2] = [1280.0, 720.0];

    /// The default scene (M113 on Redwood, 5 / 4 m/s) on `ground`.
    fn scene(ground: Ground) -> (Model, Look, Solution) {
        let sim = crate::app::Sim::default_scene().expect("the built-in scene");
        let model = sim.model().with_ground(ground).expect("a valid ground");
        let sol = steady::solve(
            &model,
            &SteadyDrive::Tracks {
                left: 5.0,
                right: 4.0,
            },
            None,
        )
        .expect("converges")
        .solution;
        let look = Look::for_model(&model);
        (model, look, sol)
    }

    fn spacing(sol: &Solution, j: Side, i: usize) -> f64 {
        let n = &sol.tracks[j].nodes;
        let lo = if i > 0 { n[i].x - n[i - 1].x } else { 0.0 };
        let hi = if i + 1 < n.len() {
            n[i + 1].x - n[i].x
        } else {
            0.0
        };
        lo.max(hi)
    }

    #[test]
    fn a_ray_through_a_projected_node_picks_that_node() {
        for ground in [
            Ground::default(),
            Ground {
                slope: 0.2,
                aspect: 0.7,
            },
        ] {
            let (model, look, sol) = scene(ground);
            for top in [false, true] {
                let cam = default_camera(&model, &look, &sol, top);
                check_nodes(&model, &look, &sol, &cam);
            }
        }
    }

    /// Rays through the projected tops of a few nodes of each belt pick those nodes.
    fn check_nodes(model: &Model, look: &Look, sol: &Solution, cam: &Camera) {
        let shapes = PickShapes::new(model, look, sol);
        let v = &model.vehicle;
        let body = frame::world_from_body(&model.ground, sol.pose, v.cg_offset);
        for j in Side::BOTH {
            let nodes = &sol.tracks[j].nodes;
            for i in [nodes.len() / 5, nodes.len() / 2, 4 * nodes.len() / 5] {
                let n = nodes[i];
                // The top face of the belt above the node.
                let p = body.apply([n.x, j.sign() * 0.5 * v.tread, look.track_height * 0.999]);
                let px = cam
                    .project(v3(p), SIZE[0] as u32, SIZE[1] as u32)
                    .expect("in front of the camera");
                let ray = camera_ray(cam, px, SIZE).expect("a ray");
                let Some(Hit::Track(h)) = shapes.cast(&ray) else {
                    panic!("track {j} node {i}: {:?}", shapes.cast(&ray));
                };
                assert_eq!(h.track, j, "node {i}");
                let tol = spacing(sol, j, i);
                assert!(
                    (h.x - n.x).abs() <= tol,
                    "track {j} node {i}: x {} picked {} (spacing {tol})",
                    n.x,
                    h.x
                );
                assert!((h.x_hit - n.x).abs() < 0.02, "{} vs {}", h.x_hit, n.x);
            }
        }
    }

    #[test]
    fn a_ray_to_the_sky_hits_nothing() {
        let (model, look, sol) = scene(Ground::default());
        let cam = default_camera(&model, &look, &sol, false);
        let shapes = PickShapes::new(&model, &look, &sol);
        // The top edge of the view of the default camera (35 deg down, 0.8 rad field of
        // view) looks above the horizon only if the ray rises; aim straight up instead.
        let ray = WorldRay {
            origin: cam.eye().as_dvec3().to_array(),
            dir: [0.1, 0.0, 0.995],
        };
        assert_eq!(shapes.cast(&ray), None);
        // And a pixel ray that rises (a camera just above the ground looking level).
        let mut low = cam;
        if let crate::render::Projection::Orbit { pitch, .. } = &mut low.projection {
            *pitch = 0.05;
        }
        let ray = camera_ray(&low, [640.0, 0.0], SIZE).expect("a ray");
        assert!(ray.dir[2] > 0.0, "{ray:?}");
        assert_eq!(shapes.cast(&ray), None);
    }

    #[test]
    fn ground_hits_lie_on_a_height_grid() {
        use crate::model::terrain::{HeightGrid, Terrain};
        // A hill on a tilted plane, 61 x 41 samples 1.5 m apart, not centred on the origin.
        let (nx, ny) = (61, 41);
        let origin = [-30.0, -20.0];
        let h = |x: f64, y: f64| {
            0.1 * x - 0.05 * y + 4.0 * (-((x - 5.0).powi(2) + y * y) / 200.0).exp()
        };
        let heights = (0..ny)
            .flat_map(|j| {
                (0..nx).map(move |i| h(origin[0] + 1.5 * i as f64, origin[1] + 1.5 * j as f64))
            })
            .collect();
        let grid = HeightGrid {
            nx,
            ny,
            origin,
            spacing: [1.5, 1.5],
            heights,
        };
        let (model, look, sol) = scene(Ground::default());
        let terrain = Terrain {
            base_names: ["s".into(), "s".into()],
            heights: Some(grid.clone()),
            ..Terrain::default()
        };
        let model = model
            .with_terrain(Some(std::sync::Arc::new(terrain)))
            .expect("a terrain");
        let shapes = PickShapes::new(&model, &look, &sol);
        for (x, y) in [(12.0, 7.0), (-25.0, -3.0), (40.0, 18.0), (4.0, -15.0)] {
            // Straight down, and slanting in from the side.
            for dir in [[0.0, 0.0, -1.0], [0.6, -0.3, -0.742_6]] {
                let n: f64 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
                let dir: [f64; 3] = dir.map(|c: f64| c / n.sqrt());
                let t = 40.0;
                let ray = WorldRay {
                    origin: [
                        x - t * dir[0],
                        y - t * dir[1],
                        grid.height([x, y]) - t * dir[2],
                    ],
                    dir,
                };
                let Some(Hit::Ground { point }) = shapes.cast(&ray) else {
                    panic!("({x}, {y}): {:?}", shapes.cast(&ray));
                };
                assert!(
                    (point[0] - x).hypot(point[1] - y) < 0.05,
                    "({x}, {y}) hit at {point:?}"
                );
                assert!(
                    (point[2] - grid.height([x, y])).abs() < 0.02,
                    "({x}, {y}): {point:?}"
                );
            }
        }
    }

    #[test]
    fn ground_hits_lie_on_the_plane() {
        let (model, look, sol) = scene(Ground::default());
        let cam = default_camera(&model, &look, &sol, false);
        let shapes = PickShapes::new(&model, &look, &sol);
        let ray = camera_ray(&cam, [100.0, 650.0], SIZE).expect("a ray");
        let Some(Hit::Ground { point }) = shapes.cast(&ray) else {
            panic!("{:?}", shapes.cast(&ray));
        };
        assert!(point[2].abs() < 1e-3, "level ground at z = 0: {point:?}");
        // The same pixel through `project` lands back on it.
        let back = cam.project(v3(point), 1280, 720).expect("visible");
        assert!((back[0] - 100.0).abs() < 0.5 && (back[1] - 650.0).abs() < 0.5);
        // On a slope the point is on the tilted plane.
        let g = Ground {
            slope: 0.3,
            aspect: -1.0,
        };
        let (model, look, sol) = scene(g.clone());
        let cam = default_camera(&model, &look, &sol, false);
        let shapes = PickShapes::new(&model, &look, &sol);
        let ray = camera_ray(&cam, [200.0, 600.0], SIZE).expect("a ray");
        let Some(Hit::Ground { point }) = shapes.cast(&ray) else {
            panic!("{:?}", shapes.cast(&ray));
        };
        let n = frame::rotate(frame::world_from_plane(&g), [0.0, 0.0, 1.0]);
        let height = n[0] * point[0] + n[1] * point[1] + n[2] * point[2];
        assert!(height.abs() < 1e-3, "{point:?}: {height}");
    }

    #[test]
    fn a_pinned_place_follows_the_nearest_node() {
        let (model, _, sol) = scene(Ground::default());
        let nodes = &sol.tracks[Side::Right].nodes;
        let (i, n) = node_near(&sol, Side::Right, nodes[7].x + 1e-4).expect("a node");
        assert_eq!(i, 7);
        assert_eq!(n.x, nodes[7].x);
        let p = track_point(&model, &sol, Side::Right, n.x);
        let shapes = PickShapes::new(&model, &Look::for_model(&model), &sol);
        let b = shapes.to_body(p);
        assert!((b[0] - n.x).abs() < 1e-9 && (b[1] + 0.5 * model.vehicle.tread).abs() < 1e-9);
    }
}
