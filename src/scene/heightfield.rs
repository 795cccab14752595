//! Reading a height grid (`ground.heightfield`): a grey PNG or a CSV of heights.
//!
//! **PNG**: 16-bit grey (8-bit is read, with a warning of its height step), with or without
//! alpha (ignored); a colour image is refused. The image is the map seen from above: its
//! left column at the smallest x, its **top row at the largest y** (north up), black at the
//! low end of `height_range`, white at the high end.
//!
//! **CSV**: rows of heights, in metres unless a header line names a unit
//! (`height (ft)`, `height [m]`); blank lines and lines starting with `#` are skipped. The
//! **first row is at the smallest y**, each row runs from the smallest x. Every row has
//! the same number of cells.
//!
//! Either way `size` is the distance from the centre of the first sample to the centre of
//! the last, along x and along y (no `width - 1` or power-of-two rules: any grid of at
//! least 2 x 2 samples).

use std::path::Path;

use crate::units::{Dimension, unit_factor};

/// Largest height grid read, samples (4096 x 4096).
pub const MAX_SAMPLES: usize = 4096 * 4096;

/// A grid as read: heights row by row from the smallest y (PNG: normalised to `[0, 1]`;
/// CSV: metres).
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Columns (along x).
    pub nx: usize,
    /// Rows (along y).
    pub ny: usize,
    /// Values, `ny` rows of `nx`, the first row at the smallest y.
    pub values: Vec<f64>,
    /// Whether the values are a PNG's grey levels in `[0, 1]` (scaled by `height_range`).
    pub normalised: bool,
    /// What the reader has to say that is not an error (an 8-bit PNG's height step).
    pub notes: Vec<String>,
    /// Grey levels of an 8-bit PNG (255), of a 16-bit one (65535); 0 for a CSV.
    pub levels: u32,
}

/// Reads `path` by its extension (`.png` or `.csv`).
///
/// # Errors
/// The file missing or unreadable, of another kind, malformed (with the line or pixel),
/// smaller than 2 x 2, larger than [`MAX_SAMPLES`], or with a non-finite height.
pub fn read(path: &Path) -> Result<Grid, String> {
    let shown = path.display().to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let bytes = std::fs::read(path).map_err(|e| format!("{shown}: cannot read: {e}"))?;
    let grid = match ext.as_deref() {
        Some("png") => read_png(&bytes, &shown)?,
        Some("csv" | "txt") => {
            let text = String::from_utf8(bytes).map_err(|e| {
                format!(
                    "{shown}: not UTF-8 text (byte {})",
                    e.utf8_error().valid_up_to()
                )
            })?;
            parse_csv(&text, &shown)?
        }
        _ => {
            return Err(format!(
                "{shown}: a heightfield is a grey .png or a .csv of heights"
            ));
        }
    };
    if grid.nx < 2 || grid.ny < 2 {
        return Err(format!(
            "{shown}: {} x {} samples: a heightfield needs at least 2 x 2",
            grid.nx, grid.ny
        ));
    }
    Ok(grid)
}

/// Decodes a grey PNG.
fn read_png(bytes: &[u8], shown: &str) -> Result<Grid, String> {
    let mut dec = png::Decoder::new(std::io::Cursor::new(bytes));
    dec.set_transformations(png::Transformations::IDENTITY);
    let mut reader = dec
        .read_info()
        .map_err(|e| format!("{shown}: not a PNG the reader understands: {e}"))?;
    let info = reader.info();
    let (w, h) = (info.width as usize, info.height as usize);
    let (colour, depth) = (info.color_type, info.bit_depth);
    let channels = match colour {
        png::ColorType::Grayscale => 1,
        png::ColorType::GrayscaleAlpha => 2,
        other => {
            return Err(format!(
                "{shown}: a {other:?} image: a heightfield is a grey PNG (convert it, e.g. `magick in.png -colorspace gray -depth 16 out.png`)"
            ));
        }
    };
    let (bytes_per, levels) = match depth {
        png::BitDepth::Eight => (1, 255),
        png::BitDepth::Sixteen => (2, 65535),
        other => {
            return Err(format!(
                "{shown}: {other:?}-bit grey: a heightfield is an 8- or 16-bit grey PNG"
            ));
        }
    };
    if w.saturating_mul(h) > MAX_SAMPLES {
        return Err(format!(
            "{shown}: {w} x {h} pixels: more than the {MAX_SAMPLES} samples read"
        ));
    }
    let mut buf = vec![0; reader.output_buffer_size().unwrap_or(0)];
    let frame = reader
        .next_frame(&mut buf)
        .map_err(|e| format!("{shown}: cannot decode the image data: {e}"))?;
    let stride = frame.line_size;
    let mut values = vec![0.0; w * h];
    for row in 0..h {
        // Top row (row 0 of the image) at the largest y: grid row h - 1 - row.
        let line = &buf[row * stride..(row + 1) * stride];
        for col in 0..w {
            let at = col * channels * bytes_per;
            let v = if bytes_per == 1 {
                f64::from(line[at])
            } else {
                f64::from(u16::from_be_bytes([line[at], line[at + 1]]))
            };
            values[(h - 1 - row) * w + col] = v / f64::from(levels);
        }
    }
    let mut notes = Vec::new();
    if levels == 255 {
        notes.push(format!(
            "{shown}: an 8-bit heightfield has 256 grey levels: height steps of 1/255 of height_range; a 16-bit PNG or a CSV gives smooth slopes"
        ));
    }
    Ok(Grid {
        nx: w,
        ny: h,
        values,
        normalised: true,
        notes,
        levels,
    })
}

/// Parses a CSV of heights (see the module documentation).
///
/// # Errors
/// A cell that is not a number (with its line and column), rows of unequal length, a unit
/// that is not a length, no rows, or a non-finite height.
pub fn parse_csv(text: &str, shown: &str) -> Result<Grid, String> {
    let mut factor = 1.0;
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut first = true;
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if first {
            first = false;
            if cells[0].parse::<f64>().is_err() {
                let (_, unit) = super::csv::name_and_unit(cells[0]);
                if let Some(u) = unit {
                    factor = unit_factor(&u, Dimension::Length)
                        .map_err(|e| format!("{shown}:{line_no}: the header's unit: {e}"))?;
                }
                continue;
            }
        }
        let mut row = Vec::with_capacity(cells.len());
        for (col, cell) in cells.iter().enumerate() {
            let v: f64 = cell.parse().map_err(|_| {
                format!(
                    "{shown}:{line_no}: column {}: `{cell}` is not a number (a heightfield CSV is rows of heights)",
                    col + 1
                )
            })?;
            if !v.is_finite() {
                return Err(format!(
                    "{shown}:{line_no}: column {}: height `{cell}` is not finite",
                    col + 1
                ));
            }
            row.push(v * factor);
        }
        if let Some(r0) = rows.first()
            && r0.len() != row.len()
        {
            return Err(format!(
                "{shown}:{line_no}: {} heights where the first row has {}",
                row.len(),
                r0.len()
            ));
        }
        rows.push(row);
        if rows.len() * rows[0].len() > MAX_SAMPLES {
            return Err(format!(
                "{shown}:{line_no}: more than the {MAX_SAMPLES} samples read"
            ));
        }
    }
    let ny = rows.len();
    let nx = rows.first().map_or(0, Vec::len);
    Ok(Grid {
        nx,
        ny,
        values: rows.into_iter().flatten().collect(),
        normalised: false,
        notes: Vec::new(),
        levels: 0,
    })
}

/// Writes `heights` (`ny` rows of `nx` from the smallest y, metres) as a 16-bit grey PNG
/// scaled to `[lo, hi]` (the inverse of [`read`], for the shipped scenes' script and the
/// tests), top row at the largest y.
///
/// # Errors
/// The file cannot be written.
pub fn write_png(
    path: &Path,
    nx: usize,
    ny: usize,
    heights: &[f64],
    range: [f64; 2],
) -> Result<(), String> {
    let shown = path.display().to_string();
    let file = std::fs::File::create(path).map_err(|e| format!("{shown}: {e}"))?;
    let mut enc = png::Encoder::new(
        std::io::BufWriter::new(file),
        u32::try_from(nx).map_err(|e| e.to_string())?,
        u32::try_from(ny).map_err(|e| e.to_string())?,
    );
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Sixteen);
    let mut w = enc.write_header().map_err(|e| format!("{shown}: {e}"))?;
    let mut data = Vec::with_capacity(nx * ny * 2);
    for row in 0..ny {
        let j = ny - 1 - row;
        for i in 0..nx {
            let t = ((heights[j * nx + i] - range[0]) / (range[1] - range[0])).clamp(0.0, 1.0);
            let v = (t * 65535.0).round() as u16;
            data.extend_from_slice(&v.to_be_bytes());
        }
    }
    w.write_image_data(&data)
        .map_err(|e| format!("{shown}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_rows_start_at_the_smallest_y_and_take_a_unit() {
        let g = parse_csv("# a 3 x 2 grid\nheight (ft)\n0, 1, 2\n3, 4, 5\n", "t.csv").unwrap();
        assert_eq!((g.nx, g.ny), (3, 2));
        assert!((g.values[4] - 4.0 * 0.3048).abs() < 1e-12);
        assert!(!g.normalised);
    }

    #[test]
    fn csv_errors_name_line_and_column() {
        let e = parse_csv("0,1\n2,x\n", "t.csv").unwrap_err();
        assert!(e.starts_with("t.csv:2: column 2"), "{e}");
        let e = parse_csv("0,1\n2\n", "t.csv").unwrap_err();
        assert!(
            e.contains("t.csv:2: 1 heights where the first row has 2"),
            "{e}"
        );
        let e = parse_csv("0,1\n2,inf\n", "t.csv").unwrap_err();
        assert!(e.contains("not finite"), "{e}");
        let e = parse_csv("h (s)\n0,1\n", "t.csv").unwrap_err();
        assert!(e.contains("t.csv:1"), "{e}");
    }

    #[test]
    fn a_png_reads_back_what_was_written_top_row_at_the_largest_y() {
        let dir = std::env::temp_dir().join(format!("ts-hf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("g.png");
        let (nx, ny) = (5, 3);
        let h: Vec<f64> = (0..nx * ny).map(|k| k as f64).collect();
        write_png(&p, nx, ny, &h, [0.0, 14.0]).unwrap();
        let g = read(&p).unwrap();
        assert_eq!((g.nx, g.ny, g.levels), (5, 3, 65535));
        for (a, b) in g.values.iter().zip(&h) {
            assert!((a * 14.0 - b).abs() < 14.0 / 65535.0, "{a} {b}");
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
