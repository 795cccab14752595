//! Track-speed histories that drive a transient run (the paper's driving condition (b)):
//! constants, smooth steps, the Fourier series of the report's Eq. 1 and sampled data.
//!
//! All speeds in m/s, times in s.

/// A track-speed history `V(t)`, m/s.
#[derive(Clone, Debug, PartialEq)]
pub enum History {
    /// A constant speed.
    Constant(f64),
    /// Steps between levels, each a smoothstep `u^2 (3 - 2u)` of duration `ramp`: the
    /// speed is `values[0]` before `times[0]` and moves to `values[k]` from `times[k-1]`.
    Steps(Steps),
    /// The report's Eq. 1.
    Fourier(FourierSeries),
    /// Samples, linearly interpolated, held at the ends.
    Samples(Samples),
}

impl History {
    /// Track speed at time `t`, m/s.
    #[must_use]
    pub fn speed(&self, t: f64) -> f64 {
        match self {
            Self::Constant(v) => *v,
            Self::Steps(s) => s.speed(t),
            Self::Fourier(f) => f.speed(t),
            Self::Samples(s) => s.speed(t),
        }
    }

    /// Times after which the history is not smooth (step starts and ends, sample times),
    /// for the integrator to land on.
    #[must_use]
    pub fn breaks(&self) -> Vec<f64> {
        match self {
            Self::Constant(_) | Self::Fourier(_) => Vec::new(),
            Self::Steps(s) => s.times.iter().flat_map(|&t| [t, t + s.ramp]).collect(),
            Self::Samples(s) => s.times.clone(),
        }
    }
}

/// Smooth steps between speed levels.
#[derive(Clone, Debug, PartialEq)]
pub struct Steps {
    /// Start times of the steps, s, increasing.
    pub times: Vec<f64>,
    /// Levels, m/s: `values[0]` initially, `values[k + 1]` after the step at `times[k]`.
    pub values: Vec<f64>,
    /// Duration of each step, s (> 0).
    pub ramp: f64,
}

impl Steps {
    /// A single smooth step from `from` to `to` starting at `start`, lasting `ramp`.
    #[must_use]
    pub fn single(from: f64, to: f64, start: f64, ramp: f64) -> Self {
        Self {
            times: vec![start],
            values: vec![from, to],
            ramp,
        }
    }

    /// Speed at `t`, m/s.
    #[must_use]
    pub fn speed(&self, t: f64) -> f64 {
        let mut v = self.values.first().copied().unwrap_or(0.0);
        for (k, &t0) in self.times.iter().enumerate() {
            let Some(&next) = self.values.get(k + 1) else {
                break;
            };
            if t <= t0 {
                break;
            }
            let u = if self.ramp > 0.0 {
                ((t - t0) / self.ramp).clamp(0.0, 1.0)
            } else {
                1.0
            };
            v += (next - v) * u * u * (3.0 - 2.0 * u);
        }
        v
    }
}

/// The report's Eq. 1: the derivative of a Fourier series fitted to the integrated
/// measured track speed,
///
/// `V(t) = A_1 + Σ_{i=2}^{n} (2π(i-1)/T_t) [B_i cos(2π(i-1)t/T_t) - A_i sin(2π(i-1)t/T_t)]`.
///
/// Coefficients are stored in SI (`A_1` in m/s, `A_i`, `B_i` in m).
#[derive(Clone, Debug, PartialEq)]
pub struct FourierSeries {
    /// Mean speed `A_1`, m/s.
    pub mean: f64,
    /// `A_i`, i = 2..n, m.
    pub a: Vec<f64>,
    /// `B_i`, i = 2..n, m.
    pub b: Vec<f64>,
    /// Event duration `T_t`, s.
    pub period: f64,
}

impl FourierSeries {
    /// From the report's table columns `A_1..A_n`, `B_1..B_n` (`B_1` is ignored: zero in
    /// every table) in a length unit per second / length unit, scaled by `unit` (m per that
    /// unit: 0.3048 for ft), with period `T_t` in s.
    ///
    /// Returns `None` when the columns are empty, of different lengths, not finite, or the
    /// period is not positive.
    #[must_use]
    pub fn from_table(a: &[f64], b: &[f64], unit: f64, period: f64) -> Option<Self> {
        if a.is_empty() || a.len() != b.len() || !(period > 0.0 && period.is_finite()) {
            return None;
        }
        if !(a.iter().chain(b).all(|v| v.is_finite()) && unit > 0.0 && unit.is_finite()) {
            return None;
        }
        Some(Self {
            mean: a[0] * unit,
            a: a[1..].iter().map(|v| v * unit).collect(),
            b: b[1..].iter().map(|v| v * unit).collect(),
            period,
        })
    }

    /// Speed at `t` (Eq. 1), m/s.
    #[must_use]
    pub fn speed(&self, t: f64) -> f64 {
        let w0 = std::f64::consts::TAU / self.period;
        let mut v = self.mean;
        for (k, (s, c)) in Harmonics::new(w0 * t).take(self.a.len()).enumerate() {
            let w = w0 * (k + 1) as f64;
            v += w * (self.b[k] * c - self.a[k] * s);
        }
        v
    }

    /// Distance travelled by the belt, `∫ V dt` from 0 (the series the report fitted), m.
    #[must_use]
    pub fn distance(&self, t: f64) -> f64 {
        let w0 = std::f64::consts::TAU / self.period;
        let mut x = self.mean * t;
        for (k, (s, c)) in Harmonics::new(w0 * t).take(self.a.len()).enumerate() {
            x += self.a[k] * (c - 1.0) + self.b[k] * s;
        }
        x
    }
}

/// `(sin k theta, cos k theta)` for `k = 1, 2, ...` by the angle-addition recurrence from
/// one `sin_cos`, re-anchored with a fresh `sin_cos` every [`Harmonics::REANCHOR`] terms
/// so that the rounding error (growing about linearly in `k`) stays below 1e-14.
struct Harmonics {
    theta: f64,
    first: (f64, f64),
    current: (f64, f64),
    k: usize,
}

impl Harmonics {
    const REANCHOR: usize = 16;

    fn new(theta: f64) -> Self {
        let first = theta.sin_cos();
        Self {
            theta,
            first,
            current: (0.0, 1.0),
            k: 0,
        }
    }
}

impl Iterator for Harmonics {
    type Item = (f64, f64);

    fn next(&mut self) -> Option<(f64, f64)> {
        self.k += 1;
        self.current = if self.k.is_multiple_of(Self::REANCHOR) {
            (self.theta * self.k as f64).sin_cos()
        } else {
            let (s, c) = self.current;
            let (s1, c1) = self.first;
            (s * c1 + c * s1, c * c1 - s * s1)
        };
        Some(self.current)
    }
}

/// Sampled speeds, linearly interpolated and held beyond the ends.
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// Times, s, strictly increasing.
    pub times: Vec<f64>,
    /// Speeds, m/s.
    pub values: Vec<f64>,
}

impl Samples {
    /// Samples from paired columns; `None` unless non-empty, of equal length, finite and
    /// strictly increasing in time.
    #[must_use]
    pub fn new(times: Vec<f64>, values: Vec<f64>) -> Option<Self> {
        let ok = !times.is_empty()
            && times.len() == values.len()
            && times.iter().chain(&values).all(|v| v.is_finite())
            && times.windows(2).all(|w| w[1] > w[0]);
        ok.then_some(Self { times, values })
    }

    /// Speed at `t`, m/s.
    #[must_use]
    pub fn speed(&self, t: f64) -> f64 {
        let n = self.times.len();
        if n == 0 {
            return 0.0;
        }
        if t <= self.times[0] {
            return self.values[0];
        }
        if t >= self.times[n - 1] {
            return self.values[n - 1];
        }
        let k = self.times.partition_point(|&x| x <= t).clamp(1, n - 1);
        let (t0, t1) = (self.times[k - 1], self.times[k]);
        let u = (t - t0) / (t1 - t0);
        self.values[k - 1] + u * (self.values[k] - self.values[k - 1])
    }
}

/// Speed histories of both tracks, `[left, right]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// Left and right track-speed histories.
    pub tracks: [History; 2],
}

impl Drive {
    /// Both track speeds at `t`, m/s.
    #[must_use]
    pub fn speeds(&self, t: f64) -> [f64; 2] {
        [self.tracks[0].speed(t), self.tracks[1].speed(t)]
    }

    /// Sorted, de-duplicated times at which either history is not smooth.
    #[must_use]
    pub fn breaks(&self) -> Vec<f64> {
        let mut b: Vec<f64> = self
            .tracks
            .iter()
            .flat_map(History::breaks)
            .filter(|t| t.is_finite())
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothstep_matches_reference_transient() {
        let s = Steps::single(5.0, 6.0, 0.0, 0.5);
        assert_eq!(s.speed(-1.0), 5.0);
        assert_eq!(s.speed(0.0), 5.0);
        assert!((s.speed(0.25) - 5.5).abs() < 1e-15);
        assert_eq!(s.speed(0.5), 6.0);
        assert_eq!(s.speed(3.0), 6.0);
    }

    #[test]
    fn fourier_speed_is_the_derivative_of_distance() {
        let f = FourierSeries::from_table(
            &[19.704, 74.107, 17.046],
            &[0.0, -54.121, -0.236],
            0.3048,
            60.0,
        )
        .expect("valid");
        for &t in &[0.0, 3.0, 17.5, 41.0, 59.0] {
            let h = 1e-5;
            let d = (f.distance(t + h) - f.distance(t - h)) / (2.0 * h);
            assert!((d - f.speed(t)).abs() < 1e-6, "t={t}");
        }
        // Periodic: V(0) = V(T_t); mean over a period is A_1.
        assert!((f.speed(0.0) - f.speed(60.0)).abs() < 1e-9);
        assert!((f.distance(60.0) / 60.0 - 19.704 * 0.3048).abs() < 1e-9);
        assert!(FourierSeries::from_table(&[1.0], &[0.0, 1.0], 1.0, 60.0).is_none());
        assert!(FourierSeries::from_table(&[1.0], &[0.0], 1.0, 0.0).is_none());
    }

    #[test]
    fn samples_interpolate_and_hold() {
        let s = Samples::new(vec![0.0, 1.0, 3.0], vec![2.0, 4.0, 0.0]).expect("valid");
        assert_eq!(s.speed(-1.0), 2.0);
        assert_eq!(s.speed(0.5), 3.0);
        assert_eq!(s.speed(2.0), 2.0);
        assert_eq!(s.speed(9.0), 0.0);
        assert!(Samples::new(vec![0.0, 0.0], vec![1.0, 1.0]).is_none());
        assert!(Samples::new(vec![0.0, f64::NAN], vec![1.0, 1.0]).is_none());
    }

    #[test]
    fn harmonics_match_direct_sin_cos() {
        // Angles of a whole event (up to 2 pi (n - 1) for n = 60 terms) and beyond. The
        // direct value carries the rounding of `k theta` itself (about 2e-13 at
        // k theta = 1600), so the two agree to a few 1e-13.
        for theta in [1e-3, 0.37, 2.0, 6.2, 31.4, 377.0] {
            for (k, (s, c)) in Harmonics::new(theta).take(60).enumerate() {
                let (s0, c0) = (theta * (k + 1) as f64).sin_cos();
                assert!(
                    (s - s0).abs() < 1e-12 && (c - c0).abs() < 1e-12,
                    "theta {theta}, k {}: ({s}, {c}) vs ({s0}, {c0})",
                    k + 1
                );
            }
        }
    }
}
