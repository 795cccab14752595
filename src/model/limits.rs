//! Speed limits on a steady turn (report paragraph 14, Figures 107–112; docs/model.md section 9),
//! and radius against steering ratio.
//!
//! The speed is raised along the turn in steps, following one branch of steady states
//! ([`super::branch`]: natural steps, pseudo-arclength continuation through folds), until
//! the first criterion trips; continuous criteria are then located by secant-bisection,
//! and spin-out is the fold where the branch turns back (no steady turn beyond it),
//! located by the continuation.
//!
//! | criterion | rule | source |
//! |---|---|---|
//! | power | `PT` (A61) exceeds the power available at the sprockets | paper |
//! | (a) slip jump | slope of a track's contact-averaged slip speed against `v` exceeds `slip_jump_factor` (5) times its running mean | paper (no number given; ours) |
//! | (b) pivot at front | hull ICR reaches the front edge, `X_I >= L/2` | paper |
//! | (c) radius jump | same rule as (a) on the turning radius; only where the radius is an output (fixed steering ratio) | paper |
//! | roll-over | the inner track's normal stress from load transfer alone (no tension relief) reaches zero | addition |
//! | spin-out | the branch of steady turns folds back: no steady turn on it beyond this speed | addition |

use super::branch::{BranchEnd, Follower, Next};
use super::normal;
use super::steady::{self, BeyondBranch, Steady, SteadyDrive, SteadyError};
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
    speed_limit_observed(model, drive_at, radius_is_output, opts, |_, _| {})
}

/// [`speed_limit_with`], handing each state of the stepped sweep below the limit to
/// `observe(speed, state)` as it is found (the first speed and every step the search
/// accepts, in rising speed), so that a caller (the recorder) need not solve them again.
///
/// The sweep follows one branch ([`super::branch::Follower`]): natural steps of
/// `speed_step`, pseudo-arclength continuation where a step fails or jumps; the fold where
/// the steady turn ceases to exist is the spin-out limit, located to `resolution`.
///
/// # Errors
/// As [`speed_limit_with`].
#[expect(
    clippy::too_many_lines,
    reason = "the search loop with its criteria checked in one place"
)]
pub fn speed_limit_observed(
    model: &Model,
    drive_at: impl Fn(f64) -> SteadyDrive,
    radius_is_output: bool,
    opts: &LimitOptions,
    mut observe: impl FnMut(f64, &Steady),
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
            solves: 1,
        });
    }
    observe(v_prev, &prev);
    let mut follow = Follower::new(
        model,
        &drive_at,
        v_prev,
        &prev,
        opts.speed_step,
        opts.resolution,
    );
    let mut solves = 1;
    loop {
        let v = (v_prev + opts.speed_step).min(opts.max_speed);
        let before = follow.solves;
        let next = follow.to(v);
        solves += follow.solves - before;
        let next = match next {
            Next::Reached(s) => s,
            Next::Ended(end) => {
                // Spin-out: the branch ends (at a fold) before v.
                let (vs, st) = if end.parameter >= v_prev {
                    (end.parameter, end.state)
                } else {
                    (v_prev, prev.clone())
                };
                let mut tripped = vec![(Criterion::SpinOut, vs, st.clone())];
                // A continuous criterion may trip before the branch ends.
                let (more, n) =
                    continuous_trips(model, &drive_at, power, (&prev, &st), (v_prev, vs), opts);
                tripped.extend(more);
                return Ok(conclude(tripped, solves + n));
            }
        };
        let (mut tripped, n) =
            continuous_trips(model, &drive_at, power, (&prev, &next), (v_prev, v), opts);
        solves += n;
        // Rapid changes: slopes of the observed quantities against speed.
        let obs = observed(&next.solution);
        let slope: [f64; 3] =
            std::array::from_fn(|i| ((obs[i] - prev_obs[i]) / (v - v_prev)).abs());
        if slopes.len() >= opts.slip_jump_warmup {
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
        observe(v, &next);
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

/// The continuous criteria over their limit at the upper state of `states`, each located
/// by secant-bisection in `bracket` (the speeds of the two states); with the solves spent.
fn continuous_trips(
    model: &Model,
    drive_at: &impl Fn(f64) -> SteadyDrive,
    power: f64,
    states: (&Steady, &Steady),
    bracket: (f64, f64),
    opts: &LimitOptions,
) -> (Vec<(Criterion, f64, Steady)>, usize) {
    let mg = margins(model, power, &states.1.solution);
    let mut out = Vec::new();
    let mut solves = 0;
    for k in 0..3 {
        if mg[k] < 0.0 {
            let (vc, st, n) =
                bisect_margin(model, drive_at, power, k, bracket, states, opts.resolution);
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

/// Secant-bisection on margin `k` between two states of the branch (margin positive at
/// the lower, negative at the upper), each solve started from the unknowns interpolated
/// between the states that bracket it. The highest admissible speed, its state and the
/// solves spent.
fn bisect_margin(
    model: &Model,
    drive_at: &impl Fn(f64) -> SteadyDrive,
    power: f64,
    k: usize,
    (mut lo, mut hi): (f64, f64),
    (start, end): (&Steady, &Steady),
    resolution: f64,
) -> (f64, Steady, usize) {
    let z_of = |v: f64, st: &Steady| steady::unknowns_from(model, &drive_at(v), &st.solution);
    let mut best = start.clone();
    let mut z_lo = z_of(lo, start);
    let mut z_hi = z_of(hi, end);
    let mut n = 0;
    let mut m_lo = margins(model, power, &start.solution)[k];
    let mut m_hi = margins(model, power, &end.solution)[k];
    while hi - lo > resolution && n < 60 {
        let mid = if m_hi.is_finite() && m_lo > 0.0 && m_hi < 0.0 {
            let s = lo + (hi - lo) * m_lo / (m_lo - m_hi);
            s.clamp(lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo))
        } else {
            0.5 * (lo + hi)
        };
        n += 1;
        let t = (mid - lo) / (hi - lo);
        let z0: [f64; 5] = std::array::from_fn(|i| z_lo[i] + t * (z_hi[i] - z_lo[i]));
        let drive = drive_at(mid);
        let found = steady::solve_near(model, &drive, z0, 20)
            .or_else(|| steady::solve(model, &drive, Some(&best.solution)).ok());
        match found {
            Some(s) => {
                let m = margins(model, power, &s.solution)[k];
                let z = z_of(mid, &s);
                if m >= 0.0 {
                    lo = mid;
                    m_lo = m;
                    z_lo = z;
                    best = s;
                } else {
                    hi = mid;
                    m_hi = m;
                    z_hi = z;
                }
            }
            None => hi = mid,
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

/// Radius against steering ratio at a speed (Figure 107) on one branch.
#[derive(Clone, Debug, PartialEq)]
pub struct RatioSweep {
    /// Each requested ratio (in the order given) with its steady state, or why there is
    /// none (a ratio beyond the end of the branch: [`SteadyError::BeyondBranch`]).
    pub points: Vec<(f64, Result<Steady, SteadyError>)>,
    /// Where the branch ends, if it ends before the largest ratio requested: the fold of
    /// the ratio (spin-out), with its state.
    pub end: Option<BranchEnd>,
}

/// Radius against steering ratio at a speed (Figure 107): the ratios in rising order on one
/// branch of steady turns, started from the kinematic guess at the smallest ratio and
/// followed by [`super::branch::Follower`] (natural steps, pseudo-arclength through folds);
/// ratios beyond the fold where the branch ends have no steady turn on this branch.
#[must_use]
pub fn ratio_sweep_branch(model: &Model, speed: f64, turn: Turn, ratios: &[f64]) -> RatioSweep {
    let drive_at = move |ratio: f64| SteadyDrive::Ratio { ratio, speed, turn };
    let mut order: Vec<usize> = (0..ratios.len()).collect();
    order.sort_by(|&a, &b| ratios[a].total_cmp(&ratios[b]));
    // (index into `ratios`, result), in the order visited.
    let mut results: Vec<(usize, Result<Steady, SteadyError>)> = Vec::with_capacity(ratios.len());
    let scale = ratios
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .filter(|d| *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    let scale = if scale.is_finite() {
        scale.min(0.1)
    } else {
        0.1
    };
    let mut follow: Option<Follower<'_, _>> = None;
    let mut last: Option<(f64, Steady)> = None;
    let mut end: Option<BranchEnd> = None;
    for &i in &order {
        let ratio = ratios[i];
        if let Some((r, st)) = &last
            && *r == ratio
        {
            results.push((i, Ok(st.clone())));
            continue;
        }
        let res = if let Some(e) = &end {
            Err(SteadyError::BeyondBranch(BeyondBranch {
                parameter: "steering ratio",
                end: e.parameter,
                fold: e.fold,
            }))
        } else if let Some(f) = follow.as_mut() {
            match f.to(ratio) {
                Next::Reached(st) => Ok(st),
                Next::Ended(e) => {
                    let err = SteadyError::BeyondBranch(BeyondBranch {
                        parameter: "steering ratio",
                        end: e.parameter,
                        fold: e.fold,
                    });
                    end = Some(e);
                    Err(err)
                }
            }
        } else {
            let res = steady::solve(model, &drive_at(ratio), None);
            if let Ok(st) = &res {
                follow = Some(Follower::new(model, drive_at, ratio, st, scale, 1e-4));
            }
            res
        };
        if let Ok(st) = &res {
            last = Some((ratio, st.clone()));
        }
        results.push((i, res));
    }
    results.sort_by_key(|(i, _)| *i);
    RatioSweep {
        points: results
            .into_iter()
            .map(|(i, res)| (ratios[i], res))
            .collect(),
        end,
    }
}

/// The points of [`ratio_sweep_branch`] (ratios beyond the end of the branch are
/// [`SteadyError::BeyondBranch`]).
#[must_use]
pub fn ratio_sweep(
    model: &Model,
    speed: f64,
    turn: Turn,
    ratios: &[f64],
) -> Vec<(f64, Result<Steady, SteadyError>)> {
    ratio_sweep_branch(model, speed, turn, ratios).points
}
