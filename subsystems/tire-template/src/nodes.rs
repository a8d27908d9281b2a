//! The two nodes every tire level has, declared and read in one place so
//! `tire-point` and `tire-fe` cannot drift apart: node `axle` (the gear's
//! axle: kinematics in, the tire's load out) and node `cable`.
//!
//! Node `cable`: the wheel as the cable unit's tire-cable contact sees it.
//! The tire owns the motion (wheel centre, axle frame, their velocities;
//! the frame does not spin with the wheel) and takes the cable's load on the
//! wheel (force at the centre, moment about it). Extra components publish
//! the contact geometry: `cable.outer_radius[1]` (unloaded outer radius),
//! `cable.loaded_radius[1]` (centre to deck along the lowest point),
//! `cable.width[1]` (section width) and `cable.spin_rate[1]` (absolute spin
//! about the axle frame's y axis, so the cable can find the tread's velocity).

use crate::geometry::Kinematics;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use tailhook_interfaces::nodes::{NodeLoad, NodeMotion};
use tailhook_interfaces::{RealRef, UnitError, Values, VariableTable};

/// The axle kinematics read through `input` (set values or interpolated
/// ones); interpolated quaternions are normalized.
pub fn axle_kinematics(a: &NodeLoad, input: impl Fn(RealRef) -> f64) -> Result<Kinematics, UnitError> {
    let vec = |r: &[RealRef; 3]| Vector3::new(input(r[0]), input(r[1]), input(r[2]));
    let (r, v, w) = (vec(&a.r), vec(&a.v), vec(&a.w));
    let q = Quaternion::new(input(a.q[0]), input(a.q[1]), input(a.q[2]), input(a.q[3]));
    if r.iter().chain(v.iter()).chain(w.iter()).chain(q.coords.iter()).any(|x| !x.is_finite()) {
        return Err(UnitError::new(format!(
            "axle kinematics are not finite: r {r:?}, q {:?}, v {v:?}, w {w:?}",
            q.coords
        )));
    }
    if q.norm() < 1e-6 {
        return Err(UnitError::new(format!("axle.q = {:?} is no rotation (norm ~ 0)", q.coords)));
    }
    Ok(Kinematics { r, q: UnitQuaternion::from_quaternion(q), v, w })
}

/// Handles of node `cable`.
#[derive(Debug, Clone)]
pub struct CablePorts {
    node: NodeMotion,
    outer_radius: RealRef,
    loaded_radius: RealRef,
    width: RealRef,
    spin_rate: RealRef,
}

/// The wheel's geometry and spin as the cable unit needs them.
#[derive(Debug, Clone, Copy)]
pub struct WheelShape {
    /// Unloaded outer radius, m.
    pub outer_radius: f64,
    /// Centre to deck along the lowest point, m.
    pub loaded_radius: f64,
    /// Section width, m.
    pub width: f64,
    /// Absolute spin about the axle frame's y axis, rad/s.
    pub spin_rate: f64,
}

impl CablePorts {
    /// Declares node `cable`; its kinematics and loaded radius follow the
    /// `axle` kinematics directly.
    pub fn declare(t: &mut VariableTable, axle: &NodeLoad) -> Self {
        let node = t.node_motion("cable", "wheel centre and axle frame for the cable unit's tire-cable contact");
        let ports = Self {
            node,
            outer_radius: t.output("cable.outer_radius[1]", "m", "unloaded outer radius, for tire-cable contact"),
            loaded_radius: t.output(
                "cable.loaded_radius[1]",
                "m",
                "centre to deck along the lowest point, for tire-cable contact",
            ),
            width: t.output("cable.width[1]", "m", "section width, for tire-cable contact"),
            spin_rate: t.output("cable.spin_rate[1]", "rad/s", "absolute wheel spin about the axle frame's y axis"),
        };
        t.kinematics_feedthrough(axle, &node);
        t.feedthrough(ports.loaded_radius, &axle.kinematics());
        ports
    }

    /// The cable's force on the wheel (at the centre) and moment about the
    /// centre, D, read through `input`.
    pub fn load(&self, input: impl Fn(RealRef) -> f64) -> Result<(Vector3<f64>, Vector3<f64>), UnitError> {
        let vec = |r: &[RealRef; 3]| Vector3::new(input(r[0]), input(r[1]), input(r[2]));
        let (f, m) = (vec(&self.node.f), vec(&self.node.m));
        if f.iter().chain(m.iter()).any(|x| !x.is_finite()) {
            return Err(UnitError::new(format!("cable load on the wheel is not finite: f {f:?}, m {m:?}")));
        }
        Ok((f, m))
    }

    /// Writes the node's kinematics (the axle's) and the wheel's shape.
    pub fn write(&self, values: &mut Values, k: &Kinematics, shape: &WheelShape) {
        let n = &self.node;
        values.set_vec3(&n.r, k.r.into());
        for (i, x) in [k.q.w, k.q.i, k.q.j, k.q.k].into_iter().enumerate() {
            values.set_real(n.q[i], x);
        }
        values.set_vec3(&n.v, k.v.into());
        values.set_vec3(&n.w, k.w.into());
        values.set_real(self.outer_radius, shape.outer_radius);
        values.set_real(self.loaded_radius, shape.loaded_radius);
        values.set_real(self.width, shape.width);
        values.set_real(self.spin_rate, shape.spin_rate);
    }
}
