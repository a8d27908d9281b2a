//! The `tire-point` parameters: the shared tire template (data-book sheet,
//! inflation, wheel inertia, friction, deck; tailhook-tire-template) under
//! no prefix, then the point model's own (its vertical law, damping, slip
//! curves, sub-step), in the one declaration mechanism every unit uses
//! ([`ParameterTable`]), and the checks that refuse non-physical values.
//!
//! Defaults: the F/A-18A-D main tire 30x11.5-14.5 at its rated 245 psi
//! (docs/parameters.md "Tires"); [E] marks an engineering estimate.

use crate::slip::SlipCurves;
use crate::vertical::VerticalLaw;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::{DeclaredParameters, ParameterTable, UnitError, Values, VariableTable};
use tailhook_tire_template::TireTemplate;

/// The parameters as declared (one field per FMI parameter).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointTireInputs {
    /// What every tire level shares.
    pub template: TireTemplate,
    /// `stiffness_model`: 0 the data-book law (default), 1 linear, 2
    /// pressure x elliptic footprint ([`crate::vertical`]).
    pub stiffness_model: i32,
    /// `carcass_stiffness`, N/m, added to the footprint law (model 2). Default 0.
    pub carcass_stiffness: f64,
    /// `vertical_stiffness`, N/m, of the linear law (model 1). Default
    /// 1.843e6 [S rule]: the sheet's rated load over its rated deflection,
    /// 111.2 kN / 60.3 mm.
    pub vertical_stiffness: f64,
    /// `vertical_damping` c_v, N.s/m. Default 4000 [E]: about 10 % of
    /// critical for a 100 kg unsprung mass on 3.6e6 N/m.
    pub vertical_damping: f64,
    /// `B_x`, longitudinal magic-formula stiffness factor, 1. Default 19
    /// [E]: with C_x = 1 the slip stiffness B_x C_x mu F_z = 13.3 F_z per
    /// unit slip, what B_x 10, C_x 1.9 gave before.
    pub b_x: f64,
    /// `C_x`, longitudinal shape factor, 0 < C_x <= 2. Default 1 [R]: the
    /// curve rises to mu F_z and stays there (0.9986 mu F_z at a locked
    /// wheel), so the tire slides at the template's Coulomb friction, as
    /// tire-fe's tread does. The earlier 1.9 [E] fell to 0.34 mu F_z at a
    /// locked wheel: a third of tire-fe's spin-up drag (docs/calibration.md
    /// entry 26).
    pub c_x: f64,
    /// `B_y`, lateral stiffness factor, 1/rad. Default 8 [E].
    pub b_y: f64,
    /// `C_y`, lateral shape factor, 0 < C_y <= 2. Default 1.3 [E].
    pub c_y: f64,
    /// `rolling_resistance` f_r, 1: the footprint's hysteresis as a torque
    /// `f_r F_z R_e` on the wheel against its spin, so a freely rolling
    /// tire drags with `f_r F_z`. Default 0.02 [E]: the coefficient usually
    /// taken for aircraft tires on a hard runway in take-off estimates; the
    /// FE tire's hysteresis (mass and contact damping) gives its own.
    pub rolling_resistance: f64,
    /// `max_substep`, s. Default 2e-5: well below the spin-up time constant
    /// (about 1e-3 s at 80 kN, 60 m/s) and the tire's vertical period with
    /// an unsprung mass (about 3e-2 s).
    pub max_substep: f64,
}

impl Default for PointTireInputs {
    fn default() -> Self {
        let template = TireTemplate::default();
        let sheet = template.data_book;
        Self {
            template,
            stiffness_model: 0,
            carcass_stiffness: 0.0,
            vertical_stiffness: sheet.rated_load / sheet.rated_deflection(),
            vertical_damping: 4000.0,
            b_x: 19.0,
            c_x: 1.0,
            b_y: 8.0,
            c_y: 1.3,
            rolling_resistance: 0.02,
            max_substep: 2e-5,
        }
    }
}

/// Validated parameters, as the model uses them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TireParameters {
    /// Unloaded outer radius R0 (outside_diameter / 2), m.
    pub radius: f64,
    /// The data book's deflection at the bottoming load, m: no tire starts
    /// deflected past it.
    pub bottoming_deflection: f64,
    /// Section width W, m.
    pub width: f64,
    /// Elastic normal-load law.
    pub law: VerticalLaw,
    /// Vertical damping, N.s/m.
    pub vertical_damping: f64,
    /// Whole-wheel polar inertia, kg.m2.
    pub wheel_inertia: f64,
    /// Slip curves.
    pub curves: SlipCurves,
    /// Slip velocity floor, m/s.
    pub slip_velocity_floor: f64,
    /// Bearing friction torque, N.m.
    pub bearing_friction_torque: f64,
    /// Deck height, m.
    pub deck_height: f64,
    /// Initial relative spin, rad/s.
    pub initial_spin: f64,
    /// Rolling resistance coefficient f_r, 1.
    pub rolling_resistance: f64,
    /// Longest sub-step, s.
    pub max_substep: f64,
}

/// The declaration table.
fn table() -> ParameterTable<PointTireInputs> {
    type P = PointTireInputs;
    let mut t = ParameterTable::new();
    t.nest("", TireTemplate::table(), |p: &mut P| &mut p.template);
    t.integer(
        "stiffness_model",
        "vertical load law: 0 through the data book's rated and bottoming points, 1 linear, 2 pressure x footprint",
        |p: &mut P| &mut p.stiffness_model,
    );
    let rows: [tailhook_tire_template::RealRow<P>; 9] = [
        ("carcass_stiffness", "N/m", "carcass stiffness added to the footprint law (stiffness_model 2)", |p| {
            &mut p.carcass_stiffness
        }),
        ("vertical_stiffness", "N/m", "linear vertical stiffness (stiffness_model 1)", |p| &mut p.vertical_stiffness),
        ("vertical_damping", "N.s/m", "vertical tire damping [E]", |p| &mut p.vertical_damping),
        ("B_x", "1", "longitudinal magic-formula stiffness factor [E]", |p| &mut p.b_x),
        ("C_x", "1", "longitudinal magic-formula shape factor, 0 < C_x <= 2 (1: slides at mu) [C 26]", |p| &mut p.c_x),
        ("B_y", "1", "lateral magic-formula stiffness factor, per rad of slip angle [E]", |p| &mut p.b_y),
        ("C_y", "1", "lateral magic-formula shape factor, 0 < C_y <= 2 [E]", |p| &mut p.c_y),
        (
            "rolling_resistance",
            "1",
            "rolling resistance coefficient: drag over load of a freely rolling tire [E]",
            |p| &mut p.rolling_resistance,
        ),
        ("max_substep", "s", "longest internal sub-step of the spin integration and input sampling", |p| {
            &mut p.max_substep
        }),
    ];
    for (name, unit, what, field) in rows {
        t.real(name, unit, what, field);
    }
    t
}

/// A magic-formula shape factor: 0 < C <= 2 (above 2 the force reverses at large slip).
fn shape_factor(x: f64, name: &str) -> Result<f64, UnitError> {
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

fn checked(x: f64, name: &str, ok: bool, expected: &str) -> Result<f64, UnitError> {
    if x.is_finite() && ok { Ok(x) } else { Err(UnitError::parameter(name, x, expected)) }
}

/// Value references of the parameters.
#[derive(Debug, Clone)]
pub struct ParameterPorts(DeclaredParameters<PointTireInputs>);

impl ParameterPorts {
    /// Declares the parameters with their defaults.
    pub fn declare(t: &mut VariableTable) -> Self {
        Self(table().declare(t, &PointTireInputs::default()))
    }

    /// Reads and checks the parameters.
    pub fn read(&self, v: &Values) -> Result<TireParameters, UnitError> {
        let mut p = PointTireInputs::default();
        self.0.read(v, &mut p)?;
        let tp = &p.template;
        tp.check()?;
        let sheet = &tp.data_book;
        let carcass =
            checked(p.carcass_stiffness, "carcass_stiffness", p.carcass_stiffness >= 0.0, "a stiffness >= 0 in N/m")?;
        checked(p.vertical_stiffness, "vertical_stiffness", p.vertical_stiffness >= 0.0, "a stiffness >= 0 in N/m")?;
        let law = match p.stiffness_model {
            0 => VerticalLaw::through_data_book(sheet, tp.inflation_pressure)
                .map_err(|e| UnitError::new(format!("parameters \"rated_load\"/\"bottoming_load\": {e}")))?,
            1 => VerticalLaw::Linear {
                stiffness: checked(
                    p.vertical_stiffness,
                    "vertical_stiffness",
                    p.vertical_stiffness > 0.0,
                    "a positive stiffness in N/m (stiffness_model 1)",
                )?,
            },
            2 => VerticalLaw::PressureFootprint {
                pressure: tp.inflation_pressure,
                diameter: sheet.outside_diameter,
                width: sheet.section_width,
                carcass_stiffness: carcass,
            },
            m => {
                return Err(UnitError::parameter(
                    "stiffness_model",
                    m,
                    "0 (data book), 1 (linear) or 2 (pressure x footprint)",
                ));
            }
        };
        let curves = SlipCurves {
            mu: tp.friction_coefficient,
            b_x: checked(p.b_x, "B_x", p.b_x > 0.0, "a positive finite stiffness factor")?,
            c_x: shape_factor(p.c_x, "C_x")?,
            b_y: checked(p.b_y, "B_y", p.b_y > 0.0, "a positive finite stiffness factor")?,
            c_y: shape_factor(p.c_y, "C_y")?,
        };
        Ok(TireParameters {
            radius: sheet.radius(),
            bottoming_deflection: sheet.bottoming_deflection(),
            width: sheet.section_width,
            law,
            vertical_damping: checked(
                p.vertical_damping,
                "vertical_damping",
                p.vertical_damping >= 0.0,
                "a damping >= 0 in N.s/m",
            )?,
            wheel_inertia: tp.wheel_inertia,
            curves,
            slip_velocity_floor: tp.slip_velocity_floor,
            bearing_friction_torque: tp.bearing_friction_torque,
            deck_height: tp.deck_height,
            initial_spin: tp.initial_spin,
            rolling_resistance: checked(
                p.rolling_resistance,
                "rolling_resistance",
                (0.0..0.5).contains(&p.rolling_resistance),
                "a coefficient 0 <= f_r < 0.5",
            )?,
            max_substep: checked(p.max_substep, "max_substep", p.max_substep > 0.0, "a positive time step in s")?,
        })
    }
}
