//! hook-rigid's stress through the shank's first bending mode.
//!
//! The rigid hook's section loads ([`crate::stress`]) are quasi-static: the
//! load on the part beyond a section, balanced by that part's rigid-body
//! inertia. An elastic shank cannot follow a load much shorter than its
//! first bending period (about 9 ms for the default 1.75 m tube): a 0.1 ms
//! contact spike, which the quasi-static loads turn into a GPa, is an
//! impulse to it, while a load held for several periods reaches up to twice
//! its quasi-static stress. The standard single-mode recovery of a
//! structure's dynamic stress does both: every section load component q(t)
//! (in the hook frame, so the hook's swing does not mix them) drives
//!
//! y'' + 2 zeta omega y' + omega^2 y = omega^2 q(t),
//!
//! and the stress is taken from y. For the default the frequency is the
//! pinned-free (pivot) uniform beam's first flexible mode, beta L = 3.9266:
//! omega = (beta L)^2 / L^2 sqrt(E I / mu), mu the hook's mass per length.
//! Over a step q is linear between its values at the step's ends and the
//! oscillator is advanced exactly (no step limit, no numerical damping).

use serde::{Deserialize, Serialize};

/// beta L of the first flexible mode of a pinned-free uniform beam (the
/// root of tan(beta L) = tanh(beta L)), 1.
pub const PINNED_FREE_BETA_L: f64 = 3.926_602_312_047_919;

/// Circular frequency of the first flexible mode of a pinned-free uniform
/// beam of `length` m, bending stiffness `ei` N.m2 and `mass_per_length`
/// kg/m, rad/s.
pub fn pinned_free_frequency(length: f64, ei: f64, mass_per_length: f64) -> f64 {
    PINNED_FREE_BETA_L.powi(2) / (length * length) * (ei / mass_per_length).sqrt()
}

/// Damped oscillators, one per load component, all with one frequency and
/// damping ratio.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModalFilter {
    /// Circular frequency omega, rad/s.
    pub omega: f64,
    /// Damping ratio zeta, 1 (0 <= zeta < 1).
    pub zeta: f64,
    /// Filtered values y and their rates y'.
    pub value: Vec<f64>,
    pub rate: Vec<f64>,
    /// The inputs at the last step's end.
    pub input: Vec<f64>,
}

impl ModalFilter {
    /// At rest on the quasi-static values `q0` (y = q0, y' = 0).
    pub fn new(omega: f64, zeta: f64, q0: &[f64]) -> Self {
        Self { omega, zeta, value: q0.to_vec(), rate: vec![0.0; q0.len()], input: q0.to_vec() }
    }

    /// Advances every oscillator over `h` seconds with its input linear from
    /// the last step's end value to `q1`.
    pub fn advance(&mut self, q1: &[f64], h: f64) {
        assert_eq!(q1.len(), self.value.len(), "one input per oscillator");
        let (w, z) = (self.omega, self.zeta);
        let wd = w * (1.0 - z * z).sqrt();
        let decay = (-z * w * h).exp();
        let (c, s) = ((wd * h).cos(), (wd * h).sin());
        let states = self.value.iter_mut().zip(self.rate.iter_mut()).zip(self.input.iter_mut());
        for (((y, yd), q0), &q) in states.zip(q1) {
            let slope = (q - *q0) / h;
            // Particular solution A + slope t with A = q0 - 2 zeta slope / omega;
            // the rest is a free damped oscillation from (z0, z0').
            let a = *q0 - 2.0 * z * slope / w;
            let (z0, zd0) = (*y - a, *yd - slope);
            let zh = decay * (z0 * c + (zd0 + z * w * z0) / wd * s);
            let zdh = decay * (zd0 * c - (z * w * zd0 + w * w * z0) / wd * s);
            *y = a + slope * h + zh;
            *yd = slope + zdh;
            *q0 = q;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit step from rest: y = 1 - e^(-zeta w t) (cos wd t + zeta w / wd
    /// sin wd t), exact at every step end whatever the step (1e-12), so its
    /// peak is the classical overshoot 1 + e^(-zeta pi / sqrt(1 - zeta^2)).
    #[test]
    fn step_response_is_exact() {
        let (w, z): (f64, f64) = (2.0 * std::f64::consts::PI * 110.0, 0.02);
        let wd = w * (1.0 - z * z).sqrt();
        let mut f = ModalFilter::new(w, z, &[0.0]);
        // The step itself within a first, very short step (1e-9 s).
        f.advance(&[1.0], 1e-9);
        let mut t = 1e-9;
        let mut peak = 0.0f64;
        for h in [1e-4, 3e-4, 1e-5, 2e-3].iter().cycle().take(400) {
            f.advance(&[1.0], *h);
            t += h;
            let exact = 1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
            assert!((f.value[0] - exact).abs() < 1e-6, "t {t}: {} vs {exact}", f.value[0]);
            peak = peak.max(f.value[0]);
        }
        let overshoot = 1.0 + (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp();
        // The 0.1-2 ms grid samples the peak within (w h)^2 / 2 of it.
        assert!(peak <= overshoot + 1e-9 && peak > overshoot - 0.05, "{peak} vs {overshoot}");
    }

    /// A load held for tau much shorter than the period is an impulse: the
    /// response peaks near omega times the load's integral (here 0.1 ms of 1
    /// at 110 Hz: 0.069), not at the load (5 %: the pulse's own length and
    /// the damping).
    #[test]
    fn short_pulse_is_an_impulse() {
        let (w, z): (f64, f64) = (2.0 * std::f64::consts::PI * 110.0, 0.02);
        let mut f = ModalFilter::new(w, z, &[0.0]);
        let tau = 1e-4;
        f.advance(&[1.0], 1e-9);
        f.advance(&[1.0], tau);
        f.advance(&[0.0], 1e-9);
        let mut peak = 0.0f64;
        for _ in 0..100 {
            f.advance(&[0.0], 1e-4);
            peak = peak.max(f.value[0].abs());
        }
        let impulse = w * tau;
        assert!((peak / impulse - 1.0).abs() < 0.05, "{peak} vs {impulse}");
    }

    /// tan(beta L) = tanh(beta L) at the constant.
    #[test]
    fn pinned_free_root() {
        let b = PINNED_FREE_BETA_L;
        assert!((b.tan() - b.tanh()).abs() < 1e-12);
    }
}
