//! Overlay toggles (with hotkeys), arrow scale, camera; and the keyboard.

use egui::Key;

use super::command::{Command, Control, Mode, RATES};
use super::sandbox::App;
use crate::render::Show;

/// Track-speed change per arrow-key press, m/s.
const SPEED_STEP: f64 = 0.25;

/// Overlay toggles: label, hotkey, the flag.
fn toggles(show: &mut Show) -> [(&'static str, Key, &mut bool); 6] {
    [
        ("slip velocity", Key::S, &mut show.slip),
        ("shear stress", Key::H, &mut show.shear),
        ("normal stress", Key::N, &mut show.normal_stress),
        ("centres of rotation, pivot", Key::C, &mut show.centres),
        ("trail", Key::T, &mut show.trail),
        ("track resultants", Key::F, &mut show.resultants),
    ]
}

/// The overlay and camera panel.
pub fn overlays_ui(ui: &mut egui::Ui, app: &mut App) {
    ui.heading("Overlays");
    egui::Grid::new("toggles").num_columns(2).show(ui, |ui| {
        for (label, key, flag) in toggles(&mut app.view.show) {
            ui.checkbox(flag, label);
            ui.weak(key.name());
            ui.end_row();
        }
    });
    ui.add(
        egui::Slider::new(&mut app.view.show.arrow_scale, 0.1..=10.0)
            .logarithmic(true)
            .text("arrow scale"),
    );
    ui.separator();
    ui.heading("Camera");
    ui.horizontal(|ui| {
        let before = app.view.top;
        ui.radio_value(&mut app.view.top, false, "orbit");
        ui.radio_value(&mut app.view.top, true, "top");
        ui.weak("V");
        if app.view.top != before {
            app.reset_camera();
        }
    });
    ui.checkbox(&mut app.view.follow, "follow the vehicle");
    if ui.button("reset view").clicked() {
        app.reset_camera();
    }
    ui.weak("drag to rotate, wheel to zoom");
}

/// Keyboard: overlay toggles, camera, time and driving. Nothing while a text field has
/// the keyboard.
pub fn hotkeys(ctx: &egui::Context, app: &mut App) {
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let pressed = |k: Key| ctx.input(|i| i.key_pressed(k));
    for (_, key, flag) in toggles(&mut app.view.show) {
        if pressed(key) {
            *flag = !*flag;
        }
    }
    if pressed(Key::V) {
        app.view.top = !app.view.top;
        app.reset_camera();
    }
    let sim = &app.sim;
    let mut out = Vec::new();
    if sim.mode == Mode::Transient {
        if pressed(Key::Space) {
            out.push(if sim.transient.playing {
                Command::Pause
            } else {
                Command::Play
            });
        }
        if pressed(Key::Period) {
            out.push(Command::Step);
        }
        if pressed(Key::Backspace) {
            out.push(Command::Reset);
        }
        let k = RATES.iter().position(|r| *r == sim.transient.rate);
        if let Some(k) = k {
            if pressed(Key::Minus) && k > 0 {
                out.push(Command::SetRate(RATES[k - 1]));
            }
            if (pressed(Key::Plus) || pressed(Key::Equals)) && k + 1 < RATES.len() {
                out.push(Command::SetRate(RATES[k + 1]));
            }
        }
    }
    if let Control::Tracks { left, right } = sim.control {
        let d = SPEED_STEP;
        let change = [
            (Key::ArrowUp, [d, d]),
            (Key::ArrowDown, [-d, -d]),
            (Key::ArrowLeft, [-d, d]),
            (Key::ArrowRight, [d, -d]),
        ];
        for (key, [dl, dr]) in change {
            if pressed(key) {
                out.push(Command::SetControl(Control::Tracks {
                    left: left + dl,
                    right: right + dr,
                }));
            }
        }
    }
    app.queue().extend(out);
}
