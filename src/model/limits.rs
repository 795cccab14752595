//! Speed limits on a steady turn (report paragraph 14, Figures 107–112; MODEL.md section 9),
//! and radius against steering ratio.
//!
//! The speed is raised along the turn, continuing the steady solution from step to step,
//! until the first criterion trips; continuous criteria are then located by bisection.
//!
//! | criterion | rule | source |
//! |---|---|---|
//! | power | `PT` (A61) exceeds the power available at the sprockets | paper |
//! | (a) slip jump | slope of a track's contact-averaged slip speed against `v` exceeds `slip_jump_factor` (5) times its running mean | paper (no number given; ours) |
//! | (b) pivot at front | hull ICR reaches the front edge, `X_I >= L/2` | paper |
//! | (c) radius jump | same rule as (a) on the turning radius; only where the radius is an output (fixed steering ratio) | paper |
//! | roll-over | the inner track's normal stress from load transfer alone (no tension relief) reaches zero | addition |
//! | spin-out | no steady solution | addition |

use super::normal;
use super::steady::{self, Steady, SteadyDrive, SteadyError};
use super::{Model, Solution, Turn};

/// A speed-limit criterion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Criterion {
    /// `PT` reached the power available at the sprockets.
    Power,
    /// (a) Rapid change of the slip speed of a track (`[left, right]` index).
    SlipJump {
        /// The track, 0 left, 1 right.
        track: usize,
    },
    /// (b) The pivot (hull ICR) reached the front edge of the contact.
    PivotAtFront,
    /// (c) Rapid change of the turning radius (fixed-ratio sweeps only).
    RadiusJump,
    /// Addition: the inner track's load-transfer normal stress reached zero.
    RollOver,
    /// Addition: no steady solution beyond this speed.
    SpinOut,
    /// None tripped up to the search bound.
    SearchBound,
}

impl Criterion {
    /// Short name (CLI tables, JSON).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Power => "power",
            Self::SlipJump { .. } => "slip-jump",
            Self::PivotAtFront => "pivot-at-front",
            Self::RadiusJump => "radius-jump",
            Self::RollOver => "roll-over",
            Self::SpinOut => "spin-out",
            Self::SearchBound => "search-bound",
        }
    }

    /// Whether the criterion is one of stability (everything but power and the bound).
    #[must_use]
    pub fn is_stability(self) -> bool {
        !matches!(self, Self::Power | Self::SearchBound)
    }
}

/// Options of a speed-limit search.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitOptions {
    /// First speed of the sweep, m/s.
    pub start_speed: f64,
    /// Speed step of the sweep, m/s.
    pub speed_step: f64,
    /// Highest speed searched, m/s.
    pub max_speed: f64,
    /// Factor over the running mean slope that counts as a rapid change ((a), (c)).
    pub slip_jump_factor: f64,
    /// Steps before the rapid-change rule is armed (the running mean needs a history).
    pub slip_jump_warmup: usize,
    /// Power available at the sprockets, W; `None` takes the vehicle's.
    pub power: Option<f64>,
    /// Speed resolution of the bisection, m/s.
    pub resolution: f64,
}

impl Default for LimitOptions {
    fn default() -> Self {
        Self {
            start_speed: 1.0,
            speed_step: 0.5,
            max_speed: 40.0,
            slip_jump_factor: 5.0,
            slip_jump_warmup: 3,
            power: None,
            resolution: 1e-4,
        }
    }
}

/// The speed limit of one turn.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedLimit {
    /// The highest admissible speed, m/s.
    pub speed: f64,
    /// The criterion that governed.
    pub governing: Criterion,
    /// The steady state at the limit.
    pub state: Steady,
    /// Every criterion that tripped in the final speed step, with its speed (m/s), lowest
    /// first.
    pub tripped: Vec<(Criterion, f64)>,
    /// Steady solves performed.
    pub solves: usize,
}

/// A speed limit could not be searched.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LimitError {
    /// Options or inputs out of range.
    #[error("{0}")]
    Input(String),
    /// Not even the first speed of the sweep has a steady solution.
    #[error("no steady state at the starting speed {speed} m/s: {source}")]
    NoStart {
        /// The starting speed, m/s.
        speed: f64,
        /// Why.
        source: SteadyError,
    },
}

/// Contact-averaged slip speed of each track, m/s.
#[must_use]
pub fn mean_slip_speed(sol: &Solution) -> [f64; 2] {
    [0, 1].map(|j| {
        let nodes = &sol.tracks[j].nodes;
        let length: f64 = nodes.iter().map(|n| n.weight).sum();
        let total: f64 = nodes.iter().map(|n| n.weight * n.slip_speed()).sum();
        if length > 0.0 { total / length } else { 0.0 }
    })
}

/// Least normal stress of the inner track from load transfer alone (A5 without the relief),
/// Pa: negative means roll-over has begun.
#[must_use]
pub fn inner_base_min_stress(model: &Model, sol: &Solution) -> f64 {
    let veh = &model.vehicle;
    let l = veh.contact_length;
    let g = model.options.gravity;
    let inner = 1 - sol.outer();
    let side = super::Side::of(inner).sign();
    let base = normal::base_stress(
        veh.weight / (veh.track_width * l),
        model.ground.slope.cos(),
        veh.cg_height / l,
        veh.tread / l,
        veh.cg_offset / l,
        side,
        (sol.slope_gravity[0], sol.slope_gravity[1]),
        (sol.acceleration[0] / g, sol.acceleration[1] / g),
    );
    (base.c0 - 0.5 * base.c1.abs()).min(base.c0 + 0.5 * base.c1.abs())
}

/// Signed margins of the continuous criteria at a state (positive = admissible):
/// power, pivot, roll-over.
fn margins(model: &Model, power: f64, sol: &Solution) -> [f64; 3] {
    let half = 0.5 * model.vehicle.contact_length;
    let pivot = sol.centres.map_or(f64::INFINITY, |c| half - c.hull[0]);
    [
        power - sol.power_total(),
        pivot,
        inner_base_min_stress(model, sol),
    ]
}

const CONTINUOUS: [Criterion; 3] = [
    Criterion::Power,
    Criterion::PivotAtFront,
    Criterion::RollOver,
];

/// Raises the speed of the turn `drive_at(v)` until the first criterion trips.
///
/// # Errors
/// [`LimitError::Input`] for bad options, [`LimitError::NoStart`] when the first speed
/// has no steady state.
pub fn speed_limit_with(
    model: &Model,
    drive_at: impl Fn(f64) -> SteadyDrive,
    radius_is_output: bool,
    opts: &LimitOptions,
) -> Result<SpeedLimit, LimitError> {
    let ok = opts.start_speed > 0.0
        && opts.speed_step > 0.0
        && opts.max_speed > opts.start_speed
        && opts.slip_jump_factor > 1.0
        && opts.resolution > 0.0
        && opts.power.is_none_or(|p| p > 0.0 && p.is_finite());
    if !ok {
        return Err(LimitError::Input(
            "limit options: need 0 < start_speed < max_speed, speed_step > 0, slip_jump_factor > 1, resolution > 0, power > 0"
                .into(),
        ));
    }
    let power = opts.power.unwrap_or(model.vehicle.sprocket_power);
    let mut solves = 1;
    let first = steady::solve(model, &drive_at(opts.start_speed), None).map_err(|source| {
        LimitError::NoStart {
            speed: opts.start_speed,
            source,
        }
    })?;
    let mut prev = first;
    let mut v_prev = opts.start_speed;
    let mut slopes: Vec<[f64; 3]> = Vec::new();
    let mut prev_obs = observed(&prev.solution);
    // Already over a continuous limit at the start?
    let m0 = margins(model, power, &prev.solution);
    if let Some(k) = (0..3).find(|&k| m0[k] < 0.0) {
        return Ok(SpeedLimit {
            speed: v_prev,
            governing: CONTINUOUS[k],
            state: prev,
            tripped: vec![(CONTINUOUS[k], v_prev)],
            solves,
        });
    }
    loop {
        let v = (v_prev + opts.speed_step).min(opts.max_speed);
        solves += 1;
        let next = match steady::solve(model, &drive_at(v), Some(&prev.solution)) {
            Ok(s) => s,
            Err(_) => {
                // Spin-out: bisect on existence of a solution.
                let (vs, st, n) =
                    bisect_existence(model, &drive_at, v_prev, v, prev.clone(), opts.resolution);
                solves += n;
                // A continuous criterion may trip before the solution is lost.
                let mut tripped = vec![(Criterion::SpinOut, vs, st.clone())];
                let (more, n) = continuous_trips(
                    model,
                    &drive_at,
                    power,
                    &st.solution,
                    (v_prev, vs),
                    &prev,
                    opts,
                );
                tripped.extend(more);
                return Ok(conclude(tripped, solves + n));
            }
        };
        let (mut tripped, n) = continuous_trips(
            model,
            &drive_at,
            power,
            &next.solution,
            (v_prev, v),
            &prev,
            opts,
        );
        solves += n;
        // Rapid changes: slopes of the observed quantities against speed.
        let obs = observed(&next.solution);
        let slope: [f64; 3] =
            std::array::from_fn(|i| ((obs[i] - prev_obs[i]) / (v - v_prev)).abs());
        if slopes.len() >= opts.slip_jump_warmup {
            #[allow(clippy::cast_precision_loss)]
            let n = slopes.len() as f64;
            for i in 0..3 {
                if i == 2 && !radius_is_output {
                    continue;
                }
                let mean = slopes.iter().map(|s| s[i]).sum::<f64>() / n;
                if mean > 0.0 && slope[i] > opts.slip_jump_factor * mean {
                    let c = if i < 2 {
                        Criterion::SlipJump { track: i }
                    } else {
                        Criterion::RadiusJump
                    };
                    tripped.push((c, v_prev, prev.clone()));
                }
            }
        }
        if !tripped.is_empty() {
            return Ok(conclude(tripped, solves));
        }
        slopes.push(slope);
        prev_obs = obs;
        prev = next;
        v_prev = v;
        if v >= opts.max_speed {
            return Ok(SpeedLimit {
                speed: v,
                governing: Criterion::SearchBound,
                state: prev,
                tripped: Vec::new(),
                solves,
            });
        }
    }
}

/// The continuous criteria over their limit at `at`, each located by bisection in
/// `bracket` starting from `start`; with the solves spent.
fn continuous_trips(
    model: &Model,
    drive_at: &impl Fn(f64) -> SteadyDrive,
    power: f64,
    at: &Solution,
    bracket: (f64, f64),
    start: &Steady,
    opts: &LimitOptions,
) -> (Vec<(Criterion, f64, Steady)>, usize) {
    let mg = margins(model, power, at);
    let mut out = Vec::new();
    let mut solves = 0;
    for k in 0..3 {
        if mg[k] < 0.0 {
            let (vc, st, n) = bisect_margin(
                model,
                drive_at,
                power,
                k,
                bracket.0,
                bracket.1,
                start,
                opts.resolution,
            );
            solves += n;
            out.push((CONTINUOUS[k], vc, st));
        }
    }
    (out, solves)
}

/// The limit from the criteria that tripped (non-empty): the lowest speed governs.
fn conclude(mut tripped: Vec<(Criterion, f64, Steady)>, solves: usize) -> SpeedLimit {
    tripped.sort_by(|a, b| a.1.total_cmp(&b.1));
    let list = tripped.iter().map(|(c, v, _)| (*c, *v)).collect();
    let (governing, speed, state) = tripped.swap_remove(0);
    SpeedLimit {
        speed,
        governing,
        state,
        tripped: list,
        solves,
    }
}

/// The quantities watched for rapid change: mean slip speed of each track, and radius.
fn observed(sol: &Solution) -> [f64; 3] {
    let w = mean_slip_speed(sol);
    [w[0], w[1], sol.radius().unwrap_or(0.0)]
}

#[allow(clippy::too_many_arguments)]
fn bisect_margin(
    model: &Model,
    drive_at: &impl Fn(f64) -> SteadyDrive,
    power: f64,
    k: usize,
    mut lo: f64,
    mut hi: f64,
    start: &Steady,
    resolution: f64,
) -> (f64, Steady, usize) {
    let mut best = start.clone();
    let mut n = 0;
    // Secant-bisection on the margin (positive at lo, negative at hi).
    let mut m_lo = margins(model, power, &start.solution)[k];
    let mut m_hi = f64::NAN;
    while hi - lo > resolution && n < 60 {
        let mid = if m_hi.is_finite() && m_lo > 0.0 && m_hi < 0.0 {
            let s = lo + (hi - lo) * m_lo / (m_lo - m_hi);
            s.clamp(lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo))
        } else {
            0.5 * (lo + hi)
        };
        n += 1;
        match steady::solve(model, &drive_at(mid), Some(&best.solution)) {
            Ok(s) => {
                let m = margins(model, power, &s.solution)[k];
                if m >= 0.0 {
                    lo = mid;
                    m_lo = m;
                    best = s;
                } else {
                    hi = mid;
                    m_hi = m;
                }
            }
            Err(_) => hi = mid,
        }
    }
    (lo, best, n)
}

fn bisect_existence(
    model: &Model,
    drive_at: &impl Fn(f64) -> SteadyDrive,
    mut lo: f64,
    mut hi: f64,
    start: Steady,
    resolution: f64,
) -> (f64, Steady, usize) {
    let mut best = start;
    let mut n = 0;
    while hi - lo > resolution.max(1e-3) && n < 40 {
        let mid = 0.5 * (lo + hi);
        n += 1;
        match steady::solve(model, &drive_at(mid), Some(&best.solution)) {
            Ok(s) => {
                lo = mid;
                best = s;
            }
            Err(_) => hi = mid,
        }
    }
    (lo, best, n)
}

/// The speed limit on a turn of radius `radius` (m) in direction `turn`.
///
/// # Errors
/// See [`speed_limit_with`]; also a radius that is not a finite positive number.
pub fn speed_limit(
    model: &Model,
    radius: f64,
    turn: Turn,
    opts: &LimitOptions,
) -> Result<SpeedLimit, LimitError> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(LimitError::Input(format!(
            "radius = {radius} m: must be a finite number > 0"
        )));
    }
    speed_limit_with(
        model,
        |v| SteadyDrive::Radius {
            radius,
            speed: v,
            turn,
        },
        false,
        opts,
    )
}

/// The speed limit at a fixed steering ratio (the radius is an output, so criterion (c)
/// applies).
///
/// # Errors
/// See [`speed_limit_with`].
pub fn speed_limit_at_ratio(
    model: &Model,
    ratio: f64,
    turn: Turn,
    opts: &LimitOptions,
) -> Result<SpeedLimit, LimitError> {
    if !(ratio.is_finite() && ratio >= 1.0) {
        return Err(LimitError::Input(format!(
            "steering ratio = {ratio}: must be a finite number >= 1"
        )));
    }
    speed_limit_with(
        model,
        |v| SteadyDrive::Ratio {
            ratio,
            speed: v,
            turn,
        },
        true,
        opts,
    )
}

/// Radius against steering ratio at a speed (Figure 107): one steady solve per ratio,
/// continuing from the previous one.
#[must_use]
pub fn ratio_sweep(
    model: &Model,
    speed: f64,
    turn: Turn,
    ratios: &[f64],
) -> Vec<(f64, Result<Steady, SteadyError>)> {
    let mut prev: Option<Solution> = None;
    ratios
        .iter()
        .map(|&ratio| {
            let res = steady::solve(
                model,
                &SteadyDrive::Ratio { ratio, speed, turn },
                prev.as_ref(),
            );
            if let Ok(s) = &res {
                prev = Some(s.solution.clone());
            }
            (ratio, res)
        })
        .collect()
}
