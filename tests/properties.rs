//! Property tests over wide ranges of valid vehicles, soils and speeds: mirror symmetry,
//! the power identity, no NaN or panic, continuity as a track speed passes through zero.

use proptest::prelude::*;
use tracksteer::model::forces::{self, Inputs};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::{Ground, Model, Options, Soil, TensionRule, Vehicle};
use tracksteer::units::{DEG, PSI};

fn vehicle() -> impl Strategy<Value = Vehicle> {
    (
        5e3..1.5e5f64, // weight, N
        1.5..5.0f64,   // contact length, m
        0.2..0.7f64,   // track width, m
        1.6..2.4f64,   // tread / (track width + something)
        0.15..0.5f64,  // road-wheel spacing / L
        0.3..1.5f64,   // CG height, m
        -0.1..0.1f64,  // CG offset / L
        (0.03..0.15f64, 10.0..40.0f64, 10.0..40.0f64),
    )
        .prop_map(|(w, l, d, bt, beta, h, cx, (fr, ta, td))| Vehicle {
            weight: w,
            contact_length: l,
            track_width: d,
            tread: d + bt,
            road_wheel_spacing: beta * l,
            cg_height: h,
            cg_offset: cx * l,
            yaw_inertia: w / 9.81 * (l * l + (d + bt).powi(2)) / 12.0,
            approach_angle: ta * DEG,
            departure_angle: td * DEG,
            sprocket_power: 2e5,
            rolling_resistance: fr,
        })
}

fn soil() -> impl Strategy<Value = Soil> {
    (
        2.0..30.0f64,
        0.0..0.95f64,
        0.0..0.3f64,
        0.0..3.0f64,
        0.0..20.0f64,
        50.0..500.0f64,
    )
        .prop_map(|(a, mfrac, n, cd, lam, g)| Soil {
            a: a * PSI,
            m: mfrac * a * PSI,
            n: n / PSI,
            c_d: cd * PSI,
            lambda: lam / 0.0254,
            g: g * PSI / 0.0254,
        })
}

fn rule() -> impl Strategy<Value = TensionRule> {
    prop_oneof![
        Just(TensionRule::Belt),
        Just(TensionRule::Paper),
        Just(TensionRule::Off)
    ]
}

fn model(v: Vehicle, s: Soil, rule: TensionRule) -> Model {
    Model::new(
        v,
        s,
        Ground::default(),
        Options {
            tension: rule,
            ..Options::default()
        },
    )
    .expect("valid by construction")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Swapping the track speeds mirrors the motion (the paper's rule treats outer and inner
    /// differently but mirrors with them); every result is finite.
    #[test]
    fn mirror_and_power_identity(v in vehicle(), s in soil(), rule in rule(),
                                 mean in 0.5..8.0f64, diff in -0.6..0.6f64) {
        let m = model(v, s, rule);
        let (a, b) = (mean * (1.0 + diff), mean * (1.0 - diff));
        let one = steady::solve(&m, &SteadyDrive::Tracks { left: a, right: b }, None);
        let two = steady::solve(&m, &SteadyDrive::Tracks { left: b, right: a }, None);
        match (one, two) {
            (Ok(p), Ok(q)) => {
                let (p, q) = (p.solution, q.solution);
                let sc = mean.max(1.0);
                prop_assert!((p.velocity[0] - q.velocity[0]).abs() < 1e-6 * sc);
                prop_assert!((p.velocity[1] + q.velocity[1]).abs() < 1e-6 * sc);
                prop_assert!((p.yaw_rate + q.yaw_rate).abs() < 1e-6 * sc);
                for sol in [&p, &q] {
                    let res = tracksteer::model::power::identity_residual(&m, sol);
                    let scale = sol.tracks.iter().map(|t| t.sprocket_power.abs() + t.power.abs()).sum::<f64>().max(1.0);
                    prop_assert!(res.abs() < 1e-6 * scale, "power identity {} of {}", res, scale);
                    prop_assert!(sol.power_total().is_finite() && sol.power_total() >= 0.0);
                    // Turning direction follows the faster track.
                    if (a - b).abs() > 1e-3 {
                        let faster_left = sol.tracks[0].speed > sol.tracks[1].speed;
                        prop_assert_eq!(faster_left, sol.yaw_rate < 0.0);
                    }
                }
            }
            (Err(e), _) | (_, Err(e)) => {
                // Allowed (no steady state for an extreme turn), but never NaN.
                if let Some(best) = e.best() {
                    prop_assert!(best.solution.velocity.iter().all(|x| x.is_finite()));
                    prop_assert!(best.residual.is_finite());
                }
            }
        }
    }

    /// The force evaluation is finite for any motion, and continuous as a track speed
    /// passes through zero (locked track).
    #[test]
    fn finite_and_continuous_through_zero(v in vehicle(), s in soil(), rule in rule(),
                                          vx in -5.0..5.0f64, vy in -1.0..1.0f64, r in -1.5..1.5f64,
                                          other in -6.0..6.0f64, t in (-3e4..3e4f64, -3e4..3e4f64)) {
        let m = model(v, s, rule);
        let eval = |right: f64| {
            let inp = Inputs { speed: [other, right], v_x: vx, v_y: vy, r, accel: (-r * vy, r * vx), psi: 0.0, tension: [t.0, t.1] };
            forces::evaluate(&m, &inp, None)
        };
        let (minus, zero, plus) = (eval(-1e-9), eval(0.0), eval(1e-9));
        for f in [&minus, &zero, &plus] {
            prop_assert!(f.force_x.is_finite() && f.force_y.is_finite() && f.moment_z.is_finite());
        }
        let w = m.vehicle.weight;
        prop_assert!((minus.force_x - plus.force_x).abs() < 1e-5 * w, "{} vs {}", minus.force_x, plus.force_x);
        prop_assert!((minus.force_y - plus.force_y).abs() < 1e-5 * w);
        prop_assert!((minus.moment_z - plus.moment_z).abs() < 1e-5 * w * m.vehicle.contact_length);
    }
}

/// Steady solutions stay continuous as one track speed passes through zero.
#[test]
fn steady_continuous_through_locked_track() {
    let m = Model::new(
        tracksteer::presets::m113(),
        tracksteer::presets::soil_139_144(),
        Ground::default(),
        Options::default(),
    )
    .expect("valid");
    let solve = |right: f64| {
        steady::solve(&m, &SteadyDrive::Tracks { left: 3.0, right }, None)
            .expect("converges")
            .solution
    };
    let (a, b, c) = (solve(-1e-6), solve(0.0), solve(1e-6));
    for s in [&a, &c] {
        assert!(
            (s.yaw_rate - b.yaw_rate).abs() < 1e-4 * b.yaw_rate.abs(),
            "{} vs {}",
            s.yaw_rate,
            b.yaw_rate
        );
        assert!((s.velocity[0] - b.velocity[0]).abs() < 1e-4 * b.velocity[0].abs());
    }
}
