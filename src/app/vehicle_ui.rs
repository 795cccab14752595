//! The vehicle panel: every parameter of [`Vehicle`], grouped (mass, running gear, centre
//! of gravity, track ends, power and resistance), in the user's units; and the solver
//! options a user would change (docs/model.md sections 4 and 6). A change is a
//! [`Command::SetVehicle`] or [`Command::SetOptions`]; the model refuses a value out of
//! range with the field and the reason, and the last good model stays.

use super::command::Command;
use super::param_ui::{Param, Units, param_row, significant};
use super::sandbox::App;
use crate::model::{Options, Vehicle};
use crate::units::{Dimension, System};

const LENGTH: Units = Units { si: "m", us: "in" };

/// A group of vehicle parameters: heading and `(index, parameter)`.
type Group = (&'static str, &'static [usize]);

/// The vehicle's parameters in field order (see [`value`]).
pub const VEHICLE_PARAMS: [Param; 12] = [
    Param {
        label: "weight W",
        field: "vehicle.weight",
        tip: "W: the vehicle's weight; the mass is W / g. It sets the normal stress under \
              the tracks (Eqs. A5, A6). Must be > 0.",
        dim: Dimension::Force,
        units: Units {
            si: "kN",
            us: "lbf",
        },
    },
    Param {
        label: "contact length L",
        field: "vehicle.contact_length",
        tip: "L: length of each track in contact with the ground (Figure A4); x = X / L. \
              Must be > 0.",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "track width D",
        field: "vehicle.track_width",
        tip: "D: width of each track; stresses act over D L (Eqs. A5, A6, A10). Must be > 0.",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "tread B",
        field: "vehicle.tread",
        tip: "B: centre-to-centre distance of the tracks (b = B / L); the tracks lie at \
              y = +-B/2. Must exceed the track width.",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "road-wheel spacing l",
        field: "vehicle.road_wheel_spacing",
        tip: "l: road-wheel spacing; the track-tension relief acts over one spacing at a \
              track end, beta = l / L (Eqs. A10-A24). In (0, L/2].",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "CG height H",
        field: "vehicle.cg_height",
        tip: "H: height of the centre of gravity above the ground (h = H / L); it sets the \
              load transfer between the tracks (Eqs. A5, A6). Must be >= 0.",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "CG offset C_X",
        field: "vehicle.cg_offset",
        tip: "C_X: position of the CG ahead of the centre of the contact (c_x = C_X / L, \
              Eqs. A5, A6, pivot offset A31). |C_X| < L/2.",
        dim: Dimension::Length,
        units: LENGTH,
    },
    Param {
        label: "yaw inertia I_z",
        field: "vehicle.yaw_inertia",
        tip: "I_z: moment of inertia about the vertical axis through the CG (the yaw \
              equation of motion, A46-A49; transient only). Must be > 0.",
        dim: Dimension::Inertia,
        units: Units {
            si: "kg m^2",
            us: "slug ft^2",
        },
    },
    Param {
        label: "approach angle theta_a",
        field: "vehicle.approach_angle",
        tip: "theta_a: angle of the track run at the front; a tight front run presses down \
              with T sin(theta_a) (Eqs. A11-A13). In [0, 90) deg.",
        dim: Dimension::Angle,
        units: Units {
            si: "deg",
            us: "deg",
        },
    },
    Param {
        label: "departure angle theta_d",
        field: "vehicle.departure_angle",
        tip: "theta_d: angle of the track run at the rear; a tight rear run presses down \
              with T sin(theta_d) (Eqs. A11-A13). In [0, 90) deg.",
        dim: Dimension::Angle,
        units: Units {
            si: "deg",
            us: "deg",
        },
    },
    Param {
        label: "sprocket power",
        field: "vehicle.sprocket_power",
        tip: "Power available at the sprockets, both tracks together; the speed limit trips \
              when the total power PT (A61) exceeds it. Must be > 0.",
        dim: Dimension::Power,
        units: Units { si: "kW", us: "hp" },
    },
    Param {
        label: "rolling resistance f_r",
        field: "vehicle.rolling_resistance",
        tip: "f_r: rolling-resistance coefficient, a force f_r N_j against each track's \
              motion (A46); also the initial shear displacement Delta_I = f_r L (A40) \
              unless set below. In [0, 1).",
        dim: Dimension::Dimensionless,
        units: Units { si: "", us: "" },
    },
];

const GROUPS: [Group; 5] = [
    ("mass", &[0, 7]),
    ("running gear", &[1, 2, 3, 4]),
    ("centre of gravity", &[5, 6]),
    ("track ends", &[8, 9]),
    ("power and resistance", &[10, 11]),
];

fn value(v: &Vehicle, k: usize) -> f64 {
    [
        v.weight,
        v.contact_length,
        v.track_width,
        v.tread,
        v.road_wheel_spacing,
        v.cg_height,
        v.cg_offset,
        v.yaw_inertia,
        v.approach_angle,
        v.departure_angle,
        v.sprocket_power,
        v.rolling_resistance,
    ][k]
}

fn set(v: &mut Vehicle, k: usize, x: f64) {
    *[
        &mut v.weight,
        &mut v.contact_length,
        &mut v.track_width,
        &mut v.tread,
        &mut v.road_wheel_spacing,
        &mut v.cg_height,
        &mut v.cg_offset,
        &mut v.yaw_inertia,
        &mut v.approach_angle,
        &mut v.departure_angle,
        &mut v.sprocket_power,
        &mut v.rolling_resistance,
    ][k] = x;
}

/// The vehicle panel (inside a collapsing section of the left panel).
pub fn vehicle_ui(ui: &mut egui::Ui, app: &mut App) {
    let system = app.view.units;
    let vehicle = app.sim.model.vehicle.clone();
    let mut out = Vec::new();
    let mut refusals = Vec::new();
    egui::Grid::new("vehicle").num_columns(2).show(ui, |ui| {
        for (heading, members) in GROUPS {
            ui.strong(heading);
            ui.end_row();
            for &k in members {
                let p = &VEHICLE_PARAMS[k];
                if let Some(x) = param_row(ui, p, value(&vehicle, k), system, &mut refusals) {
                    let mut v = vehicle.clone();
                    set(&mut v, k, x);
                    out.push(Command::SetVehicle(v));
                }
            }
        }
    });
    let mass = app.sim.model.mass;
    let shown = match system {
        System::Si => format!("{} kg", significant(mass)),
        System::Us => format!("{} lb", significant(mass / crate::units::LB)),
    };
    ui.weak(format!("mass m = W / g = {shown}"));
    out.extend(refusals.into_iter().map(Command::Warn));
    app.queue().extend(out);
}

const W_EPS: Param = Param {
    label: "slip smoothing w_eps",
    field: "solver.slip_regularisation",
    tip: "w_eps: the shear stress points along the slip, tau (w_x, w_y) / sqrt(w^2 + w_eps^2) \
          (docs/model.md section 6, A7-A9); in straight running it sets the predicted slip. In \
          (0, 0.1] m/s.",
    dim: Dimension::Speed,
    units: Units {
        si: "m/s",
        us: "ft/s",
    },
};

const DELTA_I: Param = Param {
    label: "initial shear Delta_I",
    field: "solver.initial_displacement",
    tip: "Delta_I: shear displacement of a belt element as it enters the contact (A40); the \
          report ties it to f_r L. Must be >= 0.",
    dim: Dimension::Length,
    units: LENGTH,
};

const GRAVITY: Param = Param {
    label: "gravity g",
    field: "solver.gravity",
    tip: "g: gravitational acceleration; the mass is W / g. Must be > 0.",
    dim: Dimension::Acceleration,
    units: Units {
        si: "m/s^2",
        us: "ft/s^2",
    },
};

/// The solver options panel: slip regularisation, initial displacement (auto = `f_r L`),
/// shear-box correction, nodes per panel, gravity. The tension rule is with the drive
/// controls.
pub fn options_ui(ui: &mut egui::Ui, app: &mut App) {
    let system = app.view.units;
    let opts = app.sim.model.options.clone();
    let mut out = Vec::new();
    let mut refusals = Vec::new();
    let mut push = |o: Options| out.push(Command::SetOptions(o));
    egui::Grid::new("solver options")
        .num_columns(2)
        .show(ui, |ui| {
            if let Some(x) = param_row(ui, &W_EPS, opts.slip_regularisation, system, &mut refusals)
            {
                push(Options {
                    slip_regularisation: x,
                    ..opts.clone()
                });
            }
            let d = app.sim.model.delta_i;
            if let Some(x) = param_row(ui, &DELTA_I, d, system, &mut refusals) {
                push(Options {
                    initial_displacement: Some(x),
                    ..opts.clone()
                });
            }
            if let Some(x) = param_row(ui, &GRAVITY, opts.gravity, system, &mut refusals) {
                push(Options {
                    gravity: x,
                    ..opts.clone()
                });
            }
            let label = ui.label("nodes per panel").on_hover_text(
                "Gauss-Legendre nodes per quadrature panel along each track (2 to 32); \
                 more nodes, smoother stress fields, slower solves",
            );
            let mut n = opts.nodes_per_panel;
            if ui
                .add(egui::DragValue::new(&mut n).range(2..=32).speed(0.1))
                .labelled_by(label.id)
                .changed()
                && n != opts.nodes_per_panel
            {
                push(Options {
                    nodes_per_panel: n,
                    ..opts.clone()
                });
            }
            ui.end_row();
        });
    let mut auto = opts.initial_displacement.is_none();
    if ui
        .checkbox(&mut auto, "Delta_I = f_r L (the report's choice)")
        .changed()
    {
        push(Options {
            initial_displacement: if auto {
                None
            } else {
                Some(app.sim.model.delta_i)
            },
            ..opts.clone()
        });
    }
    let mut corr = opts.shear_box_correction;
    if ui
        .checkbox(&mut corr, "shear-box correction G_e = G x 4 in / L")
        .on_hover_text(
            "the footnote to A7: the stiffness measured in the 4 in box, scaled to the track",
        )
        .changed()
    {
        push(Options {
            shear_box_correction: corr,
            ..opts.clone()
        });
    }
    out.extend(refusals.into_iter().map(Command::Warn));
    app.queue().extend(out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_is_in_one_group_and_reads_back() {
        let mut seen = [0; 12];
        for (_, m) in GROUPS {
            for &k in m {
                seen[k] += 1;
            }
        }
        assert_eq!(seen, [1; 12]);
        let mut v = crate::presets::m113();
        for k in 0..12 {
            set(
                &mut v,
                k,
                0.25 + 0.01 * f64::from(u8::try_from(k).unwrap_or(0)),
            );
        }
        for k in 0..12 {
            let want = 0.25 + 0.01 * f64::from(u8::try_from(k).unwrap_or(0));
            assert!((value(&v, k) - want).abs() < 1e-15);
        }
        for p in VEHICLE_PARAMS.iter().chain([&W_EPS, &DELTA_I, &GRAVITY]) {
            assert!(p.dim.factor(p.units.si).is_some(), "{}", p.field);
            assert!(p.dim.factor(p.units.us).is_some(), "{}", p.field);
        }
    }
}
