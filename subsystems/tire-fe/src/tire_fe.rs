//! `tire-fe`: the finite-element tire as the load side of node `axle`, with
//! exactly the ports of `tire-point` (plus its own parameters and outputs),
//! so a scenario swaps one for the other by the plugin name.
//!
//! Each macro step is cut into equal sub-steps no longer than the model's
//! CFL step ([`crate::model`]); the axle kinematics and the cable load are
//! sampled at each sub-step's end (`input_at`). Outputs are those of the
//! state at the step's end.
//!
//! Output definitions shared with `tire-point` (its geometry module gives
//! the heading, lateral and down directions): `deflection` is the depth of
//! the inflated unloaded circle's lowest point below the deck; the forces are
//! the sum of the deck's nodal contact forces; the slip ratio uses
//! `R_e = R_inflated - deflection/3` as `tire-point` does, so the two read
//! alike; `equivalent_stiffness` is the secant vertical_load / deflection in
//! contact (above 1 mm) and, airborne, the pressure-footprint estimate
//! `p pi sqrt(D W)` that `tire-point` reports there. The axle load is the
//! force the tire puts on the rim nodes and its moment about the centre
//! without the spin component (the free bearing), plus the bearing's
//! reaction and the rim's gyroscopic moment, plus the cable's load.

use crate::model::Model;
use crate::parameters::ParameterPorts;
use crate::profile::{PROFILE_POINTS, profile};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::nodes::NodeLoad;
use tailhook_interfaces::{RealRef, StepIo, Unit, UnitError, UnitInfo, Values, VariableTable};
use tailhook_tire::geometry::{Contact, Kinematics};
use tailhook_tire::nodes::{CablePorts, WheelShape, axle_kinematics};
use tailhook_tire::slip::{slip_angle, slip_ratio};

/// Value references of the unit.
#[derive(Debug, Clone)]
pub struct TireFePorts {
    params: ParameterPorts,
    axle: NodeLoad,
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
    cable: CablePorts,
    gas_pressure: RealRef,
    cavity_volume: RealRef,
    contact_area: RealRef,
    contact_pressure: RealRef,
    contact_pressure_weighted: RealRef,
    tire_mass: RealRef,
    added_mass: RealRef,
    stable_step: RealRef,
    inflated_radius: RealRef,
    profile_x: [RealRef; PROFILE_POINTS],
    profile_z: [RealRef; PROFILE_POINTS],
}

/// The unit.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TireFe {
    pub model: Model,
}

impl TireFe {
    fn write(&self, ports: &TireFePorts, values: &mut Values, k: &Kinematics, cable: (Vector3<f64>, Vector3<f64>)) {
        let m = &self.model;
        let p = &m.p;
        let e = &m.eval;
        let c = Contact::new(k, m.inflated_radius, p.deck_height);
        let omega = m.spin - c.axle_spin_rate;
        let vertical = e.contact_force.z;
        let longitudinal = e.contact_force.dot(&c.heading);
        let lateral = e.contact_force.dot(&c.lateral);
        let force = e.rim_force + cable.0;
        let moment = e.rim_moment + cable.1;
        let bearing = if omega == 0.0 { 0.0 } else { -p.bearing_friction_torque.copysign(omega) };
        let moment =
            moment - moment.dot(&c.axis) * c.axis - bearing * c.axis - p.wheel_inertia * m.spin * k.w.cross(&c.axis);
        values.set_vec3(&ports.axle.f, force.into());
        values.set_vec3(&ports.axle.m, moment.into());
        values.set_real(ports.deflection, c.deflection);
        values.set_real(ports.vertical_load, vertical);
        values.set_real(ports.longitudinal_force, longitudinal);
        values.set_real(ports.lateral_force, lateral);
        let floor = p.slip_velocity_floor;
        values.set_real(ports.slip_ratio, slip_ratio(omega, c.effective_radius, c.v_long, floor));
        values.set_real(ports.slip_angle, slip_angle(c.v_lat, c.v_long, floor));
        values.set_real(ports.spin_rate, omega);
        values.set_real(ports.in_contact, if e.contact_nodes > 0 { 1.0 } else { 0.0 });
        let stiffness = if e.contact_nodes > 0 && c.deflection > 1e-3 {
            vertical / c.deflection
        } else {
            p.inflation_pressure * std::f64::consts::PI * (2.0 * m.inflated_radius * p.mesh.width).sqrt()
        };
        values.set_real(ports.equivalent_stiffness, stiffness);
        values.set_real(ports.energy_dissipated, m.dissipated);
        values.set_real(ports.spin_kinetic_energy, m.spin_kinetic_energy(k));
        values.set_real(ports.elastic_energy, m.elastic_energy());
        values.set_vec3(&ports.centre, k.r.into());
        values.set_vec3(&ports.axis, c.axis.into());
        // The tire's extent along the down direction: centre to deck when loaded.
        let loaded = m.mesh.tread.iter().map(|&(a, _)| (m.x[a] - k.r).dot(&c.down)).fold(0.0, f64::max);
        let loaded = if e.contact_nodes > 0 { m.inflated_radius - c.deflection } else { loaded };
        values.set_real(ports.loaded_radius, loaded);
        let shape = WheelShape {
            outer_radius: m.inflated_radius,
            loaded_radius: loaded,
            width: p.mesh.width,
            spin_rate: m.spin,
        };
        ports.cable.write(values, k, &shape);
        values.set_real(ports.gas_pressure, e.pressure);
        values.set_real(ports.cavity_volume, e.volume);
        values.set_real(ports.contact_area, e.contact_area);
        values.set_real(ports.contact_pressure, if e.contact_area > 0.0 { vertical / e.contact_area } else { 0.0 });
        let weighted = if vertical > 0.0 { e.contact_pressure_moment / vertical } else { 0.0 };
        values.set_real(ports.contact_pressure_weighted, weighted);
        values.set_real(ports.tire_mass, m.tire_mass);
        values.set_real(ports.added_mass, m.added_mass);
        values.set_real(ports.stable_step, m.stable_step);
        values.set_real(ports.inflated_radius, m.inflated_radius);
        for (i, (x, z)) in profile(&m.mesh.mid_rings, &m.x, &k.r, &k.q).into_iter().enumerate() {
            values.set_real(ports.profile_x[i], x);
            values.set_real(ports.profile_z[i], z);
        }
    }
}

impl Unit for TireFe {
    type Ports = TireFePorts;

    const INFO: UnitInfo = UnitInfo {
        name: "tire-fe",
        model_identifier: "tire_fe",
        description: "Finite-element tire: Mooney-Rivlin hexahedral tread and sidewalls (seed eq. 11), carcass cords, \
                      ideal-gas cavity, penalty deck contact with friction, rim spin (load side of node axle)",
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        default_stop_time: 1.0,
        default_step_size: 1e-4,
    };

    fn declare(t: &mut VariableTable) -> TireFePorts {
        let params = ParameterPorts::declare(t);
        let axle = t.node_load("axle", "wheel centre and axle frame (spin axis = frame y)");
        let axes = ["x", "y", "z"];
        let cable = CablePorts::declare(t, &axle);
        let profile_x = std::array::from_fn(|k| {
            t.output(&format!("profile_x[{}]", k + 1), "m", "loaded tread profile in the wheel plane, axle frame x")
        });
        let profile_z = std::array::from_fn(|k| {
            t.output(&format!("profile_z[{}]", k + 1), "m", "loaded tread profile in the wheel plane, axle frame z")
        });
        let ports = TireFePorts {
            params,
            axle,
            deflection: t.output(
                "deflection",
                "m",
                "depth of the inflated unloaded circle's lowest point below the deck",
            ),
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
                "secant vertical stiffness in contact (pressure-footprint estimate when airborne)",
            ),
            energy_dissipated: t.output(
                "energy_dissipated",
                "J",
                "energy dissipated since the start by contact damping and friction, mass damping and the bearing",
            ),
            spin_kinetic_energy: t.output(
                "spin_kinetic_energy",
                "J",
                "kinetic energy of the rim's spin and of the tire relative to the wheel centre",
            ),
            elastic_energy: t.output(
                "elastic_energy",
                "J",
                "elastic energy (rubber, cords, gas, contact) relative to the inflated unloaded tire",
            ),
            centre: [0, 1, 2]
                .map(|i| t.output(&format!("centre[{}]", i + 1), "m", &format!("wheel centre in D, {}", axes[i]))),
            axis: [0, 1, 2]
                .map(|i| t.output(&format!("axis[{}]", i + 1), "1", &format!("unit spin axis in D, {}", axes[i]))),
            loaded_radius: t.output(
                "loaded_radius",
                "m",
                "distance from the centre to the deck along the lowest point",
            ),
            cable,
            gas_pressure: t.output("gas_pressure", "Pa", "cavity gas pressure, gauge"),
            cavity_volume: t.output("cavity_volume", "m3", "gas cavity volume between rim and carcass"),
            contact_area: t.output(
                "contact_area",
                "m2",
                "footprint area: tributary area of the tread nodes in contact",
            ),
            contact_pressure: t.output(
                "contact_pressure",
                "Pa",
                "mean footprint pressure, vertical_load / contact_area",
            ),
            contact_pressure_weighted: t.output(
                "contact_pressure_weighted",
                "Pa",
                "load-weighted mean of the nodal pressures F_i / A_i (edge nodes barely touching count little)",
            ),
            tire_mass: t.output("tire_mass", "kg", "physical mass of the meshed tire"),
            added_mass: t.output("added_mass", "kg", "mass added by mass scaling (target_step)"),
            stable_step: t.output("stable_step", "s", "CFL sub-step of the explicit integration"),
            inflated_radius: t.output("inflated_radius", "m", "outer crown radius after inflation"),
            profile_x,
            profile_z,
        };
        let kinematics = axle.kinematics();
        let instantaneous = [ports.deflection, ports.slip_ratio, ports.slip_angle, ports.loaded_radius];
        for o in instantaneous.iter().chain(&ports.centre).chain(&ports.axis) {
            t.feedthrough(*o, &kinematics);
        }
        ports
    }

    fn initialize(ports: &TireFePorts, values: &mut Values, _t0: f64) -> Result<Self, UnitError> {
        let p = ports.params.read(values)?;
        let k = axle_kinematics(&ports.axle, |r| values.real(r))?;
        let unit = Self { model: Model::new(p, &k)? };
        let cable = ports.cable.load(|r| values.real(r))?;
        unit.write(ports, values, &k, cable);
        Ok(unit)
    }

    fn step(&mut self, ports: &TireFePorts, io: &mut StepIo<'_>) -> Result<(), UnitError> {
        let n = (io.h / self.model.stable_step).ceil().max(1.0);
        let h = io.h / n;
        let (mut end, mut residual) = (None, Vector3::zeros());
        for i in 1..=n as u64 {
            let tau = if i == n as u64 { io.h } else { i as f64 * h };
            let k = axle_kinematics(&ports.axle, |r| io.input_at(r, tau))?;
            let (f_cable, m_cable) = ports.cable.load(|r| io.input_at(r, tau))?;
            let axis = k.q * Vector3::y();
            residual = self.model.place_cable_load(&k, f_cable, m_cable);
            self.model
                .advance(h, &k, residual.dot(&axis))
                .map_err(|e| UnitError::new(format!("t = {:.6} s: {}", io.t + tau, e.message)))?;
            end = Some(k);
        }
        let k = end.expect("at least one sub-step");
        // The cable's force reaches the axle through the tread (in the rim
        // force); only the moment it does not make (the last sub-step's, at
        // the step's end inputs) passes on directly.
        self.write(ports, io.values, &k, (Vector3::zeros(), residual));
        Ok(())
    }
}
