//! The loads tire-fe hands over at a macro step's end: the means over the
//! step's sub-steps (impulse over step), as cable-fe and hook-fe hand over
//! theirs.
//!
//! Why not the state at the step's end: the tread meets the deck node by
//! node, and each node's arrival is a penalty impact a few sub-steps long
//! (1.3-1.5 kHz of element passing at 60 m/s on the nose tire's 40
//! elements around). Sampled at the step's end and held by the gear for the
//! next step, such a spike is caught or missed at random, so the unsprung
//! mass received a load that swung by +-40 kN from one 1 ms sample to the
//! next at a 100 kN mean, and the momentum the tire gave the gear was not
//! the momentum the deck gave the tire. The mean over the sub-steps is that
//! momentum exactly: central difference applies the force at t_i over the
//! half steps around it, so the sum of `F(t_i) h` over i = 1..n counts
//! every sub-step's force once, in the step that ends after it.

use crate::model::Evaluation;
use nalgebra::Vector3;

/// Running sums of one macro step's loads, N.s and N.m.s.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepMean {
    rim_force: Vector3<f64>,
    rim_moment: Vector3<f64>,
    contact_force: Vector3<f64>,
    duration: f64,
}

/// The mean loads of a step, N and N.m, in D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanLoads {
    /// The tire's force on the rim nodes (bottoming on the flanges included).
    pub rim_force: Vector3<f64>,
    /// Its moment about the wheel centre.
    pub rim_moment: Vector3<f64>,
    /// The deck's force on the tread.
    pub contact_force: Vector3<f64>,
}

impl MeanLoads {
    /// The loads of one evaluation: the instant at initialization, when no
    /// step has been taken.
    pub fn of(e: &Evaluation) -> Self {
        Self { rim_force: e.rim_force, rim_moment: e.rim_moment, contact_force: e.contact_force }
    }
}

impl StepMean {
    /// Adds the forces of the sub-step `dt` (s) that ends at the evaluation `e`.
    pub fn add(&mut self, e: &Evaluation, dt: f64) {
        self.rim_force += e.rim_force * dt;
        self.rim_moment += e.rim_moment * dt;
        self.contact_force += e.contact_force * dt;
        self.duration += dt;
    }

    /// The means; `None` before any sub-step.
    pub fn mean(&self) -> Option<MeanLoads> {
        (self.duration > 0.0).then(|| {
            let s = 1.0 / self.duration;
            MeanLoads {
                rim_force: self.rim_force * s,
                rim_moment: self.rim_moment * s,
                contact_force: self.contact_force * s,
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two sub-steps of unequal length weigh their forces by their lengths.
    #[test]
    fn the_mean_weighs_each_sub_step_by_its_length() {
        let mut m = StepMean::default();
        assert!(m.mean().is_none());
        let mut e = Evaluation { rim_force: Vector3::new(0.0, 0.0, 100.0), ..Default::default() };
        m.add(&e, 1e-5);
        e.rim_force.z = 400.0;
        e.contact_force.z = -30.0;
        m.add(&e, 3e-5);
        let mean = m.mean().unwrap();
        assert!((mean.rim_force.z - 325.0).abs() < 1e-9, "{}", mean.rim_force.z);
        assert!((mean.contact_force.z + 22.5).abs() < 1e-9);
    }
}
