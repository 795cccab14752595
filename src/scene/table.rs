//! Data files named by a scene: the report's Fourier coefficient tables (Eq. 1) and
//! sampled track speeds. Errors name the file and, for a bad row, its line.

use std::path::Path;

use super::csv::CsvFile;
use crate::units::Dimension;

/// A problem with a data file: the file, the line (from 1) if one is concerned, and what.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}{}: {message}", path, line.map_or(String::new(), |l| format!(":{l}")))]
pub struct TableError {
    /// The file, as resolved.
    pub path: String,
    /// The line, from 1.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

/// The columns of one Fourier table (the report's Tables 5–13), as printed: `A_i`, `B_i`
/// for `i = 1..n` of the outer and the inner track, in the table's length unit.
#[derive(Clone, Debug, PartialEq)]
pub struct FourierTable {
    /// Outer track `A_1..A_n`.
    pub outer_a: Vec<f64>,
    /// Outer track `B_1..B_n`.
    pub outer_b: Vec<f64>,
    /// Inner track `A_1..A_n`.
    pub inner_a: Vec<f64>,
    /// Inner track `B_1..B_n`.
    pub inner_b: Vec<f64>,
}

/// Reads a Fourier table CSV with the columns `i,outer_A,outer_B,inner_A,inner_B` (others
/// are ignored), rows `i = 1, 2, ..., n` in order.
///
/// # Errors
/// The file is missing or unreadable, a column is missing, a row has a bad number or is
/// out of order, or there are no rows.
pub fn read_fourier(path: &Path) -> Result<FourierTable, TableError> {
    const EXPECTED: &str = "i,outer_A,outer_B,inner_A,inner_B";
    let csv = CsvFile::read_as(path, "a Fourier-table CSV", EXPECTED)?;
    let names = ["i", "outer_a", "outer_b", "inner_a", "inner_b"];
    let mut cols = Vec::with_capacity(names.len());
    for name in names {
        cols.push(csv.required(&[name], Dimension::Dimensionless, None, EXPECTED)?);
    }
    let mut table = FourierTable {
        outer_a: Vec::new(),
        outer_b: Vec::new(),
        inner_a: Vec::new(),
        inner_b: Vec::new(),
    };
    for row in &csv.rows {
        let mut values = [0.0f64; 5];
        for (v, col) in values.iter_mut().zip(&cols) {
            *v = csv.number(row, col)?;
        }
        let [i, oa, ob, ia, ib] = values;
        let expected = (table.outer_a.len() + 1) as f64;
        if (i - expected).abs() > 0.0 {
            return Err(csv.error(
                Some(row.line),
                format!("row i = {i} out of order; expected i = {expected}"),
            ));
        }
        table.outer_a.push(oa);
        table.outer_b.push(ob);
        table.inner_a.push(ia);
        table.inner_b.push(ib);
    }
    if table.outer_a.is_empty() {
        return Err(csv.error(None, "no coefficient rows"));
    }
    Ok(table)
}

/// Sampled track speeds: times (s) and `[left, right]` speeds (m/s).
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedSamples {
    /// Times, s.
    pub times: Vec<f64>,
    /// Left track speeds, m/s.
    pub left: Vec<f64>,
    /// Right track speeds, m/s.
    pub right: Vec<f64>,
}

/// Reads track speeds from a CSV with a header naming the columns `time`, `left` and
/// `right`, each optionally with a unit: `time (s),left (ft/s),right (ft/s)`. Columns
/// without a unit are in s and in `default_speed_unit` (m/s if `None`).
///
/// # Errors
/// Missing file, missing column, unknown unit, bad number, times not increasing.
pub fn read_samples(
    path: &Path,
    default_speed_unit: Option<&str>,
) -> Result<SpeedSamples, TableError> {
    const EXPECTED: &str = "time (s),left (m/s),right (m/s)";
    let csv = CsvFile::read_as(path, "a track-speed CSV", EXPECTED)?;
    let time = csv.required(&["time", "t"], Dimension::Time, None, EXPECTED)?;
    let left = csv.required(&["left"], Dimension::Speed, default_speed_unit, EXPECTED)?;
    let right = csv.required(&["right"], Dimension::Speed, default_speed_unit, EXPECTED)?;
    let mut out = SpeedSamples {
        times: Vec::new(),
        left: Vec::new(),
        right: Vec::new(),
    };
    for row in &csv.rows {
        let t = csv.number(row, &time)?;
        if out.times.last().is_some_and(|&last| t <= last) {
            return Err(csv.error(
                Some(row.line),
                format!("column `{}`: times must increase strictly", time.name),
            ));
        }
        out.times.push(t);
        out.left.push(csv.number(row, &left)?);
        out.right.push(csv.number(row, &right)?);
    }
    if out.times.is_empty() {
        return Err(csv.error(None, "no samples"));
    }
    Ok(out)
}
