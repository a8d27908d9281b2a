//! `uav-6dof`: the fuselage rigid body with aerodynamics (seed eq. 7),
//! constant thrust at a body point (seed 2.2.1) and four hardpoint nodes that
//! the gear and hook units join.
//!
//! Each hardpoint node's frame is the body frame translated to the hardpoint;
//! the loads the units return there act on the fuselage. Energy bookkeeping
//! outputs (kinetic, potential, work of thrust, of aero, of the hardpoint
//! loads) close the ledger: kinetic + potential - initial = the three works.

use crate::aero::{AeroLoads, AeroModel, AlphaTable};
use crate::rigid_body::{Load, RigidBody, State};
use crate::touchdown;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};
use tailhook_interfaces::nodes::NodeMotion;
use tailhook_interfaces::{RealRef, StepIo, StringRef, Unit, UnitError, UnitInfo, Values, VariableTable};

/// The hardpoints, in the order of [`UavPorts::hardpoints`].
pub const HARDPOINTS: [&str; 4] = ["nlg", "mlg_left", "mlg_right", "hook"];

/// Standard gravity, m/s^2.
pub const STANDARD_GRAVITY: f64 = 9.80665;

#[derive(Debug, Clone)]
pub struct UavPorts {
    mass: RealRef,
    inertia: [RealRef; 6],
    gravity: RealRef,
    thrust: RealRef,
    thrust_point: [RealRef; 3],
    thrust_direction: [RealRef; 3],
    rho: RealRef,
    area: RealRef,
    span: RealRef,
    chord: RealRef,
    wind: RealRef,
    polars: [RealRef; 6],
    lateral: [RealRef; 6],
    aero_table_file: StringRef,
    hardpoint_body: [[RealRef; 3]; 4],
    speed: RealRef,
    sink_rate: RealRef,
    attitude: [RealRef; 3],
    touchdown_point: [RealRef; 3],
    touchdown_height: RealRef,
    x0: RealRef,
    x0_reference: tailhook_interfaces::IntegerRef,
    y0: RealRef,
    max_substep: RealRef,
    pub hardpoints: [NodeMotion; 4],
    out_position: [RealRef; 3],
    out_velocity: [RealRef; 3],
    out_euler: [RealRef; 3],
    out_rates: [RealRef; 3],
    out_cg_height: RealRef,
    out_alpha: RealRef,
    out_beta: RealRef,
    out_airspeed: RealRef,
    out_lift: RealRef,
    out_drag: RealRef,
    out_pitching_moment: RealRef,
    out_aero_force: [RealRef; 3],
    out_kinetic: RealRef,
    out_potential: RealRef,
    out_work_thrust: RealRef,
    out_work_aero: RealRef,
    out_work_hardpoints: RealRef,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Uav6Dof {
    body: RigidBody,
    frame: Airframe,
    max_substep: f64,
    work_thrust: f64,
    work_aero: f64,
    work_hardpoints: f64,
}

/// What stays fixed during a run: aerodynamics, thrust, hardpoint geometry.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Airframe {
    aero: AeroModel,
    /// Air velocity over the deck (wind over deck), deck frame, m/s.
    air_velocity: Vector3<f64>,
    /// Thrust magnitude, N, its point (from the CG) and unit direction, body frame.
    thrust: f64,
    thrust_point: Vector3<f64>,
    thrust_direction: Vector3<f64>,
    hardpoints: [Vector3<f64>; 4],
}

fn vec3(values: &Values, r: &[RealRef; 3]) -> Vector3<f64> {
    Vector3::from(values.vec3(r))
}

fn positive(values: &Values, r: RealRef, name: &str, unit: &str) -> Result<f64, UnitError> {
    let x = values.real(r);
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(UnitError::parameter(name, x, &format!("a positive finite value in {unit}")))
    }
}

impl Airframe {
    fn aero_loads(&self, s: &State) -> AeroLoads {
        let q = s.attitude();
        let v_air_body = q.inverse() * (s.v - self.air_velocity);
        self.aero.loads(v_air_body, s.w)
    }

    /// Node kinematics of hardpoint `i` for state `s`: (r, v, w) in the deck frame.
    fn hardpoint_motion(&self, s: &State, i: usize) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let q = s.attitude();
        let arm = q * self.hardpoints[i];
        let w = q * s.w;
        (s.r + arm, s.v + w.cross(&arm), w)
    }
}

impl Uav6Dof {
    fn write(&self, p: &UavPorts, values: &mut Values) {
        let s = &self.body.state;
        let q = s.attitude();
        for (i, node) in p.hardpoints.iter().enumerate() {
            let (r, v, w) = self.frame.hardpoint_motion(s, i);
            values.set_vec3(&node.r, r.into());
            values.set_vec3(&node.v, v.into());
            values.set_vec3(&node.w, w.into());
            for (k, c) in [q.w, q.i, q.j, q.k].into_iter().enumerate() {
                values.set_real(node.q[k], c);
            }
        }
        let (roll, pitch, yaw) = touchdown::euler(&q);
        let aero = self.frame.aero_loads(s);
        values.set_vec3(&p.out_position, s.r.into());
        values.set_vec3(&p.out_velocity, s.v.into());
        values.set_vec3(&p.out_euler, [roll, pitch, yaw]);
        values.set_vec3(&p.out_rates, s.w.into());
        values.set_real(p.out_cg_height, s.r.z);
        values.set_real(p.out_alpha, aero.alpha);
        values.set_real(p.out_beta, aero.beta);
        values.set_real(p.out_airspeed, aero.airspeed);
        values.set_real(p.out_lift, aero.lift);
        values.set_real(p.out_drag, aero.drag);
        values.set_real(p.out_pitching_moment, aero.pitching_moment);
        values.set_vec3(&p.out_aero_force, (q * aero.force_body).into());
        values.set_real(p.out_kinetic, self.body.kinetic_energy());
        values.set_real(p.out_potential, self.body.potential_energy());
        values.set_real(p.out_work_thrust, self.work_thrust);
        values.set_real(p.out_work_aero, self.work_aero);
        values.set_real(p.out_work_hardpoints, self.work_hardpoints);
    }
}

impl Unit for Uav6Dof {
    type Ports = UavPorts;
    const INFO: UnitInfo = UnitInfo {
        name: "uav-6dof",
        model_identifier: "uav_6dof",
        description: "Rigid 6-DoF carrier UAV: table aerodynamics (seed eq. 7), constant thrust, hardpoint nodes nlg, mlg_left, mlg_right, hook",
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        default_stop_time: 1.0,
        default_step_size: 1e-4,
    };

    fn declare(t: &mut VariableTable) -> UavPorts {
        let xyz = ["x", "y", "z"];
        let v3 = |t: &mut VariableTable, name: &str, start: [f64; 3], unit: &str, what: &str| {
            [0, 1, 2]
                .map(|i| t.parameter(&format!("{name}[{}]", i + 1), start[i], unit, &format!("{what}, {}", xyz[i])))
        };
        let mass = t.parameter("mass", 16500.0, "kg", "fuselage rigid-body mass (seed 4.1)");
        let inertia = [
            t.parameter("inertia_xx", 1.5e5, "kg.m2", "roll inertia about the CG, body frame (estimate)"),
            t.parameter("inertia_yy", 1.2e5, "kg.m2", "pitch inertia (estimate)"),
            t.parameter("inertia_zz", 2.6e5, "kg.m2", "yaw inertia (estimate)"),
            t.parameter("inertia_xy", 0.0, "kg.m2", "tensor entry xy (not the negated product)"),
            t.parameter("inertia_xz", 0.0, "kg.m2", "tensor entry xz"),
            t.parameter("inertia_yz", 0.0, "kg.m2", "tensor entry yz"),
        ];
        let gravity = t.parameter("gravity", STANDARD_GRAVITY, "m/s2", "gravitational acceleration (deck -z)");
        let thrust = t.parameter("thrust", 14_000.0 * STANDARD_GRAVITY, "N", "constant thrust, 14 t (seed 2.2.1)");
        let thrust_point =
            v3(t, "thrust_point_body", [-3.0, 0.0, 0.0], "m", "thrust application point from the CG (estimate)");
        let thrust_direction = v3(t, "thrust_direction_body", [1.0, 0.0, 0.0], "1", "thrust direction");
        let rho = t.parameter("air_density", 1.225, "kg/m3", "air density (sea level)");
        let area = t.parameter("reference_area", 74.0, "m2", "wing reference area (estimate)");
        let span = t.parameter("reference_span", 18.9, "m", "reference span (X-47B)");
        let chord = t.parameter("reference_chord", 3.9, "m", "mean aerodynamic chord, area / span (estimate)");
        let wind = t.parameter("wind_over_deck", 15.0, "m/s", "headwind along deck -x: airspeed = deck speed + this");
        let polars = [
            t.parameter("cl0", 0.24, "1", "lift coefficient at zero alpha (estimate: CL 0.63 at 8 deg)"),
            t.parameter("cl_alpha", 2.8, "1", "lift slope, 1/rad (estimate, AR 4-6, 50 deg sweep)"),
            t.parameter("cd0", 0.02, "1", "zero-lift drag, gear down (estimate)"),
            t.parameter("cd_k", 0.07, "1", "induced drag factor 1/(pi e AR) (estimate)"),
            t.parameter("cm0", 0.01, "1", "pitching moment at zero alpha (estimate)"),
            t.parameter("cm_alpha", -0.1, "1", "pitch stiffness, 1/rad (estimate)"),
        ];
        let lateral = [
            t.parameter("cy_beta", -0.3, "1", "side force slope, 1/rad (estimate)"),
            t.parameter("cl_beta", -0.05, "1", "roll moment slope (dihedral effect), 1/rad (estimate)"),
            t.parameter("cn_beta", 0.02, "1", "yaw moment slope (weathercock, tailless), 1/rad (estimate)"),
            t.parameter("cl_p", -0.3, "1", "roll damping per p b / 2V (estimate)"),
            t.parameter("cm_q", -3.0, "1", "pitch damping per q c / 2V (estimate)"),
            t.parameter("cn_r", -0.1, "1", "yaw damping per r b / 2V (estimate)"),
        ];
        let aero_table_file = t.string_parameter(
            "aero_table_file",
            "",
            "CSV of alpha_deg, C_x, C_z, C_m in aerospace body axes; empty: built from cl0, cl_alpha, cd0, cd_k, cm0, cm_alpha",
        );
        let defaults = [[4.2, 0.0, -0.9], [-0.6, 2.1, -1.0], [-0.6, -2.1, -1.0], [-4.5, 0.0, -0.5]];
        let hardpoint_body = [0, 1, 2, 3].map(|i| {
            v3(
                t,
                &format!("{}_body", HARDPOINTS[i]),
                defaults[i],
                "m",
                &format!("{} hardpoint from the CG, body frame (estimate)", HARDPOINTS[i]),
            )
        });
        let speed = t.parameter("speed", 60.0, "m/s", "initial horizontal speed over the deck, along +x (seed 4.1)");
        let sink_rate = t.parameter("sink_rate", 4.5, "m/s", "initial sink rate, downward (seed 4.1)");
        let attitude = [
            t.parameter("roll", 0.0, "rad", "initial roll, right wing down positive"),
            t.parameter("pitch", 0.065, "rad", "initial pitch, nose up positive (8 deg alpha on a 4.3 deg glide path)"),
            t.parameter("yaw", 0.0, "rad", "initial heading about deck +z, nose left positive"),
        ];
        let touchdown_point =
            v3(t, "touchdown_point_body", [-0.6, 0.0, -1.8], "m", "body point placed at touchdown_height at the start");
        let touchdown_height =
            t.parameter("touchdown_height", 0.0, "m", "height of touchdown_point_body above the deck at the start");
        let x0 = t.parameter("x0", 0.0, "m", "initial deck x of the CG (or of the touchdown point, x0_reference = 1)");
        let y0 = t.parameter("y0", 0.0, "m", "initial deck y of the CG (or of the touchdown point, x0_reference = 1)");
        let x0_reference = t.integer_parameter(
            "x0_reference",
            0,
            "what (x0, y0) place: 0 the CG, 1 touchdown_point_body (e.g. the hook point d before the cable)",
        );
        let max_substep = t.parameter("max_substep", 1e-3, "s", "longest RK4 sub-step inside a macro step");
        let hardpoints = [0, 1, 2, 3].map(|i| t.node_motion(HARDPOINTS[i], &format!("{} hardpoint", HARDPOINTS[i])));
        let out3 = |t: &mut VariableTable, name: &str, unit: &str, what: &str| {
            [0, 1, 2].map(|i| t.output(&format!("{name}[{}]", i + 1), unit, &format!("{what}, {}", xyz[i])))
        };
        UavPorts {
            mass,
            inertia,
            gravity,
            thrust,
            thrust_point,
            thrust_direction,
            rho,
            area,
            span,
            chord,
            wind,
            polars,
            lateral,
            aero_table_file,
            hardpoint_body,
            speed,
            sink_rate,
            attitude,
            touchdown_point,
            touchdown_height,
            x0,
            x0_reference,
            y0,
            max_substep,
            hardpoints,
            out_position: out3(t, "cg_position", "m", "centre of gravity, deck frame"),
            out_velocity: out3(t, "cg_velocity", "m/s", "centre of gravity velocity, deck frame"),
            out_euler: [
                t.output("euler[1]", "rad", "roll, right wing down positive"),
                t.output("euler[2]", "rad", "pitch, nose up positive"),
                t.output("euler[3]", "rad", "heading about deck +z"),
            ],
            out_rates: out3(t, "body_rates", "rad/s", "angular velocity, body frame"),
            out_cg_height: t.output("cg_height", "m", "height of the centre of gravity above the deck"),
            out_alpha: t.output("alpha", "rad", "angle of attack"),
            out_beta: t.output("beta", "rad", "sideslip angle"),
            out_airspeed: t.output("airspeed", "m/s", "airspeed (deck speed plus wind over deck)"),
            out_lift: t.output("lift", "N", "aerodynamic lift (wind axes)"),
            out_drag: t.output("drag", "N", "aerodynamic drag (wind axes)"),
            out_pitching_moment: t.output("pitching_moment", "N.m", "aerodynamic pitching moment M, nose up positive"),
            out_aero_force: out3(t, "aero_force", "N", "aerodynamic force, deck frame"),
            out_kinetic: t.output("kinetic_energy", "J", "translational plus rotational kinetic energy"),
            out_potential: t.output("potential_energy", "J", "gravitational potential energy, deck datum"),
            out_work_thrust: t.output("work_thrust", "J", "work done by thrust since the start"),
            out_work_aero: t.output("work_aero", "J", "work done by aerodynamic loads since the start"),
            out_work_hardpoints: t.output("work_hardpoints", "J", "work done by the hardpoint loads since the start"),
        }
    }

    fn initialize(p: &UavPorts, values: &mut Values, _t0: f64) -> Result<Self, UnitError> {
        let mass = positive(values, p.mass, "mass", "kg")?;
        let [ixx, iyy, izz, ixy, ixz, iyz] = p.inertia.map(|r| values.real(r));
        let inertia = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        let gravity = values.real(p.gravity);
        if !(gravity.is_finite() && gravity >= 0.0) {
            return Err(UnitError::parameter("gravity", gravity, "a finite acceleration >= 0 in m/s2"));
        }
        let thrust = values.real(p.thrust);
        if !thrust.is_finite() {
            return Err(UnitError::parameter("thrust", thrust, "a finite force in N"));
        }
        let dir = vec3(values, &p.thrust_direction);
        if (dir.norm() - 1.0).abs() > 1e-9 {
            return Err(UnitError::parameter(
                "thrust_direction_body",
                format!("{:?}", dir.as_slice()),
                "a unit vector",
            ));
        }
        let [cl0, cla, cd0, k, cm0, cma] = p.polars.map(|r| values.real(r));
        let file = values.string(p.aero_table_file).to_string();
        let table = if file.is_empty() {
            AlphaTable::from_polars(cl0, cla, cd0, k, cm0, cma)
        } else {
            let text = std::fs::read_to_string(&file)
                .map_err(|e| UnitError::new(format!("parameter \"aero_table_file\" = \"{file}\": cannot read: {e}")))?;
            AlphaTable::parse(&text, &file).map_err(UnitError::new)?
        };
        let [cy_beta, cl_beta, cn_beta, cl_p, cm_q, cn_r] = p.lateral.map(|r| values.real(r));
        let aero = AeroModel {
            table,
            rho: values.real(p.rho),
            area: positive(values, p.area, "reference_area", "m2")?,
            span: positive(values, p.span, "reference_span", "m")?,
            chord: positive(values, p.chord, "reference_chord", "m")?,
            cy_beta,
            cl_beta,
            cn_beta,
            cl_p,
            cm_q,
            cn_r,
        };
        if !(aero.rho >= 0.0 && aero.rho.is_finite()) {
            return Err(UnitError::parameter("air_density", aero.rho, "a density >= 0 in kg/m3"));
        }
        let [roll, pitch, yaw] = p.attitude.map(|r| values.real(r));
        let q = touchdown::attitude(roll, pitch, yaw);
        let point = vec3(values, &p.touchdown_point);
        let mut r0 =
            touchdown::cg_position(&q, &point, values.real(p.touchdown_height), values.real(p.x0), values.real(p.y0));
        match values.integer(p.x0_reference) {
            0 => {}
            1 => {
                // (x0, y0) is where the touchdown point is: move the CG by its offset.
                let offset = q * point;
                r0.x -= offset.x;
                r0.y -= offset.y;
            }
            other => return Err(UnitError::parameter("x0_reference", other, "0 (the CG) or 1 (the touchdown point)")),
        }
        let state = State {
            r: r0,
            q: *q.quaternion(),
            v: Vector3::new(values.real(p.speed), 0.0, -values.real(p.sink_rate)),
            w: Vector3::zeros(),
        };
        if state.r.iter().chain(state.v.iter()).any(|x| !x.is_finite()) {
            return Err(UnitError::new("the touchdown description gives a non-finite initial state"));
        }
        let body = RigidBody::new(mass, inertia, gravity, state).ok_or_else(|| {
            UnitError::parameter("inertia_*", format!("{inertia:?}"), "a symmetric positive definite tensor in kg.m2")
        })?;
        let max_substep = positive(values, p.max_substep, "max_substep", "s")?;
        let unit = Self {
            body,
            frame: Airframe {
                aero,
                air_velocity: Vector3::new(-values.real(p.wind), 0.0, 0.0),
                thrust,
                thrust_point: vec3(values, &p.thrust_point),
                thrust_direction: dir,
                hardpoints: p.hardpoint_body.map(|h| vec3(values, &h)),
            },
            max_substep,
            work_thrust: 0.0,
            work_aero: 0.0,
            work_hardpoints: 0.0,
        };
        unit.write(p, values);
        Ok(unit)
    }

    fn step(&mut self, p: &UavPorts, io: &mut StepIo<'_>) -> Result<(), UnitError> {
        let n = (io.h / self.max_substep).ceil().max(1.0) as usize;
        let dt = io.h / n as f64;
        for k in 0..n {
            let tau0 = k as f64 * dt;
            let me = &self.frame;
            let io_ref = &*io;
            let works = self.body.rk4(dt, |tau, s| {
                let q = s.attitude();
                let aero = me.aero_loads(s);
                let thrust_body = me.thrust_direction * me.thrust;
                let mut force = q * (aero.force_body + thrust_body);
                let mut moment = aero.moment_body + me.thrust_point.cross(&thrust_body);
                let v_cg_body = q.inverse() * s.v;
                let p_thrust = thrust_body.dot(&(v_cg_body + s.w.cross(&me.thrust_point)));
                let p_aero = aero.force_body.dot(&v_cg_body) + aero.moment_body.dot(&s.w);
                let mut p_hard = 0.0;
                for (i, node) in p.hardpoints.iter().enumerate() {
                    let f = Vector3::from([0, 1, 2].map(|c| io_ref.input_at(node.f[c], tau0 + tau)));
                    let m = Vector3::from([0, 1, 2].map(|c| io_ref.input_at(node.m[c], tau0 + tau)));
                    let (_, v, w) = me.hardpoint_motion(s, i);
                    let arm = q * me.hardpoints[i];
                    force += f;
                    moment += q.inverse() * (m + arm.cross(&f));
                    p_hard += f.dot(&v) + m.dot(&w);
                }
                (Load { force, moment_body: moment }, [p_thrust, p_aero, p_hard])
            });
            self.work_thrust += works[0];
            self.work_aero += works[1];
            self.work_hardpoints += works[2];
            if !self.body.state.r.iter().chain(self.body.state.v.iter()).all(|x| x.is_finite()) {
                return Err(UnitError::new(format!("the state became non-finite at t = {} s", io.t + tau0 + dt)));
            }
        }
        self.write(p, io.values);
        Ok(())
    }
}
