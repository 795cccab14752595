//! Turns the overlay geometry of one solution (the same that the recorder logs) into a
//! [`DrawList`]: colours, the hull's shape, markers and the ground's grid and scale.

use super::draw::{DrawList, box_corners, linear};
use crate::model::{Model, Solution};
use crate::overlay::{GroundOverlay, Look, OrientedBox, VehicleOverlay, frame as of};

/// Which overlays to draw.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent on/off toggles of the overlays, one checkbox each"
)]
pub struct Show {
    /// Slip-velocity arrows at the nodes.
    pub slip: bool,
    /// Shear-stress arrows at the nodes.
    pub shear: bool,
    /// Normal-stress bars.
    pub normal_stress: bool,
    /// Centres of rotation and the pivot offset.
    pub centres: bool,
    /// The trajectory trail.
    pub trail: bool,
    /// Resultant soil force on each track.
    pub resultants: bool,
    /// Multiplies the length of every arrow.
    pub arrow_scale: f64,
    /// Multiplies the length of the slip arrows on top of `arrow_scale` (1: the overlay's
    /// scale, [`crate::overlay::SLIP_M_PER_M_PER_S`]).
    pub slip_scale: f64,
    /// Multiplies the height of the normal-stress bars (1: the overlay's scale,
    /// [`crate::overlay::BAR_M_AT_MEAN_PRESSURE`]).
    pub bar_scale: f64,
}

impl Default for Show {
    fn default() -> Self {
        Self {
            slip: true,
            shear: true,
            normal_stress: true,
            centres: true,
            trail: true,
            resultants: false,
            arrow_scale: 1.0,
            slip_scale: 1.0,
            bar_scale: 1.0,
        }
    }
}

/// The colours of the drawing: the overlay's one palette.
pub use crate::overlay::palette;

fn plain_box(d: &mut DrawList, b: &OrientedBox, color: [u8; 4]) {
    d.hexahedron(
        &box_corners(b.center, b.half_size, b.rotation),
        linear(color),
    );
}

/// The hull: the box of the overlay with a sloped glacis at the front (M113-like: the top
/// front edge set back by 70 % of the hull height).
fn hull(d: &mut DrawList, b: &OrientedBox) {
    let mut k = box_corners(b.center, b.half_size, b.rotation);
    let set_back = of::rotate(b.rotation, [-1.4 * b.half_size[2], 0.0, 0.0]);
    for i in [5, 6] {
        k[i] = of::add(k[i], set_back);
    }
    let mut c = linear(palette::HULL);
    c[3] = HULL_ALPHA;
    d.hexahedron(&k, c);
}

/// Opacity of the hull: enough to read its shape, little enough to see the pivot offset
/// and the stress field under it.
const HULL_ALPHA: f32 = 0.55;

/// A flat bar on the ground plane from `a` to `b` (plane coordinates), `w` wide.
fn ground_strip(
    d: &mut DrawList,
    tilt: of::Quat,
    a: [f64; 2],
    b: [f64; 2],
    w: f64,
    lift: f64,
    color: [u8; 4],
) {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = dx.hypot(dy).max(1e-9);
    let (nx, ny) = (-dy / len * 0.5 * w, dx / len * 0.5 * w);
    let p = |x: f64, y: f64| of::rotate(tilt, [x, y, lift]);
    d.quad(
        p(a[0] - nx, a[1] - ny),
        p(b[0] - nx, b[1] - ny),
        p(b[0] + nx, b[1] + ny),
        p(a[0] + nx, a[1] + ny),
        linear(color),
    );
}

/// Everything one frame shows: ground, vehicle and the chosen overlays. `trail` holds
/// the CG's ground points so far (world, m).
#[must_use]
#[expect(
    clippy::too_many_lines,
    reason = "one block per overlay, in drawing order"
)]
pub fn frame(
    model: &Model,
    look: &Look,
    sol: &Solution,
    trail: &[[f64; 3]],
    show: &Show,
) -> DrawList {
    let mut d = DrawList::default();
    let ground = GroundOverlay::new(model, look);
    let v = VehicleOverlay::new(model, look, sol);
    let tilt = of::world_from_plane(&model.ground);

    // Ground: the plane, its coarse grid, a fine grid and a 5 m scale about the vehicle.
    plain_box(&mut d, &ground.plane, palette::GROUND);
    for [a, b] in &ground.grid {
        d.line(*a, *b, linear(palette::GRID));
    }
    let (cx, cy) = (sol.pose[0].round(), sol.pose[1].round());
    let reach = 15.0;
    for k in -(reach as i64)..=(reach as i64) {
        let c = k as f64;
        let lift = 0.004;
        d.line(
            of::rotate(tilt, [cx + c, cy - reach, lift]),
            of::rotate(tilt, [cx + c, cy + reach, lift]),
            linear(palette::FINE_GRID),
        );
        d.line(
            of::rotate(tilt, [cx - reach, cy + c, lift]),
            of::rotate(tilt, [cx + reach, cy + c, lift]),
            linear(palette::FINE_GRID),
        );
    }
    for k in 0..5 {
        // Light and mid grey: both read on the dark ground.
        let color = if k % 2 == 0 {
            [120, 120, 120, 255]
        } else {
            [250, 250, 250, 255]
        };
        let x0 = cx - 2.5 + f64::from(k);
        ground_strip(
            &mut d,
            tilt,
            [x0, cy - 7.0],
            [x0 + 1.0, cy - 7.0],
            0.25,
            0.01,
            color,
        );
    }
    if let Some(a) = ground.up_slope {
        d.arrow(a.origin, a.vector, 0.08, linear(palette::UP_SLOPE));
    }

    // Vehicle (the hull last, translucent).
    let first_hull = d.triangles.len();
    hull(&mut d, &v.hull);
    d.make_translucent(first_hull);
    for t in &v.tracks {
        if let Some(b) = &t.belt {
            plain_box(&mut d, b, palette::TRACK);
        }
    }
    let up = v.world_from_body.direction([0.0, 0.0, 1.0]);
    let cg_top = of::add(v.cg, of::scale(v.hull.half_size[2] * 2.0, up));
    d.marker(cg_top, 0.16, linear(palette::CG));
    d.line(v.cg_ground, cg_top, linear(palette::CG));
    d.marker(v.cg_ground, 0.1, linear(palette::CG));

    let s = show.arrow_scale;
    // The overlay places the node arrows on the top of the belt, the slip on its outer
    // half and the shear on its inner half, and the bars on its centre line.
    for t in &v.tracks {
        if show.normal_stress {
            for b in &t.normal_stress {
                let h = of::scale(
                    0.5 * show.bar_scale,
                    [
                        b.top[0] - b.base[0],
                        b.top[1] - b.base[1],
                        b.top[2] - b.base[2],
                    ],
                );
                let height = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
                if height > 1e-4 {
                    let center = of::add(b.base, h);
                    let half = [0.03, 0.6 * 0.5 * model.vehicle.track_width, height];
                    d.hexahedron(
                        &box_corners(center, half, v.world_from_body.rotation),
                        linear(b.colour),
                    );
                }
            }
        }
        if show.slip {
            for a in &t.slip {
                d.arrow(
                    a.origin,
                    of::scale(s * show.slip_scale, a.vector),
                    0.018,
                    linear(palette::SLIP),
                );
            }
        }
        if show.shear {
            for a in &t.shear {
                d.arrow(
                    a.origin,
                    of::scale(s, a.vector),
                    0.018,
                    linear(palette::SHEAR),
                );
            }
        }
        if let Some(p) = t.icr.filter(|_| show.centres) {
            d.marker(p, 0.16, linear(palette::TRACK_ICR));
        }
    }
    if show.centres {
        if let Some(p) = v.hull_icr {
            d.marker(p, 0.24, linear(palette::HULL_ICR));
        }
        // A pivot far outside the contact (nearly straight running, where the offset is
        // set by w_eps) would be a meaningless arrow across the scene: draw it only within
        // two contact lengths.
        let near = |[a, b]: [[f64; 3]; 2]| {
            let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() <= 2.0 * model.vehicle.contact_length
        };
        if let Some([a, b]) = v.pivot_offset.filter(|s| near(*s)) {
            let lift = of::scale(0.06, up);
            d.arrow(
                of::add(a, lift),
                [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
                0.035,
                linear(palette::PIVOT),
            );
        }
    }
    if show.resultants {
        for a in v.tracks.iter().filter_map(|t| t.resultant) {
            d.arrow(
                a.origin,
                of::scale(s, a.vector),
                0.05,
                linear(palette::RESULTANT),
            );
        }
    }
    if show.trail && trail.len() > 1 {
        let lifted: Vec<[f64; 3]> = trail
            .iter()
            .map(|p| of::add(*p, of::rotate(tilt, [0.0, 0.0, 0.02])))
            .collect();
        d.polyline(&lifted, linear(palette::TRAIL));
    }
    d
}

/// The camera a frame of `sol` is shown with by default: orbiting behind the vehicle, or
/// from the top, centred on the CG.
#[must_use]
pub fn default_camera(model: &Model, look: &Look, sol: &Solution, top: bool) -> super::Camera {
    let v = VehicleOverlay::new(model, look, sol);
    let target = glam::Vec3::new(
        v.cg_ground[0] as f32,
        v.cg_ground[1] as f32,
        v.cg_ground[2] as f32,
    );
    if top {
        // Show the turn centre too when it is near (up to 25 m away): centre the view a
        // third of the way from the CG towards it.
        match v.hull_icr {
            Some(p) if (p[0] - v.cg_ground[0]).hypot(p[1] - v.cg_ground[1]) < 25.0 => {
                let d = [p[0] - v.cg_ground[0], p[1] - v.cg_ground[1]];
                let reach = d[0].hypot(d[1]);
                let shift = glam::Vec3::new((d[0] / 3.0) as f32, (d[1] / 3.0) as f32, 0.0);
                super::Camera::top(target + shift, (0.8 * reach).max(7.0) as f32)
            }
            _ => super::Camera::top(target, 7.0),
        }
    } else {
        super::Camera::orbit_behind(target + glam::Vec3::new(0.0, 0.0, 0.6), sol.pose[2] as f32)
    }
}
