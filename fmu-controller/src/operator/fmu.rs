//! `Operator.fmu`: the modelled person as an FMI 2.0 Co-Simulation model. Wired to HapticDevice
//! (stylus position, velocity and rendered force in; hand force, buttons and device mode out) and
//! to the plant (the payload pose and the clearance the person sees).
//!
//! Time: doStep(t, h) decides from the inputs at `t`, then moves the hand over `h`. The hand
//! force is the grip's spring-damper between hand and stylus: it feeds through from the stylus
//! position and velocity; the buttons, the mode and the wish are decided in the step and do not.
//!
//! FMU state: parameters, the world (its task is read again from it), inputs and the person's memory.

use acts_interface::signals::{payload_position, payload_quaternion};
use acts_interface::task::Task;
use acts_interface::world::{World, DEFAULT_WORLD};
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{
    place, Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable,
};
use nalgebra::Vector3;

use super::hand::HandState;
use super::{step, OperatorParams, OperatorState, Senses};
use crate::model::rotation::{rotation_from_quaternion, rpy_from_rotation};

type Fmu = OperatorFmu;

/// The person of Section 5 as an FMU.
#[derive(Debug)]
pub struct OperatorFmu {
    params: OperatorParams,
    /// The `world` parameter (the same world as the controller's and the plant's).
    world: String,
    task: Option<Task>,
    senses: Senses,
    /// Raw payload quaternion (w, x, y, z) as set.
    payload_q: [f64; 4],
    state: OperatorState,
}

fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

const WORLD: &str =
    "the world whose task (waypoints, goal) the person flies: the same world as the \
                     controller's and the plant's (a file in the FMU's resources, an absolute path \
                     or inline JSON)";

#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("world", "", WORLD, place!(s.world)).shared_with_peers();
    t.fixed("hand.m", "kg", "hand and forearm mass at the endpoint (van Beek et al. 2015: 0.55 kg)", place!(s.params.hand.m_h)).min(0.0);
    t.fixed("hand.k_arm", "N/m", "arm endpoint stiffness about the intended stylus position (van Beek et al. 2015: 135 N/m)", place!(s.params.hand.k_arm)).min(0.0);
    t.fixed("hand.b_arm", "N.s/m", "arm endpoint damping (van Beek et al. 2015: 6.5 N.s/m)", place!(s.params.hand.b_arm)).min(0.0);
    t.fixed("hand.k_grip", "N/m", "grip stiffness between hand and stylus (pen-hold range)", place!(s.params.hand.k_grip)).min(0.0);
    t.fixed("hand.b_grip", "N.s/m", "grip damping between hand and stylus", place!(s.params.hand.b_grip)).min(0.0);
    t.fixed("hand.dt_max", "s", "longest internal integration step of the hand", place!(s.params.hand.dt_max)).min(0.0);
    for k in 0..3 { t.fixed(indexed("q_max[#]", &[k]), "m", "the device's workspace half-extent the person keeps the stylus in, F_HD", place!(s.params.q_max[k])).min(0.0); }
    t.tunable("v_max", "m/s", "cruise speed the person asks of the payload", place!(s.params.steering.v_max)).min(0.0);
    t.tunable("k_p", "1/s", "approach gain: asked speed min(v_max, k_p distance)", place!(s.params.steering.k_p)).min(0.0);
    t.tunable("omega_max", "rad/s", "largest asked rotation rate per roll-pitch-yaw angle", place!(s.params.steering.omega_max)).min(0.0).shown_in("deg/s");
    t.tunable("k_rot", "1/s", "approach gain for attitude", place!(s.params.steering.k_rot)).min(0.0);
    t.tunable("lambda_trn", "1/s", "the device's Eq. 46 translation scaling as the person has learned it", place!(s.params.steering.lambda_trn)).min(0.0);
    t.tunable("lambda_rot", "rad/(m.s)", "the device's Eq. 46 rotation scaling as the person has learned it", place!(s.params.steering.lambda_rot)).min(0.0);
    t.tunable("f_block", "N", "feedback force against the wish that counts as a push-back", place!(s.params.reactions.f_block)).min(0.0);
    t.tunable("f_block_rot", "N", "the same in rotation mode (Eq. 47's rate mismatch in rad/s gives less force)", place!(s.params.reactions.f_block_rot)).min(0.0);
    t.tunable("t_block", "s", "how long a push-back lasts before the person squeezes the formation", place!(s.params.reactions.t_block)).min(0.0);
    t.tunable("t_extra", "s", "how long the person keeps squeezing after the push-back ends", place!(s.params.reactions.t_extra)).min(0.0);
    t.tunable("t_squeeze_max", "s", "the longest the person holds the squeeze button in one go", place!(s.params.reactions.t_squeeze_max)).min(0.0);
    t.tunable("d_open", "m", "clearance at which the formation is seen clear of the obstacles", place!(s.params.reactions.d_open)).min(0.0);
    t.tunable("t_open", "s", "how long it stays clear before the person opens the formation", place!(s.params.reactions.t_open)).min(0.0);
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("stylus.q[#]", &[k]), "m", "stylus position q, F_HD (HapticDevice q)", place!(s.senses.q[k])); }
    for k in 0..3 { t.input(indexed("stylus.q_dot[#]", &[k]), "m/s", "stylus velocity, F_HD (HapticDevice haptic.q_dot)", place!(s.senses.q_dot[k])); }
    for k in 0..3 { t.input(indexed("stylus.feedback[#]", &[k]), "N", "force the device renders on the stylus, F_HD (HapticDevice tau_rendered)", place!(s.senses.feedback[k])); }
    for k in 0..3 { t.input(payload_position(k), "m", "payload position the person sees, F_W", place!(s.senses.p[k])); }
    for k in 0..4 { t.input(payload_quaternion(k), "1", "payload attitude the person sees, quaternion (w, x, y, z)", place!(s.payload_q[k])); }
    t.input("clearance", "m", "closest distance of the system to any obstacle, as the person sees it", place!(s.senses.clearance));
    t.input("formation.eta", "rad", "the cables' elevation the person has set (SharedController cable[1].eta_des), as the person sees the formation", place!(s.senses.eta));
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let stylus: Vec<String> = (0..3).flat_map(|k| [indexed("stylus.q[#]", &[k]), indexed("stylus.q_dot[#]", &[k])]).collect();
    for k in 0..3 { t.output(indexed("hand.f[#]", &[k]), "N", "the hand's force on the stylus (grip spring-damper), F_HD", &stylus, move |s: &Fmu| at(&s.hand_force(), k)); }
    t.output("button.up", "", "stylus button pressed: squeeze the formation (elevation up)", NO_INPUTS, |s: &Fmu| s.state.buttons().0);
    t.output("button.down", "", "stylus button pressed: open the formation (elevation down)", NO_INPUTS, |s: &Fmu| s.state.buttons().1);
    t.output("mode", "", "device mode the person selects: 0 translation, 1 rotation", NO_INPUTS, |s: &Fmu| s.state.wish.mode);
    for k in 0..3 { t.output(indexed("wish.v[#]", &[k]), "m/s", "payload velocity the person wants, F_W (0 in mode 1)", NO_INPUTS, move |s: &Fmu| if s.state.wish.mode == 0 { at(&s.state.wish.rate, k) } else { 0.0 }); }
    for k in 0..3 { t.output(indexed("wish.rpy_rate[#]", &[k]), "rad/s", "payload roll-pitch-yaw rates the person wants (0 in mode 0)", NO_INPUTS, move |s: &Fmu| if s.state.wish.mode == 1 { at(&s.state.wish.rate, k) } else { 0.0 }); }
    for k in 0..3 { t.output(indexed("wish.q_d[#]", &[k]), "m", "stylus position the person means to hold, F_HD", NO_INPUTS, move |s: &Fmu| at(&s.state.wish.q_d, k)); }
    t.output("opposition", "N", "feedback force against the wished stylus direction", NO_INPUTS, |s: &Fmu| s.state.opposition);
    t.output("phase", "", "0 steering, 1 squeezing (up pressed), 2 opening (down pressed)", NO_INPUTS, |s: &Fmu| s.state.reactions.phase.code());
    t.output("leg", "", "task leg being flown, 1-based (the goal is the last)", NO_INPUTS, |s: &Fmu| i32::try_from(s.state.leg + 1).unwrap_or(i32::MAX));
    t.output("goal_reached", "", "the payload has been inside the goal box (with its attitude)", NO_INPUTS, |s: &Fmu| s.state.goal_reached);
}

impl OperatorFmu {
    fn hand_force(&self) -> Vector3<f64> {
        self.state
            .hand
            .grip_force(&self.params.hand, &self.senses.q, &self.senses.q_dot)
    }

    /// The senses with the attitude read from the quaternion.
    fn sensed(&self) -> Senses {
        let r = rotation_from_quaternion(self.payload_q);
        let rpy = rpy_from_rotation(&r);
        Senses {
            rpy: [rpy.x, rpy.y, rpy.z],
            ..self.senses
        }
    }

    fn read_task(world: &str, ctx: &Context) -> Result<Option<Task>, String> {
        World::resolve(world, ctx.resources)
            .map(|w| w.task)
            .map_err(|e| e.to_string())
    }
}

impl Model for OperatorFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "Operator",
            "A modelled person in the loop of Masone & Stegagno (JIRS 2021), Section 5: the hand \
             as an impedance on the haptic device's stylus, an intention from the world's task, \
             and reactions to the force feedback (squeeze when pushed back, open once clear)",
            0.002
        )
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        parameters(&mut t);
        inputs(&mut t);
        outputs(&mut t);
        t.into_vec()
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        Ok(OperatorFmu {
            params: OperatorParams::omni(),
            world: DEFAULT_WORLD.to_string(),
            task: Self::read_task(DEFAULT_WORLD, ctx)?,
            senses: Senses {
                clearance: 1000.0,
                eta: acts_interface::geometry::ELEVATION_NOMINAL,
                ..Senses::default()
            },
            payload_q: [1.0, 0.0, 0.0, 0.0],
            state: OperatorState::default(),
        })
    }

    /// Reads the task of the world as set; the person starts over holding the stylus at rest.
    fn rebuild(&mut self, ctx: &Context, _t: f64) -> Result<(), String> {
        self.params.validate()?;
        self.task = Self::read_task(&self.world, ctx)?;
        self.state = OperatorState::default();
        Ok(())
    }

    fn retune(&mut self) -> Result<(), String> {
        self.params.validate()
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.params.validate()?;
        self.state = OperatorState {
            hand: HandState::holding(self.senses.q),
            ..OperatorState::default()
        };
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        let senses = self.sensed();
        step(
            &self.params,
            self.task.as_ref(),
            &mut self.state,
            &senses,
            h,
        );
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;
    /// 2: the task is no longer saved (it is the world's, read again on restore). Format 1 saved
    /// it with bincode, which cannot read back the waypoints' `skip_serializing_if` fields: every
    /// state of a world with a task was refused by fmi2SetFMUstate.
    const STATE_FORMAT: u32 = 2;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(
            &self.params,
            &self.world,
            &self.senses,
            &self.payload_q,
            &self.state,
        ))
    }

    /// The task comes from the saved world: kept when it is this instance's world, read again
    /// otherwise (no file is read on the rollback of a run).
    fn load_state(&mut self, ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        type Saved = (OperatorParams, String, Senses, [f64; 4], OperatorState);
        let (params, world, senses, payload_q, state): Saved = input.get()?;
        params.validate()?;
        let task = if world == self.world {
            self.task.take()
        } else {
            Self::read_task(&world, ctx)?
        };
        *self = OperatorFmu {
            params,
            world,
            task,
            senses,
            payload_q,
            state,
        };
        Ok(())
    }
}
