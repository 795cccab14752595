//! The app: the simulation, the view settings and the command queue. `run_logic` applies
//! the queued commands and lets time pass (eframe's `App::logic`); `show` draws the panels
//! (eframe's `App::ui`), which only read the simulation and push commands.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use super::command::{Command, Mode};
use super::sim::Sim;
use crate::render::{Camera, DrawList, Show, default_camera, frame};

/// What is looked at and how; changed directly by the view's widgets (it is not part of
/// the simulation).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewState {
    /// Overlay toggles and scales.
    pub show: Show,
    /// The camera.
    pub camera: Camera,
    /// Top view (orthographic) instead of the orbit camera.
    pub top: bool,
    /// The camera follows the vehicle.
    pub follow: bool,
    /// Units every number is shown in (the simulation is SI).
    pub units: crate::units::System,
    /// The help window (F1) is open.
    pub help: bool,
    /// The "what am I looking at" window (F2) is open.
    pub explain: bool,
    /// Picking: the hovered point and the pinned pick.
    pub pick: super::pick_ui::PickState,
}

/// The sandbox.
pub struct App {
    /// The simulation (changed only through commands and time).
    pub sim: Sim,
    /// View settings.
    pub view: ViewState,
    queue: Vec<Command>,
    /// Shipped scenes offered in the scene menu.
    pub scenes: Vec<PathBuf>,
    /// The path typed into "open".
    pub open_text: String,
    /// Whether the 3D view's GPU resources are installed.
    pub has_view: bool,
    draw: Option<(u64, Show, Arc<DrawList>)>,
    last_logic: Option<(Instant, f64)>,
    /// Files: save as, reload on change, recording, screenshots, the limits charts.
    pub io: super::io::Io,
}

impl App {
    /// An app showing `sim`; `has_view` when `ViewResources` were installed into the
    /// render state (otherwise the 3D view says it cannot draw).
    #[must_use]
    pub fn new(sim: Sim, scenes: Vec<PathBuf>, has_view: bool) -> Self {
        let camera = default_camera(&sim.model, &sim.look, &sim.solution, false);
        Self {
            sim,
            view: ViewState {
                show: Show::default(),
                camera,
                top: false,
                follow: true,
                units: crate::units::System::Si,
                help: false,
                explain: false,
                pick: super::pick_ui::PickState::default(),
            },
            queue: Vec::new(),
            scenes,
            open_text: String::new(),
            has_view,
            draw: None,
            last_logic: None,
            io: super::io::Io::default(),
        }
    }

    /// Queues a command for the next `run_logic`.
    pub fn push(&mut self, c: Command) {
        self.queue.push(c);
    }

    /// The queue, for the panels.
    pub(crate) fn queue(&mut self) -> &mut Vec<Command> {
        &mut self.queue
    }

    /// Applies the queued commands, then lets the frame's time pass (eframe's `logic`).
    pub fn run_logic(&mut self, ctx: &egui::Context) {
        let scene_before = self.sim.scene_path.clone();
        for c in std::mem::take(&mut self.queue) {
            let switches_camera = matches!(c, Command::LoadScene(_) | Command::LoadDefaultScene);
            self.sim.apply(c);
            if switches_camera || self.sim.scene_path != scene_before {
                self.reset_camera();
                // A new `Sim` counts revisions from 0 again: the cached drawing is stale.
                self.draw = None;
            }
        }
        let dt = f64::from(ctx.input(|i| i.unstable_dt));
        self.sim.tick(dt);
        self.measure_rate();
        self.run_io(ctx);
        if self.sim.mode == Mode::Transient && self.sim.transient.playing {
            ctx.request_repaint();
        }
    }

    fn measure_rate(&mut self) {
        let now = Instant::now();
        let t = self.sim.time();
        if !(self.sim.mode == Mode::Transient && self.sim.transient.playing) {
            self.last_logic = None;
            return;
        }
        if let Some((then, t0)) = self.last_logic {
            let wall = now.duration_since(then).as_secs_f64();
            if wall > 1e-4 {
                let r = (t - t0) / wall;
                let a = &mut self.sim.transient.achieved_rate;
                *a = Some(a.map_or(r, |old| 0.9 * old + 0.1 * r));
            }
        }
        self.last_logic = Some((now, t));
    }

    /// Back to the default camera of the current view kind.
    pub fn reset_camera(&mut self) {
        self.view.camera = default_camera(
            &self.sim.model,
            &self.sim.look,
            &self.sim.solution,
            self.view.top,
        );
    }

    /// The draw list of the current solution and toggles (rebuilt only when they change).
    pub fn draw_list(&mut self) -> Arc<DrawList> {
        if let Some((rev, show, d)) = &self.draw
            && *rev == self.sim.revision
            && *show == self.view.show
        {
            return d.clone();
        }
        let s = &self.sim;
        let d = Arc::new(frame(
            &s.model,
            &s.look,
            &s.solution,
            &s.trail,
            &self.view.show,
        ));
        self.draw = Some((s.revision, self.view.show.clone(), d.clone()));
        d
    }

    /// Moves the camera's target with the vehicle.
    pub fn follow(&mut self) {
        if self.view.follow {
            let s = &self.sim;
            self.view.camera.target =
                default_camera(&s.model, &s.look, &s.solution, self.view.top).target;
        }
    }

    /// Draws every panel (eframe's `ui`).
    pub fn show(&mut self, ui: &mut egui::Ui) {
        super::overlays_ui::hotkeys(ui.ctx(), self);
        egui::Panel::top("top").show(ui, |ui| {
            super::scene_ui::scene_ui(ui, self);
            super::file_ui::file_ui(ui, self);
            super::help_ui::top_bar_ui(ui, self);
            super::banner_ui::banner_ui(ui, self);
        });
        egui::Panel::left("controls")
            .default_size(290.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    super::controls_ui::controls_ui(ui, self);
                    ui.separator();
                    super::transport_ui::transport_ui(ui, self);
                    ui.separator();
                    super::overlays_ui::overlays_ui(ui, self);
                    ui.separator();
                    egui::CollapsingHeader::new("Soil")
                        .show(ui, |ui| super::soil_ui::soil_ui(ui, self));
                    egui::CollapsingHeader::new("Vehicle")
                        .show(ui, |ui| super::vehicle_ui::vehicle_ui(ui, self));
                    egui::CollapsingHeader::new("Solver options")
                        .show(ui, |ui| super::vehicle_ui::options_ui(ui, self));
                });
            });
        egui::Panel::right("info")
            .default_size(270.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    super::info_ui::info_ui(ui, self);
                    super::pick_ui::pinned_ui(ui, self);
                });
            });
        if self.sim.mode == Mode::Transient {
            egui::Panel::bottom("plots")
                .default_size(200.0)
                .show(ui, |ui| super::plots_ui::plots_ui(ui, self));
        }
        egui::CentralPanel::no_frame().show(ui, |ui| super::view_ui::view_ui(ui, self));
        super::charts_ui::charts_window(ui.ctx(), self);
        super::help_ui::help_window(ui.ctx(), self);
        super::explain_ui::explain_window(ui.ctx(), self);
    }
}

impl eframe::App for App {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        self.run_logic(ctx);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        super::persist::Settings::of(self).store(storage);
    }
}
