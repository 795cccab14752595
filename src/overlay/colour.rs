//! Colours: the map for normal stress and the fixed colours of the drawing, as
//! `[r, g, b, a]` bytes (sRGB, unmultiplied alpha).

/// An sRGB colour with alpha.
pub type Rgba = [u8; 4];

/// Five stops of matplotlib's viridis (t = 0, 0.25, 0.5, 0.75, 1): dark purple for low
/// values, yellow for high; perceptually uniform and readable with colour-vision deficiency.
const VIRIDIS: [[f64; 3]; 5] = [
    [68.0, 1.0, 84.0],
    [59.0, 82.0, 139.0],
    [33.0, 145.0, 140.0],
    [94.0, 201.0, 98.0],
    [253.0, 231.0, 37.0],
];

/// The colour of `value` on `[0, max]` (clamped), by linear interpolation between the
/// viridis stops; `max <= 0` gives the low end.
#[must_use]
pub fn viridis(value: f64, max: f64) -> Rgba {
    let t = if max > 0.0 && value.is_finite() {
        (value / max).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * 4.0;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let i = (x.floor() as usize).min(3);
    #[allow(clippy::cast_precision_loss)]
    let f = x - i as f64;
    let c = |k: usize| {
        let v = VIRIDIS[i][k] + f * (VIRIDIS[i + 1][k] - VIRIDIS[i][k]);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let b = v.round().clamp(0.0, 255.0) as u8;
        b
    };
    [c(0), c(1), c(2), 255]
}

/// Hull: grey, translucent so that the CG and the centres inside show.
pub const HULL: Rgba = [150, 160, 150, 90];
/// Tracks: dark grey.
pub const TRACK: Rgba = [60, 60, 60, 255];
/// Ground plane: sand.
pub const GROUND: Rgba = [194, 178, 128, 255];
/// Grid lines.
pub const GRID: Rgba = [120, 110, 80, 255];
/// Slip-velocity arrows: orange.
pub const SLIP: Rgba = [255, 140, 0, 255];
/// Shear-stress arrows: red.
pub const SHEAR: Rgba = [220, 30, 30, 255];
/// CG: white.
pub const CG: Rgba = [255, 255, 255, 255];
/// Hull centre of rotation and pivot offset: magenta.
pub const HULL_ICR: Rgba = [230, 0, 230, 255];
/// Track centres of rotation: cyan.
pub const TRACK_ICR: Rgba = [0, 200, 230, 255];
/// CG trajectory: blue.
pub const TRAJECTORY: Rgba = [40, 90, 220, 255];
/// Left and right series in the plots (and the left, right track ICRs): blue, orange.
pub const SIDES: [Rgba; 2] = [[31, 119, 180, 255], [255, 127, 14, 255]];
/// A single or total series in the plots: black.
pub const TOTAL: Rgba = [20, 20, 20, 255];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_are_viridis_published_ends() {
        // matplotlib's viridis runs from #440154 to #fde725.
        assert_eq!(viridis(0.0, 1.0), [0x44, 0x01, 0x54, 255]);
        assert_eq!(viridis(1.0, 1.0), [0xfd, 0xe7, 0x25, 255]);
        // Clamped beyond the range, and degenerate inputs give the low end.
        assert_eq!(viridis(5.0, 1.0), viridis(1.0, 1.0));
        assert_eq!(viridis(-1.0, 1.0), viridis(0.0, 1.0));
        assert_eq!(viridis(f64::NAN, 1.0), viridis(0.0, 1.0));
        assert_eq!(viridis(1.0, 0.0), viridis(0.0, 1.0));
    }

    #[test]
    fn midpoint_is_the_middle_stop_and_green_rises() {
        assert_eq!(viridis(0.5, 1.0), [33, 145, 140, 255]);
        let g: Vec<u8> = (0..=10).map(|k| viridis(f64::from(k), 10.0)[1]).collect();
        assert!(g.windows(2).all(|w| w[1] >= w[0]), "{g:?}");
    }
}
