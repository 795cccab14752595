//! Steady states as JSON (SI), CSV (SI) and readable tables (SI or US units).

use crate::model::steady::Steady;
use crate::model::{Model, Side, Solution, TrackSolution, Warning};
use crate::units::{Dimension, System, tidy_number};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;

/// A number for JSON: `null` when not finite (never NaN).
pub fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::String(NON_FINITE.into())
    }
}

/// What [`num`] writes for a non-finite number: a marker that [`checked`] finds before
/// anything is printed (JSON `null` is kept for quantities undefined in straight running).
const NON_FINITE: &str = "\u{1}non-finite";

/// Whether `v` holds a non-finite number anywhere (no allocation: the path is made only
/// for the message, by [`non_finite_path`]).
fn has_non_finite(v: &Value) -> bool {
    match v {
        Value::String(s) => s == NON_FINITE,
        Value::Array(a) => a.iter().any(has_non_finite),
        Value::Object(m) => m.values().any(has_non_finite),
        _ => false,
    }
}

/// The path (`samples[3].tracks.left.tension`) of the first non-finite number in `v`.
pub fn non_finite_path(v: &Value, path: &str) -> Option<String> {
    if !has_non_finite(v) {
        return None;
    }
    match v {
        Value::String(s) if s == NON_FINITE => Some(path.to_owned()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| non_finite_path(x, &format!("{path}[{i}]"))),
        Value::Object(m) => m.iter().find_map(|(k, x)| {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            non_finite_path(x, &p)
        }),
        _ => None,
    }
}

/// `v` unless it holds a non-finite number: then an exit-3 error naming the quantity
/// (nothing is printed; a result with NaN or infinity in it is no result).
///
/// # Errors
/// The first non-finite quantity, by its JSON path.
pub fn checked(v: &Value) -> anyhow::Result<&Value> {
    match non_finite_path(v, "") {
        Some(p) => Err(not_finite(&p)),
        None => Ok(v),
    }
}

/// The exit-3 error for a result whose quantity at `path` is not finite.
pub fn not_finite(path: &str) -> anyhow::Error {
    super::unsolved(format!(
        "the result is not finite: {path} is NaN or infinite (the arithmetic overflowed); nothing was printed"
    ))
}

/// `v` as pretty JSON, after [`checked`].
///
/// # Errors
/// As [`checked`].
pub fn json_text(v: &Value) -> anyhow::Result<String> {
    Ok(serde_json::to_string_pretty(checked(v)?)?)
}

/// An optional number for JSON.
pub fn opt(x: Option<f64>) -> Value {
    x.map_or(Value::Null, num)
}

/// Turn direction of a solution: `left`, `right` or `straight`.
pub fn turn_name(sol: &Solution) -> &'static str {
    let r = sol.yaw_rate;
    if r > crate::model::slip::STRAIGHT_YAW_RATE {
        "left"
    } else if r < -crate::model::slip::STRAIGHT_YAW_RATE {
        "right"
    } else {
        "straight"
    }
}

/// Where the fields of a result go, in the order and with the keys `--json` writes them:
/// a JSON object (`JsonFields`), or another front end's own objects (the Python
/// module's dicts, without the JSON in between). The one list of a state's keys is
/// `solution_fields`.
pub trait Fields {
    /// A number, SI (a non-finite one makes the result refused: `checked`).
    fn number(&mut self, key: &'static str, x: f64);
    /// JSON `null`: a quantity undefined here (straight running).
    fn null(&mut self, key: &'static str);
    /// A text.
    fn text(&mut self, key: &'static str, s: &str);
    /// `true` or `false`.
    fn flag(&mut self, key: &'static str, b: bool);
    /// A count.
    fn count(&mut self, key: &'static str, n: u64);
    /// A value made as JSON (the warnings, the bands).
    fn json(&mut self, key: &'static str, v: Value);
    /// An object under `key`, its fields from `fill`.
    fn object(&mut self, key: &'static str, fill: &mut dyn FnMut(&mut dyn Fields));
    /// A number, or `null` for `None`.
    fn optional(&mut self, key: &'static str, x: Option<f64>) {
        match x {
            Some(x) => self.number(key, x),
            None => self.null(key),
        }
    }
}

/// [`Fields`] into a JSON object (numbers through [`num`]).
pub struct JsonFields<'a>(pub &'a mut Map<String, Value>);

impl Fields for JsonFields<'_> {
    fn number(&mut self, key: &'static str, x: f64) {
        self.0.insert(key.to_owned(), num(x));
    }
    fn null(&mut self, key: &'static str) {
        self.0.insert(key.to_owned(), Value::Null);
    }
    fn text(&mut self, key: &'static str, s: &str) {
        self.0.insert(key.to_owned(), Value::String(s.to_owned()));
    }
    fn flag(&mut self, key: &'static str, b: bool) {
        self.0.insert(key.to_owned(), Value::Bool(b));
    }
    fn count(&mut self, key: &'static str, n: u64) {
        self.0.insert(key.to_owned(), json!(n));
    }
    fn json(&mut self, key: &'static str, v: Value) {
        self.0.insert(key.to_owned(), v);
    }
    fn object(&mut self, key: &'static str, fill: &mut dyn FnMut(&mut dyn Fields)) {
        let mut m = Map::new();
        fill(&mut JsonFields(&mut m));
        self.0.insert(key.to_owned(), Value::Object(m));
    }
}

/// The fields of one track's result.
fn track_fields(t: &TrackSolution, out: &mut dyn Fields) {
    out.number("speed", t.speed);
    out.number("slip_long", t.slip_long);
    out.number("tension", t.tension);
    out.number("lateral_force", t.lateral_force);
    out.number("normal_load", t.normal_load);
    out.number("min_pressure", t.min_normal_stress);
    out.number("min_base_pressure", t.min_base_stress);
    out.number("rolling_resistance", t.rolling_resistance);
    out.number("dissipation", t.dissipation);
    out.number("power", t.power);
    out.number("sprocket_power", t.sprocket_power);
}

/// The quantities of a solution (the keys documented in docs/guide/output.md).
pub fn solution_fields(model: &Model, sol: &Solution, out: &mut dyn Fields) {
    let l = model.vehicle.contact_length;
    let o = sol.outer();
    let xi = sol.xi(l);
    let c = sol.centres;
    out.number("v_x", sol.velocity[0]);
    out.number("v_y", sol.velocity[1]);
    out.number("yaw_rate", sol.yaw_rate);
    out.number("speed", sol.speed());
    out.optional("radius", sol.radius());
    out.number("side_slip", sol.side_slip());
    out.optional("pivot_offset", c.map(|c| c.pivot_offset));
    out.optional("icr_x", c.map(|c| c.hull[0]));
    out.optional("icr_y", c.map(|c| c.hull[1]));
    out.optional("xi_outer", xi.and_then(|x| x.get(o).copied()));
    out.optional("xi_inner", xi.and_then(|x| x.get(1 - o).copied()));
    out.optional("steering_ratio", sol.steering_ratio());
    out.text("turn", turn_name(sol));
    out.number(
        "lateral_accel_g",
        sol.lateral_accel_g(model.options.gravity),
    );
    out.number("power_total", sol.power_total());
    out.number("power_diff", sol.power_diff());
    out.number("dissipation", sol.dissipation());
    out.number("sprocket_power_total", sol.sprocket_power_total());
    out.number("power_available", model.vehicle.sprocket_power);
    out.object("tracks", &mut |t| {
        t.object("left", &mut |f| track_fields(&sol.tracks[Side::Left], f));
        t.object("right", &mut |f| track_fields(&sol.tracks[Side::Right], f));
    });
    out.json("warnings", warnings_json(&sol.warnings));
}

/// The quantities of a solution as JSON ([`solution_fields`]).
pub fn solution_json(model: &Model, sol: &Solution) -> Map<String, Value> {
    let mut m = Map::new();
    solution_fields(model, sol, &mut JsonFields(&mut m));
    m
}

/// The warnings of a state as JSON: `[{code, track, value, limit, message}]` (SI).
pub fn warnings_json(warnings: &[Warning]) -> Value {
    Value::Array(
        warnings
            .iter()
            .map(|w| {
                let (value, limit) = w.value_and_limit().unzip();
                json!({
                    "code": w.code(),
                    "track": w.track().map(|t| Side::of(t).name()),
                    "value": opt(value),
                    "limit": opt(limit),
                    "message": w.to_string(),
                })
            })
            .collect(),
    )
}

/// The warnings of a state, one indented line each (empty when none).
pub fn warnings_text(warnings: &[Warning]) -> String {
    let mut s = String::new();
    for w in warnings {
        _ = writeln!(s, "  WARNING {}: {w}", w.code());
    }
    s
}

/// The fields of a steady state: convergence first, then [`solution_fields`].
pub fn steady_fields(model: &Model, st: &Steady, out: &mut dyn Fields) {
    out.flag("converged", st.converged);
    out.count("iterations", st.iterations as u64);
    out.number("residual", st.residual);
    solution_fields(model, &st.solution, out);
}

/// A steady state as JSON ([`steady_fields`]).
pub fn steady_json(model: &Model, st: &Steady) -> Map<String, Value> {
    let mut m = Map::new();
    steady_fields(model, st, &mut JsonFields(&mut m));
    m
}

/// A list (the warnings) as one cell: its items' codes (or texts), space-separated.
pub fn list_words(items: &[Value]) -> String {
    let words: Vec<String> = items
        .iter()
        .map(|i| match i {
            Value::String(s) => s.clone(),
            Value::Object(o) => o
                .get("code")
                .and_then(Value::as_str)
                .map_or_else(|| i.to_string(), str::to_owned),
            other => other.to_string(),
        })
        .collect();
    words.join(" ")
}

/// Flattens a JSON object to `(dotted key, value)` pairs, for CSV.
pub fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(m) => {
            for (k, v) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        Value::Null => out.push((prefix.to_owned(), String::new())),
        // Lists (the warnings) in one cell: their codes, space-separated.
        Value::Array(items) => {
            out.push((prefix.to_owned(), csv_cell(&list_words(items))));
        }
        Value::String(s) => out.push((prefix.to_owned(), csv_cell(s))),
        other => out.push((prefix.to_owned(), other.to_string())),
    }
}

/// Flattens a JSON value to `(dotted key, text)` pairs for a comment block: objects by
/// dotted key, a list of plain values as one space-separated text, a list of objects by
/// index (`inputs.overrides[0].key`), texts unquoted, `null` empty.
pub fn flatten_all(prefix: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(m) => {
            for (k, v) in m {
                flatten_all(&format!("{prefix}.{k}"), v, out);
            }
        }
        Value::Array(items) if items.iter().any(|i| i.is_object() || i.is_array()) => {
            for (i, x) in items.iter().enumerate() {
                flatten_all(&format!("{prefix}[{i}]"), x, out);
            }
        }
        Value::Array(items) => {
            let words: Vec<String> = items
                .iter()
                .map(|i| i.as_str().map_or_else(|| i.to_string(), str::to_owned))
                .collect();
            out.push((prefix.to_owned(), words.join(" ")));
        }
        Value::Null => out.push((prefix.to_owned(), String::new())),
        Value::String(s) => out.push((prefix.to_owned(), s.clone())),
        other => out.push((prefix.to_owned(), other.to_string())),
    }
}

fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// Rows of JSON objects as CSV (header from the first row's flattened keys, those named in
/// `first` leading in that order).
///
/// # Errors
/// A row holds a non-finite number ([`checked`]).
pub fn csv(rows: &[Value], first: &[&str]) -> anyhow::Result<String> {
    for row in rows {
        checked(row)?;
    }
    let mut out = String::new();
    let mut header: Option<Vec<String>> = None;
    for row in rows {
        let mut cells = Vec::new();
        flatten("", row, &mut cells);
        cells.sort_by_key(|(k, _)| first.iter().position(|f| f == k).unwrap_or(first.len()));
        if header.is_none() {
            let h: Vec<String> = cells.iter().map(|(k, _)| k.clone()).collect();
            out.push_str(&h.join(","));
            out.push('\n');
            header = Some(h);
        }
        let values: Vec<String> = cells.into_iter().map(|(_, v)| v).collect();
        out.push_str(&values.join(","));
        out.push('\n');
    }
    Ok(out)
}

/// `si` in the display unit of `dim` with about 4 significant digits: `4.487 m/s`.
pub fn show(si: f64, dim: Dimension, sys: System) -> String {
    if !si.is_finite() {
        return "-".into();
    }
    let v = sys.value(si, dim);
    let unit = sys.unit(dim);
    let n = sig(v);
    if unit.is_empty() {
        n
    } else {
        format!("{n} {unit}")
    }
}

/// A number with 4 significant digits, no exponent for ordinary magnitudes.
pub fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() {
            "0".into()
        } else {
            "-".into()
        };
    }
    let mag = v.abs().log10().floor();
    if !(-4.0..7.0).contains(&mag) {
        return format!("{v:.3e}");
    }
    let decimals = (3.0 - mag).max(0.0) as usize;
    format!("{v:.decimals$}")
}

/// Two values of one dimension, `a, b`.
pub fn show_pair(a: f64, b: f64, dim: Dimension, sys: System) -> String {
    format!("{}, {}", show(a, dim, sys), show(b, dim, sys))
}

fn opt_show(x: Option<f64>, dim: Dimension, sys: System) -> String {
    x.map_or_else(|| "- (straight)".into(), |v| show(v, dim, sys))
}

/// A row of the per-track table: label, quantity, dimension.
type TrackRow = (&'static str, fn(&TrackSolution) -> f64, Dimension);

/// A readable table of one solution.
#[expect(
    clippy::too_many_lines,
    reason = "one line per row of the table, in the order printed"
)]
pub fn solution_table(model: &Model, sol: &Solution, sys: System) -> String {
    use Dimension as D;
    let o = sol.outer();
    let l = model.vehicle.contact_length;
    let xi = sol.xi(l);
    let c = sol.centres;
    let g = model.options.gravity;
    let mut s = String::new();
    let mut line = |k: &str, v: String| {
        _ = writeln!(s, "  {k:<22} {v}");
    };
    line("speed", show(sol.speed(), D::Speed, sys));
    line(
        "v_x, v_y",
        show_pair(sol.velocity[0], sol.velocity[1], D::Speed, sys),
    );
    line(
        "yaw rate",
        format!(
            "{} rad/s ({})",
            sig(sol.yaw_rate),
            show(sol.yaw_rate, D::Angle, sys) + "/s"
        ),
    );
    line("turn", turn_name(sol).into());
    line("radius", opt_show(sol.radius(), D::Length, sys));
    line("side slip", show(sol.side_slip(), D::Angle, sys));
    line(
        "pivot offset",
        opt_show(c.map(|c| c.pivot_offset), D::Length, sys),
    );
    line(
        "ICR (x, y)",
        c.map_or_else(
            || "- (straight)".into(),
            |c| show_pair(c.hull[0], c.hull[1], D::Length, sys),
        ),
    );
    line(
        "xi outer, inner",
        xi.map_or_else(
            || "- (straight)".into(),
            |x| {
                format!(
                    "{}, {}",
                    sig(x.get(o).copied().unwrap_or(f64::NAN)),
                    sig(x.get(1 - o).copied().unwrap_or(f64::NAN))
                )
            },
        ),
    );
    line(
        "steering ratio",
        sol.steering_ratio()
            .map_or_else(|| "- (inner track locked)".into(), sig),
    );
    line(
        "lateral accel",
        format!("{} g", sig(sol.lateral_accel_g(g))),
    );
    line("power PT", show(sol.power_total(), D::Power, sys));
    line(
        "power PTD (out - in)",
        show(sol.power_diff(), D::Power, sys),
    );
    line(
        "sprocket power",
        show(sol.sprocket_power_total(), D::Power, sys),
    );
    line(
        "power available",
        show(model.vehicle.sprocket_power, D::Power, sys),
    );
    line("slip dissipation", show(sol.dissipation(), D::Power, sys));
    line(
        "warnings",
        if sol.warnings.is_empty() {
            "none".into()
        } else {
            sol.warnings
                .iter()
                .map(Warning::code)
                .collect::<Vec<_>>()
                .join(", ")
        },
    );
    s.push('\n');
    _ = writeln!(s, "  {:<22} {:>14} {:>14}", "track", "left", "right");
    let rows: [TrackRow; 8] = [
        ("speed", |t| t.speed, D::Speed),
        ("slip (long.)", |t| t.slip_long, D::Speed),
        ("tension", |t| t.tension, D::Force),
        ("normal load", |t| t.normal_load, D::Force),
        ("min pressure", |t| t.min_normal_stress, D::Pressure),
        ("min, no relief", |t| t.min_base_stress, D::Pressure),
        ("power", |t| t.power, D::Power),
        ("sprocket power", |t| t.sprocket_power, D::Power),
    ];
    for (name, f, dim) in rows {
        _ = writeln!(
            s,
            "  {name:<22} {:>14} {:>14}",
            show(f(&sol.tracks[Side::Left]), dim, sys),
            show(f(&sol.tracks[Side::Right]), dim, sys)
        );
    }
    s
}

/// The header line of a steady state.
pub fn steady_header(st: &Steady) -> String {
    if st.converged {
        format!(
            "converged in {} iterations (scaled residual {:.1e})\n",
            st.iterations, st.residual
        )
    } else {
        format!(
            "NOT CONVERGED after {} iterations (scaled residual {:.1e}); best state found:\n",
            st.iterations, st.residual
        )
    }
}

/// A value with its unit for a header: `64 ft`.
pub fn quantity(si: f64, dim: Dimension, sys: System) -> String {
    let v = sys.value(si, dim);
    let unit = sys.unit(dim);
    format!("{} {unit}", tidy_number((v * 1e4).round() / 1e4))
}
