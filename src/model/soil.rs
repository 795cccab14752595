//! Soil strength and shear law (A1–A4).
//!
//! | code | report | unit |
//! |---|---|---|
//! | `sigma` | `sigma`, local normal stress | Pa |
//! | `w` | `w`, local slip speed (rate of shearing) | m/s |
//! | `tau_max` | `tau_M`, shear strength | Pa |
//! | `g_e` | `G` x 4 in / L, effective initial stiffness | Pa/m |

use super::Real;
use super::params::Soil;

/// Beyond this value of `Lambda * w` the dynamic cohesion is saturated to below 1e-17
/// relative, and its exponential is skipped.
const RATE_SATURATION: f64 = 40.0;

/// Shear strength `tau_M` (A2; A1 when `Lambda = 0` or `w = 0`), Pa, clamped at zero:
///
/// `tau_M = A + C_d [1 - exp(-Lambda w)] - M exp(-N sigma)`.
///
/// `sigma` in Pa (compressive positive), `w >= 0` in m/s.
#[inline]
pub fn strength<T: Real>(soil: &Soil, sigma: T, w: T) -> T {
    let lw = w * soil.lambda;
    let rate = if lw.re() > RATE_SATURATION {
        T::cst(soil.c_d)
    } else {
        (T::cst(1.0) - (-lw).exp()) * soil.c_d
    };
    let tau = rate + soil.a - (sigma * (-soil.n)).exp() * soil.m;
    tau.max_c(0.0)
}

/// Kondner's hyperbolic shear law (A3, A4), Pa: `tau = G_e tau_M Delta / (tau_M + G_e |Delta|)`.
///
/// `delta` is the shear displacement, m; `g_e` the effective stiffness, Pa/m.
#[inline]
pub fn kondner<T: Real>(tau_max: T, g_e: f64, delta: T) -> T {
    let d = delta.abs();
    let den = tau_max + d * g_e;
    if den.re() <= 0.0 {
        T::cst(0.0)
    } else {
        tau_max * d * g_e / den
    }
}

/// Kondner's law in the form that stays finite for a locked track (docs/model.md section 6), Pa:
/// with `J = Delta |V_j|` (m^2/s), `tau = tau_M G_e J / (tau_M |V_j| + G_e J)`.
///
/// Tends to `tau_M` as `|V_j| -> 0` with `J > 0`; zero when both vanish.
#[inline]
pub fn kondner_rate_form<T: Real>(tau_max: T, g_e: f64, j: T, speed_abs: T) -> T {
    let gj = j * g_e;
    let den = tau_max * speed_abs + gj;
    if den.re() <= 0.0 {
        T::cst(0.0)
    } else {
        tau_max * gj / den
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn soil() -> Soil {
        let psi = 6894.757;
        Soil {
            a: 6.5 * psi,
            m: 4.94 * psi,
            n: 0.09 / psi,
            c_d: 1.75 * psi,
            lambda: 10.0 / 0.0254,
            g: 270.0 * psi / 0.0254,
        }
    }

    #[test]
    fn static_envelope_at_zero_rate() {
        let s = soil();
        let sigma = 5.71 * 6894.757;
        let t: f64 = strength(&s, sigma, 0.0);
        let expect = s.a - s.m * (-s.n * sigma).exp();
        assert!((t - expect).abs() < 1e-9);
        // Table 2 derived: tau_M static at 5.71 psi = 3.55 psi.
        assert!((t / 6894.757 - 3.55).abs() < 0.01, "{}", t / 6894.757);
        // Lambda = 0 reduces A2 to A1 at any rate.
        let s0 = Soil {
            lambda: 0.0,
            ..s.clone()
        };
        assert!((strength(&s0, sigma, 3.0) - expect).abs() < 1e-9);
    }

    #[test]
    fn dynamic_cohesion_saturates() {
        let s = soil();
        let sigma = 5.71 * 6894.757;
        let slow: f64 = strength(&s, sigma, 0.0);
        let fast: f64 = strength(&s, sigma, 10.0);
        assert!((fast - slow - s.c_d).abs() < 1e-9);
        // Table 2 derived: tau_M dynamic at 5.71 psi and 0.75 in/s = 5.29 psi.
        let mid: f64 = strength(&s, sigma, 0.75 * 0.0254);
        assert!((mid / 6894.757 - 5.29).abs() < 0.01, "{}", mid / 6894.757);
        // Continuity across the saturation cut-off.
        let a: f64 = strength(&s, sigma, (RATE_SATURATION - 1e-9) / s.lambda);
        let b: f64 = strength(&s, sigma, (RATE_SATURATION + 1e-9) / s.lambda);
        assert!((a - b).abs() < 1e-9);
    }

    #[test]
    fn strength_is_never_negative() {
        let s = Soil {
            a: 1.0,
            m: 1.0,
            n: 1.0,
            c_d: 0.0,
            lambda: 0.0,
            g: 1.0,
        };
        assert_eq!(strength(&s, 0.0, 0.0), 0.0);
        assert!(strength(&s, -5.0, 0.0) >= 0.0);
    }

    #[test]
    fn kondner_limits() {
        let g_e = 2.8e6;
        let tm = 30e3;
        // Initial slope G_e.
        let d = 1e-9;
        assert!((kondner(tm, g_e, d) / d - g_e).abs() / g_e < 1e-6);
        // Tends to tau_M at large displacement.
        assert!((kondner(tm, g_e, 1e6) - tm).abs() / tm < 1e-6);
        // Odd in displacement sign only through |Delta|: magnitude law.
        assert_eq!(kondner(tm, g_e, -0.1), kondner(tm, g_e, 0.1));
        // Rate form equals the plain form with J = Delta |V|, and tends to tau_M at V = 0.
        let (delta, v) = (0.2, 3.0);
        assert!((kondner_rate_form(tm, g_e, delta * v, v) - kondner(tm, g_e, delta)).abs() < 1e-9);
        assert!((kondner_rate_form(tm, g_e, 0.01, 0.0) - tm).abs() < 1e-9);
        assert_eq!(kondner_rate_form(tm, g_e, 0.0, 0.0), 0.0);
    }
}
