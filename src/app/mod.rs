//! The interactive sandbox (feature `gui`): an eframe app with the live model, its
//! controls, the 3D view, numbers and plots.
//!
//! The UI never changes the simulation: panels (`*_ui`, one file each) read [`Sim`] and push
//! [`Command`]s; [`App::run_logic`] (eframe's `App::logic`) applies them between frames and
//! lets time pass. Tests drive the app through the same queue ([`App::push`]). View
//! settings (overlay toggles, camera) are not simulation and the view widgets change them
//! directly.

mod banner_ui;
mod charts_ui;
pub mod command;
mod controls_ui;
mod explain_ui;
mod file_ui;
pub mod frame_log;
mod help_ui;
pub mod history;
mod info_ui;
pub mod io;
pub mod limits_chart;
mod native;
mod overlays_ui;
pub mod param_ui;
pub mod persist;
pub mod pick;
mod pick_ui;
mod plots_ui;
mod radius_ui;
pub mod sandbox;
pub mod scene_file;
mod scene_ui;
pub mod sim;
mod soil_ui;
mod transport_ui;
pub mod units_ui;
mod vehicle_ui;
mod view_ui;

pub use banner_ui::not_converged_text;
pub use command::{Command, Control, Mode, RATES};
pub use explain_ui::EXPLAIN_TITLE;
pub use help_ui::HELP_TITLE;
pub use native::{NoDisplay, run};
pub use sandbox::{App, ViewState};
pub use scene_ui::find_scenes;
pub use sim::{Convergence, LoadError, Sim};
