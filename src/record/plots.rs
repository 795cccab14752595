//! The time series: one entity per line under `plots/`, its name and colour logged once.

use crate::overlay::colour::{SIDES, TOTAL};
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
}

const fn s(path: &'static str, name: &'static str, colour: Rgba) -> Series {
    Series { path, name, colour }
}

/// Every plotted line. Power is plotted in kW (the only unit that is not SI, for
/// readability); everything else is SI or dimensionless.
pub const SERIES: [Series; 14] = [
    s("plots/speed", "speed v (m/s)", TOTAL),
    s("plots/lateral_accel", "lateral acceleration (g)", TOTAL),
    s("plots/power/total", "total power PT (kW)", TOTAL),
    s("plots/power/left", "left track power (kW)", SIDES[0]),
    s("plots/power/right", "right track power (kW)", SIDES[1]),
    s("plots/radius", "turning radius R (m)", TOTAL),
    s("plots/pivot_offset", "pivot offset P (m)", TOTAL),
    s("plots/xi/left", "xi left = C/L", SIDES[0]),
    s("plots/xi/right", "xi right = C/L", SIDES[1]),
    s(
        "plots/steering_ratio",
        "steering ratio V_outer/V_inner",
        TOTAL,
    ),
    s("plots/track_speed/left", "left track speed (m/s)", SIDES[0]),
    s(
        "plots/track_speed/right",
        "right track speed (m/s)",
        SIDES[1],
    ),
    s(
        "plots/slip_speed/left",
        "left mean slip speed (m/s)",
        SIDES[0],
    ),
    s(
        "plots/slip_speed/right",
        "right mean slip speed (m/s)",
        SIDES[1],
    ),
];

/// The value of each line of [`SERIES`] (in its order); `None` where the quantity is not
/// defined (straight running, a locked inner track, a radius beyond the plot's range).
#[must_use]
pub fn values(r: &Readouts, look: &Look) -> [Option<f64>; 14] {
    let kw = 1e-3;
    [
        Some(r.speed),
        Some(r.lateral_accel_g),
        Some(r.power_total * kw),
        Some(r.power[0] * kw),
        Some(r.power[1] * kw),
        r.radius.filter(|&x| x <= look.plot_radius_max),
        r.pivot_offset,
        r.xi.map(|x| x[0]),
        r.xi.map(|x| x[1]),
        r.steering_ratio,
        Some(r.track_speed[0]),
        Some(r.track_speed[1]),
        Some(r.slip_speed[0]),
        Some(r.slip_speed[1]),
    ]
}
