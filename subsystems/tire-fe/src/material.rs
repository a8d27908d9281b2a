//! The compressible Mooney-Rivlin law of seed eq. 11:
//!
//! ```text
//! W = A (I - 3) + B (II - 3) + C (III^-2 - 1) + D (III - 1)^2
//! C = A/2 + B,   D = (A (5 nu - 2) + B (11 nu - 5)) / (2 (1 - 2 nu))
//! ```
//!
//! with I, II, III the invariants of the right Cauchy-Green tensor
//! `C = F^T F` (the seed says "Green-Lagrange strain tensor constants"; the
//! law is the one of the explicit codes' Mooney-Rivlin rubber, written in
//! the invariants of C: only with those is the undeformed state stress free).
//!
//! Second Piola-Kirchhoff stress `S = 2 dW/dC`:
//!
//! ```text
//! S = 2 A 1 + 2 B (I 1 - C) + (4 D (III - 1) III - 4 C III^-2) C^-1
//! ```
//!
//! Linearized at C = 1 this is Hooke's law with shear modulus
//! `mu = 2 (A + B)` and Lame constant `lambda = 2 mu nu / (1 - 2 nu)`: the
//! seed's C makes the reference state stress free and its D gives the small
//! strain Poisson's ratio nu (worked out in [`MooneyRivlin::lame`]'s test).

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

/// Material constants of eq. 11.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MooneyRivlin {
    /// Rivlin constant A, Pa.
    pub a: f64,
    /// Rivlin constant B, Pa.
    pub b: f64,
    /// Derived constant C = A/2 + B, Pa.
    pub c: f64,
    /// Derived constant D, Pa.
    pub d: f64,
}

/// Stress and energy density at one deformation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Second Piola-Kirchhoff stress, Pa.
    pub stress: Matrix3<f64>,
    /// Strain energy per reference volume, J/m3.
    pub energy: f64,
}

impl MooneyRivlin {
    /// The law from A, B (Pa) and Poisson's ratio nu (-1 < nu < 0.5), with
    /// C and D as the seed defines them.
    pub fn new(a: f64, b: f64, nu: f64) -> Self {
        let c = 0.5 * a + b;
        let d = (a * (5.0 * nu - 2.0) + b * (11.0 * nu - 5.0)) / (2.0 * (1.0 - 2.0 * nu));
        Self { a, b, c, d }
    }

    /// Small-strain shear modulus mu and Lame constant lambda, Pa.
    pub fn lame(&self) -> (f64, f64) {
        (2.0 * (self.a + self.b), 8.0 * self.a + 20.0 * self.b + 8.0 * self.d)
    }

    /// Small-strain dilatational (P-wave) modulus lambda + 2 mu, Pa: what the
    /// hexahedron's stable step needs.
    pub fn p_wave_modulus(&self) -> f64 {
        let (mu, lambda) = self.lame();
        lambda + 2.0 * mu
    }

    /// Stress and energy at the right Cauchy-Green tensor `cg`; `None` when
    /// det C <= 0 (an inverted element).
    pub fn response(&self, cg: &Matrix3<f64>) -> Option<Response> {
        let i1 = cg.trace();
        let i2 = 0.5 * (i1 * i1 - (cg * cg).trace());
        let i3 = cg.determinant();
        if i3.is_nan() || i3 <= 0.0 {
            return None;
        }
        let inv = cg.try_inverse()?;
        let scale = 4.0 * self.d * (i3 - 1.0) * i3 - 4.0 * self.c / (i3 * i3);
        let stress = Matrix3::identity() * (2.0 * self.a + 2.0 * self.b * i1) - cg * (2.0 * self.b) + inv * scale;
        let energy = self.a * (i1 - 3.0)
            + self.b * (i2 - 3.0)
            + self.c * (1.0 / (i3 * i3) - 1.0)
            + self.d * (i3 - 1.0) * (i3 - 1.0);
        Some(Response { stress, energy })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The seed's C and D give a stress-free reference and Poisson's ratio
    /// nu: lambda / (2 (lambda + mu)) = nu to rounding (1e-12).
    #[test]
    fn reference_state_and_poisson_ratio() {
        for nu in [0.3, 0.45, 0.49, 0.4995] {
            let m = MooneyRivlin::new(0.7e6, 0.175e6, nu);
            let r = m.response(&Matrix3::identity()).unwrap();
            assert!(r.stress.abs().max() < 1e-6 && r.energy.abs() < 1e-9);
            let (mu, lambda) = m.lame();
            assert!((mu - 1.75e6).abs() < 1e-6);
            assert!((lambda / (2.0 * (lambda + mu)) - nu).abs() < 1e-12, "nu {nu}");
        }
    }

    /// S = 2 dW/dC, checked by central differences of W (step 1e-7, relative
    /// tolerance 1e-5 for the difference's round-off at D ~ 1e8 Pa).
    #[test]
    fn stress_is_the_energy_derivative() {
        let m = MooneyRivlin::new(0.7e6, 0.175e6, 0.49);
        let f = Matrix3::new(1.1, 0.05, 0.0, -0.02, 0.93, 0.04, 0.01, 0.0, 1.02);
        let cg = f.transpose() * f;
        let s = m.response(&cg).unwrap().stress;
        let h = 1e-7;
        for i in 0..3 {
            for j in 0..3 {
                let mut d = Matrix3::zeros();
                d[(i, j)] += 0.5 * h;
                d[(j, i)] += 0.5 * h;
                let w = |c: Matrix3<f64>| m.response(&c).unwrap().energy;
                let fd = 2.0 * (w(cg + d) - w(cg - d)) / (2.0 * h);
                assert!((fd - s[(i, j)]).abs() < 1e-5 * s.abs().max(), "{i}{j}: {fd} vs {}", s[(i, j)]);
            }
        }
    }
}
