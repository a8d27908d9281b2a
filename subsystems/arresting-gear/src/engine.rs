//! The MK7-3 engine: the ram pushes fluid (flow Q = A_ram xdot) through the
//! cam-programmed valve into the accumulator.
//!
//! - Accumulator: polytropic gas, p V^n = p0 V0^n with V = V0 - A_ram x (the
//!   fluid pushed in compresses the gas; fluid incompressible).
//! - Valve: turbulent orifice dp = rho / 2 (Q / (Cd A_valve))^2, signed with
//!   the flow, so the engine pressure is p_e = p_gas + dp and the ram force
//!   (atmosphere on its back) F = (p_e - p_atm) A_ram. The orifice part is
//!   C xdot |xdot| with C = rho A_ram^3 / (2 Cd^2 A_valve^2).
//! - Gas energy (work done on the gas less the work of the atmosphere):
//!   W(x) = p0 V0 / (n - 1) ((V0 / V)^(n - 1) - 1) - p_atm A_ram x.

use crate::params::ArrestingGearParams;
use serde::{Deserialize, Serialize};

/// Accumulator and orifice of the engine.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Engine {
    pub ram_area: f64,
    pub precharge: f64,
    pub volume: f64,
    pub exponent: f64,
    pub atmosphere: f64,
    pub density: f64,
    pub discharge_coefficient: f64,
}

impl Engine {
    pub fn new(p: &ArrestingGearParams) -> Self {
        Self {
            ram_area: p.ram_area,
            precharge: p.accumulator_precharge,
            volume: p.accumulator_volume,
            exponent: p.polytropic_exponent,
            atmosphere: p.atmospheric_pressure,
            density: p.fluid_density,
            discharge_coefficient: p.discharge_coefficient,
        }
    }

    /// Gas volume at ram stroke x, m^3 (kept above 1e-6 V0 far past the stop).
    pub fn gas_volume(&self, x: f64) -> f64 {
        (self.volume - self.ram_area * x).max(1e-6 * self.volume)
    }

    /// Accumulator pressure, absolute, Pa.
    pub fn gas_pressure(&self, x: f64) -> f64 {
        self.precharge * (self.volume / self.gas_volume(x)).powf(self.exponent)
    }

    /// Gas force on the ram net of the atmosphere, N (resists x growing).
    pub fn gas_force(&self, x: f64) -> f64 {
        (self.gas_pressure(x) - self.atmosphere) * self.ram_area
    }

    /// Energy of `gas_force`, J, zero at x = 0.
    pub fn gas_energy(&self, x: f64) -> f64 {
        let n = self.exponent;
        let r = self.volume / self.gas_volume(x);
        self.precharge * self.volume / (n - 1.0) * (r.powf(n - 1.0) - 1.0) - self.atmosphere * self.ram_area * x
    }

    /// d(gas_force)/dx, N/m.
    pub fn gas_stiffness(&self, x: f64) -> f64 {
        self.exponent * self.gas_pressure(x) * self.ram_area * self.ram_area / self.gas_volume(x)
    }

    /// Orifice coefficient C, N s^2/m^2: force C xdot |xdot|.
    pub fn orifice_coefficient(&self, valve_area: f64) -> f64 {
        let cda = self.discharge_coefficient * valve_area;
        self.density * self.ram_area.powi(3) / (2.0 * cda * cda)
    }

    /// Valve pressure drop, Pa, at ram rate `xdot` (m/s), signed with the flow.
    pub fn pressure_drop(&self, valve_area: f64, xdot: f64) -> f64 {
        self.orifice_coefficient(valve_area) * xdot * xdot.abs() / self.ram_area
    }
}

/// Velocity v1 of m (v1 - v0) = h f - h c v1 - h q v1 |v1|, implicit in v1
/// (linear damping c >= 0, quadratic q >= 0), with b = m v0 + h f: stable
/// whatever the step, and never reversing the sign of b.
pub fn implicit_velocity(m: f64, b: f64, hc: f64, hq: f64) -> f64 {
    let mm = m + hc;
    // hq v^2 + mm v = |b| for v >= 0, written without cancellation.
    let v = 2.0 * b.abs() / (mm + (mm * mm + 4.0 * hq * b.abs()).sqrt());
    v.copysign(b)
}
