//! Damped Newton iteration with exact Jacobians from dual numbers.

use super::{Dual, Real};

/// Outcome of a Newton solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonReport<const N: usize> {
    /// The best point found.
    pub x: [f64; N],
    /// Max-norm of the (scaled) residual there.
    pub residual: f64,
    /// Iterations taken.
    pub iterations: usize,
    /// Whether the residual met the tolerance.
    pub converged: bool,
    /// The last Jacobian the iteration used (at `x0` or a later iterate; it may lag `x` by
    /// the final chord steps), row `i` the gradient of residual `i`.
    pub jacobian: [[f64; N]; N],
}

/// Solves `A x = b` in place by Gaussian elimination with partial pivoting; `None` when
/// singular.
#[must_use]
pub fn solve_linear<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for c in 0..N {
        let mut p = c;
        for rr in c + 1..N {
            if a[rr][c].abs() > a[p][c].abs() {
                p = rr;
            }
        }
        if a[p][c].abs() < 1e-300 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for rr in c + 1..N {
            let f = a[rr][c] / a[c][c];
            if f != 0.0 {
                for k in c..N {
                    a[rr][k] -= f * a[c][k];
                }
                b[rr] -= f * b[c];
            }
        }
    }
    let mut x = [0.0; N];
    for c in (0..N).rev() {
        let mut s = b[c];
        for k in c + 1..N {
            s -= a[c][k] * x[k];
        }
        x[c] = s / a[c][c];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// A square system `f(x) = 0` that can be evaluated in any [`Real`]: in `f64`
/// for trial points and in dual numbers for the Jacobian.
pub trait System<const N: usize> {
    /// The residual at `x`.
    fn eval<T: Real>(&self, x: &[T; N]) -> [T; N];
    /// Whether the value part of a dual evaluation is the residual itself (otherwise the
    /// dual evaluation only approximates it, e.g. with a coarser quadrature, and the
    /// residual is evaluated in `f64` beside it).
    fn dual_values_exact(&self) -> bool {
        true
    }
}

/// The least max-norm of the residual at which a far start ([`newton_system_far`]) takes
/// its first step from the dual evaluation's approximate residual.
const FAR_RESIDUAL: f64 = 5e-2;

fn norm_f<const N: usize>(e: &[f64; N]) -> f64 {
    e.iter().fold(0.0, |m, v| {
        if v.is_finite() {
            m.max(v.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Damped Newton on `sys(x) = 0` from `x0`: full steps while they reduce the max-norm of
/// the residual, halved (up to 30 times) otherwise; each component of a step is limited to
/// `max_step[k]`. Stops when the residual is below `tol` or after `max_iter` iterations,
/// returning the best point seen. Trial points are evaluated in `f64`; the dual-number
/// Jacobian is evaluated at the start and whenever a step made poor progress (needed
/// damping, or less than halved the residual); after a good step it is updated by
/// Broyden's rank-one secant formula instead. A step with an updated Jacobian that fails
/// refreshes it.
pub fn newton_system<const N: usize, S: System<N>>(
    sys: &S,
    x0: [f64; N],
    max_step: [f64; N],
    tol: f64,
    max_iter: usize,
) -> NewtonReport<N> {
    newton_system_with(sys, x0, None, max_step, tol, max_iter)
}

/// [`newton_system`] starting from a Jacobian `jac0` (e.g. the last one of a neighbouring
/// solve) instead of evaluating one at `x0`; it is treated like a Broyden-updated one (a
/// step that fails with it refreshes it).
pub fn newton_system_with<const N: usize, S: System<N>>(
    sys: &S,
    x0: [f64; N],
    jac0: Option<[[f64; N]; N]>,
    max_step: [f64; N],
    tol: f64,
    max_iter: usize,
) -> NewtonReport<N> {
    iterate(sys, x0, jac0, max_step, tol, max_iter, Mode::Plain)
}

/// [`newton_system_with`] that skips the evaluation confirming convergence when it can
/// predict it: after an accepted full step that reduced the residual by the factor
/// `theta < 1`, a next full step from residual `r` with `theta r <= tol` is taken without
/// evaluating its end point (the iteration converges at least linearly at that rate near
/// the root, and a fresh Jacobian's quadratic rate only does better). The report's
/// `residual` is then that estimate, `theta r`. For stage equations inside an error-
/// controlled integrator, which check every step's result by their own error estimate.
pub fn newton_system_predicted<const N: usize, S: System<N>>(
    sys: &S,
    x0: [f64; N],
    jac0: Option<[[f64; N]; N]>,
    max_step: [f64; N],
    tol: f64,
    max_iter: usize,
) -> NewtonReport<N> {
    iterate(sys, x0, jac0, max_step, tol, max_iter, Mode::Predicted)
}

/// [`newton_system_predicted`] for a first guess far from the root: after the first step
/// the Jacobian is evaluated afresh unless that step reduced the residual a hundredfold
/// (Broyden's updates of a Jacobian taken far from the root converge slowly: from the
/// steady solver's turning guess, 8 iterations against 6 with the second Jacobian).
pub fn newton_system_far<const N: usize, S: System<N>>(
    sys: &S,
    x0: [f64; N],
    max_step: [f64; N],
    tol: f64,
    max_iter: usize,
) -> NewtonReport<N> {
    iterate(sys, x0, None, max_step, tol, max_iter, Mode::Far)
}

/// Broyden's rank-one update of `jac` after the step `s` from `f(x) = fx` to
/// `f(x + s) = ft`: the secant condition `J s = ft - fx`.
fn broyden<const N: usize>(jac: &mut [[f64; N]; N], s: &[f64; N], ft: &[f64; N], fx: &[f64; N]) {
    let ss: f64 = s.iter().map(|v| v * v).sum();
    if ss > 0.0 {
        for i in 0..N {
            let js: f64 = (0..N).map(|k| jac[i][k] * s[k]).sum();
            let c = (ft[i] - fx[i] - js) / ss;
            for k in 0..N {
                jac[i][k] += c * s[k];
            }
        }
    }
}

/// Which variant of Newton [`iterate`] runs.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Every step's end point evaluated.
    Plain,
    /// [`newton_system_predicted`].
    Predicted,
    /// [`newton_system_far`].
    Far,
}

/// Where [`iterate`] starts: the residual and Jacobian at `x0`.
struct Start<const N: usize> {
    fx: [f64; N],
    jac: [[f64; N]; N],
    /// Whether `jac` was evaluated at `x0` (not carried in).
    fresh: bool,
    /// Whether `fx` is the dual evaluation's approximate residual (a far start).
    approximate: bool,
}

/// The residual and Jacobian at `x` to start from: a carried-in Jacobian `jac0` with the
/// exact residual; otherwise a dual evaluation, with the exact residual beside it, except
/// for a far start whose dual values exceed [`FAR_RESIDUAL`]: far from the root the first
/// step is set by the nonlinearity, not by the last digits of the residual, so the dual
/// evaluation's own values (a coarser quadrature) serve for it and save the exact
/// residual's evaluation at the guess.
fn start<const N: usize, S: System<N>>(
    sys: &S,
    x: &[f64; N],
    jac0: Option<[[f64; N]; N]>,
    mode: Mode,
    tol: f64,
) -> Start<N> {
    if let Some(jac) = jac0.filter(|j| j.iter().flatten().all(|v| v.is_finite())) {
        return Start {
            fx: sys.eval(x),
            jac,
            fresh: false,
            approximate: false,
        };
    }
    let (values, jac) = dual_eval(sys, x);
    let approximate =
        !sys.dual_values_exact() && mode == Mode::Far && norm_f(&values) > FAR_RESIDUAL.max(tol);
    let fx = if sys.dual_values_exact() || approximate {
        values
    } else {
        sys.eval(x)
    };
    Start {
        fx,
        jac,
        fresh: true,
        approximate,
    }
}

/// The dual-number evaluation of `sys` at `x`: its values and its Jacobian.
fn dual_eval<const N: usize, S: System<N>>(sys: &S, x: &[f64; N]) -> ([f64; N], [[f64; N]; N]) {
    let lifted: [Dual<N>; N] = std::array::from_fn(|k| Dual::var(x[k], k));
    let e = sys.eval(&lifted);
    (
        std::array::from_fn(|i| e[i].re),
        std::array::from_fn(|i| e[i].du),
    )
}

fn iterate<const N: usize, S: System<N>>(
    sys: &S,
    x0: [f64; N],
    jac0: Option<[[f64; N]; N]>,
    max_step: [f64; N],
    tol: f64,
    max_iter: usize,
    mode: Mode,
) -> NewtonReport<N> {
    let predict = mode != Mode::Plain;
    // The residual and the Jacobian at `x`; `known`, the residual at `x` when the iteration
    // has it (a system whose dual values are not its residual then needs no second
    // evaluation at the same point: the result is the same to the bit).
    let jacobian = |x: &[f64; N], known: Option<&[f64; N]>| {
        let (values, jac) = dual_eval(sys, x);
        let f: [f64; N] = if sys.dual_values_exact() {
            values
        } else if let Some(f) = known {
            *f
        } else {
            sys.eval(x)
        };
        (f, jac)
    };
    let mut x = x0;
    let Start {
        mut fx,
        mut jac,
        mut fresh,
        mut approximate,
    } = start(sys, &x, jac0, mode, tol);
    let mut r = norm_f(&fx);
    let mut iterations = 0;
    // The residual's reduction factor over the last accepted full step.
    let mut theta: Option<f64> = None;
    while r > tol && iterations < max_iter {
        iterations += 1;
        let step = solve_linear(jac, fx.map(|v| -v)).map(|mut dx| {
            let mut scale: f64 = 1.0;
            for k in 0..N {
                if dx[k].abs() > max_step[k] {
                    scale = scale.min(max_step[k] / dx[k].abs());
                }
            }
            for v in &mut dx {
                *v *= scale;
            }
            dx
        });
        let mut accepted = None;
        if let Some(dx) = step {
            if let Some(th) = theta.filter(|&th| predict && th < 1.0 && th * r <= tol)
                && dx.iter().zip(&max_step).all(|(d, m)| d.abs() < *m)
            {
                x = std::array::from_fn(|k| x[k] + dx[k]);
                r *= th;
                break;
            }
            let mut lambda = 1.0;
            for _ in 0..if fresh { 30 } else { 1 } {
                let xt: [f64; N] = std::array::from_fn(|k| x[k] + lambda * dx[k]);
                let ft = sys.eval(&xt);
                let rt = norm_f(&ft);
                if rt < r || rt <= tol {
                    accepted = Some((xt, ft, rt, lambda == 1.0));
                    break;
                }
                lambda *= 0.5;
            }
        }
        match accepted {
            Some((xt, ft, rt, full)) => {
                let good = full
                    && rt < 0.5 * r
                    && !(mode == Mode::Far && iterations == 1 && rt > 0.01 * r);
                theta = (full && r > 0.0 && !approximate).then(|| rt / r);
                let s: [f64; N] = std::array::from_fn(|k| xt[k] - x[k]);
                x = xt;
                r = rt;
                let was_approximate = std::mem::replace(&mut approximate, false);
                if r <= tol {
                    break;
                }
                if good {
                    // A secant through an approximate residual would carry its error
                    // into the Jacobian: after such a start the Jacobian is kept as is.
                    if !was_approximate {
                        broyden(&mut jac, &s, &ft, &fx);
                    }
                    fx = ft;
                    fresh = false;
                } else {
                    (fx, jac) = jacobian(&x, Some(&ft));
                    fresh = true;
                }
            }
            None if !fresh => {
                (fx, jac) = jacobian(&x, Some(&fx));
                fresh = true;
            }
            None => break,
        }
    }
    NewtonReport {
        x,
        residual: r,
        iterations,
        converged: r <= tol,
        jacobian: jac,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Circle;
    impl System<2> for Circle {
        fn eval<T: Real>(&self, v: &[T; 2]) -> [T; 2] {
            // x^2 + y^2 = 4, x y = 1.
            [v[0] * v[0] + v[1] * v[1] - 4.0, v[0] * v[1] - 1.0]
        }
    }
    struct Log3;
    impl System<1> for Log3 {
        fn eval<T: Real>(&self, v: &[T; 1]) -> [T; 1] {
            [v[0].exp() - 3.0]
        }
    }

    #[test]
    fn solves_a_nonlinear_system() {
        let rep = newton_system(&Circle, [2.0, 0.3], [1.0, 1.0], 1e-13, 50);
        assert!(rep.converged, "{rep:?}");
        let [x, y] = rep.x;
        assert!((x * x + y * y - 4.0).abs() < 1e-12 && (x * y - 1.0).abs() < 1e-12);
        // The exp of a dual keeps working through the solver.
        let rep = newton_system(&Log3, [0.0], [5.0], 1e-14, 50);
        assert!((rep.x[0] - 3f64.ln()).abs() < 1e-12);
    }

    /// [`Circle`], counting its `f64` evaluations.
    struct Counted(std::cell::Cell<usize>);
    impl System<2> for Counted {
        fn eval<T: Real>(&self, v: &[T; 2]) -> [T; 2] {
            if !T::carries_derivatives() {
                self.0.set(self.0.get() + 1);
            }
            Circle.eval(v)
        }
    }

    #[test]
    fn a_predicted_solve_meets_the_tolerance_with_fewer_evaluations() {
        // From an inexact Jacobian (that of a nearby point), so the rate is linear and
        // the prediction has to rest on the observed contraction.
        let start = [1.9, 0.55];
        let jac0 = newton_system(&Circle, [1.8, 0.6], [1.0, 1.0], 1e-3, 1).jacobian;
        let (mut n_plain, mut n_pred) = (0, 0);
        for tol in [1e-6, 1e-8, 1e-10] {
            let plain = Counted(std::cell::Cell::new(0));
            let a = newton_system_with(&plain, start, Some(jac0), [1.0, 1.0], tol, 50);
            let pred = Counted(std::cell::Cell::new(0));
            let b = newton_system_predicted(&pred, start, Some(jac0), [1.0, 1.0], tol, 50);
            assert!(a.converged && b.converged, "{a:?} {b:?}");
            // The point returned without its confirming evaluation does meet the tolerance.
            let true_residual = norm_f(&Circle.eval(&b.x));
            assert!(true_residual <= tol, "tol {tol}: {true_residual:e} ({b:?})");
            assert!(
                b.residual >= true_residual * 0.1,
                "the estimate is not wildly low"
            );
            assert!(
                pred.0.get() <= plain.0.get(),
                "tol {tol}: {} evaluations predicted, {} plain",
                pred.0.get(),
                plain.0.get()
            );
            n_plain += plain.0.get();
            n_pred += pred.0.get();
        }
        assert!(
            n_pred < n_plain,
            "{n_pred} evaluations predicted, {n_plain} plain"
        );
    }

    /// [`Circle`], counting its dual-number (Jacobian) evaluations.
    struct Jacobians(std::cell::Cell<usize>);
    impl System<2> for Jacobians {
        fn eval<T: Real>(&self, v: &[T; 2]) -> [T; 2] {
            if T::carries_derivatives() {
                self.0.set(self.0.get() + 1);
            }
            Circle.eval(v)
        }
    }

    #[test]
    fn a_far_start_takes_a_second_jacobian_and_converges() {
        let start = [3.0, 0.1];
        let far = Jacobians(std::cell::Cell::new(0));
        let a = newton_system_far(&far, start, [1.0, 1.0], 1e-12, 50);
        assert!(a.converged, "{a:?}");
        // The predicted last step is confirmed here, as the steady solver does.
        let true_residual = norm_f(&Circle.eval(&a.x));
        assert!(true_residual <= 1e-11, "{true_residual:e}");
        // The first step from this start reduces the residual less than a hundredfold, so
        // the Jacobian is evaluated again after it (the plain iteration would update it).
        let plain = Jacobians(std::cell::Cell::new(0));
        let first = newton_system_with(&plain, start, None, [1.0, 1.0], 1e-12, 1);
        assert!(first.residual > 0.01 * norm_f(&Circle.eval(&start)));
        let one = Jacobians(std::cell::Cell::new(0));
        let _ = newton_system_far(&one, start, [1.0, 1.0], 1e-12, 1);
        assert_eq!(one.0.get(), 2, "a second Jacobian after the first step");
        assert_eq!(plain.0.get(), 1);
    }

    /// [`Circle`] as the steady solver's system: its dual values are not taken as the
    /// residual (`dual_values_exact` false) and are off by `0.003` in each component (as a
    /// coarser quadrature's are), and its `f64` evaluations are counted.
    struct Inexact(std::cell::Cell<usize>);
    impl System<2> for Inexact {
        fn eval<T: Real>(&self, v: &[T; 2]) -> [T; 2] {
            let e = Circle.eval(v);
            if T::carries_derivatives() {
                e.map(|c| c + 0.003)
            } else {
                self.0.set(self.0.get() + 1);
                e
            }
        }
        fn dual_values_exact(&self) -> bool {
            false
        }
    }

    /// A far start takes its first step from the dual evaluation's approximate residual,
    /// and a Jacobian taken again at a point whose residual the iteration has (after an
    /// accepted step) costs no second `f64` evaluation there: one evaluation per trial
    /// point, however many Jacobians. The root is the exact residual's all the same. A
    /// start whose residual is small evaluates it exactly.
    #[test]
    fn a_second_jacobian_reuses_the_residual_at_its_point() {
        let start = [3.0, 0.1];
        let one = Inexact(std::cell::Cell::new(0));
        let rep = newton_system_far(&one, start, [1.0, 1.0], 1e-12, 1);
        // The first step was accepted and a second Jacobian taken (see the test above):
        // an evaluation at the trial point only.
        assert_eq!(rep.iterations, 1);
        assert_eq!(one.0.get(), 1, "f64 evaluations in one far step");
        let all = Inexact(std::cell::Cell::new(0));
        let rep = newton_system_far(&all, start, [1.0, 1.0], 1e-12, 50);
        assert!(rep.converged, "{rep:?}");
        assert!(norm_f(&Circle.eval(&rep.x)) <= 1e-12, "{rep:?}");
        assert!(
            all.0.get() <= rep.iterations,
            "{} f64 evaluations in {} iterations",
            all.0.get(),
            rep.iterations
        );
        // Near the root (residual under FAR_RESIDUAL) the start's residual is exact.
        let near = [rep.x[0] + 1e-3, rep.x[1] - 1e-3];
        assert!(norm_f(&Circle.eval(&near)) < FAR_RESIDUAL);
        let counted = Inexact(std::cell::Cell::new(0));
        let none = newton_system_far(&counted, near, [1.0, 1.0], 1e-12, 0);
        assert_eq!(counted.0.get(), 1);
        assert_eq!(none.residual, norm_f(&Circle.eval(&near)));
        let again = newton_system_far(&counted, near, [1.0, 1.0], 1e-12, 50);
        assert!(again.converged, "{again:?}");
        assert!(norm_f(&Circle.eval(&again.x)) <= 1e-12, "{again:?}");
    }

    #[test]
    fn linear_solver_pivots() {
        let a = [[0.0, 1.0], [1.0, 0.0]];
        assert_eq!(solve_linear(a, [2.0, 3.0]), Some([3.0, 2.0]));
        assert_eq!(solve_linear([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]), None);
    }
}
