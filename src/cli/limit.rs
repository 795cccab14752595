//! `tracksteer limit`: the speed limit on radii (or steering ratios) and what governs it.

use crate::model::limits::{self, Criterion, LimitError, LimitOptions, SpeedLimit};
use crate::model::steady::SteadyDrive;
use crate::model::{Model, Side, Turn};
use crate::scene::{Compiled, Scene};
use crate::units::{Dimension, System};
use anyhow::{Result, bail};
use serde_json::{Value, json};
use std::fmt::Write as _;

use super::Outcome;
use super::args::{self, Common, Format};
use super::inputs::Inputs;
use super::output::{self, show, sig};
use super::progress;
use super::uncertain::{self, LimitBand};

/// Options of `limit`.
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
    /// Radii, comma-separated (e.g. 34ft,64ft,83ft); default: the scene's run.radii, else
    /// its drive.radius.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "R1,R2,...",
        conflicts_with = "ratio"
    )]
    pub radius: Option<String>,
    /// Steering ratios instead of radii, comma-separated (the radius is then an output).
    #[arg(long, allow_hyphen_values = true, value_name = "E1,E2,...")]
    pub ratio: Option<String>,
    /// Turn direction, left or right; default: the scene's drive.turn, else right.
    #[arg(long, value_name = "left|right")]
    pub turn: Option<String>,
    /// Power available at the sprockets (e.g. "120 kW"); default: vehicle.sprocket_power.
    #[arg(long, allow_hyphen_values = true, value_name = "P")]
    pub power: Option<String>,
    /// First speed of the search (default 1 m/s).
    #[arg(long, allow_hyphen_values = true, value_name = "V")]
    pub start_speed: Option<String>,
    /// Speed step of the search (default 0.5 m/s).
    #[arg(long, allow_hyphen_values = true, value_name = "V")]
    pub step: Option<String>,
    /// Highest speed searched (default 40 m/s).
    #[arg(long, allow_hyphen_values = true, value_name = "V")]
    pub max_speed: Option<String>,
    /// Elasticity |d ln q / d ln v| at which criteria (a) slip jump and (c) radius jump
    /// trip (default 10; docs/model.md section 9).
    #[arg(long, allow_hyphen_values = true, value_name = "E")]
    pub elasticity_limit: Option<f64>,
}

fn options(a: &Args) -> Result<LimitOptions> {
    let mut o = LimitOptions::default();
    if let Some(v) = &a.start_speed {
        o.start_speed = args::quantity("--start-speed", v, Dimension::Speed)?;
    }
    if let Some(v) = &a.step {
        o.speed_step = args::quantity("--step", v, Dimension::Speed)?;
    }
    if let Some(v) = &a.max_speed {
        o.max_speed = args::quantity("--max-speed", v, Dimension::Speed)?;
    }
    if let Some(p) = &a.power {
        o.power = Some(args::quantity("--power", p, Dimension::Power)?);
    }
    if let Some(f) = a.elasticity_limit {
        o.elasticity_limit = f;
    }
    check_options(&o)?;
    Ok(o)
}

/// Most speeds one search may step through ((max - start) / step).
const MAX_SEARCH_POINTS: f64 = 1e4;

/// Each search option checked on its own, so that the message names the option.
fn check_options(o: &LimitOptions) -> Result<()> {
    let s = |v: f64| format!("{} m/s", sig(v));
    if !(o.start_speed.is_finite() && o.start_speed > 0.0) {
        bail!("--start-speed {}: must be a speed > 0", s(o.start_speed));
    }
    if !(o.max_speed.is_finite() && o.max_speed > o.start_speed) {
        bail!(
            "--max-speed {}: must be above the start speed ({})",
            s(o.max_speed),
            s(o.start_speed)
        );
    }
    if !(o.speed_step.is_finite() && o.speed_step > 0.0) {
        bail!("--step {}: must be a speed > 0", s(o.speed_step));
    }
    let points = (o.max_speed - o.start_speed) / o.speed_step;
    if points.is_nan() || points > MAX_SEARCH_POINTS {
        bail!(
            "--step {}: {} to {} would take {} steps; at most {}: take a larger --step or a narrower --start-speed/--max-speed",
            s(o.speed_step),
            s(o.start_speed),
            s(o.max_speed),
            sig(points.ceil()),
            sig(MAX_SEARCH_POINTS)
        );
    }
    if let Some(p) = o.power
        && !(p.is_finite() && p > 0.0)
    {
        bail!("--power {} W: must be a power > 0", sig(p));
    }
    if !(o.elasticity_limit.is_finite() && o.elasticity_limit > 1.0) {
        bail!(
            "--elasticity-limit {}: must be a finite number > 1",
            sig(o.elasticity_limit)
        );
    }
    Ok(())
}

/// One row of the table: the swept parameter and the result.
struct Row {
    radius: Option<f64>,
    ratio: Option<f64>,
    result: Result<SpeedLimit, LimitError>,
    band: Option<LimitBand>,
}

/// A criterion with the track it concerns: `slip-jump (left)`.
fn label(c: Criterion) -> String {
    match c {
        Criterion::SlipJump { track } => {
            format!("{} ({})", c.name(), Side::of(track).name())
        }
        other => other.name().to_owned(),
    }
}

/// Builds the head of a row's `uncertainty` object from its failures.
type Head<'a> = &'a dyn Fn(&crate::uncertainty::Failures) -> serde_json::Map<String, Value>;

fn row_json(model: &Model, power: f64, row: &Row, head: Option<Head<'_>>) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("radius_requested".into(), output::opt(row.radius));
    m.insert("ratio_requested".into(), output::opt(row.ratio));
    m.insert("power_available".into(), output::num(power));
    match &row.result {
        Ok(l) => {
            m.insert("converged".into(), json!(l.state.converged));
            m.insert("speed_limit".into(), output::num(l.speed));
            m.insert("governing".into(), json!(l.governing.name()));
            let track = |c: Criterion| match c {
                Criterion::SlipJump { track } => {
                    json!(Side::of(track).name())
                }
                _ => Value::Null,
            };
            m.insert("governing_track".into(), track(l.governing));
            m.insert(
                "governing_is_stability".into(),
                json!(l.governing.is_stability()),
            );
            m.insert(
                "tripped".into(),
                Value::Array(
                    l.tripped
                        .iter()
                        .map(|(c, v)| json!({"criterion": c.name(), "track": track(*c), "speed": output::num(*v)}))
                        .collect(),
                ),
            );
            m.insert("solves".into(), json!(l.solves));
            m.insert(
                "state".into(),
                Value::Object(output::steady_json(model, &l.state)),
            );
        }
        Err(e) => {
            m.insert("converged".into(), json!(false));
            m.insert("speed_limit".into(), Value::Null);
            m.insert("governing".into(), Value::Null);
            m.insert("error".into(), json!(e.to_string()));
            if let LimitError::NoStart { source, .. } = e
                && let Some(best) = source.best()
            {
                m.insert(
                    "state".into(),
                    Value::Object(output::steady_json(model, best)),
                );
            }
        }
    }
    if let Some((b, head)) = row.band.as_ref().zip(head) {
        let mut u = head(&b.failures);
        u.insert(
            "speed_limit".into(),
            b.speed.as_ref().map_or(Value::Null, uncertain::stats_json),
        );
        u.insert("governing".into(), b.governing.0.clone());
        m.insert("uncertainty".into(), Value::Object(u));
    }
    Value::Object(m)
}

/// The flat CSV row (no nested state except its headline numbers).
fn row_csv(model: &Model, power: f64, row: &Row, head: Option<Head<'_>>) -> Value {
    let mut v = row_json(model, power, row, head);
    if let Value::Object(m) = &mut v {
        let state = m.remove("state");
        let tripped = m.remove("tripped");
        let names: Vec<String> = tripped
            .as_ref()
            .and_then(Value::as_array)
            .map(|a| a.iter().filter_map(tripped_word).collect())
            .unwrap_or_default();
        m.insert("tripped".into(), json!(names.join(" ")));
        m.remove("error");
        for k in [
            "radius",
            "steering_ratio",
            "power_total",
            "lateral_accel_g",
            "pivot_offset",
            "warnings",
        ] {
            let x = state
                .as_ref()
                .and_then(|s| s.get(k))
                .cloned()
                .unwrap_or(Value::Null);
            m.insert(k.into(), x);
        }
        for (side, key) in [("left", "speed_left"), ("right", "speed_right")] {
            let x = state
                .as_ref()
                .and_then(|s| s.get("tracks"))
                .and_then(|t| t.get(side))
                .and_then(|t| t.get("speed"))
                .cloned()
                .unwrap_or(Value::Null);
            m.insert(key.into(), x);
        }
    }
    v
}

/// One tripped criterion as a CSV word: `criterion=speed` (m/s), the track after a slash
/// for a slip jump (`slip-jump/left=12.5`).
fn tripped_word(t: &Value) -> Option<String> {
    let name = t.get("criterion").and_then(Value::as_str)?;
    let track = t
        .get("track")
        .and_then(Value::as_str)
        .map(|s| format!("/{s}"))
        .unwrap_or_default();
    let speed = t.get("speed").map_or_else(String::new, Value::to_string);
    Some(format!("{name}{track}={speed}"))
}

/// The search as the `drive` of the inputs (SI).
fn search_json(radii: &[f64], ratios: &[f64], turn: Turn, o: &LimitOptions, power: f64) -> Value {
    json!({
        "mode": if radii.is_empty() { "limit-ratio" } else { "limit-radius" },
        "radii": radii,
        "ratios": ratios,
        "turn": turn.as_str(),
        "power_available": output::num(power),
        "start_speed": output::num(o.start_speed),
        "speed_step": output::num(o.speed_step),
        "max_speed": output::num(o.max_speed),
        "elasticity_limit": output::num(o.elasticity_limit),
        "resolution": output::num(o.resolution),
        "min_speed": output::num(o.min_speed),
    })
}

/// The warning codes of a state, `  [a, b]`, or nothing.
fn warning_codes(sol: &crate::model::Solution) -> String {
    if sol.warnings.is_empty() {
        String::new()
    } else {
        let codes: Vec<&str> = sol
            .warnings
            .iter()
            .map(crate::model::Warning::code)
            .collect();
        format!("  [{}]", codes.join(", "))
    }
}

fn table(model: &Model, power: f64, rows: &[Row], sys: System) -> String {
    use Dimension as D;
    let mut s = format!(
        "{:>10} {:>8} {:>12} {:<16} {:>10} {:>10} {:>8} {:>8} {:>10} {:>12} {:>12}  {}\n",
        "radius",
        "ratio",
        "speed limit",
        "governed by",
        "PT",
        "Ps",
        "Ps/Pav",
        "lat g",
        "pivot",
        "V outer",
        "V inner",
        "also tripped"
    );
    for row in rows {
        match &row.result {
            Ok(l) => {
                let sol = &l.state.solution;
                let o = sol.outer();
                let also: Vec<String> = l
                    .tripped
                    .iter()
                    .filter(|(c, _)| *c != l.governing)
                    .map(|(c, v)| format!("{} at {}", label(*c), show(*v, D::Speed, sys)))
                    .collect();
                _ = writeln!(
                    s,
                    "{:>10} {:>8} {:>12} {:<16} {:>10} {:>10} {:>8} {:>8} {:>10} {:>12} {:>12}  {}{}",
                    sol.radius().map_or("-".into(), |r| show(r, D::Length, sys)),
                    sol.steering_ratio().map_or("-".into(), sig),
                    show(l.speed, D::Speed, sys),
                    label(l.governing),
                    show(sol.power_total(), D::Power, sys),
                    show(sol.sprocket_power_total(), D::Power, sys),
                    sig(sol.sprocket_power_total() / power),
                    sig(sol.lateral_accel_g(model.options.gravity)),
                    sol.centres
                        .map_or("-".into(), |c| show(c.pivot_offset, D::Length, sys)),
                    show(sol.tracks[o].speed, D::Speed, sys),
                    show(sol.tracks[1 - o].speed, D::Speed, sys),
                    if also.is_empty() {
                        String::new()
                    } else {
                        also.join(", ")
                    },
                    if l.state.converged {
                        String::new()
                    } else {
                        "  (NOT CONVERGED)".to_owned()
                    } + &warning_codes(sol),
                );
            }
            Err(e) => {
                let what = row.radius.map_or_else(
                    || format!("ratio {}", row.ratio.map_or("-".into(), sig)),
                    |r| format!("radius {}", show(r, D::Length, sys)),
                );
                _ = writeln!(s, "{what}: no limit found: {e}");
            }
        }
    }
    s
}

/// The band table of the rows' speed limits.
fn band_table(
    u: &crate::uncertainty::Uncertainty,
    base: &crate::model::Parameters,
    n: usize,
    seed: u64,
    rows: &[Row],
    sys: System,
) -> String {
    let bands: Vec<&LimitBand> = rows.iter().filter_map(|r| r.band.as_ref()).collect();
    let all = crate::uncertainty::Failures::sum(bands.iter().map(|b| &b.failures));
    let mut s = uncertain::head_text(u, base, n, seed, &all);
    let h = uncertain::band_header("speed limit at");
    let _ = writeln!(s, "{}  {:>6}  governing", h.trim_end(), "failed");
    for (row, b) in rows.iter().filter_map(|r| r.band.as_ref().map(|b| (r, b))) {
        let name = row.radius.map_or_else(
            || format!("ratio {}", row.ratio.map_or("-".into(), sig)),
            |r| show(r, Dimension::Length, sys),
        );
        let stats = b.speed.as_ref().map_or_else(
            || format!("{name:>22} no sample gave a limit"),
            |st| uncertain::band_row(&name, st, &|x| show(x, Dimension::Speed, sys)),
        );
        let _ = writeln!(s, "{stats}  {:>6}  {}", b.failures.total(), b.governing.1);
    }
    s
}

/// What `limit` found on a loaded scene, before it is printed.
pub struct Report {
    /// The model searched (with `--power` applied).
    model: Model,
    turn: Turn,
    opts: LimitOptions,
    radii: Vec<f64>,
    ratios: Vec<f64>,
    rows: Vec<Row>,
    samples: Option<usize>,
    seed: u64,
    /// The scene's uncertainty as sampled (without the power's under `--power`).
    u: crate::uncertainty::Uncertainty,
    base: crate::model::registry::Parameters,
}

impl Report {
    /// Whether every search converged (and, with `--samples`, every row's band has a
    /// limit): the CLI's exit 0, else 3.
    #[must_use]
    pub fn outcome(&self) -> Outcome {
        let all_ok = self.rows.iter().all(|r| {
            r.result.as_ref().is_ok_and(|l| l.state.converged)
                && r.band.as_ref().is_none_or(|b| b.speed.is_some())
        });
        if all_ok {
            Outcome::Done
        } else {
            Outcome::NotConverged
        }
    }

    fn power(&self) -> f64 {
        self.opts.power.unwrap_or(self.model.vehicle.sprocket_power)
    }

    fn inputs<'a>(&'a self, scene: &'a Scene, overrides: &'a [String]) -> Inputs<'a> {
        Inputs {
            scene,
            model: &self.model,
            overrides,
            drive: search_json(
                &self.radii,
                &self.ratios,
                self.turn,
                &self.opts,
                self.power(),
            ),
        }
    }

    /// Each row's JSON (`limits[i]` of `--json`) or CSV row, with the band's head.
    fn rows_with(&self, row: fn(&Model, f64, &Row, Option<Head<'_>>) -> Value) -> Vec<Value> {
        let n = self.samples.unwrap_or(0);
        let head = |f: &crate::uncertainty::Failures| {
            uncertain::head(&self.u, &self.base, n, self.seed, f)
        };
        let head: Option<Head<'_>> = self.samples.map(|_| &head as Head<'_>);
        self.rows
            .iter()
            .map(|r| row(&self.model, self.power(), r, head))
            .collect()
    }

    /// The object `limit --json` prints (SI), its `inputs` from `scene` and the `--set`
    /// arguments `overrides`.
    #[must_use]
    pub fn json(&self, scene: &Scene, overrides: &[String]) -> Value {
        json!({
            "scene": scene.spec.name,
            "turn": self.turn.as_str(),
            "limits": self.rows_with(row_json),
            "inputs": self.inputs(scene, overrides).json(),
        })
    }
}

/// `limit` on the scene `scene` compiled to `c`, without printing: the searches and their
/// `--samples` bands.
///
/// # Errors
/// Bad options, radii or ratios out of range (the CLI's exit 2).
#[expect(
    clippy::too_many_lines,
    reason = "the command from its options to the bands, one step after the other"
)]
pub fn compute(a: &Args, scene: &Scene, c: &Compiled) -> Result<Report> {
    let mut c = c.clone();
    let opts = options(a)?;
    if let Some(p) = opts.power {
        // The states' power flag compares with the power of the search.
        let vehicle = crate::model::Vehicle {
            sprocket_power: p,
            ..c.model.vehicle.clone()
        };
        c.model = c
            .model
            .with_vehicle(vehicle)
            .map_err(|e| anyhow::anyhow!("--power: {e}"))?;
    }
    let scene_drive = c.drive.steady().copied();
    let turn = match (&a.turn, scene_drive) {
        (Some(t), _) => args::turn(t)?,
        (None, Some(SteadyDrive::Radius { turn, .. } | SteadyDrive::Ratio { turn, .. })) => turn,
        _ => Turn::Right,
    };
    let (radii, ratios): (Vec<f64>, Vec<f64>) = if let Some(r) = &a.ratio {
        (
            Vec::new(),
            args::quantities("--ratio", r, Dimension::Dimensionless)?,
        )
    } else if let Some(r) = &a.radius {
        (
            args::quantities("--radius", r, Dimension::Length)?,
            Vec::new(),
        )
    } else if !c.radii.is_empty() {
        (c.radii.clone(), Vec::new())
    } else if let Some(SteadyDrive::Radius { radius, .. }) = scene_drive {
        (vec![radius], Vec::new())
    } else if let Some(SteadyDrive::Ratio { ratio, .. }) = scene_drive {
        (Vec::new(), vec![ratio])
    } else {
        bail!(
            "{}: give --radius (or --ratio); the scene has no run.radii and no radius drive",
            scene.origin.file
        );
    };
    // Out-of-range radii and ratios are bad input (exit 2), named by where they came from.
    let from = |option: &str| {
        if a.radius.is_some() || a.ratio.is_some() {
            option.to_owned()
        } else {
            format!("{}: [drive] / [run]", scene.origin.file)
        }
    };
    for &r in &radii {
        if let Err(e) = limits::check_radius(&c.model, r) {
            bail!("{}: {e}", from("--radius"));
        }
    }
    for &e in &ratios {
        if let Err(msg) = limits::check_ratio(e) {
            bail!("{}: {msg}", from("--ratio"));
        }
    }
    let n = radii.len() + ratios.len();
    let pb = progress::bar(u64::try_from(n).unwrap_or(0), "speed limits");
    let mut rows = Vec::with_capacity(n);
    for &r in &radii {
        rows.push(Row {
            radius: Some(r),
            ratio: None,
            result: limits::speed_limit(&c.model, r, turn, &opts),
            band: None,
        });
        pb.inc(1);
    }
    for &e in &ratios {
        rows.push(Row {
            radius: None,
            ratio: Some(e),
            result: limits::speed_limit_at_ratio(&c.model, e, turn, &opts),
            band: None,
        });
        pb.inc(1);
    }
    pb.finish_and_clear();
    let samples = a.sampling.samples(&c, &scene.origin.file)?;
    // `--power` fixes the power: its distribution is removed.
    let u = if opts.power.is_some() {
        c.uncertainty.without("vehicle.sprocket_power")
    } else {
        c.uncertainty.clone()
    };
    let base = c.model.parameters();
    if let Some(n) = samples {
        for row in &mut rows {
            let point = row
                .result
                .as_ref()
                .ok()
                .map(|l| (l.speed, l.governing.name()));
            let what = row.radius.map_or_else(
                || format!("ratio {}", row.ratio.map_or("-".into(), sig)),
                |r| format!("radius {}", sig(r)),
            );
            let (radius, ratio) = (row.radius, row.ratio);
            row.band = Some(uncertain::limit_band(
                &u,
                &base,
                n,
                a.sampling.seed,
                &format!("speed limits, {what} m"),
                point,
                |m| {
                    let l = match (radius, ratio) {
                        (Some(r), _) => limits::speed_limit(m, r, turn, &opts),
                        (None, e) => limits::speed_limit_at_ratio(m, e.unwrap_or(1.0), turn, &opts),
                    };
                    crate::uncertainty::limit::sample_limit(l)
                },
            ));
        }
    }
    // Bad options are bad input, not a failure to converge.
    if let Some(Row {
        result: Err(e @ LimitError::Input(_)),
        ..
    }) = rows.first()
    {
        bail!("{e}");
    }
    Ok(Report {
        model: c.model,
        turn,
        opts,
        radii,
        ratios,
        rows,
        samples,
        seed: a.sampling.seed,
        u,
        base,
    })
}

pub fn run(a: &Args) -> Result<Outcome> {
    let (scene, c) = a.common.load()?;
    let report = compute(a, &scene, &c)?;
    let inputs = report.inputs(&scene, &a.common.set);
    match a.common.format() {
        Format::Json => {
            let out = report.json(&scene, &a.common.set);
            outln!("{}", output::json_text(&out)?);
        }
        Format::Csv => {
            let v = report.rows_with(row_csv);
            let body = output::csv(
                &v,
                &[
                    "radius_requested",
                    "ratio_requested",
                    "converged",
                    "speed_limit",
                    "governing",
                ],
            )?;
            out!("{}{body}", inputs.csv_comment()?);
        }
        Format::Human(sys) => {
            let power = report.power();
            out!("{}", inputs.header(sys));
            outln!(
                "speed limits, turning {}, power available {}",
                report.turn.as_str(),
                show(power, Dimension::Power, sys)
            );
            outln!();
            out!("{}", table(&report.model, power, &report.rows, sys));
            if let Some(n) = report.samples {
                outln!();
                out!(
                    "{}",
                    band_table(&report.u, &report.base, n, report.seed, &report.rows, sys)
                );
            }
        }
    }
    Ok(report.outcome())
}
