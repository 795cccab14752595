//! The sandbox driven through egui_kittest with the wgpu renderer (lavapipe in CI): widgets
//! and the command queue change the simulation only in `App::run_logic`.
//!
//! `the_default_layout_matches_its_snapshot` compares the window with
//! `tests/snapshots/default_layout.png`. After a deliberate change of the layout, update the
//! image with `UPDATE_SNAPSHOTS=1 cargo test --test sandbox the_default_layout`, look at it,
//! and commit it (`*.new.png`, `*.diff.png` and `*.old.png` beside it are ignored by git).
#![cfg(feature = "gui")]

use std::path::PathBuf;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use tracksteer::app::{App, Command, Control, Convergence, Mode, Sim, find_scenes};
use tracksteer::model::Turn;
use tracksteer::render::egui_view::ViewResources;

fn harness() -> Harness<'static, App> {
    let state = create_render_state(
        default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    ViewResources::install(&state);
    let sim = Sim::default_scene().expect("the built-in scene loads");
    let app = App::new(sim, Vec::new(), true);
    Harness::builder()
        .with_size([1280.0, 720.0])
        .renderer(WgpuTestRenderer::from_render_state(state))
        .build_ui_state(
            |ui, app: &mut App| {
                app.run_logic(ui.ctx());
                app.show(ui);
            },
            app,
        )
}

fn finite(app: &App) -> bool {
    let s = &app.sim.solution;
    s.yaw_rate.is_finite()
        && s.velocity.iter().all(|v| v.is_finite())
        && s.tracks.iter().all(|t| t.power.is_finite())
}

#[test]
fn moving_the_left_track_slider_changes_the_solved_yaw_rate() {
    let mut h = harness();
    h.run();
    let r0 = h.state().sim.solution.yaw_rate;
    assert!(r0 < 0.0, "5 / 4 m/s turns right: {r0}");
    h.get_by_role_and_label(Role::Slider, "left track")
        .set_value_accesskit(7.0);
    h.run();
    let app = h.state();
    assert_eq!(
        app.sim.control,
        Control::Tracks {
            left: 7.0,
            right: 4.0
        }
    );
    let r1 = app.sim.solution.yaw_rate;
    // A faster outer track turns the vehicle harder to the right.
    assert!(r1 < r0 - 0.05, "{r0} -> {r1}");
    assert!(matches!(app.sim.convergence, Convergence::Steady { .. }));
    // The same through the queue, and back.
    h.state_mut().push(Command::SetControl(Control::Tracks {
        left: 5.0,
        right: 4.0,
    }));
    h.run();
    assert!((h.state().sim.solution.yaw_rate - r0).abs() < 1e-9);
    h.render().expect("the layout renders");
}

#[test]
fn transient_mode_steps_and_plays_forward_in_time() {
    let mut h = harness();
    h.state_mut().push(Command::SetMode(Mode::Transient));
    h.run();
    assert_eq!(h.state().sim.mode, Mode::Transient);
    assert_eq!(h.state().sim.time(), 0.0);
    h.get_by_label("step").click();
    h.run();
    let t1 = h.state().sim.time();
    assert!((t1 - 0.05).abs() < 1e-12, "{t1}");
    assert!(!h.state().sim.transient.playing);
    // The run starts in the steady turn: one step later it is still turning right.
    assert!(h.state().sim.solution.yaw_rate < -0.1);
    h.state_mut().push(Command::Play);
    h.run_steps(10);
    let t2 = h.state().sim.time();
    assert!(t2 > t1 + 0.05, "{t1} -> {t2}");
    assert!(h.state().sim.history.len() >= 10);
    h.state_mut().push(Command::Reset);
    h.run();
    assert_eq!(h.state().sim.time(), 0.0);
    assert!(finite(h.state()));
    h.render().expect("the layout with plots renders");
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
        assert_eq!(app.sim.scene_path, p, "{:?}", app.sim.warnings);
        assert!(app.sim.warnings.is_empty(), "{p:?}: {:?}", app.sim.warnings);
        assert!(finite(app), "{p:?}");
        let transient = std::fs::read_to_string(&p)
            .expect("readable")
            .contains("mode = \"fourier\"");
        assert_eq!(app.sim.mode == Mode::Transient, transient, "{p:?}");
    }
    h.state_mut().push(Command::LoadDefaultScene);
    h.run();
    assert_eq!(
        h.state().sim.control,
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
    let before = h.state().sim.solution.clone();
    h.get_by_role_and_label(Role::Slider, "left track")
        .set_value_accesskit(500.0);
    h.run();
    assert!(
        h.state()
            .sim
            .warnings
            .iter()
            .any(|w| w.contains("left track speed")),
        "{:?}",
        h.state().sim.warnings
    );
    assert_eq!(h.state().sim.solution, before);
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
        h.state().sim.warnings.len(),
        5,
        "{:?}",
        h.state().sim.warnings
    );
    assert_eq!(h.state().sim.solution, before);
    h.get_by_label("dismiss").click();
    h.run();
    assert!(h.state().sim.warnings.is_empty());
    h.render().expect("renders");
}

#[test]
fn a_steady_state_that_does_not_converge_shows_a_banner_and_the_best_state() {
    let mut h = harness();
    // `tracksteer steady --ratio 3 --speed 15 --turn right` exits 3 (spin-out).
    h.state_mut().push(Command::SetControl(Control::Ratio {
        ratio: 3.0,
        speed: 15.0,
        turn: Turn::Right,
    }));
    h.run();
    let app = h.state();
    assert!(
        matches!(app.sim.convergence, Convergence::NotConverged { .. }),
        "{:?}",
        app.sim.convergence
    );
    assert!(finite(app));
    let _ = h.get_by_label_contains("NOT converged: scaled residual");
    h.render().expect("renders");
}

// The reference is of the default build: without the recorder the file row reads
// differently.
#[cfg(feature = "record")]
#[test]
fn the_default_layout_matches_its_snapshot() {
    // The built-in scene in steady mode at 1280 x 720: no time, rate or frame-time text is
    // on screen (those appear in transient mode only). The tolerance admits the small
    // rasterisation differences between software and hardware renderers (anti-aliased
    // edges of the 3D view), not a moved panel or a changed number.
    let mut h = harness();
    h.run();
    let options = egui_kittest::SnapshotOptions::new()
        .threshold(1.0)
        .max_failed_pixels(1500);
    if let Err(e) = h.try_snapshot_options("default_layout", &options) {
        panic!("{e}");
    }
}
