//! Image tests of the 3D view through the offscreen path (on Mesa's software Vulkan in CI).
//!
//! Golden images: `tests/golden/*.png`. After a deliberate change to the drawing, look at
//! the new images, then update them with
//! `TRACKSTEER_UPDATE_GOLDEN=1 cargo test --test render golden`.
#![cfg(feature = "gui")]

mod gpu;

use glam::Vec3;
use std::path::PathBuf;
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::{Ground, Model, Options, Solution};
use tracksteer::overlay::trail;
use tracksteer::overlay::{Look, VehicleOverlay};
use tracksteer::render::{self, Camera, Image, Offscreen, RenderError, Show};

fn model(ground: Ground) -> Model {
    Model::new(
        tracksteer::presets::m113(),
        tracksteer::presets::soil_139_144(),
        ground,
        Options::default(),
    )
    .expect("valid")
}

fn solve(m: &Model, left: f64, right: f64) -> Solution {
    steady::solve(m, &SteadyDrive::Tracks { left, right }, None)
        .expect("converges")
        .solution
}

fn draw(m: &Model, sol: &Solution, show: &Show, top: bool, w: u32, h: u32) -> (Image, Camera) {
    let look = Look::for_model(m);
    let path = trail::steady_trail(m, sol, 6.0, 80);
    let list = render::frame(m, &look, sol, &path, show);
    let cam = render::default_camera(m, &look, sol, top);
    let mut gpu = Offscreen::new().expect("a GPU adapter (checked by gpu::available)");
    (gpu.render(&list, &cam, w, h).expect("renders"), cam)
}

fn dist(a: [u8; 4], b: [u8; 4]) -> i32 {
    (0..3)
        .map(|i| (i32::from(a[i]) - i32::from(b[i])).abs())
        .sum()
}

fn bare() -> Show {
    Show {
        slip: false,
        shear: false,
        normal_stress: false,
        centres: false,
        trail: false,
        ..Show::default()
    }
}

#[test]
fn frame_is_not_blank() {
    if !gpu::available("render::frame_is_not_blank") {
        return;
    }
    let m = model(Ground::default());
    let (img, _) = draw(&m, &solve(&m, 5.0, 4.0), &Show::default(), false, 320, 200);
    let mut counts = std::collections::HashMap::new();
    for p in img.rgba.chunks(4) {
        *counts.entry([p[0], p[1], p[2]]).or_insert(0usize) += 1;
    }
    let n = (img.width * img.height) as usize;
    let top = counts.values().copied().max().unwrap_or(0);
    assert!(top < n * 9 / 10, "one colour covers {top} of {n} pixels");
    assert!(counts.len() > 200, "only {} colours", counts.len());
}

#[test]
fn vehicle_is_where_the_camera_says() {
    if !gpu::available("render::vehicle_is_where_the_camera_says") {
        return;
    }
    let m = model(Ground::default());
    let sol = solve(&m, 5.0, 4.0);
    let look = Look::for_model(&m);
    let v = VehicleOverlay::new(&m, &look, &sol);
    let f = |p: [f64; 3]| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
    for top_view in [false, true] {
        let (img, cam) = draw(&m, &sol, &bare(), top_view, 480, 320);
        let at = |p: [f64; 3]| {
            let [x, y] = cam.project(f(p), img.width, img.height).expect("in view");
            img.pixel(x.round() as u32, y.round() as u32)
        };
        // Bare ground, 6.5 m to the right of the vehicle (between the 1 m grid lines).
        let ground = at(v.world_from_body.apply([0.5, -6.5, 0.0]));
        // The top of each (opaque, mid-grey) track belt: lighter than the dark ground.
        let brightness = |p: [u8; 4]| -> i32 { p[..3].iter().map(|&c| i32::from(c)).sum() };
        for t in &v.tracks {
            let b = t.belt.expect("belt");
            let p = at([b.center[0], b.center[1], b.center[2] + b.half_size[2]]);
            assert!(
                brightness(p) > brightness(ground) + 45,
                "track top {p:?} is not lighter than the ground {ground:?} (top view {top_view})"
            );
            assert!(
                dist(p, ground) > 45,
                "track top {p:?} looks like the ground {ground:?}"
            );
        }
        // The (translucent, olive) hull top, a little behind its centre (the glacis slopes
        // down at the front): greener than the ground and distinct from it.
        let h = v.hull;
        let p = at([h.center[0] - 0.4, h.center[1], h.center[2] + h.half_size[2]]);
        assert!(
            dist(p, ground) > 25,
            "hull top {p:?} looks like the ground {ground:?} (top view {top_view})"
        );
        assert!(
            i32::from(p[1]) - i32::from(p[0]) > i32::from(ground[1]) - i32::from(ground[0]),
            "hull top {p:?} is not greener than the ground {ground:?}"
        );
    }
}

#[test]
fn arrows_and_bars_follow_the_slip() {
    if !gpu::available("render::arrows_and_bars_follow_the_slip") {
        return;
    }
    let m = model(Ground::default());
    let sharp = solve(&m, 6.0, 4.0);
    let gentle = solve(&m, 5.0, 4.8);
    let (a, _) = draw(&m, &sharp, &Show::default(), true, 400, 400);
    let (b, _) = draw(&m, &gentle, &Show::default(), true, 400, 400);
    let (none, _) = draw(
        &m,
        &sharp,
        &Show {
            slip: false,
            shear: false,
            normal_stress: false,
            centres: false,
            ..Show::default()
        },
        true,
        400,
        400,
    );
    let differing = |x: &Image, y: &Image| {
        (0..x.rgba.len() / 4)
            .filter(|&i| {
                let p = |im: &Image| [im.rgba[4 * i], im.rgba[4 * i + 1], im.rgba[4 * i + 2], 255];
                dist(p(x), p(y)) > 40
            })
            .count()
    };
    let overlays = differing(&a, &none);
    let by_slip = differing(&a, &b);
    assert!(overlays > 2000, "the overlays cover only {overlays} pixels");
    assert!(
        by_slip > 500,
        "a different slip changes only {by_slip} pixels"
    );
}

fn golden(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name)
}

#[test]
fn golden_images() {
    if !gpu::available("render::golden_images") {
        return;
    }
    let m = model(Ground::default());
    let sol = solve(&m, 5.0, 4.0);
    for (top, name) in [(false, "default_orbit.png"), (true, "default_top.png")] {
        let (img, _) = draw(&m, &sol, &Show::default(), top, 480, 270);
        let path = golden(name);
        if std::env::var_os("TRACKSTEER_UPDATE_GOLDEN").is_some() {
            img.write_png(&path).expect("write golden");
            continue;
        }
        let want = Image::read_png(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (see the top of tests/render.rs)", path.display()));
        assert_eq!((want.width, want.height), (img.width, img.height));
        let n = (img.width * img.height) as usize;
        let mut total = 0u64;
        let mut big = 0usize;
        for i in 0..n {
            let d = (0..3)
                .map(|k| {
                    (i32::from(img.rgba[4 * i + k]) - i32::from(want.rgba[4 * i + k]))
                        .unsigned_abs()
                })
                .max()
                .unwrap_or(0);
            total += u64::from(d);
            if d > 48 {
                big += 1;
            }
        }
        let mean = total as f64 / n as f64;
        if mean > 2.0 || big > n / 50 {
            let out = std::env::temp_dir().join(format!("tracksteer-{name}"));
            let _ = img.write_png(&out);
            panic!(
                "{name}: mean difference {mean:.2}/255, {big} pixels off by > 48; new image at {}",
                out.display()
            );
        }
    }
}

#[test]
fn no_adapter_is_a_clear_error() {
    match Offscreen::with_backends(wgpu::Backends::empty()) {
        Err(RenderError::NoAdapter(_)) => {}
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("an adapter with no backends?"),
    }
    let msg = Offscreen::with_backends(wgpu::Backends::empty())
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        msg.contains("record"),
        "the error names the alternative: {msg}"
    );
}

#[test]
fn slope_tilts_the_ground() {
    if !gpu::available("render::slope_tilts_the_ground") {
        return;
    }
    let level = model(Ground::default());
    let slope = model(Ground {
        slope: 15f64.to_radians(),
        aspect: 90f64.to_radians(),
    });
    let (a, _) = draw(
        &level,
        &solve(&level, 5.0, 5.0),
        &Show::default(),
        false,
        320,
        200,
    );
    let (b, _) = draw(
        &slope,
        &solve(&slope, 5.0, 5.0),
        &Show::default(),
        false,
        320,
        200,
    );
    let differing = (0..a.rgba.len() / 4)
        .filter(|&i| (0..3).any(|k| a.rgba[4 * i + k].abs_diff(b.rgba[4 * i + k]) > 30))
        .count();
    assert!(
        differing > 3000,
        "a 15 deg slope changes only {differing} pixels"
    );
}
