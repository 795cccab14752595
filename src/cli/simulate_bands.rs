//! `simulate --samples N`: percentile bands of the time histories over the scene's
//! uncertainty, the final-position scatter and the fitted radius's statistics.

use crate::model::transient::{self, TransientOptions};
use crate::model::{Model, Solution};
use crate::scene::Compiled;
use crate::uncertainty::{self, Failure, Failures, Outcome, Stats};
use crate::units::{Dimension, System};
use anyhow::{Result, bail};
use serde_json::{Map, Value, json};

use super::output::{self, show};
use super::uncertain::{self, OUTPUTS};

/// Most sample-times (samples x output times) of one banded run, as one run's output cap.
const MAX_SAMPLE_TIMES: f64 = 1e6;

/// The scalar series of one run: x, y, psi, then [`OUTPUTS`]; per output time.
type Series = Vec<Vec<Option<f64>>>;

/// What one sample gives: its series, its fitted radius, its CG path on the ground (world
/// frame, m).
type Run = (Series, Option<f64>, Vec<[f64; 3]>);

/// Most sample paths kept (for `record --samples`).
pub const MAX_PATHS: usize = 32;

/// Height of the sample paths above the ground, m (as the recorded trail).
const PATH_LIFT: f64 = 0.02;

/// The CG of `s` on the ground in the world frame (z up, the plane tilted by the slope), m.
fn on_ground(model: &Model, s: &Solution) -> [f64; 3] {
    use crate::overlay::frame;
    frame::rotate(
        frame::world_from_plane(&model.ground),
        [s.pose[0], s.pose[1], PATH_LIFT],
    )
}

/// The names of the series, in order.
fn names() -> Vec<&'static str> {
    let mut v = vec!["x", "y", "psi"];
    v.extend(OUTPUTS.iter().map(|o| o.key));
    v
}

fn series(model: &Model, s: &Solution) -> Vec<Option<f64>> {
    let mut v = vec![Some(s.pose[0]), Some(s.pose[1]), Some(s.pose[2])];
    v.extend(OUTPUTS.iter().map(|o| (o.get)(model, s)));
    v
}

/// What the bands found.
pub struct Bands {
    samples: usize,
    seed: u64,
    failures: Failures,
    /// Output times of the point run, s.
    times: Vec<f64>,
    /// Per series name, per time: the statistics over the samples that completed.
    series: Vec<(&'static str, Vec<Option<Stats>>)>,
    /// Final positions (x, y) of the completed samples, m.
    finals: Vec<[f64; 2]>,
    /// Statistics of the fitted circle's radius, m.
    radius: Option<Stats>,
    /// The CG paths of the first [`MAX_PATHS`] completed samples (world frame, m).
    paths: Vec<Vec<[f64; 3]>>,
}

/// Runs `n` samples of the scene's transient drive for `duration` at `interval` (each
/// sample's drive and start from its own model, as the point run's); a run that stops
/// early is a failed sample. `point` is the point run's samples (zero widths).
///
/// # Errors
/// More than 10^6 sample-times.
pub fn bands(
    c: &Compiled,
    point: &[Solution],
    n: usize,
    seed: u64,
    duration: f64,
    interval: f64,
    opts: &TransientOptions,
) -> Result<Bands> {
    let sample_times = n as f64 * (duration / interval + 1.0);
    if sample_times > MAX_SAMPLE_TIMES {
        bail!(
            "--samples {n} x {} output times = {} values per series; at most {MAX_SAMPLE_TIMES:e}: fewer samples, a lower --rate or a shorter --duration",
            point.len(),
            output::sig(sample_times)
        );
    }
    let base = c.model.parameters();
    let eval = |m: &Model| -> Result<Run, Failure> {
        let (drive, initial, start) =
            super::simulate::transient_drive_for(m, c).map_err(|_| Failure::NoSolution)?;
        let mut out: Series = Vec::new();
        let mut path = Vec::new();
        let mut sols: Vec<transient::Sample> = Vec::new();
        transient::simulate_with(m, &drive, &initial, duration, interval, opts, |s| {
            out.push(series(m, s));
            path.push(on_ground(m, s));
            let mut s = s.clone();
            for t in &mut s.tracks {
                t.nodes = Vec::new();
            }
            sols.push(s);
        })
        .map_err(|_| Failure::NoSolution)?;
        let summary = transient::summary(&sols, m.options.gravity, start);
        Ok((out, summary.fitted_radius, path))
    };
    let times: Vec<f64> = point.iter().map(|s| s.time).collect();
    let names = names();
    Ok(
        match uncertain::run(&c.uncertainty, &base, n, seed, "simulating samples", eval) {
            Outcome::Point => {
                let s: Series = point.iter().map(|s| series(&c.model, s)).collect();
                let r = transient::summary(point, c.model.options.gravity, transient::Start::Given)
                    .fitted_radius;
                let path = point.iter().map(|p| on_ground(&c.model, p)).collect();
                finish(
                    n,
                    seed,
                    Failures::default(),
                    times,
                    &names,
                    &[(s, r, path)],
                    true,
                )
            }
            Outcome::Samples(r) => {
                let f = uncertainty::failures(&r);
                let ok: Vec<_> = r.into_iter().flatten().collect();
                finish(n, seed, f, times, &names, &ok, false)
            }
        },
    )
}

fn finish(
    n: usize,
    seed: u64,
    failures: Failures,
    times: Vec<f64>,
    names: &[&'static str],
    runs: &[Run],
    point: bool,
) -> Bands {
    let at = |k: usize, t: usize| -> Option<Stats> {
        let v: Vec<f64> = runs
            .iter()
            .filter_map(|(s, _, _)| s.get(t).and_then(|row| row[k]))
            .collect();
        if point {
            v.first().map(|x| Stats::point(*x))
        } else {
            Stats::of(&v)
        }
    };
    let series = names
        .iter()
        .enumerate()
        .map(|(k, name)| (*name, (0..times.len()).map(|t| at(k, t)).collect()))
        .collect();
    let finals = runs
        .iter()
        .filter_map(|(s, _, _)| s.last().and_then(|row| Some([row[0]?, row[1]?])))
        .collect();
    let radii: Vec<f64> = runs.iter().filter_map(|(_, r, _)| *r).collect();
    let radius = if point {
        radii.first().map(|r| Stats::point(*r))
    } else {
        Stats::of(&radii)
    };
    Bands {
        samples: n,
        seed,
        failures,
        times,
        series,
        finals,
        radius,
        paths: runs
            .iter()
            .take(MAX_PATHS)
            .map(|(_, _, p)| p.clone())
            .collect(),
    }
}

impl Bands {
    /// The output times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The series called `name` (`x`, `y`, `psi` or a key of [`OUTPUTS`]): per output
    /// time, its statistics over the samples (`None` where no sample defines it).
    pub fn series(&self, name: &str) -> Option<&[Option<Stats>]> {
        self.series
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_slice())
    }

    /// The CG paths of the first completed samples (at most [`MAX_PATHS`]), world frame, m.
    pub fn paths(&self) -> &[Vec<[f64; 3]>] {
        &self.paths
    }

    /// The failed samples by kind.
    pub fn failures(&self) -> &Failures {
        &self.failures
    }

    /// The samples asked for.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The `uncertainty` object: head, `bands` keyed by series (`{time, p05, p50, p95}`,
    /// `null` where no sample defines it), `final_positions`, `fitted_radius`.
    pub fn json(&self, c: &Compiled) -> Value {
        let mut m = uncertain::head(
            &c.uncertainty,
            &c.model.parameters(),
            self.samples,
            self.seed,
            &self.failures,
        );
        let mut b = Map::new();
        for (name, stats) in &self.series {
            let col = |f: fn(&Stats) -> f64| -> Value {
                Value::Array(
                    stats
                        .iter()
                        .map(|s| s.as_ref().map_or(Value::Null, |s| output::num(f(s))))
                        .collect(),
                )
            };
            b.insert(
                (*name).into(),
                json!({
                    "time": self.times.iter().map(|t| output::num(*t)).collect::<Vec<_>>(),
                    "p05": col(|s| s.p05),
                    "p50": col(|s| s.p50),
                    "p95": col(|s| s.p95),
                }),
            );
        }
        m.insert("bands".into(), Value::Object(b));
        m.insert(
            "final_positions".into(),
            Value::Array(
                self.finals
                    .iter()
                    .map(|p| json!([output::num(p[0]), output::num(p[1])]))
                    .collect(),
            ),
        );
        m.insert(
            "fitted_radius".into(),
            self.radius
                .as_ref()
                .map_or(Value::Null, uncertain::stats_json),
        );
        Value::Object(m)
    }

    /// The head line and the bands at the end of the run, with the fitted radius.
    pub fn text(&self, c: &Compiled, sys: System) -> String {
        let mut s = uncertain::head_text(
            &c.uncertainty,
            &c.model.parameters(),
            self.samples,
            self.seed,
            &self.failures,
        );
        s.push_str(&uncertain::band_header("at the end of the run"));
        let last = |name: &str| {
            self.series
                .iter()
                .find(|(n, _)| *n == name)
                .and_then(|(_, v)| v.last().copied().flatten())
        };
        let rows: [(&str, Dimension); 6] = [
            ("x", Dimension::Length),
            ("y", Dimension::Length),
            ("psi", Dimension::Angle),
            ("speed", Dimension::Speed),
            ("power_total", Dimension::Power),
            ("radius", Dimension::Length),
        ];
        for (name, dim) in rows {
            if let Some(st) = last(name) {
                s.push_str(&uncertain::band_row(name, &st, &|x| show(x, dim, sys)));
                s.push('\n');
            }
        }
        if let Some(r) = &self.radius {
            s.push_str(&uncertain::band_row("fitted radius", r, &|x| {
                show(x, Dimension::Length, sys)
            }));
            s.push('\n');
        }
        s
    }
}
