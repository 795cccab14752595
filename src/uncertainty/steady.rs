//! The scalar outputs of a steady state and their statistics over samples of the
//! uncertainty: what `steady --samples` prints and the sandbox draws beside its numbers
//! (the same function, so the same seed gives the same bands).

use super::{Failure, Failures, Outcome, Sampling, Stats, Uncertainty, propagate_until};
use crate::model::steady::{self, Steady, SteadyDrive};
use crate::model::{Dimension, Model, Solution};

/// A scalar output of a steady state: its JSON key, how to show it, how to read it.
#[derive(Debug)]
pub struct Output {
    /// The JSON key (as in `steady --json`).
    pub key: &'static str,
    /// Its dimension for display (`None`: shown as a number with `unit`).
    pub dim: Option<Dimension>,
    /// The unit written when `dim` is `None`.
    pub unit: &'static str,
    /// The value, SI (`None` where undefined, e.g. the radius in straight running).
    pub get: fn(&Model, &Solution) -> Option<f64>,
}

/// The scalar outputs of a steady state, in `steady --json` order.
pub const OUTPUTS: [Output; 13] = [
    Output {
        key: "v_x",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.velocity[0]),
    },
    Output {
        key: "v_y",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.velocity[1]),
    },
    Output {
        key: "yaw_rate",
        dim: None,
        unit: "rad/s",
        get: |_, s| Some(s.yaw_rate),
    },
    Output {
        key: "speed",
        dim: Some(Dimension::Speed),
        unit: "",
        get: |_, s| Some(s.speed()),
    },
    Output {
        key: "radius",
        dim: Some(Dimension::Length),
        unit: "",
        get: |_, s| s.radius(),
    },
    Output {
        key: "side_slip",
        dim: Some(Dimension::Angle),
        unit: "",
        get: |_, s| Some(s.side_slip()),
    },
    Output {
        key: "pivot_offset",
        dim: Some(Dimension::Length),
        unit: "",
        get: |_, s| s.centres.map(|c| c.pivot_offset),
    },
    Output {
        key: "steering_ratio",
        dim: Some(Dimension::Dimensionless),
        unit: "",
        get: |_, s| s.steering_ratio(),
    },
    Output {
        key: "lateral_accel_g",
        dim: None,
        unit: "g",
        get: |m, s| Some(s.lateral_accel_g(m.options.gravity)),
    },
    Output {
        key: "power_total",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.power_total()),
    },
    Output {
        key: "power_diff",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.power_diff()),
    },
    Output {
        key: "dissipation",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.dissipation()),
    },
    Output {
        key: "sprocket_power_total",
        dim: Some(Dimension::Power),
        unit: "",
        get: |_, s| Some(s.sprocket_power_total()),
    },
];

impl Output {
    /// The output called `key` (a key of `steady --json`).
    #[must_use]
    pub fn find(key: &str) -> Option<&'static Self> {
        OUTPUTS.iter().find(|o| o.key == key)
    }
}

/// The statistics of every steady output over the samples.
#[derive(Clone, Debug)]
pub struct SteadyBands {
    /// Samples asked for.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// Failed samples by kind.
    pub failures: Failures,
    /// Each output defined in some valid sample, with its statistics (in the output's SI
    /// unit), in [`OUTPUTS`] order.
    pub stats: Vec<(&'static Output, Stats)>,
}

impl SteadyBands {
    /// The statistics of the output called `key`, if any valid sample defines it.
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&Stats> {
        self.stats
            .iter()
            .find(|(o, _)| o.key == key)
            .map(|(_, s)| s)
    }
}

/// The steady drive `drive` solved on `run.samples` samples of `u` about `model`, each
/// from the point result's solution `point` when it converged (else from the kinematic
/// guess; no sample starts from another's); `None` when `run.stop` gave up. A sample that
/// does not converge is [`Failure::NoSolution`]. Every width zero: the point result's own
/// values ([`Stats::point`]).
#[must_use]
pub fn steady_bands(
    u: &Uncertainty,
    model: &Model,
    drive: &SteadyDrive,
    point: &Steady,
    run: &Sampling<'_>,
) -> Option<SteadyBands> {
    let (n, seed) = (run.samples, run.seed);
    let base = model.parameters();
    let start = point.converged.then_some(&point.solution);
    let eval = |m: &Model| match steady::solve(m, drive, start) {
        Ok(s) if s.converged => Ok(OUTPUTS.iter().map(|o| (o.get)(m, &s.solution)).collect()),
        _ => Err(Failure::NoSolution),
    };
    let outcome: Outcome<Vec<Option<f64>>> =
        propagate_until(u, &base, n, seed, eval, run.done, run.stop)?;
    let (failures, stats) = match outcome {
        Outcome::Point => (
            Failures::default(),
            OUTPUTS
                .iter()
                .filter_map(|o| (o.get)(model, &point.solution).map(|x| (o, Stats::point(x))))
                .collect(),
        ),
        Outcome::Samples(r) => {
            let f = super::failures(&r);
            let stats = OUTPUTS
                .iter()
                .enumerate()
                .filter_map(|(i, o)| {
                    let v: Vec<f64> = r.iter().flatten().filter_map(|x| x[i]).collect();
                    Stats::of(&v).map(|s| (o, s))
                })
                .collect();
            (f, stats)
        }
    };
    Some(SteadyBands {
        samples: n,
        seed,
        failures,
        stats,
    })
}
