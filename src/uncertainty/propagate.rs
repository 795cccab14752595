//! Monte Carlo propagation on a Latin hypercube, one evaluation per sample, on all cores.

use rayon::prelude::*;

use super::rng::Rng;
use super::{Failure, Uncertainty};
use crate::model::{Model, Parameters};

/// Stream tags: one per purpose, so that no two purposes share random numbers.
pub(crate) const TAG_PERMUTATION: u64 = 1;
pub(crate) const TAG_JITTER: u64 = 2;

/// A Latin hypercube of `n` rows in `k` dimensions, uniforms in (0, 1): in each dimension
/// every one of the `n` equal strata holds exactly one row. Dimension `d`'s permutation of
/// the strata is drawn from the stream `(seed, tag, PERMUTATION, d)`, row `i`'s position
/// within its strata from the stream `(seed, tag, JITTER, i)`: one stream per sample.
#[must_use]
pub fn lhs(n: usize, k: usize, seed: u64, tag: u64) -> Vec<Vec<f64>> {
    let perms: Vec<Vec<usize>> = (0..k)
        .map(|d| {
            let mut r = Rng::stream(seed, &[tag, TAG_PERMUTATION, d as u64]);
            let mut p: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                p.swap(i, r.below(i + 1));
            }
            p
        })
        .collect();
    (0..n)
        .map(|i| {
            let mut r = Rng::stream(seed, &[tag, TAG_JITTER, i as u64]);
            perms
                .iter()
                .map(|p| (p[i] as f64 + r.uniform()) / n as f64)
                .collect()
        })
        .collect()
}

/// How many samples, which seed, and the caller's hooks: `done` after each sample (a
/// progress bar), `stop` to give up (checked before each sample).
#[derive(Clone, Copy)]
pub struct Sampling<'a> {
    /// Samples (Latin-hypercube rows).
    pub samples: usize,
    /// The seed of the design.
    pub seed: u64,
    /// Called after each sample.
    pub done: &'a (dyn Fn() + Sync),
    /// Gives up when it returns true.
    pub stop: &'a (dyn Fn() -> bool + Sync),
}

impl Sampling<'static> {
    /// `samples` samples of `seed`, no progress, never stopped.
    #[must_use]
    pub fn new(samples: usize, seed: u64) -> Self {
        Self {
            samples,
            seed,
            done: &|| {},
            stop: &|| false,
        }
    }
}

/// What a propagation gives.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome<T> {
    /// Every width is zero: every sample would be the point input, so the caller reports
    /// the point result itself (nothing was evaluated).
    Point,
    /// One result per sample, in sample order.
    Samples(Vec<Result<T, Failure>>),
}

/// Draws `samples` parameter sets from `u` about `base` (a Latin hypercube seeded by
/// `seed`) and evaluates `eval` on each valid one, in parallel; `done` is called after
/// each sample (a progress bar). A sample out of range is [`Failure::OutOfRange`] and is
/// not evaluated. Results are collected by index: the same for any number of threads.
pub fn propagate<T, F>(
    u: &Uncertainty,
    base: &Parameters,
    samples: usize,
    seed: u64,
    eval: F,
    done: &(dyn Fn() + Sync),
) -> Outcome<T>
where
    T: Send,
    F: Fn(&Model) -> Result<T, Failure> + Sync,
{
    // Never stopped, so always `Some`.
    propagate_until(u, base, samples, seed, eval, done, &|| false)
        .unwrap_or_else(|| Outcome::Samples(Vec::new()))
}

/// [`propagate`] that gives up when `stop` returns true (checked before each sample; the
/// sandbox's bands stop this way when their inputs change): `None` then, and nothing of
/// the partial run is returned. Results that finish are those of [`propagate`].
pub fn propagate_until<T, F>(
    u: &Uncertainty,
    base: &Parameters,
    samples: usize,
    seed: u64,
    eval: F,
    done: &(dyn Fn() + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> Option<Outcome<T>>
where
    T: Send,
    F: Fn(&Model) -> Result<T, Failure> + Sync,
{
    if u.is_zero_width() {
        return Some(Outcome::Point);
    }
    let design = lhs(samples, u.entries().len(), seed, 0);
    let results = design
        .par_iter()
        .map(|row| {
            if stop() {
                return None;
            }
            let r = u.model_at(base, row).and_then(|m| eval(&m));
            done();
            Some(r)
        })
        .collect::<Option<Vec<_>>>()?;
    Some(Outcome::Samples(results))
}
