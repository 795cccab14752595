//! The sandbox driven through `egui_kittest` with the wgpu renderer (lavapipe in CI): widgets
//! and the command queue change the simulation only in `App::run_logic`.
//!
//! `the_default_layout_matches_its_snapshot` compares the window with
//! `tests/snapshots/default_layout.png`. After a deliberate change of the layout, update the
//! image with `UPDATE_SNAPSHOTS=1 cargo test --test sandbox the_default_layout`, look at it,
//! and commit it (`*.new.png`, `*.diff.png` and `*.old.png` beside it are ignored by git).
#![cfg(feature = "gui")]

mod common;
use common::harness;
#[path = "common/files.rs"]
mod files;

use std::path::PathBuf;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use tracksteer::app::{App, Command, Control, Convergence, Mode, Sim, find_scenes};
use tracksteer::model::Turn;

fn finite(app: &App) -> bool {
    let s = app.sim.solution();
    s.yaw_rate.is_finite()
        && s.velocity.iter().all(|v| v.is_finite())
        && s.tracks.iter().all(|t| t.power.is_finite())
}

#[test]
fn moving_the_left_track_slider_changes_the_solved_yaw_rate() {
    let mut h = harness();
    h.run();
    let r0 = h.state().sim.solution().yaw_rate;
    assert!(r0 < 0.0, "5 / 4 m/s turns right: {r0}");
    h.get_by_role_and_label(Role::Slider, "left track")
        .set_value_accesskit(7.0);
    h.run();
    let app = h.state();
    assert_eq!(
        app.sim.control(),
        Control::Tracks {
            left: 7.0,
            right: 4.0
        }
    );
    let r1 = app.sim.solution().yaw_rate;
    // A faster outer track turns the vehicle harder to the right.
    assert!(r1 < r0 - 0.05, "{r0} -> {r1}");
    assert!(matches!(app.sim.convergence(), Convergence::Steady { .. }));
    // The same through the queue, and back.
    h.state_mut().push(Command::SetControl(Control::Tracks {
        left: 5.0,
        right: 4.0,
    }));
    h.run();
    assert!((h.state().sim.solution().yaw_rate - r0).abs() < 1e-9);
    common::render(&mut h, "the layout renders");
}

#[test]
fn transient_mode_steps_and_plays_forward_in_time() {
    let mut h = harness();
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    assert_eq!(h.state().sim.mode(), Mode::Transient);
    assert_eq!(h.state().sim.time(), 0.0);
    h.get_by_label("step").click();
    h.run();
    let t1 = h.state().sim.time();
    assert!((t1 - 0.05).abs() < 1e-12, "{t1}");
    assert!(!h.state().sim.transient().playing);
    // The run starts in the steady turn: one step later it is still turning right.
    assert!(h.state().sim.solution().yaw_rate < -0.1);
    h.state_mut().push(Command::Play);
    h.run_steps(10);
    let t2 = h.state().sim.time();
    assert!(t2 > t1 + 0.05, "{t1} -> {t2}");
    assert!(h.state().sim.history().len() >= 10);
    h.state_mut().push(Command::Reset);
    h.run();
    assert_eq!(h.state().sim.time(), 0.0);
    assert!(finite(h.state()));
    common::render(&mut h, "the layout with plots renders");
}

#[test]
fn every_shipped_scene_loads() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let scenes = find_scenes(Some(&dir.join("x.toml")));
    assert!(scenes.len() >= 15, "{scenes:?}");
    let mut h = harness();
    for p in scenes {
        h.state_mut().push(Command::LoadScene(p.clone()));
        h.run();
        let app = h.state();
        assert_eq!(app.sim.scene_path(), p, "{:?}", app.sim.warnings());
        assert!(
            app.sim.warnings().is_empty(),
            "{p:?}: {:?}",
            app.sim.warnings()
        );
        assert!(finite(app), "{p:?}");
        let text = std::fs::read_to_string(&p).expect("readable");
        let transient = ["fourier", "steps", "csv"]
            .iter()
            .any(|m| text.contains(&format!("mode = \"{m}\"")));
        assert_eq!(app.sim.mode() == Mode::Transient, transient, "{p:?}");
    }
    h.state_mut().push(Command::LoadDefaultScene);
    h.run();
    assert_eq!(
        h.state().sim.control(),
        Control::Tracks {
            left: 5.0,
            right: 4.0
        }
    );
}

#[test]
fn nonsensical_values_warn_and_keep_the_last_state() {
    let mut h = harness();
    h.run();
    let before = h.state().sim.solution().clone();
    h.get_by_role_and_label(Role::Slider, "left track")
        .set_value_accesskit(500.0);
    h.run();
    assert!(
        h.state()
            .sim
            .warnings()
            .iter()
            .any(|w| w.contains("left track speed")),
        "{:?}",
        h.state().sim.warnings()
    );
    assert_eq!(*h.state().sim.solution(), before);
    // The warning is on screen.
    let _ = h.get_by_label_contains("left track speed = 500");
    for c in [
        Command::SetControl(Control::Tracks {
            left: f64::NAN,
            right: 4.0,
        }),
        Command::SetGround {
            slope_rad: 80f64.to_radians(),
            heading_rad: 0.0,
        },
        Command::SetRate(3.7),
        Command::LoadScene(PathBuf::from("no/such/scene.toml")),
    ] {
        h.state_mut().push(c);
        h.run();
    }
    assert_eq!(
        h.state().sim.warnings().len(),
        5,
        "{:?}",
        h.state().sim.warnings()
    );
    assert_eq!(*h.state().sim.solution(), before);
    h.get_by_label("dismiss").click();
    h.run();
    assert!(h.state().sim.warnings().is_empty());
    common::render(&mut h, "renders");
}

#[test]
fn a_steady_state_that_does_not_converge_shows_a_banner_and_the_best_state() {
    let mut h = harness();
    // `tracksteer steady --ratio 3 --speed 20 --turn right` exits 3 (spin-out). (At 15 m/s
    // the solver now converges, to a state flagged off-branch, pivot beyond the contact,
    // lift-off and power over the available.)
    h.state_mut().push(Command::SetControl(Control::Ratio {
        ratio: 3.0,
        speed: 20.0,
        turn: Turn::Right,
    }));
    h.run();
    let app = h.state();
    assert!(
        matches!(app.sim.convergence(), Convergence::NotConverged { .. }),
        "{:?}",
        app.sim.convergence()
    );
    assert!(finite(app));
    let _ = h.get_by_label_contains("NOT converged: scaled residual");
    common::render(&mut h, "renders");
}

// The reference is of the default build: without the recorder the file row reads
// differently.
#[cfg(feature = "record")]
#[test]
fn the_default_layout_matches_its_snapshot() {
    if !common::gpu::available("sandbox::the_default_layout_matches_its_snapshot") {
        return;
    }
    // The built-in scene in steady mode at 1280 x 720: no time, rate or frame-time text is
    // on screen (those appear in transient mode only). The tolerance admits the small
    // rasterisation differences between software and hardware renderers (anti-aliased
    // edges of the 3D view), not a moved panel or a changed number: one more radio button
    // in the drive row differs by about 1000 pixels and fails (checked), hence 400.
    let mut h = harness();
    h.run();
    // The speed-limit readout is searched on a thread: its result, not "searching...".
    h.state_mut().io.limit.wait();
    h.run();
    let options = egui_kittest::SnapshotOptions::new()
        .threshold(1.0)
        .max_failed_pixels(400);
    if let Err(e) = h.try_snapshot_options("default_layout", &options) {
        panic!("{e}");
    }
}

/// The left panel's collapsing section `name`, opened.
fn open_section(h: &mut Harness<'static, App>, name: &str) {
    h.get_by_label(name).scroll_to_me();
    h.run();
    h.get_by_label(name).click();
    h.run();
}

/// Scrolls the left panel to the widget with `role` and `label`.
fn scroll_to(h: &mut Harness<'static, App>, role: Role, label: &str) {
    h.get_by_role_and_label(role, label).scroll_to_me();
    h.run();
}

#[test]
fn a_soil_constant_set_in_the_panel_changes_the_solution() {
    let mut h = harness();
    h.run();
    open_section(&mut h, "Soil");
    let before = h.state().sim.solution().clone();
    let _ = h.get_by_label_contains("Table 2, series 139-144");
    // A is shown in kPa (SI): 6.5 psi = 44.8 kPa; a stronger soil.
    h.get_by_role_and_label(Role::SpinButton, "A")
        .set_value_accesskit(60.0);
    h.run();
    let app = h.state();
    assert!(app.sim.warnings().is_empty(), "{:?}", app.sim.warnings());
    assert!(
        (app.sim.model().soil.a - 60e3).abs() < 1e-6,
        "{}",
        app.sim.model().soil.a
    );
    assert!(matches!(app.sim.convergence(), Convergence::Steady { .. }));
    let after = app.sim.solution();
    assert!(
        (after.yaw_rate - before.yaw_rate).abs() > 1e-4
            || (after.tracks[0].tension - before.tracks[0].tension).abs() > 1.0,
        "{} -> {}",
        before.yaw_rate,
        after.yaw_rate
    );
    let _ = h.get_by_value("custom (edited, or the scene's own)");
    // Typed text with a unit: back to 6.5 psi.
    let a = h.get_by_role_and_label(Role::SpinButton, "A");
    a.focus();
    h.run();
    h.get_by_role_and_label(Role::SpinButton, "A")
        .type_text("6.5 psi");
    h.key_press(egui::Key::Enter);
    h.run();
    let app = h.state();
    assert!(app.sim.warnings().is_empty(), "{:?}", app.sim.warnings());
    assert!(
        (app.sim.model().soil.a - 6.5 * tracksteer::units::PSI).abs() < 1e-6,
        "{}",
        app.sim.model().soil.a
    );
    // The soil is the preset again; another preset from the menu.
    h.get_by_value("Redwood site 7B, series 139-144 (CH clay, natural)")
        .click();
    h.run();
    h.get_by_label("WES site 8, series 157-159 (CL clay, hydraulic fill)")
        .click();
    h.run();
    assert_eq!(
        h.state().sim.model().soil,
        tracksteer::presets::soil_157_159()
    );
    assert!(finite(h.state()));
    common::render(&mut h, "renders with the soil panel open");
}

#[test]
fn nonsensical_soil_and_vehicle_values_are_refused_with_the_reason() {
    let mut h = harness();
    h.run();
    open_section(&mut h, "Soil");
    open_section(&mut h, "Vehicle");
    let before = h.state().sim.solution().clone();
    let model_before = h.state().sim.model().clone();
    h.get_by_role_and_label(Role::SpinButton, "A")
        .set_value_accesskit(-5.0);
    h.run();
    scroll_to(&mut h, Role::SpinButton, "contact length L");
    h.get_by_role_and_label(Role::SpinButton, "contact length L")
        .set_value_accesskit(0.0);
    h.run();
    // Text that is not a number.
    scroll_to(&mut h, Role::SpinButton, "G");
    h.get_by_role_and_label(Role::SpinButton, "G").focus();
    h.run();
    h.get_by_role_and_label(Role::SpinButton, "G")
        .type_text("NaN");
    h.key_press(egui::Key::Enter);
    h.run();
    let w = h.state().sim.warnings().to_vec();
    assert!(
        w.iter().any(|w| w.starts_with("refused: soil.a: ")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.starts_with("refused: vehicle.contact_length: ")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.starts_with("refused: soil.g: ") && w.contains("NaN")),
        "{w:?}"
    );
    // Straight through the queue, too: NaN and infinite values.
    let mut soil = model_before.soil.clone();
    soil.n = f64::NAN;
    h.state_mut().push(Command::SetSoil(soil));
    let mut v = model_before.vehicle.clone();
    v.weight = f64::INFINITY;
    h.state_mut().push(Command::SetVehicle(v));
    h.run();
    let app = h.state();
    assert!(
        app.sim
            .warnings()
            .iter()
            .any(|w| w.starts_with("refused: soil.n: NaN")),
        "{:?}",
        app.sim.warnings()
    );
    assert!(
        app.sim
            .warnings()
            .iter()
            .any(|w| w.starts_with("refused: vehicle.weight: inf")),
        "{:?}",
        app.sim.warnings()
    );
    assert_eq!(*app.sim.solution(), before);
    assert_eq!(app.sim.model().soil, model_before.soil);
    assert_eq!(app.sim.model().vehicle, model_before.vehicle);
    assert!(finite(app));
    // The warnings are on screen.
    let _ = h.get_by_label_contains("refused: vehicle.contact_length");
    common::render(&mut h, "renders");
}

#[test]
fn a_vehicle_parameter_set_in_the_panel_changes_the_solution() {
    let mut h = harness();
    h.run();
    open_section(&mut h, "Vehicle");
    let r0 = h.state().sim.solution().yaw_rate;
    // Tread 85 in = 2.159 m; a wider vehicle turns less at the same track speeds.
    scroll_to(&mut h, Role::SpinButton, "tread B");
    h.get_by_role_and_label(Role::SpinButton, "tread B")
        .set_value_accesskit(2.6);
    h.run();
    let app = h.state();
    assert!(app.sim.warnings().is_empty(), "{:?}", app.sim.warnings());
    assert!((app.sim.model().vehicle.tread - 2.6).abs() < 1e-12);
    let r1 = app.sim.solution().yaw_rate;
    assert!(r1.abs() < r0.abs() - 1e-3, "{r0} -> {r1}");
    // In a paused transient run the state is shown under the new model at once.
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    let (t, before) = (h.state().sim.time(), h.state().sim.solution().clone());
    let mut soil = h.state().sim.model().soil.clone();
    soil.a *= 1.5;
    h.state_mut().push(Command::SetSoil(soil));
    h.run();
    assert_eq!(h.state().sim.time(), t);
    assert!(
        (h.state().sim.solution().tracks[0].tension - before.tracks[0].tension).abs() > 1.0,
        "{} -> {}",
        before.tracks[0].tension,
        h.state().sim.solution().tracks[0].tension
    );
    open_section(&mut h, "Solver options");
    let corr = "shear-box correction G_e = G x 4 in / L";
    h.get_by_label(corr).scroll_to_me();
    h.run();
    h.get_by_label(corr).click();
    h.run();
    assert!(!h.state().sim.model().options.shear_box_correction);
    assert!(finite(h.state()));
}

#[test]
fn f1_opens_the_help_and_f2_the_explanations() {
    let mut h = harness();
    h.run();
    assert!(h.query_by_label(tracksteer::app::HELP_TITLE).is_none());
    h.key_press(egui::Key::F1);
    h.run();
    assert!(h.state().view.help);
    let _ = h.get_by_label(tracksteer::app::HELP_TITLE);
    let _ = h.get_by_label("orbit or top camera");
    let _ = h.get_by_label("SI or US units");
    let _ = h.get_by_label_contains("show or hide: slip velocity");
    let _ = h.get_by_label("rotate the orbit camera (3D view)");
    h.key_press(egui::Key::F1);
    h.run();
    assert!(!h.state().view.help);
    h.key_press(egui::Key::F2);
    h.run();
    let _ = h.get_by_label(tracksteer::app::EXPLAIN_TITLE);
    let _ = h.get_by_label_contains("w_x,j = V_j - (v_x - r s_j");
    let _ = h.get_by_label_contains("Kondner's hyperbolic law");
    // With the current values, in the user's units.
    let _ = h.get_by_label_contains("now: P = 0.223 m (p = P/L = 0.084)");
    h.state_mut().view.units = tracksteer::units::System::Us;
    h.run();
    let _ = h.get_by_label_contains("now: P = 0.733 ft");
    common::render(&mut h, "renders with the explanations open");
}

#[test]
fn the_unit_switch_shows_us_units_and_sliders_convert_back_to_si() {
    let mut h = harness();
    h.run();
    assert!(h.query_all_by_label_contains("ft/s").next().is_none());
    h.key_press(egui::Key::U);
    h.run();
    assert_eq!(h.state().view.units, tracksteer::units::System::Us);
    // The default scene: 5 / 4 m/s = 16.404 / 13.123 ft/s.
    // The pair is broken after its " / " where it would run past the capped panel.
    let pair = h.get_by_label_contains("13.123 ft/s");
    assert!(
        pair.value()
            .is_some_and(|l| l.replace('\n', " ") == "16.404 / 13.123 ft/s"),
        "{pair:?}"
    );
    h.get_by_role_and_label(Role::Slider, "left track")
        .set_value_accesskit(10.0);
    h.run();
    match h.state().sim.control() {
        Control::Tracks { left, right } => {
            assert!((left - 3.048).abs() < 1e-12, "{left}");
            assert!((right - 4.0).abs() < 1e-12, "{right}");
        }
        c => panic!("{c:?}"),
    }
    // Back to SI with the top-bar switch.
    h.get_by_label("SI").click();
    h.run();
    assert_eq!(h.state().view.units, tracksteer::units::System::Si);
    let _ = h.get_by_label("3.048 / 4.000 m/s");
}

#[test]
fn extreme_but_valid_parameters_leave_a_usable_finite_state() {
    let mut h = harness();
    h.run();
    let base = h.state().sim.model().clone();
    let soils = [
        tracksteer::model::Soil {
            a: 1e-3,
            m: 0.0,
            ..base.soil.clone()
        },
        tracksteer::model::Soil {
            g: 1e-6,
            ..base.soil.clone()
        },
        tracksteer::model::Soil {
            a: 1e9,
            m: 1e9,
            n: 1e3,
            c_d: 1e9,
            lambda: 1e6,
            g: 1e15,
        },
    ];
    let vehicles = [
        tracksteer::model::Vehicle {
            weight: 1e9,
            ..base.vehicle.clone()
        },
        tracksteer::model::Vehicle {
            tread: 50.0,
            cg_height: 0.0,
            ..base.vehicle.clone()
        },
        tracksteer::model::Vehicle {
            cg_height: 30.0,
            cg_offset: 1.3,
            ..base.vehicle.clone()
        },
    ];
    for mode in [Mode::Steady, Mode::Transient] {
        h.state_mut().push(Command::LoadDefaultScene);
        h.state_mut().push(Command::SetMode(mode));
        h.run();
        for s in &soils {
            h.state_mut().push(Command::SetSoil(s.clone()));
            h.state_mut().push(Command::Step);
            h.run();
            assert!(finite(h.state()), "{mode:?} {s:?}");
        }
        h.state_mut().push(Command::SetSoil(base.soil.clone()));
        for v in &vehicles {
            h.state_mut().push(Command::SetVehicle(v.clone()));
            h.state_mut().push(Command::Step);
            h.run();
            assert!(finite(h.state()), "{mode:?} {v:?}");
        }
        common::render(&mut h, "renders after extreme values");
    }
}

#[test]
fn the_keys_of_the_help_table_do_what_it_says() {
    let mut h = harness();
    h.run();
    h.key_press(egui::Key::ArrowUp);
    h.run();
    assert_eq!(
        h.state().sim.control(),
        Control::Tracks {
            left: 5.25,
            right: 4.25
        }
    );
    h.key_press(egui::Key::S);
    h.run();
    assert!(!h.state().view.show.slip);
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    h.key_press(egui::Key::Plus);
    h.run();
    assert_eq!(h.state().sim.transient().rate, 2.0);
    h.key_press(egui::Key::Minus);
    h.run();
    h.key_press(egui::Key::Minus);
    h.run();
    assert_eq!(h.state().sim.transient().rate, 0.5);
    h.key_press(egui::Key::Period);
    h.run();
    assert!((h.state().sim.time() - 0.05).abs() < 1e-12);
    // The overlay checkbox's tooltip names its key.
    h.get_by_label("shear stress").hover();
    h.run();
    let _ = h.get_by_label_contains("(key H)");
}

fn scene_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
}

/// The sandbox keeps one integrator between frames, so a run played frame by frame is the
/// run `simulate` computes with output at the frame times (same steps, same states).
#[test]
fn a_played_run_is_the_simulated_run() {
    use tracksteer::app::sim::transient_options;
    use tracksteer::model::transient::simulate;
    let frame = 1.0 / 60.0;
    let frames = 90;
    for name in ["test140_fourier.toml", "m113_redwood_7b.toml"] {
        let mut sim = Sim::load(&scene_path(name)).expect("loads");
        sim.apply(Command::SetMode(Mode::Transient));
        let start = sim.transient().start;
        let drive = sim.drive();
        sim.apply(Command::Play);
        let mut played = Vec::new();
        for _ in 0..frames {
            sim.tick(frame);
            played.push(sim.solution().clone());
        }
        assert!(sim.warnings().is_empty(), "{name}: {:?}", sim.warnings());
        let duration = frames as f64 * frame;
        let run = simulate(
            sim.model(),
            &drive,
            &start,
            duration,
            frame,
            &transient_options(),
        )
        .expect("the run");
        assert_eq!(run.samples.len(), frames + 1, "{name}");
        for (k, (p, s)) in played.iter().zip(&run.samples[1..]).enumerate() {
            assert!((p.time - s.time).abs() < 1e-12, "{name} frame {k}");
            for (a, b) in p
                .pose
                .iter()
                .chain(&p.velocity)
                .chain(std::iter::once(&p.yaw_rate))
                .zip(
                    s.pose
                        .iter()
                        .chain(&s.velocity)
                        .chain(std::iter::once(&s.yaw_rate)),
                )
            {
                assert!(
                    (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                    "{name} frame {k}: {a} vs {b}"
                );
            }
        }
        let &Convergence::Transient { steps, rejected } = sim.convergence() else {
            panic!("{:?}", sim.convergence());
        };
        assert_eq!((steps, rejected), (run.steps, run.rejected), "{name}");
    }
}

#[test]
fn step_and_reset_work_with_the_kept_integrator() {
    let mut sim = Sim::load(&scene_path("test140_fourier.toml")).expect("loads");
    assert_eq!(sim.mode(), Mode::Transient);
    sim.apply(Command::Play);
    let mut first = Vec::new();
    for _ in 0..20 {
        sim.tick(1.0 / 30.0);
        first.push(sim.transient().state);
    }
    sim.apply(Command::Step);
    assert!(!sim.transient().playing);
    let t = sim.time();
    assert!((t - (20.0 / 30.0 + 0.05)).abs() < 1e-9, "{t}");
    sim.apply(Command::Reset);
    assert_eq!(sim.time(), 0.0);
    sim.apply(Command::Play);
    let mut again = Vec::new();
    for _ in 0..20 {
        sim.tick(1.0 / 30.0);
        again.push(sim.transient().state);
    }
    // Reset rebuilds the integrator: the replay is the same run, bit for bit.
    assert_eq!(first, again);
    // A new control mid-run drives from the current state on.
    let t0 = sim.time();
    sim.apply(Command::SetControl(Control::Tracks {
        left: 3.0,
        right: 3.0,
    }));
    assert!(!sim.transient().scene_drive);
    sim.tick(0.1);
    assert!((sim.time() - t0 - 0.1).abs() < 1e-9);
    assert_eq!(sim.drive().speeds(sim.time()), [3.0, 3.0]);
    assert!(sim.warnings().is_empty(), "{:?}", sim.warnings());
}

#[test]
fn the_radius_control_solves_the_turn_and_drives_the_run() {
    let mut h = harness();
    h.run();
    h.get_by_role_and_label(Role::RadioButton, "radius").click();
    h.run();
    assert!(
        matches!(h.state().sim.control(), Control::Radius { .. }),
        "{:?}",
        h.state().sim.control()
    );
    h.get_by_role_and_label(Role::Slider, "radius")
        .set_value_accesskit(25.0);
    h.run();
    let app = h.state();
    let Control::Radius {
        radius,
        speed,
        turn,
    } = app.sim.control()
    else {
        panic!("{:?}", app.sim.control());
    };
    assert!((radius - 25.0).abs() < 1e-9, "{radius}");
    assert_eq!(turn, Turn::Right, "the 5 / 4 m/s turn is to the right");
    assert!(matches!(app.sim.convergence(), Convergence::Steady { .. }));
    let r = app.sim.solution().radius().expect("turning");
    assert!((r - 25.0).abs() < 1e-3 * 25.0, "{r}");
    assert!((app.sim.solution().speed() - speed).abs() < 1e-6 * speed);
    // In the report's units the slider is in feet.
    h.state_mut().view.units = tracksteer::units::System::Us;
    h.run();
    h.get_by_role_and_label(Role::Slider, "radius")
        .set_value_accesskit(100.0);
    h.run();
    let Control::Radius { radius, .. } = h.state().sim.control() else {
        panic!();
    };
    assert!((radius - 30.48).abs() < 1e-9, "{radius}");
    // A radius <= 0 is refused with the reason; the last state stays.
    let before = h.state().sim.solution().clone();
    for bad in [0.0, -3.0, f64::NAN] {
        h.state_mut().push(Command::SetControl(Control::Radius {
            radius: bad,
            speed: 5.0,
            turn: Turn::Left,
        }));
        h.run();
    }
    let app = h.state();
    assert!(
        app.sim.warnings().iter().any(|w| w.contains("radius = 0")),
        "{:?}",
        app.sim.warnings()
    );
    assert!(app.sim.warnings().iter().any(|w| w.contains("radius = -3")));
    assert_eq!(*app.sim.solution(), before);
    // The transient run is driven by the steady turn's track speeds: it stays on it.
    let speeds = [before.tracks[0].speed, before.tracks[1].speed];
    h.state_mut().push(Command::DismissWarnings);
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    assert_eq!(h.state().sim.drive().speeds(0.0), speeds);
    for _ in 0..4 {
        h.state_mut().push(Command::Step);
        h.run();
    }
    let app = h.state();
    assert!(app.sim.warnings().is_empty(), "{:?}", app.sim.warnings());
    let r = app.sim.solution().radius().expect("turning");
    assert!((r - 30.48).abs() < 0.01 * 30.48, "{r}");
    common::render(&mut h, "renders");
}

/// Hovering a node of the right track in the 3D view picks it; a click pins it in the info
/// panel until cleared.
#[test]
fn hovering_the_view_picks_a_node_and_a_click_pins_it() {
    use tracksteer::app::pick::{Hit, project};
    let mut h = harness();
    h.run();
    let app = h.state();
    let rect = app.view.pick.view_rect.expect("the view was drawn");
    let sol = app.sim.solution();
    let m = app.sim.model();
    let right = tracksteer::model::Side::Right;
    let nodes = &sol.tracks[right].nodes;
    let i = nodes.len() / 2;
    let x = nodes[i].x;
    let p = tracksteer::app::pick::track_point(m, sol, right, x);
    let p = [p[0], p[1], p[2] + 0.99 * app.sim.look().track_height];
    let s = project(&app.view.camera, p, [rect.width(), rect.height()]).expect("visible");
    let pos = rect.min + egui::vec2(s[0], s[1]);
    // The mean node spacing (the nodes are graded, densest about the centre of rotation;
    // the pointer's position is rounded to the screen's pixels).
    let spacing = m.vehicle.contact_length / nodes.len() as f64;
    h.hover_at(pos);
    h.run();
    let Some(Hit::Track(t)) = h.state().view.pick.hover else {
        panic!("{:?}", h.state().view.pick.hover);
    };
    assert_eq!(t.track, right);
    assert!((t.x - x).abs() <= spacing, "{} vs {x}", t.x);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::default(),
        });
        h.step();
    }
    h.run();
    assert!(h.state().view.pick.pinned.is_some());
    let _ = h.get_by_label("Pinned pick");
    let _ = h.get_by_label("shear displacement");
    let _ = h.get_by_label_contains("right (node");
    common::render(&mut h, "renders");
    // The info panel scrolls at 720 px: bring the button into view before clicking it.
    h.get_by_label("clear pick").scroll_to_me();
    h.run();
    h.get_by_label("clear pick").click();
    h.run();
    assert!(h.state().view.pick.pinned.is_none());
    // A pin is dropped with its scene.
    h.hover_at(pos);
    h.run();
    h.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::default(),
    });
    h.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::default(),
    });
    h.run();
    assert!(h.state().view.pick.pinned.is_some());
    h.state_mut()
        .push(Command::LoadScene(scene_path("teach_sand.toml")));
    h.run();
    assert!(h.state().view.pick.pinned.is_none());
}

/// Every registry parameter shown in a panel: its row (found by the registry's label) sets
/// the parameter its key names, and nothing else.
#[test]
fn every_parameter_row_sets_the_parameter_its_key_names() {
    use tracksteer::model::registry::{Kind, PARAMS};
    // The ground is set by the slope and heading sliders of the drive controls.
    const NOT_IN_PANELS: [&str; 2] = ["ground.slope", "ground.aspect"];
    let mut h = harness();
    h.run();
    open_section(&mut h, "Soil");
    open_section(&mut h, "Vehicle");
    open_section(&mut h, "Solver options");
    for p in PARAMS.iter().filter(|p| !NOT_IN_PANELS.contains(&p.key)) {
        let before = h.state().sim.model().parameters();
        let old = (p.get)(&before);
        // A nearby valid value: 2 % less (an integer one step up; 1 cm for a zero offset).
        let new = match p.kind {
            Kind::Integer => old + 1.0,
            Kind::Real if old == 0.0 => 0.01,
            Kind::Real => 0.98 * old,
        };
        let unit = p.dimension.factor(p.units.si).expect("a display unit");
        scroll_to(&mut h, Role::SpinButton, p.label);
        h.get_by_role_and_label(Role::SpinButton, p.label)
            .set_value_accesskit(new / unit);
        h.run();
        let app = h.state();
        assert!(
            app.sim.warnings().is_empty(),
            "{}: {:?}",
            p.key,
            app.sim.warnings()
        );
        let after = app.sim.model().parameters();
        let got = after.get(p.key).expect("a registry key");
        assert!(
            (got - new).abs() <= 1e-9 * new.abs(),
            "row `{}` set {} to {got}, wanted {new}",
            p.label,
            p.key
        );
        for other in PARAMS.iter().filter(|o| o.key != p.key) {
            let moved = (other.get)(&after) != (other.get)(&before);
            // Delta_I = f_r L follows the vehicle while it is left to the model.
            let follows = other.is_auto(&after)
                && matches!(
                    p.key,
                    "vehicle.rolling_resistance" | "vehicle.contact_length"
                );
            assert!(
                !moved || follows,
                "row `{}` also moved {}",
                p.label,
                other.key
            );
        }
    }
}

#[test]
fn a_refused_value_marks_its_field_in_the_panel_until_a_good_value_is_set() {
    let mut h = harness();
    h.run();
    open_section(&mut h, "Vehicle");
    scroll_to(&mut h, Role::SpinButton, "tread B");
    // Narrower than the tracks are wide: the model refuses it, the tread row is marked.
    h.get_by_role_and_label(Role::SpinButton, "tread B")
        .set_value_accesskit(0.2);
    h.run();
    let reason = h
        .state()
        .sim
        .refusal("vehicle.tread")
        .expect("the tread is marked refused")
        .to_owned();
    assert!(reason.contains("out of range"), "{reason}");
    assert!(h.state().sim.refusal("vehicle.weight").is_none());
    let mark = tracksteer::app::ui::widgets::refusal_mark(&reason);
    scroll_to(&mut h, Role::SpinButton, "tread B");
    let _ = h.get_by_label(&mark);
    // A good value clears the mark.
    h.get_by_role_and_label(Role::SpinButton, "tread B")
        .set_value_accesskit(2.5);
    h.run();
    assert!(h.state().sim.refusal("vehicle.tread").is_none());
    assert!(h.query_by_label(&mark).is_none());
    common::render(&mut h, "renders");
}

#[test]
fn a_scene_that_does_not_load_marks_the_field_it_names() {
    let text = tracksteer::app::sim::DEFAULT_SCENE
        .replace("weight = \"18000 lbf\"", "weight = \"-18000 lbf\"");
    assert_ne!(
        text,
        tracksteer::app::sim::DEFAULT_SCENE,
        "the scene gives the weight so"
    );
    let path = files::scratch("sandbox", "bad").join("bad.toml");
    std::fs::write(&path, text).expect("writes");
    let mut h = harness();
    h.run();
    let before = h.state().sim.scene_path().to_path_buf();
    h.state_mut().push(Command::LoadScene(path.clone()));
    h.run();
    let sim = &h.state().sim;
    assert_eq!(sim.scene_path(), before, "the sandbox keeps its scene");
    let mark = sim.refusal("vehicle.weight").expect("the weight is marked");
    assert!(mark.starts_with(&format!("{}:", path.display())), "{mark}");
    assert!(mark.contains("out of range"), "{mark}");
    let e = Sim::load(&path).expect_err("does not load");
    assert_eq!(e.field(), Some("vehicle.weight"));
}

#[test]
fn the_view_lists_its_overlays_in_the_legend_and_the_focus_leaves_one() {
    let mut h = harness();
    h.run();
    for entry in [
        "slip velocity: 1.00 m per m/s",
        "shear stress: 0.50 m at",
        "normal stress: 0.30 m high",
        "turn centre, radius R",
        "pivot, offset P",
    ] {
        let _ = h.get_by_label_contains(entry);
    }
    // The labels in the view, in the chosen units.
    let _ = h.get_by_label("CG");
    let p = h
        .state()
        .sim
        .solution()
        .centres
        .expect("turning")
        .pivot_offset;
    let _ = h.get_by_label(&format!("P = {p:.2} m"));
    // Focus on the slip: the other overlays leave the legend.
    h.state_mut().view.show.focus = Some(tracksteer::render::Focus::Slip);
    h.run();
    let _ = h.get_by_label_contains("slip velocity: ");
    assert!(
        h.query_by_label_contains("shear stress: 0.50 m at")
            .is_none()
    );
    assert!(h.query_by_label_contains("pivot, offset P").is_none());
    // US units: the slip scale in feet per ft/s, P in feet.
    h.state_mut().view.show.focus = None;
    h.state_mut().view.units = tracksteer::units::System::Us;
    h.run();
    let _ = h.get_by_label_contains("slip velocity: 1.00 ft per ft/s");
    let _ = h.get_by_label(&format!("P = {:.2} ft", p / 0.3048));
}

/// At 1280 x 720 the 3D view keeps at least 55 % of the window's width, in steady and in
/// transient mode, in SI and US units, and no panel's text runs into the view or off the
/// window (the panels are capped; their longest values wrap).
#[test]
fn the_3d_view_keeps_most_of_the_window() {
    let mut h = harness();
    h.run();
    for (transient, us, profiles) in [
        (false, false, false),
        (false, true, false),
        (false, true, true),
        (true, true, true),
        (true, false, false),
    ] {
        if profiles != h.state().view.options.profiles {
            h.get_by_label("profiles").click();
            h.run();
        }
        if transient && h.state().sim.mode() != Mode::Transient {
            h.state_mut().push(Command::SetMode(Mode::Transient));
            h.run();
        }
        if us != (h.state().view.units == tracksteer::units::System::Us) {
            h.key_press(egui::Key::U);
            h.run();
        }
        let what = format!("transient {transient}, US {us}, profiles {profiles}");
        let rect = h.state().view.pick.view_rect.expect("the view was drawn");
        assert!(
            rect.width() >= 0.55 * 1280.0,
            "{what}: the view is {} of 1280 px wide",
            rect.width()
        );
        // Every labelled widget and text of the panels lies beside the view, inside the
        // window (the view's own toolbar and legend are inside it).
        for node in h.query_all_by_label_contains("") {
            let r = node.rect();
            let label = node.accesskit_node().label();
            if r.width() <= 0.0 || r.min.y > 712.0 || label.as_deref() == Some("Resize panel") {
                continue;
            }
            assert!(
                r.right() <= 1280.5,
                "{what}: {label:?} at {r:?} off the window"
            );
            // Above the view (the top bar), or below it: the strips of time plots and
            // profiles under the view, which must end where the view ends.
            if r.max.y <= rect.min.y + 0.5 {
                continue;
            }
            if r.min.y >= rect.max.y - 0.5 {
                if r.left() >= rect.left() - 0.5 && r.left() < rect.right() {
                    assert!(
                        r.right() <= rect.right() + 0.5,
                        "{what}: {label:?} at {r:?} beyond the strip under the view {rect:?}"
                    );
                }
                continue;
            }
            let beside = r.right() <= rect.left() + 0.5 || r.left() >= rect.right() - 0.5;
            let inside = rect.contains_rect(r);
            assert!(
                beside || inside,
                "{what}: {label:?} at {r:?} across the view {rect:?}"
            );
        }
    }
}

#[test]
fn fit_vehicle_and_fit_turn_frame_what_they_say() {
    use tracksteer::app::pick::project;
    let mut h = harness();
    h.run();
    h.get_by_label("fit turn").click();
    h.run();
    let app = h.state();
    let rect = app.view.pick.view_rect.expect("the view was drawn");
    let size = [rect.width(), rect.height()];
    let look = app.sim.look();
    let v = tracksteer::overlay::VehicleOverlay::new(app.sim.model(), look, app.sim.solution());
    let icr = v.hull_icr.expect("turning");
    let inside = |p: [f64; 3]| {
        project(&app.view.camera, p, size)
            .is_some_and(|[x, y]| (0.0..=size[0]).contains(&x) && (0.0..=size[1]).contains(&y))
    };
    assert!(inside(icr), "fit turn shows the turn centre");
    assert!(inside(v.cg_ground), "and the vehicle");
    assert!(!app.view.follow);
    h.get_by_label("fit vehicle").click();
    h.run();
    let app = h.state();
    assert!(app.view.follow);
    assert!(
        !inside_of(&app.view.camera, icr, size),
        "fit vehicle leaves the 12 m centre out"
    );
    // The vehicle's box spans about half the view.
    let (mut lo, mut hi) = (f32::MAX, f32::MIN);
    for p in tracksteer::render::frame::vehicle_points(&v) {
        let [_, y] = project(
            &app.view.camera,
            [f64::from(p.x), f64::from(p.y), f64::from(p.z)],
            size,
        )
        .expect("visible");
        lo = lo.min(y);
        hi = hi.max(y);
    }
    let share = (hi - lo) / size[1];
    assert!(share > 0.35 && share < 0.9, "{share}");
}

fn inside_of(cam: &tracksteer::render::Camera, p: [f64; 3], size: [f32; 2]) -> bool {
    tracksteer::app::pick::project(cam, p, size)
        .is_some_and(|[x, y]| (0.0..=size[0]).contains(&x) && (0.0..=size[1]).contains(&y))
}

#[test]
fn the_profiles_follow_a_pick() {
    use tracksteer::app::pick::project;
    let mut h = harness();
    h.run();
    // The strip is closed by default (it costs frame time on a software renderer).
    assert!(h.query_by_label("Along the tracks").is_none());
    h.get_by_label("profiles").click();
    h.run();
    let _ = h.get_by_label("Along the tracks");
    let _ = h.get_by_label_contains("hover a belt in the view");
    let app = h.state();
    let rect = app.view.pick.view_rect.expect("the view was drawn");
    let sol = app.sim.solution();
    let left = tracksteer::model::Side::Left;
    let nodes = &sol.tracks[left].nodes;
    let n = nodes[nodes.len() / 3];
    let p = tracksteer::app::pick::track_point(app.sim.model(), sol, left, n.x);
    let p = [p[0], p[1], p[2] + 0.99 * app.sim.look().track_height];
    let s = project(&app.view.camera, p, [rect.width(), rect.height()]).expect("visible");
    let pos = rect.min + egui::vec2(s[0], s[1]);
    h.hover_at(pos);
    h.run();
    let Some(tracksteer::app::pick::Hit::Track(t)) = h.state().view.pick.hover else {
        panic!("no track under the pointer");
    };
    let node = h.state().sim.solution().tracks[left].nodes[t.node];
    let marked = format!(
        "marked: left track at x = {:.2} m (hovered): normal {:.1} kPa",
        node.x,
        node.normal_stress / 1e3
    );
    let _ = h.get_by_label_contains(&marked);
    // Pinned, it stays marked when the pointer leaves the view.
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::default(),
        });
        h.step();
    }
    h.run();
    assert!(h.state().view.pick.pinned.is_some(), "the click pins");
    h.hover_at(egui::pos2(2.0, 2.0));
    h.run();
    let _ = h.get_by_label_contains(&format!(
        "marked: left track at x = {:.2} m (pinned)",
        node.x
    ));
    // And follows the solution: a faster left track changes the stress at that place.
    h.state_mut().push(Command::SetControl(Control::Tracks {
        left: 7.0,
        right: 4.0,
    }));
    h.run();
    let sol = h.state().sim.solution();
    let (_, now) = tracksteer::app::pick::node_near(sol, left, node.x).expect("node");
    let _ = h.get_by_label_contains(&format!(
        "(pinned): normal {:.1} kPa",
        now.normal_stress / 1e3
    ));
    assert!((now.normal_stress - node.normal_stress).abs() > 1.0);
    common::render(&mut h, "the profiles render");
}

/// "export view" writes the view alone at the chosen size into the export folder, and the
/// toolbar says where, with the full path (that the window shows it without waiting for
/// an input, the thread's repaint request, was checked under Xvfb: kittest always has a
/// repaint pending).
#[test]
fn export_view_writes_the_figure_and_says_where() {
    if !common::gpu::available("sandbox::export_view_writes_the_figure_and_says_where") {
        return;
    }
    let dir = files::fresh_dir("export-view");
    let mut h = harness();
    h.state_mut().view.options.export_dir = Some(dir.clone());
    h.state_mut().view.options.export_size = [640, 360];
    h.run();
    h.get_by_label("export view").click();
    h.step();
    let want = dir.join("tracksteer-view-1.png");
    let status = || {
        h.state()
            .view
            .options
            .export_status
            .lock()
            .map(|s| s.clone())
            .unwrap_or_default()
    };
    let mut waited = 0;
    while !status().starts_with("wrote") && waited < 600 {
        std::thread::sleep(std::time::Duration::from_millis(100));
        waited += 1;
    }
    let said = status();
    assert_eq!(said, format!("wrote {} (640x360)", want.display()));
    let img = image_size(&want);
    assert_eq!(img, (640, 360), "{}", want.display());
    h.step();
    let _ = h.get_by_label(&said);
}

/// Width and height of a PNG, from its header.
fn image_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).expect("the PNG");
    assert_eq!(&bytes[1..4], b"PNG");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

/// Issue 25: the first instant of a run from rest is a start-up, and the status line says
/// so instead of calling it a turn; a run from a steady state starts in equilibrium.
#[test]
fn the_start_up_of_a_run_from_rest_is_named_as_such() {
    let mut sim = Sim::load(&scene_path("test140_fourier.toml")).expect("loads");
    assert_eq!(sim.at_given_start().as_deref(), Some("from rest"));
    let text = tracksteer::app::ui::banner_ui::state_text(&sim, tracksteer::units::System::Si)
        .expect("flags at the start");
    assert!(text.starts_with("at the start, from rest"), "{text}");
    sim.apply(Command::Play);
    sim.tick(0.5);
    assert_eq!(sim.at_given_start(), None);
    // The slope traverse starts its run in its steady state: nothing accelerates.
    let mut sim = Sim::load(&scene_path("teach_slope_traverse.toml")).expect("loads");
    sim.apply(Command::SetMode(Mode::Transient));
    assert_eq!(sim.at_given_start(), None);
    let g = sim.solution().lateral_accel_g(9.80665);
    assert!(g.abs() < 1e-6, "{g} g at the start of the run");
}
