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

/// The path (`samples[3].tracks.left.tension`) of the first non-finite number in `v`.
fn non_finite_path(v: &Value, path: &str) -> Option<String> {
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
        Some(p) => Err(super::unsolved(format!(
            "the result is not finite: {p} is NaN or infinite (the arithmetic overflowed); nothing was printed"
        ))),
        None => Ok(v),
    }
}

/// [`checked`] for the object `m`.
///
/// # Errors
/// As [`checked`].
pub fn checked_map(m: &Map<String, Value>) -> anyhow::Result<()> {
    match m.iter().find_map(|(k, v)| non_finite_path(v, k)) {
        Some(p) => Err(super::unsolved(format!(
            "the result is not finite: {p} is NaN or infinite (the arithmetic overflowed); nothing was printed"
        ))),
        None => Ok(()),
    }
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

fn track_json(t: &TrackSolution) -> Value {
    json!({
        "speed": num(t.speed),
        "slip_long": num(t.slip_long),
        "tension": num(t.tension),
        "lateral_force": num(t.lateral_force),
        "normal_load": num(t.normal_load),
        "min_pressure": num(t.min_normal_stress),
        "min_base_pressure": num(t.min_base_stress),
        "rolling_resistance": num(t.rolling_resistance),
        "dissipation": num(t.dissipation),
        "power": num(t.power),
        "sprocket_power": num(t.sprocket_power),
    })
}

/// The quantities of a solution (the keys documented in README, "Command-line tool").
pub fn solution_json(model: &Model, sol: &Solution) -> Map<String, Value> {
    let l = model.vehicle.contact_length;
    let o = sol.outer();
    let xi = sol.xi(l);
    let c = sol.centres;
    let mut m = Map::new();
    let mut put = |k: &str, v: Value| {
        m.insert(k.to_owned(), v);
    };
    put("v_x", num(sol.velocity[0]));
    put("v_y", num(sol.velocity[1]));
    put("yaw_rate", num(sol.yaw_rate));
    put("speed", num(sol.speed()));
    put("radius", opt(sol.radius()));
    put("side_slip", num(sol.side_slip()));
    put("pivot_offset", opt(c.map(|c| c.pivot_offset)));
    put("icr_x", opt(c.map(|c| c.hull[0])));
    put("icr_y", opt(c.map(|c| c.hull[1])));
    put("xi_outer", opt(xi.and_then(|x| x.get(o).copied())));
    put("xi_inner", opt(xi.and_then(|x| x.get(1 - o).copied())));
    put("steering_ratio", opt(sol.steering_ratio()));
    put("turn", json!(turn_name(sol)));
    put(
        "lateral_accel_g",
        num(sol.lateral_accel_g(model.options.gravity)),
    );
    put("power_total", num(sol.power_total()));
    put("power_diff", num(sol.power_diff()));
    put("dissipation", num(sol.dissipation()));
    put("sprocket_power_total", num(sol.sprocket_power_total()));
    put("power_available", num(model.vehicle.sprocket_power));
    put(
        "tracks",
        json!({ "left": track_json(&sol.tracks[Side::Left]), "right": track_json(&sol.tracks[Side::Right]) }),
    );
    put("warnings", warnings_json(&sol.warnings));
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

/// A steady state as JSON: convergence first, then [`solution_json`].
pub fn steady_json(model: &Model, st: &Steady) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("converged".into(), json!(st.converged));
    m.insert("iterations".into(), json!(st.iterations));
    m.insert("residual".into(), num(st.residual));
    m.extend(solution_json(model, &st.solution));
    m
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
            out.push((prefix.to_owned(), csv_cell(&words.join(" "))));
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
