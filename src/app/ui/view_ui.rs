//! The 3D view (egui-wgpu paint callback), camera input, the view's toolbar (fit vehicle,
//! fit turn, heading up, focus, profiles, export) and the screen-space layer (labels,
//! legend, colour bar: `render::annotate`, the same drawing `tracksteer render` paints).

use std::sync::{Arc, Mutex};

use egui::{Color32, Rect, Sense, Vec2};

use super::Panel;
use crate::overlay::VehicleOverlay;
use crate::overlay::labels::{Annotations, caption};
use crate::render::annotate::{self, Layer};
use crate::render::egui_view::ViewCallback;
use crate::render::{Focus, Framing, Projection, frame, framed_camera};

/// The view's own settings beside the camera (view state, not simulation).
#[derive(Clone, Debug)]
pub struct ViewOptions {
    /// The top view turns with the vehicle, its heading up the image.
    pub heading_up: bool,
    /// The stress profiles along the tracks are shown below the view (off at start: on
    /// a software renderer the strip costs about a sixth of the frame, BENCHMARKS.md).
    pub profiles: bool,
    /// Size of "export view", px.
    pub export_size: [u32; 2],
    /// What the last export did (written by its thread).
    pub export_status: Arc<Mutex<String>>,
    /// Where "export view" writes; `None`: the working folder.
    pub export_dir: Option<std::path::PathBuf>,
}

impl Default for ViewOptions {
    fn default() -> Self {
        Self {
            heading_up: false,
            profiles: false,
            export_size: [1920, 1080],
            export_status: Arc::new(Mutex::new(String::new())),
            export_dir: None,
        }
    }
}

impl PartialEq for ViewOptions {
    fn eq(&self, o: &Self) -> bool {
        self.heading_up == o.heading_up
            && self.profiles == o.profiles
            && self.export_size == o.export_size
    }
}

/// Labels of the toolbar's buttons (tests find them by these).
pub const FIT_VEHICLE: &str = "fit vehicle";
/// See [`FIT_VEHICLE`].
pub const FIT_TURN: &str = "fit turn";
/// See [`FIT_VEHICLE`].
pub const EXPORT: &str = "export view";

/// The central view.
pub fn view_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let full = ui.available_rect_before_wrap();
    let bar = full.with_max_y(full.min.y + TOOLBAR_HEIGHT);
    let rect = full.with_min_y(bar.max.y);
    toolbar(ui, cx, bar, rect);
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    cx.view.show.units = cx.view.units;
    let top = matches!(cx.view.camera.projection, Projection::Top { .. });
    if response.dragged() {
        let d = response.drag_delta();
        if top {
            cx.view.camera.pan(d.x, d.y, rect.height());
            cx.view.follow = false;
        } else {
            cx.view.camera.drag(d.x, d.y);
        }
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            let factor = (-scroll * 0.002).exp();
            match response.hover_pos() {
                Some(p) if top => {
                    let pos = [p.x - rect.min.x, p.y - rect.min.y];
                    cx.view
                        .camera
                        .zoom_about(factor, pos, [rect.width(), rect.height()]);
                    cx.view.follow = false;
                }
                _ => cx.view.camera.zoom(factor),
            }
        }
    }
    cx.follow();
    if top {
        if cx.view.options.heading_up {
            crate::render::frame::set_heading_up(&mut cx.view.camera, cx.sim.solution());
        } else if let Projection::Top { up, .. } = &mut cx.view.camera.projection {
            *up = std::f32::consts::FRAC_PI_2;
        }
    }
    let sim = cx.sim;
    let v = VehicleOverlay::new(sim.model(), sim.look(), sim.solution());
    let ann = Annotations::new(sim.model(), sim.solution(), &v, cx.view.units);
    let layer = Layer {
        annotations: &ann,
        look: sim.look(),
        show: &cx.view.show,
        caption: None,
    };
    if cx.has_view {
        // The layer is painted into the view's image (redrawn only when the view
        // changes); here its texts are laid out for the accessibility tree only.
        annotate::register(ui, rect, &cx.view.camera, &layer);
        let baked = (ann.clone(), sim.look().clone(), cx.view.show.clone());
        let draw = cx.draw_list();
        ViewCallback::show(ui, rect, draw, cx.view.camera, Some(baked));
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "no GPU render state: the 3D view cannot draw here",
            egui::FontId::proportional(16.0),
            Color32::LIGHT_RED,
        );
        annotate::paint(ui, rect, &cx.view.camera, &layer);
    }
    super::pick_ui::view_pick(ui, cx, rect, &response);
}

/// Height of the view's toolbar, points.
const TOOLBAR_HEIGHT: f32 = 26.0;

/// The view's toolbar, a row `area` above the view `view`.
fn toolbar(ui: &mut egui::Ui, cx: &mut Panel<'_>, area: Rect, view: Rect) {
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(area.shrink2(Vec2::new(6.0, 2.0)))
            .layout(egui::Layout::left_to_right(egui::Align::Center)),
    );
    let ui = &mut child;
    let aspect = view.width() / view.height().max(1.0);
    let top = cx.view.top;
    let heading_up = cx.view.options.heading_up;
    let fit = |cx: &mut Panel<'_>, what| {
        let s = cx.sim;
        framed_camera(
            s.model(),
            s.look(),
            s.solution(),
            top,
            heading_up,
            aspect,
            what,
        )
    };
    ui.horizontal(|ui| {
        if ui
            .button(FIT_VEHICLE)
            .on_hover_text("frame the vehicle and follow it")
            .clicked()
        {
            cx.view.camera = fit(cx, Framing::Vehicle);
            cx.view.follow = true;
        }
        if ui
            .button(FIT_TURN)
            .on_hover_text("frame the turn centre and the circle of the CG")
            .clicked()
        {
            cx.view.camera = fit(cx, Framing::Turn);
            cx.view.follow = false;
        }
        if top {
            ui.checkbox(&mut cx.view.options.heading_up, "heading up");
        }
        let mut focus = cx.view.show.focus;
        egui::ComboBox::new("focus", "focus")
            .width(90.0)
            .selected_text(focus.map_or("all", Focus::name))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut focus, None, "all overlays");
                for f in Focus::ALL {
                    ui.selectable_value(&mut focus, Some(f), f.name());
                }
            });
        cx.view.show.focus = focus;
        ui.toggle_value(&mut cx.view.options.profiles, "profiles")
            .on_hover_text("stress profiles along the tracks below the view");
        ui.separator();
        if ui
            .button(EXPORT)
            .on_hover_text("write the view alone (labels, legend, caption) as a PNG")
            .clicked()
        {
            export(ui.ctx(), cx);
        }
        let sizes = [[1280, 720], [1920, 1080], [3840, 2160], [1200, 1200]];
        let size = &mut cx.view.options.export_size;
        egui::ComboBox::new("export size", "size")
            .width(80.0)
            .selected_text(format!("{}x{}", size[0], size[1]))
            .show_ui(ui, |ui| {
                for s in sizes {
                    ui.selectable_value(size, s, format!("{}x{}", s[0], s[1]));
                }
            });
        let status = cx
            .view
            .options
            .export_status
            .lock()
            .map(|s| s.clone())
            .unwrap_or_default();
        if !status.is_empty() {
            ui.add(egui::Label::new(egui::RichText::new(&status).small()).truncate())
                .on_hover_text(status);
        }
    });
}

/// "export view": the view alone at the chosen size with labels, legend and caption,
/// drawn offscreen on a thread (its own headless device) into the working folder.
fn export(ctx: &egui::Context, cx: &mut Panel<'_>) {
    let ctx = ctx.clone();
    let sim = cx.sim;
    let model = sim.model().clone();
    let look = sim.look().clone();
    let sol = sim.solution().clone();
    let trail = sim.trail().to_vec();
    let show = cx.view.show.clone();
    let camera = cx.view.camera;
    let units = cx.view.units;
    let name = sim.scene_name().to_owned();
    let [w, h] = cx.view.options.export_size;
    let status = cx.view.options.export_status.clone();
    if let Ok(mut s) = status.lock() {
        "exporting...".clone_into(&mut *s);
    }
    // The folder named in full: the user may not know the sandbox's working folder.
    let dir = cx
        .view
        .options
        .export_dir
        .clone()
        .or_else(|| std::env::current_dir().ok())
        .unwrap_or_default();
    let path = next_free(&dir, "tracksteer-view", "png");
    std::thread::spawn(move || {
        let result = (|| -> Result<String, String> {
            let draw = frame(&model, &look, &sol, &trail, &show);
            let v = VehicleOverlay::new(&model, &look, &sol);
            let ann = Annotations::new(&model, &sol, &v, units);
            let cap = caption(&name, &model, &sol, units);
            let layer = Layer {
                annotations: &ann,
                look: &look,
                show: &show,
                caption: Some(&cap),
            };
            let mut gpu = crate::render::Offscreen::new().map_err(|e| e.to_string())?;
            let img = gpu
                .render_figure(&draw, &camera, w, h, Some(&layer))
                .map_err(|e| e.to_string())?;
            img.write_png(&path)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            Ok(format!("wrote {} ({w}x{h})", path.display()))
        })();
        if let Ok(mut s) = status.lock() {
            *s = result.unwrap_or_else(|e| format!("export failed: {e}"));
        }
        // Show the outcome now, not at the next input.
        ctx.request_repaint();
    });
}

/// `dir/stem-N.ext` with the first N not taken.
fn next_free(dir: &std::path::Path, stem: &str, ext: &str) -> std::path::PathBuf {
    (1..10_000)
        .map(|n| dir.join(format!("{stem}-{n}.{ext}")))
        .find(|p| !p.exists())
        .unwrap_or_else(|| dir.join(format!("{stem}.{ext}")))
}
