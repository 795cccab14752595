//! The numbers of the solution shown (SI units).

use super::sandbox::App;
use super::sim::Convergence;
use crate::model::{LEFT, RIGHT};

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$} {unit}"),
        _ => "- (straight)".to_owned(),
    }
}

fn row(ui: &mut egui::Ui, name: &str, value: String) {
    ui.label(name);
    ui.monospace(value);
    ui.end_row();
}

/// The info panel.
pub fn info_ui(ui: &mut egui::Ui, app: &mut App) {
    let sim = &app.sim;
    let m = &sim.model;
    let s = &sim.solution;
    let l = m.vehicle.contact_length;
    ui.heading("Solution");
    ui.label(&sim.scene_name);
    egui::Grid::new("info")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            row(ui, "time", format!("{:.2} s", s.time));
            row(ui, "speed", format!("{:.3} m/s", s.speed()));
            row(
                ui,
                "yaw rate",
                format!(
                    "{:.4} rad/s ({:.2} deg/s)",
                    s.yaw_rate,
                    s.yaw_rate.to_degrees()
                ),
            );
            row(ui, "radius", opt(s.radius(), 2, "m"));
            let p = s.centres.map(|c| c.pivot_offset);
            row(ui, "pivot offset P", opt(p, 3, "m"));
            row(ui, "p = P/L", opt(p.map(|p| p / l), 3, ""));
            let xi = s.xi(l);
            row(ui, "xi left", opt(xi.map(|x| x[LEFT]), 3, ""));
            row(ui, "xi right", opt(xi.map(|x| x[RIGHT]), 3, ""));
            row(
                ui,
                "steering ratio",
                s.steering_ratio()
                    .map_or_else(|| "- (inner locked)".to_owned(), |e| format!("{e:.3}")),
            );
            row(
                ui,
                "lateral accel",
                format!("{:.3} g", s.lateral_accel_g(m.options.gravity)),
            );
            row(
                ui,
                "track speed L / R",
                format!(
                    "{:.3} / {:.3} m/s",
                    s.tracks[LEFT].speed, s.tracks[RIGHT].speed
                ),
            );
            row(
                ui,
                "power L / R",
                format!(
                    "{:.1} / {:.1} kW",
                    s.tracks[LEFT].power / 1e3,
                    s.tracks[RIGHT].power / 1e3
                ),
            );
            row(
                ui,
                "power total",
                format!(
                    "{:.1} kW of {:.0} kW",
                    s.power_total() / 1e3,
                    m.vehicle.sprocket_power / 1e3
                ),
            );
            row(
                ui,
                "tension L / R",
                format!(
                    "{:.2} / {:.2} kN",
                    s.tracks[LEFT].tension / 1e3,
                    s.tracks[RIGHT].tension / 1e3
                ),
            );
            row(
                ui,
                "normal load L / R",
                format!(
                    "{:.2} / {:.2} kN",
                    s.tracks[LEFT].normal_load / 1e3,
                    s.tracks[RIGHT].normal_load / 1e3
                ),
            );
            let conv = match &sim.convergence {
                Convergence::Steady {
                    iterations,
                    residual,
                } => format!("converged, {iterations} it., residual {residual:.1e}"),
                Convergence::NotConverged {
                    iterations,
                    residual,
                } => format!("NOT converged, {iterations} it., residual {residual:.1e}"),
                Convergence::Transient { steps, rejected } => {
                    format!("transient, {steps} steps ({rejected} rejected)")
                }
            };
            row(ui, "convergence", conv);
        });
}
