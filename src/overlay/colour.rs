//! Colour maps, as `[r, g, b, a]` bytes (sRGB, unmultiplied alpha); the named colours of
//! the drawing are in [`super::palette`].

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
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let c = |k: usize| {
        let v = VIRIDIS[i][k] + f * (VIRIDIS[i + 1][k] - VIRIDIS[i][k]);

        v.round().clamp(0.0, 255.0) as u8
    };
    [c(0), c(1), c(2), 255]
}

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
