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
pub mod hull;
pub mod labels;
pub mod palette;
pub mod placement;
mod readouts;
pub mod terrain;
pub mod trail;

use crate::model::slip::Centres;
use crate::model::{Model, Side, Solution, validity};
pub use colour::Rgba;
pub use frame::{Pose, Quat};
pub use labels::{Annotations, Kind as LabelKind, Label};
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
    /// Resultant soil force on a track: metres drawn per N.
    pub resultant_m_per_n: f64,
    /// Height above the ground of the node overlays (slip and shear arrows, the feet of
    /// the normal-stress bars): the top of the belt, so the belt does not hide them, m.
    pub node_lift: f64,
    /// Where a node's slip arrow starts across its belt: this fraction of the track width
    /// outward from the belt's centre line (the shear arrow starts as far inward), so the
    /// two never start at the same point.
    pub arrow_offset: f64,
    /// Arrow stations drawn per track: the slip and shear arrows are drawn at this many
    /// nodes chosen evenly along the contact ([`TrackOverlay::stations`]); picking and the
    /// profiles use every node.
    pub stations: usize,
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
    /// [`BAR_M_AT_MEAN_PRESSURE`] tall at the mean pressure of one track
    /// `q = W / (2 D L)`; shear arrows [`SHEAR_M_AT_MEAN_PRESSURE`] long at the same `q`;
    /// slip arrows [`SLIP_M_PER_M_PER_S`]; resultants [`RESULTANT_M_AT_HALF_WEIGHT`] at
    /// half the weight; colour map up to `2 q`.
    #[must_use]
    pub fn for_model(model: &Model) -> Self {
        let v = &model.vehicle;
        let q = v.weight / (2.0 * v.track_width * v.contact_length);
        let track_height = 0.6 * v.cg_height;
        Self {
            track_height,
            hull_bottom: 0.4 * v.cg_height,
            hull_top: 1.8 * v.cg_height,
            slip_m_per_m_per_s: SLIP_M_PER_M_PER_S,
            shear_m_per_pa: SHEAR_M_AT_MEAN_PRESSURE / q,
            stress_m_per_pa: BAR_M_AT_MEAN_PRESSURE / q,
            resultant_m_per_n: RESULTANT_M_AT_HALF_WEIGHT / (0.5 * v.weight),
            node_lift: track_height + 0.02,
            arrow_offset: 0.25,
            stations: ARROW_STATIONS,
            stress_colour_max_pa: 2.0 * q,
            ground_half_extent: 250.0,
            grid_spacing: 10.0,
            plot_radius_max: 1000.0,
        }
    }
}

/// Whether the drawing shows `sol` as straight running: a CG path of radius above
/// [`validity::STRAIGHT_TREADS`] treads ([`validity::is_straight`], the rule of the
/// sandbox's numbers and of the pivot flag). The one rule of every consumer: in straight
/// running the overlay has no turn centre, track slip poles, pivot offset, radius, `xi`
/// or no-slip turn, so the recorder clears them, and `render` and the sandbox draw none
/// (nearly straight running, across a slope say, puts the centre of rotation millions of
/// metres away, where it means nothing).
#[must_use]
pub fn is_straight(model: &Model, sol: &Solution) -> bool {
    validity::is_straight(model, sol.radius())
}

/// The centres of rotation the drawing shows: the model's [`Solution::centres`], `None`
/// in straight running by [`is_straight`].
#[must_use]
pub fn turn_centres(model: &Model, sol: &Solution) -> Option<Centres> {
    sol.centres.filter(|_| !is_straight(model, sol))
}

/// Arrow stations drawn per track (see [`Look::stations`]).
pub const ARROW_STATIONS: usize = 12;
/// Slip arrows: metres drawn per m/s of the belt's slip velocity.
pub const SLIP_M_PER_M_PER_S: f64 = 1.0;
/// Shear arrows: metres drawn at one track's mean pressure `W / (2 D L)`.
pub const SHEAR_M_AT_MEAN_PRESSURE: f64 = 0.5;
/// Normal-stress bars: metres drawn at one track's mean pressure.
pub const BAR_M_AT_MEAN_PRESSURE: f64 = 0.6;
/// Resultant soil force of a track: metres drawn at half the vehicle's weight.
pub const RESULTANT_M_AT_HALF_WEIGHT: f64 = 3.0;

impl Look {
    /// The drawing scales in words (a legend, a recording's text panel).
    #[must_use]
    pub fn scales_text(&self) -> String {
        format!(
            "- slip velocity of the belt over the ground (blue arrows, outer half of each belt): {} m per m/s\n\
             - shear stress of the soil on the belt (orange arrows, inner half; opposite to the slip): {} m at {:.1} kPa (one track's mean pressure)\n\
             - normal stress (bars on each belt): {} m at {:.1} kPa, coloured from teal (0) to yellow ({:.1} kPa)\n\
             - resultant soil force on each track (green): {} m per {:.1} kN (half the weight)\n\
             - ground grid: {} m\n",
            self.slip_m_per_m_per_s,
            self.shear_m_per_pa * self.mean_pressure(),
            1e-3 * self.mean_pressure(),
            self.stress_m_per_pa * self.mean_pressure(),
            1e-3 * self.mean_pressure(),
            1e-3 * self.stress_colour_max_pa,
            self.resultant_m_per_n * self.half_weight(),
            1e-3 * self.half_weight(),
            self.grid_spacing,
        )
    }

    /// One track's mean pressure `q`, Pa (the colour map's top is `2 q`).
    #[must_use]
    pub fn mean_pressure(&self) -> f64 {
        0.5 * self.stress_colour_max_pa
    }

    /// Half the vehicle's weight, N (from the resultant scale).
    #[must_use]
    pub fn half_weight(&self) -> f64 {
        RESULTANT_M_AT_HALF_WEIGHT / self.resultant_m_per_n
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
    /// Slip velocity at each quadrature node: the belt's velocity over the ground, `-w`
    /// (the model's `w` is the ground's velocity relative to the belt), from the node on
    /// the belt's top, [`Look::arrow_offset`] of the track width outward.
    pub slip: Vec<Arrow>,
    /// Shear stress on the belt at each node (the soil's pull on the vehicle, along `w`,
    /// so opposite to the slip arrow), from the node on the belt's top, as far inward.
    pub shear: Vec<Arrow>,
    /// Normal stress at each node, a bar along the plane normal standing on the belt's
    /// centre line.
    pub normal_stress: Vec<Bar>,
    /// The resultant soil force on the track `(T_j, F_y,j)` from the middle of the belt,
    /// in the ground plane.
    pub resultant: Option<Arrow>,
    /// The track's instantaneous centre of rotation, on the ground; `None` in straight
    /// running ([`is_straight`]).
    pub icr: Option<[f64; 3]>,
    /// Indices of the nodes whose slip and shear arrows are drawn: the node nearest to
    /// each of [`Look::stations`] evenly spaced places along the contact (rear to front,
    /// no repeats), so the arrows read at an even density although the quadrature nodes
    /// crowd about the slip pole.
    pub stations: Vec<usize>,
}

/// The nodes nearest to `n` evenly spaced places `x_k = L (k + 1/2) / n - L/2` along a
/// contact of length `length` (m), given the nodes' body X (rear to front); each node at
/// most once, in order.
#[must_use]
pub fn stations(xs: &[f64], length: f64, n: usize) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::with_capacity(n);
    if xs.is_empty() || n == 0 {
        return out;
    }
    for k in 0..n {
        let x = length * (k as f64 + 0.5) / n as f64 - 0.5 * length;
        let i = xs
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
            .map_or(0, |(i, _)| i);
        if out.last() != Some(&i) {
            out.push(i);
        }
    }
    out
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
    /// Straight running ([`is_straight`]): the centres, the pivot offset and the
    /// annotations of the turn are left out.
    pub straight: bool,
    /// The hull's instantaneous centre of rotation on the ground; `None` in straight
    /// running ([`is_straight`]).
    pub hull_icr: Option<[f64; 3]>,
    /// The pivot offset `P = X_I - C_X` as a segment along body x from the CG's foot to
    /// the pivot `(X_I, 0)`; `None` in straight running ([`is_straight`]).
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
        let body = frame::world_from_body_of(model, sol);
        let normal = body.direction([0.0, 0.0, 1.0]);
        let on_ground = |x: f64, y: f64| body.apply([x, y, GROUND_LIFT]);
        let centres = turn_centres(model, sol);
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
                icr: centres.map(|c| on_ground(c.tracks[j][0], c.tracks[j][1])),
                ..TrackOverlay::default()
            };
            let across = look.arrow_offset * v.track_width * j.sign();
            let on_belt = |x: f64, dy: f64| body.apply([x, y + dy, look.node_lift]);
            for n in &t.nodes {
                let foot = on_belt(n.x, 0.0);
                let slip = frame::scale(-look.slip_m_per_m_per_s, [n.slip[0], n.slip[1], 0.0]);
                let shear = frame::scale(look.shear_m_per_pa, [n.shear[0], n.shear[1], 0.0]);
                o.slip.push(Arrow {
                    origin: on_belt(n.x, across),
                    vector: body.direction(slip),
                });
                o.shear.push(Arrow {
                    origin: on_belt(n.x, -across),
                    vector: body.direction(shear),
                });
                o.normal_stress.push(Bar {
                    base: foot,
                    top: frame::add(
                        foot,
                        frame::scale(n.normal_stress * look.stress_m_per_pa, normal),
                    ),
                    value: n.normal_stress,
                    colour: palette::normal_stress(n.normal_stress, look.stress_colour_max_pa),
                });
            }
            let xs: Vec<f64> = t.nodes.iter().map(|n| n.x).collect();
            o.stations = stations(&xs, v.contact_length, look.stations);
            let k = look.resultant_m_per_n;
            o.resultant = Some(Arrow {
                origin: on_belt(0.0, 0.0),
                vector: body.direction([k * t.tension, k * t.lateral_force, 0.0]),
            });
            o
        });
        Self {
            time: sol.time,
            world_from_body: body,
            hull,
            cg: body.apply([v.cg_offset, 0.0, v.cg_height]),
            cg_ground: on_ground(v.cg_offset, 0.0),
            straight: centres.is_none(),
            hull_icr: centres.map(|c| on_ground(c.hull[0], c.hull[1])),
            pivot_offset: centres.map(|c| [on_ground(v.cg_offset, 0.0), on_ground(c.hull[0], 0.0)]),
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
        let n = (h / step).floor() as i64;
        for k in -n..=n {
            let c = k as f64 * step;
            grid.push([[c, -h, 0.005], [c, h, 0.005]].map(|p| frame::rotate(tilt, p)));
            grid.push([[-h, c, 0.005], [h, c, 0.005]].map(|p| frame::rotate(tilt, p)));
        }
        let up_slope = up_slope_arrow(&model.ground);
        Self {
            plane,
            grid,
            grid_spacing: step,
            up_slope,
        }
    }
}

/// Spacing of the fine ground grid about the vehicle, m.
pub const FINE_GRID_SPACING: f64 = 1.0;
/// Half-extent of the fine ground grid about the vehicle, m.
pub const FINE_GRID_REACH: f64 = 15.0;
/// Lift of the fine ground grid above the plane, m (below the coarse grid's 5 mm).
pub const FINE_GRID_LIFT: f64 = 0.004;

/// The fine grid ([`FINE_GRID_SPACING`]) over the square of half-side
/// [`FINE_GRID_REACH`] about the point `centre` of the ground plane (plane x, y, m; whole
/// metres keep its lines on the coarse grid's), in the tilted plane, each line from one
/// end to the other (world, m).
#[must_use]
pub fn fine_grid(ground: &crate::model::Ground, centre: [f64; 2]) -> Vec<[[f64; 3]; 2]> {
    let tilt = frame::world_from_plane(ground);
    let (cx, cy) = (centre[0], centre[1]);
    let reach = FINE_GRID_REACH;
    let n = (reach / FINE_GRID_SPACING).round() as i64;
    let lift = FINE_GRID_LIFT;
    let mut out = Vec::with_capacity(2 * (2 * n as usize + 1));
    for k in -n..=n {
        let c = k as f64 * FINE_GRID_SPACING;
        out.push([
            frame::rotate(tilt, [cx + c, cy - reach, lift]),
            frame::rotate(tilt, [cx + c, cy + reach, lift]),
        ]);
        out.push([
            frame::rotate(tilt, [cx - reach, cy + c, lift]),
            frame::rotate(tilt, [cx + reach, cy + c, lift]),
        ]);
    }
    out
}

/// The up-slope arrow moved beside the vehicle (for a view that follows it, where the one
/// at the origin soon leaves the frame): the same direction and length, its middle
/// [`UP_SLOPE_BESIDE_M`] left of the left belt's outer edge, on the ground; `None` on
/// level ground.
#[must_use]
pub fn up_slope_beside(model: &Model, v: &VehicleOverlay) -> Option<Arrow> {
    up_slope_arrow(&model.ground).map(|a| {
        let veh = &model.vehicle;
        let y = 0.5 * veh.tread + 0.5 * veh.track_width + UP_SLOPE_BESIDE_M;
        let middle = v.world_from_body.apply([0.0, y, GROUND_LIFT]);
        Arrow {
            origin: frame::add(middle, frame::scale(-0.5, a.vector)),
            vector: a.vector,
        }
    })
}

/// How far the middle of the up-slope arrow drawn beside the vehicle
/// ([`up_slope_beside`]) stands out from the left belt's outer edge, m: half the arrow and
/// a little more, so that it clears the belt whichever way it points.
pub const UP_SLOPE_BESIDE_M: f64 = 0.5 * UP_SLOPE_ARROW_M + 0.5;

/// Length of the up-slope arrow, m.
pub const UP_SLOPE_ARROW_M: f64 = 5.0;

/// The up-slope arrow: [`UP_SLOPE_ARROW_M`] long from the world origin, in the tilted
/// ground plane; `None` on level ground.
#[must_use]
pub fn up_slope_arrow(ground: &crate::model::Ground) -> Option<Arrow> {
    (ground.slope != 0.0).then(|| {
        let tilt = frame::world_from_plane(ground);
        let [ux, uy] = frame::up_slope_in_plane(ground);
        Arrow {
            origin: frame::rotate(tilt, [0.0, 0.0, GROUND_LIFT]),
            vector: frame::rotate(tilt, [UP_SLOPE_ARROW_M * ux, UP_SLOPE_ARROW_M * uy, 0.0]),
        }
    })
}

#[cfg(test)]
mod tests;
