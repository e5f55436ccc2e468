//! Every FMU's state deserializer: fmi2DeSerializeFMUstate then fmi2SetFMUstate (the export layer's
//! frame check, then the model's `load_state` through its `StateReader`), then a step from the
//! restored state, on a live instance of each model.
//!
//! The fuzzer's bytes: one selector byte, then the state. The selector's low bits pick the model
//! (index into [`MODELS`]); with its high bit clear, the rest is the state *after* the frame's
//! identity and GUID (the layer's clock and flags, then the model's values), framed here with this
//! instance's header and a correct checksum, so that mutations reach the model's reader instead of
//! dying at the checksum; with the high bit set, the rest is the whole buffer as an importer
//! would pass it (the frame's own checks).

use fmi_export::fmu_state::checksum;
use fmi_export::harness::{FmuState, Harness};
use fmi_export::Model;
use fmu_controller::blocks::{
    anchor_references::AnchorReferencesFmu, dynamic_input_boundary::DynamicInputBoundaryFmu,
    haptic_feedback::HapticFeedbackFmu, human_inputs::HumanInputsFmu,
    internal_motion::InternalMotionFmu, measured_configuration::MeasuredConfigurationFmu,
    obstacle_avoidance::ObstacleAvoidanceFmu, payload_trajectory::PayloadTrajectoryFmu,
    quadrotor_controller::QuadrotorControllerFmu, task_space_controller::TaskSpaceControllerFmu,
};
use fmu_controller::{
    haptic_device::HapticDeviceFmu, input_shaper::InputShaperFmu, operator::OperatorFmu,
    passivity::PassivityLayerFmu, shared::SharedControllerFmu, tension::TensionDistributionFmu,
};
use fmu_plant::CablePlantFmu;
use std::any::{Any, TypeId};
use std::cell::RefCell;
use std::collections::HashMap;

/// The models, in selector order (the names of their FMUs): every FMU of dist/. New ones go at
/// the end, so that the selectors of the committed corpus keep their models.
pub const MODELS: &[&str] = &[
    "CablePlant",
    "SharedController",
    "AnchorReferences",
    "DynamicInputBoundary",
    "TaskSpaceController",
    "TensionDistribution",
    "Operator",
    "QuadrotorController",
    "HapticDevice",
    "HapticFeedback",
    "InputShaper",
    "PassivityLayer",
    "HumanInputs",
    "ObstacleAvoidance",
    "InternalMotion",
    "PayloadTrajectory",
    "MeasuredConfiguration",
];

/// The checksum's length at the end of a framed state.
const CHECKSUM_LEN: usize = 8;
/// Selector bit: the bytes are the whole buffer, not framed here.
const RAW: u8 = 0x80;

/// Restores `data` (selector, state) into the model it selects; `Err` only if the FMU answered
/// against the standard (a refused state must be fmi2Error with a message; the harness maps that
/// to `Err`, which is fine here).
pub fn fmu_state(data: &[u8]) -> Result<(), String> {
    let Some((&selector, state)) = data.split_first() else {
        return Ok(());
    };
    let raw = selector & RAW != 0;
    let model = usize::from(selector & !RAW) % MODELS.len();
    dispatch(model, |live| live.restore(state, raw))
}

/// Seeds for the corpus: each model's state after a few steps from its defaults, framed and raw,
/// named `<model>` and `<model>-raw`.
pub fn state_seeds() -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut out = Vec::new();
    for (k, name) in MODELS.iter().enumerate() {
        let index = u8::try_from(k).map_err(|e| e.to_string())?;
        let model = dispatch(k, |live| Ok(live.model_name()))?;
        if model != *name {
            return Err(format!("selector {k} is {model}, listed as {name}"));
        }
        let (payload, whole) =
            dispatch(k, |live| live.seed()).map_err(|e| format!("{name}: {e}"))?;
        out.push((name.to_string(), [&[index][..], &payload].concat()));
        out.push((format!("{name}-raw"), [&[index | RAW][..], &whole].concat()));
    }
    Ok(out)
}

/// A live instance of one model with what an execution needs, made once per model and thread.
trait Restore {
    fn restore(&mut self, state: &[u8], raw: bool) -> Result<(), String>;
    /// (payload after the header, whole buffer) of a state after a few steps.
    fn seed(&mut self) -> Result<(Vec<u8>, Vec<u8>), String>;
    /// The model's `modelName`.
    fn model_name(&self) -> String;
}

struct Live<M: Model> {
    harness: Harness<M>,
    /// TAG, version, identity and GUID of this build's states.
    header: Vec<u8>,
    /// The state right after initialization, where each execution starts (determinism).
    initial: FmuState,
    /// `initial` serialized: what the instance must still hold after a refused state.
    initial_bytes: Vec<u8>,
    /// The instance took a state (and stepped) since it was last set to `initial`. Only then is it
    /// set again: restoring the initial world (bincode of rapier's sets for the plant) was half of
    /// an execution, and most inputs are refused, which by `Model::load_state`'s contract changes
    /// nothing (checked here).
    changed: bool,
    /// The model's own step (s).
    step: f64,
}

impl<M: Model> Live<M> {
    fn new() -> Result<Self, String> {
        let mut harness = Harness::<M>::instantiate("fuzz", None)?;
        harness.initialize(0.0, None)?;
        let initial = harness.get_state()?;
        let initial_bytes = harness.serialize_state(&initial)?;
        let header = header(&initial_bytes)?.to_vec();
        let step = fmi_export::describe::model_description::<M>()?
            .default_experiment
            .and_then(|d| d.step_size)
            .unwrap_or(1e-3);
        let _ = harness.take_log();
        Ok(Live {
            harness,
            header,
            initial,
            initial_bytes,
            changed: false,
            step,
        })
    }

    /// Sets the instance to `initial` if it took a state since.
    fn start(&mut self) -> Result<(), String> {
        if self.changed {
            self.harness.set_state(&self.initial)?;
            self.changed = false;
        }
        Ok(())
    }

    /// `Err` if the instance no longer holds `initial` (a refused state changed it).
    fn check_unchanged(&mut self) -> Result<(), String> {
        let h = &mut self.harness;
        let now = h.get_state()?;
        let bytes = h.serialize_state(&now);
        h.free_state(now)?;
        if bytes? == self.initial_bytes {
            Ok(())
        } else {
            Err(
                "a refused state changed the instance (Model::load_state: nothing may change \
                 unless the whole state is acceptable)"
                    .into(),
            )
        }
    }
}

impl<M: Model> Restore for Live<M> {
    fn restore(&mut self, state: &[u8], raw: bool) -> Result<(), String> {
        self.start()?;
        let bytes = if raw {
            state.to_vec()
        } else {
            let mut b = [&self.header[..], state].concat();
            let sum = checksum(&b);
            b.extend_from_slice(&sum.to_le_bytes());
            b
        };
        // A refusal is an answer; the layer checked it came with fmi2Error and a message.
        let h = &mut self.harness;
        if let Ok(restored) = h.deserialize_state(&bytes) {
            let taken = h.set_state(&restored).is_ok();
            if taken {
                self.changed = true;
                if let Ok(t) = h.last_successful_time() {
                    let _ = h.do_step(t, self.step);
                }
            }
            h.free_state(restored)?;
            if !taken {
                self.check_unchanged()?;
            }
        }
        let _ = self.harness.take_log();
        Ok(())
    }

    fn seed(&mut self) -> Result<(Vec<u8>, Vec<u8>), String> {
        self.start()?;
        self.changed = true;
        let h = &mut self.harness;
        let mut t = h.last_successful_time()?;
        for _ in 0..5 {
            let _ = h.do_step(t, self.step)?;
            t += self.step;
        }
        let state = h.get_state()?;
        let whole = h.serialize_state(&state)?;
        h.free_state(state)?;
        let payload = whole
            .get(self.header.len()..whole.len().saturating_sub(CHECKSUM_LEN))
            .ok_or("a state shorter than its header")?
            .to_vec();
        Ok((payload, whole))
    }

    fn model_name(&self) -> String {
        M::info().model_name
    }
}

/// The header of a framed state (fmi_export::fmu_state's table): tag (8), version (1), identity
/// and GUID (u32 LE length, bytes each).
fn header(bytes: &[u8]) -> Result<&[u8], String> {
    let len_at = |at: usize| -> Result<usize, String> {
        let b: [u8; 4] = bytes
            .get(at..at + 4)
            .and_then(|s| s.try_into().ok())
            .ok_or("a state shorter than its header")?;
        usize::try_from(u32::from_le_bytes(b)).map_err(|e| e.to_string())
    };
    let identity_at = 9;
    let guid_at = identity_at + 4 + len_at(identity_at)?;
    let end = guid_at + 4 + len_at(guid_at)?;
    bytes
        .get(..end)
        .ok_or_else(|| "a state shorter than its header".into())
}

thread_local! {
    static LIVE: RefCell<HashMap<TypeId, Box<dyn Any>>> = RefCell::new(HashMap::new());
}

/// Runs `f` on this thread's live instance of model `k` (made on first use).
fn dispatch<T>(
    k: usize,
    f: impl FnOnce(&mut dyn Restore) -> Result<T, String>,
) -> Result<T, String> {
    match k {
        0 => with::<CablePlantFmu, T>(f),
        1 => with::<SharedControllerFmu, T>(f),
        2 => with::<AnchorReferencesFmu, T>(f),
        3 => with::<DynamicInputBoundaryFmu, T>(f),
        4 => with::<TaskSpaceControllerFmu, T>(f),
        5 => with::<TensionDistributionFmu, T>(f),
        6 => with::<OperatorFmu, T>(f),
        7 => with::<QuadrotorControllerFmu, T>(f),
        8 => with::<HapticDeviceFmu, T>(f),
        9 => with::<HapticFeedbackFmu, T>(f),
        10 => with::<InputShaperFmu, T>(f),
        11 => with::<PassivityLayerFmu, T>(f),
        12 => with::<HumanInputsFmu, T>(f),
        13 => with::<ObstacleAvoidanceFmu, T>(f),
        14 => with::<InternalMotionFmu, T>(f),
        15 => with::<PayloadTrajectoryFmu, T>(f),
        16 => with::<MeasuredConfigurationFmu, T>(f),
        _ => Err(format!("no model {k}")),
    }
}

fn with<M: Model, T>(f: impl FnOnce(&mut dyn Restore) -> Result<T, String>) -> Result<T, String> {
    LIVE.with(|cache| {
        let mut cache = cache.borrow_mut();
        let id = TypeId::of::<M>();
        let live = match cache.entry(id) {
            std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
            std::collections::hash_map::Entry::Vacant(e) => e.insert(Box::new(Live::<M>::new()?)),
        }
        .downcast_mut::<Live<M>>()
        .ok_or("the live instance is of another model")?;
        f(live)
    })
}
