//! The interactive sandbox (feature `gui`): an eframe app with the live model, its
//! controls, the 3D view, numbers and plots.
//!
//! The UI never changes the simulation: panels (`ui/*_ui.rs`, one file each, the widgets
//! they share in `ui/widgets.rs`) get a [`ui::Panel`] context, which lends them the [`Sim`]
//! read-only, and push [`Command`]s; [`App::run_logic`] (eframe's `App::logic`) applies
//! them between frames and lets time pass. Tests drive the app through the same queue
//! ([`App::push`]). View settings (overlay toggles, camera) are not simulation and the view
//! widgets change them directly. State (`sim`, `history`, `command`), files (`io`,
//! `scene_file`, `persist`), geometry (`pick`, `limits_chart`) and the platform glue
//! (`native`, `frame_log`) live beside `ui/`.

pub mod bands;
pub mod command;
pub mod compare;
pub mod frame_log;
pub mod ghost;
pub mod ground_edit;
pub mod history;
pub mod io;
pub mod limit_readout;
pub mod limits_chart;
pub mod messages;
mod native;
pub mod persist;
pub mod pick;
pub mod quit_after;
pub mod sandbox;
pub mod scene_file;
pub mod sim;
pub mod ui;
pub mod undo;

pub use command::{Command, Control, Mode, RATES};
pub use compare::Reference;
pub use native::{NoDisplay, RunError, run};
pub use sandbox::{App, ViewState};
pub use sim::{Convergence, LoadError, Sim};
pub use ui::banner_ui::not_converged_text;
pub use ui::explain_ui::EXPLAIN_TITLE;
pub use ui::help_ui::HELP_TITLE;
pub use ui::scene_ui::find_scenes;
