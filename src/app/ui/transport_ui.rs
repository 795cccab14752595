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
    let end = sim
        .end_time()
        .map_or_else(|| "no end".to_owned(), |e| format!("ends at {e:.2} s"));
    let state = if sim.at_end() {
        " (ended: play restarts)"
    } else if sim.scrubbed().is_some() {
        " (scrubbed back)"
    } else {
        ""
    };
    ui.label(format!("t = {:.2} s, {end}{state}", sim.time()));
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
            .add_enabled(!sim.samples().is_empty(), egui::Button::new("step back"))
            .on_hover_text(format!("show the run {STEP_S} s earlier (kept history)"))
            .clicked()
        {
            out.push(Command::StepBack);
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
    scrubber(ui, sim, &mut out);
    let achieved = tr
        .achieved_rate
        .map_or_else(|| "-".to_owned(), |a| format!("{a:.2}x"));
    ui.label(format!("requested {}x, achieved {achieved}", tr.rate));
    cx.extend(out);
}

/// Label of the time scrubber.
pub const SCRUBBER: &str = "run time";

/// The time scrubber over the kept part of the run: dragging it shows the run as it was
/// then (paused); playing, stepping or changing anything from there discards the later part.
fn scrubber(ui: &mut egui::Ui, sim: &crate::app::sim::Sim, out: &mut Vec<Command>) {
    let samples = sim.samples();
    let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
        return;
    };
    let (t0, t1) = (first.state.time, last.state.time);
    let mut t = sim.time();
    let r = ui
        .add_enabled(
            t1 > t0,
            // Never clamped or rounded unless dragged: the slider would otherwise round the
            // playing run's time to its two decimals each frame, report that as a change,
            // and the seek would pause the run (it did, after a fraction of a second, in
            // every window whose frames are not a multiple of 10 ms apart).
            egui::Slider::new(&mut t, t0..=t1.max(t0 + 1e-6))
                .text(SCRUBBER)
                .suffix(" s")
                .fixed_decimals(2)
                .clamping(egui::SliderClamping::Never),
        )
        .on_hover_text("drag to look back over the run; playing or changing a control from an earlier time discards what came after it");
    if r.changed() {
        out.push(Command::Seek(t));
    }
    ui.weak(format!(
        "the scrubber keeps the last {:.0} min of simulated time",
        crate::app::sim::SCRUB_KEEP_S / 60.0
    ));
}
