//! Tables of Marsaglia & Tsang's ziggurat for N(0, 1) ("The Ziggurat Method for Generating Random
//! Variables", J. Stat. Softw. 5(8), 2000), with 128 layers and 64-bit integers.
//!
//! The density f(x) = exp(-x^2 / 2) is covered by 128 layers of equal area v: layer i spans
//! |x| < x_i, the base layer adds the tail beyond r = x_127. A signed 64-bit draw hz picks layer
//! iz (its low 7 bits) and x = hz w_iz; |hz| < k_iz means x lies under the curve for certain (99 %
//! of draws: one multiply, no ln/exp); else the wedge between f(x_iz) and f(x_iz-1) is tested
//! against exp(-x^2 / 2), and the base layer samples the tail by Marsaglia's exponential method.

use std::sync::OnceLock;

/// Number of layers.
pub const LAYERS: usize = 128;
/// r: where the tail starts.
pub const R: f64 = 3.442_619_855_899;
/// v: the area of each layer.
const V: f64 = 9.912_563_035_262_17e-3;
/// 2^63: the scale of the signed 64-bit draw.
const M1: f64 = 9_223_372_036_854_775_808.0;

/// One layer: accept |hz| < k at once; x = hz w; f = f(x_iz), f_above = f(x_iz-1).
#[derive(Clone, Copy, Debug, Default)]
pub struct Layer {
    pub k: u64,
    pub w: f64,
    pub f: f64,
    pub f_above: f64,
}

/// The 128 layers, built once per process (the zigset recursion of the paper, in f64).
#[inline]
pub fn layers() -> &'static [Layer; LAYERS] {
    static TABLES: OnceLock<[Layer; LAYERS]> = OnceLock::new();
    TABLES.get_or_init(build)
}

fn build() -> [Layer; LAYERS] {
    let gauss = |x: f64| (-0.5 * x * x).exp();
    let mut k = [0.0; LAYERS];
    let mut w = [0.0; LAYERS];
    let mut f = [0.0; LAYERS];
    let mut dn = R;
    let mut tn = dn;
    let q = V / gauss(dn);
    k[0] = dn / q * M1;
    w[0] = q / M1;
    w[LAYERS - 1] = dn / M1;
    f[0] = 1.0;
    f[LAYERS - 1] = gauss(dn);
    for i in (1..LAYERS - 1).rev() {
        // x_i from x_i+1: the layer between them has area v.
        dn = (-2.0 * (V / dn + gauss(dn)).ln()).sqrt();
        let (Some(ki), Some(fi), Some(wi)) = (k.get_mut(i + 1), f.get_mut(i), w.get_mut(i)) else {
            continue;
        };
        *ki = dn / tn * M1;
        *fi = gauss(dn);
        *wi = dn / M1;
        tn = dn;
    }
    std::array::from_fn(|i| Layer {
        // In [0, 2^63): the cast is exact up to the f64 rounding of the bound itself.
        k: k.get(i).map_or(0, |k| *k as u64),
        w: w.get(i).copied().unwrap_or(0.0),
        f: f.get(i).copied().unwrap_or(0.0),
        f_above: i
            .checked_sub(1)
            .and_then(|j| f.get(j))
            .copied()
            .unwrap_or(1.0),
    })
}
