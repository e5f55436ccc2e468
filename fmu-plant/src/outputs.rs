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
        Ok(())
    }
}
