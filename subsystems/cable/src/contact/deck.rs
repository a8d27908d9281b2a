//! Cable-deck contact: every pendant node against the deck plane z = z_d,
//! with the penalty law of seed eq. 2-6 (tailhook-mechanics'
//! `PenaltyContact`), so the cable can slap the deck and rebound (seed
//! fig. 15). The gap is z - r - z_d (r the rope radius); the normal is +z;
//! the deck does not move in the deck frame.

use crate::rope::Rope;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_mechanics::contact::{ContactPoint, PenaltyContact, TangentialState};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DeckContact {
    pub law: PenaltyContact,
    pub height: f64,
    pub radius: f64,
    /// Stick springs, one per node.
    pub state: Vec<TangentialState>,
    /// Elastic energy of the last evaluation, J.
    pub elastic_energy: f64,
    /// Total normal force of the last evaluation, N.
    pub normal_force: f64,
}

impl DeckContact {
    pub fn new(law: PenaltyContact, height: f64, radius: f64, nodes: usize) -> Self {
        Self {
            law,
            height,
            radius,
            state: vec![TangentialState::default(); nodes],
            elastic_energy: 0.0,
            normal_force: 0.0,
        }
    }

    /// Adds the deck's forces to the rope's loads for a step of `dt`;
    /// returns the energy dissipated (viscous and friction) over `dt`, J.
    pub fn apply(&mut self, rope: &mut Rope, dt: f64) -> f64 {
        let mut dissipated = 0.0;
        self.elastic_energy = 0.0;
        self.normal_force = 0.0;
        let limit = self.height + self.radius;
        for i in 0..rope.nodes() {
            if rope.x[i].z >= limit || rope.inv_mass[i] == 0.0 {
                if self.state[i] != TangentialState::default() {
                    self.state[i] = TangentialState::default();
                }
                continue;
            }
            let point = ContactPoint {
                gap: rope.x[i].z - limit,
                normal: Vector3::z_axis(),
                relative_velocity: rope.v[i],
                mass: rope.mass[i],
            };
            let c = self.law.evaluate(&point, dt, &mut self.state[i]);
            rope.force[i] += c.force;
            dissipated += -c.viscous * rope.v[i].z * dt + c.friction_work;
            self.elastic_energy += c.elastic_energy;
            self.normal_force += c.normal;
        }
        dissipated
    }
}
