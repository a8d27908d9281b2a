//! The block and tackle between a deck sheave and the engine, its sheave
//! friction and the inertia it reflects.
//!
//! Kinematics (rigid cable): one purchase cable path releases 2 d (damper
//! sheave stroke d, the cable wraps it), N x (the N parts between the
//! engine's blocks shorten by the ram stroke x) and a (anchor damper at the
//! dead end). Its stretch is e = u - 2 d - N x - a, u the payout past the deck
//! sheave; for both cables rigid, x = (u_0 + u_1) / (2 N), and frictionless
//! the ram feels N (T_0 + T_1) (virtual work).
//!
//! Friction: a sheave turns with the cable, so the cable does not slide on
//! its groove; the loss is at the pin. Its friction torque mu (2 T) r_pin
//! (half wrap, pin load 2 T) costs a tension step mu 2 T r_pin / R, so a
//! sheave passes T eta with eta = 1 - 2 mu r_pin / R (0.995 for mu = 0.2
//! [S], r_pin / R = 0.0125 [E]). (A capstan law exp(-mu pi) on a
//! non-turning groove would lose 47 % per sheave: that is the slip limit,
//! not the running loss.) Going out (payout) the tension falls by eta per
//! sheave from the deck sheave inward, coming back it rises by 1 / eta: the
//! force a moving member feels is its kinematic factor times a coefficient
//! c(direction), each member's direction taken from its own velocity so the
//! friction power (g - c) T v is never negative. With k_d sheaves before the
//! damper sheave, n lead sheaves before the engine and N parts:
//! - damper sheave: c = eta^k_d (1 + eta) (kinematic factor 2);
//! - crosshead: c = eta^n (1 - eta^N) / (1 - eta) (factor N);
//! - anchor: c = eta^(n + N - 1) (factor 1);
//!
//! and eta -> 1 / eta in the return direction. Static (0.3) friction and
//! stick are not modelled.
//!
//! Inertia: the lead run (lead_length) and the lead sheaves move at the
//! payout speed; they are the payout coordinate's mass. In the blocks part j
//! (from the dead end) moves at about (j - 1/2) xdot and the sheave between
//! parts j and j + 1 turns at j xdot, so they reflect onto the crosshead
//! mu l_b sum (j - 1/2)^2 + m_s sum j^2 = mu l_b (N^3 / 3 - N / 12)
//! + m_s (N - 1) N (2 N - 1) / 6 per cable.

use crate::params::ArrestingGearParams;
use serde::{Deserialize, Serialize};

/// Friction force coefficients of one member, for payout and return motion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Coefficient {
    /// Kinematic factor g (frictionless force per unit tension), 1.
    pub kinematic: f64,
    /// Force per unit deck-side tension moving in the payout direction (v >= 0), 1.
    pub payout: f64,
    /// Force per unit deck-side tension moving in the return direction, 1.
    pub retract: f64,
}

impl Coefficient {
    /// Coefficient for velocity `v` (payout when v >= 0).
    pub fn at(&self, v: f64) -> f64 {
        if v >= 0.0 { self.payout } else { self.retract }
    }

    /// Largest coefficient, for the stability bound.
    pub fn max(&self) -> f64 {
        self.payout.max(self.retract).max(self.kinematic)
    }
}

/// The reeving of one purchase cable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reeving {
    /// Reeving ratio N, 1.
    pub ratio: f64,
    /// Sheave efficiency eta, 1.
    pub sheave_efficiency: f64,
    pub damper_sheave: Coefficient,
    pub crosshead: Coefficient,
    pub anchor: Coefficient,
    /// Payout coordinate mass per side, kg.
    pub payout_mass: f64,
    /// Crosshead mass including the reeving's reflected inertia (both cables), kg.
    pub crosshead_mass: f64,
    /// Loaded purchase cable length, m: lead run plus N parts.
    pub cable_length: f64,
}

/// sum_{j=0}^{n-1} q^j.
fn geometric(q: f64, n: u32) -> f64 {
    (0..n).map(|j| q.powi(j as i32)).sum()
}

impl Reeving {
    pub fn new(p: &ArrestingGearParams) -> Self {
        let eta = 1.0 - 2.0 * p.sheave_friction * p.sheave_pin_ratio;
        let n = p.reeving_ratio;
        let nf = f64::from(n);
        let kd = p.damper_sheave_position as i32;
        let nl = p.lead_sheaves as i32;
        let coef = |g: f64, f: &dyn Fn(f64) -> f64| Coefficient { kinematic: g, payout: f(eta), retract: f(1.0 / eta) };
        let damper_sheave = coef(2.0, &|e| e.powi(kd) * (1.0 + e));
        let crosshead = coef(nf, &|e| e.powi(nl) * geometric(e, n));
        let anchor = coef(1.0, &|e| e.powi(nl + n as i32 - 1));
        let mu = p.cable_mass_per_length;
        let ms = p.sheave_equivalent_mass;
        let payout_mass = mu * p.lead_length + f64::from(p.lead_sheaves) * ms;
        let per_cable =
            mu * p.block_spacing * (nf.powi(3) / 3.0 - nf / 12.0) + ms * (nf - 1.0) * nf * (2.0 * nf - 1.0) / 6.0;
        Self {
            ratio: nf,
            sheave_efficiency: eta,
            damper_sheave,
            crosshead,
            anchor,
            payout_mass,
            crosshead_mass: p.crosshead_mass + 2.0 * per_cable,
            cable_length: p.lead_length + nf * p.block_spacing,
        }
    }
}
