//! Closest points between two segments, for cable elements against the hook
//! head's capsules (a capsule is the set of points within its radius of a
//! segment, so the gap is the segments' distance minus both radii).

use nalgebra::Vector3;

/// Parameters (s on p0-p1, t on q0-q1, both in [0, 1]) of the closest points
/// of segments p0-p1 and q0-q1, and their distance vector (point on p minus
/// point on q).
///
/// The minimum of |p(s) - q(t)|^2 over the unit square: the unconstrained
/// stationary point clamped to the square, then t re-solved for the clamped
/// s and s for the clamped t (the minimum of a convex quadratic over a box
/// lies on the edge the clamp picked). Parallel segments (denominator below
/// 1e-12 of the product of the squared lengths) take s = 0.
pub fn segment_segment(
    p0: &Vector3<f64>,
    p1: &Vector3<f64>,
    q0: &Vector3<f64>,
    q1: &Vector3<f64>,
) -> (f64, f64, Vector3<f64>) {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.dot(&d1);
    let e = d2.dot(&d2);
    let f = d2.dot(&r);
    let (s, t);
    if a <= f64::EPSILON && e <= f64::EPSILON {
        s = 0.0;
        t = 0.0;
    } else if a <= f64::EPSILON {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(&r);
        if e <= f64::EPSILON {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > 1e-12 * a * e { ((b * f - c * e) / denom).clamp(0.0, 1.0) } else { 0.0 };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    let dist = (p0 + d1 * s) - (q0 + d2 * t);
    (s, t, dist)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Crossing, end-to-interior and parallel cases against a brute-force
    /// search on a 401 x 401 grid (grid spacing 2.5e-3: distances agree to
    /// the grid's second-order error, below 1e-5 here).
    #[test]
    fn matches_brute_force() {
        let cases = [
            ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.5], [1.0, 0.0, 0.5]),
            ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, -1.0, 0.3], [2.0, 1.0, 0.3]),
            ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.2, 0.0], [1.5, 0.2, 0.0]),
            ([0.1, 0.3, -0.2], [0.7, -0.4, 0.9], [-0.3, 0.2, 0.1], [0.4, 0.8, -0.6]),
        ];
        for (p0, p1, q0, q1) in cases {
            let v = |x: [f64; 3]| Vector3::from(x);
            let (p0, p1, q0, q1) = (v(p0), v(p1), v(q0), v(q1));
            let (_, _, d) = segment_segment(&p0, &p1, &q0, &q1);
            let mut best = f64::INFINITY;
            for i in 0..=400 {
                for j in 0..=400 {
                    let (s, t) = (i as f64 / 400.0, j as f64 / 400.0);
                    best = best.min(((p0 + (p1 - p0) * s) - (q0 + (q1 - q0) * t)).norm());
                }
            }
            assert!((d.norm() - best).abs() < 1e-5 && d.norm() <= best + 1e-12, "{} vs {best}", d.norm());
        }
    }
}
