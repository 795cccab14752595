//! What is drawn, in world coordinates, computed once from a model [`Solution`]: the one
//! source of truth for every consumer (the `.rrd` recorder now, the wgpu renderer later),
//! so a recording and a window always agree. No physics here and no drawing library: only
//! geometry from what the model computed, in SI units and `f64`.
//!
//! World frame: z up, gravity along -z. The ground plane is tilted by the slope (identity
//! on level ground); the model's pose `(x, y, psi)` lives in the plane's own coordinates
//! ([`frame::world_from_plane`]). The body frame is the model's (x forward, y left, z along
//! the plane normal, origin at the geometric centre of the contact).
//!
//! The hull and track boxes are schematic (the model knows the contact patch, the tread and
//! the CG height, not the shape of the vehicle); see [`Look`].

pub mod colour;
pub mod frame;
mod readouts;
pub mod trail;

use crate::model::{Model, Side, Solution};
pub use colour::Rgba;
pub use frame::{Pose, Quat};
pub use readouts::Readouts;

/// Sizes of the schematic vehicle and the scales of arrows and bars.
#[derive(Clone, Debug, PartialEq)]
pub struct Look {
    /// Track box height, m.
    pub track_height: f64,
    /// Hull box bottom above the ground, m.
    pub hull_bottom: f64,
    /// Hull box top above the ground, m.
    pub hull_top: f64,
    /// Slip arrows: metres drawn per m/s of slip velocity (i.e. seconds).
    pub slip_m_per_m_per_s: f64,
    /// Shear arrows: metres drawn per Pa of shear stress.
    pub shear_m_per_pa: f64,
    /// Normal-stress bars: metres drawn per Pa.
    pub stress_m_per_pa: f64,
    /// Normal stress at the top of the colour map, Pa.
    pub stress_colour_max_pa: f64,
    /// Half-width of the ground plane drawn, m.
    pub ground_half_extent: f64,
    /// Spacing of the ground grid, m.
    pub grid_spacing: f64,
    /// Radii larger than this are left out of the radius plot (near straight running the
    /// radius grows without bound and would flatten the plot), m.
    pub plot_radius_max: f64,
}

impl Look {
    /// Sizes and scales for a model: boxes from the tread, track width and CG height; bars
    /// 1 m tall at the mean pressure of one track `q = W / (2 D L)`; shear arrows 1 m at the
    /// same `q`; slip arrows 0.25 m per m/s; colour map up to `2 q`.
    #[must_use]
    pub fn for_model(model: &Model) -> Self {
        let v = &model.vehicle;
        let q = v.weight / (2.0 * v.track_width * v.contact_length);
        Self {
            track_height: 0.6 * v.cg_height,
            hull_bottom: 0.4 * v.cg_height,
            hull_top: 1.8 * v.cg_height,
            slip_m_per_m_per_s: 0.25,
            shear_m_per_pa: 1.0 / q,
            stress_m_per_pa: 1.0 / q,
            stress_colour_max_pa: 2.0 * q,
            ground_half_extent: 250.0,
            grid_spacing: 10.0,
            plot_radius_max: 1000.0,
        }
    }
}

/// A box: centre, half-sizes along its own axes, rotation (world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientedBox {
    /// Centre, m.
    pub center: [f64; 3],
    /// Half-sizes along the box's x, y, z, m.
    pub half_size: [f64; 3],
    /// World from box rotation.
    pub rotation: Quat,
}

/// An arrow from `origin` along `vector` (world frame, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrow {
    /// Tail, m.
    pub origin: [f64; 3],
    /// Tail to head, m.
    pub vector: [f64; 3],
}

/// A bar from `base` to `top` coloured by `value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    /// Foot on the ground, m.
    pub base: [f64; 3],
    /// Top, m.
    pub top: [f64; 3],
    /// The value drawn (normal stress, Pa).
    pub value: f64,
    /// Its colour on the map.
    pub colour: Rgba,
}

/// One track's drawing.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TrackOverlay {
    /// The track as a box over the contact patch.
    pub belt: Option<OrientedBox>,
    /// Slip velocity `w` at each quadrature node (the ground's velocity relative to the
    /// belt, along which the soil drags it), from the node on the ground.
    pub slip: Vec<Arrow>,
    /// Shear stress on the belt at each node (the soil's pull on the vehicle).
    pub shear: Vec<Arrow>,
    /// Normal stress at each node, a bar along the plane normal.
    pub normal_stress: Vec<Bar>,
    /// The track's instantaneous centre of rotation, on the ground; `None` in straight
    /// running.
    pub icr: Option<[f64; 3]>,
}

/// The vehicle's drawing at one solution.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleOverlay {
    /// Time of the solution, s.
    pub time: f64,
    /// World from body (the model's body frame).
    pub world_from_body: Pose,
    /// The hull box; its centre and rotation are the hull's pose (`world/vehicle/hull`).
    pub hull: OrientedBox,
    /// The CG, m.
    pub cg: [f64; 3],
    /// The CG's foot on the ground (the point the trajectory follows), m.
    pub cg_ground: [f64; 3],
    /// The hull's instantaneous centre of rotation on the ground; `None` in straight running.
    pub hull_icr: Option<[f64; 3]>,
    /// The pivot offset `P = X_I - C_X` as a segment along body x from the CG's foot to
    /// the pivot `(X_I, 0)`; `None` in straight running.
    pub pivot_offset: Option<[[f64; 3]; 2]>,
    /// `[left, right]`.
    pub tracks: [TrackOverlay; 2],
}

/// Half-sizes of the hull box: the contact length, the gap between the tracks (at least
/// 0.2 m), from `look.hull_bottom` to `look.hull_top`, m.
#[must_use]
pub fn hull_half_size(model: &Model, look: &Look) -> [f64; 3] {
    let v = &model.vehicle;
    [
        0.5 * v.contact_length,
        0.5 * (v.tread - v.track_width).max(0.2),
        0.5 * (look.hull_top - look.hull_bottom),
    ]
}

/// Lift of ground markers above the plane so they are not hidden in it, m.
const GROUND_LIFT: f64 = 0.02;

impl VehicleOverlay {
    /// The drawing of `sol` for `model` with `look`.
    #[must_use]
    pub fn new(model: &Model, look: &Look, sol: &Solution) -> Self {
        let v = &model.vehicle;
        let body = frame::world_from_body(&model.ground, sol.pose, v.cg_offset);
        let normal = body.direction([0.0, 0.0, 1.0]);
        let on_ground = |x: f64, y: f64| body.apply([x, y, GROUND_LIFT]);
        let hull = OrientedBox {
            center: body.apply([0.0, 0.0, 0.5 * (look.hull_bottom + look.hull_top)]),
            half_size: hull_half_size(model, look),
            rotation: body.rotation,
        };
        let tracks = Side::BOTH.map(|j| {
            let y = j.sign() * 0.5 * v.tread;
            let t = &sol.tracks[j];
            let mut o = TrackOverlay {
                belt: Some(OrientedBox {
                    center: body.apply([0.0, y, 0.5 * look.track_height]),
                    half_size: [
                        0.5 * v.contact_length,
                        0.5 * v.track_width,
                        0.5 * look.track_height,
                    ],
                    rotation: body.rotation,
                }),
                icr: sol
                    .centres
                    .map(|c| on_ground(c.tracks[j][0], c.tracks[j][1])),
                ..TrackOverlay::default()
            };
            for n in &t.nodes {
                let foot = on_ground(n.x, y);
                let slip = frame::scale(look.slip_m_per_m_per_s, [n.slip[0], n.slip[1], 0.0]);
                let shear = frame::scale(look.shear_m_per_pa, [n.shear[0], n.shear[1], 0.0]);
                o.slip.push(Arrow {
                    origin: foot,
                    vector: body.direction(slip),
                });
                o.shear.push(Arrow {
                    origin: foot,
                    vector: body.direction(shear),
                });
                o.normal_stress.push(Bar {
                    base: foot,
                    top: frame::add(
                        foot,
                        frame::scale(n.normal_stress * look.stress_m_per_pa, normal),
                    ),
                    value: n.normal_stress,
                    colour: colour::viridis(n.normal_stress, look.stress_colour_max_pa),
                });
            }
            o
        });
        Self {
            time: sol.time,
            world_from_body: body,
            hull,
            cg: body.apply([v.cg_offset, 0.0, v.cg_height]),
            cg_ground: on_ground(v.cg_offset, 0.0),
            hull_icr: sol.centres.map(|c| on_ground(c.hull[0], c.hull[1])),
            pivot_offset: sol
                .centres
                .map(|c| [on_ground(v.cg_offset, 0.0), on_ground(c.hull[0], 0.0)]),
            tracks,
        }
    }
}

/// The ground: a tilted plane with a grid, and the up-slope direction.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundOverlay {
    /// The plane as a thin box whose top face is the ground.
    pub plane: OrientedBox,
    /// Grid lines, each from one end to the other, m.
    pub grid: Vec<[[f64; 3]; 2]>,
    /// Spacing of the grid, m (the scale of the drawing).
    pub grid_spacing: f64,
    /// A 5 m arrow pointing up the slope from the origin; `None` on level ground.
    pub up_slope: Option<Arrow>,
}

impl GroundOverlay {
    /// The ground of `model` drawn with `look`.
    #[must_use]
    pub fn new(model: &Model, look: &Look) -> Self {
        let tilt = frame::world_from_plane(&model.ground);
        let h = look.ground_half_extent;
        let thickness = 0.05;
        let plane = OrientedBox {
            center: frame::rotate(tilt, [0.0, 0.0, -0.5 * thickness]),
            half_size: [h, h, 0.5 * thickness],
            rotation: tilt,
        };
        let mut grid = Vec::new();
        let step = look.grid_spacing;
        #[allow(clippy::cast_possible_truncation)]
        let n = (h / step).floor() as i64;
        for k in -n..=n {
            #[allow(clippy::cast_precision_loss)]
            let c = k as f64 * step;
            grid.push([[c, -h, 0.005], [c, h, 0.005]].map(|p| frame::rotate(tilt, p)));
            grid.push([[-h, c, 0.005], [h, c, 0.005]].map(|p| frame::rotate(tilt, p)));
        }
        let up_slope = (model.ground.slope != 0.0).then(|| {
            let [ux, uy] = frame::up_slope_in_plane(&model.ground);
            Arrow {
                origin: frame::rotate(tilt, [0.0, 0.0, GROUND_LIFT]),
                vector: frame::rotate(tilt, [5.0 * ux, 5.0 * uy, 0.0]),
            }
        });
        Self {
            plane,
            grid,
            grid_spacing: step,
            up_slope,
        }
    }
}

#[cfg(test)]
mod tests;
