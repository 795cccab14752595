//! A check that the window opens and draws: with `TRACKSTEER_QUIT_AFTER_FRAMES=N` set, the
//! sandbox draws `N` frames, says so on stderr (with the scene and whether the 3D view has
//! its renderer) and closes itself. The documents' command test (`tests/docs.rs`) runs the
//! README's and the guide's sandbox commands this way under Xvfb; a user can run it to
//! tell a window problem from a renderer problem (docs/guide/troubleshooting.md).

/// The environment variable: the number of frames to draw before closing (1 to 10 000).
pub const QUIT_AFTER_VAR: &str = "TRACKSTEER_QUIT_AFTER_FRAMES";

/// Most frames the variable may ask for.
const MAX_FRAMES: u64 = 10_000;

/// The number of frames [`QUIT_AFTER_VAR`] asks for, or `None` when it is unset or empty.
///
/// # Errors
/// The variable's text and its valid range, when it is not a whole number in 1..=10 000.
pub fn frames_requested() -> Result<Option<u64>, String> {
    let Some(v) = std::env::var_os(QUIT_AFTER_VAR).filter(|v| !v.is_empty()) else {
        return Ok(None);
    };
    let text = v.to_string_lossy();
    match text.trim().parse::<u64>() {
        Ok(n) if (1..=MAX_FRAMES).contains(&n) => Ok(Some(n)),
        _ => Err(format!(
            "{QUIT_AFTER_VAR}={text:?} is not a number of frames: must be a whole number from 1 to {MAX_FRAMES}"
        )),
    }
}

/// The app that closes the window after a number of frames.
struct QuitAfter {
    inner: Box<dyn eframe::App>,
    frames: u64,
    drawn: u64,
    what: String,
}

/// `inner`, closing the window after `frames` frames (each a call of `ui`) and printing
/// `drew N frames of <what>` on stderr then.
#[must_use]
pub fn wrap(inner: Box<dyn eframe::App>, frames: u64, what: String) -> Box<dyn eframe::App> {
    Box::new(QuitAfter {
        inner,
        frames,
        drawn: 0,
        what,
    })
}

impl eframe::App for QuitAfter {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.inner.logic(ctx, frame);
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.inner.ui(ui, frame);
        self.drawn += 1;
        if self.drawn == self.frames {
            eprintln!(
                "sandbox: drew {} frames of {}; closing ({QUIT_AFTER_VAR})",
                self.drawn, self.what
            );
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        } else if self.drawn < self.frames {
            ui.ctx().request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.inner.save(storage);
    }

    fn on_exit(&mut self) {
        self.inner.on_exit();
    }
}
