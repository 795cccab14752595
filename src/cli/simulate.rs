//! `tracksteer simulate`: a transient run driven by the scene's track-speed histories.

use crate::model::drive::{Drive, History};
use crate::model::steady::{self, SteadyDrive, SteadyError};
use crate::model::transient::{self, Start, Summary, TransientError, TransientOptions};
use crate::model::{Model, Solution, State, validity};
use crate::scene::{Compiled, Scene, SceneDrive};
use crate::units::{Dimension, System};
use anyhow::{Context as _, Result, bail};
use serde_json::{Value, json};
use std::fmt::Write as _;

use super::Outcome;
use super::args::{self, Common, Format};
use super::output::{self, show, sig};
use super::progress;

/// Options of `simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sampling: super::uncertain::Sampling,
    /// Length of the run (e.g. "60 s"); default: the scene's drive.duration (fourier:
    /// period; csv: last sample).
    #[arg(long, allow_hyphen_values = true, value_name = "T")]
    pub duration: Option<String>,
    /// Output rate of the time histories (e.g. "10 Hz"); default: the scene's run.rate, else
    /// 10 Hz.
    #[arg(long, allow_hyphen_values = true, value_name = "HZ")]
    pub rate: Option<String>,
    /// Relative tolerance of the integrator's local error (default 1e-6).
    #[arg(long, allow_hyphen_values = true, value_name = "TOL")]
    pub rtol: Option<f64>,
}

/// The drive, the initial state and how the run starts: a transient scene from its given
/// state (`drive.initial_speed`) or else the steady state of its starting track speeds; a
/// steady scene held at its track speeds from its steady state (tracks: at those speeds,
/// or straight at `drive.initial_speed` when the scene gives one; radius and ratio: the
/// steady turn itself). A steady start is solved on the scene's own ground, slope and
/// heading included, so the run's first sample is that steady state.
pub fn transient_drive(c: &Compiled) -> Result<(Drive, State, Start)> {
    transient_drive_for(&c.model, c)
}

/// The error of a steady start that has no steady state.
fn no_start(e: SteadyError) -> anyhow::Error {
    match e {
        SteadyError::Drive(e) => anyhow::Error::new(e),
        e => super::unsolved(format!(
            "[drive]: no steady state to start the transient run from: {e}"
        )),
    }
}

/// [`transient_drive`] on another model (a sample of the scene's uncertainty).
pub fn transient_drive_for(model: &Model, c: &Compiled) -> Result<(Drive, State, Start)> {
    match &c.drive {
        SceneDrive::Transient(t) => {
            let initial = t.initial_state(model).map_err(no_start)?;
            Ok((t.drive.clone(), initial, t.start))
        }
        SceneDrive::Steady(SteadyDrive::Tracks { left, right }) => {
            let drive = Drive {
                tracks: [History::Constant(*left), History::Constant(*right)],
            };
            if let Some(v0) = c.initial_speed {
                return Ok((drive, State::straight(v0), Start::Given));
            }
            let initial = transient::steady_start(model, &drive, 0.0).map_err(no_start)?;
            Ok((drive, initial, Start::Steady))
        }
        SceneDrive::Steady(d) => {
            let st = steady::solve(model, d, None).map_err(no_start)?;
            let s = &st.solution;
            let drive = Drive {
                tracks: [
                    History::Constant(s.tracks[0].speed),
                    History::Constant(s.tracks[1].speed),
                ],
            };
            Ok((drive, State::of_steady(s, 0.0), Start::Steady))
        }
    }
}

fn sample_json(model: &Model, s: &Solution) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("time".into(), output::num(s.time));
    m.insert("x".into(), output::num(s.pose[0]));
    m.insert("y".into(), output::num(s.pose[1]));
    m.insert("psi".into(), output::num(s.pose[2]));
    m.extend(output::solution_json(model, s));
    Value::Object(m)
}

fn summary_json(s: &Summary, samples: &[Solution]) -> Value {
    let counts: Vec<Value> = validity::count_warnings(samples)
        .iter()
        .map(|c| {
            json!({
                "code": c.code,
                "samples": c.samples,
                "tracks": match c.tracks_text() { "" => Value::Null, t => json!(t) },
                "first_time": output::num(c.times.0),
                "last_time": output::num(c.times.1),
            })
        })
        .collect();
    json!({
        "start": match s.start { Start::Steady => "steady", Start::Given => "given" },
        "peaks_after_start_up": s.start == Start::Given,
        "start_warnings": match (s.start, samples.first()) {
            (Start::Given, Some(f)) => validity::count_warnings(std::slice::from_ref(f))
                .iter()
                .map(|c| json!({
                    "code": c.code,
                    "tracks": match c.tracks_text() { "" => Value::Null, t => json!(t) },
                }))
                .collect::<Vec<_>>(),
            _ => Vec::new(),
        },
        "warning_counts": counts,
        "duration": output::num(s.duration),
        "mean_speed": output::num(s.mean_speed),
        "distance": output::num(s.distance),
        "fitted_radius": output::opt(s.fitted_radius),
        "peak_lateral_accel_g": output::num(s.peak_lateral_accel_g),
        "mean_power": output::num(s.mean_power),
        "peak_power": output::num(s.peak_power),
    })
}

pub fn summary_table(s: &Summary, last: Option<&Solution>, sys: System) -> String {
    use Dimension as D;
    let mut out = String::new();
    let mut line = |k: &str, v: String| _ = writeln!(out, "  {k:<22} {v}");
    line("duration", show(s.duration, D::Time, sys));
    line("mean speed", show(s.mean_speed, D::Speed, sys));
    line("distance", show(s.distance, D::Length, sys));
    line(
        "fitted circle radius",
        s.fitted_radius
            .map_or("- (path near straight)".into(), |r| show(r, D::Length, sys)),
    );
    let after = if s.start == Start::Given {
        " (after the start-up)"
    } else {
        ""
    };
    line(
        "peak lateral accel",
        format!("{} g{after}", sig(s.peak_lateral_accel_g)),
    );
    line("mean power PT", show(s.mean_power, D::Power, sys));
    line(
        "peak power PT",
        format!("{}{after}", show(s.peak_power, D::Power, sys)),
    );
    if let Some(l) = last {
        line(
            "final position",
            output::show_pair(l.pose[0], l.pose[1], D::Length, sys),
        );
        line("final heading", show(l.pose[2], D::Angle, sys));
        line("final speed", show(l.speed(), D::Speed, sys));
    }
    out
}

/// How many samples carry each warning code, one line each, with the tracks and times
/// (nothing when none does); a run from a given state first names the start-up instant's
/// flags.
pub fn warning_counts(samples: &[Solution], start: Start, initial: &State) -> String {
    let mut s = String::new();
    if start == Start::Given
        && let Some(first) = samples.first()
        && !first.warnings.is_empty()
    {
        let flags: Vec<String> = validity::count_warnings(std::slice::from_ref(first))
            .iter()
            .map(|c| match c.tracks_text() {
                "" => c.code.to_owned(),
                t => format!("{} ({t})", c.code),
            })
            .collect();
        _ = writeln!(
            s,
            "  at the start, {}: {}",
            start.describe(initial),
            flags.join(", ")
        );
    }
    for c in validity::count_warnings(samples) {
        let tracks = match c.tracks_text() {
            "" => String::new(),
            t => format!(", {t}"),
        };
        let when = if c.samples == 1 {
            format!("at {} s", sig(c.times.0))
        } else {
            format!("from {} s to {} s", sig(c.times.0), sig(c.times.1))
        };
        _ = writeln!(
            s,
            "  WARNING {} in {} of {} samples{tracks} ({when})",
            c.code,
            c.samples,
            samples.len()
        );
    }
    s
}

/// What `simulate` ran on a loaded scene, before it is printed.
pub struct Report {
    duration: f64,
    rate: f64,
    opts: TransientOptions,
    initial: State,
    start: Start,
    /// The output samples (without per-node data).
    samples: Vec<Solution>,
    /// Whether the run reached its end.
    completed: bool,
    error: Option<String>,
    steps: Option<(usize, usize)>,
    summary: Summary,
    bands: Option<super::simulate_bands::Bands>,
}

impl Report {
    /// The CLI's exit status: 0 when the run reached its end, else 3.
    #[must_use]
    pub fn outcome(&self) -> Outcome {
        if self.completed {
            Outcome::Done
        } else {
            Outcome::NotConverged
        }
    }

    fn inputs<'a>(
        &self,
        scene: &'a Scene,
        c: &'a Compiled,
        overrides: &'a [String],
    ) -> super::inputs::Inputs<'a> {
        super::inputs::Inputs {
            scene,
            model: &c.model,
            overrides,
            drive: json!({
                "mode": scene.spec.drive.mode.as_str(),
                "duration": output::num(self.duration),
                "rate": output::num(self.rate),
                "rtol": output::num(self.opts.rtol),
            }),
        }
    }

    /// The output samples (without per-node data).
    #[must_use]
    pub fn samples(&self) -> &[Solution] {
        &self.samples
    }

    /// The `--samples` bands, when they were asked for.
    #[must_use]
    pub fn bands(&self) -> Option<&super::simulate_bands::Bands> {
        self.bands.as_ref()
    }

    /// The samples as `simulate --json` prints them (`samples[i]`, SI).
    #[must_use]
    pub fn sample_rows(&self, c: &Compiled) -> Vec<Value> {
        self.samples
            .iter()
            .map(|s| sample_json(&c.model, s))
            .collect()
    }

    /// The object `simulate --json` prints, without its `samples` ([`Report::sample_rows`]),
    /// its `inputs` from `scene`, `c` and the `--set` arguments `overrides`.
    #[must_use]
    pub fn json_head(
        &self,
        scene: &Scene,
        c: &Compiled,
        overrides: &[String],
    ) -> serde_json::Map<String, Value> {
        let mut m = serde_json::Map::new();
        m.insert("inputs".into(), self.inputs(scene, c, overrides).json());
        m.insert("scene".into(), json!(scene.spec.name));
        m.insert("completed".into(), json!(self.completed));
        m.insert("converged".into(), json!(self.completed));
        m.insert("error".into(), json!(self.error));
        m.insert("steps".into(), json!(self.steps.map(|s| s.0)));
        m.insert("rejected".into(), json!(self.steps.map(|s| s.1)));
        m.insert("summary".into(), summary_json(&self.summary, &self.samples));
        if let Some(b) = &self.bands {
            m.insert("uncertainty".into(), b.json(c));
        }
        m
    }
}

/// `simulate` on the scene `scene` compiled to `c`, without printing: the run and its
/// `--samples` bands. A run that stops early is a result (its samples stand), not an error.
///
/// # Errors
/// Bad options or an initial state that cannot be used (the CLI's exit 2).
pub fn compute(a: &Args, scene: &Scene, c: &Compiled) -> Result<Report> {
    let duration = match &a.duration {
        Some(d) => args::quantity("--duration", d, Dimension::Time)?,
        None => match c.duration {
            Some(d) => d,
            None => bail!(
                "{}: give --duration (the scene sets no drive.duration)",
                scene.origin.file
            ),
        },
    };
    let rate = match &a.rate {
        Some(r) => args::quantity("--rate", r, Dimension::Frequency)?,
        None => c.rate,
    };
    if !(duration.is_finite() && duration > 0.0) {
        bail!("--duration {}: must be a finite time > 0", sig(duration));
    }
    if !(rate.is_finite() && rate > 0.0) {
        bail!("--rate {}: must be a finite rate > 0", sig(rate));
    }
    let n = args::output_samples(duration, rate)?;
    let mut opts = TransientOptions::default();
    if let Some(r) = a.rtol {
        opts.rtol = r;
    }
    let (drive, initial, start) = transient_drive(c).with_context(|| scene.origin.file.clone())?;
    let interval = 1.0 / rate;
    let pb = progress::bar(n, "simulating");
    let mut samples: Vec<Solution> = Vec::new();
    let result =
        transient::simulate_with(&c.model, &drive, &initial, duration, interval, &opts, |s| {
            let mut s = s.clone();
            for t in &mut s.tracks {
                t.nodes = Vec::new();
            }
            samples.push(s);
            pb.inc(1);
        });
    pb.finish_and_clear();
    let (completed, error, steps) = match result {
        Ok(steps) => (true, None, Some(steps)),
        Err(e @ TransientError::Input(_)) => return Err(e.into()),
        Err(e) => (false, Some(e.to_string()), None),
    };
    let summary = transient::summary(&samples, c.model.options.gravity, start);
    let bands = match a.sampling.samples(c, &scene.origin.file)? {
        Some(n) => Some(super::simulate_bands::bands(
            c,
            &samples,
            n,
            a.sampling.seed,
            duration,
            interval,
            &opts,
        )?),
        None => None,
    };
    Ok(Report {
        duration,
        rate,
        opts,
        initial,
        start,
        samples,
        completed,
        error,
        steps,
        summary,
        bands,
    })
}

pub fn run(a: &Args) -> Result<Outcome> {
    let (scene, c) = a.common.load()?;
    let r = compute(a, &scene, &c)?;
    let inputs = r.inputs(&scene, &c, &a.common.set);
    match a.common.format() {
        Format::Json => {
            let mut out = r.json_head(&scene, &c, &a.common.set);
            out.insert("samples".into(), Value::Array(r.sample_rows(&c)));
            outln!("{}", output::json_text(&Value::Object(out))?);
        }
        Format::Csv => {
            let rows = r.sample_rows(&c);
            let body = output::csv(&rows, &["time", "x", "y", "psi"])?;
            out!("{}{body}", inputs.csv_comment()?);
        }
        Format::Human(sys) => {
            out!("{}", inputs.header(sys));
            outln!(
                "transient run of {} ({} samples at {} Hz){}, {}",
                show(r.duration, Dimension::Time, sys),
                r.samples.len(),
                sig(r.rate),
                r.steps
                    .map_or(String::new(), |(s, j)| format!(", {s} steps, {j} rejected")),
                r.start.describe(&r.initial)
            );
            if let Some(e) = &r.error {
                outln!("NOT COMPLETED: {e}; summary of the samples before the failure:");
            }
            outln!();
            out!("{}", summary_table(&r.summary, r.samples.last(), sys));
            out!("{}", warning_counts(&r.samples, r.start, &r.initial));
            if let Some(b) = &r.bands {
                outln!();
                out!("{}", b.text(&c, sys));
            }
        }
    }
    Ok(r.outcome())
}
