//! Recording cost: the 60 s transient of test 140 with a sample every 0.02 s (50 Hz), once
//! with the samples discarded (the simulation alone) and once recorded to an `.rrd` file;
//! the difference is the cost of the recording. Figures in BENCHMARKS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use tracksteer::model::transient::{self, TransientOptions};
use tracksteer::record::{self, About, Recorder, Timeline, run};

fn benches(c: &mut Criterion) {
    let scene = tracksteer::scene::Scene::load(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/test140_fourier.toml"),
        &[],
    )
    .and_then(|s| s.compile())
    .expect("test 140 scene");
    let t = scene.drive.transient().expect("a transient scene").clone();
    let model = scene.model;
    let opts = TransientOptions::default();
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench_test140.rrd");
    let mut g = c.benchmark_group("record");
    g.sample_size(10);
    g.bench_function("transient_60s_50hz_simulate_only", |b| {
        b.iter(|| {
            transient::simulate_with(&model, &t.drive, &t.initial, 60.0, 0.02, &opts, |s| {
                black_box(s);
            })
            .expect("runs")
        });
    });
    g.bench_function("transient_60s_50hz_record_to_file", |b| {
        b.iter(|| {
            let rec = record::to_file(&path, &record::FileOptions::default()).expect("file");
            let mut r =
                Recorder::new(rec, &model, Timeline::SimTime, &About::default()).expect("statics");
            run::transient(&mut r, &t.drive, &t.initial, 60.0, 0.02, &opts, || {}).expect("runs");
            r.finish().expect("written")
        });
    });
    g.finish();
    if let Ok(m) = std::fs::metadata(&path) {
        println!("recording size: {} bytes", m.len());
    }
}

criterion_group!(record_benches, benches);
criterion_main!(record_benches);
