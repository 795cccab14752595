//! `tracksteer record`: a Rerun recording (`.rrd`) of a scene: a transient scene's run, a
//! steady scene's steady state, or with `--sweep` its speed-limit sweep.
//!
//! Everything that can be refused is checked before the output file is created (the
//! scene, the options, the start of the run), so bad input leaves no file behind. Ctrl-C
//! closes the file properly (exit 130).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use tracksteer::model::limits::LimitOptions;
use tracksteer::model::steady::{self, SteadyError};
use tracksteer::model::transient::{Integrator, TransientError, TransientOptions};
use tracksteer::record::run::{self, RunError};
use tracksteer::record::{self, About, Recorder, Timeline};
use tracksteer::scene::{Compiled, Scene, SceneDrive};
use tracksteer::units::Dimension;

use super::Outcome;
use super::{args, progress};

/// Options of `record`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file (TOML; see scenes/).
    pub scene: PathBuf,
    /// The recording to write (conventionally `*.rrd`; replaced if it exists).
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    /// Length of a transient run (e.g. "60 s"); default: the scene's drive.duration.
    #[arg(long, value_name = "T")]
    pub duration: Option<String>,
    /// Steps per second of a transient run (e.g. "50 Hz"); default: the scene's run.rate,
    /// else 10 Hz.
    #[arg(long, value_name = "HZ")]
    pub rate: Option<String>,
    /// A steady scene: record its speed-limit sweep (over speed, on the timeline
    /// sweep_speed_mm_per_s) instead of its one steady state.
    #[arg(long)]
    pub sweep: bool,
    /// Override a scene value, same syntax as the file: --set vehicle.sprocket_power="120 kW"
    /// (repeatable; bare words are strings).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
}

fn about(scene: &Scene) -> Result<About> {
    Ok(About {
        name: scene.spec.name.clone(),
        description: scene.spec.description.clone().unwrap_or_default(),
        scene_toml: scene.to_toml()?,
        command: std::env::args().collect::<Vec<_>>().join(" "),
    })
}

/// The recording file, closed properly (footer written) if the run is interrupted with
/// Ctrl-C; exit code 130 then. A run killed outright still leaves the steps flushed so far.
fn open(path: &std::path::Path, timeline: Timeline) -> Result<rerun::RecordingStream> {
    let rec = record::to_file(path, timeline)?;
    let on_interrupt = rec.clone();
    let installed = ctrlc::set_handler(move || {
        on_interrupt.finalize_deferred_sinks();
        eprintln!("interrupted: the recording holds the steps logged so far");
        std::process::exit(130);
    });
    if let Err(e) = installed {
        eprintln!(
            "warning: cannot catch Ctrl-C ({e}); an interrupted run leaves a file without its footer"
        );
    }
    Ok(rec)
}

fn file_size(path: &std::path::Path) -> String {
    std::fs::metadata(path).map_or_else(
        |_| "size unknown".into(),
        |m| {
            #[allow(clippy::cast_precision_loss)]
            let mb = m.len() as f64 / 1e6;
            format!("{mb:.2} MB")
        },
    )
}

pub fn run(a: &Args) -> Result<Outcome> {
    let scene = Scene::load(&a.scene, &a.set)?;
    let c = scene.compile()?;
    let about = about(&scene)?;
    match &c.drive {
        SceneDrive::Transient(_) if a.sweep => bail!(
            "{}: --sweep needs a steady scene (drive.mode tracks, radius or ratio)",
            scene.origin.file
        ),
        SceneDrive::Transient(_) => transient(a, &scene, &c, &about),
        SceneDrive::Steady(_) if a.duration.is_some() || a.rate.is_some() => bail!(
            "{}: --duration and --rate apply to transient scenes; a steady scene records its steady state (or, with --sweep, its speed-limit sweep)",
            scene.origin.file
        ),
        SceneDrive::Steady(_) if a.sweep => sweep(a, &c, &about),
        SceneDrive::Steady(d) => {
            let (sol, converged) = match steady::solve(&c.model, d, None) {
                Ok(s) => (s.solution, true),
                Err(SteadyError::NotConverged(n)) => (n.best.solution, false),
                Err(e) => return Err(e.into()),
            };
            let rec = open(&a.output, Timeline::SimTime)?;
            let mut r = Recorder::new(rec, &c.model, Timeline::SimTime, &about)?;
            r.log(&sol)?;
            r.finish()?;
            outln!(
                "{}: the steady state{} ({})",
                a.output.display(),
                if converged {
                    ""
                } else {
                    " (NOT CONVERGED: best state)"
                },
                file_size(&a.output)
            );
            Ok(if converged {
                Outcome::Done
            } else {
                Outcome::NotConverged
            })
        }
    }
}

fn transient(a: &Args, scene: &Scene, c: &Compiled, about: &About) -> Result<Outcome> {
    let SceneDrive::Transient(t) = &c.drive else {
        bail!("not a transient scene");
    };
    let duration = match &a.duration {
        Some(d) => args::quantity("--duration", d, Dimension::Time)?,
        None => c.duration.with_context(|| {
            format!(
                "{}: give --duration (the scene sets no drive.duration)",
                scene.origin.file
            )
        })?,
    };
    let rate = match &a.rate {
        Some(r) => args::quantity("--rate", r, Dimension::Frequency)?,
        None => c.rate,
    };
    if !(duration.is_finite() && duration > 0.0 && rate.is_finite() && rate > 0.0) {
        bail!("--duration and --rate must be > 0");
    }
    let opts = TransientOptions::default();
    // The start of the run is checked before the file exists.
    match Integrator::new(&c.model, &t.drive, &t.initial, opts.clone()) {
        Ok(_) => {}
        Err(e @ TransientError::Input(_)) => return Err(e.into()),
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(Outcome::NotConverged);
        }
    }
    let rec = open(&a.output, Timeline::SimTime)?;
    let mut r = Recorder::new(rec, &c.model, Timeline::SimTime, about)?;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (duration * rate).ceil() as u64 + 1;
    let pb = progress::bar(n, "recording");
    let result = run::transient(
        &mut r,
        &t.drive,
        &t.initial,
        duration,
        1.0 / rate,
        &opts,
        || pb.inc(1),
    );
    pb.finish_and_clear();
    let steps = r.finish()?;
    let outcome = match result {
        Ok(_) => Outcome::Done,
        Err(RunError::Record(e)) => return Err(e.into()),
        Err(RunError::Transient(e)) => {
            eprintln!("error: {e}; the recording holds the steps before it");
            Outcome::NotConverged
        }
    };
    outln!(
        "{}: {steps} steps of a transient run at {rate} Hz ({})",
        a.output.display(),
        file_size(&a.output)
    );
    Ok(outcome)
}

fn sweep(a: &Args, c: &Compiled, about: &About) -> Result<Outcome> {
    let SceneDrive::Steady(d) = &c.drive else {
        bail!("not a steady scene");
    };
    let sweep = run::sweep_of(d)?;
    let opts = LimitOptions::default();
    // The search runs before the file exists: a turn with no steady state leaves none.
    let limit = run::speed_limit(&c.model, sweep, &opts)?;
    let rec = open(&a.output, Timeline::SweepSpeed)?;
    let mut r = Recorder::new(rec, &c.model, Timeline::SweepSpeed, about)?;
    r.note(
        record::paths::INFO_LIMIT,
        &format!(
            "Speed limit {:.3} m/s, governed by {} ({} steady solves).",
            limit.speed,
            limit.governing.name(),
            limit.solves
        ),
    )?;
    let pb = progress::bar(0, "recording the sweep");
    run::record_sweep(&mut r, sweep, &limit, &opts, || pb.inc(1))?;
    pb.finish_and_clear();
    let steps = r.finish()?;
    outln!(
        "{}: {steps} steady states up to the speed limit {:.3} m/s ({}) ({})",
        a.output.display(),
        limit.speed,
        limit.governing.name(),
        file_size(&a.output)
    );
    Ok(Outcome::Done)
}
