//! The eight-node hexahedron, total Lagrangian, one-point (uniform gradient)
//! integration with Flanagan-Belytschko stiffness hourglass control.
//!
//! Why one point: the tread and sidewalls are two element layers thick and
//! the rubber nearly incompressible. A fully integrated (2x2x2) trilinear
//! brick locks in both bending (parasitic shear) and volume, which would make
//! the tire far too stiff; one point is also eight times cheaper, which is
//! what makes a 1 s landing affordable.
//!
//! - Uniform gradient (Flanagan and Belytschko, IJNME 17 (1981) 679-706):
//!   `B_a = (1/V0) int_V0 dN_a/dX dV`, integrated exactly by 2x2x2 Gauss
//!   points once in the reference configuration (the integrand is at most
//!   cubic in each natural coordinate). `F = sum_a x_a B_a^T` is then exact
//!   for every linear displacement field of any distorted element, and
//!   `sum_e V0 B_a` vanishes at interior nodes, so the patch test passes.
//! - Internal force `f_a = V0 P B_a`, `P = F S` the first Piola-Kirchhoff
//!   stress of [`crate::material`].
//! - Hourglass: `gamma_alpha = h_alpha - (h_alpha . X_i) B_i` (alpha = 1..4,
//!   h the base vectors eta zeta, zeta xi, xi eta, xi eta zeta at the nodes),
//!   orthogonal to every linear field; `q_alpha = sum_a gamma_alpha,a x_a`,
//!   energy `k/2 sum |q_alpha|^2`, force `-k gamma q`. The energy is
//!   invariant under rigid rotations (q rotates with the body), so the
//!   spinning wheel needs no co-rotational frame.

use crate::material::MooneyRivlin;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Natural coordinates of the nodes (xi, eta, zeta), the usual order:
/// bottom face (zeta = -1) counter-clockwise, then the top face.
pub const NATURAL: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// The six faces as node positions in [`NATURAL`] (outward order irrelevant here).
const FACES: [[usize; 4]; 6] = [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];

/// A hexahedron's reference data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Hexahedron {
    /// Global node indices in [`NATURAL`] order.
    pub nodes: [usize; 8],
    /// Reference volume V0, m3.
    pub volume: f64,
    /// Uniform gradient B_a = (1/V0) int dN_a/dX dV, 1/m.
    pub gradient: [[f64; 3]; 8],
    /// Hourglass shape vectors gamma_alpha,a, 1.
    pub gamma: [[f64; 8]; 4],
    /// sum over a, i of B_ia^2, 1/m2 (scales the hourglass stiffness).
    pub gradient_norm2: f64,
    /// Smallest reference height V0 / A_max over its faces, m (its CFL length).
    pub length: f64,
}

/// Inverted or degenerate element at build time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Degenerate;

/// What one element update returns besides its nodal forces.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementEnergy {
    /// Hyperelastic strain energy, J.
    pub strain: f64,
    /// Hourglass energy, J.
    pub hourglass: f64,
}

fn shape_derivatives(p: [f64; 3]) -> [[f64; 3]; 8] {
    let mut d = [[0.0; 3]; 8];
    for (a, n) in NATURAL.iter().enumerate() {
        let s = [1.0 + n[0] * p[0], 1.0 + n[1] * p[1], 1.0 + n[2] * p[2]];
        d[a] = [0.125 * n[0] * s[1] * s[2], 0.125 * n[1] * s[0] * s[2], 0.125 * n[2] * s[0] * s[1]];
    }
    d
}

impl Hexahedron {
    /// Reference data from the eight node positions `x` (in [`NATURAL`] order).
    pub fn new(nodes: [usize; 8], x: &[Vector3<f64>; 8]) -> Result<Self, Degenerate> {
        let g = 1.0 / 3f64.sqrt();
        let mut volume = 0.0;
        let mut integral = [[0.0; 3]; 8];
        for gp in [[-g, -g, -g], [g, -g, -g], [g, g, -g], [-g, g, -g], [-g, -g, g], [g, -g, g], [g, g, g], [-g, g, g]] {
            let dn = shape_derivatives(gp);
            // J_ij = dX_i / dxi_j
            let mut j = Matrix3::<f64>::zeros();
            for a in 0..8 {
                for i in 0..3 {
                    for k in 0..3 {
                        j[(i, k)] += x[a][i] * dn[a][k];
                    }
                }
            }
            let det: f64 = j.determinant();
            if det.is_nan() || det <= 0.0 {
                return Err(Degenerate);
            }
            let jinv_t = j.try_inverse().ok_or(Degenerate)?.transpose();
            volume += det;
            for a in 0..8 {
                let dx = jinv_t * Vector3::from(dn[a]);
                for i in 0..3 {
                    integral[a][i] += det * dx[i];
                }
            }
        }
        let gradient = integral.map(|b| b.map(|c| c / volume));
        let mut gamma = [[0.0; 8]; 4];
        for (alpha, row) in gamma.iter_mut().enumerate() {
            let h: [f64; 8] = std::array::from_fn(|a| {
                let n = NATURAL[a];
                match alpha {
                    0 => n[1] * n[2],
                    1 => n[2] * n[0],
                    2 => n[0] * n[1],
                    _ => n[0] * n[1] * n[2],
                }
            });
            let hx: [f64; 3] = std::array::from_fn(|i| (0..8).map(|a| h[a] * x[a][i]).sum());
            for a in 0..8 {
                row[a] = h[a] - (0..3).map(|i| hx[i] * gradient[a][i]).sum::<f64>();
            }
        }
        let gradient_norm2 = gradient.iter().flatten().map(|c| c * c).sum();
        let a_max =
            FACES.iter().map(|f| 0.5 * (x[f[2]] - x[f[0]]).cross(&(x[f[3]] - x[f[1]])).norm()).fold(0.0, f64::max);
        Ok(Self { nodes, volume, gradient, gamma, gradient_norm2, length: volume / a_max })
    }

    /// Deformation gradient at the current positions `x` (all nodes of the mesh).
    pub fn deformation_gradient(&self, x: &[Vector3<f64>]) -> Matrix3<f64> {
        let mut f = Matrix3::zeros();
        for (a, &n) in self.nodes.iter().enumerate() {
            let b = Vector3::from(self.gradient[a]);
            f += x[n] * b.transpose();
        }
        f
    }

    /// Hourglass stiffness for the coefficient `kappa` and shear modulus `mu`
    /// (Pa), N/m: scaled so that kappa = 1 stores the energy a fully
    /// integrated cube stores in the same mode (mu V0 B:B / 36 for a cube).
    pub fn hourglass_stiffness(&self, kappa: f64, mu: f64) -> f64 {
        kappa * mu * self.volume * self.gradient_norm2 / 36.0
    }

    /// Adds the element's nodal forces (on the nodes: minus the internal
    /// force) at positions `x` to `force`; `None` if the element inverts.
    pub fn add_forces(
        &self,
        x: &[Vector3<f64>],
        material: &MooneyRivlin,
        hourglass_stiffness: f64,
        force: &mut [Vector3<f64>],
    ) -> Option<ElementEnergy> {
        let f = self.deformation_gradient(x);
        let det = f.determinant();
        if det.is_nan() || det <= 0.0 {
            return None;
        }
        let r = material.response(&(f.transpose() * f))?;
        let p = f * r.stress * self.volume;
        let mut q = [Vector3::zeros(); 4];
        for (alpha, qa) in q.iter_mut().enumerate() {
            for (a, &n) in self.nodes.iter().enumerate() {
                *qa += x[n] * self.gamma[alpha][a];
            }
        }
        for (a, &n) in self.nodes.iter().enumerate() {
            let mut fa = p * Vector3::from(self.gradient[a]);
            for (qa, gamma) in q.iter().zip(&self.gamma) {
                fa += qa * (hourglass_stiffness * gamma[a]);
            }
            force[n] -= fa;
        }
        let hourglass = 0.5 * hourglass_stiffness * q.iter().map(|v| v.norm_squared()).sum::<f64>();
        Some(ElementEnergy { strain: r.energy * self.volume, hourglass })
    }

    /// Critical step of the element, s: its height over the dilatational
    /// wave speed sqrt(M / rho) (docs/parameters.md, "Contact and time
    /// step"), M the P-wave modulus and rho the (scaled) density.
    pub fn critical_step(&self, p_wave_modulus: f64, density: f64) -> f64 {
        self.length / (p_wave_modulus / density).sqrt()
    }
}
