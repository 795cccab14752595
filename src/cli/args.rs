//! Arguments shared by every command: the scene, `--set`, output format, units; and
//! reading quantities with units from the command line.

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::model::Turn;
use crate::scene::{Compiled, Scene};
use crate::units::{Dimension, System, parse_quantity};
use anyhow::{Context, Result, bail};

/// The scene and how to print.
#[derive(Debug, clap::Args)]
#[expect(
    clippy::doc_markdown,
    reason = "clap prints these doc comments as the --help text, where backticks would show"
)]
pub struct Common {
    /// The scene file (TOML; see scenes/).
    pub scene: PathBuf,
    /// Override a scene value, same syntax as the file: --set vehicle.sprocket_power="120 kW"
    /// (repeatable; bare words are strings).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    pub set: Vec<String>,
    /// Machine-readable JSON on stdout, SI units, with the run's `inputs`.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// CSV on stdout, SI units (columns named as the flattened JSON keys), after a `#`
    /// comment block of the run's inputs.
    #[arg(long)]
    pub csv: bool,
    /// Human output in the report's US units (ft, ft/s, lbf, psi, hp) instead of SI
    /// (refused with --json and --csv, which are always SI).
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

    /// Loads and compiles the scene with the overrides (after refusing `--us` with
    /// `--json` or `--csv`).
    pub fn load(&self) -> Result<(Scene, Compiled)> {
        self.check_units()?;
        let scene = Scene::load(&self.scene, &self.set)?;
        let compiled = scene.compile()?;
        Ok((scene, compiled))
    }
}

impl Common {
    /// `--us` goes with the readable tables only: JSON and CSV are always SI, so that a
    /// column means one unit whatever the flags.
    ///
    /// # Errors
    /// `--us` with `--json` or `--csv`.
    pub fn check_units(&self) -> Result<()> {
        if self.us && (self.json || self.csv) {
            bail!(
                "--us with --{}: JSON and CSV are always in SI base units (m, m/s, N, Pa, W, rad; docs/guide/output.md); --us applies to the readable tables only: drop --us, or drop --{}",
                if self.json { "json" } else { "csv" },
                if self.json { "json" } else { "csv" }
            );
        }
        Ok(())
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
    if v.len() > 10_000 {
        bail!("{flag}: {} values; at most 10000", v.len());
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
            let n = n as usize;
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

/// Most output samples (time points) one run may write: duration x rate.
pub const MAX_SAMPLES: f64 = 1e6;

/// The number of output samples of a run of `duration` at `rate` (both already checked
/// finite and > 0), refused above [`MAX_SAMPLES`] with the cap and how to split the run.
pub fn output_samples(duration: f64, rate: f64) -> Result<u64> {
    let n = (duration * rate).ceil() + 1.0;
    if !(n.is_finite() && n <= MAX_SAMPLES) {
        bail!(
            "a run of {} s at {} Hz would write {} samples; at most {} per run: lower --rate or split the run into shorter --duration parts",
            super::output::sig(duration),
            super::output::sig(rate),
            super::output::sig(n),
            super::output::sig(MAX_SAMPLES)
        );
    }
    Ok(n as u64)
}

/// Longest word (run of non-blank characters) quoted whole in a message.
const LONG_WORD: usize = 60;

/// `message` with every word longer than 60 characters cut to its first 40 and last 10
/// characters around a count of what was left out, so that a 30 kB unit string or a
/// 300-digit number is not repeated in full.
pub fn shorten(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4096));
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        let n = word.chars().count();
        if n > LONG_WORD {
            let head: String = word.chars().take(40).collect();
            let tail: String = word.chars().skip(n - 10).collect();
            _ = write!(out, "{head}…[{} characters]…{tail}", n - 50);
        } else {
            out.push_str(word);
        }
        word.clear();
    };
    for c in message.chars() {
        if c.is_whitespace() {
            flush(&mut word, &mut out);
            out.push(c);
        } else {
            word.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_words_are_cut_short_words_kept() {
        let long = "9".repeat(300);
        let m = shorten(&format!("--radius {long} m: bad"));
        assert!(m.starts_with("--radius 9999"), "{m}");
        assert!(m.contains("[250 characters]"), "{m}");
        assert!(m.ends_with(" m: bad"), "{m}");
        assert!(m.chars().count() < 120, "{m}");
        assert_eq!(shorten("a b  c"), "a b  c");
    }

    #[test]
    fn sample_cap() {
        assert_eq!(output_samples(60.0, 10.0).ok(), Some(601));
        assert!(output_samples(1e9, 10.0).is_err());
        assert!(output_samples(5.0, 1e300).is_err());
        let e = output_samples(1e6, 10.0)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            e.contains("at most 1e+06") || e.contains("1000000") || e.contains("1e6"),
            "{e}"
        );
    }
}
