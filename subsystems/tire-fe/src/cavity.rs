//! The gas cavity: its volume from the mesh and the pressure on its walls.
//!
//! Volume: the cavity's boundary is the closed polyhedron of the inner
//! surface quadrilaterals and the rim strip between the beads. Each quad
//! counts as the mean of its two triangulations (along either diagonal):
//! each triangulation closes the surface for any nodal positions, and the
//! mean keeps the load mirror symmetric (one diagonal alone gives a warped
//! quad a tangential load that twists an inflating tire on its rim). By the
//! divergence theorem `V = sum_triangles (w/6) p_a . (p_b x p_c)`, w = 1/2,
//! positions taken from the wheel
//! centre (the sum is translation invariant for a closed surface; the
//! centre only keeps the round-off small).
//!
//! Load: the gas pushes each wall node with `f_a = p_g dV/dx_a`, `p_g` the
//! gauge pressure. That is the follower load of the current geometry, and
//! the exact derivative of the gas energy, so the discrete system conserves
//! energy with the gas in it. The forces on rim nodes go to the rim (their
//! sum over the closed surface vanishes: the gas pushes the tire out as hard
//! as it pushes the rim in).
//!
//! Gas law: ideal gas, polytropic `p V^n = p_0 V_0^n` (absolute pressures;
//! n = 1 isothermal, n = 1.4 adiabatic nitrogen), the gas amount fixed at
//! the end of the inflation.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The gas amount and law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gas {
    /// Polytropic exponent n, 1.
    pub exponent: f64,
    /// Ambient (absolute) pressure, Pa.
    pub ambient: f64,
    /// Absolute pressure at the reference volume, Pa.
    pub pressure0: f64,
    /// Reference volume V_0, m3.
    pub volume0: f64,
}

impl Gas {
    /// Absolute pressure at volume `v` (m3), Pa.
    pub fn absolute_pressure(&self, v: f64) -> f64 {
        self.pressure0 * (self.volume0 / v).powf(self.exponent)
    }

    /// Gauge pressure at volume `v`, Pa.
    pub fn gauge_pressure(&self, v: f64) -> f64 {
        self.absolute_pressure(v) - self.ambient
    }

    /// Energy stored in the gas (minus the ambient's) relative to V_0:
    /// the integral of the gauge pressure from V to V_0, J.
    pub fn energy(&self, v: f64) -> f64 {
        let (p0, v0) = (self.pressure0, self.volume0);
        let absolute = if (self.exponent - 1.0).abs() < 1e-12 {
            p0 * v0 * (v0 / v).ln()
        } else {
            (self.absolute_pressure(v) * v - p0 * v0) / (self.exponent - 1.0)
        };
        absolute - self.ambient * (v0 - v)
    }
}

/// The two triangulations of a quad (0, 1, 2, 3), each weighted 1/2.
const TRIANGLES: [[usize; 3]; 4] = [[0, 1, 2], [0, 2, 3], [0, 1, 3], [1, 2, 3]];

/// Volume enclosed by `quads` (m3) at positions `x` relative to `centre`.
pub fn volume(quads: &[[usize; 4]], x: &[Vector3<f64>], centre: &Vector3<f64>) -> f64 {
    let mut v = 0.0;
    for q in quads {
        let p = q.map(|n| x[n] - centre);
        for t in TRIANGLES {
            v += p[t[0]].dot(&p[t[1]].cross(&p[t[2]]));
        }
    }
    v / 12.0
}

/// Adds `pressure * dV/dx` (N) to `force` and returns the volume, m3.
pub fn add_pressure_forces(
    quads: &[[usize; 4]],
    x: &[Vector3<f64>],
    centre: &Vector3<f64>,
    pressure: f64,
    force: &mut [Vector3<f64>],
) -> f64 {
    let mut v = 0.0;
    let s = pressure / 12.0;
    for q in quads {
        let p = q.map(|n| x[n] - centre);
        for t in TRIANGLES {
            let (a, b, c) = (p[t[0]], p[t[1]], p[t[2]]);
            v += a.dot(&b.cross(&c));
            force[q[t[0]]] += b.cross(&c) * s;
            force[q[t[1]]] += c.cross(&a) * s;
            force[q[t[2]]] += a.cross(&b) * s;
        }
    }
    v / 12.0
}
