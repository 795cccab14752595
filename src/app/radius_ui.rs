//! The radius + speed drive controls (the report's steady-state runs): a CG path radius,
//! a CG speed and a turn direction, shown in the user's units ([`super::units_ui`]).

use egui::{Slider, SliderClamping};

use super::command::{Command, Control};
use super::sim::Sim;
use super::units_ui::{from_display, suffix, to_display};
use crate::model::Turn;
use crate::units::{Dimension, System};

/// Radius offered when switching to these controls from a straight run, m.
const DEFAULT_RADIUS_M: f64 = 20.0;
/// Slider range of the radius, m (values may be typed beyond it).
const RADIUS_RANGE_M: (f64, f64) = (2.0, 200.0);
/// Slider range of the CG speed, m/s.
const SPEED_RANGE_MS: (f64, f64) = (0.1, 20.0);

/// The radio button "radius + speed": when clicked while another control is in use, the
/// radius controls starting at the shown solution's radius and speed.
pub fn radius_radio(ui: &mut egui::Ui, sim: &Sim) -> Option<Control> {
    let on = matches!(sim.control, Control::Radius { .. });
    let clicked = ui
        .radio(on, "radius")
        .on_hover_text("drive by the radius of the CG path and the CG speed")
        .clicked();
    (clicked && !on).then(|| Control::Radius {
        radius: sim
            .solution
            .radius()
            .filter(|r| r.is_finite() && *r > 0.0 && *r < 1e4)
            .unwrap_or(DEFAULT_RADIUS_M),
        speed: sim.solution.speed().max(0.5),
        turn: sim.turn(),
    })
}

/// The sliders of the radius controls (radius, speed in `units`, direction); the commands
/// for what was changed. A radius <= 0 typed in is sent on, and `Sim` refuses it with a
/// warning.
pub fn radius_sliders(ui: &mut egui::Ui, sim: &Sim, units: System) -> Vec<Command> {
    let Control::Radius {
        radius,
        speed,
        mut turn,
    } = sim.control
    else {
        return Vec::new();
    };
    let (len, spd) = (Dimension::Length, Dimension::Speed);
    let mut r = to_display(units, radius, len);
    let mut v = to_display(units, speed, spd);
    let a = ui.add(
        Slider::new(
            &mut r,
            to_display(units, RADIUS_RANGE_M.0, len)..=to_display(units, RADIUS_RANGE_M.1, len),
        )
        .logarithmic(true)
        .text("radius")
        .suffix(suffix(units, len))
        .clamping(SliderClamping::Never),
    );
    let b = ui.add(
        Slider::new(
            &mut v,
            to_display(units, SPEED_RANGE_MS.0, spd)..=to_display(units, SPEED_RANGE_MS.1, spd),
        )
        .text("speed")
        .suffix(suffix(units, spd))
        .clamping(SliderClamping::Never),
    );
    let mut c = false;
    ui.horizontal(|ui| {
        c |= ui.radio_value(&mut turn, Turn::Left, "left turn").changed();
        c |= ui
            .radio_value(&mut turn, Turn::Right, "right turn")
            .changed();
    });
    ui.weak("the track speeds of this steady turn drive a transient run");
    if a.changed() || b.changed() || c {
        vec![Command::SetControl(Control::Radius {
            radius: from_display(units, r, len),
            speed: from_display(units, v, spd),
            turn,
        })]
    } else {
        Vec::new()
    }
}
