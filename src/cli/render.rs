//! `tracksteer render`: one frame of the 3D view to PNG, without a window or display.

use std::path::{Path, PathBuf};

use crate::app::sim::{DEFAULT_SCENE, DEFAULT_SCENE_PATH};
use crate::model::steady;
use crate::model::transient::{self, TransientError, TransientOptions};
use crate::overlay::labels::{self, Annotations};
use crate::overlay::trail;
use crate::overlay::{Look, VehicleOverlay};
use crate::render::annotate::Layer;
use crate::render::{self, Focus, Framing, HullStyle, Offscreen, Show, Theme};
use crate::scene::{Scene, SceneDrive};
use crate::units::Dimension;
use crate::units::System;
use anyhow::{Context, Result, bail};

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
    /// Leave out the labels, legend, colour bar and caption (the plain scene).
    #[arg(long)]
    pub bare: bool,
    /// An inset of the vehicle: auto (when the camera leaves the vehicle under 15 % of the
    /// image's height, as "--frame turn" on a large radius does, in the top-right corner)
    /// or off.
    #[arg(long, default_value = "auto", value_parser = ["auto", "off"])]
    pub inset: String,
    /// Units of the labels, legend and caption: si or us.
    #[arg(long, default_value = "si")]
    pub units: String,
    /// Top view only: the vehicle's heading up the image instead of world +y.
    #[arg(long)]
    pub heading_up: bool,
    /// What the camera frames: vehicle (about half the view) or turn (the turn centre
    /// and the CG's circle too).
    #[arg(long, default_value = "vehicle")]
    pub frame: String,
    /// Show one overlay alone: slip, shear, normal_stress, centres or resultants.
    #[arg(long)]
    pub focus: Option<String>,
    /// Colours: dark (the screen's) or light (a light ground and sky, for slides and print).
    #[arg(long, default_value = "dark")]
    pub theme: String,
    /// The hull: ghost (translucent), solid or hidden.
    #[arg(long, default_value = "ghost")]
    pub hull: String,
}

/// The theme and hull style asked for.
fn looks(a: &Args) -> Result<(Theme, HullStyle)> {
    let theme = Theme::ALL
        .into_iter()
        .find(|t| t.name() == a.theme.trim())
        .with_context(|| format!("--theme {}: expected dark or light", a.theme))?;
    let hull = HullStyle::ALL
        .into_iter()
        .find(|h| h.name() == a.hull.trim())
        .with_context(|| format!("--hull {}: expected ghost, solid or hidden", a.hull))?;
    Ok((theme, hull))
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

/// The caption of the inset of the vehicle.
pub const INSET_CAPTION: &str = "the vehicle, enlarged";

/// Draws `sol` of model `m` (with the CG's path `path`) as the options ask and writes it.
fn draw(
    a: &Args,
    m: &crate::model::Model,
    sol: &crate::model::Solution,
    path: &[[f64; 3]],
    top: bool,
) -> Result<()> {
    let (w, h) = size(&a.size)?;
    let (units, framing, focus) = choices(a)?;
    let (theme, hull) = looks(a)?;
    let look = Look::for_model(m);
    let show = Show {
        resultants: a.resultants,
        annotations: !a.bare,
        focus,
        units,
        theme,
        hull,
        ..Show::default()
    };
    let list = render::frame(m, &look, sol, path, &show);
    let aspect = w as f32 / h as f32;
    let camera = render::framed_camera(m, &look, sol, top, a.heading_up, aspect, framing);
    let v = VehicleOverlay::new(m, &look, sol);
    let ann = Annotations::new(m, sol, &v, units);
    let name = a
        .scene
        .as_deref()
        .unwrap_or_else(|| Path::new(DEFAULT_SCENE_PATH))
        .file_stem()
        .map_or_else(|| "scene".to_owned(), |s| s.to_string_lossy().into_owned());
    let cap = labels::caption(&name, m, sol, units);
    let layer = Layer {
        annotations: &ann,
        look: &look,
        show: &show,
        caption: Some(&cap),
        inset: false,
    };
    let inset_layer = Layer {
        caption: Some(INSET_CAPTION),
        inset: true,
        ..layer
    };
    let mut gpu = Offscreen::new().context("cannot render here")?;
    let image = if a.inset == "off" {
        gpu.render_figure(&list, &camera, w, h, (!a.bare).then_some(&layer))?
    } else {
        gpu.render_figure_with_inset(
            &list,
            &camera,
            w,
            h,
            (!a.bare).then_some(&layer),
            &v,
            (!a.bare).then_some(&inset_layer),
            theme,
        )?
    };
    image
        .write_png(&a.output)
        .with_context(|| format!("cannot write {}", a.output.display()))?;
    outln!(
        "wrote {} ({w}x{h}, t = {:.2} s, {})",
        a.output.display(),
        sol.time,
        gpu.gpu.describe()
    );
    Ok(())
}

/// The units, framing and focus asked for.
fn choices(a: &Args) -> Result<(System, Framing, Option<Focus>)> {
    let units = match a.units.trim() {
        "si" | "SI" => System::Si,
        "us" | "US" => System::Us,
        other => bail!("--units {other}: expected si or us"),
    };
    let framing = match a.frame.trim() {
        "vehicle" => Framing::Vehicle,
        "turn" => Framing::Turn,
        other => bail!("--frame {other}: expected vehicle or turn"),
    };
    let focus = match a.focus.as_deref().map(str::trim) {
        None => None,
        Some("slip") => Some(Focus::Slip),
        Some("shear") => Some(Focus::Shear),
        Some("normal_stress") => Some(Focus::NormalStress),
        Some("centres") => Some(Focus::Centres),
        Some("resultants") => Some(Focus::Resultants),
        Some(f) => bail!("--focus {f}: expected slip, shear, normal_stress, centres or resultants"),
    };
    Ok((units, framing, focus))
}

/// Renders the scene's frame.
pub fn run(a: &Args) -> Result<Outcome> {
    // Bad options are refused before the solve.
    size(&a.size)?;
    let top = match a.camera.trim() {
        "orbit" => false,
        "top" => true,
        other => bail!("--camera {other}: expected orbit or top"),
    };
    choices(a)?;
    looks(a)?;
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
            let (drive, initial, _) =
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
    draw(a, m, &sol, &path, top)?;
    Ok(outcome)
}
