//! Live time histories of a transient run (egui_plot).

use egui_plot::{Line, Plot};

use super::sandbox::App;

/// Four plots side by side: speed, lateral acceleration, power, radius.
pub fn plots_ui(ui: &mut egui::Ui, app: &mut App) {
    let h = &app.sim.history;
    let series: [(&str, &str, &Vec<[f64; 2]>); 4] = [
        ("speed", "m/s", &h.speed),
        ("lateral accel", "g", &h.lateral_g),
        ("total power", "kW", &h.power_kw),
        ("radius", "m", &h.radius),
    ];
    let height = (ui.available_height() - 8.0).max(80.0);
    ui.columns(series.len(), |cols| {
        for (ui, (name, unit, data)) in cols.iter_mut().zip(series) {
            Plot::new(name)
                .height(height)
                .x_axis_label("t (s)")
                .y_axis_label(format!("{name} ({unit})"))
                .allow_scroll(false)
                .show(ui, |p| {
                    p.line(Line::new(name, data.clone()));
                });
        }
    });
}
