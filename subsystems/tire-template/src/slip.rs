//! The slips every tire level reports, defined once so the levels read alike.
//!
//! - Slip ratio `kappa = (omega R_e - v_x) / max(|v_x|, v_floor)`: 0 rolling
//!   freely, -1 a locked wheel moving forward, positive when the tread runs
//!   faster than the ground (driving or spin-up overshoot).
//! - Slip angle `alpha = atan2(v_y, max(|v_x|, v_floor))`, positive when the
//!   contact point slides towards +n_lat (left for a wheel heading +x).
//!
//! The floor `v_floor` keeps both finite at standstill.

/// Slip ratio, 1: the tread speed `omega r_e` against the ground speed `v_x`
/// of the contact point (m/s), normalized by `max(|v_x|, v_floor)`.
pub fn slip_ratio(omega: f64, r_e: f64, v_x: f64, v_floor: f64) -> f64 {
    (omega * r_e - v_x) / v_x.abs().max(v_floor)
}

/// Slip angle, rad, from the lateral and longitudinal contact point speeds (m/s).
pub fn slip_angle(v_y: f64, v_x: f64, v_floor: f64) -> f64 {
    v_y.atan2(v_x.abs().max(v_floor))
}
