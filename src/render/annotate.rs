//! The screen-space part of the view, drawn with an egui [`Painter`] over the 3D image in
//! the sandbox and (through [`super::figure`]) over `tracksteer render`'s image, so both
//! show the same text: the labels of [`crate::overlay::labels`] at the projections of
//! their world points, the legend of the overlays that are on with their scales, the
//! normal-stress colour bar and the one-line caption. Text does not scale with distance;
//! a label that would overlap one already placed (or a legend box) moves down.

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Shape, Stroke, Vec2};

use super::camera::{Camera, Projection};
use super::frame::{Show, Theme};
use crate::overlay::labels::{Annotations, Kind, Label, quantity};
use crate::overlay::{Look, palette};
use crate::units::{Dimension, System};

/// What the screen-space layer shows.
#[derive(Clone, Debug)]
pub struct Layer<'a> {
    /// The annotations (labels) of the solution shown.
    pub annotations: &'a Annotations,
    /// The scales of the drawing.
    pub look: &'a Look,
    /// The overlays that are on (after the focus) and their scales.
    pub show: &'a Show,
    /// The one-line caption (figure export); `None` in the sandbox, which shows the
    /// numbers in its panels.
    pub caption: Option<&'a str>,
    /// An inset of the vehicle ([`super::inset`]): labels only, without the legend and the
    /// colour bar that the figure around it shows.
    pub inset: bool,
}

fn colour(c: palette::Rgba) -> Color32 {
    Color32::from_rgb(c[0], c[1], c[2])
}

/// The colour of a label's text.
#[must_use]
pub fn label_colour(kind: Kind) -> Color32 {
    colour(kind.colour())
}

/// Whether a label is drawn with these overlays on.
fn shown(kind: Kind, show: &Show) -> bool {
    match kind {
        Kind::Cg | Kind::ScaleBar | Kind::UpSlope => true,
        _ => show.centres,
    }
}

/// Where a label's text sits relative to its anchor's projection (pixels) and how it is
/// aligned: the CG's above, centres below, so that they do not cover the mark.
fn placement(kind: Kind) -> (Vec2, Align2) {
    match kind {
        Kind::Cg => (Vec2::new(10.0, -14.0), Align2::LEFT_BOTTOM),
        Kind::TurnCentre => (Vec2::new(10.0, 8.0), Align2::LEFT_TOP),
        Kind::SlipPole(_) => (Vec2::new(-10.0, 8.0), Align2::RIGHT_TOP),
        Kind::Pivot => (Vec2::new(0.0, 12.0), Align2::CENTER_TOP),
        Kind::PivotOffset | Kind::Radius | Kind::ScaleBar => {
            (Vec2::new(0.0, -6.0), Align2::CENTER_BOTTOM)
        }
        Kind::Kinematic => (Vec2::new(10.0, -8.0), Align2::LEFT_BOTTOM),
        Kind::UpSlope => (Vec2::new(14.0, 0.0), Align2::LEFT_CENTER),
    }
}

/// A world point in the view `rect` (points), or `None` behind the camera or outside.
fn to_screen(camera: &Camera, rect: Rect, p: [f64; 3]) -> Option<Pos2> {
    project(camera, rect, p).filter(|s| rect.expand(40.0).contains(*s))
}

/// A world point in the plane of the view `rect` (points, possibly far outside it; lines
/// through it are clipped by the painter), or `None` behind the camera.
fn project(camera: &Camera, rect: Rect, p: [f64; 3]) -> Option<Pos2> {
    let q = glam::Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
    let c = camera.view_proj(rect.width() / rect.height().max(1.0)) * q.extend(1.0);
    if c.w <= 1e-6 {
        return None;
    }
    let n = c.truncate() / c.w;
    let s = rect.min
        + Vec2::new(
            (n.x + 1.0) * 0.5 * rect.width(),
            (1.0 - n.y) * 0.5 * rect.height(),
        );
    (s.x.abs() < 1e6 && s.y.abs() < 1e6).then_some(s)
}

/// The boxes under texts, the legend, the colour bar and the scale: dark and nearly opaque
/// (blending is linear, so even 85 % black over the light theme's pale ground read as mid
/// grey), so that their texts read over the dark ground, the sky and the pale ground alike.
const BOX: Color32 = Color32::from_black_alpha(245);

/// Text on a dark rounded box; returns the box.
fn boxed_text(
    painter: &Painter,
    pos: Pos2,
    align: Align2,
    text: &str,
    size: f32,
    color: Color32,
) -> Rect {
    let galley = painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), color);
    let r = align.anchor_size(pos, galley.size()).expand(3.0);
    painter.rect_filled(r, 3.0, BOX);
    painter.galley(r.min + Vec2::splat(3.0), galley, color);
    r
}

/// The rectangle a label's text would take.
fn label_rect(painter: &Painter, pos: Pos2, align: Align2, text: &str, size: f32) -> Rect {
    let galley =
        painter.layout_no_wrap(text.to_owned(), FontId::proportional(size), Color32::WHITE);
    align.anchor_size(pos, galley.size()).expand(3.0)
}

/// Gives a painted text an accessibility node (a label), so that screen readers and
/// kittest see it; draws nothing.
fn accessible(ui: &egui::Ui, r: Rect, text: &str) {
    let id = ui.scope_id().with(("annotation", text));
    let response = ui.interact(r, id, egui::Sense::hover());
    let text = text.to_owned();
    response.widget_info(move || egui::WidgetInfo::labeled(egui::Role::Label, true, &text));
}

/// Colour of the top view's direction marks (front, left, right): light grey, apart from
/// every overlay's colour.
const DIRECTION: Color32 = Color32::from_rgb(225, 225, 225);

/// Draws the layer over the view `rect` of `ui` seen by `camera`. Every text drawn is
/// also a label in the accessibility tree.
pub fn paint(ui: &egui::Ui, rect: Rect, camera: &Camera, layer: &Layer<'_>) {
    lay_out(ui, rect, camera, layer, true);
}

/// Lays the layer out over the view `rect` of `ui` as [`paint`] does and gives each text
/// its accessibility node, painting nothing: the sandbox paints the layer into the view's
/// image ([`super::layer_pass`]) and registers its texts in the window with this.
pub fn register(ui: &egui::Ui, rect: Rect, camera: &Camera, layer: &Layer<'_>) {
    lay_out(ui, rect, camera, layer, false);
}

fn lay_out(ui: &egui::Ui, rect: Rect, camera: &Camera, layer: &Layer<'_>, visible: bool) {
    let mut painter = ui.painter_at(rect);
    if !visible {
        painter.set_invisible();
    }
    let painter = &painter;
    let show = layer.show.effective();
    let mut taken: Vec<Rect> = Vec::new();
    let units = show.units;
    let text_size = 13.0;
    if let Some(c) = layer.caption {
        let r = boxed_text(
            painter,
            rect.center_top() + Vec2::new(0.0, 6.0),
            Align2::CENTER_TOP,
            c,
            14.0,
            Color32::WHITE,
        );
        accessible(ui, r, c);
        taken.push(r);
    }
    if !show.annotations {
        return;
    }
    // Boxes first, so that labels keep clear of them.
    if !layer.inset {
        taken.push(legend(ui, painter, rect, camera, layer, &show));
    }
    if show.normal_stress && !layer.inset {
        taken.push(colour_bar(
            painter,
            rect,
            layer.look.stress_colour_max_pa,
            units,
        ));
    }
    if let Projection::Top { .. } = camera.projection {
        taken.push(scale_bar(painter, rect, camera, units));
    }
    if show.centres {
        turn_lines(painter, rect, camera, layer.annotations);
        for d in &layer.annotations.dimensions {
            if d.kind == Kind::PivotOffset {
                dimension_line(painter, rect, camera, d);
            }
        }
    }
    // From above the hull's front is not obvious: mark front, left and right (after the
    // dimension lines, whose strokes would cross them, before the labels, which keep clear).
    if let Projection::Top { .. } = camera.projection {
        for (text, anchor) in layer.annotations.directions {
            let Some(p) = to_screen(camera, rect, anchor) else {
                continue;
            };
            let r = label_rect(painter, p, Align2::CENTER_CENTER, text, text_size);
            if !rect.contains_rect(r) {
                continue;
            }
            let r = boxed_text(
                painter,
                p,
                Align2::CENTER_CENTER,
                text,
                text_size,
                DIRECTION,
            );
            accessible(ui, r, text);
            taken.push(r);
        }
    }
    for Label { text, anchor, kind } in &layer.annotations.labels {
        if !shown(*kind, &show) {
            continue;
        }
        let Some(p) = to_screen(camera, rect, *anchor) else {
            continue;
        };
        let (off, align) = placement(*kind);
        let mut pos = p + off;
        let mut r = label_rect(painter, pos, align, text, text_size);
        for _ in 0..6 {
            if !taken.iter().any(|t| t.intersects(r)) {
                break;
            }
            pos.y += r.height() + 2.0;
            r = label_rect(painter, pos, align, text, text_size);
        }
        // A label with no free place near its mark (a small vehicle, "fit turn") is left
        // out rather than piled on the others; the earlier labels keep theirs.
        if !rect.contains_rect(r) || taken.iter().any(|t| t.intersects(r)) {
            continue;
        }
        let c = label_colour(*kind);
        let r = boxed_text(painter, pos, align, text, text_size, c);
        accessible(ui, r, text);
        // A thin leader from the mark to a label that had to move away from it.
        if (pos - (p + off)).length() > 1.0 {
            painter.line_segment([p, r.center()], Stroke::new(1.0, c.gamma_multiply(0.7)));
        }
        taken.push(r);
    }
}

/// The radius line from the turn centre to the CG, the no-slip circle (dashed) and its
/// centre (a ring), and a dot on the turn centre, in screen space (they read at any zoom).
fn turn_lines(painter: &Painter, rect: Rect, camera: &Camera, ann: &Annotations) {
    let halo = Color32::from_black_alpha(170);
    if let Some(k) = &ann.kinematic {
        let c = label_colour(Kind::Kinematic);
        let pts: Vec<Option<Pos2>> = k
            .circle
            .iter()
            .map(|p| to_screen(camera, rect, *p))
            .collect();
        for (i, w) in pts.windows(2).enumerate() {
            if i % 2 == 0
                && let (Some(a), Some(b)) = (w[0], w[1])
            {
                painter.line_segment([a, b], Stroke::new(2.0, c));
            }
        }
        if let Some(p) = to_screen(camera, rect, k.centre) {
            painter.circle_stroke(p, 6.0, Stroke::new(3.5, halo));
            painter.circle_stroke(p, 6.0, Stroke::new(2.0, c));
        }
    }
    if let Some(r) = ann.dimension(Kind::Radius) {
        let c = label_colour(Kind::Radius);
        if let (Some(a), Some(b)) = (
            to_screen(camera, rect, r.line[0]),
            to_screen(camera, rect, r.line[1]),
        ) {
            painter.line_segment([a, b], Stroke::new(3.5, halo));
            painter.line_segment([a, b], Stroke::new(1.8, c));
            painter.circle_filled(a, 4.5, c);
            painter.circle_stroke(a, 4.5, Stroke::new(1.0, halo));
        }
    }
}

/// A dimension line in screen space: extension lines from the measured points, the line
/// with arrowheads at both ends (outside, pointing in, when it is shorter than the heads),
/// violet with a dark halo so it reads on the ground, the belts and the hull.
/// Length of a dimension's extension line drawn at an angle (outside the top view), m.
const PERSPECTIVE_TICK_M: f64 = 0.35;

fn dimension_line(
    painter: &Painter,
    rect: Rect,
    camera: &Camera,
    d: &crate::overlay::labels::DimensionLine,
) {
    let c = label_colour(d.kind);
    let halo = Color32::from_black_alpha(200);
    let Some([a, b]) = d
        .line
        .iter()
        .map(|p| to_screen(camera, rect, *p))
        .collect::<Option<Vec<_>>>()
        .and_then(|v| <[Pos2; 2]>::try_from(v).ok())
    else {
        return;
    };
    let top = matches!(camera.projection, Projection::Top { .. });
    for e in &d.extensions {
        // From above an extension runs from the point measured on the body axis out to the
        // dimension line; seen at an angle that long line crosses the hull and reads as
        // another dimension, so there only its outer end is drawn, a tick at the line.
        let from = if top {
            e[0]
        } else {
            let len = (0..3)
                .map(|k| (e[1][k] - e[0][k]).powi(2))
                .sum::<f64>()
                .sqrt();
            let keep = (PERSPECTIVE_TICK_M / len.max(1e-9)).min(1.0);
            [0, 1, 2].map(|k| e[1][k] + keep * (e[0][k] - e[1][k]))
        };
        if let (Some(p), Some(q)) = (to_screen(camera, rect, from), to_screen(camera, rect, e[1])) {
            painter.line_segment([p, q], Stroke::new(3.5, halo));
            painter.line_segment([p, q], Stroke::new(1.5, c));
        }
    }
    let along = b - a;
    let len = along.length();
    let dir = if len > 1e-3 { along / len } else { Vec2::X };
    let head = 8.0;
    // Heads inside a line long enough for both, else outside pointing in.
    let (tip_a, tip_b, back) = if len > 2.5 * head {
        (a, b, -1.0)
    } else {
        (a, b, 1.0)
    };
    let (ext_a, ext_b) = if back > 0.0 {
        (a - dir * 2.0 * head, b + dir * 2.0 * head)
    } else {
        (a, b)
    };
    painter.line_segment([ext_a, ext_b], Stroke::new(5.0, halo));
    painter.line_segment([ext_a, ext_b], Stroke::new(2.5, c));
    let normal = Vec2::new(-dir.y, dir.x);
    for (tip, out) in [(tip_a, -dir), (tip_b, dir)] {
        // The head points along `out` (inside) or against it (outside).
        let point = if back > 0.0 { -out } else { out };
        let base = tip - point * head;
        let tri = vec![tip, base + normal * 4.5, base - normal * 4.5];
        painter.add(Shape::convex_polygon(
            tri.clone(),
            c,
            Stroke::new(1.0, halo),
        ));
    }
}

/// One legend line: colour, sample glyph length (px, 0 for none), text.
struct Entry {
    color: Color32,
    sample_px: f32,
    text: String,
    /// A swatch of a surface (a soil): outlined, since surfaces are dark.
    outlined: bool,
}

/// The legend's lines for the overlays that are on (after the focus), with their scales
/// in `units`.
#[must_use]
pub fn legend_lines(look: &Look, show: &Show, units: System) -> Vec<(Kind2, String)> {
    let s = show.effective();
    let len = Dimension::Length;
    let p = Dimension::Pressure;
    let spd = Dimension::Speed;
    let q = look.mean_pressure();
    let mut out = Vec::new();
    if s.slip {
        let k = look.slip_m_per_m_per_s * s.arrow_scale * s.slip_scale;
        // k is in seconds: drawn length per speed, in the display units of both.
        let per = spd.factor(units.unit(spd)).unwrap_or(1.0);
        let shown = units.value(k * per, len);
        out.push((
            Kind2::Slip,
            format!(
                "slip velocity: {shown:.2} {} per {}",
                units.unit(len),
                units.unit(spd)
            ),
        ));
    }
    if s.shear {
        let m = look.shear_m_per_pa * s.arrow_scale * q;
        out.push((
            Kind2::Shear,
            format!(
                "shear stress: {} at {}",
                quantity(units, m, len, 2),
                quantity(units, q, p, 1)
            ),
        ));
    }
    if s.normal_stress {
        let m = look.stress_m_per_pa * 0.5 * s.bar_scale * q;
        out.push((
            Kind2::NormalStress,
            format!(
                "normal stress: {} high at {}",
                quantity(units, m, len, 2),
                quantity(units, q, p, 1)
            ),
        ));
    }
    if s.resultants {
        let m = look.resultant_m_per_n * s.arrow_scale * look.half_weight();
        out.push((
            Kind2::Resultant,
            format!(
                "track resultant: {} at {}",
                quantity(units, m, len, 1),
                quantity(units, look.half_weight(), Dimension::Force, 1)
            ),
        ));
    }
    if s.centres {
        out.push((Kind2::TurnCentre, "turn centre, radius R".to_owned()));
        out.push((Kind2::SlipPole, "slip poles".to_owned()));
        out.push((Kind2::Pivot, "pivot, offset P".to_owned()));
        out.push((Kind2::Kinematic, "no-slip turn, R_kin".to_owned()));
    }
    if s.trail {
        out.push((Kind2::Trail, "CG path".to_owned()));
    }
    out
}

/// What a legend line names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind2 {
    /// Slip arrows.
    Slip,
    /// Shear arrows.
    Shear,
    /// Normal-stress profile.
    NormalStress,
    /// Track resultants.
    Resultant,
    /// Turn centre and radius.
    TurnCentre,
    /// Slip poles.
    SlipPole,
    /// Pivot and `P`.
    Pivot,
    /// The no-slip turn.
    Kinematic,
    /// The CG's path.
    Trail,
}

impl Kind2 {
    /// The colour of this line's swatch: the 3D view's colour of the thing in `theme`.
    fn colour(self, theme: Theme) -> Color32 {
        use palette::light as l;
        let light = theme == Theme::Light;
        let pick = |dark: palette::Rgba, lit: palette::Rgba| if light { lit } else { dark };
        colour(match self {
            Self::Slip => pick(palette::SLIP, l::SLIP),
            Self::Shear => pick(palette::SHEAR, l::SHEAR),
            Self::NormalStress => palette::normal_stress(1.0, 1.0),
            Self::Resultant => pick(palette::RESULTANT, l::RESULTANT),
            Self::TurnCentre => pick(palette::HULL_ICR, l::HULL_ICR),
            Self::SlipPole => pick(palette::TRACK_ICR, l::TRACK_ICR),
            Self::Pivot => pick(palette::PIVOT, l::PIVOT),
            Self::Kinematic => pick(palette::KINEMATIC, l::KINEMATIC),
            Self::Trail => pick(palette::TRAIL, l::TRAIL),
        })
    }

    /// A sample arrow's true length for this line, m (arrows only).
    fn sample_m(self, look: &Look, show: &Show) -> Option<f64> {
        let q = look.mean_pressure();
        match self {
            Self::Slip => Some(look.slip_m_per_m_per_s * show.arrow_scale * show.slip_scale),
            Self::Shear => Some(look.shear_m_per_pa * show.arrow_scale * q),
            Self::Resultant => Some(look.resultant_m_per_n * show.arrow_scale * look.half_weight()),
            _ => None,
        }
    }
}

/// The legend in the view's top-left corner; returns its box.
fn legend(
    ui: &egui::Ui,
    painter: &Painter,
    rect: Rect,
    camera: &Camera,
    layer: &Layer<'_>,
    show: &Show,
) -> Rect {
    let units = show.units;
    let lines = legend_lines(layer.look, show, units);
    let px_per_m = match camera.projection {
        Projection::Top { .. } => Some(1.0 / camera.metres_per_pixel(rect.height())),
        Projection::Orbit { .. } => None,
    };
    let entries: Vec<Entry> = lines
        .into_iter()
        .map(|(k, text)| {
            let sample_px = match (k.sample_m(layer.look, show), px_per_m) {
                (Some(m), Some(s)) => (m as f32 * s).clamp(4.0, 120.0),
                (Some(_), None) => 28.0,
                _ => 0.0,
            };
            Entry {
                color: k.colour(show.theme),
                sample_px,
                text,
                outlined: false,
            }
        })
        .chain(layer.annotations.ground.iter().map(|(text, c)| Entry {
            color: colour(*c),
            sample_px: 0.0,
            text: text.clone(),
            outlined: true,
        }))
        .collect();
    let font = FontId::proportional(12.0);
    let glyph = entries.iter().map(|e| e.sample_px).fold(16.0, f32::max);
    let row = 16.0;
    let width = entries
        .iter()
        .map(|e| {
            painter
                .layout_no_wrap(e.text.clone(), font.clone(), Color32::WHITE)
                .size()
                .x
        })
        .fold(0.0, f32::max)
        + glyph
        + 18.0;
    let title = if px_per_m.is_some() {
        "arrows at true length"
    } else {
        "scales (perspective)"
    };
    let height = row * (entries.len() as f32 + 1.0) + 8.0;
    let top = layer.caption.map_or(8.0, |_| 36.0);
    let b = Rect::from_min_size(rect.min + Vec2::new(8.0, top), Vec2::new(width, height));
    painter.rect_filled(b, 4.0, BOX);
    painter.text(
        b.min + Vec2::new(6.0, 4.0),
        Align2::LEFT_TOP,
        title,
        font.clone(),
        Color32::from_gray(210),
    );
    for (i, e) in entries.iter().enumerate() {
        let y = b.min.y + 4.0 + row * (i as f32 + 1.0) + 0.5 * row;
        let x0 = b.min.x + 6.0;
        if e.sample_px > 0.0 {
            let end = Pos2::new(x0 + e.sample_px, y);
            painter.line_segment([Pos2::new(x0, y), end], Stroke::new(2.5, e.color));
            painter.add(Shape::convex_polygon(
                vec![end, end + Vec2::new(-6.0, -4.0), end + Vec2::new(-6.0, 4.0)],
                e.color,
                Stroke::NONE,
            ));
        } else {
            let swatch = Rect::from_center_size(Pos2::new(x0 + 8.0, y), Vec2::new(12.0, 8.0));
            painter.rect_filled(swatch, 2.0, e.color);
            if e.outlined {
                painter.rect_stroke(
                    swatch,
                    2.0,
                    Stroke::new(1.0, Color32::from_gray(200)),
                    egui::StrokeKind::Outside,
                );
            }
        }
        let r = painter.text(
            Pos2::new(x0 + glyph + 8.0, y),
            Align2::LEFT_CENTER,
            &e.text,
            font.clone(),
            Color32::WHITE,
        );
        accessible(ui, r, &e.text);
    }
    b
}

/// The normal-stress colour bar (0 to `max_pa`) in the view's lower-left corner, labelled
/// in `units`; returns its box.
fn colour_bar(painter: &Painter, view: Rect, max_pa: f64, units: System) -> Rect {
    let p = Dimension::Pressure;
    let max = units.value(max_pa, p);
    let digits = usize::from(max < 100.0);
    let size = Vec2::new(220.0, 14.0);
    let min = view.left_bottom() + Vec2::new(18.0, -40.0);
    let bar = Rect::from_min_size(min, size);
    let back = bar
        .expand2(Vec2::new(10.0, 8.0))
        .with_min_y(bar.min.y - 26.0)
        .with_max_y(bar.max.y + 24.0);
    painter.rect_filled(back, 4.0, BOX);
    let mut mesh = egui::Mesh::default();
    let n = 32;
    for k in 0..=n {
        let t = f64::from(k) / f64::from(n);
        let c = colour(palette::normal_stress(t, 1.0));
        let x = bar.min.x + size.x * t as f32;
        mesh.colored_vertex(Pos2::new(x, bar.min.y), c);
        mesh.colored_vertex(Pos2::new(x, bar.max.y), c);
        if k > 0 {
            let i = 2 * k;
            mesh.add_triangle(i - 2, i - 1, i);
            mesh.add_triangle(i - 1, i + 1, i);
        }
    }
    painter.add(Shape::mesh(mesh));
    let font = FontId::proportional(12.0);
    let text = Color32::WHITE;
    painter.text(
        bar.left_top() - Vec2::new(0.0, 4.0),
        Align2::LEFT_BOTTOM,
        "normal stress (profile colour)",
        font.clone(),
        text,
    );
    painter.text(
        bar.left_bottom() + Vec2::new(0.0, 3.0),
        Align2::LEFT_TOP,
        "0",
        font.clone(),
        text,
    );
    painter.text(
        bar.center_bottom() + Vec2::new(0.0, 3.0),
        Align2::CENTER_TOP,
        format!("{:.digits$}", 0.5 * max),
        font.clone(),
        text,
    );
    painter.text(
        bar.right_bottom() + Vec2::new(0.0, 3.0),
        Align2::RIGHT_TOP,
        format!("{max:.digits$} {}", units.unit(p)),
        font,
        text,
    );
    back
}

/// A labelled scale bar in the lower-right corner of a top view (true length, a round
/// number of m or ft), clear of the colour bar on the left; returns its box.
fn scale_bar(painter: &Painter, view: Rect, camera: &Camera, units: System) -> Rect {
    let m_per_px = f64::from(camera.metres_per_pixel(view.height()));
    let length = crate::overlay::labels::round_length(units, 120.0 * m_per_px);
    let px = (length / m_per_px) as f32;
    let right = view.right_bottom() + Vec2::new(-20.0, -22.0);
    let left = right - Vec2::new(px, 0.0);
    let back = Rect::from_min_max(
        left + Vec2::new(-10.0, -26.0),
        right + Vec2::new(10.0, 12.0),
    );
    painter.rect_filled(back, 4.0, BOX);
    let white = Color32::WHITE;
    painter.line_segment([left, right], Stroke::new(3.0, white));
    for x in [left, right] {
        painter.line_segment(
            [x + Vec2::new(0.0, -6.0), x + Vec2::new(0.0, 6.0)],
            Stroke::new(2.0, white),
        );
    }
    painter.text(
        Pos2::new(0.5 * (left.x + right.x), left.y - 6.0),
        Align2::CENTER_BOTTOM,
        crate::overlay::labels::length_text(units, length),
        FontId::proportional(12.0),
        white,
    );
    back
}
