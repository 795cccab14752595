//! The one CSV reader of the crate: a header row whose cells may carry a unit,
//! `time (s),left (ft/s)` or `normal_stress [psi]`, then data rows. Blank lines and lines
//! starting with `#` are skipped. Every error names the file, the line (from 1) and the
//! column concerned.
//!
//! Cells are split on commas and trimmed; quoting is not supported (no cell of ours needs
//! a comma).

use std::path::Path;

use super::table::TableError;
use crate::units::{Dimension, unit_factor};

/// A parsed CSV file: its header (name in lower case, unit if given) and its data rows.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvFile {
    /// The file as named, for messages.
    pub path: String,
    /// The header's line number, from 1.
    pub header_line: usize,
    /// Header cells: lower-case name and the unit between `()` or `[]`, if any.
    pub header: Vec<(String, Option<String>)>,
    /// Data rows: line number (from 1) and trimmed cells.
    pub rows: Vec<Row>,
}

/// One data row.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Line number in the file, from 1.
    pub line: usize,
    /// The cells, trimmed.
    pub cells: Vec<String>,
}

impl Row {
    /// The cell at `index`, or `""` if the row is short.
    #[must_use]
    pub fn cell(&self, index: usize) -> &str {
        self.cells.get(index).map_or("", String::as_str)
    }
}

/// A numeric column found in the header: where it is, its name as written, and the SI
/// size of one unit of its values.
#[derive(Clone, Debug, PartialEq)]
pub struct NumColumn {
    /// Index of the cell in each row.
    pub index: usize,
    /// The column's name (lower case, without the unit).
    pub name: String,
    /// SI value of 1 in the column's unit.
    pub factor: f64,
}

/// A header cell `name (unit)` or `name [unit]` split into its lower-case name and unit.
#[must_use]
pub fn name_and_unit(cell: &str) -> (String, Option<String>) {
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

impl CsvFile {
    /// Reads and splits the file at `path`. `expected` describes the header for the
    /// message when the file is empty.
    ///
    /// # Errors
    /// The file cannot be read or has no header.
    pub fn read(path: &Path, expected: &str) -> Result<Self, TableError> {
        Self::read_as(path, "a CSV", expected)
    }

    /// As [`CsvFile::read`], with `what` the kind of file expected (`"a shear-test CSV"`)
    /// for the message when the file is a scene or other TOML instead.
    ///
    /// # Errors
    /// As [`CsvFile::read`], and a TOML file (a scene) given for a CSV.
    pub fn read_as(path: &Path, what: &str, expected: &str) -> Result<Self, TableError> {
        let shown = path.display().to_string();
        let text = super::read::read_text(path).map_err(|e| TableError {
            path: shown.clone(),
            line: None,
            message: format!("cannot read: {e}"),
        })?;
        Self::parse_as(&text, &shown, what, expected)
    }

    /// Splits CSV text as if read from `path`.
    ///
    /// # Errors
    /// There is no header row.
    pub fn parse(text: &str, path: &str, expected: &str) -> Result<Self, TableError> {
        Self::parse_as(text, path, "a CSV", expected)
    }

    /// As [`CsvFile::parse`], with `what` the kind of file expected, for the message when
    /// the text is TOML (a scene, say) rather than CSV.
    ///
    /// # Errors
    /// There is no header row, or the first row is a TOML line (`name = ...`, `[vehicle]`).
    pub fn parse_as(
        text: &str,
        path: &str,
        what: &str,
        expected: &str,
    ) -> Result<Self, TableError> {
        let mut it = text.lines().enumerate().filter_map(|(i, l)| {
            let l = l.trim();
            (!l.is_empty() && !l.starts_with('#')).then(|| Row {
                line: i + 1,
                cells: l.split(',').map(|c| c.trim().to_owned()).collect(),
            })
        });
        let Some(head) = it.next() else {
            return Err(TableError {
                path: path.to_owned(),
                line: None,
                message: format!("empty file; expected a header {expected}"),
            });
        };
        let toml_line = head.cells.len() == 1
            && head
                .cells
                .first()
                .is_some_and(|c| c.starts_with('[') || c.contains('='));
        if toml_line {
            let scene = text.lines().any(|l| l.trim() == "[vehicle]");
            return Err(TableError {
                path: path.to_owned(),
                line: Some(head.line),
                message: format!(
                    "this is {}, not a CSV (`{}`); expected {what} with the header {expected}",
                    if scene {
                        "a scene file (TOML)"
                    } else {
                        "a TOML file"
                    },
                    head.cells.first().map_or("", String::as_str)
                ),
            });
        }
        Ok(Self {
            path: path.to_owned(),
            header_line: head.line,
            header: head.cells.iter().map(|c| name_and_unit(c)).collect(),
            rows: it.collect(),
        })
    }

    /// An error at `line` of this file.
    #[must_use]
    pub fn error(&self, line: Option<usize>, message: impl Into<String>) -> TableError {
        TableError {
            path: self.path.clone(),
            line,
            message: message.into(),
        }
    }

    /// Index of the first column named any of `names` (lower case).
    #[must_use]
    pub fn find(&self, names: &[&str]) -> Option<usize> {
        self.header
            .iter()
            .position(|(n, _)| names.iter().any(|m| n == m))
    }

    /// A numeric column named any of `names`, its unit checked against `dim`; a column
    /// without a unit is in `default_unit` (SI if `None`). `Ok(None)` if absent.
    ///
    /// # Errors
    /// The header gives a unit of another dimension or an unknown unit.
    pub fn numeric(
        &self,
        names: &[&str],
        dim: Dimension,
        default_unit: Option<&str>,
    ) -> Result<Option<NumColumn>, TableError> {
        let Some(index) = self.find(names) else {
            return Ok(None);
        };
        let (name, unit) = self.header.get(index).cloned().unwrap_or_default();
        let unit = unit.or_else(|| default_unit.map(str::to_owned));
        let factor = unit_factor(unit.as_deref().unwrap_or(""), dim)
            .map_err(|e| self.error(Some(self.header_line), format!("column `{name}`: {e}")))?;
        Ok(Some(NumColumn {
            index,
            name,
            factor,
        }))
    }

    /// As [`CsvFile::numeric`], but the column must be there; `expected` is the header
    /// shown in the message.
    ///
    /// # Errors
    /// The column is missing, or as [`CsvFile::numeric`].
    pub fn required(
        &self,
        names: &[&str],
        dim: Dimension,
        default_unit: Option<&str>,
        expected: &str,
    ) -> Result<NumColumn, TableError> {
        self.numeric(names, dim, default_unit)?.ok_or_else(|| {
            self.error(
                Some(self.header_line),
                format!(
                    "the header has no column `{}`; expected {expected}",
                    names.first().copied().unwrap_or("")
                ),
            )
        })
    }

    /// The value of `col` in `row`, SI.
    ///
    /// # Errors
    /// The cell is empty, not a number, or not finite (NaN, inf).
    pub fn number(&self, row: &Row, col: &NumColumn) -> Result<f64, TableError> {
        self.optional_number(row, col)?.ok_or_else(|| {
            self.error(
                Some(row.line),
                format!("column `{}`: missing value", col.name),
            )
        })
    }

    /// The value of `col` in `row`, SI, or `None` for an empty cell.
    ///
    /// # Errors
    /// The cell is not a number or not finite.
    pub fn optional_number(&self, row: &Row, col: &NumColumn) -> Result<Option<f64>, TableError> {
        let cell = row.cell(col.index);
        if cell.is_empty() {
            return Ok(None);
        }
        match cell.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x * col.factor)),
            _ => Err(self.error(
                Some(row.line),
                format!("column `{}`: `{cell}` is not a finite number", col.name),
            )),
        }
    }
}
