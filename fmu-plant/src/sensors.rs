//! Measurement noise: a small deterministic Gaussian generator.
//!
//! Our own xoshiro256++ (seeded by splitmix64) and a ziggurat ([`crate::ziggurat`]) instead of
//! `rand_distr`: the sample stream must stay bit-for-bit the same across dependency upgrades
//! (reproducible runs, fmi2SetFMUstate), and its whole state (four words) serializes trivially.
//! The ziggurat because 4 x 3 normals per body and step are a tenth of the FMU's step with
//! Box-Muller (ln, sqrt, sin, cos per pair); the ziggurat's common path is one draw and a multiply.

use serde::{Deserialize, Serialize};

use crate::ziggurat;

/// A seeded stream of standard normal samples.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Gaussian {
    s: [u64; 4],
}

impl Gaussian {
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            // splitmix64: spreads any seed (also 0) over the whole state.
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        };
        Gaussian {
            s: [next(), next(), next(), next()],
        }
    }

    /// xoshiro256++ next word.
    #[inline]
    fn next_u64(&mut self) -> u64 {
        let [s0, s1, s2, s3] = self.s;
        let result = s0.wrapping_add(s3).rotate_left(23).wrapping_add(s0);
        let t = s1 << 17;
        let mut s = [s0, s1, s2 ^ s0, s3 ^ s1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        self.s = s;
        result
    }

    /// Uniform in (0, 1]: 53 random bits, never 0 (ln is taken).
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) * (1.0 / (1u64 << 53) as f64)
    }

    /// One N(0, 1) sample by the ziggurat (see [`crate::ziggurat`]). Inlined: the common path is
    /// a dozen instructions, a call and the state's load and store would double it.
    #[inline]
    pub fn standard(&mut self) -> f64 {
        let hz = self.next_u64() as i64;
        let iz = (hz & (ziggurat::LAYERS as i64 - 1)) as usize;
        match ziggurat::layers().get(iz) {
            Some(layer) if hz.unsigned_abs() < layer.k => hz as f64 * layer.w,
            _ => self.rejected(hz, iz),
        }
    }

    /// The rare draws (1 %): the wedge test, the tail, or a fresh draw.
    #[cold]
    #[inline(never)]
    fn rejected(&mut self, mut hz: i64, mut iz: usize) -> f64 {
        let layers = ziggurat::layers();
        loop {
            let Some(layer) = layers.get(iz) else {
                return 0.0;
            };
            let x = hz as f64 * layer.w;
            if hz.unsigned_abs() < layer.k {
                return x;
            }
            if iz == 0 {
                return self.tail(hz > 0);
            }
            // The wedge: a uniform height between f(x_iz) and f(x_iz-1), under the density?
            let y = layer.f + self.uniform() * (layer.f_above - layer.f);
            if y < (-0.5 * x * x).exp() {
                return x;
            }
            hz = self.next_u64() as i64;
            iz = (hz & (ziggurat::LAYERS as i64 - 1)) as usize;
        }
    }

    /// |z| > r from the normal's tail (Marsaglia 1964): x = -ln(U1) / r, y = -ln(U2), accept
    /// when 2 y >= x^2; then r + x.
    fn tail(&mut self, positive: bool) -> f64 {
        loop {
            let x = -self.uniform().ln() / ziggurat::R;
            let y = -self.uniform().ln();
            if y + y >= x * x {
                return if positive {
                    ziggurat::R + x
                } else {
                    -(ziggurat::R + x)
                };
            }
        }
    }

    /// A 3-vector of N(0, sigma^2) samples.
    pub fn vec3(&mut self, sigma: f64) -> [f64; 3] {
        [
            sigma * self.standard(),
            sigma * self.standard(),
            sigma * self.standard(),
        ]
    }
}

/// Standard deviations of the measurement noise, per quantity (SI units, rad for angles).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct NoiseConfig {
    /// Position noise, m.
    pub position: f64,
    /// Roll-pitch-yaw noise, rad (applied to the angles; the quaternion is rebuilt from them).
    pub angle: f64,
    /// Linear velocity noise, m/s.
    pub velocity: f64,
    /// Angular velocity noise, rad/s.
    pub angular_velocity: f64,
}

impl Default for NoiseConfig {
    fn default() -> Self {
        NoiseConfig {
            position: 1e-3,
            angle: 1e-3,
            velocity: 1e-3,
            angular_velocity: 1e-3,
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    #[test]
    fn moments_are_standard() {
        let mut g = Gaussian::new(7);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| g.standard()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.01, "var {var}");
    }

    #[test]
    fn tails_are_normal() {
        // P(|z| > 1) = 0.31731, P(|z| > 2) = 0.04550, P(|z| > 3) = 0.00270 for N(0, 1).
        let mut g = Gaussian::new(11);
        let n = 400_000;
        let mut over = [0usize; 3];
        for _ in 0..n {
            let z = g.standard().abs();
            for (k, c) in over.iter_mut().enumerate() {
                if z > (k + 1) as f64 {
                    *c += 1;
                }
            }
        }
        let p = over.map(|c| c as f64 / n as f64);
        assert!((p[0] - 0.31731).abs() < 0.004, "{p:?}");
        assert!((p[1] - 0.04550).abs() < 0.0015, "{p:?}");
        assert!((p[2] - 0.00270).abs() < 0.0004, "{p:?}");
        // Beyond r = 3.44: the ziggurat's tail. P(|z| > 3.5) = 4.65e-4, P(|z| > 4) = 6.3e-5.
        let mut g = Gaussian::new(12);
        let (mut over35, mut over4) = (0usize, 0usize);
        for _ in 0..n {
            let z = g.standard().abs();
            over35 += usize::from(z > 3.5);
            over4 += usize::from(z > 4.0);
        }
        let (p35, p4) = (over35 as f64 / n as f64, over4 as f64 / n as f64);
        assert!((p35 - 4.65e-4).abs() < 1.1e-4, "{p35}");
        assert!((p4 - 6.3e-5).abs() < 4.5e-5, "{p4}");
    }

    #[test]
    fn same_seed_same_stream() {
        let mut a = Gaussian::new(42);
        let mut b = Gaussian::new(42);
        let mut c = Gaussian::new(43);
        let va: Vec<u64> = (0..10).map(|_| a.standard().to_bits()).collect();
        let vb: Vec<u64> = (0..10).map(|_| b.standard().to_bits()).collect();
        let vc: Vec<u64> = (0..10).map(|_| c.standard().to_bits()).collect();
        assert_eq!(va, vb);
        assert_ne!(va, vc);
    }
}
