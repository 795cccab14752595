//! Picking in the 3D view, the user's side: the hovered point's readout next to the cursor
//! (track, place along it, normal and shear stress, slip velocity, shear displacement, or
//! the ground point), a click pins it (its readout in the info panel, following the same
//! place on the track as the solution changes, until cleared or the scene changes), and a
//! marker in the view. The geometry is [`crate::app::pick`]. View state, not simulation: edited
//! directly.

use std::path::PathBuf;

use egui::{Color32, Pos2, Rect, Stroke, Vec2};

use super::Panel;
use super::widgets::show;
use crate::app::pick::{Hit, PickShapes, camera_ray, node_near, project, track_point};
use crate::model::{Model, NodeSample, Side, Solution};
use crate::units::{Dimension, System};

/// Readout lines: (name, value shown).
pub type Lines = Vec<(String, String)>;

/// A pinned pick.
#[derive(Clone, Debug, PartialEq)]
pub struct Pinned {
    /// The scene it was made on (a pin is dropped when the scene changes).
    pub scene_path: PathBuf,
    /// What is pinned.
    pub place: Place,
}

/// A place in the scene that a pin follows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// A place on a track: the node nearest to body X `x` (m, forward from the centre of
    /// the contact) of `track` ([`Side::Left`] or [`Side::Right`]), in whatever solution is shown.
    Track {
        /// The track.
        track: Side,
        /// Body-frame X, m.
        x: f64,
    },
    /// A fixed point on the ground, world, m.
    Ground {
        /// The point, m.
        point: [f64; 3],
    },
}

/// Picking state of the view.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PickState {
    /// What the pointer is over in the last frame.
    pub hover: Option<Hit>,
    /// The pinned pick.
    pub pinned: Option<Pinned>,
    /// The view's rectangle in the last frame (egui points), for tests and markers.
    pub view_rect: Option<Rect>,
}

/// The readout's name of the belt's velocity over the ground (the blue slip arrow; minus
/// the report's slip velocity w).
pub const BELT_OVER_GROUND: &str = "belt velocity over ground";

/// What the directions of the readout mean.
pub const DIRECTIONS: &str = "directions: deg from the vehicle's forward axis, counter-clockwise";

/// The direction of a body-frame vector, counter-clockwise from the vehicle's forward
/// axis, as " @ N deg" (nothing for a zero vector).
fn direction(v: [f64; 2]) -> String {
    if v[0] == 0.0 && v[1] == 0.0 {
        String::new()
    } else {
        format!(" @ {:.0} deg", v[1].atan2(v[0]).to_degrees())
    }
}

/// The readout of one node of `track` (name, value), in `units`.
#[must_use]
pub fn node_lines(
    sol: &Solution,
    track: Side,
    node: usize,
    n: &NodeSample,
    units: System,
) -> Lines {
    let count = sol.tracks[track].nodes.len();
    let len = Dimension::Length;
    let p = Dimension::Pressure;
    let slip = n.slip[0].hypot(n.slip[1]);
    vec![
        (
            "track".into(),
            format!("{} (node {} of {count})", track.name(), node + 1),
        ),
        ("position (fwd +)".into(), show(units, n.x, len, 3)),
        ("normal stress".into(), show(units, n.normal_stress, p, 2)),
        (
            "shear stress on the belt".into(),
            format!(
                "{}{}",
                show(units, n.shear_magnitude(), p, 2),
                direction(n.shear)
            ),
        ),
        ("shear strength".into(), show(units, n.strength, p, 2)),
        (
            // What the blue arrow shows: the belt's velocity over the ground, minus the
            // report's slip velocity w.
            BELT_OVER_GROUND.into(),
            format!(
                "{}{}",
                show(units, slip, Dimension::Speed, 3),
                direction([-n.slip[0], -n.slip[1]])
            ),
        ),
        (
            "shear displacement".into(),
            n.displacement
                .map_or_else(|| "- (locked track)".to_owned(), |d| show(units, d, len, 3)),
        ),
    ]
}

/// The readout of a ground point (world, m).
#[must_use]
pub fn ground_lines(point: [f64; 3], units: System) -> Lines {
    let len = Dimension::Length;
    // Below a millimetre is zero (no "-0.00").
    let point = point.map(|v| if v.abs() < 1e-3 { 0.0 } else { v });
    vec![(
        "ground point".into(),
        format!(
            "x {}, y {}, z {}",
            show(units, point[0], len, 2),
            show(units, point[1], len, 2),
            show(units, point[2], len, 2)
        ),
    )]
}

/// The readout of `place` in the solution shown, and its world position (for the marker).
fn place_lines(
    model: &Model,
    sol: &Solution,
    place: Place,
    units: System,
) -> Option<(Lines, [f64; 3])> {
    match place {
        Place::Track { track, x } => {
            let (i, n) = node_near(sol, track, x)?;
            let mut lines = node_lines(sol, track, i, n, units);
            if let Some(t) = model.terrain.as_deref() {
                let name = t.soil_name(usize::from(n.soil));
                let text = if n.soil_share < 0.999 {
                    format!(
                        "{name} ({:.0} %, blended at a patch edge)",
                        100.0 * n.soil_share
                    )
                } else {
                    name.to_owned()
                };
                lines.push(("soil at the node".into(), text));
            }
            Some((lines, track_point(model, sol, track, n.x)))
        }
        Place::Ground { point } => {
            let mut lines = ground_lines(point, units);
            if let Some(t) = model.terrain.as_deref() {
                let p = crate::overlay::terrain::pose_point(model, point);
                let k = t.soil_index_at(Side::Left, p);
                lines.push(("soil here".into(), t.soil_name(k).to_owned()));
            }
            Some((lines, point))
        }
    }
}

fn place_of(hit: &Hit) -> Place {
    match *hit {
        Hit::Track(t) => Place::Track {
            track: t.track,
            x: t.x,
        },
        Hit::Ground { point } => Place::Ground { point },
    }
}

/// Picking in the view: the hovered readout and marker, a click pins. Called by the view
/// after drawing, with its rectangle and response.
pub fn view_pick(ui: &egui::Ui, cx: &mut Panel<'_>, rect: Rect, response: &egui::Response) {
    let units = cx.view.units;
    let st = &mut cx.view.pick;
    st.view_rect = Some(rect);
    if st
        .pinned
        .as_ref()
        .is_some_and(|p| p.scene_path != cx.sim.scene_path())
    {
        st.pinned = None;
    }
    let sim = &cx.sim;
    let size = [rect.width(), rect.height()];
    let camera = cx.view.camera;
    let hover_pos = response.hover_pos().filter(|p| rect.contains(*p));
    st.hover = hover_pos.and_then(|p| {
        let ray = camera_ray(&camera, [p.x - rect.min.x, p.y - rect.min.y], size)?;
        PickShapes::new(sim.model(), sim.look(), sim.solution()).cast(&ray)
    });
    if response.clicked()
        && let Some(h) = &st.hover
    {
        st.pinned = Some(Pinned {
            scene_path: sim.scene_path().to_path_buf(),
            place: place_of(h),
        });
    }
    let painter = ui.painter_at(rect);
    let to_screen =
        |p: [f64; 3]| project(&camera, p, size).map(|[x, y]| rect.min + Vec2::new(x, y));
    if let Some(p) = &st.pinned
        && let Some((_, w)) = place_lines(sim.model(), sim.solution(), p.place, units)
        && let Some(s) = to_screen(w)
    {
        painter.circle_stroke(s, 7.0, Stroke::new(4.5, Color32::BLACK));
        painter.circle_stroke(s, 7.0, Stroke::new(2.5, pick_colour()));
        painter.circle_filled(s, 2.5, pick_colour());
    }
    let Some((hit, pos)) = st.hover.as_ref().zip(hover_pos) else {
        return;
    };
    if let Some((lines, w)) = place_lines(sim.model(), sim.solution(), place_of(hit), units) {
        if let Some(s) = to_screen(w) {
            painter.circle_stroke(s, 5.0, Stroke::new(4.0, Color32::BLACK));
            painter.circle_stroke(s, 5.0, Stroke::new(2.0, Color32::YELLOW));
        }
        readout_box(&painter, rect, pos, &lines);
    }
}

/// The readout drawn next to the cursor, kept inside the view.
fn readout_box(painter: &egui::Painter, view: Rect, cursor: Pos2, lines: &[(String, String)]) {
    let mut text: Vec<String> = lines.iter().map(|(k, v)| format!("{k}: {v}")).collect();
    if lines.iter().any(|(_, v)| v.contains(" @ ")) {
        text.push("(angles: deg from forward, ccw)".to_owned());
    }
    let galley = painter.layout_no_wrap(
        text.join("\n"),
        egui::FontId::monospace(12.0),
        Color32::WHITE,
    );
    let pad = Vec2::splat(6.0);
    let size = galley.size() + 2.0 * pad;
    // Right of the cursor, else left of it; when neither fits, under (or over) it.
    let mut min = cursor + Vec2::new(18.0, 18.0);
    let beside = if min.x + size.x <= view.max.x {
        true
    } else {
        min.x = cursor.x - 12.0 - size.x;
        min.x >= view.min.x
    };
    if beside {
        if min.y + size.y > view.max.y {
            min.y = cursor.y - 12.0 - size.y;
        }
    } else {
        min.x = (cursor.x - 0.5 * size.x).clamp(view.min.x, (view.max.x - size.x).max(view.min.x));
        min.y = if cursor.y + 24.0 + size.y <= view.max.y {
            cursor.y + 24.0
        } else {
            cursor.y - 24.0 - size.y
        };
    }
    min.y = min.y.max(view.min.y);
    let back = Rect::from_min_size(min, size);
    painter.rect_filled(back, 4.0, Color32::from_black_alpha(200));
    painter.galley(min + pad, galley, Color32::WHITE);
}

/// The pinned pick in the info panel, with "clear pick".
pub fn pinned_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let Some(p) = &cx.view.pick.pinned else {
        ui.separator();
        ui.weak("hover the view for the stresses at a point; click to pin");
        return;
    };
    if p.scene_path != cx.sim.scene_path() {
        cx.view.pick.pinned = None;
        return;
    }
    ui.separator();
    ui.heading("Pinned pick");
    let sim = &cx.sim;
    match place_lines(sim.model(), sim.solution(), p.place, cx.view.units) {
        Some((lines, _)) => {
            egui::Grid::new("pinned pick")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (k, v) in lines {
                        ui.label(k);
                        // The last column wraps at the capped panel's edge.
                        ui.add(egui::Label::new(egui::RichText::new(v).monospace()).wrap());
                        ui.end_row();
                    }
                });
        }
        None => {
            ui.label("the pinned track has no nodes in this solution");
        }
    }
    if matches!(p.place, Place::Track { .. }) {
        ui.weak(DIRECTIONS);
    }
    if ui.button("clear pick").clicked() {
        cx.view.pick.pinned = None;
    }
}

/// The pick ring's colour: the palette's.
fn pick_colour() -> Color32 {
    let [r, g, b, _] = crate::overlay::palette::PICK;
    Color32::from_rgb(r, g, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readouts_are_in_the_chosen_units_without_minus_zero() {
        let g = ground_lines([0.5, -0.0004, -1e-5], System::Si);
        assert_eq!(g[0].1, "x 0.50 m, y 0.00 m, z 0.00 m");
        let g = ground_lines([0.3048, 0.0, 0.0], System::Us);
        assert_eq!(g[0].1, "x 1.00 ft, y 0.00 ft, z 0.00 ft");
        let n = NodeSample {
            x: -0.5,
            weight: 0.05,
            normal_stress: 41_400.0,
            normal_stress_raw: 41_400.0,
            slip: [0.0, -0.2],
            displacement: None,
            strength: 37_000.0,
            shear: [-3_000.0, 0.0],
            soil: 1,
            soil_share: 1.0,
        };
        let mut sol = Solution::default();
        sol.tracks[1].nodes = vec![n; 3];
        let si = node_lines(&sol, Side::Right, 2, &n, System::Si);
        let get = |lines: &Lines, k: &str| {
            lines
                .iter()
                .find(|(name, _)| name == k)
                .map(|(_, v)| v.clone())
                .unwrap_or_default()
        };
        assert_eq!(get(&si, "track"), "right (node 3 of 3)");
        assert_eq!(get(&si, "position (fwd +)"), "-0.500 m");
        assert_eq!(get(&si, "normal stress"), "41.40 kPa");
        assert_eq!(get(&si, "shear stress on the belt"), "3.00 kPa @ 180 deg");
        // The belt moves over the ground opposite to the slip velocity w.
        assert_eq!(get(&si, BELT_OVER_GROUND), "0.200 m/s @ 90 deg");
        assert_eq!(get(&si, "shear displacement"), "- (locked track)");
        let us = node_lines(&sol, Side::Right, 2, &n, System::Us);
        assert!(get(&us, "normal stress").ends_with("psi"), "{us:?}");
        assert!(get(&us, BELT_OVER_GROUND).contains("ft/s"), "{us:?}");
    }
}
