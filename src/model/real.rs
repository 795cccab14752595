//! Scalars for the force evaluation: plain `f64`, or forward-mode dual numbers that carry
//! exact first derivatives with respect to `N` unknowns.
//!
//! The solvers need the Jacobian of the equations of motion. Finite differences are poor
//! here: the regularised slip direction (docs/model.md section 6) changes the forces by
//! `tau_M`-sized amounts over slip changes of order `w_eps = 1e-4 m/s`, so no single step
//! size suits every state. Dual numbers give the derivative of the discrete quadrature sum
//! itself, to rounding, in one pass.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A real scalar the force evaluation is generic over: `f64`, or [`Dual`].
///
/// Branches in the model (contact or not, which track is outer) test [`Real::re`], the
/// value part; derivatives are carried through the smooth parts only.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
{
    /// A constant (zero derivative).
    fn cst(x: f64) -> Self;
    /// Whether this scalar carries derivatives (a [`Dual`]): evaluations for Jacobians may
    /// then use a coarser quadrature (`forces::Rule::Jacobian`).
    #[must_use]
    fn carries_derivatives() -> bool {
        false
    }
    /// The value part.
    fn re(self) -> f64;
    /// Square root.
    #[must_use]
    fn sqrt(self) -> Self;
    /// Exponential.
    #[must_use]
    fn exp(self) -> Self;
    /// Inverse hyperbolic sine.
    #[must_use]
    fn asinh(self) -> Self;
    /// Natural logarithm.
    #[must_use]
    fn ln(self) -> Self;
    /// `self` with the sign of `s` (`f64::copysign`; for a dual number the value and its
    /// derivatives are negated together).
    #[must_use]
    fn with_sign_of(self, s: f64) -> Self {
        if self.re().is_sign_negative() == s.is_sign_negative() {
            self
        } else {
            -self
        }
    }
    /// Hyperbolic sine.
    #[must_use]
    fn sinh(self) -> Self;
    /// Sine.
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine.
    #[must_use]
    fn cos(self) -> Self;
    /// Absolute value (derivative `sgn(x)`, zero at zero).
    #[must_use]
    fn abs(self) -> Self {
        if self.re() < 0.0 { -self } else { self }
    }
    /// The larger of `self` and a constant.
    #[must_use]
    fn max_c(self, c: f64) -> Self {
        if self.re() < c { Self::cst(c) } else { self }
    }
    /// `asinh(x) / x`, exact at `x = 0` (value 1).
    #[must_use]
    fn asinhc(self) -> Self {
        let x = self.re();
        if x.abs() < 1e-4 {
            // asinh(x)/x = 1 - x^2/6 + 3 x^4/40 - ...
            let x2 = self * self;
            (x2 * (x2 * (3.0 / 40.0) - 1.0 / 6.0)) + 1.0
        } else {
            self.asinh() / self
        }
    }
}

impl Real for f64 {
    #[inline]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline]
    fn re(self) -> f64 {
        self
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline]
    fn asinh(self) -> Self {
        fast_asinh(self)
    }
    #[inline]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline]
    fn with_sign_of(self, s: f64) -> Self {
        self.copysign(s)
    }
    #[inline]
    fn sinh(self) -> Self {
        f64::sinh(self)
    }
    #[inline]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        f64::cos(self)
    }
}

/// `asinh(x)` as `sgn(x) log1p(|x| + x^2 / (1 + sqrt(1 + x^2)))`: accurate to a few ulp for
/// every finite `x` (no cancellation at small `x`), and cheaper than `f64::asinh`, which
/// goes through `hypot`. Falls back to `f64::asinh` where `x^2` would overflow.
#[inline]
#[must_use]
pub fn fast_asinh(x: f64) -> f64 {
    fast_asinh_with(x, (x * x + 1.0).sqrt())
}

/// [`fast_asinh`] given `h = sqrt(1 + x^2)`.
#[inline]
fn fast_asinh_with(x: f64, h: f64) -> f64 {
    let a = x.abs();
    if a > 1e150 {
        return x.asinh();
    }
    (a + a * a / (1.0 + h)).ln_1p().copysign(x)
}

/// A dual number `re + sum_k du[k] e_k` with `e_k e_l = 0`: value and gradient with
/// respect to `N` unknowns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    /// Value.
    pub re: f64,
    /// Partial derivatives with respect to the unknowns.
    pub du: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The `k`-th unknown with value `x` (derivative 1 along `k`).
    #[must_use]
    pub fn var(x: f64, k: usize) -> Self {
        let mut du = [0.0; N];
        if k < N {
            du[k] = 1.0;
        }
        Self { re: x, du }
    }

    #[inline]
    fn chain(self, f: f64, df: f64) -> Self {
        let mut du = self.du;
        for d in &mut du {
            *d *= df;
        }
        Self { re: f, du }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: Self) -> Self {
        self.re += o.re;
        for k in 0..N {
            self.du[k] += o.du[k];
        }
        self
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(mut self, o: Self) -> Self {
        self.re -= o.re;
        for k in 0..N {
            self.du[k] -= o.du[k];
        }
        self
    }
}
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut du = [0.0; N];
        for k in 0..N {
            du[k] = self.du[k] * o.re + self.re * o.du[k];
        }
        Self {
            re: self.re * o.re,
            du,
        }
    }
}
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        let q = self.re * inv;
        let mut du = [0.0; N];
        for k in 0..N {
            du[k] = (self.du[k] - q * o.du[k]) * inv;
        }
        Self { re: q, du }
    }
}
impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        self.chain(-self.re, -1.0)
    }
}
impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: f64) -> Self {
        self.re += o;
        self
    }
}
impl<const N: usize> Sub<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn sub(mut self, o: f64) -> Self {
        self.re -= o;
        self
    }
}
impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: f64) -> Self {
        self.chain(self.re * o, o)
    }
}
impl<const N: usize> Div<f64> for Dual<N> {
    type Output = Self;
    #[inline]
    fn div(self, o: f64) -> Self {
        let inv = 1.0 / o;
        self.chain(self.re * inv, inv)
    }
}
impl<const N: usize> AddAssign for Dual<N> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<const N: usize> SubAssign for Dual<N> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl<const N: usize> Real for Dual<N> {
    #[inline]
    fn carries_derivatives() -> bool {
        true
    }
    #[inline]
    fn cst(x: f64) -> Self {
        Self {
            re: x,
            du: [0.0; N],
        }
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        let d = if s > 0.0 { 0.5 / s } else { 0.0 };
        self.chain(s, d)
    }
    #[inline]
    fn exp(self) -> Self {
        let e = self.re.exp();
        self.chain(e, e)
    }
    #[inline]
    fn ln(self) -> Self {
        self.chain(self.re.ln(), 1.0 / self.re)
    }
    #[inline]
    fn asinh(self) -> Self {
        let h = (self.re * self.re + 1.0).sqrt();
        self.chain(fast_asinh_with(self.re, h), 1.0 / h)
    }
    #[inline]
    fn sinh(self) -> Self {
        self.chain(self.re.sinh(), self.re.cosh())
    }
    #[inline]
    fn sin(self) -> Self {
        self.chain(self.re.sin(), self.re.cos())
    }
    #[inline]
    fn cos(self) -> Self {
        self.chain(self.re.cos(), -self.re.sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f<T: Real>(x: T, y: T) -> T {
        (x * y + x.exp()).sqrt() / (y.asinh() + 2.0) - (x * 0.3).sin() * y.cos() + x.sinh()
            - (x / y).asinhc()
    }

    #[test]
    fn dual_matches_central_differences() {
        let (x, y) = (0.7, 1.3);
        let d = f(Dual::<2>::var(x, 0), Dual::<2>::var(y, 1));
        let h = 1e-6;
        let fx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
        let fy = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
        assert!((d.re - f(x, y)).abs() < 1e-15);
        assert!((d.du[0] - fx).abs() < 1e-8, "{} vs {fx}", d.du[0]);
        assert!((d.du[1] - fy).abs() < 1e-8, "{} vs {fy}", d.du[1]);
    }

    #[test]
    fn fast_asinh_matches_std() {
        let mut x = 1e-300;
        while x < 1e300 {
            for v in [x, -x, 0.7 * x] {
                let (a, b) = (fast_asinh(v), v.asinh());
                assert!(
                    (a - b).abs() <= 4.0 * f64::EPSILON * b.abs(),
                    "{v}: {a} vs {b}"
                );
            }
            x *= 3.7;
        }
        assert_eq!(fast_asinh(0.0), 0.0);
    }

    #[test]
    fn asinhc_is_smooth_through_zero() {
        for &x in &[-2e-4, -1e-4, -5e-5, 0.0, 5e-5, 1e-4, 2e-4] {
            let exact = if x == 0.0 { 1.0 } else { f64::asinh(x) / x };
            assert!((x.asinhc() - exact).abs() < 1e-15);
        }
        let d = Dual::<1>::var(0.0, 0).asinhc();
        assert_eq!(d.re, 1.0);
        assert_eq!(d.du[0], 0.0);
    }
}
