//! Figures 8-19 as far as Table 2 survives: the static failure envelope (A1) and the shear
//! stress against shear displacement (A2, A3) of the series whose constants were printed.

use anyhow::{Context as _, Result};

use super::{Catalog, Drawn, Entry, Kind, Status, Units};
use crate::figure::{Figure, Series, Style, XAxis};
use crate::model::Soil;
use crate::model::soil;
use crate::scene::Scene;
use crate::units::{IN, PSI};

/// The soil file of each series whose Table 2 row survives (scenes/soils/).
const SOILS: [(&str, &str); 3] = [
    ("131-134", "soils/redwood_7a_131_134.toml"),
    ("139-144", "soils/redwood_7b_139_144.toml"),
    ("157-159", "soils/wes_site8_157_159.toml"),
];

/// The normal stress and the shearing rate of the shear-stress figures (printed in the
/// captions of Figures 15, 17 and 19): 4.11 psi, 0.75 in/s.
const SIGMA: f64 = 4.11 * PSI;
const RATE: f64 = 0.75 * IN;

fn file_of(series: Option<&str>) -> Option<&'static str> {
    let s = series?;
    SOILS.iter().find(|(k, _)| *k == s).map(|(_, f)| *f)
}

/// What `figures` draws of a soil figure.
pub fn status(e: &Entry) -> Status {
    let series = e.series.as_deref().unwrap_or("?");
    if file_of(e.series.as_deref()).is_none() {
        return Status::Lost(format!(
            "Table 2's row of series {series} is lost, so the model has no constants to draw"
        ));
    }
    Status::Partial(match e.kind {
        Kind::SoilEnvelope => "the model's static envelope (A1) from Table 2's constants; the measured peak stresses are lost with the figure".into(),
        // Paragraph 8: the data of Figures 18 and 19 soften after the peak.
        _ if matches!(e.number, 18 | 19) => "the model's curve (A2, A3) from Table 2's constants; the field measurement is lost with the figure, and the strain softening paragraph 8 reports in it is beyond the hyperbolic law".into(),
        _ => "the model's curve (A2, A3) from Table 2's constants; the field measurement is lost with the figure".into(),
    })
}

/// The soil of `file` (a library soil, read through a scene that uses it).
fn soil_of(scenes: &std::path::Path, file: &str) -> Result<Soil> {
    let text = format!(
        "name = \"figures: {file}\"\n[vehicle]\nuse = \"vehicles/m113_report.toml\"\n[soil]\nuse = \"{file}\"\n[drive]\nmode = \"tracks\"\nleft = \"5 m/s\"\nright = \"4 m/s\"\n"
    );
    let path = scenes.join("figures_soil.toml");
    let scene = Scene::parse(&text, &path, &[])
        .with_context(|| format!("{file} in {}", scenes.display()))?;
    Ok(scene.compile()?.model.soil)
}

/// The soil figures wanted.
///
/// # Errors
/// A soil file cannot be read.
pub fn draw(
    catalog: &Catalog,
    scenes: &std::path::Path,
    units: Units,
    wanted: &dyn Fn(u32) -> bool,
) -> Result<Vec<Drawn>> {
    let mut out = Vec::new();
    for e in catalog
        .figures
        .iter()
        .filter(|e| matches!(e.kind, Kind::SoilEnvelope | Kind::SoilShearCurve) && wanted(e.number))
    {
        let Some(file) = file_of(e.series.as_deref()) else {
            continue;
        };
        let s = soil_of(scenes, file)?;
        let (p_unit, p) = match units {
            Units::Us => ("psi", PSI),
            Units::Si => ("kPa", 1e3),
        };
        let (d_unit, d) = match units {
            Units::Us => ("in", IN),
            Units::Si => ("mm", 1e-3),
        };
        let series_name = e.series.clone().unwrap_or_default();
        let (figure, command) = if e.kind == Kind::SoilEnvelope {
            let points: Vec<(f64, f64)> = (0..=60)
                .map(|k| {
                    let sigma = 0.25 * f64::from(k) * PSI;
                    (sigma / p, soil::strength(&s, sigma, 0.0) / p)
                })
                .collect();
            (
                Figure {
                    slug: format!("fig{:03}", e.number),
                    title: format!(
                        "Figure {}: static failure envelope, series {series_name}",
                        e.number
                    ),
                    x_label: format!("normal stress ({p_unit})"),
                    y_label: format!("shear strength ({p_unit})"),
                    x_axis: XAxis::Sequence {
                        name: "normal_stress_mpsi",
                        per_unit: 1000.0,
                    },
                    series: vec![Series {
                        name: "model, A1: A - M exp(-N sigma)".into(),
                        legend: true,
                        points,
                        style: Style::Line,
                        color: 0,
                    }],
                    equal_aspect: false,
                },
                format!("(A1) with the constants of scenes/{file}"),
            )
        } else {
            let tau_m = soil::strength(&s, SIGMA, RATE);
            let points: Vec<(f64, f64)> = (0..=60)
                .map(|k| {
                    let delta = 0.05 * f64::from(k) * IN;
                    (delta / d, soil::kondner(tau_m, s.g, delta) / p)
                })
                .collect();
            (
                Figure {
                    slug: format!("fig{:03}", e.number),
                    title: format!(
                        "Figure {}: shear stress against displacement, series {series_name}",
                        e.number
                    ),
                    x_label: format!("shear displacement ({d_unit})"),
                    y_label: format!("shear stress ({p_unit})"),
                    x_axis: XAxis::Sequence {
                        name: "displacement_um",
                        per_unit: 1000.0,
                    },
                    series: vec![Series {
                        name: "model, A2 and A3 at 4.11 psi, 0.75 in/s".into(),
                        legend: true,
                        points,
                        style: Style::Line,
                        color: 0,
                    }],
                    equal_aspect: false,
                },
                format!("(A2) and (A3) with the constants of scenes/{file}"),
            )
        };
        out.push(Drawn {
            number: e.number,
            figure,
            scene: format!("scenes/{file}"),
            command,
            marks: Vec::new(),
            band: None,
        });
    }
    Ok(out)
}
