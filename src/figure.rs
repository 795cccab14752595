//! Figures: named series of `(x, y)` points in the figure's own display units (psi,
//! inches, seconds, ft/s), drawn by the command-line tool to PNG and, with the `record`
//! feature, logged to a Rerun recording. Pure data; no drawing here.

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Markers only (measurements).
    Points,
    /// A line (models, filtered histories).
    Line,
}

/// One named series of `(x, y)` in the figure's units.
#[derive(Clone, Debug)]
pub struct Series {
    /// Name (a recording's entity and legend).
    pub name: String,
    /// Shown in a PNG's legend (several series of one kind share one entry).
    pub legend: bool,
    /// Points.
    pub points: Vec<(f64, f64)>,
    /// Points or line.
    pub style: Style,
    /// Colour index (0..7 of the shared palette, [`palette`]).
    pub color: usize,
}

/// What the x axis of a figure is, for a recording, whose plots run along a timeline: time
/// in seconds, or a quantity stepped in integer units of `1 / per_unit` of the figure's x
/// unit (Rerun's sequence timelines are integers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum XAxis {
    /// x is a time in seconds (a duration timeline).
    Seconds,
    /// x on the sequence timeline `name`, in steps of `1 / per_unit` x units.
    Sequence {
        /// Timeline name; it states the unit of its steps (`normal_stress_mpsi`).
        name: &'static str,
        /// Steps per x unit (1000 for milli-units).
        per_unit: f64,
    },
}

/// A whole figure.
#[derive(Clone, Debug)]
pub struct Figure {
    /// Short name for files and entity paths (`envelope`, `speeds`).
    pub slug: String,
    /// Title.
    pub title: String,
    /// X axis label, with its unit.
    pub x_label: String,
    /// Y axis label, with its unit.
    pub y_label: String,
    /// The x axis as a recording timeline.
    pub x_axis: XAxis,
    /// The series.
    pub series: Vec<Series>,
    /// One unit on each axis the same length on the page (a path in a plane).
    pub equal_aspect: bool,
}

/// The shared palette (sRGB), indexed modulo its length.
#[must_use]
pub fn palette(k: usize) -> [u8; 3] {
    const C: [[u8; 3]; 8] = [
        [31, 119, 180],
        [214, 39, 40],
        [44, 160, 44],
        [255, 127, 14],
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [23, 190, 207],
    ];
    C[k % C.len()]
}

/// A path segment from `text`: lower case ASCII letters and digits, other runs as `_`
/// (`"A2 at 0.75 in/s"` -> `a2_at_0_75_in_s`).
#[must_use]
pub fn slug(text: &str) -> String {
    let mut s = String::new();
    for c in text.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    let s = s.trim_matches('_').to_owned();
    if s.is_empty() { "series".to_owned() } else { s }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_are_path_safe_and_never_empty() {
        assert_eq!(slug("A2 at 0.75 in/s"), "a2_at_0_75_in_s");
        assert_eq!(slug("left, measured"), "left_measured");
        assert_eq!(slug("///"), "series");
    }
}
