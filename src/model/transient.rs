//! Transient motion driven by track-speed histories (the paper's driving condition (b)),
//! docs/model.md section 9.
//!
//! State `y = (x, y, psi, v_x, v_y, r)`. The equations of motion (A56–A58) are implicit in
//! the accelerations, because the normal stress depends on them (load transfer, A5) and on
//! the track tensions (relief, A10–A24); each evaluation therefore solves for
//! `(dv_x/dt, dv_y/dt, dr/dt, T_left, T_right)` together. They are also stiff: near zero
//! slip the regularised direction makes the forces change by `tau_M`-sized amounts over
//! slips of order `w_eps`, so the relaxation time of the slip is microseconds in straight
//! running.
//!
//! The integrator is TR-BDF2 (Bank et al. 1985; Hosea & Shampine 1996) written as an
//! L-stable, stiffly accurate ESDIRK with two implicit stages, second order, with the
//! embedded third-order solution for error control. The error estimate of the velocity
//! components is filtered through the stage Jacobian (Hosea & Shampine), so stiff,
//! well-damped components do not force tiny steps. Each implicit stage is solved by Newton
//! with exact Jacobians from dual numbers. Output is by cubic Hermite interpolation of the
//! state, followed by a consistent solve for the accelerations and tensions at each
//! output time, so every output sample satisfies the equations of motion.

use std::borrow::Cow;

use super::drive::Drive;
use super::forces::{self, Inputs};
use super::newton::{self, solve_linear};
use super::{Model, Real, Solution, State, terrain};

/// Integration options.
#[derive(Clone, Debug, PartialEq)]
pub struct TransientOptions {
    /// Relative tolerance of the local error.
    pub rtol: f64,
    /// Absolute tolerance of speeds (m/s) and yaw rate (rad/s), and of yaw angle (rad).
    pub atol_speed: f64,
    /// Absolute tolerance of world positions, m.
    pub atol_position: f64,
    /// Largest step, s.
    pub max_step: f64,
    /// First step tried, s.
    pub initial_step: f64,
    /// Most steps (accepted and rejected) in one call of [`Integrator::advance_to`] before
    /// giving up (a per-frame budget for the sandbox).
    pub max_steps: usize,
    /// Work budget of a whole run: an integrator may take at most
    /// `budget_steps + budget_steps_per_second * (t - t_start)` steps (accepted and
    /// rejected) by simulated time `t`. It counts work, not wall time, so a run stops at the
    /// same place on every machine. A smooth run takes a few dozen steps per simulated second
    /// (test 140: 1 612 + 146 rejected in 60 s); a run that needs microsecond steps (a very
    /// light vehicle on stiff soil) stops with [`TransientError::TooManySteps`] instead of
    /// spinning.
    pub budget_steps: usize,
    /// See [`TransientOptions::budget_steps`], steps per simulated second.
    pub budget_steps_per_second: f64,
}

impl Default for TransientOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol_speed: 1e-6,
            atol_position: 1e-4,
            max_step: 0.5,
            initial_step: 1e-3,
            max_steps: 2_000_000,
            budget_steps: 20_000,
            budget_steps_per_second: 1_000.0,
        }
    }
}

/// Failure of a transient run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TransientError {
    /// The accelerations could not be found at some state (the equations of motion have no
    /// solution there, or Newton failed even on the smallest step).
    #[error(
        "the equations of motion could not be solved at t = {time:.6} s (scaled residual {residual:.3e}); last good state kept"
    )]
    NoSolution {
        /// Time of the last good state, s.
        time: f64,
        /// Best scaled residual reached.
        residual: f64,
        /// The last good state.
        state: Box<State>,
    },
    /// The step budget ([`TransientOptions::max_steps`] per call, or the run's
    /// [`TransientOptions::budget_steps`]) is spent.
    #[error(
        "step budget exhausted at t = {time:.6} s after {steps} steps (accepted and rejected): the run needs steps too small to finish (a very stiff or inconsistent vehicle); last good state kept"
    )]
    TooManySteps {
        /// Time reached, s.
        time: f64,
        /// Steps taken.
        steps: usize,
    },
    /// An input is out of range.
    #[error("{0}")]
    Input(String),
}

/// Longest run [`simulate_with`] accepts, s (about a day of simulated time: a field event
/// lasts a minute or two; with the work budget of [`TransientOptions`] this keeps every
/// run finite).
pub const MAX_DURATION: f64 = 1e5;

/// Scaled residual (force / W, moment / (W L)) at which a stage's Newton iteration stops.
/// A residual `e` leaves an acceleration error of about `g e` (`g` = 9.81 m/s²), so
/// `1e-8` moves a stage's speeds by about `h d g e < 1e-8` m/s per step, two orders below
/// the local error the step control allows (`rtol = 1e-6` of speeds of metres per
/// second). Test 140's 60 s run moves by under 1.1e-5 m in position and 6e-7 m/s in
/// speed against `1e-10`, with 15 % less work.
const NEWTON_TOL: f64 = 1e-8;
const NEWTON_MAX: usize = 10;

// TR-BDF2 tableau.
const GAMMA: f64 = 2.0 - std::f64::consts::SQRT_2;
const D: f64 = GAMMA / 2.0;
const W: f64 = std::f64::consts::SQRT_2 / 4.0;
const B: [f64; 3] = [W, W, D];
const B_HAT: [f64; 3] = [(1.0 - W) / 3.0, (3.0 * W + 1.0) / 3.0, D / 3.0];
const C2: f64 = GAMMA;

type Vec6 = [f64; 6];
/// One attempted step: the new state, its derivative, the belt tensions, the error norm,
/// the last stage's Jacobian and, on a height grid, the plane the last stage stood on.
type StepTry = (
    Vec6,
    Vec6,
    [f64; 2],
    f64,
    [[f64; 5]; 5],
    Option<terrain::Fit>,
);

/// Position rates from velocities and yaw angle: on the model's plane, in the plane's
/// frame; on a height grid's local plane of gradient `grad`, in the map
/// ([`terrain::grid_rates`]).
fn position_rates(grad: Option<[f64; 2]>, v_x: f64, v_y: f64, psi: f64, r: f64) -> [f64; 3] {
    if let Some(g) = grad {
        return terrain::grid_rates(g, v_x, v_y, psi, r);
    }
    let (s, c) = psi.sin_cos();
    [v_x * c - v_y * s, v_x * s + v_y * c, r]
}

/// `dpsi/dt / r` over a stage whose heading is `psi0 + hd dpsi/dt`, with `hd r = turn`:
/// 1 on a plane; on a height grid's plane the map heading turns at `r n_z / |e_h|^2`
/// ([`terrain::grid_rates`]), taken at the stage's heading estimated once.
fn heading_factor(fit: Option<terrain::Fit>, psi0: f64, turn: f64) -> f64 {
    let Some(f) = fit else {
        return 1.0;
    };
    let kappa = |psi: f64| terrain::grid_rates(f.gradient, 0.0, 0.0, psi, 1.0)[2];
    kappa(psi0 + turn * kappa(psi0))
}

/// Where a stage stands on the model's terrain: the explicit part of its position (the
/// stage position is this plus `h d` times the position rate at the stage's velocity) and
/// the step's local plane on a height grid.
#[derive(Clone, Copy, Debug)]
struct Place {
    pos0: [f64; 2],
    fit: Option<terrain::Fit>,
}

impl Place {
    /// The [`Locale`](terrain::Locale) at pose `(x, y, psi)`.
    fn locale(&self, pose: [f64; 3]) -> terrain::Locale {
        match &self.fit {
            Some(f) => terrain::Locale::on_grid(pose, f),
            None => terrain::Locale::on_plane(pose),
        }
    }
}

/// Result of a consistent solve at one stage.
#[derive(Clone, Copy, Debug)]
struct StageSolve {
    /// Velocity-state derivatives `(dv_x, dv_y, dr)`.
    k: [f64; 3],
    /// Tensions, N.
    tension: [f64; 2],
    /// Jacobian of the scaled residual with respect to `(k, T/W)`.
    jac: [[f64; 5]; 5],
    /// Scaled residual.
    residual: f64,
    converged: bool,
    /// On a height grid, the plane the stage stood on.
    fit: Option<terrain::Fit>,
}

/// The equations of motion at a stage, in the unknowns `z = (k, T/W)`, scaled like the
/// steady residual (force / W, moment / (W L)).
struct Stage<'a> {
    model: &'a Model,
    speed: [f64; 2],
    v0: [f64; 3],
    psi0: f64,
    r0_for_psi: f64,
    hd: f64,
    /// On a terrain, where the stage stands.
    place: Option<Place>,
}

impl newton::System<5> for Stage<'_> {
    fn eval<T: Real>(&self, z: &[T; 5]) -> [T; 5] {
        let model = self.model;
        let (hd, v0) = (self.hd, self.v0);
        let weight = model.vehicle.weight;
        let vx = z[0] * hd + v0[0];
        let vy = z[1] * hd + v0[1];
        let r = z[2] * hd + v0[2];
        let r_stage = z[2] * hd + self.r0_for_psi;
        let kappa = heading_factor(self.place.and_then(|p| p.fit), self.psi0, hd * r_stage.re());
        let psi = r_stage * (hd * kappa) + self.psi0;
        let ax = z[0] - r * vy;
        let ay = z[1] + r * vx;
        let at = self.place.map(|pl| {
            let grad = pl.fit.map(|f| f.gradient);
            let (vxr, vyr, psir, rr) = (vx.re(), vy.re(), psi.re(), r.re());
            let p = position_rates(grad, vxr, vyr, psir, rr);
            let pose = [pl.pos0[0] + hd * p[0], pl.pos0[1] + hd * p[1], psir];
            pl.locale(pose)
        });
        let inp = Inputs {
            speed: self.speed.map(T::cst),
            v_x: vx,
            v_y: vy,
            r,
            accel: (ax, ay),
            psi,
            tension: [z[3] * weight, z[4] * weight],
            slip: None,
            at,
        };
        // Jacobians (dual numbers) with the coarser rule: Newton needs them close only.
        let rule = if T::carries_derivatives() {
            forces::Rule::Jacobian
        } else {
            forces::Rule::Fine
        };
        let res = forces::evaluate_with(model, &inp, None, rule);
        [
            (res.force_x - ax * model.mass) / weight,
            (res.force_y - ay * model.mass) / weight,
            (res.moment_z - z[2] * model.vehicle.yaw_inertia)
                / (weight * model.vehicle.contact_length),
            z[3] - res.tracks[0].traction / weight,
            z[4] - res.tracks[1].traction / weight,
        ]
    }
    fn dual_values_exact(&self) -> bool {
        false
    }
}

/// Solves the equations of motion for `(k, T)` at the stage state
/// `v = v0 + hd k`, `psi = psi0 + hd (r0 + hd k_r)` (with `hd = 0` this is a plain
/// consistent solve at `(v0, psi0)`).
#[expect(
    clippy::too_many_arguments,
    reason = "the stage equation's own inputs; a struct would only be unpacked again"
)]
fn solve_stage(
    model: &Model,
    speed: [f64; 2],
    v0: [f64; 3],
    psi0: f64,
    r0_for_psi: f64,
    hd: f64,
    guess_k: [f64; 3],
    guess_t: [f64; 2],
    jac0: Option<[[f64; 5]; 5]>,
    place: Option<Place>,
) -> StageSolve {
    let weight = model.vehicle.weight;
    // On a height grid the plane is fitted where the stage is predicted to stand (the
    // guess's velocities, on the plane `place` brings): the ground changes continuously
    // along the path, step by step and stage by stage. With `hd = 0` the stage stands where
    // it starts, and every such caller passes the plane fitted there.
    let place = place.map(|mut p| {
        if p.fit.is_some() && hd != 0.0 {
            let v = [
                v0[0] + hd * guess_k[0],
                v0[1] + hd * guess_k[1],
                r0_for_psi + hd * guess_k[2],
            ];
            let psi = psi0 + hd * heading_factor(p.fit, psi0, hd * v[2]) * v[2];
            let rate = position_rates(p.fit.map(|f| f.gradient), v[0], v[1], psi, v[2]);
            p.fit = fit_at(
                model,
                [p.pos0[0] + hd * rate[0], p.pos0[1] + hd * rate[1], psi],
            );
        }
        p
    });
    let sys = Stage {
        model,
        speed,
        v0,
        psi0,
        r0_for_psi,
        hd,
        place,
    };
    let x0 = [
        guess_k[0],
        guess_k[1],
        guess_k[2],
        guess_t[0] / weight,
        guess_t[1] / weight,
    ];
    let big = 1e3;
    let rep = newton::newton_system_predicted(
        &sys,
        x0,
        jac0,
        [big, big, big, 1.0, 1.0],
        NEWTON_TOL,
        NEWTON_MAX,
    );
    StageSolve {
        k: [rep.x[0], rep.x[1], rep.x[2]],
        tension: [rep.x[3] * weight, rep.x[4] * weight],
        jac: rep.jacobian,
        residual: rep.residual,
        converged: rep.converged,
        fit: place.and_then(|p| p.fit),
    }
}

/// A sample of a run: the solution at an output time, without per-node data.
pub type Sample = Solution;

/// A finished run.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Run {
    /// Output samples at the requested interval (first at the start, last at the end).
    pub samples: Vec<Sample>,
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (error too large or Newton failure).
    pub rejected: usize,
}

/// A steppable integrator, for the sandbox (advance by one frame) and for [`simulate`].
///
/// It borrows its model and drive ([`Integrator::new`]) or owns them
/// ([`Integrator::owned`], an `Integrator<'static>` that can be kept between frames, e.g.
/// by the sandbox); both step identically.
#[derive(Clone, Debug)]
pub struct Integrator<'a> {
    model: Cow<'a, Model>,
    drive: Cow<'a, Drive>,
    opts: TransientOptions,
    t: f64,
    y: Vec6,
    /// Full derivative at `(t, y)`.
    f: Vec6,
    tension: [f64; 2],
    h: f64,
    breaks: Vec<f64>,
    /// Time the integrator started at (the run's work budget counts from here).
    t_start: f64,
    /// Accepted steps so far.
    pub steps: usize,
    /// Rejected steps so far.
    pub rejected: usize,
    prev: Option<(f64, Vec6, Vec6)>,
    /// The last accepted step's stage Jacobian and its `h d`, to start the next step's
    /// first stage.
    jac: Option<([[f64; 5]; 5], f64)>,
    /// On a height grid, the plane under the tracks at the current state: the one its
    /// last stage stood on (the next step's ground).
    fit: Option<terrain::Fit>,
}

/// The plane under the tracks at map pose `pose` on the model's height grid, if it has one.
fn fit_at(model: &Model, pose: [f64; 3]) -> Option<terrain::Fit> {
    let v = &model.vehicle;
    model
        .heights()
        .map(|g| g.fit(pose, v.contact_length, v.track_width, v.tread, v.cg_offset))
}

/// Where a stage with explicit position `pos0` stands, on a model with a terrain.
fn place_of(model: &Model, pos0: [f64; 2], fit: Option<terrain::Fit>) -> Option<Place> {
    model.terrain.is_some().then_some(Place { pos0, fit })
}

impl<'a> Integrator<'a> {
    /// Starts at `initial` (its time, pose, velocity and tensions as a guess), solving for
    /// consistent accelerations and tensions.
    ///
    /// # Errors
    /// [`TransientError::NoSolution`] when the equations of motion cannot be solved at the
    /// initial state; [`TransientError::Input`] for a non-finite initial state or options.
    pub fn new(
        model: &'a Model,
        drive: &'a Drive,
        initial: &State,
        opts: TransientOptions,
    ) -> Result<Self, TransientError> {
        Self::start(Cow::Borrowed(model), Cow::Borrowed(drive), initial, opts)
    }

    /// Like [`Integrator::new`], owning `model` and `drive`: the integrator borrows
    /// nothing and can be stored (the sandbox keeps one between frames).
    ///
    /// # Errors
    /// As [`Integrator::new`].
    pub fn owned(
        model: Model,
        drive: Drive,
        initial: &State,
        opts: TransientOptions,
    ) -> Result<Integrator<'static>, TransientError> {
        Integrator::start(Cow::Owned(model), Cow::Owned(drive), initial, opts)
    }

    /// This integrator with its model and drive owned (cloned if borrowed), at the same
    /// state, step size and counters.
    #[must_use]
    pub fn into_owned(self) -> Integrator<'static> {
        Integrator {
            model: Cow::Owned(self.model.into_owned()),
            drive: Cow::Owned(self.drive.into_owned()),
            opts: self.opts,
            t: self.t,
            y: self.y,
            f: self.f,
            tension: self.tension,
            h: self.h,
            breaks: self.breaks,
            t_start: self.t_start,
            steps: self.steps,
            rejected: self.rejected,
            prev: self.prev,
            jac: self.jac,
            fit: self.fit,
        }
    }

    /// The model integrated.
    #[must_use]
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The track-speed histories driving the run.
    #[must_use]
    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    /// The options in use.
    #[must_use]
    pub fn options(&self) -> &TransientOptions {
        &self.opts
    }

    fn start(
        model: Cow<'a, Model>,
        drive: Cow<'a, Drive>,
        initial: &State,
        opts: TransientOptions,
    ) -> Result<Self, TransientError> {
        let y = [
            initial.x,
            initial.y,
            initial.psi,
            initial.v_x,
            initial.v_y,
            initial.r,
        ];
        if !initial.time.is_finite() || y.iter().any(|v| !v.is_finite()) {
            return Err(TransientError::Input("initial state must be finite".into()));
        }
        if !(opts.rtol > 0.0
            && opts.atol_speed > 0.0
            && opts.atol_position > 0.0
            && opts.max_step > 0.0
            && opts.budget_steps_per_second >= 0.0)
        {
            return Err(TransientError::Input(
                "tolerances, max_step and the step budget must be > 0".into(),
            ));
        }
        let speed = drive.speeds(initial.time);
        let fit = fit_at(&model, [y[0], y[1], y[2]]);
        let s = solve_stage(
            &model,
            speed,
            [y[3], y[4], y[5]],
            y[2],
            y[5],
            0.0,
            [0.0; 3],
            initial.tension,
            None,
            place_of(&model, [y[0], y[1]], fit),
        );
        if !s.converged {
            return Err(TransientError::NoSolution {
                time: initial.time,
                residual: s.residual,
                state: Box::new(*initial),
            });
        }
        let p = position_rates(fit.map(|f| f.gradient), y[3], y[4], y[2], y[5]);
        let f = [p[0], p[1], p[2], s.k[0], s.k[1], s.k[2]];
        let h = opts.initial_step.min(opts.max_step);
        let breaks = drive.breaks();
        Ok(Self {
            model,
            drive,
            opts,
            t: initial.time,
            y,
            f,
            tension: s.tension,
            h,
            breaks,
            t_start: initial.time,
            steps: 0,
            rejected: 0,
            prev: None,
            jac: None,
            fit,
        })
    }

    /// Current time, s.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current state.
    #[must_use]
    pub fn state(&self) -> State {
        State {
            time: self.t,
            x: self.y[0],
            y: self.y[1],
            psi: self.y[2],
            v_x: self.y[3],
            v_y: self.y[4],
            r: self.y[5],
            tension: self.tension,
        }
    }

    fn err_norm(&self, y1: &Vec6, e: &Vec6) -> f64 {
        let mut s = 0.0;
        for i in 0..6 {
            let atol = if i < 2 {
                self.opts.atol_position
            } else {
                self.opts.atol_speed
            };
            let sc = atol + self.opts.rtol * self.y[i].abs().max(y1[i].abs());
            s += (e[i] / sc).powi(2);
        }
        (s / 6.0).sqrt()
    }

    /// Attempts one step of size `h`; returns the new state, derivative, tension and error
    /// norm, or `None` when a stage's Newton iteration failed.
    fn try_step(&self, h: f64) -> Option<StepTry> {
        let (t, y, k1) = (self.t, self.y, self.f);
        let hd = h * D;
        // Stage 2 at t + gamma h, predicted from the derivative's change over the last step,
        // with the last step's Jacobian when the step size is nearly the same.
        let k2_guess: [f64; 3] = match self.prev {
            Some((t0, _, f0)) if self.t > t0 => {
                let c = C2 * h / (self.t - t0);
                std::array::from_fn(|i| k1[3 + i] + c * (k1[3 + i] - f0[3 + i]))
            }
            _ => [k1[3], k1[4], k1[5]],
        };
        let jac0 = self
            .jac
            .filter(|(_, hd0)| (hd / hd0 - 1.0).abs() < 0.25)
            .map(|(j, _)| j);
        let z2: Vec6 = std::array::from_fn(|i| y[i] + hd * k1[i]);
        let s2 = solve_stage(
            &self.model,
            self.drive.speeds(t + C2 * h),
            [z2[3], z2[4], z2[5]],
            z2[2],
            z2[5],
            hd,
            k2_guess,
            self.tension,
            jac0,
            place_of(&self.model, [z2[0], z2[1]], self.fit),
        );
        if !s2.converged {
            return None;
        }
        let y2: Vec6 = {
            let vx = z2[3] + hd * s2.k[0];
            let vy = z2[4] + hd * s2.k[1];
            let r = z2[5] + hd * s2.k[2];
            let psi = z2[2] + hd * heading_factor(s2.fit, z2[2], hd * r) * r;
            let p = position_rates(s2.fit.map(|f| f.gradient), vx, vy, psi, r);
            [p[0], p[1], p[2], s2.k[0], s2.k[1], s2.k[2]]
        };
        // Stage 3 at t + h.
        let z3: Vec6 = std::array::from_fn(|i| y[i] + h * W * (k1[i] + y2[i]));
        let s3 = solve_stage(
            &self.model,
            self.drive.speeds(t + h),
            [z3[3], z3[4], z3[5]],
            z3[2],
            z3[5],
            hd,
            // Linear extrapolation from the step's start through stage 2 to its end.
            std::array::from_fn(|i| k1[3 + i] + (s2.k[i] - k1[3 + i]) / C2),
            std::array::from_fn(|j| self.tension[j] + (s2.tension[j] - self.tension[j]) / C2),
            // The same step size as stage 2: its Jacobian (in k) is close.
            Some(s2.jac),
            place_of(&self.model, [z3[0], z3[1]], self.fit),
        );
        if !s3.converged {
            return None;
        }
        let vx = z3[3] + hd * s3.k[0];
        let vy = z3[4] + hd * s3.k[1];
        let r = z3[5] + hd * s3.k[2];
        let psi = z3[2] + hd * heading_factor(s3.fit, z3[2], hd * r) * r;
        let p3 = position_rates(s3.fit.map(|f| f.gradient), vx, vy, psi, r);
        let k3 = [p3[0], p3[1], p3[2], s3.k[0], s3.k[1], s3.k[2]];
        let mut y1: Vec6 = std::array::from_fn(|i| z3[i] + hd * k3[i]);
        y1[2] = psi;
        y1[3] = vx;
        y1[4] = vy;
        y1[5] = r;
        // Embedded error, velocity part filtered through the stage Jacobian.
        let mut e: Vec6 = std::array::from_fn(|i| {
            h * ((B[0] - B_HAT[0]) * k1[i] + (B[1] - B_HAT[1]) * y2[i] + (B[2] - B_HAT[2]) * k3[i])
        });
        let weight = self.model.vehicle.weight;
        let m = self.model.mass;
        let rhs = [
            -m * e[3] / weight,
            -m * e[4] / weight,
            -self.model.vehicle.yaw_inertia * e[5] / (weight * self.model.vehicle.contact_length),
            0.0,
            0.0,
        ];
        // The stage Jacobian is d(res)/dk; res ~ (F(v0 + hd k) - M k)/W, so this solve is
        // (M - hd dF/dv)^{-1} M e.
        if let Some(fe) = solve_linear(s3.jac, rhs) {
            e[3] = fe[0];
            e[4] = fe[1];
            e[5] = fe[2];
        }
        let err = self.err_norm(&y1, &e);
        Some((y1, k3, s3.tension, err, s3.jac, s3.fit))
    }

    /// Advances to exactly `t_end` (landing on every break of the drive histories on the
    /// way).
    ///
    /// # Errors
    /// [`TransientError::NoSolution`] or [`TransientError::TooManySteps`]; the integrator
    /// keeps its last good state.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), TransientError> {
        let mut budget = self.opts.max_steps;
        let run_budget = self.opts.budget_steps as f64
            + self.opts.budget_steps_per_second * (t_end - self.t_start).max(0.0);
        while self.t < t_end - 1e-12 {
            let spent = (self.steps + self.rejected) as f64;
            if budget == 0 || spent >= run_budget {
                return Err(TransientError::TooManySteps {
                    time: self.t,
                    steps: self.steps + self.rejected,
                });
            }
            budget -= 1;
            let next_break = self
                .breaks
                .iter()
                .copied()
                .find(|&b| b > self.t + 1e-12)
                .unwrap_or(f64::INFINITY);
            let limit = t_end.min(next_break);
            let mut h = self.h.min(self.opts.max_step);
            let landing = self.t + h >= limit - 1e-12;
            if landing {
                h = limit - self.t;
            }
            match self.try_step(h) {
                Some((y1, f1, tension, err, jac, fit)) if err <= 1.0 => {
                    self.jac = Some((jac, h * D));
                    self.prev = Some((self.t, self.y, self.f));
                    self.t = if landing { limit } else { self.t + h };
                    self.y = y1;
                    self.f = f1;
                    self.tension = tension;
                    self.steps += 1;
                    // The step's end is its last stage, solved on this plane (fitted where
                    // the stage was predicted to stand, a distance of order `(h d)^2`
                    // times the change of acceleration from the step's end): its
                    // accelerations and tensions and the plane reported with them agree.
                    self.fit = fit;
                    let fac = if err > 0.0 {
                        0.9 * err.powf(-1.0 / 3.0)
                    } else {
                        5.0
                    };
                    let h_new = h * fac.clamp(0.2, 5.0);
                    // Keep the proposal when a landing step was forced short.
                    self.h = if landing { h_new.max(self.h) } else { h_new };
                }
                Some((_, _, _, err, _, _)) => {
                    self.rejected += 1;
                    self.h = h * (0.9 * err.powf(-1.0 / 3.0)).clamp(0.1, 0.5);
                }
                None => {
                    self.rejected += 1;
                    self.h = h * 0.25;
                }
            }
            if self.h < 1e-12 {
                let s = solve_stage(
                    &self.model,
                    self.drive.speeds(self.t),
                    [self.y[3], self.y[4], self.y[5]],
                    self.y[2],
                    self.y[5],
                    0.0,
                    [self.f[3], self.f[4], self.f[5]],
                    self.tension,
                    None,
                    place_of(&self.model, [self.y[0], self.y[1]], self.fit),
                );
                return Err(TransientError::NoSolution {
                    time: self.t,
                    residual: s.residual,
                    state: Box::new(self.state()),
                });
            }
        }
        Ok(())
    }

    /// The state at `t` within the last accepted step (cubic Hermite), or the current state.
    fn interpolate(&self, t: f64) -> Vec6 {
        let Some((t0, y0, f0)) = self.prev else {
            return self.y;
        };
        let h = self.t - t0;
        if h <= 0.0 || t >= self.t {
            return self.y;
        }
        let s = ((t - t0) / h).clamp(0.0, 1.0);
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        std::array::from_fn(|i| {
            h00 * y0[i] + h10 * h * f0[i] + h01 * self.y[i] + h11 * h * self.f[i]
        })
    }

    /// The full solution (with per-node data) at time `t`, which must lie in the last
    /// accepted step: the state is interpolated and the accelerations and tensions solved
    /// for consistently there.
    #[must_use]
    pub fn solution_at(&self, t: f64) -> Solution {
        let speed = self.drive.speeds(t);
        // At the end of the last step the accelerations and tensions are already known (the
        // last stage is the step's end point); in between, interpolate and solve.
        let (y, k, tension, fit) = if (t - self.t).abs() < 1e-12 {
            (
                self.y,
                [self.f[3], self.f[4], self.f[5]],
                self.tension,
                self.fit,
            )
        } else {
            let y = self.interpolate(t);
            let fit = fit_at(&self.model, [y[0], y[1], y[2]]);
            let s = solve_stage(
                &self.model,
                speed,
                [y[3], y[4], y[5]],
                y[2],
                y[5],
                0.0,
                [self.f[3], self.f[4], self.f[5]],
                self.tension,
                None,
                place_of(&self.model, [y[0], y[1]], fit),
            );
            (y, s.k, s.tension, fit)
        };
        let at = place_of(&self.model, [y[0], y[1]], fit).map(|p| p.locale([y[0], y[1], y[2]]));
        let (vx, vy, r) = (y[3], y[4], y[5]);
        let inp = Inputs {
            speed,
            v_x: vx,
            v_y: vy,
            r,
            accel: (k[0] - r * vy, k[1] + r * vx),
            psi: y[2],
            tension,
            slip: None,
            at,
        };
        forces::solution(&self.model, &inp, t, [y[0], y[1], y[2]], k[2])
    }

    /// The full solution at the current time.
    #[must_use]
    pub fn solution(&self) -> Solution {
        self.solution_at(self.t)
    }
}

/// Runs `drive` from `initial` for `duration` seconds, calling `sink` with the full
/// solution (per-node data included) every `interval` seconds, starting at the initial time
/// and ending at the end.
///
/// # Errors
/// See [`Integrator::advance_to`]; samples delivered before a failure stand.
pub fn simulate_with(
    model: &Model,
    drive: &Drive,
    initial: &State,
    duration: f64,
    interval: f64,
    opts: &TransientOptions,
    mut sink: impl FnMut(&Solution),
) -> Result<(usize, usize), TransientError> {
    if !(duration.is_finite() && (0.0..=MAX_DURATION).contains(&duration)) {
        return Err(TransientError::Input(format!(
            "duration = {duration:.6e} s: must be a finite time in [0, {MAX_DURATION:.0}] s (about a day; split a longer run)"
        )));
    }
    if !(interval.is_finite() && interval > 0.0) {
        return Err(TransientError::Input(format!(
            "output interval = {interval} s: must be > 0"
        )));
    }
    let mut it = Integrator::new(model, drive, initial, opts.clone())?;
    let t0 = initial.time;
    sink(&it.solution());
    let n = (duration / interval - 1e-9).ceil().max(0.0) as usize;
    for k in 1..=n {
        let t = (t0 + k as f64 * interval).min(t0 + duration);
        it.advance_to(t)?;
        sink(&it.solution());
    }
    Ok((it.steps, it.rejected))
}

/// Runs `drive` from `initial` for `duration` seconds with output every `interval` seconds;
/// the samples carry no per-node data (use [`simulate_with`] for that).
///
/// # Errors
/// See [`simulate_with`].
pub fn simulate(
    model: &Model,
    drive: &Drive,
    initial: &State,
    duration: f64,
    interval: f64,
    opts: &TransientOptions,
) -> Result<Run, TransientError> {
    let mut samples = Vec::new();
    let (steps, rejected) = simulate_with(model, drive, initial, duration, interval, opts, |s| {
        let mut s = s.clone();
        for t in &mut s.tracks {
            t.nodes = Vec::new();
        }
        samples.push(s);
    })?;
    Ok(Run {
        samples,
        steps,
        rejected,
    })
}

/// How a run starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Start {
    /// In the steady state of the track speeds at the start time, on the model's own
    /// ground (slope and heading included; [`steady_start`]): the first sample has zero
    /// accelerations to the steady solver's tolerance.
    #[default]
    Steady,
    /// At a given state (from rest, or straight at a speed the scene names), generally not
    /// in equilibrium with the track speeds: the first instant is a start-up, whose flags
    /// the summaries name apart and whose values they leave out of the peaks.
    Given,
}

impl Start {
    /// In words, for summaries: "from the steady state" or "from the given state".
    #[must_use]
    pub fn describe(self, initial: &State) -> String {
        match self {
            Self::Steady => "from the steady state of the starting track speeds".into(),
            Self::Given if initial.v_x == 0.0 && initial.v_y == 0.0 && initial.r == 0.0 => {
                "from rest".into()
            }
            Self::Given => format!(
                "from the given state ({:.4} m/s forward, not in equilibrium)",
                initial.v_x
            ),
        }
    }
}

/// The steady state of the track speeds of `drive` at `time`, as the state a run starts
/// from ([`State::of_steady`]).
///
/// # Errors
/// The steady solver's, when there is no steady state at those speeds.
pub fn steady_start(
    model: &Model,
    drive: &Drive,
    time: f64,
) -> Result<State, super::steady::SteadyError> {
    let [left, right] = drive.speeds(time);
    let local;
    let model = match model.terrain {
        Some(_) => {
            local = local_model(model, [0.0, 0.0, 0.0])
                .map_err(|e| super::steady::SteadyError::Ground(e.message()))?;
            &local
        }
        None => model,
    };
    let st = super::steady::solve(
        model,
        &super::steady::SteadyDrive::Tracks { left, right },
        None,
    )?;
    Ok(State::of_steady(&st.solution, time))
}

/// Where a vehicle at pose `pose` stands on `model`'s terrain ([`Solution::contact`]): the
/// plane under its tracks on a height grid and the soil at each track's contact centre;
/// `None` without a terrain. For a steady state shown on a terrain (the sandbox).
#[must_use]
pub fn contact_at(model: &Model, pose: [f64; 3]) -> Option<terrain::Contact> {
    model.terrain.as_ref()?;
    terrain::Contact::of(model, &locale_at(model, pose))
}

/// The [`Locale`](terrain::Locale) of a hull at pose `pose` on `model`'s ground: on the
/// plane fitted under its tracks on a height grid, else on the model's plane.
fn locale_at(model: &Model, pose: [f64; 3]) -> terrain::Locale {
    match fit_at(model, pose) {
        Some(fit) => terrain::Locale::on_grid(pose, &fit),
        None => terrain::Locale::on_plane(pose),
    }
}

/// The plane model a run on `model`'s terrain stands on at pose `pose` (`psi = pose[2]`):
/// on a height grid, the plane fitted under the tracks as a [`super::Ground`] at this
/// heading (`aspect` such that `psi = 0` of the steady solvers is the hull's heading); the
/// soil that prevails at each track's contact centre under that track; no terrain. A
/// steady state of this model is the equilibrium a run on the terrain starts in.
///
/// # Errors
/// The fitted slope out of the model's range, or a soil out of range.
pub fn local_model(model: &Model, pose: [f64; 3]) -> Result<Model, super::ParamError> {
    let Some(terrain) = model.terrain.as_deref() else {
        return Ok(model.clone());
    };
    let at = locale_at(model, pose);
    let ground = match at.gradient {
        Some(g) => {
            let ((gx, gy), cos_eta) = terrain::grid_gravity(g, pose[2]);
            let slope = cos_eta.clamp(-1.0, 1.0).acos();
            let aspect = if gx == 0.0 && gy == 0.0 {
                0.0
            } else {
                gy.atan2(-gx)
            };
            super::Ground { slope, aspect }
        }
        None => super::Ground {
            slope: model.ground.slope,
            aspect: model.ground.aspect + pose[2],
        },
    };
    let under = terrain::Contact::of(model, &at).map_or([0, 1], |c| c.soils);
    let soils = under.map(|k| match usize::from(k) {
        k @ (0 | 1) => model.soil_of[k].clone(),
        k => terrain.soils[k - 2].soil.clone(),
    });
    let split = (soils[0] != model.soil || soils[1] != model.soil).then_some(soils);
    model
        .clone()
        .with_terrain(None)?
        .with_ground(ground)
        .and_then(|m| m.with_track_soils(split))
}

/// What a run amounts to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Duration covered by the samples, s.
    pub duration: f64,
    /// Time-mean speed of the CG, m/s.
    pub mean_speed: f64,
    /// Distance travelled by the CG, m.
    pub distance: f64,
    /// Radius of the circle fitted (least squares, Kasa) to the CG path, m; `None` when the
    /// path is too close to straight (or too short) for a circle.
    pub fitted_radius: Option<f64>,
    /// Largest |lateral acceleration|, g.
    pub peak_lateral_accel_g: f64,
    /// Time-mean total power `PT` (A61), W.
    pub mean_power: f64,
    /// Largest total power `PT`, W.
    pub peak_power: f64,
    /// How the run started; from a [`Start::Given`] state the peaks leave out the first
    /// sample (the start-up instant).
    pub start: Start,
}

/// Summarises a run's samples (trapezoidal time means; peaks after the start-up when the
/// run started from a given state).
#[must_use]
pub fn summary(samples: &[Sample], gravity: f64, start: Start) -> Summary {
    let mut s = Summary {
        start,
        duration: 0.0,
        mean_speed: 0.0,
        distance: 0.0,
        fitted_radius: None,
        peak_lateral_accel_g: 0.0,
        mean_power: 0.0,
        peak_power: 0.0,
    };
    let Some(first) = samples.first() else {
        return s;
    };
    let last = samples.last().unwrap_or(first);
    s.duration = last.time - first.time;
    let mut sp = 0.0;
    let mut pw = 0.0;
    for w in samples.windows(2) {
        let dt = w[1].time - w[0].time;
        sp += 0.5 * dt * (w[0].speed() + w[1].speed());
        pw += 0.5 * dt * (w[0].power_total() + w[1].power_total());
        s.distance += (w[1].pose[0] - w[0].pose[0]).hypot(w[1].pose[1] - w[0].pose[1]);
    }
    if s.duration > 0.0 {
        s.mean_speed = sp / s.duration;
        s.mean_power = pw / s.duration;
    } else {
        s.mean_speed = first.speed();
        s.mean_power = first.power_total();
    }
    let skip = usize::from(start == Start::Given && samples.len() > 1);
    for x in &samples[skip..] {
        s.peak_lateral_accel_g = s
            .peak_lateral_accel_g
            .max((x.acceleration[1] / gravity).abs());
        s.peak_power = s.peak_power.max(x.power_total());
    }
    s.fitted_radius = fit_circle(
        &samples
            .iter()
            .map(|x| [x.pose[0], x.pose[1]])
            .collect::<Vec<_>>(),
    );
    s
}

/// Least-squares circle through points (Kasa's algebraic fit): minimises
/// `Σ (x^2 + y^2 + D x + E y + F)^2`; radius `sqrt((D^2 + E^2)/4 - F)`. `None` for fewer
/// than three points, collinear points or a radius beyond 1e5 m.
#[must_use]
pub fn fit_circle(points: &[[f64; 2]]) -> Option<f64> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p[0] / n, a.1 + p[1] / n));
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for p in points {
        let (x, y) = (p[0] - mx, p[1] - my);
        let row = [x, y, 1.0];
        let z = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            b[i] += row[i] * z;
        }
    }
    let [d, e, f] = solve_linear(a, b)?;
    let r2 = 0.25 * (d * d + e * e) - f;
    (r2 > 0.0)
        .then(|| r2.sqrt())
        .filter(|r| r.is_finite() && *r < 1e5)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::drive::{History, Steps};

    fn model() -> Model {
        crate::presets::m113_on_139_144()
    }

    fn drive() -> Drive {
        Drive {
            tracks: [
                History::Steps(Steps::single(4.0, 5.0, 0.1, 0.3)),
                History::Constant(4.0),
            ],
        }
    }

    #[test]
    fn an_owned_integrator_steps_like_a_borrowed_one() {
        let (m, d) = (model(), drive());
        let start = State {
            v_x: 4.0,
            ..State::default()
        };
        let opts = TransientOptions::default();
        let mut borrowed = Integrator::new(&m, &d, &start, opts.clone()).expect("starts");
        // Owns clones: the originals may go away while it runs.
        let mut owned = Integrator::owned(model(), drive(), &start, opts).expect("starts");
        for k in 1..=12 {
            let t = 0.05 * f64::from(k);
            borrowed.advance_to(t).expect("steps");
            owned.advance_to(t).expect("steps");
            assert_eq!(borrowed.state(), owned.state(), "t = {t}");
        }
        assert_eq!(
            (borrowed.steps, borrowed.rejected),
            (owned.steps, owned.rejected)
        );
        // Turning a borrowed one into an owned one mid-run changes nothing either.
        let mut moved = borrowed.clone().into_owned();
        borrowed.advance_to(1.0).expect("steps");
        moved.advance_to(1.0).expect("steps");
        assert_eq!(borrowed.state(), moved.state());
        assert_eq!(borrowed.solution(), moved.solution());
        assert_eq!(moved.drive(), &d);
        assert_eq!(moved.options(), &TransientOptions::default());
        assert!(
            borrowed.state().r < -0.01,
            "the left track is faster: a right turn"
        );
    }
}
