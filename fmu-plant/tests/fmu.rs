//! The FMU model driven directly (determinism, parameters, outputs) and through the export layer's C
//! functions as an importer drives it (parameters taken in, saved states restored or refused).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use fmi_export::ffi::Fmi2Status;
use fmi_export::harness::{Harness, Step};
use fmi_export::table::Table;
use fmi_export::{
    place, Access, Context, LogLevel, Model, ModelInfo, StateReader, StateWriter, StepOutcome,
    Variable,
};
use fmu_plant::params::Params;
use fmu_plant::CablePlantFmu;

fn logger(_: LogLevel, _: &str) {}

fn new_fmu() -> CablePlantFmu {
    let ctx = Context::new("plant", None, &logger);
    let mut f = CablePlantFmu::new(&ctx).unwrap();
    f.initialize(&ctx, 0.0).unwrap();
    f
}

fn var<'a>(vars: &'a [Variable<CablePlantFmu>], name: &str) -> &'a Variable<CablePlantFmu> {
    vars.iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no {name}"))
}

fn get(vars: &[Variable<CablePlantFmu>], f: &CablePlantFmu, name: &str) -> f64 {
    match &var(vars, name).access {
        Access::Real { get, .. } => get(f),
        _ => panic!("{name} is not Real"),
    }
}

fn set(vars: &[Variable<CablePlantFmu>], f: &mut CablePlantFmu, name: &str, x: f64) {
    match &var(vars, name).access {
        Access::Real { set: Some(set), .. } => set(f, x),
        _ => panic!("{name} is not a settable Real"),
    }
}

/// The outputs a run records each step.
const TRACED: [&str; 5] = [
    "payload.p[3]",
    "payload.q[2]",
    "quad[2].omega[1]",
    "truth.quad[5].p[1]",
    "cable[4].tension",
];

/// Hover thrust on every quadrotor (the payload sinks a bit: no controller), a few outputs per step.
fn run(f: &mut CablePlantFmu, vars: &[Variable<CablePlantFmu>], steps: usize) -> Vec<u64> {
    let ctx = Context::new("plant", None, &logger);
    let m = acts_interface::M;
    let mut trace = vec![];
    for k in 0..steps {
        for i in 0..m {
            set(
                vars,
                f,
                &format!("quad[{}].thrust", i + 1),
                9.0 + 0.01 * k as f64,
            );
        }
        set(vars, f, "payload.f_ext[1]", 0.3);
        f.do_step(&ctx, k as f64 * 0.002, 0.002).unwrap();
        f.update_outputs(0.0).unwrap();
        for name in TRACED {
            trace.push(get(vars, f, name).to_bits());
        }
    }
    trace
}

#[test]
fn same_parameters_same_seed_same_bits() {
    let vars = CablePlantFmu::variables();
    let a = run(&mut new_fmu(), &vars, 300);
    let b = run(&mut new_fmu(), &vars, 300);
    assert_eq!(a, b);
}

/// Through the layer: fmi2GetFMUstate / fmi2SerializeFMUstate, then the same run twice.
#[test]
fn state_save_restore_reproduces_the_run() {
    let mut f = initialized::<CablePlantFmu>("save");
    hover(&mut f, 0, 100);
    let saved = serialized_state(&mut f);
    let first = hover(&mut f, 100, 200);
    restore(&mut f, &saved).unwrap();
    let second = hover(&mut f, 100, 200);
    assert_eq!(first, second);
    // Into a fresh instance as well (fmi2DeSerializeFMUstate on another instance).
    let mut g = initialized::<CablePlantFmu>("fresh");
    restore(&mut g, &saved).unwrap();
    assert_eq!(hover(&mut g, 100, 200), first);
}

/// Every kind of obstacle comes back from the saved state's bytes as it went in.
#[test]
fn obstacles_round_trip_through_the_state_format() {
    let cfg = fmu_plant::PlantConfig {
        obstacles: vec![
            acts_interface::Obstacle::Box {
                centre: [1.0, -2.0, 3.0],
                half_extents: [0.5, 0.25, 2.0],
                yaw: 0.3,
            },
            acts_interface::Obstacle::Cylinder {
                centre: [0.0, 1.6, 2.0],
                radius: 0.2,
                height: 4.0,
            },
            acts_interface::Obstacle::Sphere {
                centre: [15.0, 2.6, 4.5],
                radius: 0.5,
            },
        ],
        ..fmu_plant::PlantConfig::default()
    };
    let bytes = bincode::serialize(&cfg).unwrap();
    let back: fmu_plant::PlantConfig = bincode::deserialize(&bytes).unwrap();
    assert_eq!(back, cfg);
}

#[test]
fn noise_has_the_configured_spread_and_truth_has_none() {
    let vars = CablePlantFmu::variables();
    let mut p = Params::default();
    p.noise.position = 0.01;
    let mut f = CablePlantFmu::standalone(p).unwrap();
    let (mut sum, mut sum2, n) = (0.0, 0.0, 2000);
    for _ in 0..n {
        f.advance(1e-4).unwrap();
        let e = get(&vars, &f, "payload.p[1]") - get(&vars, &f, "truth.payload.p[1]");
        sum += e;
        sum2 += e * e;
    }
    let sd = (sum2 / n as f64 - (sum / n as f64).powi(2)).sqrt();
    assert!((sd - 0.01).abs() < 0.001, "noise sd {sd}");
    // Another seed, another noise; the same truth.
    let p = Params {
        seed: 2,
        ..Default::default()
    };
    let mut g = CablePlantFmu::standalone(p).unwrap();
    let f0 = new_fmu();
    assert_ne!(
        get(&vars, &g, "payload.p[1]"),
        get(&vars, &f0, "payload.p[1]")
    );
    assert_eq!(
        get(&vars, &g, "truth.payload.p[1]"),
        get(&vars, &f0, "truth.payload.p[1]")
    );
    g.advance(0.002).unwrap();
}

fn set_string(vars: &[Variable<CablePlantFmu>], f: &mut CablePlantFmu, name: &str, x: &str) {
    match &var(vars, name).access {
        Access::String { set: Some(set), .. } => set(f, x.into()),
        _ => panic!("{name} is not a settable String"),
    }
}

fn get_string(vars: &[Variable<CablePlantFmu>], f: &CablePlantFmu, name: &str) -> String {
    match &var(vars, name).access {
        Access::String { get, .. } => get(f),
        _ => panic!("{name} is not a String"),
    }
}

fn get_bool(vars: &[Variable<CablePlantFmu>], f: &CablePlantFmu, name: &str) -> bool {
    match &var(vars, name).access {
        Access::Boolean { get, .. } => get(f),
        _ => panic!("{name} is not a Boolean"),
    }
}

/// Left alone, the plant is the controller's default system: the default world (start at rest
/// at (15, 0, 4), its obstacles), quadrotors tilted along their hover thrust.
#[test]
fn defaults_are_the_default_world_in_equilibrium() {
    let vars = CablePlantFmu::variables();
    let ctx = Context::new("plant", None, &logger);
    let f = CablePlantFmu::new(&ctx).unwrap();
    assert_eq!(get_string(&vars, &f, "world"), "default.json");
    assert!(get_bool(&vars, &f, "start.hover_attitude"));
    let d = acts_interface::World::default_world().unwrap();
    for (k, x) in d.start.position.iter().enumerate() {
        assert_eq!(get(&vars, &f, &format!("truth.payload.p[{}]", k + 1)), *x);
    }
    assert_eq!(f.plant().cfg.obstacles, d.obstacles);
    let clearance = get(&vars, &f, "clearance.min");
    assert!(
        clearance > 1.0 && clearance < 1000.0,
        "clearance {clearance}"
    );
    assert!(get(&vars, &f, "truth.quad[1].rpy[2]").abs() > 0.05);
}

/// Opened alone with no input set (fmpy's `simulate_fmu` on the plant), the inputs start at the
/// start formation's equilibrium: the payload holds still (before: every thrust started at 0 N and
/// the system fell 487 m in 10 s). With no controller the quadrotors' attitude is open-loop unstable,
/// so numerical error makes them tumble after about 3 s; the first 2 s are checked.
#[test]
fn opened_alone_the_plant_hovers_on_its_start_inputs() {
    let vars = CablePlantFmu::variables();
    let mut f = new_fmu();
    let ctx = Context::new("plant", None, &logger);
    let thrust = get(&vars, &f, "quad[1].thrust");
    assert!(
        thrust > 8.0 && thrust < 12.0,
        "quad[1].thrust starts at {thrust} N"
    );
    let p0: Vec<f64> = (1..=3)
        .map(|k| get(&vars, &f, &format!("truth.payload.p[{k}]")))
        .collect();
    for k in 0..1000 {
        f.do_step(&ctx, k as f64 * 0.002, 0.002).unwrap();
    }
    f.update_outputs(0.0).unwrap();
    for (k, x0) in p0.iter().enumerate() {
        let x = get(&vars, &f, &format!("truth.payload.p[{}]", k + 1));
        assert!(
            (x - x0).abs() < 1e-3,
            "payload p[{}] moved from {x0} to {x} m in 2 s",
            k + 1
        );
    }
}

/// `rebuild` (the layer calls it after fixed parameters were set) builds the world they define.
#[test]
fn parameters_rebuild_the_world_before_initialization() {
    let vars = CablePlantFmu::variables();
    let ctx = Context::new("plant", None, &logger);
    let mut f = CablePlantFmu::new(&ctx).unwrap();
    assert_eq!(get(&vars, &f, "truth.payload.p[3]"), 4.0);
    // No world: no obstacles, the start pose of the start.* parameters.
    set_string(&vars, &mut f, "world", "");
    f.rebuild(&ctx, 0.0).unwrap();
    assert_eq!(get(&vars, &f, "truth.payload.p[3]"), 2.0);
    set(&vars, &mut f, "start.p[3]", 3.5);
    set(&vars, &mut f, "noise.position", 0.0);
    f.rebuild(&ctx, 0.0).unwrap();
    assert_eq!(get(&vars, &f, "truth.payload.p[3]"), 3.5);
    assert_eq!(get(&vars, &f, "payload.p[3]"), 3.5);
    // Cables start taut: zero stretch, not slack; no obstacles: clearance 1000 m.
    for i in 1..=acts_interface::M {
        assert!(get(&vars, &f, &format!("cable[{i}].stretch")).abs() < 1e-12);
    }
    assert_eq!(get(&vars, &f, "clearance.min"), 1000.0);
    f.initialize(&ctx, 0.0).unwrap();
}

#[test]
fn world_file_sets_obstacles_and_start() {
    let (dir, _) = world_file(
        "test",
        "s.json",
        r#"{"start": {"position": [1.0, 2.0, 3.0], "yaw": 0.5},
            "obstacles": [{"type": "sphere", "centre": [1.0, 2.0, 0.0], "radius": 0.5}]}"#,
    );
    // The FMU's resources ship the interface's worlds: the default is read from there.
    std::fs::write(
        dir.join("default.json"),
        acts_interface::world::DEFAULT_WORLD_JSON,
    )
    .unwrap();
    let ctx = Context::new("plant", Some(dir.as_path()), &logger);
    let vars = CablePlantFmu::variables();
    let mut f = CablePlantFmu::new(&ctx).unwrap();
    set_string(&vars, &mut f, "world", "s.json");
    f.rebuild(&ctx, 0.0).unwrap();
    f.initialize(&ctx, 0.0).unwrap();
    assert_eq!(get(&vars, &f, "truth.payload.p[2]"), 2.0);
    assert!((get(&vars, &f, "truth.payload.rpy[3]") - 0.5).abs() < 1e-12);
    assert!((get(&vars, &f, "truth.quad[1].rpy[3]") - 0.5).abs() < 1e-12);
    // Payload bottom at z = 3 - 0.1, sphere top at z = 0.5.
    assert!((get(&vars, &f, "clearance.payload") - 2.4).abs() < 1e-9);
    // A missing file fails the build of the world, naming the file.
    let mut g = CablePlantFmu::new(&ctx).unwrap();
    set_string(&vars, &mut g, "world", "missing.json");
    let e = g.rebuild(&ctx, 0.0).unwrap_err();
    assert!(
        e.contains(&dir.join("missing.json").display().to_string()),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A world file `name` holding `json` in a fresh directory of this test (`tag`): (directory, file).
fn world_file(tag: &str, name: &str, json: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("cable-plant-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, json).unwrap();
    (dir, path)
}

/// The level start (`start.hover_attitude` = false, cables taut) held by the reference hover: every
/// tension stays inside the paper's [0.1, 10] N and the payload near its start.
#[test]
fn nominal_start_holds_under_the_reference_hover() {
    use fmu_plant::hover::{static_tensions, Hover};
    let vars = CablePlantFmu::variables();
    let params = Params {
        hover_attitude: false,
        ..Default::default()
    };
    let mut f = CablePlantFmu::standalone(params).unwrap();
    let t = static_tensions(&f.plant().cfg).unwrap();
    let hover = Hover::new(f.plant(), &t);
    let mut u = fmu_plant::Inputs::zero(acts_interface::M);
    let p0 = get(&vars, &f, "truth.payload.p[3]");
    for k in 0..1500 {
        hover.inputs(f.plant(), &mut u);
        f.inputs_mut().clone_from(&u);
        f.advance(0.002).unwrap();
        if k > 50 {
            for i in 1..=acts_interface::M {
                let t = get(&vars, &f, &format!("cable[{i}].tension"));
                assert!((0.1..=10.0).contains(&t), "step {k}: cable {i} tension {t}");
            }
        }
    }
    assert!((get(&vars, &f, "truth.payload.p[3]") - p0).abs() < 0.05);
    assert_eq!(f.outputs().contacts.total, 0);
}

/// `start.hover_attitude`: the quadrotors start tilted along their hover thrust, so the reference
/// hover reads the static tensions from the first steps on.
#[test]
fn hover_attitude_starts_in_equilibrium() {
    hover_attitude_starts_in_equilibrium_with(0);
}

/// Elastic cables start stretched by the statics: the tensions are the statics' from the first
/// steps on, and the stretch is t_i / k_i.
#[test]
fn elastic_cables_start_in_equilibrium() {
    hover_attitude_starts_in_equilibrium_with(1);
    let vars = CablePlantFmu::variables();
    let f = CablePlantFmu::standalone(Params {
        cable_model: 1,
        ..Default::default()
    })
    .unwrap();
    let t = fmu_plant::hover::static_tensions(&f.plant().cfg).unwrap();
    let k = f
        .plant()
        .cfg
        .cable_model
        .stiffness(f.plant().cfg.cables[0].length);
    let x = get(&vars, &f, "cable[1].stretch");
    assert!((x - t[0] / k).abs() < 1e-9, "stretch {x} vs {}", t[0] / k);
    for bad in [2, -1] {
        let e = CablePlantFmu::standalone(Params {
            cable_model: bad,
            ..Default::default()
        })
        .err()
        .unwrap();
        assert!(e.contains("cable.model"), "{e}");
    }
}

fn hover_attitude_starts_in_equilibrium_with(cable_model: i32) {
    use fmu_plant::hover::{static_tensions, Hover};
    let vars = CablePlantFmu::variables();
    let params = Params {
        hover_attitude: true,
        cable_model,
        ..Default::default()
    };
    let mut f = CablePlantFmu::standalone(params).unwrap();
    assert!(
        get(&vars, &f, "truth.quad[1].rpy[2]").abs() > 0.05,
        "quadrotor 1 not tilted"
    );
    let t = static_tensions(&f.plant().cfg).unwrap();
    let hover = Hover::new(f.plant(), &t);
    let mut u = fmu_plant::Inputs::zero(acts_interface::M);
    for k in 0..100 {
        hover.inputs(f.plant(), &mut u);
        f.inputs_mut().clone_from(&u);
        f.advance(0.002).unwrap();
        if k >= 10 {
            for (i, t) in t.iter().enumerate() {
                let x = get(&vars, &f, &format!("cable[{}].tension", i + 1));
                assert!(
                    (x - t).abs() < 0.02 * t,
                    "model {cable_model}, step {k}, cable {}: {x} vs {t}",
                    i + 1
                );
            }
        }
    }
}

/// An instance of `M` behind the export layer's C functions, initialized at t = 0 with its start
/// values.
fn initialized<M: Model>(name: &str) -> Harness<M> {
    let mut h = Harness::<M>::instantiate(name, None).unwrap();
    h.initialize(0.0, None).unwrap();
    h
}

/// Steps `k0 .. k0 + steps` through the layer with [`run`]'s inputs (thrust counted from k0), the
/// same outputs recorded.
fn hover(f: &mut Harness<CablePlantFmu>, k0: usize, steps: usize) -> Vec<u64> {
    let mut trace = vec![];
    for k in 0..steps {
        for i in 1..=acts_interface::M {
            let name = format!("quad[{i}].thrust");
            f.set_real(&name, 9.0 + 0.01 * k as f64).unwrap();
        }
        f.set_real("payload.f_ext[1]", 0.3).unwrap();
        let t = (k0 + k) as f64 * 0.002;
        assert_eq!(f.do_step(t, 0.002).unwrap(), Step::Completed);
        for name in TRACED {
            trace.push(f.real(name).unwrap().to_bits());
        }
    }
    trace
}

/// fmi2GetFMUstate, then fmi2SerializeFMUstate: the bytes an importer would store.
fn serialized_state<M: Model>(h: &mut Harness<M>) -> Vec<u8> {
    let state = h.get_state().unwrap();
    let bytes = h.serialize_state(&state).unwrap();
    h.free_state(state).unwrap();
    bytes
}

/// fmi2DeSerializeFMUstate, then fmi2SetFMUstate; `Err` is what the layer logged.
fn restore<M: Model>(h: &mut Harness<M>, bytes: &[u8]) -> Result<(), String> {
    let state = h.deserialize_state(bytes)?;
    let restored = h.set_state(&state);
    h.free_state(state)?;
    restored
}

/// Another model of this export layer, whose saved states the plant must refuse.
struct Other {
    x: f64,
}

impl Model for Other {
    fn info() -> ModelInfo {
        ModelInfo {
            default_stop_time: 1.0,
            ..fmi_export::model_info!("Other", "one number", 0.1)
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::<Self>::new();
        t.input("x", "1", "a number", place!(s.x));
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        Ok(Other { x: 0.0 })
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, _h: f64) -> Result<StepOutcome, String> {
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.x)
    }

    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        self.x = input.get()?;
        Ok(())
    }
}

/// `bytes` restored into `f` fails with fmi2Error, and the layer's message says `why`.
fn refused(f: &mut Harness<CablePlantFmu>, bytes: &[u8], why: &str) {
    let said = restore(f, bytes).unwrap_err();
    assert!(said.contains(why), "'{said}' does not say '{why}'");
    let last = f.log().pop().unwrap();
    assert_eq!(last.status, Fmi2Status::Error as i32, "{last:?}");
    assert_eq!(last.category, "logStatusError");
}

/// `good` with its model values edited by `edit`, framed again with a valid checksum.
fn reframed(good: &[u8], edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut body = good[..good.len() - 8].to_vec();
    edit(&mut body);
    let sum = fmi_export::fmu_state::checksum(&body);
    body.extend_from_slice(&sum.to_le_bytes());
    body
}

/// A truncated, a corrupted and another model's state are refused with fmi2Error, saying why, and
/// so are well-framed states whose values are cut short or followed by more; the plant is
/// untouched and still restores its own state bit for bit.
#[test]
fn damaged_or_foreign_states_are_refused() {
    let mut f = initialized::<CablePlantFmu>("refuse");
    hover(&mut f, 0, 10);
    let good = serialized_state(&mut f);
    let next = hover(&mut f, 10, 20);
    refused(&mut f, &good[..good.len() - 1], "truncated");
    refused(&mut f, &good[..good.len() / 2], "truncated");
    let mut corrupted = good.clone();
    corrupted[good.len() / 2] ^= 0x10;
    refused(&mut f, &corrupted, "corrupt");
    let foreign = serialized_state(&mut initialized::<Other>("other"));
    refused(&mut f, &foreign, "another build or model");
    let cut = reframed(&good, |b| b.truncate(b.len() - 100));
    refused(&mut f, &cut, "restoring the state");
    let extended = reframed(&good, |b| b.push(0));
    refused(&mut f, &extended, "did not read");
    // Nothing of the refused states reached the plant: its outputs are those of its last step...
    let now: Vec<u64> = TRACED
        .iter()
        .map(|n| f.real(n).unwrap().to_bits())
        .collect();
    assert_eq!(now, next[next.len() - TRACED.len()..]);
    // ... and its own state still restores.
    restore(&mut f, &good).unwrap();
    assert_eq!(hover(&mut f, 10, 20), next);
}

/// The fuzzer's find: a state whose broad-phase tree lists a leaf at a node that does not exist
/// (the next step panicked in parry). Refused with fmi2Error at fmi2SetFMUstate, and the plant
/// still restores its own state bit for bit.
#[test]
fn a_state_with_a_broken_broad_phase_tree_is_refused() {
    // The fuzz input: a selector byte, then the state after its header (framed here, as the fuzz
    // target does, with this build's header and a correct checksum).
    let find =
        include_bytes!("../../fuzz/regressions/fmu_state/cableplant-bvh-index-out-of-bounds");
    let mut f = initialized::<CablePlantFmu>("bvh");
    hover(&mut f, 0, 10);
    let good = serialized_state(&mut f);
    let next = hover(&mut f, 10, 20);
    let mut bytes = [header(&good), &find[1..]].concat();
    bytes.extend_from_slice(&fmi_export::fmu_state::checksum(&bytes).to_le_bytes());
    refused(&mut f, &bytes, "broad phase tree");
    restore(&mut f, &good).unwrap();
    assert_eq!(hover(&mut f, 10, 20), next);
}

/// A world of the system 1 m above a 10 m x 10 m slab.
const SLAB: &str = r#"{"start": {"position": [0.0, 0.0, 1.0], "yaw": 0.3},
    "obstacles": [{"type": "box", "centre": [0.0, 0.0, -0.5], "half_extents": [5.0, 5.0, 0.5], "yaw": 0.0}]}"#;

/// The broad-phase check passes every state of a run with contacts (the system falls without
/// thrust onto a slab and onto itself), and each continues bit for bit as the run that saved it:
/// the tree is restored as it was, not rebuilt.
#[test]
fn states_saved_through_falls_and_contacts_restore_bit_for_bit() {
    let (dir, world) = world_file("fall", "slab.json", SLAB);
    let on_slab = |name: &str| {
        let mut h = Harness::<CablePlantFmu>::instantiate(name, None).unwrap();
        h.set_string("world", world.to_str().unwrap()).unwrap();
        h.initialize(0.0, None).unwrap();
        h
    };
    let mut f = on_slab("fall");
    let (every, steps, after) = (100, 1500, 30);
    let mut saved = vec![];
    let mut trace = vec![];
    for k in (0..steps).step_by(every) {
        saved.push((k, serialized_state(&mut f)));
        trace.extend(fall(&mut f, k, every));
    }
    let contacts = f.integer("contacts").unwrap();
    assert!(
        contacts >= 8,
        "only {contacts} contacts: the test shows too little"
    );
    let width = TRACED.len();
    for (k, state) in saved {
        let mut g = on_slab("again");
        restore(&mut g, &state).unwrap_or_else(|e| panic!("state at step {k}: {e}"));
        let n = after.min(steps - k);
        let expected = &trace[k * width..(k + n) * width];
        assert_eq!(fall(&mut g, k, n), expected, "restored at step {k}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Steps `k0 .. k0 + steps` through the layer without thrust, [`TRACED`] recorded.
fn fall(f: &mut Harness<CablePlantFmu>, k0: usize, steps: usize) -> Vec<u64> {
    let mut trace = vec![];
    for k in k0..k0 + steps {
        for i in 1..=acts_interface::M {
            f.set_real(&format!("quad[{i}].thrust"), 0.0).unwrap();
        }
        assert_eq!(f.do_step(k as f64 * 0.002, 0.002).unwrap(), Step::Completed);
        for name in TRACED {
            trace.push(f.real(name).unwrap().to_bits());
        }
    }
    trace
}

/// The header of a serialized state: tag (8), version (1), identity and GUID (u32 LE length, bytes).
fn header(state: &[u8]) -> &[u8] {
    let len = |at: usize| u32::from_le_bytes(state[at..at + 4].try_into().unwrap()) as usize;
    let guid_at = 9 + 4 + len(9);
    &state[..guid_at + 4 + len(guid_at)]
}

/// Through the layer: fixed parameters set before and in Initialization Mode rebuild the world
/// before the next read, so outputs in Initialization Mode show the initial state.
#[test]
fn parameters_set_through_the_layer_rebuild_the_world() {
    let mut f = Harness::<CablePlantFmu>::instantiate("rebuild", None).unwrap();
    f.set_string("world", "").unwrap();
    f.setup_experiment(0.0, None).unwrap();
    f.enter_initialization_mode().unwrap();
    assert_eq!(f.real("truth.payload.p[3]").unwrap(), 2.0);
    f.set_real("start.p[3]", 3.5).unwrap();
    assert_eq!(f.real("truth.payload.p[3]").unwrap(), 3.5);
    f.set_real("start.p[3]", 3.0).unwrap();
    f.exit_initialization_mode().unwrap();
    assert_eq!(f.real("truth.payload.p[3]").unwrap(), 3.0);
    assert_eq!(f.real("clearance.min").unwrap(), 1000.0);
}
