//! Cost of one communication step (h = 2 ms, default substeps) at m = 8 and m = 12, and the
//! real-time factor h / cost. Run: `cargo bench -p fmu-plant --bench step`.
//!
//! Measured: the plant world (rapier steps, forces, tensions), plus clearance against the default
//! world's obstacles and the outputs (also with rapier's default CCD, the baseline of the
//! plant's CCD-off setting); the whole FMU model at this build's m (default world, noise,
//! all outputs); and the step as an importer sees it, through the export layer's FMI functions
//! (`fmi_export::harness`: the same `abi` functions the .so exports, called in process): fmi2SetReal
//! of the 32 actuator inputs, fmi2DoStep, fmi2GetReal of every Real output, with its parts
//! (rapier world, noise, outputs and clearance, fmi2GetReal, fmi2SetReal). Thread CPU time is the
//! figure to read on a shared machine; instruction counts (`valgrind --tool=callgrind
//! --toggle-collect='*CablePlantFmu*advance*'` on this binary) are the repeatable one.
//!
//! `PLANT_BENCH_FMI_ONLY=1`: only the FMI step and its parts, one line each
//! (`name min_us median_us`), for comparing two builds run alternately. `PLANT_BENCH_STATE_ONLY=1`:
//! only the FMU state's save and restore (for callgrind: `--toggle-collect='*get_state_into*'`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::hint::black_box;
use std::time::Instant;

use acts_interface::{signals as sig, World, M};
use fmi_export::harness::{Harness, Step};
use fmi_export::{Access, Causality, Model};
use fmu_plant::clearance::Clearance;
use fmu_plant::hover::{self, Hover};
use fmu_plant::outputs::{Noise, Outputs};
use fmu_plant::params::Params;
use fmu_plant::sensors::Gaussian;
use fmu_plant::{CablePlantFmu, Inputs, Plant, PlantConfig};
use rapier3d_f64::math::{Rotation, Vector};

const H: f64 = 0.002;
const STEPS: usize = 2000;
/// Rounds per configuration, interleaved (see `interleaved`).
const ROUNDS: usize = 15;

/// This thread's CPU time in s (CLOCK_THREAD_CPUTIME_ID): unlike wall time, it does not count
/// the time other processes hold the core.
fn cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid clock id and a valid pointer to a timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// CPU seconds per step of `f` over `STEPS` steps.
fn timed(mut f: impl FnMut()) -> f64 {
    let c0 = cpu_time();
    for _ in 0..STEPS {
        f();
    }
    (cpu_time() - c0) / STEPS as f64
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// (minimum, median) CPU seconds per step of each of N configurations over `ROUNDS` rounds of
/// `round(j)` for configuration j, the configurations interleaved round by round so that every one
/// meets the same load. The minimum is the machine's cost of the step (other work on the machine
/// only adds to it: a busy sibling hyperthread, a lower clock); the median is what a loaded run sees.
fn interleaved<const N: usize>(mut round: impl FnMut(usize) -> f64) -> [(f64, f64); N] {
    let mut cpu: [Vec<f64>; N] = std::array::from_fn(|_| Vec::with_capacity(ROUNDS));
    for _ in 0..ROUNDS {
        for (j, samples) in cpu.iter_mut().enumerate() {
            samples.push(round(j));
        }
    }
    cpu.map(|samples| {
        let min = samples.iter().copied().fold(f64::INFINITY, f64::min);
        (min, median(samples))
    })
}

/// The formation hovering at its statics (quadrotors tilted along their thrust), as under a
/// controller: cables taut, no contacts.
fn hovering(mut cfg: PlantConfig) -> (Plant, Hover) {
    let t = hover::static_tensions(&cfg).unwrap();
    hover::tilt_for_statics(&mut cfg, &t);
    let plant = Plant::new(cfg).unwrap();
    let h = Hover::new(&plant, &t);
    (plant, h)
}

/// One round of the plant world plus clearance at m quadrotors (default world), CPU seconds per
/// step. `ccd_substeps`: `None` for the plant's setting, `Some(1)` for rapier's default (the
/// baseline the plant's CCD-off setting is measured against, in the same run).
fn plant_round(m: usize, ccd_substeps: Option<usize>) -> f64 {
    let world = World::default_world().unwrap();
    let mut cfg = PlantConfig::nominal(m, &world.start);
    cfg.obstacles = world.obstacles;
    let (mut plant, hover) = hovering(cfg);
    if let Some(n) = ccd_substeps {
        plant.state.params.max_ccd_substeps = n;
    }
    let mut u = Inputs::zero(m);
    let mut c = Clearance::new(m);
    let cost = timed(|| {
        hover.inputs(&plant, &mut u);
        plant.step(&u, H).unwrap();
        c.update(&plant);
        black_box(plant.cable(0));
    });
    assert_eq!(
        plant.state.contacts.total, 0,
        "the benchmark formation touched something"
    );
    cost
}

/// CPU seconds per step of the whole FMU step with `params`, over one round of `STEPS` steps.
fn fmu_round(params: &Params) -> f64 {
    let mut f = CablePlantFmu::standalone(params.clone()).unwrap();
    let t = hover::static_tensions(&f.plant().cfg).unwrap();
    let hover = Hover::new(f.plant(), &t);
    let mut u = Inputs::zero(acts_interface::M);
    timed(|| {
        hover.inputs(f.plant(), &mut u);
        // Field by field, as an importer's fmi2SetReal does: the derived clone_from
        // would allocate three vectors per step.
        let x = f.inputs_mut();
        x.thrust.copy_from_slice(&u.thrust);
        x.torque.copy_from_slice(&u.torque);
        x.f_quad.copy_from_slice(&u.f_quad);
        f.advance(H).unwrap();
        black_box(f.outputs());
    })
}

/// The baseline of the whole-FMU figures: rapier's solver as the plant first shipped it (2 substeps
/// of 1 PGS sweep, 2.6e-3 tension error at hover against 4.2e-4 with the default 1 x 4).
fn two_by_one() -> Params {
    Params {
        solver_iterations: 2,
        pgs_iterations: 1,
        ..Params::default()
    }
}

fn report(what: &str, (min, median): (f64, f64)) {
    println!(
        "{what:44} cpu {:6.1} us per step (median {:6.1} us); real-time factor {:5.0}x ({:5.0}x)",
        min * 1e6,
        median * 1e6,
        H / min,
        H / median
    );
}

/// Plant steps alone (no obstacles, no clearance), hovering at the statics: cost and accuracy of
/// rapier's solver settings (substeps x PGS sweeps, stabilization pass). Accuracy against the
/// statics, as a fraction of the mean static tension (at m = 12 some cables carry little): the
/// worst cable's time-averaged tension over steps 250..1500, the worst instantaneous one there,
/// the step from which every cable stays within 2 %, and the largest rope stretch.
fn explore() {
    struct Setting {
        m: usize,
        iters: usize,
        pgs: usize,
        stab: usize,
    }
    let settings = [
        Setting {
            m: 8,
            iters: 2,
            pgs: 1,
            stab: 1,
        },
        Setting {
            m: 8,
            iters: 1,
            pgs: 1,
            stab: 1,
        },
        Setting {
            m: 8,
            iters: 1,
            pgs: 2,
            stab: 1,
        },
        Setting {
            m: 8,
            iters: 1,
            pgs: 4,
            stab: 1,
        },
        Setting {
            m: 8,
            iters: 1,
            pgs: 4,
            stab: 0,
        },
        Setting {
            m: 8,
            iters: 2,
            pgs: 4,
            stab: 1,
        },
        Setting {
            m: 12,
            iters: 2,
            pgs: 1,
            stab: 1,
        },
        Setting {
            m: 12,
            iters: 1,
            pgs: 4,
            stab: 1,
        },
    ];
    for s in settings {
        let mut cfg = PlantConfig::nominal(s.m, &acts_interface::Start::default());
        cfg.substeps = 1;
        cfg.solver_iterations = s.iters;
        cfg.pgs_iterations = s.pgs;
        let t_static = hover::static_tensions(&cfg).unwrap();
        let (mut plant, hover) = hovering(cfg);
        plant.state.params.num_internal_stabilization_iterations = s.stab;
        let mut u = Inputs::zero(s.m);
        let t_scale = t_static.iter().sum::<f64>() / s.m as f64;
        let (mut stretch, mut inst, mut settled): (f64, f64, usize) = (0.0, 0.0, 0);
        let mut sum = vec![0.0; s.m];
        let mut cpu = 0.0;
        for k in 0..1500 {
            hover.inputs(&plant, &mut u);
            let c0 = cpu_time();
            plant.step(&u, H).unwrap();
            cpu += cpu_time() - c0;
            for (i, t0) in t_static.iter().enumerate() {
                let c = plant.cable(i).unwrap();
                stretch = stretch.max(c.stretch.abs());
                let rel = (c.tension - t0).abs() / t_scale;
                if rel > 0.02 {
                    settled = k + 1;
                }
                if k >= 250 {
                    inst = inst.max(rel);
                    sum[i] += c.tension;
                }
            }
        }
        let mean = t_static
            .iter()
            .zip(&sum)
            .map(|(t0, s)| (s / 1250.0 - t0).abs() / t_scale)
            .fold(0.0, f64::max);
        println!(
            "m = {:2}, {} substep(s) x {} PGS, stabilization {}: {:5.1} us; tension error: \
             mean {mean:.1e}, instantaneous {inst:.1e}, within 2 % from step {settled}; \
             |stretch| <= {stretch:.1e} m",
            s.m,
            s.iters,
            s.pgs,
            s.stab,
            cpu / 1500.0 * 1e6
        );
    }
}

/// The default world at m = 8: plant steps alone, then clearance alone.
fn explore_world() {
    let world = World::default_world().unwrap();
    let mut cfg = PlantConfig::nominal(8, &world.start);
    cfg.obstacles = world.obstacles;
    let (mut plant, hover) = hovering(cfg);
    let mut u = Inputs::zero(8);
    let t0 = Instant::now();
    for _ in 0..STEPS {
        hover.inputs(&plant, &mut u);
        plant.step(&u, H).unwrap();
    }
    let step = t0.elapsed().as_secs_f64() / STEPS as f64;
    let mut c = Clearance::new(8);
    let t0 = Instant::now();
    for _ in 0..STEPS {
        c.update(black_box(&plant));
    }
    let clearance = t0.elapsed().as_secs_f64() / STEPS as f64;
    println!(
        "default world, m = 8: step {:.1} us, clearance {:.1} us",
        step * 1e6,
        clearance * 1e6
    );
}

/// fmi2GetFMUstate / fmi2SetFMUstate cost (the master's rollback: saving over the state saved
/// before, restoring it), through the export layer as an importer calls it, thread CPU time
/// (minimum and median of the rounds), and the size of the serialized state.
fn bench_state() {
    let mut f = Harness::<CablePlantFmu>::instantiate("bench", None).unwrap();
    f.initialize(0.0, None).unwrap();
    f.do_step(0.0, H).unwrap();
    let mut state = f.get_state().unwrap();
    let n = 200;
    let [save, restore] = interleaved(|j| {
        let c0 = cpu_time();
        for _ in 0..n {
            match j {
                0 => f.get_state_into(&mut state).unwrap(),
                _ => f.set_state(black_box(&state)).unwrap(),
            }
        }
        (cpu_time() - c0) / n as f64
    });
    let bytes = f.serialize_state(&state).unwrap();
    println!(
        "FMU state, m = {:2}: {} bytes, save {:.1} us (median {:.1}), restore {:.1} us (median {:.1})",
        acts_interface::M,
        bytes.len(),
        save.0 * 1e6,
        save.1 * 1e6,
        restore.0 * 1e6,
        restore.1 * 1e6
    );
}

/// The plant behind the export layer's FMI functions at its defaults (default world), held at
/// hover by [`Hover`] from its own truth outputs, as a master and a controller would drive it.
struct FmiLoop {
    fmu: Harness<CablePlantFmu>,
    hover: Hover,
    /// Value references of the 32 actuator inputs (thrust, then torque, per quadrotor).
    inputs: Vec<u32>,
    u: Vec<f64>,
    /// Value references of every Real output, and their values after the last step.
    outputs: Vec<u32>,
    y: Vec<f64>,
    /// Per quadrotor: where its truth p, q, v, omega (body rates) are in `y`.
    truth: Vec<[usize; 13]>,
    t: f64,
}

impl FmiLoop {
    fn new() -> Self {
        let reference = CablePlantFmu::standalone(Params::default()).unwrap();
        let t = hover::static_tensions(&reference.plant().cfg).unwrap();
        let hover = Hover::new(reference.plant(), &t);
        let vars = CablePlantFmu::variables();
        let vr = |name: &str| vars.iter().position(|v| v.name == name).unwrap() as u32;
        let inputs = (0..M)
            .flat_map(|i| {
                std::iter::once(sig::quad_thrust(i))
                    .chain((0..3).map(move |k| sig::quad_torque(i, k)))
            })
            .map(|n| vr(&n))
            .collect::<Vec<_>>();
        let outputs = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.causality == Causality::Output && matches!(v.access, Access::Real { .. })
            })
            .map(|(i, _)| i as u32)
            .collect::<Vec<_>>();
        let at = |name: String| outputs.iter().position(|o| *o == vr(&name)).unwrap();
        let truth = (0..M)
            .map(|i| {
                let mut idx = [0; 13];
                let names = (0..3)
                    .map(|k| sig::quad_position(i, k))
                    .chain((0..4).map(|k| sig::quad_quaternion(i, k)))
                    .chain((0..3).map(|k| sig::quad_velocity(i, k)))
                    .chain((0..3).map(|k| sig::quad_body_rates(i, k)));
                for (slot, n) in idx.iter_mut().zip(names) {
                    *slot = at(format!("truth.{n}"));
                }
                idx
            })
            .collect();
        let mut fmu = Harness::<CablePlantFmu>::instantiate("bench", None).unwrap();
        fmu.initialize(0.0, None).unwrap();
        let mut l = FmiLoop {
            fmu,
            hover,
            u: vec![0.0; inputs.len()],
            inputs,
            y: vec![0.0; outputs.len()],
            outputs,
            truth,
            t: 0.0,
        };
        l.fmu.get_reals(&l.outputs, &mut l.y).unwrap();
        l
    }

    /// The hover inputs from the truth outputs of the last step.
    fn command(&mut self) {
        for (i, idx) in self.truth.iter().enumerate() {
            let y = |k: usize| self.y[idx[k]];
            let rot = Rotation::from_xyzw(y(4), y(5), y(6), y(3));
            let omega = rot * Vector::new(y(10), y(11), y(12));
            let p = Vector::new(y(0), y(1), y(2));
            let v = Vector::new(y(7), y(8), y(9));
            let (tau, zeta) = self.hover.command(i, p, rot, v, omega).unwrap();
            self.u[4 * i] = tau;
            self.u[4 * i + 1..4 * i + 4].copy_from_slice(&zeta);
        }
    }

    /// One communication step as an importer makes it: set the inputs, step, get every output.
    fn step(&mut self) {
        self.command();
        self.fmu.set_reals(&self.inputs, &self.u).unwrap();
        assert_eq!(self.fmu.do_step(self.t, H).unwrap(), Step::Completed);
        self.t += H;
        self.fmu.get_reals(&self.outputs, &mut self.y).unwrap();
    }
}

/// The parts of one FMU step, each timed over `STEPS` repetitions on a hovering plant of the
/// FMU's defaults: the rapier world's step (forces, pipeline, tensions), the noise draw, the
/// outputs with the clearance, the clearance alone, and on the FMI loop fmi2GetReal of every Real
/// output (fresh outputs: the getters alone) and fmi2SetReal of the inputs.
struct Parts {
    plant: Plant,
    hover: Hover,
    u: Inputs,
    rng: Gaussian,
    noise: Noise,
    out: Outputs,
    clearance: Clearance,
    fmi: FmiLoop,
}

const PARTS: [&str; 5] = [
    "rapier world step",
    "noise",
    "outputs + clearance",
    "  clearance",
    "fmi2GetReal (all Real outputs)",
];

impl Parts {
    fn new() -> Self {
        let cfg = Params::default().config(None).unwrap();
        let t = hover::static_tensions(&cfg).unwrap();
        let plant = Plant::new(cfg).unwrap();
        let hover = Hover::new(&plant, &t);
        let mut rng = Gaussian::new(1);
        let noise = Noise::sample(&mut rng, &plant.cfg.noise);
        let mut fmi = FmiLoop::new();
        for _ in 0..100 {
            fmi.step();
        }
        Parts {
            hover,
            u: Inputs::zero(M),
            rng,
            noise,
            out: Outputs::default(),
            clearance: Clearance::new(M),
            plant,
            fmi,
        }
    }

    /// CPU seconds per repetition of part j (see [`PARTS`]; the last index: fmi2SetReal).
    fn round(&mut self, j: usize) -> f64 {
        match j {
            0 => timed(|| {
                self.hover.inputs(&self.plant, &mut self.u);
                self.plant.step(&self.u, H).unwrap();
            }),
            1 => timed(|| self.noise = Noise::sample(&mut self.rng, &self.plant.cfg.noise)),
            2 => timed(|| {
                self.out
                    .update(black_box(&self.plant), &self.noise)
                    .unwrap()
            }),
            3 => timed(|| self.clearance.update(black_box(&self.plant))),
            4 => timed(|| {
                let f = &mut self.fmi;
                f.fmu.get_reals(&f.outputs, &mut f.y).unwrap();
            }),
            _ => timed(|| {
                let f = &mut self.fmi;
                f.fmu.set_reals(&f.inputs, black_box(&f.u)).unwrap();
            }),
        }
    }
}

/// A digest of every Real output's bits over `STEPS` FMI steps of a fresh loop: two builds print
/// the same one only if they give the same results, bit for bit.
fn output_digest() -> u64 {
    let mut fmi = FmiLoop::new();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for _ in 0..STEPS {
        fmi.step();
        for y in &fmi.y {
            h = (h ^ y.to_bits()).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// The FMI step (SetReal + DoStep + GetReal) and its parts, interleaved round by round; prints
/// `name min_us median_us` lines.
fn bench_fmi() {
    println!("output digest over {STEPS} steps: {:016x}", output_digest());
    let mut fmi = FmiLoop::new();
    let mut parts = Parts::new();
    let all: [(f64, f64); 7] = interleaved(|j| match j {
        0 => timed(|| fmi.step()),
        j => parts.round(j - 1),
    });
    assert!(fmi.y.iter().all(|y| y.is_finite()), "the FMI loop diverged");
    let names = std::iter::once("fmi step (SetReal + DoStep + GetReal)")
        .chain(PARTS)
        .chain(["fmi2SetReal (32 inputs)"]);
    println!(
        "m = {M}, {} Real outputs per fmi2GetReal",
        fmi.outputs.len()
    );
    for (name, (min, median)) in names.zip(all) {
        println!(
            "{:40} {:7.2} {:7.2}",
            name.replace(' ', "_"),
            min * 1e6,
            median * 1e6
        );
    }
}

fn main() {
    // One configuration of the whole FMU step alone, for instruction counts under callgrind
    // (`valgrind --tool=callgrind --toggle-collect='*CablePlantFmu*advance*'`): `default` or
    // `baseline` (2 solver substeps x 1 PGS sweep).
    if let Some(only) = std::env::var_os("PLANT_BENCH_FMU_ONLY") {
        let params = match only.to_str() {
            Some("baseline") => two_by_one(),
            _ => Params::default(),
        };
        println!("{} steps: {:.1} us", STEPS, fmu_round(&params) * 1e6);
        return;
    }
    if std::env::var_os("PLANT_BENCH_STATE_ONLY").is_some() {
        bench_state();
        return;
    }
    if std::env::var_os("PLANT_BENCH_FMI_ONLY").is_some() {
        bench_fmi();
        return;
    }
    if std::env::var_os("PLANT_BENCH_EXPLORE").is_some() {
        explore_world();
        explore();
        return;
    }
    let defaults = PlantConfig::default();
    println!(
        "communication step h = {} ms, substeps = {}, solver iterations = {}",
        H * 1e3,
        defaults.substeps,
        defaults.solver_iterations
    );
    let [m8, m8_ccd, m12] = interleaved(|j| match j {
        0 => plant_round(8, None),
        1 => plant_round(8, Some(1)),
        _ => plant_round(12, None),
    });
    report("plant + clearance (default world), m = 8", m8);
    report("  the same, rapier's default CCD", m8_ccd);
    report("plant + clearance (default world), m = 12", m12);
    let configs = [Params::default(), two_by_one()];
    let [fmu, baseline] = interleaved(|j| fmu_round(&configs[j]));
    let m = acts_interface::M;
    report(
        &format!("CablePlantFmu::advance (default world), m = {m}"),
        fmu,
    );
    report("  the same, 2 solver substeps x 1 PGS sweep", baseline);
    println!(
        "  cost ratio default / 2 x 1: {:.2} (minima), {:.2} (medians)",
        fmu.0 / baseline.0,
        fmu.1 / baseline.1
    );
    bench_state();
    bench_fmi();
}
