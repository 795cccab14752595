//! Plots as palette PNGs: a plot is a white page, a few series colours, black text and
//! their anti-aliased blends, so 256 colours hold it with little loss and the file is
//! about a third of an RGB one (the figure gallery in `docs/figures/` is committed so).
//!
//! The palette is the 256 most frequent colours (ties by colour value, so the result is
//! the same on every run); every other colour, a rare blend at an edge, takes the nearest
//! palette colour in RGB. A picture of at most 256 colours is written losslessly.

use std::collections::HashMap;
use std::io::Write;

use anyhow::{Result, anyhow};

/// Most palette entries of an 8-bit indexed PNG.
const MAX_COLOURS: usize = 256;

/// The palette for `rgb` (3 bytes a pixel) and each pixel's index into it.
fn quantise(rgb: &[u8]) -> (Vec<[u8; 3]>, Vec<u8>) {
    let mut counts: HashMap<[u8; 3], u32> = HashMap::new();
    for p in rgb.chunks_exact(3) {
        *counts.entry([p[0], p[1], p[2]]).or_insert(0) += 1;
    }
    let mut by_count: Vec<([u8; 3], u32)> = counts.into_iter().collect();
    by_count.sort_unstable_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let palette: Vec<[u8; 3]> = by_count.iter().take(MAX_COLOURS).map(|&(c, _)| c).collect();
    let mut index: HashMap<[u8; 3], u8> = palette
        .iter()
        .enumerate()
        .map(|(i, &c)| (c, i as u8))
        .collect();
    let nearest = |c: [u8; 3]| {
        let d = |p: &[u8; 3]| {
            (0..3)
                .map(|k| (i32::from(p[k]) - i32::from(c[k])).pow(2))
                .sum::<i32>()
        };
        (0..palette.len())
            .min_by_key(|&i| d(&palette[i]))
            .unwrap_or(0) as u8
    };
    let pixels = rgb
        .chunks_exact(3)
        .map(|p| {
            let c = [p[0], p[1], p[2]];
            *index.entry(c).or_insert_with(|| nearest(c))
        })
        .collect();
    (palette, pixels)
}

/// `rgb` (`width` x `height`, 3 bytes a pixel, rows from the top) as an 8-bit indexed PNG
/// written to `out`.
///
/// # Errors
/// `rgb` is not `width * height * 3` bytes, or the encoder fails to write.
pub fn write(out: impl Write, width: u32, height: u32, rgb: &[u8]) -> Result<()> {
    if rgb.len() != width as usize * height as usize * 3 {
        return Err(anyhow!(
            "a {width} x {height} picture needs {} bytes of RGB, not {}",
            width as usize * height as usize * 3,
            rgb.len()
        ));
    }
    let (palette, pixels) = quantise(rgb);
    let mut enc = png::Encoder::new(out, width, height);
    enc.set_color(png::ColorType::Indexed);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_palette(palette.concat());
    enc.set_compression(png::Compression::High);
    let mut w = enc.write_header()?;
    w.write_image_data(&pixels)?;
    w.finish()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A picture of few colours comes back exactly; one of more keeps the frequent ones
    /// and maps the rare ones to their nearest.
    #[test]
    fn few_colours_are_kept_exactly_and_rare_ones_go_to_the_nearest() {
        // 512 colours once each, and white 1000 times.
        let mut rgb = Vec::new();
        for g in 0..=255u8 {
            rgb.extend_from_slice(&[g, g, 0, g, g, 1]);
        }
        rgb.extend(std::iter::repeat_n(255u8, 3 * 1000));
        let (palette, pixels) = quantise(&rgb);
        assert_eq!(palette.len(), 256);
        assert_eq!(palette[0], [255, 255, 255], "the most frequent first");
        let dist = |a: [u8; 3], b: [u8; 3]| {
            (0..3)
                .map(|k| (i32::from(a[k]) - i32::from(b[k])).pow(2))
                .sum::<i32>()
        };
        for (p, &i) in rgb.chunks_exact(3).zip(&pixels) {
            let c = [p[0], p[1], p[2]];
            let got = palette[usize::from(i)];
            let best = palette.iter().map(|&q| dist(q, c)).min().unwrap_or(0);
            assert_eq!(dist(got, c), best, "{c:?} drawn as {got:?}");
            if palette.contains(&c) {
                assert_eq!(got, c);
            }
        }
        let few: Vec<u8> = [[0u8, 0, 0], [255, 0, 0], [255, 255, 255]]
            .iter()
            .cycle()
            .take(30)
            .flatten()
            .copied()
            .collect();
        let (palette, pixels) = quantise(&few);
        let back: Vec<u8> = pixels
            .iter()
            .flat_map(|&i| palette[usize::from(i)])
            .collect();
        assert_eq!(back, few);
    }

    #[test]
    fn a_wrong_size_is_refused() {
        let e = write(Vec::new(), 2, 2, &[0; 11]).expect_err("refused");
        assert!(e.to_string().contains("needs 12 bytes"), "{e}");
    }
}
