//! The model's share of one sandbox frame (BENCHMARKS.md, "Sandbox frame budget"): a steady
//! re-solve after a slider move (continuation from the previous solution), and advancing
//! the kept transient integrator by one frame of simulated time (1/60 s at rate 1, 2/60 s at
//! rate 2) followed by the full solution the view draws, on the default scene and on a
//! transient scene (test 140, Eq. 1 track speeds).

use std::hint::black_box;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use tracksteer::app::sim::transient_options;
use tracksteer::model::drive::{Drive, History};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::transient::Integrator;
use tracksteer::model::{Model, Solution, State, Turn};
use tracksteer::scene::{Compiled, Scene};

const FRAME_S: f64 = 1.0 / 60.0;

fn scene(name: &str) -> Compiled {
    Scene::load(format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR")), &[])
        .and_then(|s| s.compile())
        .expect("shipped scene")
}

fn solve(m: &Model, d: &SteadyDrive, from: Option<&Solution>) -> Solution {
    steady::solve(m, d, from).expect("converges").solution
}

/// An integrator played at 60 frames per second for `warm_s` seconds (its step size is the
/// one the sandbox has at that point).
fn warm(m: &Model, drive: Drive, start: &State, warm_s: f64) -> Integrator<'static> {
    let mut i = Integrator::owned(m.clone(), drive, start, transient_options()).expect("starts");
    while i.time() < warm_s - 1e-9 {
        i.advance_to(i.time() + FRAME_S).expect("runs");
    }
    i
}

fn frame_benches(c: &mut Criterion, name: &str, i: &Integrator<'static>) {
    for rate in [1.0, 2.0] {
        c.bench_function(&format!("frame_transient_{name}_rate{rate}"), |b| {
            b.iter_batched(
                || i.clone(),
                |mut i| {
                    i.advance_to(i.time() + rate * FRAME_S).expect("runs");
                    black_box(i.solution())
                },
                BatchSize::SmallInput,
            );
        });
    }
}

fn benches(c: &mut Criterion) {
    // The default scene (M113 on Redwood 7b, tracks 5 / 4 m/s).
    let d = scene("m113_redwood_7b.toml");
    let m = &d.model;
    let base = solve(
        m,
        &SteadyDrive::Tracks {
            left: 5.0,
            right: 4.0,
        },
        None,
    );
    // A slider drag of a few pixels: 0.05 m/s on the left track.
    let moved = SteadyDrive::Tracks {
        left: 5.05,
        right: 4.0,
    };
    c.bench_function("frame_steady_redwood_tracks_slider", |b| {
        b.iter(|| solve(black_box(m), black_box(&moved), Some(&base)));
    });
    let r20 = SteadyDrive::Radius {
        radius: 20.0,
        speed: 5.0,
        turn: Turn::Right,
    };
    let at20 = solve(m, &r20, None);
    let r21 = SteadyDrive::Radius {
        radius: 20.5,
        speed: 5.0,
        turn: Turn::Right,
    };
    c.bench_function("frame_steady_redwood_radius_slider", |b| {
        b.iter(|| solve(black_box(m), black_box(&r21), Some(&at20)));
    });
    // Transient on the default scene: from its steady turn with the controls just moved
    // (the sandbox's "move a control while it runs"), 1 s in.
    let start = State {
        v_x: base.velocity[0],
        v_y: base.velocity[1],
        r: base.yaw_rate,
        tension: [base.tracks[0].tension, base.tracks[1].tension],
        ..State::default()
    };
    let drive = Drive {
        tracks: [History::Constant(6.0), History::Constant(4.0)],
    };
    frame_benches(c, "redwood", &warm(m, drive, &start, 1.0));
    // Transient scene: test 140 (Eq. 1 track speeds), 10 s into the event.
    let t = scene("test140_fourier.toml");
    let run = t.drive.transient().expect("a transient scene").clone();
    frame_benches(c, "test140", &warm(&t.model, run.drive, &run.initial, 10.0));
}

criterion_group!(frame, benches);
criterion_main!(frame);
