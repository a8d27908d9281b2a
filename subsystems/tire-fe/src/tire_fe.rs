//! `tire-fe`: the finite-element tire as the load side of node `axle`, with
//! exactly the ports of `tire-point` (plus its own parameters and outputs),
//! so a scenario swaps one for the other by the plugin name.
//!
//! Each macro step is cut into equal sub-steps no longer than the model's
//! CFL step ([`crate::model`]); the axle kinematics and the cable load are
//! sampled at each sub-step's end (`input_at`). The loads (axle force and
//! moment, the deck's force and its parts) are the means over the step's
//! sub-steps ([`crate::step_mean`]); the rest is the state at the step's
//! end, the footprint's pressures and the equivalent stiffness with the
//! deck load of that instant.
//!
//! Output definitions shared with `tire-point` (its geometry module gives
//! the heading, lateral and down directions): `deflection` is the depth of
//! the inflated unloaded circle's lowest point below the deck; the forces are
//! the sum of the deck's nodal contact forces; the slip ratio uses
//! `R_e = R_inflated - deflection/3` as `tire-point` does, so the two read
//! alike; `equivalent_stiffness` is the secant deck load / deflection at
//! the step's end in contact (above 1 mm) and, airborne, the pressure-footprint estimate
//! `p pi sqrt(D W)` that `tire-point` reports there. The axle load is the
//! force the tire puts on the rim nodes and its moment about the centre
//! without the spin component (the free bearing), plus the bearing's
//! reaction and the rim's gyroscopic moment, plus the cable's load.

use crate::model::Model;
use crate::parameters::ParameterPorts;
use crate::profile::{PROFILE_POINTS, profile};
use crate::step_mean::{MeanLoads, StepMean};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_deck::{DeckFrame, DeckPort};
use tailhook_interfaces::{RealRef, StepIo, Unit, UnitError, UnitInfo, Values, VariableTable};
use tailhook_tire_template::geometry::{Contact, Kinematics};
use tailhook_tire_template::nodes::{WheelShape, axle_kinematics};
use tailhook_tire_template::slip::{slip_angle, slip_ratio};
use tailhook_tire_template::{LoadFeedthrough, TirePorts, TireReport};

/// Value references of the unit: its parameters, the ports every tire
/// level shares, and its own outputs.
#[derive(Debug, Clone)]
pub struct TireFePorts {
    params: ParameterPorts,
    shared: TirePorts,
    gas_pressure: RealRef,
    cavity_volume: RealRef,
    contact_area: RealRef,
    contact_pressure: RealRef,
    contact_pressure_weighted: RealRef,
    rim_contact_force: RealRef,
    tire_mass: RealRef,
    added_mass: RealRef,
    rim_inertia: RealRef,
    stable_step: RealRef,
    inflated_radius: RealRef,
    profile_x: [RealRef; PROFILE_POINTS],
    profile_z: [RealRef; PROFILE_POINTS],
    deck: DeckPort,
}

/// The unit.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TireFe {
    pub model: Model,
    /// The profile's working list (kept: no allocation per step).
    #[serde(skip)]
    profile_polar: Vec<(f64, f64)>,
}

impl TireFe {
    /// Writes every output for the kinematics `k` (D) over the deck `deck`,
    /// with the loads `loads`.
    fn write(
        &mut self,
        ports: &TireFePorts,
        values: &mut Values,
        k: &Kinematics,
        deck: &DeckFrame,
        loads: &MeanLoads,
        cable: (Vector3<f64>, Vector3<f64>),
    ) {
        ports.deck.write(values, &self.model.deck_reaction);
        let m = &self.model;
        let p = &m.p;
        let e = &m.eval;
        // The geometry in the deck's surface frame, its directions back in D.
        let mut c = Contact::new(&k.relative_to(deck), m.inflated_radius, p.deck_height);
        for u in [&mut c.axis, &mut c.heading, &mut c.lateral, &mut c.down] {
            *u = deck.vector_to_global(u);
        }
        let omega = m.spin - k.w.dot(&c.axis);
        let vertical = loads.contact_force.dot(&deck.normal());
        // The footprint's outputs pair a load with the contact of one
        // instant (the step's end), not with the step's mean.
        let vertical_now = e.contact_force.dot(&deck.normal());
        let longitudinal = loads.contact_force.dot(&c.heading);
        let lateral = loads.contact_force.dot(&c.lateral);
        let force = loads.rim_force + cable.0;
        let moment = loads.rim_moment + cable.1;
        let bearing = if omega == 0.0 { 0.0 } else { -p.bearing_friction_torque.copysign(omega) };
        let moment =
            moment - moment.dot(&c.axis) * c.axis - bearing * c.axis - p.wheel_inertia * m.spin * k.w.cross(&c.axis);
        let floor = p.slip_velocity_floor;
        let stiffness = if e.contact_nodes > 0 && c.deflection > 1e-3 {
            vertical_now / c.deflection
        } else {
            p.inflation_pressure * std::f64::consts::PI * (2.0 * m.inflated_radius * p.mesh.width).sqrt()
        };
        // The tire's extent along the down direction: centre to deck when loaded.
        let loaded = m.mesh.tread.iter().map(|&(a, _)| (m.x[a] - k.r).dot(&c.down)).fold(0.0, f64::max);
        let loaded = if e.contact_nodes > 0 { m.inflated_radius - c.deflection } else { loaded };
        let report = TireReport {
            axle_force: force,
            axle_moment: moment,
            deflection: c.deflection,
            vertical_load: vertical,
            longitudinal_force: longitudinal,
            lateral_force: lateral,
            slip_ratio: slip_ratio(omega, c.effective_radius, c.v_long, floor),
            slip_angle: slip_angle(c.v_lat, c.v_long, floor),
            spin_rate: omega,
            in_contact: e.contact_nodes > 0,
            equivalent_stiffness: stiffness,
            energy_dissipated: m.dissipated,
            spin_kinetic_energy: m.spin_kinetic_energy(k),
            elastic_energy: m.elastic_energy(),
            axis: c.axis,
            loaded_radius: loaded,
            shape: WheelShape {
                outer_radius: m.inflated_radius,
                loaded_radius: loaded,
                width: p.mesh.width,
                spin_rate: m.spin,
            },
        };
        ports.shared.write(values, k, &report);
        values.set_real(ports.gas_pressure, e.pressure);
        values.set_real(ports.cavity_volume, e.volume);
        values.set_real(ports.contact_area, e.contact_area);
        let pressure = if e.contact_area > 0.0 { vertical_now / e.contact_area } else { 0.0 };
        values.set_real(ports.contact_pressure, pressure);
        let weighted = if vertical_now > 0.0 { e.contact_pressure_moment / vertical_now } else { 0.0 };
        values.set_real(ports.contact_pressure_weighted, weighted);
        values.set_real(ports.rim_contact_force, e.rim_contact_force);
        values.set_real(ports.tire_mass, m.tire_mass);
        values.set_real(ports.rim_inertia, p.wheel_inertia);
        values.set_real(ports.added_mass, m.added_mass);
        values.set_real(ports.stable_step, m.stable_step);
        values.set_real(ports.inflated_radius, m.inflated_radius);
        for (i, (x, z)) in profile(&m.mesh.mid_rings, &m.x, &k.r, &k.q, &mut self.profile_polar).into_iter().enumerate()
        {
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
        let shared = TirePorts::declare(t, LoadFeedthrough::Integrated);
        let profile_x = std::array::from_fn(|k| {
            t.output(&format!("profile_x[{}]", k + 1), "m", "loaded tread profile in the wheel plane, axle frame x")
        });
        let profile_z = std::array::from_fn(|k| {
            t.output(&format!("profile_z[{}]", k + 1), "m", "loaded tread profile in the wheel plane, axle frame z")
        });
        TireFePorts {
            params,
            shared,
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
            rim_contact_force: t.output(
                "rim_contact_force",
                "N",
                "sum of the normal forces between the cavity wall and the rim's flange tips (bottoming)",
            ),
            tire_mass: t.output("tire_mass", "kg", "physical mass of the meshed tire"),
            added_mass: t.output("added_mass", "kg", "mass added by mass scaling (target_step)"),
            rim_inertia: t.output(
                "rim_inertia",
                "kg.m2",
                "polar inertia left to the rigid rim: wheel_inertia minus the mesh's own",
            ),
            stable_step: t.output("stable_step", "s", "CFL sub-step of the explicit integration"),
            inflated_radius: t.output("inflated_radius", "m", "outer crown radius after inflation"),
            profile_x,
            profile_z,
            deck: DeckPort::declare(t),
        }
    }

    fn initialize(ports: &TireFePorts, values: &mut Values, _t0: f64) -> Result<Self, UnitError> {
        let p = ports.params.read(values)?;
        let k = axle_kinematics(&ports.shared.axle, |r| values.real(r))?;
        let deck = ports.deck.read(values)?;
        let mut unit = Self { model: Model::on_deck(p, &k, deck)?, profile_polar: Vec::new() };
        let cable = ports.shared.cable.load(|r| values.real(r))?;
        let loads = MeanLoads::of(&unit.model.eval);
        unit.write(ports, values, &k, &deck, &loads, cable);
        Ok(unit)
    }

    fn step(&mut self, ports: &TireFePorts, io: &mut StepIo<'_>) -> Result<(), UnitError> {
        let n = (io.h / self.model.stable_step).ceil().max(1.0);
        let h = io.h / n;
        let (mut end, mut residual) = (None, Vector3::zeros());
        let mut mean = StepMean::default();
        self.model.deck_reaction.begin();
        for i in 1..=n as u64 {
            let tau = if i == n as u64 { io.h } else { i as f64 * h };
            let k = axle_kinematics(&ports.shared.axle, |r| io.input_at(r, tau))?;
            self.model.deck = ports.deck.read_with(|r| io.input_at(r, tau))?;
            let (f_cable, m_cable) = ports.shared.cable.load(|r| io.input_at(r, tau))?;
            let axis = k.q * Vector3::y();
            residual = self.model.place_cable_load(&k, f_cable, m_cable);
            self.model
                .advance(h, &k, residual.dot(&axis))
                .map_err(|e| UnitError::new(format!("t = {:.6} s: {}", io.t + tau, e.message)))?;
            self.model.deck_reaction.elapse(h);
            mean.add(&self.model.eval, h);
            end = Some(k);
        }
        let k = end.expect("at least one sub-step");
        // The cable's force reaches the axle through the tread (in the rim
        // force); only the moment it does not make (the last sub-step's, at
        // the step's end inputs) passes on directly.
        let deck = self.model.deck;
        let loads = mean.mean(-self.model.deck_reaction.mean().0).expect("at least one sub-step");
        self.write(ports, io.values, &k, &deck, &loads, (Vector3::zeros(), residual));
        Ok(())
    }
}
