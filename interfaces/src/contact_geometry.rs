//! Contact geometry that one unit publishes and another uses (DESIGN.md
//! section 3, "contact coupling at shared interface nodes").
//!
//! The hook head is a chain of [`HEAD_CAPSULE_COUNT`] capsules in the head
//! frame (origin at the hook point, x towards the pivot along the shank, z the
//! hook's normal, y lateral; the frame of the `head` node). Both hook levels
//! declare it as parameters with [`declare_head_geometry`] and the cable unit
//! declares the same names, so a scenario sets the geometry once per side and
//! both read it with [`read_head_geometry`]; the capsules' order names the
//! hook region a contact is on ([`HEAD_REGIONS`]).
//!
//! The cable returns the contact point in the head frame as the extra node
//! component `head.contact_point[1..3]` ([`HEAD_CONTACT_POINT`]) and the hook
//! outputs its effective translational mass at the head as
//! `head.effective_mass[1]` ([`HEAD_EFFECTIVE_MASS`]), so the cable can carry
//! a local proxy of the hook through its sub-steps. A node join wires both.

use crate::variables::{RealRef, Values, VariableTable};
use serde::{Deserialize, Serialize};

/// Number of capsules in the hook head chain.
pub const HEAD_CAPSULE_COUNT: usize = 4;

/// Hook regions, one per capsule, from the hook point towards the pivot.
pub const HEAD_REGIONS: [&str; HEAD_CAPSULE_COUNT] = ["head", "groove", "head-shank junction", "shank"];

/// Component symbol of the contact point on the head, head frame, m.
pub const HEAD_CONTACT_POINT: &str = "contact_point";
/// Component symbol of the hook's effective mass at the head, kg.
pub const HEAD_EFFECTIVE_MASS: &str = "effective_mass";

/// A capsule: the points within `radius` of the segment a-b. Frame and units
/// as the chain's (head frame, m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Capsule {
    pub a: [f64; 3],
    pub b: [f64; 3],
    pub radius: f64,
}

/// The hook head's contact geometry in the head frame, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HeadGeometry {
    pub capsules: [Capsule; HEAD_CAPSULE_COUNT],
}

impl Default for HeadGeometry {
    /// An X-47B-class hook point [E, engineering estimate]: the head, a
    /// 25 mm radius lip from the hook point reaching 120 mm forward (head
    /// frame -z, the side that meets the pendant; 3.4 pendant diameters),
    /// nearly square to the shank (20 mm towards the pivot: a lip leaning
    /// 60 mm back let the engaged pendant go in the engagement scenario).
    /// Reaching 100 mm, the pendant met the lip's rounded end at 2 deg of
    /// roll and with hook-fe, friction held it there and the rising head
    /// rode over it (README, "The arrested landing": the catch turns on
    /// 20 mm of the lip's shape, which the seed does not give);
    /// the groove (throat) behind it along the shank line, 20 mm radius,
    /// where a 17.5 mm radius pendant sits, held by the lip; then the 40 mm
    /// radius head-shank junction and the 45 mm radius shank tube.
    ///
    /// Why the lip: a straight chain lets an engaged pendant slide along the
    /// shank and off past the hook point, because the arresting pull has a
    /// component towards the point whenever the shank trails (seen: the
    /// engagement scenario lost the pendant 50 ms after catching it).
    fn default() -> Self {
        let cap = |a: [f64; 3], b: [f64; 3], radius: f64| Capsule { a, b, radius };
        Self {
            capsules: [
                cap([0.0, 0.0, 0.0], [0.02, 0.0, -0.12], 0.025),
                cap([0.03, 0.0, 0.0], [0.12, 0.0, 0.0], 0.02),
                cap([0.12, 0.0, 0.0], [0.26, 0.0, 0.0], 0.04),
                cap([0.26, 0.0, 0.0], [1.0, 0.0, 0.0], 0.045),
            ],
        }
    }
}

impl HeadGeometry {
    /// Checks that every radius is positive and every value finite.
    pub fn validate(&self) -> Result<(), String> {
        for (k, c) in self.capsules.iter().enumerate() {
            let finite = c.a.iter().chain(&c.b).all(|x| x.is_finite());
            if !(finite && c.radius.is_finite() && c.radius > 0.0) {
                return Err(format!(
                    "head_capsule[{}] ({}): expected finite end points and a positive radius, got a = {:?}, b = {:?}, radius = {}",
                    k + 1,
                    HEAD_REGIONS[k],
                    c.a,
                    c.b,
                    c.radius
                ));
            }
        }
        Ok(())
    }
}

/// Parameter handles of a [`HeadGeometry`].
#[derive(Debug, Clone, Copy)]
pub struct HeadGeometryRefs {
    a: [[RealRef; 3]; HEAD_CAPSULE_COUNT],
    b: [[RealRef; 3]; HEAD_CAPSULE_COUNT],
    radius: [RealRef; HEAD_CAPSULE_COUNT],
}

/// Declares `head_capsule[k].a[i]`, `head_capsule[k].b[i]` and
/// `head_capsule[k].radius` (k = 1..4, i = 1..3) with `defaults`.
pub fn declare_head_geometry(t: &mut VariableTable, defaults: &HeadGeometry) -> HeadGeometryRefs {
    let axes = ["x", "y", "z"];
    let end = |t: &mut VariableTable, k: usize, which: &str, x: [f64; 3]| {
        [0, 1, 2].map(|i| {
            t.parameter(
                &format!("head_capsule[{}].{which}[{}]", k + 1, i + 1),
                x[i],
                "m",
                &format!("hook head capsule {} ({}) end {which}, head frame {}", k + 1, HEAD_REGIONS[k], axes[i]),
            )
        })
    };
    let c = &defaults.capsules;
    HeadGeometryRefs {
        a: std::array::from_fn(|k| end(t, k, "a", c[k].a)),
        b: std::array::from_fn(|k| end(t, k, "b", c[k].b)),
        radius: std::array::from_fn(|k| {
            t.parameter(
                &format!("head_capsule[{}].radius", k + 1),
                c[k].radius,
                "m",
                &format!("hook head capsule {} ({}) radius", k + 1, HEAD_REGIONS[k]),
            )
        }),
    }
}

/// Reads the geometry back from the unit's values.
pub fn read_head_geometry(r: &HeadGeometryRefs, v: &Values) -> HeadGeometry {
    HeadGeometry {
        capsules: std::array::from_fn(|k| Capsule {
            a: v.vec3(&r.a[k]),
            b: v.vec3(&r.b[k]),
            radius: v.real(r.radius[k]),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declared_names_read_back_the_values_set() {
        let mut t = VariableTable::new();
        let refs = declare_head_geometry(&mut t, &HeadGeometry::default());
        let mut v = t.start_values();
        assert_eq!(read_head_geometry(&refs, &v), HeadGeometry::default());
        let radius = t.variables().iter().find(|s| s.name == "head_capsule[2].radius").expect("declared");
        assert_eq!(radius.unit.as_deref(), Some("m"));
        v.set_real(refs.radius[1], 0.05);
        assert_eq!(read_head_geometry(&refs, &v).capsules[1].radius, 0.05);
    }

    #[test]
    fn a_zero_radius_is_refused_with_the_capsule_named() {
        let mut g = HeadGeometry::default();
        g.capsules[1].radius = 0.0;
        let e = g.validate().expect_err("zero radius");
        assert!(e.contains("head_capsule[2] (groove)"), "{e}");
    }
}
