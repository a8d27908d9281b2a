//! The `tire-fe` parameters: declaration (names, SI units, defaults, source
//! tags) and the checks that refuse non-physical values.
//!
//! The names `tire-point` also has mean the same here (radius, width,
//! inflation_pressure, wheel_inertia, friction_coefficient,
//! slip_velocity_floor, bearing_friction_torque, deck_height, initial_spin,
//! max_substep), so a scenario swaps the two by the plugin name. Its
//! vertical-law and magic-formula parameters have no meaning for a mesh and
//! are not declared: load-deflection and slip come out of the model.
//!
//! Defaults: an F/A-18-class main tire 30x11.5-14.5 at 350 psi
//! (docs/parameters.md, "Tires"). Tags: [P] seed paper,
//! [S] public source, [E] engineering estimate.

use crate::material::MooneyRivlin;
use crate::mesh::MeshSpec;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::{IntegerRef, RealRef, UnitError, Values, VariableTable};

/// Validated parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TireFeParameters {
    /// Mesh geometry and counts: `radius` (m, default 0.381: 30 in [S]),
    /// `width` (m, 0.292: 11.5 in [S]), `rim_radius` (m, 0.184: 14.5 in
    /// bead seat [S]; default 0 derives it as 7.25 / 15 of the radius),
    /// `rim_width` (m, 0.216: about 8.5 in between flanges, default 0
    /// derives it as 8.5 / 11.5 of the width
    /// [E]), `tread_thickness` (m, 0.025 at the crown: tread plus belt
    /// plies [E]), `sidewall_thickness` (m, 0.012 [E]); counts
    /// `circumferential_elements` (40), `across_elements` (10),
    /// `thickness_elements` (2): the coarse mesh that makes a 1 s landing
    /// cost seconds [E].
    pub mesh: MeshSpec,
    /// Eq. 11 from `mooney_rivlin_a` (Pa, default 0.7e6 [E]: C10 0.5-0.9
    /// MPa), `mooney_rivlin_b` (Pa, 0.175e6 [E]: C01 0.1-0.25 MPa) and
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
    /// `inflation_pressure`, gauge, Pa. Default 2.4e6 [E: 350 psi]; reached
    /// at the end of the inflation, before the run starts.
    pub inflation_pressure: f64,
    /// `gas_polytropic_exponent`, 1. Default 1.0 [E]: isothermal; 1.4 for
    /// adiabatic nitrogen. Landing compressions are small (a few % of the
    /// volume), so the choice moves the load by well under 1 %.
    pub gas_exponent: f64,
    /// `ambient_pressure`, absolute, Pa. Default 101325 [S: ISA sea level].
    pub ambient_pressure: f64,
    /// `wheel_inertia`, kg.m2: polar inertia of the rigid rim, hub and
    /// rotating brake parts; the tire's own inertia comes from the mesh.
    /// Default 0.6 [E]: about 15 kg at a 0.2 m radius of gyration (the
    /// mesh adds about 2.6 kg.m2, close to tire-point's 3.0 total).
    pub wheel_inertia: f64,
    /// `friction_coefficient`, tire-deck Coulomb mu, 1. Default 0.7 [E:
    /// non-skid deck, as tire-point].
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
    /// `inflation_time`, s: duration of the damped inflation at start.
    /// Default 0.04 [E]: several time constants of the inflation's slowest
    /// mode at the inflation damping.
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

/// Value references of the parameters.
#[derive(Debug, Clone)]
pub struct ParameterPorts {
    real: Vec<(RealRef, &'static str)>,
    counts: [IntegerRef; 3],
}

/// Rim bead-seat radius over tire radius of the 30x11.5-14.5 (7.25 / 15 in).
const RIM_RADIUS_RATIO: f64 = 7.25 / 15.0;
/// Rim width over section width (8.5 / 11.5 in) [E].
const RIM_WIDTH_RATIO: f64 = 8.5 / 11.5;

/// (name, default, unit, description) of the Real parameters, in the order
/// [`ParameterPorts::read`] takes them.
const REALS: [(&str, f64, &str, &str); 28] = [
    ("radius", 0.381, "m", "unloaded outer tire radius R0 [S: 30 in]"),
    ("width", 0.292, "m", "tire section width W [S: 11.5 in]"),
    ("rim_radius", 0.0, "m", "rim bead-seat radius (0: 0.4833 radius, the 14.5 in rim of the 30 in tire [S])"),
    ("rim_width", 0.0, "m", "rim width between the flanges (0: 0.7391 width, 8.5 of 11.5 in [E])"),
    ("tread_thickness", 0.025, "m", "rubber thickness at the crown [E]"),
    ("sidewall_thickness", 0.012, "m", "rubber thickness of the sidewalls [E]"),
    ("mooney_rivlin_a", 0.7e6, "Pa", "Rivlin constant A of seed eq. 11 [E]"),
    ("mooney_rivlin_b", 0.175e6, "Pa", "Rivlin constant B of seed eq. 11 [E]"),
    ("poisson_ratio", 0.49, "1", "small-strain Poisson's ratio nu of eq. 11 (< 0.5) [E]"),
    ("rubber_density", 1400.0, "kg/m3", "density of the tread and sidewall elements [E]"),
    ("carcass_meridional_stiffness", 2e7, "N/m", "carcass membrane stiffness bead to bead [E]"),
    ("carcass_circumferential_stiffness", 2e7, "N/m", "carcass membrane stiffness around [E]"),
    ("inflation_pressure", 2.4e6, "Pa", "inflation pressure, gauge, at the start [E: about 350 psi]"),
    ("gas_polytropic_exponent", 1.0, "1", "polytropic exponent of the cavity gas (1 isothermal) [E]"),
    ("ambient_pressure", 101_325.0, "Pa", "ambient absolute pressure [S]"),
    ("wheel_inertia", 0.6, "kg.m2", "polar inertia of the rigid rim and hub (the mesh adds the tire's) [E]"),
    ("friction_coefficient", 0.7, "1", "tire-deck Coulomb friction coefficient [E: non-skid deck]"),
    ("contact_penalty_factor", 0.1, "1", "f in the tread nodes' penalty stiffness k = f m / dt^2 [S]"),
    ("contact_damping_ratio", 0.2, "1", "damping ratio xi of the tread-deck contact (seed eq. 4) [E]"),
    ("hourglass_coefficient", 0.1, "1", "stiffness hourglass coefficient of the one-point hexahedra [S]"),
    ("mass_damping", 30.0, "1/s", "mass-proportional damping of the motion relative to the rim [E]"),
    ("target_step", 0.0, "s", "mass-scaling target step of the hexahedra (0: no scaling)"),
    ("inflation_time", 0.04, "s", "duration of the damped inflation before the run [E]"),
    ("slip_velocity_floor", 1.0, "m/s", "lowest speed the slip outputs are normalized by"),
    ("bearing_friction_torque", 0.0, "N.m", "friction torque of the wheel bearing against the spin (Coulomb)"),
    ("deck_height", 0.0, "m", "height of the deck surface in the deck frame"),
    ("initial_spin", 0.0, "rad/s", "wheel spin relative to the axle at the start (about +spin axis)"),
    ("max_substep", 1e-4, "s", "longest internal sub-step (the CFL step is used when smaller)"),
];

const COUNTS: [(&str, i32, &str); 3] = [
    ("circumferential_elements", 40, "hexahedra around the circumference (>= 8) [E]"),
    ("across_elements", 10, "hexahedra across the section, bead to bead (>= 2) [E]"),
    ("thickness_elements", 2, "hexahedra through the rubber thickness (>= 1) [E]"),
];

fn err(name: &str, x: impl std::fmt::Display, expected: &str) -> UnitError {
    UnitError::parameter(name, x, expected)
}

impl ParameterPorts {
    /// Declares the parameters with their defaults.
    pub fn declare(t: &mut VariableTable) -> Self {
        let real = REALS.iter().map(|(n, x, u, d)| (t.parameter(n, *x, u, d), *n)).collect();
        let counts = COUNTS.map(|(n, x, d)| t.integer_parameter(n, x, d));
        Self { real, counts }
    }

    /// Reads and checks the parameters.
    pub fn read(&self, v: &Values) -> Result<TireFeParameters, UnitError> {
        let mut x = [0.0; REALS.len()];
        for (i, (r, name)) in self.real.iter().enumerate() {
            x[i] = v.real(*r);
            if !x[i].is_finite() {
                return Err(err(name, x[i], "a finite value"));
            }
        }
        let positive = |i: usize, what: &str| {
            if x[i] > 0.0 { Ok(x[i]) } else { Err(err(REALS[i].0, x[i], &format!("a positive {what}"))) }
        };
        let non_negative = |i: usize, what: &str| {
            if x[i] >= 0.0 { Ok(x[i]) } else { Err(err(REALS[i].0, x[i], &format!("a {what} >= 0"))) }
        };
        let radius = positive(0, "radius in m")?;
        let width = positive(1, "section width in m")?;
        // 0 takes the 30x11.5-14.5's proportions, so that a scenario swaps
        // tire-point (which has no rim) for tire-fe by the plugin name alone.
        let rim_radius =
            if x[2] == 0.0 { RIM_RADIUS_RATIO * radius } else { positive(2, "rim radius in m (0: derived)")? };
        let rim_width = if x[3] == 0.0 { RIM_WIDTH_RATIO * width } else { positive(3, "rim width in m (0: derived)")? };
        let tread = positive(4, "thickness in m")?;
        let side = positive(5, "thickness in m")?;
        if rim_radius >= radius {
            return Err(err("rim_radius", rim_radius, &format!("a rim radius below the tire's radius {radius} m")));
        }
        let height = radius - rim_radius;
        if tread.max(side) >= 0.4 * height {
            return Err(err(
                "rim_radius",
                rim_radius,
                &format!(
                    "a section height radius - rim_radius = {height} m of at least 2.5 times the thicker of \
                     tread_thickness {tread} m and sidewall_thickness {side} m"
                ),
            ));
        }
        if rim_width >= width {
            return Err(err("rim_width", rim_width, &format!("a rim width below the section width {width} m")));
        }
        if 2.5 * side >= width {
            return Err(err("sidewall_thickness", side, "a thickness well below the section width"));
        }
        let counts: Vec<i32> = self.counts.iter().map(|r| v.integer(*r)).collect();
        for ((name, _, _), (n, min)) in COUNTS.iter().zip(counts.iter().zip([8, 2, 1])) {
            if *n < min {
                return Err(err(name, n, &format!("an element count >= {min}")));
            }
        }
        let a = positive(6, "Rivlin constant in Pa")?;
        let b = non_negative(7, "Rivlin constant in Pa")?;
        let nu = x[8];
        if !(nu > -1.0 && nu < 0.5) {
            return Err(err(
                "poisson_ratio",
                nu,
                "-1 < nu < 0.5 (at 0.5 the D of seed eq. 11 is infinite: use 0.49-0.4995 for rubber)",
            ));
        }
        let gas_exponent = x[13];
        if !(1.0..=1.67).contains(&gas_exponent) {
            return Err(err(
                "gas_polytropic_exponent",
                gas_exponent,
                "1 <= n <= 5/3 (isothermal to monatomic adiabatic)",
            ));
        }
        let mesh = MeshSpec {
            radius,
            width,
            rim_radius,
            rim_width,
            tread_thickness: tread,
            sidewall_thickness: side,
            circumferential: counts[0] as usize,
            across: counts[1] as usize,
            through: counts[2] as usize,
        };
        Ok(TireFeParameters {
            mesh,
            material: MooneyRivlin::new(a, b, nu),
            poisson_ratio: nu,
            density: positive(9, "density in kg/m3")?,
            carcass_meridional: non_negative(10, "membrane stiffness in N/m")?,
            carcass_circumferential: non_negative(11, "membrane stiffness in N/m")?,
            inflation_pressure: non_negative(12, "gauge pressure in Pa")?,
            gas_exponent,
            ambient_pressure: positive(14, "absolute pressure in Pa")?,
            wheel_inertia: positive(15, "inertia in kg.m2")?,
            friction: non_negative(16, "friction coefficient")?,
            contact_penalty_factor: {
                let f = positive(17, "factor")?;
                if f > 1.0 {
                    return Err(err(REALS[17].0, f, "0 < f <= 1 (the contact must stay inside the CFL step)"));
                }
                f
            },
            contact_damping_ratio: non_negative(18, "damping ratio")?,
            hourglass: non_negative(19, "coefficient")?,
            mass_damping: non_negative(20, "damping in 1/s")?,
            target_step: non_negative(21, "step in s")?,
            inflation_time: non_negative(22, "duration in s")?,
            slip_velocity_floor: positive(23, "speed in m/s")?,
            bearing_friction_torque: non_negative(24, "torque in N.m")?,
            deck_height: x[25],
            initial_spin: x[26],
            max_substep: positive(27, "time step in s")?,
        })
    }
}
