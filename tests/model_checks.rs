//! The checks of docs/model.md section 10, each with its tolerance.

use tracksteer::model::drive::{Drive, FourierSeries, History, Steps};
use tracksteer::model::forces::{self, Inputs};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::model::{Ground, Model, Options, Soil, State, TensionRule, Turn};
use tracksteer::presets;
use tracksteer::units::DEG;

fn model_with(soil: Soil, tension: TensionRule, ground: Ground) -> Model {
    Model::new(
        presets::m113(),
        soil,
        ground,
        Options {
            tension,
            ..Options::default()
        },
    )
    .expect("valid")
}

fn m7b(tension: TensionRule) -> Model {
    model_with(presets::soil_139_144(), tension, Ground::default())
}

fn solve(m: &Model, left: f64, right: f64) -> steady::Steady {
    steady::solve(m, &SteadyDrive::Tracks { left, right }, None).expect("converges")
}

/// Check 1: straight running on level ground.
#[test]
fn straight_running() {
    for rule in [TensionRule::Belt, TensionRule::Paper, TensionRule::Off] {
        let m = m7b(rule);
        let s = solve(&m, 5.0, 5.0).solution;
        assert!(s.yaw_rate.abs() < 1e-9, "{rule}: r = {}", s.yaw_rate);
        assert!(
            s.velocity[1].abs() < 1e-9,
            "{rule}: v_y = {}",
            s.velocity[1]
        );
        // Traction equals rolling resistance: sum of T_j = f_r W (within the solver tolerance).
        let traction = s.tracks[0].tension + s.tracks[1].tension;
        let rolling = m.vehicle.rolling_resistance * m.vehicle.weight;
        assert!(
            (traction - rolling).abs() < 1e-6 * rolling,
            "{rule}: {traction} vs {rolling}"
        );
        // Both tracks slip equally, by an amount set by w_eps.
        let (wl, wr) = (s.tracks[0].slip_long, s.tracks[1].slip_long);
        // The paper's rule treats the two tracks differently in the same state (left outer
        // on a tie), so their stress fields differ slightly; the other rules are symmetric.
        let tol = if rule == TensionRule::Paper {
            1e-3 * wl.abs()
        } else {
            1e-12
        };
        assert!((wl - wr).abs() < tol, "{rule}: slips {wl} {wr}");
        assert!(
            wl > 0.0 && wl < m.options.slip_regularisation,
            "{rule}: slip {wl}"
        );
        assert!(s.centres.is_none() && s.radius().is_none());
    }
}

/// Check 2: swapping the track speeds mirrors the motion.
#[test]
fn mirror_symmetry() {
    for rule in [TensionRule::Belt, TensionRule::Paper, TensionRule::Off] {
        let m = m7b(rule);
        for (a, b) in [(6.0, 4.0), (2.0, -2.0), (3.0, 0.0), (1.0, 1.5)] {
            let s = solve(&m, a, b).solution;
            let t = solve(&m, b, a).solution;
            let tol = 1e-7;
            assert!((s.velocity[0] - t.velocity[0]).abs() < tol, "{rule} v_x");
            assert!((s.velocity[1] + t.velocity[1]).abs() < tol, "{rule} v_y");
            assert!((s.yaw_rate + t.yaw_rate).abs() < tol, "{rule} r");
            assert!(
                (s.tracks[0].tension - t.tracks[1].tension).abs() < 1e-3,
                "{rule} T"
            );
            assert!(
                (s.power_total() - t.power_total()).abs() < 1e-3,
                "{rule} PT"
            );
        }
    }
}

/// Check 3: the rigid-plastic cohesive limit has closed forms, and Steeds' moment.
#[test]
fn rigid_plastic_closed_forms() {
    let c = 10e3;
    let soil = Soil {
        a: c,
        m: 0.0,
        n: 0.0,
        c_d: 0.0,
        lambda: 0.0,
        g: 1e15,
    };
    let m = model_with(soil, TensionRule::Off, Ground::default());
    let veh = &m.vehicle;
    let (l, d, bt) = (veh.contact_length, veh.track_width, veh.tread);
    // A slow state (no lift-off) with the hull ICR ahead of the centre.
    let (v_x, v_y, r) = (1.0, -0.15, -0.4);
    let speed = [1.3, 0.7];
    let inp = Inputs {
        speed,
        v_x,
        v_y,
        r,
        accel: (0.0, 0.0),
        psi: 0.0,
        tension: [0.0; 2],
        slip: None,
        at: None,
    };
    let res = forces::evaluate(&m, &inp, None);
    let x_i = -v_y / r;
    for j in 0..2 {
        let side = [1.0, -1.0][j];
        let wx: f64 = speed[j] - (v_x - r * side * bt / 2.0);
        let cc = (wx / r).abs();
        let (u0, u1) = (-l / 2.0 - x_i, l / 2.0 - x_i);
        let fx = c * d * wx.signum() * cc * ((u1 / cc).asinh() - (u0 / cc).asinh());
        let hyp = |u: f64| (cc * cc + u * u).sqrt();
        let fy = -r.signum() * c * d * (hyp(u1) - hyp(u0));
        let i2 = |u: f64| 0.5 * u * hyp(u) - 0.5 * cc * cc * (u / cc).asinh();
        // Moment about the CG (C_X = 0): ∫ X tau_y = ∫ (u + X_I) tau_y.
        let my = -r.signum() * c * d * ((i2(u1) - i2(u0)) + x_i * (hyp(u1) - hyp(u0)));
        let mz = my - side * bt / 2.0 * fx;
        let t = &res.tracks[j];
        let rel = 1e-6;
        assert!(
            (t.traction - fx).abs() < rel * fx.abs().max(1.0),
            "track {j} F_x {} vs {fx}",
            t.traction
        );
        assert!(
            (t.lateral - fy).abs() < rel * fy.abs().max(1.0),
            "track {j} F_y {} vs {fy}",
            t.lateral
        );
        assert!(
            (t.moment - mz).abs() < rel * mz.abs().max(1.0),
            "track {j} M {} vs {mz}",
            t.moment
        );
    }
    // Steeds: as C -> 0 and X_I -> 0 the lateral-resistance moment of both tracks tends to
    // c D L^2 / 2 = mu W L / 4 with uniform pressure.
    let r = 1.0;
    let w0 = 1e-7;
    let speed = [w0 - r * bt / 2.0, w0 + r * bt / 2.0];
    let inp = Inputs {
        speed,
        v_x: 0.0,
        v_y: 0.0,
        r,
        accel: (0.0, 0.0),
        psi: 0.0,
        tension: [0.0; 2],
        slip: None,
        at: None,
    };
    let res = forces::evaluate(&m, &inp, None);
    let lateral_moment: f64 = res.tracks.iter().map(|t| t.moment + 0.0).sum::<f64>()
        + (res.tracks[0].traction - res.tracks[1].traction) * bt / 2.0;
    let steeds = c * d * l * l / 2.0;
    assert!(
        (lateral_moment.abs() - steeds).abs() < 1e-4 * steeds,
        "{lateral_moment} vs {steeds}"
    );
    let mu = 2.0 * c * d * l / veh.weight;
    assert!((steeds - mu * veh.weight * l / 4.0).abs() < 1e-9 * steeds);
}

/// Check 4: the power identity, in steady state.
#[test]
fn power_identity_steady() {
    for rule in [TensionRule::Belt, TensionRule::Paper, TensionRule::Off] {
        let m = m7b(rule);
        for (a, b) in [(6.0, 4.0), (2.0, -2.0), (5.0, 5.0), (8.0, 3.0)] {
            let s = solve(&m, a, b).solution;
            let res = tracksteer::model::power::identity_residual(&m, &s);
            let scale = s.sprocket_power_total().abs().max(1.0);
            assert!(
                res.abs() < 1e-6 * scale,
                "{rule} ({a},{b}): {res} W of {scale}"
            );
            // On level ground in steady state, the A59 power and the sprocket power differ
            // by the rolling resistance's share of the slip, sum of f_r N_j sgn(V_j) w_x,j.
            let diff: f64 = s.power_total() - s.sprocket_power_total();
            let want: f64 = s
                .tracks
                .iter()
                .map(|t| t.rolling_resistance * t.slip_long)
                .sum();
            assert!(
                (diff - want).abs() < 1e-6 * scale,
                "{rule}: {diff} vs {want}"
            );
        }
    }
}

/// Check 4: the power identity in transient, at every output sample.
#[test]
fn power_identity_transient() {
    let ground = Ground {
        slope: 8.0 * DEG,
        aspect: 30.0 * DEG,
    };
    let m = model_with(presets::soil_139_144(), TensionRule::Belt, ground);
    let drive = Drive {
        tracks: [
            History::Steps(Steps::single(3.0, 5.0, 0.2, 1.0)),
            History::Steps(Steps::single(3.0, 2.0, 0.5, 0.8)),
        ],
    };
    let mut worst: f64 = 0.0;
    transient::simulate_with(
        &m,
        &drive,
        &State::straight(3.0),
        4.0,
        0.1,
        &TransientOptions::default(),
        |s| {
            let res = tracksteer::model::power::identity_residual(&m, s);
            worst = worst.max(res.abs() / s.sprocket_power_total().abs().max(1e3));
        },
    )
    .expect("runs");
    assert!(
        worst < 1e-6,
        "worst relative power-identity residual {worst}"
    );
}

/// Check 5: the tension redistribution conserves each track's load and the pitch moment,
/// seen in the solved stress field (the raw stress integrates to `N_j`).
#[test]
fn tension_relief_conserves_load() {
    for rule in [TensionRule::Belt, TensionRule::Paper] {
        let m = m7b(rule);
        let s = solve(&m, 6.0, 4.0).solution;
        let d = m.vehicle.track_width;
        let mut moment = 0.0;
        for t in &s.tracks {
            let load: f64 = t
                .nodes
                .iter()
                .map(|n| n.weight * n.normal_stress_raw * d)
                .sum();
            assert!(
                (load - t.normal_load).abs() < 1e-9 * t.normal_load,
                "{rule}: {load} vs {}",
                t.normal_load
            );
            moment += t
                .nodes
                .iter()
                .map(|n| n.weight * n.x * n.normal_stress_raw * d)
                .sum::<f64>();
        }
        // Pitch moment of the normal stress = W (C_X cos eta) + H (m g_x - m a_x) with tension
        // relief contributing nothing.
        let want = -m.mass * s.acceleration[0] * m.vehicle.cg_height;
        assert!(
            (moment - want).abs() < 1e-6 * m.vehicle.weight,
            "{rule}: {moment} vs {want}"
        );
        // The belt rule relieves the rear of the driving track.
        if rule == TensionRule::Belt {
            let left = &s.tracks[0];
            assert!(left.tension > 0.0);
            let rear = left.nodes.first().expect("nodes");
            let mid = &left.nodes[left.nodes.len() / 2];
            assert!(rear.normal_stress_raw < mid.normal_stress_raw);
        }
    }
}

/// Check 6: doubling the quadrature nodes changes forces by less than 1e-6 relative.
#[test]
fn quadrature_converges() {
    let cases = [
        (presets::soil_139_144(), TensionRule::Belt, [6.0, 4.0]),
        (presets::soil_139_144(), TensionRule::Paper, [8.6, 7.46]),
        (presets::soil_157_159(), TensionRule::Belt, [2.0, -2.0]),
        (presets::soil_131_134(), TensionRule::Off, [3.65, 2.43]),
        (presets::soil_139_144(), TensionRule::Belt, [3.0, 0.0]),
    ];
    for (soil, rule, [a, b]) in cases {
        let m = model_with(soil, rule, Ground::default());
        let s = solve(&m, a, b).solution;
        let fine = m
            .with_options(Options {
                nodes_per_panel: 16,
                ..m.options.clone()
            })
            .expect("valid");
        let inp = Inputs {
            speed: [a, b],
            v_x: s.velocity[0],
            v_y: s.velocity[1],
            r: s.yaw_rate,
            accel: (s.acceleration[0], s.acceleration[1]),
            psi: 0.0,
            tension: [s.tracks[0].tension, s.tracks[1].tension],
            slip: None,
            at: None,
        };
        let f8 = forces::evaluate(&m, &inp, None);
        let f16 = forces::evaluate(&fine, &inp, None);
        let scale = m.vehicle.weight;
        for j in 0..2 {
            for (x, y, what) in [
                (f8.tracks[j].traction, f16.tracks[j].traction, "traction"),
                (f8.tracks[j].lateral, f16.tracks[j].lateral, "lateral"),
                (
                    f8.tracks[j].moment / m.vehicle.contact_length,
                    f16.tracks[j].moment / m.vehicle.contact_length,
                    "moment",
                ),
                (
                    f8.tracks[j].dissipation,
                    f16.tracks[j].dissipation,
                    "dissipation",
                ),
            ] {
                let tol = 1e-6
                    * if what == "dissipation" {
                        y.abs().max(1.0)
                    } else {
                        scale
                    };
                assert!(
                    (x - y).abs() < tol,
                    "({a},{b}) track {j} {what}: {x} vs {y}"
                );
            }
        }
    }
}

/// Check 8: zero slope reproduces level ground, and the aspect is 2 pi periodic.
#[test]
fn slope_limits() {
    let level = solve(&m7b(TensionRule::Belt), 6.0, 4.0).solution;
    let flat = model_with(
        presets::soil_139_144(),
        TensionRule::Belt,
        Ground {
            slope: 0.0,
            aspect: 1.3,
        },
    );
    let f = solve(&flat, 6.0, 4.0).solution;
    assert_eq!(level.velocity, f.velocity);
    assert_eq!(level.yaw_rate, f.yaw_rate);
    let a = model_with(
        presets::soil_139_144(),
        TensionRule::Belt,
        Ground {
            slope: 10.0 * DEG,
            aspect: 40.0 * DEG,
        },
    );
    let b = model_with(
        presets::soil_139_144(),
        TensionRule::Belt,
        Ground {
            slope: 10.0 * DEG,
            aspect: 40.0 * DEG + std::f64::consts::TAU,
        },
    );
    let (sa, sb) = (solve(&a, 6.0, 4.0).solution, solve(&b, 6.0, 4.0).solution);
    assert!((sa.yaw_rate - sb.yaw_rate).abs() < 1e-9);
    assert!((sa.velocity[0] - sb.velocity[0]).abs() < 1e-9);
    // Across the slope (aspect 90 deg) the downhill (left) track carries more load.
    let c = model_with(
        presets::soil_139_144(),
        TensionRule::Off,
        Ground {
            slope: 10.0 * DEG,
            aspect: 90.0 * DEG,
        },
    );
    let sc = solve(&c, 5.0, 5.0).solution;
    assert!(sc.tracks[0].normal_load > sc.tracks[1].normal_load);
    assert!(sc.tracks[0].tension > sc.tracks[1].tension);
}

/// The three ways of driving agree on the same steady state.
#[test]
fn drives_agree() {
    let m = m7b(TensionRule::Belt);
    let s = solve(&m, 6.0, 4.0).solution;
    let radius = s.radius().expect("turning");
    let by_radius = steady::solve(
        &m,
        &SteadyDrive::Radius {
            radius,
            speed: s.speed(),
            turn: Turn::Right,
        },
        None,
    )
    .expect("radius");
    let ratio = s.steering_ratio().expect("ratio");
    let by_ratio = steady::solve(
        &m,
        &SteadyDrive::Ratio {
            ratio,
            speed: s.speed(),
            turn: Turn::Right,
        },
        None,
    )
    .expect("ratio");
    for other in [&by_radius.solution, &by_ratio.solution] {
        assert!(
            (other.tracks[0].speed - 6.0).abs() < 1e-6,
            "{}",
            other.tracks[0].speed
        );
        assert!(
            (other.tracks[1].speed - 4.0).abs() < 1e-6,
            "{}",
            other.tracks[1].speed
        );
        assert!((other.yaw_rate - s.yaw_rate).abs() < 1e-7);
    }
}

/// A steady transient settles on the steady state (and Eq. 1 drives a run).
#[test]
fn fourier_drive_runs_and_steady_inputs_settle() {
    let m = m7b(TensionRule::Belt);
    let drive = Drive {
        tracks: [History::Constant(6.0), History::Constant(4.0)],
    };
    let run = transient::simulate(
        &m,
        &drive,
        &State::straight(5.0),
        8.0,
        0.5,
        &TransientOptions::default(),
    )
    .expect("runs");
    let last = run.samples.last().expect("samples");
    let s = solve(&m, 6.0, 4.0).solution;
    assert!(
        (last.yaw_rate - s.yaw_rate).abs() < 1e-5,
        "{} vs {}",
        last.yaw_rate,
        s.yaw_rate
    );
    assert!((last.velocity[0] - s.velocity[0]).abs() < 1e-5);
    // A short Eq. 1 drive (first rows of test 140) runs without trouble.
    let ft = 0.3048;
    let outer =
        FourierSeries::from_table(&[19.704, 74.107, 17.046], &[0.0, -54.121, -0.236], ft, 60.0)
            .expect("ok");
    let inner =
        FourierSeries::from_table(&[17.737, 64.482, 15.305], &[0.0, -48.583, -0.309], ft, 60.0)
            .expect("ok");
    let drive = Drive {
        tracks: [History::Fourier(outer), History::Fourier(inner)],
    };
    let v0 = drive.speeds(0.0);
    let run = transient::simulate(
        &m,
        &drive,
        &State::straight(0.5 * (v0[0] + v0[1])),
        5.0,
        0.5,
        &TransientOptions::default(),
    )
    .expect("runs");
    assert_eq!(run.samples.len(), 11);
    assert!(
        run.samples
            .iter()
            .all(|s| s.velocity.iter().all(|v| v.is_finite()))
    );
}

/// `R / R_kin` of a steady turn, with `R_kin = (B/2)(epsilon + 1)/(epsilon - 1)`
/// (docs/model.md section 5).
fn radius_over_kinematic(m: &Model, s: &tracksteer::model::Solution) -> f64 {
    let eps = s.steering_ratio().expect("inner track moves");
    let r_kin = 0.5 * m.vehicle.tread * (eps + 1.0) / (eps - 1.0);
    s.radius().expect("turning") / r_kin
}

/// Check 9: in the Coulomb limit (rolling resistance to zero, low speed, the shear law
/// saturated, uniform pressure) the track slip poles sit at `xi = ±0.136` and
/// `R / R_kin = 1.336` for `B / L = 85 / 105`, whatever the friction level
/// (docs/model.md section 10, check 9).
#[test]
fn coulomb_limit_of_the_slip_geometry() {
    let mut vehicle = presets::m113();
    vehicle.cg_offset = 0.0;
    vehicle.rolling_resistance = 1e-6;
    assert!((vehicle.tread / vehicle.contact_length - 85.0 / 105.0).abs() < 1e-12);
    // Three friction levels: the cohesions of Table 2's three rows (1.75, 1.56, 4.06 psi),
    // without friction or rate effect, 1000 times as stiff in shear.
    for table2 in [
        presets::soil_131_134(),
        presets::soil_139_144(),
        presets::soil_157_159(),
    ] {
        let soil = Soil {
            n: 0.0,
            c_d: 0.0,
            g: 1000.0 * table2.g,
            ..table2
        };
        let m = Model::new(
            vehicle.clone(),
            soil,
            Ground::default(),
            Options {
                tension: TensionRule::Off,
                ..Options::default()
            },
        )
        .expect("valid");
        for (ratio, turn) in [(1.3, Turn::Right), (2.0, Turn::Left)] {
            let drive = SteadyDrive::Ratio {
                ratio,
                speed: 0.5,
                turn,
            };
            let s = steady::solve(&m, &drive, None).expect("converges").solution;
            let o = turn.outer();
            let xi = s.xi(m.vehicle.contact_length).expect("turning");
            let k = radius_over_kinematic(&m, &s);
            let c = m.soil.cohesion();
            assert!(
                (xi[o] - 0.136).abs() < 1e-3 && (xi[1 - o] + 0.136).abs() < 1e-3,
                "cohesion {c} Pa, ratio {ratio}: xi outer {} inner {}",
                xi[o],
                xi[1 - o]
            );
            assert!(
                (k - 1.336).abs() < 2e-3,
                "cohesion {c} Pa, ratio {ratio}: R/R_kin = {k}"
            );
        }
    }
}

/// Check 10: over a whole Fourier-driven event the heading changes by
/// `(A1_outer - A1_inner) T_t / (B k)`, `k = R / R_kin` of the steady turn at the run's
/// mean track speeds: test 140 at `T_t = 60 s`, about 729 degrees (docs/model.md section 10,
/// check 10).
#[test]
fn heading_of_a_fourier_driven_event() {
    let scene =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/test140_fourier.toml");
    let c = tracksteer::scene::Scene::load(&scene, &[])
        .expect("loads")
        .compile()
        .expect("compiles");
    let t = c.drive.transient().expect("transient");
    let [History::Fourier(outer), History::Fourier(inner)] = &t.drive.tracks else {
        panic!("test 140 is driven by Eq. 1 on both tracks, the outer on the left");
    };
    let period = outer.period;
    assert_eq!(period, 60.0);
    // A_1 of Table 12, ft/s: 19.704 outer, 17.737 inner (docs/data.md).
    let ft = 0.3048;
    assert!((outer.mean - 19.704 * ft).abs() < 1e-12 && (inner.mean - 17.737 * ft).abs() < 1e-12);
    let m = &c.model;
    let k = radius_over_kinematic(m, &solve(m, outer.mean, inner.mean).solution);
    assert!((1.2..1.4).contains(&k), "k = {k}");
    let want = (outer.mean - inner.mean) * period / (m.vehicle.tread * k);
    let run = transient::simulate(
        m,
        &t.drive,
        &t.initial,
        period,
        0.5,
        &TransientOptions::default(),
    )
    .expect("runs");
    let first = run.samples.first().expect("samples");
    let last = run.samples.last().expect("samples");
    assert!((last.time - period).abs() < 1e-9, "ended at {}", last.time);
    // The outer track is the left one: a right turn, heading decreasing.
    let heading = last.pose[2] - first.pose[2];
    assert!(
        (-heading - want).abs() < 0.05 * want,
        "heading {:.1} deg, expected -{:.1} deg (k = {k:.4})",
        heading / DEG,
        want / DEG
    );
}
