//! Figures 107-112: the steady analyses of test series 107-111, radius against steering
//! ratio and the states at the speed limit against the radius.

use anyhow::{Context as _, Result};

use super::bands::{self, Request};
use super::{Catalog, Drawn, Entry, Kind, Units};
use crate::figure::{Figure, Series, Style, XAxis};
use crate::model::limits::{self, LimitOptions, SpeedLimit};
use crate::model::{Model, Turn};
use crate::scene::Compiled;
use crate::scene::Scene;
use crate::units::{Dimension, FT, FT_PER_S};

/// What the steady figures lack.
pub const MISSING: &str = "the model's curve on series 139-144's constants (the same site 7B: Table 2's row of series 107-111 is lost); the measured points are lost with the figure";

/// The scene the steady figures are drawn from.
const SCENE: &str = "report_steady_R064ft.toml";

/// The radii of the report's steady tests, ft (Figure 108's caption prints 33.74 and
/// 63.69; paragraph 14 the others), with the criterion the report says governs there.
const REPORT_RADII: [(f64, &str); 6] = [
    (33.74, "stability"),
    (63.69, "stability"),
    (83.0, "power"),
    (104.0, "power"),
    (121.0, "power"),
    (156.0, "power"),
];

/// The speed of Figure 107's sweep (slow: the relation is the vehicle's and the soil's,
/// paragraph 14), m/s.
const RATIO_SPEED: f64 = 10.0 * FT_PER_S;

/// `x = C / L` of docs/model.md check 9 (the Coulomb limit of the slip geometry) for
/// `b = B / L`: the root of `(1/2) sqrt(x^2 + 1/4) = (x^2 + b x) asinh(1 / (2x))`.
fn coulomb_x(b: f64) -> f64 {
    let f = |x: f64| 0.5 * (x * x + 0.25).sqrt() - (x * x + b * x) * (1.0 / (2.0 * x)).asinh();
    let (mut lo, mut hi) = (1e-6, 1.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(lo).signum() == f(mid).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn series(name: &str, points: Vec<(f64, f64)>, style: Style, color: usize) -> Series {
    Series {
        name: name.to_owned(),
        legend: true,
        points,
        style,
        color,
    }
}

/// The steady figures wanted.
///
/// # Errors
/// The scene cannot be read.
pub fn draw(
    catalog: &Catalog,
    scenes: &std::path::Path,
    units: Units,
    wanted: &dyn Fn(u32) -> bool,
    request: Option<Request>,
) -> Result<Vec<Drawn>> {
    let entries: Vec<&Entry> = catalog
        .figures
        .iter()
        .filter(|e| e.kind.is_steady() && wanted(e.number))
        .collect();
    if entries.is_empty() {
        return Ok(Vec::new());
    }
    let path = scenes.join(SCENE);
    let scene = Scene::load(&path, &[]).with_context(|| path.display().to_string())?;
    let c = scene.compile()?;
    let model = &c.model;
    let scene_name = path.display().to_string();
    // Bands only where the scene declares its doubts.
    let sampled = request.filter(|_| !c.uncertainty.entries().is_empty());
    let mut out = Vec::new();
    let limits_at = |radii: &[f64]| -> Vec<(f64, SpeedLimit)> {
        radii
            .iter()
            .filter_map(|&r| {
                limits::speed_limit(model, r, Turn::Right, &LimitOptions::default())
                    .ok()
                    .map(|l| (r, l))
            })
            .collect()
    };
    let curve: Vec<f64> = (0..=28).map(|k| (30.0 + 5.0 * f64::from(k)) * FT).collect();
    let curve = limits_at(&curve);
    let report: Vec<f64> = REPORT_RADII.iter().map(|(r, _)| r * FT).collect();
    let report = limits_at(&report);
    let limit_bands = sampled
        .filter(|_| entries.iter().any(|e| e.kind != Kind::SteadyRadiusRatio))
        .map(|r| super::steady_bands::at_limits(&c, &curve, r));
    for e in entries {
        let mut d = if e.kind == Kind::SteadyRadiusRatio {
            ratio_figure(e, &c, units, &scene_name, sampled)
        } else {
            limit_figure(e, model, units, &scene_name, &curve, &report)
        };
        if let (Some(r), Some(b)) = (sampled, &limit_bands)
            && e.kind != Kind::SteadyRadiusRatio
        {
            super::steady_bands::add_to_limit_figure(
                &mut d,
                e.kind,
                b,
                r,
                units,
                model.options.gravity,
            );
            d.command = format!(
                "`tracksteer limit {scene_name} --radius 30ft,35ft,...,170ft --samples {} --seed {} --json` (the speed's band; the other quantities are each sample's state at its limit)",
                r.samples, r.seed
            );
        }
        if d.band.is_none() && request.is_some() {
            d.band = Some(bands::absent(&format!(
                "{scene_name} declares no `[uncertainty]`"
            )));
        }
        out.push(d);
    }
    Ok(out)
}

/// Figure 107: the radius against the steering ratio at a low speed, with the kinematic
/// radius and the Coulomb limit of the slip geometry (docs/model.md check 9).
fn ratio_figure(
    e: &Entry,
    c: &Compiled,
    units: Units,
    scene: &str,
    sampled: Option<Request>,
) -> Drawn {
    let model = &c.model;
    let sys = units.system();
    let l = |si: f64| sys.value(si, Dimension::Length);
    let ratios: Vec<f64> = (0..=39).map(|k| 1.05 + 0.05 * f64::from(k)).collect();
    let sweep = limits::ratio_sweep_branch(model, RATIO_SPEED, Turn::Right, &ratios);
    let points: Vec<(f64, f64)> = sweep
        .points
        .iter()
        .filter_map(|(r, s)| {
            s.as_ref()
                .ok()
                .filter(|s| s.converged)
                .and_then(|s| s.solution.radius())
                .map(|rad| (*r, l(rad)))
        })
        .collect();
    let b = model.vehicle.tread;
    let kin = |eps: f64| 0.5 * b * (eps + 1.0) / (eps - 1.0);
    let x = coulomb_x(b / model.vehicle.contact_length);
    let factor = 1.0 + 2.0 * x * model.vehicle.contact_length / b;
    let kinematic: Vec<(f64, f64)> = ratios.iter().map(|&r| (r, l(kin(r)))).collect();
    let coulomb: Vec<(f64, f64)> = ratios.iter().map(|&r| (r, l(factor * kin(r)))).collect();
    // The band: each converged state of the sweep solved again on the samples.
    let (band_series, band) = match sampled {
        Some(r) => {
            let (lines, note) = super::steady_bands::ratio(c, &sweep, RATIO_SPEED, r, &l);
            (lines, Some(note))
        }
        None => (Vec::new(), None),
    };
    let mut marks = vec![(
        "Coulomb limit R / R_kin (docs/model.md check 9)".to_owned(),
        "-".to_owned(),
        format!("{factor:.3}"),
    )];
    let last = sweep.points.iter().rev().find_map(|(r, s)| {
        s.as_ref()
            .ok()
            .and_then(|s| s.solution.radius())
            .map(|rad| (*r, rad))
    });
    if let Some((eps, rad)) = last {
        marks.push((
            format!("the model's R / R_kin at ratio {eps:.2}"),
            "-".to_owned(),
            format!("{:.3}", rad / kin(eps)),
        ));
    }
    Drawn {
        number: e.number,
        figure: Figure {
            slug: format!("fig{:03}", e.number),
            title: format!(
                "Figure {}: turning radius against steering ratio at {}",
                e.number,
                crate::cli::output::quantity(RATIO_SPEED, Dimension::Speed, sys)
            ),
            x_label: "steering ratio V_outer / V_inner".to_owned(),
            y_label: format!("turning radius ({})", sys.unit(Dimension::Length)),
            x_axis: XAxis::Sequence {
                name: "ratio_milli",
                per_unit: 1000.0,
            },
            series: band_series
                .into_iter()
                .chain([
                    series("model", points, Style::Line, 0),
                    series("kinematic (no slip)", kinematic, Style::Line, 7),
                    series(
                        &format!("Coulomb limit, {factor:.3} x kinematic"),
                        coulomb,
                        Style::Line,
                        3,
                    ),
                ])
                .collect(),
            equal_aspect: false,
        },
        scene: scene.to_owned(),
        command: format!(
            "`tracksteer ratio-sweep {scene} --ratios 1.05:3:0.05 --speed \"10 ft/s\" --turn right`{}",
            if band.is_some() {
                " (the band: `steady --ratio R --speed \"10 ft/s\" --turn right --samples N` at each ratio)"
            } else {
                ""
            }
        ),
        marks,
        band,
    }
}

/// A quantity of the state at a speed limit, in the figure's units.
type Quantity = Box<dyn Fn(&SpeedLimit) -> f64>;

/// Figures 108-112: a quantity of the state at the speed limit against the radius, with
/// the report's radii marked.
fn limit_figure(
    e: &Entry,
    model: &Model,
    units: Units,
    scene: &str,
    curve: &[(f64, SpeedLimit)],
    report: &[(f64, SpeedLimit)],
) -> Drawn {
    let sys = units.system();
    let g = model.options.gravity;
    let (label, value): (String, Quantity) = match e.kind {
        Kind::SteadyInnerSpeed => (
            format!("inner track velocity ({})", sys.unit(Dimension::Speed)),
            Box::new(move |l| {
                let s = &l.state.solution;
                sys.value(s.tracks[1 - s.outer()].speed, Dimension::Speed)
            }),
        ),
        Kind::SteadyOuterSpeed => (
            format!("outer track velocity ({})", sys.unit(Dimension::Speed)),
            Box::new(move |l| {
                let s = &l.state.solution;
                sys.value(s.tracks[s.outer()].speed, Dimension::Speed)
            }),
        ),
        Kind::SteadyVehicleSpeed => (
            format!("vehicle speed ({})", sys.unit(Dimension::Speed)),
            Box::new(move |l| sys.value(l.speed, Dimension::Speed)),
        ),
        Kind::SteadyPower => (
            format!("power requirement ({})", sys.unit(Dimension::Power)),
            Box::new(move |l| sys.value(l.state.solution.power_total(), Dimension::Power)),
        ),
        _ => (
            "lateral acceleration (g)".to_owned(),
            Box::new(move |l| l.state.solution.lateral_accel_g(g).abs()),
        ),
    };
    let r = |si: f64| sys.value(si, Dimension::Length);
    let line: Vec<(f64, f64)> = curve.iter().map(|(rad, l)| (r(*rad), value(l))).collect();
    let dots: Vec<(f64, f64)> = report.iter().map(|(rad, l)| (r(*rad), value(l))).collect();
    // Figure 108's caption says where stability governs; the marks go there once.
    let marks = report
        .iter()
        .filter(|_| e.kind == Kind::SteadyInnerSpeed)
        .zip(REPORT_RADII.iter())
        .map(|((rad, l), (_, says))| {
            let kind = if l.governing.is_stability() {
                "stability"
            } else {
                "power"
            };
            (
                format!(
                    "what governs at {}",
                    crate::cli::output::quantity(*rad, Dimension::Length, sys)
                ),
                (*says).to_owned(),
                format!("{kind} ({})", l.governing.name()),
            )
        })
        .collect();
    Drawn {
        number: e.number,
        figure: Figure {
            slug: format!("fig{:03}", e.number),
            title: format!("Figure {}: {}", e.number, e.kind.what()),
            x_label: format!("turning radius ({})", sys.unit(Dimension::Length)),
            y_label: label,
            x_axis: XAxis::Sequence {
                name: "radius_mm",
                per_unit: 1000.0,
            },
            series: vec![
                series("model (speed limit)", line, Style::Line, 0),
                series("the report's test radii", dots, Style::Points, 1),
            ],
            equal_aspect: false,
        },
        scene: scene.to_owned(),
        command: format!("`tracksteer limit {scene} --radius 30ft,35ft,...,170ft --json`"),
        marks,
        band: None,
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_coulomb_factor_is_the_documented_one() {
        // docs/model.md check 9: B/L = 85/105 gives R / R_kin = 1.336.
        let b = 85.0 / 105.0;
        let x = super::coulomb_x(b);
        assert!((x - 0.136).abs() < 1e-3, "{x}");
        assert!((1.0 + 2.0 * x / b - 1.336).abs() < 1e-3);
    }
}
