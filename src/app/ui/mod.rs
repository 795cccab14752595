//! The panels of the sandbox, one file each, and the widgets they share (`widgets.rs`).
//!
//! The rule the compiler checks: a panel gets a [`Panel`], never the `App`. Through it a
//! panel reads the simulation (`&Sim`, no way to change it), changes the view state (camera,
//! toggles, units: not simulation), the I/O state (the paths typed, the charts window) and
//! pushes [`Command`]s for the simulation and `IoCommand`s for files, which `App::run_logic`
//! applies between frames.

pub mod bands_ui;
pub mod banner_ui;
pub mod charts_ui;
pub mod compare_ui;
pub mod controls_ui;
pub mod correction;
pub mod explain_ui;
pub mod file_ui;
pub mod help_ui;
pub mod info_ui;
pub mod overlays_ui;
pub mod pick_ui;
pub mod plot_axes;
pub mod plots_ui;
pub mod profiles_ui;
pub mod radius_ui;
pub mod scene_ui;
pub mod soil_ui;
pub mod terrain_ui;
pub mod transport_ui;
pub mod vehicle_ui;
pub mod view_ui;
pub mod widgets;

use std::path::PathBuf;
use std::sync::Arc;

use super::command::Command;
use super::io::Io;
use super::sandbox::{DrawCache, ViewState};
use super::sim::Sim;
use crate::render::{DrawList, default_camera, frame};

/// What a panel may touch: the simulation read-only, the view state, the I/O state, and a
/// sink for commands.
pub struct Panel<'a> {
    /// The simulation, read-only.
    pub sim: &'a Sim,
    /// View settings (camera, toggles, units, windows, picking).
    pub view: &'a mut ViewState,
    /// Files: what was typed, the status, the charts; `Io::push` queues an `IoCommand`.
    pub io: &'a mut Io,
    /// Shipped scenes offered in the scene menu.
    pub scenes: &'a [PathBuf],
    /// The path typed into "open".
    pub open_text: &'a mut String,
    /// Whether the 3D view's GPU resources are installed.
    pub has_view: bool,
    /// The command queue (`Panel::push`).
    pub(crate) commands: &'a mut Vec<Command>,
    /// The app's cached draw list (`Panel::draw_list`).
    pub(crate) draw: &'a mut DrawCache,
    /// The pinned A/B reference (view state).
    pub reference: &'a mut Option<super::compare::Reference>,
    /// Steps that can be undone and redone.
    pub undo_depth: [usize; 2],
}

impl Panel<'_> {
    /// Queues a command for the next `run_logic`.
    pub fn push(&mut self, c: Command) {
        self.commands.push(c);
    }

    /// Queues several commands.
    pub fn extend(&mut self, cs: impl IntoIterator<Item = Command>) {
        self.commands.extend(cs);
    }

    /// Back to the default camera of the current view kind.
    pub fn reset_camera(&mut self) {
        let s = self.sim;
        self.view.camera = default_camera(s.model(), s.look(), s.solution(), self.view.top);
    }

    /// Moves the camera's target with the vehicle.
    pub fn follow(&mut self) {
        if self.view.follow {
            let s = self.sim;
            self.view.camera.target =
                crate::render::frame::follow_target(s.model(), s.look(), s.solution());
        }
    }

    /// The draw list of the current solution and toggles, with the A/B reference's ghost
    /// (rebuilt only when they change; keyed by the simulation's generation and revision;
    /// pinning or clearing the reference drops the cache).
    pub fn draw_list(&mut self) -> Arc<DrawList> {
        let s = self.sim;
        let fan = &self.io.bands;
        let key = (s.generation(), s.revision(), fan.on, fan.fan.received);
        if let Some((k, show, d)) = &*self.draw
            && *k == key
            && *show == self.view.show
        {
            return d.clone();
        }
        let mut d = frame(
            s.model(),
            s.look(),
            s.solution(),
            s.trail(),
            &self.view.show,
        );
        if let Some(r) = self.reference.as_ref() {
            super::ghost::add(&mut d, r);
        }
        if let Some(f) = fan.fan_for(s) {
            super::ghost::fan(&mut d, s.model(), &f.value.paths);
        }
        let d = Arc::new(d);
        *self.draw = Some((key, self.view.show.clone(), d.clone()));
        d
    }
}
