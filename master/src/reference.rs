//! Closed-form solutions that metrics compare a run against.

use crate::scenario::ReferenceSpec;
use nalgebra::{Matrix2, SymmetricEigen, Vector2};

/// A reference solution: named signals as functions of time.
pub trait Reference: Send {
    /// The signal names it provides.
    fn signals(&self) -> &'static [&'static str];
    /// All signals at time `t` (s) into `out` (one slot per signal, in
    /// the order of [`Reference::signals`]): what the metrics call every
    /// step, so it writes into their buffer.
    fn write_at(&self, t: f64, out: &mut [f64]);

    /// All signals at time `t` (s), as a new list.
    fn at(&self, t: f64) -> Vec<f64> {
        let mut out = vec![0.0; self.signals().len()];
        self.write_at(t, &mut out);
        out
    }
}

/// Free vibration of the two-mass oscillator (wall-k1-m1-kc-m2-k2-wall), by
/// modal superposition: with q = M^(1/2) x the system is q'' + K~ q = 0,
/// K~ = M^(-1/2) K M^(-1/2), whose eigenvectors decouple it.
pub struct TwoMassOscillator {
    /// Mode shapes in x (columns), natural frequencies (rad/s), and each
    /// mode's (cos, sin) amplitudes.
    shapes: Matrix2<f64>,
    omega: Vector2<f64>,
    a: Vector2<f64>,
    b: Vector2<f64>,
}

impl TwoMassOscillator {
    #[allow(clippy::too_many_arguments)]
    pub fn new(m1: f64, m2: f64, k1: f64, kc: f64, k2: f64, x0: [f64; 2], v0: [f64; 2]) -> Self {
        let s = Vector2::new(m1.sqrt(), m2.sqrt());
        let k = Matrix2::new(k1 + kc, -kc, -kc, k2 + kc);
        let kt = Matrix2::from_fn(|i, j| k[(i, j)] / (s[i] * s[j]));
        let eig = SymmetricEigen::new(kt);
        let phi = eig.eigenvectors;
        let omega = eig.eigenvalues.map(f64::sqrt);
        let q0 = Vector2::new(s[0] * x0[0], s[1] * x0[1]);
        let qd0 = Vector2::new(s[0] * v0[0], s[1] * v0[1]);
        let a = phi.transpose() * q0;
        let b = (phi.transpose() * qd0).component_div(&omega);
        let shapes = Matrix2::from_fn(|i, j| phi[(i, j)] / s[i]);
        Self { shapes, omega, a, b }
    }

    pub fn from_spec(spec: &ReferenceSpec) -> Self {
        let ReferenceSpec::TwoMassOscillator { m1, m2, k1, kc, k2, x1_0, x2_0, v1_0, v2_0 } = *spec;
        Self::new(m1, m2, k1, kc, k2, [x1_0, x2_0], [v1_0, v2_0])
    }
}

impl Reference for TwoMassOscillator {
    fn signals(&self) -> &'static [&'static str] {
        &["x1", "v1", "x2", "v2"]
    }

    fn write_at(&self, t: f64, out: &mut [f64]) {
        let (mut x, mut v) = (Vector2::zeros(), Vector2::zeros());
        for i in 0..2 {
            let (s, c) = (self.omega[i] * t).sin_cos();
            let w = self.omega[i];
            let q = self.a[i] * c + self.b[i] * s;
            let qd = w * (self.b[i] * c - self.a[i] * s);
            x += self.shapes.column(i) * q;
            v += self.shapes.column(i) * qd;
        }
        out.copy_from_slice(&[x[0], v[0], x[1], v[1]]);
    }
}

/// The reference a scenario's `[reference]` table names.
pub fn from_spec(spec: &ReferenceSpec) -> Box<dyn Reference> {
    match spec {
        ReferenceSpec::TwoMassOscillator { .. } => Box::new(TwoMassOscillator::from_spec(spec)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_is_constant_and_initial_state_is_met() {
        let r = TwoMassOscillator::new(1.0, 2.0, 10.0, 100.0, 1000.0, [0.1, 0.0], [100.0, -100.0]);
        let s0 = r.at(0.0);
        assert!((s0[0] - 0.1).abs() < 1e-12 && s0[2].abs() < 1e-12);
        assert!((s0[1] - 100.0).abs() < 1e-10 && (s0[3] + 100.0).abs() < 1e-10);
        let energy = |s: &[f64]| {
            0.5 * (s[1] * s[1] + 2.0 * s[3] * s[3])
                + 0.5 * (10.0 * s[0] * s[0] + 100.0 * (s[2] - s[0]).powi(2) + 1000.0 * s[2] * s[2])
        };
        let e0 = energy(&s0);
        for t in [0.37, 1.0, 7.3] {
            assert!((energy(&r.at(t)) - e0).abs() < 1e-9 * e0);
        }
    }

    #[test]
    fn satisfies_the_equations_of_motion() {
        // m1 x1'' = -k1 x1 + kc (x2 - x1), checked by central differences.
        let r = TwoMassOscillator::new(1.0, 1.0, 10.0, 100.0, 1000.0, [0.0, 0.0], [100.0, -100.0]);
        let (t, d) = (0.8, 1e-5);
        let (a, b, c) = (r.at(t - d), r.at(t), r.at(t + d));
        let acc1 = (a[0] - 2.0 * b[0] + c[0]) / (d * d);
        let acc2 = (a[2] - 2.0 * b[2] + c[2]) / (d * d);
        assert!((acc1 - (-10.0 * b[0] + 100.0 * (b[2] - b[0]))).abs() < 1e-3 * acc1.abs().max(1.0));
        assert!((acc2 - (-1000.0 * b[2] - 100.0 * (b[2] - b[0]))).abs() < 1e-3 * acc2.abs().max(1.0));
    }
}
