//! The 3D view (egui-wgpu paint callback), camera input and the colour legend.

use egui::{Color32, Pos2, Rect, Sense, Shape, Vec2};

use super::Panel;
use crate::overlay::palette;
use crate::render::egui_view::ViewCallback;

/// The central view.
pub fn view_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    if response.dragged() {
        let d = response.drag_delta();
        cx.view.camera.drag(d.x, d.y);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            cx.view.camera.zoom((-scroll * 0.002).exp());
        }
    }
    cx.follow();
    if cx.has_view {
        let draw = cx.draw_list();
        ViewCallback::show(ui, rect, draw, cx.view.camera);
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "no GPU render state: the 3D view cannot draw here",
            egui::FontId::proportional(16.0),
            Color32::LIGHT_RED,
        );
    }
    if cx.view.show.normal_stress {
        legend(ui, rect, cx.sim.look().stress_colour_max_pa, cx.view.units);
    }
    super::pick_ui::view_pick(ui, cx, rect, &response);
}

/// The normal-stress colour bar (viridis, 0 to `max_pa`, Pa) in the view's lower-left
/// corner, labelled in `units` (kPa or psi).
fn legend(ui: &egui::Ui, view: Rect, max_pa: f64, units: crate::units::System) {
    let p = crate::units::Dimension::Pressure;
    let max = super::widgets::to_display(units, max_pa, p);
    let digits = usize::from(max < 100.0);
    let painter = ui.painter_at(view);
    let size = Vec2::new(220.0, 14.0);
    let min = view.left_bottom() + Vec2::new(16.0, -44.0);
    let bar = Rect::from_min_size(min, size);
    let back = bar
        .expand2(Vec2::new(10.0, 8.0))
        .with_min_y(bar.min.y - 26.0)
        .with_max_y(bar.max.y + 24.0);
    painter.rect_filled(back, 4.0, Color32::from_black_alpha(150));
    let mut mesh = egui::Mesh::default();
    let n = 32;
    for k in 0..=n {
        let t = f64::from(k) / f64::from(n);
        let [r, g, b, _] = palette::normal_stress(t, 1.0);
        let x = bar.min.x + size.x * t as f32;
        let c = Color32::from_rgb(r, g, b);
        mesh.colored_vertex(Pos2::new(x, bar.min.y), c);
        mesh.colored_vertex(Pos2::new(x, bar.max.y), c);
        if k > 0 {
            let i = 2 * k;
            mesh.add_triangle(i - 2, i - 1, i);
            mesh.add_triangle(i - 1, i + 1, i);
        }
    }
    painter.add(Shape::mesh(mesh));
    let font = egui::FontId::proportional(12.0);
    let text = Color32::WHITE;
    painter.text(
        bar.left_top() - Vec2::new(0.0, 4.0),
        egui::Align2::LEFT_BOTTOM,
        "normal stress",
        font.clone(),
        text,
    );
    painter.text(
        bar.left_bottom() + Vec2::new(0.0, 3.0),
        egui::Align2::LEFT_TOP,
        "0",
        font.clone(),
        text,
    );
    painter.text(
        bar.center_bottom() + Vec2::new(0.0, 3.0),
        egui::Align2::CENTER_TOP,
        format!("{:.digits$}", 0.5 * max),
        font.clone(),
        text,
    );
    painter.text(
        bar.right_bottom() + Vec2::new(0.0, 3.0),
        egui::Align2::RIGHT_TOP,
        format!("{max:.digits$} {}", units.unit(p)),
        font,
        text,
    );
}
