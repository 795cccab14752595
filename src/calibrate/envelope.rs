//! The failure envelope `tau_M = A - M exp(-N sigma)` (Eq. A1) fitted to peak shear
//! stresses against normal stress (report paragraph 7: slow tests give `A, M, N`; the same
//! form through the fast tests gives the fast envelope whose intercept sets `C_d`).
//!
//! Stresses in Pa, `N` in 1/Pa.

use super::CalibrateError;
use super::lsq::{LsqFit, Residuals, levenberg_marquardt};
use crate::model::Real;

/// A fitted envelope (A1) with its fit quality.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Envelope {
    /// `A`, Pa.
    pub a: f64,
    /// `M`, Pa.
    pub m: f64,
    /// `N`, 1/Pa.
    pub n: f64,
    /// Covariance of `(A, M, N)` in SI; `None` with no degrees of freedom.
    pub covariance: Option<[[f64; 3]; 3]>,
    /// Root-mean-square residual of the shear stress, Pa.
    pub rms: f64,
    /// Number of tests fitted.
    pub count: usize,
    /// Degrees of freedom (tests minus 3).
    pub dof: usize,
}

impl Envelope {
    /// `tau_M(sigma) = A - M exp(-N sigma)`, Pa.
    #[must_use]
    pub fn strength(&self, sigma: f64) -> f64 {
        self.a - self.m * (-self.n * sigma).exp()
    }

    /// Gradient of [`Envelope::strength`] with respect to `(A, M, N)`.
    #[must_use]
    pub fn gradient(&self, sigma: f64) -> [f64; 3] {
        let e = (-self.n * sigma).exp();
        [1.0, -e, self.m * sigma * e]
    }

    /// Static cohesion `C = A - M` (strength at zero normal stress), Pa.
    #[must_use]
    pub fn cohesion(&self) -> f64 {
        self.a - self.m
    }

    /// Variance of `g . (A, M, N)` for a gradient `g`, Pa^2; `None` without covariance.
    #[must_use]
    pub fn variance_along(&self, g: [f64; 3]) -> Option<f64> {
        let c = self.covariance?;
        let mut v = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                v += g[i] * c[i][j] * g[j];
            }
        }
        Some(v.max(0.0))
    }

    /// Standard uncertainties of `A`, `M`, `N` (Pa, Pa, 1/Pa).
    #[must_use]
    pub fn std_errors(&self) -> Option<[f64; 3]> {
        self.covariance
            .map(|c| std::array::from_fn(|k| c[k][k].max(0.0).sqrt()))
    }
}

/// The scaled problem: `y = a - m exp(-n x)` with `x = sigma / X`, `y = tau / Y`.
struct Scaled<'a> {
    x: &'a [f64],
    y: &'a [f64],
}

impl Residuals<3> for Scaled<'_> {
    fn count(&self) -> usize {
        self.x.len()
    }
    fn residual<T: Real>(&self, i: usize, p: &[T; 3]) -> T {
        (p[2] * (-self.x[i])).exp() * p[1] - p[0] + self.y[i]
    }
}

/// Best `(a, m)` for a fixed `n` (the model is linear in them) and its sum of squares.
fn linear_am(x: &[f64], y: &[f64], n: f64) -> Option<([f64; 3], f64)> {
    // y = a - m e with e = exp(-n x): normal equations in (a, m).
    let (mut s1, mut se, mut see, mut sy, mut sey) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&xi, &yi) in x.iter().zip(y) {
        let e = (-n * xi).exp();
        s1 += 1.0;
        se += e;
        see += e * e;
        sy += yi;
        sey += e * yi;
    }
    let det = s1 * see - se * se;
    if det.abs() < 1e-14 * s1 * see.max(1e-300) {
        return None;
    }
    let a = (see * sy - se * sey) / det;
    let m = (se * sy - s1 * sey) / det;
    let p = [a, m, n];
    let ssr = x
        .iter()
        .zip(y)
        .map(|(&xi, &yi)| {
            let r = yi - (a - m * (-n * xi).exp());
            r * r
        })
        .sum();
    Some((p, ssr))
}

/// Number of distinct values (relative tolerance 1e-6 of the largest).
pub(crate) fn distinct(values: &[f64]) -> usize {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    let tol = 1e-6 * v.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
    v.windows(2).filter(|w| w[1] - w[0] > tol).count() + usize::from(!v.is_empty())
}

/// Fits A1 to `(sigma, tau)` pairs (Pa): a scan over `N` with `A, M` by linear least
/// squares, then Levenberg–Marquardt on all three. `what` names the test group in errors
/// ("slow tests").
///
/// # Errors
/// Fewer than three distinct normal stresses (`N` is then not determined); a negative or
/// non-finite value; an envelope without downward curvature (`N <= 0` or `N sigma_max`
/// below 1e-3: `A`, `M` and `N` are then not separately determined).
pub fn fit_envelope(points: &[(f64, f64)], what: &str) -> Result<Envelope, CalibrateError> {
    if points
        .iter()
        .any(|&(s, t)| !(s.is_finite() && t.is_finite() && s >= 0.0 && t >= 0.0))
    {
        return Err(CalibrateError::Data(format!(
            "{what}: normal and shear stresses must be finite and >= 0"
        )));
    }
    let sig: Vec<f64> = points.iter().map(|p| p.0).collect();
    let k = distinct(&sig);
    if k < 3 {
        return Err(CalibrateError::NotIdentified(format!(
            "{what}: the envelope A - M exp(-N sigma) needs tests at three or more different \
             normal stresses to determine A, M and N; found {k}"
        )));
    }
    let xs = sig.iter().fold(0.0f64, |m, v| m.max(*v));
    let ys = points.iter().fold(0.0f64, |m, p| m.max(p.1));
    if ys <= 0.0 {
        return Err(CalibrateError::Data(format!(
            "{what}: every shear stress is zero"
        )));
    }
    let x: Vec<f64> = sig.iter().map(|s| s / xs).collect();
    let y: Vec<f64> = points.iter().map(|p| p.1 / ys).collect();
    // Scan n' = N X over 1e-3 .. 1e2.
    let mut best: Option<([f64; 3], f64)> = None;
    for j in 0..=100 {
        let n = 10f64.powf(-3.0 + 5.0 * f64::from(j) / 100.0);
        if let Some((p, s)) = linear_am(&x, &y, n)
            && best.is_none_or(|(_, b)| s < b)
        {
            best = Some((p, s));
        }
    }
    let Some((p0, _)) = best else {
        return Err(CalibrateError::NotIdentified(format!(
            "{what}: no envelope fits"
        )));
    };
    let fit: LsqFit<3> = levenberg_marquardt(&Scaled { x: &x, y: &y }, p0, 500);
    let [a, m, n] = fit.params;
    if !(n > 0.0 && n.is_finite()) || n < 1e-3 {
        return Err(CalibrateError::NotIdentified(format!(
            "{what}: the envelope shows no downward curvature over the normal stresses \
             tested (fitted N sigma_max = {n:.2e}); A, M and N are not separately determined"
        )));
    }
    let scale = [ys, ys, 1.0 / xs];
    let covariance = fit.covariance.map(|c| {
        let mut out = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                out[i][j] = c[i][j] * scale[i] * scale[j];
            }
        }
        out
    });
    Ok(Envelope {
        a: a * ys,
        m: m * ys,
        n: n / xs,
        covariance,
        rms: fit.rms(points.len()) * ys,
        count: points.len(),
        dof: fit.dof,
    })
}
