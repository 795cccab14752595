//! Quadrature over each track's contact, the stress resultants and the equations of motion
//! (A7–A9, A46–A49, A56–A58), generic over [`Real`] so that one code path gives values and
//! exact Jacobians.
//!
//! Each track's contact `[-L/2, L/2]` is cut into panels at every point where an integrand
//! is not smooth: the tension-segment ends `±(L/2 - l)`, the hull ICR `X_I` (where the
//! lateral slip changes sign), the points where the normal stress crosses zero (lift-off),
//! and a geometric grading about `X_I` down to the smallest feature scale of the slip field
//! (the track ICR offset `|C_j|`, `w_eps/|r|`, and `1/(Lambda |r|)` while the dynamic
//! cohesion is not saturated). Each panel gets an `n`-point Gauss–Legendre rule.

use super::normal::{self, Linear};
use super::shear;
use super::soil;
use super::solution::outer_track;
use super::tension;
use super::{Model, NodeSample, Real, Side};

/// Ratio of successive panel sizes in the grading about the hull ICR.
const GRADING: f64 = 4.0;
/// The smallest graded panel, as a fraction of `L`: below it a feature contributes less
/// than about 1e-6 of a force.
const MIN_SCALE: f64 = 1e-6;
/// Most breakpoints on one track.
pub(crate) const MAX_BREAKS: usize = 32;

/// Everything the stress field depends on at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<T> {
    /// Track speeds `V_j`, `[left, right]`, m/s.
    pub speed: [T; 2],
    /// Body-frame CG velocity forward, m/s.
    pub v_x: T,
    /// Body-frame CG velocity to the left, m/s.
    pub v_y: T,
    /// Yaw rate, rad/s.
    pub r: T,
    /// Body-frame CG acceleration `(a_x, a_y)` (A44), m/s^2 (load transfer).
    pub accel: (T, T),
    /// Yaw angle `psi`, rad (orientation on a slope: `chi = chi_0 + psi`).
    pub psi: T,
    /// Track tensions `T_j` assumed for the relief, `[left, right]`, N.
    pub tension: [T; 2],
    /// The longitudinal slips `w_x,j` (A37), m/s, when the caller has them more accurately
    /// than `V_j - v_x + r s_j B/2` gives them (the steady solver's unknowns are the slips;
    /// recomputing them loses `eps V` to rounding, which the saturated shear law amplifies
    /// by `tau_M D L / w_eps`); `None` computes them from (A37).
    pub slip: Option<[T; 2]>,
    /// Where the hull stands on the model's [`terrain`](super::terrain) (the soil under each
    /// node, the local plane of a height grid), or `None`: the model's plane and its soils
    /// under the whole of each track (steady states; every run without a terrain).
    pub at: Option<super::terrain::Locale>,
}

/// The stress resultants of one track.
#[derive(Clone, Copy, Debug)]
pub struct TrackForces<T> {
    /// `D ∫ tau_x dX` (A10: the track tension), N.
    pub traction: T,
    /// `D ∫ tau_y dX`, N.
    pub lateral: T,
    /// `D ∫ [(X - C_X) tau_y - s_j (B/2) tau_x] dX`, yaw moment about the CG, N m.
    pub moment: T,
    /// `D ∫ (tau_x w_x + tau_y w_y) dX`, slip dissipation, W.
    pub dissipation: T,
    /// Normal load `N_j`, N.
    pub normal_load: T,
    /// `f_r N_j sgn(V_j)`, N.
    pub rolling: T,
    /// Longitudinal slip `w_x,j`, m/s.
    pub slip_long: T,
    /// Least normal stress before clamping, Pa.
    pub min_normal_stress: f64,
    /// Least normal stress from load transfer and slope alone (A5 without the tension
    /// relief), Pa: negative where the track lifts off by load transfer.
    pub min_base_stress: f64,
}

/// The resultants of both tracks and the net generalised forces on the hull.
#[derive(Clone, Copy, Debug)]
pub struct Resultants<T> {
    /// Per track, `[left, right]`.
    pub tracks: [TrackForces<T>; 2],
    /// Net longitudinal force (A47/A56): traction - rolling resistance + `W g_x`, N.
    pub force_x: T,
    /// Net lateral force (A48/A57): `Σ D ∫ tau_y + W g_y`, N.
    pub force_y: T,
    /// Net yaw moment about the CG (A49/A58), N m.
    pub moment_z: T,
    /// Along-slope gravity per unit weight `(g_x, g_y)`.
    pub gravity: (T, T),
}

/// Smoothed sign for the rolling resistance, `V / sqrt(V^2 + v0^2)`, with
/// `v0 = 10 w_eps`: the paper has no sign (forward running only); this keeps the equations
/// continuous as a track speed passes through zero and differs from `sgn` by under 1e-6
/// above 1 m/s.
#[inline]
pub fn rolling_sign<T: Real>(speed: T, w_eps: f64) -> T {
    let v0 = 10.0 * w_eps;
    speed / (speed * speed + v0 * v0).sqrt()
}

/// The quadrature rule on each panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// `solver.nodes_per_panel` Gauss–Legendre nodes: the forces.
    Fine,
    /// A third as many nodes (at least 2): for Newton Jacobians (dual numbers), which need only be
    /// close (the residual Newton drives to zero is the fine rule's).
    Jacobian,
}

/// Evaluates the stress field of both tracks and its resultants.
///
/// When `sink` is given, the per-node data of each track are appended to it
/// (`sink[j]`, rear to front), in `f64`.
pub fn evaluate<T: Real>(
    model: &Model,
    inp: &Inputs<T>,
    sink: Option<&mut [Vec<NodeSample>; 2]>,
) -> Resultants<T> {
    evaluate_with(model, inp, sink, Rule::Fine)
}

/// [`evaluate`] with a choice of quadrature [`Rule`]: the specialised kernel (the private
/// module `model::kernel`, for `f64` values and dual-number Jacobians alike), tested
/// against [`evaluate_generic`].
pub fn evaluate_with<T: Real>(
    model: &Model,
    inp: &Inputs<T>,
    sink: Option<&mut [Vec<NodeSample>; 2]>,
    rule: Rule,
) -> Resultants<T> {
    super::kernel::evaluate(model, inp, sink, rule)
}

/// The nodes and weights of a rule on `[-1, 1]`.
pub(crate) fn rule_nodes(model: &Model, rule: Rule) -> (&[f64], &[f64]) {
    match rule {
        Rule::Fine => (&model.gl_x, &model.gl_w),
        Rule::Jacobian => (&model.gl_coarse.0, &model.gl_coarse.1),
    }
}

/// What the stress field of one track depends on, before its nodes: the normal-stress
/// pieces, the panels' breakpoints and the slip at the belt's entry point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TrackSetup<T> {
    /// The lateral sign `s_j`.
    pub side: f64,
    /// The normal stress (A5 plus the relief) on the rear, middle and front segments, Pa.
    pub pieces: [Linear<T>; 3],
    /// The segment ends `beta - 1/2`, `1/2 - beta` in `x = X/L`.
    pub seg_x: [f64; 2],
    /// Breakpoints, sorted; the first `nb` are used, m.
    pub bp: [T; MAX_BREAKS],
    /// Number of breakpoints.
    pub nb: usize,
    /// Longitudinal slip `w_x,j`, m/s.
    pub wx: T,
    /// Track speed `V_j`, m/s.
    pub speed: T,
    /// `w_y` and `w` at the belt's entry point (A40), m/s.
    pub entry: (T, T),
    /// Least base stress (A5 without the relief), Pa.
    pub min_base_stress: f64,
    /// The terrain's soil patches under this track, if any come near it.
    pub ground: Option<super::terrain::TrackTerrain>,
}

/// What both tracks share, and each track's [`TrackSetup`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Setup<T> {
    /// Along-slope gravity per unit weight `(g_x, g_y)`.
    pub gravity: (T, T),
    /// CG acceleration per unit gravity `(f_x, f_y)`.
    pub f: (T, T),
    /// `cos(eta)`.
    pub cos_eta: f64,
    /// Per track.
    pub tracks: [TrackSetup<T>; 2],
}

/// The along-slope gravity per unit weight `(g_x, g_y)` (A54, A55) and `cos(eta)`: of the
/// model's plane, or of a height grid's local plane ([`super::terrain::grid_gravity`]).
fn plane_gravity<T: Real>(model: &Model, inp: &Inputs<T>) -> ((T, T), f64) {
    match inp.at.and_then(|a| a.gradient) {
        Some(g) => super::terrain::grid_gravity(g, inp.psi),
        None => (
            normal::slope_gravity(model.ground.slope, inp.psi + model.ground.aspect),
            model.ground.slope.cos(),
        ),
    }
}

/// The normal stress, tension relief, panels and entry slip of both tracks.
pub(crate) fn setup<T: Real>(model: &Model, inp: &Inputs<T>) -> Setup<T> {
    let veh = &model.vehicle;
    let opt = &model.options;
    let l = veh.contact_length;
    let half = 0.5 * l;
    let d = veh.track_width;
    let q0 = veh.weight / (d * l);
    let (h, b, c_x) = (veh.cg_height / l, veh.tread / l, veh.cg_offset / l);
    let (gravity, cos_eta) = plane_gravity(model, inp);
    let f = (inp.accel.0 / opt.gravity, inp.accel.1 / opt.gravity);
    let beta = veh.road_wheel_spacing / l;

    let slip = inp.slip.unwrap_or_else(|| {
        [0, 1].map(|j| {
            super::slip::slip_long(inp.speed[j], inp.v_x, inp.r, Side::of(j).sign(), veh.tread)
        })
    });

    // Tension relief (A10–A24).
    let outer = outer_track(inp.r.re(), [inp.speed[0].re(), inp.speed[1].re()]);
    let inner_nonneg = slip[1 - outer].re() >= 0.0;
    // A tie of the paper's rule: straight running at equal track speeds.
    let tie = inp.r.re().abs() <= super::slip::STRAIGHT_YAW_RATE
        && inp.speed[0].re() == inp.speed[1].re();
    let loads = tension::end_loads(
        opt.tension,
        inp.tension,
        veh.approach_angle.sin(),
        veh.departure_angle.sin(),
        (!tie).then_some(outer == super::Side::Left.index()),
        inner_nonneg,
    );
    let a_coef = tension::shared_slope(&loads, beta);
    let q = 1.0 / (d * l);

    let r_re = inp.r.re();
    let x_icr = if r_re.abs() > 0.0 {
        Some(-inp.v_y / inp.r + veh.cg_offset)
    } else {
        None
    };

    let blank = TrackSetup {
        side: 0.0,
        pieces: [Linear {
            c0: T::cst(0.0),
            c1: T::cst(0.0),
        }; 3],
        seg_x: [beta - 0.5, 0.5 - beta],
        bp: [T::cst(0.0); MAX_BREAKS],
        nb: 0,
        wx: T::cst(0.0),
        speed: T::cst(0.0),
        entry: (T::cst(0.0), T::cst(0.0)),
        min_base_stress: 0.0,
        ground: None,
    };
    // Filled in place: a track's breakpoints are a large array in dual numbers, and moving
    // them through array-building closures cost an evaluation more than its arithmetic.
    let mut st = Setup {
        gravity,
        f,
        cos_eta,
        tracks: [blank; 2],
    };
    for (j, t) in st.tracks.iter_mut().enumerate() {
        let side = Side::of(j).sign();
        let base = normal::base_stress(q0, cos_eta, h, b, c_x, side, gravity, f);
        let rel = tension::relief(loads[j], a_coef, beta, q);
        for (k, piece) in t.pieces.iter_mut().enumerate() {
            *piece = Linear {
                c0: base.c0 + rel[k].c0,
                c1: base.c1 + rel[k].c1,
            };
        }
        let wx = slip[j];
        let speed = inp.speed[j];
        let ground = inp
            .at
            .and_then(|at| super::terrain::TrackTerrain::new(model, at, j, half));
        let lambda = match (&ground, model.patches()) {
            (Some(g), Some((terrain, mixes))) => g.max_lambda(terrain, mixes),
            _ => model.soil_of[j].lambda,
        };
        t.nb = breakpoints(
            model,
            lambda,
            ground.as_ref(),
            &t.pieces,
            t.seg_x,
            x_icr,
            wx.re(),
            r_re,
            &mut t.bp,
        );

        // Entry point of a belt element (A40).
        let x_entry = if speed.re() >= 0.0 { half } else { -half };
        let entry_y = super::slip::slip_lat(inp.v_y, inp.r, T::cst(x_entry), veh.cg_offset);
        let entry_w = (wx * wx + entry_y * entry_y).sqrt();
        t.side = side;
        t.wx = wx;
        t.speed = speed;
        t.entry = (entry_y, entry_w);
        t.min_base_stress = base.c0.re() - 0.5 * base.c1.re().abs();
        t.ground = ground;
    }
    st
}

/// The panels' breakpoints of one track, sorted, and their number: the contact's ends, the
/// tension segments' ends, the lift-off points of the normal stress, the hull ICR `x_icr`
/// and the grading about it (docs/model.md section 7), written into `bp`. `wx` is the
/// track's longitudinal slip and `r` the yaw rate (values).
#[expect(
    clippy::too_many_arguments,
    reason = "the track's own inputs; `lambda` is its soil's (a split soil has two)"
)]
fn breakpoints<T: Real>(
    model: &Model,
    lambda: f64,
    ground: Option<&super::terrain::TrackTerrain>,
    pieces: &[Linear<T>; 3],
    seg_x: [f64; 2],
    x_icr: Option<T>,
    wx: f64,
    r: f64,
    bp: &mut [T; MAX_BREAKS],
) -> usize {
    let l = model.vehicle.contact_length;
    let half = 0.5 * l;
    let beta = model.vehicle.road_wheel_spacing / l;
    let w_eps = model.options.slip_regularisation;
    let push = |x: T, bp: &mut [T; MAX_BREAKS], nb: &mut usize| {
        let xr = x.re();
        if xr > -half && xr < half && *nb < MAX_BREAKS {
            bp[*nb] = x;
            *nb += 1;
        }
    };
    bp[0] = T::cst(-half);
    bp[1] = T::cst(half);
    let mut nb = 2;
    if beta < 0.5 {
        push(T::cst(seg_x[0] * l), bp, &mut nb);
        push(T::cst(seg_x[1] * l), bp, &mut nb);
    } else {
        push(T::cst(0.0), bp, &mut nb);
    }
    // Lift-off points: roots of each linear piece inside its segment.
    let seg_bounds = [(-0.5, seg_x[0]), (seg_x[0], seg_x[1]), (seg_x[1], 0.5)];
    for (p, (lo, hi)) in pieces.iter().zip(seg_bounds) {
        let c1 = p.c1.re();
        if c1 != 0.0 {
            let x0 = -p.c0.re() / c1;
            if x0 > lo && x0 < hi {
                push(-p.c0 / p.c1 * l, bp, &mut nb);
            }
        }
    }
    // The edges of the soil patches' blend bands.
    if let (Some(g), Some((terrain, _))) = (ground, model.patches()) {
        g.crossings(terrain, half, &mut |x| push(T::cst(x), bp, &mut nb));
    }
    if let Some(xi) = x_icr {
        let xi_re = xi.re();
        let wx_abs = wx.abs();
        let r_abs = r.abs();
        let mut scale = (wx_abs / r_abs).max(w_eps / r_abs);
        if lambda * wx_abs < 40.0 && lambda > 0.0 {
            scale = scale.min(1.0 / (lambda * r_abs));
        }
        scale = scale.max(MIN_SCALE * l);
        push(xi, bp, &mut nb);
        let fixed = nb;
        let reach = (xi_re + half).max(half - xi_re);
        let mut s = scale;
        while s < reach && nb + 2 <= MAX_BREAKS {
            // A graded point next to a break already there would only add a sliver
            // panel: the break serves the grading as well.
            for g in [xi + s, xi - s] {
                let gr = g.re();
                if bp[..fixed].iter().all(|b| (b.re() - gr).abs() > 0.3 * s) {
                    push(g, bp, &mut nb);
                }
            }
            s *= GRADING;
        }
    }
    bp[..nb].sort_by(|a, b| a.re().total_cmp(&b.re()));
    nb
}

/// Which segment (rear 0, middle 1, front 2) a panel with midpoint `mid_nd` (in `x = X/L`)
/// lies in.
#[inline]
pub(crate) fn segment(mid_nd: f64, seg_x: [f64; 2]) -> usize {
    if mid_nd < seg_x[0] {
        0
    } else if mid_nd > seg_x[1] {
        2
    } else {
        1
    }
}

/// A track's resultants with nothing integrated yet.
pub(crate) fn empty_track<T: Real>() -> TrackForces<T> {
    TrackForces {
        traction: T::cst(0.0),
        lateral: T::cst(0.0),
        moment: T::cst(0.0),
        dissipation: T::cst(0.0),
        normal_load: T::cst(0.0),
        rolling: T::cst(0.0),
        slip_long: T::cst(0.0),
        min_normal_stress: f64::INFINITY,
        min_base_stress: f64::INFINITY,
    }
}

/// The normal loads, rolling resistance and net forces (A46–A49) from both tracks'
/// integrated stresses.
pub(crate) fn resultants<T: Real>(
    model: &Model,
    st: &Setup<T>,
    mut out: [TrackForces<T>; 2],
) -> Resultants<T> {
    let veh = &model.vehicle;
    let l = veh.contact_length;
    let (h, b) = (veh.cg_height / l, veh.tread / l);
    let w_eps = model.options.slip_regularisation;
    for (j, acc) in out.iter_mut().enumerate() {
        let t = &st.tracks[j];
        acc.min_base_stress = t.min_base_stress;
        acc.normal_load =
            normal::normal_load(veh.weight, st.cos_eta, h, b, t.side, st.gravity.1, st.f.1);
        acc.rolling = acc.normal_load * rolling_sign(t.speed, w_eps) * veh.rolling_resistance;
        acc.slip_long = t.wx;
    }
    let gravity = st.gravity;
    let weight = veh.weight;
    let force_x =
        out[0].traction + out[1].traction - out[0].rolling - out[1].rolling + gravity.0 * weight;
    let force_y = out[0].lateral + out[1].lateral + gravity.1 * weight;
    let half_b = 0.5 * veh.tread;
    let moment_z = out[0].moment + out[1].moment + (out[0].rolling - out[1].rolling) * half_b;
    Resultants {
        tracks: out,
        force_x,
        force_y,
        moment_z,
        gravity,
    }
}

/// The force evaluation written once for every [`Real`] (values and dual-number
/// Jacobians): [`evaluate_with`] for any scalar but `f64`, and the reference the `f64`
/// kernel is tested against.
pub fn evaluate_generic<T: Real>(
    model: &Model,
    inp: &Inputs<T>,
    mut sink: Option<&mut [Vec<NodeSample>; 2]>,
    rule: Rule,
) -> Resultants<T> {
    let (gl_x, gl_w) = rule_nodes(model, rule);
    let veh = &model.vehicle;
    let l = veh.contact_length;
    let half = 0.5 * l;
    let d = veh.track_width;
    let w_eps = model.options.slip_regularisation;
    let st = setup(model, inp);
    let mut out = [empty_track(), empty_track()];
    for (j, acc) in out.iter_mut().enumerate() {
        let t = &st.tracks[j];
        let (wx, speed) = (t.wx, t.speed);
        let a2 = wx * wx;
        let speed_abs = speed.abs();
        let (entry_y, entry_w) = t.entry;
        let bp = &t.bp[..t.nb];
        for k in 0..t.nb - 1 {
            let (xa, xb) = (bp[k], bp[k + 1]);
            if xb.re() - xa.re() <= 1e-12 * l {
                continue;
            }
            let mid = (xa + xb) * 0.5;
            let hw = (xb - xa) * 0.5;
            let piece = t.pieces[segment(mid.re() / l, t.seg_x)];
            for (tn, wgt) in gl_x.iter().zip(gl_w) {
                let x = mid + hw * *tn;
                let sigma = piece.at(x / l);
                let wy = super::slip::slip_lat(inp.v_y, inp.r, x, veh.cg_offset);
                let w2 = a2 + wy * wy;
                let w = w2.sqrt();
                acc.min_normal_stress = acc.min_normal_stress.min(sigma.re());
                let in_contact = sigma.re() > 0.0;
                let jrate = || {
                    shear::displacement_rate(
                        speed,
                        model.delta_i,
                        half,
                        x,
                        a2,
                        wy,
                        w,
                        entry_y,
                        entry_w,
                    )
                };
                // Out of contact the displacement is needed for the per-node data only.
                let (mix, soil_index, soil_share) = match (&t.ground, model.patches()) {
                    (Some(g), Some((terrain, mixes))) => g.at(terrain, mixes, x.re()),
                    _ => (
                        super::terrain::Mix::of(&model.soil_of[j], model.g_e_of[j]),
                        j as u16,
                        1.0,
                    ),
                };
                let (tau, tau_max, jr) = if in_contact {
                    let tau_max = soil::strength(&mix.soil(), sigma, w);
                    let jr = jrate();
                    (
                        soil::kondner_rate_form(tau_max, mix.g_e, jr, speed_abs),
                        tau_max,
                        Some(jr),
                    )
                } else {
                    (T::cst(0.0), T::cst(0.0), None)
                };
                let (dx, dy) = shear::direction(wx, wy, w2, w_eps);
                let (tx, ty) = (tau * dx, tau * dy);
                let dw = hw * (*wgt * d);
                acc.traction += tx * dw;
                acc.lateral += ty * dw;
                acc.moment += ((x - veh.cg_offset) * ty - tx * (t.side * 0.5 * veh.tread)) * dw;
                acc.dissipation += (tx * wx + ty * wy) * dw;
                if let Some(s) = sink.as_deref_mut() {
                    let sp = speed_abs.re();
                    let jr = jr.unwrap_or_else(jrate);
                    s[j].push(NodeSample {
                        x: x.re(),
                        weight: hw.re() * *wgt,
                        normal_stress: sigma.re().max(0.0),
                        normal_stress_raw: sigma.re(),
                        slip: [wx.re(), wy.re()],
                        displacement: (sp > 1e-12).then(|| jr.re() / sp),
                        strength: tau_max.re(),
                        shear: [tx.re(), ty.re()],
                        soil: soil_index,
                        soil_share,
                    });
                }
            }
        }
    }
    resultants(model, &st, out)
}

/// Evaluates the model at `inp` (values only) and collects everything each stage computed.
///
/// `time`, `pose` (`x, y, psi`) and `yaw_accel` are carried into the solution as given;
/// its physical warnings are assessed here ([`super::validity::assess`]).
#[must_use]
pub fn solution(
    model: &Model,
    inp: &Inputs<f64>,
    time: f64,
    pose: [f64; 3],
    yaw_accel: f64,
) -> super::Solution {
    let cap = MAX_BREAKS * model.gl_x.len();
    let mut nodes = [Vec::with_capacity(cap), Vec::with_capacity(cap)];
    let res = evaluate(model, inp, Some(&mut nodes));
    let power = super::power::track_power(model, &res, inp.speed);
    let [nl, nr] = nodes;
    let mk = |j: usize, nodes: Vec<NodeSample>| {
        let t = &res.tracks[j];
        super::TrackSolution {
            speed: inp.speed[j],
            slip_long: t.slip_long,
            tension: t.traction,
            lateral_force: t.lateral,
            moment: t.moment,
            normal_load: t.normal_load,
            rolling_resistance: t.rolling,
            min_normal_stress: t.min_normal_stress,
            min_base_stress: t.min_base_stress,
            dissipation: t.dissipation,
            power: power[j],
            sprocket_power: t.traction * inp.speed[j],
            nodes,
        }
    };
    let veh = &model.vehicle;
    let mut sol = super::Solution {
        time,
        velocity: [inp.v_x, inp.v_y],
        yaw_rate: inp.r,
        pose,
        acceleration: [inp.accel.0, inp.accel.1],
        yaw_accel,
        slope_gravity: [res.gravity.0, res.gravity.1],
        centres: super::slip::centres(
            inp.v_x,
            inp.v_y,
            inp.r,
            [res.tracks[0].slip_long, res.tracks[1].slip_long],
            veh.tread,
            veh.cg_offset,
        ),
        tracks: [mk(0, nl), mk(1, nr)],
        warnings: Vec::new(),
        contact: None,
    };
    sol.warnings = super::validity::assess(model, &sol);
    if let Some(at) = inp.at {
        sol.contact = super::terrain::Contact::of(model, &at);
        if at.off_grid {
            sol.warnings.push(super::Warning::OffHeightfield {
                x: at.origin[0],
                y: at.origin[1],
            });
        }
        if at.twist > super::terrain::TWIST_LIMIT {
            sol.warnings.push(super::Warning::TerrainTwist {
                angle: at.twist,
                limit: super::terrain::TWIST_LIMIT,
            });
        }
    }
    sol
}
