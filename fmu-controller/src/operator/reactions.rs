//! How the person reacts to what the hand feels and the eyes see (Section 5.1: "the user increases
//! the elevation angle when the system is blocked at the entrance of the passage ... when the
//! formation successfully crosses the passage, the user decreases again the elevation angles").
//!
//! - *Blocked*: the feedback force opposes the intended stylus direction by more than `f_block`
//!   (N) for `t_block` (s) without a break: the person presses "up" (squeeze: the cables' elevation
//!   rises at the button rate, the formation narrows) and keeps it pressed until the push-back has
//!   been gone for `t_extra` (s), a margin the person adds once the system moves again, or for
//!   `t_squeeze_max` (s) at most.
//! - *Clear*: once the formation was squeezed and either the clearance the person sees (the closest
//!   part to any obstacle, m) has stayed above `d_open` for `t_open` (s), or the leg of the task the
//!   squeeze was for is done (the manoeuvre it was needed for is over; Section 5.1.2's operator
//!   opens after the yaw among the columns), the person presses "down" for as long as "up" was
//!   pressed, restoring the formation.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Thresholds and delays (tunable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReactionParams {
    /// Opposing force that counts as a push-back in translation (device mode 0) (N).
    pub f_block: f64,
    /// The same in rotation (mode 1) (N): Eq. 47 renders a rate mismatch in rad/s there, and the
    /// person's rotation commands are smaller, so the same share of the full push-back is less force.
    pub f_block_rot: f64,
    /// How long a push-back lasts before the person squeezes (s).
    pub t_block: f64,
    /// How long the person keeps squeezing after the push-back ends (s).
    pub t_extra: f64,
    /// The longest the person holds "up" before opening again (s, in all): the person knows that
    /// a button moves the cables at its rate and how far the formation can close.
    pub t_squeeze_max: f64,
    /// Clearance at which the formation is seen clear of every obstacle (m).
    pub d_open: f64,
    /// How long it must stay clear before the person opens the formation again (s).
    pub t_open: f64,
}

impl Default for ReactionParams {
    /// `f_block` = 0.3 N, `f_block_rot` = 0.1 N: about a third of the push-back of a fully blocked
    /// command (k2 = 2 N.s/m times the person's 0.4 m/s, resp. 0.15 rad/s), and 0.3 N is above the Omni's 0.26 N backdrive friction, which a user learns not to
    /// read as a message, and an order above the hand's force detection threshold in a pen-hold
    /// posture (Israr, Choi & Tan, IROS 2006). `t_block` = 1 s: a reaction time (0.2-0.3 s) plus
    /// the moment it takes to judge that the push-back persists. `t_extra` = 1 s of margin.
    /// `t_squeeze_max` = 4 s: 23 deg at the buttons' 0.1 rad/s, within the 25 deg between the nominal
    /// 45 deg and the shaper's 70 deg limit, so that opening for as long restores the formation.
    /// `d_open` = 1 m: the obstacle avoidance's range (`delta_max`), beyond which no obstacle acts
    /// on the formation; `t_open` = 1 s.
    fn default() -> Self {
        ReactionParams {
            f_block: 0.3,
            f_block_rot: 0.1,
            t_block: 1.0,
            t_extra: 1.0,
            t_squeeze_max: 4.0,
            d_open: 1.0,
            t_open: 1.0,
        }
    }
}

impl ReactionParams {
    pub fn validate(&self) -> Result<(), String> {
        let ok = [
            self.f_block,
            self.f_block_rot,
            self.t_block,
            self.t_extra,
            self.t_squeeze_max,
            self.d_open,
            self.t_open,
        ]
        .iter()
        .all(|x| x.is_finite() && *x >= 0.0);
        if ok {
            Ok(())
        } else {
            Err(format!(
                "operator reactions: every value must be >= 0, got {self:?}"
            ))
        }
    }
}

/// What the person is doing with the buttons.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Phase {
    /// Steering only (0).
    #[default]
    Steering,
    /// "up" pressed: squeezing the formation (1).
    Squeezing,
    /// "down" pressed: opening it again (2).
    Opening,
}

impl Phase {
    pub fn code(self) -> i32 {
        match self {
            Phase::Steering => 0,
            Phase::Squeezing => 1,
            Phase::Opening => 2,
        }
    }
}

/// The reactions' memory.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Reactions {
    pub phase: Phase,
    /// How long the current push-back has lasted (s).
    blocked_for: f64,
    /// How long the push-back has been gone while squeezing (s).
    released_for: f64,
    /// How long "up" was pressed, not yet undone (s).
    squeezed: f64,
    /// How long the formation has been seen clear (s).
    clear_for: f64,
    /// "down" still to be pressed (s).
    opening_left: f64,
    /// The task leg during which the person squeezed.
    squeeze_leg: usize,
}

/// The force opposing the intended stylus direction (N): `-f . q_d / |q_d|`, 0 without intention.
pub fn opposition(feedback: &Vector3<f64>, q_d: &Vector3<f64>) -> f64 {
    let n = q_d.norm();
    if n > 1e-9 {
        -feedback.dot(q_d) / n
    } else {
        0.0
    }
}

impl Reactions {
    /// Advances the memory by `h` (s) given the felt opposition (N), the seen clearance (m) and the
    /// task leg being flown.
    pub fn advance(
        &mut self,
        p: &ReactionParams,
        opposition: f64,
        clearance: f64,
        leg: usize,
        h: f64,
    ) {
        let pushed = opposition > p.f_block;
        self.blocked_for = if pushed { self.blocked_for + h } else { 0.0 };
        match self.phase {
            Phase::Steering | Phase::Opening
                if self.blocked_for >= p.t_block
                    && self.squeezed - self.opening_left < p.t_squeeze_max =>
            {
                self.phase = Phase::Squeezing;
                self.released_for = 0.0;
                self.squeeze_leg = leg;
                self.squeezed = (self.squeezed - self.opening_left).max(0.0);
                self.opening_left = 0.0;
            }
            Phase::Squeezing => {
                self.squeezed += h;
                self.released_for = if pushed { 0.0 } else { self.released_for + h };
                if self.released_for >= p.t_extra || self.squeezed >= p.t_squeeze_max {
                    self.phase = Phase::Steering;
                    self.clear_for = 0.0;
                }
            }
            Phase::Opening => {
                self.opening_left -= h;
                if self.opening_left <= 0.0 {
                    self.phase = Phase::Steering;
                    self.opening_left = 0.0;
                    self.squeezed = 0.0;
                }
            }
            Phase::Steering => {
                self.clear_for = if clearance >= p.d_open {
                    self.clear_for + h
                } else {
                    0.0
                };
                let done = leg != self.squeeze_leg;
                if self.squeezed > 0.0 && (self.clear_for >= p.t_open || done) {
                    self.phase = Phase::Opening;
                    self.opening_left = self.squeezed;
                }
            }
        }
    }

    /// The buttons (up, down) the person holds.
    pub fn buttons(&self) -> (bool, bool) {
        (self.phase == Phase::Squeezing, self.phase == Phase::Opening)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(r: &mut Reactions, p: &ReactionParams, opposition: f64, clearance: f64, seconds: f64) {
        for _ in 0..(seconds / 0.002).round() as usize {
            r.advance(p, opposition, clearance, 0, 0.002);
        }
    }

    #[test]
    fn a_lasting_push_back_makes_the_person_squeeze_then_open_as_long_once_clear() {
        let p = ReactionParams::default();
        let p = ReactionParams {
            t_squeeze_max: 10.0,
            ..p
        };
        let mut r = Reactions::default();
        run(&mut r, &p, 0.8, 0.4, 0.9);
        assert_eq!(r.phase, Phase::Steering, "not yet: t_block = 1 s");
        run(&mut r, &p, 0.8, 0.4, 0.2);
        assert_eq!(r.buttons(), (true, false));
        run(&mut r, &p, 0.8, 0.4, 3.0);
        run(&mut r, &p, 0.0, 0.4, 1.1);
        assert_eq!(
            r.phase,
            Phase::Steering,
            "released t_extra after the push-back"
        );
        run(&mut r, &p, 0.0, 0.4, 10.0);
        assert_eq!(
            r.phase,
            Phase::Steering,
            "still near the walls: stays squeezed"
        );
        run(&mut r, &p, 0.0, 1.5, 1.1);
        assert_eq!(r.buttons(), (false, true));
        let mut pressed = 0.0f64;
        while r.phase == Phase::Opening {
            r.advance(&p, 0.0, 1.5, 0, 0.002);
            pressed += 0.002;
        }
        // Squeezed from 1.0 s to the release: 3.1 s of push-back, then t_extra; "down" was
        // already held for the last 0.1 s of the run that saw the formation clear.
        assert!((pressed + 0.1 - 4.1).abs() < 0.01, "opened for {pressed} s");
    }

    #[test]
    fn the_person_squeezes_for_t_squeeze_max_at_most() {
        let p = ReactionParams::default();
        let mut r = Reactions::default();
        run(&mut r, &p, 0.8, 0.4, 1.0 + p.t_squeeze_max + 0.1);
        assert_eq!(r.phase, Phase::Steering);
        assert!((r.squeezed - p.t_squeeze_max).abs() < 0.01);
    }

    #[test]
    fn the_person_opens_once_the_squeezed_leg_is_done_even_near_obstacles() {
        let p = ReactionParams::default();
        let mut r = Reactions::default();
        run(&mut r, &p, 0.8, 0.4, 2.0);
        run(&mut r, &p, 0.0, 0.4, 2.0);
        assert_eq!(r.phase, Phase::Steering);
        r.advance(&p, 0.0, 0.4, 1, 0.002);
        assert_eq!(r.buttons(), (false, true));
    }

    #[test]
    fn short_bumps_and_forces_along_the_wish_are_not_push_backs() {
        let p = ReactionParams::default();
        let mut r = Reactions::default();
        for _ in 0..10 {
            run(&mut r, &p, 0.8, 0.4, 0.5);
            run(&mut r, &p, 0.0, 0.4, 0.1);
        }
        run(&mut r, &p, -2.0, 0.4, 5.0);
        assert_eq!(r.phase, Phase::Steering);
        let q_d = Vector3::new(-0.08, 0.0, 0.0);
        assert!((opposition(&Vector3::new(0.8, 0.0, 0.0), &q_d) - 0.8).abs() < 1e-12);
        assert!(opposition(&Vector3::new(0.8, 0.0, 0.0), &Vector3::zeros()) == 0.0);
    }
}
