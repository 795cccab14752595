//! Pseudo-arclength predictor–corrector continuation of a one-parameter family of
//! equations `F(z, p) = 0` (`N` equations, `N` unknowns `z`, one parameter `p`), which
//! passes folds and locates them rather than jumping over them to another branch.
//!
//! In the scaled variables `y = (z, p / scale)` the branch is a curve `y(s)` parameterised
//! by its arclength `s`. From a point `y_a` with unit tangent `t_a` a step predicts
//! `y_a + ds t_a` and corrects with Newton on `F(y) = 0` together with
//! `t_a . (y - y_pred) = 0` (Keller's pseudo-arclength condition); the tangent at the new
//! point solves `[dF/dy; t_a] t = (0, 1)`, so it keeps its orientation through a fold. A fold
//! in `p` (a turning point: the branch ceases to exist beyond it) is where the tangent's
//! parameter component `dp/ds` changes sign; it is located by the secant rule on `dp/ds`
//! along the arclength, a few corrector solves.
//!
//! `dF/dz` is exact (dual numbers); `dF/dp` is a central difference, which is accurate to
//! rounding because the family is smooth in its parameter.

use super::{Dual, Real};

/// A one-parameter family `F(z, p) = 0` of `N` equations in `N` unknowns.
pub trait Family<const N: usize> {
    /// The residual at unknowns `z` and parameter `p`.
    fn residual<T: Real>(&self, z: &[T; N], p: f64) -> [T; N];
}

/// Settings of a continuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings<const N: usize> {
    /// Parameter scale: `p / scale` is the parameter's coordinate in the arclength.
    pub scale: f64,
    /// First arclength step (scaled units).
    pub ds: f64,
    /// Smallest step before the branch counts as ended.
    pub ds_min: f64,
    /// Largest step.
    pub ds_max: f64,
    /// Max-norm of the residual at which a point is converged.
    pub tol: f64,
    /// Corrector iterations per step.
    pub max_iter: usize,
    /// Largest change of each unknown in one corrector iteration.
    pub max_step: [f64; N],
}

/// A point of the branch with its unit tangent (in the scaled variables).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point<const N: usize> {
    /// The unknowns.
    pub z: [f64; N],
    /// The parameter.
    pub p: f64,
    /// Tangent, unknowns part.
    pub tz: [f64; N],
    /// Tangent, parameter part (`d(p/scale)/ds`): positive while the parameter rises.
    pub tp: f64,
    /// Max-norm of the residual.
    pub residual: f64,
}

/// Residual and Jacobian `(F, dF/dz, dF/dp)` at `(z, p)`.
fn linearise<const N: usize, F: Family<N>>(
    f: &F,
    z: &[f64; N],
    p: f64,
) -> ([f64; N], [[f64; N]; N], [f64; N]) {
    let lifted: [Dual<N>; N] = std::array::from_fn(|k| Dual::var(z[k], k));
    let e = f.residual(&lifted, p);
    // The value of a dual evaluation may be approximate (a coarser quadrature for
    // Jacobians): the residual itself in f64.
    let fz: [f64; N] = f.residual(z, p);
    let jac: [[f64; N]; N] = std::array::from_fn(|i| e[i].du);
    let h = 1e-6 * p.abs().max(1e-3);
    let up: [f64; N] = f.residual(z, p + h);
    let down: [f64; N] = f.residual(z, p - h);
    let fp: [f64; N] = std::array::from_fn(|i| (up[i] - down[i]) / (2.0 * h));
    (fz, jac, fp)
}

fn norm<const N: usize>(e: &[f64; N]) -> f64 {
    e.iter().fold(0.0, |m, v| {
        if v.is_finite() {
            m.max(v.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Solves the bordered system `[[J, fp], [tz^T, tp]] (dz, dp) = (bf, bg)` by Gaussian
/// elimination with partial pivoting on the `(N+1)`-square matrix.
fn solve_bordered<const N: usize>(
    jac: &[[f64; N]; N],
    fp: &[f64; N],
    tz: &[f64; N],
    tp: f64,
    bf: &[f64; N],
    bg: f64,
) -> Option<([f64; N], f64)> {
    let m = N + 1;
    let mut a = vec![0.0; m * m];
    let mut b = vec![0.0; m];
    for i in 0..N {
        a[i * m..i * m + N].copy_from_slice(&jac[i]);
        a[i * m + N] = fp[i];
        b[i] = bf[i];
    }
    a[N * m..N * m + N].copy_from_slice(tz);
    a[N * m + N] = tp;
    b[N] = bg;
    for c in 0..m {
        let p = (c..m).max_by(|&x, &y| a[x * m + c].abs().total_cmp(&a[y * m + c].abs()))?;
        let piv = a[p * m + c];
        if piv.abs() < 1e-300 || !piv.is_finite() {
            return None;
        }
        if p != c {
            for k in 0..m {
                a.swap(c * m + k, p * m + k);
            }
            b.swap(c, p);
        }
        for r in c + 1..m {
            let f = a[r * m + c] / piv;
            if f != 0.0 {
                for k in c..m {
                    a[r * m + k] -= f * a[c * m + k];
                }
                b[r] -= f * b[c];
            }
        }
    }
    let mut x = vec![0.0; m];
    for c in (0..m).rev() {
        let mut s = b[c];
        for k in c + 1..m {
            s -= a[c * m + k] * x[k];
        }
        x[c] = s / a[c * m + c];
    }
    if !x.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some((std::array::from_fn(|k| x[k]), x[N]))
}

/// The unit tangent at `(z, p)` oriented along `(tz0, tp0)` (scaled variables), from the
/// Jacobian there.
fn tangent<const N: usize>(
    jac: &[[f64; N]; N],
    fp_scaled: &[f64; N],
    tz0: &[f64; N],
    tp0: f64,
) -> Option<([f64; N], f64)> {
    let (tz, tp) = solve_bordered(jac, fp_scaled, tz0, tp0, &[0.0; N], 1.0)?;
    let n = (tz.iter().map(|v| v * v).sum::<f64>() + tp * tp).sqrt();
    (n > 0.0 && n.is_finite()).then(|| (tz.map(|v| v / n), tp / n))
}

/// A point of the family at `(z, p)` already converged: its tangent, oriented towards a
/// rising parameter (or along `towards`).
#[must_use]
pub fn start<const N: usize, F: Family<N>>(
    f: &F,
    set: &Settings<N>,
    z: [f64; N],
    p: f64,
    towards: Option<(&[f64; N], f64)>,
) -> Option<Point<N>> {
    let (fz, jac, fp) = linearise(f, &z, p);
    let fps = fp.map(|v| v * set.scale);
    let (tz0, tp0) = towards.map_or(([0.0; N], 1.0), |(a, b)| (*a, b));
    let (tz, tp) = tangent(&jac, &fps, &tz0, tp0)?;
    Some(Point {
        z,
        p,
        tz,
        tp,
        residual: norm(&fz),
    })
}

/// Corrects the prediction `a + ds t_a` onto the branch; the point with its tangent and
/// the corrector iterations, or `None` when the corrector does not converge.
#[must_use]
pub fn step<const N: usize, F: Family<N>>(
    f: &F,
    set: &Settings<N>,
    a: &Point<N>,
    ds: f64,
) -> Option<(Point<N>, usize)> {
    let sc = set.scale;
    let pred_z: [f64; N] = std::array::from_fn(|k| a.z[k] + ds * a.tz[k]);
    let pred_p = (a.p / sc + ds * a.tp) * sc;
    let (mut z, mut p) = (pred_z, pred_p);
    let constraint = |z: &[f64; N], p: f64| -> f64 {
        (0..N).map(|k| a.tz[k] * (z[k] - pred_z[k])).sum::<f64>() + a.tp * (p - pred_p) / sc
    };
    let mut iterations = 0;
    let (mut fz, mut jac, mut fp) = linearise(f, &z, p);
    let mut r = norm(&fz);
    while r > set.tol {
        if iterations >= set.max_iter {
            return None;
        }
        iterations += 1;
        let fps = fp.map(|v| v * sc);
        let g = constraint(&z, p);
        let (mut dz, mut dpi) = solve_bordered(&jac, &fps, &a.tz, a.tp, &fz.map(|v| -v), -g)?;
        let mut scale: f64 = 1.0;
        for k in 0..N {
            if dz[k].abs() > set.max_step[k] {
                scale = scale.min(set.max_step[k] / dz[k].abs());
            }
        }
        if dpi.abs() > 2.0 * ds.abs().max(set.ds_min) {
            scale = scale.min(2.0 * ds.abs().max(set.ds_min) / dpi.abs());
        }
        dz = dz.map(|v| v * scale);
        dpi *= scale;
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..8 {
            let zt: [f64; N] = std::array::from_fn(|k| z[k] + lambda * dz[k]);
            let pt = p + lambda * dpi * sc;
            let ft: [f64; N] = f.residual(&zt, pt);
            let rt = norm(&ft);
            if rt < r || rt <= set.tol {
                z = zt;
                p = pt;
                accepted = true;
                break;
            }
            lambda *= 0.5;
        }
        if !accepted {
            return None;
        }
        (fz, jac, fp) = linearise(f, &z, p);
        r = norm(&fz);
    }
    let fps = fp.map(|v| v * sc);
    let (tz, tp) = tangent(&jac, &fps, &a.tz, a.tp)?;
    Some((
        Point {
            z,
            p,
            tz,
            tp,
            residual: r,
        },
        iterations,
    ))
}

/// What [`advance`] reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Advance<const N: usize> {
    /// A new point of the branch, the parameter still rising there.
    Point(Point<N>),
    /// The parameter stopped rising between the last point and this one: a fold, located
    /// (the point nearest the turning point, its parameter within the tolerance given to
    /// [`advance`] of the fold's).
    Fold(Point<N>),
    /// The corrector failed down to the smallest step: the branch could not be followed.
    End,
}

/// One step along the branch from `a` with the adaptive step `ds` (updated), and the
/// corrector iterations spent. A fold between `a` and the new point is located to `p_tol`
/// in the parameter.
pub fn advance<const N: usize, F: Family<N>>(
    f: &F,
    set: &Settings<N>,
    a: &Point<N>,
    ds: &mut f64,
    p_tol: f64,
) -> (Advance<N>, usize) {
    let mut spent = 0;
    loop {
        if let Some((b, n)) = step(f, set, a, *ds) {
            spent += n + 1;
            // A step whose tangent turned by more than about 37 degrees is too long to
            // trust (it may have crossed to another branch).
            let dot: f64 = (0..N).map(|k| a.tz[k] * b.tz[k]).sum::<f64>() + a.tp * b.tp;
            if dot < 0.8 && *ds > set.ds_min {
                *ds *= 0.5;
                continue;
            }
            if n <= 3 {
                *ds = (*ds * 1.5).min(set.ds_max);
            } else if n > 5 {
                *ds = (*ds * 0.7).max(set.ds_min);
            }
            if a.tp > 0.0 && b.tp <= 0.0 {
                let (fold, m) = locate_fold(f, set, a, &b, p_tol);
                return (Advance::Fold(fold), spent + m);
            }
            return (Advance::Point(b), spent);
        }
        spent += 1;
        *ds *= 0.5;
        if *ds < set.ds_min {
            return (Advance::End, spent);
        }
    }
}

/// The turning point between `a` (`tp > 0`) and `b` (`tp <= 0`): secant steps on `tp`
/// along the arclength from `a`, until the quadratic estimate of the fold's parameter is
/// within `p_tol` of the best point's. The best point (largest parameter) and the
/// corrector solves spent.
fn locate_fold<const N: usize, F: Family<N>>(
    f: &F,
    set: &Settings<N>,
    a: &Point<N>,
    b: &Point<N>,
    p_tol: f64,
) -> (Point<N>, usize) {
    let sc = set.scale;
    // Arclength of b from a, measured along a's tangent (the corrector's constraint).
    let sb: f64 =
        (0..N).map(|k| a.tz[k] * (b.z[k] - a.z[k])).sum::<f64>() + a.tp * (b.p - a.p) / sc;
    let (mut lo, mut hi) = ((0.0, a.tp), (sb, b.tp));
    let mut best = if b.p > a.p { *b } else { *a };
    let mut spent = 0;
    for _ in 0..12 {
        let (s0, t0) = lo;
        let (s1, t1) = hi;
        if s1 - s0 <= 0.0 {
            break;
        }
        let s =
            (s0 + (s1 - s0) * t0 / (t0 - t1)).clamp(s0 + 0.02 * (s1 - s0), s1 - 0.02 * (s1 - s0));
        let Some((c, n)) = step(f, set, a, s) else {
            break;
        };
        spent += n + 1;
        if c.p > best.p {
            best = c;
        }
        if c.tp > 0.0 {
            lo = (s, c.tp);
        } else {
            hi = (s, c.tp);
        }
        // p(s) ~ p_f - kappa (s - s_f)^2 near the fold, with dp/ds = tp * scale.
        let kappa = ((t0 - t1) / (s1 - s0)).abs() * 0.5 * sc;
        let gap = if kappa > 0.0 {
            (c.tp * sc).powi(2) / (4.0 * kappa)
        } else {
            f64::INFINITY
        };
        if gap <= p_tol {
            break;
        }
    }
    (best, spent)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `x^2 + (p - 1) = 0`: the branch `p = 1 - x^2` turns at `x = 0`, `p = 1`.
    struct Parabola;
    impl Family<1> for Parabola {
        fn residual<T: Real>(&self, z: &[T; 1], p: f64) -> [T; 1] {
            [z[0] * z[0] + (p - 1.0)]
        }
    }

    /// A two-unknown family with a fold at `p = 2 / (3 sqrt 3)` (the cubic
    /// `p = x - x^3` has a maximum at `x = 1/sqrt 3`), `y = x` tied by the second equation.
    struct Cubic;
    impl Family<2> for Cubic {
        fn residual<T: Real>(&self, z: &[T; 2], p: f64) -> [T; 2] {
            [z[0] - z[0] * z[0] * z[0] - p, z[1] - z[0]]
        }
    }

    fn settings<const N: usize>() -> Settings<N> {
        Settings {
            scale: 1.0,
            ds: 0.1,
            ds_min: 1e-6,
            ds_max: 0.2,
            tol: 1e-13,
            max_iter: 20,
            max_step: [1.0; N],
        }
    }

    fn walk<const N: usize, F: Family<N>>(f: &F, z0: [f64; N], p0: f64) -> (Point<N>, usize) {
        let set = settings::<N>();
        let mut a = start(f, &set, z0, p0, None).expect("tangent");
        let mut ds = set.ds;
        for _ in 0..200 {
            match advance(f, &set, &a, &mut ds, 1e-9) {
                (Advance::Point(b), _) => {
                    assert!(b.p > a.p, "the parameter rises before the fold");
                    a = b;
                }
                (Advance::Fold(fold), n) => return (fold, n),
                (Advance::End, _) => panic!("the branch ended at p = {}", a.p),
            }
        }
        panic!("no fold found");
    }

    #[test]
    fn locates_the_turning_point_of_a_parabola() {
        let (fold, n) = walk(&Parabola, [-1.0], 0.0);
        assert!((fold.p - 1.0).abs() < 1e-8, "fold at p = {}", fold.p);
        assert!(fold.z[0].abs() < 1e-3, "x = {}", fold.z[0]);
        assert!(fold.residual < 1e-12);
        assert!(n < 40, "{n} corrector iterations to locate the fold");
    }

    #[test]
    fn locates_the_turning_point_of_a_cubic() {
        let (fold, _) = walk(&Cubic, [0.0, 0.0], 0.0);
        let want = 2.0 / (3.0 * 3f64.sqrt());
        assert!(
            (fold.p - want).abs() < 1e-8,
            "fold at p = {} (want {want})",
            fold.p
        );
        assert!((fold.z[0] - 1.0 / 3f64.sqrt()).abs() < 1e-3);
    }

    #[test]
    fn passes_through_a_fold_onto_the_other_side() {
        // Past the fold the parameter falls again along the same curve (no jump).
        let set = settings::<1>();
        let mut a = start(&Parabola, &set, [-1.0], 0.0, None).expect("tangent");
        let mut ds = 0.1;
        let mut seen_fold = false;
        for _ in 0..100 {
            let (b, _) = step(&Parabola, &set, &a, ds).expect("corrector");
            seen_fold |= a.tp > 0.0 && b.tp <= 0.0;
            assert!(
                (b.p - (1.0 - b.z[0] * b.z[0])).abs() < 1e-12,
                "on the curve"
            );
            a = b;
            if a.z[0] > 1.0 {
                break;
            }
            ds = 0.1;
        }
        assert!(seen_fold && a.z[0] > 1.0 && a.p < 0.1);
    }
}
