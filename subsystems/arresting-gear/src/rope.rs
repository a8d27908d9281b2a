//! The purchase cable as one nonlinear tension-only bar (seed 2.3.2: "a
//! nonlinear tension bar").
//!
//! Wire rope stiffens as its strands bed in (docs/parameters.md: "EA
//! rises with tension"). The law used, with strain eps = e / L (e the
//! stretch, L the loaded length) and bedding strain eps_t:
//! - eps <= 0: T = 0 (a rope carries no compression: slack);
//! - 0 < eps < eps_t: T = EA eps^2 / (2 eps_t) (tangent stiffness rising
//!   linearly from 0 to EA);
//! - eps >= eps_t: T = EA (eps - eps_t / 2) (fully bedded, linear).
//!
//! T and its tangent are continuous; eps_t = 0 gives the linear
//! tension-only bar. The strain energy is L times the integral of T d eps,
//! in closed form, so the energy ledger can use it as a state function.

use serde::{Deserialize, Serialize};

/// Tension law of one purchase cable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RopeLaw {
    /// Fully bedded axial stiffness EA, N.
    pub ea: f64,
    /// Bedding strain eps_t, 1.
    pub bedding_strain: f64,
    /// Loaded length L, m.
    pub length: f64,
}

impl RopeLaw {
    /// Tension, N, at stretch `e` (m); zero when slack.
    pub fn tension(&self, e: f64) -> f64 {
        let eps = e / self.length;
        if eps <= 0.0 {
            0.0
        } else if eps < self.bedding_strain {
            self.ea * eps * eps / (2.0 * self.bedding_strain)
        } else {
            self.ea * (eps - 0.5 * self.bedding_strain)
        }
    }

    /// Strain energy, J, at stretch `e` (m).
    pub fn energy(&self, e: f64) -> f64 {
        let eps = e / self.length;
        let et = self.bedding_strain;
        let per_length = if eps <= 0.0 {
            0.0
        } else if eps < et {
            self.ea * eps.powi(3) / (6.0 * et)
        } else {
            self.ea * et * et / 6.0 + 0.5 * self.ea * ((eps - 0.5 * et).powi(2) - 0.25 * et * et)
        };
        per_length * self.length
    }

    /// Stretch, m, that carries tension `t` (N >= 0): the law's inverse.
    pub fn stretch(&self, t: f64) -> f64 {
        let et = self.bedding_strain;
        let t = t.max(0.0);
        let eps = if t < 0.5 * self.ea * et { (2.0 * et * t / self.ea).sqrt() } else { t / self.ea + 0.5 * et };
        eps * self.length
    }

    /// Largest tangent stiffness dT/de, N/m (the bedded EA / L).
    pub fn max_stiffness(&self) -> f64 {
        self.ea / self.length
    }
}
