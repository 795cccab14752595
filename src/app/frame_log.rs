//! Frame timing of the sandbox window (BENCHMARKS.md, "Sandbox frame budget"): with
//! `TRACKSTEER_FRAME_LOG=path` set, the window's app is wrapped so that every frame writes
//! one CSV line: the wall time since the previous frame, the time of `App::run_logic` (the
//! model's share: the commands, i.e. steady re-solves, and the transient advance) and of
//! `App::show` (layout and draw-list building; the GPU work of the 3D view and egui's
//! painting come after it and are in the interval only). The wrapped app repaints
//! continuously, so the intervals are the most this machine reaches, not the input rate.
//! Without the variable the app runs unwrapped.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::time::Instant;

use super::command::Mode;
use super::sandbox::App;

/// The environment variable naming the log file.
pub const FRAME_LOG_VAR: &str = "TRACKSTEER_FRAME_LOG";

/// The app with per-frame timing.
struct Timed {
    app: App,
    out: BufWriter<File>,
    start: Instant,
    last: Option<Instant>,
    frame: u64,
    logic_s: f64,
}

/// `app` as the window's app: timed when [`FRAME_LOG_VAR`] names a file that can be
/// created (otherwise a warning on stderr and the plain app).
#[must_use]
pub fn wrap(app: App) -> Box<dyn eframe::App> {
    let Some(path) = std::env::var_os(FRAME_LOG_VAR).filter(|p| !p.is_empty()) else {
        return Box::new(app);
    };
    match File::create(&path) {
        Ok(f) => {
            let mut out = BufWriter::new(f);
            // A failed header write shows up as an empty log; the app runs on.
            let _ = writeln!(
                out,
                "frame,wall_s,interval_ms,logic_ms,ui_ms,mode,playing,sim_time_s"
            );
            Box::new(Timed {
                app,
                out,
                start: Instant::now(),
                last: None,
                frame: 0,
                logic_s: 0.0,
            })
        }
        Err(e) => {
            eprintln!(
                "warning: {FRAME_LOG_VAR}={}: cannot create the frame log ({e}); running without it",
                std::path::Path::new(&path).display()
            );
            Box::new(app)
        }
    }
}

impl eframe::App for Timed {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        let t0 = Instant::now();
        self.app.run_logic(ctx);
        self.logic_s = t0.elapsed().as_secs_f64();
        ctx.request_repaint();
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let t0 = Instant::now();
        self.app.show(ui);
        let ui_s = t0.elapsed().as_secs_f64();
        let interval_ms = self
            .last
            .map_or(f64::NAN, |l| 1e3 * t0.duration_since(l).as_secs_f64());
        self.last = Some(t0);
        let sim = &self.app.sim;
        let mode = match sim.mode() {
            Mode::Steady => "steady",
            Mode::Transient => "transient",
        };
        // Logging must not stop the app: a failed write only loses lines.
        let _ = writeln!(
            self.out,
            "{},{:.6},{:.3},{:.3},{:.3},{mode},{},{:.6}",
            self.frame,
            t0.duration_since(self.start).as_secs_f64(),
            interval_ms,
            1e3 * self.logic_s,
            1e3 * ui_s,
            sim.transient().playing,
            sim.time()
        );
        self.frame += 1;
        if self.frame.is_multiple_of(60) {
            let _ = self.out.flush();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::App::save(&mut self.app, storage);
    }

    fn on_exit(&mut self) {
        let _ = self.out.flush();
    }
}
