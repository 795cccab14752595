//! The sandbox's terrain controls (docs/scene.md, "Ground that varies"): what the
//! heightfield is, the soil under each track outside every patch and the soil of each
//! patch, chosen from the scene's `[soils.NAME]` tables (undoable; a saved scene writes
//! them).

use super::widgets::show;
use crate::app::command::{Command, SoilPlace};
use crate::app::sim::Sim;
use crate::model::Side;
use crate::model::terrain::Shape;
use crate::units::{Dimension, System};

/// The scene's `[ground]` as the sandbox has it now (with the soils chosen here).
fn ground(sim: &Sim) -> &crate::scene::spec::GroundSpec {
    sim.picks()
        .ground
        .as_ref()
        .unwrap_or(&sim.scene().spec.ground)
}

/// A patch's outline in words.
fn outline(s: &Shape, units: System) -> String {
    let l = |x: f64| show(units, x, Dimension::Length, 1);
    match s {
        Shape::Rect([x0, y0, x1, y1]) => {
            format!("x {} to {}, y {} to {}", l(*x0), l(*x1), l(*y0), l(*y1))
        }
        Shape::Circle([x, y, r]) => format!("circle at {}, {}, radius {}", l(*x), l(*y), l(*r)),
        Shape::Polygon(v) => format!("polygon of {} vertices", v.len()),
    }
}

/// One soil chooser: the scene's named soils (and `[soil]` where `base` is allowed).
fn chooser(
    ui: &mut egui::Ui,
    id: &str,
    label: &str,
    current: Option<&str>,
    names: &[String],
    base: bool,
) -> Option<String> {
    let mut out = None;
    let shown = current.unwrap_or("[soil]");
    egui::ComboBox::new(id, label)
        .selected_text(shown)
        .width(120.0)
        .show_ui(ui, |ui| {
            if base
                && ui.selectable_label(current.is_none(), "[soil]").clicked()
                && current.is_some()
            {
                out = Some(String::new());
            }
            for n in names {
                let on = current == Some(n.as_str());
                if ui.selectable_label(on, n).clicked() && !on {
                    out = Some(n.clone());
                }
            }
        });
    out
}

/// The terrain's part of the Ground panel; `true` when the slope sliders apply (no
/// heightfield).
pub fn terrain_controls(
    ui: &mut egui::Ui,
    sim: &Sim,
    units: System,
    out: &mut Vec<Command>,
) -> bool {
    let model = sim.model();
    let names: Vec<String> = sim.scene().spec.soils.keys().cloned().collect();
    let g = ground(sim);
    let mut plane = true;
    if let (Some(file), Some(h)) = (g.text("heightfield"), model.heights()) {
        plane = false;
        let [x0, y0, x1, y1] = h.bounds();
        let (lo, hi) = h
            .heights
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
                (a.min(*z), b.max(*z))
            });
        let l = |x: f64| show(units, x, Dimension::Length, 1);
        ui.label(format!("heightfield {file}"));
        ui.weak(format!(
            "{} x {} samples over {} x {}, heights {} to {}; the slope under the vehicle is the plane fitted under the tracks at each step (edit the file or the scene to change it)",
            h.nx,
            h.ny,
            l(x1 - x0),
            l(y1 - y0),
            l(lo),
            l(hi)
        ));
    }
    if names.is_empty() {
        return plane;
    }
    for (side, key) in [(Side::Left, "soil_left"), (Side::Right, "soil_right")] {
        let label = format!("{} track", side.name());
        ui.horizontal(|ui| {
            if let Some(s) = chooser(ui, key, &label, g.text(key), &names, true) {
                out.push(Command::SetTerrainSoil {
                    place: SoilPlace::Track(side),
                    soil: s,
                });
            }
        })
        .response
        .on_hover_text(
            "the soil under this track outside every patch: [soil] or a [soils.NAME] of the scene",
        );
    }
    if let Some(t) = model.terrain.as_deref() {
        for (k, p) in t.patches.iter().enumerate() {
            ui.horizontal(|ui| {
                let current = t.soils.get(p.soil).map(|s| s.name.as_str());
                if let Some(s) = chooser(
                    ui,
                    &format!("patch {k}"),
                    &format!("patch {}", k + 1),
                    current,
                    &names,
                    false,
                ) {
                    out.push(Command::SetTerrainSoil {
                        place: SoilPlace::Patch(k),
                        soil: s,
                    });
                }
            })
            .response
            .on_hover_text(format!(
                "{}, blend {}: a run crossing it changes soil there",
                outline(&p.shape, units),
                show(units, p.blend, Dimension::Length, 2)
            ));
        }
    }
    plane
}
