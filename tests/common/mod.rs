//! The sandbox under `egui_kittest`, shared by `tests/sandbox.rs` and `tests/sandbox_io.rs`:
//! a 1280 x 720 harness whose frame is the app's own `run_logic` then `show`.
//!
//! The wgpu renderer (lavapipe in CI) is created lazily, at the first `render`, snapshot
//! or screenshot, so the widget tests run on a machine without a GPU adapter; [`render`]
//! draws a frame where an adapter exists and says it skipped where none does (see
//! `tests/gpu/mod.rs`).

#![allow(dead_code)] // each test file uses its own part of the harness

#[path = "../gpu/mod.rs"]
pub mod gpu;

use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use egui_kittest::{Harness, LazyRenderer};
use tracksteer::app::{App, Sim};
use tracksteer::render::egui_view::ViewResources;

/// The sandbox showing `sim`, frames 0.25 s apart (kittest's default).
pub fn harness_with(sim: Sim) -> Harness<'static, App> {
    harness_with_step(sim, 0.25)
}

/// The sandbox showing `sim`, frames `step_dt` seconds apart.
pub fn harness_with_step(sim: Sim, step_dt: f32) -> Harness<'static, App> {
    let renderer = LazyRenderer::new(|| {
        let state = create_render_state(
            default_wgpu_setup(),
            egui_wgpu::RendererOptions::PREDICTABLE,
        );
        ViewResources::install(&state);
        WgpuTestRenderer::from_render_state(state)
    });
    let app = App::new(sim, Vec::new(), true);
    Harness::builder()
        .with_size([1280.0, 720.0])
        .with_step_dt(step_dt)
        .renderer(renderer)
        .build_ui_state(
            |ui, app: &mut App| {
                app.run_logic(ui.ctx());
                app.show(ui);
            },
            app,
        )
}

/// The sandbox on the built-in default scene.
pub fn harness() -> Harness<'static, App> {
    harness_with(Sim::default_scene().expect("the built-in scene loads"))
}

/// Renders the current frame (the whole window with the 3D view) where a GPU adapter
/// exists (true); `what` names the frame in the failure. Without an adapter it says so and
/// returns false (or panics under `TRACKSTEER_REQUIRE_GPU=1`).
pub fn render(h: &mut Harness<'static, App>, what: &str) -> bool {
    // libtest names each test's thread after the test.
    let test = std::thread::current()
        .name()
        .unwrap_or("a sandbox test")
        .to_owned();
    if !gpu::available(&format!("{test}: drawing the window ({what})")) {
        return false;
    }
    if let Err(e) = h.render() {
        panic!("{what}: {e}");
    }
    true
}
