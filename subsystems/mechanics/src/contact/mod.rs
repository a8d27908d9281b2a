//! The penalty contact law of seed eq. 2-6 at one slave point.
//!
//! F = f_s n + f_c (eq. 2): the normal force f_s = f_se + f_sv is the elastic
//! force of eq. 3 with the contact-thickness factor plus the viscous force of
//! eq. 4 ([`normal`]); the tangential force f_c is the stick spring of eq. 5
//! capped by Coulomb friction, |f_c| <= mu |f_s| (eq. 2, 6; [`tangential`]).
//!
//! The geometry (closest point, normal, gap) is the unit's: this module
//! takes the gap, the normal and the relative velocity at the contact point
//! and returns the force on the slave (the master gets its opposite, and the
//! equivalent nodal forces f_1..f_4 of the seed's figure 1 are a unit's
//! distribution of it over the master segment).
//!
//! Eq. 2 sums f_se and f_sv with no cut-off, so near separation the damper
//! pulls; [`PenaltyContact::tension_cutoff`] clamps f_s at zero instead
//! (no adhesion). The seed form is the default because the restitution
//! calibration of docs/parameters.md assumes it; with the cut-off use
//! [`damping_ratio_for_restitution_with_cutoff`].

pub mod calibration;
pub mod normal;
pub mod tangential;

pub use calibration::{
    damping_ratio_for_restitution, damping_ratio_for_restitution_with_cutoff, penalty_stiffness_from_mass,
    restitution_with_tension_cutoff,
};
pub use normal::NormalLaw;
pub use tangential::{TangentialForce, TangentialState, tangential_stiffness_factor};

use nalgebra::{Unit, Vector3};
use serde::{Deserialize, Serialize};

/// Parameters of the contact law of seed eq. 2-6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PenaltyContact {
    /// Normal law, eq. 3-4.
    pub normal: NormalLaw,
    /// Coulomb friction coefficient mu, 1 (eq. 2, 6).
    pub friction: f64,
    /// Poisson's ratio nu in eq. 5, 1.
    pub poisson_ratio: f64,
    /// Clamp the normal force at zero (no pull from the damper).
    pub tension_cutoff: bool,
}

/// The kinematics of a slave point relative to the master surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Signed gap along the normal, m: negative when penetrating
    /// (penetration delta = -gap).
    pub gap: f64,
    /// Unit normal of the master surface at the contact point, pointing
    /// towards the slave (the direction the normal force pushes it), deck
    /// frame.
    pub normal: Unit<Vector3<f64>>,
    /// Velocity of the slave point relative to the master's material point
    /// under it, deck frame, m/s, at the time of the gap: under the central
    /// difference the prediction of v_n
    /// ([`crate::central_difference::CentralDifference::centred_velocity`]
    /// with the previous loads), not the lagged half-step velocity. Its
    /// tangential part times dt advances the stick spring.
    pub relative_velocity: Vector3<f64>,
    /// Mass m in eq. 4's damping, kg: the slave node's mass, or the reduced
    /// mass m_s m_m / (m_s + m_m) when both sides move.
    pub mass: f64,
}

/// The contact force on the slave and its parts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    /// Total force on the slave, deck frame, N (the master gets -force).
    pub force: Vector3<f64>,
    /// Normal force f_s, N (positive pushing the slave out).
    pub normal: f64,
    /// Elastic part f_se, N.
    pub elastic: f64,
    /// Viscous part f_sv, N (as applied, after any cut-off).
    pub viscous: f64,
    /// Tangential (friction) force f_c, deck frame, N.
    pub tangential: Vector3<f64>,
    /// Whether the tangential force is on the Coulomb cap.
    pub sliding: bool,
    /// Energy dissipated by sliding over this update, J.
    pub friction_work: f64,
    /// Elastic energy stored (normal penalty and stick spring), J.
    pub elastic_energy: f64,
}

impl PenaltyContact {
    /// `Err` naming the first non-physical parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.normal.validate()?;
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(format!("contact friction = {}: expected mu >= 0", self.friction));
        }
        if !(self.poisson_ratio > -1.0 && self.poisson_ratio < 0.5) {
            return Err(format!("contact poisson_ratio = {}: expected -1 < nu < 0.5", self.poisson_ratio));
        }
        Ok(())
    }

    /// Stick-spring stiffness of eq. 5 at penetration `delta` (m), N/m.
    pub fn tangential_stiffness(&self, delta: f64) -> f64 {
        tangential_stiffness_factor(self.poisson_ratio) * self.normal.secant_stiffness(delta)
    }

    /// The stiffest spring of the law up to penetration `delta_max` (m), N/m:
    /// the larger of the normal tangent stiffness and the stick spring, for a
    /// unit's stable-step estimate ([`crate::central_difference::spring_step`]).
    pub fn max_stiffness(&self, delta_max: f64) -> f64 {
        // Both springs are monotonic in delta, so their extremes are at 0 or
        // at delta_max.
        let n = &self.normal;
        let normal = n.stiffness.max(n.tangent_stiffness(delta_max));
        let stick = tangential_stiffness_factor(self.poisson_ratio) * n.stiffness.max(n.secant_stiffness(delta_max));
        normal.max(stick)
    }

    /// The force on the slave at `point`, advancing the stick spring in
    /// `state` by the relative tangential displacement over `dt` seconds.
    /// An open contact (gap >= 0) gives no force and resets the spring.
    pub fn evaluate(&self, point: &ContactPoint, dt: f64, state: &mut TangentialState) -> ContactForce {
        let delta = -point.gap;
        if delta.is_nan() || delta <= 0.0 {
            *state = TangentialState::default();
            return ContactForce::default();
        }
        let n = point.normal;
        let v_n = n.dot(&point.relative_velocity);
        let elastic = self.normal.elastic_force(delta);
        let mut viscous = -self.normal.damping(delta, point.mass) * v_n;
        if self.tension_cutoff && elastic + viscous < 0.0 {
            viscous = -elastic;
        }
        let f_s = elastic + viscous;
        let v_t = point.relative_velocity - n.as_ref() * v_n;
        let k_t = self.tangential_stiffness(delta);
        let t = state.update(&n, &(v_t * dt), k_t, self.friction * f_s.abs());
        ContactForce {
            force: n.as_ref() * f_s + t.force,
            normal: f_s,
            elastic,
            viscous,
            tangential: t.force,
            sliding: state.sliding,
            friction_work: t.friction_work,
            elastic_energy: self.normal.elastic_energy(delta) + state.energy(k_t),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> PenaltyContact {
        PenaltyContact {
            normal: NormalLaw { stiffness: 1e6, thickness: 1e-3, thickness_factor: 2.0, damping_ratio: 0.1 },
            friction: 0.3,
            poisson_ratio: 0.3,
            tension_cutoff: false,
        }
    }

    /// One evaluation against eq. 2-5 by hand: penetration 0.5 mm (k_N =
    /// 1.25e6 N/m), approaching at 1 m/s, sliding at 2 m/s over 1e-3 s.
    #[test]
    fn one_evaluation_by_hand() {
        let c = law();
        let p = ContactPoint {
            gap: -5e-4,
            normal: Vector3::z_axis(),
            relative_velocity: Vector3::new(2.0, 0.0, -1.0),
            mass: 4.0,
        };
        let mut s = TangentialState::default();
        let f = c.evaluate(&p, 1e-3, &mut s);
        let k_n: f64 = (1.0 + 0.25) * 1e6;
        let f_s = k_n * 5e-4 + 2.0 * 0.1 * (k_n * 4.0).sqrt();
        assert!((f.elastic - k_n * 5e-4).abs() < 1e-9 && (f.normal - f_s).abs() < 1e-9);
        // Trial stick force k_t * 2 mm = 1.96 * 1.25e6 * 2e-3 = 4904 N > mu f_s: slides.
        assert!(f.sliding && (f.tangential.x + 0.3 * f_s).abs() < 1e-9 && f.tangential.y == 0.0);
        assert!((f.force.z - f_s).abs() < 1e-9);
        // Leaving the contact resets the spring.
        let open = c.evaluate(&ContactPoint { gap: 1e-6, ..p }, 1e-3, &mut s);
        assert_eq!(open.force, Vector3::zeros());
        assert_eq!(s, TangentialState::default());
    }

    #[test]
    fn validation_and_step_stiffness() {
        assert!(law().validate().is_ok());
        let mut bad = law();
        bad.normal.thickness_factor = 0.5;
        assert!(bad.validate().unwrap_err().contains("thickness_factor"));
        bad = law();
        bad.friction = -0.1;
        assert!(bad.validate().unwrap_err().contains("friction"));
        // Up to 2 mm: the normal tangent is k (3 eps - 2) = 4e6 N/m beyond
        // H_cont; the stick spring is 1.96 times the secant at 2 mm.
        let c = law();
        let stick = tangential_stiffness_factor(0.3) * c.normal.secant_stiffness(2e-3);
        assert_eq!(c.max_stiffness(2e-3), stick.max(4e6));
    }
}
