//! Settings kept between runs in eframe's storage (feature `persistence`): the view
//! settings (overlay toggles and scales, camera kind, follow, units), the simulation rate,
//! whether the "Limits" window is open, and the last scene file. Stored as JSON under
//! [`KEY`]; an unreadable or missing entry gives the defaults. The simulation itself is
//! not stored: the last scene is loaded again from its file.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::command::Command;
use super::sandbox::App;
use super::sim::{DEFAULT_SCENE_PATH, LoadError, Sim};
use crate::render::Show;
use crate::units::System;

/// The storage key of the settings.
pub const KEY: &str = "tracksteer.settings";

/// What is kept between runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Overlay toggles and scales.
    pub show: Show,
    /// Top view instead of the orbit camera.
    pub top: bool,
    /// The camera follows the vehicle.
    pub follow: bool,
    /// Units numbers are shown in.
    pub units: System,
    /// Requested simulated seconds per real second.
    pub rate: f64,
    /// The "Limits" window is open.
    pub charts_open: bool,
    /// The last scene file shown (absolute when it could be made so); `None` for the
    /// built-in default.
    pub last_scene: Option<PathBuf>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            show: Show::default(),
            top: false,
            follow: true,
            units: System::Si,
            rate: 1.0,
            charts_open: false,
            last_scene: None,
        }
    }
}

impl Settings {
    /// The settings of `app` now.
    #[must_use]
    pub fn of(app: &App) -> Self {
        let p = app.sim.scene_path();
        let last_scene = (p.as_os_str() != DEFAULT_SCENE_PATH || p.is_file())
            .then(|| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()));
        Self {
            show: app.view.show.clone(),
            top: app.view.top,
            follow: app.view.follow,
            units: app.view.units,
            rate: app.sim.transient().rate,
            charts_open: app.io.charts_open,
            last_scene,
        }
    }

    /// Gives `app` these settings: the view at once, the rate through the command queue
    /// (so that a stored rate that is no longer offered is refused with a warning).
    pub fn apply(&self, app: &mut App) {
        app.view.show = self.show.clone();
        app.view.follow = self.follow;
        app.view.units = self.units;
        app.io.charts_open = self.charts_open;
        if app.view.top != self.top {
            app.view.top = self.top;
            app.reset_camera();
        }
        if self.rate != app.sim.transient().rate {
            app.push(Command::SetRate(self.rate));
        }
    }

    /// The scene to open when none is given: the last one if it still loads, else the
    /// built-in default with a warning saying why the last one was not opened.
    ///
    /// # Errors
    /// Only if the built-in scene does not load (a test checks that it does).
    pub fn start_scene(settings: Option<&Self>) -> Result<Sim, LoadError> {
        let Some(last) = settings.and_then(|s| s.last_scene.as_deref()) else {
            return Sim::default_scene();
        };
        match Sim::load(last) {
            Ok(s) => Ok(s),
            Err(e) => {
                let mut s = Sim::default_scene()?;
                s.warn(format!(
                    "the last scene, {}, was not opened (the built-in default is shown): {e}",
                    last.display()
                ));
                Ok(s)
            }
        }
    }

    /// As stored.
    #[must_use]
    pub fn to_text(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// From stored text; unreadable text gives `None`.
    #[must_use]
    pub fn from_text(text: &str) -> Option<Self> {
        serde_json::from_str(text).ok()
    }

    /// Read from eframe's storage.
    #[must_use]
    pub fn load(storage: &dyn eframe::Storage) -> Option<Self> {
        storage.get_string(KEY).as_deref().and_then(Self::from_text)
    }

    /// Written to eframe's storage.
    pub fn store(&self, storage: &mut dyn eframe::Storage) {
        storage.set_string(KEY, self.to_text());
    }
}
