//! `point-mass`: a rigid point mass under gravity that owns the motion of
//! interface node `body`, driven by the load it receives there.
//!
//! m r'' = f(t) + F_c + m g, with g = -9.80665 m/s^2 along deck z and F_c a
//! constant applied force (parameter `force[1..3]`, default 0: a thrust),
//! whose work F_c . (r - r0) is output as `applied_work`. The force is read
//! as the quadratic polynomial the master passes (input derivatives), for
//! which the update is exact: no integration error of its own, so every
//! error of a coupled run is the coupling's. Attitude stays the identity
//! (moments are ignored: a point has no rotational inertia).

use serde::{Deserialize, Serialize};
use tailhook_interfaces::nodes::NodeMotion;
use tailhook_interfaces::{RealRef, StepIo, Unit, UnitError, UnitInfo, Values, VariableTable};

/// Standard gravity, m/s^2 (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.80665;

#[derive(Debug, Clone)]
pub struct PointMassPorts {
    m: RealRef,
    r0: [RealRef; 3],
    v0: [RealRef; 3],
    g: RealRef,
    force: [RealRef; 3],
    node: NodeMotion,
    energy: RealRef,
    applied_work: RealRef,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PointMass {
    /// Mass, kg.
    m: f64,
    /// Gravitational acceleration magnitude, m/s^2, acting along -z.
    g: f64,
    r: [f64; 3],
    v: [f64; 3],
    /// Constant applied force, N (deck frame).
    #[serde(default)]
    force: [f64; 3],
    /// Initial position, m (for the applied force's work).
    #[serde(default)]
    r0: [f64; 3],
}

impl PointMass {
    fn write(&self, p: &PointMassPorts, values: &mut Values) {
        values.set_vec3(&p.node.r, self.r);
        values.set_vec3(&p.node.v, self.v);
        values.set_vec3(&p.node.w, [0.0; 3]);
        for (i, c) in [1.0, 0.0, 0.0, 0.0].into_iter().enumerate() {
            values.set_real(p.node.q[i], c);
        }
        let kinetic = 0.5 * self.m * self.v.iter().map(|x| x * x).sum::<f64>();
        values.set_real(p.energy, kinetic + self.m * self.g * self.r[2]);
        let work: f64 = (0..3).map(|i| self.force[i] * (self.r[i] - self.r0[i])).sum();
        values.set_real(p.applied_work, work);
    }
}

impl Unit for PointMass {
    type Ports = PointMassPorts;
    const INFO: UnitInfo = UnitInfo {
        name: "point-mass",
        model_identifier: "point_mass",
        description: "Point mass under gravity owning the motion of node `body`; exact for quadratic loads",
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        default_stop_time: 1.0,
        default_step_size: 1e-3,
    };

    fn declare(t: &mut VariableTable) -> PointMassPorts {
        let axes = ["x", "y", "z"];
        PointMassPorts {
            m: t.parameter("m", 1.0, "kg", "mass"),
            r0: [0, 1, 2]
                .map(|i| t.parameter(&format!("r0[{}]", i + 1), 0.0, "m", &format!("initial position, {}", axes[i]))),
            v0: [0, 1, 2]
                .map(|i| t.parameter(&format!("v0[{}]", i + 1), 0.0, "m/s", &format!("initial velocity, {}", axes[i]))),
            g: t.parameter("g", STANDARD_GRAVITY, "m/s2", "gravitational acceleration (acts along -z)"),
            force: [0, 1, 2].map(|i| {
                t.parameter(&format!("force[{}]", i + 1), 0.0, "N", &format!("constant applied force, {}", axes[i]))
            }),
            node: t.node_motion("body", "the mass"),
            energy: t.output("mechanical_energy", "J", "kinetic plus gravitational potential energy (z = 0 datum)"),
            applied_work: t.output("applied_work", "J", "work of the constant applied force since the start"),
        }
    }

    fn initialize(p: &PointMassPorts, values: &mut Values, _t0: f64) -> Result<Self, UnitError> {
        let m = values.real(p.m);
        if !(m.is_finite() && m > 0.0) {
            return Err(UnitError::parameter("m", m, "a positive finite mass in kg"));
        }
        let g = values.real(p.g);
        if !g.is_finite() {
            return Err(UnitError::parameter("g", g, "a finite acceleration in m/s2"));
        }
        let r0 = values.vec3(&p.r0);
        let unit = Self { m, g, r: r0, v: values.vec3(&p.v0), force: values.vec3(&p.force), r0 };
        if unit.r.iter().chain(&unit.v).chain(&unit.force).any(|x| !x.is_finite()) {
            return Err(UnitError::new("parameters r0, v0 and force must be finite"));
        }
        unit.write(p, values);
        Ok(unit)
    }

    fn step(&mut self, p: &PointMassPorts, io: &mut StepIo<'_>) -> Result<(), UnitError> {
        let h = io.h;
        for i in 0..3 {
            let [f0, f1, f2] = io.input_polynomial(p.node.f[i]);
            let gravity = if i == 2 { -self.m * self.g } else { 0.0 };
            let a0 = (f0 + self.force[i] + gravity) / self.m;
            let (a1, a2) = (f1 / self.m, f2 / self.m);
            self.r[i] += h * (self.v[i] + h * (a0 / 2.0 + h * (a1 / 6.0 + h * a2 / 24.0)));
            self.v[i] += h * (a0 + h * (a1 / 2.0 + h * a2 / 6.0));
        }
        self.write(p, io.values);
        Ok(())
    }
}
