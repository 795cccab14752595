//! `tracksteer fourier-fit`: the report's filtering of measured track speeds (paragraph
//! 11, Eq. 1), written as a Tables 5-13 style coefficient table and a scene `[drive]`
//! section (`mode = "fourier"`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::calibrate::fourier::{FourierFit, crossings, filter, filtered_crossings};
use crate::scene::table::read_samples;
use crate::units::{Dimension, unit_factor};
use anyhow::{Context, Result, bail};
use serde_json::{Value, json};

use super::Outcome;
use super::args;
use super::fit_soil::stem;
use super::output::{self, num, sig};
use super::plot::{self, Figure, Series, Style};
use crate::figure::XAxis;

/// Options of `fourier-fit`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// Measured track speeds: CSV `time (s),left (ft/s),right (ft/s)` (a column without a
    /// unit is in s or m/s).
    pub speeds: PathBuf,
    /// Number of terms n of Eq. 1 (A_1..A_n, B_2..B_n); the report used 21.
    #[arg(long, default_value_t = 21)]
    pub terms: usize,
    /// Event duration T_t; default: the span of the samples.
    #[arg(long, allow_hyphen_values = true, value_name = "T")]
    pub period: Option<String>,
    /// Speed unit of the written table (A_1 in it, A_i and B_i in its length).
    #[arg(long, default_value = "ft/s", value_name = "UNIT")]
    pub units: String,
    /// Write a scene `[drive]` section to this file and the coefficient table beside it
    /// (STEM_fourier.csv).
    #[arg(short = 'o', long = "output", value_name = "DRIVE.TOML")]
    pub output: Option<PathBuf>,
    /// Write PREFIX_speeds.png (measured and filtered speeds).
    #[arg(long, value_name = "PREFIX")]
    pub plot: Option<PathBuf>,
    /// Write the figure, its data and the coefficient table to a Rerun recording.
    #[arg(long, value_name = "FILE.rrd")]
    pub rrd: Option<PathBuf>,
    /// JSON on stdout, SI units (the table in --units).
    #[arg(long)]
    pub json: bool,
}

/// Rows `(i, outer_A, outer_B, inner_A, inner_B)` in the table's units.
fn table_rows(outer: &FourierFit, inner: &FourierFit, u: f64) -> Vec<[f64; 5]> {
    let n = outer.series.a.len() + 1;
    (1..=n)
        .map(|i| {
            let fi = i as f64;
            if i == 1 {
                [fi, outer.series.mean / u, 0.0, inner.series.mean / u, 0.0]
            } else {
                [
                    fi,
                    outer.series.a[i - 2] / u,
                    outer.series.b[i - 2] / u,
                    inner.series.a[i - 2] / u,
                    inner.series.b[i - 2] / u,
                ]
            }
        })
        .collect()
}

fn fmt_cell(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_owned() }
}

fn track_json(f: &FourierFit) -> Value {
    json!({
        "mean": num(f.series.mean), "a": f.series.a, "b": f.series.b,
        "std": f.std.as_ref().map(|(m, a, b)| json!({"mean": m, "a": a, "b": b})),
        "rms_speed": num(f.rms_speed), "rms_distance": num(f.rms_distance),
        "offset": num(f.offset),
    })
}

#[expect(
    clippy::too_many_lines,
    reason = "the command from reading to writing, one output after the other"
)]
pub fn run(a: &Args) -> Result<Outcome> {
    let u =
        unit_factor(&a.units, Dimension::Speed).with_context(|| format!("--units {}", a.units))?;
    let period = a
        .period
        .as_deref()
        .map(|p| args::quantity("--period", p, Dimension::Time))
        .transpose()?;
    if a.terms == 0 {
        bail!("--terms 0: the series needs at least one term");
    }
    let s = read_samples(&a.speeds, None)?;
    let place = || a.speeds.display().to_string();
    let left = filter(&s.times, &s.left, a.terms, period).with_context(place)?;
    let right = filter(&s.times, &s.right, a.terms, period).with_context(place)?;
    let outer_is_left = left.series.mean >= right.series.mean;
    let (outer, inner) = if outer_is_left {
        (&left, &right)
    } else {
        (&right, &left)
    };
    let (t0, t1) = (s.times[0], s.times[s.times.len() - 1]);
    let measured: Vec<(f64, f64, f64)> = s
        .times
        .iter()
        .zip(s.left.iter().zip(&s.right))
        .map(|(&t, (l, r))| (t, *l, *r))
        .collect();
    let n_measured = crossings(&measured).len();
    let grid = (20 * s.times.len()).clamp(2000, 200_000);
    let filtered = filtered_crossings(&left, &right, t0, t1, grid);
    let rows = table_rows(outer, inner, u);
    let side = if outer_is_left { "left" } else { "right" };
    if let Some(out) = &a.output {
        write_drive(
            out,
            &rows,
            side,
            left.series.period,
            &a.units,
            &a.speeds,
            a.terms,
        )?;
    }
    let fig = figure(&s.times, &s.left, &s.right, &left, &right, u, &a.units);
    let plots = match &a.plot {
        Some(prefix) => {
            let p = prefix.with_file_name(format!("{}_speeds.png", stem(prefix)));
            plot::draw(&p, &fig)?;
            vec![p]
        }
        None => Vec::new(),
    };
    if let Some(rrd) = &a.rrd {
        let mut text = String::new();
        for r in &rows {
            _ = writeln!(
                text,
                "| {} | {} | {} | {} | {} |",
                r[0],
                sig(r[1]),
                sig(r[2]),
                sig(r[3]),
                sig(r[4])
            );
        }
        let table = format!(
            "Eq. 1, {} terms, T_t = {} s, outer track {side}; A_1 in {u_name}, A_i and B_i in its length.\n\n| i | outer A | outer B | inner A | inner B |\n|---|---|---|---|---|\n{text}\nCrossings of the two tracks: measured {n_measured}, filtered {}.",
            a.terms,
            sig(left.series.period),
            filtered.len(),
            u_name = a.units,
        );
        let name = format!("fourier-fit {}", a.speeds.display());
        plot::write_rrd(
            rrd,
            &name,
            std::slice::from_ref(&fig),
            &[("coefficients", table)],
        )?;
    }
    if a.json {
        let v = json!({
            "file": a.speeds.display().to_string(),
            "terms": a.terms, "period": num(left.series.period), "start": num(t0),
            "samples": s.times.len(), "outer": side, "units": a.units,
            "tracks": {"left": track_json(&left), "right": track_json(&right)},
            "table": rows.iter().map(|r| json!({"i": r[0], "outer_A": r[1], "outer_B": r[2], "inner_A": r[3], "inner_B": r[4]})).collect::<Vec<_>>(),
            "crossings": {"measured": n_measured, "filtered": filtered.len(), "filtered_times": filtered},
            "plots": plots.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "recording": a.rrd.as_ref().map(|p| p.display().to_string()),
        });
        outln!("{}", output::json_text(&v)?);
        return Ok(Outcome::Done);
    }
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Eq. 1 coefficients, {} terms, T_t = {} s (from t = {} s), {} samples; outer track: {side}",
        a.terms,
        sig(left.series.period),
        sig(t0),
        s.times.len()
    );
    let _ = writeln!(o, "A_1 in {}, A_i and B_i (i >= 2) in its length", a.units);
    let _ = writeln!(
        o,
        "{:>3} {:>11} {:>11} {:>11} {:>11}",
        "i", "outer A", "outer B", "inner A", "inner B"
    );
    for r in &rows {
        let _ = writeln!(
            o,
            "{:>3} {:>11} {:>11} {:>11} {:>11}",
            r[0],
            fmt_cell(r[1]),
            fmt_cell(r[2]),
            fmt_cell(r[3]),
            fmt_cell(r[4])
        );
    }
    for (name, f) in [("left", &left), ("right", &right)] {
        let _ = writeln!(
            o,
            "{name}: rms measured - filtered speed {} {}, rms distance misfit {} {}",
            sig(f.rms_speed / u),
            a.units,
            sig(f.rms_distance / u),
            a.units.trim_end_matches("/s")
        );
    }
    let times: Vec<String> = filtered.iter().map(|t| sig(*t)).collect();
    let _ = writeln!(
        o,
        "crossings of the two tracks: measured {n_measured}, filtered {}{}",
        filtered.len(),
        if times.is_empty() {
            String::new()
        } else {
            format!(" at t = {} s", times.join(", "))
        }
    );
    for p in &plots {
        let _ = writeln!(o, "plot: {}", p.display());
    }
    if let Some(p) = &a.rrd {
        let _ = writeln!(o, "recording: {}", p.display());
    }
    out!("{o}");
    Ok(Outcome::Done)
}

fn write_drive(
    out: &Path,
    rows: &[[f64; 5]],
    outer: &str,
    period: f64,
    units: &str,
    source: &Path,
    terms: usize,
) -> Result<()> {
    let table = out.with_file_name(format!(
        "{}_fourier.csv",
        out.file_stem()
            .map_or_else(|| "drive".into(), |s| s.to_string_lossy())
    ));
    let mut csv = String::from("i,outer_A,outer_B,inner_A,inner_B\n");
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{}",
            r[0],
            fmt_cell(r[1]),
            fmt_cell(r[2]),
            fmt_cell(r[3]),
            fmt_cell(r[4])
        );
    }
    std::fs::write(&table, csv).with_context(|| format!("cannot write {}", table.display()))?;
    let name = table
        .file_name()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let quote = |s: &str| toml::Value::String(s.to_owned()).to_string();
    let mut t = String::from("[drive]\nmode = \"fourier\"\n");
    let _ = writeln!(
        t,
        "table = {}  # Eq. 1 coefficients, {terms} terms",
        quote(&name)
    );
    let _ = writeln!(t, "units = {}", quote(units));
    let _ = writeln!(t, "outer = \"{outer}\"  # the faster track on average");
    let _ = writeln!(t, "period = \"{} s\"  # T_t", fmt_cell(period));
    let _ = writeln!(t, "duration = \"{} s\"", fmt_cell(period));
    let _ = writeln!(
        t,
        "source = {}",
        quote(&format!(
            "tracksteer fourier-fit {} (GL-82-4 paragraph 11)",
            source.display()
        ))
    );
    if let Some(rel) = relative_to(out, source) {
        let _ = writeln!(
            t,
            "measured = {}  # the speeds fitted (drawn beside the drive in recordings)",
            quote(&rel)
        );
    }
    std::fs::write(out, t).with_context(|| format!("cannot write {}", out.display()))?;
    Ok(())
}

/// `file` as a path relative to the folder of `scene` (`/` separated), for a scene key;
/// `None` when either cannot be resolved.
fn relative_to(scene: &Path, file: &Path) -> Option<String> {
    let dir = scene.parent().filter(|p| !p.as_os_str().is_empty());
    let dir = std::fs::canonicalize(dir.unwrap_or_else(|| Path::new("."))).ok()?;
    let file = std::fs::canonicalize(file).ok()?;
    let a: Vec<_> = dir.components().collect();
    let b: Vec<_> = file.components().collect();
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = vec!["..".into(); a.len() - common];
    parts.extend(
        b[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    Some(parts.join("/"))
}

fn figure(
    t: &[f64],
    left: &[f64],
    right: &[f64],
    fl: &FourierFit,
    fr: &FourierFit,
    u: f64,
    units: &str,
) -> Figure {
    let n = (t.len() * 4).clamp(500, 20_000);
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let line = |f: &FourierFit| -> Vec<(f64, f64)> {
        (0..n)
            .map(|k| {
                let x = t0 + (t1 - t0) * k as f64 / (n - 1) as f64;
                (x, f.speed(x) / u)
            })
            .collect()
    };
    let pts = |v: &[f64]| t.iter().zip(v).map(|(&a, &b)| (a, b / u)).collect();
    let y = format!("track speed ({units})");
    Figure {
        slug: "speeds".into(),
        title: "Track speeds: measured and Fourier-filtered (Eq. 1)".into(),
        x_label: "time (s)".into(),
        y_label: y,
        x_axis: XAxis::Seconds,
        series: vec![
            Series {
                name: "left, measured".into(),
                legend: true,
                points: pts(left),
                style: Style::Points,
                color: 0,
            },
            Series {
                name: "right, measured".into(),
                legend: true,
                points: pts(right),
                style: Style::Points,
                color: 1,
            },
            Series {
                name: "left, filtered".into(),
                legend: true,
                points: line(fl),
                style: Style::Line,
                color: 2,
            },
            Series {
                name: "right, filtered".into(),
                legend: true,
                points: line(fr),
                style: Style::Line,
                color: 3,
            },
        ],
        equal_aspect: false,
    }
}
