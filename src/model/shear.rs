//! Shear displacement (A40) and the direction of the shear stress (A7–A9).
//!
//! Along track `j` the slip velocity is `(w_x, w_y(X))` with `w_x` constant and `w_y`
//! linear in `X` (slope `-r`), so `w = sqrt(w_x^2 + w_y^2)` integrates in closed form.

use super::Real;

/// Mean slip speed between two points of a track, m/s: `(1/(X2 - X1)) ∫ w dX`.
///
/// `a2 = w_x^2`, `y1 = w_y(X1)`, `y2 = w_y(X2)`, `w1 = sqrt(a2 + y1^2)`, `w2 = sqrt(a2 + y2^2)`.
/// The antiderivative of `sqrt(a^2 + y^2)` is `(y sqrt(a^2 + y^2) + a^2 asinh(y/a)) / 2`;
/// its divided difference is written here without cancellation, so it stays exact when the
/// yaw rate vanishes (`y1 = y2`, mean = `w`) and when the slip `w_x` vanishes (`a = 0`,
/// mean of `|y|`).
#[inline]
pub fn mean_slip_speed<T: Real>(a2: T, y1: T, w1: T, y2: T, w2: T) -> T {
    let s = w1 + w2;
    if s.re() <= 0.0 {
        return T::cst(0.0);
    }
    let ys = y1 + y2;
    let q = ys * ys / s;
    // (S^2 - Y^2) / S >= 0
    let p = s - q;
    let asinh_part = if a2.re() <= 0.0 || p.re() <= 0.0 {
        T::cst(0.0)
    } else {
        let z = (y2 - y1) * p / (a2 * 2.0);
        z.asinhc() * p
    };
    (s + q + asinh_part) * 0.25
}

/// The integral `J_j(X) = Delta_I |V_j| + ∫ w dX'` over the path of a belt element from its
/// entry into contact to `X` (A40 multiplied by `|V_j|`), m^2/s.
///
/// The element enters at the front (`X = L/2`) when `V_j >= 0` and at the rear when
/// `V_j < 0`. `entry_y`, `entry_w` are `w_y` and `w` at the entry point.
#[inline]
#[expect(
    clippy::too_many_arguments,
    reason = "the terms of the displacement-rate equation as scalars, inlined per quadrature node"
)]
pub fn displacement_rate<T: Real>(
    speed: T,
    delta_i: f64,
    half_length: f64,
    x: T,
    a2: T,
    y: T,
    w: T,
    entry_y: T,
    entry_w: T,
) -> T {
    let (len, mean) = if speed.re() >= 0.0 {
        (
            T::cst(half_length) - x,
            mean_slip_speed(a2, y, w, entry_y, entry_w),
        )
    } else {
        (x + half_length, mean_slip_speed(a2, entry_y, entry_w, y, w))
    };
    speed.abs() * delta_i + len * mean
}

/// Unit-ish direction of the shear stress along the regularised slip direction
/// (docs/model.md section 6): `(w_x, w_y) / sqrt(w^2 + w_eps^2)`.
#[inline]
pub fn direction<T: Real>(wx: T, wy: T, w2: T, w_eps: f64) -> (T, T) {
    let inv = T::cst(1.0) / (w2 + w_eps * w_eps).sqrt();
    (wx * inv, wy * inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute(a: f64, y1: f64, y2: f64) -> f64 {
        // Composite Simpson on sqrt(a^2 + y^2) over [y1, y2], divided by (y2 - y1).
        let n = 200_000;
        let h = (y2 - y1) / f64::from(n);
        let f = |y: f64| (a * a + y * y).sqrt();
        let mut s = f(y1) + f(y2);
        for k in 1..n {
            let y = y1 + h * f64::from(k);
            s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(y);
        }
        s * h / 3.0 / (y2 - y1)
    }

    fn closed(a: f64, y1: f64, y2: f64) -> f64 {
        let w1 = (a * a + y1 * y1).sqrt();
        let w2 = (a * a + y2 * y2).sqrt();
        mean_slip_speed(a * a, y1, w1, y2, w2)
    }

    #[test]
    fn mean_slip_speed_matches_quadrature() {
        for &(a, y1, y2) in &[
            (0.3, -1.0, 2.0),
            (1e-3, -0.5, 0.7),
            (2.0, 0.1, 0.4),
            (0.0, -1.0, 1.0),
            (0.5, 1.0, -2.0),
        ] {
            let c = closed(a, y1, y2);
            let b = brute(a, y1, y2);
            assert!(
                (c - b).abs() < 1e-9 * b.max(1.0),
                "a={a} y1={y1} y2={y2}: {c} vs {b}"
            );
        }
    }

    #[test]
    fn mean_slip_speed_limits() {
        // Straight running: y1 = y2 gives w exactly.
        assert!((closed(0.2, 0.3, 0.3) - (0.04f64 + 0.09).sqrt()).abs() < 1e-15);
        // Vanishing w_x: mean of |y|.
        assert!((closed(0.0, 0.2, 0.6) - 0.4).abs() < 1e-15);
        assert!((closed(0.0, -1.0, 1.0) - 0.5).abs() < 1e-15);
        // Nearly equal ends: smooth, no cancellation blow-up.
        let c = closed(0.1, 0.5, 0.5 + 1e-12);
        assert!((c - (0.01f64 + 0.25).sqrt()).abs() < 1e-12);
    }
}
