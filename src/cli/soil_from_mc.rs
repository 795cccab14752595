//! `tracksteer soil-from-mc`: a soil file from Mohr-Coulomb data (`c`, `phi`, Janosi's `K`,
//! optionally a saturation stress), in the `from = "mohr-coulomb"` form a scene `use`s,
//! with the converted constants recorded in its comments (docs/model.md section 12).

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::model::mohr_coulomb::{DEFAULT_REFERENCE_STRESS, DEFAULT_SATURATION, MohrCoulomb};
use crate::model::registry;
use crate::model::soil::strength;
use crate::model::{Model, Soil};
use crate::units::{self, Dimension, System, tidy_number};
use anyhow::{Context, Result};
use serde_json::json;

use super::Outcome;
use super::args;
use super::output::{self, num};

/// Options of `soil-from-mc`.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Args {
    /// Cohesion c (e.g. "1.04 kPa", "0.15 psi"); 0 for a dry sand.
    #[arg(long, allow_hyphen_values = true, value_name = "C")]
    pub c: String,
    /// Angle of internal friction phi, in (0, 60) deg (e.g. "28 deg").
    #[arg(long, allow_hyphen_values = true, value_name = "PHI")]
    pub phi: String,
    /// Janosi's shear-deformation modulus K (e.g. "2.5 cm"); G = tau_M / K.
    #[arg(long, allow_hyphen_values = true, value_name = "K")]
    pub k: String,
    /// Normal stress at which the strength stops rising, S = 1/N (default 1 MPa: the
    /// envelope is Mohr-Coulomb's within 2 % up to 40 kPa).
    #[arg(long, allow_hyphen_values = true, value_name = "S")]
    pub saturation: Option<String>,
    /// Normal stress at which G = tau_M / K is matched (default 40 kPa, about the M113's
    /// ground pressure).
    #[arg(long, allow_hyphen_values = true, value_name = "P")]
    pub reference_stress: Option<String>,
    /// Name of the soil in the file.
    #[arg(long)]
    pub name: Option<String>,
    /// Where the data come from, written as the file's `source`.
    #[arg(long)]
    pub source: Option<String>,
    /// Write the soil file here (a scene then says `[soil] use = "PATH"`); without it the
    /// file is printed.
    #[arg(short = 'o', long = "output", value_name = "SOIL.TOML")]
    pub output: Option<PathBuf>,
    /// JSON on stdout (SI): the inputs and the converted constants.
    #[arg(long)]
    pub json: bool,
}

fn pressure(si: f64) -> String {
    format!("{} kPa", tidy_number((si / 1e3 * 1e4).round() / 1e4))
}

/// The soil file: the Mohr-Coulomb form, with the conversion in its comments.
fn file_text(a: &Args, mc: &MohrCoulomb, soil: &Soil) -> String {
    let mut t = String::new();
    let name = a.name.clone().unwrap_or_else(|| {
        format!(
            "Mohr-Coulomb soil, c = {}, phi = {:.1} deg",
            pressure(mc.c),
            mc.phi.to_degrees()
        )
    });
    let _ = writeln!(
        t,
        "# Written by `tracksteer soil-from-mc` {}: a soil from Mohr-Coulomb data.",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        t,
        "# Read by a scene as [soil] use = \"<this file>\"; converted when read (docs/model.md section 12):"
    );
    for (sym, key, x) in [
        ("A = c + S tan(phi)", "soil.a", soil.a),
        ("M = S tan(phi)    ", "soil.m", soil.m),
        ("N = 1 / S         ", "soil.n", soil.n),
        ("G = tau_M(p_ref)/K", "soil.g", soil.g),
    ] {
        let _ = writeln!(
            t,
            "#   {sym} = {} ({})",
            display(key, x, System::Si),
            display(key, x, System::Us)
        );
    }
    let _ = writeln!(
        t,
        "#   C_d = Lambda = 0 (no rate data: the static strength A1)"
    );
    let _ = writeln!(
        t,
        "# Strength: {} at 10 kPa, {} at 50 kPa (Mohr-Coulomb: {}, {}).",
        display("soil.a", strength(soil, 10e3, 0.0), System::Si),
        display("soil.a", strength(soil, 50e3, 0.0), System::Si),
        display("soil.a", mc.strength(10e3), System::Si),
        display("soil.a", mc.strength(50e3), System::Si),
    );
    let _ = writeln!(
        t,
        "# G is a field value: a scene using this soil runs without the shear-box correction.\n"
    );
    let _ = writeln!(t, "[soil]");
    let _ = writeln!(t, "name = {}", toml_string(&name));
    let source = a
        .source
        .clone()
        .unwrap_or_else(|| "given to tracksteer soil-from-mc".to_owned());
    let _ = writeln!(t, "source = {}", toml_string(&source));
    let _ = writeln!(t, "from = \"mohr-coulomb\"");
    let _ = writeln!(t, "c = {}   # given", toml_string(&a.c));
    let _ = writeln!(t, "phi = {}   # given", toml_string(&a.phi));
    let _ = writeln!(t, "k = {}   # given", toml_string(&a.k));
    match &a.saturation {
        Some(s) => {
            let _ = writeln!(t, "saturation = {}   # given", toml_string(s));
        }
        None => {
            let _ = writeln!(
                t,
                "# saturation = \"{}\"   # the default",
                pressure(DEFAULT_SATURATION)
            );
        }
    }
    match &a.reference_stress {
        Some(s) => {
            let _ = writeln!(t, "reference_stress = {}   # given", toml_string(s));
        }
        None => {
            let _ = writeln!(
                t,
                "# reference_stress = \"{}\"   # the default",
                pressure(DEFAULT_REFERENCE_STRESS)
            );
        }
    }
    t
}

/// `si` of registry parameter `key` in its display unit of `sys`, 4 significant digits.
fn display(key: &str, si: f64, sys: System) -> String {
    let Some(p) = registry::param(key) else {
        return output::sig(si);
    };
    let unit = match sys {
        System::Si => p.units.si,
        System::Us => p.units.us,
    };
    let factor = units::unit_factor(unit, p.dimension).unwrap_or(1.0);
    format!("{} {unit}", output::sig(si / factor))
}

fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

/// Runs `soil-from-mc`.
///
/// # Errors
/// An input with a wrong unit or out of range (naming the option and its range); a
/// converted soil the model refuses; a file that cannot be written.
pub fn run(a: &Args) -> Result<Outcome> {
    let q = |flag: &str, text: &str, d| args::quantity(flag, text, d);
    let mc = MohrCoulomb {
        c: q("--c", &a.c, Dimension::Pressure)?,
        phi: q("--phi", &a.phi, Dimension::Angle)?,
        k: q("--k", &a.k, Dimension::Length)?,
        saturation: match &a.saturation {
            Some(s) => q("--saturation", s, Dimension::Pressure)?,
            None => DEFAULT_SATURATION,
        },
        reference_stress: match &a.reference_stress {
            Some(s) => q("--reference-stress", s, Dimension::Pressure)?,
            None => DEFAULT_REFERENCE_STRESS,
        },
    };
    let soil = mc.to_soil().map_err(|e| {
        let flag = format!(
            "--{}",
            e.field.trim_start_matches("soil.").replace('_', "-")
        );
        anyhow::anyhow!("{flag}: {}", e.message())
    })?;
    soil.validate().map_err(|e| {
        anyhow::anyhow!(
            "the converted soil is outside the model's range: {}: {} (a smaller --saturation lowers A)",
            e.field,
            e.message()
        )
    })?;
    // The conversion is for this model: check it builds one with the report's vehicle.
    let _ = Model::new(
        crate::presets::m113(),
        soil.clone(),
        crate::model::Ground::default(),
        crate::model::Options::default(),
    )
    .context("the converted soil does not make a model")?;
    let text = file_text(a, &mc, &soil);
    if let Some(out) = &a.output {
        std::fs::write(out, &text).with_context(|| format!("cannot write {}", out.display()))?;
    }
    if a.json {
        let v = json!({
            "inputs": {
                "c": num(mc.c), "phi": num(mc.phi), "k": num(mc.k),
                "saturation": num(mc.saturation), "reference_stress": num(mc.reference_stress),
            },
            "soil": {
                "a": num(soil.a), "m": num(soil.m), "n": num(soil.n),
                "c_d": num(soil.c_d), "lambda": num(soil.lambda), "g": num(soil.g),
            },
            "strength_10kpa": num(strength(&soil, 10e3, 0.0)),
            "strength_50kpa": num(strength(&soil, 50e3, 0.0)),
            "shear_box_correction": false,
            "file": a.output.as_ref().map(|p| p.display().to_string()),
        });
        outln!("{}", output::json_text(&v)?);
    } else if let Some(out) = &a.output {
        for l in text.lines().take(10) {
            outln!("{l}");
        }
        outln!("written: {}", out.display());
    } else {
        out!("{text}");
    }
    Ok(Outcome::Done)
}
