//! Arguments shared by every command: the scene, `--set`, output format, units; and
//! reading quantities with units from the command line.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use tracksteer::model::Turn;
use tracksteer::scene::{Compiled, Scene};
use tracksteer::units::{Dimension, System, parse_quantity};

/// The scene and how to print.
#[derive(Debug, clap::Args)]
pub struct Common {
    /// The scene file (TOML; see scenes/).
    pub scene: PathBuf,
    /// Override a scene value, same syntax as the file: --set vehicle.sprocket_power="120 kW"
    /// (repeatable; bare words are strings).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
    /// Machine-readable JSON on stdout, SI units.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// CSV on stdout, SI units (columns named as the flattened JSON keys).
    #[arg(long)]
    pub csv: bool,
    /// Human output in the report's US units (ft, ft/s, lbf, psi, hp) instead of SI.
    #[arg(long)]
    pub us: bool,
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// A readable table.
    Human(System),
    /// JSON, SI.
    Json,
    /// CSV, SI.
    Csv,
}

impl Common {
    /// The chosen format.
    pub fn format(&self) -> Format {
        if self.json {
            Format::Json
        } else if self.csv {
            Format::Csv
        } else if self.us {
            Format::Human(System::Us)
        } else {
            Format::Human(System::Si)
        }
    }

    /// Loads and compiles the scene with the overrides.
    pub fn load(&self) -> Result<(Scene, Compiled)> {
        let scene = Scene::load(&self.scene, &self.set)?;
        let compiled = scene.compile()?;
        Ok((scene, compiled))
    }
}

/// A quantity from the command line (`64ft`, `"8 m/s"`, or a plain SI number).
pub fn quantity(flag: &str, text: &str, dim: Dimension) -> Result<f64> {
    parse_quantity(text, dim).with_context(|| format!("{flag} {text}"))
}

/// A comma-separated list of quantities.
pub fn quantities(flag: &str, text: &str, dim: Dimension) -> Result<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| quantity(flag, s, dim))
        .collect::<Result<_>>()?;
    if v.is_empty() {
        bail!("{flag} {text}: no values");
    }
    Ok(v)
}

/// A list `a,b,c` or a range `start:stop:step` (inclusive of `stop` within rounding).
pub fn list_or_range(flag: &str, text: &str, dim: Dimension) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    match parts.as_slice() {
        [start, stop, step] => {
            let (a, b, h) = (
                quantity(flag, start, dim)?,
                quantity(flag, stop, dim)?,
                quantity(flag, step, dim)?,
            );
            if !(h.is_finite() && h > 0.0 && b >= a) {
                bail!("{flag} {text}: expected start:stop:step with stop >= start and step > 0");
            }
            let n = ((b - a) / h + 1e-9).floor();
            if n > 10_000.0 {
                bail!("{flag} {text}: more than 10000 values");
            }
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let n = n as usize;
            #[allow(clippy::cast_precision_loss)]
            Ok((0..=n).map(|k| a + k as f64 * h).collect())
        }
        [_] => quantities(flag, text, dim),
        _ => bail!("{flag} {text}: expected a list a,b,c or a range start:stop:step"),
    }
}

/// `left` or `right`.
pub fn turn(text: &str) -> Result<Turn> {
    match text.trim().to_ascii_lowercase().as_str() {
        "left" | "l" => Ok(Turn::Left),
        "right" | "r" => Ok(Turn::Right),
        other => bail!("--turn {other}: expected left or right"),
    }
}
