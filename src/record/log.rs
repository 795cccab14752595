//! Logging the overlay: the static part once, then one step per solution. Plain arrays
//! at the boundary (`f32`, as the viewer stores them).

use rerun::components::FillMode;
use rerun::{
    Arrows3D, Boxes3D, Clear, LineStrips3D, Points3D, Quaternion, RecordingStream, Scalars,
    SeriesLines, TextDocument, Transform3D, ViewCoordinates,
};

use super::{About, RERUN_VERSION, RecordError, paths, plots};
use crate::model::{Model, Side, Solution};
use crate::overlay::{
    self, Arrow, GroundOverlay, Look, OrientedBox, Readouts, VehicleOverlay, colour,
};

/// `f64` metres to the viewer's `f32`.
#[allow(clippy::cast_possible_truncation)]
fn v3(a: [f64; 3]) -> [f32; 3] {
    [a[0] as f32, a[1] as f32, a[2] as f32]
}

#[allow(clippy::cast_possible_truncation)]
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

/// The static part: view coordinates, ground, hull box, series styles, texts.
pub fn statics(
    rec: &RecordingStream,
    model: &Model,
    look: &Look,
    ground: &GroundOverlay,
    about: &About,
) -> Result<(), RecordError> {
    rec.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())?;
    rec.log_static(paths::GROUND_PLANE, &boxes(&[ground.plane], colour::GROUND))?;
    rec.log_static(
        paths::GROUND_GRID,
        &LineStrips3D::new(ground.grid.iter().map(|l| [v3(l[0]), v3(l[1])]))
            .with_colors([colour::GRID])
            .with_radii([0.03]),
    )?;
    if let Some(a) = &ground.up_slope {
        rec.log_static(
            paths::UP_SLOPE,
            &arrows(&[*a], colour::GRID, 0.1).with_labels(["up-slope"]),
        )?;
    }
    rec.log_static(
        paths::HULL,
        &Boxes3D::from_half_sizes([v3(overlay::hull_half_size(model, look))])
            .with_colors([colour::HULL])
            .with_fill_mode(FillMode::Solid),
    )?;
    for s in &plots::SERIES {
        rec.log_static(
            s.path,
            &SeriesLines::new()
                .with_names([s.name])
                .with_colors([s.colour]),
        )?;
    }
    let grid_note = format!(
        "Ground grid every {} m; slip arrows {} m per m/s; shear arrows and normal-stress bars 1 m at {:.1} kPa (one track's mean pressure); bar colour viridis up to {:.1} kPa.",
        look.grid_spacing,
        look.slip_m_per_m_per_s,
        1e-3 / look.stress_m_per_pa,
        1e-3 * look.stress_colour_max_pa,
    );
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
            "tracksteer {} (Rerun SDK {RERUN_VERSION})\n\n`{}`\n\n{grid_note}\n",
            env!("CARGO_PKG_VERSION"),
            about.command,
        )),
    )?;
    Ok(())
}

/// One step: the vehicle drawing and the plotted values of `sol`; returns the drawing.
pub fn step(
    rec: &RecordingStream,
    model: &Model,
    look: &Look,
    sol: &Solution,
) -> Result<VehicleOverlay, RecordError> {
    let o = VehicleOverlay::new(model, look, sol);
    rec.log(
        paths::HULL,
        &Transform3D::from_translation_rotation(v3(o.hull.center), quat(o.hull.rotation)),
    )?;
    rec.log(paths::CG, &point(o.cg, colour::CG, 0.1))?;
    match (o.hull_icr, o.pivot_offset) {
        (Some(icr), Some([a, b])) => {
            rec.log(paths::HULL_ICR, &point(icr, colour::HULL_ICR, 0.15))?;
            rec.log(
                paths::PIVOT_OFFSET,
                &LineStrips3D::new([[v3(a), v3(b)]])
                    .with_colors([colour::HULL_ICR])
                    .with_radii([0.04]),
            )?;
        }
        _ => {
            rec.log(paths::HULL_ICR, &Clear::flat())?;
            rec.log(paths::PIVOT_OFFSET, &Clear::flat())?;
        }
    }
    for j in Side::BOTH {
        let t = &o.tracks[j];
        if let Some(b) = &t.belt {
            rec.log(paths::track(j, "belt"), &boxes(&[*b], colour::TRACK))?;
        }
        rec.log(
            paths::track(j, "slip"),
            &arrows(&t.slip, colour::SLIP, 0.01),
        )?;
        rec.log(
            paths::track(j, "shear"),
            &arrows(&t.shear, colour::SHEAR, 0.01),
        )?;
        rec.log(
            paths::track(j, "normal_stress"),
            &LineStrips3D::new(t.normal_stress.iter().map(|b| [v3(b.base), v3(b.top)]))
                .with_colors(t.normal_stress.iter().map(|b| b.colour))
                .with_radii([0.015]),
        )?;
        match t.icr {
            Some(p) => rec.log(paths::track(j, "icr"), &point(p, colour::SIDES[j], 0.12))?,
            None => rec.log(paths::track(j, "icr"), &Clear::flat())?,
        }
    }
    let values = plots::values(&Readouts::new(model, sol), look);
    for (s, v) in plots::SERIES.iter().zip(values) {
        if let Some(v) = v {
            rec.log(s.path, &Scalars::single(v))?;
        }
    }
    Ok(o)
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
                .with_colors([colour::TRAJECTORY])
                .with_radii([0.05])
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
