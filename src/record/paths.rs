//! The entity-path tree of a recording (documented in docs/guide/recordings.md, "Entity paths").

use crate::model::Side;

/// View coordinates (z up) and the root of the 3D view.
pub const WORLD: &str = "world";
/// The ground plane (static box, tilted by the slope).
pub const GROUND_PLANE: &str = "world/ground/plane";
/// The ground grid (static line strips; its spacing is the scale).
pub const GROUND_GRID: &str = "world/ground/grid";
/// The terrain (docs/model.md section 14): the height grid as a static mesh coloured by
/// soil, or the soil patches as a sheet over the plane.
pub const TERRAIN: &str = "world/ground/terrain";
/// The terrain's contour lines (static line strips).
pub const TERRAIN_CONTOURS: &str = "world/ground/terrain/contours";
/// The edges of the soil patches (static line strips).
pub const PATCH_EDGES: &str = "world/ground/terrain/patch_edges";
/// The soil under each track now (a text document per step, on a terrain).
pub const INFO_SOILS: &str = "info/soils";
/// The up-slope direction (an arrow per step beside the vehicle; sloping ground only).
pub const UP_SLOPE: &str = "world/ground/up_slope";
/// The fine (1 m) ground grid about the vehicle (line strips, logged when the vehicle has
/// moved on by a metre).
pub const FINE_GRID: &str = "world/ground/fine_grid";
/// The hull: a `Transform3D` per step and a static mesh in its own frame (the origin of
/// the view that follows the hull).
pub const HULL: &str = "world/vehicle/hull";
/// The hull's edges (static line strips in the hull's frame).
pub const HULL_EDGES: &str = "world/vehicle/hull/edges";
/// The ground scale bar: striped quads (a mesh) behind the right track.
pub const SCALE_BAR: &str = "world/vehicle/scale_bar";
/// The centre of gravity.
pub const CG: &str = "world/vehicle/cg";
/// The hull's instantaneous centre of rotation.
pub const HULL_ICR: &str = "world/vehicle/icr";
/// The pivot offset, a segment from the CG's foot.
pub const PIVOT_OFFSET: &str = "world/vehicle/pivot_offset";
/// The drawing's labels (CG, turn centre, slip poles, pivot, `P`, `R`, no-slip centre),
/// as points with their text, from `overlay::labels` (as in the view and `render`).
/// Each label's point is where it is drawn at the follow view's default eye (moved off its
/// anchor when labels would overlap; see [`LABEL_LEADERS`]).
pub const LABELS: &str = "world/vehicle/labels";
/// The labels' anchors (the points they name), as unlabelled points.
pub const LABEL_ANCHORS: &str = "world/vehicle/labels/anchors";
/// Leader lines from each moved label to its anchor.
pub const LABEL_LEADERS: &str = "world/vehicle/labels/leaders";
/// The dimension lines of the pivot offset `P` and of the turn radius `R`.
pub const DIMENSIONS: &str = "world/vehicle/dimensions";
/// The kinematic (no-slip) turn circle, a ghost beside the actual path.
pub const KINEMATIC: &str = "world/vehicle/kinematic_turn";
/// The CG paths of the samples of `record --samples` (faint lines).
pub const SAMPLE_PATHS: &str = "world/uncertainty/paths";
/// The CG path completed so far (parts of [`TRAJECTORY_PART_POINTS`] points).
pub const TRAJECTORY: &str = "world/trajectory";
/// Points per completed trajectory part; the growing head holds fewer.
pub const TRAJECTORY_PART_POINTS: usize = 100;
/// The scene as TOML text.
pub const INFO_SCENE: &str = "info/scene";
/// Program, version and command line.
pub const INFO_PROGRAM: &str = "info/program";
/// The speed limit found by a sweep.
pub const INFO_LIMIT: &str = "info/speed_limit";
/// The run's summary and the drawing scales (the text panel of the layout).
pub const INFO_SUMMARY: &str = "info/summary";
/// The steady state's table (a steady recording).
pub const INFO_STATE: &str = "info/state";
/// Events on the timeline (a text log): locking, reversing, lift-off, crossing, rejected
/// steps, tripped criteria.
pub const EVENTS: &str = "events";
/// One lap of a steady turn (a closed line strip, static).
pub const STEADY_CIRCLE: &str = "world/trajectory/steady_lap";

/// Timeline of a transient run or a steady state: simulated time, s.
pub const SIM_TIME: &str = "sim_time";
/// Timeline of a speed-limit sweep: the index of the step (a sequence; the speed of each
/// step is the series `plots/speed`).
pub const SWEEP_STEP: &str = "sweep_step";

/// `world/vehicle/tracks/<side>/<what>`: `belt`, `slip`, `shear`, `normal_stress`, `icr`.
#[must_use]
pub fn track(side: Side, what: &str) -> String {
    format!("world/vehicle/tracks/{}/{what}", side.name())
}

/// `world/trajectory/<k>`: a completed part, or `head` for the growing one.
#[must_use]
pub fn trajectory_part(k: usize) -> String {
    format!("{TRAJECTORY}/part_{k:04}")
}

/// The growing end of the CG path.
#[must_use]
pub fn trajectory_head() -> String {
    format!("{TRAJECTORY}/head")
}
