//! Everything the FMU outputs at a communication point, computed from the plant and the held noise.

use crate::physics::ContactCounts;
use acts_interface::M;
use rapier3d_f64::prelude::Vector;
use serde::{Deserialize, Serialize};

use crate::clearance::Clearance;
use crate::physics::Plant;
use crate::sensors::{Gaussian, NoiseConfig};
use crate::truth::{BodyNoise, BodyState};

/// One noise sample per body, drawn at each communication point and held until the next.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Noise {
    pub payload: BodyNoise,
    pub quads: [BodyNoise; M],
}

impl Noise {
    pub fn sample(g: &mut Gaussian, cfg: &NoiseConfig) -> Self {
        Noise {
            payload: BodyNoise::sample(g, cfg),
            quads: std::array::from_fn(|_| BodyNoise::sample(g, cfg)),
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CableOut {
    /// B_i on the payload and the anchor A_i, F_W, m (the clearance's segment).
    pub b: Vector,
    pub a: Vector,
    pub tension: f64,
    pub tension_peak: f64,
    pub stretch: f64,
    pub slack: bool,
}

/// Where each Real output sits in [`Outputs::reals`] (the FMU's `Model::real_outputs`, read
/// directly by fmi2GetReal): the bodies' blocks (payload, then quadrotors; measured, then truth),
/// then per cable its tension, peak tension and stretch, then the clearances (payload, per
/// quadrotor its own and its cable's, the minimum). `variables.rs` declares each output at its slot.
pub mod slot {
    use acts_interface::M;

    /// One body's block: p (3), q (4), v (3), omega (3), rpy (3).
    pub const BODY: usize = 16;
    pub const P: usize = 0;
    pub const Q: usize = 3;
    pub const V: usize = 7;
    pub const OMEGA: usize = 10;
    pub const RPY: usize = 13;

    /// The first slot of body `body` (0 the payload, 1 + i quadrotor i), measured or `truth`.
    pub const fn body(truth: bool, body: usize) -> usize {
        ((truth as usize) * (M + 1) + body) * BODY
    }

    const CABLES: usize = body(true, M + 1);
    /// Cable i's tension; its peak and stretch follow.
    pub const fn cable(i: usize) -> usize {
        CABLES + 3 * i
    }

    pub const CLEARANCE_PAYLOAD: usize = cable(M);
    pub const fn clearance_quad(i: usize) -> usize {
        CLEARANCE_PAYLOAD + 1 + 2 * i
    }
    pub const fn clearance_cable(i: usize) -> usize {
        clearance_quad(i) + 1
    }
    pub const CLEARANCE_MIN: usize = clearance_quad(M);
    /// How many there are.
    pub const REALS: usize = CLEARANCE_MIN + 1;
}

#[derive(Clone, Debug)]
pub struct Outputs {
    pub payload: BodyState,
    pub payload_truth: BodyState,
    pub quads: [BodyState; M],
    pub quads_truth: [BodyState; M],
    pub cables: [CableOut; M],
    pub clearance: Clearance,
    /// Contacts started so far, in total and by kind.
    pub contacts: ContactCounts,
    /// The Real ones among the above, laid out by [`slot`].
    pub reals: [f64; slot::REALS],
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            payload: BodyState::default(),
            payload_truth: BodyState::default(),
            quads: [BodyState::default(); M],
            quads_truth: [BodyState::default(); M],
            cables: [CableOut::default(); M],
            clearance: Clearance::new(M),
            contacts: ContactCounts::default(),
            reals: [f64::NAN; slot::REALS],
        }
    }
}

impl Outputs {
    /// Recomputes every output from the plant's state and the held noise.
    pub fn update(&mut self, plant: &Plant, noise: &Noise) -> Result<(), String> {
        let payload = plant.payload().ok_or("payload body missing")?;
        self.payload_truth = BodyState::of(payload);
        self.payload = self.payload_truth.measured(&noise.payload);
        for i in 0..M {
            let q = plant.quad(i).ok_or("quadrotor body missing")?;
            let truth = BodyState::of(q);
            let (Some(t), Some(o), Some(n)) = (
                self.quads_truth.get_mut(i),
                self.quads.get_mut(i),
                noise.quads.get(i),
            ) else {
                continue;
            };
            *t = truth;
            *o = truth.measured(n);
            let c = plant.cable(i).ok_or("cable missing")?;
            if let Some(out) = self.cables.get_mut(i) {
                *out = CableOut {
                    b: c.b,
                    a: c.a,
                    tension: c.tension,
                    tension_peak: c.tension_peak,
                    stretch: c.stretch,
                    slack: c.slack,
                };
            }
        }
        let cables = &self.cables;
        self.clearance
            .update_with(plant, |i| cables.get(i).map(|c| (c.b, c.a)));
        self.contacts = plant.state.contacts;
        self.pack();
        Ok(())
    }

    /// Copies the Real outputs into [`Outputs::reals`].
    fn pack(&mut self) {
        let r = &mut self.reals;
        let bodies = [
            (false, &self.payload, &self.quads),
            (true, &self.payload_truth, &self.quads_truth),
        ];
        for (truth, payload, quads) in bodies {
            // The payload's angular velocity in F_W, the quadrotors' in their body frames.
            payload.write(r, slot::body(truth, 0), false);
            for (i, q) in quads.iter().enumerate() {
                q.write(r, slot::body(truth, 1 + i), true);
            }
        }
        for (i, c) in self.cables.iter().enumerate() {
            let at = slot::cable(i);
            put(r, at, &[c.tension, c.tension_peak, c.stretch]);
        }
        let c = &self.clearance;
        put(r, slot::CLEARANCE_PAYLOAD, &[c.payload]);
        for (i, (q, cable)) in c.quads.iter().zip(&c.cables).enumerate() {
            put(r, slot::clearance_quad(i), &[*q, *cable]);
        }
        put(r, slot::CLEARANCE_MIN, &[c.min]);
    }
}

/// `values` into `reals` from slot `at` on (as much as fits).
fn put(reals: &mut [f64], at: usize, values: &[f64]) {
    if let Some(dst) = reals.get_mut(at..) {
        dst.iter_mut().zip(values).for_each(|(d, v)| *d = *v);
    }
}

impl BodyState {
    /// This body's block of [`Outputs::reals`] from slot `at` (see [`slot::BODY`]), with the
    /// angular velocity in the body frame if `body_rates`, else in F_W.
    fn write(&self, reals: &mut [f64], at: usize, body_rates: bool) {
        let omega = if body_rates {
            &self.omega_body
        } else {
            &self.omega
        };
        put(reals, at + slot::P, &self.p);
        put(reals, at + slot::Q, &self.q);
        put(reals, at + slot::V, &self.v);
        put(reals, at + slot::OMEGA, omega);
        put(reals, at + slot::RPY, &self.rpy);
    }
}
