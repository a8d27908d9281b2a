//! The strut's two-chamber air spring (seed eq. 9, in the in-series form of
//! the data sheet in docs/parameters.md, "Landing gear").
//!
//! The low-pressure chamber compresses alone, p = p_L0 (V_L0 / (V_L0 - A s))^n,
//! until its pressure reaches the high chamber's precharge p_H0, at
//! s* = (V_L0 / A) (1 - (p_L0 / p_H0)^(1/n)). From there the separating piston
//! floats and both chambers compress together from the combined volume
//! V_L* + V_H0 (V_L* = V_L0 (p_L0 / p_H0)^(1/n), the low chamber's volume at
//! s*): p = p_H0 ((V_L* + V_H0) / (V_L* + V_H0 - A (s - s*)))^n. The force is
//! F_air = A (p - p_atm). Pressures are absolute, Pa.
//!
//! Seed eq. 9 writes the two stages with separate chamber areas A_aL and A_aH
//! and adds the high stage's force to the low stage's; this is the in-series
//! form of the data sheet instead: one piston area, and the pressure on it is
//! continuous at s* (the force is continuous, its slope drops there because
//! the gas volume jumps from V_L* to V_L* + V_H0).
//!
//! Everything here is a pure function of the parameters and the stroke, so
//! tests and other crates (a static-equilibrium solver, a scenario check) can
//! use the same law as the unit.

use serde::{Deserialize, Serialize};

/// The air spring's parameters (SI, absolute pressures).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AirSpring {
    /// Piston area the gas pressure acts on, m^2.
    pub area: f64,
    /// Low chamber precharge at full extension, Pa (absolute).
    pub pressure_low0: f64,
    /// Low chamber gas volume at full extension, m^3.
    pub volume_low0: f64,
    /// High chamber precharge, Pa (absolute); it holds this until s*.
    pub pressure_high0: f64,
    /// High chamber gas volume at its precharge, m^3.
    pub volume_high0: f64,
    /// Polytropic exponent n, 1 (1 isothermal, 1.4 adiabatic nitrogen).
    pub exponent: f64,
    /// Ambient pressure on the piston's outer face, Pa.
    pub atmospheric_pressure: f64,
}

/// The two chambers' pressures at one stroke, Pa (absolute).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChamberPressures {
    pub low: f64,
    pub high: f64,
}

/// Low chamber volume at full extension, m^3, that puts the stage transition
/// at stroke `s_star`, m: V_L0 = A s* / (1 - (p_L0 / p_H0)^(1/n)).
pub fn volume_for_transition(area: f64, pressure_low0: f64, pressure_high0: f64, exponent: f64, s_star: f64) -> f64 {
    area * s_star / (1.0 - (pressure_low0 / pressure_high0).powf(1.0 / exponent))
}

/// Polytropic compression work, J, from (p0, v0) to the volume v0 / r:
/// integral of p dV = p0 v0 (r^(n-1) - 1) / (n - 1), and p0 v0 ln r for n = 1
/// (written with exp_m1 so that n close to 1 loses no digits).
pub fn polytropic_work(p0: f64, v0: f64, r: f64, n: f64) -> f64 {
    let ln_r = r.ln();
    let e = n - 1.0;
    if e == 0.0 { p0 * v0 * ln_r } else { p0 * v0 * (e * ln_r).exp_m1() / e }
}

impl AirSpring {
    /// (p_L0 / p_H0)^(1/n): the low chamber's volume fraction left at s*.
    fn volume_fraction_at_transition(&self) -> f64 {
        (self.pressure_low0 / self.pressure_high0).powf(1.0 / self.exponent)
    }

    /// Stroke s* at which the low chamber reaches the high precharge, m.
    pub fn transition_stroke(&self) -> f64 {
        self.volume_low0 / self.area * (1.0 - self.volume_fraction_at_transition())
    }

    /// Low chamber volume at s*, V_L*, m^3.
    pub fn low_volume_at_transition(&self) -> f64 {
        self.volume_low0 * self.volume_fraction_at_transition()
    }

    /// The active stage at stroke `s`: (its reference pressure, Pa, its gas
    /// volume at the reference, m^3, the stroke of the reference, m).
    fn stage(&self, s: f64) -> (f64, f64, f64) {
        let s_star = self.transition_stroke();
        if s <= s_star {
            (self.pressure_low0, self.volume_low0, 0.0)
        } else {
            (self.pressure_high0, self.low_volume_at_transition() + self.volume_high0, s_star)
        }
    }

    /// Gas volume being compressed at stroke `s`, m^3 (the low chamber before
    /// s*, both chambers after). Zero or less means the gas is used up.
    pub fn gas_volume(&self, s: f64) -> f64 {
        let (_, v0, s0) = self.stage(s);
        v0 - self.area * (s - s0)
    }

    /// Pressure on the piston at stroke `s`, Pa (absolute); infinite once the
    /// gas volume is used up.
    pub fn pressure(&self, s: f64) -> f64 {
        let (p0, v0, s0) = self.stage(s);
        let v = v0 - self.area * (s - s0);
        if v <= 0.0 { f64::INFINITY } else { p0 * (v0 / v).powf(self.exponent) }
    }

    /// Both chambers' pressures at stroke `s`, Pa: the high chamber holds its
    /// precharge until s*, then both are equal.
    pub fn pressures(&self, s: f64) -> ChamberPressures {
        let p = self.pressure(s);
        let high = if s <= self.transition_stroke() { self.pressure_high0 } else { p };
        ChamberPressures { low: p, high }
    }

    /// Air spring force, N, positive pushing the strut towards extension.
    pub fn force(&self, s: f64) -> f64 {
        self.area * (self.pressure(s) - self.atmospheric_pressure)
    }

    /// dF_air/ds = n A^2 p / V, N/m (the stage's; it drops at s*).
    pub fn stiffness(&self, s: f64) -> f64 {
        let v = self.gas_volume(s);
        if v <= 0.0 { f64::INFINITY } else { self.exponent * self.area * self.area * self.pressure(s) / v }
    }

    /// Work stored in the spring from full extension, J: the integral of
    /// F_air ds from 0 to `s`, in closed form (gas work minus the ambient
    /// pressure's work A p_atm s). Negative for s < 0 (over-extension).
    pub fn energy(&self, s: f64) -> f64 {
        let n = self.exponent;
        let s_star = self.transition_stroke();
        let low_end = s.min(s_star);
        let v_low = self.volume_low0 - self.area * low_end;
        let mut gas = polytropic_work(self.pressure_low0, self.volume_low0, self.volume_low0 / v_low, n);
        if s > s_star {
            let v0 = self.low_volume_at_transition() + self.volume_high0;
            let v = v0 - self.area * (s - s_star);
            gas += if v <= 0.0 { f64::INFINITY } else { polytropic_work(self.pressure_high0, v0, v0 / v, n) };
        }
        gas - self.atmospheric_pressure * self.area * s
    }

    /// The stroke at which the spring force equals `force`, m: the closed-form
    /// inverse of [`AirSpring::force`] (unclamped: below the preload it is
    /// negative, an extension the end stop prevents). `-inf` for a force the
    /// gas cannot produce at any volume (p <= 0).
    pub fn stroke_at_force(&self, force: f64) -> f64 {
        let p = self.atmospheric_pressure + force / self.area;
        if p <= 0.0 {
            return f64::NEG_INFINITY;
        }
        let inv_n = 1.0 / self.exponent;
        if p <= self.pressure_high0 {
            self.volume_low0 / self.area * (1.0 - (self.pressure_low0 / p).powf(inv_n))
        } else {
            let v0 = self.low_volume_at_transition() + self.volume_high0;
            self.transition_stroke() + v0 / self.area * (1.0 - (self.pressure_high0 / p).powf(inv_n))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::GearParams;

    fn spring() -> AirSpring {
        GearParams::default().air
    }

    /// The default low volume is chosen for s* = 0.225 m (the data sheet's
    /// low-stage stroke); recovering it checks both formulas against each
    /// other (round-off only: 1e-12 m).
    #[test]
    fn default_transition_is_at_the_data_sheet_stroke() {
        assert!((spring().transition_stroke() - 0.225).abs() < 1e-12, "{}", spring().transition_stroke());
    }

    /// Force and pressure are continuous at s* (both stages give p_H0 there);
    /// the relative jump across +-1e-9 m is bounded by the slope times 2e-9 m,
    /// under 1e-7 of the force.
    #[test]
    fn force_is_continuous_at_the_transition() {
        let a = spring();
        let s = a.transition_stroke();
        let (below, above) = (a.force(s - 1e-9), a.force(s + 1e-9));
        assert!((above - below).abs() < 1e-7 * below, "{below} vs {above}");
        let expected = a.area * (a.pressure_high0 - a.atmospheric_pressure);
        assert!((a.force(s) - expected).abs() < 1e-9 * expected);
        assert_eq!(a.pressures(s - 1e-6).high, a.pressure_high0);
        let p = a.pressures(s + 1e-6);
        assert_eq!(p.low, p.high);
        // The stiffness drops at s*: the gas volume grows by V_H0 there.
        assert!(a.stiffness(s + 1e-9) < a.stiffness(s - 1e-9));
    }

    /// The closed-form inverse recovers the stroke on both stages and below the
    /// preload (round-off: 1e-12 m).
    #[test]
    fn inversion_round_trips() {
        let a = spring();
        for s in [-0.01, 0.0, 0.05, 0.15, 0.225, 0.25, 0.3, 0.333] {
            let back = a.stroke_at_force(a.force(s));
            assert!((back - s).abs() < 1e-12, "s = {s}: {back}");
        }
    }

    /// Closed-form energy against Simpson quadrature of the force (2000
    /// intervals per stage, so the quadrature error is below 1e-9 relative),
    /// and the stiffness against a central difference (relative 1e-6).
    #[test]
    fn energy_and_stiffness_match_the_force() {
        let a = spring();
        let simpson = |x0: f64, x1: f64| {
            let n = 2000;
            let h = (x1 - x0) / n as f64;
            let mut sum = a.force(x0) + a.force(x1);
            for i in 1..n {
                sum += a.force(x0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            sum * h / 3.0
        };
        let s_star = a.transition_stroke();
        for s in [0.1, 0.3] {
            let quad = if s <= s_star { simpson(0.0, s) } else { simpson(0.0, s_star) + simpson(s_star, s) };
            assert!((a.energy(s) - quad).abs() < 1e-9 * quad, "s = {s}: {} vs {quad}", a.energy(s));
        }
        for s in [0.1, 0.3] {
            let d = 1e-6;
            let fd = (a.force(s + d) - a.force(s - d)) / (2.0 * d);
            assert!((a.stiffness(s) - fd).abs() < 1e-6 * fd, "s = {s}");
        }
    }

    /// n = 1 (isothermal) goes through the logarithm branch, and n just above
    /// 1 agrees with it to first order in n - 1.
    #[test]
    fn isothermal_limit_is_smooth() {
        let w1 = polytropic_work(1e6, 1e-3, 3.0, 1.0);
        assert!((w1 - 1e3 * 3f64.ln()).abs() < 1e-9);
        let w = polytropic_work(1e6, 1e-3, 3.0, 1.0 + 1e-10);
        assert!((w - w1).abs() < 1e-6 * w1);
    }
}
