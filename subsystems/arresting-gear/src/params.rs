//! Every parameter of the MK7-3 gear as one validated value, SI units.
//!
//! Tags as in docs/parameters.md: [P] seed paper, [S] public source,
//! [E] engineering estimate made here. The defaults are the MK7-3 set for
//! this case (16.5 t UAV engaging at 60 m/s with 14 t thrust, seed 4.1).

use crate::damper::SpringDamper;
use serde::{Deserialize, Serialize};

/// Standard gravity, m/s^2 (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// Standard atmosphere, Pa.
pub const STANDARD_ATMOSPHERE: f64 = 101_325.0;

/// Every parameter of the arresting gear, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArrestingGearParams {
    // --- geometry and reeving ---
    /// Half the distance between the two deck sheaves, m (sheaves at
    /// y = -half_span and +half_span). Default 18 [E]: the seed gives no
    /// span; MK7 deck sheaves are roughly 36 m apart.
    pub half_span: f64,
    /// Reeving ratio N (parts of each purchase cable between the engine's
    /// sheave blocks), 1. Default 18 [E] (344 ft runout over a 19 ft stroke).
    pub reeving_ratio: u32,
    /// Sheaves of one purchase cable outside the engine's blocks (deck sheave,
    /// fairleads, damper sheave), 1. Default 7 [P/E]: the seed's 48 sheaves
    /// for two cables less 2 (N - 1) in the blocks.
    pub lead_sheaves: u32,
    /// Sheaves passed from the deck sheave (counted) before the damper sheave,
    /// 1. Default 2 [E] (deck sheave and one fairlead).
    pub damper_sheave_position: u32,
    /// Dynamic cable-sheave friction coefficient at the sheave pin, 1.
    /// Default 0.2 [S] (a commercial arresting-gear code's practice).
    pub sheave_friction: f64,
    /// Pin (bearing) radius over sheave pitch radius, 1. Default 0.0125 [E]:
    /// with the friction above a sheave passes T (1 - 2 mu r/R) = 0.995 T.
    pub sheave_pin_ratio: f64,
    /// Rotational inertia of one sheave reflected to its rim, J / R^2, kg.
    /// Default 30 [E] (a 60 kg steel disc sheave).
    pub sheave_equivalent_mass: f64,

    // --- purchase cables (1-7/16 in, 6x31) ---
    /// Axial stiffness EA of the fully bedded rope, N. Default 45e6 [E]:
    /// the pendant's 36-45 MN scaled by (36.5 / 34.9)^2 at the lower modulus.
    pub cable_ea: f64,
    /// Bedding-in strain eps_t over which the tangent stiffness rises from 0
    /// to EA (strand seating), 1. Default 0.002 [E].
    pub cable_bedding_strain: f64,
    /// Mass per metre, kg/m. Default 4.9 [E] (pendant 4.2-4.7 scaled by area).
    pub cable_mass_per_length: f64,
    /// Breaking strength, N (reported, checked against peaks by the caller).
    /// Default 956e3 [S] (Navy ABE manual, polyester core).
    pub cable_breaking_strength: f64,
    /// Purchase cable run from a deck sheave to the engine, m. Default 60 [E].
    pub lead_length: f64,
    /// Length of one part between the engine's fixed and moving blocks, m.
    /// Default 9 [E] (must exceed the ram stroke).
    pub block_spacing: f64,

    // --- engine ---
    /// Ram area A_ram, m^2. Default 0.3 [E] (0.62 m bore): 27 MPa in the
    /// main phase of this case.
    pub ram_area: f64,
    /// Usable ram / crosshead stroke, m. Default 5.8 [S] (19 ft).
    pub ram_stroke: f64,
    /// Ram, crosshead and moving sheave block mass, kg. Default 4500 [E].
    pub crosshead_mass: f64,
    /// Penalty stiffness of the ram's two stroke stops, N/m. Default 1e9 [E].
    pub ram_stop_stiffness: f64,
    /// Viscous damping while a ram stop is penetrated, N s/m. Default 1e6 [E].
    pub ram_stop_damping: f64,
    /// Working fluid density rho, kg/m^3. Default 1075 [S/E] (glycol-water).
    pub fluid_density: f64,
    /// Valve discharge coefficient Cd, 1. Default 0.7 [E].
    pub discharge_coefficient: f64,
    /// Fully open valve area, m^2. Default 0.02 [E].
    pub valve_area_max: f64,
    /// Closed valve leak area, m^2. Default 1e-5 [E] (keeps the orifice law finite).
    pub valve_area_min: f64,
    /// Accumulator gas pre-charge, absolute, Pa. Default 2.8e6 [E] (about 400 psi).
    pub accumulator_precharge: f64,
    /// Accumulator gas volume at pre-charge, m^3. Default 5.0 [E]: the ram
    /// displaces at most 1.74 m^3, so the gas at most triples its pressure.
    pub accumulator_volume: f64,
    /// Polytropic exponent n of the gas, 1. Default 1.3 [E] (fast compression).
    pub polytropic_exponent: f64,
    /// Ambient pressure on the ram's back, Pa.
    pub atmospheric_pressure: f64,

    // --- dampers ---
    /// Damper sheave installation (one per deck sheave).
    pub sheave_damper: SpringDamper,
    /// Cable anchor damper (one per purchase cable dead end).
    pub anchor_damper: SpringDamper,

    // --- cam (constant runout valve) design point ---
    /// Weight setting: aircraft mass the cam is set for, kg. Default 16500 [P].
    pub weight_setting: f64,
    /// Design engagement speed, m/s. Default 60 [P].
    pub design_engagement_speed: f64,
    /// Design runout, m. Default 94 [S/E]: the 104 m (344 ft) of the MK7
    /// rating less a 10 m margin for the dynamic lag of the cam.
    pub design_runout: f64,
    /// Thrust the design aircraft keeps during the arrest, N. Default
    /// 137.3e3 [P] (14 t, seed 2.2.1).
    pub design_thrust: f64,
    /// Purchase cable tension cap of the design law, N. Default 400e3 [E]:
    /// near engagement the cable angle is small and a constant deceleration
    /// would need unbounded tension; the law caps it (42 % of breaking).
    pub design_tension_cap: f64,
}

impl Default for ArrestingGearParams {
    fn default() -> Self {
        Self {
            half_span: 18.0,
            reeving_ratio: 18,
            lead_sheaves: 7,
            damper_sheave_position: 2,
            sheave_friction: 0.2,
            sheave_pin_ratio: 0.0125,
            sheave_equivalent_mass: 30.0,
            cable_ea: 45e6,
            cable_bedding_strain: 0.002,
            cable_mass_per_length: 4.9,
            cable_breaking_strength: 956e3,
            lead_length: 60.0,
            block_spacing: 9.0,
            ram_area: 0.3,
            ram_stroke: 5.8,
            crosshead_mass: 4500.0,
            ram_stop_stiffness: 1e9,
            ram_stop_damping: 1e6,
            fluid_density: 1075.0,
            discharge_coefficient: 0.7,
            valve_area_max: 0.02,
            valve_area_min: 1e-5,
            accumulator_precharge: 2.8e6,
            accumulator_volume: 5.0,
            polytropic_exponent: 1.3,
            atmospheric_pressure: STANDARD_ATMOSPHERE,
            sheave_damper: SpringDamper::sheave_default(),
            anchor_damper: SpringDamper::anchor_default(),
            weight_setting: 16500.0,
            design_engagement_speed: 60.0,
            design_runout: 94.0,
            design_thrust: 14e3 * STANDARD_GRAVITY,
            design_tension_cap: 400e3,
        }
    }
}

/// `parameter "name" = value: expected ...`, the house error format.
pub(crate) fn error(name: &str, value: impl std::fmt::Display, expected: &str) -> String {
    format!("parameter \"{name}\" = {value}: expected {expected}")
}

pub(crate) fn positive(name: &str, x: f64, unit: &str) -> Result<(), String> {
    if x.is_finite() && x > 0.0 { Ok(()) } else { Err(error(name, x, &format!("a finite value > 0 ({unit})"))) }
}

pub(crate) fn non_negative(name: &str, x: f64, unit: &str) -> Result<(), String> {
    if x.is_finite() && x >= 0.0 { Ok(()) } else { Err(error(name, x, &format!("a finite value >= 0 ({unit})"))) }
}

impl ArrestingGearParams {
    /// Checks every parameter; the message names the field and what was expected.
    pub fn validate(&self) -> Result<(), String> {
        positive("half_span", self.half_span, "m")?;
        if self.reeving_ratio < 1 {
            return Err(error("reeving_ratio", self.reeving_ratio, "an integer >= 1"));
        }
        if self.lead_sheaves < 1 {
            return Err(error("lead_sheaves", self.lead_sheaves, "an integer >= 1 (the deck sheave)"));
        }
        if self.damper_sheave_position >= self.lead_sheaves {
            return Err(error(
                "damper_sheave_position",
                self.damper_sheave_position,
                &format!("an integer < lead_sheaves = {}", self.lead_sheaves),
            ));
        }
        non_negative("sheave_friction", self.sheave_friction, "1")?;
        non_negative("sheave_pin_ratio", self.sheave_pin_ratio, "1")?;
        let loss = 2.0 * self.sheave_friction * self.sheave_pin_ratio;
        if loss >= 0.5 {
            return Err(error(
                "sheave_pin_ratio",
                self.sheave_pin_ratio,
                "2 sheave_friction sheave_pin_ratio < 0.5 (a sheave passes more than half the tension)",
            ));
        }
        non_negative("sheave_equivalent_mass", self.sheave_equivalent_mass, "kg")?;
        positive("cable_ea", self.cable_ea, "N")?;
        non_negative("cable_bedding_strain", self.cable_bedding_strain, "1")?;
        positive("cable_mass_per_length", self.cable_mass_per_length, "kg/m")?;
        positive("cable_breaking_strength", self.cable_breaking_strength, "N")?;
        positive("lead_length", self.lead_length, "m")?;
        positive("ram_stroke", self.ram_stroke, "m")?;
        positive("block_spacing", self.block_spacing, "m")?;
        if self.block_spacing <= self.ram_stroke {
            return Err(error("block_spacing", self.block_spacing, &format!("> ram_stroke = {} m", self.ram_stroke)));
        }
        positive("ram_area", self.ram_area, "m^2")?;
        non_negative("crosshead_mass", self.crosshead_mass, "kg")?;
        positive("ram_stop_stiffness", self.ram_stop_stiffness, "N/m")?;
        non_negative("ram_stop_damping", self.ram_stop_damping, "N s/m")?;
        positive("fluid_density", self.fluid_density, "kg/m^3")?;
        positive("discharge_coefficient", self.discharge_coefficient, "1")?;
        positive("valve_area_min", self.valve_area_min, "m^2")?;
        if !(self.valve_area_max.is_finite() && self.valve_area_max >= self.valve_area_min) {
            return Err(error(
                "valve_area_max",
                self.valve_area_max,
                &format!(">= valve_area_min = {} m^2", self.valve_area_min),
            ));
        }
        positive("accumulator_precharge", self.accumulator_precharge, "Pa")?;
        positive("accumulator_volume", self.accumulator_volume, "m^3")?;
        let displaced = self.ram_area * self.ram_stroke;
        if self.accumulator_volume <= displaced {
            return Err(error(
                "accumulator_volume",
                self.accumulator_volume,
                &format!("> ram_area * ram_stroke = {displaced} m^3 (the fluid the ram displaces over its stroke)"),
            ));
        }
        positive("polytropic_exponent", self.polytropic_exponent, "1")?;
        if self.polytropic_exponent == 1.0 {
            return Err(error("polytropic_exponent", 1.0, "n != 1 (use 1.0001 for isothermal)"));
        }
        non_negative("atmospheric_pressure", self.atmospheric_pressure, "Pa")?;
        self.sheave_damper.validate("sheave_damper")?;
        self.anchor_damper.validate("anchor_damper")?;
        positive("weight_setting", self.weight_setting, "kg")?;
        positive("design_engagement_speed", self.design_engagement_speed, "m/s")?;
        positive("design_runout", self.design_runout, "m")?;
        non_negative("design_thrust", self.design_thrust, "N")?;
        positive("design_tension_cap", self.design_tension_cap, "N")?;
        // The design point must be reachable: designing the cam names the
        // design parameter that makes it impossible.
        let reeving = crate::reeving::Reeving::new(self);
        let rope = crate::rope::RopeLaw {
            ea: self.cable_ea,
            bedding_strain: self.cable_bedding_strain,
            length: reeving.cable_length,
        };
        crate::cam::CamLaw::design(self, &reeving, &rope, &crate::engine::Engine::new(self)).map(|_| ())
    }
}
