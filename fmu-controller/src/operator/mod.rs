//! A modelled person in the loop (Section 5's operator): holds the haptic device's stylus, steers
//! the payload through the task of the world file, feels the Eq. 47 feedback and reacts to it.
//!
//! - [`hand`]: the hand and arm as an impedance (mass-spring-damper, human-arm literature values)
//!   holding the stylus through the grip; its output is the hand force on the device.
//! - [`intention`]: where the person wants the payload (waypoints, goal), the device mode and the
//!   stylus position that command it (Eq. 46 inverted).
//! - [`reactions`]: the buttons: squeeze when the feedback pushes back for a while (the DIB blocks,
//!   Eq. 33-34), open once the formation is seen clear of the obstacles.
//!
//! The person sees the payload's pose (position, attitude) and the closest distance of the system to
//! the obstacles, as the paper's operator sees them on the simulation's screen.

pub mod hand;
pub mod intention;
pub mod reactions;

mod fmu;

pub use fmu::OperatorFmu;

use acts_interface::task::Task;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use hand::{HandParams, HandState};
use intention::{current_leg, wish, Steering, Wish};
use reactions::{opposition, ReactionParams, Reactions};

/// What the person senses at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Senses {
    /// Stylus position `q` (m) and velocity (m/s), `F_HD`.
    pub q: Vector3<f64>,
    pub q_dot: Vector3<f64>,
    /// The force the device renders on the stylus (N), `F_HD`.
    pub feedback: Vector3<f64>,
    /// Payload position (m, F_W) and roll-pitch-yaw (rad).
    pub p: [f64; 3],
    pub rpy: [f64; 3],
    /// Closest distance of the system to any obstacle (m).
    pub clearance: f64,
    /// The cables' elevation ^P eta the person has set (rad): the formation's shape on screen.
    pub eta: f64,
}

/// The person's memory between steps.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct OperatorState {
    pub hand: HandState,
    pub reactions: Reactions,
    /// The leg of the task being flown (0-based; the goal is the last).
    pub leg: usize,
    /// The wish of the last step.
    pub wish: Wish,
    /// The opposition felt at the last step (N).
    pub opposition: f64,
    /// Whether the goal has been reached (stays true once reached).
    pub goal_reached: bool,
    /// The button the person holds to give the formation the leg's elevation: +1 up, -1 down.
    pub shaping: i8,
}

impl OperatorState {
    /// The buttons (up, down): the reactions' while they squeeze or open, else the shaping's.
    pub fn buttons(&self) -> (bool, bool) {
        match self.reactions.buttons() {
            (false, false) => (self.shaping > 0, self.shaping < 0),
            pressed => pressed,
        }
    }
}

/// Every parameter of the person.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct OperatorParams {
    pub hand: HandParams,
    pub steering: Steering,
    pub reactions: ReactionParams,
    /// The device's workspace half-extents (m), `F_HD`: the person keeps the stylus inside.
    pub q_max: Vector3<f64>,
}

impl OperatorParams {
    pub fn validate(&self) -> Result<(), String> {
        self.hand.validate()?;
        self.steering.validate()?;
        self.reactions.validate()?;
        if self.q_max.iter().all(|x| x.is_finite() && *x > 0.0) {
            Ok(())
        } else {
            Err(format!("operator: q_max = {:?} m must be > 0", self.q_max))
        }
    }

    /// The Phantom Omni's workspace (as `haptic_device::DeviceParams::default`).
    pub fn omni() -> Self {
        OperatorParams {
            q_max: Vector3::new(0.080, 0.060, 0.035),
            ..Default::default()
        }
    }
}

/// The reactions with the push-back threshold of the device mode in use.
fn threshold_for(p: &ReactionParams, mode: i32) -> ReactionParams {
    ReactionParams {
        f_block: if mode == 1 { p.f_block_rot } else { p.f_block },
        ..*p
    }
}

/// One step of the person over `h` (s): decides the wish from what is seen, reacts to what is
/// felt, moves the hand. `task` absent: the person holds the stylus still at the centre.
pub fn step(p: &OperatorParams, task: Option<&Task>, x: &mut OperatorState, s: &Senses, h: f64) {
    x.wish = match task {
        Some(task) => {
            x.leg = current_leg(task, x.leg, &s.p, &s.rpy, s.eta);
            if x.leg + 1 == task.legs() && task.goal.reached(&s.p, &s.rpy) {
                x.goal_reached = true;
            }
            let w = task.leg(x.leg);
            x.shaping = match w.and_then(|w| w.elevation) {
                Some(e) if !w.is_some_and(|w| w.shaped(s.eta)) => {
                    if e > s.eta {
                        1
                    } else {
                        -1
                    }
                }
                _ => 0,
            };
            match w {
                Some(w) => wish(&p.steering, w, &s.p, &s.rpy, s.eta, &p.q_max),
                None => Wish::default(),
            }
        }
        None => Wish::default(),
    };
    x.opposition = opposition(&s.feedback, &x.wish.q_d);
    x.reactions.advance(
        &threshold_for(&p.reactions, x.wish.mode),
        x.opposition,
        s.clearance,
        x.leg,
        h,
    );
    x.hand.advance(&p.hand, &x.wish.q_d, &s.q, &s.q_dot, h);
}
