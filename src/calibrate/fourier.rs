//! The report's filtering of measured track speeds (paragraph 11, Eq. 1): integrate the
//! speed history to the belt distance, fit
//!
//! `x(t) = c + A_1 t + Σ_{i=2}^{n} [A_i cos(2π(i-1)t/T_t) + B_i sin(2π(i-1)t/T_t)]`
//!
//! by linear least squares (`n = 21` in the report), and differentiate: the filtered speed
//! is [`FourierSeries::speed`] (Eq. 1). The constant `c` absorbs the integration constant;
//! `FourierSeries::distance` is `x(t) - x(0)`. Time is measured from the first sample.
//!
//! Times in s, speeds in m/s, distances and `A_i, B_i` (i >= 2) in m, `A_1` in m/s.

use super::CalibrateError;
use super::linear::least_squares;
use crate::model::drive::FourierSeries;

/// A fitted series and how well it fits.
#[derive(Clone, Debug, PartialEq)]
pub struct FourierFit {
    /// The series, time from the first sample.
    pub series: FourierSeries,
    /// Time of the first sample, s (the series' t = 0).
    pub start: f64,
    /// Distance `x` of the fit at the first sample, m (the fitted `c + Σ A_i`).
    pub offset: f64,
    /// Standard error of `A_1`, m/s, and of `A_i`, `B_i` (i = 2..n), m; `None` without
    /// degrees of freedom. They assume independent distance errors, which integrated noise
    /// is not (a random walk): read them as a lower bound.
    pub std: Option<(f64, Vec<f64>, Vec<f64>)>,
    /// Root-mean-square misfit of the integrated distance, m.
    pub rms_distance: f64,
    /// Root-mean-square difference of the measured and filtered speeds at the samples, m/s.
    pub rms_speed: f64,
    /// Number of samples.
    pub samples: usize,
}

impl FourierFit {
    /// Filtered speed at time `t` on the data's time axis, m/s.
    #[must_use]
    pub fn speed(&self, t: f64) -> f64 {
        self.series.speed(t - self.start)
    }
}

/// Cumulative trapezoidal integral of `speeds` over `times` from the first sample, m.
#[must_use]
pub fn integrate(times: &[f64], speeds: &[f64]) -> Vec<f64> {
    let mut x = Vec::with_capacity(times.len());
    let mut acc = 0.0;
    for k in 0..times.len().min(speeds.len()) {
        if k > 0 {
            acc += 0.5 * (speeds[k] + speeds[k - 1]) * (times[k] - times[k - 1]);
        }
        x.push(acc);
    }
    x
}

fn check_times(times: &[f64], values: &[f64]) -> Result<(), CalibrateError> {
    if times.len() != values.len() {
        return Err(CalibrateError::Data(format!(
            "{} times but {} values",
            times.len(),
            values.len()
        )));
    }
    if let Some(k) = times.iter().chain(values).position(|v| !v.is_finite()) {
        let k = k % times.len().max(1);
        return Err(CalibrateError::Data(format!(
            "sample {} is not a finite number",
            k + 1
        )));
    }
    if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
        return Err(CalibrateError::Data(format!(
            "times must increase strictly (sample {} at {} s follows {} s)",
            k + 2,
            times[k + 1],
            times[k]
        )));
    }
    Ok(())
}

/// Fits the series with `terms` (= n >= 1) and period `T_t` (s) to a distance history.
///
/// # Errors
/// Non-finite or non-increasing times, fewer samples than the `2n` unknowns, or a basis the
/// sampling cannot resolve (too few samples per period of the highest term).
pub fn fit_distance(
    times: &[f64],
    distance: &[f64],
    terms: usize,
    period: f64,
) -> Result<FourierFit, CalibrateError> {
    check_times(times, distance)?;
    if terms == 0 {
        return Err(CalibrateError::Data(
            "the series needs at least one term".into(),
        ));
    }
    if !(period.is_finite() && period > 0.0) {
        return Err(CalibrateError::Data(format!(
            "the period T_t must be positive; got {period} s"
        )));
    }
    let unknowns = 2 * terms;
    if times.len() < unknowns {
        return Err(CalibrateError::NotIdentified(format!(
            "{} samples cannot determine a {terms}-term series ({unknowns} unknowns)",
            times.len()
        )));
    }
    let t0 = times[0];
    let w0 = std::f64::consts::TAU / period;
    let rows: Vec<Vec<f64>> = times
        .iter()
        .map(|&t| {
            let t = t - t0;
            let mut r = Vec::with_capacity(unknowns);
            r.push(1.0);
            r.push(t / period);
            for k in 1..terms {
                let (s, c) = (w0 * k as f64 * t).sin_cos();
                r.push(c);
                r.push(s);
            }
            r
        })
        .collect();
    let fit = least_squares(&rows, distance).ok_or_else(|| {
        CalibrateError::NotIdentified(format!(
            "the samples cannot resolve a {terms}-term series over T_t = {period} s \
             (the highest term has period {:.3} s): use fewer terms or denser samples",
            period / (terms.max(2) - 1) as f64
        ))
    })?;
    let c = &fit.coef;
    let mean = c[1] / period;
    let a: Vec<f64> = (1..terms).map(|k| c[2 * k]).collect();
    let b: Vec<f64> = (1..terms).map(|k| c[2 * k + 1]).collect();
    let offset = c[0] + a.iter().sum::<f64>();
    let std = fit.std.map(|s| {
        (
            s[1] / period,
            (1..terms).map(|k| s[2 * k]).collect(),
            (1..terms).map(|k| s[2 * k + 1]).collect(),
        )
    });
    let m = times.len() as f64;
    Ok(FourierFit {
        series: FourierSeries { mean, a, b, period },
        start: t0,
        offset,
        std,
        rms_distance: (fit.ssr / m).sqrt(),
        rms_speed: 0.0,
        samples: times.len(),
    })
}

/// The report's filter: integrates `speeds` (m/s) at `times` (s), fits `terms` terms with
/// period `period` (s; the span of the samples if `None`, the report's `T_t`, "the
/// duration of the event") and compares the filtered speed with the measured one.
///
/// # Errors
/// As [`fit_distance`].
pub fn filter(
    times: &[f64],
    speeds: &[f64],
    terms: usize,
    period: Option<f64>,
) -> Result<FourierFit, CalibrateError> {
    check_times(times, speeds)?;
    let span = times.last().copied().unwrap_or(0.0) - times.first().copied().unwrap_or(0.0);
    let period = period.unwrap_or(span);
    let x = integrate(times, speeds);
    let mut fit = fit_distance(times, &x, terms, period)?;
    let m = times.len() as f64;
    fit.rms_speed = (times
        .iter()
        .zip(speeds)
        .map(|(&t, &v)| (v - fit.speed(t)).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();
    Ok(fit)
}

/// Times (s) where `a - b` changes sign between consecutive points of `values`
/// (`(t, a, b)`), linearly interpolated.
#[must_use]
pub fn crossings(values: &[(f64, f64, f64)]) -> Vec<f64> {
    let mut out = Vec::new();
    let mut last: Option<(f64, f64)> = None;
    for &(t, a, b) in values {
        let d = a - b;
        if d == 0.0 || !d.is_finite() {
            continue;
        }
        if let Some((t0, d0)) = last
            && (d0 < 0.0) != (d < 0.0)
        {
            out.push(t0 + (t - t0) * d0 / (d0 - d));
        }
        last = Some((t, d));
    }
    out
}

/// Crossings of two filtered histories on a grid of `points` over `[start, end]` s.
#[must_use]
pub fn filtered_crossings(
    a: &FourierFit,
    b: &FourierFit,
    start: f64,
    end: f64,
    points: usize,
) -> Vec<f64> {
    let n = points.max(2);
    let grid: Vec<(f64, f64, f64)> = (0..n)
        .map(|k| {
            let t = start + (end - start) * k as f64 / (n - 1) as f64;
            (t, a.speed(t), b.speed(t))
        })
        .collect();
    crossings(&grid)
}
