//! The tornado of `sensitivity --plot` as PNG: one horizontal bar per parameter, from the
//! point output to the output at the parameter's low value (one colour) and at its high
//! value (the other), the largest swing on top.

use std::path::Path;

use anyhow::{Result, anyhow};
use plotters::prelude::*;

use super::plot::{font, palette};

/// One bar: the label, the output at the low and at the high value (display units; `None`
/// where that evaluation failed).
pub struct TornadoBar {
    /// The parameter and its two values, as printed.
    pub label: String,
    /// Output at the low value.
    pub low: Option<f64>,
    /// Output at the high value.
    pub high: Option<f64>,
}

/// Draws the tornado about `point` to `path` (1000 x 140 + 40 per bar, an 8-bit palette PNG).
///
/// # Errors
/// The file cannot be written or the drawing fails.
pub fn draw(
    path: &Path,
    title: &str,
    x_label: &str,
    point: f64,
    bars: &[TornadoBar],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow!("plot {}: {e}", path.display());
    let height = u32::try_from(140 + 40 * bars.len().max(1)).unwrap_or(800);
    let mut rgb = vec![0u8; 1000 * height as usize * 3];
    paint(&mut rgb, height, title, x_label, point, bars).map_err(|e| err(&e))?;
    let mut out = Vec::new();
    super::png_indexed::write(&mut out, 1000, height, &rgb).map_err(|e| err(&e))?;
    std::fs::write(path, out).map_err(|e| err(&e))
}

/// Paints the tornado into `rgb` (1000 x `height`, 3 bytes a pixel).
fn paint(
    rgb: &mut [u8],
    height: u32,
    title: &str,
    x_label: &str,
    point: f64,
    bars: &[TornadoBar],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow!("{e}");
    let labels = font();
    let k = bars.len().max(1);
    let root = BitMapBackend::with_buffer(rgb, (1000, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let values = bars.iter().flat_map(|b| [b.low, b.high]).flatten();
    let (lo, hi) = values.fold((point, point), |(a, b), v| (a.min(v), b.max(v)));
    let pad = 0.08 * (hi - lo).max(1e-9 * point.abs().max(1.0));
    let mut builder = ChartBuilder::on(&root);
    builder.margin(15);
    if labels {
        builder
            .caption(title, ("sans-serif", 20))
            .x_label_area_size(45)
            .y_label_area_size(330);
    }
    let mut chart = builder
        .build_cartesian_2d((lo - pad)..(hi + pad), (0..k).into_segmented())
        .map_err(|e| err(&e))?;
    // Segment j from the bottom holds bar k - 1 - j (the largest swing on top).
    let names: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
    let label = |y: &SegmentValue<usize>| match y {
        SegmentValue::CenterOf(j) if *j < k => names.get(k - 1 - j).cloned().unwrap_or_default(),
        _ => String::new(),
    };
    let mut mesh = chart.configure_mesh();
    mesh.disable_y_mesh();
    if labels {
        mesh.x_desc(x_label)
            .label_style(("sans-serif", 14))
            .y_labels(k)
            .y_label_formatter(&label);
    } else {
        mesh.x_labels(0).y_labels(0);
    }
    mesh.draw().map_err(|e| err(&e))?;
    let (c_low, c_high) = (palette(0), palette(1));
    for (i, b) in bars.iter().enumerate() {
        let j = k - 1 - i;
        let mut sides = [(b.low, c_low), (b.high, c_high)];
        // The longer side first, so that a shorter one on the same side stays visible.
        let reach = |v: Option<f64>| v.map_or(0.0, |v| (v - point).abs());
        sides.sort_by(|x, y| reach(y.0).total_cmp(&reach(x.0)));
        for (v, c) in sides {
            if let Some(v) = v {
                let mut r = Rectangle::new(
                    [
                        (point.min(v), SegmentValue::Exact(j)),
                        (point.max(v), SegmentValue::Exact(j + 1)),
                    ],
                    c.mix(0.85).filled(),
                );
                r.set_margin(6, 6, 0, 0);
                chart.draw_series(std::iter::once(r)).map_err(|e| err(&e))?;
            }
        }
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![
                (point, SegmentValue::Exact(0)),
                (point, SegmentValue::Exact(k)),
            ],
            BLACK.stroke_width(2),
        )))
        .map_err(|e| err(&e))?;
    if labels {
        for (name, c) in [("low value", c_low), ("high value", c_high)] {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [
                        (point, SegmentValue::Exact(0)),
                        (point, SegmentValue::Exact(0)),
                    ],
                    c.filled(),
                )))
                .map_err(|e| err(&e))?
                .label(name)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], c.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
