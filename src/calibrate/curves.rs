//! Stress-deformation curves of direct-shear tests (report paragraph 7, Appendix B
//! paragraph 13): Kondner's hyperbola (A3) fitted to each curve for its initial slope,
//! `G` read at the vehicle's ground pressure from the initial slopes against normal
//! stress, and `Lambda` from A4 fitted to the fast curves with `G` known.
//!
//! Deformations in m, stresses in Pa, `G` in Pa/m (as measured in the box, without the
//! model's 4 in / L correction), velocities in m/s, `Lambda` in s/m.

use super::envelope::{Envelope, distinct};
use super::lsq::{Residuals, levenberg_marquardt};
use super::profile::profile;
use super::rate::{LAMBDA_GRID, LAMBDA_POINTS, LambdaFit, unidentified};
use super::{CalibrateError, Estimate};
use crate::model::Real;
use crate::model::params::Soil;
use crate::model::soil::{kondner, strength};
use std::fmt::Write as _;

/// Kondner's hyperbola fitted to one curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveFit {
    /// Initial slope `G`, Pa/m.
    pub g: f64,
    /// Asymptote `tau_M`, Pa.
    pub tau_max: f64,
    /// Standard uncertainties of `(G, tau_M)`.
    pub std: Option<[f64; 2]>,
    /// Root-mean-square residual, Pa.
    pub rms: f64,
}

/// Scaled A3: `y = g t x / (t + g x)` with parameters `(ln g, ln t)`.
struct Hyperbola<'a> {
    x: &'a [f64],
    y: &'a [f64],
}

impl Residuals<2> for Hyperbola<'_> {
    fn count(&self) -> usize {
        self.x.len()
    }
    fn residual<T: Real>(&self, i: usize, p: &[T; 2]) -> T {
        let (g, t) = (p[0].exp(), p[1].exp());
        -(g * t * self.x[i] / (t + g * self.x[i])) + self.y[i]
    }
}

/// Fits A3 to `(deformation, shear stress)` points (m, Pa).
///
/// # Errors
/// Fewer than three points with positive deformation, or negative or non-finite values.
pub fn fit_kondner(points: &[(f64, f64)]) -> Result<CurveFit, CalibrateError> {
    if points
        .iter()
        .any(|&(d, t)| !(d.is_finite() && t.is_finite() && d >= 0.0 && t >= 0.0))
    {
        return Err(CalibrateError::Data(
            "curve: deformations and shear stresses must be finite and >= 0".into(),
        ));
    }
    let used: Vec<(f64, f64)> = points.iter().copied().filter(|p| p.0 > 0.0).collect();
    if used.len() < 3 {
        return Err(CalibrateError::NotIdentified(format!(
            "curve: Kondner's law needs three or more points with deformation > 0; found {}",
            used.len()
        )));
    }
    let xs = used.iter().fold(0.0f64, |m, p| m.max(p.0));
    let ys = used.iter().fold(0.0f64, |m, p| m.max(p.1));
    if ys <= 0.0 {
        return Err(CalibrateError::Data(
            "curve: every shear stress is zero".into(),
        ));
    }
    let x: Vec<f64> = used.iter().map(|p| p.0 / xs).collect();
    let y: Vec<f64> = used.iter().map(|p| p.1 / ys).collect();
    // Start: Kondner's transformed line x / y = 1/g + x / t through the points with y > 0.
    let (mut n, mut sx, mut sz, mut sxx, mut sxz) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&xi, &yi) in x.iter().zip(&y) {
        if yi > 0.05 {
            let z = xi / yi;
            n += 1.0;
            sx += xi;
            sz += z;
            sxx += xi * xi;
            sxz += xi * z;
        }
    }
    let det = n * sxx - sx * sx;
    let (mut g0, mut t0) = (4.0, 1.0);
    if det > 0.0 {
        let slope = (n * sxz - sx * sz) / det;
        let icpt = (sz - slope * sx) / n;
        if slope > 0.0 && icpt > 0.0 {
            (g0, t0) = (1.0 / icpt, 1.0 / slope);
        }
    }
    let sys = Hyperbola { x: &x, y: &y };
    let fit = levenberg_marquardt(&sys, [g0.ln(), t0.ln()], 300);
    let (g, t) = (fit.params[0].exp() * ys / xs, fit.params[1].exp() * ys);
    Ok(CurveFit {
        g,
        tau_max: t,
        std: fit.std_errors().map(|s| [s[0] * g, s[1] * t]),
        rms: fit.rms(used.len()) * ys,
    })
}

/// `G` at the ground pressure `p` (Pa) from initial slopes `(sigma, G_i)` (Pa, Pa/m) of
/// slow and fast tests: a straight line through them evaluated at `p` when they span two
/// or more normal stresses, their mean otherwise (the report: "select an average value of
/// G at a normal stress level corresponding to the ground contact pressure").
///
/// # Errors
/// No slopes, or a slope that is not positive and finite.
pub fn g_at_pressure(slopes: &[(f64, f64)], p: f64) -> Result<Estimate, CalibrateError> {
    if slopes.is_empty() {
        return Err(CalibrateError::NotIdentified(
            "G needs the initial slopes of the tests: give `initial_slope` or a `curve` per test"
                .into(),
        ));
    }
    if slopes.iter().any(|s| !(s.1 > 0.0 && s.1.is_finite())) {
        return Err(CalibrateError::Data(
            "initial slopes must be positive".into(),
        ));
    }
    let n = slopes.len() as f64;
    let sigma: Vec<f64> = slopes.iter().map(|s| s.0).collect();
    if distinct(&sigma) < 2 {
        let mean = slopes.iter().map(|s| s.1).sum::<f64>() / n;
        let ss: f64 = slopes.iter().map(|s| (s.1 - mean).powi(2)).sum();
        return Ok(Estimate {
            value: mean,
            std: (slopes.len() > 1).then(|| (ss / (n - 1.0) / n).sqrt()),
            rms: (ss / n).sqrt(),
            method: "mean initial slope (one normal stress)",
        });
    }
    let xm = sigma.iter().sum::<f64>() / n;
    let ym = slopes.iter().map(|s| s.1).sum::<f64>() / n;
    let sxx: f64 = sigma.iter().map(|x| (x - xm).powi(2)).sum();
    let sxy: f64 = slopes.iter().map(|s| (s.0 - xm) * (s.1 - ym)).sum();
    let b = sxy / sxx;
    let value = ym + b * (p - xm);
    let ss: f64 = slopes
        .iter()
        .map(|s| (s.1 - ym - b * (s.0 - xm)).powi(2))
        .sum();
    let std = (slopes.len() > 2).then(|| {
        let s2 = ss / (n - 2.0);
        (s2 * (1.0 / n + (p - xm).powi(2) / sxx)).sqrt()
    });
    Ok(Estimate {
        value,
        std,
        rms: (ss / n).sqrt(),
        method: "line through the initial slopes against normal stress, at the ground pressure",
    })
}

/// One fast test's curve for the `Lambda` fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FastCurve<'a> {
    /// Normal stress, Pa.
    pub sigma: f64,
    /// Deformation velocity `Delta_dot`, m/s.
    pub velocity: f64,
    /// `(deformation, shear stress)`, m and Pa.
    pub points: &'a [(f64, f64)],
}

/// A4 on all fast curves with `(A, M, N)`, `C_d` and `G` fixed, parameter `ln Lambda`.
struct A4<'a> {
    env: &'a Envelope,
    c_d: f64,
    g: f64,
    rows: Vec<(f64, f64, f64, f64)>,
    scale: f64,
}

impl Residuals<1> for A4<'_> {
    fn count(&self) -> usize {
        self.rows.len()
    }
    fn residual<T: Real>(&self, i: usize, p: &[T; 1]) -> T {
        let (sigma, v, d, tau) = self.rows[i];
        let lambda = p[0].exp();
        let tau_m = (T::cst(1.0) - (-(lambda * v)).exp()) * self.c_d + self.env.strength(sigma);
        -(kondner(tau_m, self.g, T::cst(d)) / self.scale) + tau / self.scale
    }
}

/// `Lambda` by fitting A4 to the fast tests' curves (report paragraph 7) with the slow
/// envelope, `c_d` (Pa, standard uncertainty `c_d_std`) and `g` (Pa/m) known.
///
/// With one rate the curves carry `Lambda` only through `C_d [1 - exp(-Lambda v)]`, the
/// dynamic excess at the test's rate, which is also what `C_d` itself was measured from;
/// so `Lambda` is called identified only if the profile is bounded on both sides both at
/// `C_d` and at `C_d - 1.96 sd` (a smaller `C_d` pushes the fit onto the plateau). Its
/// standard uncertainty adds the spread of the best `Lambda` over `C_d +- sd` to the
/// conditional one from the Jacobian. Otherwise the result says so and carries
/// `default_lambda` (s/m, the report's Table 2 value) or the data's lower bound, whichever
/// is larger.
///
/// # Errors
/// No curve points.
pub fn lambda_from_curves(
    env: &Envelope,
    (c_d, c_d_std): (f64, Option<f64>),
    g: f64,
    curves: &[FastCurve<'_>],
    default_lambda: f64,
) -> Result<LambdaFit, CalibrateError> {
    let rows: Vec<(f64, f64, f64, f64)> = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|&(d, t)| (c.sigma, c.velocity, d, t)))
        .collect();
    if rows.is_empty() {
        return Err(CalibrateError::NotIdentified(
            "Lambda: no fast-test curve points".into(),
        ));
    }
    let scale = rows.iter().fold(0.0f64, |m, r| m.max(r.3)).max(1e-300);
    let floor = 1e-12 * rows.iter().map(|r| r.3 * r.3).sum::<f64>();
    let dof = rows.len().saturating_sub(1);
    let at = |cd: f64| {
        let s = Soil {
            a: env.a,
            m: env.m,
            n: env.n,
            c_d: cd,
            lambda: 0.0,
            g,
        };
        let ssr = |lambda: f64| {
            let s = Soil {
                lambda,
                ..s.clone()
            };
            rows.iter()
                .map(|&(sigma, v, d, t)| {
                    let r = t - kondner(strength(&s, sigma, v), g, d);
                    r * r
                })
                .sum::<f64>()
        };
        profile(ssr, LAMBDA_GRID.0, LAMBDA_GRID.1, LAMBDA_POINTS, dof, floor)
    };
    let p = at(c_d);
    let sd = c_d_std.unwrap_or(0.0);
    let low = at(c_d - 1.96 * sd);
    let rms = (p.ssr / rows.len() as f64).sqrt();
    let bounded = |q: &super::profile::Profile| q.lower.is_some() && q.upper.is_some();
    if bounded(&p) && bounded(&low) {
        let count = rows.len();
        let sys = A4 {
            env,
            c_d,
            g,
            rows: rows.clone(),
            scale,
        };
        let fit = levenberg_marquardt(&sys, [p.best.ln()], 200);
        let lambda = fit.params[0].exp();
        let spread = if sd > 0.0 {
            0.5 * (at(c_d + sd).best - at(c_d - sd).best)
        } else {
            0.0
        };
        return Ok(LambdaFit {
            value: lambda,
            std: fit
                .std_errors()
                .map(|s| ((s[0] * lambda).powi(2) + spread * spread).sqrt()),
            identified: true,
            lower: p.lower,
            upper: p.upper,
            rms,
            method: "A4 fitted to the fast-test curves with G and C_d known (paragraph 7)".into(),
            count,
            cd_correlation: None,
        });
    }
    let mut out = unidentified(
        p.lower,
        default_lambda,
        rms,
        rows.len(),
        "A4 on the fast-test curves",
    );
    if bounded(&p) {
        _ = write!(
            out.method,
            "; at the fitted C_d alone the curves would give {:.3} s/in, but C_d - 1.96 sd \
             puts them on the rate plateau",
            p.best * 0.0254
        );
    }
    Ok(out)
}
