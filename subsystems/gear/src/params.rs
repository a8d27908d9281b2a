//! The gear's parameters as one validated value, with the defaults of an
//! F/A-18-class main gear (docs/parameters.md, "Landing gear").
//!
//! Tags as in docs/parameters.md: [S] public source (the 2001 Navy
//! briefing figures the data sheet quotes), [E] engineering estimate made
//! here; replace an [E] value when a better source turns up.

use crate::air_spring::{AirSpring, volume_for_transition};
use crate::end_stop::EndStops;
use crate::friction::SealFriction;
use crate::orifice::{OilDamping, Orifice};
use serde::{Deserialize, Serialize};
use tailhook_interfaces::UnitError;

/// Standard gravity, m/s^2 (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Standard atmosphere, Pa.
pub const STANDARD_ATMOSPHERE: f64 = 101_325.0;

/// Every parameter of one gear, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GearParams {
    /// Strut axis in the body frame, unit vector from the attach point
    /// towards the axle, 1. Default (0, 0, -1): straight down.
    pub axis_body: [f64; 3],
    /// Attach point to axle centre at full extension L0, m. Default 1.0 [E].
    pub length_extended: f64,
    /// Unsprung mass m_u (lower strut, axle, wheel, tire), kg. Default 80 [E].
    pub unsprung_mass: f64,
    /// Air spring: area 0.01 m^2 [E], precharges 1.03 / 8.72 MPa gauge [S],
    /// V_L0 for s* = 0.225 m [S], V_H0 = 1e-3 m^3 [E], n = 1.1 [E].
    pub air: AirSpring,
    /// Orifice damping: rho 860 kg/m^3 [S], A_h = 0.01 m^2 [E], orifices
    /// 1.5e-4 / 0.6e-4 m^2 [E], Cd 0.8 [E], no return-oil chamber.
    pub oil: OilDamping,
    /// Seal friction: none by default (the data sheet gives none).
    pub friction: SealFriction,
    /// End stops: stroke 0.333 m [S], k = 1e8 N/m, c = 1e5 N.s/m [E].
    pub stops: EndStops,
    /// Stroke at initialization, m.
    pub initial_stroke: f64,
    /// Stroke rate at initialization, m/s.
    pub initial_stroke_rate: f64,
    /// Gravitational acceleration magnitude, m/s^2, acting along deck -z.
    pub gravity: f64,
    /// Largest integrator sub-step, s.
    pub max_substep: f64,
}

impl Default for GearParams {
    fn default() -> Self {
        let area = 0.01;
        let pressure_low0 = 1.03e6 + STANDARD_ATMOSPHERE;
        let pressure_high0 = 8.72e6 + STANDARD_ATMOSPHERE;
        let exponent = 1.1;
        Self {
            axis_body: [0.0, 0.0, -1.0],
            length_extended: 1.0,
            unsprung_mass: 80.0,
            air: AirSpring {
                area,
                pressure_low0,
                volume_low0: volume_for_transition(area, pressure_low0, pressure_high0, exponent, 0.225),
                pressure_high0,
                volume_high0: 1.0e-3,
                exponent,
                atmospheric_pressure: STANDARD_ATMOSPHERE,
            },
            oil: OilDamping {
                oil_density: 860.0,
                hydraulic_area: 0.01,
                main: Orifice {
                    area_compression: 1.5e-4,
                    area_extension: 0.6e-4,
                    cd_compression: 0.8,
                    cd_extension: 0.8,
                },
                return_area: 0.0,
                return_orifice: Orifice {
                    area_compression: 1.0e-4,
                    area_extension: 1.0e-4,
                    cd_compression: 0.8,
                    cd_extension: 0.8,
                },
            },
            friction: SealFriction { coefficient: 0.0, seal_force: 0.0, velocity: 0.01 },
            stops: EndStops { stroke_max: 0.333, stiffness: 1e8, damping: 1e5 },
            initial_stroke: 0.0,
            initial_stroke_rate: 0.0,
            gravity: STANDARD_GRAVITY,
            max_substep: 1e-4,
        }
    }
}

fn finite(name: &str, x: f64, unit: &str) -> Result<f64, UnitError> {
    if x.is_finite() { Ok(x) } else { Err(UnitError::parameter(name, x, &format!("a finite value in {unit}"))) }
}

fn positive(name: &str, x: f64, unit: &str) -> Result<f64, UnitError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(UnitError::parameter(name, x, &format!("a positive finite value in {unit}")))
    }
}

fn non_negative(name: &str, x: f64, unit: &str) -> Result<f64, UnitError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(UnitError::parameter(name, x, &format!("a finite value >= 0 in {unit}")))
    }
}

fn discharge(name: &str, x: f64) -> Result<f64, UnitError> {
    if x > 0.0 && x <= 1.0 {
        Ok(x)
    } else {
        Err(UnitError::parameter(name, x, "a discharge coefficient in (0, 1] (typically 0.6-0.95)"))
    }
}

impl GearParams {
    /// Total stroke, m.
    pub fn stroke_max(&self) -> f64 {
        self.stops.stroke_max
    }

    /// Refuses non-physical values with an error naming the parameter (by
    /// its FMI variable name); normalizes an axis that is a unit vector to
    /// round-off (|norm - 1| < 1e-9).
    pub fn validated(mut self) -> Result<Self, UnitError> {
        let axis = self.axis_body;
        let norm = axis.iter().map(|c| c * c).sum::<f64>().sqrt();
        if !(norm.is_finite() && (norm - 1.0).abs() < 1e-9) {
            return Err(UnitError::parameter(
                "axis_body",
                format!("{axis:?} (norm {norm})"),
                "a unit vector in the body frame, from the attach point towards the axle",
            ));
        }
        self.axis_body = axis.map(|c| c / norm);

        let stroke_max = positive("stroke_max", self.stops.stroke_max, "m")?;
        let l0 = positive("length_extended", self.length_extended, "m")?;
        if l0 <= stroke_max {
            return Err(UnitError::parameter(
                "length_extended",
                l0,
                &format!(
                    "a length in m greater than stroke_max = {stroke_max} m (the axle would pass the attach point)"
                ),
            ));
        }
        positive("unsprung_mass", self.unsprung_mass, "kg")?;

        let a = &self.air;
        let area = positive("piston_area", a.area, "m2")?;
        positive("atmospheric_pressure", a.atmospheric_pressure, "Pa (absolute)")?;
        let p_l0 = positive("pressure_low0", a.pressure_low0, "Pa (absolute)")?;
        let p_h0 = positive("pressure_high0", a.pressure_high0, "Pa (absolute)")?;
        if p_h0 <= p_l0 {
            return Err(UnitError::parameter(
                "pressure_high0",
                p_h0,
                &format!(
                    "an absolute pressure in Pa above pressure_low0 = {p_l0} Pa (the high chamber must engage later)"
                ),
            ));
        }
        let n = a.exponent;
        if !(n.is_finite() && (1.0..=5.0 / 3.0).contains(&n)) {
            return Err(UnitError::parameter(
                "polytropic_exponent",
                n,
                "a value in [1, 5/3] (1 isothermal, 1.4 adiabatic nitrogen)",
            ));
        }
        let v_l0 = positive("volume_low0", a.volume_low0, "m3")?;
        let v_h0 = positive("volume_high0", a.volume_high0, "m3")?;
        // The gas must keep a volume over the whole stroke. Before s* the low
        // chamber holds V_L0 - A s > V_L0 (p_L0/p_H0)^(1/n) > 0 by construction;
        // after s*, V_L* + V_H0 - A (S - s*) = V_L0 + V_H0 - A S.
        if a.gas_volume(stroke_max) <= 0.0 {
            let (name, value) =
                if a.transition_stroke() >= stroke_max { ("volume_low0", v_l0) } else { ("volume_high0", v_h0) };
            return Err(UnitError::parameter(
                name,
                value,
                &format!(
                    "volume_low0 + volume_high0 > piston_area * stroke_max = {} m3 (the gas would be compressed to zero volume within the stroke)",
                    area * stroke_max
                ),
            ));
        }

        let o = &self.oil;
        positive("oil_density", o.oil_density, "kg/m3")?;
        positive("hydraulic_area", o.hydraulic_area, "m2")?;
        positive("orifice_area_compression", o.main.area_compression, "m2")?;
        positive("orifice_area_extension", o.main.area_extension, "m2")?;
        discharge("discharge_coefficient_compression", o.main.cd_compression)?;
        discharge("discharge_coefficient_extension", o.main.cd_extension)?;
        non_negative("return_area", o.return_area, "m2")?;
        positive("return_orifice_area_compression", o.return_orifice.area_compression, "m2")?;
        positive("return_orifice_area_extension", o.return_orifice.area_extension, "m2")?;
        discharge("return_discharge_coefficient_compression", o.return_orifice.cd_compression)?;
        discharge("return_discharge_coefficient_extension", o.return_orifice.cd_extension)?;

        non_negative("friction_coefficient", self.friction.coefficient, "1")?;
        non_negative("seal_friction", self.friction.seal_force, "N")?;
        positive("friction_velocity", self.friction.velocity, "m/s")?;
        positive("stop_stiffness", self.stops.stiffness, "N/m")?;
        non_negative("stop_damping", self.stops.damping, "N.s/m")?;

        let s0 = self.initial_stroke;
        if !(0.0..=stroke_max).contains(&s0) {
            return Err(UnitError::parameter("initial_stroke", s0, &format!("a stroke in m within [0, {stroke_max}]")));
        }
        finite("initial_stroke_rate", self.initial_stroke_rate, "m/s")?;
        non_negative("gravity", self.gravity, "m/s2")?;
        positive("max_substep", self.max_substep, "s")?;
        Ok(self)
    }
}
