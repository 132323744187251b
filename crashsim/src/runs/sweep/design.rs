//! The designs' random numbers: SplitMix64 and the Latin hypercube.

/// SplitMix64 (Steele, Lea, Flood 2014, as in `java.util.SplittableRandom`): the sweep's
/// pseudo-random numbers, the same on every machine (integer arithmetic only).
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0..n (n >= 1), by rejection (no bias).
    pub fn below(&mut self, n: u64) -> u64 {
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return x % n;
            }
        }
    }
}

/// A Latin hypercube of `n` points in `[0, 1)^dims` from `seed`: for each dimension in turn, a
/// Fisher-Yates permutation of the `n` strata, then one uniform offset per point in its
/// stratum: `u[i][j] = (perm_j[i] + U) / n`. Deterministic across machines.
pub fn latin_hypercube(n: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64(seed);
    let mut u = vec![vec![0.0; dims]; n];
    for j in 0..dims {
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let k = rng.below(i as u64 + 1) as usize;
            perm.swap(i, k);
        }
        for (i, row) in u.iter_mut().enumerate() {
            row[j] = (perm[i] as f64 + rng.next_f64()) / n as f64;
        }
    }
    u
}
