//! Steady turns (docs/model.md section 9): `dv/dt = 0`, `dr/dt = 0`, so `a_x = -r v_y`,
//! `a_y = r v_x`, solved for three ways of driving.
//!
//! The unknowns are always the two longitudinal slips `w_x,j`, one more kinematic unknown
//! (`v_y`, or the side-slip angle `alpha`), and the two track tensions (the tension relief
//! makes the normal stress depend on them, A10–A24). The slips enter through
//! `w_x,j = s sinh(q_j)` with `s = 10 w_eps`: near zero slip the forces change by
//! `tau_M`-sized amounts over slips of order `w_eps`, far from it over slips of order
//! `|r| L`; in `q` both are of order one, so damped Newton from the no-slip kinematic
//! guess (`q = 0`) converges in a handful of iterations.

use super::forces::{self, Inputs};
use super::newton::{self, NewtonReport};
use super::{Model, Real, Side, Solution, Turn, validity};
use crate::units::{Dimension, System};

/// Scaled residual (force / W, moment / (W L)) below which a steady state is converged.
pub const TOLERANCE: f64 = 1e-10;
const MAX_ITER: usize = 60;
/// Work budget of one steady solve: Newton iterations over every start, the retry and the
/// homotopy together. The homotopy stops short of it (keeping one attempt's worth for its
/// last try), so [`Steady::iterations`] never exceeds it; a solve that needs more reports
/// no steady state.
pub const WORK_BUDGET: usize = 4_000;

/// How a steady turn is driven.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteadyDrive {
    /// Both track speeds given, m/s; unknowns `(v_x, v_y, r)`.
    Tracks {
        /// Left track speed, m/s.
        left: f64,
        /// Right track speed, m/s.
        right: f64,
    },
    /// Turning radius of the CG, speed and direction given (the paper's steady-state runs);
    /// unknowns `(V_outer, V_inner, alpha)`.
    Radius {
        /// Radius of the CG path, m.
        radius: f64,
        /// Speed of the CG, m/s.
        speed: f64,
        /// Direction of the turn.
        turn: Turn,
    },
    /// Steering ratio `epsilon = V_outer / V_inner`, speed and direction given; unknowns
    /// `(V_inner, alpha, r)`.
    Ratio {
        /// Steering ratio, >= 1.
        ratio: f64,
        /// Speed of the CG, m/s.
        speed: f64,
        /// Direction of the turn.
        turn: Turn,
    },
}

/// A drive that cannot be solved for.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}", self.text_in(System::Si))]
pub struct DriveError {
    /// Its key in a scene's `[drive]` (`drive.left`, `drive.radius`).
    pub key: &'static str,
    /// The parameter, in words.
    pub parameter: &'static str,
    /// Its value (SI).
    pub value: f64,
    /// Its dimension (speed, length, none for a ratio).
    pub dimension: Dimension,
    /// The valid range, SI.
    pub requirement: &'static str,
    /// The valid range in US units.
    pub requirement_us: &'static str,
}

impl DriveError {
    /// The message with its value and range in `u`'s units ("left track speed = 1e+06
    /// ft/s is out of range: must be finite, |V| <= 328 ft/s"); `Display` is `text_in(Si)`.
    #[must_use]
    pub fn text_in(&self, u: System) -> String {
        let v = crate::units::tidy_number(u.value(self.value, self.dimension));
        let unit = match u.unit(self.dimension) {
            "" => String::new(),
            unit => format!(" {unit}"),
        };
        let requirement = match u {
            System::Si => self.requirement,
            System::Us => self.requirement_us,
        };
        format!(
            "{} = {v}{unit} is out of range: {requirement}",
            self.parameter
        )
    }
}

impl SteadyDrive {
    /// Checks the driving values.
    ///
    /// # Errors
    /// The first value out of range.
    pub fn validate(&self) -> Result<(), DriveError> {
        let err = |key, parameter, value, dimension, requirement: [&'static str; 2]| {
            Err(DriveError {
                key,
                parameter,
                value,
                dimension,
                requirement: requirement[0],
                requirement_us: requirement[1],
            })
        };
        let speed_range = ["must be in (0, 100] m/s", "must be in (0, 328.1] ft/s"];
        match *self {
            Self::Tracks { left, right } => {
                for (k, p, v) in [
                    ("drive.left", "left track speed", left),
                    ("drive.right", "right track speed", right),
                ] {
                    if !v.is_finite() || v.abs() > 100.0 {
                        return err(
                            k,
                            p,
                            v,
                            Dimension::Speed,
                            [
                                "must be finite, |V| <= 100 m/s",
                                "must be finite, |V| <= 328.1 ft/s",
                            ],
                        );
                    }
                }
            }
            Self::Radius { radius, speed, .. } => {
                if !(radius.is_finite() && radius > 0.0) {
                    return err(
                        "drive.radius",
                        "radius",
                        radius,
                        Dimension::Length,
                        [
                            "must be a finite number > 0 m",
                            "must be a finite number > 0 ft",
                        ],
                    );
                }
                if !(speed.is_finite() && speed > 0.0 && speed <= 100.0) {
                    return err("drive.speed", "speed", speed, Dimension::Speed, speed_range);
                }
            }
            Self::Ratio { ratio, speed, .. } => {
                if !(ratio.is_finite() && (1.0..=1e3).contains(&ratio)) {
                    let words = "must be in [1, 1000] (outer over inner track speed; for counter-rotating tracks drive by track speeds)";
                    return err(
                        "drive.ratio",
                        "steering ratio",
                        ratio,
                        Dimension::Dimensionless,
                        [words, words],
                    );
                }
                if !(speed.is_finite() && speed > 0.0 && speed <= 100.0) {
                    return err("drive.speed", "speed", speed, Dimension::Speed, speed_range);
                }
            }
        }
        Ok(())
    }
}

/// A steady state and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Steady {
    /// What every stage computed at the steady state.
    pub solution: Solution,
    /// Whether the residual met [`TOLERANCE`].
    pub converged: bool,
    /// Newton iterations.
    pub iterations: usize,
    /// Max-norm of the scaled residual.
    pub residual: f64,
}

/// The steady solver found no solution; carries the best state it reached.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("no steady state converged: scaled residual {residual:.3e} after {iterations} iterations")]
pub struct NotConverged {
    /// The best state found (its `converged` is false).
    pub best: Box<Steady>,
    /// Its scaled residual.
    pub residual: f64,
    /// Iterations taken.
    pub iterations: usize,
}

/// Failure of a steady solve.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SteadyError {
    /// The drive is out of range.
    #[error(transparent)]
    Drive(#[from] DriveError),
    /// Newton did not converge.
    #[error(transparent)]
    NotConverged(#[from] NotConverged),
    /// A sweep's point beyond the end of the branch it follows.
    #[error(transparent)]
    BeyondBranch(#[from] BeyondBranch),
    /// The plane a run on a terrain starts on cannot be modelled (its slope out of range).
    #[error("the ground where the run starts: {0}")]
    Ground(String),
}

/// A point of a sweep beyond the end of the branch the sweep follows: no steady turn on
/// this branch (the branch folds back before it, or could not be followed).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("no steady turn on this branch: it ends at {parameter} = {end:.6} ({})", if *.fold { "a fold: the steady turn ceases to exist, spin-out" } else { "the branch could not be followed further" })]
pub struct BeyondBranch {
    /// The swept parameter's name (`"speed"` in m/s, `"steering ratio"`).
    pub parameter: &'static str,
    /// Where the branch ends (the parameter's value, SI).
    pub end: f64,
    /// Whether it ends at a located fold (otherwise the continuation failed there).
    pub fold: bool,
}

impl SteadyError {
    /// The best state when the solver ran but did not converge.
    #[must_use]
    pub fn best(&self) -> Option<&Steady> {
        match self {
            Self::NotConverged(n) => Some(&n.best),
            Self::Drive(_) | Self::BeyondBranch(_) | Self::Ground(_) => None,
        }
    }
}

fn slip_scale(model: &Model) -> f64 {
    10.0 * model.options.slip_regularisation
}

/// The longitudinal slips `w_x,j = 10 w_eps sinh(q_j)` of the unknowns, m/s.
fn slips<T: Real>(model: &Model, z: &[T; 5]) -> [T; 2] {
    let s = slip_scale(model);
    [z[0].sinh() * s, z[1].sinh() * s]
}

/// Track speeds and motion from the unknowns `z = (q_L, q_R, theta, T_L/W, T_R/W)`.
fn kinematics<T: Real>(drive: &SteadyDrive, model: &Model, z: &[T; 5]) -> ([T; 2], T, T, T) {
    let s = slip_scale(model);
    let b = model.vehicle.tread;
    let w = [z[0].sinh() * s, z[1].sinh() * s];
    match *drive {
        SteadyDrive::Tracks { left, right } => {
            let (vl, vr) = (T::cst(left), T::cst(right));
            let v_x = (vl + vr - w[0] - w[1]) * 0.5;
            let r = (w[0] - w[1] - vl + vr) / b;
            ([vl, vr], v_x, z[2], r)
        }
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => {
            let v_x = z[2].cos() * speed;
            let v_y = z[2].sin() * speed;
            let r = T::cst(turn.sign() * speed / radius);
            let v = [0, 1].map(|j| w[j] + v_x - r * (Side::of(j).sign() * 0.5 * b));
            (v, v_x, v_y, r)
        }
        SteadyDrive::Ratio { ratio, speed, turn } => {
            let v_x = z[2].cos() * speed;
            let v_y = z[2].sin() * speed;
            let o = turn.outer();
            let i = 1 - o;
            let r = (w[o] + v_x - (w[i] + v_x) * ratio)
                / (0.5 * b * (Side::of(o).sign() - ratio * Side::of(i).sign()));
            let v = [0, 1].map(|j| w[j] + v_x - r * (Side::of(j).sign() * 0.5 * b));
            (v, v_x, v_y, r)
        }
    }
}

/// Scaled residuals of the steady equations of motion and of the tension fixed point.
fn residual<T: Real>(drive: &SteadyDrive, model: &Model, z: &[T; 5]) -> [T; 5] {
    let (speed, v_x, v_y, r) = kinematics(drive, model, z);
    let weight = model.vehicle.weight;
    let inp = Inputs {
        speed,
        v_x,
        v_y,
        r,
        accel: (-(r * v_y), r * v_x),
        psi: T::cst(0.0),
        tension: [z[3] * weight, z[4] * weight],
        slip: Some(slips(model, z)),
        at: None,
    };
    // Jacobians (dual numbers) with the coarser rule: Newton needs them close, not exact.
    let rule = if T::carries_derivatives() {
        forces::Rule::Jacobian
    } else {
        forces::Rule::Fine
    };
    let res = forces::evaluate_with(model, &inp, None, rule);
    let m = model.mass;
    [
        (res.force_x - inp.accel.0 * m) / weight,
        (res.force_y - inp.accel.1 * m) / weight,
        res.moment_z / (weight * model.vehicle.contact_length),
        z[3] - res.tracks[0].traction / weight,
        z[4] - res.tracks[1].traction / weight,
    ]
}

/// The unknowns `(q_L, q_R, theta, T_L/W, T_R/W)` of `drive` that reproduce a previous
/// solution (for continuation): `w_x,j = 10 w_eps sinh(q_j)`, `theta` is `v_y` (m/s) for a
/// track-speed drive and the side-slip angle (rad) otherwise.
#[must_use]
pub fn unknowns_from(model: &Model, drive: &SteadyDrive, sol: &Solution) -> [f64; 5] {
    let s = slip_scale(model);
    let theta = match drive {
        SteadyDrive::Tracks { .. } => sol.velocity[1],
        _ => sol.side_slip(),
    };
    let w = model.vehicle.weight;
    [
        (sol.tracks[0].slip_long / s).asinh(),
        (sol.tracks[1].slip_long / s).asinh(),
        theta,
        sol.tracks[0].tension / w,
        sol.tracks[1].tension / w,
    ]
}

/// Solves for the steady state of `drive`, from the no-slip kinematic guess or, for
/// continuation along a sweep, from a previous solution `start` (of any drive).
///
/// Where the physics is symmetric (level ground) the answer is unique by construction:
/// a left turn (or a faster right track) is solved as its mirror image and mirrored back,
/// so mirror pairs mirror each other to rounding; equal track speeds are solved first on the
/// symmetric subspace (`r = 0`, `v_y = 0`, equal slips and tensions), so they run straight
/// under every tension rule.
///
/// A solve from scratch whose converged state fails the branch test
/// ([`validity::on_branch`]: CG speed within `2 max|V_j| + 1 m/s`, hull ICR within two
/// contact lengths) is retried once from the no-slip kinematic guess with shorter Newton
/// steps; if that fails too, the state found is returned flagged
/// [`Warning::OffBranch`](super::Warning::OffBranch). Power over the available is a flag,
/// never a reason to retry.
///
/// # Errors
/// [`SteadyError::Drive`] for values out of range; [`SteadyError::NotConverged`] with the
/// best state when Newton fails (never a NaN state).
pub fn solve(
    model: &Model,
    drive: &SteadyDrive,
    start: Option<&Solution>,
) -> Result<Steady, SteadyError> {
    drive.validate()?;
    let start_z = start
        .map(|sol| unknowns_from(model, drive, sol))
        .filter(|z| z.iter().all(|v| v.is_finite()));
    let level = model.ground.slope == 0.0;
    // A split soil is not its own mirror image: solved as given.
    let mirrored = level && !model.split_soil() && needs_mirror(drive);
    let (canonical, start_z) = if mirrored {
        (mirror_drive(drive), start_z.map(mirror_z))
    } else {
        (*drive, start_z)
    };
    // The symmetric subspace of equal track speeds holds on level ground with one soil.
    let found = solve_unknowns(model, &canonical, start_z, level && !model.split_soil());
    let (rep, mut steady) = verified(model, drive, &canonical, mirrored, &found, MAX_ITER);
    if rep.converged && !validity::on_branch(model, &steady.solution) {
        steady.solution.warnings.push(super::Warning::OffBranch);
    }
    if rep.converged {
        Ok(steady)
    } else {
        Err(NotConverged {
            residual: rep.residual,
            iterations: steady.iterations,
            best: Box::new(steady),
        }
        .into())
    }
}

/// The steady state of `drive` at what [`solve_unknowns`] found for `canonical` (`drive`
/// itself, or its mirror image when `mirrored`), with the residual of that very evaluation.
///
/// Newton skips the evaluation that would only confirm a convergence it can predict from
/// its last contraction ([`newton::newton_system_predicted`]); the evaluation that makes
/// the solution is that confirmation: its residual is computed from the solution's own
/// resultants ([`solution_residual`]), and if it misses [`TOLERANCE`] Newton resumes from
/// there with its last Jacobian, without predicting (on a grid of 3 200 drives, 7 % of the
/// predictions missed, by up to 20 times the tolerance).
fn verified(
    model: &Model,
    drive: &SteadyDrive,
    canonical: &SteadyDrive,
    mirrored: bool,
    found: &Found,
    max_iter: usize,
) -> (NewtonReport<5>, Steady) {
    let mut rep = found.rep;
    let mut iterations = found.iterations;
    let mut resumed = false;
    loop {
        let z = if mirrored { mirror_z(rep.x) } else { rep.x };
        let mut steady = finish(model, drive, &NewtonReport { x: z, ..rep }, iterations);
        if rep.converged {
            let r = solution_residual(model, &z, &steady.solution);
            if r > TOLERANCE && !resumed {
                let again = newton::newton_system_with(
                    &SteadySystem {
                        drive: canonical,
                        model,
                    },
                    rep.x,
                    Some(rep.jacobian),
                    max_step(canonical),
                    TOLERANCE,
                    max_iter,
                );
                iterations += again.iterations;
                rep = again;
                resumed = true;
                continue;
            }
            if !resumed {
                rep.residual = r;
                rep.converged = r <= TOLERANCE;
                steady.residual = r;
                steady.converged = rep.converged;
            }
        }
        return (NewtonReport { x: z, ..rep }, steady);
    }
}

/// The scaled residual (max-norm) of the steady equations at the unknowns `z`, from the
/// solution evaluated there: the same arithmetic as [`residual`] in `f64`.
fn solution_residual(model: &Model, z: &[f64; 5], sol: &Solution) -> f64 {
    let weight = model.vehicle.weight;
    let m = model.mass;
    let [t0, t1] = &sol.tracks;
    let g = sol.slope_gravity;
    let force_x =
        t0.tension + t1.tension - t0.rolling_resistance - t1.rolling_resistance + g[0] * weight;
    let force_y = t0.lateral_force + t1.lateral_force + g[1] * weight;
    let moment_z = t0.moment
        + t1.moment
        + (t0.rolling_resistance - t1.rolling_resistance) * (0.5 * model.vehicle.tread);
    let e = [
        (force_x - sol.acceleration[0] * m) / weight,
        (force_y - sol.acceleration[1] * m) / weight,
        moment_z / (weight * model.vehicle.contact_length),
        z[3] - t0.tension / weight,
        z[4] - t1.tension / weight,
    ];
    e.iter().fold(0.0, |acc: f64, v| {
        if v.is_finite() {
            acc.max(v.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Whether `drive` is solved as its mirror image on level ground: a left turn, or a right
/// track faster than the left.
fn needs_mirror(drive: &SteadyDrive) -> bool {
    match *drive {
        SteadyDrive::Tracks { left, right } => right > left,
        SteadyDrive::Radius { turn, .. } | SteadyDrive::Ratio { turn, .. } => turn == Turn::Left,
    }
}

/// The mirror image of a drive (left and right exchanged).
fn mirror_drive(drive: &SteadyDrive) -> SteadyDrive {
    let flip = |t: Turn| match t {
        Turn::Left => Turn::Right,
        Turn::Right => Turn::Left,
    };
    match *drive {
        SteadyDrive::Tracks { left, right } => SteadyDrive::Tracks {
            left: right,
            right: left,
        },
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => SteadyDrive::Radius {
            radius,
            speed,
            turn: flip(turn),
        },
        SteadyDrive::Ratio { ratio, speed, turn } => SteadyDrive::Ratio {
            ratio,
            speed,
            turn: flip(turn),
        },
    }
}

/// The unknowns of the mirror image: slips and tensions exchanged, `v_y` (or `alpha`)
/// negated.
fn mirror_z(z: [f64; 5]) -> [f64; 5] {
    [z[1], z[0], -z[2], z[4], z[3]]
}

/// What [`solve_unknowns`] found.
struct Found {
    rep: NewtonReport<5>,
    iterations: usize,
}

/// The steady unknowns of `drive`: the symmetric subspace first for equal track speeds on
/// level ground; then continuation from `start`, the turning guess and the kinematic guess;
/// the branch test and its one retry for a solve from scratch; the homotopy last.
fn solve_unknowns(
    model: &Model,
    drive: &SteadyDrive,
    start: Option<[f64; 5]>,
    level: bool,
) -> Found {
    let mut total = 0;
    let mut symmetric = None;
    if level
        && let SteadyDrive::Tracks { left, right } = *drive
        && left == right
    {
        let (rep, n) = straight(model, drive);
        total += n;
        if rep.converged && branch_ok(model, drive, &rep.x) {
            return Found {
                rep,
                iterations: total,
            };
        }
        // Off the branch test: look further, but keep the symmetric state if nothing better.
        symmetric = rep.converged.then_some(rep);
    }
    let scratch = start.is_none();
    let mut tries: Vec<[f64; 5]> = Vec::with_capacity(3);
    tries.extend(start);
    tries.push(turning_guess(model, drive));
    tries.push([0.0; 5]);
    let step = max_step(drive);
    let (mut rep, n) = attempt(model, drive, &tries, step);
    total += n;
    if rep.converged && scratch && !branch_ok(model, drive, &rep.x) {
        // Retry once nearer the kinematic guess: from no slip, with shorter steps.
        let short = step.map(|s| 0.25 * s);
        let (again, n) = attempt(model, drive, &[[0.0; 5]], short);
        total += n;
        if again.converged && branch_ok(model, drive, &again.x) {
            rep = again;
        }
    }
    if !rep.converged {
        // Homotopy from an easy drive (straight running, low speed, ratio 1) to this one.
        let (h, n) = homotopy(model, drive, WORK_BUDGET.saturating_sub(total));
        total += n;
        if h.converged || h.residual < rep.residual {
            rep = h;
        }
    }
    if let Some(sym) = symmetric
        && !(rep.converged && branch_ok(model, drive, &rep.x))
    {
        rep = sym;
    }
    Found {
        rep,
        iterations: total,
    }
}

/// The branch test of [`validity::on_branch`] on the unknowns, without a force evaluation.
fn branch_ok(model: &Model, drive: &SteadyDrive, z: &[f64; 5]) -> bool {
    let (speed, v_x, v_y, r) = kinematics(drive, model, z);
    let radius = v_x.hypot(v_y) / r.abs();
    let icr_x = (r.abs() >= super::slip::STRAIGHT_YAW_RATE
        && !validity::is_straight(model, Some(radius)))
    .then(|| model.vehicle.cg_offset - v_y / r);
    validity::within_branch(model, speed, [v_x, v_y], r, icr_x)
}

/// Straight running at equal track speeds on the symmetric subspace: unknowns the common
/// slip `q` and tension `T/W`, equations the longitudinal force and the tension fixed point
/// (the lateral force and the yaw moment vanish by symmetry). The full unknowns and their
/// full scaled residual.
fn straight(model: &Model, drive: &SteadyDrive) -> (NewtonReport<5>, usize) {
    struct Straight<'a> {
        drive: &'a SteadyDrive,
        model: &'a Model,
    }
    impl newton::System<2> for Straight<'_> {
        fn eval<T: Real>(&self, x: &[T; 2]) -> [T; 2] {
            let zero = T::cst(0.0);
            let e = residual(self.drive, self.model, &[x[0], x[0], zero, x[1], x[1]]);
            [e[0], e[3]]
        }
        fn dual_values_exact(&self) -> bool {
            false
        }
    }
    let guess = [0.0, 0.5 * model.vehicle.rolling_resistance];
    let step = max_step(drive);
    let rep = newton::newton_system(
        &Straight { drive, model },
        guess,
        [step[0], step[3]],
        TOLERANCE,
        MAX_ITER,
    );
    let z = [rep.x[0], rep.x[0], 0.0, rep.x[1], rep.x[1]];
    let full: [f64; 5] = residual(drive, model, &z);
    let r = full.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let r = if r.is_finite() { r } else { f64::INFINITY };
    (
        NewtonReport {
            x: z,
            residual: r,
            iterations: rep.iterations,
            converged: rep.converged && r <= TOLERANCE,
            jacobian: [[0.0; 5]; 5],
        },
        rep.iterations,
    )
}

/// A first guess for a turn, from the rigid-plastic picture of docs/model.md check 3 with a
/// friction coefficient `mu = tau / sigma` of the soil at the mean ground pressure:
/// - the faster track slips forward and the slower one back, each by a tenth of the
///   difference of the track speeds (the track ICR offsets `|xi|` come out near 0.1);
/// - the hull ICR sits ahead of the CG by `p L = a_y L / (2 mu g)` (lateral equilibrium
///   with uniform friction and small ICR offsets);
/// - the tensions share the rolling resistance and balance Steeds' moment of lateral
///   resistance `mu W L / 4` over the tread.
fn turning_guess(model: &Model, drive: &SteadyDrive) -> [f64; 5] {
    let s = slip_scale(model);
    let veh = &model.vehicle;
    let b = veh.tread;
    let (faster_left, dv) = match *drive {
        SteadyDrive::Tracks { left, right } => (left >= right, (left - right).abs()),
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => (turn == Turn::Right, speed * b / radius),
        SteadyDrive::Ratio { ratio, speed, turn } => (
            turn == Turn::Right,
            2.0 * speed * (ratio - 1.0) / (ratio + 1.0),
        ),
    };
    // Friction coefficient at the mean pressure, fast shearing, large displacement, of
    // each track's soil, and their mean.
    let sigma = veh.weight / (2.0 * veh.track_width * veh.contact_length);
    let mu_of = model
        .soil_of
        .each_ref()
        .map(|s| (super::soil::strength(s, sigma, 1.0) / sigma).max(0.05));
    let mu = 0.5 * (mu_of[0] + mu_of[1]);
    // Each track slips a tenth of the speed difference, more on a weaker soil (a split
    // soil: for the same share of the thrust the softer track needs more slip).
    let q = |j: usize| (0.1 * dv * mu / mu_of[j] / s).asinh();
    let (ql, qr) = if faster_left {
        (q(0), -q(1))
    } else {
        (-q(0), q(1))
    };
    let mut z = [ql, qr, 0.0, 0.0, 0.0];
    let rolling = 0.5 * veh.rolling_resistance;
    let steeds = if dv > 0.0 {
        mu * veh.contact_length / (4.0 * b)
    } else {
        0.0
    };
    let (faster, slower) = if faster_left { (3, 4) } else { (4, 3) };
    z[faster] = rolling + steeds;
    z[slower] = rolling - steeds;
    // Hull ICR from the kinematics of the guess.
    let (_, v_x, _, r) = kinematics(drive, model, &z);
    // The ICR moves ahead of the CG whichever way the vehicle turns (behind it when
    // reversing).
    let lateral = (r * v_x).abs() * v_x.signum();
    let x_i = lateral * veh.contact_length / (2.0 * mu * model.options.gravity);
    let x_i = x_i.clamp(-0.45 * veh.contact_length, 0.45 * veh.contact_length);
    let guess_vy = -r * x_i;
    z[2] = match drive {
        SteadyDrive::Tracks { .. } => guess_vy,
        _ => (guess_vy).atan2(v_x.abs().max(1e-9)),
    };
    z
}

/// Largest change of each unknown in one Newton step.
#[must_use]
pub fn max_step(drive: &SteadyDrive) -> [f64; 5] {
    let theta_step = match drive {
        SteadyDrive::Tracks { left, right } => 0.25 * (left.abs().max(right.abs()) + 0.1),
        _ => 0.2,
    };
    [2.0, 2.0, theta_step, 0.5, 0.5]
}

/// Newton from each start in turn until one converges; the best report and the total
/// iterations.
fn attempt(
    model: &Model,
    drive: &SteadyDrive,
    starts: &[[f64; 5]],
    step: [f64; 5],
) -> (NewtonReport<5>, usize) {
    let mut best: Option<NewtonReport<5>> = None;
    let mut total = 0;
    for z0 in starts {
        // A predicted convergence is confirmed by the caller ([`verified`]).
        let rep = newton::newton_system_far(
            &SteadySystem { drive, model },
            *z0,
            step,
            TOLERANCE,
            MAX_ITER,
        );
        total += rep.iterations;
        let converged = rep.converged;
        if best.is_none_or(|b| rep.residual < b.residual) {
            best = Some(rep);
        }
        if converged {
            break;
        }
    }
    let fallback = NewtonReport {
        x: [0.0; 5],
        residual: f64::INFINITY,
        iterations: 0,
        converged: false,
        jacobian: [[0.0; 5]; 5],
    };
    (best.unwrap_or(fallback), total)
}

/// Newton from `z0` alone (no other start, no homotopy) for at most `max_iter` iterations:
/// the converged steady state, or `None`. For continuation, where a failure is cheap and
/// the caller knows what to do next.
#[must_use]
pub fn solve_near(
    model: &Model,
    drive: &SteadyDrive,
    z0: [f64; 5],
    max_iter: usize,
) -> Option<Steady> {
    if drive.validate().is_err() || !z0.iter().all(|v| v.is_finite()) {
        return None;
    }
    let rep = newton::newton_system_predicted(
        &SteadySystem { drive, model },
        z0,
        None,
        max_step(drive),
        TOLERANCE,
        max_iter,
    );
    let iterations = rep.iterations;
    let (rep, steady) = verified(
        model,
        drive,
        drive,
        false,
        &Found { rep, iterations },
        max_iter,
    );
    rep.converged.then_some(steady)
}

/// The steady state at converged unknowns `z` of `drive` (from a continuation), with its
/// residual and the iterations spent.
#[must_use]
pub fn steady_at(
    model: &Model,
    drive: &SteadyDrive,
    z: [f64; 5],
    residual: f64,
    iterations: usize,
) -> Steady {
    let rep = NewtonReport {
        x: z,
        residual,
        iterations,
        converged: residual <= TOLERANCE,
        jacobian: [[0.0; 5]; 5],
    };
    finish(model, drive, &rep, iterations)
}

/// The steady equations of a one-parameter family of drives `drive_at(p)` (speed along a
/// radius, steering ratio at a speed, ...), for [`continuation`](super::continuation).
pub struct DriveFamily<'a, D: Fn(f64) -> SteadyDrive> {
    /// The model.
    pub model: &'a Model,
    /// The drive at parameter `p`.
    pub drive_at: D,
}

impl<D: Fn(f64) -> SteadyDrive> super::continuation::Family<5> for DriveFamily<'_, D> {
    fn residual<T: Real>(&self, z: &[T; 5], p: f64) -> [T; 5] {
        residual(&(self.drive_at)(p), self.model, z)
    }
}

struct SteadySystem<'a> {
    drive: &'a SteadyDrive,
    model: &'a Model,
}

impl newton::System<5> for SteadySystem<'_> {
    fn eval<T: Real>(&self, x: &[T; 5]) -> [T; 5] {
        residual(self.drive, self.model, x)
    }
    fn dual_values_exact(&self) -> bool {
        false
    }
}

/// The drive a fraction `lambda` of the way from an easy one to `drive`.
fn partial(drive: &SteadyDrive, lambda: f64) -> SteadyDrive {
    match *drive {
        SteadyDrive::Tracks { left, right } => {
            let (m, d) = (0.5 * (left + right), 0.5 * (left - right));
            SteadyDrive::Tracks {
                left: m + lambda * d,
                right: m - lambda * d,
            }
        }
        SteadyDrive::Radius {
            radius,
            speed,
            turn,
        } => SteadyDrive::Radius {
            radius,
            speed: speed * (0.1 + 0.9 * lambda),
            turn,
        },
        SteadyDrive::Ratio { ratio, speed, turn } => SteadyDrive::Ratio {
            ratio: 1.0 + lambda * (ratio - 1.0),
            speed,
            turn,
        },
    }
}

/// Continuation in `lambda` from 0 to 1 with adaptive steps, within `budget` Newton
/// iterations; the report at the furthest `lambda` reached (converged only if it reached 1).
fn homotopy(model: &Model, drive: &SteadyDrive, budget: usize) -> (NewtonReport<5>, usize) {
    let d0 = partial(drive, 0.0);
    let (mut rep, mut total) = attempt(model, &d0, &[[0.0; 5]], max_step(&d0));
    if !rep.converged {
        return (rep, total);
    }
    let (mut lambda, mut step): (f64, f64) = (0.0, 0.125);
    // Each step costs at most MAX_ITER; one more attempt's worth is kept for the last try.
    while lambda < 1.0 && step > 1.0 / 4096.0 && total + 2 * MAX_ITER <= budget {
        let next = (lambda + step).min(1.0);
        let d = partial(drive, next);
        let (r, n) = attempt(model, &d, &[rep.x], max_step(&d));
        total += n;
        if r.converged {
            lambda = next;
            rep = r;
            step *= 1.5;
        } else {
            step *= 0.5;
        }
    }
    if lambda < 1.0 {
        // Report the best state of the target drive itself.
        let (r, n) = attempt(model, drive, &[rep.x], max_step(drive));
        return (r, total + n);
    }
    (rep, total)
}

fn finish(model: &Model, drive: &SteadyDrive, rep: &NewtonReport<5>, iterations: usize) -> Steady {
    let (speed, v_x, v_y, r) = kinematics(drive, model, &rep.x);
    let weight = model.vehicle.weight;
    let inp = Inputs {
        speed,
        v_x,
        v_y,
        r,
        accel: (-r * v_y, r * v_x),
        psi: 0.0,
        tension: [rep.x[3] * weight, rep.x[4] * weight],
        slip: Some(slips(model, &rep.x)),
        at: None,
    };
    let solution = forces::solution(model, &inp, 0.0, [0.0; 3], 0.0);
    Steady {
        solution,
        converged: rep.converged,
        iterations,
        residual: rep.residual,
    }
}
