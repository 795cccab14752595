//! Logging the overlay: the static part once, then one step per solution. Plain arrays
//! at the boundary (`f32`, as the viewer stores them).

use rerun::components::{FillMode, MarkerShape};
use rerun::{
    Arrows3D, Boxes3D, Clear, LineStrips3D, Mesh3D, Points3D, Quaternion, RecordingStream, Scalars,
    SeriesLines, SeriesPoints, TextDocument, TextLog, Transform3D, ViewCoordinates,
};

use super::blueprint::{self, FOLLOW_VIEW_PX};
use super::events::Event;
use super::{About, RERUN_VERSION, RecordError, paths, plots};
use crate::model::{Model, Side, Solution};
use crate::overlay::frame::Pose;
use crate::overlay::hull::HullShape;
use crate::overlay::labels::{Annotations, Kind};
use crate::overlay::terrain::TerrainOverlay;
use crate::overlay::{
    self, Arrow, GroundOverlay, Look, OrientedBox, Readouts, VehicleOverlay, palette, placement,
};
use crate::units::System;

/// `f64` metres to the viewer's `f32`.
fn v3(a: [f64; 3]) -> [f32; 3] {
    [a[0] as f32, a[1] as f32, a[2] as f32]
}

fn quat(q: [f64; 4]) -> Quaternion {
    Quaternion::from_xyzw([q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32])
}

fn boxes(b: &[OrientedBox], colour: overlay::Rgba) -> Boxes3D {
    Boxes3D::from_centers_and_half_sizes(
        b.iter().map(|b| v3(b.center)),
        b.iter().map(|b| v3(b.half_size)),
    )
    .with_quaternions(b.iter().map(|b| quat(b.rotation)))
    .with_colors([colour])
    .with_fill_mode(FillMode::Solid)
}

fn arrows(a: &[Arrow], colour: overlay::Rgba, radius: f32) -> Arrows3D {
    Arrows3D::from_vectors(a.iter().map(|a| v3(a.vector)))
        .with_origins(a.iter().map(|a| v3(a.origin)))
        .with_colors([colour])
        .with_radii([radius])
}

fn point(p: [f64; 3], colour: overlay::Rgba, radius: f32) -> Points3D {
    Points3D::new([v3(p)])
        .with_colors([colour])
        .with_radii([radius])
}

/// The hull's shape ([`HullShape`], shared with the sandbox's view) as a translucent,
/// flat-shaded mesh in the hull's own frame: four vertices and two triangles per face, each
/// vertex with its face's outward normal.
fn hull_mesh(shape: &HullShape) -> Mesh3D {
    let faces = shape.faces();
    let positions: Vec<[f32; 3]> = faces.iter().flat_map(|(q, _)| q.map(v3)).collect();
    let normals: Vec<[f32; 3]> = faces.iter().flat_map(|(_, n)| [v3(*n); 4]).collect();
    let triangles: Vec<[u32; 3]> = (0..faces.len() as u32)
        .flat_map(|f| [[4 * f, 4 * f + 1, 4 * f + 2], [4 * f, 4 * f + 2, 4 * f + 3]])
        .collect();
    Mesh3D::new(positions)
        .with_vertex_normals(normals)
        .with_triangle_indices(triangles)
        .with_albedo_factor(palette::HULL)
}

/// Stripes of the recorded scale bar: at least [`SCALE_BAR_MIN_STRIPES`] (a 2 m bar in
/// 0.5 m stripes), a whole number per round unit of the overlay's bar.
#[must_use]
pub fn scale_bar_stripes(overlay_stripes: usize) -> usize {
    let n = overlay_stripes.max(1);
    n * SCALE_BAR_MIN_STRIPES.div_ceil(n)
}

/// Least number of stripes of the recorded scale bar.
pub const SCALE_BAR_MIN_STRIPES: usize = 4;
/// Width of the recorded scale bar across its length, m.
pub const SCALE_BAR_WIDTH: f64 = 0.25;

/// The terrain, logged once: its mesh (vertex colours by soil), contour lines and the
/// patches' edges.
fn terrain_statics(rec: &RecordingStream, t: &TerrainOverlay) -> Result<(), RecordError> {
    rec.log_static(
        paths::TERRAIN,
        &Mesh3D::new(t.positions.iter().map(|p| v3(*p)))
            .with_vertex_normals(t.normals.iter().map(|n| v3(*n)))
            .with_vertex_colors(
                t.colours
                    .iter()
                    .enumerate()
                    .map(|(i, c)| {
                        crate::overlay::terrain::shaded(*c, t.shades.get(i).copied().unwrap_or(1.0))
                    })
                    .collect::<Vec<_>>(),
            )
            .with_triangle_indices(t.triangles.clone()),
    )?;
    if !t.contours.is_empty() {
        rec.log_static(
            paths::TERRAIN_CONTOURS,
            &LineStrips3D::new(t.contours.iter().map(|l| l.map(v3)))
                .with_colors([palette::GRID])
                .with_radii([-0.75]),
        )?;
    }
    if !t.edges.is_empty() {
        rec.log_static(
            paths::PATCH_EDGES,
            &LineStrips3D::new(
                t.edges
                    .iter()
                    .map(|e| e.iter().map(|p| v3(*p)).collect::<Vec<_>>()),
            )
            .with_colors([palette::PATCH_EDGE])
            .with_radii([-1.5]),
        )?;
    }
    Ok(())
}

/// The soil under each track of `sol` (on a terrain), as a text document.
pub fn soils(rec: &RecordingStream, model: &Model, sol: &Solution) -> Result<(), RecordError> {
    let Some([l, r]) = TerrainOverlay::soils_of(model, sol) else {
        return Ok(());
    };
    let mut text = format!("left track on {l}, right track on {r}");
    if let Some(c) = sol.contact.filter(|c| c.gradient.is_some()) {
        let g = sol.slope_gravity;
        let _ = std::fmt::Write::write_fmt(
            &mut text,
            format_args!(
                "; the plane under the tracks rises {:.1} deg ahead and {:.1} deg to the left (twist {:.1} deg)",
                (-g[0]).asin().to_degrees(),
                (-g[1]).asin().to_degrees(),
                c.twist.to_degrees()
            ),
        );
    }
    rec.log(paths::INFO_SOILS, &TextDocument::new(text))?;
    Ok(())
}

/// The static part: view coordinates, ground, hull mesh, series styles, texts.
pub fn statics(
    rec: &RecordingStream,
    model: &Model,
    look: &Look,
    ground: &GroundOverlay,
    about: &About,
) -> Result<(), RecordError> {
    rec.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())?;
    // Recordings are SI: contours at round metres.
    let terrain = TerrainOverlay::new(model, crate::units::System::Si);
    if !terrain.as_ref().is_some_and(|t| t.is_ground) {
        rec.log_static(
            paths::GROUND_PLANE,
            &boxes(&[ground.plane], palette::GROUND),
        )?;
        rec.log_static(
            paths::GROUND_GRID,
            &LineStrips3D::new(ground.grid.iter().map(|l| [v3(l[0]), v3(l[1])]))
                .with_colors([palette::GRID])
                .with_radii([0.03]),
        )?;
    }
    if let Some(t) = &terrain {
        terrain_statics(rec, t)?;
    }
    let shape = HullShape::new(overlay::hull_half_size(model, look));
    rec.log_static(paths::HULL, &hull_mesh(&shape))?;
    rec.log_static(
        paths::HULL_EDGES,
        &LineStrips3D::new(shape.edges().iter().map(|e| e.map(v3)))
            .with_colors([palette::HULL_EDGE])
            .with_radii([-0.75]),
    )?;
    for s in &plots::SERIES {
        rec.log_static(
            s.path,
            &SeriesLines::new()
                .with_names([s.name])
                .with_colors([s.colour]),
        )?;
    }
    for (j, path) in plots::MEASURED.iter().enumerate() {
        rec.log_static(
            *path,
            &SeriesPoints::new()
                .with_names([format!(
                    "{} measured (m/s)",
                    crate::model::Side::of(j).name()
                )])
                .with_colors([palette::SIDES[j]])
                .with_markers([MarkerShape::Circle])
                .with_marker_sizes([2.5]),
        )?;
    }
    summary(
        rec,
        look,
        "The run's summary is written when the recording is finished.",
    )?;
    rec.log_static(
        paths::INFO_SCENE,
        &TextDocument::from_markdown(format!(
            "# {}\n\n{}\n\n```toml\n{}\n```\n",
            about.name, about.description, about.scene_toml
        )),
    )?;
    rec.log_static(
        paths::INFO_PROGRAM,
        &TextDocument::from_markdown(format!(
            "tracksteer {} (Rerun SDK {RERUN_VERSION})\n\n`{}`\n",
            env!("CARGO_PKG_VERSION"),
            about.command,
        )),
    )?;
    Ok(())
}

/// Logs `lines` (segments, their colours, radius: negative in screen points) at `path`, or
/// clears it when there is none, so that what a step lacks is not left at its last value.
fn lines_or_clear(
    rec: &RecordingStream,
    path: &str,
    lines: Vec<[[f32; 3]; 2]>,
    colours: Vec<overlay::Rgba>,
    radius: f32,
) -> Result<(), RecordError> {
    if lines.is_empty() {
        rec.log(path, &Clear::flat())?;
    } else {
        rec.log(
            path,
            &LineStrips3D::new(lines)
                .with_colors(colours)
                .with_radii([radius]),
        )?;
    }
    Ok(())
}

/// The annotations of the view and `render` (`overlay::labels`, in SI): labels as points
/// with their text, placed for the follow view's default eye `follow` (in the hull's
/// frame) so that no two overlap and all lie inside the view ([`placement::place`]), each
/// moved one with a leader to its anchor; the anchors as points; the dimension lines of
/// `P` and `R`; the no-slip circle; the striped scale bar; the up-slope arrow beside the
/// vehicle (its label on it).
fn annotations(
    rec: &RecordingStream,
    model: &Model,
    sol: &Solution,
    o: &VehicleOverlay,
    follow: &blueprint::Eye,
) -> Result<(), RecordError> {
    let mut ann = Annotations::new(model, sol, o, System::Si);
    let up_slope = overlay::up_slope_beside(model, o);
    if let Some(a) = &up_slope {
        for l in ann.labels.iter_mut().filter(|l| l.kind == Kind::UpSlope) {
            l.anchor = frame_point(a, overlay::labels::UP_SLOPE_LABEL_AT);
        }
    }
    let world_from_hull = Pose {
        translation: o.hull.center,
        rotation: o.hull.rotation,
    };
    let eye = follow.placement(&world_from_hull, FOLLOW_VIEW_PX);
    let texts: Vec<(&str, [f64; 3])> = ann
        .labels
        .iter()
        .map(|l| (l.text.as_str(), l.anchor))
        .collect();
    let placed = placement::place(&eye, &texts);
    rec.log(
        paths::LABELS,
        &Points3D::new(placed.iter().map(|p| v3(p.position)))
            .with_labels(ann.labels.iter().map(|l| l.text.clone()))
            .with_colors(ann.labels.iter().map(|l| l.kind.colour()))
            .with_radii([-1.5]),
    )?;
    rec.log(
        paths::LABEL_ANCHORS,
        &Points3D::new(ann.labels.iter().map(|l| v3(l.anchor)))
            .with_colors(ann.labels.iter().map(|l| l.kind.colour()))
            .with_radii([0.04]),
    )?;
    let (leaders, leader_colours): (Vec<_>, Vec<_>) = placed
        .iter()
        .zip(&ann.labels)
        .filter(|(p, _)| p.moved)
        .map(|(p, l)| ([v3(p.position), v3(l.anchor)], l.kind.colour()))
        .unzip();
    lines_or_clear(rec, paths::LABEL_LEADERS, leaders, leader_colours, -0.5)?;
    let bar = &ann.scale_bar;
    let normal = o.world_from_body.direction([0.0, 0.0, 1.0]);
    let quads = bar.stripe_quads(scale_bar_stripes(bar.stripes), SCALE_BAR_WIDTH, normal);
    rec.log(paths::SCALE_BAR, &stripes_mesh(&quads, normal))?;
    if let Some(a) = &up_slope {
        rec.log(
            paths::UP_SLOPE,
            &arrows(std::slice::from_ref(a), palette::UP_SLOPE, 0.08),
        )?;
    }
    let (lines, colours): (Vec<_>, Vec<_>) = ann
        .dimensions
        .iter()
        .flat_map(|d| {
            std::iter::once(d.line)
                .chain(d.extensions.iter().copied())
                .map(move |[a, b]| ([v3(a), v3(b)], d.kind.colour()))
        })
        .unzip();
    lines_or_clear(rec, paths::DIMENSIONS, lines, colours, 0.02)?;
    match &ann.kinematic {
        Some(k) => rec.log(
            paths::KINEMATIC,
            &LineStrips3D::new([k.circle.iter().map(|p| v3(*p)).collect::<Vec<_>>()])
                .with_colors([palette::KINEMATIC])
                .with_radii([0.03]),
        )?,
        None => rec.log(paths::KINEMATIC, &Clear::flat())?,
    }
    Ok(())
}

/// One step: the vehicle drawing and the plotted values of `sol`; returns the drawing and
/// the values (in the order of [`plots::SERIES`]). What the overlay leaves out at this step
/// (in straight running, [`overlay::is_straight`]: the turn centre, the slip poles, the
/// pivot offset, the dimension lines, the no-slip circle, the turn's plotted values) is
/// cleared at this step with the SDK's `Clear`, never left standing at its last value.
pub fn step(
    rec: &RecordingStream,
    model: &Model,
    look: &Look,
    sol: &Solution,
    follow: &blueprint::Eye,
) -> Result<(VehicleOverlay, Vec<Option<f64>>), RecordError> {
    let o = VehicleOverlay::new(model, look, sol);
    rec.log(
        paths::HULL,
        &Transform3D::from_translation_rotation(v3(o.hull.center), quat(o.hull.rotation)),
    )?;
    rec.log(paths::CG, &point(o.cg, palette::CG, 0.1))?;
    if let (Some(icr), Some([a, b])) = (o.hull_icr, o.pivot_offset) {
        rec.log(paths::HULL_ICR, &point(icr, palette::HULL_ICR, 0.15))?;
        rec.log(
            paths::PIVOT_OFFSET,
            &LineStrips3D::new([[v3(a), v3(b)]])
                .with_colors([palette::PIVOT])
                .with_radii([0.04]),
        )?;
    } else {
        rec.log(paths::HULL_ICR, &Clear::flat())?;
        rec.log(paths::PIVOT_OFFSET, &Clear::flat())?;
    }
    for j in Side::BOTH {
        let t = &o.tracks[j];
        if let Some(b) = &t.belt {
            rec.log(paths::track(j, "belt"), &boxes(&[*b], palette::TRACK))?;
        }
        // The same drawing as the sandbox's view and `render`: slip and shear arrows at the
        // overlay's evenly chosen stations (the quadrature nodes crowd about the slip
        // pole), normal stress as a continuous profile standing on the belt (the tops of
        // the node bars joined, each piece in its node's colour) with uprights at the
        // stations only.
        let at = |v: &[Arrow]| -> Vec<Arrow> {
            t.stations
                .iter()
                .filter_map(|&i| v.get(i).copied())
                .collect()
        };
        rec.log(
            paths::track(j, "slip"),
            &arrows(&at(&t.slip), palette::SLIP, 0.015),
        )?;
        rec.log(
            paths::track(j, "shear"),
            &arrows(&at(&t.shear), palette::SHEAR, 0.015),
        )?;
        let bars = &t.normal_stress;
        let profile = bars
            .windows(2)
            .map(|w| ([v3(w[0].top), v3(w[1].top)], w[0].colour));
        let uprights = t
            .stations
            .iter()
            .filter_map(|&i| bars.get(i))
            .map(|b| ([v3(b.base), v3(b.top)], b.colour));
        let (strips, colours): (Vec<_>, Vec<_>) = profile.chain(uprights).unzip();
        rec.log(
            paths::track(j, "normal_stress"),
            &LineStrips3D::new(strips)
                .with_colors(colours)
                .with_radii([0.015]),
        )?;
        if let Some(a) = &t.resultant {
            rec.log(
                paths::track(j, "resultant"),
                &arrows(std::slice::from_ref(a), palette::RESULTANT, 0.04),
            )?;
        }
        match t.icr {
            Some(p) => rec.log(paths::track(j, "icr"), &point(p, palette::TRACK_ICR, 0.12))?,
            None => rec.log(paths::track(j, "icr"), &Clear::flat())?,
        }
    }
    annotations(rec, model, sol, &o, follow)?;
    let values = plots::values(&Readouts::new(model, sol), look);
    debug_assert_eq!(values.len(), plots::SERIES.len());
    // A value the step does not have (the turn's radius, `P` and `xi` in straight
    // running) is cleared, so the plot breaks there instead of joining across the gap.
    for (s, v) in plots::SERIES.iter().zip(&values) {
        match v {
            Some(v) => rec.log(s.path, &Scalars::single(*v))?,
            None => rec.log(s.path, &Clear::flat())?,
        }
    }
    Ok((o, values))
}

/// The point a fraction `t` along the arrow `a`.
fn frame_point(a: &Arrow, t: f64) -> [f64; 3] {
    [0, 1, 2].map(|k| a.origin[k] + t * a.vector[k])
}

/// Quads lying on the ground (normal `up`) as one mesh, alternately light and dark
/// ([`palette::SCALE_LIGHT`], [`palette::SCALE_DARK`]), lit from `up` on both faces.
fn stripes_mesh(quads: &[[[f64; 3]; 4]], up: [f64; 3]) -> Mesh3D {
    let positions: Vec<[f32; 3]> = quads.iter().flat_map(|q| q.map(v3)).collect();
    let colours: Vec<overlay::Rgba> = (0..quads.len())
        .flat_map(|k| {
            [if k % 2 == 0 {
                palette::SCALE_LIGHT
            } else {
                palette::SCALE_DARK
            }; 4]
        })
        .collect();
    let triangles: Vec<[u32; 3]> = (0..quads.len() as u32)
        .flat_map(|f| [[4 * f, 4 * f + 1, 4 * f + 2], [4 * f, 4 * f + 2, 4 * f + 3]])
        .collect();
    Mesh3D::new(positions)
        .with_vertex_normals(vec![v3(up); 4 * quads.len()])
        .with_vertex_colors(colours)
        .with_triangle_indices(triangles)
}

/// The fine ground grid about the plane point `centre` (whole metres), replacing the last.
pub fn fine_grid(
    rec: &RecordingStream,
    model: &Model,
    centre: [i64; 2],
) -> Result<(), RecordError> {
    let lines = overlay::fine_grid(&model.ground, centre.map(|c| c as f64));
    rec.log(
        paths::FINE_GRID,
        &LineStrips3D::new(lines.iter().map(|l| l.map(v3)))
            .with_colors([palette::FINE_GRID])
            .with_radii([-0.5]),
    )?;
    Ok(())
}

/// The CG path: completed parts of [`paths::TRAJECTORY_PART_POINTS`] points, each logged
/// once when full, and the growing head, logged every step (so the data grows linearly
/// with the run, not quadratically as one growing strip would).
#[derive(Debug, Default)]
pub struct Trajectory {
    parts: usize,
    head: Vec<[f32; 3]>,
}

impl Trajectory {
    /// Adds the CG's foot at the current time.
    pub fn extend(&mut self, rec: &RecordingStream, p: [f64; 3]) -> Result<(), RecordError> {
        let p = v3(p);
        self.head.push(p);
        let strip = |pts: &[[f32; 3]]| {
            LineStrips3D::new([pts.to_vec()])
                .with_colors([palette::TRAIL])
                .with_radii([PATH_RADIUS])
        };
        if self.head.len() >= paths::TRAJECTORY_PART_POINTS {
            rec.log(paths::trajectory_part(self.parts), &strip(&self.head))?;
            self.parts += 1;
            self.head = vec![p];
        }
        rec.log(paths::trajectory_head(), &strip(&self.head))?;
        Ok(())
    }
}

/// The text panel: `markdown` (the run's summary) followed by the drawing scales and the
/// colours.
pub fn summary(rec: &RecordingStream, look: &Look, markdown: &str) -> Result<(), RecordError> {
    rec.log_static(
        paths::INFO_SUMMARY,
        &TextDocument::from_markdown(format!(
            "{markdown}\n\n## Drawing scales\n\n{}\nCG white, turn centre (hull ICR) red, pivot offset P violet, track slip poles cyan, the CG's path yellow (a steady state's or a sweep step's: one lap of its turn), the no-slip (kinematic) turn circle pale lilac.\n",
            look.scales_text()
        )),
    )?;
    Ok(())
}

/// An event at the current time.
pub fn event(rec: &RecordingStream, e: &Event) -> Result<(), RecordError> {
    rec.log(
        paths::EVENTS,
        &TextLog::new(e.text.as_str()).with_level(e.level),
    )?;
    Ok(())
}

/// A lap of a steady turn as a closed line strip in the trail's colour.
fn lap_strip(lap: &[[f64; 3]]) -> LineStrips3D {
    LineStrips3D::new([lap.iter().map(|p| v3(*p)).collect::<Vec<_>>()])
        .with_colors([palette::TRAIL])
        .with_radii([PATH_RADIUS])
}

/// One lap of a steady turn: a static closed line strip.
pub fn steady_lap(rec: &RecordingStream, lap: &[[f64; 3]]) -> Result<(), RecordError> {
    rec.log_static(paths::STEADY_CIRCLE, &lap_strip(lap))?;
    Ok(())
}

/// One lap of a steady turn at the current step (a sweep step's path), closed.
pub fn lap(rec: &RecordingStream, lap: &[[f64; 3]]) -> Result<(), RecordError> {
    rec.log(paths::STEADY_CIRCLE, &lap_strip(lap))?;
    Ok(())
}

/// The CG path's line width: 2.5 screen points (a negative radius is in UI points), so it
/// reads in the follow view and in a top view of a 100 m path alike.
const PATH_RADIUS: f32 = -1.25;

/// Measured track speeds on `sim_time` (the points of [`plots::MEASURED`]).
pub fn measured(
    rec: &RecordingStream,
    times: &[f64],
    speeds: [&[f64]; 2],
    source: &str,
) -> Result<(), RecordError> {
    for (path, v) in plots::MEASURED.iter().zip(speeds) {
        for (t, x) in times.iter().zip(v) {
            rec.set_duration_secs(paths::SIM_TIME, *t);
            rec.log(*path, &Scalars::single(*x))?;
        }
    }
    rec.log_static(
        "info/measured",
        &TextDocument::from_markdown(format!(
            "Measured track speeds from `{source}` ({} samples), drawn as points in the track-speed plot.",
            times.len()
        )),
    )?;
    Ok(())
}

/// A marker under the speed plot: `criterion` tripped at `speed` m/s (at the current step).
pub fn tripped(rec: &RecordingStream, criterion: &str, speed: f64) -> Result<(), RecordError> {
    let path = format!("{}/{}", plots::TRIPPED, crate::figure::slug(criterion));
    rec.log_static(
        path.as_str(),
        &SeriesPoints::new()
            .with_names([format!("{criterion} tripped")])
            .with_colors([palette::TRIPPED])
            .with_markers([MarkerShape::Diamond])
            .with_marker_sizes([6.0]),
    )?;
    rec.log(path.as_str(), &Scalars::single(speed))?;
    Ok(())
}

/// The 5 % and 95 % lines of a band: the total series' near white, faint.
const BAND: overlay::Rgba = [230, 230, 230, 110];
/// The median line of a band.
const BAND_MEDIAN: overlay::Rgba = [230, 230, 230, 170];
/// A sample's CG path: the trail's yellow, faint.
const SAMPLE_PATH: overlay::Rgba = [250, 220, 50, 70];

/// One band of `record --samples`: the plot it is drawn in, the legend's quantity, the
/// factor from SI to the plot's unit, and its 5 %, 50 % and 95 % points per output time
/// (SI; `None` where no sample defines it).
pub struct Band<'a> {
    /// The plot's entity (one of [`plots::SERIES`]' paths, `plots/speed`).
    pub plot: &'static str,
    /// What the legend calls it (`speed`).
    pub name: &'static str,
    /// SI to the plot's unit.
    pub factor: f64,
    /// Per output time: `[p05, p50, p95]`, SI.
    pub points: &'a [Option<[f64; 3]>],
}

/// The bands of `record --samples` as series `<plot>/p05`, `p50`, `p95` on `sim_time` at
/// `times` (s), drawn faint in the plots of the point run, and the sample paths (world
/// frame, m) as faint lines under `world/uncertainty/paths`.
///
/// # Errors
/// The stream refuses a log call.
pub fn bands(
    rec: &RecordingStream,
    times: &[f64],
    bands: &[Band<'_>],
    sample_paths: &[Vec<[f64; 3]>],
) -> Result<(), RecordError> {
    const NAMES: [&str; 3] = ["p05", "p50", "p95"];
    for b in bands {
        for (k, which) in NAMES.iter().enumerate() {
            let path = format!("{}/{which}", b.plot);
            let colour = if k == 1 { BAND_MEDIAN } else { BAND };
            rec.log_static(
                path.as_str(),
                &SeriesLines::new()
                    .with_names([format!("{} {which} of the samples", b.name)])
                    .with_colors([colour]),
            )?;
            for (t, p) in times.iter().zip(b.points) {
                if let Some(p) = p {
                    rec.set_duration_secs(paths::SIM_TIME, *t);
                    rec.log(path.as_str(), &Scalars::single(b.factor * p[k]))?;
                }
            }
        }
    }
    let strips: Vec<Vec<[f32; 3]>> = sample_paths
        .iter()
        .map(|p| p.iter().map(|x| v3(*x)).collect())
        .collect();
    if !strips.is_empty() {
        rec.log_static(
            paths::SAMPLE_PATHS,
            &LineStrips3D::new(strips)
                .with_colors([SAMPLE_PATH])
                .with_radii([0.5 * PATH_RADIUS]),
        )?;
    }
    Ok(())
}
