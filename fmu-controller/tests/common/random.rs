//! Seeded random test data, so that every failure of a randomized test (and every benchmark
//! problem) reproduces from its seed. Benches include this file by path.
#![allow(dead_code)]

use nalgebra::{DMatrix, Vector3};

/// SplitMix64: small, deterministic, good enough for test data.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[(self.next_u64() % xs.len() as u64) as usize]
    }

    /// A unit vector, by rejection from the cube [-1, 1)^3 (norms in (0.1, 1] only).
    pub fn unit_vector(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

/// A 64-bit linear congruential generator (Knuth's MMIX constants): numbers in [-1, 1).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// Each component in [-s, s).
    pub fn vec3(&mut self, s: f64) -> Vector3<f64> {
        Vector3::new(self.next(), self.next(), self.next()) * s
    }

    /// A unit vector, by rejection from the cube [-1, 1)^3 (norms in (0.1, 1] only).
    pub fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = self.vec3(1.0);
            if v.norm() > 0.1 && v.norm() <= 1.0 {
                return v.normalize();
            }
        }
    }
}

/// A random cable formation: unit directions n_i pointing upwards (elevation 20..80 deg, any
/// azimuth) and attachment points b_i on a 1 x 1 x 0.4 m box; W column i = [n_i; b_i x n_i]
/// (Eq. 21).
pub fn random_wrench_matrix(rng: &mut Rng, m: usize) -> DMatrix<f64> {
    let mut w = DMatrix::zeros(6, m);
    for i in 0..m {
        let el = rng.uniform(20f64.to_radians(), 80f64.to_radians());
        let az = rng.uniform(0.0, std::f64::consts::TAU);
        let n_i = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        let b_i = Vector3::new(
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.2, 0.2),
        );
        w.fixed_view_mut::<3, 1>(0, i).copy_from(&n_i);
        w.fixed_view_mut::<3, 1>(3, i).copy_from(&b_i.cross(&n_i));
    }
    w
}
