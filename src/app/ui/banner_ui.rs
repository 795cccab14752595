//! Warnings and the not-converged banner.

use super::Panel;
use crate::app::command::Command;
use crate::app::sim::{Convergence, Sim};

/// Text of the not-converged banner, if the solution shown did not converge.
#[must_use]
pub fn not_converged_text(sim: &Sim) -> Option<String> {
    match sim.convergence() {
        &Convergence::NotConverged {
            residual,
            iterations,
        } => Some(format!(
            "steady state NOT converged: scaled residual {residual:.2e} after {iterations} iterations; showing the best state found"
        )),
        _ => None,
    }
}

/// The banner lines under the scene row.
pub fn banner_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    if let Some(t) = not_converged_text(cx.sim) {
        ui.colored_label(egui::Color32::from_rgb(230, 60, 40), t);
    }
    // The model's validity flags of the state shown (model::validity), one line.
    let flags = &cx.sim.solution().warnings;
    if !flags.is_empty() {
        let text: Vec<String> = flags.iter().map(ToString::to_string).collect();
        ui.colored_label(
            egui::Color32::from_rgb(230, 60, 40),
            format!("not an ordinary turn: {}", text.join("; ")),
        );
    }
    if cx.sim.warnings().is_empty() {
        return;
    }
    let mut dismiss = false;
    ui.horizontal_wrapped(|ui| {
        ui.colored_label(egui::Color32::from_rgb(230, 160, 20), "warning");
        dismiss = ui.small_button("dismiss").clicked();
    });
    for w in cx.sim.warnings() {
        ui.colored_label(egui::Color32::from_rgb(230, 160, 20), w);
    }
    if dismiss {
        cx.push(Command::DismissWarnings);
    }
}
