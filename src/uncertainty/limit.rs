//! The speed limit over samples of the uncertainty: its statistics and the share of
//! samples each criterion governed. What `limit --samples` prints per radius and the
//! sandbox's Limits chart draws as bands (the same function, so the same seed gives the
//! same band).

use std::collections::BTreeMap;

use super::{Failure, Failures, Outcome, Sampling, Stats, Uncertainty, propagate_until};
use crate::model::limits::{Criterion, LimitError, SpeedLimit};
use crate::model::{Model, Parameters};

/// The criteria a speed limit can be governed by (their names, [`Criterion::name`]).
pub const CRITERIA: [&str; 7] = [
    "power",
    "slip-jump",
    "pivot-at-front",
    "radius-jump",
    "roll-over",
    "spin-out",
    "search-bound",
];

/// The statistics of a speed limit over the samples.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitBand {
    /// Failed samples by kind.
    pub failures: Failures,
    /// The speed limit's statistics, m/s (`None` when no sample gave one).
    pub speed: Option<Stats>,
    /// The share of the samples each criterion governed (by [`Criterion::name`]), with a
    /// `failed` share for the samples without a limit; the shares sum to 1.
    pub governing: BTreeMap<String, f64>,
}

impl LimitBand {
    /// The shares, largest first.
    #[must_use]
    pub fn governing_sorted(&self) -> Vec<(&str, f64)> {
        let mut v: Vec<(&str, f64)> = self
            .governing
            .iter()
            .map(|(k, s)| (k.as_str(), *s))
            .collect();
        v.sort_by(|a, b| b.1.total_cmp(&a.1));
        v
    }
}

/// One sample's limit: its speed (m/s) and criterion, or why it has none (a search that
/// ends at its highest speed is [`Failure::SearchBound`], one whose state did not converge
/// or that found no start [`Failure::NoSolution`]).
///
/// # Errors
/// As above.
pub fn sample_limit(l: Result<SpeedLimit, LimitError>) -> Result<(f64, &'static str), Failure> {
    let l = l.map_err(|_| Failure::NoSolution)?;
    match failure(&l) {
        Some(f) => Err(f),
        None => Ok((l.speed, l.governing.name())),
    }
}

/// Why a found limit is a failed sample, if it is: at the search bound
/// ([`Failure::SearchBound`]), or on a state that did not converge ([`Failure::NoSolution`]).
#[must_use]
pub fn failure(l: &SpeedLimit) -> Option<Failure> {
    if l.governing == Criterion::SearchBound {
        Some(Failure::SearchBound)
    } else if l.state.converged {
        None
    } else {
        Some(Failure::NoSolution)
    }
}

/// The speed-limit search `search` on `run.samples` samples of `u` about `base` (each
/// sample's limit or its failure, e.g. through [`sample_limit`]); `None` when `run.stop`
/// gave up. `point` is the point result (speed m/s, criterion) reported for zero widths.
pub fn limit_band(
    u: &Uncertainty,
    base: &Parameters,
    run: &Sampling<'_>,
    point: Option<(f64, &'static str)>,
    search: impl Fn(&Model) -> Result<(f64, &'static str), Failure> + Sync,
) -> Option<LimitBand> {
    let out = propagate_until(u, base, run.samples, run.seed, search, run.done, run.stop)?;
    Some(match out {
        Outcome::Point => LimitBand {
            failures: Failures::default(),
            speed: point.map(|(v, _)| Stats::point(v)),
            governing: super::shares([point.map(|(_, g)| g)]),
        },
        Outcome::Samples(r) => {
            let v: Vec<f64> = r.iter().flatten().map(|(v, _)| *v).collect();
            LimitBand {
                failures: super::failures(&r),
                speed: Stats::of(&v),
                governing: super::shares(r.iter().map(|x| x.as_ref().ok().map(|(_, g)| *g))),
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::CRITERIA;
    use crate::model::limits::Criterion;

    #[test]
    fn every_criterion_has_its_name() {
        for c in [
            Criterion::Power,
            Criterion::SlipJump { track: 0 },
            Criterion::PivotAtFront,
            Criterion::RadiusJump,
            Criterion::RollOver,
            Criterion::SpinOut,
            Criterion::SearchBound,
        ] {
            assert!(CRITERIA.contains(&c.name()), "{}", c.name());
        }
    }
}
