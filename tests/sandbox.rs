//! The sandbox driven through egui_kittest with the wgpu renderer (lavapipe in CI): widgets
//! and the command queue change the simulation only in `App::run_logic`.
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
        let start = sim.transient.start;
        let drive = sim.drive();
        sim.apply(Command::Play);
        let mut played = Vec::new();
        for _ in 0..frames {
            sim.tick(frame);
            played.push(sim.solution.clone());
        }
        assert!(sim.warnings.is_empty(), "{name}: {:?}", sim.warnings);
        #[allow(clippy::cast_precision_loss)]
        let duration = frames as f64 * frame;
        let run = simulate(
            &sim.model,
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
        let Convergence::Transient { steps, rejected } = sim.convergence else {
            panic!("{:?}", sim.convergence);
        };
        assert_eq!((steps, rejected), (run.steps, run.rejected), "{name}");
    }
}

#[test]
fn step_and_reset_work_with_the_kept_integrator() {
    let mut sim = Sim::load(&scene_path("test140_fourier.toml")).expect("loads");
    assert_eq!(sim.mode, Mode::Transient);
    sim.apply(Command::Play);
    let mut first = Vec::new();
    for _ in 0..20 {
        sim.tick(1.0 / 30.0);
        first.push(sim.transient.state);
    }
    sim.apply(Command::Step);
    assert!(!sim.transient.playing);
    let t = sim.time();
    assert!((t - (20.0 / 30.0 + 0.05)).abs() < 1e-9, "{t}");
    sim.apply(Command::Reset);
    assert_eq!(sim.time(), 0.0);
    sim.apply(Command::Play);
    let mut again = Vec::new();
    for _ in 0..20 {
        sim.tick(1.0 / 30.0);
        again.push(sim.transient.state);
    }
    // Reset rebuilds the integrator: the replay is the same run, bit for bit.
    assert_eq!(first, again);
    // A new control mid-run drives from the current state on.
    let t0 = sim.time();
    sim.apply(Command::SetControl(Control::Tracks {
        left: 3.0,
        right: 3.0,
    }));
    assert!(!sim.transient.scene_drive);
    sim.tick(0.1);
    assert!((sim.time() - t0 - 0.1).abs() < 1e-9);
    assert_eq!(sim.drive().speeds(sim.time()), [3.0, 3.0]);
    assert!(sim.warnings.is_empty(), "{:?}", sim.warnings);
}

#[test]
fn the_radius_control_solves_the_turn_and_drives_the_run() {
    let mut h = harness();
    h.run();
    h.get_by_role_and_label(Role::RadioButton, "radius").click();
    h.run();
    assert!(
        matches!(h.state().sim.control, Control::Radius { .. }),
        "{:?}",
        h.state().sim.control
    );
    h.get_by_role_and_label(Role::Slider, "radius")
        .set_value_accesskit(25.0);
    h.run();
    let app = h.state();
    let Control::Radius {
        radius,
        speed,
        turn,
    } = app.sim.control
    else {
        panic!("{:?}", app.sim.control);
    };
    assert!((radius - 25.0).abs() < 1e-9, "{radius}");
    assert_eq!(turn, Turn::Right, "the 5 / 4 m/s turn is to the right");
    assert!(matches!(app.sim.convergence, Convergence::Steady { .. }));
    let r = app.sim.solution.radius().expect("turning");
    assert!((r - 25.0).abs() < 1e-3 * 25.0, "{r}");
    assert!((app.sim.solution.speed() - speed).abs() < 1e-6 * speed);
    // In the report's units the slider is in feet.
    h.state_mut().view.units = tracksteer::units::System::Us;
    h.run();
    h.get_by_role_and_label(Role::Slider, "radius")
        .set_value_accesskit(100.0);
    h.run();
    let Control::Radius { radius, .. } = h.state().sim.control else {
        panic!();
    };
    assert!((radius - 30.48).abs() < 1e-9, "{radius}");
    // A radius <= 0 is refused with the reason; the last state stays.
    let before = h.state().sim.solution.clone();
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
        app.sim.warnings.iter().any(|w| w.contains("radius = 0")),
        "{:?}",
        app.sim.warnings
    );
    assert!(app.sim.warnings.iter().any(|w| w.contains("radius = -3")));
    assert_eq!(app.sim.solution, before);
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
    assert!(app.sim.warnings.is_empty(), "{:?}", app.sim.warnings);
    let r = app.sim.solution.radius().expect("turning");
    assert!((r - 30.48).abs() < 0.01 * 30.48, "{r}");
    h.render().expect("renders");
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
    let sol = &app.sim.solution;
    let m = &app.sim.model;
    let right = 1;
    let nodes = &sol.tracks[right].nodes;
    let i = nodes.len() / 2;
    let x = nodes[i].x;
    let p = tracksteer::app::pick::track_point(m, sol, right, x);
    let p = [p[0], p[1], p[2] + 0.99 * app.sim.look.track_height];
    let s = project(&app.view.camera, p, [rect.width(), rect.height()]).expect("visible");
    let pos = rect.min + egui::vec2(s[0], s[1]);
    // The mean node spacing (the nodes are graded, densest about the centre of rotation;
    // the pointer's position is rounded to the screen's pixels).
    #[allow(clippy::cast_precision_loss)]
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
    h.render().expect("renders");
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
