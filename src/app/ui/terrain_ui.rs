//! The sandbox's terrain controls (docs/scene.md, "Ground that varies"): what the
//! heightfield is, the soil under each track outside every patch and the soil of each
//! patch, chosen from the scene's `[soils.NAME]` tables (undoable; a saved scene writes
//! them).

use super::widgets::show;
use crate::app::command::{Command, GroundEdit, SoilPlace};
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
        .width(96.0)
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
        let [lo, hi] = h.range();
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
        heightfield_controls(ui, sim, units, out);
        return plane;
    }
    for (side, key) in [(Side::Left, "soil_left"), (Side::Right, "soil_right")] {
        let label = format!("{} track", side.name());
        ui.horizontal(|ui| {
            if let Some(s) = chooser(ui, key, &label, g.text(key), &names, true) {
                out.push(Command::EditGround(GroundEdit::Soil {
                    place: SoilPlace::Track(side),
                    soil: s,
                }));
            }
        })
        .response
        .on_hover_text(
            "the soil under this track outside every patch: [soil] or a [soils.NAME] of the scene",
        );
    }
    patch_controls(ui, sim, units, &names, out);
    heightfield_controls(ui, sim, units, out);
    plane
}

/// The patch list: each patch's soil, blend and a remove button; a new patch under the
/// vehicle.
fn patch_controls(
    ui: &mut egui::Ui,
    sim: &Sim,
    units: System,
    names: &[String],
    out: &mut Vec<Command>,
) {
    let model = sim.model();
    if let Some(t) = model.terrain.as_deref() {
        for (k, p) in t.patches.iter().enumerate() {
            ui.horizontal(|ui| {
                let current = t.soils.get(p.soil).map(|s| s.name.as_str());
                let label = format!("patch {}", k + 1);
                if let Some(s) = chooser(ui, &format!("patch {k}"), &label, current, names, false) {
                    out.push(Command::EditGround(GroundEdit::Soil {
                        place: SoilPlace::Patch(k),
                        soil: s,
                    }));
                }
                let mut blend = units.value(p.blend, Dimension::Length);
                let r = ui
                    .add(
                        egui::DragValue::new(&mut blend)
                            .range(0.0..=f64::MAX)
                            .speed(0.05)
                            .suffix(format!(" {}", units.unit(Dimension::Length))),
                    )
                    .on_hover_text(
                        "blend: the width over which the soil changes at the patch's edge",
                    );
                if r.changed() {
                    let si = blend
                        * Dimension::Length
                            .factor(units.unit(Dimension::Length))
                            .unwrap_or(1.0);
                    out.push(Command::EditGround(GroundEdit::Blend {
                        patch: k,
                        blend: si,
                    }));
                }
                if ui
                    .small_button("x")
                    .on_hover_text("remove this patch")
                    .clicked()
                {
                    out.push(Command::EditGround(GroundEdit::RemovePatch(k)));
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
    // A new patch: a 10 m square of a scene soil about where the vehicle stands.
    let id = egui::Id::unique("new patch soil");
    let mut soil: String = ui
        .data(|d| d.get_temp(id))
        .unwrap_or_else(|| names[0].clone());
    ui.horizontal(|ui| {
        if let Some(s) = chooser(ui, "new patch", "new", Some(&soil), names, false) {
            soil = s;
        }
        if ui
            .button("add here")
            .on_hover_text("a 10 m square patch of this soil centred under the vehicle, blended over 0.5 m (a transient run's: patches apply to runs)")
            .clicked()
        {
            let [x, y, _] = sim.solution().pose;
            out.push(Command::EditGround(GroundEdit::AddPatch {
                soil: soil.clone(),
                rect: [x - 5.0, y - 5.0, x + 5.0, y + 5.0],
                blend: 0.5,
            }));
        }
    });
    ui.data_mut(|d| d.insert_temp(id, soil));
}

/// The heightfield's file and lie, typed in and applied (or removed): a collapsed section.
fn heightfield_controls(ui: &mut egui::Ui, sim: &Sim, units: System, out: &mut Vec<Command>) {
    let g = ground(sim);
    let model = sim.model();
    let id = egui::Id::unique("heightfield edit");
    let len = Dimension::Length;
    let factor = len.factor(units.unit(len)).unwrap_or(1.0);
    // file, size x, size y, low, high (display units; empty low/high for a CSV).
    let mut f: [String; 5] = ui.data(|d| d.get_temp(id)).unwrap_or_else(|| {
        let num = |x: f64| crate::units::tidy_number(x / factor);
        let h = model.heights();
        let size = h.map(|h| {
            let b = h.bounds();
            [b[2] - b[0], b[3] - b[1]]
        });
        let range = g
            .raw("height_range")
            .and_then(|_| h.map(crate::model::terrain::HeightGrid::range));
        [
            g.text("heightfield").unwrap_or("").to_owned(),
            size.map_or_else(String::new, |s| num(s[0])),
            size.map_or_else(String::new, |s| num(s[1])),
            range.map_or_else(String::new, |r| num(r[0])),
            range.map_or_else(String::new, |r| num(r[1])),
        ]
    });
    egui::CollapsingHeader::new("heightfield").show(ui, |ui| {
        let unit = units.unit(len);
        ui.horizontal(|ui| {
            ui.label("file");
            ui.add(egui::TextEdit::singleline(&mut f[0]).hint_text("hill.png or heights.csv").desired_width(130.0));
        });
        ui.horizontal(|ui| {
            ui.label(format!("size x, y ({unit})"));
            ui.add(egui::TextEdit::singleline(&mut f[1]).desired_width(50.0));
            ui.add(egui::TextEdit::singleline(&mut f[2]).desired_width(50.0));
        });
        ui.horizontal(|ui| {
            ui.label(format!("PNG black, white ({unit})"));
            ui.add(egui::TextEdit::singleline(&mut f[3]).desired_width(50.0));
            ui.add(egui::TextEdit::singleline(&mut f[4]).desired_width(50.0));
        });
        ui.horizontal(|ui| {
            if ui.button("apply").on_hover_text("read the file (relative to the scene's folder) and drive over it; the grid is centred on the origin").clicked() {
                let num = |s: &str| s.trim().parse::<f64>().ok().map(|x| x * factor);
                match (num(&f[1]), num(&f[2])) {
                    (Some(x), Some(y)) => {
                        let range = match (num(&f[3]), num(&f[4])) {
                            (Some(a), Some(b)) => Some([a, b]),
                            _ => None,
                        };
                        out.push(Command::EditGround(GroundEdit::Heightfield(Some(
                            crate::app::command::HeightfieldEdit {
                                file: f[0].trim().to_owned(),
                                size: [x, y],
                                height_range: range,
                                origin: None,
                            },
                        ))));
                    }
                    _ => out.push(Command::Warn(format!(
                        "not taken: the heightfield's size must be two numbers in {unit}"
                    ))),
                }
            }
            if g.text("heightfield").is_some() && ui.button("remove").on_hover_text("back to the plane").clicked() {
                out.push(Command::EditGround(GroundEdit::Heightfield(None)));
            }
        });
    });
    ui.data_mut(|d| d.insert_temp(id, f));
}
