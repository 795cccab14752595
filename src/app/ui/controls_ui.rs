//! Drive controls: mode, track speeds, steering ratio and speed or radius and speed (the
//! radius controls are in `radius_ui`), slope and heading, the
//! tension rule. Values may be typed beyond the sliders' ranges; the model refuses what
//! it cannot take, with the reason, and the last good state stays.

use std::cell::RefCell;

use egui::{Slider, SliderClamping};

use super::Panel;
use super::correction::{self, Outcome};
use super::widgets::{from_display, parse_typed, suffix, to_display};
use crate::app::command::{Command, Control, Mode};
use crate::model::{TensionRule, Turn};
use crate::units::{Dimension, System};

/// One drive slider: the field's dotted key (as in scenes, `drive.left`), its label,
/// dimension and slider range (SI), logarithmic or not.
pub(super) struct Field {
    /// Dotted key of the scene field (`drive.speed`), named when typed text is refused.
    pub key: &'static str,
    /// The slider's label.
    pub label: &'static str,
    /// Dimension of the value.
    pub dim: Dimension,
    /// Slider range, SI (values may be typed beyond it).
    pub range: std::ops::RangeInclusive<f64>,
    /// Logarithmic slider.
    pub log: bool,
    /// What the value means, beyond the label (the hover text; may be empty).
    pub hint: &'static str,
}

/// What a drive slider gave this frame: a new SI value, or typed text refused with the
/// field's name and the reason.
pub(super) enum Edit {
    /// The new value, SI.
    Value(f64),
    /// Typed text that is not a quantity of the field's dimension (a [`Command::Refuse`]).
    Refused(Command),
}

/// A slider of the SI value `si` of `field`, shown in `system`'s unit. Its value box takes
/// typed text with or without a unit ("64 ft", "20 ft/s"; a plain number is in the unit
/// shown); text of another dimension is refused naming the field. Holding Shift while
/// dragging moves it a tenth as fast (fine drag).
pub(super) fn quantity_slider(
    ui: &mut egui::Ui,
    si: f64,
    field: &Field,
    system: System,
) -> Option<Edit> {
    let dim = field.dim;
    let old = to_display(system, si, dim);
    let mut v = old;
    let range =
        to_display(system, *field.range.start(), dim)..=to_display(system, *field.range.end(), dim);
    let unit = system.unit(dim);
    let enter = ui.input(|i| i.key_pressed(egui::Key::Enter));
    let refuse = |e: String| {
        Edit::Refused(Command::Refuse {
            key: field.key,
            reason: format!("{}: {e}", field.label),
        })
    };
    // Refused text kept for correction, in the slider's place, the label after it.
    let width =
        ui.spacing().slider_width + ui.spacing().interact_size.x + ui.spacing().item_spacing.x;
    let kept = correction::kept(ui.ctx(), field.key)
        .then(|| {
            ui.horizontal(|ui| {
                let (outcome, r) = correction::show(ui, field.key, si, None, field.label, width)?;
                let l = ui.colored_label(ui.visuals().error_fg_color, field.label);
                r.labelled_by(l.id);
                Some(outcome)
            })
            .inner
        })
        .flatten();
    if let Some(outcome) = kept {
        return match outcome {
            Outcome::Editing | Outcome::Cancel => None,
            Outcome::Commit(t) => Some(match parse_typed(&t, dim, unit) {
                Ok(v) => {
                    correction::drop(ui.ctx(), field.key);
                    Edit::Value(from_display(system, v, dim))
                }
                Err(e) => {
                    correction::keep(ui.ctx(), field.key, &t, si, enter);
                    refuse(e)
                }
            }),
        };
    }
    let error = RefCell::new(None::<(String, String)>);
    let r = ui.add(
        slider(&mut v, range, field.label, &suffix(system, dim))
            .logarithmic(field.log)
            .custom_parser(|t| match parse_typed(t, dim, unit) {
                Ok(v) => Some(v),
                Err(e) => {
                    *error.borrow_mut() = Some((t.to_owned(), e));
                    None
                }
            }),
    );
    let hint = if field.hint.is_empty() {
        String::new()
    } else {
        format!(", {}", field.hint)
    };
    let r = r.on_hover_text(format!(
        "{} ({}{hint}): drag (hold Shift for a fine drag), or click the value and type it with or without a unit ({})",
        field.label,
        field.key,
        dim.accepted().into_iter().filter(|u| !u.is_empty()).collect::<Vec<_>>().join(", ")
    ));
    if let Some((t, e)) = error.into_inner() {
        correction::keep(ui.ctx(), field.key, &t, si, enter);
        return Some(refuse(e));
    }
    // Fine drag: with Shift the value follows the pointer's motion at a tenth of the
    // slider's scale (and does not jump to the pointer when the drag starts).
    let dragging = r.dragged() || r.drag_started() || r.drag_stopped();
    if !field.log && dragging && ui.input(|i| i.modifiers.shift) {
        let span = to_display(system, *field.range.end(), dim)
            - to_display(system, *field.range.start(), dim);
        let dx = if r.drag_started() || r.drag_stopped() {
            0.0
        } else {
            f64::from(r.drag_delta().x)
        };
        let width = f64::from(r.rect.width().max(1.0));
        v = old + dx * span / width * FINE_DRAG;
        if v == old {
            return None;
        }
        return Some(Edit::Value(from_display(system, v, dim)));
    }
    if !r.changed() {
        return None;
    }
    Some(Edit::Value(from_display(system, v, dim)))
}

/// Fraction of the pointer's motion a speed slider follows while Shift is held.
pub const FINE_DRAG: f64 = 0.1;

/// Splits slider edits: the new values (`None` where unchanged) and the refusals go to `out`.
pub(super) fn values<const N: usize>(
    edits: [Option<Edit>; N],
    out: &mut Vec<Command>,
) -> [Option<f64>; N] {
    edits.map(|e| match e {
        Some(Edit::Value(v)) => Some(v),
        Some(Edit::Refused(c)) => {
            out.push(c);
            None
        }
        None => None,
    })
}

const LEFT: Field = Field {
    key: "drive.left",
    label: "left track",
    dim: Dimension::Speed,
    range: -5.0..=20.0,
    log: false,
    hint: "",
};
const RIGHT: Field = Field {
    key: "drive.right",
    label: "right track",
    ..LEFT
};
const RATIO: Field = Field {
    key: "drive.ratio",
    label: "steering ratio",
    dim: Dimension::Dimensionless,
    range: 1.0..=4.0,
    log: false,
    hint: "",
};
const SPEED: Field = Field {
    key: "drive.speed",
    label: "speed",
    range: 0.1..=20.0,
    ..LEFT
};
const SLOPE: Field = Field {
    key: "ground.slope",
    label: "slope",
    dim: Dimension::Angle,
    range: 0.0..=(40.0 * std::f64::consts::PI / 180.0),
    log: false,
    hint: "",
};
const HEADING: Field = Field {
    key: "ground.aspect",
    label: "heading",
    dim: Dimension::Angle,
    range: -std::f64::consts::PI..=std::f64::consts::PI,
    log: false,
    hint: "the angle, counter-clockwise, from the up-slope direction to the hull's heading: 0 climbs, 180 deg descends, 90 deg traverses with the up-slope side on the right",
};

/// The drive and ground fields of this panel and the radius controls, for naming a scene
/// key as the panel labels it ([`super::widgets::field_name`]).
pub(super) const FIELDS: [&Field; 7] = [
    &LEFT,
    &RIGHT,
    &RATIO,
    &SPEED,
    &SLOPE,
    &HEADING,
    &super::radius_ui::RADIUS,
];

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
        // Typed text is read once, on Return or when the field loses focus: a partial
        // value ("17 f") is neither applied nor refused while it is being typed.
        .update_while_editing(false)
}

/// The track speeds the sliders show: while a transient scene's own histories drive the
/// run, their speeds at the current time (the sliders follow the drive), else the
/// controls'.
fn shown_tracks(sim: &crate::app::sim::Sim, left: f64, right: f64) -> (f64, f64) {
    if sim.mode() == Mode::Transient && sim.transient().scene_drive {
        let [l, r] = sim.drive().speeds(sim.time());
        (l, r)
    } else {
        (left, right)
    }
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
            let (left, right) = shown_tracks(sim, left, right);
            let [a, b] = values(
                [
                    quantity_slider(ui, left, &LEFT, system),
                    quantity_slider(ui, right, &RIGHT, system),
                ],
                &mut out,
            );
            if a.is_some() || b.is_some() {
                out.push(Command::SetControl(Control::Tracks {
                    left: a.unwrap_or(left),
                    right: b.unwrap_or(right),
                }));
            }
            ui.weak("keys: up/down speed, left/right steer");
        }
        Control::Ratio {
            ratio,
            speed,
            mut turn,
        } => {
            let [a, b] = values(
                [
                    quantity_slider(ui, ratio, &RATIO, system),
                    quantity_slider(ui, speed, &SPEED, system),
                ],
                &mut out,
            );
            let c = turn_radio(ui, &mut turn);
            ui.weak("keys: up/down speed, left/right ratio -/+ 0.05");
            if a.is_some() || b.is_some() || c {
                out.push(Command::SetControl(Control::Ratio {
                    ratio: a.unwrap_or(ratio),
                    speed: b.unwrap_or(speed),
                    turn,
                }));
            }
        }
        Control::Radius { .. } => {
            out.extend(super::radius_ui::radius_sliders(ui, sim, cx.view.units));
        }
    }
    // Below the controls, not above: the note goes when a control takes over, and above
    // them its going moved the sliders up under the pointer (and shifted their ids), so
    // that pressing the left-track slider set the right track too.
    if sim.mode() == Mode::Transient && sim.transient().scene_drive {
        ui.label("driven by the scene's track-speed histories (moving a control takes over)");
    }
    ui.separator();
    ui.heading("Ground");
    let plane = super::terrain_ui::terrain_controls(ui, sim, system, &mut out);
    let g = sim.ground();
    let [a, b] = if plane {
        values(
            [
                quantity_slider(ui, g.slope, &SLOPE, system),
                quantity_slider(ui, g.aspect, &HEADING, system),
            ],
            &mut out,
        )
    } else {
        [None, None]
    };
    if a.is_some() || b.is_some() {
        out.push(Command::SetGround {
            slope_rad: a.unwrap_or(g.slope),
            heading_rad: b.unwrap_or(g.aspect),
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
