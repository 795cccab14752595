//! Property tests over wide ranges of valid vehicles, soils and speeds: mirror symmetry
//! and straight running at equal speeds under every tension rule, the validity flags of
//! every converged state, the power identity, no NaN or panic, continuity as a track speed
//! passes through zero.

use proptest::prelude::*;
use tracksteer::model::forces::{self, Inputs};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::{Ground, Model, Options, Soil, Solution, TensionRule, Vehicle};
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

/// The validity flags of a state against the conditions computed here from the state's
/// own numbers (not through `model::validity`): the sprocket power `Σ T_j V_j` (issue 25:
/// what the engine delivers, the climb included) against the available, the hull ICR
/// `X_I = C_X - v_y / r` against `L/2`, the least normal stress of the nodes, the CG speed
/// against `2 max |V_j| + 1 m/s`.
fn check_flags(m: &Model, sol: &Solution) -> Result<(), TestCaseError> {
    let has = |code: &str| sol.warnings.iter().any(|w| w.code() == code);
    let power: f64 = sol.tracks.iter().map(|t| t.tension * t.speed).sum();
    prop_assert_eq!(
        has("power-over-available"),
        power > m.vehicle.sprocket_power,
        "power {} W against {} W",
        power,
        m.vehicle.sprocket_power
    );
    let r = sol.yaw_rate;
    let beyond = r.abs() >= 1e-9
        && (m.vehicle.cg_offset - sol.velocity[1] / r).abs() > 0.5 * m.vehicle.contact_length;
    prop_assert_eq!(
        has("pivot-beyond-contact"),
        beyond,
        "pivot of {:?}",
        sol.centres
    );
    // Least normal stress without the relief: A5 is linear in x, least at an end.
    let (g, l) = (m.options.gravity, m.vehicle.contact_length);
    let least = [1.0, -1.0]
        .iter()
        .flat_map(|&side| {
            [-0.5, 0.5].map(|x| {
                let q0 = m.vehicle.weight / (m.vehicle.track_width * l);
                q0 * (0.5 + 6.0 * x * m.vehicle.cg_offset / l
                    - side * (m.vehicle.cg_height / m.vehicle.tread) * sol.acceleration[1] / g
                    - 6.0 * (m.vehicle.cg_height / l) * x * sol.acceleration[0] / g)
            })
        })
        .fold(f64::INFINITY, f64::min);
    let flagged = has("lift-off");
    prop_assert!(
        flagged == (least < 0.0) || least.abs() < 1e-9 * m.vehicle.weight,
        "lift-off flag {} with least base stress {} Pa",
        flagged,
        least
    );
    let v = sol.velocity[0].hypot(sol.velocity[1]);
    let bound = 2.0 * sol.tracks[0].speed.abs().max(sol.tracks[1].speed.abs()) + 1.0;
    prop_assert_eq!(
        has("cg-faster-than-tracks"),
        v > bound,
        "CG speed {} against {}",
        v,
        bound
    );
    Ok(())
}

/// The branch test against the state's own numbers: a state not flagged `off-branch`
/// moves the way both tracks drive it, turns toward the slower track, keeps its CG speed
/// within `2 max |V_j| + 1 m/s` and its hull ICR within two contact lengths; a flagged one
/// breaks at least one of these (the tests run on level ground).
fn check_branch(m: &Model, sol: &Solution) -> Result<(), TestCaseError> {
    let [left, right] = [sol.tracks[0].speed, sol.tracks[1].speed];
    let (v_x, r) = (sol.velocity[0], sol.yaw_rate);
    let with_tracks = left * right <= 0.0 || v_x * left >= 0.0;
    let toward_slower = r * (right - left) >= 0.0;
    let bound = 2.0 * left.abs().max(right.abs()) + 1.0;
    let radius = sol.speed() / r.abs();
    let pivot_near = r.abs() < 1e-9
        || radius > 1000.0 * m.vehicle.tread
        || (m.vehicle.cg_offset - sol.velocity[1] / r).abs() <= 2.0 * m.vehicle.contact_length;
    let on = with_tracks && toward_slower && sol.speed() <= bound && pivot_near;
    let flagged = sol.warnings.iter().any(|w| w.code() == "off-branch");
    prop_assert_eq!(
        flagged,
        !on,
        "off-branch flag {} for V {:?}, v {:?}, r {}",
        flagged,
        [left, right],
        sol.velocity,
        r
    );
    Ok(())
}

/// Checks straight running: `r = 0`, `v_y = 0`, equal slips.
fn check_straight(sol: &Solution, what: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        sol.yaw_rate.abs() < 1e-12,
        "{}: yaw rate {}",
        what,
        sol.yaw_rate
    );
    prop_assert!(
        sol.velocity[1].abs() < 1e-12,
        "{}: v_y {}",
        what,
        sol.velocity[1]
    );
    let (a, b) = (sol.tracks[0].slip_long, sol.tracks[1].slip_long);
    prop_assert!(
        (a - b).abs() <= 1e-12 * a.abs().max(1e-9),
        "{}: slips {} {}",
        what,
        a,
        b
    );
    // The CG moves with the tracks, less the (small) slip.
    let v = sol.tracks[0].speed;
    prop_assert!((sol.velocity[0] - (v - a)).abs() < 1e-9 * v.abs().max(1.0));
    prop_assert!(
        sol.velocity[0].abs() <= 2.0 * v.abs() + 1.0,
        "{}: v_x {} at V {}",
        what,
        sol.velocity[0],
        v
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Equal track speeds on level ground run straight under every tension rule (the
    /// paper's rule: on a tie both tracks take the outer track's form, docs/model.md section 4).
    #[test]
    fn equal_speeds_run_straight(v in vehicle(), s in soil(), rule in rule(), speed in -10.0..10.0f64) {
        let m = model(v, s, rule);
        let st = steady::solve(&m, &SteadyDrive::Tracks { left: speed, right: speed }, None);
        // The soil's greatest traction below the rolling resistance: no state drives the
        // hull, and none may look ordinary. The strength A + C_d - M exp(-N sigma) (A2 at
        // full rate) is concave in sigma, so over both contacts (area 2 D L, carrying W) it
        // is at most the area times the strength at the mean pressure (Jensen); 10 % margin.
        let area = 2.0 * m.vehicle.track_width * m.vehicle.contact_length;
        let mean = m.vehicle.weight / area;
        let traction = area * (m.soil.a + m.soil.c_d - m.soil.m * (-m.soil.n * mean).exp());
        if traction < 1.1 * m.vehicle.rolling_resistance * m.vehicle.weight {
            if let Ok(st) = &st {
                // The rolling resistance borne (its sign smoothed through a standing track).
                let borne: f64 = st.solution.tracks.iter().map(|t| t.rolling_resistance.abs()).sum();
                prop_assert!(borne < traction || st.solution.warnings.iter().any(|w| w.code() == "off-branch"),
                    "a steady state where the soil cannot carry the rolling resistance {} N: {:?}", borne, st.solution.velocity);
            }
            return Ok(());
        }
        let st = st.map_err(|e| TestCaseError::fail(format!("{rule} at {speed} m/s: {e}")))?;
        check_straight(&st.solution, &format!("{rule} at {speed} m/s"))?;
        check_flags(&m, &st.solution)?;
    }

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
                    check_flags(&m, sol)?;
                    let res = tracksteer::model::power::identity_residual(&m, sol);
                    let scale = sol.tracks.iter().map(|t| t.sprocket_power.abs() + t.power.abs()).sum::<f64>().max(1.0);
                    prop_assert!(res.abs() < 1e-6 * scale, "power identity {} of {}", res, scale);
                    prop_assert!(sol.power_total().is_finite() && sol.power_total() >= 0.0);
                    check_branch(&m, sol)?;
                }
            }
            (one, two) if one.is_ok() != two.is_ok() => {
                prop_assert!(false, "a mirror pair where one side converges and the other not: {:?} / {:?}",
                    one.map(|s| s.solution.velocity), two.map(|s| s.solution.velocity));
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
            let inp = Inputs { speed: [other, right], v_x: vx, v_y: vy, r, accel: (-r * vy, r * vx), psi: 0.0, tension: [t.0, t.1], slip: None, at: None };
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
    let m = tracksteer::presets::m113_on_139_144();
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

/// The model of the default scene with `--set` overrides.
fn scene_model(overrides: &[&str]) -> Model {
    let sets: Vec<String> = overrides.iter().map(|s| (*s).to_owned()).collect();
    tracksteer::scene::Scene::load(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/m113_redwood_7b.toml"),
        &sets,
    )
    .and_then(|s| s.compile())
    .expect("valid scene")
    .model
}

/// Issue 16's reproducers: a heavy vehicle on a very soft soil at equal track speeds
/// converged to `v_x = -175.9 m/s` under the belt rule; under the paper rule equal speeds of
/// -0.884 m/s turned by themselves (yaw rate 0.156 rad/s). Both run straight now. At
/// 9.3 m/s the soil's strength over the contact (about 22 kN) barely exceeds the rolling
/// resistance (19 kN), so the only steady state has the tracks spinning at about 185 m/s of
/// slip and the hull going backwards: it is flagged as no ordinary state (CG faster than
/// the tracks can drive, off the branch), never shown as a plain answer.
#[test]
fn issue_16_equal_speed_reproducers_run_straight() {
    let base = [
        "vehicle.weight=235897.326",
        "vehicle.contact_length=1.6941",
        "vehicle.track_width=0.82357",
        "vehicle.tread=3.41324",
        "vehicle.road_wheel_spacing=0.24627",
        "vehicle.cg_height=1.00197",
        "soil.a=7979.11",
        "soil.m=3439.55",
        "soil.n=1.77664e-05",
        "soil.c_d=0",
        "soil.lambda=1140.3",
        "soil.g=226891.4",
    ];
    for (rule, speed) in [
        ("belt", 9.3),
        ("paper", 9.3),
        ("off", 9.3),
        ("paper", -0.884),
        ("belt", -0.884),
    ] {
        let tension = format!("solver.tension={rule}");
        let mut sets: Vec<&str> = base.to_vec();
        sets.push(&tension);
        let m = scene_model(&sets);
        let st = steady::solve(
            &m,
            &SteadyDrive::Tracks {
                left: speed,
                right: speed,
            },
            None,
        )
        .unwrap_or_else(|e| panic!("{rule} at {speed} m/s: {e}"));
        let sol = &st.solution;
        assert!(
            sol.yaw_rate.abs() < 1e-12,
            "{rule}: yaw rate {}",
            sol.yaw_rate
        );
        assert!(
            sol.velocity[1].abs() < 1e-12,
            "{rule}: v_y {}",
            sol.velocity[1]
        );
        let codes: Vec<&str> = sol
            .warnings
            .iter()
            .map(tracksteer::model::Warning::code)
            .collect();
        let ordinary = (sol.velocity[0] - speed).abs() < 0.05 * speed.abs();
        let too_fast = sol.speed() > 2.0 * speed.abs() + 1.0;
        eprintln!("{rule} at {speed}: v_x {} {codes:?}", sol.velocity[0]);
        assert!(
            ordinary || too_fast,
            "{rule} at {speed}: v_x = {}",
            sol.velocity[0]
        );
        assert_eq!(too_fast, codes.contains(&"cg-faster-than-tracks"));
        assert_eq!(too_fast, codes.contains(&"off-branch"));
    }
}

/// Mirror pairs of the paper rule on the default vehicle, where one side used to converge
/// after thousands of iterations to a spurious state: each pair mirrors to rounding.
#[test]
fn paper_rule_mirror_pairs_mirror() {
    let m = scene_model(&["solver.tension=paper"]);
    for (a, b) in [
        (5.0, 4.0),
        (3.0, -1.0),
        (9.0, 8.99),
        (-2.0, -3.0),
        (0.5, 0.0),
    ] {
        let p = steady::solve(&m, &SteadyDrive::Tracks { left: a, right: b }, None)
            .expect("converges")
            .solution;
        let q = steady::solve(&m, &SteadyDrive::Tracks { left: b, right: a }, None)
            .expect("converges")
            .solution;
        assert!((p.velocity[0] - q.velocity[0]).abs() < 1e-9, "{a},{b}");
        assert!((p.velocity[1] + q.velocity[1]).abs() < 1e-9, "{a},{b}");
        assert!((p.yaw_rate + q.yaw_rate).abs() < 1e-9, "{a},{b}");
        assert!((p.tracks[0].tension - q.tracks[1].tension).abs() < 1e-6 * m.vehicle.weight);
        // A right turn for the faster left track.
        assert!(p.yaw_rate < 0.0, "{a},{b}: yaw rate {}", p.yaw_rate);
    }
}

/// A state found by the property tests (belt rule, a heavy vehicle with a high rolling
/// resistance on a strong, nearly rate-independent soil, both tracks forward at 0.377 and
/// 1.065 m/s): the solver converged to the hull moving backwards at 1.8 m/s and turning
/// away from the faster track. Within the CG-speed and pivot bounds, it passed the branch
/// test: the model's rolling resistance follows the track speed's sign, so it pushes the
/// hull backwards whichever way the hull moves. The branch test now also asks, on level
/// ground, that the CG move the way both tracks drive it and turn toward the slower track:
/// the state is flagged `off-branch`.
#[test]
fn a_hull_moving_against_both_tracks_is_not_a_turn() {
    let v = Vehicle {
        weight: 95_756.9,
        contact_length: 1.5,
        track_width: 0.211_62,
        tread: 2.215_21,
        road_wheel_spacing: 0.627_54,
        cg_height: 1.471_55,
        cg_offset: 0.064_94,
        yaw_inertia: 5821.8,
        approach_angle: 10.0 * DEG,
        departure_angle: 10.0 * DEG,
        sprocket_power: 2e5,
        rolling_resistance: 0.146_923,
    };
    let s = Soil {
        a: 57_296.0,
        m: 52_242.0,
        n: 8.17e-7,
        c_d: 7870.9,
        lambda: 70.58,
        g: 13_572_357.0,
    };
    let m = model(v, s, TensionRule::Belt);
    // The soil cannot carry the rolling resistance here: not even straight running at the
    // mean track speed has a steady state ...
    let straight = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 0.721,
            right: 0.721,
        },
        None,
    );
    assert!(
        straight.is_err(),
        "{:?}",
        straight.map(|s| s.solution.velocity)
    );
    // ... and the turns' only states move backwards, against both tracks: off the branch.
    for (left, right) in [(0.377, 1.065), (1.065, 0.377)] {
        let sol = steady::solve(&m, &SteadyDrive::Tracks { left, right }, None)
            .expect("converges (to a spurious state)")
            .solution;
        assert!(
            sol.velocity[0] < 0.0,
            "{left},{right}: v {:?}",
            sol.velocity
        );
        assert!(
            sol.yaw_rate * (right - left) < 0.0,
            "{left},{right}: r {}",
            sol.yaw_rate
        );
        let codes: Vec<&str> = sol
            .warnings
            .iter()
            .map(tracksteer::model::Warning::code)
            .collect();
        assert!(codes.contains(&"off-branch"), "{left},{right}: {codes:?}");
    }
}
