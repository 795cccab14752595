//! Turns the overlay geometry of one solution (the same that the recorder logs) into a
//! [`DrawList`]: colours, the hull's shape, markers and the ground's grid and scale.

use super::draw::{DrawList, MeshVertex, box_corners, linear};
use crate::model::{Model, Solution};
use crate::overlay::hull::HullShape;
use crate::overlay::labels::{Annotations, Kind};
use crate::overlay::terrain::TerrainOverlay;
use crate::overlay::{GroundOverlay, Look, OrientedBox, VehicleOverlay, frame as of};
use crate::units::System;

/// One overlay shown alone ("focus").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Focus {
    /// Slip-velocity arrows.
    Slip,
    /// Shear-stress arrows.
    Shear,
    /// The normal-stress profile.
    NormalStress,
    /// Centres of rotation, pivot offset, radius and the no-slip turn.
    Centres,
    /// Resultant soil force on each track.
    Resultants,
}

impl Focus {
    /// Every focus, in the order offered.
    pub const ALL: [Self; 5] = [
        Self::Slip,
        Self::Shear,
        Self::NormalStress,
        Self::Centres,
        Self::Resultants,
    ];

    /// Its name in the view's menu.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Slip => "slip velocity",
            Self::Shear => "shear stress",
            Self::NormalStress => "normal stress",
            Self::Centres => "centres, pivot, radius",
            Self::Resultants => "track resultants",
        }
    }
}

/// The colours of the view and of exported figures: the dark ground of the screen (the
/// default) or a light one for slides and print ([`palette::light`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Theme {
    /// Dark ground, light sky, bright overlays.
    #[default]
    Dark,
    /// Light ground and sky, darker overlays.
    Light,
}

impl Theme {
    /// Every theme, in the order offered.
    pub const ALL: [Self; 2] = [Self::Dark, Self::Light];

    /// Its name in the menus.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Dark => "dark",
            Self::Light => "light",
        }
    }
}

/// The colours of a theme that the drawing uses.
#[derive(Clone, Copy)]
struct Colours {
    ground: palette::Rgba,
    grid: palette::Rgba,
    fine_grid: palette::Rgba,
    shadow: palette::Rgba,
    up_slope: palette::Rgba,
    cg: palette::Rgba,
    slip: palette::Rgba,
    shear: palette::Rgba,
    track_icr: palette::Rgba,
    hull_icr: palette::Rgba,
    pivot: palette::Rgba,
    resultant: palette::Rgba,
    trail: palette::Rgba,
    scale_light: palette::Rgba,
    scale_dark: palette::Rgba,
    background: Option<[f32; 4]>,
}

impl Colours {
    fn of(theme: Theme) -> Self {
        use palette::light as l;
        match theme {
            Theme::Dark => Self {
                ground: palette::GROUND,
                grid: palette::GRID,
                fine_grid: palette::FINE_GRID,
                shadow: SHADOW,
                up_slope: palette::UP_SLOPE,
                cg: palette::CG,
                slip: palette::SLIP,
                shear: palette::SHEAR,
                track_icr: palette::TRACK_ICR,
                hull_icr: palette::HULL_ICR,
                pivot: palette::PIVOT,
                resultant: palette::RESULTANT,
                trail: palette::TRAIL,
                scale_light: palette::SCALE_LIGHT,
                scale_dark: palette::SCALE_DARK,
                background: None,
            },
            Theme::Light => Self {
                ground: l::GROUND,
                grid: l::GRID,
                fine_grid: l::FINE_GRID,
                shadow: LIGHT_SHADOW,
                up_slope: l::UP_SLOPE,
                cg: l::CG,
                slip: l::SLIP,
                shear: l::SHEAR,
                track_icr: l::TRACK_ICR,
                hull_icr: l::HULL_ICR,
                pivot: l::PIVOT,
                resultant: l::RESULTANT,
                trail: l::TRAIL,
                scale_light: l::SCALE_MID,
                scale_dark: l::SCALE_DARK,
                background: Some(l::SKY),
            },
        }
    }
}

/// How the hull is drawn: translucent over the stresses under it (the default), opaque
/// (the far track and what lies behind the hull hidden, for a slide), or not at all.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HullStyle {
    /// Translucent (opacity 0.55): its shape, and the pivot and stresses through it.
    #[default]
    Ghost,
    /// Opaque.
    Solid,
    /// Not drawn.
    Hidden,
}

impl HullStyle {
    /// Every style, in the order offered.
    pub const ALL: [Self; 3] = [Self::Ghost, Self::Solid, Self::Hidden];

    /// Its name in the view's menu.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Ghost => "ghost",
            Self::Solid => "solid",
            Self::Hidden => "hidden",
        }
    }
}

/// Which overlays to draw.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent on/off toggles of the overlays, one checkbox each"
)]
pub struct Show {
    /// Slip-velocity arrows at the nodes.
    pub slip: bool,
    /// Shear-stress arrows at the nodes.
    pub shear: bool,
    /// Normal-stress bars.
    pub normal_stress: bool,
    /// Centres of rotation and the pivot offset.
    pub centres: bool,
    /// The trajectory trail.
    pub trail: bool,
    /// Resultant soil force on each track.
    pub resultants: bool,
    /// Multiplies the length of every arrow.
    pub arrow_scale: f64,
    /// Multiplies the length of the slip arrows on top of `arrow_scale` (1: the overlay's
    /// scale, [`crate::overlay::SLIP_M_PER_M_PER_S`]).
    pub slip_scale: f64,
    /// Multiplies the height of the normal-stress profile (1: the overlay's scale,
    /// [`crate::overlay::BAR_M_AT_MEAN_PRESSURE`]).
    pub bar_scale: f64,
    /// Labels, dimension lines, the legend and the scale bar's label.
    pub annotations: bool,
    /// One overlay shown alone (the toggles above are kept for when it is cleared).
    pub focus: Option<Focus>,
    /// Units of the scale bar and the labels (the sandbox sets them from its units switch
    /// every frame).
    pub units: System,
    /// How the hull is drawn.
    pub hull: HullStyle,
    /// The colours: dark (the screen) or light (slides).
    pub theme: Theme,
}

impl Show {
    /// What is drawn: the toggles, or with a focus only the focused overlay.
    #[must_use]
    pub fn effective(&self) -> Self {
        let Some(f) = self.focus else {
            return self.clone();
        };
        Self {
            slip: f == Focus::Slip,
            shear: f == Focus::Shear,
            normal_stress: f == Focus::NormalStress,
            centres: f == Focus::Centres,
            trail: false,
            resultants: f == Focus::Resultants,
            focus: None,
            ..self.clone()
        }
    }
}

impl Default for Show {
    fn default() -> Self {
        Self {
            slip: true,
            shear: true,
            normal_stress: true,
            centres: true,
            trail: true,
            resultants: false,
            arrow_scale: 1.0,
            slip_scale: 1.0,
            bar_scale: 1.0,
            annotations: true,
            focus: None,
            units: System::Si,
            hull: HullStyle::Ghost,
            theme: Theme::Dark,
        }
    }
}

/// The colours of the drawing: the overlay's one palette.
pub use crate::overlay::palette;

fn plain_box(d: &mut DrawList, b: &OrientedBox, color: [u8; 4]) {
    d.hexahedron(
        &box_corners(b.center, b.half_size, b.rotation),
        linear(color),
    );
}

/// The hull: the overlay's shape ([`HullShape`]: the box with a sloped glacis, a bow plate
/// and the commander's cupola) placed at the hull box's pose, so that the hull shows which
/// way is forward and up.
fn hull(d: &mut DrawList, b: &OrientedBox, alpha: f32) {
    let shape = HullShape::new(b.half_size);
    let mut c = linear(palette::HULL);
    c[3] = alpha;
    for k in shape.solids() {
        let world = k.map(|p| of::add(b.center, of::rotate(b.rotation, p)));
        d.hexahedron(&world, c);
    }
}

/// The terrain's mesh (soil colours, the ground's own in the theme's ground colour), its
/// contour lines and the patches' edges.
fn terrain_mesh(d: &mut DrawList, t: &TerrainOverlay, c: &Colours) {
    let colour = |i: usize| {
        let k = t.colours[i];
        let base = if k == palette::GROUND { c.ground } else { k };
        linear(crate::overlay::terrain::shaded(
            base,
            t.shades.get(i).copied().unwrap_or(1.0),
        ))
    };
    for tri in &t.triangles {
        for &i in tri {
            let i = i as usize;
            d.triangles.push(MeshVertex {
                position: t.positions[i].map(|x| x as f32),
                normal: t.normals[i].map(|x| x as f32),
                color: colour(i),
            });
        }
    }
    for [a, b] in &t.contours {
        d.line(*a, *b, linear(c.grid));
    }
    for e in &t.edges {
        d.polyline(e, linear(palette::PATCH_EDGE));
    }
}

/// Opacity of the hull: enough to read its shape, little enough to see the pivot offset
/// and the stress field under it.
const HULL_ALPHA: f32 = 0.55;

/// Everything one frame shows: ground, vehicle and the chosen overlays. `trail` holds
/// the CG's ground points so far (world, m).
#[must_use]
pub fn frame(
    model: &Model,
    look: &Look,
    sol: &Solution,
    trail: &[[f64; 3]],
    show: &Show,
) -> DrawList {
    let show = &show.effective();
    let c = Colours::of(show.theme);
    let mut d = DrawList {
        background: c.background,
        ..DrawList::default()
    };
    let ground = GroundOverlay::new(model, look);
    let v = VehicleOverlay::new(model, look, sol);
    let ann = Annotations::new(model, sol, &v, show.units);
    let tilt = of::world_from_plane(&model.ground);

    // Ground: the plane, its coarse grid, a fine grid about the vehicle and the scale bar;
    // on a height grid the terrain's mesh instead; the soil patches over either.
    let terrain = TerrainOverlay::new(model, show.units);
    if !terrain.as_ref().is_some_and(|t| t.is_ground) {
        plain_box(&mut d, &ground.plane, c.ground);
        for [a, b] in &ground.grid {
            d.line(*a, *b, linear(c.grid));
        }
        let centre = [sol.pose[0].round(), sol.pose[1].round()];
        for [a, b] in crate::overlay::fine_grid(&model.ground, centre) {
            d.line(a, b, linear(c.fine_grid));
        }
    }
    if let Some(t) = &terrain {
        terrain_mesh(&mut d, t, &c);
    }
    scale_bar(&mut d, &ann, 0.25, &c);
    if let Some(a) = ground.up_slope {
        d.arrow(a.origin, a.vector, 0.08, linear(c.up_slope));
    }

    // Vehicle (the hull last, translucent unless drawn solid).
    shadow(&mut d, &v, model, c.shadow);
    match show.hull {
        HullStyle::Ghost => {
            let first_hull = d.triangles.len();
            hull(&mut d, &v.hull, HULL_ALPHA);
            d.make_translucent(first_hull);
        }
        HullStyle::Solid => hull(&mut d, &v.hull, 1.0),
        HullStyle::Hidden => {}
    }
    for t in &v.tracks {
        if let Some(b) = &t.belt {
            plain_box(&mut d, b, palette::TRACK);
        }
    }
    running_gear(&mut d, &v, model, look);
    let up = v.world_from_body.direction([0.0, 0.0, 1.0]);
    let cg_top = of::add(v.cg, of::scale(v.hull.half_size[2] * 2.0, up));
    d.marker(cg_top, 0.16, linear(c.cg));
    d.line(v.cg_ground, cg_top, linear(c.cg));
    d.marker(v.cg_ground, 0.1, linear(c.cg));

    let s = show.arrow_scale;
    // The overlay places the node arrows on the top of the belt, the slip on its outer
    // half and the shear on its inner half, and the stress profile on its centre line;
    // the arrows are drawn at the overlay's evenly chosen stations only.
    for t in &v.tracks {
        if show.normal_stress {
            stress_profile(&mut d, t, show.bar_scale);
        }
        if show.slip {
            for a in t.stations.iter().filter_map(|&i| t.slip.get(i)) {
                d.arrow(
                    a.origin,
                    of::scale(s * show.slip_scale, a.vector),
                    0.022,
                    linear(c.slip),
                );
            }
        }
        if show.shear {
            for a in t.stations.iter().filter_map(|&i| t.shear.get(i)) {
                d.arrow(a.origin, of::scale(s, a.vector), 0.022, linear(c.shear));
            }
        }
        if let Some(p) = t.icr.filter(|_| show.centres) {
            d.marker(p, 0.16, linear(c.track_icr));
        }
    }
    if show.centres {
        centres(&mut d, &v, &ann, &c);
    }
    if show.resultants {
        for a in v.tracks.iter().filter_map(|t| t.resultant) {
            d.arrow(a.origin, of::scale(s, a.vector), 0.05, linear(c.resultant));
        }
    }
    if show.trail && trail.len() > 1 {
        let lifted: Vec<[f64; 3]> = trail
            .iter()
            .map(|p| of::add(*p, of::rotate(tilt, [0.0, 0.0, 0.02])))
            .collect();
        d.polyline(&lifted, linear(c.trail));
    }
    d
}

/// The ground scale bar of the annotations: alternating light and mid-grey stripes.
fn scale_bar(d: &mut DrawList, ann: &Annotations, width: f64, c: &Colours) {
    let bar = &ann.scale_bar;
    let up = [0.0, 0.0, 1.0];
    let quads = bar.stripe_quads(bar.stripes.max(1), width, up);
    for (k, q) in quads.into_iter().enumerate() {
        // Light and dark stripes, both reading on the theme's ground.
        let color = if k % 2 == 0 {
            c.scale_light
        } else {
            c.scale_dark
        };
        // Lit from above whatever the quad's winding (lit from below, both stripes drew
        // near black: the "black and grey block" of an export).
        d.quad_facing(q, up, linear(color));
    }
}

/// The normal stress as a continuous profile standing on each belt's centre line: a band
/// from the belt up to the stress at every node, coloured by the stress map, with its top
/// edge drawn as a line.
fn stress_profile(d: &mut DrawList, t: &crate::overlay::TrackOverlay, bar_scale: f64) {
    let top = |b: &crate::overlay::Bar| {
        of::add(
            b.base,
            of::scale(
                0.5 * bar_scale,
                [
                    b.top[0] - b.base[0],
                    b.top[1] - b.base[1],
                    b.top[2] - b.base[2],
                ],
            ),
        )
    };
    let first = d.triangles.len();
    for w in t.normal_stress.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let (ta, tb) = (top(a), top(b));
        let (mut ca, mut cb) = (linear(a.colour), linear(b.colour));
        ca[3] = PROFILE_ALPHA;
        cb[3] = PROFILE_ALPHA;
        d.shaded_quad([a.base, b.base, tb, ta], [ca, cb, cb, ca]);
    }
    d.make_translucent(first);
    let edge: Vec<[f64; 3]> = t.normal_stress.iter().map(top).collect();
    d.polyline(&edge, linear([235, 235, 235, 255]));
    // The same colours as a strip on the belt's top along its centre line, which the top
    // view sees (the standing band is edge-on from above).
    if let Some(belt) = &t.belt {
        let across = of::rotate(belt.rotation, [0.0, 0.12 * belt.half_size[1], 0.0]);
        for w in t.normal_stress.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let (ca, cb) = (linear(a.colour), linear(b.colour));
            let m = of::scale(-1.0, across);
            d.shaded_quad(
                [
                    of::add(a.base, m),
                    of::add(b.base, m),
                    of::add(b.base, across),
                    of::add(a.base, across),
                ],
                [ca, cb, cb, ca],
            );
        }
    }
}

/// Opacity of the stress profile: arrows behind it stay visible.
const PROFILE_ALPHA: f32 = 0.85;

/// Centres of rotation, the pivot-offset and radius dimension lines, the no-slip turn.
fn centres(d: &mut DrawList, v: &VehicleOverlay, ann: &Annotations, c: &Colours) {
    if let Some(p) = v.hull_icr {
        d.marker(p, 0.24, linear(c.hull_icr));
    }
    // The pivot-offset dimension line is drawn in screen space (`annotate`), so that it
    // reads at any zoom; here only the pivot's mark.
    if ann.dimension(Kind::PivotOffset).is_some()
        && let Some(l) = ann.of(Kind::Pivot).next()
    {
        d.marker(l.anchor, 0.12, linear(c.pivot));
    }
    // The radius line and the no-slip circle are drawn in screen space (`annotate`).
}

/// Road wheels, sprocket and idler on the outer face of each belt, and the belt's runs up
/// to the sprocket (front, at the approach angle) and the idler (rear, at the departure
/// angle), from the vehicle's parameters: as many road wheels as the road-wheel spacing
/// fits in the contact length, each of radius `0.45 s` (at most half the belt's height).
fn running_gear(d: &mut DrawList, v: &VehicleOverlay, model: &Model, look: &Look) {
    let veh = &model.vehicle;
    let s = veh.road_wheel_spacing.max(0.05);
    let l = veh.contact_length;
    let n = ((l / s).round() as usize + 1).clamp(2, 12);
    let r = (0.45 * s).min(0.5 * look.track_height);
    let wheel = linear(WHEEL);
    let hub = linear(HUB);
    let body = v.world_from_body;
    let axis = body.direction([0.0, 1.0, 0.0]);
    // The ends: centre height and distance beyond the contact from the belt's angle.
    // The belt's top run stays just under the belt's top (the node overlays lie on it).
    let th = 0.06;
    let r_end = 0.8 * r;
    let h_end = (look.track_height - th - r_end).max(r_end);
    let run = |angle: f64| h_end / angle.tan().max(0.2);
    let (x_front, x_rear) = (
        0.5 * l + run(veh.approach_angle),
        -0.5 * l - run(veh.departure_angle),
    );
    for j in [1.0, -1.0] {
        let y_face = j * (0.5 * veh.tread + 0.5 * veh.track_width + 0.03);
        for k in 0..n {
            let x = (k as f64 - 0.5 * (n - 1) as f64) * (l - 2.0 * r).max(0.0) / (n - 1) as f64;
            let c = body.apply([x, y_face, r + 0.02]);
            d.cylinder(c, axis, r, 0.03, 20, wheel);
            let c = body.apply([x, y_face + j * 0.035, r + 0.02]);
            d.cylinder(c, axis, 0.35 * r, 0.01, 12, hub);
        }
        for x in [x_front, x_rear] {
            let c = body.apply([x, y_face, h_end]);
            d.cylinder(c, axis, r_end, 0.03, 20, wheel);
            let c = body.apply([x, y_face + j * 0.035, h_end]);
            d.cylinder(c, axis, 0.5 * r_end, 0.01, 12, hub);
        }
        // The belt's runs from the ends of the contact up round the end wheels, and the
        // top run between them.
        let y = j * 0.5 * veh.tread;
        let hw = 0.5 * veh.track_width;
        let top = h_end + r_end;
        for (a, b) in [
            ([0.5 * l, 0.0], [x_front, top]),
            ([-0.5 * l, 0.0], [x_rear, top]),
            ([x_rear, top], [x_front, top]),
        ] {
            let k: [[f64; 3]; 8] = std::array::from_fn(|i| {
                let (px, pz) = if matches!(i % 4, 0 | 3) {
                    (a[0], a[1])
                } else {
                    (b[0], b[1])
                };
                let py = if matches!(i % 4, 0 | 1) {
                    y - hw
                } else {
                    y + hw
                };
                let dz = if i < 4 { 0.0 } else { th };
                body.apply([px, py, pz + dz])
            });
            d.hexahedron(&k, linear(palette::TRACK));
        }
    }
}

/// Road wheels and the end wheels: dark rubber grey.
const WHEEL: [u8; 4] = [52, 54, 56, 255];
/// Their hubs: light olive.
const HUB: [u8; 4] = [150, 150, 120, 255];

/// A dark translucent shadow of the hull and belts on the ground, cast along the light.
fn shadow(d: &mut DrawList, v: &VehicleOverlay, model: &Model, colour: palette::Rgba) {
    let light = super::renderer::LIGHT;
    let n = v.world_from_body.direction([0.0, 0.0, 1.0]);
    let o = v.world_from_body.apply([0.0, 0.0, 0.008]);
    let l = [
        f64::from(light[0]),
        f64::from(light[1]),
        f64::from(light[2]),
    ];
    let ln = l[0] * n[0] + l[1] * n[1] + l[2] * n[2];
    if ln > -1e-3 {
        return;
    }
    // Projects a point onto the ground plane along the light.
    let onto = |p: [f64; 3]| {
        let h = (p[0] - o[0]) * n[0] + (p[1] - o[1]) * n[1] + (p[2] - o[2]) * n[2];
        of::add(p, of::scale(-h / ln, l))
    };
    let mut boxes = vec![v.hull];
    boxes.extend(v.tracks.iter().filter_map(|t| t.belt));
    let _ = model;
    for b in boxes {
        let k = box_corners(b.center, b.half_size, b.rotation).map(onto);
        // The shadow of a box is the hull of its projected corners: draw the projected
        // faces (top and sides) as flat triangles; overlapping parts blend once per face.
        let faces = [
            [4, 5, 6, 7],
            [0, 1, 5, 4],
            [1, 2, 6, 5],
            [2, 3, 7, 6],
            [3, 0, 4, 7],
        ];
        for f in faces {
            d.quad_with_normal([k[f[0]], k[f[1]], k[f[2]], k[f[3]]], n, linear(colour));
        }
    }
}

/// The ground in the hull's shadow: the ground colour at about half its brightness.
const SHADOW: [u8; 4] = [30, 32, 30, 255];
/// The light ground in the hull's shadow.
const LIGHT_SHADOW: [u8; 4] = [185, 184, 178, 255];

/// What a camera frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Framing {
    /// The vehicle (hull and belts) at about half the view.
    Vehicle,
    /// The turn: the vehicle, the turn centre and the CG's circle about it, the no-slip
    /// centre.
    Turn,
}

/// Aspect (width / height) the default cameras frame for: `render`'s default 1280x720.
pub const DEFAULT_ASPECT: f32 = 16.0 / 9.0;

/// Share of the view's height (or width, whichever binds) the framed points span.
pub const FILL: f32 = 0.55;

/// As [`FILL`] for the top view, where the arrows reach beyond the belts.
pub const TOP_FILL: f32 = 0.4;

/// As [`FILL`] for [`Framing::Turn`]: the turn centre (with the CG's circle for a tight
/// turn) and the no-slip centre nearly fill the view (at 0.55 the vehicle on a 12 m circle
/// was a few pixels).
pub const TURN_FILL: f32 = 0.85;

fn v3(p: [f64; 3]) -> glam::Vec3 {
    glam::Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

/// The corners of the hull and belt boxes (world, m).
#[must_use]
pub fn vehicle_points(v: &VehicleOverlay) -> Vec<glam::Vec3> {
    let mut boxes = vec![v.hull];
    boxes.extend(v.tracks.iter().filter_map(|t| t.belt));
    boxes
        .iter()
        .flat_map(|b| box_corners(b.center, b.half_size, b.rotation))
        .map(v3)
        .collect()
}

/// Below this ratio of the vehicle's length to the CG circle's diameter, "fit turn" frames
/// the vehicle and the turn centre instead of the whole circle (so the vehicle stays about
/// a quarter of the view or more: at 64 ft the whole circle left it at 90 of 720 pixels,
/// its labels piled on it).
pub const TURN_VEHICLE_FRACTION: f64 = 0.25;

/// The points a "fit turn" frames: the vehicle, the turn centre with the CG's circle about
/// it (four points at the radius) and the no-slip centre; when the circle is so large that
/// the vehicle would be under [`TURN_VEHICLE_FRACTION`] of it, the vehicle, the turn centre
/// and the no-slip centre only (the radius line and the near arc). Only the vehicle when
/// straight or when the circle is larger than 400 m.
#[must_use]
pub fn turn_points(model: &Model, sol: &Solution, v: &VehicleOverlay) -> Vec<glam::Vec3> {
    let mut pts = vehicle_points(v);
    if let Some(c) = v.hull_icr {
        let r = (c[0] - v.cg_ground[0]).hypot(c[1] - v.cg_ground[1]);
        if r < 400.0 {
            let length = v.hull.half_size[0] * 2.0;
            if length >= TURN_VEHICLE_FRACTION * 2.0 * r {
                for (dx, dy) in [(r, 0.0), (-r, 0.0), (0.0, r), (0.0, -r)] {
                    pts.push(v3([c[0] + dx, c[1] + dy, c[2]]));
                }
            } else {
                pts.push(v3(c));
            }
            let ann = Annotations::new(model, sol, v, System::Si);
            if let Some(k) = ann.kinematic.filter(|k| k.radius < 400.0) {
                pts.push(v3(k.centre));
            }
        }
    }
    pts
}

/// A camera of the kind asked for (`top` or orbit) framing `what` in a view of `aspect`.
/// The orbit camera looks from behind and to the right of the vehicle; the top view has
/// world +y up, or the vehicle's heading up with `heading_up`.
#[must_use]
pub fn framed_camera(
    model: &Model,
    look: &Look,
    sol: &Solution,
    top: bool,
    heading_up: bool,
    aspect: f32,
    what: Framing,
) -> super::Camera {
    let v = VehicleOverlay::new(model, look, sol);
    let mut cam = if top {
        let mut c = super::Camera::top(v3(v.cg_ground), 7.0);
        if heading_up {
            set_heading_up(&mut c, sol);
        }
        c
    } else {
        super::Camera::orbit_behind(v3(v.cg_ground), sol.pose[2] as f32)
    };
    let pts = match what {
        Framing::Vehicle => vehicle_points(&v),
        Framing::Turn => turn_points(model, sol, &v),
    };
    let fill = match (what, top) {
        // The turn's points lie on its circle (nothing reaches beyond it): fill the view,
        // so that the vehicle on the circle stays as large as it can.
        (Framing::Turn, _) => TURN_FILL,
        (Framing::Vehicle, true) => TOP_FILL,
        (Framing::Vehicle, false) => FILL,
    };
    cam.fit(&pts, aspect, fill);
    cam
}

/// The point a camera following the vehicle looks at: the middle of the hull and belt
/// boxes (where [`framed_camera`] puts it).
#[must_use]
pub fn follow_target(model: &Model, look: &Look, sol: &Solution) -> glam::Vec3 {
    let pts = vehicle_points(&VehicleOverlay::new(model, look, sol));
    let lo = pts
        .iter()
        .copied()
        .fold(glam::Vec3::splat(f32::MAX), glam::Vec3::min);
    let hi = pts
        .iter()
        .copied()
        .fold(glam::Vec3::splat(f32::MIN), glam::Vec3::max);
    0.5 * (lo + hi)
}

/// Turns a top view so that the vehicle's heading points up the image.
pub fn set_heading_up(camera: &mut super::Camera, sol: &Solution) {
    if let super::Projection::Top { up, .. } = &mut camera.projection {
        {
            *up = sol.pose[2] as f32;
        }
    }
}

/// The camera a frame of `sol` is shown with by default: orbiting behind the vehicle, or
/// from the top (world +y up), framing the vehicle at about half the view of
/// [`DEFAULT_ASPECT`].
#[must_use]
pub fn default_camera(model: &Model, look: &Look, sol: &Solution, top: bool) -> super::Camera {
    framed_camera(
        model,
        look,
        sol,
        top,
        false,
        DEFAULT_ASPECT,
        Framing::Vehicle,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hull_is_drawn_translucent_opaque_or_not_at_all() {
        let (model, sol) = crate::presets::default_turn();
        let look = Look::for_model(&model);
        let draw = |hull| {
            let show = Show {
                hull,
                ..Show::default()
            };
            frame(&model, &look, &sol, &[], &show)
        };
        let (ghost, solid, hidden) = (
            draw(HullStyle::Ghost),
            draw(HullStyle::Solid),
            draw(HullStyle::Hidden),
        );
        // A ghost hull is translucent, a solid one opaque, a hidden one not drawn; the
        // rest of the drawing is the same.
        let hull = ghost.translucent.len() - hidden.translucent.len();
        assert!(hull > 0);
        assert_eq!(ghost.triangles.len(), hidden.triangles.len());
        assert_eq!(solid.translucent.len(), hidden.translucent.len());
        assert_eq!(solid.triangles.len(), ghost.triangles.len() + hull);
    }
}
