//! The force evaluation in plain `f64` (trial points of Newton, transient stages, output):
//! the node loop of [`forces::evaluate_generic`] written for values only, on the same
//! panels ([`forces::setup`]) and with the same libm functions, but with what is constant
//! along a track taken out of the loop:
//!
//! - the slip integral of (A40) from a node to the belt's entry point in a form without
//!   the per-node division by the path length: with `y(X) = -(v_y + r (X - C_X))` the
//!   path's end values differ by `-r len`, so the asinh term
//!   `len p asinhc(z) / 4` of [`shear::mean_slip_speed`](super::shear::mean_slip_speed)
//!   is `-(a^2 / (2 r)) asinh(z)` with `z = -r len p / (2 a^2)`;
//! - Kondner's law and the regularised direction as one factor `c = tau / sqrt(w^2 +
//!   w_eps^2)` (A3, A7–A9), so that `tau_x = c w_x`, `tau_y = c w_y`, and the resultants as
//!   four sums: `w_x Σ c`, `Σ c w_y`, `Σ (X - C_X) c w_y` and `Σ c w^2` (weights included).
//!
//! It agrees with the generic evaluation to rounding (the unit test below compares both,
//! forces and per-node data, over wide random inputs).

use super::forces::{self, Inputs, Resultants, Rule};
use super::{Model, NodeSample};

/// Below this `|z|` the asinh term uses the series of `asinh(z)/z` to `z^8` (truncation
/// below 3e-22 relative); above it `asinh(z) = ln(|z| + sqrt(1 + z^2))`, whose rounding
/// error relative to `asinh(z)` is at most about `eps / |z|`, 2e-14.
const SERIES_Z: f64 = 1e-2;

/// `asinh(z) / z` for `|z| < SERIES_Z`.
#[inline]
fn asinhc_series(z: f64) -> f64 {
    let z2 = z * z;
    1.0 + z2 * (-1.0 / 6.0 + z2 * (3.0 / 40.0 + z2 * (-5.0 / 112.0 + z2 * (35.0 / 1152.0))))
}

/// The integral `∫ w dX'` of the slip speed along a belt element's path from a node to the
/// entry point (A40, times nothing: `J = Delta_I |V_j| + this`), m^2/s, for one track.
struct SlipIntegral {
    /// `w_x^2`.
    a2: f64,
    /// `w_y`, `w` at the entry point.
    entry: (f64, f64),
    /// `-r / (2 a^2)` (zero when `a = 0`): `z = kz len p`.
    kz: f64,
    /// `-a^2 / (2 r)` (zero when `r = 0`): the factor of `asinh(z)`.
    m: f64,
}

impl SlipIntegral {
    fn new(a2: f64, r: f64, entry: (f64, f64)) -> Self {
        let kz = if a2 > 0.0 { -r / (2.0 * a2) } else { 0.0 };
        let m = if kz == 0.0 { 0.0 } else { 0.25 / kz };
        Self { a2, entry, kz, m }
    }

    /// `z` of a node with path length `len` to the entry and `p = s - q` (see
    /// [`SlipIntegral::finish`]).
    #[inline]
    fn z(&self, len: f64, p: f64) -> f64 {
        self.kz * len * p
    }

    /// At a node with path length `len` to the entry, from `s = w + w_e`, `sq = s + q`,
    /// `p = s - q`, where `q = (y + y_e)^2 / s` (`y`, `w` the node's lateral slip and slip
    /// speed, `y_e`, `w_e` the entry's), `z` ([`SlipIntegral::z`]) and
    /// `u = |z| + sqrt(1 + z^2)` (so that `asinh(z) = sgn(z) ln(u)`).
    #[inline]
    fn finish(&self, s: f64, sq: f64, p: f64, len: f64, z: f64, u: f64) -> f64 {
        if s <= 0.0 {
            return 0.0;
        }
        if self.a2 <= 0.0 || p <= 0.0 {
            return len * (sq * 0.25);
        }
        let a = z.abs();
        if a < SERIES_Z {
            len * ((sq + asinhc_series(z) * p) * 0.25)
        } else {
            let asinh = if a > 1e150 {
                z.asinh()
            } else {
                u.ln().copysign(z)
            };
            len * (sq * 0.25) + self.m * asinh
        }
    }
}

/// Nodes processed together: each pass over a block has independent iterations (the long
/// chain of square roots, divisions and logarithms of one node overlaps with the others').
const BLOCK: usize = 16;

/// The nodes of one block: position, weights and normal stress, and what the passes over
/// them compute (kept here so that the arrays are set up once per evaluation).
struct Block {
    /// `X`, m.
    x: [f64; BLOCK],
    /// Quadrature weight `hw w_k`, m.
    weight: [f64; BLOCK],
    /// `hw (w_k D)`, m^2.
    dw: [f64; BLOCK],
    /// Normal stress, Pa.
    sigma: [f64; BLOCK],
    /// Nodes in the block.
    len: usize,
    /// Lateral slip `w_y`, m/s.
    wy: [f64; BLOCK],
    /// `w^2`, m^2/s^2.
    w2: [f64; BLOCK],
    /// Slip speed `w`, m/s.
    w: [f64; BLOCK],
    /// Path length to the belt's entry point, m.
    path: [f64; BLOCK],
    /// `s + q` and `s - q` of [`SlipIntegral::finish`].
    sq: [f64; BLOCK],
    p: [f64; BLOCK],
    /// `z` and `u = |z| + sqrt(1 + z^2)` of [`SlipIntegral::finish`].
    z: [f64; BLOCK],
    u: [f64; BLOCK],
    /// `J = Delta |V_j|` (A40), m^2/s.
    jr: [f64; BLOCK],
    /// `tau_M` (A2), Pa.
    strength: [f64; BLOCK],
    /// `tau / sqrt(w^2 + w_eps^2)`, Pa s/m.
    c: [f64; BLOCK],
}

impl Block {
    fn new() -> Self {
        Self {
            x: [0.0; BLOCK],
            weight: [0.0; BLOCK],
            dw: [0.0; BLOCK],
            sigma: [0.0; BLOCK],
            len: 0,
            wy: [0.0; BLOCK],
            w2: [0.0; BLOCK],
            w: [0.0; BLOCK],
            path: [0.0; BLOCK],
            sq: [0.0; BLOCK],
            p: [0.0; BLOCK],
            z: [0.0; BLOCK],
            u: [0.0; BLOCK],
            jr: [0.0; BLOCK],
            strength: [0.0; BLOCK],
            c: [0.0; BLOCK],
        }
    }
}

/// What one track's nodes share.
struct Track<'a> {
    model: &'a Model,
    /// `w_x`, `w_x^2`, `|V|`, `Delta_I |V|`.
    wx: f64,
    a2: f64,
    speed_abs: f64,
    j0: f64,
    forward: bool,
    integral: SlipIntegral,
    v_y: f64,
    r: f64,
}

/// Running sums of one track: `Σ c dw`, `Σ c w_y dw`, `Σ (X - C_X) c w_y dw`, `Σ c w^2 dw`.
#[derive(Default)]
struct Sums {
    x: f64,
    y: f64,
    m: f64,
    d: f64,
}

impl Track<'_> {
    /// Integrates the nodes of `blk` into `sums`; per-node data to `sink` if given.
    #[inline]
    fn block(&self, blk: &mut Block, sums: &mut Sums, sink: Option<&mut Vec<NodeSample>>) {
        let model = self.model;
        let soil = &model.soil;
        let veh = &model.vehicle;
        let half = 0.5 * veh.contact_length;
        let cg = veh.cg_offset;
        let w_eps = model.options.slip_regularisation;
        let w_eps2 = w_eps * w_eps;
        let (ey, ew) = self.integral.entry;
        let n = blk.len;
        // Slip, slip speed and the arguments of the slip integral.
        for i in 0..n {
            let x = blk.x[i];
            let wy = -(self.v_y + self.r * (x - cg));
            let w2 = self.a2 + wy * wy;
            let w = w2.sqrt();
            blk.wy[i] = wy;
            blk.w2[i] = w2;
            blk.w[i] = w;
            blk.path[i] = if self.forward { half - x } else { x + half };
            let s = w + ew;
            let ys = wy + ey;
            let q = ys * ys / s;
            let p = s - q;
            blk.sq[i] = s + q;
            blk.p[i] = p;
            let z = self.integral.z(blk.path[i], p);
            blk.z[i] = z;
            blk.u[i] = z.abs() + (z * z + 1.0).sqrt();
        }
        // The slip integral and the exponentials of (A2).
        for i in 0..n {
            let w = blk.w[i];
            let (sq, p, len) = (blk.sq[i], blk.p[i], blk.path[i]);
            blk.jr[i] = self.j0 + self.integral.finish(w + ew, sq, p, len, blk.z[i], blk.u[i]);
            let sigma = blk.sigma[i];
            blk.strength[i] = if sigma > 0.0 {
                let lw = w * soil.lambda;
                let rate = if lw > 40.0 {
                    soil.c_d
                } else {
                    (1.0 - (-lw).exp()) * soil.c_d
                };
                let tm = rate + soil.a - (sigma * (-soil.n)).exp() * soil.m;
                if tm < 0.0 { 0.0 } else { tm }
            } else {
                0.0
            };
        }
        // Kondner's law and the direction (A3, A7–A9), and the sums.
        for i in 0..n {
            let tm = blk.strength[i];
            let gj = blk.jr[i] * model.g_e;
            let den = tm * self.speed_abs + gj;
            let ci = tm * gj / (den * (blk.w2[i] + w_eps2).sqrt());
            let c = if den <= 0.0 { 0.0 } else { ci };
            blk.c[i] = c;
            let cd = c * blk.dw[i];
            sums.x += cd;
            sums.y += cd * blk.wy[i];
            sums.m += (blk.x[i] - cg) * (cd * blk.wy[i]);
            sums.d += cd * blk.w2[i];
        }
        if let Some(s) = sink {
            for i in 0..n {
                let sigma = blk.sigma[i];
                let (c, wy) = (blk.c[i], blk.wy[i]);
                s.push(NodeSample {
                    x: blk.x[i],
                    weight: blk.weight[i],
                    normal_stress: sigma.max(0.0),
                    normal_stress_raw: sigma,
                    slip: [self.wx, wy],
                    displacement: (self.speed_abs > 1e-12).then(|| blk.jr[i] / self.speed_abs),
                    strength: blk.strength[i],
                    shear: [c * self.wx, c * wy],
                });
            }
        }
    }
}

/// [`forces::evaluate_with`] in `f64`.
pub(crate) fn evaluate(
    model: &Model,
    inp: &Inputs<f64>,
    mut sink: Option<&mut [Vec<NodeSample>; 2]>,
    rule: Rule,
) -> Resultants<f64> {
    let (gl_x, gl_w) = forces::rule_nodes(model, rule);
    let veh = &model.vehicle;
    let l = veh.contact_length;
    let inv_l = 1.0 / l;
    let d = veh.track_width;
    let st = forces::setup(model, inp);
    let mut out = [forces::empty_track(), forces::empty_track()];
    let mut blk = Block::new();
    for (j, acc) in out.iter_mut().enumerate() {
        let t = &st.tracks[j];
        let (wx, speed) = (t.wx, t.speed);
        let a2 = wx * wx;
        let speed_abs = speed.abs();
        let track = Track {
            model,
            wx,
            a2,
            speed_abs,
            j0: speed_abs * model.delta_i,
            forward: speed >= 0.0,
            integral: SlipIntegral::new(a2, inp.r, t.entry),
            v_y: inp.v_y,
            r: inp.r,
        };
        let mut sums = Sums::default();
        let mut min_sigma = f64::INFINITY;
        let bp = &t.bp[..t.nb];
        blk.len = 0;
        for k in 0..t.nb - 1 {
            let (xa, xb) = (bp[k], bp[k + 1]);
            if xb - xa <= 1e-12 * l {
                continue;
            }
            let mid = (xa + xb) * 0.5;
            let hw = (xb - xa) * 0.5;
            let piece = t.pieces[forces::segment(mid / l, t.seg_x)];
            let c1 = piece.c1 * inv_l;
            for (tn, wgt) in gl_x.iter().zip(gl_w) {
                let x = mid + hw * *tn;
                let sigma = piece.c0 + c1 * x;
                min_sigma = min_sigma.min(sigma);
                let i = blk.len;
                blk.x[i] = x;
                blk.weight[i] = hw * *wgt;
                blk.dw[i] = hw * (*wgt * d);
                blk.sigma[i] = sigma;
                blk.len += 1;
                if blk.len == BLOCK {
                    track.block(&mut blk, &mut sums, sink.as_deref_mut().map(|s| &mut s[j]));
                    blk.len = 0;
                }
            }
        }
        if blk.len > 0 {
            track.block(&mut blk, &mut sums, sink.as_deref_mut().map(|s| &mut s[j]));
        }
        acc.traction = wx * sums.x;
        acc.lateral = sums.y;
        acc.moment = sums.m - (t.side * 0.5 * veh.tread) * acc.traction;
        acc.dissipation = sums.d;
        acc.min_normal_stress = min_sigma;
    }
    forces::resultants(model, &st, out)
}

#[cfg(test)]
mod tests {
    use super::super::forces::{Inputs, Resultants, Rule, evaluate_generic, evaluate_with};
    use super::super::{Dual, Ground, Model, NodeSample, Options, TensionRule};
    use crate::presets;

    /// A small deterministic generator (xorshift64*), uniform in `[lo, hi)`.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn in_range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
        /// Mostly uniform in `[-a, a]`, sometimes exactly zero or tiny.
        fn signed(&mut self, a: f64) -> f64 {
            match (self.next() * 10.0) as u32 {
                0 => 0.0,
                1 => self.in_range(-1e-9, 1e-9),
                _ => self.in_range(-a, a),
            }
        }
    }

    fn random_model(g: &mut Rng) -> Model {
        let mut v = presets::m113();
        v.cg_offset = g.in_range(-0.3, 0.3);
        v.road_wheel_spacing = g.in_range(0.14, 1.3);
        v.cg_height = g.in_range(0.3, 1.5);
        let mut s = presets::soil_139_144();
        s.a *= g.in_range(0.3, 3.0);
        s.m = s.a * g.in_range(0.0, 1.0);
        s.n = if g.next() < 0.2 {
            0.0
        } else {
            s.n * g.in_range(0.1, 10.0)
        };
        s.c_d = if g.next() < 0.2 {
            0.0
        } else {
            s.c_d * g.in_range(0.1, 3.0)
        };
        s.lambda = if g.next() < 0.2 {
            0.0
        } else {
            s.lambda * g.in_range(0.01, 10.0)
        };
        s.g *= g.in_range(0.01, 100.0);
        let rules = [TensionRule::Belt, TensionRule::Paper, TensionRule::Off];
        let options = Options {
            tension: rules[(g.next() * 3.0) as usize],
            nodes_per_panel: [2, 3, 6, 9][(g.next() * 4.0) as usize],
            ..Options::default()
        };
        let ground = if g.next() < 0.5 {
            Ground::default()
        } else {
            Ground {
                slope: g.in_range(0.0, 0.5),
                aspect: g.in_range(-3.2, 3.2),
            }
        };
        Model::new(v, s, ground, options).expect("valid")
    }

    fn random_inputs(g: &mut Rng, weight: f64) -> Inputs<f64> {
        let left = g.signed(12.0);
        let right = if g.next() < 0.1 { left } else { g.signed(12.0) };
        let (v_x, v_y, r) = (g.signed(12.0), g.signed(2.0), g.signed(2.0));
        Inputs {
            speed: [left, right],
            v_x,
            v_y,
            r,
            accel: (g.signed(6.0), g.signed(6.0)),
            psi: g.in_range(-7.0, 7.0),
            tension: [g.signed(0.5 * weight), g.signed(0.5 * weight)],
            slip: (g.next() < 0.5).then(|| [g.signed(3.0), g.signed(3.0)]),
        }
    }

    fn close(a: f64, b: f64, scale: f64) -> bool {
        (a - b).abs() <= 1e-12 * (scale + a.abs().max(b.abs()))
    }

    fn assert_forces_agree(m: &Model, a: &Resultants<f64>, b: &Resultants<f64>, what: &str) {
        let (w, l) = (m.vehicle.weight, m.vehicle.contact_length);
        let pairs = [
            (a.force_x, b.force_x, w),
            (a.force_y, b.force_y, w),
            (a.moment_z, b.moment_z, w * l),
        ];
        for (k, (x, y, s)) in pairs.into_iter().enumerate() {
            assert!(close(x, y, s), "{what}: resultant {k}: {x} vs {y}");
        }
        for (ta, tb) in a.tracks.iter().zip(&b.tracks) {
            let fields = [
                (ta.traction, tb.traction, w),
                (ta.lateral, tb.lateral, w),
                (ta.moment, tb.moment, w * l),
                (ta.dissipation, tb.dissipation, w),
                (ta.normal_load, tb.normal_load, w),
                (ta.rolling, tb.rolling, w),
                (ta.slip_long, tb.slip_long, 1.0),
                (ta.min_normal_stress, tb.min_normal_stress, w),
                (ta.min_base_stress, tb.min_base_stress, w),
            ];
            for (k, (x, y, s)) in fields.into_iter().enumerate() {
                assert!(close(x, y, s), "{what}: track field {k}: {x} vs {y}");
            }
        }
    }

    fn assert_nodes_agree(a: &NodeSample, b: &NodeSample, stress: f64, what: &str) {
        let pairs = [
            (a.x, b.x, 1.0),
            (a.weight, b.weight, 1.0),
            (a.normal_stress, b.normal_stress, stress),
            (a.normal_stress_raw, b.normal_stress_raw, stress),
            (a.slip[0], b.slip[0], 1.0),
            (a.slip[1], b.slip[1], 1.0),
            (a.strength, b.strength, stress),
            (a.shear[0], b.shear[0], stress),
            (a.shear[1], b.shear[1], stress),
        ];
        for (k, (x, y, s)) in pairs.into_iter().enumerate() {
            assert!(close(x, y, s), "{what}: node field {k}: {x} vs {y}");
        }
        match (a.displacement, b.displacement) {
            (Some(x), Some(y)) => assert!(close(x, y, 0.0), "{what}: displacement {x} vs {y}"),
            (None, None) => {}
            other => panic!("{what}: displacement {other:?}"),
        }
    }

    /// The kernel against the generic evaluation in `f64` (and the value part of the
    /// dual-number one) over random vehicles, soils, rules, slopes and motions, forces and
    /// per-node data, both quadrature rules: equal to 1e-12 relative.
    #[test]
    fn kernel_matches_the_generic_evaluation() {
        let mut g = Rng(0x9e37_79b9_7f4a_7c15);
        let mut checked_nodes = 0;
        for case in 0..3000 {
            let m = random_model(&mut g);
            let inp = random_inputs(&mut g, m.vehicle.weight);
            let stress = m.vehicle.weight / (m.vehicle.track_width * m.vehicle.contact_length);
            for rule in [Rule::Fine, Rule::Jacobian] {
                let what = format!("case {case} {rule:?} {inp:?}");
                let mut sink_k = [Vec::new(), Vec::new()];
                let mut sink_g = [Vec::new(), Vec::new()];
                let k = evaluate_with(&m, &inp, Some(&mut sink_k), rule);
                let generic = evaluate_generic(&m, &inp, Some(&mut sink_g), rule);
                assert_forces_agree(&m, &k, &generic, &what);
                for (nk, ng) in sink_k.iter().zip(&sink_g) {
                    assert_eq!(nk.len(), ng.len(), "{what}");
                    for (a, b) in nk.iter().zip(ng) {
                        assert_nodes_agree(a, b, stress, &what);
                    }
                    checked_nodes += nk.len();
                }
                // Without a sink the kernel gives the same forces.
                let bare = evaluate_with(&m, &inp, None, rule);
                assert_forces_agree(&m, &bare, &k, &what);
            }
            // The dual-number evaluation's values are the generic ones.
            let lift = |x: f64| Dual::<5>::var(x, 0);
            let dual_inp = Inputs {
                speed: inp.speed.map(lift),
                v_x: lift(inp.v_x),
                v_y: lift(inp.v_y),
                r: lift(inp.r),
                accel: (lift(inp.accel.0), lift(inp.accel.1)),
                psi: lift(inp.psi),
                tension: inp.tension.map(lift),
                slip: inp.slip.map(|s| s.map(lift)),
            };
            let d = evaluate_with(&m, &dual_inp, None, Rule::Fine);
            let k = evaluate_with(&m, &inp, None, Rule::Fine);
            let w = m.vehicle.weight;
            assert!(close(d.force_x.re, k.force_x, w), "case {case}");
            assert!(close(d.force_y.re, k.force_y, w), "case {case}");
            assert!(close(
                d.moment_z.re,
                k.moment_z,
                w * m.vehicle.contact_length
            ));
        }
        assert!(checked_nodes > 100_000, "{checked_nodes}");
    }
}
