//! `tracksteer record`: a Rerun recording (`.rrd`) of a scene: a transient scene's run, a
//! steady scene's steady state, or with `--sweep` its speed-limit sweep.
//!
//! Everything that can be refused is checked before the output file is created (the
//! scene, the options, the start of the run), so bad input leaves no file behind. Ctrl-C
//! closes the file properly (exit 130).

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::model::limits::LimitOptions;
use crate::model::steady::{self, SteadyError};
use crate::model::transient::{self, Integrator, TransientError, TransientOptions};
use crate::model::{Model, Solution};
use crate::overlay::trail;
use crate::record::run::{self, RunError};
use crate::record::{self, About, FileOptions, Recorder, Timeline, paths};
use crate::scene::{Compiled, Scene, SceneDrive};
use crate::units::{Dimension, System};
use anyhow::{Context, Result, bail};

use super::output::{self, show};
use super::{Outcome, simulate};
use super::{args, progress};

/// Options of `record`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// The scene file (TOML; see scenes/).
    pub scene: PathBuf,
    /// The recording to write (conventionally `*.rrd`; replaced if it exists).
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    /// Length of a transient run (e.g. "60 s"); default: the scene's drive.duration. With a
    /// steady scene: run the transient from its steady turn, as `simulate` does.
    #[arg(long, value_name = "T")]
    pub duration: Option<String>,
    /// Steps per second of a transient run (e.g. "50 Hz"); default: the scene's run.rate,
    /// else 10 Hz.
    #[arg(long, value_name = "HZ")]
    pub rate: Option<String>,
    /// A steady scene: record its speed-limit sweep (one step per speed, on the timeline
    /// sweep_step) instead of its one steady state.
    #[arg(long)]
    pub sweep: bool,
    /// Keep the wall-clock timeline `log_time` in the file (off: it is the time of
    /// writing, not of the model).
    #[arg(long)]
    pub log_time: bool,
    /// A transient run: also N samples of the scene's [uncertainty], their 5/50/95 %
    /// bands drawn faint in the plots and the first 32 sample paths as faint lines.
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// Seed of the sampler (with --samples).
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Override a scene value, same syntax as the file: --set vehicle.sprocket_power="120 kW"
    /// (repeatable; bare words are strings).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
}

fn about(scene: &Scene) -> Result<About> {
    Ok(About {
        name: scene.spec.name.clone(),
        description: scene.spec.description.clone().unwrap_or_default(),
        // Self-contained: the values of library files written out beside their `use`.
        scene_toml: scene.to_toml_resolved()?,
        command: std::env::args().collect::<Vec<_>>().join(" "),
    })
}

/// The recording file, closed properly (footer written) if the run is interrupted with
/// Ctrl-C; exit code 130 then. A run killed outright still leaves the steps flushed so far.
fn open(a: &Args, about: &About) -> Result<rerun::RecordingStream> {
    let rec = record::to_file(
        &a.output,
        &FileOptions {
            name: about.name.clone(),
            log_time: a.log_time,
        },
    )?;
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
            let mb = m.len() as f64 / 1e6;
            format!("{mb:.2} MB")
        },
    )
}

pub fn run(a: &Args) -> Result<Outcome> {
    let scene = Scene::load(&a.scene, &a.set)?;
    let c = scene.compile()?;
    let about = about(&scene)?;
    let transient_run = matches!(c.drive, SceneDrive::Transient(_)) || a.duration.is_some();
    if a.samples.is_some() && (a.sweep || !transient_run) {
        bail!(
            "{}: --samples records the bands of a transient run (a transient scene, or --duration with a steady one)",
            scene.origin.file
        );
    }
    match &c.drive {
        SceneDrive::Transient(_) if a.sweep => bail!(
            "{}: --sweep needs a steady scene (drive.mode tracks, radius or ratio)",
            scene.origin.file
        ),
        SceneDrive::Steady(_) if a.sweep && (a.duration.is_some() || a.rate.is_some()) => bail!(
            "{}: --sweep records steady states; --duration and --rate apply to a transient run",
            scene.origin.file
        ),
        SceneDrive::Steady(_) if a.sweep => sweep(a, &c, &about),
        SceneDrive::Steady(_) if a.duration.is_none() && a.rate.is_some() => bail!(
            "{}: --rate applies to a transient run; a steady scene runs one with --duration (else it records its steady state)",
            scene.origin.file
        ),
        SceneDrive::Steady(d) if a.duration.is_none() => steady_state(a, &c, d, &about),
        _ => transient(a, &scene, &c, &about),
    }
}

/// The steady state, one lap of its circle and its table.
fn steady_state(a: &Args, c: &Compiled, d: &steady::SteadyDrive, about: &About) -> Result<Outcome> {
    let (st, converged) = match steady::solve(&c.model, d, None) {
        Ok(s) => (s, true),
        Err(SteadyError::NotConverged(n)) => (*n.best, false),
        Err(e) => return Err(e.into()),
    };
    let sol = &st.solution;
    let rec = open(a, about)?;
    let mut r = Recorder::new(rec, &c.model, Timeline::SimTime, about)?;
    r.one_state();
    if let Some(lap) = trail::steady_lap(&c.model, sol, LAP_POINTS) {
        r.steady_lap(&lap)?;
    }
    r.log(sol)?;
    let table = format!(
        "{}\n```text\n{}{}```\n",
        super::steady::describe(d, System::Si),
        output::steady_header(&st),
        output::solution_table(&c.model, sol, System::Si)
    );
    r.note(paths::INFO_STATE, &format!("# Steady state\n\n{table}"))?;
    r.summary(&format!(
        "# {}: steady state\n\n{}\n{}\n{}",
        about.name,
        warnings_section(&noted(&r), None),
        lap_note(sol),
        table
    ))?;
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

/// The opening of a summary: the warnings and flags of what was recorded, one a line
/// with its time (or sweep step) and track, "none" when there are none; then `info`
/// (the step rejections' one line), marked as information.
fn warnings_section(lines: &[String], info: Option<&str>) -> String {
    let mut s = String::from("## Warnings and flags\n\n");
    if lines.is_empty() {
        s.push_str("None.\n");
    }
    for l in lines {
        _ = writeln!(s, "- {l}");
    }
    if let Some(i) = info {
        _ = write!(s, "\nINFO: {i}.\n");
    }
    s
}

/// The warnings of a transient run: the validity flags counted per sample (the
/// start-up instant's first, as `simulate` prints them), then the other warning events
/// with their times and tracks (the flags' own events would repeat the counts).
fn run_warnings(
    r: &Recorder<'_>,
    done: &run::TransientRun,
    start: transient::Start,
    initial: &crate::model::State,
) -> Vec<String> {
    let mut out: Vec<String> = simulate::warning_counts(&done.samples, start, initial)
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .map(str::to_owned)
        .collect();
    out.extend(
        r.warnings()
            .iter()
            .filter(|n| !n.event.is_flag())
            .map(|n| format!("{}: {}", n.at, n.event.text)),
    );
    out
}

/// Every warning event of the recording with its place on the timeline (a steady state
/// or a sweep: the flags raised at each state, the criteria tripped, locked tracks).
fn noted(r: &Recorder<'_>) -> Vec<String> {
    r.warnings()
        .iter()
        .map(|n| format!("{}: {}", n.at, n.event.text))
        .collect()
}

/// Points of a steady lap.
use crate::record::LAP_POINTS;

fn lap_note(sol: &Solution) -> String {
    if sol.yaw_rate.abs() < 1e-9 {
        "Straight running: no lap to draw.\n".into()
    } else {
        format!(
            "One lap of the circle (yellow, {LAP_POINTS} points) takes {:.1} s.\n",
            std::f64::consts::TAU / sol.yaw_rate.abs()
        )
    }
}

fn transient(a: &Args, scene: &Scene, c: &Compiled, about: &About) -> Result<Outcome> {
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
    // A steady scene runs from its steady turn, as `simulate` does.
    let (drive, initial, start) = simulate::transient_drive(c)?;
    let opts = TransientOptions::default();
    // The start of the run is checked before the file exists.
    match Integrator::new(&c.model, &drive, &initial, opts.clone()) {
        Ok(_) => {}
        Err(e @ TransientError::Input(_)) => return Err(e.into()),
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(Outcome::NotConverged);
        }
    }
    let rec = open(a, about)?;
    let mut r = Recorder::new(rec, &c.model, Timeline::SimTime, about)?;
    if let Some(m) = &c.measured {
        r.measured(
            &m.samples.times,
            [&m.samples.left, &m.samples.right],
            &m.path.display().to_string(),
        )?;
    }
    let n = (duration * rate).ceil() as u64 + 1;
    let pb = progress::bar(n, "recording");
    let result = run::transient(
        &mut r,
        &drive,
        &initial,
        duration,
        1.0 / rate,
        &opts,
        || pb.inc(1),
    );
    pb.finish_and_clear();
    let done = match result {
        Ok(done) => done,
        Err(RunError::Record(e)) => return Err(e.into()),
        Err(RunError::Transient(e)) => return Err(e.into()),
    };
    let sampled = super::uncertain::Sampling {
        samples: a.samples,
        seed: a.seed,
    };
    let mut band_text = String::new();
    if let Some(n) = sampled.samples(c, &scene.origin.file)? {
        let b =
            super::simulate_bands::bands(c, &done.samples, n, a.seed, duration, 1.0 / rate, &opts)?;
        log_bands(&r, &b)?;
        band_text = format!("\n```text\n{}```\n", b.text(c, System::Si));
    }
    let summary = transient::summary(&done.samples, c.model.options.gravity, start);
    let warnings = run_warnings(&r, &done, start, &initial);
    let mut text = format!(
        "# {}: transient run\n\n{}\n{} s at {rate} Hz, {}: {} samples, {} integrator steps, {} rejected.\n\n```text\n{}```\n",
        about.name,
        warnings_section(&warnings, done.rejections().as_deref()),
        duration,
        start.describe(&initial),
        done.samples.len(),
        done.steps,
        done.rejected,
        simulate::summary_table(&summary, done.samples.last(), System::Si),
    );
    if let Some(e) = &done.error {
        _ = write!(text, "\n**Stopped early:** {e}\n");
    }
    text.push_str(&band_text);
    _ = write!(text, "\n{}\n", r.plot_ranges_note());
    r.summary(&text)?;
    let steps = r.finish()?;
    let outcome = if let Some(e) = &done.error {
        eprintln!("error: {e}; the recording holds the steps before it");
        Outcome::NotConverged
    } else {
        Outcome::Done
    };
    outln!(
        "{}: {steps} steps of a transient run at {rate} Hz ({})",
        a.output.display(),
        file_size(&a.output)
    );
    Ok(outcome)
}

/// The plotted bands: the series, its plot and the factor to the plot's unit.
const BANDS: [(&str, &str, f64); 7] = [
    ("speed", "plots/speed", 1.0),
    ("yaw_rate", "plots/yaw_rate", 180.0 / std::f64::consts::PI),
    ("lateral_accel_g", "plots/lateral_accel", 1.0),
    ("side_slip", "plots/side_slip", 180.0 / std::f64::consts::PI),
    ("psi", "plots/heading", 180.0 / std::f64::consts::PI),
    ("radius", "plots/radius", 1.0),
    ("power_total", "plots/power/total", 1e-3),
];

/// A band's 5/50/95 % points per output time, SI.
type BandPoints = Vec<Option<[f64; 3]>>;

/// Logs the bands of `record --samples` beside the point run's series.
fn log_bands(r: &Recorder<'_>, b: &super::simulate_bands::Bands) -> Result<()> {
    let points: Vec<(&'static str, &'static str, f64, BandPoints)> = BANDS
        .iter()
        .filter_map(|(name, plot, factor)| {
            let s = b.series(name)?;
            let p = s.iter().map(|x| x.map(|x| [x.p05, x.p50, x.p95])).collect();
            Some((*name, *plot, *factor, p))
        })
        .collect();
    let bands: Vec<record::Band<'_>> = points
        .iter()
        .map(|(name, plot, factor, p)| record::Band {
            plot,
            name,
            factor: *factor,
            points: p,
        })
        .collect();
    r.bands(b.times(), &bands, b.paths())?;
    Ok(())
}

fn sweep(a: &Args, c: &Compiled, about: &About) -> Result<Outcome> {
    let SceneDrive::Steady(d) = &c.drive else {
        bail!("not a steady scene");
    };
    let sweep = run::sweep_of(d)?;
    let opts = LimitOptions::default();
    // The search runs before the file exists: a turn with no steady state leaves none.
    let limit = run::speed_limit(&c.model, sweep, &opts)?;
    let rec = open(a, about)?;
    let mut r = Recorder::new(rec, &c.model, Timeline::SweepStep, about)?;
    let text = limit_text(&c.model, &limit);
    r.note(paths::INFO_LIMIT, &text)?;
    let pb = progress::bar(0, "recording the sweep");
    run::record_sweep(&mut r, sweep, &limit, &opts, || pb.inc(1))?;
    pb.finish_and_clear();
    r.summary(&format!(
        "# {}: speed-limit sweep\n\n{}\nOne step per speed (the timeline `sweep_step`; the speed of each step is the speed plot), from {} m/s by {} m/s up to the limit, then each further criterion that tripped in the last speed step (diamonds in the speed plot). Red lines: the available power (power plot) and the front of the contact L/2 (pivot plot).\n\n{text}",
        about.name,
        warnings_section(&noted(&r), None),
        opts.start_speed,
        opts.speed_step
    ))?;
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

/// The speed limit with every criterion that tripped and the power at the limit.
fn limit_text(model: &Model, limit: &crate::model::limits::SpeedLimit) -> String {
    let sol = &limit.state.solution;
    let mut s = format!(
        "## Speed limit {:.3} m/s ({}), governed by {}\n\n",
        limit.speed,
        show(limit.speed, Dimension::Speed, System::Us),
        limit.governing.name()
    );
    s.push_str("| criterion | tripped at (m/s) |\n|---|---|\n");
    for (cr, v) in &limit.tripped {
        _ = writeln!(s, "| {} | {v:.3} |", cr.name());
    }
    _ = write!(
        s,
        "\nAt the limit: PT = {:.1} kW of Pav = {:.1} kW available; radius {}; {} steady solves.\n",
        1e-3 * sol.power_total(),
        1e-3 * model.vehicle.sprocket_power,
        sol.radius()
            .map_or_else(|| "- (straight)".into(), |r| format!("{r:.2} m")),
        limit.solves
    );
    s
}
