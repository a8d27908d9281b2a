//! Explicit central difference (seed eq. 1, section 3) for 6-DoF nodes with
//! lumped masses, in the half-step velocity form (Belytschko, Liu and Moran,
//! Nonlinear Finite Elements, 2nd ed., box 6.1):
//!
//! ```text
//! v_{n+1/2} = v_{n-1/2} + h_n M^-1 (f_n - alpha M v_n),   h_n = (dt_{n-1} + dt_n) / 2
//! x_{n+1}   = x_n + dt_n v_{n+1/2}
//! q_{n+1}   = exp(dt_n w_{n+1/2}) q_n
//! ```
//!
//! with the rotations advanced through the exponential map of the deck-frame
//! angular velocity (left multiplication: w is a spin in D), exact for a
//! constant spin. The first step has dt_{-1} = 0, which is the usual start
//! v_{1/2} = v_0 + (dt/2) a_0 from velocities given at t_0.
//!
//! Mass-proportional (Rayleigh alpha) damping uses the centred velocity
//! v_n = (v_{n-1/2} + v_{n+1/2}) / 2, which is still explicit because the
//! damping matrix alpha M is diagonal:
//!
//! ```text
//! v_{n+1/2} = ((1 - alpha h/2) v_{n-1/2} + h M^-1 f_n) / (1 + alpha h/2).
//! ```
//!
//! Why centred: with it the scheme is stable for omega dt < 2 whatever the
//! damping (the characteristic polynomial (1 + a) z^2 - (2 - W^2) z + (1 - a),
//! a = alpha dt / 2, W = omega dt, has its roots in the unit disc iff W < 2),
//! while a lagged damping force (alpha M v_{n-1/2}) cuts the limit to
//! (2 / omega)(sqrt(1 + xi^2) - xi) (docs/parameters.md, "Contact and
//! time step"). Damping acts on nodes with finite mass only (an infinite mass
//! is a node the unit drives).
//!
//! Loads f_n are the caller's: element loads at x_n plus contact and
//! external loads. A viscous load that needs v_n should use the prediction of
//! [`CentralDifference::centred_velocity`] rather than the stored (lagged)
//! v_{n-1/2}.

pub mod stable_step;

pub use stable_step::{SAFETY_FACTOR, StepError, beam_step, check_step, spring_step, stable_step};

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::node::{NodalLoad, NodalMass, NodeState};
use crate::rotation::exp_map;

/// The integrator's own state: time, damping, and the previous step (for
/// the half-step velocity update when the step changes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CentralDifference {
    /// Mass-proportional damping coefficient alpha, 1/s (damping ratio
    /// alpha / (2 omega) in a mode of circular frequency omega).
    pub mass_damping: f64,
    /// Current time t_n, s.
    pub time: f64,
    /// The previous step dt_{n-1}, s; 0 before the first step.
    pub previous_step: f64,
}

impl CentralDifference {
    /// An integrator at time `t0` (s) whose node velocities are given at t0.
    pub fn new(t0: f64, mass_damping: f64) -> Self {
        Self { mass_damping, time: t0, previous_step: 0.0 }
    }

    /// One step of `dt` seconds: the nodes go from t_n to t_{n+1} under
    /// `loads` (one per node, deck frame, evaluated at t_n).
    ///
    /// Panics if the three slices differ in length (a programming error in
    /// the caller's assembly, not a run-time condition).
    pub fn step(&mut self, dt: f64, nodes: &mut [NodeState], masses: &[NodalMass], loads: &[NodalLoad]) {
        assert!(nodes.len() == masses.len() && nodes.len() == loads.len(), "nodes, masses and loads differ in length");
        let h = 0.5 * (self.previous_step + dt);
        let a = 0.5 * self.mass_damping * h;
        for ((node, m), f) in nodes.iter_mut().zip(masses).zip(loads) {
            node.velocity = advance(node.velocity, f.force, m.mass, h, a);
            node.angular_velocity = advance(node.angular_velocity, f.moment, m.rotary_inertia, h, a);
            node.position += node.velocity * dt;
            node.orientation = exp_map(&(node.angular_velocity * dt)) * node.orientation;
        }
        self.previous_step = dt;
        self.time += dt;
    }

    /// Estimates of the velocity and angular velocity at t_n (deck frame):
    /// v_{n-1/2} + (dt_{n-1} / 2) a, with a = load / mass (damping not
    /// included).
    ///
    /// - With the loads at t_n, it is the centred velocity, for output and
    ///   energy accounting.
    /// - With the previous step's loads, before those at t_n are known, it is
    ///   a second-order prediction of v_n: what a viscous force at t_n (the
    ///   contact damper of seed eq. 4) should use. The lagged v_{n-1/2}
    ///   makes the damper act half a step late: a contact calibrated for
    ///   e = 0.5 and resolved in about 10 steps rebounds at 0.54 with it,
    ///   0.49 with the prediction (tests/contact.rs).
    pub fn centred_velocity(&self, node: &NodeState, mass: &NodalMass, load: &NodalLoad) -> [Vector3<f64>; 2] {
        let k = 0.5 * self.previous_step;
        [node.velocity + load.force * (k / mass.mass), node.angular_velocity + load.moment * (k / mass.rotary_inertia)]
    }
}

fn advance(v: Vector3<f64>, f: Vector3<f64>, m: f64, h: f64, a: f64) -> Vector3<f64> {
    if m.is_infinite() { v } else { (v * (1.0 - a) + f * (h / m)) / (1.0 + a) }
}

/// Kinetic energy of the nodes with the stored velocities, J (at the half
/// step under the central difference; nodes of infinite mass are skipped).
pub fn kinetic_energy(nodes: &[NodeState], masses: &[NodalMass]) -> f64 {
    nodes
        .iter()
        .zip(masses)
        .map(|(n, m)| {
            let t = if m.mass.is_finite() { m.mass * n.velocity.norm_squared() } else { 0.0 };
            let r =
                if m.rotary_inertia.is_finite() { m.rotary_inertia * n.angular_velocity.norm_squared() } else { 0.0 };
            0.5 * (t + r)
        })
        .sum()
}

#[cfg(test)]
mod tests;
