//! The one place aerospace body axes meet tailhook's z-up body frame.
//!
//! Aerodynamic data are published in aerospace body axes: x forward, y right,
//! z down (forces X, Y, Z, moments L, M, N, rates p, q, r; seed eq. 7).
//! tailhook's body frame is x forward, y left, z up (docs/design.md section 3). The
//! two differ by a half turn about x: (x, y, z)_aero = (x, -y, -z)_zup, for
//! vectors and, since the map is a proper rotation, for moments and rates too.

use nalgebra::Vector3;

/// A vector (force, moment, velocity, rate) from aerospace body axes to the z-up body frame.
pub fn aero_to_body(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, -v.z)
}

/// A vector from the z-up body frame to aerospace body axes (the same half turn).
pub fn body_to_aero(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, -v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_downward_aero_z_is_down_in_the_z_up_frame() {
        // Lift acts along aerospace -Z (up): it must be +z in the z-up frame.
        assert_eq!(aero_to_body(Vector3::new(0.0, 0.0, -1.0)), Vector3::new(0.0, 0.0, 1.0));
        // A right wing (aero +y) is body -y (y points left).
        assert_eq!(aero_to_body(Vector3::new(0.0, 1.0, 0.0)), Vector3::new(0.0, -1.0, 0.0));
    }

    #[test]
    fn round_trip_is_identity() {
        let v = Vector3::new(1.0, -2.0, 3.0);
        assert_eq!(body_to_aero(aero_to_body(v)), v);
    }
}
