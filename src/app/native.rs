//! Opening the sandbox's window (eframe with the wgpu renderer).

use std::path::Path;

use super::persist::Settings;
use super::sandbox::App;
use super::sim::{LoadError, Sim};
use super::ui::scene_ui::find_scenes;
use crate::render::egui_view::ViewResources;

/// Environment variable that sets the 3D view's MSAA samples (1 or 4; default 4 on a GPU,
/// 1 on a software rasteriser).
pub const MSAA_VAR: &str = "TRACKSTEER_MSAA";

/// The window icon, `assets/icon.png` (256 x 256), drawn by `python3 assets/make_icon.py`.
pub const ICON_PNG: &[u8] = include_bytes!("../../assets/icon.png");

/// The window icon decoded; `None` (the platform's default icon) if it does not decode.
#[must_use]
pub fn icon() -> Option<egui::IconData> {
    eframe::icon_data::from_png_bytes(ICON_PNG).ok()
}

/// There is no display to open a window on.
#[derive(Debug, thiserror::Error)]
#[error(
    "{reason}. The sandbox needs a window; without a display, `tracksteer render <scene.toml> -o frame.png` draws the 3D view to a PNG and `tracksteer simulate <scene.toml>` prints a run"
)]
pub struct NoDisplay {
    /// Why.
    pub reason: String,
}

/// Why the sandbox did not run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// No window can be opened.
    #[error(transparent)]
    NoDisplay(#[from] NoDisplay),
    /// The scene given does not load.
    #[error(transparent)]
    Scene(#[from] LoadError),
    /// An environment variable of the sandbox's has a value it cannot take.
    #[error("{0}")]
    Environment(String),
}

fn display_present() -> bool {
    if cfg!(target_os = "linux") || cfg!(target_os = "freebsd") {
        let set = |v: &str| std::env::var_os(v).is_some_and(|s| !s.is_empty());
        set("DISPLAY") || set("WAYLAND_DISPLAY")
    } else {
        true
    }
}

/// Opens the sandbox on `scene` (a file) or the built-in default scene, and runs until the
/// window closes.
///
/// # Errors
/// [`NoDisplay`] when no window can be opened; the scene's error when it does not load.
pub fn run(scene: Option<&Path>) -> Result<(), RunError> {
    if !display_present() {
        return Err(NoDisplay {
            reason: "no display: neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        }
        .into());
    }
    // A scene given on the command line must load (before a window opens); without one,
    // the last scene of the previous run (eframe storage) if it still loads, else the
    // built-in default.
    let given = scene.map(Sim::load).transpose()?;
    let quit_after = super::quit_after::frames_requested().map_err(RunError::Environment)?;
    let scenes = find_scenes(scene);
    let mut viewport = egui::ViewportBuilder::default()
        .with_title("tracksteer sandbox")
        .with_inner_size([1280.0, 720.0]);
    if let Some(icon) = icon() {
        viewport = viewport.with_icon(icon);
    }
    let options = eframe::NativeOptions {
        viewport,
        ..Default::default()
    };
    eframe::run_native(
        "tracksteer",
        options,
        Box::new(move |cc| {
            let has_view = cc.wgpu_render_state.as_ref().is_some_and(|s| {
                let requested = std::env::var(MSAA_VAR)
                    .ok()
                    .and_then(|v| v.trim().parse().ok());
                let samples = crate::render::target::view_samples_for(&s.adapter, requested);
                ViewResources::install_with_samples(s, samples);
                true
            });
            let settings = cc.storage.and_then(Settings::load);
            let sim = match given {
                Some(s) => s,
                None => Settings::start_scene(settings.as_ref())?,
            };
            let what = format!(
                "{} (3D view {})",
                sim.scene_name(),
                if has_view {
                    "drawn"
                } else {
                    "without a renderer"
                }
            );
            let mut app = App::new(sim, scenes, has_view);
            if let Some(s) = &settings {
                s.apply(&mut app);
            }
            let app = super::frame_log::wrap(app);
            Ok(match quit_after {
                Some(n) => super::quit_after::wrap(app, n, what),
                None => app,
            })
        }),
    )
    .map_err(|e| {
        NoDisplay {
            reason: format!("cannot open a window: {e}"),
        }
        .into()
    })
}

#[cfg(test)]
mod tests {
    /// The bundled icon decodes to a 256 x 256 picture, round (transparent corners, opaque
    /// centre).
    #[test]
    fn the_icon_decodes() {
        let icon = super::icon().expect("assets/icon.png decodes");
        assert_eq!((icon.width, icon.height), (256, 256));
        let alpha = |x: usize, y: usize| icon.rgba[4 * (y * 256 + x) + 3];
        assert_eq!(alpha(0, 0), 0);
        assert_eq!(alpha(128, 128), 255);
    }
}
