//! Test helpers: the library's reference hover, with the statics checked.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
#![allow(dead_code)]

use fmu_plant::math::vec3;
use fmu_plant::PlantConfig;

pub use fmu_plant::hover::{tilt_for_statics, Hover};

/// The minimum-norm static tensions, with W t = w checked.
pub fn static_tensions(cfg: &PlantConfig) -> Vec<f64> {
    let t = fmu_plant::hover::static_tensions(cfg).expect("full-rank wrench matrix");
    let r_p = fmu_plant::math::quat_from_rpy(cfg.payload.rpy0);
    let (mut f, mut mo) = (vec3([0.0; 3]), vec3([0.0; 3]));
    for (c, t) in cfg.cables.iter().zip(&t) {
        let n = vec3(c.n0).normalize();
        f += n * *t;
        mo += (r_p * vec3(c.attachment)).cross(n) * *t;
    }
    let g = vec3([0.0, 0.0, cfg.payload.mass * cfg.gravity]);
    assert!(
        (f - g).length() < 1e-9 && mo.length() < 1e-9,
        "statics residual"
    );
    t
}
