//! Figures 22-106: five per field test, the track speeds put in and the vehicle's speed,
//! lateral acceleration, total power and path the model predicts.

use anyhow::{Context as _, Result};

use super::bands::{self, Request};
use super::{Catalog, Drawn, Entry, Kind, Units};
use crate::cli::args::Common;
use crate::cli::simulate;
use crate::cli::uncertain::Sampling;
use crate::figure::{Figure, Series, Style, XAxis};
use crate::model::Solution;
use crate::scene::Scene;
use crate::units::Dimension;

/// The scene of test `test` in `scenes` (`test099_fourier.toml`), if shipped.
pub fn scene_path(scenes: &std::path::Path, test: u32) -> std::path::PathBuf {
    scenes.join(format!("test{test:03}_fourier.toml"))
}

/// The five figures of `test`, from its scene's transient run.
///
/// # Errors
/// The scene cannot be read or the run cannot start.
pub fn draw(
    catalog: &Catalog,
    test: u32,
    scenes: &std::path::Path,
    units: Units,
    wanted: &dyn Fn(u32) -> bool,
    request: Option<Request>,
) -> Result<Vec<Drawn>> {
    let entries: Vec<&Entry> = catalog
        .figures
        .iter()
        .filter(|e| e.test == Some(test) && wanted(e.number))
        .collect();
    if entries.is_empty() {
        return Ok(Vec::new());
    }
    let path = scene_path(scenes, test);
    let scene = Scene::load(&path, &[]).with_context(|| path.display().to_string())?;
    let c = scene.compile()?;
    // Bands only where the scene declares its doubts.
    let sampled = request.filter(|_| !c.uncertainty.entries().is_empty());
    let a = simulate::Args {
        common: Common {
            scene: path.clone(),
            set: Vec::new(),
            json: true,
            csv: false,
            us: false,
        },
        sampling: Sampling {
            samples: sampled.map(|r| r.samples),
            seed: sampled.map_or(1, |r| r.seed),
        },
        duration: None,
        rate: None,
        rtol: None,
    };
    let run = simulate::compute(&a, &scene, &c)?;
    let samples = run.samples();
    let outer = outer_index(&scene);
    let command = match sampled {
        Some(r) => format!(
            "`tracksteer simulate {} --samples {} --seed {} --json`",
            path.display(),
            r.samples,
            r.seed
        ),
        None => format!("`tracksteer simulate {} --csv`", path.display()),
    };
    Ok(entries
        .into_iter()
        .filter_map(|e| {
            let mut figure = figure(e, samples, outer, units, c.model.options.gravity)?;
            let band = request.map(|r| match run.bands() {
                Some(b) if e.kind != Kind::TrackSpeeds => {
                    bands::beneath(&mut figure.series, band(e.kind, b, units));
                    bands::note(r, b.failures())
                }
                Some(_) => bands::absent("the track speeds are the input (Eq. 1 with its table)"),
                None => bands::absent(&format!("{} declares no `[uncertainty]`", path.display())),
            });
            Some(Drawn {
                number: e.number,
                figure,
                scene: path.display().to_string(),
                command: command.clone(),
                marks: Vec::new(),
                band,
            })
        })
        .collect())
}

/// The band of figure kind `kind` from the run's sample statistics, in `units`.
fn band(
    kind: Kind,
    b: &crate::cli::simulate_bands::Bands,
    units: Units,
) -> Vec<crate::figure::Series> {
    let sys = units.system();
    let times = b.times();
    let of = |key: &str| -> Vec<(f64, Option<crate::uncertainty::Stats>)> {
        b.series(key).map_or_else(Vec::new, |v| {
            times.iter().copied().zip(v.iter().copied()).collect()
        })
    };
    match kind {
        Kind::Speed => bands::lines(&of("speed"), &|v| sys.value(v, Dimension::Speed)),
        Kind::LateralAccel => bands::lines(&of("lateral_accel_g"), &|v| v),
        Kind::Power => bands::lines(&of("power_total"), &|v| sys.value(v, Dimension::Power)),
        Kind::Trajectory => {
            let l = |v: f64| sys.value(v, Dimension::Length);
            let paths = b
                .paths()
                .iter()
                .map(|p| p.iter().map(|q| (l(q[0]), l(q[1]))).collect())
                .collect();
            bands::paths(paths, b.samples())
        }
        _ => Vec::new(),
    }
}

/// Which track the scene says is the outer one (0 left, 1 right; `drive.outer`).
fn outer_index(scene: &Scene) -> usize {
    match scene.spec.drive.outer {
        Some(crate::model::Side::Right) => 1,
        _ => 0,
    }
}

fn line(name: &str, points: Vec<(f64, f64)>, color: usize) -> Series {
    Series {
        name: name.to_owned(),
        legend: true,
        points,
        style: Style::Line,
        color,
    }
}

/// The figure of `e`'s kind over the run's samples, in `units`.
fn figure(
    e: &Entry,
    samples: &[Solution],
    outer: usize,
    units: Units,
    gravity: f64,
) -> Option<Figure> {
    let sys = units.system();
    let speed = |si: f64| sys.value(si, Dimension::Speed);
    let time = |s: &Solution| s.time;
    let (y_label, series): (String, Vec<Series>) = match e.kind {
        Kind::TrackSpeeds => (
            format!("track velocity ({})", sys.unit(Dimension::Speed)),
            vec![
                line(
                    "outer track (filtered data, Eq. 1)",
                    samples
                        .iter()
                        .map(|s| (time(s), speed(s.tracks[outer].speed)))
                        .collect(),
                    0,
                ),
                line(
                    "inner track (filtered data, Eq. 1)",
                    samples
                        .iter()
                        .map(|s| (time(s), speed(s.tracks[1 - outer].speed)))
                        .collect(),
                    1,
                ),
            ],
        ),
        Kind::Speed => (
            format!("vehicle speed ({})", sys.unit(Dimension::Speed)),
            vec![line(
                "model",
                samples
                    .iter()
                    .map(|s| (time(s), speed(s.speed())))
                    .collect(),
                0,
            )],
        ),
        Kind::LateralAccel => (
            "lateral acceleration (g; + to the left)".to_owned(),
            vec![line(
                "model",
                samples
                    .iter()
                    .map(|s| (time(s), s.lateral_accel_g(gravity)))
                    .collect(),
                0,
            )],
        ),
        Kind::Power => (
            format!("total power ({})", sys.unit(Dimension::Power)),
            vec![line(
                "model",
                samples
                    .iter()
                    .map(|s| (time(s), sys.value(s.power_total(), Dimension::Power)))
                    .collect(),
                0,
            )],
        ),
        Kind::Trajectory => {
            let l = |si: f64| sys.value(si, Dimension::Length);
            return Some(Figure {
                slug: format!("fig{:03}", e.number),
                title: format!("Figure {}: path of the CG, test {}", e.number, e.test?),
                x_label: format!("x ({})", sys.unit(Dimension::Length)),
                y_label: format!("y ({})", sys.unit(Dimension::Length)),
                x_axis: XAxis::Sequence {
                    name: "x_mm",
                    per_unit: 1000.0,
                },
                series: vec![line(
                    "model",
                    samples
                        .iter()
                        .map(|s| (l(s.pose[0]), l(s.pose[1])))
                        .collect(),
                    0,
                )],
                equal_aspect: true,
            });
        }
        _ => return None,
    };
    Some(Figure {
        slug: format!("fig{:03}", e.number),
        title: format!("Figure {}: {}, test {}", e.number, e.kind.what(), e.test?),
        x_label: "time (s)".to_owned(),
        y_label,
        x_axis: XAxis::Seconds,
        series,
        equal_aspect: false,
    })
}
