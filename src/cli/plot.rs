//! PNG plots (plotters, bitmap backend): data as points, models as lines.
//!
//! Labels are drawn in DejaVu Sans, bundled in `assets/fonts/` (licence beside it) and
//! embedded in the binary, so plots carry their text on a machine without system fonts;
//! `$TRACKSTEER_FONT` (a path to a TrueType file) chooses another.

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{Result, anyhow};
use plotters::prelude::*;

pub use crate::figure::{Figure, Series, Style};

/// DejaVu Sans 2.37 (Debian's fonts-dejavu-core), `assets/fonts/LICENSE-DejaVu.txt`.
static BUNDLED_FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the font once; whether labels can be drawn.
pub fn font() -> bool {
    static FONT: OnceLock<bool> = OnceLock::new();
    *FONT.get_or_init(|| {
        if let Ok(path) = std::env::var("TRACKSTEER_FONT") {
            match std::fs::read(&path) {
                Ok(bytes) => {
                    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                    if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                        .is_ok()
                    {
                        return true;
                    }
                    eprintln!(
                        "note: TRACKSTEER_FONT={path} is not a TrueType font; using the bundled one"
                    );
                }
                Err(e) => eprintln!("note: TRACKSTEER_FONT={path}: {e}; using the bundled font"),
            }
        }
        if plotters::style::register_font("sans-serif", FontStyle::Normal, BUNDLED_FONT).is_ok() {
            return true;
        }
        eprintln!("note: the bundled font did not load; plots are drawn without labels");
        false
    })
}

pub fn palette(k: usize) -> RGBColor {
    let [r, g, b] = crate::figure::palette(k);
    RGBColor(r, g, b)
}

fn range(series: &[Series], f: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(&f))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let pad = 0.05 * (hi - lo).max(1e-9);
    (lo - pad, hi + pad)
}

/// The corner for the legend with the fewest data points under it (ties: lower right,
/// upper right, upper left, lower left). The legend is taken as 35 % of the plot's width
/// and 24 px a named series (of the about 490 px of the plotting area) tall.
fn legend_corner(plot: &Figure, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
    let named = plot
        .series
        .iter()
        .filter(|s| s.legend && !s.name.is_empty())
        .count();
    let h = ((24 * named + 16) as f64 / 490.0).min(0.9);
    let w = 0.35;
    let corners = [
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let under = |right: bool, upper: bool| {
        plot.series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|&&(x, y)| {
                let u = (x - x0) / (x1 - x0);
                let v = (y - y0) / (y1 - y0);
                let in_x = if right { u >= 1.0 - w } else { u <= w };
                let in_y = if upper { v >= 1.0 - h } else { v <= h };
                in_x && in_y && u.is_finite() && v.is_finite()
            })
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|&(_, right, upper)| under(right, upper))
        .map_or(SeriesLabelPosition::LowerRight, |c| c.0)
}

/// Width and height of a plot, px.
const SIZE: (u32, u32) = (900, 600);

/// Draws `plot` to a PNG at `path` (900 x 600, 8-bit palette: `png_indexed`).
///
/// # Errors
/// The file cannot be written or the drawing fails.
pub fn draw(path: &Path, plot: &Figure) -> Result<()> {
    let bytes = png_bytes(plot).map_err(|e| anyhow!("plot {}: {e}", path.display()))?;
    std::fs::write(path, bytes).map_err(|e| anyhow!("plot {}: {e}", path.display()))
}

/// `plot` as the bytes of a PNG (900 x 600, 8-bit palette).
///
/// # Errors
/// The drawing or the encoding fails.
pub fn png_bytes(plot: &Figure) -> Result<Vec<u8>> {
    let mut rgb = vec![0u8; SIZE.0 as usize * SIZE.1 as usize * 3];
    paint(&mut rgb, plot)?;
    let mut out = Vec::new();
    super::png_indexed::write(&mut out, SIZE.0, SIZE.1, &rgb)?;
    Ok(out)
}

/// Paints `plot` into `rgb` (3 bytes a pixel, [`SIZE`]).
fn paint(rgb: &mut [u8], plot: &Figure) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow!("{e}");
    let labels = font();
    let root = BitMapBackend::with_buffer(rgb, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (mut x0, mut x1) = range(&plot.series, |p| p.0);
    let (mut y0, mut y1) = range(&plot.series, |p| p.1);
    if plot.equal_aspect {
        // The plotting area of a 900 x 600 picture less the label areas and margins.
        let page = (900.0 - 70.0 - 30.0) / (600.0 - 45.0 - 30.0 - 30.0);
        let (w, h) = (x1 - x0, y1 - y0);
        if w / h < page {
            let c = 0.5 * (x0 + x1);
            (x0, x1) = (c - 0.5 * h * page, c + 0.5 * h * page);
        } else {
            let c = 0.5 * (y0 + y1);
            (y0, y1) = (c - 0.5 * w / page, c + 0.5 * w / page);
        }
    }
    let mut builder = ChartBuilder::on(&root);
    builder.margin(15);
    if labels {
        builder
            .caption(plot.title.as_str(), ("sans-serif", 22))
            .x_label_area_size(45)
            .y_label_area_size(70);
    }
    let mut chart = builder
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    let mut mesh = chart.configure_mesh();
    if labels {
        mesh.x_desc(plot.x_label.as_str())
            .y_desc(plot.y_label.as_str())
            .label_style(("sans-serif", 15));
    } else {
        mesh.x_labels(0).y_labels(0);
    }
    mesh.draw().map_err(|e| err(&e))?;
    for s in &plot.series {
        let color = palette(s.color);
        let drawn = match s.style {
            Style::Line => chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(|e| err(&e))?,
            Style::Points => chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, color.filled())))
                .map_err(|e| err(&e))?,
        };
        if labels && s.legend && !s.name.is_empty() {
            drawn.label(s.name.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
        }
    }
    if labels {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(legend_corner(plot, (x0, x1), (y0, y1)))
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Writes `figs` (drawn as 2D figures, and their PNG pictures) and the markdown `notes` to
/// the Rerun recording `path` named `name`; the number of points logged. Without the `record` feature, an error
/// that says so.
///
/// # Errors
/// The recording cannot be written, or this build cannot write recordings.
pub fn write_rrd(
    path: &Path,
    name: &str,
    figs: &[Figure],
    notes: &[(&str, String)],
) -> Result<usize> {
    #[cfg(feature = "record")]
    {
        let pictures = figs.iter().map(png_bytes).collect::<Result<Vec<_>>>()?;
        Ok(crate::record::figures::write(
            path, name, figs, &pictures, notes,
        )?)
    }
    #[cfg(not(feature = "record"))]
    {
        let _ = (figs, notes, name);
        Err(anyhow!(
            "--rrd {}: this build has no `record` feature (rebuild with the default features); --plot writes the figures as PNG",
            path.display()
        ))
    }
}
