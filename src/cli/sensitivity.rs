//! `tracksteer sensitivity`: which doubts matter. First-order and total Sobol indices of
//! one output over the scene's `[uncertainty]` (Saltelli design, bootstrap 95 %
//! intervals), and the one-at-a-time tornado; `--plot` writes the tornado as PNG.

use std::path::PathBuf;

use crate::model::limits::{self, LimitOptions};
use crate::model::registry;
use crate::model::steady::{self, SteadyDrive};
use crate::model::{Model, Turn};
use crate::scene::SceneDrive;
use crate::uncertainty::Failure;
use crate::uncertainty::sobol::{self, Bar};
use crate::units::{Dimension, System};
use anyhow::{Result, bail};
use serde_json::{Value, json};

use super::Outcome;
use super::args::{self, Common, Format};
use super::output::{self, show, sig};
use super::uncertain::{self, OUTPUTS};
use super::{progress, tornado_plot};

/// Options of `sensitivity`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub common: Common,
    /// The speed limit on this radius (e.g. 64ft); default: the scene's radius drive.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "R",
        conflicts_with = "tracks"
    )]
    pub radius: Option<String>,
    /// The steady state at track speeds VL,VR instead (e.g. "5 m/s,4 m/s").
    #[arg(long, allow_hyphen_values = true, value_name = "VL,VR")]
    pub tracks: Option<String>,
    /// Turn direction of the speed limit, left or right; default: the scene's, else right.
    #[arg(long, value_name = "left|right")]
    pub turn: Option<String>,
    /// The output: `speed_limit` (the default on a radius), or a key of `steady --json`
    /// (`radius`, the default of a steady state; `yaw_rate`, `power_total`, ...; of the
    /// state at the limit on a radius).
    #[arg(long, value_name = "KEY")]
    pub output: Option<String>,
    /// Rows N of the Saltelli design (N (k + 2) evaluations for k parameters).
    #[arg(long, value_name = "N", default_value_t = 256)]
    pub samples: usize,
    /// Seed of the design and of the bootstrap.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Bootstrap resamples of the rows for the 95 % intervals.
    #[arg(long, value_name = "B", default_value_t = 500)]
    pub bootstrap: usize,
    /// Write the tornado as PNG to this file.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

/// What is evaluated.
enum Study {
    /// The speed limit on a radius, m.
    Limit { radius: f64, turn: Turn },
    /// A steady state.
    Steady(SteadyDrive),
}

/// The output and how to show it.
struct Quantity {
    key: String,
    /// `None`: the speed limit itself; else the steady output's index in [`OUTPUTS`].
    output: Option<usize>,
}

impl Quantity {
    fn show(&self, x: f64, sys: System) -> String {
        match self.output {
            None => show(x, Dimension::Speed, sys),
            Some(i) => uncertain::show_output(&OUTPUTS[i], x, sys),
        }
    }
    /// The value in the display unit, and the unit, for the plot.
    fn display(&self, x: f64, sys: System) -> (f64, String) {
        let dim = match self.output {
            None => Some(Dimension::Speed),
            Some(i) => OUTPUTS[i].dim,
        };
        match dim {
            Some(d) => (sys.value(x, d), sys.unit(d).to_owned()),
            None => (x, self.output.map_or("", |i| OUTPUTS[i].unit).to_owned()),
        }
    }
}

fn study(a: &Args, c: &crate::scene::Compiled) -> Result<Study> {
    let scene_turn = match c.drive.steady() {
        Some(SteadyDrive::Radius { turn, .. } | SteadyDrive::Ratio { turn, .. }) => Some(*turn),
        _ => None,
    };
    let turn = match &a.turn {
        Some(t) => args::turn(t)?,
        None => scene_turn.unwrap_or(Turn::Right),
    };
    if let Some(t) = &a.tracks {
        let v = args::quantities("--tracks", t, Dimension::Speed)?;
        let [left, right] = v.as_slice() else {
            bail!("--tracks {t}: expected two speeds VL,VR");
        };
        let d = SteadyDrive::Tracks {
            left: *left,
            right: *right,
        };
        d.validate()?;
        return Ok(Study::Steady(d));
    }
    if let Some(r) = &a.radius {
        let radius = args::quantity("--radius", r, Dimension::Length)?;
        if !(radius.is_finite() && radius > 0.0) {
            bail!("--radius {r}: must be a length > 0");
        }
        return Ok(Study::Limit { radius, turn });
    }
    match &c.drive {
        SceneDrive::Steady(SteadyDrive::Radius { radius, .. }) => Ok(Study::Limit {
            radius: *radius,
            turn,
        }),
        SceneDrive::Steady(d) => Ok(Study::Steady(*d)),
        SceneDrive::Transient(_) => {
            bail!(
                "the scene's drive is transient; give --radius R (a speed limit) or --tracks VL,VR"
            )
        }
    }
}

fn quantity(a: &Args, s: &Study) -> Result<Quantity> {
    let default = match s {
        Study::Limit { .. } => "speed_limit",
        Study::Steady(_) => "radius",
    };
    let key = a.output.clone().unwrap_or_else(|| default.to_owned());
    if key == "speed_limit" {
        if matches!(s, Study::Steady(_)) {
            bail!("--output speed_limit needs a radius (--radius R); a steady state has none");
        }
        return Ok(Quantity { key, output: None });
    }
    let Some(i) = OUTPUTS.iter().position(|o| o.key == key) else {
        let keys: Vec<&str> = std::iter::once("speed_limit")
            .chain(OUTPUTS.iter().map(|o| o.key))
            .collect();
        bail!(
            "--output {key}: not an output; outputs: {}",
            keys.join(", ")
        )
    };
    Ok(Quantity {
        key,
        output: Some(i),
    })
}

/// The output of one model, or why there is none.
fn evaluate(m: &Model, s: &Study, q: &Quantity) -> Result<f64, Failure> {
    let (model_sol, state) = match s {
        Study::Limit { radius, turn } => {
            match limits::speed_limit(m, *radius, *turn, &LimitOptions::default()) {
                Ok(l) if l.governing == limits::Criterion::SearchBound => {
                    return Err(Failure::SearchBound);
                }
                Ok(l) if l.state.converged => {
                    if q.output.is_none() {
                        return Ok(l.speed);
                    }
                    (m, l.state)
                }
                _ => return Err(Failure::NoSolution),
            }
        }
        Study::Steady(d) => match steady::solve(m, d, None) {
            Ok(st) if st.converged => (m, st),
            _ => return Err(Failure::NoSolution),
        },
    };
    q.output
        .and_then(|i| (OUTPUTS[i].get)(model_sol, &state.solution))
        .filter(|x| x.is_finite())
        .ok_or(Failure::NoSolution)
}

fn failure_text(f: Failure) -> String {
    match f {
        Failure::OutOfRange(k) => format!("{k} out of range"),
        Failure::NoSolution => "no solution".into(),
        Failure::SearchBound => "search bound".into(),
    }
}

/// A parameter's value in display units.
fn param_value(key: &str, v: f64, sys: System) -> String {
    let Some(p) = registry::param(key) else {
        return sig(v);
    };
    let unit = match sys {
        System::Si => p.units.si,
        System::Us => p.units.us,
    };
    let factor = crate::units::unit_factor(unit, p.dimension).unwrap_or(1.0);
    let n = sig(v / factor);
    if unit.is_empty() {
        n
    } else {
        format!("{n} {unit}")
    }
}

pub fn run(a: &Args) -> Result<Outcome> {
    let (scene, c) = a.common.load()?;
    let u = &c.uncertainty;
    if u.entries().is_empty() {
        bail!(
            "{}: sensitivity needs an [uncertainty] section declaring what is uncertain (see docs/scene.md)",
            scene.origin.file
        );
    }
    if !(2..=uncertain::MAX_SAMPLES).contains(&a.samples) {
        bail!(
            "--samples {}: must be in [2, {}]",
            a.samples,
            uncertain::MAX_SAMPLES
        );
    }
    if a.bootstrap > 100_000 {
        bail!("--bootstrap {}: at most 100000", a.bootstrap);
    }
    let s = study(a, &c)?;
    let q = quantity(a, &s)?;
    let base = c.model.parameters();
    let point = evaluate(&c.model, &s, &q).map_err(|f| {
        super::unsolved(format!(
            "the point value of {} has no result ({}); nothing to vary about",
            q.key,
            failure_text(f)
        ))
    })?;
    let k = u.entries().len();
    let pb = progress::bar(a.samples as u64, "sensitivity rows");
    let indices = sobol::sobol(
        u,
        &base,
        a.samples,
        a.seed,
        a.bootstrap,
        |m| evaluate(m, &s, &q),
        &|| pb.inc(1),
    );
    pb.finish_and_clear();
    let indices = indices.map_err(|e| super::unsolved(e.to_string()))?;
    let bars = sobol::tornado(u, &base, |m| evaluate(m, &s, &q));
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&x, &y| {
        indices.indices[y]
            .total
            .total_cmp(&indices.indices[x].total)
    });
    let at = match &s {
        Study::Limit { radius, turn } => {
            json!({"mode": "limit", "radius": radius, "turn": turn.as_str()})
        }
        Study::Steady(d) => super::steady::drive_json(d),
    };
    let sys = match a.common.format() {
        Format::Human(sys) => sys,
        _ => System::Si,
    };
    if let Some(path) = &a.plot {
        plot(path, &scene.spec.name, &s, &q, point, &bars, sys)?;
    }
    // What the indices were computed from (issue 26): the point model as used, the study.
    let inputs = super::inputs::Inputs {
        scene: &scene,
        model: &c.model,
        overrides: &a.common.set,
        drive: json!({
            "mode": "sensitivity",
            "study": at.clone(),
            "output": q.key,
            "samples": a.samples,
            "seed": a.seed,
            "bootstrap": a.bootstrap,
        }),
    };
    let inputs = (inputs.json(), inputs.csv_comment()?, inputs.header(sys));
    let report = Report {
        name: &scene.spec.name,
        study: &s,
        q: &q,
        at,
        point,
        mean: indices.mean,
        std: indices.variance.sqrt(),
        indices: &indices,
        bars: &bars,
        order,
        u,
        inputs,
    };
    print(&report, a)?;
    Ok(Outcome::Done)
}

/// What `sensitivity` found, for printing.
struct Report<'a> {
    name: &'a str,
    study: &'a Study,
    q: &'a Quantity,
    at: Value,
    point: f64,
    mean: f64,
    std: f64,
    indices: &'a sobol::Indices,
    bars: &'a [Bar],
    order: Vec<usize>,
    u: &'a crate::uncertainty::Uncertainty,
    /// The inputs as JSON, as a CSV comment block and as the readable header.
    inputs: (Value, String, String),
}

/// Prints the report in the chosen format.
fn print(r: &Report<'_>, a: &Args) -> Result<()> {
    let (name, q, at, point, mean, std) = (r.name, r.q, &r.at, r.point, r.mean, r.std);
    let (indices, bars, order, u) = (r.indices, r.bars, &r.order, r.u);
    let k = u.entries().len();
    match a.common.format() {
        Format::Json | Format::Csv => {
            let rows: Vec<Value> = order
                .iter()
                .map(|&i| {
                    let ix = &indices.indices[i];
                    json!({
                        "parameter": u.entries()[i].key,
                        "first": output::num(ix.first),
                        "first_ci": [output::num(ix.first_ci[0]), output::num(ix.first_ci[1])],
                        "total": output::num(ix.total),
                        "total_ci": [output::num(ix.total_ci[0]), output::num(ix.total_ci[1])],
                    })
                })
                .collect();
            let out = json!({
                "scene": name,
                "output": q.key,
                "at": at,
                "point": output::num(point),
                "mean": output::num(mean),
                "std": output::num(std),
                "samples": a.samples,
                "seed": a.seed,
                "bootstrap": a.bootstrap,
                "evaluations": a.samples * (k + 2),
                "resampled": indices.resampled,
                "failures": uncertain::failures_json(&indices.failures),
                "correlations_used": false,
                "indices": rows,
                "tornado": bars.iter().map(bar_json).collect::<Vec<_>>(),
                "inputs": r.inputs.0,
            });
            if a.common.format() == Format::Json {
                outln!("{}", output::json_text(&out)?);
            } else {
                out!(
                    "{}{}",
                    r.inputs.1,
                    output::csv(
                        &out["indices"].as_array().cloned().unwrap_or_default(),
                        &["parameter"]
                    )?
                );
            }
        }
        Format::Human(sys) => text(r, a, sys),
    }
    Ok(())
}

/// The readable report.
fn text(r: &Report<'_>, a: &Args, sys: System) {
    let (s, q, point, mean, std) = (r.study, r.q, r.point, r.mean, r.std);
    let (indices, bars, order, u) = (r.indices, r.bars, &r.order, r.u);
    let k = u.entries().len();
    // The header names the scene, its overrides and the figures an engineer checks first.
    out!("{}", r.inputs.2);
    outln!(
        "sensitivity of {} ({}): point value {}; over the base samples mean {}, std {}",
        q.key,
        describe(s, sys),
        q.show(point, sys),
        q.show(mean, sys),
        q.show(std, sys)
    );
    outln!(
        "Sobol indices: N = {} rows x {} = {} evaluations (seed {}), 95 % bootstrap intervals ({} resamples){}",
        a.samples,
        k + 2,
        a.samples * (k + 2),
        a.seed,
        a.bootstrap,
        if indices.resampled > 0 {
            format!(
                "; {} rows redrawn after {} failed evaluations",
                indices.resampled,
                indices.failures.total()
            )
        } else {
            String::new()
        }
    );
    if !u.correlations().is_empty() {
        outln!(
            "  (the parameters are taken as independent here: the scene's correlations are not used)"
        );
    }
    outln!(
        "{:>28} {:>24} {:>24}",
        "parameter",
        "first order S_i",
        "total S_Ti"
    );
    let ci = |x: f64, c: [f64; 2]| format!("{:.3} [{:.3}, {:.3}]", x, c[0], c[1]);
    for &i in order {
        let ix = &indices.indices[i];
        outln!(
            "{:>28} {:>24} {:>24}",
            u.entries()[i].key,
            ci(ix.first, ix.first_ci),
            ci(ix.total, ix.total_ci)
        );
    }
    outln!();
    outln!(
        "tornado (one at a time: -/+ 1 standard deviation, the 5-95 % points of bounded distributions):"
    );
    outln!(
        "{:>28} {:>13} {:>13} {:>14} {:>14} {:>12}",
        "parameter",
        "low",
        "high",
        "output at low",
        "at high",
        "swing"
    );
    for b in bars {
        let o = |r: &Result<f64, Failure>| {
            r.as_ref()
                .map_or_else(|f| failure_text(*f), |x| q.show(*x, sys))
        };
        outln!(
            "{:>28} {:>13} {:>13} {:>14} {:>14} {:>12}",
            b.key,
            param_value(b.key, b.values[0], sys),
            param_value(b.key, b.values[1], sys),
            o(&b.outputs[0]),
            o(&b.outputs[1]),
            q.show(b.swing(), sys)
        );
    }
}

/// Writes the tornado PNG.
fn plot(
    path: &std::path::Path,
    name: &str,
    s: &Study,
    q: &Quantity,
    point: f64,
    bars: &[Bar],
    sys: System,
) -> Result<()> {
    let (pv, unit) = q.display(point, sys);
    let plot_bars: Vec<tornado_plot::TornadoBar> = bars
        .iter()
        .map(|b| tornado_plot::TornadoBar {
            label: format!(
                "{} {} .. {}",
                b.key,
                param_value(b.key, b.values[0], sys),
                param_value(b.key, b.values[1], sys)
            ),
            low: b.outputs[0].ok().map(|x| q.display(x, sys).0),
            high: b.outputs[1].ok().map(|x| q.display(x, sys).0),
        })
        .collect();
    let title = format!("{}: {} ({})", name, q.key, describe(s, sys));
    let x_label = if unit.is_empty() {
        q.key.clone()
    } else {
        format!("{} ({unit})", q.key)
    };
    tornado_plot::draw(path, &title, &x_label, pv, &plot_bars)?;
    Ok(())
}

fn describe(s: &Study, sys: System) -> String {
    match s {
        Study::Limit { radius, turn } => format!(
            "speed limit on {} turning {}",
            show(*radius, Dimension::Length, sys),
            turn.as_str()
        ),
        Study::Steady(d) => super::steady::describe(d, sys),
    }
}

fn bar_json(b: &Bar) -> Value {
    let side = |r: &Result<f64, Failure>| match r {
        Ok(x) => json!({"output": output::num(*x)}),
        Err(f) => json!({"failed": f.kind()}),
    };
    json!({
        "parameter": b.key,
        "low": output::num(b.values[0]),
        "high": output::num(b.values[1]),
        "at_low": side(&b.outputs[0]),
        "at_high": side(&b.outputs[1]),
        "swing": output::num(b.swing()),
    })
}
