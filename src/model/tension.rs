//! Track-tension relief of the normal stress (A10–A24, restated in docs/model.md section 4).
//!
//! With a front end load `n_f` (over `x >= 1/2 - beta`) and a rear one `n_r` (over
//! `x <= beta - 1/2`) on each track, N:
//!
//! `N_j(x) D L = a x + n_f + n_r - (2 n_f/beta^2)(x - 1/2 + beta)[front] + (2 n_r/beta^2)(x + 1/2 - beta)[rear]`,
//! `a = (3 - 2 beta) Σ_j (n_f,j - n_r,j)`,
//!
//! so that `∫ N_j dx = 0` on each track and `∫ x (N_left + N_right) dx = 0` (A16–A18).

use super::Real;
use super::normal::Linear;
use super::params::TensionRule;

/// End loads of one track, N.
#[derive(Clone, Copy, Debug)]
pub struct EndLoads<T> {
    /// Front end load `n_f`, N.
    pub front: T,
    /// Rear end load `n_r`, N.
    pub rear: T,
}

impl<T: Real> EndLoads<T> {
    fn zero() -> Self {
        Self {
            front: T::cst(0.0),
            rear: T::cst(0.0),
        }
    }
}

/// End loads for both tracks (`[left, right]`) from the track tensions `T_j = D ∫ tau_x dX`
/// (A10), N, under a rule.
///
/// `outer_is_left` and `inner_slip_nonneg` (`xi_inner >= 0`) are needed by the paper's rule
/// only (A11–A13): `outer_is_left` is `None` on a tie (straight running at equal track
/// speeds, no outer track), where both tracks take the outer track's form so that straight
/// running stays symmetric (docs/model.md section 4). `sin_a`, `sin_d` are the sines of the
/// approach and departure angles.
#[must_use]
pub fn end_loads<T: Real>(
    rule: TensionRule,
    tension: [T; 2],
    sin_a: f64,
    sin_d: f64,
    outer_is_left: Option<bool>,
    inner_slip_nonneg: bool,
) -> [EndLoads<T>; 2] {
    match rule {
        TensionRule::Off => [EndLoads::zero(), EndLoads::zero()],
        TensionRule::Belt => tension.map(|t| {
            if t.re() >= 0.0 {
                EndLoads {
                    front: T::cst(0.0),
                    rear: t * sin_d,
                }
            } else {
                EndLoads {
                    front: -t * sin_a,
                    rear: T::cst(0.0),
                }
            }
        }),
        TensionRule::Paper => {
            let Some(outer_is_left) = outer_is_left else {
                return tension.map(|t| EndLoads {
                    front: T::cst(0.0),
                    rear: t * sin_d,
                });
            };
            let (o, i) = if outer_is_left { (0, 1) } else { (1, 0) };
            let mut out = [EndLoads::zero(), EndLoads::zero()];
            out[o].rear = tension[o] * sin_d;
            if inner_slip_nonneg {
                out[i].front = tension[i] * sin_a;
            } else {
                out[i].rear = -tension[i] * sin_d;
            }
            out
        }
    }
}

/// The relief `N_j(x)` of one track on its three segments (rear, middle, front), Pa, as
/// linear functions of `x`. `q = 1/(D L)`; `a_coef` is the shared slope `a` (N).
#[must_use]
pub fn relief<T: Real>(loads: EndLoads<T>, a_coef: T, beta: f64, q: f64) -> [Linear<T>; 3] {
    let mid = Linear {
        c0: (loads.front + loads.rear) * q,
        c1: a_coef * q,
    };
    let k = 2.0 / (beta * beta);
    let rear = Linear {
        c0: mid.c0 + loads.rear * (k * (0.5 - beta) * q),
        c1: mid.c1 + loads.rear * (k * q),
    };
    let front = Linear {
        c0: mid.c0 + loads.front * (k * (0.5 - beta) * q),
        c1: mid.c1 - loads.front * (k * q),
    };
    [rear, mid, front]
}

/// The shared slope `a = (3 - 2 beta) Σ_j (n_f,j - n_r,j)`, N.
#[must_use]
pub fn shared_slope<T: Real>(loads: &[EndLoads<T>; 2], beta: f64) -> T {
    (loads[0].front - loads[0].rear + loads[1].front - loads[1].rear) * (3.0 - 2.0 * beta)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrates a piecewise-linear relief exactly (Simpson is exact on each segment).
    fn moments(p: &[Linear<f64>; 3], beta: f64) -> (f64, f64) {
        let segs = [
            (-0.5, beta - 0.5),
            (beta - 0.5, 0.5 - beta),
            (0.5 - beta, 0.5),
        ];
        let (mut m0, mut m1) = (0.0, 0.0);
        for (lin, (a, b)) in p.iter().zip(segs) {
            let h = b - a;
            let mid = 0.5 * (a + b);
            let f = |x: f64| lin.at(x);
            m0 += h / 6.0 * (f(a) + 4.0 * f(mid) + f(b));
            m1 += h / 6.0 * (a * f(a) + 4.0 * mid * f(mid) + b * f(b));
        }
        (m0, m1)
    }

    #[test]
    fn relief_conditions_hold_for_every_rule() {
        let beta = 0.25;
        for rule in [TensionRule::Belt, TensionRule::Paper, TensionRule::Off] {
            for &(tl, tr) in &[(20e3, -11e3), (-5e3, 8e3), (3e3, 2e3), (-1e3, -4e3)] {
                for outer_left in [Some(true), Some(false), None] {
                    for inner_pos in [true, false] {
                        let loads = end_loads(rule, [tl, tr], 0.5, 0.42, outer_left, inner_pos);
                        let a = shared_slope(&loads, beta);
                        let pl = relief(loads[0], a, beta, 1.0);
                        let pr = relief(loads[1], a, beta, 1.0);
                        let (l0, l1) = moments(&pl, beta);
                        let (r0, r1) = moments(&pr, beta);
                        let scale = tl.abs().max(tr.abs());
                        assert!(l0.abs() < 1e-9 * scale, "{rule} left force {l0}");
                        assert!(r0.abs() < 1e-9 * scale, "{rule} right force {r0}");
                        assert!((l1 + r1).abs() < 1e-9 * scale, "{rule} moment {}", l1 + r1);
                    }
                }
            }
        }
    }

    #[test]
    fn relief_is_continuous_and_relieves_the_tight_end() {
        let beta = 0.25;
        let loads = end_loads(
            TensionRule::Belt,
            [10e3, -10e3],
            0.5,
            0.42,
            Some(false),
            false,
        );
        // Driving left track tight at the rear, braking right track tight at the front.
        assert!(loads[0].rear > 0.0 && loads[0].front == 0.0);
        assert!(loads[1].front > 0.0 && loads[1].rear == 0.0);
        let a = shared_slope(&loads, beta);
        for l in loads {
            let p = relief(l, a, beta, 1.0);
            let (xr, xf) = (beta - 0.5, 0.5 - beta);
            assert!((p[0].at(xr) - p[1].at(xr)).abs() < 1e-9);
            assert!((p[1].at(xf) - p[2].at(xf)).abs() < 1e-9);
        }
        let p = relief(loads[0], a, beta, 1.0);
        assert!(p[0].at(-0.5) < 0.0, "relief at the tight rear end");
    }
}
