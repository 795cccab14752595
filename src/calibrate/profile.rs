//! One-parameter profile of a sum of squares over `Lambda` on a log grid: the minimum and
//! the range where `SSR(Lambda) - SSR_min <= 3.84 s^2` (`s^2 = SSR_min / dof`), the 95 %
//! profile-likelihood interval for one parameter with Gaussian errors. When the sum of
//! squares stays within that threshold up to the largest `Lambda` of the grid, the data
//! only bound `Lambda` from below: the rate effect is saturated at every test's rate.

/// Chi-square quantile of 95 % with one degree of freedom.
pub const CHI2_95_1: f64 = 3.841_458_820_694_124;

/// What a profile says about one parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    /// The minimising value.
    pub best: f64,
    /// Sum of squares there.
    pub ssr: f64,
    /// Lower end of the 95 % interval; `None` if the sum of squares stays within the
    /// threshold down to the grid's start.
    pub lower: Option<f64>,
    /// Upper end of the 95 % interval; `None` if it stays within it up to the grid's end.
    pub upper: Option<f64>,
}

/// Profiles `ssr` over `n` log-spaced points in `[lo, hi]` (both > 0) and refines the
/// minimum by golden section between its grid neighbours. `dof` is the degrees of freedom
/// of the full fit (for `s^2`; 0 means no interval can be given: both ends `None`).
/// `floor` is the least threshold above the minimum (rounding level of the sum of squares,
/// e.g. `1e-12 Σ y^2`), so that exact data do not turn rounding noise into bounds.
pub fn profile(
    ssr: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    n: usize,
    dof: usize,
    floor: f64,
) -> Profile {
    let n = n.max(3);
    let grid: Vec<f64> = (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
        .collect();
    let values: Vec<f64> = grid
        .iter()
        .map(|&x| {
            let s = ssr(x);
            if s.is_finite() { s } else { f64::INFINITY }
        })
        .collect();
    let mut k = 0;
    for (j, v) in values.iter().enumerate() {
        if *v < values[k] {
            k = j;
        }
    }
    // Golden section in log space between the neighbours of the grid minimum.
    let (mut a, mut b) = (
        grid[k.saturating_sub(1)].ln(),
        grid[(k + 1).min(n - 1)].ln(),
    );
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let f = |u: f64| ssr(u.exp());
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..60 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    let (mut best, mut smin) = if fc < fd {
        (c.exp(), fc)
    } else {
        (d.exp(), fd)
    };
    if values[k] < smin {
        best = grid[k];
        smin = values[k];
    }
    if dof == 0 {
        return Profile {
            best,
            ssr: smin,
            lower: None,
            upper: None,
        };
    }
    let threshold = smin + (CHI2_95_1 * smin / dof as f64).max(floor);
    let crossing = |j: usize, i: usize| {
        // Log-linear interpolation between grid points j (inside) and i (outside).
        let (v0, v1) = (values[j], values[i]);
        let u = if v1 > v0 {
            ((threshold - v0) / (v1 - v0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (grid[j].ln() + u * (grid[i].ln() - grid[j].ln())).exp()
    };
    let lower = (0..k)
        .rev()
        .find(|&i| values[i] > threshold)
        .map(|i| crossing(i + 1, i));
    let upper = (k + 1..n)
        .find(|&i| values[i] > threshold)
        .map(|i| crossing(i - 1, i));
    Profile {
        best,
        ssr: smin,
        lower,
        upper,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_minimum_and_a_two_sided_interval() {
        // SSR = 10 + (ln x - ln 3)^2 * 100 with dof 10: s^2 = 1, threshold 10 + 3.84.
        let p = profile(
            |x: f64| 10.0 + 100.0 * (x.ln() - 3f64.ln()).powi(2),
            0.01,
            1e4,
            200,
            10,
            0.0,
        );
        assert!((p.best - 3.0).abs() < 1e-6, "{p:?}");
        let half = (CHI2_95_1 / 100.0).sqrt();
        let lo = p.lower.expect("bounded below");
        let hi = p.upper.expect("bounded above");
        assert!((lo.ln() - (3f64.ln() - half)).abs() < 0.01, "{lo}");
        assert!((hi.ln() - (3f64.ln() + half)).abs() < 0.01, "{hi}");
    }

    #[test]
    fn a_saturating_parameter_is_only_bounded_below() {
        // SSR falls to a plateau for large x (like 1 - exp(-x)).
        let p = profile(|x: f64| 5.0 + 1e3 * (-x).exp(), 0.01, 1e3, 200, 5, 0.0);
        assert!(p.upper.is_none());
        let lo = p.lower.expect("bounded below");
        // 1e3 exp(-x) = 3.84 at x = ln(1e3 / 3.84) = 5.56.
        assert!((lo - (1e3 / CHI2_95_1).ln()).abs() < 0.1, "{lo}");
    }
}
