//! The joint part: node 0 of the mesh, at the pivot, turning on revolute
//! joint 1 (axis u1 = -body y, pitch theta) and joint 2 (axis u2 = hook z,
//! lateral yaw psi) as in [`crate::kinematics`].
//!
//! Node 0's position is the pivot's and its angular velocity is constrained
//! to omega_0 = omega_b + u1 theta_dot + u2 psi_dot; with its isotropic
//! lumped inertia I_0 and the moment M_0 the elements put on it, the joint
//! accelerations follow from projecting I_0 alpha_0 = M_0 + M_joint on the
//! free axes (u1 and u2 are orthogonal, and M_joint has no component along
//! them except the joint torques Q_i of the stops and the lateral
//! spring-damper):
//!
//! theta_dd = (u1 . M_0 + Q_1) / I_0 - u1 . b,   psi_dd likewise with u2,
//!
//! b = alpha_b + theta_dot (omega_b x u1) + psi_dot ((omega_b + u1 theta_dot) x u2).
//!
//! I_0 is small (the first element's rotary inertia), so the joint dampers
//! (c h / I_0 up to 10 at the beam's step) are integrated backward
//! (implicit Euler) in the half-step rate update: stable at any step,
//! dissipative, and never reversing the rate (a centred update would, for
//! c h / I_0 > 2). The stop and lateral springs set their own step limit,
//! 2 sqrt(I_0 / k), which the unit includes in its stable step.
//!
//! The reaction: M_joint = I_0 alpha_0 - M_0 and F_joint = m_0 (a_P - g) -
//! F_0 act on node 0 from the fuselage; the fuselage gets their opposite.

use nalgebra::Vector3;

/// One joint coordinate's spring torque (N.m), damping coefficient
/// (N.m.s/rad) and spring energy (J) at angle `x` (rad): a penalty stop
/// outside [lo, hi] plus a centring spring-damper (`k`, `c`) about 0.
pub fn joint_torque(
    x: f64,
    lo: f64,
    hi: f64,
    stop_stiffness: f64,
    stop_damping: f64,
    k: f64,
    c: f64,
) -> (f64, f64, f64) {
    let over = if x < lo {
        x - lo
    } else if x > hi {
        x - hi
    } else {
        0.0
    };
    let damping = if over != 0.0 { stop_damping } else { 0.0 } + c;
    (-stop_stiffness * over - k * x, damping, 0.5 * stop_stiffness * over * over + 0.5 * k * x * x)
}

/// The half-step rate update of one joint: rate at t_{n+1/2} from the rate at
/// t_{n-1/2}, the acceleration without damping `acc` (rad/s^2), the damping
/// per inertia `c_over_i` (1/s) taken at the new rate, over `h` seconds.
pub fn advance_rate(rate: f64, acc: f64, c_over_i: f64, h: f64) -> f64 {
    (rate + h * acc) / (1.0 + h * c_over_i)
}

/// The bias term b of the joint equations, rad/s^2.
pub fn bias(
    alpha_b: &Vector3<f64>,
    omega_b: &Vector3<f64>,
    u1: &Vector3<f64>,
    u2: &Vector3<f64>,
    theta_rate: f64,
    psi_rate: f64,
) -> Vector3<f64> {
    alpha_b + omega_b.cross(u1) * theta_rate + (omega_b + u1 * theta_rate).cross(u2) * psi_rate
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The implicit update of a damped free joint decays like exp(-c t / I)
    /// (to first order in c h / I) and never changes sign, even at
    /// c h / I = 10, where an explicit update would diverge.
    #[test]
    fn stiff_damping_decays_without_overshoot() {
        let (c_over_i, h) = (1e5, 1e-4);
        let mut rate = 1.0;
        for _ in 0..5 {
            let next = advance_rate(rate, 0.0, c_over_i, h);
            assert!(next.abs() < rate.abs() && next * rate >= -1e-12 * rate.abs(), "{rate} -> {next}");
            rate = next;
        }
        // Mild damping: exp(-0.01) to (c h / I)^2 / 2 = 5e-5.
        let r = advance_rate(1.0, 0.0, 100.0, 1e-4);
        assert!((r - (-0.01f64).exp()).abs() < 6e-5, "{r}");
    }

    #[test]
    fn stop_engages_outside_the_range_only() {
        let (t, c, e) = joint_torque(0.5, 0.0, 1.0, 1e6, 2e3, 0.0, 0.0);
        assert_eq!((t, c, e), (0.0, 0.0, 0.0));
        let (t, c, e) = joint_torque(1.01, 0.0, 1.0, 1e6, 2e3, 0.0, 0.0);
        assert!((t + 1e4).abs() < 1e-6 && c == 2e3 && (e - 50.0).abs() < 1e-6);
    }
}
