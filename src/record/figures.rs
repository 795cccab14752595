//! The calibration commands' figures in a recording (`fit-soil --rrd`, `fourier-fit
//! --rrd`): each series as scalars along the figure's x timeline (seconds for a time
//! history; an integer sequence such as `normal_stress_mpsi` otherwise), each figure also
//! as the PNG the command draws, and the fit's text. The layout puts every plot, its
//! picture and the text side by side.

use std::path::Path;

use rerun::blueprint::{
    Blueprint, ContainerLike, Horizontal, Spatial2DView, TextDocumentView, TimePanel,
    TimeSeriesView, Vertical,
};
use rerun::components::MarkerShape;
use rerun::{
    Color, EncodedImage, RecordingStream, Scalars, SeriesLines, SeriesPoints, TextDocument,
};

use super::RecordError;
use crate::figure::{Figure, Style, XAxis, palette, slug};

/// Root of the figures' scalar series.
pub const FIGURES: &str = "figures";
/// Root of the figures' pictures.
pub const IMAGES: &str = "images";
/// Root of the text documents.
pub const NOTES: &str = "notes";

fn timeline(x: XAxis) -> &'static str {
    match x {
        XAxis::Seconds => "time",
        XAxis::Sequence { name, .. } => name,
    }
}

/// The entity path of series `name` of figure `fig`.
#[must_use]
pub fn series_path(fig: &str, name: &str, index: usize) -> String {
    let s = if name.is_empty() {
        format!("series_{index}")
    } else {
        slug(name)
    };
    format!("{FIGURES}/{fig}/{s}")
}

fn layout(figs: &[Figure], with_images: bool, notes: &[(&str, String)]) -> Blueprint {
    let plots: Vec<ContainerLike> = figs
        .iter()
        .map(|f| {
            TimeSeriesView::new(f.title.as_str())
                .with_origin(format!("{FIGURES}/{}", f.slug))
                .into()
        })
        .collect();
    let mut right: Vec<ContainerLike> = Vec::new();
    if with_images {
        right.extend(figs.iter().map(|f| {
            Spatial2DView::new(format!("{} (picture)", f.slug))
                .with_origin(format!("{IMAGES}/{}", f.slug))
                .into()
        }));
    }
    right.extend(notes.iter().map(|(name, _)| {
        TextDocumentView::new(*name)
            .with_origin(format!("{NOTES}/{}", slug(name)))
            .into()
    }));
    let root = Horizontal::new([Vertical::new(plots).into(), Vertical::new(right).into()]);
    let first = figs.first().map_or("time", |f| timeline(f.x_axis));
    Blueprint::new(root).with_time_panel(TimePanel::new().with_timeline(first))
}

fn log_figure(rec: &RecordingStream, f: &Figure) -> Result<usize, RecordError> {
    let mut rows = 0;
    for (k, s) in f.series.iter().enumerate() {
        let path = series_path(&f.slug, &s.name, k);
        let [r, g, b] = palette(s.color);
        let name = if s.name.is_empty() {
            format!("series {k}")
        } else {
            s.name.clone()
        };
        match s.style {
            Style::Points => rec.log_static(
                path.as_str(),
                &SeriesPoints::new()
                    .with_colors([Color::from_rgb(r, g, b)])
                    .with_names([name])
                    .with_markers([MarkerShape::Circle])
                    .with_marker_sizes([3.0]),
            )?,
            Style::Line => rec.log_static(
                path.as_str(),
                &SeriesLines::new()
                    .with_colors([Color::from_rgb(r, g, b)])
                    .with_names([name])
                    .with_widths([2.0]),
            )?,
        }
        for &(x, y) in &s.points {
            if !(x.is_finite() && y.is_finite()) {
                continue;
            }
            match f.x_axis {
                XAxis::Seconds => rec.set_duration_secs("time", x),
                XAxis::Sequence { name, per_unit } => {
                    #[allow(clippy::cast_possible_truncation)]
                    rec.set_time_sequence(name, (x * per_unit).round() as i64);
                }
            }
            rec.log(path.as_str(), &Scalars::single(y))?;
            rows += 1;
        }
    }
    rec.reset_time();
    Ok(rows)
}

/// Writes `figs` (with their PNG pictures when given, in the same order) and the
/// markdown `notes` (title, text) to a new recording at `path`; the number of points
/// logged.
///
/// # Errors
/// [`RecordError`] when the file cannot be created or written.
pub fn write(
    path: &Path,
    figs: &[Figure],
    pictures: &[Vec<u8>],
    notes: &[(&str, String)],
) -> Result<usize, RecordError> {
    let rec = super::file_with_layout(path, layout(figs, !pictures.is_empty(), notes))?;
    let mut rows = 0;
    for f in figs {
        rows += log_figure(&rec, f)?;
    }
    for (f, png) in figs.iter().zip(pictures) {
        rec.log_static(
            format!("{IMAGES}/{}", f.slug),
            &EncodedImage::from_file_contents(png.clone()),
        )?;
    }
    for (name, text) in notes {
        rec.log_static(
            format!("{NOTES}/{}", slug(name)),
            &TextDocument::from_markdown(text.as_str()),
        )?;
    }
    super::finish_stream(&rec)?;
    Ok(rows)
}
