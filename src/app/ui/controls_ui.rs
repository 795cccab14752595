//! Drive controls: mode, track speeds, steering ratio and speed or radius and speed (the
//! radius controls are in `radius_ui`), slope and heading, the
//! tension rule. Values may be typed beyond the sliders' ranges; the model refuses what
//! it cannot take, with the reason, and the last good state stays.

use egui::{Slider, SliderClamping};

use super::Panel;
use super::widgets::{from_display, suffix, to_display};
use crate::app::command::{Command, Control, Mode};
use crate::model::{TensionRule, Turn};
use crate::units::{Dimension, System};

/// A speed slider in the user's units: the SI value `si` and range (m/s) are shown in
/// `system`; returns the new SI value when the slider moved.
fn speed_slider(
    ui: &mut egui::Ui,
    si: f64,
    range_si: std::ops::RangeInclusive<f64>,
    text: &str,
    system: System,
) -> Option<f64> {
    quantity_slider(ui, si, range_si, text, system, Dimension::Speed, false)
}

/// A slider of an SI value of dimension `dim` shown in `system`'s unit (logarithmic if
/// `log`); the new SI value when it was moved or typed.
pub(super) fn quantity_slider(
    ui: &mut egui::Ui,
    si: f64,
    range_si: std::ops::RangeInclusive<f64>,
    text: &str,
    system: System,
    dim: Dimension,
    log: bool,
) -> Option<f64> {
    let mut v = to_display(system, si, dim);
    let range =
        to_display(system, *range_si.start(), dim)..=to_display(system, *range_si.end(), dim);
    let r = ui.add(slider(&mut v, range, text, &suffix(system, dim)).logarithmic(log));
    r.changed().then(|| from_display(system, v, dim))
}

/// "left turn" / "right turn" radio buttons; whether the choice changed.
pub(super) fn turn_radio(ui: &mut egui::Ui, turn: &mut Turn) -> bool {
    ui.horizontal(|ui| {
        let a = ui.radio_value(turn, Turn::Left, "left turn").changed();
        let b = ui.radio_value(turn, Turn::Right, "right turn").changed();
        a || b
    })
    .inner
}

fn slider<'a>(
    v: &'a mut f64,
    range: std::ops::RangeInclusive<f64>,
    text: &str,
    unit: &str,
) -> Slider<'a> {
    Slider::new(v, range)
        .text(text.to_owned())
        .suffix(unit.to_owned())
        .clamping(SliderClamping::Never)
}

/// The drive panel.
#[expect(
    clippy::too_many_lines,
    reason = "the panel top to bottom as it appears, one control group after the other"
)]
pub fn controls_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let sim = &cx.sim;
    let system = cx.view.units;
    let mut out = Vec::new();
    ui.heading("Drive");
    ui.horizontal(|ui| {
        let mut mode = sim.mode();
        ui.radio_value(&mut mode, Mode::Steady, "steady")
            .on_hover_text("solve for the steady turn on every change");
        ui.radio_value(&mut mode, Mode::Transient, "transient")
            .on_hover_text("integrate the equations of motion in time");
        if mode != sim.mode() {
            out.push(Command::SetMode(mode));
        }
    });
    if sim.mode() == Mode::Transient && sim.transient().scene_drive {
        ui.label("driven by the scene's track-speed histories (moving a control takes over)");
    }
    let is_tracks = matches!(sim.control(), Control::Tracks { .. });
    let is_ratio = matches!(sim.control(), Control::Ratio { .. });
    ui.horizontal(|ui| {
        if ui.radio(is_tracks, "track speeds").clicked() && !is_tracks {
            let [left, right] = sim.drive_speeds();
            out.push(Command::SetControl(Control::Tracks { left, right }));
        }
        if ui.radio(is_ratio, "steering ratio").clicked() && !is_ratio {
            let ratio = sim
                .solution()
                .steering_ratio()
                .filter(|e| *e >= 1.0)
                .unwrap_or(1.25);
            let speed = sim.solution().speed().max(0.5);
            out.push(Command::SetControl(Control::Ratio {
                ratio,
                speed,
                turn: sim.turn(),
            }));
        }
        if let Some(c) = super::radius_ui::radius_radio(ui, sim) {
            out.push(Command::SetControl(c));
        }
    });
    match sim.control() {
        Control::Tracks { left, right } => {
            let a = speed_slider(ui, left, -5.0..=20.0, "left track", system);
            let b = speed_slider(ui, right, -5.0..=20.0, "right track", system);
            if a.is_some() || b.is_some() {
                out.push(Command::SetControl(Control::Tracks {
                    left: a.unwrap_or(left),
                    right: b.unwrap_or(right),
                }));
            }
            ui.weak("arrow keys: up/down faster/slower, left/right steer");
        }
        Control::Ratio {
            mut ratio,
            speed,
            mut turn,
        } => {
            let a = ui.add(slider(&mut ratio, 1.0..=4.0, "steering ratio", ""));
            let b = speed_slider(ui, speed, 0.1..=20.0, "speed", system);
            let c = turn_radio(ui, &mut turn);
            if a.changed() || b.is_some() || c {
                out.push(Command::SetControl(Control::Ratio {
                    ratio,
                    speed: b.unwrap_or(speed),
                    turn,
                }));
            }
        }
        Control::Radius { .. } => {
            out.extend(super::radius_ui::radius_sliders(ui, sim, cx.view.units));
        }
    }
    ui.separator();
    ui.heading("Ground");
    let g = sim.ground();
    let (mut slope, mut heading) = (g.slope.to_degrees(), g.aspect.to_degrees());
    let a = ui.add(slider(&mut slope, 0.0..=40.0, "slope", " deg"));
    let b = ui
        .add(slider(&mut heading, -180.0..=180.0, "heading", " deg"))
        .on_hover_text("the vehicle's heading at the start, counter-clockwise from up-slope");
    if a.changed() || b.changed() {
        out.push(Command::SetGround {
            slope_rad: slope.to_radians(),
            heading_rad: heading.to_radians(),
        });
    }
    ui.separator();
    ui.horizontal(|ui| {
        ui.label("tension relief").on_hover_text(
            "how track tension relieves the normal stress at the track ends (A10-A24, docs/model.md section 4)",
        );
        let mut rule = sim.tension();
        for (r, tip) in [
            (
                TensionRule::Belt,
                "a driving track is tight at the rear, a braking one at the front (default)",
            ),
            (
                TensionRule::Paper,
                "the report's rule as printed (A11-A13): outer track at the rear, inner by the sign of xi",
            ),
            (TensionRule::Off, "no tension relief"),
        ] {
            ui.radio_value(&mut rule, r, r.as_str()).on_hover_text(tip);
        }
        if rule != sim.tension() {
            out.push(Command::SetTension(rule));
        }
    });
    cx.extend(out);
}
