//! Tangential tire forces from slip: a simplified magic formula (Pacejka, peak
//! value D = mu F_z, no shift or curvature terms) limited by a friction
//! ellipse.
//!
//! - Slip ratio `kappa = (omega R_e - v_x) / max(|v_x|, v_floor)`: 0 rolling
//!   freely, -1 a locked wheel moving forward, positive when the tread runs
//!   faster than the ground (driving or spin-up overshoot).
//! - Slip angle `alpha = atan2(v_y, max(|v_x|, v_floor))`, positive when the
//!   contact point slides towards +n_lat (left for a wheel heading +x).
//! - `F_long = mu F_z sin(C_x atan(B_x kappa))` along the heading: it has
//!   the sign of kappa, so it always opposes the tread's sliding.
//! - `F_lat = -mu F_z sin(C_y atan(B_y alpha))` along n_lat: it opposes the
//!   sideways sliding.
//!
//! The floor `v_floor` keeps both slips finite at standstill: below it they
//! become sliding speeds over `v_floor`, so the forces act as a stiff viscous
//! law instead of dividing by zero. The shape factors C must not exceed 2:
//! above it `sin(C atan(.))` changes sign at large slip and the tire would
//! push the way it slides (create energy).
//!
//! Combined slip: the two forces are scaled down together when their
//! resultant exceeds mu F_z (a friction ellipse with equal axes, i.e. a
//! friction circle), so |F_tangential| <= mu F_z always.

use serde::{Deserialize, Serialize};
pub use tailhook_tire_template::slip::{slip_angle, slip_ratio};

/// Magic-formula coefficients and friction coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlipCurves {
    /// Tire-deck friction coefficient mu, 1.
    pub mu: f64,
    /// Longitudinal stiffness factor B_x, 1.
    pub b_x: f64,
    /// Longitudinal shape factor C_x (0 < C_x <= 2), 1.
    pub c_x: f64,
    /// Lateral stiffness factor B_y, 1/rad.
    pub b_y: f64,
    /// Lateral shape factor C_y (0 < C_y <= 2), 1.
    pub c_y: f64,
}

/// Tangential forces on the tire at the contact, N, in the (heading, n_lat) axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialForce {
    /// Along the heading t.
    pub longitudinal: f64,
    /// Along n_lat.
    pub lateral: f64,
    /// d(longitudinal)/d(kappa) at fixed slip angle and load, N.
    pub d_longitudinal_d_kappa: f64,
}

impl SlipCurves {
    /// Forces at normal load `fz` (N, >= 0), slip ratio `kappa` and slip angle `alpha` (rad).
    pub fn forces(&self, fz: f64, kappa: f64, alpha: f64) -> TangentialForce {
        let peak = self.mu * fz.max(0.0);
        let phase_x = self.c_x * (self.b_x * kappa).atan();
        let sx = phase_x.sin();
        let dsx = phase_x.cos() * self.c_x * self.b_x / (1.0 + (self.b_x * kappa).powi(2));
        let sy = (self.c_y * (self.b_y * alpha).atan()).sin();
        let resultant = sx.hypot(sy);
        let (scale, d_scaled_sx) = if resultant > 1.0 {
            // F_long = peak sx / |s|: d/dsx = peak sy^2 / |s|^3.
            (1.0 / resultant, sy * sy / resultant.powi(3))
        } else {
            (1.0, 1.0)
        };
        TangentialForce {
            longitudinal: peak * sx * scale,
            lateral: -peak * sy * scale,
            d_longitudinal_d_kappa: peak * dsx * d_scaled_sx,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CURVES: SlipCurves = SlipCurves { mu: 0.7, b_x: 10.0, c_x: 1.9, b_y: 8.0, c_y: 1.3 };

    #[test]
    fn slips_have_the_documented_signs() {
        // Locked wheel moving forward: kappa = -1; free rolling: 0.
        assert_eq!(slip_ratio(0.0, 0.37, 60.0, 1.0), -1.0);
        assert!(slip_ratio(60.0 / 0.37, 0.37, 60.0, 1.0).abs() < 1e-15);
        // Standstill: the floor keeps it finite.
        assert_eq!(slip_ratio(1.0, 0.5, 0.0, 1.0), 0.5);
        // Sliding left (+y) while heading +x: positive slip angle.
        assert!(slip_angle(3.0, 60.0, 1.0) > 0.0);
    }

    /// Force signs oppose sliding, the resultant never exceeds mu F_z (checked
    /// over a grid, tolerance 1e-12 relative for rounding), and the analytic
    /// slope matches a central difference (step 1e-7, tolerance 1e-5 relative).
    #[test]
    fn forces_oppose_slip_and_respect_the_friction_limit() {
        let fz = 8e4;
        for kappa in [-1.0, -0.3, -0.1, -0.01, 0.0, 0.01, 0.1, 0.5, 1.0] {
            for alpha in [-0.5, -0.1, -0.01, 0.0, 0.02, 0.3] {
                let f = CURVES.forces(fz, kappa, alpha);
                assert!(f.longitudinal * kappa >= 0.0 && f.lateral * alpha <= 0.0, "{kappa} {alpha}: {f:?}");
                assert!(f.longitudinal.hypot(f.lateral) <= 0.7 * fz * (1.0 + 1e-12));
                let e = 1e-7;
                let fd = (CURVES.forces(fz, kappa + e, alpha).longitudinal
                    - CURVES.forces(fz, kappa - e, alpha).longitudinal)
                    / (2.0 * e);
                assert!((f.d_longitudinal_d_kappa - fd).abs() <= 1e-5 * fd.abs().max(1.0), "{kappa} {alpha}");
            }
        }
        // Slip stiffness at the origin: mu F_z B_x C_x.
        let f = CURVES.forces(fz, 0.0, 0.0);
        assert!((f.d_longitudinal_d_kappa - 0.7 * fz * 19.0).abs() < 1e-6);
        assert_eq!(CURVES.forces(0.0, -1.0, 0.2).longitudinal, 0.0);
    }
}
