//! Rendering one 1280x720 frame offscreen (on whatever adapter wgpu finds: Mesa's
//! software Vulkan, lavapipe, on the CI machine), default scene, orbit camera, everything
//! drawn, including the read-back to memory.

use criterion::{Criterion, criterion_group, criterion_main};
use tracksteer::overlay::Look;
use tracksteer::overlay::trail;
use tracksteer::render::{self, Offscreen, Show};

fn benches(c: &mut Criterion) {
    let (m, sol) = tracksteer::presets::default_turn();
    let look = Look::for_model(&m);
    let path = trail::steady_trail(&m, &sol, 6.0, 80);
    let cam = render::default_camera(&m, &look, &sol, false);
    let mut gpu = Offscreen::new().expect("a GPU adapter");
    eprintln!("adapter: {}", gpu.gpu.describe());
    let mut g = c.benchmark_group("render");
    g.sample_size(20);
    g.bench_function("frame_build_draw_list", |b| {
        b.iter(|| render::frame(&m, &look, &sol, &path, &Show::default()));
    });
    let list = render::frame(&m, &look, &sol, &path, &Show::default());
    g.bench_function("frame_1280x720_offscreen", |b| {
        b.iter(|| gpu.render(&list, &cam, 1280, 720).expect("renders"));
    });
    g.finish();
}

criterion_group!(render_benches, benches);
criterion_main!(render_benches);
