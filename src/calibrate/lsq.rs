//! Nonlinear least squares on a few parameters: Levenberg–Marquardt with exact Jacobians
//! from dual numbers ([`crate::model::Dual`]), and the parameter covariance
//! `s^2 (J^T J)^-1` with `s^2 = SSR / (m - P)` at the solution.

use crate::model::newton::solve_linear;
use crate::model::{Dual, Real};

/// `m` residuals `r_i(p)` of `P` parameters, evaluable in any [`Real`].
pub trait Residuals<const P: usize> {
    /// Number of residuals `m`.
    fn count(&self) -> usize;
    /// Residual `i` (data minus model, in the problem's scaled units) at `p`.
    fn residual<T: Real>(&self, i: usize, p: &[T; P]) -> T;
}

/// A least-squares solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LsqFit<const P: usize> {
    /// Parameters at the minimum.
    pub params: [f64; P],
    /// Sum of squared residuals.
    pub ssr: f64,
    /// Degrees of freedom `m - P` (0 when the data only just determine the parameters).
    pub dof: usize,
    /// Covariance `s^2 (J^T J)^-1`; `None` without degrees of freedom or when `J^T J` is
    /// singular (a parameter the data do not determine).
    pub covariance: Option<[[f64; P]; P]>,
    /// Iterations taken.
    pub iterations: usize,
    /// Whether the iteration stopped on a small relative change (not on the limit).
    pub converged: bool,
}

impl<const P: usize> LsqFit<P> {
    /// Root-mean-square residual `sqrt(SSR / m)`.
    #[must_use]
    pub fn rms(&self, m: usize) -> f64 {
        if m == 0 {
            0.0
        } else {
            let m = m as f64;
            (self.ssr / m).sqrt()
        }
    }

    /// Standard uncertainties (square roots of the covariance diagonal).
    #[must_use]
    pub fn std_errors(&self) -> Option<[f64; P]> {
        self.covariance
            .map(|c| std::array::from_fn(|k| c[k][k].max(0.0).sqrt()))
    }
}

/// Residuals, `J^T J` and `J^T r` at `p`.
fn normal_equations<const P: usize, R: Residuals<P>>(
    sys: &R,
    p: &[f64; P],
) -> (f64, [[f64; P]; P], [f64; P]) {
    let lifted: [Dual<P>; P] = std::array::from_fn(|k| Dual::var(p[k], k));
    let mut jtj = [[0.0; P]; P];
    let mut jtr = [0.0; P];
    let mut ssr = 0.0;
    for i in 0..sys.count() {
        let r = sys.residual(i, &lifted);
        ssr += r.re * r.re;
        for a in 0..P {
            jtr[a] += r.du[a] * r.re;
            for b in 0..P {
                jtj[a][b] += r.du[a] * r.du[b];
            }
        }
    }
    (ssr, jtj, jtr)
}

fn ssr_at<const P: usize, R: Residuals<P>>(sys: &R, p: &[f64; P]) -> f64 {
    (0..sys.count())
        .map(|i| {
            let r: f64 = sys.residual(i, p);
            r * r
        })
        .sum()
}

/// `s^2 (J^T J)^-1`, or `None` if singular or `s2` is not finite.
#[must_use]
pub fn covariance<const P: usize>(jtj: [[f64; P]; P], s2: f64) -> Option<[[f64; P]; P]> {
    if !s2.is_finite() {
        return None;
    }
    let mut inv = [[0.0; P]; P];
    for c in 0..P {
        let e: [f64; P] = std::array::from_fn(|k| if k == c { 1.0 } else { 0.0 });
        let col = solve_linear(jtj, e)?;
        for r in 0..P {
            inv[r][c] = col[r] * s2;
        }
    }
    // A near-singular J^T J gives huge or negative variances: treat as undetermined.
    (0..P)
        .all(|k| inv[k][k].is_finite() && inv[k][k] >= 0.0)
        .then_some(inv)
}

/// Levenberg–Marquardt from `p0` (Marquardt's scaling by the diagonal of `J^T J`), at most
/// `max_iter` iterations; stops when a step changes the sum of squares by less than
/// `1e-15` relative and the parameters by less than `1e-12` relative.
pub fn levenberg_marquardt<const P: usize, R: Residuals<P>>(
    sys: &R,
    p0: [f64; P],
    max_iter: usize,
) -> LsqFit<P> {
    let mut p = p0;
    let (mut ssr, mut jtj, mut jtr) = normal_equations(sys, &p);
    let mut mu = 1e-3;
    let mut iterations = 0;
    let mut converged = false;
    while iterations < max_iter {
        iterations += 1;
        let mut a = jtj;
        for k in 0..P {
            a[k][k] += mu * jtj[k][k].max(1e-12);
        }
        let Some(step) = solve_linear(a, jtr.map(|v| -v)) else {
            mu *= 10.0;
            if mu > 1e12 {
                break;
            }
            continue;
        };
        let trial: [f64; P] = std::array::from_fn(|k| p[k] + step[k]);
        let s = ssr_at(sys, &trial);
        if s.is_finite() && s <= ssr {
            let small_step = (0..P).all(|k| step[k].abs() <= 1e-12 * (1.0 + p[k].abs()));
            let small_gain = ssr - s <= 1e-15 * ssr.max(1e-300);
            p = trial;
            (ssr, jtj, jtr) = normal_equations(sys, &p);
            mu = (mu / 3.0).max(1e-15);
            if small_step || small_gain || ssr == 0.0 {
                converged = true;
                break;
            }
        } else {
            mu *= 4.0;
            if mu > 1e12 {
                converged = true;
                break;
            }
        }
    }
    let m = sys.count();
    let dof = m.saturating_sub(P);
    let s2 = if dof > 0 { ssr / dof as f64 } else { f64::NAN };
    LsqFit {
        params: p,
        ssr,
        dof,
        covariance: covariance(jtj, s2),
        iterations,
        converged,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y = a exp(b x) at known points.
    struct Expo {
        x: Vec<f64>,
        y: Vec<f64>,
    }
    impl Residuals<2> for Expo {
        fn count(&self) -> usize {
            self.x.len()
        }
        fn residual<T: Real>(&self, i: usize, p: &[T; 2]) -> T {
            -((p[1] * self.x[i]).exp() * p[0]) + self.y[i]
        }
    }

    #[test]
    fn recovers_an_exact_exponential() {
        let x: Vec<f64> = (0..10).map(|k| f64::from(k) * 0.3).collect();
        let y = x.iter().map(|x| 2.0 * (-0.7 * x).exp()).collect();
        let fit = levenberg_marquardt(&Expo { x, y }, [1.0, 0.0], 200);
        assert!((fit.params[0] - 2.0).abs() < 1e-9, "{fit:?}");
        assert!((fit.params[1] + 0.7).abs() < 1e-9, "{fit:?}");
        assert!(fit.ssr < 1e-18);
    }

    #[test]
    fn straight_line_uncertainty_matches_the_textbook_formula() {
        // y = c0 + c1 x fitted as a nonlinear problem; the slope's standard error is
        // s / sqrt(sum (x - xbar)^2).
        struct Line(Vec<f64>, Vec<f64>);
        impl Residuals<2> for Line {
            fn count(&self) -> usize {
                self.0.len()
            }
            fn residual<T: Real>(&self, i: usize, p: &[T; 2]) -> T {
                -(p[0] + p[1] * self.0[i]) + self.1[i]
            }
        }
        let x = vec![0.0, 1.0, 2.0, 3.0, 4.0];
        let y = vec![0.1, 0.9, 2.2, 2.8, 4.1];
        let fit = levenberg_marquardt(&Line(x.clone(), y), [0.0, 0.0], 100);
        let se = fit.std_errors().expect("defined");
        let s = (fit.ssr / 3.0).sqrt();
        let sxx: f64 = x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum();
        assert!((se[1] - s / sxx.sqrt()).abs() < 1e-9);
        // Two points, two parameters: no degrees of freedom, no uncertainty.
        let fit = levenberg_marquardt(&Line(vec![0.0, 1.0], vec![1.0, 2.0]), [0.0, 0.0], 100);
        assert_eq!(fit.dof, 0);
        assert!(fit.covariance.is_none());
    }
}
