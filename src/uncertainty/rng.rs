//! A small deterministic random-number generator: `SplitMix64` to seed, `xoshiro256**` to
//! draw (Blackman & Vigna). One stream per purpose and index, so that sample `i` draws the
//! same numbers whichever thread computes it.

/// One step of `SplitMix64`: advances `state` and returns a well-mixed 64-bit word.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The `xoshiro256**` generator.
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// The stream for `seed` and the words `path` (a purpose tag, an index, an attempt):
    /// each word is folded in through `SplitMix64`, so streams of neighbouring indices are
    /// unrelated.
    #[must_use]
    pub fn stream(seed: u64, path: &[u64]) -> Self {
        let mut h = seed;
        let mut acc = splitmix64(&mut h);
        for &w in path {
            let mut t = acc ^ w.wrapping_mul(0xD6E8_FEB8_6659_FD93);
            acc = splitmix64(&mut t);
        }
        let mut st = acc;
        let s = [
            splitmix64(&mut st),
            splitmix64(&mut st),
            splitmix64(&mut st),
            splitmix64(&mut st),
        ];
        Self { s }
    }

    /// The next 64-bit word.
    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// A uniform number in the open interval (0, 1) (53 random bits, never 0 or 1).
    pub fn uniform(&mut self) -> f64 {
        let x = (self.next_u64() >> 11) as f64;
        (x + 0.5) * (1.0 / 9_007_199_254_740_992.0)
    }

    /// A uniform index in `0..n` (`n > 0`), by Lemire's multiply-shift (bias below 2^-64 n).
    pub fn below(&mut self, n: usize) -> usize {
        let n = n as u64;
        let m = u128::from(self.next_u64()) * u128::from(n);
        (m >> 64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<u64> = (0..4).map(|_| Rng::stream(1, &[7]).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        let mut x = Rng::stream(1, &[7]);
        let mut y = Rng::stream(1, &[8]);
        let mut z = Rng::stream(2, &[7]);
        let (x, y, z) = (x.next_u64(), y.next_u64(), z.next_u64());
        assert!(x != y && x != z && y != z);
    }

    #[test]
    fn uniforms_fill_the_unit_interval_evenly() {
        let mut r = Rng::stream(3, &[]);
        let n = 100_000;
        let mut bins = [0usize; 10];
        let mut sum = 0.0;
        for _ in 0..n {
            let u = r.uniform();
            assert!(u > 0.0 && u < 1.0);
            sum += u;
            let b = (u * 10.0) as usize;
            bins[b] += 1;
        }
        let mean = sum / f64::from(n);
        // Standard error of the mean: sqrt(1/12 / n) = 9.1e-4.
        assert!((mean - 0.5).abs() < 4.0 * 9.2e-4, "{mean}");
        for b in bins {
            // Binomial(1e5, 0.1): std 95.
            assert!((b as f64 - 10_000.0).abs() < 5.0 * 95.0, "{bins:?}");
        }
        for _ in 0..1000 {
            assert!(r.below(7) < 7);
        }
    }
}
