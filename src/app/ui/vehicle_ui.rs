//! The vehicle panel: every vehicle parameter of the registry, grouped (mass, running gear,
//! centre of gravity, track ends, power and resistance), in the user's units; and the
//! solver options a user would change (docs/model.md sections 4 and 6). A change is a
//! [`Command::SetParam`] (or [`Command::SetOptions`] for the switches); the model refuses a
//! value out of range with the field and the reason, the field is marked, and the last
//! good model stays.

use super::Panel;
use super::widgets::{param_rows, significant};
use crate::app::command::Command;
use crate::model::Options;
use crate::model::registry::{self, Section};
use crate::units::System;

/// The headings of the vehicle panel, in order; each shows the vehicle parameters whose
/// registry `group` it is.
const GROUPS: [&str; 5] = [
    "mass",
    "running gear",
    "centre of gravity",
    "track ends",
    "power and resistance",
];

/// The vehicle panel (inside a collapsing section of the left panel).
pub fn vehicle_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let system = cx.view.units;
    let params = cx.sim.model().parameters();
    let mut out = Vec::new();
    egui::Grid::new("vehicle").num_columns(2).show(ui, |ui| {
        for heading in GROUPS {
            ui.strong(heading);
            ui.end_row();
            let members = registry::section(Section::Vehicle).filter(|p| p.group == heading);
            param_rows(ui, members, &params, cx.sim, system, &mut out);
        }
    });
    let mass = cx.sim.model().mass;
    let shown = match system {
        System::Si => format!("{} kg", significant(mass)),
        System::Us => format!("{} lb", significant(mass / crate::units::LB)),
    };
    ui.weak(format!("mass m = W / g = {shown}"));
    cx.extend(out);
}

/// The solver options the panel shows as rows, in order (the tension rule is with the
/// drive controls; nodes per panel is an integer spinner).
const OPTION_ROWS: [&str; 3] = [
    "solver.slip_regularisation",
    "solver.initial_displacement",
    "solver.gravity",
];

/// The solver options panel: slip regularisation, initial displacement (auto = `f_r L`),
/// shear-box correction, nodes per panel, gravity. The tension rule is with the drive
/// controls.
pub fn options_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let system = cx.view.units;
    let params = cx.sim.model().parameters();
    let opts = cx.sim.model().options.clone();
    let mut out = Vec::new();
    egui::Grid::new("solver options")
        .num_columns(2)
        .show(ui, |ui| {
            let rows = OPTION_ROWS.iter().filter_map(|k| registry::param(k));
            param_rows(ui, rows, &params, cx.sim, system, &mut out);
            if let Some(p) = registry::param("solver.nodes_per_panel") {
                let label = ui
                    .label(p.label)
                    .on_hover_text(super::widgets::tip(p, &params));
                let mut n = opts.nodes_per_panel;
                if ui
                    .add(egui::DragValue::new(&mut n).range(2..=32).speed(0.1))
                    .labelled_by(label.id)
                    .changed()
                    && n != opts.nodes_per_panel
                {
                    out.push(Command::SetParam {
                        key: p.key,
                        value: n as f64,
                    });
                }
                ui.end_row();
            }
        });
    let mut auto = opts.initial_displacement.is_none();
    if ui
        .checkbox(&mut auto, "Delta_I = f_r L (the report's choice)")
        .changed()
    {
        out.push(Command::SetOptions(Options {
            initial_displacement: if auto {
                None
            } else {
                Some(cx.sim.model().delta_i)
            },
            ..opts.clone()
        }));
    }
    for f in &registry::FLAGS {
        let mut on = (f.get)(&params);
        if ui
            .checkbox(&mut on, f.label)
            .on_hover_text(format!("{} ({})", f.description, f.equation))
            .changed()
        {
            let mut p = params.clone();
            (f.set)(&mut p, on);
            out.push(Command::SetOptions(p.options));
        }
    }
    cx.extend(out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_vehicle_parameter_is_in_one_group_and_every_row_is_a_parameter() {
        for p in registry::section(Section::Vehicle) {
            assert_eq!(
                GROUPS.iter().filter(|g| **g == p.group).count(),
                1,
                "{}",
                p.key
            );
        }
        for k in OPTION_ROWS {
            assert!(registry::param(k).is_some(), "{k}");
        }
    }

    #[test]
    fn every_parameter_has_display_units_of_its_dimension() {
        for p in &registry::PARAMS {
            assert!(p.dimension.factor(p.units.si).is_some(), "{}", p.key);
            assert!(p.dimension.factor(p.units.us).is_some(), "{}", p.key);
        }
    }
}
