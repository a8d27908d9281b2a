//! The ports every tire level has, declared and written in one place:
//! node `axle` (the gear's axle: kinematics in, the tire's load out), node
//! `cable` ([`crate::nodes`]) and the outputs a scenario reads of any tire
//! (deflection, loads, slips, spin, energies, where the wheel is). A level
//! adds its own outputs after these.
//!
//! Call order: [`TirePorts::declare`] in the unit's `declare` after its
//! parameters; [`TirePorts::write`] whenever the unit publishes.

use crate::geometry::Kinematics;
use crate::nodes::{CablePorts, WheelShape};
use nalgebra::Vector3;
use tailhook_interfaces::nodes::NodeLoad;
use tailhook_interfaces::{RealRef, Values, VariableTable};

/// Which outputs follow the axle kinematics within the step (the master
/// may then not break a loop through them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadFeedthrough {
    /// The loads are a function of the kinematics at the step's end (a
    /// point tire): loads, contact flag, stiffness and elastic energy too.
    Direct,
    /// The loads come out of integrated state (a mesh): only the geometry.
    Integrated,
}

/// What a tire publishes, SI, deck frame D.
#[derive(Debug, Clone, Copy)]
pub struct TireReport {
    /// The tire's force on the axle, N.
    pub axle_force: Vector3<f64>,
    /// Its moment about the wheel centre, N.m.
    pub axle_moment: Vector3<f64>,
    /// Depth of the unloaded wheel circle's lowest point below the deck, m.
    pub deflection: f64,
    /// Normal load of the deck on the tire (+z), N.
    pub vertical_load: f64,
    /// Tangential force along the heading (negative: drag), N.
    pub longitudinal_force: f64,
    /// Tangential force along the lateral direction, N.
    pub lateral_force: f64,
    /// Slip ratio, 1.
    pub slip_ratio: f64,
    /// Slip angle, rad.
    pub slip_angle: f64,
    /// Spin relative to the axle, rad/s.
    pub spin_rate: f64,
    /// Whether the tire touches the deck.
    pub in_contact: bool,
    /// Vertical stiffness (the level says which: tangent or secant), N/m.
    pub equivalent_stiffness: f64,
    /// Energy dissipated since the start, J.
    pub energy_dissipated: f64,
    /// Kinetic energy of the spin (and, for a mesh, of the tire relative to the centre), J.
    pub spin_kinetic_energy: f64,
    /// Elastic energy relative to the unloaded tire, J.
    pub elastic_energy: f64,
    /// Unit spin axis in D, 1.
    pub axis: Vector3<f64>,
    /// Centre to deck along the lowest point, m.
    pub loaded_radius: f64,
    /// The wheel as the cable's tire-cable contact sees it.
    pub shape: WheelShape,
}

/// Handles of the shared ports.
#[derive(Debug, Clone)]
pub struct TirePorts {
    /// Node `axle`.
    pub axle: NodeLoad,
    /// Node `cable`.
    pub cable: CablePorts,
    deflection: RealRef,
    vertical_load: RealRef,
    longitudinal_force: RealRef,
    lateral_force: RealRef,
    slip_ratio: RealRef,
    slip_angle: RealRef,
    spin_rate: RealRef,
    in_contact: RealRef,
    equivalent_stiffness: RealRef,
    energy_dissipated: RealRef,
    spin_kinetic_energy: RealRef,
    elastic_energy: RealRef,
    centre: [RealRef; 3],
    axis: [RealRef; 3],
    loaded_radius: RealRef,
}

impl TirePorts {
    /// Declares node `axle`, the shared outputs and node `cable`.
    pub fn declare(t: &mut VariableTable, feedthrough: LoadFeedthrough) -> Self {
        let axle = t.node_load("axle", "wheel centre and axle frame (spin axis = frame y)");
        let axes = ["x", "y", "z"];
        let ports = Self {
            deflection: t.output("deflection", "m", "depth of the unloaded wheel circle's lowest point below the deck"),
            vertical_load: t.output("vertical_load", "N", "normal load of the deck on the tire (along +z)"),
            longitudinal_force: t.output(
                "longitudinal_force",
                "N",
                "tangential force on the tire along the wheel heading (negative: drag)",
            ),
            lateral_force: t.output(
                "lateral_force",
                "N",
                "tangential force on the tire along the lateral direction (spin axis in the deck plane)",
            ),
            slip_ratio: t.output("slip_ratio", "1", "longitudinal slip ratio (omega R_e - v_x) / max(|v_x|, v_floor)"),
            slip_angle: t.output("slip_angle", "rad", "slip angle atan2(v_y, max(|v_x|, v_floor))"),
            spin_rate: t.output("spin_rate", "rad/s", "wheel spin relative to the axle, about +spin axis"),
            in_contact: t.output("in_contact", "1", "1 while the tire touches the deck, else 0"),
            equivalent_stiffness: t.output(
                "equivalent_stiffness",
                "N/m",
                "vertical stiffness: tangent of the law (tire-point) or secant in contact (tire-fe)",
            ),
            energy_dissipated: t.output("energy_dissipated", "J", "energy dissipated since the start"),
            spin_kinetic_energy: t.output(
                "spin_kinetic_energy",
                "J",
                "kinetic energy of the wheel's spin (and of a meshed tire relative to the centre)",
            ),
            elastic_energy: t.output("elastic_energy", "J", "elastic energy relative to the unloaded tire"),
            centre: [0, 1, 2]
                .map(|i| t.output(&format!("centre[{}]", i + 1), "m", &format!("wheel centre in D, {}", axes[i]))),
            axis: [0, 1, 2]
                .map(|i| t.output(&format!("axis[{}]", i + 1), "1", &format!("unit spin axis in D, {}", axes[i]))),
            loaded_radius: t.output(
                "loaded_radius",
                "m",
                "distance from the centre to the deck along the lowest point",
            ),
            cable: CablePorts::declare(t, &axle),
            axle,
        };
        let kinematics = ports.axle.kinematics();
        let mut direct = vec![ports.deflection, ports.slip_ratio, ports.slip_angle, ports.loaded_radius];
        if feedthrough == LoadFeedthrough::Direct {
            direct.extend([
                ports.vertical_load,
                ports.longitudinal_force,
                ports.lateral_force,
                ports.spin_rate,
                ports.in_contact,
                ports.equivalent_stiffness,
                ports.elastic_energy,
            ]);
        }
        for o in direct.iter().chain(&ports.centre).chain(&ports.axis) {
            t.feedthrough(*o, &kinematics);
        }
        ports
    }

    /// Publishes `r` for the axle kinematics `k`.
    pub fn write(&self, values: &mut Values, k: &Kinematics, r: &TireReport) {
        values.set_vec3(&self.axle.f, r.axle_force.into());
        values.set_vec3(&self.axle.m, r.axle_moment.into());
        values.set_real(self.deflection, r.deflection);
        values.set_real(self.vertical_load, r.vertical_load);
        values.set_real(self.longitudinal_force, r.longitudinal_force);
        values.set_real(self.lateral_force, r.lateral_force);
        values.set_real(self.slip_ratio, r.slip_ratio);
        values.set_real(self.slip_angle, r.slip_angle);
        values.set_real(self.spin_rate, r.spin_rate);
        values.set_real(self.in_contact, if r.in_contact { 1.0 } else { 0.0 });
        values.set_real(self.equivalent_stiffness, r.equivalent_stiffness);
        values.set_real(self.energy_dissipated, r.energy_dissipated);
        values.set_real(self.spin_kinetic_energy, r.spin_kinetic_energy);
        values.set_real(self.elastic_energy, r.elastic_energy);
        values.set_vec3(&self.centre, k.r.into());
        values.set_vec3(&self.axis, r.axis.into());
        values.set_real(self.loaded_radius, r.loaded_radius);
        self.cable.write(values, k, &r.shape);
    }
}
