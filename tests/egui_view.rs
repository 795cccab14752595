//! The 3D view inside egui (egui-wgpu paint callback, offscreen target composited in
//! egui's pass) shows the same image as the offscreen path.
#![cfg(feature = "gui")]

mod gpu;

use std::sync::{Arc, Mutex};

use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::overlay::Look;
use tracksteer::overlay::trail;
use tracksteer::render::egui_view::{ViewCallback, ViewResources};
use tracksteer::render::{self, Offscreen, Show};

#[test]
fn the_view_inside_egui_matches_the_offscreen_image() {
    if !gpu::available("egui_view::the_view_inside_egui_matches_the_offscreen_image") {
        return;
    }
    let m = tracksteer::presets::m113_on_139_144();
    let sol = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 5.0,
            right: 4.0,
        },
        None,
    )
    .expect("converges")
    .solution;
    let look = Look::for_model(&m);
    let path = trail::steady_trail(&m, &sol, 6.0, 80);
    let draw = Arc::new(render::frame(&m, &look, &sol, &path, &Show::default()));
    let camera = render::default_camera(&m, &look, &sol, false);

    let state = create_render_state(
        default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    ViewResources::install(&state);
    let shown = Arc::new(Mutex::new(None));
    let (d, s) = (draw.clone(), shown.clone());
    let mut harness = Harness::builder()
        .with_size([400.0, 300.0])
        .renderer(WgpuTestRenderer::from_render_state(state))
        .build_ui(move |ui| {
            let rect = ui.max_rect().shrink(10.0);
            ViewCallback::show(ui, rect, d.clone(), camera);
            if let Ok(mut g) = s.lock() {
                *g = Some(rect);
            }
        });
    harness.run();
    let img = harness.render().expect("egui renders");
    let rect = shown.lock().expect("lock").expect("the view was shown");
    let (x0, y0, w, h) = (
        rect.min.x as u32,
        rect.min.y as u32,
        rect.width() as u32,
        rect.height() as u32,
    );
    let offscreen = Offscreen::new()
        .expect("adapter")
        .render(&draw, &camera, w, h)
        .expect("renders");
    let mut total = 0u64;
    for y in 0..h {
        for x in 0..w {
            let a = img.get_pixel(x0 + x, y0 + y).0;
            let b = offscreen.pixel(x, y);
            total += (0..3).map(|k| u64::from(a[k].abs_diff(b[k]))).sum::<u64>();
        }
    }
    let mean = total as f64 / f64::from(3 * w * h);
    assert!(
        mean < 3.0,
        "egui view and offscreen image differ by {mean:.2}/255 on average"
    );
    // And the view is not just sky: the ground and vehicle are there.
    let centre = img.get_pixel(x0 + w / 2, y0 + h / 2).0;
    let sky = [158u8, 192, 226];
    assert!(
        (0..3)
            .map(|k| i32::from(centre[k].abs_diff(sky[k])))
            .sum::<i32>()
            > 40,
        "{centre:?}"
    );
}
