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
