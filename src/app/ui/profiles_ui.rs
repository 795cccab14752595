//! Stress profiles along the tracks (`egui_plot`), below the 3D view: normal stress, shear
//! stress (magnitude and its x and y parts), slip speed and shear displacement against the
//! position along each track, both tracks, with the hovered (or else the pinned) point
//! marked. This is how the report and the textbooks show a distribution.

use egui_plot::{Line, LineStyle, Plot, PlotPoints, Points, VLine};

use super::Panel;
use super::pick_ui::Place;
use super::plot_axes::with_value_axis;
use crate::app::pick::{Hit, node_near};
use crate::model::{NodeSample, Side, Solution};
use crate::overlay::labels::quantity;
use crate::overlay::palette;
use crate::units::{Dimension, System};

/// One plotted quantity of a node, in SI: name, dimension, value (`None`: not defined).
pub type Quantity = (&'static str, Dimension, fn(&NodeSample) -> Option<f64>);

/// The plots: each a title and the quantities drawn in it (the first solid, the second
/// in long dashes, the third in short dashes).
pub const PLOTS: [(&str, &[Quantity]); 4] = [
    (
        "normal stress",
        &[("normal stress", Dimension::Pressure, |n| {
            Some(n.normal_stress)
        })],
    ),
    (
        "shear stress",
        &[
            ("|tau|", Dimension::Pressure, |n| Some(n.shear_magnitude())),
            ("tau_x", Dimension::Pressure, |n| Some(n.shear[0])),
            ("tau_y", Dimension::Pressure, |n| Some(n.shear[1])),
        ],
    ),
    (
        "slip speed",
        &[("slip speed", Dimension::Speed, |n| Some(n.slip_speed()))],
    ),
    (
        "shear displacement",
        &[("shear displacement", Dimension::Length, |n| n.displacement)],
    ),
];

/// The points of `q` along `track` of `sol`: (position along the track, value), in `units`.
#[must_use]
pub fn series(sol: &Solution, track: Side, q: &Quantity, units: System) -> Vec<[f64; 2]> {
    let (_, dim, f) = q;
    sol.tracks[track]
        .nodes
        .iter()
        .filter_map(|n| f(n).map(|v| [units.value(n.x, Dimension::Length), units.value(v, *dim)]))
        .collect()
}

/// The runs of one soil along `track` of `sol`: `(soil index, first x, last x)` of the
/// nodes (body x, m), rear to front.
#[must_use]
pub fn soil_runs(sol: &Solution, track: Side) -> Vec<(u16, f64, f64)> {
    let mut out: Vec<(u16, f64, f64)> = Vec::new();
    for n in &sol.tracks[track].nodes {
        match out.last_mut() {
            Some((k, _, end)) if *k == n.soil => *end = n.x,
            _ => out.push((n.soil, n.x, n.x)),
        }
    }
    out
}

/// Where the soil changes along each track, in words ("left: sand to x = 0.31 m, then
/// clay"); `None` when each track is on one soil.
fn soil_words(model: &crate::model::Model, sol: &Solution, units: System) -> Option<String> {
    let t = model.terrain.as_deref()?;
    let mut parts = Vec::new();
    for j in Side::BOTH {
        let runs = soil_runs(sol, j);
        if runs.len() < 2 {
            continue;
        }
        let words: Vec<String> = runs
            .iter()
            .enumerate()
            .map(|(i, (k, _, end))| {
                let name = t.soil_name(usize::from(*k));
                if i + 1 < runs.len() {
                    format!(
                        "{name} to x = {}",
                        quantity(units, *end, Dimension::Length, 2)
                    )
                } else {
                    name.to_owned()
                }
            })
            .collect();
        parts.push(format!("{}: {}", j.name(), words.join(", then ")));
    }
    (!parts.is_empty()).then(|| {
        format!(
            "soils along the tracks (rear to front) {}",
            parts.join("; ")
        )
    })
}

/// The place marked in the profiles: the hovered track point, else the pinned one;
/// `(track, body X, whether pinned)`.
#[must_use]
pub fn marked(hover: Option<&Hit>, pinned: Option<Place>) -> Option<(Side, f64, bool)> {
    if let Some(Hit::Track(t)) = hover {
        return Some((t.track, t.x, false));
    }
    match pinned {
        Some(Place::Track { track, x }) => Some((track, x, true)),
        _ => None,
    }
}

fn colour(c: palette::Rgba) -> egui::Color32 {
    egui::Color32::from_rgb(c[0], c[1], c[2])
}

/// The profiles strip.
pub fn profiles_ui(ui: &mut egui::Ui, cx: &mut Panel<'_>) {
    let units = cx.view.units;
    let sol = cx.sim.solution();
    let pinned = cx.view.pick.pinned.as_ref().map(|p| p.place);
    let mark = marked(cx.view.pick.hover.as_ref(), pinned)
        .and_then(|(track, x, pinned)| node_near(sol, track, x).map(|(_, n)| (track, *n, pinned)));
    let len = Dimension::Length;
    // Two lines, each truncated at the strip's width: one label per line, so that no row
    // is wider than the strip (two truncated labels in a row pushed the strip, and the
    // fourth plot with it, under the side panel).
    ui.horizontal(|ui| {
        ui.strong("Along the tracks");
        let text = match &mark {
            Some((track, n, pinned)) => egui::RichText::new(format!(
                "marked: {} track at x = {} ({}): normal {}, shear {}",
                track.name(),
                quantity(units, n.x, len, 2),
                if *pinned { "pinned" } else { "hovered" },
                quantity(units, n.normal_stress, Dimension::Pressure, 1),
                quantity(units, n.shear_magnitude(), Dimension::Pressure, 1),
            )),
            None => {
                egui::RichText::new("hover a belt in the view to mark a point; click to pin it")
                    .weak()
            }
        };
        ui.add(egui::Label::new(text).truncate());
    });
    let soils = soil_words(cx.sim.model(), sol, units);
    let legend = format!(
        "x: {} forward of the contact centre; left blue, right orange; shear: |tau| solid, tau_x long dashes, tau_y short dashes{}",
        units.unit(len),
        if soils.is_some() {
            "; dotted: soil edges"
        } else {
            ""
        }
    );
    ui.add(egui::Label::new(egui::RichText::new(legend).weak()).truncate());
    if let Some(text) = soils {
        ui.add(egui::Label::new(egui::RichText::new(text).weak()).truncate());
    }
    // The name above each plot and only the unit on its y axis (as the time plots do), so
    // that no axis label is longer than the plot is high.
    let height = (ui.available_height() - 8.0 - ui.text_style_height(&egui::TextStyle::Body))
        .max(super::plot_axes::MIN_PLOT_HEIGHT);
    let styles = [
        LineStyle::Solid,
        LineStyle::dashed_loose(),
        LineStyle::dashed_dense(),
    ];
    ui.columns(PLOTS.len(), |cols| {
        for (ui, (title, quantities)) in cols.iter_mut().zip(PLOTS) {
            let unit = units.unit(quantities[0].1);
            ui.label(format!("{title} ({unit})"));
            with_value_axis(Plot::new(("profile", title)), unit)
                .height(height)
                .x_axis_label(format!("x ({})", units.unit(len)))
                .allow_scroll(false)
                .allow_drag(false)
                .show(ui, |p| {
                    for j in Side::BOTH {
                        let c = colour(palette::SIDES[j]);
                        for (q, style) in quantities.iter().zip(styles) {
                            let name = if quantities.len() > 1 {
                                format!("{} {}", q.0, j.name())
                            } else {
                                j.name().to_owned()
                            };
                            p.line(
                                Line::new(name, PlotPoints::from(series(sol, j, q, units)))
                                    .color(c)
                                    .style(style),
                            );
                        }
                    }
                    // Where the soil changes along a track (a terrain's patch edge).
                    for j in Side::BOTH {
                        let runs = soil_runs(sol, j);
                        for w in runs.windows(2) {
                            let x = 0.5 * (w[0].2 + w[1].1);
                            p.vline(
                                VLine::new(format!("soil edge {}", j.name()), units.value(x, len))
                                    .color(colour(palette::SIDES[j]))
                                    .style(LineStyle::dotted_dense()),
                            );
                        }
                    }
                    if let Some((track, n, _)) = &mark {
                        let c = colour(palette::PICK);
                        p.vline(VLine::new("marked", units.value(n.x, len)).color(c));
                        let pts: Vec<[f64; 2]> = quantities
                            .iter()
                            .filter_map(|(_, dim, f)| {
                                f(n).map(|v| [units.value(n.x, len), units.value(v, *dim)])
                            })
                            .collect();
                        p.points(
                            Points::new(format!("marked {}", track.name()), pts)
                                .color(c)
                                .radius(4.0),
                        );
                    }
                });
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_are_the_nodes_in_the_chosen_units() {
        let (_, sol) = crate::presets::default_turn();
        let nodes = &sol.tracks[Side::Right].nodes;
        let s = series(&sol, Side::Right, &PLOTS[0].1[0], System::Si);
        assert_eq!(s.len(), nodes.len());
        assert!((s[3][0] - nodes[3].x).abs() < 1e-12);
        assert!((s[3][1] - nodes[3].normal_stress / 1e3).abs() < 1e-9, "kPa");
        let us = series(&sol, Side::Right, &PLOTS[2].1[0], System::Us);
        assert!((us[3][0] - nodes[3].x / 0.3048).abs() < 1e-9);
        assert!((us[3][1] - nodes[3].slip_speed() / 0.3048).abs() < 1e-9);
        // The x part of the shear stress is signed, the magnitude is not.
        let tx = series(&sol, Side::Right, &PLOTS[1].1[1], System::Si);
        assert!(tx.iter().any(|p| p[1] < 0.0) || tx.iter().any(|p| p[1] > 0.0));
        let mag = series(&sol, Side::Right, &PLOTS[1].1[0], System::Si);
        assert!(mag.iter().all(|p| p[1] >= 0.0));
        assert!(marked(None, None).is_none());
        let pin = Place::Track {
            track: Side::Left,
            x: 0.4,
        };
        assert_eq!(marked(None, Some(pin)), Some((Side::Left, 0.4, true)));
    }
}
