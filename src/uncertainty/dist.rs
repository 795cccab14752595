//! The distributions an `[uncertainty]` entry can declare, each around the parameter's
//! point value (the scene's value after `--set`), in the parameter's SI unit.

use super::normal;

/// One parameter's distribution. Values are SI (the parameter's own dimension); the
/// centre is the parameter's point value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Normal about the centre with standard deviation `std` (SI).
    Normal {
        /// Standard deviation, SI.
        std: f64,
    },
    /// Uniform between `low` and `high` (SI); the centre must lie within.
    Uniform {
        /// Lower bound, SI.
        low: f64,
        /// Upper bound, SI.
        high: f64,
    },
    /// Normal about the centre with standard deviation `fraction x |centre|`.
    Relative {
        /// Standard deviation as a fraction of the centre (0.2 is 20 %).
        fraction: f64,
    },
    /// Triangular from `low` through the most likely `mode` to `high` (SI); the centre
    /// must lie within `[low, high]`.
    Triangular {
        /// Lower bound, SI.
        low: f64,
        /// Most likely value, SI.
        mode: f64,
        /// Upper bound, SI.
        high: f64,
    },
    /// Lognormal with the centre as its median and `sigma` the standard deviation of the
    /// natural logarithm.
    Lognormal {
        /// Standard deviation of `ln x`.
        sigma: f64,
    },
}

/// Why a distribution does not fit its parameter's point value.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Misfit(pub String);

/// `x` to 6 significant digits, with `unit` (SI) when there is one: "-2068.43 Pa".
fn quantity(x: f64, unit: &str) -> String {
    let short: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    if unit.is_empty() {
        format!("{short}")
    } else {
        format!("{short} {unit}")
    }
}

fn finite_non_negative(name: &str, x: f64, unit: &str) -> Result<(), Misfit> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(Misfit(format!(
            "{name} {} must be a finite number >= 0",
            quantity(x, unit)
        )))
    }
}

impl Distribution {
    /// The name in scene files (`normal`, `uniform`, ...).
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Normal { .. } => "normal",
            Self::Uniform { .. } => "uniform",
            Self::Relative { .. } => "relative",
            Self::Triangular { .. } => "triangular",
            Self::Lognormal { .. } => "lognormal",
        }
    }

    /// Checks the widths and bounds, and that the centre lies inside a declared range;
    /// messages write values in `unit` (the parameter's SI unit, empty for none).
    ///
    /// # Errors
    /// A negative or non-finite width, bounds the wrong way round, a range that excludes
    /// the centre, a lognormal about a centre that is not positive.
    pub fn check(&self, centre: f64, unit: &str) -> Result<(), Misfit> {
        match *self {
            Self::Normal { std } => finite_non_negative("the standard deviation", std, unit),
            Self::Relative { fraction } => finite_non_negative("the fraction", fraction, ""),
            Self::Lognormal { sigma } => {
                finite_non_negative("the standard deviation of the log", sigma, "")?;
                if centre > 0.0 || sigma == 0.0 {
                    Ok(())
                } else {
                    Err(Misfit(format!(
                        "a lognormal needs a positive value as its median; the value is {}",
                        quantity(centre, unit)
                    )))
                }
            }
            Self::Uniform { low, high } => bounds(&[low, high], centre, unit),
            Self::Triangular { low, mode, high } => bounds(&[low, mode, high], centre, unit),
        }
    }

    /// Whether every draw is the centre itself (zero width; `uniform = [a, a]`).
    #[must_use]
    pub fn is_zero_width(&self, centre: f64) -> bool {
        match *self {
            Self::Normal { std } => std == 0.0,
            Self::Relative { fraction } => fraction == 0.0 || centre == 0.0,
            Self::Lognormal { sigma } => sigma == 0.0,
            Self::Uniform { low, high } | Self::Triangular { low, high, .. } => low == high,
        }
    }

    /// The value at probability `u` in (0, 1) (the inverse distribution function), SI.
    #[must_use]
    pub fn quantile(&self, centre: f64, u: f64) -> f64 {
        if self.is_zero_width(centre) {
            return match *self {
                Self::Uniform { low, .. } | Self::Triangular { low, .. } => low,
                _ => centre,
            };
        }
        match *self {
            Self::Normal { std } => centre + std * normal::quantile(u),
            Self::Relative { fraction } => centre + fraction * centre.abs() * normal::quantile(u),
            Self::Lognormal { sigma } => centre * (sigma * normal::quantile(u)).exp(),
            Self::Uniform { low, high } => low + u * (high - low),
            Self::Triangular { low, mode, high } => {
                let w = high - low;
                let f = (mode - low) / w;
                if u < f {
                    low + (u * w * (mode - low)).sqrt()
                } else {
                    high - ((1.0 - u) * w * (high - mode)).sqrt()
                }
            }
        }
    }

    /// Mean and standard deviation of the declared (untruncated) distribution, SI.
    #[must_use]
    pub fn mean_std(&self, centre: f64) -> (f64, f64) {
        match *self {
            Self::Normal { std } => (centre, std),
            Self::Relative { fraction } => (centre, fraction * centre.abs()),
            Self::Lognormal { sigma } => {
                let s2 = sigma * sigma;
                (
                    centre * (0.5 * s2).exp(),
                    centre.abs() * (s2.exp_m1() * s2.exp()).sqrt(),
                )
            }
            Self::Uniform { low, high } => (0.5 * (low + high), (high - low) / 12f64.sqrt()),
            Self::Triangular { low, mode, high } => {
                let var =
                    (low * low + mode * mode + high * high - low * mode - low * high - mode * high)
                        / 18.0;
                ((low + mode + high) / 3.0, var.max(0.0).sqrt())
            }
        }
    }

    /// The low and high values of a one-at-a-time (tornado) study: the centre -/+ one
    /// standard deviation for the normal kinds (for the lognormal one standard deviation of
    /// the log, `centre exp(-/+ sigma)`), the 5 % and 95 % points for the bounded kinds.
    #[must_use]
    pub fn tornado(&self, centre: f64) -> (f64, f64) {
        match *self {
            Self::Normal { std } => (centre - std, centre + std),
            Self::Relative { fraction } => {
                let s = fraction * centre.abs();
                (centre - s, centre + s)
            }
            Self::Lognormal { sigma } => (centre * (-sigma).exp(), centre * sigma.exp()),
            Self::Uniform { .. } | Self::Triangular { .. } => {
                (self.quantile(centre, 0.05), self.quantile(centre, 0.95))
            }
        }
    }
}

/// Bounds in order, finite, and around `centre`.
fn bounds(b: &[f64], centre: f64, unit: &str) -> Result<(), Misfit> {
    if b.iter().any(|x| !x.is_finite()) {
        return Err(Misfit("the bounds must be finite numbers".into()));
    }
    if b.windows(2).any(|w| w[0] > w[1]) {
        let what = if b.len() == 3 {
            "low <= mode <= high"
        } else {
            "low <= high"
        };
        return Err(Misfit(format!(
            "the bounds are the wrong way round: expected [{what}]"
        )));
    }
    let (low, high) = (b[0], b[b.len() - 1]);
    if centre < low || centre > high {
        return Err(Misfit(format!(
            "the range [{}, {}] excludes the parameter's value {}",
            quantity(low, unit),
            quantity(high, unit),
            quantity(centre, unit)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_are_the_inverse_distribution_functions() {
        let t = Distribution::Triangular {
            low: 1.0,
            mode: 2.0,
            high: 4.0,
        };
        // F(mode) = (mode - low) / (high - low) = 1/3.
        assert!((t.quantile(0.0, 1.0 / 3.0) - 2.0).abs() < 1e-12);
        assert!((t.quantile(0.0, 1e-12) - 1.0).abs() < 1e-5);
        let l = Distribution::Lognormal { sigma: 0.25 };
        assert!((l.quantile(2.0, 0.5) - 2.0).abs() < 1e-15);
        let u = Distribution::Uniform {
            low: 1.0,
            high: 3.0,
        };
        assert!((u.quantile(2.0, 0.25) - 1.5).abs() < 1e-15);
        let n = Distribution::Relative { fraction: 0.1 };
        assert!((n.quantile(-10.0, 0.841_344_746_068_542_9) - (-9.0)).abs() < 1e-9);
    }

    #[test]
    fn checks_refuse_bad_widths_and_ranges_that_exclude_the_value() {
        assert!(Distribution::Normal { std: -1.0 }.check(1.0, "").is_err());
        assert!(
            Distribution::Normal { std: f64::NAN }
                .check(1.0, "")
                .is_err()
        );
        let wrong = Distribution::Uniform {
            low: 2.0,
            high: 1.0,
        };
        assert!(
            wrong
                .check(1.5, "")
                .unwrap_err()
                .0
                .contains("wrong way round")
        );
        let outside = Distribution::Uniform {
            low: 2.0,
            high: 3.0,
        };
        assert!(outside.check(1.0, "").unwrap_err().0.contains("excludes"));
        assert!(
            Distribution::Lognormal { sigma: 0.1 }
                .check(0.0, "")
                .is_err()
        );
        let point = Distribution::Uniform {
            low: 1.0,
            high: 1.0,
        };
        assert!(point.check(1.0, "").is_ok() && point.is_zero_width(1.0));
        assert_eq!(point.quantile(1.0, 0.3), 1.0);
    }
}
