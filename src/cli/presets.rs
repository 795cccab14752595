//! `tracksteer presets`: the library of vehicles and soils (`scenes/vehicles`,
//! `scenes/soils`, built in), with each file's name, source and key figures, and where it
//! lies outside the report's experience; as a table, `--json` or `--csv`.

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::model::soil::strength;
use crate::model::validity::mean_ground_pressure;
use crate::presets::experience;
use crate::scene::library::{self, BUILTIN, Entry, Kind};
use crate::units::{Dimension, System};
use anyhow::{Context, Result};
use serde_json::{Value, json};

use super::Outcome;
use super::output::{self, num};

/// Options of `presets`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// List the library files in this folder (its `vehicles/` and `soils/`, or the folder
    /// itself) instead of the built-in library.
    #[arg(long, value_name = "DIR")]
    pub dir: Option<PathBuf>,
    /// JSON on stdout (SI).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// CSV on stdout (SI), one row per file.
    #[arg(long)]
    pub csv: bool,
    /// The table in US units (psi, in, lbf, hp); JSON and CSV are SI.
    #[arg(long, conflicts_with_all = ["json", "csv"])]
    pub us: bool,
}

/// The files to list: the built-in library, or the `.toml` files of `dir`.
fn files(dir: Option<&PathBuf>) -> Result<Vec<String>> {
    let Some(dir) = dir else {
        return Ok(BUILTIN.iter().map(|b| b.path.to_owned()).collect());
    };
    let mut out = Vec::new();
    let mut folders = vec![dir.clone()];
    for sub in ["vehicles", "soils"] {
        if dir.join(sub).is_dir() {
            folders.push(dir.join(sub));
        }
    }
    for f in folders {
        let rd = std::fs::read_dir(&f).with_context(|| format!("cannot list {}", f.display()))?;
        for e in rd.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "toml") {
                let text = std::fs::read_to_string(&p).unwrap_or_default();
                if Kind::of(&p.display().to_string(), &text).is_some() {
                    out.push(p.display().to_string());
                }
            }
        }
    }
    out.sort();
    Ok(out)
}

fn vehicle_json(e: &Entry) -> Value {
    let v = &e.compiled.model.vehicle;
    json!({
        "weight": num(v.weight),
        "mass": num(v.weight / crate::model::params::STANDARD_GRAVITY),
        "ground_pressure": num(mean_ground_pressure(&e.compiled.model)),
        "contact_length": num(v.contact_length),
        "track_width": num(v.track_width),
        "tread": num(v.tread),
        "tread_over_length": num(v.tread / v.contact_length),
        "sprocket_power": num(v.sprocket_power),
    })
}

fn soil_json(e: &Entry) -> Value {
    let s = &e.compiled.model.soil;
    json!({
        "form": if e.mohr_coulomb { "mohr-coulomb" } else { "model constants" },
        "cohesion": num(s.a - s.m),
        "strength_10kpa": num(strength(s, 10e3, 0.0)),
        "strength_50kpa": num(strength(s, 50e3, 0.0)),
        "g": num(s.g),
        "shear_box_correction": e.compiled.model.options.shear_box_correction,
    })
}

fn notes(e: &Entry) -> Vec<String> {
    match e.kind {
        Kind::Vehicle => experience::vehicle(&e.compiled.model.vehicle),
        Kind::Soil => experience::soil(&e.compiled.model.soil),
    }
}

fn row(e: &Entry) -> Value {
    let figures = match e.kind {
        Kind::Vehicle => vehicle_json(e),
        Kind::Soil => soil_json(e),
    };
    json!({
        "file": e.path,
        "kind": e.kind.section(),
        "name": e.name,
        "source": e.source,
        "figures": figures,
        "outside_experience": notes(e),
    })
}

fn table(entries: &[Entry], sys: System) -> String {
    let show = |x: f64, d: Dimension| output::show(x, d, sys);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Vehicles (figures with the companion soil {}):",
        library::COMPANION_SOIL
    );
    for e in entries.iter().filter(|e| e.kind == Kind::Vehicle) {
        let v = &e.compiled.model.vehicle;
        let _ = writeln!(t, "  {}  {}", e.path, e.name);
        let _ = writeln!(
            t,
            "      weight {}, ground pressure {}, L {}, B {}, B/L {:.2}, power {}",
            show(v.weight, Dimension::Force),
            show(mean_ground_pressure(&e.compiled.model), Dimension::Pressure),
            show(v.contact_length, Dimension::Length),
            show(v.tread, Dimension::Length),
            v.tread / v.contact_length,
            show(v.sprocket_power, Dimension::Power),
        );
        let _ = writeln!(t, "      source: {}", e.source);
        for n in notes(e) {
            let _ = writeln!(t, "      outside the report's experience: {n}");
        }
    }
    let _ = writeln!(t, "Soils:");
    for e in entries.iter().filter(|e| e.kind == Kind::Soil) {
        let s = &e.compiled.model.soil;
        let _ = writeln!(t, "  {}  {}", e.path, e.name);
        let _ = writeln!(
            t,
            "      {}: cohesion {}, strength {} at 10 kPa, {} at 50 kPa",
            if e.mohr_coulomb {
                "from Mohr-Coulomb"
            } else {
                "model constants"
            },
            show(s.a - s.m, Dimension::Pressure),
            show(strength(s, 10e3, 0.0), Dimension::Pressure),
            show(strength(s, 50e3, 0.0), Dimension::Pressure),
        );
        let _ = writeln!(t, "      source: {}", e.source);
        for n in notes(e) {
            let _ = writeln!(t, "      outside the report's experience: {n}");
        }
    }
    t
}

/// Runs `presets`.
///
/// # Errors
/// A folder that cannot be listed; a library file that does not read (placed in it).
pub fn run(a: &Args) -> Result<Outcome> {
    let mut entries = Vec::new();
    for f in files(a.dir.as_ref())? {
        entries.push(library::entry(&f).map_err(|e| anyhow::anyhow!("{e}"))?);
    }
    let rows: Vec<Value> = entries.iter().map(row).collect();
    if a.json {
        outln!("{}", output::json_text(&json!({ "presets": rows }))?);
    } else if a.csv {
        out!("{}", csv(&rows));
    } else {
        let sys = if a.us { System::Us } else { System::Si };
        out!("{}", table(&entries, sys));
    }
    Ok(Outcome::Done)
}

/// The columns of the CSV: every figure of either kind (empty where it does not apply).
const CSV_FIGURES: [&str; 13] = [
    "weight",
    "mass",
    "ground_pressure",
    "contact_length",
    "track_width",
    "tread",
    "tread_over_length",
    "sprocket_power",
    "form",
    "cohesion",
    "strength_10kpa",
    "strength_50kpa",
    "g",
];

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

fn csv(rows: &[Value]) -> String {
    let mut t = String::from("file,kind,name,source");
    for f in CSV_FIGURES {
        t.push(',');
        t.push_str(f);
    }
    t.push_str(",outside_experience\n");
    for r in rows {
        let text = |v: &Value| match v {
            Value::String(s) => s.clone(),
            Value::Null => String::new(),
            other => other.to_string(),
        };
        let mut cells: Vec<String> = ["file", "kind", "name", "source"]
            .iter()
            .map(|k| field(&text(&r[k])))
            .collect();
        for f in CSV_FIGURES {
            cells.push(field(&text(&r["figures"][f])));
        }
        let notes: Vec<String> = r["outside_experience"]
            .as_array()
            .map(|a| a.iter().map(text).collect())
            .unwrap_or_default();
        cells.push(field(&notes.join("; ")));
        t.push_str(&cells.join(","));
        t.push('\n');
    }
    t
}
