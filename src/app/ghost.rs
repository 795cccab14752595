//! The A/B reference drawn into the 3D view: a translucent ghost of its hull and belts at
//! its own pose (on its own ground tilt, since the pose is the model's own world frame) and
//! its CG trail, in one colour, added to the current frame's draw list. Built from the
//! public overlay geometry and draw-list primitives; the renderer is not changed. The
//! uncertainty fan (sample paths of the run) is drawn the same way, faint.

use super::compare::Reference;
use crate::overlay::{Look, VehicleOverlay};
use crate::render::DrawList;
use crate::render::draw::{box_corners, linear};

/// The ghost's colour (a pale violet, translucent).
pub const GHOST: [u8; 4] = [190, 150, 255, 90];

/// Adds the ghost of `r` to `d`.
pub fn add(d: &mut DrawList, r: &Reference) {
    let look = Look::for_model(&r.model);
    let v = VehicleOverlay::new(&r.model, &look, &r.solution);
    let color = linear(GHOST);
    let first = d.triangles.len();
    let b = &v.hull;
    d.hexahedron(&box_corners(b.center, b.half_size, b.rotation), color);
    for t in &v.tracks {
        if let Some(b) = &t.belt {
            d.hexahedron(&box_corners(b.center, b.half_size, b.rotation), color);
        }
    }
    d.make_translucent(first);
    let line = linear([GHOST[0], GHOST[1], GHOST[2], 255]);
    for w in r.trail.windows(2) {
        d.line(w[0], w[1], line);
    }
}

/// The fan's colour: the trail's hue, faint (alpha-blended lines).
pub const FAN: [u8; 4] = [250, 220, 50, 70];

/// Height of the fan above the ground, m (under the trail's 0.02 m).
const FAN_LIFT: f64 = 0.015;

/// Adds the uncertainty fan's sample paths (world frame, on the ground of `model`) to `d`.
pub fn fan(d: &mut DrawList, model: &crate::model::Model, paths: &[Vec<[f64; 3]>]) {
    use crate::overlay::frame as of;
    let up = of::rotate(of::world_from_plane(&model.ground), [0.0, 0.0, FAN_LIFT]);
    let color = linear(FAN);
    for p in paths {
        let lifted: Vec<[f64; 3]> = p.iter().map(|q| of::add(*q, up)).collect();
        d.polyline(&lifted, color);
    }
}
