//! The drawing carries the model's numbers: the bars and arrows integrate back to the
//! model's track loads and forces, the centres are where the hull's velocity field
//! vanishes, and everything sits on the (tilted) ground.

use super::frame::{Quat, rotate};
use super::*;
use crate::model::steady::{self, SteadyDrive};
use crate::model::{Ground, Options};
use crate::presets;

fn model(ground: Ground) -> Model {
    Model::new(
        presets::m113(),
        presets::soil_139_144(),
        ground,
        Options::default(),
    )
    .expect("valid model")
}

/// A 6/4 m/s steady turn placed at a non-trivial pose.
fn turn(model: &Model) -> Solution {
    let mut sol = steady::solve(
        model,
        &SteadyDrive::Tracks {
            left: 6.0,
            right: 4.0,
        },
        None,
    )
    .expect("steady")
    .solution;
    sol.pose = [12.0, -7.0, 0.8];
    sol
}

fn inverse(q: Quat) -> Quat {
    [-q[0], -q[1], -q[2], q[3]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn sloped() -> Ground {
    Ground {
        slope: 0.15,
        aspect: 0.4,
    }
}

#[test]
fn bars_integrate_to_the_track_normal_loads() {
    let m = model(sloped());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    for j in Side::BOTH {
        let nodes = &sol.tracks[j].nodes;
        assert_eq!(o.tracks[j].normal_stress.len(), nodes.len());
        let load: f64 = o.tracks[j]
            .normal_stress
            .iter()
            .zip(nodes)
            .map(|(b, n)| {
                let d = sub(b.top, b.base);
                dot(d, d).sqrt() / look.stress_m_per_pa * n.weight * m.vehicle.track_width
            })
            .sum();
        // The model's N_j integrates the unclamped stress (A5); the bars draw the stress
        // clamped at zero where the track has lifted off, which adds that area back.
        let lifted: f64 = nodes
            .iter()
            .map(|n| (-n.normal_stress_raw).max(0.0) * n.weight * m.vehicle.track_width)
            .sum();
        let want = sol.tracks[j].normal_load + lifted;
        assert!(
            (load - want).abs() < 1e-6 * m.vehicle.weight,
            "track {j}: bars {load} N, model {want} N"
        );
    }
}

#[test]
fn shear_arrows_integrate_to_the_track_forces() {
    let m = model(sloped());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    let body_from_world = inverse(o.world_from_body.rotation);
    for j in Side::BOTH {
        let nodes = &sol.tracks[j].nodes;
        let mut f = [0.0; 3];
        for (a, n) in o.tracks[j].shear.iter().zip(nodes) {
            let v = rotate(body_from_world, a.vector);
            let w = n.weight * m.vehicle.track_width / look.shear_m_per_pa;
            f = [f[0] + w * v[0], f[1] + w * v[1], f[2] + w * v[2]];
        }
        let t = &sol.tracks[j];
        let tol = 1e-6 * m.vehicle.weight;
        assert!((f[0] - t.tension).abs() < tol, "{f:?} vs {}", t.tension);
        assert!((f[1] - t.lateral_force).abs() < tol);
        assert!(f[2].abs() < tol, "shear lies in the ground plane");
    }
}

#[test]
fn node_arrows_lie_on_the_belt_top_slip_outward_shear_inward() {
    let m = model(sloped());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    let n = rotate(frame::world_from_plane(&m.ground), [0.0, 0.0, 1.0]);
    assert!(n[2] < 1.0 - 1e-3, "the plane is tilted");
    let body_from_world = inverse(o.world_from_body.rotation);
    let local = |p: [f64; 3]| rotate(body_from_world, sub(p, o.world_from_body.translation));
    let across = look.arrow_offset * m.vehicle.track_width;
    for side in Side::BOTH {
        let j = side.index();
        let centre = side.sign() * 0.5 * m.vehicle.tread;
        for (k, (s, t)) in o.tracks[j].slip.iter().zip(&o.tracks[j].shear).enumerate() {
            for a in [s, t] {
                assert!((dot(a.origin, n) - look.node_lift).abs() < 1e-9);
                assert!(dot(a.vector, n).abs() < 1e-12, "arrows lie in the plane");
                assert!(local(a.origin)[0].abs() <= 0.5 * m.vehicle.contact_length + 1e-9);
            }
            // The slip starts on the outer half of the belt, the shear on the inner half.
            assert!((local(s.origin)[1] - (centre + side.sign() * across)).abs() < 1e-9);
            assert!((local(t.origin)[1] - (centre - side.sign() * across)).abs() < 1e-9);
            // The slip arrow is the belt's velocity over the ground, -w; the soil's shear
            // on the belt opposes it (they are antiparallel where both are drawn).
            let node = &sol.tracks[j].nodes[k];
            let sv = rotate(body_from_world, s.vector);
            let w = [node.slip[0], node.slip[1]];
            assert!((sv[0] + look.slip_m_per_m_per_s * w[0]).abs() < 1e-12);
            assert!((sv[1] + look.slip_m_per_m_per_s * w[1]).abs() < 1e-12);
            let (ls, lt) = (
                dot(s.vector, s.vector).sqrt(),
                dot(t.vector, t.vector).sqrt(),
            );
            if ls > 1e-6 && lt > 1e-6 {
                assert!(dot(s.vector, t.vector) < -0.99 * ls * lt, "node {k}");
            }
        }
        // The resultant is the track's traction; a track the soil pushes forward (driving)
        // slips rearward over the ground, a braking one forward.
        let r = o.tracks[j].resultant.expect("resultant");
        let rv = rotate(body_from_world, r.vector);
        assert!((rv[0] - look.resultant_m_per_n * sol.tracks[j].tension).abs() < 1e-9);
        let slip_x: f64 = o.tracks[j]
            .slip
            .iter()
            .map(|a| rotate(body_from_world, a.vector)[0])
            .sum();
        assert!(sol.tracks[j].tension * slip_x < 0.0, "track {j}");
    }
    // The CG stands cg_height above its foot along the plane normal.
    let o = VehicleOverlay::new(&m, &look, &sol);
    let up = sub(o.cg, o.cg_ground);
    let h = m.vehicle.cg_height - GROUND_LIFT;
    assert!((0..3).all(|i| (up[i] - h * n[i]).abs() < 1e-9), "{up:?}");
}

#[test]
fn hull_centre_of_rotation_is_where_the_hull_velocity_vanishes() {
    let m = model(Ground::default());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    let icr = o.hull_icr.expect("a turn has a centre");
    // The ground velocity of the hull point at `d` from the CG (body frame) is
    // v + r z × d; at the centre of rotation it must vanish.
    let d = rotate(inverse(o.world_from_body.rotation), sub(icr, o.cg_ground));
    let r = sol.yaw_rate;
    let u = [sol.velocity[0] - r * d[1], sol.velocity[1] + r * d[0]];
    assert!(u[0].hypot(u[1]) < 1e-9 * sol.speed(), "{u:?}");
    // The pivot segment runs along body x from the CG's foot to the centre's abscissa.
    let [a, b] = o.pivot_offset.expect("pivot");
    let seg = rotate(inverse(o.world_from_body.rotation), sub(b, a));
    let p = sol.centres.expect("centres").pivot_offset;
    assert!((seg[0] - p).abs() < 1e-9 && seg[1].abs() < 1e-9 && seg[2].abs() < 1e-9);
}

#[test]
fn track_centres_are_where_each_belt_is_at_rest_on_the_ground() {
    let m = model(Ground::default());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    let r = sol.yaw_rate;
    for j in Side::BOTH {
        let icr = o.tracks[j].icr.expect("a turn has track centres");
        let d = rotate(inverse(o.world_from_body.rotation), sub(icr, o.cg_ground));
        // A belt point moves over the ground at the hull's velocity there minus the belt
        // speed along body x (docs/model.md section 5): u_x = v_x - r y - V_j.
        let u_x = sol.velocity[0] - r * d[1] - sol.tracks[j].speed;
        assert!(u_x.abs() < 1e-9, "track {j}: {u_x}");
    }
}

#[test]
fn straight_running_has_no_centres() {
    let m = model(Ground::default());
    let look = Look::for_model(&m);
    let sol = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 5.0,
            right: 5.0,
        },
        None,
    )
    .expect("steady")
    .solution;
    let o = VehicleOverlay::new(&m, &look, &sol);
    assert!(o.hull_icr.is_none() && o.pivot_offset.is_none());
    assert!(o.tracks.iter().all(|t| t.icr.is_none()));
    assert!(o.tracks.iter().all(|t| !t.slip.is_empty()));
}

#[test]
fn ground_grid_spans_the_plane_and_up_slope_rises() {
    let m = model(sloped());
    let look = Look::for_model(&m);
    let g = GroundOverlay::new(&m, &look);
    let per_axis = (2.0 * look.ground_half_extent / look.grid_spacing).floor() as usize + 1;
    assert_eq!(g.grid.len(), 2 * per_axis);
    let up = g.up_slope.expect("sloped ground");
    assert!((up.vector[2] - 5.0 * m.ground.slope.sin()).abs() < 1e-9);
    let level = GroundOverlay::new(&model(Ground::default()), &look);
    assert!(level.up_slope.is_none());
    assert!(
        level
            .grid
            .iter()
            .flatten()
            .all(|p| (p[2] - 0.005).abs() < 1e-12)
    );
}

#[test]
fn readouts_follow_the_solution() {
    let m = model(Ground::default());
    let sol = turn(&m);
    let r = Readouts::new(&m, &sol);
    assert_eq!(r.track_speed, [6.0, 4.0]);
    assert!((r.power_total - r.power[0] - r.power[1]).abs() < 1e-9);
    // The faster left track is outer: ratio 6/4.
    assert!((r.steering_ratio.expect("ratio") - 1.5).abs() < 1e-12);
    // Steady state: a_y = r v_x, so the lateral acceleration is v r / g in a right turn.
    let want = sol.yaw_rate * sol.velocity[0] / m.options.gravity;
    assert!((r.lateral_accel_g - want).abs() < 1e-9);
}

#[test]
fn arrow_stations_are_even_along_the_contact() {
    let m = model(Ground::default());
    let look = Look::for_model(&m);
    let sol = turn(&m);
    let o = VehicleOverlay::new(&m, &look, &sol);
    let l = m.vehicle.contact_length;
    for j in Side::BOTH {
        let st = &o.tracks[j].stations;
        let nodes = &sol.tracks[j].nodes;
        assert!(nodes.len() > 2 * look.stations, "{} nodes", nodes.len());
        assert!(
            st.len() >= look.stations - 1 && st.len() <= look.stations,
            "{st:?}"
        );
        assert!(st.windows(2).all(|w| w[0] < w[1]), "{st:?}");
        // Gaps between drawn stations stay near L / n (the nodes crowd about the pole).
        let xs: Vec<f64> = st.iter().map(|&i| nodes[i].x).collect();
        let step = l / look.stations as f64;
        for w in xs.windows(2) {
            assert!(
                w[1] - w[0] > 0.5 * step && w[1] - w[0] < 1.6 * step,
                "{xs:?}"
            );
        }
    }
    assert_eq!(stations(&[0.0, 1.0], 2.0, 0), Vec::<usize>::new());
    assert_eq!(stations(&[-0.5, 0.5], 2.0, 4), vec![0, 1]);
}

/// Equal track speeds across a slope: the model finds a centre of rotation millions of
/// metres off the path (a little side slip); the drawing calls it straight and leaves out
/// every part of the turn, and a turn on the same slope keeps them.
#[test]
fn straight_running_across_a_slope_leaves_out_the_turn() {
    let m = model(Ground {
        slope: 10f64.to_radians(),
        aspect: 90f64.to_radians(),
    });
    let look = Look::for_model(&m);
    let solve = |left: f64, right: f64| {
        steady::solve(&m, &SteadyDrive::Tracks { left, right }, None)
            .expect("steady")
            .solution
    };
    let sol = solve(4.0, 4.0);
    let c = sol.centres.expect("the model's centres, far off");
    let r = sol.radius().expect("a radius");
    assert!(
        r > crate::model::validity::STRAIGHT_TREADS * m.vehicle.tread,
        "{r}"
    );
    assert!(is_straight(&m, &sol) && turn_centres(&m, &sol).is_none());
    assert!(c.pivot_offset.abs() > 0.0);
    let o = VehicleOverlay::new(&m, &look, &sol);
    assert!(o.straight && o.hull_icr.is_none() && o.pivot_offset.is_none());
    assert!(o.tracks.iter().all(|t| t.icr.is_none()));
    let a = Annotations::new(&m, &sol, &o, crate::units::System::Si);
    assert!(a.dimensions.is_empty() && a.kinematic.is_none(), "{a:?}");
    let kinds: Vec<LabelKind> = a.labels.iter().map(|l| l.kind).collect();
    assert!(
        kinds
            .iter()
            .all(|k| matches!(k, LabelKind::Cg | LabelKind::ScaleBar | LabelKind::UpSlope)),
        "{kinds:?}"
    );
    let read = Readouts::new(&m, &sol);
    assert!(read.radius.is_none() && read.pivot_offset.is_none() && read.xi.is_none());
    let cap = labels::caption("slope", &m, &sol, crate::units::System::Si);
    assert!(cap.contains("straight") && !cap.contains(", P "), "{cap}");
    // A turn on the same slope keeps its centre, pivot offset and annotations.
    let turn = solve(4.5, 4.0);
    assert!(!is_straight(&m, &turn));
    let o = VehicleOverlay::new(&m, &look, &turn);
    assert!(!o.straight && o.hull_icr.is_some() && o.pivot_offset.is_some());
    let a = Annotations::new(&m, &turn, &o, crate::units::System::Si);
    assert!(a.of(LabelKind::TurnCentre).next().is_some());
    assert!(a.dimension(LabelKind::Radius).is_some() && a.kinematic.is_some());
    assert!(Readouts::new(&m, &turn).pivot_offset.is_some());
}
