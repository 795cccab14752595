//! `tracksteer fit-soil`: the six soil constants from direct-shear tests (report
//! paragraphs 5-8, Appendix B), as the report's Table 2 row, JSON, a scene `[soil]`
//! section, and plots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::calibrate::Estimate;
use crate::calibrate::rate::LambdaFit;
use crate::calibrate::soil::{FitOptions, Rate, ShearTest, SoilFit, fit_soil};
use crate::model::soil::{kondner, strength};
use crate::scene::shear::read_shear_tests;
use crate::units::{Dimension, IN, PSI};
use anyhow::{Context, Result};
use serde_json::{Value, json};

use super::Outcome;
use super::args;
use super::output::{self, num, opt, sig};
use super::plot::{self, Figure, Series, Style};
use crate::figure::XAxis;

/// Options of `fit-soil`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// Direct-shear tests, one row per test (CSV; see docs/guide/calibration.md).
    pub tests: PathBuf,
    /// JSON on stdout, SI units.
    #[arg(long)]
    pub json: bool,
    /// Write the constants as a scene `[soil]` section, with their `[uncertainty]`
    /// entries and correlations, to this file.
    #[arg(short = 'o', long = "output", value_name = "SOIL.TOML")]
    pub output: Option<PathBuf>,
    /// Write PREFIX_envelope.png (and PREFIX_curves.png with fast-test curves).
    #[arg(long, value_name = "PREFIX")]
    pub plot: Option<PathBuf>,
    /// Write the figures, their data and the fitted constants to a Rerun recording.
    #[arg(long, value_name = "FILE.rrd")]
    pub rrd: Option<PathBuf>,
    /// Ground contact pressure of the vehicle, where G is read.
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = "5.71 psi",
        value_name = "P"
    )]
    pub ground_pressure: String,
    /// Deformation velocity of fast tests without a `velocity` value (report: 0.75 in/s).
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = "0.75 in/s",
        value_name = "V"
    )]
    pub fast_velocity: String,
    /// Lambda to keep when the data do not determine it (report Table 2: 10 s/in).
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = "10 s/in",
        value_name = "LAMBDA"
    )]
    pub lambda_default: String,
    /// Box area for loads when the file has no `area` column (the 4 x 4 in box).
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = "16 in^2",
        value_name = "AREA"
    )]
    pub area: String,
    /// Name of the soil in the written section.
    #[arg(long)]
    pub name: Option<String>,
}

/// Significant digits for written constants.
fn digits(v: f64, n: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let mag = v.abs().log10().floor();
    let decimals = (f64::from(n - 1) - mag).max(0.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

/// (key, SI value, std, report unit, unit size in SI, rms in Pa or Pa/m).
type Row = (&'static str, f64, Option<f64>, &'static str, f64);

fn rows(fit: &SoilFit) -> Vec<Row> {
    let se = fit.slow.std_errors();
    let pick = |k: usize| se.map(|s| s[k]);
    vec![
        ("a", fit.slow.a, pick(0), "psi", PSI),
        ("m", fit.slow.m, pick(1), "psi", PSI),
        ("n", fit.slow.n, pick(2), "1/psi", 1.0 / PSI),
        ("c_d", fit.c_d.value, fit.c_d.std, "psi", PSI),
        ("lambda", fit.lambda.value, fit.lambda.std, "s/in", 1.0 / IN),
        ("g", fit.g.value, fit.g.std, "psi/in", PSI / IN),
    ]
}

fn estimate_json(e: &Estimate, unit: &str) -> Value {
    json!({"value": num(e.value), "std": opt(e.std), "rms": num(e.rms), "unit": unit, "method": e.method})
}

fn lambda_json(l: &LambdaFit) -> Value {
    json!({
        "value": num(l.value), "std": opt(l.std), "unit": "s/m", "identified": l.identified,
        "lower_95": opt(l.lower), "upper_95": opt(l.upper), "rms": num(l.rms),
        "points": l.count, "method": l.method,
    })
}

fn to_json(fit: &SoilFit, tests: &[ShearTest], file: &Path) -> Value {
    let se = fit.slow.std_errors();
    let env = |e: &crate::calibrate::envelope::Envelope| {
        let s = e.std_errors();
        json!({
            "a": num(e.a), "m": num(e.m), "n": num(e.n),
            "std": s.map(|s| json!({"a": s[0], "m": s[1], "n": s[2]})),
            "cohesion": num(e.cohesion()), "rms": num(e.rms), "tests": e.count, "dof": e.dof,
        })
    };
    let table2: serde_json::Map<String, Value> = rows(fit)
        .into_iter()
        .map(|(k, v, _, _, f)| (k.to_owned(), num(v / f)))
        .collect();
    json!({
        "file": file.display().to_string(),
        "tests": {"slow": tests.iter().filter(|t| t.rate == Rate::Slow).count(),
                  "fast": tests.iter().filter(|t| t.rate == Rate::Fast).count(),
                  "curves": fit.curves.len()},
        "constants": {
            "a": {"value": num(fit.slow.a), "std": opt(se.map(|s| s[0])), "unit": "Pa"},
            "m": {"value": num(fit.slow.m), "std": opt(se.map(|s| s[1])), "unit": "Pa"},
            "n": {"value": num(fit.slow.n), "std": opt(se.map(|s| s[2])), "unit": "1/Pa"},
            "c_d": estimate_json(&fit.c_d, "Pa"),
            "lambda": lambda_json(&fit.lambda),
            "g": estimate_json(&fit.g, "Pa/m"),
        },
        "table2": table2,
        "slow_envelope": env(&fit.slow),
        "fast_envelope": fit.fast.as_ref().map(env),
        "several_rates": fit.several_rates,
        "notes": fit.notes,
    })
}

fn table(fit: &SoilFit, tests: &[ShearTest]) -> String {
    let mut s = String::new();
    let slow = tests.iter().filter(|t| t.rate == Rate::Slow).count();
    let _ = writeln!(
        s,
        "Soil model constants (Table 2 form) from {} slow and {} fast tests, {} curves",
        slow,
        tests.len() - slow,
        fit.curves.len()
    );
    let _ = writeln!(
        s,
        "{:<8} {:>12} {:>12} {:>9}",
        "constant", "value", "std", "unit"
    );
    for (k, v, sd, unit, f) in rows(fit) {
        let sd = sd.map_or_else(|| "-".to_owned(), |x| sig(x / f));
        let label = match k {
            "c_d" => "C_d".to_owned(),
            "lambda" => "Lambda".to_owned(),
            other => other.to_uppercase(),
        };
        let _ = writeln!(s, "{label:<8} {:>12} {sd:>12} {unit:>9}", sig(v / f));
    }
    let _ = writeln!(
        s,
        "fit: slow envelope rms {} psi ({} dof); C_d: {}, rms {} psi; G: {}, scatter {} psi/in",
        sig(fit.slow.rms / PSI),
        fit.slow.dof,
        fit.c_d.method,
        sig(fit.c_d.rms / PSI),
        fit.g.method,
        sig(fit.g.rms * IN / PSI),
    );
    let l = &fit.lambda;
    let bound = |b: Option<f64>| b.map_or_else(|| "-".to_owned(), |x| sig(x * IN));
    let _ = writeln!(
        s,
        "Lambda: {}; 95 % interval [{}, {}] s/in, rms {} psi",
        l.method,
        bound(l.lower),
        bound(l.upper),
        sig(l.rms / PSI)
    );
    for n in &fit.notes {
        let _ = writeln!(s, "note: {n}");
    }
    s
}

/// The scene `[soil]` section, in the report's units, uncertainties as comments.
fn soil_toml(fit: &SoilFit, file: &Path, name: Option<&str>) -> String {
    let mut s = String::from("[soil]\n");
    let name = name.map_or_else(|| format!("fitted to {}", file.display()), str::to_owned);
    let _ = writeln!(s, "name = {}", toml_string(&name));
    let _ = writeln!(
        s,
        "source = {}",
        toml_string(&format!(
            "tracksteer fit-soil {} (GL-82-4 paragraph 7 procedure)",
            file.display()
        ))
    );
    for (k, v, sd, unit, f) in rows(fit) {
        let comment = match (k, sd) {
            ("lambda", _) if !fit.lambda.identified => format!("# {}", fit.lambda.method),
            (_, Some(sd)) => format!("# +- {} {unit} (1 standard uncertainty)", digits(sd / f, 2)),
            _ => "# no uncertainty (no degrees of freedom)".into(),
        };
        let _ = writeln!(s, "{k} = \"{} {unit}\"  {comment}", digits(v / f, 5));
    }
    s.push_str(&uncertainty_toml(fit));
    s
}

/// The scene `[uncertainty]` entries of the six constants from the fit: normals with the
/// standard uncertainties, correlated within each fitting step (A, M, N from the
/// envelope's covariance; `C_d` and Lambda when A2 was fitted over rates); none across
/// steps. A `Lambda` that the data bound only from below is uniform from the bound to
/// three times it (or to the value kept, if higher).
fn uncertainty_toml(fit: &SoilFit) -> String {
    let mut s = String::from(
        "\n# The fit's standard uncertainties as distributions (tracksteer --samples N), in the units\n\
         # above; correlations within each fitting step (A, M, N: the envelope; C_d, Lambda: A2\n\
         # over rates), none across steps (the steps are fitted one after another).\n[uncertainty]\n",
    );
    let mut skipped = Vec::new();
    for (k, v, sd, unit, f) in rows(fit) {
        let line = match (k, sd) {
            ("lambda", _) if !fit.lambda.identified => {
                let Some(lo) = fit.lambda.lower else {
                    skipped.push(format!("{k} (not bounded by the data)"));
                    continue;
                };
                {
                    // The range holds the value as [soil] writes it (5 digits).
                    let shown: f64 = digits(v / f, 5).parse().unwrap_or(v / f);
                    let low: f64 = digits(lo / f, 6).parse().unwrap_or(lo / f);
                    format!(
                        "\"soil.lambda\" = {{ uniform = [\"{} {unit}\", \"{} {unit}\"], basis = \"bounded only from below by the data (95 %): uniform from the bound to three times it\" }}",
                        digits(low.min(shown), 6),
                        digits((3.0 * lo / f).max(shown), 6)
                    )
                }
            }
            (_, Some(sd)) if sd > 0.0 => format!(
                "\"soil.{k}\" = {{ normal = \"{} {unit}\", basis = \"standard uncertainty of the fit\" }}",
                digits(sd / f, 6)
            ),
            _ => {
                skipped.push(format!("{k} (no degrees of freedom)"));
                continue;
            }
        };
        s.push_str(&line);
        s.push('\n');
    }
    if !skipped.is_empty() {
        let _ = writeln!(s, "# no distribution: {}", skipped.join(", "));
    }
    let mut pairs: Vec<(&str, &str, f64)> = Vec::new();
    if let Some(c) = fit.slow.covariance {
        let names = ["soil.a", "soil.m", "soil.n"];
        for i in 0..3 {
            for j in i + 1..3 {
                let d = (c[i][i] * c[j][j]).sqrt();
                if d > 0.0 {
                    pairs.push((names[i], names[j], c[i][j] / d));
                }
            }
        }
    }
    if let (Some(r), Some(_), Some(_)) = (
        fit.lambda.cd_correlation,
        fit.c_d.std,
        fit.lambda.std.filter(|_| fit.lambda.identified),
    ) {
        pairs.push(("soil.c_d", "soil.lambda", r));
    }
    let pairs: Vec<_> = pairs
        .into_iter()
        .filter(|(_, _, r)| r.is_finite() && r.abs() < 1.0)
        .collect();
    if !pairs.is_empty() {
        s.push_str("\n[uncertainty.correlation]\n");
        for (a, b, r) in pairs {
            let _ = writeln!(s, "\"{a}, {b}\" = {}", digits(r, 10));
        }
    }
    s
}

/// A TOML basic string.
fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

/// The figures a user looks at: the failure envelopes with the tests, and the fast tests'
/// stress-deformation curves with Eq. A4 (when the file has curves).
#[expect(
    clippy::too_many_lines,
    reason = "one block per figure, in the order they are written"
)]
fn figures(fit: &SoilFit, tests: &[ShearTest], fast_velocity: f64) -> Vec<Figure> {
    let soil = fit.soil();
    let mut figs = Vec::new();
    let smax = tests.iter().fold(0.0f64, |m, t| m.max(t.sigma)) * 1.1;
    let grid: Vec<f64> = (0..=100).map(|k| smax * f64::from(k) / 100.0).collect();
    let pts = |rate: Rate| -> Vec<(f64, f64)> {
        tests
            .iter()
            .filter(|t| t.rate == rate)
            .map(|t| (t.sigma / PSI, t.tau / PSI))
            .collect()
    };
    // The fit's own rule: a fast test without a velocity ran at `--fast-velocity`.
    let velocity = |t: &ShearTest| t.velocity.unwrap_or(fast_velocity);
    let fast: Vec<f64> = tests
        .iter()
        .filter(|t| t.rate == Rate::Fast)
        .map(velocity)
        .collect();
    let v_fast = if fast.is_empty() {
        fast_velocity
    } else {
        fast.iter().sum::<f64>() / fast.len() as f64
    };
    let model = |w: f64| -> Vec<(f64, f64)> {
        grid.iter()
            .map(|&s| (s / PSI, strength(&soil, s, w) / PSI))
            .collect()
    };
    let env = Figure {
        slug: "envelope".into(),
        title: "Failure envelopes: direct-shear tests and the fitted A1 / A2".into(),
        x_label: "normal stress (psi)".into(),
        y_label: "shear strength (psi)".into(),
        x_axis: XAxis::Sequence {
            name: "normal_stress_mpsi",
            per_unit: 1000.0,
        },
        series: vec![
            Series {
                name: "slow tests".into(),
                legend: true,
                points: pts(Rate::Slow),
                style: Style::Points,
                color: 0,
            },
            Series {
                name: "fast tests".into(),
                legend: true,
                points: pts(Rate::Fast),
                style: Style::Points,
                color: 1,
            },
            Series {
                name: "A1 (static)".into(),
                legend: true,
                points: model(0.0),
                style: Style::Line,
                color: 0,
            },
            Series {
                name: format!("A2 at {} in/s", sig(v_fast / IN)),
                legend: true,
                points: model(v_fast),
                style: Style::Line,
                color: 1,
            },
        ],
        equal_aspect: false,
    };
    figs.push(env);
    // Replicate tests (same normal stress and rate) share a colour, a series and a line.
    let mut groups: Vec<(f64, f64, Vec<&ShearTest>)> = Vec::new();
    for t in tests
        .iter()
        .filter(|t| t.rate == Rate::Fast && !t.curve.is_empty())
    {
        let v = velocity(t);
        let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs());
        match groups
            .iter_mut()
            .find(|g| same(g.0, t.sigma) && same(g.1, v))
        {
            Some(g) => g.2.push(t),
            None => groups.push((t.sigma, v, vec![t])),
        }
    }
    let mut series = Vec::new();
    for (k, (sigma, v, group)) in groups.iter().enumerate() {
        let dmax = group
            .iter()
            .flat_map(|t| t.curve.iter())
            .fold(0.0f64, |m, p| m.max(p.0));
        let tm = strength(&soil, *sigma, *v);
        let n = group.len();
        series.push(Series {
            name: format!(
                "{} at {} psi, {} in/s",
                if n == 1 {
                    "test".to_owned()
                } else {
                    format!("{n} tests")
                },
                sig(sigma / PSI),
                sig(v / IN)
            ),
            legend: true,
            points: group
                .iter()
                .flat_map(|t| t.curve.iter().map(|&(d, s)| (d / IN, s / PSI)))
                .collect(),
            style: Style::Points,
            color: k,
        });
        series.push(Series {
            name: format!("A4 at {} psi, {} in/s", sig(sigma / PSI), sig(v / IN)),
            legend: k == 0,
            points: (0..=80)
                .map(|j| {
                    let d = dmax * f64::from(j) / 80.0;
                    (d / IN, kondner(tm, soil.g, d) / PSI)
                })
                .collect(),
            style: Style::Line,
            color: k,
        });
    }
    if !series.is_empty() {
        figs.push(Figure {
            slug: "curves".into(),
            title: "Fast tests: stress-deformation curves and A4".into(),
            x_label: "deformation (in)".into(),
            y_label: "shear stress (psi)".into(),
            x_axis: XAxis::Sequence {
                name: "deformation_mil",
                per_unit: 1000.0,
            },
            series,
            equal_aspect: false,
        });
    }
    figs
}

/// Writes each figure as PREFIX_<slug>.png.
pub fn write_pngs(prefix: &Path, figs: &[Figure]) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for f in figs {
        let p = prefix.with_file_name(format!("{}_{}.png", stem(prefix), f.slug));
        plot::draw(&p, f)?;
        written.push(p);
    }
    Ok(written)
}

/// The last path component of a prefix (`out/site7b` -> `site7b`).
pub fn stem(prefix: &Path) -> String {
    prefix
        .file_name()
        .map_or_else(|| "plot".to_owned(), |s| s.to_string_lossy().into_owned())
}

pub fn run(a: &Args) -> Result<Outcome> {
    let area = args::quantity("--area", &a.area, Dimension::Area)?;
    let opts = FitOptions {
        ground_pressure: args::quantity(
            "--ground-pressure",
            &a.ground_pressure,
            Dimension::Pressure,
        )?,
        fast_velocity: args::quantity("--fast-velocity", &a.fast_velocity, Dimension::Speed)?,
        default_lambda: args::quantity(
            "--lambda-default",
            &a.lambda_default,
            Dimension::RateConstant,
        )?,
    };
    let tests = read_shear_tests(&a.tests, area)?;
    let fit = fit_soil(&tests, &opts).with_context(|| a.tests.display().to_string())?;
    // Valid rows that give no usable fit: exit 3, and nothing written that the model
    // would refuse to load.
    if let Err(e) = fit.soil().validate() {
        return Err(super::unsolved(format!(
            "{}: the fitted constants are not a soil the model can take: {e}; nothing was written",
            a.tests.display()
        )));
    }
    if let Some(out) = &a.output {
        std::fs::write(out, soil_toml(&fit, &a.tests, a.name.as_deref()))
            .with_context(|| format!("cannot write {}", out.display()))?;
    }
    let figs = figures(&fit, &tests, opts.fast_velocity);
    let written = match &a.plot {
        Some(prefix) => write_pngs(prefix, &figs)?,
        None => Vec::new(),
    };
    if let Some(rrd) = &a.rrd {
        let mut notes = vec![("fit", format!("```\n{}```", table(&fit, &tests)))];
        notes.push((
            "soil section",
            format!(
                "```toml\n{}```",
                soil_toml(&fit, &a.tests, a.name.as_deref())
            ),
        ));
        let name = format!("fit-soil {}", a.tests.display());
        plot::write_rrd(rrd, &name, &figs, &notes)?;
    }
    if a.json {
        let mut v = to_json(&fit, &tests, &a.tests);
        v["plots"] = json!(
            written
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
        );
        v["recording"] = json!(a.rrd.as_ref().map(|p| p.display().to_string()));
        outln!("{}", output::json_text(&v)?);
    } else {
        out!("{}", table(&fit, &tests));
        for p in &written {
            outln!("plot: {}", p.display());
        }
        if let Some(p) = &a.rrd {
            outln!("recording: {}", p.display());
        }
    }
    Ok(Outcome::Done)
}
