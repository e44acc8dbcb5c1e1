// The seeded generator of every randomised test in the project: these
// integration tests (through `common`) and the runtime's own unit tests
// (`kinematics-runtime/src/linalg`, which include this file).

/// SplitMix64: small, seeded, reproducible.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }
}

impl Rng {
    /// A matrix of entries uniform in `[−1, 1)`, column by column.
    #[allow(dead_code)]
    pub fn matrix<const R: usize, const C: usize>(&mut self) -> nalgebra::SMatrix<f64, R, C> {
        nalgebra::SMatrix::from_fn(|_, _| self.uniform(-1.0, 1.0))
    }
}
