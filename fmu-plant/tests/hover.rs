//! Static hover: the formation held still by feed-forward thrust reads the statics' tensions.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use fmu_plant::{Inputs, Plant, PlantConfig};

#[test]
fn static_hover_tensions_match_statics() {
    let mut cfg = PlantConfig::default();
    let t_static = common::static_tensions(&cfg);
    assert!(t_static.iter().all(|t| *t > 0.5), "{t_static:?}");
    common::tilt_for_statics(&mut cfg, &t_static);
    let p0 = fmu_plant::math::vec3(cfg.payload.p0);
    let mut plant = Plant::new(cfg).unwrap();
    let hover = common::Hover::new(&plant, &t_static);
    let m = plant.m();
    let h = 0.002;
    let mut u = Inputs::zero(m);
    let mut sum = vec![0.0; m];
    let mut count = 0.0;
    let mut max_stretch: f64 = 0.0;
    for k in 0..1500 {
        hover.inputs(&plant, &mut u);
        plant.step(&u, h).unwrap();
        if k >= 250 {
            for (i, s) in sum.iter_mut().enumerate() {
                let c = plant.cable(i).unwrap();
                *s += c.tension;
                max_stretch = max_stretch.max(c.stretch.abs());
            }
            count += 1.0;
        }
    }
    for i in 0..m {
        let mean = sum[i] / count;
        let rel = (mean - t_static[i]).abs() / t_static[i];
        println!(
            "cable {i}: statics {:.5} N, measured {mean:.5} N, rel {rel:.2e}",
            t_static[i]
        );
        assert!(rel < 0.01, "cable {i}: {mean} vs {}", t_static[i]);
    }
    println!("max |stretch| {max_stretch:.3e} m");
    assert!(max_stretch < 1e-4, "stretch {max_stretch}");
    let p = plant.payload().unwrap().translation();
    assert!((p - p0).length() < 1e-3, "payload drifted to {p:?}");
}
