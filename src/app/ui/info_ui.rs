//! The numbers of the solution shown, in the user's units (SI or US).

use super::Panel;
use super::widgets::show;
use crate::app::sim::Convergence;
use crate::model::Side;
use crate::units::{Dimension, System};

fn opt(v: Option<f64>, digits: usize, unit: &str) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$} {unit}").trim_end().to_owned(),
        _ => "- (straight)".to_owned(),
    }
}

/// An optional SI value in `system` ("- (straight)" when undefined).
fn opt_in(system: System, v: Option<f64>, dim: Dimension, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => show(system, x, dim, digits),
        _ => "- (straight)".to_owned(),
    }
}

/// A left / right pair "a / b unit" in `system`.
fn pair(system: System, v: [f64; 2], dim: Dimension, digits: usize) -> String {
    let a = show(system, v[Side::Left], dim, digits);
    let b = show(system, v[Side::Right], dim, digits);
    // "1.00 ft/s / 2.00 ft/s" reads as "1.00 / 2.00 ft/s".
    let unit = system.unit(dim);
    match a.strip_suffix(unit) {
        Some(a) if !unit.is_empty() => format!("{a}/ {b}"),
        _ => format!("{a} / {b}"),
    }
}

fn row(ui: &mut egui::Ui, name: &str, value: String) {
    ui.label(name);
    ui.monospace(value);
    ui.end_row();
}

/// The info panel.
#[expect(
    clippy::too_many_lines,
    reason = "the panel top to bottom as it appears, one row group after the other"
)]
pub fn info_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let sim = &cx.sim;
    let m = sim.model();
    let s = sim.solution();
    let l = m.vehicle.contact_length;
    ui.heading("Solution");
    ui.label(sim.scene_name());
    egui::Grid::new("info")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            let u = cx.view.units;
            let tr = &s.tracks;
            row(ui, "time", format!("{:.2} s", s.time));
            row(ui, "speed", show(u, s.speed(), Dimension::Speed, 3));
            row(
                ui,
                "yaw rate",
                format!(
                    "{:.4} rad/s ({:.2} deg/s)",
                    s.yaw_rate,
                    s.yaw_rate.to_degrees()
                ),
            );
            row(ui, "radius", opt_in(u, s.radius(), Dimension::Length, 2));
            let p = s.centres.map(|c| c.pivot_offset);
            row(ui, "pivot offset P", opt_in(u, p, Dimension::Length, 3));
            row(ui, "p = P/L", opt(p.map(|p| p / l), 3, ""));
            let xi = s.xi(l);
            row(ui, "xi left", opt(xi.map(|x| x[Side::Left]), 3, ""));
            row(ui, "xi right", opt(xi.map(|x| x[Side::Right]), 3, ""));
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
                pair(
                    u,
                    [tr[Side::Left].speed, tr[Side::Right].speed],
                    Dimension::Speed,
                    3,
                ),
            );
            row(
                ui,
                "power L / R",
                pair(
                    u,
                    [tr[Side::Left].power, tr[Side::Right].power],
                    Dimension::Power,
                    1,
                ),
            );
            row(
                ui,
                "power total",
                format!(
                    "{} of {}",
                    show(u, s.power_total(), Dimension::Power, 1),
                    show(u, m.vehicle.sprocket_power, Dimension::Power, 0)
                ),
            );
            let f = if u == System::Si { 2 } else { 0 };
            row(
                ui,
                "tension L / R",
                pair(
                    u,
                    [tr[Side::Left].tension, tr[Side::Right].tension],
                    Dimension::Force,
                    f,
                ),
            );
            row(
                ui,
                "normal load L / R",
                pair(
                    u,
                    [tr[Side::Left].normal_load, tr[Side::Right].normal_load],
                    Dimension::Force,
                    f,
                ),
            );
            let conv = match sim.convergence() {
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
