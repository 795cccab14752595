//! Variance-based sensitivity: first-order and total Sobol indices by the Saltelli design
//! with the Saltelli (2010) first-order and Jansen (1999) total estimators, bootstrap 95 %
//! intervals; and the one-at-a-time tornado.
//!
//! Inputs are taken as independent (declared correlations are not used here; a caller
//! says so): with correlated inputs the indices are not a decomposition of the variance.

use rayon::prelude::*;

use super::propagate::lhs;
use super::rng::Rng;
use super::stats::percentile;
use super::{Failure, Failures, Uncertainty, failures};
use crate::model::Parameters;

const TAG_A: u64 = 10;
const TAG_B: u64 = 11;
const TAG_RESAMPLE: u64 = 12;
const TAG_BOOTSTRAP: u64 = 13;
/// Most attempts at one design row before the analysis gives up.
pub const MAX_ATTEMPTS: usize = 20;

/// One parameter's indices, with bootstrap 95 % intervals `[low, high]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Index {
    /// First-order index `S_i`: the share of the variance that parameter `i` alone explains.
    pub first: f64,
    /// Its 95 % interval.
    pub first_ci: [f64; 2],
    /// Total index `S_Ti`: the share that involves parameter `i` (alone or with others).
    pub total: f64,
    /// Its 95 % interval.
    pub total_ci: [f64; 2],
}

/// The indices of every parameter and what they cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Indices {
    /// One per input dimension, in order.
    pub indices: Vec<Index>,
    /// Mean of the output over the base samples (A and B).
    pub mean: f64,
    /// Variance of the output over the base samples (0: the output does not vary, every
    /// index is then 0).
    pub variance: f64,
    /// Design rows `N` (each `k + 2` evaluations).
    pub rows: usize,
    /// Rows redrawn because an evaluation in them failed.
    pub resampled: usize,
    /// Failed evaluations, by kind.
    pub failures: Failures,
}

/// A design row that failed [`MAX_ATTEMPTS`] times.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "design row {row} failed {MAX_ATTEMPTS} times (last: {last:?}); the output fails over much of the declared ranges"
)]
pub struct SobolError {
    /// The row.
    pub row: usize,
    /// The last failure.
    pub last: Failure,
}

/// The outputs of one design row: `f(A_j)`, `f(B_j)`, `f(AB_j^(i))` for each `i`.
struct Row {
    a: f64,
    b: f64,
    ab: Vec<f64>,
    redrawn: bool,
    failed: Vec<Failure>,
}

fn evaluate_row<F>(a: &[f64], b: &[f64], f: &F) -> Result<(f64, f64, Vec<f64>), Failure>
where
    F: Fn(&[f64]) -> Result<f64, Failure>,
{
    let fa = f(a)?;
    let fb = f(b)?;
    let mut ab = Vec::with_capacity(a.len());
    let mut x = a.to_vec();
    for i in 0..a.len() {
        x[i] = b[i];
        ab.push(f(&x)?);
        x[i] = a[i];
    }
    Ok((fa, fb, ab))
}

/// First-order and total estimates over the rows `pick`: `S_i = mean((f_B - f0) (f_ABi -
/// f_A)) / V` (Saltelli 2010, with `f_B` centred on the mean `f0`, which leaves the
/// expectation and lowers the variance) and `S_Ti = mean((f_A - f_ABi)^2) / (2 V)` (Jansen).
fn estimate(rows: &[Row], pick: &[usize], k: usize) -> (Vec<f64>, Vec<f64>, f64, f64) {
    let n = pick.len() as f64;
    let mean = pick.iter().map(|&j| rows[j].a + rows[j].b).sum::<f64>() / (2.0 * n);
    let var = pick
        .iter()
        .map(|&j| (rows[j].a - mean).powi(2) + (rows[j].b - mean).powi(2))
        .sum::<f64>()
        / (2.0 * n);
    let mut first = vec![0.0; k];
    let mut total = vec![0.0; k];
    if var > 0.0 {
        for i in 0..k {
            let s: f64 = pick
                .iter()
                .map(|&j| (rows[j].b - mean) * (rows[j].ab[i] - rows[j].a))
                .sum();
            let t: f64 = pick
                .iter()
                .map(|&j| (rows[j].a - rows[j].ab[i]).powi(2))
                .sum();
            first[i] = s / n / var;
            total[i] = t / (2.0 * n) / var;
        }
    }
    (first, total, mean, var)
}

/// Sobol indices of `f` over `k` independent inputs, uniforms in (0, 1): `n` rows of the
/// Saltelli design (A and B Latin hypercubes seeded by `seed`, `n (k + 2)` evaluations),
/// a failed row redrawn (uniformly at random, from its own stream) up to
/// [`MAX_ATTEMPTS`] times, `bootstrap` resamples of the rows for the intervals. `done` is
/// called after each row.
///
/// # Errors
/// A row that failed [`MAX_ATTEMPTS`] times.
pub fn saltelli<F>(
    k: usize,
    n: usize,
    seed: u64,
    bootstrap: usize,
    f: F,
    done: &(dyn Fn() + Sync),
) -> Result<Indices, SobolError>
where
    F: Fn(&[f64]) -> Result<f64, Failure> + Sync,
{
    let a = lhs(n, k, seed, TAG_A);
    let b = lhs(n, k, seed, TAG_B);
    let rows: Vec<Result<Row, SobolError>> = (0..n)
        .into_par_iter()
        .map(|j| {
            let mut failed = Vec::new();
            let (mut aj, mut bj) = (a[j].clone(), b[j].clone());
            for attempt in 0..MAX_ATTEMPTS {
                match evaluate_row(&aj, &bj, &f) {
                    Ok((fa, fb, ab)) => {
                        done();
                        return Ok(Row {
                            a: fa,
                            b: fb,
                            ab,
                            redrawn: attempt > 0,
                            failed,
                        });
                    }
                    Err(e) => failed.push(e),
                }
                let mut r = Rng::stream(seed, &[TAG_RESAMPLE, j as u64, attempt as u64]);
                aj = (0..k).map(|_| r.uniform()).collect();
                bj = (0..k).map(|_| r.uniform()).collect();
            }
            done();
            Err(SobolError {
                row: j,
                last: failed.last().copied().unwrap_or(Failure::NoSolution),
            })
        })
        .collect();
    let rows: Vec<Row> = rows.into_iter().collect::<Result<_, _>>()?;
    let all: Vec<usize> = (0..n).collect();
    let (first, total, mean, variance) = estimate(&rows, &all, k);
    let mut boot_first = vec![Vec::with_capacity(bootstrap); k];
    let mut boot_total = vec![Vec::with_capacity(bootstrap); k];
    for s in 0..bootstrap {
        let mut r = Rng::stream(seed, &[TAG_BOOTSTRAP, s as u64]);
        let pick: Vec<usize> = (0..n).map(|_| r.below(n)).collect();
        let (bf, bt, _, _) = estimate(&rows, &pick, k);
        for i in 0..k {
            boot_first[i].push(bf[i]);
            boot_total[i].push(bt[i]);
        }
    }
    let interval = |v: &mut Vec<f64>, x: f64| {
        if v.is_empty() {
            return [x, x];
        }
        v.sort_by(f64::total_cmp);
        [percentile(v, 0.025), percentile(v, 0.975)]
    };
    let indices = (0..k)
        .map(|i| Index {
            first: first[i],
            first_ci: interval(&mut boot_first[i], first[i]),
            total: total[i],
            total_ci: interval(&mut boot_total[i], total[i]),
        })
        .collect();
    let failed: Vec<Result<(), Failure>> = rows
        .iter()
        .flat_map(|r| r.failed.iter().map(|e| Err(*e)))
        .collect();
    Ok(Indices {
        indices,
        mean,
        variance,
        rows: n,
        resampled: rows.iter().filter(|r| r.redrawn).count(),
        failures: failures(&failed),
    })
}

/// Sobol indices of the output `eval` over the entries of `u` about `base` (independent
/// marginals; correlations not used), as [`saltelli`].
///
/// # Errors
/// As [`saltelli`].
pub fn sobol<F>(
    u: &Uncertainty,
    base: &Parameters,
    n: usize,
    seed: u64,
    bootstrap: usize,
    eval: F,
    done: &(dyn Fn() + Sync),
) -> Result<Indices, SobolError>
where
    F: Fn(&crate::model::Model) -> Result<f64, Failure> + Sync,
{
    let indep = u.uncorrelated();
    saltelli(
        u.entries().len(),
        n,
        seed,
        bootstrap,
        |x| indep.model_at(base, x).and_then(|m| eval(&m)),
        done,
    )
}

/// One bar of the tornado: the output with one parameter at its low and high values and
/// every other at its point value.
#[derive(Clone, Debug, PartialEq)]
pub struct Bar {
    /// The parameter's key.
    pub key: &'static str,
    /// Its low and high values, SI ([`super::Distribution::tornado`]).
    pub values: [f64; 2],
    /// The output at each.
    pub outputs: [Result<f64, Failure>; 2],
}

impl Bar {
    /// `|output(high) - output(low)|`, 0 when either failed.
    #[must_use]
    pub fn swing(&self) -> f64 {
        match self.outputs {
            [Ok(l), Ok(h)] => (h - l).abs(),
            _ => 0.0,
        }
    }
}

/// The tornado of `eval` over the entries of `u` about `base`: one bar per entry, largest
/// swing first (bars with a failed side last, in entry order). `2 k` evaluations.
pub fn tornado<F>(u: &Uncertainty, base: &Parameters, eval: F) -> Vec<Bar>
where
    F: Fn(&crate::model::Model) -> Result<f64, Failure> + Sync,
{
    let k = u.entries().len();
    let centres: Vec<f64> = (0..k).map(|i| u.centre(i)).collect();
    let outputs: Vec<Result<f64, Failure>> = (0..2 * k)
        .into_par_iter()
        .map(|m| {
            let i = m / 2;
            let (lo, hi) = u.entries()[i].distribution.tornado(centres[i]);
            let mut v = centres.clone();
            v[i] = if m % 2 == 0 { lo } else { hi };
            u.model(base, &v).and_then(|model| eval(&model))
        })
        .collect();
    let mut bars: Vec<Bar> = u
        .entries()
        .iter()
        .enumerate()
        .map(|(i, e)| Bar {
            key: e.key,
            values: {
                let (lo, hi) = e.distribution.tornado(centres[i]);
                [lo, hi]
            },
            outputs: [outputs[2 * i], outputs[2 * i + 1]],
        })
        .collect();
    bars.sort_by(|x, y| {
        let failed = |b: &Bar| b.outputs.iter().any(Result::is_err);
        failed(x)
            .cmp(&failed(y))
            .then(y.swing().total_cmp(&x.swing()))
    });
    bars
}
