//! The default layouts sent with a recording, built from the blueprint archetypes of the
//! Rerun SDK (`ViewBlueprint`, `ContainerBlueprint`, `ViewportBlueprint`, `ViewContents`,
//! `EyeControls3D`, `PlotLegend`, `TimePanelBlueprint`) logged to a blueprint stream in
//! memory and sent into the recording with `send_blueprint` (the SDK's typed builder cannot
//! set a 3D view's eye).
//!
//! A layout has a fixed identity (`Layout::id`): sending it again (at the end of a run,
//! with the path's bounds) re-logs the same views at a later blueprint time, so the viewer
//! shows the last one sent; a killed run keeps the first.

use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, EyeControls3D, PanelBlueprint, PlotLegend, ScalarAxis, TimePanelBlueprint,
    ViewBlueprint, ViewContents, ViewportBlueprint,
};
use rerun::external::re_sdk_types::blueprint::components::{
    AutoLayout, AutoViews, ColumnShare, ContainerKind, Corner2D, Eye3DKind, GridColumns,
    IncludedContent, PanelState, QueryExpression, RootContainer, RowShare, TimelineName, ViewClass,
};
use rerun::{AsComponents, RecordingStream, RecordingStreamBuilder, SerializedComponentBatch};
use std::fmt::Write as _;

use super::{APP_ID, RecordError, paths};

/// A view or a container of the layout.
pub enum Node {
    /// A view.
    View(View),
    /// A container of views and containers.
    Container(Container),
}

/// A view: its class (`3D`, `2D`, `TimeSeries`, `TextDocument`, `TextLog`), title, origin,
/// contents and properties.
pub struct View {
    class: &'static str,
    name: String,
    origin: String,
    contents: Vec<String>,
    properties: Vec<(&'static str, Vec<SerializedComponentBatch>)>,
}

impl View {
    /// A view of `class` titled `name` showing everything under `origin`.
    #[must_use]
    pub fn new(class: &'static str, name: impl Into<String>, origin: impl Into<String>) -> Self {
        Self {
            class,
            name: name.into(),
            origin: origin.into(),
            contents: vec!["$origin/**".into()],
            properties: Vec::new(),
        }
    }

    /// The view without the entity at `path` (and its children): a `- path/**` query.
    #[must_use]
    pub fn excluding(mut self, path: &str) -> Self {
        self.contents.push(format!("- {path}/**"));
        self
    }

    /// The view's query expressions, in order (`$origin/**` first).
    #[must_use]
    pub fn contents(&self) -> &[String] {
        &self.contents
    }

    /// A property archetype of the view, logged at `view/<id>/<name>`.
    #[must_use]
    pub fn with_property(mut self, name: &'static str, archetype: &dyn AsComponents) -> Self {
        self.properties
            .push((name, archetype.as_serialized_batches()));
        self
    }

    /// A time-series plot; `legend` shows the series' names in its top-left corner.
    #[must_use]
    pub fn plot(name: impl Into<String>, origin: impl Into<String>, legend: bool) -> Self {
        let legend = PlotLegend::new()
            .with_corner(Corner2D::LeftTop)
            .with_visible(legend);
        Self::new("TimeSeries", name, origin).with_property("PlotLegend", &legend)
    }

    /// The plot with its value axis over `range` (`[low, high]`, in the plot's unit)
    /// instead of the viewer's fit to the data (zooming stays free).
    #[must_use]
    pub fn with_value_range(self, range: [f64; 2]) -> Self {
        let axis =
            ScalarAxis::new().with_range(rerun::components::Range1D::new(range[0], range[1]));
        self.with_property("ScalarAxis", &axis)
    }

    /// A 3D view of `world` whose eye is `eye`.
    #[must_use]
    pub fn spatial3d(name: impl Into<String>, eye: &Eye) -> Self {
        Self::new("3D", name, paths::WORLD).with_property("EyeControls3D", &eye.archetype())
    }

    /// The view's title.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// A container: horizontal, vertical, grid or tabs.
pub struct Container {
    kind: ContainerKind,
    name: Option<String>,
    children: Vec<Node>,
    shares: Option<Vec<f32>>,
    grid_columns: Option<u32>,
}

impl Container {
    fn new(kind: ContainerKind, children: Vec<Node>) -> Self {
        Self {
            kind,
            name: None,
            children,
            shares: None,
            grid_columns: None,
        }
    }

    /// Children side by side, with their width shares.
    #[must_use]
    pub fn horizontal(children: Vec<Node>, shares: &[f32]) -> Self {
        Self {
            shares: Some(shares.to_vec()),
            ..Self::new(ContainerKind::Horizontal, children)
        }
    }

    /// Children one above the other, with their height shares.
    #[must_use]
    pub fn vertical(children: Vec<Node>, shares: &[f32]) -> Self {
        Self {
            shares: Some(shares.to_vec()),
            ..Self::new(ContainerKind::Vertical, children)
        }
    }

    /// Children in a grid of `columns` columns.
    #[must_use]
    pub fn grid(name: &str, children: Vec<Node>, columns: u32) -> Self {
        Self {
            name: Some(name.into()),
            grid_columns: Some(columns),
            ..Self::new(ContainerKind::Grid, children)
        }
    }

    /// Children as tabs (the first one shown).
    #[must_use]
    pub fn tabs(children: Vec<Node>) -> Self {
        Self::new(ContainerKind::Tabs, children)
    }

    /// Every view inside, depth first in layout order.
    #[must_use]
    pub fn views(&self) -> Vec<&View> {
        let mut out = Vec::new();
        for c in &self.children {
            match c {
                Node::View(v) => out.push(v),
                Node::Container(c) => out.extend(c.views()),
            }
        }
        out
    }
}

impl From<View> for Node {
    fn from(v: View) -> Self {
        Self::View(v)
    }
}

impl From<Container> for Node {
    fn from(c: Container) -> Self {
        Self::Container(c)
    }
}

/// The eye of a 3D view: orbiting `look_target` from `position` with `up` as its up-axis,
/// following `tracking` when given.
#[derive(Clone, Debug, PartialEq)]
pub struct Eye {
    /// Where the eye is, world m.
    pub position: [f64; 3],
    /// What it looks at (and orbits), world m.
    pub look_target: [f64; 3],
    /// Its up-axis in world space.
    pub up: [f64; 3],
    /// The entity it follows.
    pub tracking: Option<&'static str>,
}

fn f32x3(a: [f64; 3]) -> [f32; 3] {
    [a[0] as f32, a[1] as f32, a[2] as f32]
}

impl Eye {
    fn archetype(&self) -> EyeControls3D {
        let mut e = EyeControls3D::new()
            .with_kind(Eye3DKind::Orbital)
            .with_position(f32x3(self.position))
            .with_look_target(f32x3(self.look_target))
            .with_eye_up(f32x3(self.up));
        if let Some(t) = self.tracking {
            e = e.with_tracking_entity(t);
        }
        e
    }

    /// Behind and to the right of a vehicle at `target` heading `psi` (rad), `distance` m
    /// away and 30 degrees above the ground, following the hull.
    #[must_use]
    pub fn follow(target: [f64; 3], psi: f64, distance: f64) -> Self {
        // 20 degrees to the right of straight behind, 30 degrees up.
        let bearing = psi + std::f64::consts::PI + 20f64.to_radians();
        let (el_s, el_c) = 30f64.to_radians().sin_cos();
        let (b_s, b_c) = bearing.sin_cos();
        Self {
            position: [
                target[0] + distance * el_c * b_c,
                target[1] + distance * el_c * b_s,
                target[2] + distance * el_s,
            ],
            look_target: target,
            up: [0.0, 0.0, 1.0],
            tracking: Some(paths::HULL),
        }
    }

    /// Straight down onto the rectangle `min`..`max` (world x, y, m; at least
    /// `min_half` m about its centre shown), x to the right, y up the screen.
    #[must_use]
    pub fn top(min: [f64; 2], max: [f64; 2], min_half: f64) -> Self {
        let c = [0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1])];
        let half = (0.5 * (max[0] - min[0]))
            .max(0.5 * (max[1] - min[1]))
            .max(min_half);
        // The viewer's vertical field of view is about 55 degrees: a height of 2.2 times the
        // half-extent shows it with a margin.
        Self {
            position: [c[0], c[1], 2.2 * half],
            look_target: [c[0], c[1], 0.0],
            up: [0.0, 1.0, 0.0],
            tracking: None,
        }
    }
}

/// A whole layout: the root container and the timeline shown in the time panel (none:
/// the time panel collapsed, for recordings that are all static).
pub struct Layout {
    root: Container,
    timeline: Option<String>,
    id: u64,
}

/// A UUID-formatted identifier made of `base` and `n` (views and containers are found by
/// their UUID paths).
fn uuid(base: u64, n: u64) -> [u8; 16] {
    let mut b = [0u8; 16];
    b[..8].copy_from_slice(&base.to_be_bytes());
    b[8..].copy_from_slice(&n.to_be_bytes());
    // Version 4, variant 1 bits, so every reader takes it for a UUID.
    b[6] = (b[6] & 0x0f) | 0x40;
    b[8] = (b[8] & 0x3f) | 0x80;
    b
}

fn uuid_text(b: [u8; 16]) -> String {
    let mut h = String::with_capacity(32);
    for x in b {
        _ = write!(h, "{x:02x}");
    }
    format!(
        "{}-{}-{}-{}-{}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// A fresh identity for a layout (time and process based; only needs to differ between
/// the layouts one viewer sees).
fn fresh_id() -> u64 {
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let t = t as u64;
    t ^ (u64::from(std::process::id()) << 40)
}

impl Layout {
    /// A layout of `root` with the time panel on `timeline` (`None`: collapsed).
    #[must_use]
    pub fn new(root: Container, timeline: Option<&str>) -> Self {
        Self {
            root,
            timeline: timeline.map(str::to_owned),
            id: fresh_id(),
        }
    }

    /// The same layout (same identity) with another root, to be sent again.
    #[must_use]
    pub fn replaced(&self, root: Container) -> Self {
        Self {
            root,
            timeline: self.timeline.clone(),
            id: self.id,
        }
    }

    /// The blueprint messages of the layout at blueprint time `revision`.
    fn messages(&self, revision: i64) -> Result<Vec<LogMsg>, RecordError> {
        let (bp, storage) = RecordingStreamBuilder::new(APP_ID)
            .recording_id(format!("tracksteer-layout-{:016x}", self.id))
            .blueprint()
            .memory()
            .map_err(RecordError::Log)?;
        bp.set_time_sequence("blueprint", revision);
        let mut counter = 0;
        let root = log_container(&bp, &self.root, self.id, &mut counter)?;
        bp.log(
            "viewport",
            &ViewportBlueprint::new()
                .with_root_container(RootContainer(uuid(self.id, root).into()))
                .with_auto_layout(AutoLayout(false.into()))
                .with_auto_views(AutoViews(false.into())),
        )?;
        let panel = match &self.timeline {
            Some(t) => TimePanelBlueprint::new()
                .with_state(PanelState::Expanded)
                .with_timeline(TimelineName(t.clone().into())),
            None => TimePanelBlueprint::new().with_state(PanelState::Collapsed),
        };
        bp.log("time_panel", &panel)?;
        // The side panels collapsed: the views get the window (the viewer's menu opens them).
        for p in ["blueprint_panel", "selection_panel"] {
            bp.log(p, &PanelBlueprint::new().with_state(PanelState::Collapsed))?;
        }
        bp.flush_blocking()?;
        Ok(storage.take())
    }

    /// Sends the layout into `rec` at blueprint time `revision` (0 for the first, later
    /// ones replace it) and makes it the active and default layout.
    ///
    /// # Errors
    /// [`RecordError::Log`] when the blueprint cannot be built.
    pub fn send(&self, rec: &RecordingStream, revision: i64) -> Result<(), RecordError> {
        let msgs = self.messages(revision)?;
        let Some(id) = msgs.first().map(|m| m.store_id().clone()) else {
            return Ok(());
        };
        rec.send_blueprint(
            msgs,
            BlueprintActivationCommand {
                blueprint_id: id,
                make_active: true,
                make_default: true,
            },
        );
        Ok(())
    }
}

fn log_view(bp: &RecordingStream, v: &View, path: &str) -> Result<(), RecordError> {
    bp.log(
        format!("{path}/ViewContents"),
        &ViewContents::new(v.contents.iter().map(|q| QueryExpression(q.clone().into()))),
    )?;
    bp.log(
        path,
        &ViewBlueprint::new(ViewClass(v.class.into()))
            .with_display_name(v.name.clone())
            .with_space_origin(v.origin.clone()),
    )?;
    for (name, batches) in &v.properties {
        bp.log_serialized_batches(format!("{path}/{name}"), false, batches.iter().cloned())?;
    }
    Ok(())
}

/// Logs `c` and everything in it; returns its number (its UUID is `uuid(base, number)`).
fn log_container(
    bp: &RecordingStream,
    c: &Container,
    base: u64,
    counter: &mut u64,
) -> Result<u64, RecordError> {
    let me = *counter;
    *counter += 1;
    let mut contents = Vec::new();
    for child in &c.children {
        let n = match child {
            Node::View(v) => {
                let n = *counter;
                *counter += 1;
                log_view(bp, v, &format!("view/{}", uuid_text(uuid(base, n))))?;
                contents.push(format!("view/{}", uuid_text(uuid(base, n))));
                continue;
            }
            Node::Container(k) => log_container(bp, k, base, counter)?,
        };
        contents.push(format!("container/{}", uuid_text(uuid(base, n))));
    }
    let mut arch = ContainerBlueprint::new(c.kind)
        .with_contents(contents.into_iter().map(IncludedContent::from));
    if let Some(name) = &c.name {
        arch = arch.with_display_name(name.clone());
    }
    if let Some(s) = &c.shares {
        match c.kind {
            ContainerKind::Horizontal => {
                arch = arch.with_col_shares(s.iter().map(|&x| ColumnShare(x.into())));
            }
            _ => arch = arch.with_row_shares(s.iter().map(|&x| RowShare(x.into()))),
        }
    }
    if let Some(k) = c.grid_columns {
        arch = arch.with_grid_columns(GridColumns(k.into()));
    }
    bp.log(format!("container/{}", uuid_text(uuid(base, me))), &arch)?;
    Ok(me)
}

/// A tab of plots: its name and its plots (title, origin, legend shown).
pub type PlotTab = (&'static str, Vec<(&'static str, &'static str, bool)>);

/// The layout of a vehicle recording: on the left the 3D view following the hull above
/// a top view framing `top`; on the right the plots in tabs of two columns above the
/// text panels (summary and scales, events, scene).
#[must_use]
pub fn vehicle(
    follow: &Eye,
    top: &Eye,
    tabs: &[PlotTab],
    range: &dyn Fn(&str) -> Option<[f64; 2]>,
) -> Container {
    let plot_tabs: Vec<Node> = tabs
        .iter()
        .map(|(name, plots)| {
            let views = plots
                .iter()
                .map(|(title, origin, legend)| {
                    let v = View::plot(*title, *origin, *legend);
                    match range(origin) {
                        Some(r) => v.with_value_range(r).into(),
                        None => v.into(),
                    }
                })
                .collect();
            Container::grid(name, views, 2).into()
        })
        .collect();
    let texts = Container::tabs(vec![
        View::new("TextDocument", "summary and scales", paths::INFO_SUMMARY).into(),
        View::new("TextLog", "events", paths::EVENTS).into(),
        View::new("TextDocument", "scene", paths::INFO_SCENE).into(),
        View::new("TextDocument", "program", paths::INFO_PROGRAM).into(),
    ]);
    let left = Container::vertical(
        vec![
            View::spatial3d("vehicle (follows the hull)", follow).into(),
            // The labels crowd at the path's scale: the view following the hull has them.
            View::spatial3d("top view (the path)", top)
                .excluding(paths::LABELS)
                .into(),
        ],
        &[3.0, 2.0],
    );
    let right = Container::vertical(
        vec![Container::tabs(plot_tabs).into(), texts.into()],
        &[3.0, 1.4],
    );
    Container::horizontal(vec![left.into(), right.into()], &[1.2, 1.0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_top_view_leaves_the_labels_to_the_view_that_follows_the_hull() {
        let eye = Eye::follow([0.0; 3], 0.0, 10.0);
        let top = Eye::top([-5.0, -5.0], [5.0, 5.0], 5.0);
        let layout = vehicle(&eye, &top, &[], &|_| None);
        let views = layout.views();
        let find = |name: &str| {
            views
                .iter()
                .find(|v| v.name().starts_with(name))
                .unwrap_or_else(|| panic!("a view named {name}"))
        };
        let without = format!("- {}/**", paths::LABELS);
        assert!(find("top view").contents().contains(&without));
        assert!(!find("vehicle").contents().contains(&without));
        assert_eq!(find("vehicle").contents()[0], "$origin/**");
    }
}
