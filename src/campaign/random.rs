//! Per-run randomness derived from `(master seed, run index)` only, so that a
//! run draws the same numbers whichever process, thread or worker runs it and
//! in whatever order: the reproducibility of a campaign rests on this.
//!
//! SplitMix64 (Steele, Lea, Flood 2014): a 64-bit counter advanced by the
//! golden-ratio increment and finalised by two xor-shift-multiply rounds. Its
//! streams for different seeds are well separated, which is what one stream
//! per run needs; it is written out here so that no dependency's version can
//! change the sequence.

/// The random stream of one run.
#[derive(Debug, Clone)]
pub struct RunRandom {
    state: u64,
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl RunRandom {
    /// The stream of run `index` of a campaign with `master_seed`.
    pub fn new(master_seed: u64, index: u64) -> Self {
        // Two rounds of the mixer, so that neighbouring (seed, index) pairs
        // start far apart.
        RunRandom { state: mix(mix(master_seed) ^ index.wrapping_mul(GOLDEN)) }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN);
        mix(self.state)
    }

    /// Uniform on [0, 1): the top 53 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal by Box–Muller (one value per two uniforms; the second
    /// is discarded so that every draw consumes exactly two numbers).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(); // (0, 1]: ln is finite
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A seed for an FMU's Integer `seed` parameter.
    pub fn seed(&mut self) -> i32 {
        (self.next_u64() >> 33) as i32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_stream_depends_on_seed_and_index_only() {
        let a: Vec<u64> = (0..4).map(|_| RunRandom::new(7, 3).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(RunRandom::new(7, 3).next_u64(), RunRandom::new(7, 4).next_u64());
        assert_ne!(RunRandom::new(7, 3).next_u64(), RunRandom::new(8, 3).next_u64());
    }

    #[test]
    fn uniform_and_normal_have_their_moments() {
        // 10^5 draws: the mean of U(0,1) within 5 σ/√n of 1/2, N(0,1)'s mean of 0 and variance of 1 likewise.
        let mut r = RunRandom::new(1, 0);
        let n = 100_000.0;
        let u: Vec<f64> = (0..100_000).map(|_| r.uniform()).collect();
        let mean = u.iter().sum::<f64>() / n;
        assert!((mean - 0.5).abs() < 5.0 * (1.0f64 / 12.0).sqrt() / n.sqrt(), "{mean}");
        assert!(u.iter().all(|&x| (0.0..1.0).contains(&x)));
        let z: Vec<f64> = (0..100_000).map(|_| r.normal()).collect();
        let mean = z.iter().sum::<f64>() / n;
        let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        assert!(mean.abs() < 5.0 / n.sqrt(), "{mean}");
        assert!((var - 1.0).abs() < 5.0 * (2.0f64).sqrt() / n.sqrt(), "{var}");
    }
}
