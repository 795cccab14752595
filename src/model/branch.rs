//! Following one branch of steady states along a parameter (speed along a radius, steering
//! ratio at a speed): the points a sweep asks for, on the branch it started on, and where
//! that branch ends.
//!
//! Each requested parameter is first reached by a natural predictor–corrector step (secant
//! predictor from the last two points, Newton at the new parameter, no fallbacks). A step
//! that fails, or whose state jumped (far from its prediction, or failing the branch test
//! of [`validity::on_branch`]), is redone by pseudo-arclength continuation
//! ([`continuation`]) from the last good point, which passes folds instead of jumping over
//! them; the requested point is then corrected from the branch between the two
//! continuation points that bracket it. A fold before the requested parameter ends the
//! branch there: beyond it there is no steady turn on this branch (for a speed sweep, the
//! spin-out limit).

use super::continuation::{self, Advance, Settings};
use super::steady::{self, DriveFamily, Steady, SteadyDrive};
use super::{Model, validity};

/// Newton iterations of a natural step (a good prediction converges in 2-4).
const NATURAL_ITER: usize = 12;
/// Continuation steps before the follower gives up on reaching a parameter.
const MAX_ARC_STEPS: usize = 400;

/// Where a followed branch ends.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchEnd {
    /// The parameter where it ends (the fold's, within the tolerance), SI.
    pub parameter: f64,
    /// The steady state there.
    pub state: Steady,
    /// Whether the end is a located fold (otherwise the continuation could not proceed).
    pub fold: bool,
}

/// What [`Follower::to`] reached.
#[derive(Clone, Debug, PartialEq)]
pub enum Next {
    /// The steady state at the requested parameter, on the branch.
    Reached(Steady),
    /// The branch ends before the requested parameter.
    Ended(BranchEnd),
}

/// Follows one branch of `drive_at(p)` towards rising `p`.
pub struct Follower<'a, D: Fn(f64) -> SteadyDrive> {
    family: DriveFamily<'a, D>,
    set: Settings<5>,
    p_tol: f64,
    last: (f64, [f64; 5]),
    last_state: Steady,
    before: Option<(f64, [f64; 5])>,
    ended: Option<BranchEnd>,
    /// Steady solves and continuation steps spent so far.
    pub solves: usize,
}

fn dist(a: &[f64; 5], b: &[f64; 5]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

impl<'a, D: Fn(f64) -> SteadyDrive> Follower<'a, D> {
    /// A follower from the steady state `first` at `p0`. `scale` is the parameter's
    /// typical step (the sweep's step), `p_tol` the tolerance to which a fold's parameter
    /// is located.
    pub fn new(
        model: &'a Model,
        drive_at: D,
        p0: f64,
        first: &Steady,
        scale: f64,
        p_tol: f64,
    ) -> Self {
        let drive = drive_at(p0);
        let z = steady::unknowns_from(model, &drive, &first.solution);
        let set = Settings {
            scale,
            ds: 1.0,
            ds_min: 1e-3,
            ds_max: 1.0,
            tol: steady::TOLERANCE,
            max_iter: 8,
            max_step: steady::max_step(&drive),
        };
        Self {
            family: DriveFamily { model, drive_at },
            set,
            p_tol,
            last: (p0, z),
            last_state: first.clone(),
            before: None,
            ended: None,
            solves: 0,
        }
    }

    fn accept(&mut self, p: f64, st: &Steady) {
        let drive = (self.family.drive_at)(p);
        let z = steady::unknowns_from(self.family.model, &drive, &st.solution);
        self.before = Some(self.last);
        self.last = (p, z);
        self.last_state = st.clone();
    }

    /// A natural step to `p` from the prediction `z0`, accepted only on the branch and near
    /// the prediction (`reach`, the largest change of an unknown allowed).
    fn natural(&mut self, p: f64, z0: [f64; 5], reach: f64) -> Option<Steady> {
        let model = self.family.model;
        self.solves += 1;
        let drive = (self.family.drive_at)(p);
        let st = steady::solve_near(model, &drive, z0, NATURAL_ITER)?;
        let z = steady::unknowns_from(model, &drive, &st.solution);
        (validity::on_branch(model, &st.solution) && dist(&z, &z0) <= reach).then_some(st)
    }

    /// The steady state at `p` (above the last one) on the branch, or where the branch ends.
    pub fn to(&mut self, p: f64) -> Next {
        if let Some(end) = &self.ended {
            return Next::Ended(end.clone());
        }
        let (p1, z1) = self.last;
        let (pred, reach) = match self.before {
            Some((p0, z0)) if p1 > p0 => {
                let k = (p - p1) / (p1 - p0);
                let pred: [f64; 5] = std::array::from_fn(|i| z1[i] + k * (z1[i] - z0[i]));
                (pred, 0.75 + 2.0 * k.abs() * dist(&z1, &z0))
            }
            _ => (z1, 1.0),
        };
        if let Some(st) = self.natural(p, pred, reach) {
            self.accept(p, &st);
            return Next::Reached(st);
        }
        match self.arclength(p) {
            Next::Ended(end) if !end.fold => self.full_solve(p).unwrap_or(Next::Ended(end)),
            next => next,
        }
    }

    /// Where the continuation could not proceed (the paper's tension rule jumps where the
    /// inner track's slip changes sign, for example): the full steady solver from the last
    /// state, accepted only on the branch test and near it.
    fn full_solve(&mut self, p: f64) -> Option<Next> {
        let model = self.family.model;
        let drive = (self.family.drive_at)(p);
        self.solves += 1;
        let st = steady::solve(model, &drive, Some(&self.last_state.solution)).ok()?;
        let z = steady::unknowns_from(model, &drive, &st.solution);
        let near = dist(&z, &self.last.1) <= 2.0;
        (near && validity::on_branch(model, &st.solution)).then(|| {
            self.ended = None;
            self.accept(p, &st);
            Next::Reached(st)
        })
    }

    fn end_at(&mut self, p: f64, z: [f64; 5], residual: f64, fold: bool) -> Next {
        let model = self.family.model;
        let drive = (self.family.drive_at)(p);
        let state = steady::steady_at(model, &drive, z, residual, 0);
        let end = BranchEnd {
            parameter: p,
            state,
            fold,
        };
        self.ended = Some(end.clone());
        Next::Ended(end)
    }

    /// Pseudo-arclength from the last point until the branch passes `p` or ends.
    fn arclength(&mut self, p: f64) -> Next {
        let (p1, z1) = self.last;
        let towards = self.before.map(|(p0, z0)| {
            let tz: [f64; 5] = std::array::from_fn(|i| z1[i] - z0[i]);
            (tz, (p1 - p0) / self.set.scale)
        });
        let Some(mut a) = continuation::start(
            &self.family,
            &self.set,
            z1,
            p1,
            towards.as_ref().map(|(tz, tp)| (tz, *tp)),
        ) else {
            return self.end_at(p1, z1, 0.0, false);
        };
        if a.tp <= 0.0 {
            // The last point is at (or past) a fold already.
            return self.end_at(p1, z1, a.residual, true);
        }
        let mut ds = self.set.ds;
        for _ in 0..MAX_ARC_STEPS {
            let (next, n) = continuation::advance(&self.family, &self.set, &a, &mut ds, self.p_tol);
            self.solves += n;
            match next {
                Advance::Point(b) if b.p >= p => {
                    let k = (p - a.p) / (b.p - a.p);
                    let z0: [f64; 5] = std::array::from_fn(|i| a.z[i] + k * (b.z[i] - a.z[i]));
                    let reach = 0.5 + dist(&a.z, &b.z);
                    let st = self
                        .natural(p, z0, reach)
                        .or_else(|| self.natural(p, b.z, reach));
                    if let Some(st) = st {
                        self.last = (a.p, a.z);
                        self.accept(p, &st);
                        return Next::Reached(st);
                    }
                    return self.end_at(b.p, b.z, b.residual, false);
                }
                Advance::Point(b) => a = b,
                Advance::Fold(f) if f.p > p && p > a.p => {
                    // The requested point lies before the fold: correct it from the branch
                    // between the last point and the fold (the fold is found again on the
                    // way to the next point).
                    let k = (p - a.p) / (f.p - a.p);
                    let z0: [f64; 5] = std::array::from_fn(|i| a.z[i] + k * (f.z[i] - a.z[i]));
                    let reach = 0.5 + dist(&a.z, &f.z);
                    if let Some(st) = self.natural(p, z0, reach) {
                        self.last = (a.p, a.z);
                        self.accept(p, &st);
                        return Next::Reached(st);
                    }
                    return self.end_at(f.p, f.z, f.residual, true);
                }
                Advance::Fold(f) => return self.end_at(f.p, f.z, f.residual, true),
                Advance::End => return self.end_at(a.p, a.z, a.residual, false),
            }
        }
        self.end_at(a.p, a.z, a.residual, false)
    }
}
