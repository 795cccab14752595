//! The drawing of a terrain ([`crate::model::terrain`]): the height grid as a shaded mesh
//! coloured by soil, contour lines and the patches' edges (the legend of soils is
//! `labels::Annotations::ground`); a soil
//! patch on a plane as a coloured sheet just above it. Shared by the renderer, the
//! recorder and the sandbox.

use super::frame as of;
use super::palette::{self, Rgba};
use crate::model::Model;
use crate::model::Side;
use crate::model::terrain::{Shape, Terrain};

/// Most cells drawn along each side of a height grid (a finer grid is drawn at every
/// k-th sample).
pub const MAX_CELLS: usize = 160;
/// Spacing of the soil sheet drawn over a plane's patches, m.
const SHEET_STEP: f64 = 0.5;
/// Lift of the soil sheet above a plane, m (below the grids' 4-5 mm).
const SHEET_LIFT: f64 = 0.003;
/// Lift of contour lines and patch edges above the surface, m.
const LINE_LIFT: f64 = 0.03;

/// The colours of the soils of a drawing: the ground's own for what lies outside every
/// patch, then one per patch soil (dark earth hues: surfaces stay dark, palette rule).
pub const SOIL_COLOURS: [Rgba; 6] = [
    [84, 70, 38, 255],
    [56, 38, 26, 255],
    [34, 56, 68, 255],
    [66, 42, 70, 255],
    [42, 64, 36, 255],
    [80, 46, 34, 255],
];

/// The colour of soil `index` ([`Terrain::soil_name`]): the ground's for the tracks' own
/// soils, a [`SOIL_COLOURS`] hue for each patch soil.
#[must_use]
pub fn soil_colour(index: usize) -> Rgba {
    match index {
        0 | 1 => palette::GROUND,
        k => SOIL_COLOURS[(k - 2) % SOIL_COLOURS.len()],
    }
}

/// `c` scaled by `k` (alpha kept).
#[must_use]
pub fn shaded(c: Rgba, k: f64) -> Rgba {
    [0, 1, 2, 3].map(|i| {
        if i == 3 {
            c[3]
        } else {
            (f64::from(c[i]) * k).min(255.0) as u8
        }
    })
}

/// A terrain drawn.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TerrainOverlay {
    /// Mesh vertices (world, m), their unit normals and colours.
    pub positions: Vec<[f64; 3]>,
    /// Unit normals of the vertices.
    pub normals: Vec<[f64; 3]>,
    /// Colours of the vertices (by soil, blended at patch edges).
    pub colours: Vec<Rgba>,
    /// A factor on each vertex's colour by its height (higher ground lighter, 0.85 to
    /// 1.6; empty for a sheet over a plane).
    pub shades: Vec<f64>,
    /// Triangles, indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Whether the mesh is the ground itself (a height grid) or a sheet over the plane.
    pub is_ground: bool,
    /// The patches' edges on the surface, each a closed polyline (world, m).
    pub edges: Vec<Vec<[f64; 3]>>,
    /// Contour lines of the height grid (world, m), at [`contour_interval`] of its range.
    pub contours: Vec<[[f64; 3]; 2]>,
}

/// The world point of pose-frame point `p` on the model's ground: on a height grid
/// `(x, y, h(x, y))`, on the plane the plane's point.
#[must_use]
pub fn world_point(model: &Model, p: [f64; 2]) -> [f64; 3] {
    match model.heights() {
        Some(g) => [p[0], p[1], g.height(p)],
        None => of::rotate(of::world_from_plane(&model.ground), [p[0], p[1], 0.0]),
    }
}

/// The pose-frame point (x, y) of world point `w` on the model's ground: the map point
/// on a height grid, the plane's coordinates on the plane (inverse of [`world_point`]).
#[must_use]
pub fn pose_point(model: &Model, w: [f64; 3]) -> [f64; 2] {
    if model.heights().is_some() {
        return [w[0], w[1]];
    }
    let q = of::world_from_plane(&model.ground);
    let p = of::rotate([-q[0], -q[1], -q[2], q[3]], w);
    [p[0], p[1]]
}

/// Soil colour at map point `p`: the patches blended over what lies outside them.
fn colour_at(t: &Terrain, p: [f64; 2]) -> Rgba {
    let mut c = soil_colour(0).map(f64::from);
    for q in &t.patches {
        let w = q.weight(q.shape.distance(p));
        if w > 0.0 {
            let s = soil_colour(2 + q.soil);
            for i in 0..3 {
                c[i] = c[i] * (1.0 - w) + f64::from(s[i]) * w;
            }
        }
    }
    [c[0] as u8, c[1] as u8, c[2] as u8, 255]
}

/// A "nice" contour interval for a height range: about eight lines, 1, 2 or 5 times a
/// power of ten.
#[must_use]
pub fn contour_interval(range: f64) -> f64 {
    if range <= 0.0 {
        return 0.0;
    }
    let raw = range / 8.0;
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

/// The contour interval of a height range `range` (m) in the length unit of `units`: a
/// round number of feet in US units, of metres in SI (returned in metres).
#[must_use]
pub fn contour_step(range: f64, units: crate::units::System) -> f64 {
    let len = crate::units::Dimension::Length;
    let per = len.factor(units.unit(len)).unwrap_or(1.0);
    contour_interval(range / per) * per
}

impl TerrainOverlay {
    /// The drawing of `model`'s terrain, its contours at round heights in `units`; `None`
    /// without one.
    #[must_use]
    pub fn new(model: &Model, units: crate::units::System) -> Option<Self> {
        let t = model.terrain.as_deref()?;
        let mut o = Self::default();
        match &t.heights {
            Some(g) => o.grid_mesh(t, g, units),
            None => o.sheet(model, t),
        }
        for p in &t.patches {
            o.edges.push(
                outline(&p.shape)
                    .into_iter()
                    .map(|q| lift(model, q))
                    .collect(),
            );
        }
        Some(o)
    }

    fn push_vertex(&mut self, p: [f64; 3], n: [f64; 3], c: Rgba) -> u32 {
        self.positions.push(p);
        self.normals.push(n);
        self.colours.push(c);
        (self.positions.len() - 1) as u32
    }

    fn grid_mesh(
        &mut self,
        t: &Terrain,
        g: &crate::model::terrain::HeightGrid,
        units: crate::units::System,
    ) {
        self.is_ground = true;
        let stride = |n: usize| (n - 1).div_ceil(MAX_CELLS).max(1);
        let (sx, sy) = (stride(g.nx), stride(g.ny));
        let cols: Vec<usize> = (0..g.nx).step_by(sx).chain([g.nx - 1]).collect();
        let rows: Vec<usize> = (0..g.ny).step_by(sy).chain([g.ny - 1]).collect();
        let dedup = |mut v: Vec<usize>| {
            v.dedup();
            v
        };
        let (cols, rows) = (dedup(cols), dedup(rows));
        let at = |i: usize, j: usize| -> [f64; 2] {
            [
                g.origin[0] + g.spacing[0] * i as f64,
                g.origin[1] + g.spacing[1] * j as f64,
            ]
        };
        let h = |i: usize, j: usize| g.heights[j * g.nx + i];
        let [lo, hi] = g.range();
        // Higher ground a little lighter, so the relief reads from any side; the
        // lighting does the rest.
        let shade = |z: f64| {
            if hi > lo {
                0.85 + 0.75 * (z - lo) / (hi - lo)
            } else {
                1.0
            }
        };
        for &j in &rows {
            for &i in &cols {
                let p = at(i, j);
                let (i0, i1) = (i.saturating_sub(1), (i + 1).min(g.nx - 1));
                let (j0, j1) = (j.saturating_sub(1), (j + 1).min(g.ny - 1));
                let dx = (h(i1, j) - h(i0, j)) / (g.spacing[0] * (i1 - i0) as f64);
                let dy = (h(i, j1) - h(i, j0)) / (g.spacing[1] * (j1 - j0) as f64);
                let nn = (1.0 + dx * dx + dy * dy).sqrt();
                self.push_vertex(
                    [p[0], p[1], h(i, j)],
                    [-dx / nn, -dy / nn, 1.0 / nn],
                    colour_at(t, p),
                );
                self.shades.push(shade(h(i, j)));
            }
        }
        let w = cols.len() as u32;
        for r in 0..rows.len() as u32 - 1 {
            for c in 0..w - 1 {
                let k = r * w + c;
                self.triangles.push([k, k + 1, k + w + 1]);
                self.triangles.push([k, k + w + 1, k + w]);
            }
        }
        let step = contour_step(hi - lo, units);
        if step > 0.0 {
            self.contours = contours(g, &cols, &rows, lo, hi, step);
        }
    }

    /// The soil sheet over a plane's patches: a grid over their bounds, coloured by soil.
    fn sheet(&mut self, model: &Model, t: &Terrain) {
        let b = t.patches.iter().fold(
            [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, p| {
                let s = p.shape.bounds();
                let e = 0.5 * p.blend + SHEET_STEP;
                [
                    b[0].min(s[0] - e),
                    b[1].min(s[1] - e),
                    b[2].max(s[2] + e),
                    b[3].max(s[3] + e),
                ]
            },
        );
        // Clipped to a square of 400 m about the origin: a patch reaching beyond it is
        // drawn up to there (the plane itself is drawn that far).
        let clip = 200.0;
        let b = [
            b[0].max(-clip),
            b[1].max(-clip),
            b[2].min(clip),
            b[3].min(clip),
        ];
        if !(b[2] > b[0] && b[3] > b[1]) {
            return;
        }
        let n = |a: f64, z: f64| (((z - a) / SHEET_STEP).ceil() as usize).clamp(1, 2 * MAX_CELLS);
        let (nx, ny) = (n(b[0], b[2]), n(b[1], b[3]));
        let tilt = of::world_from_plane(&model.ground);
        let up = of::rotate(tilt, [0.0, 0.0, 1.0]);
        for j in 0..=ny {
            for i in 0..=nx {
                let p = [
                    b[0] + (b[2] - b[0]) * i as f64 / nx as f64,
                    b[1] + (b[3] - b[1]) * j as f64 / ny as f64,
                ];
                let c = colour_at(t, p);
                let w = of::rotate(tilt, [p[0], p[1], SHEET_LIFT]);
                self.push_vertex(w, up, c);
            }
        }
        let w = nx as u32 + 1;
        for r in 0..ny as u32 {
            for c in 0..nx as u32 {
                let k = r * w + c;
                // Cells wholly outside every patch are left to the plane.
                let corner = |k: u32| self.colours[k as usize] == palette::GROUND;
                if [k, k + 1, k + w, k + w + 1].iter().all(|k| corner(*k)) {
                    continue;
                }
                self.triangles.push([k, k + 1, k + w + 1]);
                self.triangles.push([k, k + w + 1, k + w]);
            }
        }
    }

    /// The soil under each track of a solution, by name, as the sandbox and recordings
    /// show it: `(left, right)`.
    #[must_use]
    pub fn soils_of(model: &Model, sol: &crate::model::Solution) -> Option<[String; 2]> {
        let t = model.terrain.as_deref()?;
        let c = sol.contact?;
        Some(Side::BOTH.map(|s| t.soil_name(usize::from(c.soils[s.index()])).to_owned()))
    }
}

/// A point of a patch edge lifted above the surface.
fn lift(model: &Model, p: [f64; 2]) -> [f64; 3] {
    let w = world_point(model, p);
    if model.heights().is_some() {
        [w[0], w[1], w[2] + LINE_LIFT]
    } else {
        let up = of::rotate(of::world_from_plane(&model.ground), [0.0, 0.0, LINE_LIFT]);
        of::add(w, up)
    }
}

/// The edge of a shape as a closed polyline in the pose frame, points at most 1 m apart.
fn outline(s: &Shape) -> Vec<[f64; 2]> {
    let corners: Vec<[f64; 2]> = match s {
        Shape::Rect([x0, y0, x1, y1]) => vec![[*x0, *y0], [*x1, *y0], [*x1, *y1], [*x0, *y1]],
        Shape::Circle([x, y, r]) => {
            let n = ((std::f64::consts::TAU * r).ceil() as usize).clamp(24, 720);
            (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / n as f64;
                    [x + r * a.cos(), y + r * a.sin()]
                })
                .collect()
        }
        Shape::Polygon(v) => v.clone(),
    };
    let mut out = Vec::new();
    for k in 0..corners.len() {
        let (a, b) = (corners[k], corners[(k + 1) % corners.len()]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = (len.ceil() as usize).clamp(1, 400);
        for i in 0..n {
            let t = i as f64 / n as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    if let Some(first) = out.first().copied() {
        out.push(first);
    }
    out
}

/// Contour segments of the grid's drawn samples (marching squares on each cell).
fn contours(
    g: &crate::model::terrain::HeightGrid,
    cols: &[usize],
    rows: &[usize],
    lo: f64,
    hi: f64,
    step: f64,
) -> Vec<[[f64; 3]; 2]> {
    let mut out = Vec::new();
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let p = |i: usize, j: usize| {
        [
            g.origin[0] + g.spacing[0] * i as f64,
            g.origin[1] + g.spacing[1] * j as f64,
            g.heights[j * g.nx + i],
        ]
    };
    for r in 0..rows.len().saturating_sub(1) {
        for c in 0..cols.len().saturating_sub(1) {
            let q = [
                p(cols[c], rows[r]),
                p(cols[c + 1], rows[r]),
                p(cols[c + 1], rows[r + 1]),
                p(cols[c], rows[r + 1]),
            ];
            for k in first..=last {
                let level = k as f64 * step;
                let mut cut = Vec::with_capacity(4);
                for e in 0..4 {
                    let (a, b) = (q[e], q[(e + 1) % 4]);
                    if (a[2] < level) != (b[2] < level) {
                        let t = (level - a[2]) / (b[2] - a[2]);
                        cut.push([
                            a[0] + t * (b[0] - a[0]),
                            a[1] + t * (b[1] - a[1]),
                            level + LINE_LIFT,
                        ]);
                    }
                }
                if cut.len() >= 2 {
                    out.push([cut[0], cut[1]]);
                }
                if cut.len() == 4 {
                    out.push([cut[2], cut[3]]);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contour_intervals_are_round() {
        assert_eq!(contour_interval(6.6), 1.0);
        assert_eq!(contour_interval(35.0), 5.0);
        assert_eq!(contour_interval(0.3), 0.05);
        assert_eq!(contour_interval(0.0), 0.0);
        // 6.6 m is 21.7 ft: every 5 ft in US units (every 1 m in SI).
        let us = contour_step(6.6, crate::units::System::Us);
        assert!((us - 5.0 * 0.3048).abs() < 1e-12, "{us}");
        assert!((contour_step(6.6, crate::units::System::Si) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn outlines_close_and_follow_the_shape() {
        let o = outline(&Shape::Rect([0.0, 0.0, 3.0, 2.0]));
        assert_eq!(o.first(), o.last());
        assert_eq!(o.len(), 3 + 2 + 3 + 2 + 1);
        for p in outline(&Shape::Circle([1.0, 2.0, 5.0])) {
            assert!(((p[0] - 1.0).hypot(p[1] - 2.0) - 5.0).abs() < 1e-9);
        }
    }
}
