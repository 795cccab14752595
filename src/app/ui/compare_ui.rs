//! The A/B row under the numbers: pin the state shown as the reference, or clear it.

use super::Panel;
use crate::app::compare::Reference;

/// Label of the button that pins the reference.
pub const PIN: &str = "pin as reference (A/B)";
/// Label of the button that clears it.
pub const CLEAR: &str = "clear reference";

/// The compare row.
pub fn compare_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button(PIN)
            .on_hover_text("keep this state as the reference: the numbers show it beside the current state with the difference, and the view draws it as a ghost")
            .clicked()
        {
            *cx.reference = Some(Reference::of(cx.sim));
            *cx.draw = None;
        }
        if ui
            .add_enabled(cx.reference.is_some(), egui::Button::new(CLEAR))
            .clicked()
        {
            *cx.reference = None;
            *cx.draw = None;
        }
    });
    if let Some(r) = cx.reference.as_ref() {
        ui.weak(format!("reference: {}", r.label));
    }
}
