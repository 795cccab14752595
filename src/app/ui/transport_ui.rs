//! Time controls of a transient run: play, pause, step, reset, the rate ladder.

use super::Panel;
use super::overlays_ui::{Action, key_of};
use crate::app::command::{Command, Mode, RATES};
use crate::app::sim::STEP_S;

/// The transport panel (transient mode only).
pub fn transport_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let sim = &cx.sim;
    if sim.mode() != Mode::Transient {
        ui.weak("time controls: switch to transient");
        return;
    }
    let mut out = Vec::new();
    let tr = sim.transient();
    ui.heading("Time");
    ui.label(format!("t = {:.2} s", sim.time()));
    ui.horizontal(|ui| {
        let (label, cmd) = if tr.playing {
            ("pause", Command::Pause)
        } else {
            ("play", Command::Play)
        };
        if ui
            .button(label)
            .on_hover_text(format!("play or pause ({})", key_of(Action::PlayPause)))
            .clicked()
        {
            out.push(cmd);
        }
        if ui
            .button("step")
            .on_hover_text(format!(
                "advance {STEP_S} s and pause ({})",
                key_of(Action::Step)
            ))
            .clicked()
        {
            out.push(Command::Step);
        }
        if ui
            .button("reset")
            .on_hover_text(format!("back to the start ({})", key_of(Action::Reset)))
            .clicked()
        {
            out.push(Command::Reset);
        }
    });
    ui.horizontal(|ui| {
        ui.label("rate");
        for r in RATES {
            if ui
                .selectable_label(tr.rate == r, format!("{r}x"))
                .on_hover_text(format!(
                    "simulated seconds per real second; {} and {} step the rate",
                    key_of(Action::Slower),
                    key_of(Action::Faster)
                ))
                .clicked()
            {
                out.push(Command::SetRate(r));
            }
        }
    });
    let achieved = tr
        .achieved_rate
        .map_or_else(|| "-".to_owned(), |a| format!("{a:.2}x"));
    ui.label(format!("requested {}x, achieved {achieved}", tr.rate));
    cx.extend(out);
}
