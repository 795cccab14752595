//! `tracksteer steady`: one steady state.

use crate::model::Turn;
use crate::model::steady::{self, SteadyDrive, SteadyError};
use crate::scene::error::ErrorKind;
use crate::scene::{Compiled, Scene};
use crate::units::{Dimension, System};
use anyhow::{Result, bail};
use serde_json::{Map, Value, json};

use super::Outcome;
use super::args::{self, Common, Format};
use super::inputs::Inputs;
use super::output;
use super::uncertain::{self, SteadyBandsOut as _};

/// Options of `steady`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    #[command(flatten)]
    pub common: Common,
    #[command(flatten)]
    pub sampling: uncertain::Sampling,
    /// Track speeds VL,VR (e.g. "5 m/s,4 m/s" or 16ft/s,13ft/s; plain numbers m/s).
    #[arg(long, allow_hyphen_values = true, value_name = "VL,VR", conflicts_with_all = ["radius", "ratio"])]
    pub tracks: Option<String>,
    /// Radius of the CG path (e.g. 64ft); with --speed and --turn.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "R",
        conflicts_with = "ratio"
    )]
    pub radius: Option<String>,
    /// Steering ratio V_outer / V_inner (>= 1); with --speed and --turn.
    #[arg(long, allow_hyphen_values = true, value_name = "E")]
    pub ratio: Option<String>,
    /// Speed of the CG (e.g. "8 m/s"); default: the scene's drive.speed.
    #[arg(long, allow_hyphen_values = true, value_name = "V")]
    pub speed: Option<String>,
    /// Turn direction, left or right; default: the scene's drive.turn.
    #[arg(long, value_name = "left|right")]
    pub turn: Option<String>,
}

/// The scene's speed and turn, for radius/ratio drives that give only one of them.
fn scene_speed_turn(c: &Compiled) -> (Option<f64>, Option<Turn>) {
    match c.drive.steady() {
        Some(SteadyDrive::Radius { speed, turn, .. } | SteadyDrive::Ratio { speed, turn, .. }) => {
            (Some(*speed), Some(*turn))
        }
        _ => (None, None),
    }
}

/// The drive from the options, defaulting to the scene's.
pub fn drive(a: &Args, scene: &Scene, c: &Compiled) -> Result<SteadyDrive> {
    let (scene_speed, scene_turn) = scene_speed_turn(c);
    let speed = || -> Result<f64> {
        match &a.speed {
            Some(s) => args::quantity("--speed", s, Dimension::Speed),
            None => scene_speed.ok_or_else(|| {
                anyhow::anyhow!("--speed is needed (the scene's drive has no speed)")
            }),
        }
    };
    let turn = || -> Result<Turn> {
        match &a.turn {
            Some(t) => args::turn(t),
            None => scene_turn.ok_or_else(|| {
                anyhow::anyhow!("--turn left|right is needed (the scene's drive has no turn)")
            }),
        }
    };
    let d = if let Some(t) = &a.tracks {
        let v = args::quantities("--tracks", t, Dimension::Speed)?;
        let [left, right] = v.as_slice() else {
            bail!("--tracks {t}: expected two speeds VL,VR");
        };
        SteadyDrive::Tracks {
            left: *left,
            right: *right,
        }
    } else if let Some(r) = &a.radius {
        SteadyDrive::Radius {
            radius: args::quantity("--radius", r, Dimension::Length)?,
            speed: speed()?,
            turn: turn()?,
        }
    } else if let Some(e) = &a.ratio {
        SteadyDrive::Ratio {
            ratio: args::quantity("--ratio", e, Dimension::Dimensionless)?,
            speed: speed()?,
            turn: turn()?,
        }
    } else {
        let Some(mut d) = c.drive.steady().copied() else {
            return Err(scene
                .error(
                    "drive.mode",
                    ErrorKind::Drive,
                    format!(
                        "\"{}\" is a transient drive; give --tracks, --radius or --ratio, or use `simulate`",
                        scene.spec.drive.mode.as_str()
                    ),
                )
                .into());
        };
        if a.speed.is_some() || a.turn.is_some() {
            match &mut d {
                SteadyDrive::Radius {
                    speed: s, turn: t, ..
                }
                | SteadyDrive::Ratio {
                    speed: s, turn: t, ..
                } => {
                    *s = speed()?;
                    *t = turn()?;
                }
                SteadyDrive::Tracks { .. } => {
                    bail!("--speed and --turn go with --radius or --ratio")
                }
            }
        }
        d
    };
    // The radius range first, so that a radius from `--radius` is refused by that name.
    if let SteadyDrive::Radius { radius, .. } = d {
        let from = if a.radius.is_some() {
            "--radius"
        } else {
            "drive.radius"
        };
        crate::model::limits::check_radius(&c.model, radius)
            .map_err(|e| anyhow::anyhow!("{from}: {e}"))?;
    }
    d.validate()?;
    Ok(d)
}

/// How the drive reads in a header.
pub fn describe(d: &SteadyDrive, sys: System) -> String {
    use output::quantity as q;
    match *d {
        SteadyDrive::Tracks { left, right } => format!(
            "track speeds: left {}, right {}",
            q(left, Dimension::Speed, sys),
            q(right, Dimension::Speed, sys)
        ),
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => format!(
            "radius {} at {}, turning {}",
            q(radius, Dimension::Length, sys),
            q(speed, Dimension::Speed, sys),
            turn.as_str()
        ),
        SteadyDrive::Ratio { ratio, speed, turn } => format!(
            "steering ratio {} at {}, turning {}",
            output::sig(ratio),
            q(speed, Dimension::Speed, sys),
            turn.as_str()
        ),
    }
}

/// The drive as JSON.
pub fn drive_json(d: &SteadyDrive) -> Value {
    match *d {
        SteadyDrive::Tracks { left, right } => {
            json!({"mode": "tracks", "left": left, "right": right})
        }
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => {
            json!({"mode": "radius", "radius": radius, "speed": speed, "turn": turn.as_str()})
        }
        SteadyDrive::Ratio { ratio, speed, turn } => {
            json!({"mode": "ratio", "ratio": ratio, "speed": speed, "turn": turn.as_str()})
        }
    }
}

/// What `steady` found on a loaded scene, before it is printed.
pub struct Report {
    /// The drive solved for.
    pub drive: SteadyDrive,
    /// The state found (the best state when Newton failed).
    pub steady: crate::model::steady::Steady,
    /// Whether it converged.
    pub outcome: Outcome,
    /// The `--samples` statistics, if asked for.
    pub bands: Option<crate::uncertainty::steady::SteadyBands>,
}

/// `steady` on the scene `scene` compiled to `c`, without printing: the drive from the
/// options, the solve and the `--samples` bands.
///
/// # Errors
/// Bad options or a drive out of range (the CLI's exit 2); a drive with no steady state.
pub fn compute(a: &Args, scene: &Scene, c: &Compiled) -> Result<Report> {
    let d = drive(a, scene, c)?;
    let (st, outcome) = match steady::solve(&c.model, &d, None) {
        Ok(st) => (st, Outcome::Done),
        Err(SteadyError::NotConverged(n)) => (*n.best, Outcome::NotConverged),
        Err(
            e @ (SteadyError::Drive(_) | SteadyError::BeyondBranch(_) | SteadyError::Ground(_)),
        ) => {
            return Err(e.into());
        }
    };
    let bands = a
        .sampling
        .samples(c, &scene.origin.file)?
        .map(|n| uncertain::steady_bands(c, &d, &st, n, a.sampling.seed));
    Ok(Report {
        drive: d,
        steady: st,
        outcome,
        bands,
    })
}

/// The fields of the object `steady --json` prints for `report` (SI), without its
/// `inputs`: the state, the scene's name, the drive and the bands.
pub fn fields(report: &Report, scene: &Scene, c: &Compiled, out: &mut dyn output::Fields) {
    output::steady_fields(&c.model, &report.steady, out);
    out.text("scene", &scene.spec.name);
    out.json("drive", drive_json(&report.drive));
    if let Some(b) = &report.bands {
        out.json("uncertainty", b.json(c));
    }
}

/// The object `steady --json` prints for `report` (SI), without its `inputs`
/// ([`fields`]).
#[must_use]
pub fn state_json(report: &Report, scene: &Scene, c: &Compiled) -> Map<String, Value> {
    let mut m = Map::new();
    fields(report, scene, c, &mut output::JsonFields(&mut m));
    m
}

/// The object `steady --json` prints for `report` (SI), its `inputs` from `scene`, `c` and
/// the `--set` arguments `overrides`.
#[must_use]
pub fn json(report: &Report, scene: &Scene, c: &Compiled, overrides: &[String]) -> Value {
    let mut m = state_json(report, scene, c);
    let inputs = Inputs {
        scene,
        model: &c.model,
        overrides,
        drive: drive_json(&report.drive),
    };
    m.insert("inputs".into(), inputs.json());
    Value::Object(m)
}

pub fn run(a: &Args) -> Result<Outcome> {
    let (scene, c) = a.common.load()?;
    let report = compute(a, &scene, &c)?;
    let (d, st, bands) = (&report.drive, &report.steady, &report.bands);
    let inputs = Inputs {
        scene: &scene,
        model: &c.model,
        overrides: &a.common.set,
        drive: drive_json(d),
    };
    match a.common.format() {
        Format::Json => {
            let v = json(&report, &scene, &c, &a.common.set);
            outln!("{}", output::json_text(&v)?);
        }
        Format::Csv => {
            let mut m = output::steady_json(&c.model, st);
            if let Some(b) = bands {
                m.insert("uncertainty".into(), b.json(&c));
            }
            let body = output::csv(
                &[Value::Object(m)],
                &["converged", "iterations", "residual"],
            )?;
            out!("{}{body}", inputs.csv_comment()?);
        }
        Format::Human(sys) => {
            out!("{}", inputs.header(sys));
            outln!("steady state, {}", describe(d, sys));
            out!("{}", output::steady_header(st));
            outln!();
            out!("{}", output::solution_table(&c.model, &st.solution, sys));
            out!("{}", output::warnings_text(&st.solution.warnings));
            if let Some(b) = bands {
                outln!();
                out!("{}", b.text(&c, sys));
            }
        }
    }
    Ok(report.outcome)
}
