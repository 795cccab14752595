//! Normal stress under each track: load transfer and sloping ground (A5, A6, A54, A55),
//! plus the tension relief of [`super::tension`].
//!
//! In `x = X/L` (X from the geometric centre of the contact, forward positive):
//!
//! `R_j(x) = (W/(D L)) [cos(eta)(1/2 + 6 x c_x) + s_j (h/b)(g_y - f_y) + 6 h x (g_x - f_x)] + N_j(x)`
//!
//! with `h = H/L`, `b = B/L`, `c_x = C_X/L`, `f = a/g` the CG acceleration in g and
//! `(g_x, g_y)` the along-slope gravity per unit weight in the body frame.

use super::Real;

/// A linear function `c0 + c1 x` of the non-dimensional position `x = X/L`, Pa.
#[derive(Clone, Copy, Debug)]
pub struct Linear<T> {
    /// Value at `x = 0`, Pa.
    pub c0: T,
    /// Slope, Pa per unit `x`.
    pub c1: T,
}

impl<T: Real> Linear<T> {
    /// Value at `x`.
    #[inline]
    pub fn at(&self, x: T) -> T {
        self.c0 + self.c1 * x
    }
}

/// Along-slope gravity per unit weight in the body frame (A54, A55 restated):
/// `g_x = -sin(eta) cos(chi)`, `g_y = sin(eta) sin(chi)`, `chi = chi_0 + psi`.
#[inline]
pub fn slope_gravity<T: Real>(slope: f64, chi: T) -> (T, T) {
    let s = slope.sin();
    (-chi.cos() * s, chi.sin() * s)
}

/// The base (tension-free) normal stress of track `j` (A5, A6), Pa, as a linear function of
/// `x`; `q0 = W / (D L)`, `side = s_j` (+1 left, -1 right).
#[inline]
#[expect(
    clippy::too_many_arguments,
    reason = "the terms of Eq. A5 as scalars, inlined per quadrature node"
)]
pub fn base_stress<T: Real>(
    q0: f64,
    cos_slope: f64,
    h: f64,
    b: f64,
    c_x: f64,
    side: f64,
    g: (T, T),
    f: (T, T),
) -> Linear<T> {
    let (gx, gy) = g;
    let (fx, fy) = f;
    Linear {
        c0: ((gy - fy) * (side * h / b) + cos_slope * 0.5) * q0,
        c1: ((gx - fx) * (6.0 * h) + 6.0 * c_x * cos_slope) * q0,
    }
}

/// Normal load on track `j`, N: `N_j = W [cos(eta)/2 + s_j (h/b)(g_y - f_y)]` (the integral
/// of (A5); the tension part integrates to zero).
#[inline]
pub fn normal_load<T: Real>(
    weight: f64,
    cos_slope: f64,
    h: f64,
    b: f64,
    side: f64,
    gy: T,
    fy: T,
) -> T {
    ((gy - fy) * (side * h / b) + cos_slope * 0.5) * weight
}
