//! The time series: one entity per line under `plots/`, its name and colour logged once,
//! and the tabs of plots of the default layout.

use super::blueprint::PlotTab;
use crate::overlay::palette::{LIMIT, SIDES, TOTAL};
use crate::overlay::{Look, Readouts, Rgba};

/// One plotted line.
#[derive(Clone, Copy, Debug)]
pub struct Series {
    /// Entity path.
    pub path: &'static str,
    /// Legend (with the unit).
    pub name: &'static str,
    /// Line colour.
    pub colour: Rgba,
    /// The value plotted, in the legend's unit; `None` where it is not defined.
    pub value: fn(&Readouts, &Look) -> Option<f64>,
}

const fn s(
    path: &'static str,
    name: &'static str,
    colour: Rgba,
    value: fn(&Readouts, &Look) -> Option<f64>,
) -> Series {
    Series {
        path,
        name,
        colour,
        value,
    }
}

const KW: f64 = 1e-3;
const KN: f64 = 1e-3;
const KPA: f64 = 1e-3;

/// Every plotted line. Units are SI or dimensionless except for readability: power in kW,
/// forces in kN, stress in kPa, angles in degrees.
pub const SERIES: [Series; 25] = [
    s("plots/speed", "speed v (m/s)", TOTAL, |r, _| Some(r.speed)),
    s("plots/yaw_rate", "yaw rate r (deg/s)", TOTAL, |r, _| {
        Some(r.yaw_rate.to_degrees())
    }),
    s(
        "plots/lateral_accel",
        "lateral acceleration (g)",
        TOTAL,
        |r, _| Some(r.lateral_accel_g),
    ),
    s("plots/side_slip", "side slip (deg)", TOTAL, |r, _| {
        Some(r.side_slip.to_degrees())
    }),
    s("plots/heading", "heading psi (deg)", TOTAL, |r, _| {
        Some(r.heading.to_degrees())
    }),
    s("plots/radius", "turning radius R (m)", TOTAL, |r, l| {
        r.radius.filter(|&x| x <= l.plot_radius_max)
    }),
    s(
        "plots/track_speed/left",
        "left track speed (m/s)",
        SIDES[0],
        |r, _| Some(r.track_speed[0]),
    ),
    s(
        "plots/track_speed/right",
        "right track speed (m/s)",
        SIDES[1],
        |r, _| Some(r.track_speed[1]),
    ),
    s(
        "plots/slip_speed/left",
        "left mean slip speed (m/s)",
        SIDES[0],
        |r, _| Some(r.slip_speed[0]),
    ),
    s(
        "plots/slip_speed/right",
        "right mean slip speed (m/s)",
        SIDES[1],
        |r, _| Some(r.slip_speed[1]),
    ),
    s(
        "plots/tension/left",
        "left tension T (kN)",
        SIDES[0],
        |r, _| Some(r.tension[0] * KN),
    ),
    s(
        "plots/tension/right",
        "right tension T (kN)",
        SIDES[1],
        |r, _| Some(r.tension[1] * KN),
    ),
    s(
        "plots/normal_load/left",
        "left normal load N (kN)",
        SIDES[0],
        |r, _| Some(r.normal_load[0] * KN),
    ),
    s(
        "plots/normal_load/right",
        "right normal load N (kN)",
        SIDES[1],
        |r, _| Some(r.normal_load[1] * KN),
    ),
    s(
        "plots/min_pressure/left",
        "left least normal stress (kPa)",
        SIDES[0],
        |r, _| Some(r.min_pressure[0] * KPA),
    ),
    s(
        "plots/min_pressure/right",
        "right least normal stress (kPa)",
        SIDES[1],
        |r, _| Some(r.min_pressure[1] * KPA),
    ),
    s("plots/xi/left", "xi left = C/L", SIDES[0], |r, _| {
        r.xi.map(|x| x[0])
    }),
    s("plots/xi/right", "xi right = C/L", SIDES[1], |r, _| {
        r.xi.map(|x| x[1])
    }),
    s("plots/power/total", "total power PT (kW)", TOTAL, |r, _| {
        Some(r.power_total * KW)
    }),
    s(
        "plots/power/left",
        "left track power (kW)",
        SIDES[0],
        |r, _| Some(r.power[0] * KW),
    ),
    s(
        "plots/power/right",
        "right track power (kW)",
        SIDES[1],
        |r, _| Some(r.power[1] * KW),
    ),
    s(
        "plots/power/available",
        "available power Pav (kW)",
        LIMIT,
        |r, _| Some(r.power_available * KW),
    ),
    s(
        "plots/pivot_offset/p",
        "pivot offset P (m)",
        TOTAL,
        |r, _| r.pivot_offset,
    ),
    s(
        "plots/pivot_offset/front",
        "front of the contact L/2 (m)",
        LIMIT,
        |r, _| Some(r.half_contact_length),
    ),
    s(
        "plots/steering_ratio",
        "steering ratio V_outer/V_inner",
        TOTAL,
        |r, _| r.steering_ratio,
    ),
];

/// The measured track speeds (points beside the drive's lines), `[left, right]`.
pub const MEASURED: [&str; 2] = [
    "plots/track_speed/left_measured",
    "plots/track_speed/right_measured",
];

/// The markers of the tripped criteria (a sweep), under the speed plot.
pub const TRIPPED: &str = "plots/speed/tripped";

/// The value of each line of [`SERIES`] (in its order).
#[must_use]
pub fn values(r: &Readouts, look: &Look) -> Vec<Option<f64>> {
    SERIES.iter().map(|s| (s.value)(r, look)).collect()
}

/// The least span of each plot's value axis, in its unit: a plot whose data span less is
/// shown over this span about their middle, so that rounding noise on a constant signal
/// (a heading drifting by 1e-4 deg in straight running) is drawn as the flat line it is,
/// not stretched over the whole plot. Plots not listed keep the viewer's own range.
pub const MIN_SPAN: [(&str, f64); 15] = [
    ("plots/speed", 0.2),
    ("plots/yaw_rate", 1.0),
    ("plots/lateral_accel", 0.02),
    ("plots/side_slip", 1.0),
    ("plots/heading", 2.0),
    ("plots/radius", 2.0),
    ("plots/track_speed", 0.2),
    ("plots/slip_speed", 0.05),
    ("plots/tension", 1.0),
    ("plots/normal_load", 1.0),
    ("plots/min_pressure", 2.0),
    ("plots/xi", 0.02),
    ("plots/power", 2.0),
    ("plots/pivot_offset", 0.05),
    ("plots/steering_ratio", 0.02),
];

/// The plot a series path belongs to: its first two segments (`plots/track_speed/left`
/// is drawn in `plots/track_speed`).
#[must_use]
pub fn plot_of(path: &str) -> &str {
    match path.match_indices('/').nth(1) {
        Some((i, _)) => &path[..i],
        None => path,
    }
}

/// The least and greatest value logged in each plot of [`MIN_SPAN`].
#[derive(Clone, Debug, Default)]
pub struct Extents {
    /// `(min, max)` per entry of [`MIN_SPAN`]; `None` before a value.
    seen: [Option<(f64, f64)>; MIN_SPAN.len()],
}

impl Extents {
    /// Takes in one step's values, in the order of [`SERIES`] (non-finite ones ignored).
    pub fn include(&mut self, values: &[Option<f64>]) {
        for (series, v) in SERIES.iter().zip(values) {
            let Some(v) = v.filter(|v| v.is_finite()) else {
                continue;
            };
            let plot = plot_of(series.path);
            if let Some(k) = MIN_SPAN.iter().position(|(p, _)| *p == plot) {
                let e = self.seen[k].get_or_insert((v, v));
                e.0 = e.0.min(v);
                e.1 = e.1.max(v);
            }
        }
    }

    /// The value range to show the plot `origin` over: `None` (the viewer's own) when its
    /// data span at least its [`MIN_SPAN`] or it has none; otherwise that span about the
    /// data's middle.
    #[must_use]
    pub fn fixed_range(&self, origin: &str) -> Option<[f64; 2]> {
        let k = MIN_SPAN.iter().position(|(p, _)| *p == origin)?;
        let (lo, hi) = self.seen[k]?;
        let span = MIN_SPAN[k].1;
        let mid = 0.5 * (lo + hi);
        (hi - lo < span).then_some([mid - 0.5 * span, mid + 0.5 * span])
    }
}

/// The tabs of plots of the layout (title with unit, origin, legend shown); `sweep` shows
/// the legend of the speed plot (its tripped markers).
#[must_use]
pub fn tabs(sweep: bool) -> Vec<PlotTab> {
    vec![
        (
            "motion",
            vec![
                ("speed m/s", "plots/speed", sweep),
                ("yaw rate deg/s", "plots/yaw_rate", false),
                ("lat. accel. g", "plots/lateral_accel", false),
                ("side slip deg", "plots/side_slip", false),
                ("heading deg", "plots/heading", false),
                ("radius m", "plots/radius", false),
            ],
        ),
        (
            "tracks",
            vec![
                ("track speed m/s", "plots/track_speed", true),
                ("slip speed m/s", "plots/slip_speed", true),
                ("tension kN", "plots/tension", true),
                ("normal load kN", "plots/normal_load", true),
                ("least stress kPa", "plots/min_pressure", true),
                ("xi = C/L", "plots/xi", true),
            ],
        ),
        (
            "power, pivot",
            vec![
                ("power kW", "plots/power", true),
                ("pivot offset m", "plots/pivot_offset", true),
                ("steering ratio", "plots/steering_ratio", false),
            ],
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::{Extents, MIN_SPAN, SERIES, plot_of, tabs};

    /// One step's values with `heading` and `speed` set, the rest absent.
    fn values(heading: f64, speed: f64) -> Vec<Option<f64>> {
        SERIES
            .iter()
            .map(|s| match s.path {
                "plots/heading" => Some(heading),
                "plots/speed" => Some(speed),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_nearly_constant_plot_is_shown_over_its_least_span_and_a_varying_one_is_not() {
        let mut e = Extents::default();
        for k in 0..50 {
            let t = f64::from(k);
            e.include(&values(12.0 + 4e-4 * t / 50.0, 0.5 * t));
        }
        let r = e.fixed_range("plots/heading").expect("heading fixed");
        assert!((r[1] - r[0] - 2.0).abs() < 1e-12, "{r:?}");
        // About the middle of the data, 12 + 2e-4 * 49 / 50.
        assert!(
            (0.5 * (r[0] + r[1]) - (12.0 + 2e-4 * 0.98)).abs() < 1e-9,
            "{r:?}"
        );
        assert_eq!(
            e.fixed_range("plots/speed"),
            None,
            "speed varies by 24.5 m/s"
        );
        assert_eq!(e.fixed_range("plots/tension"), None, "no data");
        // Non-finite values are not data.
        let mut e = Extents::default();
        e.include(&values(f64::NAN, f64::INFINITY));
        assert_eq!(e.fixed_range("plots/heading"), None);
    }

    #[test]
    fn every_plot_of_the_layout_has_a_least_span() {
        assert_eq!(plot_of("plots/track_speed/left"), "plots/track_speed");
        assert_eq!(plot_of("plots/speed"), "plots/speed");
        for (_, plots) in tabs(false) {
            for (title, origin, _) in plots {
                assert!(
                    MIN_SPAN.iter().any(|(p, span)| *p == origin && *span > 0.0),
                    "{title} ({origin})"
                );
            }
        }
        for s in &SERIES {
            assert!(
                MIN_SPAN.iter().any(|(p, _)| *p == plot_of(s.path)),
                "{}",
                s.path
            );
        }
    }
}
