//! The "Limits" window: the speed limit against turn radius for the current soil and
//! vehicle, one marker shape and colour per governing criterion (names from
//! [`crate::model::limits::Criterion::name`]), and the turn radius against steering ratio
//! at the current speed; the operating point marked on both. Reads the data computed in
//! the logic ([`crate::app::limits_chart`]); values in the user's units.

use egui::Color32;
use egui_plot::{Corner, Legend, Line, MarkerShape, Plot, Points};

use super::Panel;
use super::widgets::{show, suffix, to_display};
use crate::model::limits::Criterion;
use crate::units::Dimension;

/// Marker and colour of a criterion.
fn style(c: Criterion) -> (MarkerShape, Color32) {
    match c {
        Criterion::Power => (MarkerShape::Circle, Color32::from_rgb(230, 160, 40)),
        Criterion::SlipJump { .. } => (MarkerShape::Diamond, Color32::from_rgb(200, 60, 200)),
        Criterion::PivotAtFront => (MarkerShape::Square, Color32::from_rgb(70, 150, 240)),
        Criterion::RadiusJump => (MarkerShape::Up, Color32::from_rgb(120, 200, 120)),
        Criterion::RollOver => (MarkerShape::Cross, Color32::from_rgb(230, 70, 70)),
        Criterion::SpinOut => (MarkerShape::Asterisk, Color32::from_rgb(240, 240, 90)),
        Criterion::SearchBound => (MarkerShape::Down, Color32::GRAY),
    }
}

/// The window (when open).
pub fn charts_window(ctx: &egui::Context, cx: &mut Panel<'_>) {
    let mut open = cx.io.charts_open;
    egui::Window::new("Limits")
        .open(&mut open)
        .default_pos([300.0, 70.0])
        .default_size([560.0, 620.0])
        .show(ctx, |ui| charts_ui(ui, cx));
    cx.io.charts_open = open;
}

#[expect(
    clippy::too_many_lines,
    reason = "the panel top to bottom as it appears, one chart after the other"
)]
fn charts_ui(ui: &mut egui::Ui, cx: &Panel<'_>) {
    let mark = ui.visuals().strong_text_color();
    let units = cx.view.units;
    let (len, spd) = (Dimension::Length, Dimension::Speed);
    let sol = cx.sim.solution();
    let here_r = sol.radius().filter(|r| r.is_finite());
    let here_v = sol.speed();
    let Some(c) = &cx.io.charts.charts else {
        ui.spinner();
        ui.label("computing the speed limits...");
        return;
    };
    let turn = c.key.turn.as_str();
    ui.horizontal(|ui| {
        ui.label(format!(
            "{turn} turns; {} radii, {} ratios; computed in {:.2} s",
            c.limits.len(),
            c.ratios.len(),
            c.elapsed_s
        ));
        if cx.io.charts.pending() {
            ui.spinner();
            ui.label("updating for the changed model...");
        }
    });
    let height = ((ui.available_height() - 60.0) / 2.0).max(150.0);
    ui.strong("speed limit against turn radius");
    Plot::new("limit_vs_radius")
        .height(height)
        .legend(Legend::default().position(Corner::RightBottom))
        .x_axis_label(format!("radius{}", suffix(units, len)))
        .y_axis_label(format!("speed limit{}", suffix(units, spd)))
        .include_y(0.0)
        .allow_scroll(false)
        .show(ui, |p| {
            let pts: Vec<[f64; 2]> = c
                .limits
                .iter()
                .map(|l| {
                    [
                        to_display(units, l.radius, len),
                        to_display(units, l.speed, spd),
                    ]
                })
                .collect();
            p.line(Line::new("limit", pts).color(Color32::from_gray(140)));
            let mut kinds: Vec<&'static str> = Vec::new();
            for l in &c.limits {
                if !kinds.contains(&l.criterion.name()) {
                    kinds.push(l.criterion.name());
                }
            }
            for k in kinds {
                let mut crit = None;
                let pts: Vec<[f64; 2]> = c
                    .limits
                    .iter()
                    .filter(|l| l.criterion.name() == k)
                    .map(|l| {
                        crit = Some(l.criterion);
                        [
                            to_display(units, l.radius, len),
                            to_display(units, l.speed, spd),
                        ]
                    })
                    .collect();
                if let Some(cr) = crit {
                    let (shape, colour) = style(cr);
                    p.points(
                        Points::new(k, pts)
                            .shape(shape)
                            .color(colour)
                            .filled(true)
                            .radius(5.0),
                    );
                }
            }
            if let Some(r) = here_r {
                p.points(
                    Points::new(
                        "now",
                        vec![[to_display(units, r, len), to_display(units, here_v, spd)]],
                    )
                    .shape(MarkerShape::Plus)
                    .color(mark)
                    .radius(9.0),
                );
            }
        });
    ui.strong(format!(
        "turn radius against steering ratio at {}",
        show(units, c.key.speed, spd, 2)
    ));
    Plot::new("radius_vs_ratio")
        .height(height)
        .legend(Legend::default())
        .x_axis_label("steering ratio (outer / inner)")
        .y_axis_label(format!("radius{}", suffix(units, len)))
        .allow_scroll(false)
        .show(ui, |p| {
            let pts: Vec<[f64; 2]> = c
                .ratios
                .iter()
                .map(|&(q, r)| [q, to_display(units, r, len)])
                .collect();
            p.line(Line::new("radius", pts.clone()).color(Color32::from_rgb(70, 150, 240)));
            p.points(Points::new("steady states", pts).radius(2.5));
            if let (Some(r), Some(q)) = (here_r, sol.steering_ratio().filter(|q| q.is_finite())) {
                p.points(
                    Points::new("now", vec![[q, to_display(units, r, len)]])
                        .shape(MarkerShape::Plus)
                        .color(mark)
                        .radius(9.0),
                );
            }
        });
    let missing = c.missing().count();
    if missing > 0 {
        ui.collapsing(format!("{missing} points missing"), |ui| {
            for m in c.missing() {
                ui.label(m);
            }
        });
    }
}
