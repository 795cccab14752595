//! The annotations of the drawing as data: labels (text, world anchor, kind), dimension
//! lines (the pivot offset `P`, the turn radius) and the kinematic (no-slip) turn as a
//! ghost, with their text in the user's units. The sandbox's view and `tracksteer render`
//! draw these the same way (screen-space text over the 3D image); tests check this list.
//!
//! The kinematic turn: with no slip anywhere each belt moves over the ground at its track
//! speed, so the hull turns at `r_kin = (V_r - V_l) / B` about a point on the body y axis
//! through the middle of the contact, `Y = (V_l + V_r) / (2 r_kin)` (the "wider circle" of
//! every lecture on skid steering: slip moves the actual centre outward and forward).

use super::VehicleOverlay;
use std::fmt::Write as _;

use super::frame;
use crate::model::{Model, Side, Solution};
use crate::units::{Dimension, System};

/// What a label or a dimension line marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// The centre of gravity.
    Cg,
    /// The hull's instantaneous centre of rotation (the actual turn centre).
    TurnCentre,
    /// A track's slip pole (its instantaneous centre of rotation).
    SlipPole(Side),
    /// The pivot `(X_I, 0)`: the turn centre's foot on the body x axis.
    Pivot,
    /// The pivot-offset dimension `P = X_I - C_X` (A31).
    PivotOffset,
    /// The turn radius, from the turn centre to the CG.
    Radius,
    /// The kinematic (no-slip) turn centre.
    Kinematic,
    /// The ground's scale bar.
    ScaleBar,
    /// The up-slope arrow, with the slope angle (sloping ground only).
    UpSlope,
}

impl Kind {
    /// The palette colour of what this kind marks: the same in the sandbox's view,
    /// `tracksteer render` and the recordings.
    #[must_use]
    pub fn colour(self) -> super::palette::Rgba {
        use super::palette;
        match self {
            Self::Cg => palette::CG,
            Self::TurnCentre | Self::Radius => palette::HULL_ICR,
            Self::SlipPole(_) => palette::TRACK_ICR,
            Self::Pivot | Self::PivotOffset => palette::PIVOT,
            Self::Kinematic => palette::KINEMATIC,
            Self::ScaleBar | Self::UpSlope => palette::UP_SLOPE,
        }
    }
}

/// Where the up-slope label sits along its arrow, as a fraction of the arrow's length
/// (1.8 m of 5 m).
pub const UP_SLOPE_LABEL_AT: f64 = 0.36;

/// A label: text in screen space at the projection of a world point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// The text, values in the chosen units.
    pub text: String,
    /// The world point it names, m.
    pub anchor: [f64; 3],
    /// What it names (its colour and placement).
    pub kind: Kind,
}

/// A dimension line: the measured segment `from`–`to` drawn beside the feature, with
/// extension lines from the feature's two ends and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct DimensionLine {
    /// What it measures.
    pub kind: Kind,
    /// Ends of the dimension line (world, m).
    pub line: [[f64; 3]; 2],
    /// Extension lines, each from a measured point to an end of the line (world, m).
    pub extensions: Vec<[[f64; 3]; 2]>,
    /// The measured value, m (signed for `P`: positive when the pivot is ahead of the CG).
    pub value: f64,
}

/// The kinematic (no-slip) turn drawn as a ghost.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicGhost {
    /// The no-slip turn centre on the ground (world, m).
    pub centre: [f64; 3],
    /// Radius of the CG's no-slip circle, m.
    pub radius: f64,
    /// The circle the CG would follow with no slip (world, m, closed); empty when it is
    /// larger than [`KINEMATIC_CIRCLE_MAX`].
    pub circle: Vec<[f64; 3]>,
    /// Actual over kinematic radius `R / R_kin` (the actual from the turn centre to the
    /// CG); `None` when either is undefined.
    pub ratio: Option<f64>,
}

/// The ground scale bar: a length in round units of the chosen system, laid on the ground
/// beside the vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaleBar {
    /// Ends (world, m).
    pub ends: [[f64; 3]; 2],
    /// Its length, m.
    pub length: f64,
    /// The number of alternating stripes.
    pub stripes: usize,
}

impl ScaleBar {
    /// The bar as `n` stripes lying on the ground, each a quad `width` m wide across the
    /// bar (in the plane square to `up`, the ground's normal), from the bar's first end to
    /// its second (world, m); alternate stripes are drawn light and dark.
    #[must_use]
    pub fn stripe_quads(&self, n: usize, width: f64, up: [f64; 3]) -> Vec<[[f64; 3]; 4]> {
        let [a, b] = self.ends;
        let along = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let c = [
            along[1] * up[2] - along[2] * up[1],
            along[2] * up[0] - along[0] * up[2],
            along[0] * up[1] - along[1] * up[0],
        ];
        let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        if len < 1e-12 || n == 0 {
            return Vec::new();
        }
        let h = frame::scale(0.5 * width / len, c);
        let m = frame::scale(-1.0, h);
        let p = |t: f64| [0, 1, 2].map(|i| a[i] + t * along[i]);
        (0..n)
            .map(|k| {
                let (p0, p1) = (p(k as f64 / n as f64), p((k + 1) as f64 / n as f64));
                [
                    frame::add(p0, m),
                    frame::add(p1, m),
                    frame::add(p1, h),
                    frame::add(p0, h),
                ]
            })
            .collect()
    }
}

/// Everything annotated at one solution.
#[derive(Clone, Debug, PartialEq)]
pub struct Annotations {
    /// The labels, in drawing order (no turn centre, pivot, `P`, `R`, slip poles or no-slip
    /// centre in straight running, [`super::is_straight`]).
    pub labels: Vec<Label>,
    /// The dimension lines (pivot offset, radius; none in straight running).
    pub dimensions: Vec<DimensionLine>,
    /// The no-slip turn; `None` with equal track speeds and in straight running
    /// ([`super::is_straight`]).
    pub kinematic: Option<KinematicGhost>,
    /// The ground scale bar.
    pub scale_bar: ScaleBar,
    /// Where the hull faces, on the ground: "front" ahead of the contact, "left" and
    /// "right" beside the belts (world, m); a top view marks them, since from above the
    /// hull's front is not obvious.
    pub directions: [(&'static str, [f64; 3]); 3],
    /// The terrain's legend: each soil (name, colour; the ones under a track marked) and,
    /// on a height grid, the heights and contour interval (with the grid's colour); empty
    /// without a terrain.
    pub ground: Vec<(String, super::palette::Rgba)>,
}

/// The terrain's legend lines of [`Annotations::ground`].
fn ground_legend(
    model: &Model,
    sol: &Solution,
    units: System,
) -> Vec<(String, super::palette::Rgba)> {
    let Some(t) = model.terrain.as_deref() else {
        // A split soil without a terrain: each track's strength at the mean pressure.
        return model
            .track_soils
            .as_ref()
            .filter(|_| model.split_soil())
            .map(|[l, r]| {
                let v = &model.vehicle;
                let q = v.weight / (2.0 * v.track_width * v.contact_length);
                let tau = |s: &crate::model::Soil| {
                    quantity(units, crate::model::soil::strength(s, q, 0.0), Dimension::Pressure, 1)
                };
                vec![(
                    format!(
                        "split soil: strength {} under the left track, {} under the right (at the mean pressure)",
                        tau(l),
                        tau(r)
                    ),
                    super::palette::GRID,
                )]
            })
            .unwrap_or_default();
    };
    // One legend line for the tracks' own soil when it is the same under both.
    let same = t.base_names[0] == t.base_names[1];
    let norm = |k: u16| if same && k == 1 { 0 } else { usize::from(k) };
    let under = sol.contact.map(|c| c.soils.map(norm));
    let mark = |k: usize| match under {
        Some([l, r]) if l == k && r == k => " (under both tracks)",
        Some([l, _]) if l == k => " (under the left track)",
        Some([_, r]) if r == k => " (under the right track)",
        _ => "",
    };
    let mut out = Vec::new();
    let own = if same {
        format!("soil: {}{}", t.base_names[0], mark(0))
    } else {
        format!(
            "soil: {} | {} (left | right track)",
            t.base_names[0], t.base_names[1]
        )
    };
    out.push((own, super::terrain::soil_colour(0)));
    for (k, s) in t.soils.iter().enumerate() {
        out.push((
            format!("soil: {}{}", s.name, mark(2 + k)),
            super::terrain::soil_colour(2 + k),
        ));
    }
    if let Some(g) = &t.heights {
        let [lo, hi] = g.range();
        let step = super::terrain::contour_step(hi - lo, units);
        out.push((
            format!(
                "heights {} to {}, contours every {}",
                quantity(units, lo, Dimension::Length, 1),
                quantity(units, hi, Dimension::Length, 1),
                quantity(units, step, Dimension::Length, 2)
            ),
            super::palette::GRID,
        ));
    }
    out
}

/// The radius line's label. The line runs from the turn centre (the hull's instantaneous
/// centre of rotation) to the CG, so its length is `v / |r|`; in a steady turn that is the
/// radius of the CG path (A29) and the label says `R = ...`, as the numbers panel does. In
/// a transient the path's radius of curvature `v^3 / |v x a|` differs from it; where the
/// two differ by more than [`RADIUS_AGREEMENT`] the label names what the line measures and
/// gives the path's radius beside it, so that it never disagrees with the panel unexplained.
#[must_use]
pub fn radius_text(to_centre: f64, path: Option<f64>, units: System) -> String {
    let len = Dimension::Length;
    let line = quantity(units, to_centre, len, 1);
    match path {
        Some(p) if (p - to_centre).abs() > RADIUS_AGREEMENT * to_centre => format!(
            "CG to turn centre {line} (path R = {})",
            quantity(units, p, len, 1)
        ),
        Some(_) => format!("R = {line}"),
        None => format!("CG to turn centre {line} (path straight)"),
    }
}

/// Relative difference between the CG's distance to the turn centre and the path's
/// radius of curvature above which the radius label gives both.
pub const RADIUS_AGREEMENT: f64 = 0.01;

/// A radius shorter than this (turning on the spot) gets no radius line, m.
pub const MIN_RADIUS_DRAWN: f64 = 0.1;

/// A no-slip circle larger than this is not drawn (its centre and ratio still are), m.
pub const KINEMATIC_CIRCLE_MAX: f64 = 500.0;

/// Pivot offsets and turn centres farther than this many contact lengths from the CG are
/// not annotated (nearly straight running, where they are set by the regularisation).
pub const NEAR_CONTACT_LENGTHS: f64 = 2.0;

/// `si` in the display unit of `dim` with `digits` decimals ("0.22 m", "0.72 ft").
#[must_use]
pub fn quantity(units: System, si: f64, dim: Dimension, digits: usize) -> String {
    let mut v = units.value(si, dim);
    if !v.is_finite() {
        return "-".to_owned();
    }
    // No "-0.00": a value that rounds to zero is written without a sign.
    let scale = 10f64.powi(i32::try_from(digits).unwrap_or(9));
    if (v * scale).round() == 0.0 {
        v = 0.0;
    }
    let unit = units.unit(dim);
    if unit.is_empty() {
        format!("{v:.digits$}")
    } else {
        format!("{v:.digits$} {unit}")
    }
}

/// A length in the display unit with as many decimals as a round length needs ("2 m",
/// "0.5 m", "10 ft").
#[must_use]
pub fn length_text(units: System, si: f64) -> String {
    let v = units.value(si, Dimension::Length).abs();
    let digits = if v >= 1.0 - 1e-9 {
        0
    } else if v >= 0.1 - 1e-12 {
        1
    } else {
        2
    };
    quantity(units, si, Dimension::Length, digits)
}

/// A round length near `target` m in the chosen units: 1, 2 or 5 times a power of ten of
/// the display unit (m or ft), in m.
#[must_use]
pub fn round_length(units: System, target: f64) -> f64 {
    let unit = Dimension::Length
        .factor(units.unit(Dimension::Length))
        .unwrap_or(1.0);
    let t = (target / unit).max(1e-6);
    let p = 10f64.powf(t.log10().floor());
    let m = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .rev()
        .find(|&k| k * p <= t)
        .unwrap_or(1.0);
    m * p * unit
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The kinematic turn of a solution in the body frame: `(Y_kin, R_kin)` of the no-slip
/// centre on the body y axis (m) and the CG's distance to it (m); `None` with equal track
/// speeds.
#[must_use]
pub fn kinematic_centre(model: &Model, sol: &Solution) -> Option<(f64, f64)> {
    let [vl, vr] = [sol.tracks[0].speed, sol.tracks[1].speed];
    let b = model.vehicle.tread;
    let r_kin = (vr - vl) / b;
    if r_kin.abs() < 1e-9 {
        return None;
    }
    let y = 0.5 * (vl + vr) / r_kin;
    Some((y, model.vehicle.cg_offset.hypot(y)))
}

impl Annotations {
    /// The annotations of `sol` (whose overlay is `v`), with values in `units`.
    #[must_use]
    #[expect(
        clippy::too_many_lines,
        reason = "one block per annotation, in drawing order"
    )]
    pub fn new(model: &Model, sol: &Solution, v: &VehicleOverlay, units: System) -> Self {
        let veh = &model.vehicle;
        let len = Dimension::Length;
        let body = v.world_from_body;
        let lift = 0.03;
        let ground = |x: f64, y: f64| body.apply([x, y, lift]);
        let near = |p: [f64; 3]| dist2(p, v.cg_ground) <= NEAR_CONTACT_LENGTHS * veh.contact_length;
        let mut labels = vec![Label {
            text: "CG".into(),
            anchor: v.cg,
            kind: Kind::Cg,
        }];
        let mut dimensions = Vec::new();
        // Straight running (the overlay's one rule) has no turn to annotate.
        let straight = super::is_straight(model, sol);
        if let (Some(c), Some(icr)) = (super::turn_centres(model, sol), v.hull_icr) {
            let pivot = ground(c.hull[0], 0.0);
            // The dimension line runs along body x outside the belt on the side away from
            // the turn centre, so it clears the hull in the top view and the radius line.
            let side = if c.hull[1] >= 0.0 { -1.0 } else { 1.0 };
            let y_line = side * (0.5 * veh.tread + 0.5 * veh.track_width + 0.6);
            let (x0, x1) = (veh.cg_offset, c.hull[0]);
            if near(pivot) {
                labels.push(Label {
                    text: "pivot".into(),
                    anchor: pivot,
                    kind: Kind::Pivot,
                });
                let p = c.pivot_offset;
                dimensions.push(DimensionLine {
                    kind: Kind::PivotOffset,
                    line: [ground(x0, y_line), ground(x1, y_line)],
                    extensions: vec![
                        [ground(x0, 0.0), ground(x0, y_line + 0.15 * side)],
                        [ground(x1, 0.0), ground(x1, y_line + 0.15 * side)],
                    ],
                    value: p,
                });
                labels.push(Label {
                    text: format!("P = {}", quantity(units, p, len, 2)),
                    anchor: ground(0.5 * (x0 + x1), y_line + 0.3 * side),
                    kind: Kind::PivotOffset,
                });
            }
            let r = dist2(icr, v.cg_ground);
            labels.push(Label {
                text: "turn centre".into(),
                anchor: icr,
                kind: Kind::TurnCentre,
            });
            // Turning on the spot the radius is nothing to draw.
            if r >= MIN_RADIUS_DRAWN {
                dimensions.push(DimensionLine {
                    kind: Kind::Radius,
                    line: [icr, v.cg_ground],
                    extensions: Vec::new(),
                    value: r,
                });
                labels.push(Label {
                    text: radius_text(r, sol.radius(), units),
                    anchor: frame::scale(0.5, frame::add(icr, v.cg_ground)),
                    kind: Kind::Radius,
                });
            }
            for j in Side::BOTH {
                if let Some(p) = v.tracks[j].icr.filter(|p| near(*p)) {
                    labels.push(Label {
                        text: format!("slip pole {}", j.name()),
                        anchor: p,
                        kind: Kind::SlipPole(j),
                    });
                }
            }
        }
        let kinematic = kinematic_centre(model, sol)
            .filter(|_| !straight)
            .map(|(y, r_kin)| {
                let centre = ground(0.0, y);
                let circle = if r_kin <= KINEMATIC_CIRCLE_MAX && r_kin > 1e-3 {
                    // The CG's circle about the no-slip centre, in the ground plane.
                    let (dx, dy) = (veh.cg_offset, -y);
                    let a0 = dy.atan2(dx);
                    (0..=96)
                        .map(|k| {
                            let a = a0 + std::f64::consts::TAU * f64::from(k) / 96.0;
                            ground(r_kin * a.cos(), y + r_kin * a.sin())
                        })
                        .collect()
                } else {
                    Vec::new()
                };
                // R is the CG path's radius, as in the readouts and the caption (in a transient
                // it differs from the CG's distance to the turn centre).
                let ratio = sol.radius().filter(|_| r_kin > 1e-3).map(|r| r / r_kin);
                KinematicGhost {
                    centre,
                    radius: r_kin,
                    circle,
                    ratio,
                }
            });
        if let Some(k) = &kinematic {
            let mut text = format!(
                "no-slip centre, R_kin = {}",
                quantity(units, k.radius, len, 1)
            );
            if let Some(q) = k.ratio {
                let _ = write!(text, ", R/R_kin = {q:.2}");
            }
            labels.push(Label {
                text,
                anchor: k.centre,
                kind: Kind::Kinematic,
            });
        }
        // The scale bar: a round length of about the vehicle's length, behind its left
        // track on the ground.
        let length = round_length(units, 0.8 * veh.contact_length.max(1.0));
        let unit = Dimension::Length.factor(units.unit(len)).unwrap_or(1.0);
        let count = length / unit;
        let stripes = if (count.round() - count).abs() < 1e-9 && count.round() <= 10.0 {
            count.round().max(1.0) as usize
        } else {
            5
        };
        // Behind the right belt, clear of the CG's path (behind the middle) and of the
        // legend boxes in the corners.
        let y_bar = -0.5 * veh.tread;
        let x_bar = -0.5 * veh.contact_length - 1.0;
        // On a height grid the bar lies on the local plane under the tracks; where the
        // ground behind rises above that plane it is lifted onto the ground.
        let on_top = |p: [f64; 3]| match model.heights() {
            Some(g) => [p[0], p[1], p[2].max(g.height([p[0], p[1]]) + 0.02)],
            None => p,
        };
        let scale_bar = ScaleBar {
            ends: [
                on_top(body.apply([x_bar - length, y_bar, 0.01])),
                on_top(body.apply([x_bar, y_bar, 0.01])),
            ],
            length,
            stripes,
        };
        labels.push(Label {
            text: length_text(units, length),
            anchor: body.apply([x_bar - 0.5 * length, y_bar + 0.2, 0.01]),
            kind: Kind::ScaleBar,
        });
        if let Some(a) = super::up_slope_arrow(&model.ground) {
            labels.push(Label {
                text: format!(
                    "up-slope, {}",
                    quantity(units, model.ground.slope, Dimension::Angle, 1)
                ),
                // On the shaft, clear of the belts, where the default and top frames
                // still show it (the tip is 5 m out, often beyond the frame).
                anchor: [0, 1, 2].map(|k| a.origin[k] + UP_SLOPE_LABEL_AT * a.vector[k]),
                kind: Kind::UpSlope,
            });
        }
        let side = 0.5 * veh.tread + 0.5 * veh.track_width + 0.45;
        let directions = [
            ("front", ground(0.5 * veh.contact_length + 0.9, 0.0)),
            ("left", ground(0.0, side)),
            ("right", ground(0.0, -side)),
        ];
        Self {
            labels,
            dimensions,
            kinematic,
            scale_bar,
            directions,
            ground: ground_legend(model, sol, units),
        }
    }

    /// The labels of `kind`.
    pub fn of(&self, kind: Kind) -> impl Iterator<Item = &Label> {
        self.labels.iter().filter(move |l| l.kind == kind)
    }

    /// The dimension line of `kind`, if drawn.
    #[must_use]
    pub fn dimension(&self, kind: Kind) -> Option<&DimensionLine> {
        self.dimensions.iter().find(|d| d.kind == kind)
    }
}

/// The one-line caption of a frame: scene, track speeds, radius ("straight" by
/// [`super::is_straight`]), pivot offset, time.
#[must_use]
pub fn caption(scene: &str, model: &Model, sol: &Solution, units: System) -> String {
    let spd = Dimension::Speed;
    let len = Dimension::Length;
    let mut s = format!(
        "{scene}: V_l {}, V_r {}, v {}",
        quantity(units, sol.tracks[0].speed, spd, 2),
        quantity(units, sol.tracks[1].speed, spd, 2),
        quantity(units, sol.speed(), spd, 2),
    );
    let radius = sol.radius().filter(|_| !super::is_straight(model, sol));
    match radius {
        Some(r) => {
            let _ = write!(s, ", R {}", quantity(units, r, len, 1));
        }
        None => s.push_str(", straight"),
    }
    if let Some(c) = super::turn_centres(model, sol)
        .filter(|c| c.pivot_offset.abs() <= NEAR_CONTACT_LENGTHS * model.vehicle.contact_length)
    {
        let _ = write!(s, ", P {}", quantity(units, c.pivot_offset, len, 2));
    }
    if let Some((_, r_kin)) = kinematic_centre(model, sol)
        && let Some(r) = radius
        && r_kin > 1e-3
    {
        let _ = write!(s, ", R/R_kin {:.2}", r / r_kin);
    }
    if sol.time > 0.0 {
        let _ = write!(s, ", t = {:.1} s", sol.time);
    }
    s
}

#[cfg(test)]
mod tests;
