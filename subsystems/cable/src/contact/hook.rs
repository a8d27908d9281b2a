//! Hook-cable contact: every pendant element against the hook head's chain
//! of capsules (interfaces::contact_geometry, the contract both sides read).
//!
//! For element e (nodes e, e+1) and capsule k (segment a-b, radius r_k, in
//! the head frame, placed in D with the head's pose), the closest points of
//! the two segments give the gap d - r_k - r_cable and the normal from the
//! capsule axis to the cable. Every capsule an element penetrates pushes it
//! (the penalty law of seed eq. 2-6, one stick spring per element and
//! capsule), the force on the cable (the slave) shared by the two nodes in
//! the ratio of the closest point (1 - s, s). An engaged pendant sits in the
//! corner of the groove and the lip, two surfaces at once: when each element
//! took only its most penetrating capsule, the force flipped between them
//! from one sub-step to the next (step-to-step scatter of the hook force 61
//! kN rms in the arrest, 7.6 kN now) and the contact put 0.76 MJ into the
//! pendant over the arrest. The hook gets the opposite force at the capsule's surface
//! point, hence a moment about the hook point (the head node); the contact
//! point returned to the hook is the force-weighted mean of those surface
//! points, in the head frame.

use super::geometry::segment_segment;
use crate::rope::Rope;
use nalgebra::{Matrix3, Unit, Vector3};
use serde::{Deserialize, Serialize};
use tailhook_interfaces::contact_geometry::{Capsule, HEAD_CAPSULE_COUNT, HeadGeometry};
use tailhook_mechanics::contact::{ContactPoint, PenaltyContact, TangentialState};

/// The hook head's pose for one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct HeadPose {
    /// Hook point (head frame origin), deck frame, m.
    pub r: Vector3<f64>,
    /// Head frame to deck frame.
    pub rot: Matrix3<f64>,
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
    /// Effective mass at the head, kg (infinite: a prescribed motion).
    pub mass: f64,
}

/// What one evaluation gives the hook.
#[derive(Debug, Clone, Copy, Default)]
pub struct HeadLoad {
    /// Force on the hook, deck frame, N.
    pub force: Vector3<f64>,
    /// Moment about the hook point on the hook, deck frame, N.m.
    pub moment: Vector3<f64>,
    /// Force-weighted contact point, head frame, m (zero without contact).
    pub point_head: Vector3<f64>,
    /// Sum of the normal forces, N.
    pub normal: f64,
    /// Index of the capsule carrying the largest normal force (none: no contact).
    pub region: Option<usize>,
    /// Elastic energy stored in the contact, J.
    pub elastic_energy: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HookContact {
    pub law: PenaltyContact,
    pub geometry: HeadGeometry,
    pub radius: f64,
    /// Stick springs, one per element and capsule (element-major).
    pub state: Vec<TangentialState>,
    /// The contact's elastic energy at the previous evaluation, J.
    #[serde(default)]
    pub elastic_before: f64,
    /// Elements with a stick spring set at the last evaluation (those
    /// outside the head's reach now are released; with none and the head
    /// clear of the pendant's box, [`HookContact::apply`] skips the
    /// elements).
    #[serde(default)]
    pub stuck: Vec<usize>,
    /// The previous evaluation's `stuck`, kept so that neither list is
    /// reallocated per sub-step.
    #[serde(skip)]
    previously_stuck: Vec<usize>,
    /// Elements a..b left to the engaged throat ([`super::throat`]): the
    /// spans' end elements and the nodes riding on the hook.
    #[serde(default)]
    pub skip: Option<(usize, usize)>,
    /// This evaluation's contacts, for the dissipation once the rope has
    /// stepped ([`HookContact::dissipation`]).
    #[serde(skip)]
    records: Vec<Record>,
}

/// One element's contact at an evaluation.
#[derive(Debug, Clone, Copy)]
struct Record {
    element: usize,
    /// Closest point on the element, 0 at node e, 1 at node e + 1.
    s: f64,
    /// Force on the cable, N.
    force: Vector3<f64>,
    /// The head's velocity at the contact's surface point, m/s.
    head_velocity: Vector3<f64>,
    /// The capsule pushing.
    capsule: usize,
    /// Normal force, N.
    normal: f64,
    /// The cable's speed relative to the head's surface there, m/s.
    relative_speed: f64,
}

/// A vertical post at the origin, capsules of 20 mm radius up to 1 m: the
/// head of the bodies without a hook that strike the pendant in tests and
/// examples (the cable does not care whose head it is, only its shape).
pub fn upright_post() -> HeadGeometry {
    let c = |z0: f64, z1: f64| Capsule { a: [0.0, 0.0, z0], b: [0.0, 0.0, z1], radius: 0.02 };
    HeadGeometry { capsules: [c(0.0, 0.08), c(0.08, 0.16), c(0.16, 0.26), c(0.26, 1.0)] }
}

impl HookContact {
    pub fn new(law: PenaltyContact, geometry: HeadGeometry, radius: f64, elements: usize) -> Self {
        Self {
            law,
            geometry,
            radius,
            state: vec![TangentialState::default(); elements * HEAD_CAPSULE_COUNT],
            elastic_before: 0.0,
            stuck: Vec::new(),
            previously_stuck: Vec::new(),
            skip: None,
            records: Vec::new(),
        }
    }

    /// The contact on the lip or the groove with the largest normal force
    /// at the last evaluation, with the pull of the cable on the hook
    /// (`force`, N, deck frame): the throat's hand-over candidate.
    pub fn throat_candidate(&self, force: Vector3<f64>) -> Option<super::throat::Candidate> {
        self.records
            .iter()
            .filter(|r| r.capsule <= super::throat::GROOVE && r.normal > 0.0)
            .max_by(|a, b| a.normal.total_cmp(&b.normal))
            .map(|r| super::throat::Candidate {
                element: r.element,
                s: r.s,
                pull: force,
                relative_speed: r.relative_speed,
            })
    }

    /// Bounding sphere of the chain in the head frame: centre and radius, m.
    fn bound(&self) -> (Vector3<f64>, f64) {
        let c = &self.geometry.capsules;
        let mut centre = Vector3::zeros();
        for k in c {
            centre += (Vector3::from(k.a) + Vector3::from(k.b)) * (0.5 / HEAD_CAPSULE_COUNT as f64);
        }
        let r = c
            .iter()
            .map(|k| (Vector3::from(k.a) - centre).norm().max((Vector3::from(k.b) - centre).norm()) + k.radius)
            .fold(0.0, f64::max);
        (centre, r)
    }

    /// Adds the contact forces to the rope's loads for a step of `dt` and
    /// returns the load on the hook.
    pub fn apply(&mut self, rope: &mut Rope, head: &HeadPose, dt: f64) -> HeadLoad {
        let (centre_h, bound) = self.bound();
        let centre = head.r + head.rot * centre_h;
        let caps: [(Vector3<f64>, Vector3<f64>, f64); HEAD_CAPSULE_COUNT] = std::array::from_fn(|k| {
            let c = &self.geometry.capsules[k];
            (head.r + head.rot * Vector3::from(c.a), head.r + head.rot * Vector3::from(c.b), c.radius)
        });
        let mut out = HeadLoad::default();
        self.records.clear();
        // Broad phase: every element lies inside the box of the nodes.
        if self.stuck.is_empty() && !crate::rope::sphere_meets_box(&centre, bound + self.radius, &rope.bounds) {
            return out;
        }
        let mut weighted = Vector3::zeros();
        let mut by_region = [0.0; HEAD_CAPSULE_COUNT];
        std::mem::swap(&mut self.stuck, &mut self.previously_stuck);
        self.stuck.clear();
        let longest = rope.longest_element;
        let skips = longest.is_finite() && longest > 0.0;
        let reach = bound + self.radius + if skips { longest } else { 0.0 };
        let elements = rope.elements();
        let mut e = 0;
        while e < elements {
            let (p0, p1) = (rope.x[e], rope.x[e + 1]);
            let far = (p0 - centre).norm_squared();
            let interior = skips && e > 0 && e + 1 < elements;
            let reach_e = if interior { reach } else { bound + self.radius + (p1 - p0).norm() };
            if far > reach_e * reach_e {
                // Between the end elements node e + j lies within j interior
                // elements' length of node e, so every element before
                // e + ceil((d - reach) / longest) is out of reach too.
                let ahead = if interior { ((far.sqrt() - reach) / longest).ceil() as usize } else { 1 };
                e = if interior { (e + ahead.max(1)).min(elements - 1) } else { e + 1 };
                continue;
            }
            if let Some((lo, hi)) = self.skip
                && e >= lo
                && e < hi
            {
                self.state[e * HEAD_CAPSULE_COUNT..(e + 1) * HEAD_CAPSULE_COUNT].fill(TangentialState::default());
                e += 1;
                continue;
            }
            let mut stuck = false;
            for (k, &(a, b, r)) in caps.iter().enumerate() {
                let slot = e * HEAD_CAPSULE_COUNT + k;
                let (s, t, d) = segment_segment(&p0, &p1, &a, &b);
                let gap = d.norm() - r - self.radius;
                let normal = if gap < 0.0 { Unit::try_new(d, 1e-12) } else { None };
                let Some(normal) = normal else {
                    if self.state[slot] != TangentialState::default() {
                        self.state[slot] = TangentialState::default();
                    }
                    continue;
                };
                let axis_point = a + (b - a) * t;
                let surface = axis_point + normal.as_ref() * r;
                let v_cable = rope.v[e] * (1.0 - s) + rope.v[e + 1] * s;
                let v_head = head.v + head.w.cross(&(surface - head.r));
                let m_cable = 0.5 * (rope.mass[e] + rope.mass[e + 1]);
                let mass = if head.mass.is_finite() { m_cable * head.mass / (m_cable + head.mass) } else { m_cable };
                let point = ContactPoint { gap, normal, relative_velocity: v_cable - v_head, mass };
                let c = self.law.evaluate(&point, dt, &mut self.state[slot]);
                stuck |= self.state[slot] != TangentialState::default();
                rope.force[e] += c.force * (1.0 - s);
                rope.force[e + 1] += c.force * s;
                out.force -= c.force;
                out.moment -= (surface - head.r).cross(&c.force);
                weighted += (surface - head.r) * c.normal.abs();
                out.normal += c.normal;
                by_region[k] += c.normal;
                self.records.push(Record {
                    element: e,
                    s,
                    force: c.force,
                    head_velocity: v_head,
                    capsule: k,
                    normal: c.normal,
                    relative_speed: (v_cable - v_head).norm(),
                });
                out.elastic_energy += c.elastic_energy;
            }
            if stuck {
                self.stuck.push(e);
            }
            e += 1;
        }
        // Stick springs of elements that left the head's reach let go.
        for &e in &self.previously_stuck {
            if !self.stuck.contains(&e) {
                self.state[e * HEAD_CAPSULE_COUNT..(e + 1) * HEAD_CAPSULE_COUNT].fill(TangentialState::default());
            }
        }
        if out.normal > 0.0 {
            out.point_head = head.rot.transpose() * (weighted / out.normal);
            out.region = (0..HEAD_CAPSULE_COUNT).max_by(|&i, &j| by_region[i].total_cmp(&by_region[j]));
        }
        out
    }

    /// Energy the contact dissipated over the step of `dt` just taken, J:
    /// the work both bodies did on it (its forces against the relative
    /// velocity, the rope's centred velocity of that step) minus what it
    /// stored, `elastic_now` against the previous evaluation's. Booked
    /// with the half-step velocities the forces were evaluated with, the
    /// viscous and friction work of nodes ringing against the head came to
    /// 2.2 MJ over the arrest while the pendant's net work was 0.2 MJ.
    /// Call once per sub-step, after the rope's step (with no records and 0
    /// when the head is absent).
    pub fn dissipation(&mut self, rope: &Rope, elastic_now: f64, dt: f64) -> f64 {
        let vc = &rope.centred_velocity;
        let work: f64 = self
            .records
            .iter()
            .map(|r| {
                let v_cable = vc[r.element] * (1.0 - r.s) + vc[r.element + 1] * r.s;
                -r.force.dot(&(v_cable - r.head_velocity)) * dt
            })
            .sum();
        let stored = elastic_now - self.elastic_before;
        self.elastic_before = elastic_now;
        work - stored
    }

    /// No head this step: no contacts.
    pub fn clear(&mut self) {
        self.records.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tailhook_mechanics::contact::NormalLaw;

    /// A hook contact law (k 1e8 N/m, xi 0.1, mu 0.2: the default before
    /// issue 15 raised xi to 0.2; these tests check the law, not the value).
    fn law() -> PenaltyContact {
        PenaltyContact {
            normal: NormalLaw { stiffness: 1e8, thickness: 5e-3, thickness_factor: 1.0, damping_ratio: 0.1 },
            friction: 0.2,
            poisson_ratio: 0.3,
            tension_cutoff: false,
        }
    }

    /// A head of prescribed motion at the origin, unrotated, moving at `v`.
    fn head_at_origin(v: Vector3<f64>) -> HeadPose {
        HeadPose { r: Vector3::zeros(), rot: Matrix3::identity(), v, w: Vector3::zeros(), mass: f64::INFINITY }
    }

    /// Skipping runs of far elements (by the longest interior element) finds
    /// the same contacts as testing every element: a 36 m, 720-element
    /// pendant whose long end elements would defeat a bound on all elements,
    /// pressed 2 mm by a capsule 5 m from its centre; the loads agree to the
    /// bit.
    #[test]
    fn skipping_far_elements_finds_the_same_contacts() {
        let radius = 0.0175;
        let law = law();
        let far = |x: f64| Capsule { a: [x, 50.0, 5.0], b: [x + 0.1, 50.0, 5.0], radius: 0.02 };
        let z = -(0.025 + radius - 2e-3);
        let geometry = HeadGeometry {
            capsules: [Capsule { a: [-0.3, 5.0, z], b: [0.3, 5.0, z], radius: 0.025 }, far(0.0), far(1.0), far(2.0)],
        };
        let rope = || {
            let mut x: Vec<Vector3<f64>> = (0..=720).map(|i| Vector3::new(0.0, -18.0 + 0.05 * i as f64, 0.0)).collect();
            // Long lead elements at both ends, as the gear's payout makes them.
            x[0].x -= 60.0;
            x[720].x -= 60.0;
            let mut r = Rope::through(x, 40e6, 4.4, 0.0, 5e3);
            r.internal_forces();
            r
        };
        let head = head_at_origin(Vector3::new(1.0, 0.0, 0.0));
        let (mut skipping, mut every) = (rope(), rope());
        assert!(skipping.longest_element < 0.06, "interior elements only: {}", skipping.longest_element);
        every.longest_element = f64::INFINITY;
        let mut a = HookContact::new(law, geometry, radius, 720);
        let mut b = HookContact::new(law, geometry, radius, 720);
        for _ in 0..3 {
            let (la, lb) = (a.apply(&mut skipping, &head, 1e-5), b.apply(&mut every, &head, 1e-5));
            assert!(la.normal > 0.0);
            assert_eq!((la.force, la.moment, la.normal), (lb.force, lb.moment, lb.normal));
            assert_eq!(skipping.force, every.force);
            assert_eq!(a.stuck, b.stuck);
        }
    }

    /// Regression (lip-and-groove corner): an element pressed into the
    /// corner of two capsules, one below it (2 mm deep) and one beside it
    /// (1 mm), takes both pushes, each the penalty law's k(delta) delta
    /// along its own normal (at rest: no damping, no friction), 1e-9
    /// relative. Taking the deeper capsule alone left out the 1 mm push.
    #[test]
    fn corner_of_two_capsules_pushes_with_both() {
        let radius = 0.0175;
        let law = law();
        let (below, beside) = (2e-3, 1e-3);
        let far = |x: f64| Capsule { a: [x, 5.0, 5.0], b: [x + 0.1, 5.0, 5.0], radius: 0.02 };
        let z = -(0.025 + radius - below);
        let x = 0.025 + radius - beside;
        let geometry = HeadGeometry {
            capsules: [
                Capsule { a: [-0.3, 0.0, z], b: [0.3, 0.0, z], radius: 0.025 },
                Capsule { a: [x, 0.0, -0.3], b: [x, 0.0, 0.3], radius: 0.025 },
                far(0.0),
                far(1.0),
            ],
        };
        let mut rope =
            Rope::straight(Vector3::new(0.0, -0.15, 0.0), Vector3::new(0.0, 0.15, 0.0), 3, 40e6, 4.4, 0.0, 5e3);
        let mut contact = HookContact::new(law, geometry, radius, rope.elements());
        let head = head_at_origin(Vector3::zeros());
        let load = contact.apply(&mut rope, &head, 1e-5);
        let k = |d: f64| law.normal.elastic_force(d);
        let expected = Vector3::new(-k(beside), 0.0, k(below));
        let on_cable = -load.force;
        assert!((on_cable - expected).norm() < 1e-9 * expected.norm(), "{on_cable:?} vs {expected:?}");
        // Shared by the middle element's two nodes (closest point at s = 0.5).
        assert!((rope.force[1] - expected * 0.5).norm() < 1e-9 * expected.norm());
        assert!((rope.force[2] - expected * 0.5).norm() < 1e-9 * expected.norm());
    }
}
