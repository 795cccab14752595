//! The rate constants `C_d` and `Lambda` of Eq. A2,
//! `tau_M = A + C_d [1 - exp(-Lambda Delta_dot)] - M exp(-N sigma)` (report paragraph 7).
//!
//! - `C_d`: "the difference between the fast and slow failure curves at zero normal load",
//!   from the intercepts `A - M` of the two envelopes, or, when the fast tests do not
//!   determine an envelope of their own, as the mean excess of the fast strengths over the
//!   slow envelope (A2's own assumption: a rate shifts the envelope without changing it).
//! - `Lambda` with several deformation velocities: A2 fitted to the excess of each fast
//!   strength over the slow envelope against its velocity (Figure B5's cohesion against
//!   rate). With one rate the report fitted A4 to the fast tests' stress-deformation curves
//!   with `G` known ([`super::curves`]).
//!
//! Stresses in Pa, velocities in m/s, `Lambda` in s/m.

use super::envelope::Envelope;
use super::lsq::{Residuals, levenberg_marquardt};
use super::profile::profile;
use super::{CalibrateError, Estimate};
use crate::model::Real;

/// Smallest and largest `Lambda` of the profile grids, s/m (0.001 to 1e4 s/in).
pub const LAMBDA_GRID: (f64, f64) = (0.001 / 0.0254, 1e4 / 0.0254);
/// Points of the profile grids.
pub const LAMBDA_POINTS: usize = 241;

/// `C_d` as the difference of the fast and slow intercepts, with the two (independent)
/// envelope variances added.
#[must_use]
pub fn cd_from_envelopes(slow: &Envelope, fast: &Envelope) -> Estimate {
    let g = [1.0, -1.0, 0.0];
    let var = slow
        .variance_along(g)
        .zip(fast.variance_along(g))
        .map(|(a, b)| a + b);
    Estimate {
        value: fast.cohesion() - slow.cohesion(),
        std: var.map(f64::sqrt),
        rms: fast.rms,
        method: "fast minus slow envelope at zero normal stress (paragraph 7)",
    }
}

/// `C_d` as the mean of `tau_fast - tau_slow_envelope(sigma)` over the fast tests
/// `(sigma, tau)`, Pa; its variance is the scatter's over `n` plus the slow envelope's.
///
/// # Errors
/// No fast tests.
pub fn cd_by_shift(slow: &Envelope, fast: &[(f64, f64)]) -> Result<Estimate, CalibrateError> {
    if fast.is_empty() {
        return Err(CalibrateError::NotIdentified(
            "no fast tests: C_d and Lambda need tests with rate = fast".into(),
        ));
    }
    let n = fast.len() as f64;
    let d: Vec<f64> = fast.iter().map(|&(s, t)| t - slow.strength(s)).collect();
    let mean = d.iter().sum::<f64>() / n;
    let ss: f64 = d.iter().map(|x| (x - mean) * (x - mean)).sum();
    let mut g = [0.0; 3];
    for &(s, _) in fast {
        for (gk, v) in g.iter_mut().zip(slow.gradient(s)) {
            *gk += v / n;
        }
    }
    let scatter = (fast.len() > 1).then(|| ss / (n - 1.0) / n);
    let var = scatter.zip(slow.variance_along(g)).map(|(a, b)| a + b);
    Ok(Estimate {
        value: mean,
        std: var.map(f64::sqrt),
        rms: (ss / n).sqrt(),
        method: "mean excess of the fast tests over the slow envelope (A2's parallel shift)",
    })
}

/// `Lambda` from the data, or the bounds the data put on it.
#[derive(Clone, Debug, PartialEq)]
pub struct LambdaFit {
    /// The value to use, s/m: the fit when identified, else the caller's default (the
    /// report's Table 2 value) if the data allow it, else the data's lower bound.
    pub value: f64,
    /// Standard uncertainty from the Jacobian, s/m, when identified.
    pub std: Option<f64>,
    /// Whether the data bound `Lambda` on both sides (95 % profile interval).
    pub identified: bool,
    /// 95 % lower bound, s/m, if the data give one.
    pub lower: Option<f64>,
    /// 95 % upper bound, s/m, if the data give one.
    pub upper: Option<f64>,
    /// Root-mean-square residual of the fit, Pa.
    pub rms: f64,
    /// How it was obtained.
    pub method: String,
    /// Residuals fitted.
    pub count: usize,
    /// Correlation of `Lambda` with `C_d` from the joint fit's Jacobian, when the two
    /// were fitted together (A2 over rates).
    pub cd_correlation: Option<f64>,
}

/// Residuals of A2 over rates: `d_i - C_d (1 - exp(-Lambda v_i))`, parameters
/// `(C_d / scale, ln Lambda)`.
struct RateLaw<'a> {
    v: &'a [f64],
    d: &'a [f64],
    scale: f64,
}

impl Residuals<2> for RateLaw<'_> {
    fn count(&self) -> usize {
        self.v.len()
    }
    fn residual<T: Real>(&self, i: usize, p: &[T; 2]) -> T {
        let s = T::cst(1.0) - (-(p[1].exp() * self.v[i])).exp();
        -(p[0] * s) + self.d[i] / self.scale
    }
}

/// Fits A2 at zero normal stress over the deformation velocities of the fast tests:
/// `(sigma, tau, velocity)` in Pa, Pa, m/s, with the slow envelope. Returns `C_d` and
/// `Lambda`; `default_lambda` (s/m) is used when the data only bound `Lambda` from below.
///
/// # Errors
/// Fewer than three fast tests, or non-positive velocities.
pub fn fit_rate_law(
    slow: &Envelope,
    fast: &[(f64, f64, f64)],
    default_lambda: f64,
) -> Result<(Estimate, LambdaFit), CalibrateError> {
    if fast.len() < 3 || fast.iter().any(|f| f.2.is_nan() || f.2 <= 0.0) {
        return Err(CalibrateError::NotIdentified(
            "A2 over rates needs three or more fast tests with positive deformation velocities"
                .into(),
        ));
    }
    let v: Vec<f64> = fast.iter().map(|f| f.2).collect();
    let d: Vec<f64> = fast.iter().map(|f| f.1 - slow.strength(f.0)).collect();
    let scale = d.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    let cd_at = |lambda: f64| {
        let (mut sd, mut ss) = (0.0, 0.0);
        for (vi, di) in v.iter().zip(&d) {
            let s = 1.0 - (-lambda * vi).exp();
            sd += s * di;
            ss += s * s;
        }
        if ss > 0.0 { sd / ss } else { 0.0 }
    };
    let ssr = |lambda: f64| {
        let c = cd_at(lambda);
        v.iter()
            .zip(&d)
            .map(|(vi, di)| {
                let r = di - c * (1.0 - (-lambda * vi).exp());
                r * r
            })
            .sum::<f64>()
    };
    let dof = fast.len() - 2;
    let floor = 1e-12 * d.iter().map(|x| x * x).sum::<f64>();
    let p = profile(ssr, LAMBDA_GRID.0, LAMBDA_GRID.1, LAMBDA_POINTS, dof, floor);
    let identified = p.lower.is_some() && p.upper.is_some();
    let rms = (p.ssr / fast.len() as f64).sqrt();
    let sys = RateLaw {
        v: &v,
        d: &d,
        scale,
    };
    if identified {
        let fit = levenberg_marquardt(&sys, [cd_at(p.best) / scale, p.best.ln()], 200);
        let se = fit.std_errors();
        let lambda = fit.params[1].exp();
        let cd = Estimate {
            value: fit.params[0] * scale,
            std: se.map(|s| s[0] * scale),
            rms,
            method: "asymptote of A2 fitted over the deformation velocities",
        };
        let lf = LambdaFit {
            value: lambda,
            std: se.map(|s| s[1] * lambda),
            identified,
            lower: p.lower,
            upper: p.upper,
            rms,
            method: "A2 at zero normal stress fitted over the deformation velocities (Figure B5)"
                .into(),
            count: fast.len(),
            // (C_d / scale, ln Lambda): both maps are increasing, so to first order the
            // correlation of (C_d, Lambda) is that of the fitted pair.
            cd_correlation: fit.covariance.and_then(|c| {
                let d = (c[0][0] * c[1][1]).sqrt();
                (d > 0.0).then(|| c[0][1] / d)
            }),
        };
        return Ok((cd, lf));
    }
    // Saturated: every fast test is on the plateau; C_d is the mean excess.
    let cd = cd_by_shift(slow, &fast.iter().map(|f| (f.0, f.1)).collect::<Vec<_>>())?;
    let lf = unidentified(p.lower, default_lambda, rms, fast.len(), "A2 over rates");
    Ok((cd, lf))
}

/// The treatment when the data bound `Lambda` only from below (or not at all): the
/// report's value (`default_lambda`, s/m) if the data allow it, else the bound. `what`
/// names the fit ("A2 over rates").
#[must_use]
pub fn unidentified(
    lower: Option<f64>,
    default_lambda: f64,
    rms: f64,
    count: usize,
    what: &str,
) -> LambdaFit {
    let above = lower.is_some_and(|lo| lo > default_lambda);
    let value = if above {
        lower.unwrap_or(default_lambda)
    } else {
        default_lambda
    };
    LambdaFit {
        value,
        std: None,
        identified: false,
        lower,
        upper: None,
        rms,
        method: if above {
            format!("not identified by {what} (rate effect saturated): the 95 % lower bound")
        } else {
            format!("not identified by {what} (rate effect saturated): the report's value")
        },
        count,
        cd_correlation: None,
    }
}
