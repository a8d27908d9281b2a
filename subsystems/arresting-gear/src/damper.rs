//! The damper sheave installations and the cable anchor dampers: each a
//! pre-loaded spring-damper on a moving mass with a stroke range [0, stroke].
//!
//! Resisting force on the stroke s (positive resists s growing), N:
//! R(s, sdot) = F0 + k s + c sdot inside the range; the pre-loaded spring
//! rests against its extended stop at s = 0, modelled as a penalty spring
//! k_stop (s < 0) so it does not move until the load exceeds F0; the
//! bottoming stop at s = stroke is a penalty k_stop (s - stroke) too. Both
//! stops add a viscous c_stop while penetrated so they do not ring.
//! Potential energy (pre-load spring plus stop springs) is a state function,
//! [`SpringDamper::potential`], so the energy ledger stays closed.

use serde::{Deserialize, Serialize};

/// One spring-damper's parameters, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpringDamper {
    /// Moving mass (piston, sheave or crosshead of the damper), kg.
    pub mass: f64,
    /// Usable stroke, m.
    pub stroke: f64,
    /// Spring pre-load at s = 0, N.
    pub preload: f64,
    /// Spring rate over the stroke, N/m.
    pub stiffness: f64,
    /// Viscous damping over the stroke, N s/m.
    pub damping: f64,
    /// Penalty stiffness of both stroke stops, N/m.
    pub stop_stiffness: f64,
    /// Viscous damping while a stop is penetrated, N s/m.
    pub stop_damping: f64,
}

impl SpringDamper {
    /// Damper sheave default [E] (no public MK7-3 figures): a 300 kg moving
    /// sheave with 1.2 m stroke, 20 kN pre-load and 50 kN/m spring that takes
    /// up pendant slack; its 1e5 N s/m damper carries about 0.5 MN at the
    /// 5 m/s stroke rates of the first tens of ms, which is what softens the
    /// tension spike; it bottoms once the arrest tension builds.
    pub fn sheave_default() -> Self {
        Self {
            mass: 300.0,
            stroke: 1.2,
            preload: 20e3,
            stiffness: 5e4,
            damping: 1e5,
            stop_stiffness: 2e7,
            stop_damping: 4e4,
        }
    }

    /// Cable anchor damper default [E]: 100 kg, 0.6 m stroke, 45 kN pre-load
    /// (below the arrest tension, so it strokes at engagement and takes up
    /// slack on the return), 1e5 N/m, 5e4 N s/m.
    pub fn anchor_default() -> Self {
        Self {
            mass: 100.0,
            stroke: 0.6,
            preload: 45e3,
            stiffness: 1e5,
            damping: 5e4,
            stop_stiffness: 2e7,
            stop_damping: 4e4,
        }
    }

    /// Conservative resisting force R_k(s), N (pre-load spring and stop springs).
    pub fn spring_force(&self, s: f64) -> f64 {
        let mut f = self.preload + self.stiffness * s;
        if s < 0.0 {
            f += self.stop_stiffness * s;
        } else if s > self.stroke {
            f += self.stop_stiffness * (s - self.stroke);
        }
        f
    }

    /// Tangent of `spring_force` at stroke s, N/m.
    pub fn stiffness_at(&self, s: f64) -> f64 {
        self.stiffness + if s < 0.0 || s > self.stroke { self.stop_stiffness } else { 0.0 }
    }

    /// Potential energy of `spring_force`, J, zero at s = 0.
    pub fn potential(&self, s: f64) -> f64 {
        let mut u = self.preload * s + 0.5 * self.stiffness * s * s;
        if s < 0.0 {
            u += 0.5 * self.stop_stiffness * s * s;
        } else if s > self.stroke {
            let o = s - self.stroke;
            u += 0.5 * self.stop_stiffness * o * o;
        }
        u
    }

    /// Viscous coefficient at stroke s, N s/m (damper plus stop damping when penetrated).
    pub fn viscous(&self, s: f64) -> f64 {
        if s < 0.0 || s > self.stroke { self.damping + self.stop_damping } else { self.damping }
    }

    /// Stroke at rest with no cable load: against the extended stop, m.
    pub fn rest_stroke(&self) -> f64 {
        -self.preload / (self.stiffness + self.stop_stiffness)
    }

    /// Largest stiffness the mass can feel from this damper alone, N/m.
    pub fn max_stiffness(&self) -> f64 {
        self.stiffness + self.stop_stiffness
    }

    pub(crate) fn validate(&self, name: &str) -> Result<(), String> {
        crate::params::positive(&format!("{name}.mass"), self.mass, "kg")?;
        crate::params::positive(&format!("{name}.stroke"), self.stroke, "m")?;
        crate::params::non_negative(&format!("{name}.preload"), self.preload, "N")?;
        crate::params::non_negative(&format!("{name}.stiffness"), self.stiffness, "N/m")?;
        crate::params::non_negative(&format!("{name}.damping"), self.damping, "N s/m")?;
        crate::params::positive(&format!("{name}.stop_stiffness"), self.stop_stiffness, "N/m")?;
        crate::params::non_negative(&format!("{name}.stop_damping"), self.stop_damping, "N s/m")
    }
}
