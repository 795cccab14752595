//! Benchmarks of the three product requirements (BENCHMARKS.md): one steady solve, one
//! speed-limit sweep on one radius, and a 60 s transient driven by test 140's Eq. 1 data.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tracksteer::model::drive::{Drive, FourierSeries, History};
use tracksteer::model::limits::{self, LimitOptions};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::model::{Ground, Model, Options, State, Turn};
use tracksteer::presets;
use tracksteer::units::FT;

fn model() -> Model {
    Model::new(
        presets::m113(),
        presets::soil_139_144(),
        Ground::default(),
        Options::default(),
    )
    .expect("valid")
}

/// Test 140's recommended Eq. 1 coefficients (ft/s, ft); outer is the left track (a right
/// turn), `T_t` = 60 s (the estimate in shared/data/tests.toml).
fn test140() -> Drive {
    let text = include_str!("../scenes/fourier/test140.csv");
    let mut cols: [Vec<f64>; 4] = Default::default();
    for line in text.lines().skip(1) {
        let f: Vec<f64> = line
            .split(',')
            .skip(1)
            .take(4)
            .filter_map(|x| x.parse().ok())
            .collect();
        if f.len() == 4 {
            for k in 0..4 {
                cols[k].push(f[k]);
            }
        }
    }
    let outer = FourierSeries::from_table(&cols[0], &cols[1], FT, 60.0).expect("table");
    let inner = FourierSeries::from_table(&cols[2], &cols[3], FT, 60.0).expect("table");
    Drive {
        tracks: [History::Fourier(outer), History::Fourier(inner)],
    }
}

fn benches(c: &mut Criterion) {
    let m = model();
    let drive = SteadyDrive::Tracks {
        left: 6.0,
        right: 4.0,
    };
    c.bench_function("steady_solve_tracks_6_4", |b| {
        b.iter(|| steady::solve(black_box(&m), black_box(&drive), None).expect("converges"));
    });
    // The sandbox's case: a slider moved a little, solve continues from the last state.
    let near = steady::solve(
        &m,
        &SteadyDrive::Tracks {
            left: 6.0,
            right: 4.05,
        },
        None,
    )
    .expect("converges")
    .solution;
    c.bench_function("steady_solve_tracks_6_4_continued", |b| {
        b.iter(|| steady::solve(black_box(&m), black_box(&drive), Some(&near)).expect("converges"));
    });
    let opts = LimitOptions::default();
    c.bench_function("speed_limit_sweep_64ft", |b| {
        b.iter(|| {
            limits::speed_limit(black_box(&m), 64.0 * FT, Turn::Right, &opts).expect("limit")
        });
    });
    let d = test140();
    let v0 = d.speeds(0.0);
    let initial = State::straight(0.5 * (v0[0] + v0[1]));
    let mut g = c.benchmark_group("transient");
    g.sample_size(10);
    g.bench_function("transient_60s_test140", |b| {
        b.iter(|| {
            transient::simulate(
                black_box(&m),
                &d,
                &initial,
                60.0,
                0.1,
                &TransientOptions::default(),
            )
            .expect("runs")
        });
    });
    g.finish();
}

criterion_group!(model_benches, benches);
criterion_main!(model_benches);
