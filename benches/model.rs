//! Benchmarks of the product requirements (BENCHMARKS.md): one steady solve (from scratch
//! and continued), speed-limit sweeps on one radius (64 ft, and 83 ft where the search meets
//! spin-out), and a 60 s transient driven by test 140's Eq. 1 data.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tracksteer::model::limits::{self, LimitOptions};
use tracksteer::model::steady::{self, SteadyDrive};
use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::model::{Model, Turn};
use tracksteer::units::FT;

fn model() -> Model {
    tracksteer::presets::m113_on_139_144()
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
    // A split soil (issue 30): the left track on a soil of half the strength; the same
    // drive, solved as given (no mirror).
    let soft = tracksteer::model::Soil {
        a: 0.5 * m.soil.a,
        m: 0.5 * m.soil.m,
        c_d: 0.5 * m.soil.c_d,
        ..m.soil.clone()
    };
    let split = m
        .clone()
        .with_track_soils(Some([soft.clone(), m.soil.clone()]))
        .expect("valid");
    c.bench_function("steady_solve_tracks_6_4_split_soil", |b| {
        b.iter(|| steady::solve(black_box(&split), black_box(&drive), None).expect("converges"));
    });
    // The split's weaker soil under both tracks: Newton's work follows the soils (7
    // iterations for the split, 5 on the stronger soil alone, 11 on the weaker).
    let weak = m.clone().with_soil(soft).expect("valid");
    c.bench_function("steady_solve_tracks_6_4_weak_soil", |b| {
        b.iter(|| steady::solve(black_box(&weak), black_box(&drive), None).expect("converges"));
    });
    // One soil of the split's mean strength (0.75) under both tracks: as many iterations
    // as the split (7), the uniform problem as hard as the split one.
    let mean = m
        .clone()
        .with_soil(tracksteer::model::Soil {
            a: 0.75 * m.soil.a,
            m: 0.75 * m.soil.m,
            c_d: 0.75 * m.soil.c_d,
            ..m.soil.clone()
        })
        .expect("valid");
    c.bench_function("steady_solve_tracks_6_4_mean_soil", |b| {
        b.iter(|| steady::solve(black_box(&mean), black_box(&drive), None).expect("converges"));
    });
    let opts = LimitOptions::default();
    c.bench_function("speed_limit_sweep_64ft", |b| {
        b.iter(|| {
            limits::speed_limit(black_box(&m), 64.0 * FT, Turn::Right, &opts).expect("limit")
        });
    });
    // Issue 16: the search that meets spin-out (the branch folds just above the power
    // limit) at 83 ft, 145 kW (the vehicle's sprocket power).
    c.bench_function("speed_limit_sweep_83ft_145kw", |b| {
        b.iter(|| {
            limits::speed_limit(black_box(&m), 83.0 * FT, Turn::Right, &opts).expect("limit")
        });
    });
    // Test 140 as shipped: Eq. 1 with the recommended reading, T_t = 60 s, from the scene's
    // initial state.
    let scene = tracksteer::scene::Scene::load(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/test140_fourier.toml"),
        &[],
    )
    .and_then(|s| s.compile())
    .expect("test 140 scene");
    let run = scene.drive.transient().expect("a transient scene").clone();
    let (tm, d, initial) = (scene.model, run.drive, run.initial);
    let mut g = c.benchmark_group("transient");
    g.sample_size(10);
    g.bench_function("transient_60s_test140", |b| {
        b.iter(|| {
            transient::simulate(
                black_box(&tm),
                &d,
                &initial,
                60.0,
                0.1,
                &TransientOptions::default(),
            )
            .expect("runs")
        });
    });
    terrain_benches(&mut g);
    g.finish();
}

/// Issue 30: 30 s over the shipped hill heightfield with two soil patches across the path
/// (a plane fitted per stage, soils looked up per node), against the same drive on the
/// plain level plane.
fn terrain_benches(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    use tracksteer::model::terrain::{Patch, Shape};
    let hill = tracksteer::scene::Scene::load(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/hill_drive.toml"),
        &[],
    )
    .and_then(|s| s.compile())
    .expect("hill scene");
    let hd = hill.drive.transient().expect("a transient scene").clone();
    let mut terrain = hill.model.terrain.as_deref().expect("a terrain").clone();
    let soft = tracksteer::model::Soil {
        a: 0.6 * hill.model.soil.a,
        m: 0.6 * hill.model.soil.m,
        ..hill.model.soil.clone()
    };
    terrain.soils.push(tracksteer::model::terrain::NamedSoil {
        name: "soft".into(),
        soil: soft,
    });
    terrain.patches = vec![
        Patch {
            shape: Shape::Rect([20.0, -20.0, 45.0, 30.0]),
            soil: 0,
            blend: 1.0,
        },
        Patch {
            shape: Shape::Circle([80.0, 20.0, 10.0]),
            soil: 0,
            blend: 0.0,
        },
    ];
    let on_hill = hill
        .model
        .clone()
        .with_terrain(Some(std::sync::Arc::new(terrain)))
        .expect("valid");
    let plain = hill.model.clone().with_terrain(None).expect("valid");
    let steady_drive = [
        ("transient_30s_hill_patches", &on_hill),
        ("transient_30s_hill", &hill.model),
        ("transient_30s_plain", &plain),
    ];
    // The same grounds under test 140's measured track speeds (Eq. 1) and its soil: on the
    // plain plane the hill scene's drive settles into a steady turn, where each stage's
    // Newton starts at its answer, so its ratio above measures the hill's unsteadiness as
    // much as the terrain's cost; under a drive that never settles both runs work at every
    // step. The path (x -14..35 m, y -62..0 m) crosses the hill's ridge, a 1 m-blended
    // rectangle and a sharp-edged circle of the weaker soil.
    let t140 = tracksteer::scene::Scene::load(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/test140_fourier.toml"),
        &[],
    )
    .and_then(|s| s.compile())
    .expect("test 140 scene");
    let fourier = t140.drive.transient().expect("a transient scene").clone();
    let mut ground = hill.model.terrain.as_deref().expect("a terrain").clone();
    ground.soils.push(tracksteer::model::terrain::NamedSoil {
        name: "soft".into(),
        soil: tracksteer::model::Soil {
            a: 0.6 * t140.model.soil.a,
            m: 0.6 * t140.model.soil.m,
            ..t140.model.soil.clone()
        },
    });
    let bare = ground.clone();
    ground.patches = vec![
        Patch {
            shape: Shape::Rect([10.0, -15.0, 25.0, 5.0]),
            soil: 0,
            blend: 1.0,
        },
        Patch {
            shape: Shape::Circle([34.0, -36.0, 6.0]),
            soil: 0,
            blend: 0.0,
        },
    ];
    let on = |t: tracksteer::model::terrain::Terrain| {
        t140.model
            .clone()
            .with_terrain(Some(std::sync::Arc::new(t)))
            .expect("valid")
    };
    let (t_patches, t_hill) = (on(ground), on(bare));
    let varying = [
        ("transient_30s_test140_hill_patches", &t_patches),
        ("transient_30s_test140_hill", &t_hill),
        ("transient_30s_test140_plain", &t140.model),
    ];
    for (drive, runs) in [(&hd.drive, steady_drive), (&fourier.drive, varying)] {
        for (name, m) in runs {
            let start = transient::steady_start(m, drive, 0.0).expect("a start");
            g.bench_function(name, |b| {
                b.iter(|| {
                    transient::simulate(
                        black_box(m),
                        drive,
                        &start,
                        30.0,
                        0.1,
                        &TransientOptions::default(),
                    )
                    .expect("runs")
                });
            });
        }
    }
}

criterion_group!(model_benches, benches);
criterion_main!(model_benches);
