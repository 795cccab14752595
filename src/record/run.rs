//! What a recording records: a transient run as it is integrated, one steady state, or a
//! speed-limit sweep. Each solution comes from the model's own solvers and is logged as is.

use super::{RecordError, Recorder};
use crate::model::drive::Drive;
use crate::model::limits::{self, LimitError, LimitOptions, SpeedLimit};
use crate::model::steady::{self, SteadyDrive};
use crate::model::transient::{self, TransientError, TransientOptions};
use crate::model::{Solution, State, Turn};

/// A transient run that could not be recorded to its end.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The integrator stopped (the samples before stand in the recording).
    #[error(transparent)]
    Transient(#[from] TransientError),
    /// The recording failed.
    #[error(transparent)]
    Record(#[from] RecordError),
}

/// The scene's drive has no speed-limit sweep.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct NoSweep(pub String);

/// Records the transient run of `drive` from `initial` for `duration` s with a sample
/// every `interval` s (each sample the integrator's full solution, per-node data included),
/// calling `progress` after each. Returns the integrator's accepted and rejected steps.
///
/// # Errors
/// The integrator's failure (the samples before it are recorded) or the recording's.
#[allow(clippy::too_many_arguments)]
pub fn transient(
    recorder: &mut Recorder<'_>,
    drive: &Drive,
    initial: &State,
    duration: f64,
    interval: f64,
    opts: &TransientOptions,
    mut progress: impl FnMut(),
) -> Result<(usize, usize), RunError> {
    let model = recorder.model;
    let mut failed: Option<RecordError> = None;
    let steps = transient::simulate_with(model, drive, initial, duration, interval, opts, |s| {
        if failed.is_none()
            && let Err(e) = recorder.log(s)
        {
            failed = Some(e);
        }
        progress();
    });
    if let Some(e) = failed {
        return Err(e.into());
    }
    Ok(steps?)
}

/// The turn a steady drive sweeps over speed: its radius, its steering ratio, or for track
/// speeds the ratio of the faster to the slower track (both must drive forward and differ).
///
/// # Errors
/// [`NoSweep`] for track speeds that are equal or not both positive.
pub fn sweep_of(drive: &SteadyDrive) -> Result<Sweep, NoSweep> {
    match *drive {
        SteadyDrive::Radius { radius, turn, .. } => Ok(Sweep::Radius { radius, turn }),
        SteadyDrive::Ratio { ratio, turn, .. } => Ok(Sweep::Ratio { ratio, turn }),
        SteadyDrive::Tracks { left, right } => {
            if !(left > 0.0 && right > 0.0) || left == right {
                return Err(NoSweep(format!(
                    "drive.left = {left} m/s, drive.right = {right} m/s: a speed-limit sweep needs a turn (both tracks forward, at different speeds), or a radius or ratio drive"
                )));
            }
            let turn = if left > right {
                Turn::Right
            } else {
                Turn::Left
            };
            Ok(Sweep::Ratio {
                ratio: left.max(right) / left.min(right),
                turn,
            })
        }
    }
}

/// A turn whose speed limit is swept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sweep {
    /// A fixed radius, m.
    Radius {
        /// Radius of the CG path, m.
        radius: f64,
        /// Direction.
        turn: Turn,
    },
    /// A fixed steering ratio.
    Ratio {
        /// `V_outer / V_inner`.
        ratio: f64,
        /// Direction.
        turn: Turn,
    },
}

impl Sweep {
    fn at(self, speed: f64) -> SteadyDrive {
        match self {
            Self::Radius { radius, turn } => SteadyDrive::Radius {
                radius,
                speed,
                turn,
            },
            Self::Ratio { ratio, turn } => SteadyDrive::Ratio { ratio, speed, turn },
        }
    }
}

/// The speed limit of `sweep` (the model's search).
///
/// # Errors
/// The search's failure (bad options, no steady state at the first speed).
pub fn speed_limit(
    model: &crate::model::Model,
    sweep: Sweep,
    opts: &LimitOptions,
) -> Result<SpeedLimit, LimitError> {
    match sweep {
        Sweep::Radius { radius, turn } => limits::speed_limit(model, radius, turn, opts),
        Sweep::Ratio { ratio, turn } => limits::speed_limit_at_ratio(model, ratio, turn, opts),
    }
}

/// Records the steady states of the sweep up to `limit` on the sweep timeline: every
/// speed step below the limit (each continued from the previous state, as the search does;
/// a step with no steady state is left out) and the state at the limit. Returns the states
/// logged.
///
/// # Errors
/// The recording's failure.
pub fn record_sweep(
    recorder: &mut Recorder<'_>,
    sweep: Sweep,
    limit: &SpeedLimit,
    opts: &LimitOptions,
    mut progress: impl FnMut(),
) -> Result<usize, RecordError> {
    let model = recorder.model;
    let mut prev: Option<Solution> = None;
    let mut logged = 0;
    let mut k = 0.0;
    loop {
        let v = opts.start_speed + k * opts.speed_step;
        if v >= limit.speed {
            break;
        }
        if let Ok(st) = steady::solve(model, &sweep.at(v), prev.as_ref()) {
            recorder.log(&st.solution)?;
            logged += 1;
            prev = Some(st.solution);
        }
        progress();
        k += 1.0;
    }
    recorder.log(&limit.state.solution)?;
    Ok(logged + 1)
}
