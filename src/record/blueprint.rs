//! The default layout sent with a recording: the 3D view beside a grid of plots, the scene
//! text below them, the time panel on the recording's timeline.

use rerun::blueprint::{
    Blueprint, ContainerLike, Grid, Horizontal, Spatial3DView, TextDocumentView, TimePanel,
    TimeSeriesView, Vertical,
};

use super::paths;

/// The plots of the grid: title and the origin of their entities.
const PLOTS: [(&str, &str); 9] = [
    ("speed", "plots/speed"),
    ("lateral acceleration", "plots/lateral_accel"),
    ("power", "plots/power"),
    ("turning radius", "plots/radius"),
    ("pivot offset", "plots/pivot_offset"),
    ("xi", "plots/xi"),
    ("steering ratio", "plots/steering_ratio"),
    ("track speeds", "plots/track_speed"),
    ("slip speeds", "plots/slip_speed"),
];

/// The layout for a recording whose timeline is `timeline`.
#[must_use]
pub fn layout(timeline: &str) -> Blueprint {
    let plots: Vec<ContainerLike> = PLOTS
        .iter()
        .map(|(name, origin)| TimeSeriesView::new(*name).with_origin(*origin).into())
        .collect();
    let right = Vertical::new([
        Grid::new(plots).with_grid_columns(3).into(),
        TextDocumentView::new("scene")
            .with_origin(paths::INFO_SCENE)
            .into(),
    ])
    .with_row_shares([3.0, 1.0]);
    let root = Horizontal::new([
        Spatial3DView::new("vehicle")
            .with_origin(paths::WORLD)
            .into(),
        right.into(),
    ])
    .with_column_shares([3.0, 2.0]);
    Blueprint::new(root).with_time_panel(TimePanel::new().with_timeline(timeline))
}
