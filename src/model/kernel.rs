//! The force evaluation in plain `f64` (trial points of Newton, transient stages, output)
//! and in dual numbers (Newton's Jacobians): the node loop of [`forces::evaluate_generic`]
//! on the same panels ([`forces::setup`]) and with the same libm functions, but with what
//! is constant along a track taken out of the loop:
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
//! It agrees with the generic evaluation to rounding (the unit tests below compare both
//! over wide random inputs: in `f64` the forces and per-node data, in dual numbers the
//! forces and their derivatives with respect to every input). In dual numbers the saving
//! matters most: every operation carries all the derivatives, and the rearranged loop has
//! no `asinhc`/`log1p` and fewer divisions per node than the generic one.

use super::forces::{self, Inputs, Resultants, Rule};
use super::terrain::{Mix, TrackTerrain};
use super::{Model, NodeSample, Real};

/// Below this `|z|` the asinh term uses the series of `asinh(z)/z` to `z^8` (truncation
/// below 3e-22 relative); above it `asinh(z) = ln(|z| + sqrt(1 + z^2))`, whose rounding
/// error relative to `asinh(z)` is at most about `eps / |z|`, 2e-14.
const SERIES_Z: f64 = 1e-2;

/// `asinh(z) / z` for `|z| < SERIES_Z`.
#[inline]
fn asinhc_series<T: Real>(z: T) -> T {
    let z2 = z * z;
    (z2 * ((z2 * ((z2 * ((z2 * (35.0 / 1152.0)) + (-5.0 / 112.0))) + (3.0 / 40.0))) + (-1.0 / 6.0)))
        + 1.0
}

/// The integral `∫ w dX'` of the slip speed along a belt element's path from a node to the
/// entry point (A40, times nothing: `J = Delta_I |V_j| + this`), m^2/s, for one track.
struct SlipIntegral<T> {
    /// `w_x^2`.
    a2: T,
    /// `w_y`, `w` at the entry point.
    entry: (T, T),
    /// `-r / (2 a^2)` (zero when `a = 0`): `z = kz len p`.
    kz: T,
    /// `-a^2 / (2 r)` (zero when `r = 0`): the factor of `asinh(z)`.
    m: T,
}

impl<T: Real> SlipIntegral<T> {
    fn new(a2: T, r: T, entry: (T, T)) -> Self {
        let kz = if a2.re() > 0.0 {
            -r / (a2 * 2.0)
        } else {
            T::cst(0.0)
        };
        let m = if kz.re() == 0.0 {
            T::cst(0.0)
        } else {
            T::cst(0.25) / kz
        };
        Self { a2, entry, kz, m }
    }

    /// `z` of a node with path length `len` to the entry and `p = s - q` (see
    /// [`SlipIntegral::finish`]).
    #[inline]
    fn z(&self, len: T, p: T) -> T {
        self.kz * len * p
    }

    /// At a node with path length `len` to the entry, from `s = w + w_e`, `sq = s + q`,
    /// `p = s - q`, where `q = (y + y_e)^2 / s` (`y`, `w` the node's lateral slip and slip
    /// speed, `y_e`, `w_e` the entry's), `z` ([`SlipIntegral::z`]) and
    /// `u = |z| + sqrt(1 + z^2)` (so that `asinh(z) = sgn(z) ln(u)`).
    #[inline]
    fn finish(&self, s: T, sq: T, p: T, len: T, z: T, u: T) -> T {
        if s.re() <= 0.0 {
            return T::cst(0.0);
        }
        if self.a2.re() <= 0.0 || p.re() <= 0.0 {
            return len * (sq * 0.25);
        }
        let a = z.re().abs();
        if a < SERIES_Z {
            len * ((sq + asinhc_series(z) * p) * 0.25)
        } else {
            let asinh = if a > 1e150 {
                z.asinh()
            } else {
                u.ln().with_sign_of(z.re())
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
struct Block<T> {
    /// `X`, m.
    x: [T; BLOCK],
    /// Quadrature weight `hw w_k` (value), m.
    weight: [f64; BLOCK],
    /// `hw (w_k D)`, m^2.
    dw: [T; BLOCK],
    /// Normal stress, Pa.
    sigma: [T; BLOCK],
    /// Nodes in the block.
    len: usize,
    /// Lateral slip `w_y`, m/s.
    wy: [T; BLOCK],
    /// `w^2`, m^2/s^2.
    w2: [T; BLOCK],
    /// Slip speed `w`, m/s.
    w: [T; BLOCK],
    /// Path length to the belt's entry point, m.
    path: [T; BLOCK],
    /// `s + q` and `s - q` of [`SlipIntegral::finish`].
    sq: [T; BLOCK],
    p: [T; BLOCK],
    /// `z` and `u = |z| + sqrt(1 + z^2)` of [`SlipIntegral::finish`].
    z: [T; BLOCK],
    u: [T; BLOCK],
    /// `J = Delta |V_j|` (A40), m^2/s.
    jr: [T; BLOCK],
    /// `tau_M` (A2), Pa.
    strength: [T; BLOCK],
    /// `tau / sqrt(w^2 + w_eps^2)`, Pa s/m.
    c: [T; BLOCK],
    /// The soil at each node and which prevails (its index and share), when the track
    /// meets a terrain's patches.
    mix: [(Mix, u16, f32); BLOCK],
}

impl<T: Real> Block<T> {
    fn new() -> Self {
        Self {
            x: [T::cst(0.0); BLOCK],
            weight: [0.0; BLOCK],
            dw: [T::cst(0.0); BLOCK],
            sigma: [T::cst(0.0); BLOCK],
            len: 0,
            wy: [T::cst(0.0); BLOCK],
            w2: [T::cst(0.0); BLOCK],
            w: [T::cst(0.0); BLOCK],
            path: [T::cst(0.0); BLOCK],
            sq: [T::cst(0.0); BLOCK],
            p: [T::cst(0.0); BLOCK],
            z: [T::cst(0.0); BLOCK],
            u: [T::cst(0.0); BLOCK],
            jr: [T::cst(0.0); BLOCK],
            strength: [T::cst(0.0); BLOCK],
            c: [T::cst(0.0); BLOCK],
            mix: [(Mix::ZERO, 0, 1.0); BLOCK],
        }
    }
}

/// What one track's nodes share.
struct Track<'a, T> {
    model: &'a Model,
    /// The soil under the whole contact (the track's own, or a patch covering it), with
    /// its `G_e`, and its index ([`super::terrain::Terrain::soil_name`]).
    consts: Mix,
    index: usize,
    /// The patches whose edges cross the contact, if any: then the soil is looked up node
    /// by node.
    ground: Option<TrackTerrain>,
    /// `w_x`, `w_x^2`, `|V|`, `Delta_I |V|`.
    wx: T,
    a2: T,
    speed_abs: T,
    j0: T,
    forward: bool,
    integral: SlipIntegral<T>,
    v_y: T,
    r: T,
}

/// Running sums of one track: `Σ c dw`, `Σ c w_y dw`, `Σ (X - C_X) c w_y dw`, `Σ c w^2 dw`.
struct Sums<T> {
    x: T,
    y: T,
    m: T,
    d: T,
}

impl<T: Real> Sums<T> {
    fn zero() -> Self {
        let z = T::cst(0.0);
        Self {
            x: z,
            y: z,
            m: z,
            d: z,
        }
    }
}

impl<T: Real> Track<'_, T> {
    /// Integrates the nodes of `blk` into `sums`; per-node data to `sink` if given.
    #[inline]
    fn block(&self, blk: &mut Block<T>, sums: &mut Sums<T>, sink: Option<&mut Vec<NodeSample>>) {
        let model = self.model;
        let soil = &self.consts;
        let veh = &model.vehicle;
        let half = 0.5 * veh.contact_length;
        let cg = veh.cg_offset;
        let w_eps = model.options.slip_regularisation;
        let w_eps2 = w_eps * w_eps;
        let (ey, ew) = self.integral.entry;
        let n = blk.len;
        let varied = self.ground.is_some();
        if let (Some(g), Some((terrain, mixes))) = (&self.ground, model.patches()) {
            for i in 0..n {
                blk.mix[i] = g.at(terrain, mixes, blk.x[i].re());
            }
        }
        // Slip, slip speed and the arguments of the slip integral.
        for i in 0..n {
            let x = blk.x[i];
            let wy = -(self.v_y + self.r * (x - cg));
            let w2 = self.a2 + wy * wy;
            let w = w2.sqrt();
            blk.wy[i] = wy;
            blk.w2[i] = w2;
            blk.w[i] = w;
            blk.path[i] = if self.forward { -x + half } else { x + half };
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
            let (lambda, c_d, a, nn, m) = if varied {
                let k = &blk.mix[i].0;
                (k.lambda, k.c_d, k.a, k.n, k.m)
            } else {
                (soil.lambda, soil.c_d, soil.a, soil.n, soil.m)
            };
            blk.strength[i] = if sigma.re() > 0.0 {
                let lw = w * lambda;
                let rate = if lw.re() > 40.0 {
                    T::cst(c_d)
                } else {
                    (-(-lw).exp() + 1.0) * c_d
                };
                let tm = rate + a - (sigma * (-nn)).exp() * m;
                if tm.re() < 0.0 { T::cst(0.0) } else { tm }
            } else {
                T::cst(0.0)
            };
        }
        // Kondner's law and the direction (A3, A7–A9), and the sums.
        for i in 0..n {
            let tm = blk.strength[i];
            let g_e = if varied { blk.mix[i].0.g_e } else { soil.g_e };
            let gj = blk.jr[i] * g_e;
            let den = tm * self.speed_abs + gj;
            let c = if den.re() <= 0.0 {
                T::cst(0.0)
            } else {
                tm * gj / (den * (blk.w2[i] + w_eps2).sqrt())
            };
            blk.c[i] = c;
            let cd = c * blk.dw[i];
            sums.x += cd;
            sums.y += cd * blk.wy[i];
            sums.m += (blk.x[i] - cg) * (cd * blk.wy[i]);
            sums.d += cd * blk.w2[i];
        }
        if let Some(s) = sink {
            for i in 0..n {
                let sigma = blk.sigma[i].re();
                let (c, wy, wx) = (blk.c[i].re(), blk.wy[i].re(), self.wx.re());
                let speed_abs = self.speed_abs.re();
                s.push(NodeSample {
                    x: blk.x[i].re(),
                    weight: blk.weight[i],
                    normal_stress: sigma.max(0.0),
                    normal_stress_raw: sigma,
                    slip: [wx, wy],
                    displacement: (speed_abs > 1e-12).then(|| blk.jr[i].re() / speed_abs),
                    strength: blk.strength[i].re(),
                    shear: [c * wx, c * wy],
                    soil: if varied {
                        blk.mix[i].1
                    } else {
                        self.index as u16
                    },
                    soil_share: if varied { blk.mix[i].2 } else { 1.0 },
                });
            }
        }
    }
}

/// [`forces::evaluate_with`] in `f64` and in dual numbers.
pub(crate) fn evaluate<T: Real>(
    model: &Model,
    inp: &Inputs<T>,
    mut sink: Option<&mut [Vec<NodeSample>; 2]>,
    rule: Rule,
) -> Resultants<T> {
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
        let ground = t.ground;
        let (consts, index) = ground
            .as_ref()
            .map_or((Mix::of(&model.soil_of[j], model.g_e_of[j]), j), |g| {
                (g.base, g.base_index)
            });
        let track = Track {
            model,
            consts,
            index,
            ground: ground.filter(TrackTerrain::varies),
            wx,
            a2,
            speed_abs,
            j0: speed_abs * model.delta_i,
            forward: speed.re() >= 0.0,
            integral: SlipIntegral::new(a2, inp.r, t.entry),
            v_y: inp.v_y,
            r: inp.r,
        };
        let mut sums = Sums::zero();
        let mut min_sigma = f64::INFINITY;
        let bp = &t.bp[..t.nb];
        blk.len = 0;
        for k in 0..t.nb - 1 {
            let (xa, xb) = (bp[k], bp[k + 1]);
            if xb.re() - xa.re() <= 1e-12 * l {
                continue;
            }
            let mid = (xa + xb) * 0.5;
            let hw = (xb - xa) * 0.5;
            let piece = t.pieces[forces::segment(mid.re() / l, t.seg_x)];
            let c1 = piece.c1 * inv_l;
            for (tn, wgt) in gl_x.iter().zip(gl_w) {
                let x = mid + hw * *tn;
                let sigma = piece.c0 + c1 * x;
                min_sigma = min_sigma.min(sigma.re());
                let i = blk.len;
                blk.x[i] = x;
                blk.weight[i] = hw.re() * *wgt;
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
        acc.moment = sums.m - acc.traction * (t.side * 0.5 * veh.tread);
        acc.dissipation = sums.d;
        acc.min_normal_stress = min_sigma;
    }
    forces::resultants(model, &st, out)
}

#[cfg(test)]
mod tests {
    use super::super::forces::{Inputs, Resultants, Rule, evaluate_generic, evaluate_with};
    use super::super::terrain::{Fit, Locale, NamedSoil, Patch, Shape, Terrain};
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
        let m = Model::new(v, s, ground, options).expect("valid");
        if g.next() < 0.3 {
            m.with_terrain(Some(std::sync::Arc::new(random_terrain(g))))
                .expect("valid terrain")
        } else {
            m
        }
    }

    /// Two to four patches of other soils near the origin, some with sharp edges.
    fn random_terrain(g: &mut Rng) -> Terrain {
        let mut soils = Vec::new();
        let mut patches = Vec::new();
        for k in 0..(2 + (g.next() * 3.0) as usize) {
            let mut s = presets::soil_139_144();
            s.a *= g.in_range(0.3, 3.0);
            s.m = s.a * g.in_range(0.0, 1.0);
            s.lambda *= g.in_range(0.1, 10.0);
            s.g *= g.in_range(0.1, 10.0);
            soils.push(NamedSoil {
                name: format!("s{k}"),
                soil: s,
            });
            let (x, y) = (g.in_range(-4.0, 4.0), g.in_range(-3.0, 3.0));
            let shape = match (g.next() * 3.0) as u32 {
                0 => Shape::Rect([x, y, x + g.in_range(0.5, 6.0), y + g.in_range(0.5, 6.0)]),
                1 => Shape::Circle([x, y, g.in_range(0.3, 4.0)]),
                _ => Shape::Polygon(vec![[x, y], [x + 3.0, y - 1.0], [x + 1.0, y + 2.5]]),
            };
            let blend = if g.next() < 0.3 {
                0.0
            } else {
                g.in_range(0.01, 1.5)
            };
            patches.push(Patch {
                shape,
                soil: k,
                blend,
            });
        }
        Terrain {
            base_names: ["l".into(), "r".into()],
            soils,
            patches,
            heights: None,
        }
    }

    /// A pose near the patches and, half the time, a local plane of a height grid.
    fn random_locale(g: &mut Rng) -> Locale {
        let pose = [
            g.in_range(-3.0, 3.0),
            g.in_range(-3.0, 3.0),
            g.in_range(-3.2, 3.2),
        ];
        if g.next() < 0.5 {
            Locale::on_plane(pose)
        } else {
            let fit = Fit {
                gradient: [g.in_range(-0.4, 0.4), g.in_range(-0.4, 0.4)],
                height: 0.0,
                twist: 0.0,
                off_grid: false,
            };
            Locale::on_grid(pose, &fit)
        }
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
            at: None,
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
        assert_eq!(
            (a.soil, a.soil_share),
            (b.soil, b.soil_share),
            "{what}: node soil"
        );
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
            let mut inp = random_inputs(&mut g, m.vehicle.weight);
            if m.terrain.is_some() {
                inp.at = Some(random_locale(&mut g));
            }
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
                at: inp.at,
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

    /// Whether dual numbers `a` and `b` agree: values as [`close`], and each derivative to
    /// `tol` relative to the largest derivative of either, or to `scale / unit[k]` for the
    /// `k`-th input whose smallest meaningful change is `unit[k]`. (Derivatives of a
    /// rearranged sum round differently; breakpoints that move fast with an input, such as
    /// the hull ICR `-v_y / r` at a tiny yaw rate, make per-node terms that cancel to
    /// rounding noise.)
    fn dual_close(a: &Dual<5>, b: &Dual<5>, scale: f64, unit: &[f64; 5], tol: f64) -> bool {
        let big =
            a.du.iter()
                .chain(&b.du)
                .fold(0.0_f64, |m, v| m.max(v.abs()));
        close(a.re, b.re, scale)
            && (0..5).all(|k| (a.du[k] - b.du[k]).abs() <= tol * (big + scale / unit[k]))
    }

    /// The kernel in dual numbers (what Newton's Jacobians use) against the generic
    /// evaluation in dual numbers: values and derivatives with respect to every input,
    /// over random vehicles, soils, rules, slopes and motions, both rules.
    #[test]
    fn dual_kernel_matches_the_generic_derivatives() {
        let mut g = Rng(0x2545_f491_4f6c_dd1d);
        let mut compared = 0;
        for case in 0..3000 {
            let m = random_model(&mut g);
            let inp = random_inputs(&mut g, m.vehicle.weight);
            let var = |x: f64, k: usize| Dual::<5>::var(x, k);
            let cst = |x: f64| Dual::<5>::var(x, 5);
            // The motion and tensions as unknowns, then the track speeds, accelerations, yaw
            // and slips.
            let by_motion = Inputs {
                speed: inp.speed.map(cst),
                v_x: var(inp.v_x, 0),
                v_y: var(inp.v_y, 1),
                r: var(inp.r, 2),
                accel: (cst(inp.accel.0), cst(inp.accel.1)),
                psi: cst(inp.psi),
                tension: [var(inp.tension[0], 3), var(inp.tension[1], 4)],
                slip: inp.slip.map(|s| s.map(cst)),
                at: inp.at,
            };
            let by_drive = Inputs {
                speed: [var(inp.speed[0], 0), var(inp.speed[1], 1)],
                v_x: cst(inp.v_x),
                v_y: cst(inp.v_y),
                r: cst(inp.r),
                accel: (var(inp.accel.0, 2), var(inp.accel.1, 3)),
                psi: var(inp.psi, 4),
                tension: inp.tension.map(cst),
                slip: inp.slip.map(|s| [var(s[0], 4), var(s[1], 0)]),
                at: inp.at,
            };
            let (w, l) = (m.vehicle.weight, m.vehicle.contact_length);
            let eps = m.options.slip_regularisation;
            // The smallest meaningful change of each input. Where the yaw rate is tiny the
            // hull ICR `X_I = C_X - v_y / r` (a breakpoint) moves by `1/|r|` per unit of
            // `v_y`: the per-node terms that cancel grow with it, and so does their rounding.
            let icr_speed = if inp.r == 0.0 {
                [0.0, 0.0]
            } else {
                [1.0 / inp.r.abs(), (inp.v_y / (inp.r * inp.r)).abs()]
            };
            let moving = |k: usize| 1.0 / (1.0 + 1e-5 * icr_speed[k] / l);
            let units = [
                [eps, eps * moving(0), eps / l * moving(1), w, w],
                [eps, eps, 1e-3, 1e-3, eps],
            ];
            for ((which, dinp), unit) in [("motion", by_motion), ("drive", by_drive)]
                .into_iter()
                .zip(&units)
            {
                for rule in [Rule::Fine, Rule::Jacobian] {
                    let k = evaluate_with(&m, &dinp, None, rule);
                    let generic = evaluate_generic(&m, &dinp, None, rule);
                    let what = format!("case {case} {which} {rule:?} {inp:?}");
                    let mut pairs = vec![
                        (k.force_x, generic.force_x, w, "force_x"),
                        (k.force_y, generic.force_y, w, "force_y"),
                        (k.moment_z, generic.moment_z, w * l, "moment_z"),
                    ];
                    for (a, b) in k.tracks.iter().zip(&generic.tracks) {
                        pairs.push((a.traction, b.traction, w, "traction"));
                        pairs.push((a.lateral, b.lateral, w, "lateral"));
                        pairs.push((a.moment, b.moment, w * l, "moment"));
                        pairs.push((a.dissipation, b.dissipation, w, "dissipation"));
                    }
                    for (a, b, scale, name) in pairs {
                        assert!(
                            dual_close(&a, &b, scale, unit, 1e-9),
                            "{what}: {name}: {a:?} vs {b:?}"
                        );
                        compared += 1;
                    }
                }
            }
        }
        assert!(compared > 100_000, "{compared}");
    }
}
