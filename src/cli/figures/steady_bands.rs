//! The bands of Figures 107-112 (`figures --samples`): Figure 107's radius solved again on
//! each sample at each ratio of the sweep (`steady --samples`), and the states at each
//! sample's speed limit at each radius (`limit --samples`, with the state kept).

use super::bands::{self, Request};
use super::{Drawn, Kind, Units};
use crate::figure::Series;
use crate::model::limits::{self, LimitOptions, RatioSweep, SpeedLimit};
use crate::model::steady::SteadyDrive;
use crate::model::{Model, Turn};
use crate::scene::Compiled;
use crate::uncertainty::{self, Failure, Failures, Outcome, Stats};
use crate::units::Dimension;

/// The quantities of the states at the speed limit, in the order of [`at_limits`]'s
/// statistics.
const QUANTITIES: [Kind; 5] = [
    Kind::SteadyInnerSpeed,
    Kind::SteadyOuterSpeed,
    Kind::SteadyVehicleSpeed,
    Kind::SteadyPower,
    Kind::SteadyLateralAccel,
];

/// Per radius (m), the statistics of the state at each sample's limit, in
/// [`QUANTITIES`] order; and the failures over all radii.
pub struct LimitBands {
    per_radius: Vec<(f64, [Option<Stats>; 5])>,
    failures: Failures,
}

/// The speed-limit search on `r.samples` samples of the scene's doubts at each radius of
/// `curve`: the inner and outer track speeds and the speed (m/s), the total power (W) and
/// `|lateral acceleration|` (m/s^2) of the state at each sample's limit; `None` where no
/// sample gave a limit.
pub fn at_limits(c: &Compiled, curve: &[(f64, SpeedLimit)], r: Request) -> LimitBands {
    let base = c.model.parameters();
    let mut all = Vec::new();
    let per_radius = curve
        .iter()
        .map(|(rad, _)| {
            let eval = |m: &Model| -> Result<[f64; 5], Failure> {
                let l = limits::speed_limit(m, *rad, Turn::Right, &LimitOptions::default())
                    .map_err(|_| Failure::NoSolution)?;
                // A limit at the search bound, or on a state that did not converge, is
                // a failed sample, as in `limit --samples`.
                if let Some(f) = uncertainty::limit::failure(&l) {
                    return Err(f);
                }
                let s = &l.state.solution;
                Ok([
                    s.tracks[1 - s.outer()].speed,
                    s.tracks[s.outer()].speed,
                    l.speed,
                    s.power_total(),
                    s.lateral_accel_g(1.0).abs(),
                ])
            };
            let out =
                uncertainty::propagate(&c.uncertainty, &base, r.samples, r.seed, eval, &|| {});
            let stats = match out {
                Outcome::Point => [None; 5],
                Outcome::Samples(v) => {
                    all.push(uncertainty::failures(&v));
                    std::array::from_fn(|k| {
                        let xs: Vec<f64> = v
                            .iter()
                            .filter_map(|x| x.as_ref().ok().map(|q| q[k]))
                            .collect();
                        Stats::of(&xs)
                    })
                }
            };
            (*rad, stats)
        })
        .collect();
    LimitBands {
        per_radius,
        failures: Failures::sum(&all),
    }
}

/// Adds the band of `kind` to the limit figure `d` (under its model line) and its note.
pub fn add_to_limit_figure(
    d: &mut Drawn,
    kind: Kind,
    b: &LimitBands,
    r: Request,
    units: Units,
    gravity: f64,
) {
    let sys = units.system();
    let unit: Box<dyn Fn(f64) -> f64> = match kind {
        Kind::SteadyPower => Box::new(move |v| sys.value(v, Dimension::Power)),
        Kind::SteadyLateralAccel => Box::new(move |v| v / gravity),
        _ => Box::new(move |v| sys.value(v, Dimension::Speed)),
    };
    let k = QUANTITIES.iter().position(|q| *q == kind).unwrap_or(0);
    let points: Vec<(f64, Option<Stats>)> = b
        .per_radius
        .iter()
        .map(|(rad, st)| (sys.value(*rad, Dimension::Length), st[k]))
        .collect();
    bands::beneath(&mut d.figure.series, bands::lines(&points, &*unit));
    d.band = Some(bands::note(r, &b.failures));
}

/// Figure 107's band: each converged state of `sweep` (at `speed`, m/s, turning right)
/// solved again on the samples; the radius's lines in the figure's units (`length`) and
/// the note.
pub fn ratio(
    c: &Compiled,
    sweep: &RatioSweep,
    speed: f64,
    r: Request,
    length: &dyn Fn(f64) -> f64,
) -> (Vec<Series>, String) {
    let mut failures = Vec::new();
    let points: Vec<(f64, Option<Stats>)> = sweep
        .points
        .iter()
        .filter_map(|(ratio, s)| s.as_ref().ok().filter(|s| s.converged).map(|s| (*ratio, s)))
        .map(|(ratio, s)| {
            let drive = SteadyDrive::Ratio {
                ratio,
                speed,
                turn: Turn::Right,
            };
            let b = uncertainty::steady::steady_bands(
                &c.uncertainty,
                &c.model,
                &drive,
                s,
                &uncertainty::Sampling::new(r.samples, r.seed),
            );
            let radius = b.as_ref().and_then(|b| {
                failures.push(b.failures.clone());
                b.stats
                    .iter()
                    .find(|(o, _)| o.key == "radius")
                    .map(|(_, st)| *st)
            });
            (ratio, radius)
        })
        .collect();
    (
        bands::lines(&points, length),
        bands::note(r, &Failures::sum(&failures)),
    )
}
