//! The loaded outer profile in the wheel plane, for the cable unit's
//! tire-cable contact: the tread's mid-plane ring as a closed polyline of
//! [`PROFILE_POINTS`] points at fixed polar angles in the axle frame (which
//! does not spin), so a consumer reads the same angles every step.
//!
//! Point k (1-based) is at angle `alpha_k = 2 pi (k - 1) / N` from the axle
//! frame's +x towards its -z (forward, then down: k = N/4 + 1 is the lowest
//! point of an unloaded tire), at the radius where the deformed ring crosses
//! that angle (linear between the two ring nodes that bracket it).

use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::TAU;

/// Points of the profile polyline (10 degrees apart).
pub const PROFILE_POINTS: usize = 36;

/// Profile (x, z) in the axle frame, m, from the mid-plane ring nodes
/// `rings` (one or two rings, averaged) at positions `x`; `polar` is a
/// working list the caller keeps, so that a step allocates nothing.
pub fn profile(
    rings: &[Vec<usize>],
    x: &[Vector3<f64>],
    centre: &Vector3<f64>,
    q: &UnitQuaternion<f64>,
    polar: &mut Vec<(f64, f64)>,
) -> [(f64, f64); PROFILE_POINTS] {
    let n = rings[0].len();
    // (angle from +x towards -z, radius) of each ring node in the axle
    // frame, after a slot for the closing point before 0.
    polar.clear();
    polar.push((0.0, 0.0));
    polar.extend((0..n).map(|i| {
        let p = rings.iter().map(|r| x[r[i]] - centre).sum::<Vector3<f64>>() / rings.len() as f64;
        let local = q.inverse() * p;
        ((-local.z).atan2(local.x).rem_euclid(TAU), local.x.hypot(local.z))
    }));
    polar[1..].sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    // Close the ring: the last node before 0 and the first after 2 pi.
    let (first, last) = (polar[1], polar[n]);
    polar[0] = (last.0 - TAU, last.1);
    polar.push((first.0 + TAU, first.1));
    std::array::from_fn(|k| {
        let alpha = TAU * k as f64 / PROFILE_POINTS as f64;
        let i = polar.partition_point(|p| p.0 < alpha).clamp(1, polar.len() - 1);
        let (a, b) = (polar[i - 1], polar[i]);
        let s = if b.0 > a.0 { ((alpha - a.0) / (b.0 - a.0)).clamp(0.0, 1.0) } else { 0.0 };
        let r = a.1 + s * (b.1 - a.1);
        (r * alpha.cos(), -r * alpha.sin())
    })
}
