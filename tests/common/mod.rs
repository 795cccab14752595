//! The sandbox under egui_kittest, shared by `tests/sandbox.rs` and `tests/sandbox_io.rs`:
//! a 1280 x 720 harness with the wgpu renderer (lavapipe in CI) whose frame is the app's
//! own `run_logic` then `show`.

use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use tracksteer::app::{App, Sim};
use tracksteer::render::egui_view::ViewResources;

/// The sandbox showing `sim`.
pub fn harness_with(sim: Sim) -> Harness<'static, App> {
    let state = create_render_state(
        default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    ViewResources::install(&state);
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

/// The sandbox on the built-in default scene.
pub fn harness() -> Harness<'static, App> {
    harness_with(Sim::default_scene().expect("the built-in scene loads"))
}
