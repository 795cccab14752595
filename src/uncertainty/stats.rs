//! Statistics of the samples that gave a result: mean, standard deviation, percentiles;
//! shares of a categorical outcome; failures by kind.

use std::collections::BTreeMap;

/// Summary statistics of one scalar output over the valid samples, in the output's unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (`n - 1` in the denominator; 0 for one sample).
    pub std: f64,
    /// 5 % point (linear interpolation between order statistics).
    pub p05: f64,
    /// Median.
    pub p50: f64,
    /// 95 % point.
    pub p95: f64,
    /// Samples the statistics are over.
    pub count: usize,
}

impl Stats {
    /// The statistics of a point result: every field the value itself (zero width).
    #[must_use]
    pub fn point(x: f64) -> Self {
        Self {
            mean: x,
            std: 0.0,
            p05: x,
            p50: x,
            p95: x,
            count: 1,
        }
    }

    /// The statistics of `values` (summed in the order given); `None` when empty or when
    /// a value is not finite.
    #[must_use]
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let ss: f64 = values.iter().map(|x| (x - mean) * (x - mean)).sum();
        let std = if values.len() > 1 {
            (ss / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        Some(Self {
            mean,
            std,
            p05: percentile(&sorted, 0.05),
            p50: percentile(&sorted, 0.5),
            p95: percentile(&sorted, 0.95),
            count: values.len(),
        })
    }
}

/// The `p` point of ascending `sorted` (non-empty), interpolated linearly between order
/// statistics at rank `(n - 1) p`.
#[must_use]
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    let f = h - lo as f64;
    if f == 0.0 {
        sorted[lo]
    } else {
        sorted[lo] + f * (sorted[hi] - sorted[lo])
    }
}

/// The share of each outcome among `labels` (one per sample, `None` for a failed sample,
/// counted as `"failed"`); the shares sum to 1.
#[must_use]
pub fn shares<'a>(labels: impl IntoIterator<Item = Option<&'a str>>) -> BTreeMap<String, f64> {
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    let mut n = 0usize;
    for l in labels {
        *counts.entry(l.unwrap_or("failed").to_owned()).or_insert(0) += 1;
        n += 1;
    }
    counts
        .into_iter()
        .map(|(k, c)| (k, c as f64 / n as f64))
        .collect()
}

/// Samples that gave no result, by kind.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Failures {
    /// Samples with a value outside its valid range, by the parameter's key.
    pub out_of_range: BTreeMap<&'static str, usize>,
    /// Samples whose solve found no solution.
    pub no_solution: usize,
    /// Speed-limit searches that reached their highest speed.
    pub search_bound: usize,
}

impl Failures {
    /// All failed samples.
    #[must_use]
    pub fn total(&self) -> usize {
        self.out_of_range.values().sum::<usize>() + self.no_solution + self.search_bound
    }

    /// The failures in words, by kind (`3 with vehicle.cg_height out of range, 12 without
    /// a solution`); empty when none failed.
    #[must_use]
    pub fn kinds_text(&self) -> String {
        let mut parts: Vec<String> = self
            .out_of_range
            .iter()
            .map(|(k, c)| format!("{c} with {k} out of range"))
            .collect();
        if self.no_solution > 0 {
            parts.push(format!("{} without a solution", self.no_solution));
        }
        if self.search_bound > 0 {
            parts.push(format!("{} at the search bound", self.search_bound));
        }
        parts.join(", ")
    }

    /// One line for `samples` samples: `none of 200 samples failed`, or `12 of 200
    /// samples failed (12 without a solution), left out of the statistics`.
    #[must_use]
    pub fn summary(&self, samples: usize) -> String {
        match self.total() {
            0 => format!("none of {samples} samples failed"),
            n => format!(
                "{n} of {samples} samples failed ({}), left out of the statistics",
                self.kinds_text()
            ),
        }
    }

    /// The failures of several runs together.
    #[must_use]
    pub fn sum<'a>(all: impl IntoIterator<Item = &'a Self>) -> Self {
        let mut f = Self::default();
        for x in all {
            for (k, c) in &x.out_of_range {
                *f.out_of_range.entry(k).or_insert(0) += c;
            }
            f.no_solution += x.no_solution;
            f.search_bound += x.search_bound;
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_a_known_sample() {
        let s = Stats::of(&[4.0, 1.0, 3.0, 2.0, 5.0]).unwrap_or(Stats::point(0.0));
        assert_eq!(s.mean, 3.0);
        assert!((s.std - 2.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(s.p50, 3.0);
        // Rank 4 x 0.05 = 0.2: 1 + 0.2 (2 - 1).
        assert!((s.p05 - 1.2).abs() < 1e-15);
        assert!((s.p95 - 4.8).abs() < 1e-15);
        assert!(Stats::of(&[]).is_none() && Stats::of(&[1.0, f64::NAN]).is_none());
        let sh = shares([Some("power"), None, Some("power"), Some("pivot")]);
        assert_eq!(sh.get("power"), Some(&0.5));
        assert_eq!(sh.get("failed"), Some(&0.25));
        let mut f = Failures::default();
        assert_eq!(f.summary(200), "none of 200 samples failed");
        f.no_solution = 12;
        f.out_of_range.insert("vehicle.cg_height", 3);
        assert_eq!(
            f.summary(200),
            "15 of 200 samples failed (3 with vehicle.cg_height out of range, 12 without a \
             solution), left out of the statistics"
        );
        assert_eq!(Failures::sum([&f, &f]).total(), 30);
    }
}
