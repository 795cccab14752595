//! Data files named by a scene: the report's Fourier coefficient tables (Eq. 1) and
//! sampled track speeds. Errors name the file and, for a bad row, its line.

use std::path::Path;

use crate::units::{Dimension, unit_factor};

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

fn read(path: &Path) -> Result<String, TableError> {
    std::fs::read_to_string(path).map_err(|e| TableError {
        path: path.display().to_string(),
        line: None,
        message: format!("cannot read: {e}"),
    })
}

/// Lines that carry data: `(line number, cells)`, skipping blanks and `#` comments.
fn rows(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(i, l)| {
        let l = l.trim();
        (!l.is_empty() && !l.starts_with('#'))
            .then(|| (i + 1, l.split(',').map(str::trim).collect()))
    })
}

fn column(header: &[&str], name: &str) -> Option<usize> {
    header.iter().position(|h| h.eq_ignore_ascii_case(name))
}

/// Reads a Fourier table CSV with the columns `i,outer_A,outer_B,inner_A,inner_B` (others
/// are ignored), rows `i = 1, 2, ..., n` in order.
///
/// # Errors
/// The file is missing or unreadable, a column is missing, a row has a bad number or is
/// out of order, or there are no rows.
pub fn read_fourier(path: &Path) -> Result<FourierTable, TableError> {
    let text = read(path)?;
    let err = |line: Option<usize>, message: String| TableError {
        path: path.display().to_string(),
        line,
        message,
    };
    let mut it = rows(&text);
    let Some((hline, header)) = it.next() else {
        return Err(err(
            None,
            "empty file; expected a header i,outer_A,outer_B,inner_A,inner_B".into(),
        ));
    };
    let names = ["i", "outer_A", "outer_B", "inner_A", "inner_B"];
    let mut idx = [0usize; 5];
    for (slot, name) in idx.iter_mut().zip(names) {
        *slot = column(&header, name).ok_or_else(|| {
            err(
                Some(hline),
                format!(
                    "the header has no column `{name}`; expected i,outer_A,outer_B,inner_A,inner_B"
                ),
            )
        })?;
    }
    let mut table = FourierTable {
        outer_a: Vec::new(),
        outer_b: Vec::new(),
        inner_a: Vec::new(),
        inner_b: Vec::new(),
    };
    for (line, cells) in it {
        let mut values = [0.0f64; 5];
        for ((v, &k), name) in values.iter_mut().zip(&idx).zip(names) {
            let cell = cells.get(k).copied().unwrap_or("");
            *v = cell
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    err(
                        Some(line),
                        format!("`{cell}` in column `{name}` is not a number"),
                    )
                })?;
        }
        let [i, oa, ob, ia, ib] = values;
        #[allow(clippy::cast_precision_loss)]
        let expected = (table.outer_a.len() + 1) as f64;
        if (i - expected).abs() > 0.0 {
            return Err(err(
                Some(line),
                format!("row i = {i} out of order; expected i = {expected}"),
            ));
        }
        table.outer_a.push(oa);
        table.outer_b.push(ob);
        table.inner_a.push(ia);
        table.inner_b.push(ib);
    }
    if table.outer_a.is_empty() {
        return Err(err(None, "no coefficient rows".into()));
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

/// A header cell `name (unit)` or `name [unit]` split into its name and unit.
fn name_and_unit(cell: &str) -> (String, Option<String>) {
    for (open, close) in [('(', ')'), ('[', ']')] {
        if let (Some(a), true) = (cell.find(open), cell.ends_with(close)) {
            let name = cell.get(..a).unwrap_or("").trim().to_ascii_lowercase();
            let unit = cell
                .get(a + 1..cell.len() - 1)
                .unwrap_or("")
                .trim()
                .to_owned();
            return (name, Some(unit));
        }
    }
    (cell.trim().to_ascii_lowercase(), None)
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
    let text = read(path)?;
    let err = |line: Option<usize>, message: String| TableError {
        path: path.display().to_string(),
        line,
        message,
    };
    let mut it = rows(&text);
    let Some((hline, header)) = it.next() else {
        return Err(err(
            None,
            "empty file; expected a header time (s),left (m/s),right (m/s)".into(),
        ));
    };
    let parsed: Vec<(String, Option<String>)> = header.iter().map(|c| name_and_unit(c)).collect();
    let mut idx = [0usize; 3];
    let mut factor = [1.0f64; 3];
    for (k, (name, dim)) in [
        ("time", Dimension::Time),
        ("left", Dimension::Speed),
        ("right", Dimension::Speed),
    ]
    .into_iter()
    .enumerate()
    {
        let pos = parsed
            .iter()
            .position(|(n, _)| n == name || (name == "time" && n == "t"))
            .ok_or_else(|| err(Some(hline), format!("the header has no column `{name}`; expected time (s),left (m/s),right (m/s)")))?;
        let unit = parsed
            .get(pos)
            .and_then(|(_, u)| u.clone())
            .or_else(|| {
                (dim == Dimension::Speed)
                    .then(|| default_speed_unit.map(str::to_owned))
                    .flatten()
            })
            .unwrap_or_default();
        let f = unit_factor(&unit, dim)
            .map_err(|e| err(Some(hline), format!("column `{name}`: {e}")))?;
        if let (Some(i), Some(s)) = (idx.get_mut(k), factor.get_mut(k)) {
            *i = pos;
            *s = f;
        }
    }
    let mut out = SpeedSamples {
        times: Vec::new(),
        left: Vec::new(),
        right: Vec::new(),
    };
    for (line, cells) in it {
        let mut v = [0.0f64; 3];
        for ((slot, &k), &f) in v.iter_mut().zip(&idx).zip(&factor) {
            let cell = cells.get(k).copied().unwrap_or("");
            *slot = cell
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| err(Some(line), format!("`{cell}` is not a number")))?
                * f;
        }
        if out.times.last().is_some_and(|&t| v[0] <= t) {
            return Err(err(Some(line), "times must increase strictly".into()));
        }
        out.times.push(v[0]);
        out.left.push(v[1]);
        out.right.push(v[2]);
    }
    if out.times.is_empty() {
        return Err(err(None, "no samples".into()));
    }
    Ok(out)
}
