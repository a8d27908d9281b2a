//! What the gear reports: its state in engineering terms and its energy ledger.

use serde::{Deserialize, Serialize};

/// Energy bookkeeping since the start, J.
///
/// The explicit scheme (kick with forces at the step's start positions,
/// damping implicit in the new velocity, then drift) makes every kick's
/// energy exact when each force's work is its impulse times the step's mean
/// velocity (v_old + v_new) / 2; that is how `work_in` and the dissipations
/// are summed. The conservative forces are state functions (strain, gas);
/// against them leapfrog conserves, for linear forces exactly, the shadow
/// energy sum(m v^2 / 2) + U(q) + (h / 2) Q(q) . v (Q = -grad U, h the
/// sub-step), so `kinetic` carries that O(omega h) correction. What is left
/// in `residual` is the nonlinear (bedding-in rope, polytropic gas) part,
/// O(h^2) per step, and jumps when the caller changes its step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyLedger {
    /// Integral of pull . payout_rate (work of the pendant on the gear).
    pub work_in: f64,
    /// Kinetic energy of every moving mass (shadow form, see above).
    pub kinetic: f64,
    /// Strain energy: purchase cables, damper springs and all stroke stops.
    pub strain: f64,
    /// Accumulator gas energy net of the atmosphere.
    pub gas: f64,
    /// Dissipated in the valve orifice and the ram stop damping.
    pub engine_dissipated: f64,
    /// Dissipated in the damper sheaves and the anchor dampers (and their
    /// stops) and in the payouts' stops at battery.
    pub damper_dissipated: f64,
    /// Dissipated by sheave friction.
    pub friction_dissipated: f64,
}

impl EnergyLedger {
    /// work_in - (kinetic + strain + gas + all dissipation), J.
    pub fn residual(&self) -> f64 {
        self.work_in
            - (self.kinetic
                + self.strain
                + self.gas
                + self.engine_dissipated
                + self.damper_dissipated
                + self.friction_dissipated)
    }
}

/// The gear's state in engineering terms.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GearReport {
    /// Ram (crosshead) stroke from its battery position, m.
    pub ram_stroke: f64,
    /// Ram stroke rate, m/s.
    pub ram_velocity: f64,
    /// Engine (cylinder) pressure: accumulator plus valve drop, absolute, Pa.
    pub engine_pressure: f64,
    /// Accumulator gas pressure, absolute, Pa.
    pub accumulator_pressure: f64,
    /// Valve flow area at the current stroke, m^2.
    pub valve_area: f64,
    /// Purchase cable tension at each deck sheave, N.
    pub purchase_tension: [f64; 2],
    /// Damper sheave stroke per side, m (slightly negative at rest: stop penalty).
    pub sheave_damper_stroke: [f64; 2],
    /// Anchor damper stroke per side, m.
    pub anchor_damper_stroke: [f64; 2],
    pub energy: EnergyLedger,
}
