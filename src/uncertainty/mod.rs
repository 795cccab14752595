//! Uncertainty and sensitivity: the doubts about the parameters carried to the answer.
//!
//! An [`Uncertainty`] gives some of the registry's numeric parameters
//! ([`crate::model::registry::PARAMS`], addressed by their dotted keys) a [`Distribution`]
//! about their point value, with optional correlations (a Gaussian copula). [`propagate`]
//! draws a Latin hypercube of samples and runs one full evaluation per sample on all cores
//! (rayon); the results are collected by sample index, so they are the same whatever the
//! number of threads. [`stats`] summarises them (mean, standard deviation, 5/50/95 %
//! points, shares of categorical outcomes, failures by kind). [`sobol`] ranks the
//! parameters by their share of the output's variance (first-order and total indices, with
//! bootstrap intervals) and gives the one-at-a-time tornado.
//!
//! No GUI and no I/O: the scene section `[uncertainty]` is read by `crate::scene`, the
//! commands are in the binary. SI units throughout, as the registry's parameters.

mod dist;
pub mod limit;
pub mod normal;
mod propagate;
pub mod rng;
pub mod sobol;
pub mod stats;
pub mod steady;

pub use dist::{Distribution, Misfit};
pub use propagate::{Outcome, Sampling, lhs, propagate, propagate_until};
pub use stats::{Failures, Stats, shares};

use crate::model::registry::{self, Kind, Parameters};
use crate::model::{Model, ParamError};

/// One uncertain parameter: its registry key and its distribution (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Entry {
    /// Dotted registry key (`soil.a`).
    pub key: &'static str,
    /// Its distribution about the point value.
    pub distribution: Distribution,
}

/// A correlation between two uncertain parameters (of their normal scores).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Correlation {
    /// One parameter's key.
    pub a: &'static str,
    /// The other's.
    pub b: &'static str,
    /// The correlation coefficient, in (-1, 1).
    pub rho: f64,
}

/// A declaration that does not fit the parameters.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UncertaintyError {
    /// A key that is not a numeric parameter of the registry.
    #[error("`{0}` is not a numeric parameter")]
    UnknownKey(String),
    /// A parameter declared twice.
    #[error("declared twice")]
    Duplicate(&'static str),
    /// A distribution that does not fit the parameter's value.
    #[error("{misfit}")]
    Misfit {
        /// The parameter.
        key: &'static str,
        /// Why.
        misfit: Misfit,
    },
    /// A correlation that cannot be used.
    #[error("{message}")]
    Correlation {
        /// The pair, `a` and `b`, as declared.
        pair: (String, String),
        /// Why.
        message: String,
    },
}

/// Why one sample gave no result (counted per kind, never averaged in).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Failure {
    /// A sampled value out of its parameter's valid range (the key named; a sample that
    /// makes another parameter's range fail names that one).
    OutOfRange(&'static str),
    /// The solver found no solution.
    NoSolution,
    /// A speed-limit search reached its highest speed without a criterion tripping.
    SearchBound,
}

impl Failure {
    /// The kind's name in output (`out_of_range`, `no_solution`, `search_bound`).
    #[must_use]
    pub fn kind(self) -> &'static str {
        match self {
            Self::OutOfRange(_) => "out_of_range",
            Self::NoSolution => "no_solution",
            Self::SearchBound => "search_bound",
        }
    }
}

/// The uncertain parameters of a scene, with their point values.
#[derive(Clone, Debug, PartialEq)]
pub struct Uncertainty {
    entries: Vec<Entry>,
    centres: Vec<f64>,
    correlations: Vec<Correlation>,
    /// Lower Cholesky factor of the correlation matrix, when any correlation is declared.
    cholesky: Option<Vec<Vec<f64>>>,
}

impl Uncertainty {
    /// Nothing uncertain.
    #[must_use]
    pub fn none() -> Self {
        Self {
            entries: Vec::new(),
            centres: Vec::new(),
            correlations: Vec::new(),
            cholesky: None,
        }
    }

    /// The declaration `entries` (with `correlations`) about the point values `base`.
    ///
    /// # Errors
    /// A key declared twice, a distribution that does not fit its value
    /// ([`Distribution::check`]), a correlation between undeclared parameters, of a
    /// parameter with itself, outside (-1, 1), or a set of correlations that is not a
    /// valid correlation matrix (not positive definite).
    pub fn new(
        entries: Vec<Entry>,
        correlations: Vec<Correlation>,
        base: &Parameters,
    ) -> Result<Self, UncertaintyError> {
        let mut centres = Vec::with_capacity(entries.len());
        for (i, e) in entries.iter().enumerate() {
            if entries[..i].iter().any(|o| o.key == e.key) {
                return Err(UncertaintyError::Duplicate(e.key));
            }
            let centre = base
                .get(e.key)
                .ok_or_else(|| UncertaintyError::UnknownKey(e.key.to_owned()))?;
            let unit = registry::param(e.key).map_or("", |p| p.dimension.si_unit());
            e.distribution
                .check(centre, unit)
                .map_err(|misfit| UncertaintyError::Misfit { key: e.key, misfit })?;
            centres.push(centre);
        }
        let mut u = Self {
            entries,
            centres,
            correlations,
            cholesky: None,
        };
        u.factor()?;
        Ok(u)
    }

    /// The same declaration about other point values `base` (the sandbox's edited model:
    /// a moved value moves the centre of its distribution, as `--set` does).
    ///
    /// # Errors
    /// As [`Self::new`]: e.g. a declared range that no longer holds the value.
    pub fn about(&self, base: &Parameters) -> Result<Self, UncertaintyError> {
        Self::new(self.entries.clone(), self.correlations.clone(), base)
    }

    fn index(&self, key: &str) -> Option<usize> {
        self.entries.iter().position(|e| e.key == key)
    }

    /// Builds the Cholesky factor of the correlation matrix.
    fn factor(&mut self) -> Result<(), UncertaintyError> {
        let k = self.entries.len();
        let mut c = vec![vec![0.0; k]; k];
        for (i, row) in c.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        for (n, r) in self.correlations.iter().enumerate() {
            let bad = |message: String| UncertaintyError::Correlation {
                pair: (r.a.to_owned(), r.b.to_owned()),
                message,
            };
            let (Some(i), Some(j)) = (self.index(r.a), self.index(r.b)) else {
                let missing = if self.index(r.a).is_none() { r.a } else { r.b };
                return Err(bad(format!(
                    "`{missing}` has no distribution in [uncertainty]"
                )));
            };
            if i == j {
                return Err(bad("a parameter's correlation with itself is 1".into()));
            }
            if !(r.rho.is_finite() && r.rho.abs() < 1.0) {
                return Err(bad(format!("{} must lie in (-1, 1)", r.rho)));
            }
            if self.correlations[..n]
                .iter()
                .any(|o| (o.a == r.a && o.b == r.b) || (o.a == r.b && o.b == r.a))
            {
                return Err(bad("declared twice".into()));
            }
            c[i][j] = r.rho;
            c[j][i] = r.rho;
        }
        if self.correlations.is_empty() {
            self.cholesky = None;
            return Ok(());
        }
        let l = cholesky(&c).ok_or_else(|| {
            let r = &self.correlations[self.correlations.len() - 1];
            UncertaintyError::Correlation {
                pair: (r.a.to_owned(), r.b.to_owned()),
                message: "the correlations together are not a valid correlation matrix (not \
                          positive definite)"
                    .into(),
            }
        })?;
        self.cholesky = Some(l);
        Ok(())
    }

    /// The declared entries, in order.
    #[must_use]
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The declared correlations.
    #[must_use]
    pub fn correlations(&self) -> &[Correlation] {
        &self.correlations
    }

    /// The point value of entry `i`, SI.
    #[must_use]
    pub fn centre(&self, i: usize) -> f64 {
        self.centres[i]
    }

    /// Whether nothing is uncertain: no entry, or every width zero (then every sample is
    /// the point input, and a caller reports the point result itself).
    #[must_use]
    pub fn is_zero_width(&self) -> bool {
        self.entries
            .iter()
            .zip(&self.centres)
            .all(|(e, c)| e.distribution.is_zero_width(*c))
    }

    /// The same declaration without `key` (and its correlations): `limit --power` fixes
    /// the power.
    #[must_use]
    pub fn without(&self, key: &str) -> Self {
        let keep: Vec<usize> = (0..self.entries.len())
            .filter(|&i| self.entries[i].key != key)
            .collect();
        let mut u = Self {
            entries: keep.iter().map(|&i| self.entries[i]).collect(),
            centres: keep.iter().map(|&i| self.centres[i]).collect(),
            correlations: self
                .correlations
                .iter()
                .filter(|r| r.a != key && r.b != key)
                .copied()
                .collect(),
            cholesky: None,
        };
        // A principal submatrix of a positive definite matrix is positive definite.
        let _ = u.factor();
        u
    }

    /// The same declaration without its correlations (independent marginals).
    #[must_use]
    pub fn uncorrelated(&self) -> Self {
        Self {
            correlations: Vec::new(),
            cholesky: None,
            ..self.clone()
        }
    }

    /// The declared share of each entry's distribution outside its parameter's valid range
    /// (the limits read at the point values); samples there are counted and left out.
    #[must_use]
    pub fn truncated_shares(&self, base: &Parameters) -> Vec<(&'static str, f64)> {
        const GRID: usize = 2000;
        self.entries
            .iter()
            .zip(&self.centres)
            .filter_map(|(e, &c)| {
                let p = registry::param(e.key)?;
                let out = (0..GRID)
                    .filter(|&g| {
                        let u = (g as f64 + 0.5) / GRID as f64;
                        !p.accepts(round(p.kind, e.distribution.quantile(c, u)), base)
                    })
                    .count() as f64
                    / GRID as f64;
                Some((e.key, out))
            })
            .collect()
    }

    /// The parameter values of one design row of uniforms in (0, 1), SI (correlated
    /// through the normal scores when correlations are declared; integers rounded).
    #[must_use]
    pub fn values(&self, u: &[f64]) -> Vec<f64> {
        let u: Vec<f64> = match &self.cholesky {
            None => u.to_vec(),
            Some(l) => {
                let z: Vec<f64> = u.iter().map(|&x| normal::quantile(x)).collect();
                l.iter()
                    .map(|row| {
                        let zi: f64 = row.iter().zip(&z).map(|(a, b)| a * b).sum();
                        normal::cdf(zi).clamp(1e-16, 1.0 - 1e-16)
                    })
                    .collect()
            }
        };
        self.entries
            .iter()
            .zip(&self.centres)
            .zip(u)
            .map(|((e, &c), x)| {
                let kind = registry::param(e.key).map_or(Kind::Real, |p| p.kind);
                round(kind, e.distribution.quantile(c, x))
            })
            .collect()
    }

    /// The model with the entries at `values` (SI, in entry order) and everything else at
    /// `base`.
    ///
    /// # Errors
    /// [`Failure::OutOfRange`] naming the first value outside its valid range (the ranges
    /// that depend on other parameters read the sampled values).
    pub fn model(&self, base: &Parameters, values: &[f64]) -> Result<Model, Failure> {
        let mut p = base.clone();
        for (e, &v) in self.entries.iter().zip(values) {
            p.set(e.key, v);
        }
        for (e, &v) in self.entries.iter().zip(values) {
            if let Some(param) = registry::param(e.key)
                && !param.accepts(v, &p)
            {
                return Err(Failure::OutOfRange(param.key));
            }
        }
        Model::from_parameters(p).map_err(|e: ParamError| Failure::OutOfRange(e.field))
    }

    /// The model of one design row of uniforms ([`Self::values`], [`Self::model`]).
    ///
    /// # Errors
    /// As [`Self::model`].
    pub fn model_at(&self, base: &Parameters, u: &[f64]) -> Result<Model, Failure> {
        self.model(base, &self.values(u))
    }
}

fn round(kind: Kind, x: f64) -> f64 {
    match kind {
        Kind::Real => x,
        Kind::Integer => x.round(),
    }
}

/// The lower Cholesky factor of a symmetric matrix, `None` if it is not positive definite.
fn cholesky(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = a[i][i] - s;
                if d <= 1e-12 {
                    return None;
                }
                l[i][j] = d.sqrt();
            } else {
                l[i][j] = (a[i][j] - s) / l[j][j];
            }
        }
    }
    Some(l)
}

/// The count of each failure kind, with out-of-range counts per key.
#[must_use]
pub fn failures<T>(results: &[Result<T, Failure>]) -> Failures {
    let mut f = Failures::default();
    for r in results {
        match r {
            Ok(_) => {}
            Err(Failure::OutOfRange(k)) => *f.out_of_range.entry(k).or_insert(0) += 1,
            Err(Failure::NoSolution) => f.no_solution += 1,
            Err(Failure::SearchBound) => f.search_bound += 1,
        }
    }
    f
}

#[cfg(test)]
mod tests;
