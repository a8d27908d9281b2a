//! The `tire-point` parameters: declaration (names, SI units, defaults) and
//! the checks that refuse non-physical values.
//!
//! Defaults describe an F/A-18-class main tire, 30x11.5-14.5 (30 in outer
//! diameter, 11.5 in section width, 14.5 in rim), per
//! docs/parameters.md, "Tires"; [E] marks an engineering
//! estimate to replace when a measured value turns up.

use crate::slip::SlipCurves;
use crate::vertical::VerticalLaw;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::{IntegerRef, RealRef, UnitError, Values, VariableTable};

/// Value references of the parameters.
#[derive(Debug, Clone)]
pub struct ParameterPorts {
    radius: RealRef,
    width: RealRef,
    inflation_pressure: RealRef,
    stiffness_model: IntegerRef,
    carcass_stiffness: RealRef,
    vertical_stiffness: RealRef,
    vertical_damping: RealRef,
    wheel_inertia: RealRef,
    friction_coefficient: RealRef,
    b_x: RealRef,
    c_x: RealRef,
    b_y: RealRef,
    c_y: RealRef,
    slip_velocity_floor: RealRef,
    bearing_friction_torque: RealRef,
    deck_height: RealRef,
    initial_spin: RealRef,
    max_substep: RealRef,
}

/// Validated parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TireParameters {
    /// Unloaded outer radius R0, m. Default 0.381 (30 in diameter).
    pub radius: f64,
    /// Section width W, m (0 < W <= 2 R0). Default 0.292 (11.5 in).
    pub width: f64,
    /// Elastic normal-load law, from `stiffness_model` and its parameters.
    pub law: VerticalLaw,
    /// Vertical damping c_v, N.s/m. Default 4000 [E]: about 10 % of critical
    /// for a 100 kg unsprung mass on the pressure law's 3.6e6 N/m.
    pub vertical_damping: f64,
    /// Wheel + tire polar moment of inertia I_w, kg.m2. Default 3.0 [E]: 45 kg
    /// of wheel and tire, about 32 kg of it tire lying between the 0.184 m bead
    /// seat and the 0.381 m tread, gives a radius of gyration near 0.26 m.
    pub wheel_inertia: f64,
    /// Slip curves: friction coefficient (default 0.7 [E], non-skid deck
    /// coating) and magic-formula factors (defaults B_x 10, C_x 1.9, B_y 8
    /// 1/rad, C_y 1.3 [E], typical passenger-to-aircraft tire shapes).
    pub curves: SlipCurves,
    /// Slip velocity floor v_floor, m/s. Default 1.0.
    pub slip_velocity_floor: f64,
    /// Bearing (and brake drag) friction torque magnitude, N.m. Default 0.
    pub bearing_friction_torque: f64,
    /// Deck surface height in D, m. Default 0.
    pub deck_height: f64,
    /// Wheel spin relative to the axle at the start, rad/s. Default 0
    /// (a non-rotating wheel at touchdown).
    pub initial_spin: f64,
    /// Longest internal sub-step, s. Default 2e-5: well below the spin-up
    /// time constant (about 1e-3 s at 80 kN, 60 m/s) and the tire's vertical
    /// period with an unsprung mass (about 3e-2 s), so the sub-stepped
    /// inputs resolve the touchdown.
    pub max_substep: f64,
}

fn finite(values: &Values, r: RealRef, name: &str, expected: &str) -> Result<f64, UnitError> {
    let x = values.real(r);
    if x.is_finite() { Ok(x) } else { Err(UnitError::parameter(name, x, expected)) }
}

fn positive(values: &Values, r: RealRef, name: &str, expected: &str) -> Result<f64, UnitError> {
    let x = values.real(r);
    if x.is_finite() && x > 0.0 { Ok(x) } else { Err(UnitError::parameter(name, x, expected)) }
}

fn non_negative(values: &Values, r: RealRef, name: &str, expected: &str) -> Result<f64, UnitError> {
    let x = values.real(r);
    if x.is_finite() && x >= 0.0 { Ok(x) } else { Err(UnitError::parameter(name, x, expected)) }
}

/// A magic-formula shape factor: 0 < C <= 2 (above 2 the force reverses at large slip).
fn shape_factor(values: &Values, r: RealRef, name: &str) -> Result<f64, UnitError> {
    let x = values.real(r);
    if x.is_finite() && x > 0.0 && x <= 2.0 {
        Ok(x)
    } else {
        Err(UnitError::parameter(
            name,
            x,
            "a shape factor 0 < C <= 2 (above 2 the force reverses at large slip and the tire creates energy)",
        ))
    }
}

impl ParameterPorts {
    /// Declares the parameters with their defaults.
    pub fn declare(t: &mut VariableTable) -> Self {
        Self {
            radius: t.parameter("radius", 0.381, "m", "unloaded outer tire radius R0"),
            width: t.parameter("width", 0.292, "m", "tire section width W (<= 2 radius)"),
            inflation_pressure: t.parameter(
                "inflation_pressure",
                2.4e6,
                "Pa",
                "inflation pressure, gauge (stiffness_model 0) [E: about 350 psi]",
            ),
            stiffness_model: t.integer_parameter(
                "stiffness_model",
                0,
                "vertical load law: 0 pressure x elliptic footprint + carcass term, 1 linear",
            ),
            carcass_stiffness: t.parameter(
                "carcass_stiffness",
                0.0,
                "N/m",
                "carcass stiffness added to the pressure law (stiffness_model 0)",
            ),
            vertical_stiffness: t.parameter(
                "vertical_stiffness",
                2.2e6,
                "N/m",
                "linear vertical stiffness, rated load / rated deflection (stiffness_model 1) [E]",
            ),
            vertical_damping: t.parameter("vertical_damping", 4000.0, "N.s/m", "vertical tire damping [E]"),
            wheel_inertia: t.parameter(
                "wheel_inertia",
                3.0,
                "kg.m2",
                "polar moment of inertia of wheel + tire (+ rotating brake parts) [E]",
            ),
            friction_coefficient: t.parameter(
                "friction_coefficient",
                0.7,
                "1",
                "tire-deck friction coefficient (peak of the slip curves) [E: non-skid deck]",
            ),
            b_x: t.parameter("B_x", 10.0, "1", "longitudinal magic-formula stiffness factor [E]"),
            c_x: t.parameter("C_x", 1.9, "1", "longitudinal magic-formula shape factor, 0 < C_x <= 2 [E]"),
            b_y: t.parameter("B_y", 8.0, "1", "lateral magic-formula stiffness factor, per rad of slip angle [E]"),
            c_y: t.parameter("C_y", 1.3, "1", "lateral magic-formula shape factor, 0 < C_y <= 2 [E]"),
            slip_velocity_floor: t.parameter(
                "slip_velocity_floor",
                1.0,
                "m/s",
                "lowest speed the slips are normalized by (keeps them finite at standstill)",
            ),
            bearing_friction_torque: t.parameter(
                "bearing_friction_torque",
                0.0,
                "N.m",
                "friction torque of the wheel bearing against the spin (Coulomb)",
            ),
            deck_height: t.parameter("deck_height", 0.0, "m", "height of the deck surface in the deck frame"),
            initial_spin: t.parameter(
                "initial_spin",
                0.0,
                "rad/s",
                "wheel spin relative to the axle at the start (about +spin axis)",
            ),
            max_substep: t.parameter(
                "max_substep",
                2e-5,
                "s",
                "longest internal sub-step of the spin integration and input sampling",
            ),
        }
    }

    /// Reads and checks the parameters.
    pub fn read(&self, v: &Values) -> Result<TireParameters, UnitError> {
        let radius = positive(v, self.radius, "radius", "a positive finite radius in m")?;
        let width = v.real(self.width);
        if !(width.is_finite() && width > 0.0 && width <= 2.0 * radius) {
            return Err(UnitError::parameter(
                "width",
                width,
                &format!("a section width in m with 0 < width <= 2 radius = {}", 2.0 * radius),
            ));
        }
        let pressure =
            non_negative(v, self.inflation_pressure, "inflation_pressure", "a finite gauge pressure >= 0 in Pa")?;
        let carcass_stiffness =
            non_negative(v, self.carcass_stiffness, "carcass_stiffness", "a finite stiffness >= 0 in N/m")?;
        let model = v.integer(self.stiffness_model);
        let law = match model {
            0 => {
                if pressure == 0.0 && carcass_stiffness == 0.0 {
                    return Err(UnitError::parameter(
                        "inflation_pressure",
                        pressure,
                        "a positive pressure (or a positive carcass_stiffness): with both zero the tire carries no load",
                    ));
                }
                VerticalLaw::PressureFootprint { pressure, diameter: 2.0 * radius, width, carcass_stiffness }
            }
            1 => VerticalLaw::Linear {
                stiffness: positive(
                    v,
                    self.vertical_stiffness,
                    "vertical_stiffness",
                    "a positive finite stiffness in N/m (stiffness_model 1)",
                )?,
            },
            _ => {
                return Err(UnitError::parameter("stiffness_model", model, "0 (pressure x footprint) or 1 (linear)"));
            }
        };
        if model == 0 {
            // Unused by the pressure law, but a scenario should not carry nonsense.
            non_negative(v, self.vertical_stiffness, "vertical_stiffness", "a finite stiffness >= 0 in N/m")?;
        }
        let curves = SlipCurves {
            mu: non_negative(v, self.friction_coefficient, "friction_coefficient", "a finite coefficient >= 0")?,
            b_x: positive(v, self.b_x, "B_x", "a positive finite stiffness factor")?,
            c_x: shape_factor(v, self.c_x, "C_x")?,
            b_y: positive(v, self.b_y, "B_y", "a positive finite stiffness factor")?,
            c_y: shape_factor(v, self.c_y, "C_y")?,
        };
        Ok(TireParameters {
            radius,
            width,
            law,
            vertical_damping: non_negative(
                v,
                self.vertical_damping,
                "vertical_damping",
                "a finite damping >= 0 in N.s/m",
            )?,
            wheel_inertia: positive(v, self.wheel_inertia, "wheel_inertia", "a positive finite inertia in kg.m2")?,
            curves,
            slip_velocity_floor: positive(
                v,
                self.slip_velocity_floor,
                "slip_velocity_floor",
                "a positive finite speed in m/s",
            )?,
            bearing_friction_torque: non_negative(
                v,
                self.bearing_friction_torque,
                "bearing_friction_torque",
                "a finite torque >= 0 in N.m",
            )?,
            deck_height: finite(v, self.deck_height, "deck_height", "a finite height in m")?,
            initial_spin: finite(v, self.initial_spin, "initial_spin", "a finite spin rate in rad/s")?,
            max_substep: positive(v, self.max_substep, "max_substep", "a positive finite time step in s")?,
        })
    }
}
