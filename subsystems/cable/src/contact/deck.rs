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
        // Zipped, so that the sweep over every node (most of them clear of
        // the deck) costs no bounds checks; a clear node's stick spring is
        // reset without first comparing it.
        let nodes = rope.x.iter().zip(&rope.v).zip(&rope.inv_mass).zip(&rope.mass);
        for ((((x, v), w), m), (f, state)) in nodes.zip(rope.force.iter_mut().zip(self.state.iter_mut())) {
            if x.z >= limit || *w == 0.0 {
                *state = TangentialState::default();
                continue;
            }
            let point = ContactPoint { gap: x.z - limit, normal: Vector3::z_axis(), relative_velocity: *v, mass: *m };
            let c = self.law.evaluate(&point, dt, state);
            *f += c.force;
            dissipated += -c.viscous * v.z * dt + c.friction_work;
            self.elastic_energy += c.elastic_energy;
            self.normal_force += c.normal;
        }
        dissipated
    }
}
