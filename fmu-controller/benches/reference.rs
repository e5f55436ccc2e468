//! Cost per sample of the inputs provider and the reference trajectory generator (Fig. 3, 5) at
//! m = 8 and m = 12, in the default world (narrow passage) with the avoidance active.
//! A plain bench binary (`cargo bench -p fmu-controller --bench reference`): mean wall time per
//! call over many calls after a warm-up.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::hint::black_box;
use std::time::Instant;

use acts_interface::{geometry, World};
use fmu_controller::input_shaper::{RangeLimiter, RangeParams, RangeState};
use fmu_controller::inputs::{HumanCommand, ObstacleAvoidance};
use fmu_controller::model::rotation::rpy_from_rotation;
use fmu_controller::model::SystemParams;
use fmu_controller::reference::internal_motion::PayloadAttitude;
use fmu_controller::reference::spherical::direction;
use fmu_controller::reference::{
    anchors_into, AnchorReference, Dib, DibParams, Formation, GeneratorParams, InitialState,
    InternalMotionGenerator, ObstacleSource, PayloadTrajectory, Reading, ReferenceChain,
};
use nalgebra::{Matrix3, Vector3};

/// Mean microseconds per call of `f` over `n` calls, after `n / 10` warm-up calls.
fn time(n: usize, mut f: impl FnMut()) -> f64 {
    for _ in 0..n / 10 {
        f();
    }
    let start = Instant::now();
    for _ in 0..n {
        f();
    }
    start.elapsed().as_secs_f64() * 1e6 / n as f64
}

fn bench(m: usize) {
    let sys = SystemParams::nominal(m);
    let world = World::default_world().unwrap();
    let alpha: Vec<f64> = (0..m).map(|i| geometry::nominal_azimuth(i, m)).collect();
    let eta_0 = geometry::ELEVATION_NOMINAL;
    let n_des: Vec<_> = alpha.iter().map(|a| direction(eta_0, *a)).collect();
    let n_ref: Vec<_> = alpha.iter().map(|a| direction(eta_0 + 0.2, *a)).collect();
    let p = Vector3::new(4.6, 0.3, 4.0);
    let r = Matrix3::identity();
    let cmd = HumanCommand {
        p_dot: Vector3::new(-0.3, 0.05, 0.0),
        v_dot: Vector3::new(0.0, 0.0, 0.1),
        eta_dot: 0.1,
    };
    let n = 20_000;

    let mut oa =
        ObstacleAvoidance::new(Default::default(), &world.obstacles, &sys.b, &sys.rho).unwrap();
    let t_obs = time(n, || oa.update(black_box(&p), &r, &n_ref));

    let mut dib_box = Dib::new(dib_params(Reading::Box), m).unwrap();
    let v = cmd.p_dot;
    let w = Vector3::new(0.0, 0.0, 0.1);
    let t_box = time(n, || {
        black_box(dib_box.filter(black_box(&v), &w, &n_ref, &n_des, &sys.b));
    });
    let mut dib_lp = Dib::new(dib_params(Reading::Lp), m).unwrap();
    let t_lp = time(n / 20, || {
        black_box(dib_lp.filter(black_box(&v), &w, &n_ref, &n_des, &sys.b));
    });

    let mut traj = PayloadTrajectory::new(Default::default(), p, r).unwrap();
    let t_traj = time(n, || {
        black_box(traj.sample(black_box(&v), &w));
    });
    let x = traj.sample(&v, &w);

    let mut shaper = RangeLimiter::new(RangeParams::default(), RangeState::at_rest(eta_0)).unwrap();
    let mut internal = InternalMotionGenerator::new(Default::default(), &alpha, &n_des).unwrap();
    let att = PayloadAttitude {
        r: x.r,
        omega: x.omega,
        omega_dot: x.omega_dot,
    };
    let omega_obs = oa.omega_obs().to_vec();
    let omega_dot_obs = oa.omega_dot_obs().to_vec();
    let t_int = time(n, || {
        let eta = shaper.sample(0.1);
        black_box(internal.step(&att, &eta, &omega_obs, &omega_dot_obs));
    });

    let cables = internal.cables().to_vec();
    let mut anchors = vec![AnchorReference::default(); m];
    let t_anchor = time(n, || {
        anchors_into(black_box(&x), &sys.b, &sys.rho, &cables, &mut anchors)
    });

    let t_human = time(n, || {
        black_box(black_box(cmd).to_inputs(&rpy_from_rotation(&x.r)));
    });

    let formation = Formation::nominal(m);
    let start = InitialState::at_rest(&formation, p, 0.0, eta_0);
    let mut chain = ReferenceChain::new(
        &GeneratorParams::nominal(&sys),
        formation,
        &world.obstacles,
        &start,
    )
    .unwrap();
    let t_chain = time(n, || {
        black_box(chain.sample(black_box(&cmd), ObstacleSource::Reference));
    });

    println!(
        "m = {m:2}: obstacle avoidance {t_obs:6.2} us, DIB box {t_box:6.2} us, DIB LP {t_lp:7.1} us, \
         payload trajectory {t_traj:5.2} us, internal motion (with elevation shaper) {t_int:5.2} us, \
         anchors {t_anchor:5.2} us, human {t_human:5.2} us; sum {:6.2} us; ReferenceChain::sample (box) {t_chain:6.2} us",
        t_obs + t_box + t_traj + t_int + t_anchor + t_human
    );
}

fn dib_params(reading: Reading) -> DibParams {
    DibParams {
        reading,
        ..DibParams::nominal(
            geometry::PAYLOAD_MASS,
            geometry::GRAVITY,
            geometry::TENSION_MIN,
            geometry::TENSION_MAX,
        )
    }
}

fn main() {
    for m in [8, 12] {
        bench(m);
    }
}
