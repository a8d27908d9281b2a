//! The loads tire-fe hands over at a macro step's end: the means over the
//! step's sub-steps (impulse over step), as cable-fe and hook-fe hand over
//! theirs. The deck's force on the tread is the mean the deck port already
//! books ([`tailhook_deck::DeckReaction`]); this adds the rim's.
//!
//! Why not the state at the step's end: the tread meets the deck node by
//! node, and each node's arrival is a penalty impact a few sub-steps long
//! (1.3-1.5 kHz of element passing at 60 m/s on the nose tire's 40
//! elements around). Sampled at the step's end and held by the gear for the
//! next step, such a spike is caught or missed at random, so the momentum
//! the axle received was not the impulse the tire put on the rim, and it
//! depended on the macro step that sampled it (10 ms means of the rolling
//! nose tire's axle force, 1 ms steps against 0.1 ms: 7.4 % apart; 0.96 %
//! with the means, `tests/step_mean_load.rs`). The mean over the sub-steps
//! is that impulse exactly: central difference applies the force at t_i
//! over the half steps around it, so the sum of `F(t_i) h` over i = 1..n
//! counts every sub-step's force once, in the step that ends after it.

use crate::model::Evaluation;
use nalgebra::Vector3;

/// Running sums of one macro step's rim loads, N.s and N.m.s.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepMean {
    rim_force: Vector3<f64>,
    rim_moment: Vector3<f64>,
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
    /// Adds the rim loads of the sub-step `dt` (s) that ends at the evaluation `e`.
    pub fn add(&mut self, e: &Evaluation, dt: f64) {
        self.rim_force += e.rim_force * dt;
        self.rim_moment += e.rim_moment * dt;
        self.duration += dt;
    }

    /// The means, with the deck's mean force on the tread `contact_force`
    /// (N, D); `None` before any sub-step.
    pub fn mean(&self, contact_force: Vector3<f64>) -> Option<MeanLoads> {
        (self.duration > 0.0).then(|| {
            let s = 1.0 / self.duration;
            MeanLoads { rim_force: self.rim_force * s, rim_moment: self.rim_moment * s, contact_force }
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
        assert!(m.mean(Vector3::zeros()).is_none());
        let mut e = Evaluation { rim_force: Vector3::new(0.0, 0.0, 100.0), ..Default::default() };
        m.add(&e, 1e-5);
        e.rim_force.z = 400.0;
        e.rim_moment.x = -30.0;
        m.add(&e, 3e-5);
        let mean = m.mean(Vector3::zeros()).unwrap();
        assert!((mean.rim_force.z - 325.0).abs() < 1e-9, "{}", mean.rim_force.z);
        assert!((mean.rim_moment.x + 22.5).abs() < 1e-9);
    }
}
