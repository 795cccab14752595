//! The annotations name what the model computed: each label sits on its point, the pivot
//! dimension line measures `P` and follows it, the no-slip turn is the textbook one.

use super::*;
use crate::model::steady::{self, SteadyDrive};
use crate::model::{Ground, Options};
use crate::overlay::Look;
use crate::presets;

fn model(cg_offset: f64) -> Model {
    let mut v = presets::m113();
    v.cg_offset = cg_offset;
    Model::new(
        v,
        presets::soil_139_144(),
        Ground::default(),
        Options::default(),
    )
    .expect("valid model")
}

fn turn(m: &Model, left: f64, right: f64) -> Solution {
    let mut sol = steady::solve(m, &SteadyDrive::Tracks { left, right }, None)
        .expect("steady")
        .solution;
    sol.pose = [3.0, -2.0, 0.6];
    sol
}

fn annotate(m: &Model, sol: &Solution, units: System) -> (VehicleOverlay, Annotations) {
    let v = VehicleOverlay::new(m, &Look::for_model(m), sol);
    let a = Annotations::new(m, sol, &v, units);
    (v, a)
}

/// World point to the body frame (x forward, y left), m.
fn to_body(v: &VehicleOverlay, p: [f64; 3]) -> [f64; 3] {
    let q = v.world_from_body.rotation;
    let inv = [-q[0], -q[1], -q[2], q[3]];
    let t = v.world_from_body.translation;
    frame::rotate(inv, [p[0] - t[0], p[1] - t[1], p[2] - t[2]])
}

#[test]
fn a_turn_labels_the_cg_the_centres_the_pivot_and_the_dimensions() {
    let m = model(0.0);
    let sol = turn(&m, 6.0, 4.0);
    let (v, a) = annotate(&m, &sol, System::Si);
    let kinds: Vec<Kind> = a.labels.iter().map(|l| l.kind).collect();
    for k in [
        Kind::Cg,
        Kind::TurnCentre,
        Kind::SlipPole(Side::Left),
        Kind::SlipPole(Side::Right),
        Kind::Pivot,
        Kind::PivotOffset,
        Kind::Radius,
        Kind::Kinematic,
        Kind::ScaleBar,
    ] {
        assert_eq!(
            kinds.iter().filter(|&&x| x == k).count(),
            1,
            "{k:?} in {kinds:?}"
        );
    }
    let at = |k| a.of(k).next().expect("label").anchor;
    assert_eq!(at(Kind::Cg), v.cg);
    assert_eq!(Some(at(Kind::TurnCentre)), v.hull_icr);
    assert_eq!(Some(at(Kind::SlipPole(Side::Left))), v.tracks[0].icr);
    // The pivot is the turn centre's foot on the body x axis.
    let c = sol.centres.expect("turning");
    let p = to_body(&v, at(Kind::Pivot));
    assert!(
        (p[0] - c.hull[0]).abs() < 1e-9 && p[1].abs() < 1e-9,
        "{p:?}"
    );
    // A right turn (left track faster): the centre lies to the right (body y < 0).
    assert!(to_body(&v, at(Kind::TurnCentre))[1] < 0.0);
    let r = a.dimension(Kind::Radius).expect("radius line");
    assert!((r.value - sol.speed() / sol.yaw_rate.abs()).abs() < 1e-6 * r.value);
    let text = &a.of(Kind::Radius).next().expect("R").text;
    assert_eq!(text, &format!("R = {:.1} m", r.value));
}

#[test]
fn the_pivot_dimension_line_measures_p_and_moves_with_it() {
    let mut seen = Vec::new();
    for cg_offset in [0.0, 0.3] {
        let m = model(cg_offset);
        let sol = turn(&m, 6.0, 4.0);
        let (v, a) = annotate(&m, &sol, System::Si);
        let c = sol.centres.expect("turning");
        let d = a.dimension(Kind::PivotOffset).expect("pivot offset drawn");
        let [p0, p1] = d.line.map(|p| to_body(&v, p));
        // Along body x from the CG to the pivot, beside the belts (clear of the hull).
        assert!((p0[0] - cg_offset).abs() < 1e-9, "{p0:?}");
        assert!((p1[0] - c.hull[0]).abs() < 1e-9, "{p1:?}");
        assert!((p1[0] - p0[0] - c.pivot_offset).abs() < 1e-9);
        assert!((d.value - c.pivot_offset).abs() < 1e-12);
        assert!(p0[1].abs() > 0.5 * m.vehicle.tread + 0.5 * m.vehicle.track_width);
        assert!((p0[1] - p1[1]).abs() < 1e-12);
        // The line is on the side away from the turn centre.
        assert!(p0[1] * c.hull[1] < 0.0);
        assert_eq!(d.extensions.len(), 2);
        let text = &a.of(Kind::PivotOffset).next().expect("P label").text;
        assert_eq!(text, &format!("P = {:.2} m", c.pivot_offset));
        seen.push((c.pivot_offset, p1[0]));
    }
    // Moving the CG forward moves the pivot end of the line with it.
    assert!((seen[0].0 - seen[1].0).abs() > 0.01, "{seen:?}");
    assert!((seen[0].1 - seen[1].1).abs() > 0.01, "{seen:?}");
}

#[test]
fn us_units_label_in_feet() {
    let m = model(0.0);
    let sol = turn(&m, 6.0, 4.0);
    let (_, a) = annotate(&m, &sol, System::Us);
    let p = sol.centres.expect("turning").pivot_offset;
    let text = &a.of(Kind::PivotOffset).next().expect("P").text;
    assert_eq!(text, &format!("P = {:.2} ft", p / 0.3048));
    let bar = &a.scale_bar;
    // A round number of feet.
    let feet = bar.length / 0.3048;
    assert!((feet - feet.round()).abs() < 1e-9 && feet >= 1.0, "{feet}");
    assert!(
        a.of(Kind::ScaleBar)
            .next()
            .expect("bar")
            .text
            .ends_with(" ft")
    );
}

#[test]
fn the_no_slip_circle_is_the_textbook_one_and_slip_widens_the_turn() {
    let m = model(0.0);
    let sol = turn(&m, 6.0, 4.0);
    let (v, a) = annotate(&m, &sol, System::Si);
    let k = a.kinematic.as_ref().expect("unequal speeds");
    let b = m.vehicle.tread;
    // R_kin = (B/2) (V_l + V_r) / (V_l - V_r) for a right turn.
    let want = 0.5 * b * (6.0 + 4.0) / (6.0 - 4.0);
    assert!((k.radius - want).abs() < 1e-9, "{} vs {want}", k.radius);
    let c = to_body(&v, k.centre);
    assert!(c[0].abs() < 1e-9 && (c[1] + want).abs() < 1e-9, "{c:?}");
    // Every point of the circle is R_kin from the centre.
    for p in &k.circle {
        let d = dist2(*p, k.centre);
        assert!((d - want).abs() < 1e-6, "{d}");
    }
    // Slip makes the actual circle wider than the kinematic one.
    let ratio = k.ratio.expect("ratio");
    assert!(ratio > 1.0 && ratio < 5.0, "{ratio}");
    // Equal speeds: no kinematic turn.
    let straight = turn(&m, 5.0, 5.0);
    let (_, a) = annotate(&m, &straight, System::Si);
    assert!(a.kinematic.is_none());
    assert!(a.dimension(Kind::PivotOffset).is_none());
    assert!(a.of(Kind::Kinematic).next().is_none());
}

#[test]
fn round_lengths_follow_the_units() {
    assert!((round_length(System::Si, 3.7) - 2.0).abs() < 1e-12);
    assert!((round_length(System::Si, 5.0) - 5.0).abs() < 1e-12);
    assert!((round_length(System::Si, 0.3) - 0.2).abs() < 1e-12);
    // 3.7 m is 12.1 ft: 10 ft.
    assert!((round_length(System::Us, 3.7) - 3.048).abs() < 1e-12);
}

#[test]
fn the_caption_names_the_scene_speeds_radius_and_p() {
    let m = model(0.0);
    let sol = turn(&m, 6.0, 4.0);
    let c = caption("demo", &m, &sol, System::Si);
    let p = sol.centres.expect("turning").pivot_offset;
    assert!(c.starts_with("demo: V_l 6.00 m/s, V_r 4.00 m/s"), "{c}");
    assert!(c.contains(&format!("P {p:.2} m")), "{c}");
    assert!(
        c.contains(&format!("R {:.1} m", sol.radius().expect("r"))),
        "{c}"
    );
    let us = caption("demo", &m, &sol, System::Us);
    assert!(
        us.contains(&format!("V_l {:.2} ft/s", 6.0 / 0.3048)),
        "{us}"
    );
}

#[test]
fn the_radius_label_agrees_with_the_path_radius_or_names_what_it_measures() {
    let m = model(0.0);
    let mut sol = turn(&m, 6.0, 4.0);
    let radius_label = |a: &Annotations| {
        a.labels
            .iter()
            .find(|l| l.kind == Kind::Radius)
            .map(|l| l.text.clone())
            .expect("a radius label")
    };
    // Steady: the line's length is the path's radius (A29), and the label is `R = ...`.
    let path = sol.radius().expect("a turn");
    let (_, a) = annotate(&m, &sol, System::Si);
    assert_eq!(
        radius_label(&a),
        format!("R = {}", quantity(System::Si, path, Dimension::Length, 1))
    );
    // A transient moment whose path curves half as tightly again: the label gives both.
    sol.acceleration = sol.acceleration.map(|c| c / 1.5);
    let path = sol.radius().expect("a turn");
    let (_, a) = annotate(&m, &sol, System::Si);
    let text = radius_label(&a);
    assert!(text.starts_with("CG to turn centre "), "{text}");
    assert!(
        text.ends_with(&format!(
            "(path R = {})",
            quantity(System::Si, path, Dimension::Length, 1)
        )),
        "{text}"
    );
}

#[test]
fn the_no_slip_label_and_the_caption_give_the_same_r_over_r_kin() {
    let m = model(0.0);
    let mut sol = turn(&m, 6.0, 4.0);
    let ratio_of = |text: &str, key: &str| -> f64 {
        let at = text.find(key).unwrap_or_else(|| panic!("{key} in {text}")) + key.len();
        let digits: String = text[at..]
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.')
            .collect();
        digits.parse().expect("a number")
    };
    for scale in [1.0, 1.5] {
        // Steady, then a transient moment whose path curves less tightly than the CG's
        // distance to the turn centre says: R is the path's radius in both texts.
        sol.acceleration = sol.acceleration.map(|c| c / scale);
        let (_, a) = annotate(&m, &sol, System::Si);
        let ghost = a
            .labels
            .iter()
            .find(|l| l.kind == Kind::Kinematic)
            .map(|l| l.text.clone())
            .expect("a no-slip label");
        let c = caption("demo", &m, &sol, System::Si);
        let (g, k) = (ratio_of(&ghost, "R/R_kin = "), ratio_of(&c, "R/R_kin "));
        assert_eq!(g, k, "{ghost} / {c}");
        let r_kin = a.kinematic.as_ref().expect("a ghost").radius;
        let want = sol.radius().expect("a turn") / r_kin;
        assert!((g - want).abs() < 0.006, "{g} against {want}");
    }
}

#[test]
fn sloping_ground_labels_its_up_slope_arrow_with_the_angle() {
    let level = model(0.0);
    let sol = turn(&level, 6.0, 4.0);
    let (_, a) = annotate(&level, &sol, System::Si);
    assert!(a.of(Kind::UpSlope).next().is_none());
    let mut m = model(0.0);
    m.ground.slope = 10.0_f64.to_radians();
    m.ground.aspect = 90.0_f64.to_radians();
    let sol = turn(&m, 6.0, 4.0);
    for units in [System::Si, System::Us] {
        let (_, a) = annotate(&m, &sol, units);
        let l = a.of(Kind::UpSlope).next().expect("an up-slope label");
        assert_eq!(l.text, "up-slope, 10.0 deg");
        let arrow = crate::overlay::up_slope_arrow(&m.ground).expect("an arrow");
        // On the arrow's shaft, 1.8 m up the slope: higher than the origin by
        // 1.8 m x sin(10 deg).
        let d: [f64; 3] = [0, 1, 2].map(|k| l.anchor[k] - arrow.origin[k]);
        let cross = [
            d[1] * arrow.vector[2] - d[2] * arrow.vector[1],
            d[2] * arrow.vector[0] - d[0] * arrow.vector[2],
            d[0] * arrow.vector[1] - d[1] * arrow.vector[0],
        ];
        assert!(cross.iter().all(|c| c.abs() < 1e-9), "{cross:?}");
        assert!(
            (d[2] - 1.8 * 10.0_f64.to_radians().sin()).abs() < 1e-9,
            "{d:?}"
        );
    }
}
