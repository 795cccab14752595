//! Criteria (a) and (c) of the speed limit, "a rapid change" of a track's slip speed or of
//! the turning radius against speed (report paragraph 14; docs/model.md section 9), as a
//! scale-free rule located between the steps of a search.
//!
//! The report gives no number. The project's rule: a quantity `q(v) > 0` changes rapidly
//! where its **elasticity** against speed,
//!
//! ```text
//!     E(v) = |d ln q / d ln v|          (a 1 % rise in speed changes q by E %)
//! ```
//!
//! reaches [`ELASTICITY_LIMIT`]. It has no unit and no reference value, so it reads the
//! same on any vehicle, soil or radius, and a quantity that starts almost flat and bends
//! gently (a radius at a fixed steering ratio) has a small elasticity however its slope
//! compares with its earlier slopes. Power laws have constant elasticity (`q = c v^2`:
//! `E = 2`), an exponential approach to a plateau has `E <= 1`, and at the fold where a
//! branch of steady turns ends (spin-out) every quantity that moves along the branch has
//! `E -> infinity`, so the rule trips before the turn ceases to exist, where the slip
//! starts to run away.
//!
//! Two estimates of `E`, both exact for a power law:
//! - the **secant** elasticity over an interval, `|ln(q1/q0)| / ln(v1/v0)`;
//! - the **local** elasticity at a point, the secant over `[v (1 - LOCAL_STEP), v]`
//!   (a backward difference: it stays on the side of the branch the search came from).
//!
//! A step of the search from an admissible point `lo` to `p` *trips* when `p`'s local
//! elasticity reaches the limit or the secant over the step exceeds it. The trip is then
//! located by bisection that keeps that predicate true of `[lo, hi]`: if the secant over
//! `[lo, hi]` exceeds the limit and the one over `[lo, mid]` does not, the one over
//! `[mid, hi]` does (the log-changes add, the log-speeds add), so the bracket always holds
//! a point where `E` reaches the limit, or a jump. Where the local elasticity rises
//! through the limit (the smooth case) the bisection is a secant rule on `E - limit` and
//! finds the crossing itself, wherever the search's steps fell: the located speed does not
//! depend on the step.

/// Elasticity `|d ln q / d ln v|` at which criteria (a) and (c) trip. The slip speed of a
/// track in a turn on soft soil grows about like `v^1` to `v^3` over the speeds below the
/// end of the branch (the lateral slip with the yaw rate, then the longitudinal with the
/// power); 10 is three times the steepest of that, and is reached only where the slip runs
/// away towards spin-out (docs/model.md section 9; `examples/elasticity.rs` prints the
/// curves it was chosen on).
pub const ELASTICITY_LIMIT: f64 = 10.0;

/// Relative speed step of the backward difference of the local elasticity.
pub const LOCAL_STEP: f64 = 1e-4;

/// Secant elasticity `|ln(q1/q0)| / ln(v1/v0)` over `[v0, v1]`, `v1 > v0 > 0`; `None`
/// where it is not defined (a value not finite and positive, or an empty interval).
#[must_use]
pub fn secant(v0: f64, q0: f64, v1: f64, q1: f64) -> Option<f64> {
    let ok = |x: f64| x.is_finite() && x > 0.0;
    if !(ok(v0) && ok(v1) && ok(q0) && ok(q1) && v1 > v0) {
        return None;
    }
    let e = (q1 / q0).ln().abs() / (v1 / v0).ln();
    e.is_finite().then_some(e)
}

/// A point of a search: the speed (m/s), the watched quantity there, its local elasticity
/// (`None` where it could not be evaluated), and whatever the caller carries with it (the
/// steady state).
#[derive(Clone, Debug, PartialEq)]
pub struct Point<S> {
    /// Speed, m/s.
    pub speed: f64,
    /// The watched quantity (m/s for a slip speed, m for a radius).
    pub value: f64,
    /// Local elasticity at the point.
    pub local: Option<f64>,
    /// The caller's state at the point.
    pub state: S,
}

/// Whether the step from the admissible point `lo` to `p` trips the rule at `limit`.
#[must_use]
pub fn trips<S>(lo: &Point<S>, p: &Point<S>, limit: f64) -> bool {
    p.local.is_some_and(|e| e >= limit)
        || secant(lo.speed, lo.value, p.speed, p.value).is_some_and(|e| e > limit)
}

/// Whether a point is admissible on its own: its local elasticity is below `limit` (or
/// not defined).
#[must_use]
pub fn admissible<S>(p: &Point<S>, limit: f64) -> bool {
    p.local.is_none_or(|e| e < limit)
}

/// Locates the trip in `(lo, hi]` to `resolution` (m/s): `lo` admissible and
/// [`trips`]`(lo, hi)`. `eval(v, lo, hi)` gives the point at speed `v` strictly inside the
/// bracket, or `None` when there is none (a failed solve counts as beyond the limit).
/// Returns the highest admissible point found (the limit) and the evaluations spent.
pub fn locate<S: Clone>(
    lo: Point<S>,
    hi: &Point<S>,
    limit: f64,
    resolution: f64,
    mut eval: impl FnMut(f64, &Point<S>, &Point<S>) -> Option<Point<S>>,
) -> (Point<S>, usize) {
    let mut lo = lo;
    // The upper end: a point, or only a speed where evaluation failed.
    let mut hi_point = Some(hi.clone());
    let mut hi_speed = hi.speed;
    let mut n = 0;
    // Which end moved in the last two steps: a secant step that keeps moving the same end
    // converges slowly on a curved `E`, so the next step is a bisection (Illinois' idea).
    let (mut last_end, mut run): (Option<bool>, usize) = (None, 0);
    while hi_speed - lo.speed > resolution && n < 80 {
        let width = hi_speed - lo.speed;
        // Secant rule on `E - limit` while the local elasticity brackets the limit.
        let secant_mid = match (&hi_point, lo.local) {
            _ if run >= 2 => None,
            (Some(h), Some(el)) => h
                .local
                .filter(|eh| eh.is_finite() && *eh >= limit && el < limit)
                .map(|eh| {
                    let s = lo.speed + width * (limit - el) / (eh - el);
                    s.clamp(lo.speed + 0.05 * width, hi_speed - 0.05 * width)
                }),
            _ => None,
        };
        let mid = secant_mid.unwrap_or(lo.speed + 0.5 * width);
        n += 1;
        let Some(p) = eval(mid, &lo, hi_point.as_ref().unwrap_or(hi)) else {
            hi_point = None;
            hi_speed = mid;
            (last_end, run) = (None, 0);
            continue;
        };
        let moved_lo = admissible(&p, limit) && !trips(&lo, &p, limit);
        (last_end, run) = match (secant_mid, last_end) {
            (None, _) => (None, 0),
            (Some(_), Some(e)) if e == moved_lo => (last_end, run + 1),
            (Some(_), _) => (Some(moved_lo), 1),
        };
        if moved_lo {
            lo = p;
        } else {
            hi_speed = p.speed;
            hi_point = Some(p);
        }
    }
    (lo, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point of `q` at `v` with its backward-difference local elasticity.
    fn point(q: &impl Fn(f64) -> f64, v: f64) -> Point<()> {
        let back = v * (1.0 - LOCAL_STEP);
        Point {
            speed: v,
            value: q(v),
            local: secant(back, q(back), v, q(v)),
            state: (),
        }
    }

    /// A search of `q` from 1 m/s in steps of `step` to 40 m/s: the located trip, if any.
    fn search(q: &impl Fn(f64) -> f64, step: f64) -> Option<f64> {
        let mut lo = point(q, 1.0);
        assert!(admissible(&lo, ELASTICITY_LIMIT), "start trips");
        while lo.speed < 40.0 {
            let p = point(q, lo.speed + step);
            if !admissible(&p, ELASTICITY_LIMIT) || trips(&lo, &p, ELASTICITY_LIMIT) {
                let (at, n) = locate(lo, &p, ELASTICITY_LIMIT, 1e-4, |v, _, _| Some(point(q, v)));
                assert!(n < 80);
                return Some(at.speed);
            }
            lo = p;
        }
        None
    }

    #[test]
    fn power_laws_have_their_exponent() {
        for k in [0.5, 1.0, 2.0, 3.0] {
            let e = secant(2.0, 2f64.powf(k), 7.0, 7f64.powf(k)).expect("defined");
            assert!((e - k).abs() < 1e-12, "{k}: {e}");
            let p = point(&|v: f64| 3.0 * v.powf(k), 5.0);
            assert!((p.local.expect("defined") - k).abs() < 1e-9);
        }
        assert!(secant(1.0, 0.0, 2.0, 1.0).is_none());
        assert!(secant(2.0, 1.0, 2.0, 1.0).is_none());
    }

    #[test]
    fn smooth_curves_never_trip() {
        // A quadratic, an exponential approach to a plateau, a nearly flat curve that
        // bends gently (the radius at a fixed ratio: the old rule's false alarm), a decay.
        let curves: [(&str, &dyn Fn(f64) -> f64); 5] = [
            ("quadratic", &|v| 0.02 + 0.01 * v * v),
            ("exponential approach", &|v| 2.0 * (1.0 - (-v / 4.0).exp())),
            ("flat then bending", &|v| 12.38 - 1e-4 * v * v),
            ("cubic", &|v| 1e-3 * v * v * v),
            ("decay", &|v| 1.0 + 5.0 * (-v / 3.0).exp()),
        ];
        for (name, q) in curves {
            for step in [0.5, 0.25, 0.1] {
                assert_eq!(search(&q, step), None, "{name}, step {step}");
            }
        }
    }

    #[test]
    fn a_jump_trips_between_two_steps_wherever_the_steps_fall() {
        // A discontinuity at 6.3 m/s (slip speed ten times larger beyond it).
        let jump = |v: f64| if v < 6.3 { 0.1 * v } else { 1.0 * v };
        for step in [0.5, 0.25, 0.1, 0.3] {
            let at = search(&jump, step).expect("trips");
            assert!((at - 6.3).abs() < 2e-4, "step {step}: {at}");
        }
        // A steep but continuous rise (a tanh front 0.05 m/s wide) at 7.77 m/s.
        let front = |v: f64| 0.1 * v + 2.0 * (1.0 + ((v - 7.77) / 0.05).tanh());
        let at: Vec<f64> = [0.5, 0.25, 0.1]
            .iter()
            .map(|&s| search(&front, s).expect("trips"))
            .collect();
        for a in &at {
            assert!(*a > 7.5 && *a < 7.77, "{at:?}");
            // Located at the crossing of E = limit, not at a step point.
            assert!((a - at[0]).abs() < 2e-4, "{at:?}");
        }
    }

    #[test]
    fn the_approach_to_a_fold_trips_at_the_same_speed_for_every_step() {
        // q = 1 + sqrt-like run-away near a fold at 9.0 m/s: q = 1 / sqrt(9 - v).
        let fold = |v: f64| 1.0 / (9.0 - v).max(1e-12).sqrt();
        let at: Vec<f64> = [0.5, 0.25, 0.1]
            .iter()
            .map(|&s| search(&fold, s).expect("trips"))
            .collect();
        // E = v / (2 (9 - v)) = 10 at v = 180/21.
        let exact = 180.0 / 21.0;
        for a in &at {
            assert!((a - exact).abs() < 1e-3, "{at:?} against {exact}");
        }
    }

    #[test]
    fn a_failed_evaluation_counts_as_beyond() {
        let q = |v: f64| v;
        let lo = point(&q, 1.0);
        let hi = Point {
            speed: 2.0,
            value: 100.0,
            local: None,
            state: (),
        };
        let (at, _) = locate(lo, &hi, ELASTICITY_LIMIT, 1e-4, |v, _, _| {
            (v < 1.3).then(|| point(&q, v))
        });
        assert!(at.speed < 1.3 && at.speed > 1.3 - 2e-4, "{}", at.speed);
    }
}
