//! The one palette of the drawing: a named colour for every kind of thing drawn, shared by
//! the recorder, the renderer and the sandbox, and the colour map of normal stress.
//!
//! Legibility rule (WCAG 2.1 contrast for graphics, 3:1): every colour of a thing drawn
//! over a surface has a relative luminance of at least [`MIN_LUMINANCE`] (0.20), which gives
//! at least 3:1 against Rerun's dark panel (luminance about [`RERUN_BACKGROUND_LUMINANCE`])
//! and against the ground ([`GROUND`], luminance about 0.03). Surfaces (ground, grid, belts,
//! hull) are dark so the things drawn on them stand out. `tests` checks the rule and that
//! the colours differ from each other.

pub use super::colour::Rgba;
use super::colour::viridis;

/// Relative luminance of Rerun's dark background (the viewer's panel colour, about
/// `#0d1011`).
pub const RERUN_BACKGROUND_LUMINANCE: f64 = 0.007;
/// Least relative luminance of a thing drawn (markers, arrows, lines, series).
pub const MIN_LUMINANCE: f64 = 0.20;

/// Ground plane: dark slate (a surface).
pub const GROUND: Rgba = [44, 47, 44, 255];
/// Coarse (10 m) ground grid.
pub const GRID: Rgba = [92, 96, 90, 255];
/// Fine (1 m) ground grid about the vehicle.
pub const FINE_GRID: Rgba = [66, 70, 65, 255];
/// Hull: olive drab, translucent.
pub const HULL: Rgba = [110, 124, 70, 110];
/// The hull's edges: a lighter olive, so the shape reads through the translucent faces.
pub const HULL_EDGE: Rgba = [170, 184, 120, 255];
/// Track belts: mid grey, lighter than the ground.
pub const TRACK: Rgba = [96, 96, 104, 255];
/// The scale bar's light stripes.
pub const SCALE_LIGHT: Rgba = [250, 250, 250, 255];
/// The scale bar's dark stripes (mid grey: reads on the dark ground too).
pub const SCALE_DARK: Rgba = [120, 120, 120, 255];
/// The edge of a soil patch: pale sand (a line over the ground, WCAG rule).
pub const PATCH_EDGE: Rgba = [226, 200, 140, 255];
/// Up-slope arrow: light grey.
pub const UP_SLOPE: Rgba = [200, 200, 200, 255];

/// Slip velocity (the belt's velocity over the ground): sky blue.
pub const SLIP: Rgba = [70, 160, 255, 255];
/// Shear stress (the soil's pull on the belt): orange.
pub const SHEAR: Rgba = [255, 140, 30, 255];
/// Resultant soil force on each track: green.
pub const RESULTANT: Rgba = [110, 220, 80, 255];
/// Centre of gravity: white.
pub const CG: Rgba = [245, 245, 245, 255];
/// The hull's instantaneous centre of rotation (the turn centre): red.
pub const HULL_ICR: Rgba = [255, 72, 72, 255];
/// The pivot (the hull ICR's foot on the body x axis) and the pivot offset `P`: violet.
pub const PIVOT: Rgba = [200, 110, 255, 255];
/// Each track's slip pole (its instantaneous centre of rotation): cyan.
pub const TRACK_ICR: Rgba = [40, 215, 215, 255];
/// The CG's path: yellow.
pub const TRAIL: Rgba = [250, 220, 50, 255];
/// The kinematic (no-slip) turn centre and circle, drawn as a ghost: pale lilac.
pub const KINEMATIC: Rgba = [190, 180, 230, 200];
/// The ring about a picked node: pink.
pub const PICK: Rgba = [255, 120, 190, 255];

/// A left-track series (and anything drawn per left track in a plot): light blue.
pub const LEFT: Rgba = [110, 180, 255, 255];
/// A right-track series: light orange.
pub const RIGHT: Rgba = [255, 170, 80, 255];
/// `[left, right]`.
pub const SIDES: [Rgba; 2] = [LEFT, RIGHT];
/// A single or total series: near white.
pub const TOTAL: Rgba = [230, 230, 230, 255];
/// A limit drawn as a line in a plot (available power, the L/2 pivot threshold): red.
pub const LIMIT: Rgba = [255, 100, 130, 255];
/// Markers where a limit criterion tripped: yellow.
pub const TRIPPED: Rgba = [255, 230, 60, 255];
/// Measured data beside a model's line: light green.
pub const MEASURED: Rgba = [150, 230, 120, 255];

/// Every named colour of a thing drawn over a surface, with its name (for tests and the
/// legend).
pub const THINGS: [(&str, Rgba); 11] = [
    ("slip", SLIP),
    ("shear", SHEAR),
    ("resultant", RESULTANT),
    ("cg", CG),
    ("hull icr", HULL_ICR),
    ("pivot", PIVOT),
    ("track icr", TRACK_ICR),
    ("trail", TRAIL),
    ("kinematic", KINEMATIC),
    ("pick", PICK),
    ("up-slope", UP_SLOPE),
];

/// Every series colour of the plots.
pub const SERIES: [(&str, Rgba); 6] = [
    ("left", LEFT),
    ("right", RIGHT),
    ("total", TOTAL),
    ("limit", LIMIT),
    ("tripped", TRIPPED),
    ("measured", MEASURED),
];

/// The light theme of the sandbox's view and its exported figures (slides, printed
/// pages): a pale ground and sky, and the things drawn on it in darker colours of the same
/// hues, each at 3:1 or more against [`light::GROUND`] (`tests`). Labels keep their dark
/// boxes, so their colours are the dark theme's.
pub mod light {
    use super::Rgba;

    /// Ground plane: warm off-white.
    pub const GROUND: Rgba = [236, 234, 226, 255];
    /// Coarse (10 m) ground grid.
    pub const GRID: Rgba = [175, 175, 168, 255];
    /// Fine (1 m) ground grid.
    pub const FINE_GRID: Rgba = [210, 209, 202, 255];
    /// Background above the horizon, linear RGBA.
    pub const SKY: [f32; 4] = [0.80, 0.84, 0.90, 1.0];
    /// Slip velocity: blue.
    pub const SLIP: Rgba = [20, 100, 210, 255];
    /// Shear stress: burnt orange.
    pub const SHEAR: Rgba = [200, 80, 0, 255];
    /// Track resultants: green.
    pub const RESULTANT: Rgba = [30, 130, 20, 255];
    /// Centre of gravity: near black.
    pub const CG: Rgba = [25, 25, 25, 255];
    /// Turn centre: red.
    pub const HULL_ICR: Rgba = [200, 20, 20, 255];
    /// Pivot: violet.
    pub const PIVOT: Rgba = [130, 40, 200, 255];
    /// Slip poles: dark cyan.
    pub const TRACK_ICR: Rgba = [0, 125, 130, 255];
    /// The CG's path: dark gold.
    pub const TRAIL: Rgba = [170, 120, 0, 255];
    /// The no-slip turn: dark lilac.
    pub const KINEMATIC: Rgba = [100, 80, 170, 255];
    /// Up-slope arrow: dark grey.
    pub const UP_SLOPE: Rgba = [90, 90, 90, 255];
    /// The scale bar's dark stripes.
    pub const SCALE_DARK: Rgba = [30, 30, 30, 255];
    /// The scale bar's other stripes: mid grey (white would vanish on the pale ground).
    pub const SCALE_MID: Rgba = [125, 125, 125, 255];

    /// Every overlay drawn on the light ground, with its name (tests).
    pub const THINGS: [(&str, Rgba); 10] = [
        ("slip", SLIP),
        ("shear", SHEAR),
        ("resultant", RESULTANT),
        ("cg", CG),
        ("hull icr", HULL_ICR),
        ("pivot", PIVOT),
        ("track icr", TRACK_ICR),
        ("trail", TRAIL),
        ("kinematic", KINEMATIC),
        ("up-slope", UP_SLOPE),
    ];
}

/// Lower end of the normal-stress map on viridis: its darkest quarter is too dark to read on
/// a dark background, so the map starts at 0.35 of viridis (luminance about 0.13).
const STRESS_MAP_START: f64 = 0.35;

/// The colour of normal stress `value` on `[0, max]` Pa (clamped): viridis from
/// `STRESS_MAP_START` (teal-blue, low) to its end (yellow, high).
#[must_use]
pub fn normal_stress(value: f64, max: f64) -> Rgba {
    let t = if max > 0.0 && value.is_finite() {
        (value / max).clamp(0.0, 1.0)
    } else {
        0.0
    };
    viridis(STRESS_MAP_START + (1.0 - STRESS_MAP_START) * t, 1.0)
}

/// WCAG relative luminance of an sRGB colour (alpha ignored), 0 (black) to 1 (white).
#[must_use]
pub fn relative_luminance(c: Rgba) -> f64 {
    let lin = |b: u8| {
        let x = f64::from(b) / 255.0;
        if x <= 0.040_45 {
            x / 12.92
        } else {
            ((x + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2])
}

/// WCAG contrast ratio of two luminances (1 to 21).
#[must_use]
pub fn contrast(l1: f64, l2: f64) -> f64 {
    let (hi, lo) = if l1 > l2 { (l1, l2) } else { (l2, l1) };
    (hi + 0.05) / (lo + 0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn luminance_of_black_white_and_a_known_grey() {
        assert!(relative_luminance([0, 0, 0, 255]).abs() < 1e-12);
        assert!((relative_luminance([255, 255, 255, 255]) - 1.0).abs() < 1e-12);
        // sRGB 50 % grey (#777777 is 0.184 by the WCAG formula).
        assert!((relative_luminance([0x77, 0x77, 0x77, 255]) - 0.184).abs() < 1e-3);
        assert!((contrast(1.0, 0.0) - 21.0).abs() < 1e-12);
    }

    #[test]
    fn every_thing_and_series_reads_on_the_dark_background_and_on_the_ground() {
        let ground = relative_luminance(GROUND);
        for (name, c) in THINGS.iter().chain(SERIES.iter()) {
            let l = relative_luminance(*c);
            assert!(l >= MIN_LUMINANCE, "{name}: luminance {l:.3}");
            assert!(
                contrast(l, RERUN_BACKGROUND_LUMINANCE) >= 3.0,
                "{name} on the viewer's background"
            );
            assert!(contrast(l, ground) >= 3.0, "{name} on the ground");
        }
        // The belts stand out from the ground, the arrows from the belts.
        let belt = relative_luminance(TRACK);
        assert!(contrast(belt, ground) >= 1.5);
        for c in [SLIP, SHEAR] {
            assert!(contrast(relative_luminance(c), belt) >= 2.0);
        }
    }

    #[test]
    fn every_thing_reads_on_the_light_ground_and_the_hues_stay_apart() {
        let ground = relative_luminance(light::GROUND);
        assert!(ground > 0.75, "a light ground: {ground}");
        for (name, c) in light::THINGS {
            let l = relative_luminance(c);
            assert!(contrast(l, ground) >= 3.0, "{name} on the light ground");
        }
        // The overlay colours differ from each other by at least 40 in some channel.
        for (i, (a, ca)) in light::THINGS.iter().enumerate() {
            for (b, cb) in &light::THINGS[i + 1..] {
                let d = (0..3).map(|k| ca[k].abs_diff(cb[k])).max().unwrap_or(0);
                assert!(d >= 40, "{a} and {b} too alike");
            }
        }
        // The belts and the scale bar's dark stripes stand apart from the light ground.
        assert!(contrast(relative_luminance(TRACK), ground) >= 3.0);
        assert!(contrast(relative_luminance(light::SCALE_DARK), ground) >= 3.0);
        assert!(contrast(relative_luminance(light::SCALE_MID), ground) >= 3.0);
    }

    #[test]
    fn the_stress_map_reads_on_the_dark_background_and_rises() {
        for k in 0..=20 {
            let c = normal_stress(f64::from(k), 20.0);
            assert!(relative_luminance(c) >= 0.12, "{k}: {c:?}");
        }
        let l: Vec<f64> = (0..=10)
            .map(|k| relative_luminance(normal_stress(f64::from(k), 10.0)))
            .collect();
        assert!(l.windows(2).all(|w| w[1] >= w[0] - 1e-9), "{l:?}");
        assert_eq!(normal_stress(-1.0, 1.0), normal_stress(0.0, 1.0));
        assert_eq!(normal_stress(9.0, 1.0), [0xfd, 0xe7, 0x25, 255]);
    }

    #[test]
    fn the_colours_of_things_differ_from_each_other() {
        let d = |a: Rgba, b: Rgba| {
            (0..3)
                .map(|i| (f64::from(a[i]) - f64::from(b[i])).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        for (i, (na, a)) in THINGS.iter().enumerate() {
            for (nb, b) in &THINGS[i + 1..] {
                assert!(d(*a, *b) >= 30.0, "{na} and {nb} are too alike");
            }
        }
        for (i, (na, a)) in SERIES.iter().enumerate() {
            for (nb, b) in &SERIES[i + 1..] {
                assert!(d(*a, *b) >= 60.0, "{na} and {nb} are too alike");
            }
        }
        assert!(d(SLIP, SHEAR) > 150.0, "slip and shear must read apart");
    }
}
