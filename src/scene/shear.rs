//! Direct-shear test files for `fit-soil`: one row per test, and optionally one curve file
//! per test. Read with the crate's one CSV reader ([`super::csv`]); every error names the
//! file, the line and the column.
//!
//! Test file columns (a header cell may carry a unit, `normal_load (lbf)`; a plain number
//! is SI):
//!
//! | column | dimension | |
//! |---|---|---|
//! | `test` | text | optional label |
//! | `rate` | `slow` or `fast` | optional if `velocity` is given: then a test below 0.05 in/s is slow |
//! | `normal_stress`, or `normal_load` with `area` | pressure; force, area | area per row, else the reader's default (16 in^2, the 4 x 4 in box) |
//! | `shear_stress` (`peak_shear_stress`), or `shear_load` (`peak_shear_load`) | pressure; force | the peak, or the value at 15 % strain where there is none |
//! | `velocity` | speed | deformation velocity, optional |
//! | `initial_slope` | stiffness | optional (else from the curve) |
//! | `curve` | path | optional: a CSV `deformation (in),shear_stress (psi)` (or `shear_load`), relative to the test file |

use std::path::Path;

use super::csv::{CsvFile, NumColumn, Row};
use super::table::TableError;
use crate::calibrate::soil::{Rate, ShearTest};
use crate::units::{Dimension, IN};

/// A test without a `rate` column is slow below this deformation velocity, m/s (0.05 in/s;
/// the report's fast tests ran at about 0.5-1 in/s, paragraph 5).
pub const SLOW_BELOW: f64 = 0.05 * IN;

const EXPECTED: &str = "test,rate,normal_stress (psi),shear_stress (psi)[,velocity (in/s),initial_slope (psi/in),curve]";
const CURVE_EXPECTED: &str = "deformation (in),shear_stress (psi)";

fn nonnegative(csv: &CsvFile, row: &Row, col: &NumColumn) -> Result<f64, TableError> {
    let v = csv.number(row, col)?;
    if v < 0.0 {
        return Err(csv.error(
            Some(row.line),
            format!(
                "column `{}`: {} must not be negative",
                col.name,
                row.cell(col.index)
            ),
        ));
    }
    Ok(v)
}

fn positive(csv: &CsvFile, row: &Row, col: &NumColumn) -> Result<Option<f64>, TableError> {
    match csv.optional_number(row, col)? {
        Some(v) if v <= 0.0 => Err(csv.error(
            Some(row.line),
            format!(
                "column `{}`: {} must be positive",
                col.name,
                row.cell(col.index)
            ),
        )),
        other => Ok(other),
    }
}

/// Reads a curve file; `area` (m^2) converts a `shear_load` column to stress.
///
/// # Errors
/// As the test file: missing column, bad or negative number.
pub fn read_curve(path: &Path, area: f64) -> Result<Vec<(f64, f64)>, TableError> {
    let csv = CsvFile::read_as(path, "a shear-curve CSV", CURVE_EXPECTED)?;
    let d = csv.required(
        &["deformation", "displacement", "delta"],
        Dimension::Length,
        None,
        CURVE_EXPECTED,
    )?;
    let stress = csv.numeric(&["shear_stress", "tau"], Dimension::Pressure, None)?;
    let load = csv.numeric(&["shear_load"], Dimension::Force, None)?;
    let (col, per_area) = match (stress, load) {
        (Some(s), _) => (s, 1.0),
        (None, Some(l)) => (l, 1.0 / area),
        (None, None) => {
            return Err(csv.error(
                Some(csv.header_line),
                format!("the header has no column `shear_stress` or `shear_load`; expected {CURVE_EXPECTED}"),
            ));
        }
    };
    let mut out = Vec::with_capacity(csv.rows.len());
    for row in &csv.rows {
        out.push((
            nonnegative(&csv, row, &d)?,
            nonnegative(&csv, row, &col)? * per_area,
        ));
    }
    if out.is_empty() {
        return Err(csv.error(None, "no curve points"));
    }
    Ok(out)
}

/// Reads a direct-shear test file (columns in the module doc); `default_area` (m^2) is the
/// box area for loads when there is no `area` column.
///
/// # Errors
/// A missing column or value, a bad, non-finite or negative number, an unknown rate, an
/// unreadable curve file; each placed by file, line and column.
#[expect(
    clippy::too_many_lines,
    reason = "one check per column and row rule, each with its own located error"
)]
pub fn read_shear_tests(path: &Path, default_area: f64) -> Result<Vec<ShearTest>, TableError> {
    let csv = CsvFile::read_as(path, "a shear-test CSV (fit-soil)", EXPECTED)?;
    let here = Some(csv.header_line);
    let sigma = csv.numeric(&["normal_stress", "sigma"], Dimension::Pressure, None)?;
    let load = csv.numeric(&["normal_load"], Dimension::Force, None)?;
    let area = csv.numeric(&["area"], Dimension::Area, None)?;
    let tau = csv.numeric(
        &["shear_stress", "peak_shear_stress", "tau"],
        Dimension::Pressure,
        None,
    )?;
    let shear_load = csv.numeric(&["shear_load", "peak_shear_load"], Dimension::Force, None)?;
    let velocity = csv.numeric(&["velocity"], Dimension::Speed, None)?;
    let slope = csv.numeric(&["initial_slope"], Dimension::Stiffness, None)?;
    let rate = csv.find(&["rate"]);
    let label = csv.find(&["test"]);
    let curve = csv.find(&["curve"]);
    if sigma.is_none() && load.is_none() {
        return Err(csv.error(
            here,
            format!(
                "the header has no column `normal_stress` (or `normal_load`); expected {EXPECTED}"
            ),
        ));
    }
    if tau.is_none() && shear_load.is_none() {
        return Err(csv.error(
            here,
            format!(
                "the header has no column `shear_stress` (or `shear_load`); expected {EXPECTED}"
            ),
        ));
    }
    if rate.is_none() && velocity.is_none() {
        return Err(csv.error(
            here,
            format!(
                "the header has no column `rate` (slow/fast) or `velocity`; expected {EXPECTED}"
            ),
        ));
    }
    let base = path.parent().unwrap_or(Path::new(""));
    let mut tests = Vec::with_capacity(csv.rows.len());
    for row in &csv.rows {
        let at = format!("{}:{}", csv.path, row.line);
        let area = match &area {
            Some(c) => positive(&csv, row, c)?.unwrap_or(default_area),
            None => default_area,
        };
        let sigma = match (&sigma, &load) {
            (Some(c), _) => nonnegative(&csv, row, c)?,
            (None, Some(c)) => nonnegative(&csv, row, c)? / area,
            (None, None) => 0.0,
        };
        let tau = match (&tau, &shear_load) {
            (Some(c), _) => nonnegative(&csv, row, c)?,
            (None, Some(c)) => nonnegative(&csv, row, c)? / area,
            (None, None) => 0.0,
        };
        let v = match &velocity {
            Some(c) => positive(&csv, row, c)?,
            None => None,
        };
        let rate = match rate.map(|k| row.cell(k).to_ascii_lowercase()) {
            Some(w) if w == "slow" || w == "static" => Rate::Slow,
            Some(w) if w == "fast" || w == "dynamic" => Rate::Fast,
            Some(w) if !w.is_empty() => {
                return Err(csv.error(
                    Some(row.line),
                    format!("column `rate`: `{w}` is neither slow nor fast"),
                ));
            }
            _ => match v {
                Some(v) if v < SLOW_BELOW => Rate::Slow,
                Some(_) => Rate::Fast,
                None => {
                    return Err(csv.error(
                        Some(row.line),
                        "column `rate`: missing value (slow or fast), and no velocity",
                    ));
                }
            },
        };
        let initial_slope = match &slope {
            Some(c) => positive(&csv, row, c)?,
            None => None,
        };
        let curve = match curve.map(|k| row.cell(k)).filter(|s| !s.is_empty()) {
            Some(file) => read_curve(&base.join(file), area)?,
            None => Vec::new(),
        };
        let name = label.map(|k| row.cell(k)).filter(|s| !s.is_empty());
        tests.push(ShearTest {
            label: name.map_or(at.clone(), |n| format!("{at} (test {n})")),
            sigma,
            tau,
            rate,
            velocity: v,
            initial_slope,
            curve,
        });
    }
    if tests.is_empty() {
        return Err(csv.error(None, "no tests"));
    }
    Ok(tests)
}
