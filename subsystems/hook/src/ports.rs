//! The variables both hook levels share: parameters, node ports and
//! outputs, and reading the parameters back into a [`HookParams`].
//!
//! `hook-rigid` and `hook-fe` declare the same nodes and outputs, so a
//! scenario swaps one for the other by plugin name. The rigid body's mass
//! properties (mass, cg_distance, inertia_pitch, inertia_yaw) and its RK4
//! `max_substep` are parameters of `hook-rigid` only: `hook-fe` computes the
//! first four from its mesh and reports them as outputs.

use crate::damper::HoldDownDamper;
use crate::head::{HeadParamRefs, declare_head_parameters, read_head_parameters};
use crate::params::HookParams;
use crate::regions::STRESS_STATIONS;
use tailhook_interfaces::contact_geometry::{
    HEAD_CONTACT_POINT, HEAD_EFFECTIVE_MASS, HeadGeometry, HeadShapeRefs, ShapeSide, declare_head_shape,
};
use tailhook_interfaces::nodes::{NodeLoad, NodeMotion};
use tailhook_interfaces::{RealRef, Values, VariableTable};

/// Which hook unit declares the variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    Rigid,
    Fe,
}

/// Parameter handles, one per [`HookParams`] field.
#[derive(Debug, Clone)]
pub struct ParamPorts {
    length: RealRef,
    mass: Option<RealRef>,
    cg_distance: Option<RealRef>,
    inertia_pitch: Option<RealRef>,
    inertia_yaw: Option<RealRef>,
    tip_radius: RealRef,
    theta_min: RealRef,
    theta_max: RealRef,
    psi_max: RealRef,
    stop_stiffness: RealRef,
    stop_damping: RealRef,
    lateral_stiffness: RealRef,
    lateral_damping: RealRef,
    damper_attach_body: [RealRef; 3],
    damper_attach_distance: RealRef,
    damper_attach_offset: RealRef,
    damper_theta_0: RealRef,
    damper_area: RealRef,
    damper_precharge_pressure: RealRef,
    damper_gas_volume: RealRef,
    damper_exponent: RealRef,
    damper_atmospheric_pressure: RealRef,
    damper_damping_compression: RealRef,
    damper_damping_extension: RealRef,
    damper_relief_pressure: RealRef,
    contact_stiffness: RealRef,
    restitution: RealRef,
    friction: RealRef,
    deck_height: RealRef,
    deck_velocity: [RealRef; 3],
    section_outer_diameter: RealRef,
    section_wall_thickness: RealRef,
    youngs_modulus: RealRef,
    poisson_ratio: RealRef,
    gravity: RealRef,
    initial_theta: RealRef,
    initial_theta_rate: RealRef,
    initial_psi: RealRef,
    initial_psi_rate: RealRef,
    max_substep: Option<RealRef>,
    stress_mode_frequency: Option<RealRef>,
    stress_mode_damping: Option<RealRef>,
    pub geometry: HeadParamRefs,
}

/// Output handles besides the nodes.
#[derive(Debug, Clone)]
pub struct OutputPorts {
    pub theta: RealRef,
    pub theta_rate: RealRef,
    pub psi: RealRef,
    pub psi_rate: RealRef,
    pub tip: [RealRef; 3],
    pub tip_height: RealRef,
    pub damper_length: RealRef,
    pub damper_force: RealRef,
    pub damper_gas_pressure: RealRef,
    pub contact_force: [RealRef; 3],
    pub contact_normal_force: RealRef,
    pub in_contact: RealRef,
    pub kinetic_energy: RealRef,
    pub potential_energy: RealRef,
    pub damper_gas_energy: RealRef,
    pub contact_elastic_energy: RealRef,
    pub joint_spring_energy: RealRef,
    pub total_energy: RealRef,
    pub energy_dissipated: RealRef,
    pub max_von_mises: RealRef,
    pub max_von_mises_so_far: RealRef,
    pub max_von_mises_location: RealRef,
    pub max_von_mises_region: RealRef,
    pub max_von_mises_so_far_region: RealRef,
    pub von_mises_along: [RealRef; STRESS_STATIONS],
    pub strain_energy: RealRef,
    pub deck_travel: RealRef,
    pub effective_mass: RealRef,
    pub phase: RealRef,
}

#[derive(Debug, Clone)]
pub struct HookPorts {
    pub params: ParamPorts,
    pub pivot: NodeLoad,
    pub head: NodeMotion,
    /// Where the cable's load acts, head frame, m (`head.contact_point[1..3]`).
    pub head_contact_point: [RealRef; 3],
    /// The head's capsule chain as published on the `head` node, so the
    /// cable touches the shape these parameters give (see [`crate::head`]).
    pub head_shape: HeadShapeRefs,
    pub outputs: OutputPorts,
}

impl HookPorts {
    /// Parameters, nodes and outputs common to both levels; the caller adds
    /// its own parameters and outputs.
    pub fn declare(t: &mut VariableTable, level: Level) -> Self {
        let params = declare_params(t, level);
        let pivot = t.node_load("pivot", "hook pivot on the fuselage assembly");
        let head = t.node_motion("head", "hook head frame at the hook point");
        let axes = ["x", "y", "z"];
        let head_contact_point = [0, 1, 2].map(|i| {
            t.input(
                &format!("head.{HEAD_CONTACT_POINT}[{}]", i + 1),
                0.0,
                "m",
                &format!("point of the cable's load on the head, head frame {}", axes[i]),
            )
        });
        // The head kinematics follow the pivot's directly; like gear-oleo,
        // the pivot load's direct dependence on the head load is not
        // declared, so the master's order stays fuselage -> hook -> cable.
        t.kinematics_feedthrough(&pivot, &head);
        let head_shape = declare_head_shape(t, "head", ShapeSide::Publishes);
        let outputs = declare_outputs(t);
        Self { params, pivot, head, head_contact_point, head_shape, outputs }
    }

    /// Publishes the head's chain on the `head` node (at initialization: it
    /// does not change while the unit steps).
    pub fn publish_head_shape(&self, values: &mut Values, head: &HeadGeometry) {
        self.head_shape.write(values, head);
    }
}

fn vec3_param(t: &mut VariableTable, name: &str, x: [f64; 3], unit: &str, what: &str) -> [RealRef; 3] {
    let axes = ["x", "y", "z"];
    [0, 1, 2].map(|i| t.parameter(&format!("{name}[{}]", i + 1), x[i], unit, &format!("{what}, {}", axes[i])))
}

fn declare_params(t: &mut VariableTable, level: Level) -> ParamPorts {
    let d = HookParams::default();
    let m = d.damper;
    let rigid = |t: &mut VariableTable, name: &str, x: f64, unit: &str, what: &str| {
        (level == Level::Rigid).then(|| t.parameter(name, x, unit, what))
    };
    ParamPorts {
        length: t.parameter("length", d.length, "m", "pivot to hook point along the shank (estimate)"),
        mass: rigid(t, "mass", d.mass, "kg", "hook mass (estimate)"),
        cg_distance: rigid(t, "cg_distance", 0.0, "m", "pivot to centre of mass along the shank; 0: length / 2"),
        inertia_pitch: rigid(
            t,
            "inertia_pitch",
            0.0,
            "kg.m2",
            "moment of inertia about the pivot, pitch; 0: mass length^2 / 3 (slender rod)",
        ),
        inertia_yaw: rigid(
            t,
            "inertia_yaw",
            0.0,
            "kg.m2",
            "moment of inertia about the pivot, lateral yaw; 0: mass length^2 / 3",
        ),
        tip_radius: t.parameter("tip_radius", d.tip_radius, "m", "hook point sphere radius"),
        theta_min: t.parameter("theta_min", d.theta_min, "rad", "pitch up stop (0: shank straight aft)"),
        theta_max: t.parameter("theta_max", d.theta_max, "rad", "pitch down stop"),
        psi_max: t.parameter("psi_max", d.psi_max, "rad", "lateral yaw stop, either side"),
        stop_stiffness: t.parameter("stop_stiffness", d.stop_stiffness, "N.m/rad", "joint stop penalty stiffness"),
        stop_damping: t.parameter("stop_damping", d.stop_damping, "N.m.s/rad", "joint stop penalty damping"),
        lateral_stiffness: t.parameter(
            "lateral_stiffness",
            d.lateral_stiffness,
            "N.m/rad",
            "lateral centring spring k_psi",
        ),
        lateral_damping: t.parameter("lateral_damping", d.lateral_damping, "N.m.s/rad", "lateral damper c_psi"),
        damper_attach_body: vec3_param(
            t,
            "damper_attach_body",
            m.attach_body,
            "m",
            "hold-down damper fuselage attachment from the pivot, body frame",
        ),
        damper_attach_distance: t.parameter(
            "damper_attach_distance",
            m.attach_distance,
            "m",
            "hold-down damper hook attachment along the shank",
        ),
        damper_attach_offset: t.parameter(
            "damper_attach_offset",
            m.attach_offset,
            "m",
            "hold-down damper hook attachment offset along hook z",
        ),
        damper_theta_0: t.parameter(
            "damper_theta_0",
            m.theta_0,
            "rad",
            "pitch at which the damper compression is zero",
        ),
        damper_area: t.parameter("damper_area", m.area, "m2", "hold-down damper piston area; 0 removes the damper"),
        damper_precharge_pressure: t.parameter(
            "damper_precharge_pressure",
            m.precharge_pressure,
            "Pa",
            "gas precharge at zero compression, absolute",
        ),
        damper_gas_volume: t.parameter("damper_gas_volume", m.gas_volume, "m3", "gas volume at zero compression"),
        damper_exponent: t.parameter("damper_exponent", m.exponent, "1", "polytropic exponent"),
        damper_atmospheric_pressure: t.parameter(
            "damper_atmospheric_pressure",
            m.atmospheric_pressure,
            "Pa",
            "ambient pressure",
        ),
        damper_damping_compression: t.parameter(
            "damper_damping_compression",
            m.damping_compression,
            "kg/m",
            "orifice coefficient in compression, N.s2/m2 (= kg/m)",
        ),
        damper_damping_extension: t.parameter(
            "damper_damping_extension",
            m.damping_extension,
            "kg/m",
            "orifice coefficient in extension, N.s2/m2 (= kg/m)",
        ),
        damper_relief_pressure: t.parameter(
            "damper_relief_pressure",
            m.relief_pressure,
            "Pa",
            "relief valve setting: largest orifice pressure drop (0: no relief valve)",
        ),
        contact_stiffness: t.parameter("contact_stiffness", d.contact_stiffness, "N/m", "hook-deck penalty stiffness"),
        restitution: t.parameter("restitution", d.restitution, "1", "hook-deck coefficient of restitution"),
        friction: t.parameter("friction", d.friction, "1", "hook-deck friction coefficient"),
        deck_height: t.parameter("deck_height", d.deck_height, "m", "deck plane height at t = 0"),
        deck_velocity: vec3_param(t, "deck_velocity", d.deck_velocity, "m/s", "deck velocity"),
        section_outer_diameter: t.parameter(
            "section_outer_diameter",
            d.section_outer_diameter,
            "m",
            "shank tube outer diameter",
        ),
        section_wall_thickness: t.parameter(
            "section_wall_thickness",
            d.section_wall_thickness,
            "m",
            "shank tube wall thickness",
        ),
        youngs_modulus: t.parameter("youngs_modulus", d.youngs_modulus, "Pa", "shank Young's modulus (steel)"),
        poisson_ratio: t.parameter("poisson_ratio", d.poisson_ratio, "1", "shank Poisson's ratio (steel)"),
        gravity: t.parameter("gravity", d.gravity, "m/s2", "gravitational acceleration (along deck -z)"),
        initial_theta: t.parameter("initial_theta", d.initial_theta, "rad", "pitch at initialization"),
        initial_theta_rate: t.parameter(
            "initial_theta_rate",
            d.initial_theta_rate,
            "rad/s",
            "pitch rate at initialization",
        ),
        initial_psi: t.parameter("initial_psi", d.initial_psi, "rad", "lateral yaw at initialization"),
        initial_psi_rate: t.parameter(
            "initial_psi_rate",
            d.initial_psi_rate,
            "rad/s",
            "lateral yaw rate at initialization",
        ),
        max_substep: rigid(t, "max_substep", d.max_substep, "s", "largest RK4 sub-step"),
        stress_mode_frequency: rigid(
            t,
            "stress_mode_frequency",
            d.stress_mode_frequency,
            "Hz",
            "shank bending mode the stress goes through (0: pinned-free first mode; < 0: quasi-static)",
        ),
        stress_mode_damping: rigid(t, "stress_mode_damping", d.stress_mode_damping, "1", "its damping ratio"),
        geometry: declare_head_parameters(t),
    }
}

fn declare_outputs(t: &mut VariableTable) -> OutputPorts {
    let v3 = |t: &mut VariableTable, name: &str, unit: &str, what: &str| {
        let axes = ["x", "y", "z"];
        [0, 1, 2].map(|i| t.output(&format!("{name}[{}]", i + 1), unit, &format!("{what}, {}", axes[i])))
    };
    OutputPorts {
        theta: t.output("theta", "rad", "hook pitch, 0 straight aft, positive down"),
        theta_rate: t.output("theta_rate", "rad/s", "hook pitch rate"),
        psi: t.output("psi", "rad", "hook lateral yaw, positive towards body -y"),
        psi_rate: t.output("psi_rate", "rad/s", "hook lateral yaw rate"),
        tip: v3(t, "tip", "m", "hook point position, deck frame"),
        tip_height: t.output("tip_height", "m", "lowest point of the tip sphere above the deck"),
        damper_length: t.output("damper_length", "m", "hold-down damper length"),
        damper_force: t.output("damper_force", "N", "hold-down damper force, positive pushing its ends apart"),
        damper_gas_pressure: t.output("damper_gas_pressure", "Pa", "hold-down damper gas pressure, absolute"),
        contact_force: v3(t, "contact_force", "N", "deck force on the hook point, deck frame"),
        contact_normal_force: t.output("contact_normal_force", "N", "deck normal force on the hook point"),
        in_contact: t.output("in_contact", "1", "1 while the hook point touches the deck, else 0"),
        kinetic_energy: t.output("kinetic_energy", "J", "hook kinetic energy in the deck frame"),
        potential_energy: t.output("potential_energy", "J", "hook gravitational potential energy, m g z_cg"),
        damper_gas_energy: t.output("damper_gas_energy", "J", "work stored in the damper gas since zero compression"),
        contact_elastic_energy: t.output(
            "contact_elastic_energy",
            "J",
            "elastic energy in the contact penalty springs",
        ),
        joint_spring_energy: t.output("joint_spring_energy", "J", "energy in the joint stops and the lateral spring"),
        total_energy: t.output("total_energy", "J", "sum of the kinetic, potential and stored energies above"),
        energy_dissipated: t.output(
            "energy_dissipated",
            "J",
            "damper orifice, contact damping, friction and stop damping work",
        ),
        max_von_mises: t.output("max_von_mises", "Pa", "peak von Mises stress over the shank now"),
        max_von_mises_so_far: t.output("max_von_mises_so_far", "Pa", "peak von Mises stress over the run"),
        max_von_mises_location: t.output("max_von_mises_location", "m", "distance from the pivot of the peak so far"),
        max_von_mises_region: t.output(
            "max_von_mises_region",
            "1",
            "region of the peak now: 1 head, 2 groove, 3 head-shank junction, 4 shank (HEAD_REGIONS order)",
        ),
        max_von_mises_so_far_region: t.output(
            "max_von_mises_so_far_region",
            "1",
            "region of the peak so far, coded as max_von_mises_region",
        ),
        von_mises_along: std::array::from_fn(|k| {
            t.output(
                &format!("von_mises_along[{}]", k + 1),
                "Pa",
                &format!("von Mises stress at {:.4} of the length from the pivot", crate::regions::station_fraction(k)),
            )
        }),
        strain_energy: t.output("strain_energy", "J", "elastic strain energy of the hook structure (0 if rigid)"),
        deck_travel: t.output(
            "deck_travel",
            "m",
            "hook point x relative to the deck's own motion, x_tip - deck_velocity.x t (rebound spans)",
        ),
        phase: t.output(
            "phase",
            "1",
            "bounce phase: 0 before touchdown, 1 on the deck, 2n / 2n+1 up / down in rebound n (crate::phase)",
        ),
        effective_mass: t.output(
            &format!("head.{HEAD_EFFECTIVE_MASS}[1]"),
            "kg",
            "mass the cable's proxy of the head carries through a step: hook-rigid I_pitch / L^2, hook-fe the hook-point node's",
        ),
    }
}

/// The parameters as set; for `hook-fe` the rigid-only fields keep their
/// defaults until the mesh replaces them. A zero centre-of-mass distance or
/// inertia (the declared default) is the slender rod's of the set length
/// and mass (L / 2, m L^2 / 3), so a scenario that changes the length keeps
/// a consistent body and the two levels take the same parameters.
pub fn read_params(p: &ParamPorts, v: &Values) -> HookParams {
    let r = |x: RealRef| v.real(x);
    let d = HookParams::default();
    let o = |x: Option<RealRef>, default: f64| x.map_or(default, r);
    let (length, mass) = (r(p.length), o(p.mass, d.mass));
    let rod = |x: f64, derived: f64| if x == 0.0 { derived } else { x };
    HookParams {
        length,
        mass,
        cg_distance: rod(o(p.cg_distance, 0.0), 0.5 * length),
        inertia_pitch: rod(o(p.inertia_pitch, 0.0), mass * length * length / 3.0),
        inertia_yaw: rod(o(p.inertia_yaw, 0.0), mass * length * length / 3.0),
        tip_radius: r(p.tip_radius),
        theta_min: r(p.theta_min),
        theta_max: r(p.theta_max),
        psi_max: r(p.psi_max),
        stop_stiffness: r(p.stop_stiffness),
        stop_damping: r(p.stop_damping),
        lateral_stiffness: r(p.lateral_stiffness),
        lateral_damping: r(p.lateral_damping),
        damper: HoldDownDamper {
            attach_body: v.vec3(&p.damper_attach_body),
            attach_distance: r(p.damper_attach_distance),
            attach_offset: r(p.damper_attach_offset),
            theta_0: r(p.damper_theta_0),
            area: r(p.damper_area),
            precharge_pressure: r(p.damper_precharge_pressure),
            gas_volume: r(p.damper_gas_volume),
            exponent: r(p.damper_exponent),
            atmospheric_pressure: r(p.damper_atmospheric_pressure),
            damping_compression: r(p.damper_damping_compression),
            damping_extension: r(p.damper_damping_extension),
            relief_pressure: r(p.damper_relief_pressure),
        },
        contact_stiffness: r(p.contact_stiffness),
        restitution: r(p.restitution),
        friction: r(p.friction),
        deck_height: r(p.deck_height),
        deck_velocity: v.vec3(&p.deck_velocity),
        section_outer_diameter: r(p.section_outer_diameter),
        section_wall_thickness: r(p.section_wall_thickness),
        youngs_modulus: r(p.youngs_modulus),
        poisson_ratio: r(p.poisson_ratio),
        gravity: r(p.gravity),
        initial_theta: r(p.initial_theta),
        initial_theta_rate: r(p.initial_theta_rate),
        initial_psi: r(p.initial_psi),
        initial_psi_rate: r(p.initial_psi_rate),
        max_substep: o(p.max_substep, d.max_substep),
        stress_mode_frequency: o(p.stress_mode_frequency, d.stress_mode_frequency),
        stress_mode_damping: o(p.stress_mode_damping, d.stress_mode_damping),
        head: read_head_parameters(&p.geometry, v),
    }
}
