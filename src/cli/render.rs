//! `tracksteer render`: one frame of the 3D view to PNG, without a window or display.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use tracksteer::app::sim::{DEFAULT_SCENE, DEFAULT_SCENE_PATH};
use tracksteer::model::steady;
use tracksteer::model::transient::{self, TransientError, TransientOptions};
use tracksteer::overlay::Look;
use tracksteer::overlay::trail;
use tracksteer::render::{self, Offscreen, Show};
use tracksteer::scene::{Scene, SceneDrive};
use tracksteer::units::Dimension;

use super::Outcome;
use super::args;

/// Options of `render`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// The scene file (TOML; see scenes/); default: the built-in scenes/m113_redwood_7b.toml.
    pub scene: Option<PathBuf>,
    /// Override a scene value, same syntax as the file (repeatable).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
    /// Output PNG.
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    /// Image size, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1280x720")]
    pub size: String,
    /// Time of the frame in a transient scene (default: the end of the run), e.g. "20 s".
    #[arg(long, allow_hyphen_values = true, value_name = "T")]
    pub time: Option<String>,
    /// Camera: orbit (perspective, behind the vehicle) or top (orthographic, from above).
    #[arg(long, default_value = "orbit")]
    pub camera: String,
    /// Also draw the resultant soil force on each track.
    #[arg(long)]
    pub resultants: bool,
}

fn size(text: &str) -> Result<(u32, u32)> {
    let parse = || -> Option<(u32, u32)> {
        let (w, h) = text.trim().split_once(['x', 'X'])?;
        Some((w.trim().parse().ok()?, h.trim().parse().ok()?))
    };
    match parse() {
        Some((w, h)) if (1..=8192).contains(&w) && (1..=8192).contains(&h) => Ok((w, h)),
        _ => bail!(
            "--size {text}: expected WIDTHxHEIGHT with each side in 1..=8192 px, e.g. 1280x720"
        ),
    }
}

/// Latest `--time` drawn for a transient scene that gives no `drive.duration`, s.
const MAX_TIME_WITHOUT_DURATION: f64 = 3600.0;

/// Renders the scene's frame.
pub fn run(a: &Args) -> Result<Outcome> {
    let (w, h) = size(&a.size)?;
    let top = match a.camera.trim() {
        "orbit" => false,
        "top" => true,
        other => bail!("--camera {other}: expected orbit or top"),
    };
    let scene = match &a.scene {
        Some(path) => Scene::load(path, &a.set)?,
        // The built-in default scene, the sandbox's: it needs no file beside it.
        None => Scene::parse(DEFAULT_SCENE, Path::new(DEFAULT_SCENE_PATH), &a.set)?,
    };
    let c = scene.compile()?;
    let m = &c.model;
    let mut outcome = Outcome::Done;
    let (sol, path) = match &c.drive {
        SceneDrive::Steady(d) => {
            if a.time.is_some() {
                bail!(
                    "--time applies to transient scenes (drive.mode fourier, csv or steps); this scene is steady"
                );
            }
            let st = match steady::solve(m, d, None) {
                Ok(s) => s,
                Err(e) => match e.best() {
                    Some(best) => {
                        eprintln!("warning: {e}; drawing the best state found");
                        outcome = Outcome::NotConverged;
                        best.clone()
                    }
                    None => return Err(e.into()),
                },
            };
            let path = trail::steady_trail(m, &st.solution, 6.0, 80);
            (st.solution, path)
        }
        SceneDrive::Transient(_) => {
            let (drive, initial) =
                super::simulate::transient_drive(&c).with_context(|| scene.origin.file.clone())?;
            let t = match &a.time {
                Some(t) => args::quantity("--time", t, Dimension::Time)?,
                None => c.duration.unwrap_or(10.0),
            };
            if !(t.is_finite() && t >= 0.0) {
                bail!(
                    "--time {}: must be a time >= 0",
                    a.time.as_deref().unwrap_or("")
                );
            }
            let end = c.duration.unwrap_or(MAX_TIME_WITHOUT_DURATION);
            if t > end * (1.0 + 1e-9) {
                bail!(
                    "--time {}: beyond the run, which lasts {} s ({})",
                    a.time.as_deref().unwrap_or(""),
                    super::output::sig(end),
                    if c.duration.is_some() {
                        "drive.duration"
                    } else {
                        "the scene gives no drive.duration; this is the longest time drawn"
                    }
                );
            }
            let mut path = Vec::new();
            let mut last = None;
            transient::simulate_with(
                m,
                &drive,
                &initial,
                t,
                (t / 400.0).max(0.02),
                &TransientOptions::default(),
                |s| {
                    path.push(trail::ground_point(m, s));
                    last = Some(s.clone());
                },
            )
            .map_err(|e| match e {
                TransientError::Input(m) => anyhow::anyhow!("{m}"),
                e => super::unsolved(format!("the transient run failed: {e}")),
            })?;
            (last.context("the run produced no sample")?, path)
        }
    };
    let look = Look::for_model(m);
    let show = Show {
        resultants: a.resultants,
        ..Show::default()
    };
    let draw = render::frame(m, &look, &sol, &path, &show);
    let camera = render::default_camera(m, &look, &sol, top);
    let mut gpu = Offscreen::new().context("cannot render here")?;
    let image = gpu.render(&draw, &camera, w, h)?;
    image
        .write_png(&a.output)
        .with_context(|| format!("cannot write {}", a.output.display()))?;
    outln!(
        "wrote {} ({w}x{h}, t = {:.2} s, {})",
        a.output.display(),
        sol.time,
        gpu.gpu.describe()
    );
    Ok(outcome)
}
