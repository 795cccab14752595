//! Ground that varies over the world (docs/model.md section 14): named soils laid in
//! patches, and a grid of heights whose local plane each step of a transient run takes for
//! the slope of (A50–A58).
//!
//! The core reads no files: the scene layer reads the height grid and the patches and hands
//! the model a [`Terrain`] ([`super::Model::with_terrain`]).
//!
//! # Coordinates
//!
//! Patches and heights live in the frame the run's pose `(x, y, psi)` lives in. On a plane
//! (no height grid) that is the plane's own frame, as for every run without a terrain. On a
//! height grid it is the map: `x`, `y` horizontal, `psi` the compass heading of the hull's
//! axis measured counter-clockwise from map x, heights up.
//!
//! # Soil at a node
//!
//! A quadrature node at body `X` of track `j` stands at `origin + (X - C_X) a + s_j (B/2) b`
//! ([`Locale`]). Outside every patch its soil is the track's own (`soil_left` /
//! `soil_right`, or the base soil); each patch in order then blends its soil in with the
//! weight `w(d)` of the node's signed distance `d` to the patch's edge (negative inside):
//! `w = 1` inside by more than `blend / 2`, `0` outside by more than that, a smoothstep in
//! between (a step at `d = 0` when `blend = 0`). The blend is of the soil constants
//! (`A`, `M`, `N`, `C_d`, `Lambda`, `G_e`); where `w` is 0 or 1 a node's constants are
//! exactly one soil's. The panels of a track are split where `d = ±blend/2` (where `d = 0`
//! for a sharp edge), so that an edge inside the contact is integrated as accurately as
//! the rest.

use super::params::{ParamError, Soil};
use super::{Dimension, Side};

/// Points along each track and across it where the height grid is sampled for the plane.
const FIT_ALONG: usize = 9;
/// Points across a track for the plane fit.
const FIT_ACROSS: usize = 3;
/// Twist between the planes under the two tracks above which a state is flagged
/// (`terrain-twist`), rad (3 deg).
pub const TWIST_LIMIT: f64 = 3.0 * std::f64::consts::PI / 180.0;

/// The outline of a patch, in the pose frame (see the module documentation), m.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// An axis-aligned rectangle `[x0, y0, x1, y1]`, `x0 < x1`, `y0 < y1`.
    Rect([f64; 4]),
    /// A circle `[x, y, radius]`.
    Circle([f64; 3]),
    /// A simple polygon, at least three vertices, in either winding.
    Polygon(Vec<[f64; 2]>),
}

impl Shape {
    /// Signed distance from `p` to the outline, m: negative inside.
    ///
    /// Inlined where the soil of every quadrature node is looked up; a polygon's loop
    /// stays out of line.
    #[must_use]
    #[inline]
    pub fn distance(&self, p: [f64; 2]) -> f64 {
        match self {
            Self::Rect([x0, y0, x1, y1]) => {
                let dx = (x0 - p[0]).max(p[0] - x1);
                let dy = (y0 - p[1]).max(p[1] - y1);
                if dx > 0.0 || dy > 0.0 {
                    let (x, y) = (dx.max(0.0), dy.max(0.0));
                    (x * x + y * y).sqrt()
                } else {
                    dx.max(dy)
                }
            }
            Self::Circle([x, y, r]) => {
                let (dx, dy) = (p[0] - x, p[1] - y);
                (dx * dx + dy * dy).sqrt() - r
            }
            Self::Polygon(v) => polygon_distance(v, p),
        }
    }

    /// The bounding box `[x0, y0, x1, y1]`, m.
    #[must_use]
    pub fn bounds(&self) -> [f64; 4] {
        match self {
            Self::Rect(r) => *r,
            Self::Circle([x, y, r]) => [x - r, y - r, x + r, y + r],
            Self::Polygon(v) => v.iter().fold(
                [
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ],
                |b, p| {
                    [
                        b[0].min(p[0]),
                        b[1].min(p[1]),
                        b[2].max(p[0]),
                        b[3].max(p[1]),
                    ]
                },
            ),
        }
    }

    fn check(&self) -> Result<(), &'static str> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Self::Rect(r) if !finite(r) => Err("rect corners must be finite"),
            Self::Rect([x0, y0, x1, y1]) if !(x0 < x1 && y0 < y1) => {
                Err("rect must be [x0, y0, x1, y1] with x0 < x1 and y0 < y1")
            }
            Self::Circle(c) if !finite(c) => Err("circle must be finite"),
            Self::Circle([_, _, r]) if *r <= 0.0 => Err("circle radius must be > 0"),
            Self::Polygon(v) if v.len() < 3 => Err("polygon needs at least 3 vertices"),
            Self::Polygon(v) if !v.iter().all(|p| finite(p)) => {
                Err("polygon vertices must be finite")
            }
            Self::Polygon(v) if polygon_area(v).abs() <= 0.0 => Err("polygon must enclose an area"),
            _ => Ok(()),
        }
    }
}

/// Signed distance from `p` to the simple polygon `v` (either winding), m: negative
/// inside (the even-odd rule).
#[inline(never)]
fn polygon_distance(v: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    let mut inside = false;
    for k in 0..v.len() {
        let a = v[k];
        let b = v[(k + 1) % v.len()];
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let (wx, wy) = (p[0] - a[0], p[1] - a[1]);
        let len2 = ex * ex + ey * ey;
        let t = if len2 > 0.0 {
            ((wx * ex + wy * ey) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (qx, qy) = (wx - t * ex, wy - t * ey);
        best = best.min(qx * qx + qy * qy);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * ex / ey {
            inside = !inside;
        }
    }
    let best = best.sqrt();
    if inside { -best } else { best }
}

/// Twice the signed area of a polygon, m^2.
fn polygon_area(v: &[[f64; 2]]) -> f64 {
    (0..v.len())
        .map(|k| {
            let (a, b) = (v[k], v[(k + 1) % v.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// A region of the ground with a soil of its own.
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    /// The outline.
    pub shape: Shape,
    /// Index into [`Terrain::soils`].
    pub soil: usize,
    /// Width of the band over which the soil changes at the edge, m (0: a sharp edge).
    pub blend: f64,
}

impl Patch {
    /// The weight of this patch's soil at signed distance `d` from its edge (see the module
    /// documentation), in `[0, 1]`.
    #[must_use]
    pub fn weight(&self, d: f64) -> f64 {
        if self.blend <= 0.0 {
            return if d < 0.0 { 1.0 } else { 0.0 };
        }
        let t = (0.5 - d / self.blend).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }
}

/// Heights on a regular grid, bilinearly interpolated (clamped to the edge samples off the
/// grid).
#[derive(Clone, Debug, PartialEq)]
pub struct HeightGrid {
    /// Samples along x (columns), at least 2.
    pub nx: usize,
    /// Samples along y (rows), at least 2.
    pub ny: usize,
    /// Map position of the first sample (smallest x and y), m.
    pub origin: [f64; 2],
    /// Distance between samples along x and y, m (> 0).
    pub spacing: [f64; 2],
    /// Heights, row by row from the smallest y, each row from the smallest x, m.
    pub heights: Vec<f64>,
}

impl HeightGrid {
    /// The height at map point `p`, m (bilinear; clamped to the grid's edge).
    #[must_use]
    pub fn height(&self, p: [f64; 2]) -> f64 {
        let fx = ((p[0] - self.origin[0]) / self.spacing[0]).clamp(0.0, (self.nx - 1) as f64);
        let fy = ((p[1] - self.origin[1]) / self.spacing[1]).clamp(0.0, (self.ny - 1) as f64);
        self.bilinear([fx, fy])
    }

    /// The lowest and highest height, m.
    #[must_use]
    pub fn range(&self) -> [f64; 2] {
        self.heights
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |[a, b], z| {
                [a.min(*z), b.max(*z)]
            })
    }

    /// The map extent `[x0, y0, x1, y1]`, m.
    #[must_use]
    pub fn bounds(&self) -> [f64; 4] {
        [
            self.origin[0],
            self.origin[1],
            self.origin[0] + self.spacing[0] * (self.nx - 1) as f64,
            self.origin[1] + self.spacing[1] * (self.ny - 1) as f64,
        ]
    }

    fn check(&self) -> Result<(), &'static str> {
        if self.nx < 2 || self.ny < 2 {
            return Err("a height grid needs at least 2 x 2 samples");
        }
        if self.heights.len() != self.nx * self.ny {
            return Err("a height grid needs nx * ny heights");
        }
        if !(self.spacing.iter().all(|s| s.is_finite() && *s > 0.0)
            && self.origin.iter().all(|o| o.is_finite()))
        {
            return Err("a height grid's size must be > 0 and its origin finite");
        }
        if !self.heights.iter().all(|h| h.is_finite()) {
            return Err("heights must be finite");
        }
        Ok(())
    }
}

/// A named soil of a terrain.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedSoil {
    /// Its name in the scene (`[soils.NAME]`).
    pub name: String,
    /// The soil.
    pub soil: Soil,
}

/// Ground that varies: soils in patches and an optional height grid.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Terrain {
    /// What the tracks run on outside every patch, `[left, right]`, by name (the model's
    /// own soils, [`super::Model::soil_under`]).
    pub base_names: [String; 2],
    /// The patches' soils.
    pub soils: Vec<NamedSoil>,
    /// Patches, later ones over earlier ones.
    pub patches: Vec<Patch>,
    /// Heights, or `None` for the model's plane ([`super::Ground`]).
    pub heights: Option<HeightGrid>,
}

impl Terrain {
    /// Checks the patches and the grid.
    ///
    /// # Errors
    /// The first patch or grid value that cannot be used, named `ground.patch` or
    /// `ground.heightfield`.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |field: &'static str, value: f64, what: &str| ParamError {
            field,
            value,
            dimension: Dimension::Length,
            requirement: what.to_string(),
            requirement_us: what.to_string(),
        };
        for (k, p) in self.patches.iter().enumerate() {
            p.shape
                .check()
                .map_err(|e| err("ground.patch", k as f64, &format!("patch {}: {e}", k + 1)))?;
            if p.soil >= self.soils.len() {
                return Err(err(
                    "ground.patch",
                    k as f64,
                    "patch soil not in the terrain",
                ));
            }
            if !(p.blend.is_finite() && p.blend >= 0.0) {
                return Err(err("ground.patch", p.blend, "blend must be >= 0 m"));
            }
        }
        for s in &self.soils {
            s.soil.validate().map_err(|e| ParamError {
                field: "ground.patch",
                requirement: format!("soil {}: {}: {}", s.name, e.field, e.requirement),
                requirement_us: format!("soil {}: {}: {}", s.name, e.field, e.requirement_us),
                ..e
            })?;
        }
        if let Some(g) = &self.heights {
            g.check()
                .map_err(|e| err("ground.heightfield", g.nx as f64, e))?;
        }
        Ok(())
    }

    /// The name of soil `index` as [`NodeSample::soil`](super::NodeSample::soil) gives it:
    /// 0 and 1 the left and right tracks' own, `2 + k` the patches' soil `k`.
    #[must_use]
    pub fn soil_name(&self, index: usize) -> &str {
        match index {
            0 | 1 => &self.base_names[index],
            k => self.soils.get(k - 2).map_or("?", |s| s.name.as_str()),
        }
    }

    /// The index ([`Terrain::soil_name`]) of the soil that prevails at map point `p` under
    /// track `side` (the last patch covering it by more than half its weight, else the
    /// track's own).
    #[must_use]
    pub fn soil_index_at(&self, side: Side, p: [f64; 2]) -> usize {
        self.patches
            .iter()
            .rev()
            .find(|q| q.weight(q.shape.distance(p)) > 0.5)
            .map_or(side.index(), |q| 2 + q.soil)
    }

    /// Whether the segment `a`–`b` may meet patch `p`'s blend band (bounding boxes).
    fn may_touch(p: &Patch, a: [f64; 2], b: [f64; 2]) -> bool {
        let [x0, y0, x1, y1] = p.shape.bounds();
        let e = 0.5 * p.blend;
        a[0].max(b[0]) >= x0 - e
            && a[0].min(b[0]) <= x1 + e
            && a[1].max(b[1]) >= y0 - e
            && a[1].min(b[1]) <= y1 + e
    }
}

/// Where an evaluation stands on a [`Terrain`]: the pose of the hull in the pose frame and
/// the local plane (one value per evaluation, `f64`: the soil under a node and the plane are
/// held fixed in a Newton iteration's derivatives).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Locale {
    /// Position of the CG, m.
    pub origin: [f64; 2],
    /// Directions of the body x and y axes in the pose frame (unit on a plane; the
    /// horizontal projections of the in-plane axes on a height grid).
    pub axes: [[f64; 2]; 2],
    /// The local plane on a height grid: its gradient `(dh/dx, dh/dy)` in the map;
    /// `None`: the model's [`super::Ground`].
    pub gradient: Option<[f64; 2]>,
    /// The angle between the planes fitted under each track alone, rad (0 on a plane).
    pub twist: f64,
    /// The local plane's height at the CG, m (0 on a plane).
    pub height: f64,
    /// Some of the ground under the tracks lies off the height grid.
    pub off_grid: bool,
}

/// Where a solution stood on a terrain ([`super::Solution::contact`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The local plane's map gradient on a height grid; `None` on the model's plane.
    pub gradient: Option<[f64; 2]>,
    /// The local plane's height at the CG, m.
    pub height: f64,
    /// The angle between the planes under each track alone, rad.
    pub twist: f64,
    /// The soil that prevails at each track's contact centre ([`Terrain::soil_name`]).
    pub soils: [u16; 2],
    /// Some of the ground under the tracks lies off the height grid.
    pub off_grid: bool,
}

impl Contact {
    /// Where a hull standing at `at` on `model`'s terrain stands: the local plane and the
    /// soil that prevails at each track's contact centre; `None` without a terrain.
    #[must_use]
    pub fn of(model: &super::Model, at: &Locale) -> Option<Self> {
        let t = model.terrain.as_deref()?;
        let veh = &model.vehicle;
        let soils = [0, 1].map(|j| {
            let side = Side::of(j);
            let p = at.point(-veh.cg_offset, side.sign() * 0.5 * veh.tread);
            t.soil_index_at(side, p) as u16
        });
        Some(Self {
            gradient: at.gradient,
            height: at.height,
            twist: at.twist,
            soils,
            off_grid: at.off_grid,
        })
    }
}

impl Locale {
    /// On the model's plane at pose `(x, y, psi)`.
    #[must_use]
    pub fn on_plane(pose: [f64; 3]) -> Self {
        let (s, c) = pose[2].sin_cos();
        Self {
            origin: [pose[0], pose[1]],
            axes: [[c, s], [-s, c]],
            gradient: None,
            twist: 0.0,
            height: 0.0,
            off_grid: false,
        }
    }

    /// On the plane `fit` at map pose `(x, y, psi)` (`psi` the heading).
    #[must_use]
    pub fn on_grid(pose: [f64; 3], fit: &Fit) -> Self {
        let f = Frame::new(fit.gradient, pose[2]);
        Self {
            origin: [pose[0], pose[1]],
            axes: [[f.e[0], f.e[1]], [f.l[0], f.l[1]]],
            gradient: Some(fit.gradient),
            twist: fit.twist,
            height: fit.height,
            off_grid: fit.off_grid,
        }
    }

    /// The pose-frame position of body point `(x, y)` (from the CG), m.
    #[must_use]
    pub fn point(&self, x: f64, y: f64) -> [f64; 2] {
        [
            self.origin[0] + x * self.axes[0][0] + y * self.axes[1][0],
            self.origin[1] + x * self.axes[0][1] + y * self.axes[1][1],
        ]
    }
}

/// The body axes on a plane of map gradient `g` at heading `psi`: unit vectors in 3D.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Body x (forward, in the plane, heading `psi` seen from above).
    pub e: [f64; 3],
    /// Body y (left, in the plane).
    pub l: [f64; 3],
    /// The plane's upward unit normal.
    pub n: [f64; 3],
}

impl Frame {
    /// The frame at heading `psi` on the plane of gradient `g`.
    #[must_use]
    pub fn new(g: [f64; 2], psi: f64) -> Self {
        let (s, c) = psi.sin_cos();
        let rise = g[0] * c + g[1] * s;
        let en = (1.0 + rise * rise).sqrt();
        let nn = (1.0 + g[0] * g[0] + g[1] * g[1]).sqrt();
        let e = [c / en, s / en, rise / en];
        let n = [-g[0] / nn, -g[1] / nn, 1.0 / nn];
        let l = [
            n[1] * e[2] - n[2] * e[1],
            n[2] * e[0] - n[0] * e[2],
            n[0] * e[1] - n[1] * e[0],
        ];
        Self { e, l, n }
    }
}

/// Along-slope gravity per unit weight in the body frame `(g_x, g_y) = (-e_z, -l_z)` on the
/// plane of map gradient `g` at heading `psi` (A54, A55 for a plane given by its gradient),
/// and `cos(eta) = n_z`.
pub fn grid_gravity<T: super::Real>(g: [f64; 2], psi: T) -> ((T, T), f64) {
    let (s, c) = (psi.sin(), psi.cos());
    let rise = c * g[0] + s * g[1];
    let en = (rise * rise + 1.0).sqrt();
    let nn = (1.0 + g[0] * g[0] + g[1] * g[1]).sqrt();
    let gx = -(rise / en);
    let gy = (s * g[0] - c * g[1]) / (en * nn);
    ((gx, gy), 1.0 / nn)
}

/// Pose rates on a height grid's local plane of gradient `g`: the map velocity
/// `v_x e_h + v_y l_h` and the heading rate `r n_z / |e_h|^2` (the in-plane yaw rate `r`
/// seen from above), `[dx/dt, dy/dt, dpsi/dt]`.
#[must_use]
pub fn grid_rates(g: [f64; 2], v_x: f64, v_y: f64, psi: f64, r: f64) -> [f64; 3] {
    let f = Frame::new(g, psi);
    let eh2 = f.e[0] * f.e[0] + f.e[1] * f.e[1];
    [
        v_x * f.e[0] + v_y * f.l[0],
        v_x * f.e[1] + v_y * f.l[1],
        r * f.n[2] / eh2,
    ]
}

/// A plane `h = h0 + g . (p - centre)` fitted to heights under the tracks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    /// The gradient `(dh/dx, dh/dy)`.
    pub gradient: [f64; 2],
    /// The height at the CG's map position, m.
    pub height: f64,
    /// The angle between the planes fitted under each track alone, rad.
    pub twist: f64,
    /// Some of the points under the tracks lie off the grid (where the edge samples'
    /// heights hold).
    pub off_grid: bool,
}

/// The angle between the upward normals of planes of gradients `a` and `b`, rad.
fn normal_angle(a: [f64; 2], b: [f64; 2]) -> f64 {
    let na = [-a[0], -a[1], 1.0];
    let nb = [-b[0], -b[1], 1.0];
    let dot: f64 = (0..3).map(|i| na[i] * nb[i]).sum();
    let cross = [
        na[1] * nb[2] - na[2] * nb[1],
        na[2] * nb[0] - na[0] * nb[2],
        na[0] * nb[1] - na[1] * nb[0],
    ];
    let c = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    c.atan2(dot)
}

impl HeightGrid {
    /// The plane under both tracks of a vehicle at map pose `(x, y, psi)` (`psi` the
    /// heading): least squares over bilinear heights at `9 x 3` points under each track's
    /// contact (`length` long, `width` wide, centres `tread` apart, the contact's centre
    /// `cg_offset` behind the CG), and the twist between the planes under each track alone.
    ///
    /// The points form a grid in the body's plan axes, symmetric about the contact's
    /// centre and about each track's centre line, so the least-squares normal equations
    /// are diagonal: each slope is `Σ h u / Σ u^2` over the offsets `u` from the centre.
    ///
    /// It runs at every stage of a transient step (the ground under a moving hull), so the
    /// points are walked in the grid's own coordinates (samples from the first, one
    /// multiplication by the inverse spacing per axis) and each bilinear lookup reads its
    /// two rows as slices.
    #[must_use]
    pub fn fit(&self, pose: [f64; 3], length: f64, width: f64, tread: f64, cg_offset: f64) -> Fit {
        let (s, c) = pose[2].sin_cos();
        let along: [f64; FIT_ALONG] =
            std::array::from_fn(|a| length * (a as f64 / (FIT_ALONG - 1) as f64 - 0.5));
        let across: [f64; FIT_ACROSS] =
            std::array::from_fn(|k| width * (k as f64 / (FIT_ACROSS - 1) as f64 - 0.5));
        let inv = [1.0 / self.spacing[0], 1.0 / self.spacing[1]];
        let top = [(self.nx - 1) as f64, (self.ny - 1) as f64];
        // Grid coordinates of the CG and of the body axes' unit steps.
        let g0 = [
            (pose[0] - self.origin[0]) * inv[0],
            (pose[1] - self.origin[1]) * inv[1],
        ];
        let (ex, ey) = ([c * inv[0], s * inv[1]], [-s * inv[0], c * inv[1]]);
        // Per track: Σ h, Σ h u_x, Σ h u_y (u from the track's own centre).
        let mut sums = [[0.0; 3]; 2];
        let mut off_grid = false;
        for (j, sum) in sums.iter_mut().enumerate() {
            let y0 = Side::of(j).sign() * 0.5 * tread;
            for &ux in &along {
                let x = ux - cg_offset;
                for &uy in &across {
                    let y = y0 + uy;
                    let f = [g0[0] + x * ex[0] + y * ey[0], g0[1] + x * ex[1] + y * ey[1]];
                    let fc = [f[0].clamp(0.0, top[0]), f[1].clamp(0.0, top[1])];
                    off_grid |= fc != f;
                    let h = self.bilinear(fc);
                    sum[0] += h;
                    sum[1] += h * ux;
                    sum[2] += h * uy;
                }
            }
        }
        let n = (FIT_ALONG * FIT_ACROSS) as f64;
        let sxx = FIT_ACROSS as f64 * along.iter().map(|u| u * u).sum::<f64>();
        let syy = FIT_ALONG as f64 * across.iter().map(|u| u * u).sum::<f64>();
        Fit {
            off_grid,
            ..Fit::of_sums(&sums, n, sxx, syy, tread, cg_offset, [s, c])
        }
    }

    /// The bilinear height at grid coordinates `f` (in samples from the first, within
    /// `[0, nx - 1] x [0, ny - 1]`), m.
    #[inline]
    fn bilinear(&self, f: [f64; 2]) -> f64 {
        let (i, j) = (
            (f[0] as usize).min(self.nx - 2),
            (f[1] as usize).min(self.ny - 2),
        );
        let (u, v) = (f[0] - i as f64, f[1] - j as f64);
        let k = j * self.nx + i;
        let (bottom, top) = (
            &self.heights[k..k + 2],
            &self.heights[k + self.nx..k + self.nx + 2],
        );
        let b = bottom[0] * (1.0 - u) + bottom[1] * u;
        let t = top[0] * (1.0 - u) + top[1] * u;
        b * (1.0 - v) + t * v
    }
}

impl Fit {
    /// The fit from the sums over each track's points (`Σ h`, `Σ h u_x`, `Σ h u_y`), `n`
    /// points a track with `Σ u_x^2 = sxx`, `Σ u_y^2 = syy`, at the heading of `sin, cos`.
    fn of_sums(
        sums: &[[f64; 3]; 2],
        n: f64,
        sxx: f64,
        syy: f64,
        tread: f64,
        cg_offset: f64,
        [s, c]: [f64; 2],
    ) -> Self {
        // Body-frame plan slopes of each track's plane, and of both together: across the
        // tracks the offsets are ±B/2 plus the track's own, and the two tracks' means.
        let track = |j: usize| {
            let sum = sums[j];
            [sum[1] / sxx, if syy > 0.0 { sum[2] / syy } else { 0.0 }]
        };
        let mean = [sums[0][0] / n, sums[1][0] / n];
        let gx = (sums[0][1] + sums[1][1]) / (2.0 * sxx);
        let half = 0.5 * tread;
        // Σ h v over both tracks with v = ±B/2 + u_y; Σ v^2 = 2 (n B^2/4 + syy).
        let shv = half * (sums[0][0] - sums[1][0]) + sums[0][2] + sums[1][2];
        let svv = 2.0 * (n * half * half + syy);
        let gy = if svv > 0.0 { shv / svv } else { 0.0 };
        let h0 = 0.5 * (mean[0] + mean[1]);
        let to_map = |g: [f64; 2]| [g[0] * c - g[1] * s, g[0] * s + g[1] * c];
        let twist = normal_angle(to_map(track(0)), to_map(track(1)));
        Self {
            gradient: to_map([gx, gy]),
            // The contact's centre is `cg_offset` behind the CG.
            height: h0 + gx * cg_offset,
            twist,
            off_grid: false,
        }
    }
}

/// The soil constants at one node, possibly a blend (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Mix {
    pub a: f64,
    pub m: f64,
    pub n: f64,
    pub c_d: f64,
    pub lambda: f64,
    pub g_e: f64,
}

impl Mix {
    /// All constants zero (a placeholder before a node's lookup).
    pub(crate) const ZERO: Self = Self {
        a: 0.0,
        m: 0.0,
        n: 0.0,
        c_d: 0.0,
        lambda: 0.0,
        g_e: 0.0,
    };

    pub(crate) fn of(soil: &Soil, g_e: f64) -> Self {
        Self {
            a: soil.a,
            m: soil.m,
            n: soil.n,
            c_d: soil.c_d,
            lambda: soil.lambda,
            g_e,
        }
    }

    /// The constants as a [`Soil`] (`G` holds `G_e`), for [`super::soil::strength`].
    pub(crate) fn soil(&self) -> Soil {
        Soil {
            a: self.a,
            m: self.m,
            n: self.n,
            c_d: self.c_d,
            lambda: self.lambda,
            g: self.g_e,
        }
    }

    /// `self` blended toward `other` with weight `w` in `(0, 1]` (exactly `other` at 1).
    fn toward(self, other: &Self, w: f64) -> Self {
        if w >= 1.0 {
            return *other;
        }
        let f = |a: f64, b: f64| a * (1.0 - w) + b * w;
        Self {
            a: f(self.a, other.a),
            m: f(self.m, other.m),
            n: f(self.n, other.n),
            c_d: f(self.c_d, other.c_d),
            lambda: f(self.lambda, other.lambda),
            g_e: f(self.g_e, other.g_e),
        }
    }
}

/// What one track of one evaluation meets on a terrain: the soil under the whole contact
/// outside the patches whose edges cross it, and those patches.
///
/// It holds no reference (it is kept in `forces::TrackSetup` between the panels and the
/// node loop); its lookups take the terrain and the patch soils' constants
/// ([`super::Model::patches`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TrackTerrain {
    /// The soil under the whole contact before the crossing patches: the track's own, or
    /// the last patch that covers the whole contact.
    pub base: Mix,
    /// Its index ([`Terrain::soil_name`]).
    pub base_index: usize,
    pub locale: Locale,
    /// `s_j B/2`, m.
    pub y: f64,
    /// `C_X`, m.
    pub cg: f64,
    /// Bit `k` set: the blend band of patch `k` may cross the contact (patches from 64 on
    /// are always looked at); none: one soil under the whole contact.
    pub touching: u64,
}

impl TrackTerrain {
    /// The terrain under track `j`'s contact `[-L/2, L/2]` at `locale`, or `None` when no
    /// patch comes near it.
    ///
    /// The signed distance to an edge changes by at most the distance moved, so a patch
    /// whose distance at the contact's middle exceeds `L/2 + blend/2` is off the contact
    /// (or covers all of it, when inside): only the others are looked at node by node.
    pub(crate) fn new(model: &super::Model, locale: Locale, j: usize, half: f64) -> Option<Self> {
        let terrain = model.terrain.as_deref()?;
        if terrain.patches.is_empty() {
            return None;
        }
        let y = Side::of(j).sign() * 0.5 * model.vehicle.tread;
        let cg = model.vehicle.cg_offset;
        let a = locale.point(-half - cg, y);
        let b = locale.point(half - cg, y);
        let middle = locale.point(-cg, y);
        let mut touching = 0u64;
        let mut base = Mix::of(&model.soil_of[j], model.g_e_of[j]);
        let mut base_index = j;
        let mut any = false;
        for (k, p) in terrain.patches.iter().enumerate() {
            if !Terrain::may_touch(p, a, b) {
                continue;
            }
            let reach = half + 0.5 * p.blend;
            let d = p.shape.distance(middle);
            if d >= reach {
                continue;
            }
            any = true;
            if d <= -reach {
                // Covers the contact: what lay under it before no longer shows.
                base = model.patch_mix[p.soil];
                base_index = 2 + p.soil;
                touching &= if k >= 64 { 0 } else { !((1u64 << k) - 1) };
            } else if k < 64 {
                touching |= 1 << k;
            } else {
                touching = u64::MAX;
            }
        }
        any.then_some(Self {
            base,
            base_index,
            locale,
            y,
            cg,
            touching,
        })
    }

    fn touches(&self, k: usize) -> bool {
        if k >= 64 {
            self.touching == u64::MAX
        } else {
            self.touching & (1 << k) != 0
        }
    }

    /// Whether the soil changes along the contact (some patch edge crosses it).
    pub(crate) fn varies(&self) -> bool {
        self.touching != 0
    }

    /// The soil constants at body `x` (from the contact's centre), the index of the soil
    /// that prevails there ([`Terrain::soil_name`]) and its share.
    pub(crate) fn at(&self, terrain: &Terrain, mixes: &[Mix], x: f64) -> (Mix, u16, f32) {
        let p = self.locale.point(x - self.cg, self.y);
        let mut mix = self.base;
        let mut index = self.base_index;
        let mut share = 1.0;
        for (k, patch) in terrain.patches.iter().enumerate() {
            if !self.touches(k) {
                continue;
            }
            let w = patch.weight(patch.shape.distance(p));
            if w > 0.0 {
                mix = mix.toward(&mixes[patch.soil], w);
                if w >= 0.5 {
                    index = 2 + patch.soil;
                    share = w;
                } else {
                    share = share.min(1.0 - w);
                }
            }
        }
        (mix, index as u16, share as f32)
    }

    /// The largest `Lambda` of the soils the contact may meet, s/m (the panels' grading).
    pub(crate) fn max_lambda(&self, terrain: &Terrain, mixes: &[Mix]) -> f64 {
        let mut l = self.base.lambda;
        for (k, p) in terrain.patches.iter().enumerate() {
            if self.touches(k) {
                l = l.max(mixes[p.soil].lambda);
            }
        }
        l
    }

    /// Where the contact's centreline crosses the edges of the patches' blend bands, body
    /// `X` from the contact's centre, m (pushed into `out`).
    pub(crate) fn crossings(&self, terrain: &Terrain, half: f64, out: &mut impl FnMut(f64)) {
        for (k, patch) in terrain.patches.iter().enumerate() {
            if !self.touches(k) {
                continue;
            }
            let e = 0.5 * patch.blend;
            let levels: &[f64] = if e > 0.0 { &[-e, e] } else { &[0.0] };
            let d = |x: f64| patch.shape.distance(self.locale.point(x - self.cg, self.y));
            for &level in levels {
                let f = |x: f64| d(x) - level;
                roots(&f, -half, half, f(-half), f(half), 0, out);
            }
        }
    }
}

/// Deepest halving of the contact when looking for where it crosses an edge (2^5 = 32
/// pieces, 8 cm on a 2.7 m contact).
const MAX_DEPTH: u32 = 5;

/// The roots of a 1-Lipschitz `f` (a signed distance less a level) in `[a, b]`, with
/// `f(a) = fa`, `f(b) = fb`, pushed into `out`: a piece whose ends lie on the same side
/// farther from zero than its length allows (`|fa| + |fb| > b - a`) holds none; a sign
/// change is solved for; else the piece is halved, to [`MAX_DEPTH`].
fn roots(
    f: &impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    depth: u32,
    out: &mut impl FnMut(f64),
) {
    if (fa < 0.0) != (fb < 0.0) {
        out(bisect(f, a, b, fa));
        return;
    }
    if fa.abs() + fb.abs() > b - a || depth >= MAX_DEPTH {
        return;
    }
    let m = 0.5 * (a + b);
    let fm = f(m);
    roots(f, a, m, fa, fm, depth + 1, out);
    if (fm < 0.0) == (fb < 0.0) || (fa < 0.0) == (fm < 0.0) {
        roots(f, m, b, fm, fb, depth + 1, out);
    }
}

/// A root of `f` in `[a, b]`, where `f(a) = fa` and `f(b)` differ in sign: the Illinois
/// variant of regula falsi, to 1e-9 of the bracket (a handful of evaluations for a
/// distance, which is linear along a line but for corners and arcs).
fn bisect(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    let tol = (b - a) * 1e-9;
    let mut fb = f(b);
    let mut side = 0;
    for _ in 0..100 {
        if b - a <= tol {
            break;
        }
        let m = if fb == fa {
            0.5 * (a + b)
        } else {
            (a * fb - b * fa) / (fb - fa)
        };
        let m = if m > a && m < b { m } else { 0.5 * (a + b) };
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() <= tol || fm.abs() <= 1e-12 {
            return m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_distances_are_negative_inside_and_exact_on_simple_shapes() {
        let r = Shape::Rect([0.0, 0.0, 4.0, 2.0]);
        assert_eq!(r.distance([2.0, 1.0]), -1.0);
        assert_eq!(r.distance([5.0, 1.0]), 1.0);
        assert!((r.distance([7.0, 6.0]) - 5.0).abs() < 1e-12);
        let c = Shape::Circle([1.0, 1.0, 2.0]);
        assert!((c.distance([1.0, 4.0]) - 1.0).abs() < 1e-12);
        assert!((c.distance([1.0, 1.0]) + 2.0).abs() < 1e-12);
        // The rectangle as a polygon, both windings.
        for v in [
            vec![[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]],
            vec![[0.0, 0.0], [0.0, 2.0], [4.0, 2.0], [4.0, 0.0]],
        ] {
            let p = Shape::Polygon(v);
            for q in [[2.0, 1.0], [5.0, 1.0], [7.0, 6.0], [0.5, 1.9], [-1.0, -1.0]] {
                assert!((p.distance(q) - r.distance(q)).abs() < 1e-12, "{q:?}");
            }
        }
    }

    #[test]
    fn blend_weight_is_a_smooth_step_over_the_band() {
        let p = Patch {
            shape: Shape::Circle([0.0, 0.0, 1.0]),
            soil: 0,
            blend: 0.4,
        };
        assert_eq!(p.weight(-0.2), 1.0);
        assert_eq!(p.weight(0.2), 0.0);
        assert!((p.weight(0.0) - 0.5).abs() < 1e-15);
        let sharp = Patch { blend: 0.0, ..p };
        assert_eq!(sharp.weight(-1e-9), 1.0);
        assert_eq!(sharp.weight(1e-9), 0.0);
    }

    /// The fit's point walk as first written (each point's map position, then `height`),
    /// with the same plane from the sums, for the walk in grid coordinates of
    /// [`HeightGrid::fit`] to agree with.
    fn fit_reference(
        g: &HeightGrid,
        pose: [f64; 3],
        length: f64,
        width: f64,
        tread: f64,
        cg_offset: f64,
    ) -> Fit {
        let (s, c) = pose[2].sin_cos();
        let along = |a: usize| length * (a as f64 / (FIT_ALONG - 1) as f64 - 0.5);
        let across = |k: usize| width * (k as f64 / (FIT_ACROSS - 1) as f64 - 0.5);
        // Per track: Σ h, Σ h u_x, Σ h u_y (u from the track's own centre).
        let mut sums = [[0.0; 3]; 2];
        let [bx0, by0, bx1, by1] = g.bounds();
        let mut off_grid = false;
        for (j, sum) in sums.iter_mut().enumerate() {
            let y0 = Side::of(j).sign() * 0.5 * tread;
            for a in 0..FIT_ALONG {
                let (ux, x) = (along(a), along(a) - cg_offset);
                for k in 0..FIT_ACROSS {
                    let (uy, y) = (across(k), y0 + across(k));
                    let p = [pose[0] + x * c - y * s, pose[1] + x * s + y * c];
                    off_grid |= p[0] < bx0 || p[0] > bx1 || p[1] < by0 || p[1] > by1;
                    let h = g.height(p);
                    sum[0] += h;
                    sum[1] += h * ux;
                    sum[2] += h * uy;
                }
            }
        }
        let n = (FIT_ALONG * FIT_ACROSS) as f64;
        let sxx = FIT_ACROSS as f64 * (0..FIT_ALONG).map(|a| along(a).powi(2)).sum::<f64>();
        let syy = FIT_ALONG as f64 * (0..FIT_ACROSS).map(|k| across(k).powi(2)).sum::<f64>();
        Fit {
            off_grid,
            ..Fit::of_sums(&sums, n, sxx, syy, tread, cg_offset, [s, c])
        }
    }

    #[test]
    fn the_fit_agrees_with_its_plain_form_on_and_off_the_grid() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..400 {
            let (nx, ny) = (2 + (next() * 30.0) as usize, 2 + (next() * 30.0) as usize);
            let spacing = [0.2 + 3.0 * next(), 0.2 + 3.0 * next()];
            let heights = (0..nx * ny).map(|_| 20.0 * next() - 10.0).collect();
            let g = HeightGrid {
                nx,
                ny,
                origin: [40.0 * next() - 20.0, 40.0 * next() - 20.0],
                spacing,
                heights,
            };
            let [x0, y0, x1, y1] = g.bounds();
            // Poses over the grid and up to 5 m beyond each edge.
            let pose = [
                x0 - 5.0 + (x1 - x0 + 10.0) * next(),
                y0 - 5.0 + (y1 - y0 + 10.0) * next(),
                7.0 * next() - 3.5,
            ];
            let dims = (
                1.0 + 4.0 * next(),
                0.5 * next(),
                1.0 + 2.0 * next(),
                next() - 0.5,
            );
            let a = g.fit(pose, dims.0, dims.1, dims.2, dims.3);
            let b = fit_reference(&g, pose, dims.0, dims.1, dims.2, dims.3);
            let close = |p: f64, q: f64| (p - q).abs() <= 1e-9 * (1.0 + q.abs());
            assert!(
                close(a.gradient[0], b.gradient[0])
                    && close(a.gradient[1], b.gradient[1])
                    && close(a.height, b.height)
                    && close(a.twist, b.twist),
                "case {case}: {a:?} vs {b:?}"
            );
            // Off the grid only where a point is off by more than rounding.
            if a.off_grid != b.off_grid {
                let near = [x0, y0, x1, y1]
                    .iter()
                    .any(|e| (pose[0] - e).abs() < 6.0 || (pose[1] - e).abs() < 6.0);
                assert!(
                    near,
                    "case {case}: off_grid {} vs {}",
                    a.off_grid, b.off_grid
                );
            }
        }
    }

    fn tilted(slope_x: f64, slope_y: f64, nx: usize, ny: usize) -> HeightGrid {
        let origin = [-50.0, -40.0];
        let spacing = [100.0 / (nx - 1) as f64, 80.0 / (ny - 1) as f64];
        let heights = (0..ny)
            .flat_map(|j| {
                (0..nx).map(move |i| {
                    let x = origin[0] + spacing[0] * i as f64;
                    let y = origin[1] + spacing[1] * j as f64;
                    3.0 + slope_x * x + slope_y * y
                })
            })
            .collect();
        HeightGrid {
            nx,
            ny,
            origin,
            spacing,
            heights,
        }
    }

    #[test]
    fn a_tilted_grid_fits_its_own_plane_without_twist() {
        let g = tilted(0.15, -0.08, 23, 17);
        let f = g.fit([3.0, -2.0, 0.7], 4.0, 0.4, 2.2, 0.1);
        assert!((f.gradient[0] - 0.15).abs() < 1e-12, "{f:?}");
        assert!((f.gradient[1] + 0.08).abs() < 1e-12, "{f:?}");
        assert!((f.height - (3.0 + 0.15 * 3.0 - 0.08 * -2.0)).abs() < 1e-12);
        assert!(f.twist < 1e-9);
    }

    #[test]
    fn a_saddle_under_the_tracks_is_a_twist() {
        // h = k x y: the left track's plane pitches up, the right's down.
        let (nx, ny) = (41, 41);
        let k = 0.05;
        let heights = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| k * (i as f64 - 20.0) * (j as f64 - 20.0)))
            .collect();
        let g = HeightGrid {
            nx,
            ny,
            origin: [-20.0, -20.0],
            spacing: [1.0, 1.0],
            heights,
        };
        let f = g.fit([0.0, 0.0, 0.0], 4.0, 0.4, 2.2, 0.0);
        // Pitch of each track +-k B/2: angle between normals about 2 atan(k B / 2).
        let expect = 2.0 * (k * 1.1_f64).atan();
        assert!((f.twist - expect).abs() < 2e-3, "{} vs {expect}", f.twist);
        assert!(f.twist > TWIST_LIMIT);
    }

    #[test]
    fn grid_gravity_matches_the_plane_formula() {
        // A plane of slope eta rising toward map azimuth alpha; at heading psi the body x
        // axis is at chi from up-slope, in the plane. Check g against A54/A55.
        let eta: f64 = 0.3;
        let alpha: f64 = 0.4;
        let grad = [eta.tan() * alpha.cos(), eta.tan() * alpha.sin()];
        for psi in [0.0, 0.5, 1.7, -2.4] {
            let f = Frame::new(grad, psi);
            // Up-slope in-plane unit vector.
            let u = [alpha.cos() * eta.cos(), alpha.sin() * eta.cos(), eta.sin()];
            let cos_chi: f64 = (0..3).map(|i| f.e[i] * u[i]).sum();
            let sin_chi: f64 = -(0..3).map(|i| f.l[i] * u[i]).sum::<f64>();
            let ((gx, gy), cos_eta) = grid_gravity(grad, psi);
            assert!((gx + cos_chi * eta.sin()).abs() < 1e-12);
            assert!((gy - sin_chi * eta.sin()).abs() < 1e-12);
            assert!((cos_eta - eta.cos()).abs() < 1e-12);
        }
    }

    #[test]
    fn crossings_find_a_rectangle_edge_across_the_track() {
        let t = Terrain {
            base_names: ["a".into(), "a".into()],
            soils: vec![],
            patches: vec![Patch {
                shape: Shape::Rect([1.0, -10.0, 30.0, 10.0]),
                soil: 0,
                blend: 0.5,
            }],
            heights: None,
        };
        let tt = TrackTerrain {
            base: Mix::of(&crate::presets::soil_139_144(), 1.0),
            base_index: 0,
            locale: Locale::on_plane([0.0, 0.0, 0.0]),
            y: 1.1,
            cg: 0.0,
            touching: 1,
        };
        let mut xs = vec![];
        tt.crossings(&t, 2.0, &mut |x| xs.push(x));
        xs.sort_by(f64::total_cmp);
        assert_eq!(xs.len(), 2);
        assert!(
            (xs[0] - 0.75).abs() < 1e-8 && (xs[1] - 1.25).abs() < 1e-8,
            "{xs:?}"
        );
    }
}
