//! The `tire-fe` parameters: declaration (names, SI units, defaults, source
//! tags) and the checks that refuse non-physical values.
//!
//! The shared tire template (tailhook-tire-template: the data-book sheet,
//! inflation, whole-wheel inertia, friction, deck) comes first under no
//! prefix, exactly as `tire-point` declares it, so a scenario swaps the two
//! by the plugin name and keeps the tire. The mesh's section comes from the
//! sheet: outer radius, section width, bead seat and rim width as the data
//! book gives them. Point-model parameters (vertical law, magic formula)
//! have no meaning for a mesh and are not declared: load-deflection and slip
//! come out of the model.
//!
//! Defaults: the F/A-18A-D main tire 30x11.5-14.5 at its rated 245 psi
//! (docs/parameters.md, "Tires"). Tags: [P] seed paper, [S] public source,
//! [E] engineering estimate, [C n] docs/calibration.md entry n.

use crate::material::MooneyRivlin;
use crate::mesh::MeshSpec;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::{DeclaredParameters, ParameterTable, UnitError, Values, VariableTable};
use tailhook_tire_template::TireTemplate;

/// Validated parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TireFeParameters {
    /// Mesh geometry and counts: outer radius, section width, bead-seat
    /// radius and rim width from the sheet; `tread_thickness` (m, the
    /// crown's rubber: default 0 takes the bottoming rule,
    /// loaded_radius_bottoming - flange tip radius, 48.3 mm on the main
    /// tire [C 22]), `sidewall_thickness` (m; default 0.025, the main
    /// tire's, matched per tire to its sheet: 14 mm on the nose tire, in
    /// its set's `[tire-fe]` rows [C 23]; 0 takes the generic rule, the
    /// ply rating times [`SIDEWALL_PER_PLY`]); counts
    /// `circumferential_elements` (40), `across_elements` (10),
    /// `thickness_elements` (2): the coarse mesh that makes a 1 s landing
    /// cost seconds [E].
    pub mesh: MeshSpec,
    /// Eq. 11 from `mooney_rivlin_a` (Pa, default 1.65e6, the main tire's,
    /// matched with its sidewall to its sheet; 1.05e6 on the nose tire
    /// [C 23]: 1.5 to 2.4 times a tread compound's C10 of 0.7 MPa, for the
    /// cord-rubber sidewall), `mooney_rivlin_b` (Pa, a quarter of A:
    /// 0.4125e6, nose 0.2625e6 [C 23]) and
    /// `poisson_ratio` (default 0.49 [E]: rubber is nearer 0.4995; 0.49 is
    /// the reduced bulk modulus that affords a 10x larger step, and the gas,
    /// not the rubber's bulk, carries the load).
    pub material: MooneyRivlin,
    /// `poisson_ratio`, 1.
    pub poisson_ratio: f64,
    /// `rubber_density`, kg/m3. Default 1400 [E]: rubber 1150 with the
    /// nylon cords and bead wires the hexahedra stand for: 24.8 kg of tire
    /// on the default mesh (a 30x11.5-14.5 weighs about 30 kg).
    pub density: f64,
    /// `carcass_meridional_stiffness`, N/m: membrane stiffness of the
    /// carcass along the bead-to-bead cords. Default 2e7 [E]: the low end
    /// of 24-26 nylon plies of about 1 mm at 1-1.7 MN/m each along a bias
    /// direction. The crown grows 3.7 mm on inflation at 4e7, 7 mm at 2e7,
    /// while the load at the rated deflection moves by only 1 %; 4e7 cuts the
    /// CFL step by a quarter (the cords on the light inner nodes set it).
    pub carcass_meridional: f64,
    /// `carcass_circumferential_stiffness`, N/m. Default 2e7 [E]: a bias
    /// carcass is about as stiff both ways.
    pub carcass_circumferential: f64,
    /// `inflation_pressure`, gauge, Pa (the template's); reached at the end
    /// of the inflation, before the run starts.
    pub inflation_pressure: f64,
    /// `gas_polytropic_exponent`, 1. Default 1.0 [E]: isothermal; 1.4 for
    /// adiabatic nitrogen. Landing compressions are small (a few % of the
    /// volume), so the choice moves the load by well under 1 %.
    pub gas_exponent: f64,
    /// `ambient_pressure`, absolute, Pa. Default 101325 [S: ISA sea level].
    pub ambient_pressure: f64,
    /// Polar inertia of the rigid rim, hub and rotating brake parts, kg.m2:
    /// the template's whole-wheel `wheel_inertia` minus the mesh's own
    /// (set by the model once the mesh is lumped).
    pub wheel_inertia: f64,
    /// The template's whole-wheel `wheel_inertia`, kg.m2.
    pub total_wheel_inertia: f64,
    /// Radius of the rim's flange tips, m: bead seat plus flange height
    /// (the sheet's). The inner surface of a bottoming tire meets them.
    pub flange_radius: f64,
    /// `friction_coefficient`, tire-deck Coulomb mu, 1 (the template's).
    pub friction: f64,
    /// `contact_penalty_factor` f of k = f m / dt^2 per tread node, 1.
    /// Default 0.1 [S: docs/parameters.md, "Contact and time step"].
    pub contact_penalty_factor: f64,
    /// `contact_damping_ratio` xi of seed eq. 4, 1. Default 0.2 [E].
    pub contact_damping_ratio: f64,
    /// `hourglass_coefficient` kappa, 1. Default 0.1 [S: the explicit codes'
    /// usual stiffness hourglass coefficient].
    pub hourglass: f64,
    /// `mass_damping` alpha, 1/s, on velocities relative to the rim's rigid
    /// motion. Default 30 [E]: about 5 % of critical in the tire's first
    /// vertical modes (~50 Hz), standing in for rubber hysteresis.
    pub mass_damping: f64,
    /// `target_step`, s: mass scaling raises each hexahedron's density so
    /// that its critical step reaches this; 0 turns it off. Default 0; the
    /// added mass is an output.
    pub target_step: f64,
    /// `inflation_time`, s: longest duration of each damped inflation at
    /// start (it ends earlier once converged: model.rs,
    /// `INFLATION_RESIDUAL`). Default 0.04 [E]: several time constants of
    /// the inflation's slowest mode at the inflation damping.
    pub inflation_time: f64,
    /// `slip_velocity_floor`, m/s, as tire-point (slip outputs only). Default 1.
    pub slip_velocity_floor: f64,
    /// `bearing_friction_torque`, N.m, Coulomb, against the spin. Default 0.
    pub bearing_friction_torque: f64,
    /// `deck_height`, m. Default 0.
    pub deck_height: f64,
    /// `initial_spin`, rad/s, relative to the axle. Default 0 (touchdown).
    pub initial_spin: f64,
    /// `max_substep`, s: caps the CFL sub-step. Default 1e-4 (the CFL step
    /// governs).
    pub max_substep: f64,
}

/// Sidewall rubber per unit of ply rating, m: 0.9 mm [C 23], a cord ply
/// with its skim rubber (a ply rating counts about one such ply in a
/// nylon bias tire [E]): the rule `sidewall_thickness = 0` takes for a
/// tire with no matched set. With A = 1.05 MPa it places both shipped
/// tires within 4 % of both sheet radii (docs/calibration.md entry 23).
pub const SIDEWALL_PER_PLY: f64 = 0.9e-3;

/// The parameters as declared (one field per FMI parameter).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FeTireInputs {
    /// What every tire level shares.
    pub template: TireTemplate,
    pub tread_thickness: f64,
    pub sidewall_thickness: f64,
    pub mooney_rivlin_a: f64,
    pub mooney_rivlin_b: f64,
    pub poisson_ratio: f64,
    pub rubber_density: f64,
    pub carcass_meridional: f64,
    pub carcass_circumferential: f64,
    pub gas_exponent: f64,
    pub ambient_pressure: f64,
    pub contact_penalty_factor: f64,
    pub contact_damping_ratio: f64,
    pub hourglass: f64,
    pub mass_damping: f64,
    pub target_step: f64,
    pub inflation_time: f64,
    pub max_substep: f64,
    pub circumferential: u32,
    pub across: u32,
    pub through: u32,
}

impl Default for FeTireInputs {
    /// Units, sources and reasons: the fields of [`TireFeParameters`].
    fn default() -> Self {
        Self {
            template: TireTemplate::default(),
            tread_thickness: 0.0,
            sidewall_thickness: 0.025,
            mooney_rivlin_a: 1.65e6,
            mooney_rivlin_b: 0.4125e6,
            poisson_ratio: 0.49,
            rubber_density: 1400.0,
            carcass_meridional: 2e7,
            carcass_circumferential: 2e7,
            gas_exponent: 1.0,
            ambient_pressure: 101_325.0,
            contact_penalty_factor: 0.1,
            contact_damping_ratio: 0.2,
            hourglass: 0.1,
            mass_damping: 30.0,
            target_step: 0.0,
            inflation_time: 0.04,
            max_substep: 1e-4,
            circumferential: 40,
            across: 10,
            through: 2,
        }
    }
}

/// A Real row: name, unit, description, field.
type Row = (&'static str, &'static str, &'static str, fn(&mut FeTireInputs) -> &mut f64);

/// The declaration table: the template, then the mesh's own rows.
fn table() -> ParameterTable<FeTireInputs> {
    type P = FeTireInputs;
    let mut t = ParameterTable::new();
    t.nest("", TireTemplate::table(), |p: &mut P| &mut p.template);
    let rows: [Row; 17] = [
        (
            "tread_thickness",
            "m",
            "rubber thickness at the crown (0: loaded_radius_bottoming - flange tip radius)",
            |p| &mut p.tread_thickness,
        ),
        (
            "sidewall_thickness",
            "m",
            "rubber thickness of the sidewalls, matched per tire (0: ply_rating x 0.9 mm) [C 23]",
            |p| &mut p.sidewall_thickness,
        ),
        ("mooney_rivlin_a", "Pa", "Rivlin constant A of seed eq. 11, matched per tire [C 23]", |p| {
            &mut p.mooney_rivlin_a
        }),
        ("mooney_rivlin_b", "Pa", "Rivlin constant B of seed eq. 11, a quarter of A [C 23]", |p| {
            &mut p.mooney_rivlin_b
        }),
        ("poisson_ratio", "1", "small-strain Poisson's ratio nu of eq. 11 (< 0.5) [E]", |p| &mut p.poisson_ratio),
        ("rubber_density", "kg/m3", "density of the tread and sidewall elements [E]", |p| &mut p.rubber_density),
        ("carcass_meridional_stiffness", "N/m", "carcass membrane stiffness bead to bead [E]", |p| {
            &mut p.carcass_meridional
        }),
        ("carcass_circumferential_stiffness", "N/m", "carcass membrane stiffness around [E]", |p| {
            &mut p.carcass_circumferential
        }),
        ("gas_polytropic_exponent", "1", "polytropic exponent of the cavity gas (1 isothermal) [E]", |p| {
            &mut p.gas_exponent
        }),
        ("ambient_pressure", "Pa", "ambient absolute pressure [S]", |p| &mut p.ambient_pressure),
        ("contact_penalty_factor", "1", "f in the tread nodes' penalty stiffness k = f m / dt^2 [S]", |p| {
            &mut p.contact_penalty_factor
        }),
        ("contact_damping_ratio", "1", "damping ratio xi of the tread-deck contact (seed eq. 4) [E]", |p| {
            &mut p.contact_damping_ratio
        }),
        ("hourglass_coefficient", "1", "stiffness hourglass coefficient of the one-point hexahedra [S]", |p| {
            &mut p.hourglass
        }),
        ("mass_damping", "1/s", "mass-proportional damping of the motion relative to the rim [E]", |p| {
            &mut p.mass_damping
        }),
        ("target_step", "s", "mass-scaling target step of the hexahedra (0: no scaling)", |p| &mut p.target_step),
        ("inflation_time", "s", "longest duration of the damped inflation before the run [E]", |p| {
            &mut p.inflation_time
        }),
        ("max_substep", "s", "longest internal sub-step (the CFL step is used when smaller)", |p| &mut p.max_substep),
    ];
    for (name, unit, what, field) in rows {
        t.real(name, unit, what, field);
    }
    t.count("circumferential_elements", "hexahedra around the circumference (>= 8) [E]", |p: &mut P| {
        &mut p.circumferential
    });
    t.count("across_elements", "hexahedra across the section, bead to bead (>= 2) [E]", |p: &mut P| &mut p.across);
    t.count("thickness_elements", "hexahedra through the rubber thickness (>= 1) [E]", |p: &mut P| &mut p.through);
    t
}

/// Value references of the parameters.
#[derive(Debug, Clone)]
pub struct ParameterPorts(DeclaredParameters<FeTireInputs>);

fn err(name: &str, x: impl std::fmt::Display, expected: &str) -> UnitError {
    UnitError::parameter(name, x, expected)
}

fn positive(x: f64, name: &str, what: &str) -> Result<f64, UnitError> {
    if x.is_finite() && x > 0.0 { Ok(x) } else { Err(err(name, x, &format!("a positive {what}"))) }
}

fn non_negative(x: f64, name: &str, what: &str) -> Result<f64, UnitError> {
    if x.is_finite() && x >= 0.0 { Ok(x) } else { Err(err(name, x, &format!("a {what} >= 0"))) }
}

impl ParameterPorts {
    /// Declares the parameters with their defaults.
    pub fn declare(t: &mut VariableTable) -> Self {
        Self(table().declare(t, &FeTireInputs::default()))
    }

    /// Reads and checks the parameters.
    pub fn read(&self, v: &Values) -> Result<TireFeParameters, UnitError> {
        let mut p = FeTireInputs::default();
        self.0.read(v, &mut p)?;
        let tp = &p.template;
        tp.check()?;
        let sheet = &tp.data_book;
        let (radius, width, rim_radius, rim_width) =
            (sheet.radius(), sheet.section_width, sheet.rim_radius(), sheet.rim_width);
        let tread = if p.tread_thickness == 0.0 {
            sheet.loaded_radius_bottoming - sheet.flange_radius()
        } else {
            positive(p.tread_thickness, "tread_thickness", "thickness in m (0: the bottoming rule)")?
        };
        let side = if p.sidewall_thickness == 0.0 {
            if sheet.ply_rating == 0 {
                return Err(err("ply_rating", 0, "a ply rating >= 1 (sidewall_thickness 0 takes ply_rating x 0.9 mm)"));
            }
            f64::from(sheet.ply_rating) * SIDEWALL_PER_PLY
        } else {
            positive(p.sidewall_thickness, "sidewall_thickness", "thickness in m (0: from the ply rating)")?
        };
        let height = radius - rim_radius;
        if tread.max(side) >= 0.4 * height {
            return Err(err(
                "rim_diameter",
                sheet.rim_diameter,
                &format!(
                    "a section height outside_diameter / 2 - rim_diameter / 2 = {height} m of at least 2.5 times \
                     the thicker of the crown's {tread} m and sidewall_thickness {side} m"
                ),
            ));
        }
        if 2.5 * side >= width {
            return Err(err("sidewall_thickness", side, "a thickness well below the section width"));
        }
        for (name, n, min) in [
            ("circumferential_elements", p.circumferential, 8),
            ("across_elements", p.across, 2),
            ("thickness_elements", p.through, 1),
        ] {
            if n < min {
                return Err(err(name, n, &format!("an element count >= {min}")));
            }
        }
        let a = positive(p.mooney_rivlin_a, "mooney_rivlin_a", "Rivlin constant in Pa")?;
        let b = non_negative(p.mooney_rivlin_b, "mooney_rivlin_b", "Rivlin constant in Pa")?;
        let nu = p.poisson_ratio;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(err(
                "poisson_ratio",
                nu,
                "-1 < nu < 0.5 (at 0.5 the D of seed eq. 11 is infinite: use 0.49-0.4995 for rubber)",
            ));
        }
        if !(1.0..=1.67).contains(&p.gas_exponent) {
            return Err(err(
                "gas_polytropic_exponent",
                p.gas_exponent,
                "1 <= n <= 5/3 (isothermal to monatomic adiabatic)",
            ));
        }
        let f = positive(p.contact_penalty_factor, "contact_penalty_factor", "factor")?;
        if f > 1.0 {
            return Err(err("contact_penalty_factor", f, "0 < f <= 1 (the contact must stay inside the CFL step)"));
        }
        let mesh = MeshSpec {
            radius,
            width,
            rim_radius,
            rim_width,
            tread_thickness: tread,
            sidewall_thickness: side,
            circumferential: p.circumferential as usize,
            across: p.across as usize,
            through: p.through as usize,
        };
        Ok(TireFeParameters {
            mesh,
            material: MooneyRivlin::new(a, b, nu),
            poisson_ratio: nu,
            density: positive(p.rubber_density, "rubber_density", "density in kg/m3")?,
            carcass_meridional: non_negative(
                p.carcass_meridional,
                "carcass_meridional_stiffness",
                "membrane stiffness in N/m",
            )?,
            carcass_circumferential: non_negative(
                p.carcass_circumferential,
                "carcass_circumferential_stiffness",
                "membrane stiffness in N/m",
            )?,
            inflation_pressure: tp.inflation_pressure,
            gas_exponent: p.gas_exponent,
            ambient_pressure: positive(p.ambient_pressure, "ambient_pressure", "absolute pressure in Pa")?,
            wheel_inertia: tp.wheel_inertia,
            total_wheel_inertia: tp.wheel_inertia,
            flange_radius: sheet.flange_radius(),
            friction: tp.friction_coefficient,
            contact_penalty_factor: f,
            contact_damping_ratio: non_negative(p.contact_damping_ratio, "contact_damping_ratio", "damping ratio")?,
            hourglass: non_negative(p.hourglass, "hourglass_coefficient", "coefficient")?,
            mass_damping: non_negative(p.mass_damping, "mass_damping", "damping in 1/s")?,
            target_step: non_negative(p.target_step, "target_step", "step in s")?,
            inflation_time: non_negative(p.inflation_time, "inflation_time", "duration in s")?,
            slip_velocity_floor: tp.slip_velocity_floor,
            bearing_friction_torque: tp.bearing_friction_torque,
            deck_height: tp.deck_height,
            initial_spin: tp.initial_spin,
            max_substep: positive(p.max_substep, "max_substep", "time step in s")?,
        })
    }
}
