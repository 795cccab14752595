//! `tracksteer ratio-sweep`: turning radius against steering ratio at one speed.

use crate::model::Turn;
use crate::model::limits;
use crate::model::steady::{SteadyDrive, SteadyError};
use crate::units::Dimension;
use anyhow::{Result, bail};
use serde_json::{Value, json};

use super::Outcome;
use super::args::{self, Common, Format};
use super::inputs::Inputs;
use super::output::{self, show, sig};

/// Options of `ratio-sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: Common,
    /// Steering ratios: a range start:stop:step (e.g. 1.1:2.5:0.1) or a list 1.2,1.5,2.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "RATIOS",
        default_value = "1.1:2.5:0.1"
    )]
    pub ratios: String,
    /// Speed of the CG (e.g. "5 m/s"); default: the scene's drive.speed.
    #[arg(long, allow_hyphen_values = true, value_name = "V")]
    pub speed: Option<String>,
    /// Turn direction, left or right; default: the scene's drive.turn, else right.
    #[arg(long, value_name = "left|right")]
    pub turn: Option<String>,
}

#[expect(
    clippy::too_many_lines,
    reason = "the command from reading to writing, one output after the other"
)]
pub fn run(a: &Args) -> Result<Outcome> {
    let (scene, c) = a.common.load()?;
    let ratios = args::list_or_range("--ratios", &a.ratios, Dimension::Dimensionless)?;
    let scene_drive = c.drive.steady().copied();
    let speed = match (&a.speed, scene_drive) {
        (Some(s), _) => args::quantity("--speed", s, Dimension::Speed)?,
        (None, Some(SteadyDrive::Radius { speed, .. } | SteadyDrive::Ratio { speed, .. })) => speed,
        _ => bail!("--speed is needed (the scene's drive has no speed)"),
    };
    let turn = match (&a.turn, scene_drive) {
        (Some(t), _) => args::turn(t)?,
        (None, Some(SteadyDrive::Radius { turn, .. } | SteadyDrive::Ratio { turn, .. })) => turn,
        _ => Turn::Right,
    };
    for &e in &ratios {
        SteadyDrive::Ratio {
            ratio: e,
            speed,
            turn,
        }
        .validate()?;
    }
    // A steady solve takes milliseconds: no progress bar is needed here.
    let sweep = limits::ratio_sweep_branch(&c.model, speed, turn, &ratios);
    let results = &sweep.points;
    let end_json = sweep.end.as_ref().map_or(Value::Null, |e| {
        json!({
            "ratio": output::num(e.parameter),
            "fold": e.fold,
            "reason": if e.fold {
                "the steady turn ceases to exist (the branch folds back): spin-out"
            } else {
                "the branch could not be followed further"
            },
            "state": Value::Object(output::steady_json(&c.model, &e.state)),
        })
    });
    let rows: Vec<Value> = results
        .iter()
        .map(|(ratio, res)| {
            let mut m = serde_json::Map::new();
            m.insert("ratio".into(), output::num(*ratio));
            let st = match res {
                Ok(st) => Some(st),
                Err(SteadyError::NotConverged(n)) => Some(n.best.as_ref()),
                Err(
                    SteadyError::Drive(_) | SteadyError::BeyondBranch(_) | SteadyError::Ground(_),
                ) => None,
            };
            if let Some(st) = st {
                m.extend(output::steady_json(&c.model, st));
            } else {
                m.insert("converged".into(), json!(false));
            }
            if let Err(e @ SteadyError::BeyondBranch(_)) = res {
                m.insert("error".into(), json!(e.to_string()));
            }
            Value::Object(m)
        })
        .collect();
    let all_ok = results.iter().all(|(_, r)| r.is_ok());
    let inputs = Inputs {
        scene: &scene,
        model: &c.model,
        overrides: &a.common.set,
        drive: json!({"mode": "ratio-sweep", "ratios": ratios, "speed": speed, "turn": turn.as_str()}),
    };
    match a.common.format() {
        Format::Json => {
            let out = json!({"scene": scene.spec.name, "speed": speed, "turn": turn.as_str(), "points": rows, "end": end_json, "inputs": inputs.json()});
            outln!("{}", output::json_text(&out)?);
        }
        Format::Csv => {
            // The headline columns only; --json has everything.
            let keys = [
                "ratio",
                "converged",
                "radius",
                "speed",
                "side_slip",
                "pivot_offset",
                "lateral_accel_g",
                "power_total",
                "warnings",
            ];
            let flat: Vec<Value> = rows
                .iter()
                .map(|r| {
                    let mut m = serde_json::Map::new();
                    for k in keys {
                        m.insert(k.into(), r.get(k).cloned().unwrap_or(Value::Null));
                    }
                    for side in ["left", "right"] {
                        let v = r
                            .get("tracks")
                            .and_then(|t| t.get(side))
                            .and_then(|t| t.get("speed"))
                            .cloned();
                        m.insert(format!("speed_{side}"), v.unwrap_or(Value::Null));
                    }
                    Value::Object(m)
                })
                .collect();
            let body = output::csv(&flat, &["ratio", "converged", "radius"])?;
            out!("{}{body}", inputs.csv_comment()?);
        }
        Format::Human(sys) => {
            use Dimension as D;
            out!("{}", inputs.header(sys));
            outln!(
                "radius against steering ratio at {}, turning {}",
                show(speed, D::Speed, sys),
                turn.as_str()
            );
            outln!();
            outln!(
                "{:>8} {:>12} {:>12} {:>12} {:>10} {:>8}",
                "ratio",
                "radius",
                "V outer",
                "V inner",
                "PT",
                "lat g"
            );
            for (ratio, res) in results {
                let (st, flag) = match res {
                    Ok(st) => (Some(st), String::new()),
                    Err(SteadyError::NotConverged(n)) => {
                        (Some(n.best.as_ref()), "NOT CONVERGED".to_owned())
                    }
                    Err(SteadyError::Drive(_) | SteadyError::Ground(_)) => {
                        (None, "out of range".to_owned())
                    }
                    Err(SteadyError::BeyondBranch(_)) => (
                        None,
                        "beyond the end of the branch: no steady turn".to_owned(),
                    ),
                };
                let flag = match st {
                    Some(st) if !st.solution.warnings.is_empty() => {
                        let codes: Vec<&str> = st
                            .solution
                            .warnings
                            .iter()
                            .map(crate::model::Warning::code)
                            .collect();
                        format!("{flag} [{}]", codes.join(", "))
                    }
                    _ => flag,
                };
                let Some(st) = st else {
                    outln!("{:>8} {flag}", sig(*ratio));
                    continue;
                };
                let sol = &st.solution;
                let o = sol.outer();
                outln!(
                    "{:>8} {:>12} {:>12} {:>12} {:>10} {:>8}  {flag}",
                    sig(*ratio),
                    sol.radius().map_or("-".into(), |r| show(r, D::Length, sys)),
                    show(sol.tracks[o].speed, D::Speed, sys),
                    show(sol.tracks[1 - o].speed, D::Speed, sys),
                    show(sol.power_total(), D::Power, sys),
                    sig(sol.lateral_accel_g(c.model.options.gravity)),
                );
            }
            if let Some(e) = &sweep.end {
                let sol = &e.state.solution;
                outln!();
                outln!(
                    "the branch ends at ratio {} ({}), radius {}, PT {}",
                    sig(e.parameter),
                    if e.fold {
                        "a fold: the steady turn ceases to exist, spin-out"
                    } else {
                        "the branch could not be followed further"
                    },
                    sol.radius().map_or("-".into(), |r| show(r, D::Length, sys)),
                    show(sol.power_total(), D::Power, sys),
                );
            }
        }
    }
    Ok(if all_ok {
        Outcome::Done
    } else {
        Outcome::NotConverged
    })
}
