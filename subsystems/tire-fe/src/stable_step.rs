//! Lumped masses, nodal mass scaling and the CFL step of the mesh.
//!
//! Bound: with `M^-1/2 K M^-1/2` split into the hexahedra's part and the
//! cords' part, Weyl's inequality bounds omega_max^2 by the sum of the two
//! parts' largest eigenvalues.
//!
//! - Hexahedra: the element eigenvalue theorem, `omega_e = 2 / dt_e`
//!   (dt_e = height over the dilatational wave speed) with the element's
//!   physical lumped masses; a node whose mass is scaled by s_a >= 1 lowers
//!   it, so `omega_e^2 / min_(a in e) s_a` is still a bound.
//! - Cords: a Gershgorin row bound, `max_a sum k (1/m_a + 1/sqrt(m_a m_b))`,
//!   rim nodes counting as infinitely heavy (they are driven).
//!
//! Why this matters: the cords add stiffness to light inner nodes whose
//! mass the hexahedra own, so the hexahedra's steps alone are unsafe (the
//! default mesh's cords halve the step).
//!
//! Mass scaling (`target_step` > 0): each free node's mass is raised by the
//! factor that brings its own estimate `2 sqrt(m_a / K_a)` (K_a its share of
//! hexahedron stiffness `m_a omega_e^2` plus its cords' row) up to the
//! target; the step is then recomputed from the bound above, so it may end
//! a little below the target, never above the bound.

use crate::mesh::Mesh;
use serde::{Deserialize, Serialize};

/// Masses and step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lumped {
    /// Nodal masses (scaled), kg.
    pub mass: Vec<f64>,
    /// Physical mass of the tire, kg.
    pub physical: f64,
    /// Mass added by scaling, kg.
    pub added: f64,
    /// Critical step of the bound (no safety factor), s.
    pub critical_step: f64,
}

/// Lumps `density` (kg/m3) to the nodes and finds the critical step for the
/// P-wave modulus `modulus` (Pa), scaling masses towards `target` (s, 0: off).
pub fn lump(mesh: &Mesh, density: f64, modulus: f64, target: f64) -> Lumped {
    let n = mesh.positions.len();
    let mut mass = vec![0.0; n];
    // Largest element omega^2 at each node.
    let mut omega2 = vec![0.0f64; n];
    for h in &mesh.hexahedra {
        let w2 = (2.0 / h.critical_step(modulus, density)).powi(2);
        for &a in &h.nodes {
            mass[a] += 0.125 * density * h.volume;
            omega2[a] = omega2[a].max(w2);
        }
    }
    let physical: f64 = mass.iter().sum();
    let mut scale = vec![1.0; n];
    if target > 0.0 {
        let rows = cord_rows(mesh, &mass);
        for a in 0..n {
            if !mesh.on_rim[a] {
                let stiffness = mass[a] * omega2[a] + rows[a] * mass[a];
                let own = 2.0 * (mass[a] / stiffness).sqrt();
                if own < target {
                    scale[a] = (target / own).powi(2);
                }
            }
        }
    }
    let scaled: Vec<f64> = mass.iter().zip(&scale).map(|(m, s)| m * s).collect();
    let hex = mesh
        .hexahedra
        .iter()
        .map(|h| {
            let s_min = h.nodes.iter().map(|&a| scale[a]).fold(f64::INFINITY, f64::min);
            (2.0 / h.critical_step(modulus, density)).powi(2) / s_min
        })
        .fold(0.0, f64::max);
    let cords = cord_rows(mesh, &scaled).into_iter().fold(0.0, f64::max);
    let added = scaled.iter().sum::<f64>() - physical;
    Lumped { mass: scaled, physical, added, critical_step: 2.0 / (hex + cords).sqrt() }
}

/// Gershgorin row sums of the cords' M^-1/2 K M^-1/2 per node, 1/s2.
fn cord_rows(mesh: &Mesh, mass: &[f64]) -> Vec<f64> {
    let inv = |a: usize| if mesh.on_rim[a] { 0.0 } else { 1.0 / mass[a] };
    let mut row = vec![0.0; mass.len()];
    for c in &mesh.cords {
        let [a, b] = c.nodes;
        let k = c.axial_stiffness / c.length;
        let cross = (inv(a) * inv(b)).sqrt();
        row[a] += k * (inv(a) + cross);
        row[b] += k * (inv(b) + cross);
    }
    row
}
