//! The engaged hook: the pendant passing over the hook's throat as a
//! sliding pulley (issue 15, item 2), the hand-over to it from the
//! free-flight penalty contact and back.
//!
//! Why a pulley and not the penalty contact of [`super::hook`] once the
//! hook has caught the pendant: the throat's radius (20-25 mm) is under
//! half an element, so a chain of straight elements wraps it with one
//! kink, and the node at the kink, pressed by two 300-500 kN spans through
//! a 1e8 N/m penalty spring, rattled from one capsule and one node to the
//! next: the hook force swung between 300 and 900 kN from sample to sample
//! and the contact was not passive. Here the cable's material at the
//! throat is one point P fixed on the hook (an arbitrary
//! Lagrangian-Eulerian node, as in the seed's reference [25] for hook and
//! pulley contact): material flows through it, the two spans pull on it
//! with their tensions, and the hook takes their sum.
//!
//! State: xi, the material coordinate (unstretched arc length) of the
//! cable at P; the free nodes a and b either side (the last ones of each
//! span); the nodes between them ride on P (absorbed: held, at P, with P's
//! velocity, their elements slack at zero length). Element (a, a+1) has the
//! rest length xi - s_a, element (b-1, b) s_b - xi, so each span keeps its
//! own material, and the hook's throat never needs a node of its own.
//! Absorbing a node when its span's last element falls under
//! [`ABSORB_FRACTION`] of a material element, and releasing one on the
//! span's line when the element would exceed [`RELEASE_FRACTION`] more,
//! keeps the two end elements between 0.85 and 1.95 element lengths: no
//! stiffer than the chain, so the stable step is the chain's.
//!
//! Slip (Euler-Eytelwein capstan friction along the throat, mu the hook
//! contact's friction): with C = T (1 + eps / 2) the force conjugate to a
//! rest length (what -dU/dL is for EA (l - L)^2 / (2 L)), the spans stick
//! while C_hi <= exp(mu theta) C_lo, theta the wrap angle between them,
//! and otherwise xi moves, material flowing to the side that pulls harder,
//! until the ratio is exp(mu theta): a massless projection that lowers the
//! strain energy by exactly what the friction dissipates.
//!
//! Where P sits on the hook: the cable's centre in the head frame's x-z
//! plane (y = 0, the hook's plane of symmetry), outside every capsule by
//! the cable's radius, moved each sub-step along the spans' pull and
//! projected back out of the capsules ([`slide`]), at most the
//! `throat_slide_speed` parameter times the step: in the corner of the lip and the
//! groove it stays put; pulled along the lip it slides to its end and off,
//! which is the release (a bolter). The hand-over from the penalty contact
//! happens when a pendant element touches the lip or the groove and its
//! centre, pulled the way the contact pulls the hook, would settle against
//! either within [`CAPTURE_TRAVEL`] (held there, or about to be), once
//! the struck cable moves with the hook (within [`CAPTURE_SPEED`]): the
//! impact itself stays the penalty contact's.
//!
//! Energy (its own ledger line, `dissipated`): the slip's strain energy
//! change, the slide of P over the hook (the spans' pull on P times P's
//! motion relative to the hook, which the hook does not see), the nodes'
//! jumps when they are absorbed or released, and the kinetic and potential
//! energy of the absorbed nodes as P moves (their momentum is the hook's,
//! which does not carry their 0.2 kg each). `created` is the lowest the
//! net line has been: the most energy the contact ever put in.

use crate::contact::hook::{HeadLoad, HeadPose};
use crate::rope::Rope;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::contact_geometry::{HEAD_CAPSULE_COUNT, HeadGeometry};

/// A span's end element is absorbed below this many material element
/// lengths, 1.
pub const ABSORB_FRACTION: f64 = 0.85;
/// An absorbed node is released once its material lies this many element
/// lengths off P, 1 (the hysteresis against [`ABSORB_FRACTION`] keeps a
/// node from going back and forth).
pub const RELEASE_FRACTION: f64 = 0.95;
/// How far the cable's centre may still have to slide to settle against
/// the groove for the hook to count as caught, m: one cable diameter.
pub const CAPTURE_TRAVEL: f64 = 0.035;
/// Largest speed of the cable relative to the hook at the hand-over, m/s
/// [E]: the struck material must already move with the hook, so that
/// putting it on the throat carries no impulse the contact has not
/// delivered. Handed over at the first touch, the struck node was set to
/// the hook's 57 m/s within one 15 us sub-step: 0.8 MN on the hook for
/// that sub-step and 1.18 MN in the pendant, a spike of the node's mass
/// and the sub-step, not of the rope. 2 m/s is 3.5 % of the engaging
/// speed.
pub const CAPTURE_SPEED: f64 = 2.0;
/// Elements of each span next to the throat that the penalty contact
/// leaves to it as well, 1: the spans leave P straight and graze the
/// capsule they wrap (see [`Throat::point`]); pushed out there by the
/// penalty contact, they fought the pulley.
pub const SPAN_CLEARANCE: usize = 3;
/// Distance within which P counts as touching a capsule, m.
const TOUCH_TOLERANCE: f64 = 1e-3;
/// Step of the slide's projected descent, m.
const SLIDE_STEP: f64 = 5e-4;
/// Index of the lip (the head) and of the groove (throat) capsule in the
/// head chain: the two that hold a caught pendant.
pub const LIP: usize = 0;
pub const GROOVE: usize = 1;

/// Where the cable's centre came to rest, head frame.
#[derive(Debug, Clone, Copy)]
pub struct Pocket {
    pub point: Vector3<f64>,
    pub touching: [bool; HEAD_CAPSULE_COUNT],
    /// The pull no longer moves it (held by the surfaces).
    pub settled: bool,
}

impl Pocket {
    pub fn escaped(&self) -> bool {
        !self.touching.iter().any(|t| *t)
    }
}

/// Closest point to `p` on the segment a-b.
fn closest_on_segment(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let d = b - a;
    let l2 = d.norm_squared();
    let t = if l2 > 0.0 { ((p - a).dot(&d) / l2).clamp(0.0, 1.0) } else { 0.0 };
    a + d * t
}

/// Pushes `p` (head frame) out of every capsule grown by `radius`.
fn project_out(g: &HeadGeometry, radius: f64, mut p: Vector3<f64>) -> Vector3<f64> {
    for _ in 0..8 {
        let mut moved = false;
        for c in &g.capsules {
            let (a, b) = (Vector3::from(c.a), Vector3::from(c.b));
            let q = closest_on_segment(&p, &a, &b);
            let d = p - q;
            let dist = d.norm();
            let reach = c.radius + radius;
            if dist < reach && dist > 1e-12 {
                p = q + d * (reach / dist);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    p
}

/// The cable's centre at `p` pushed out of the capsules onto the head's
/// plane of symmetry, head frame.
fn pocket_start(g: &HeadGeometry, radius: f64, p: Vector3<f64>) -> Vector3<f64> {
    project_out(g, radius, Vector3::new(p.x, 0.0, p.z))
}

/// Slides the cable's centre from `start` along `pull` (head frame; both
/// taken in the x-z plane) over at most `travel` (m), staying out of the
/// capsules: a projected descent of the pull's potential -pull . p.
pub fn slide(g: &HeadGeometry, radius: f64, start: Vector3<f64>, pull: Vector3<f64>, travel: f64) -> Pocket {
    let flat = |v: Vector3<f64>| Vector3::new(v.x, 0.0, v.z);
    let mut p = project_out(g, radius, flat(start));
    let dir = flat(pull);
    let mut settled = true;
    if dir.norm() > 0.0 && travel > 0.0 {
        let dir = dir.normalize();
        settled = false;
        let mut moved = 0.0;
        while moved < travel {
            let s = SLIDE_STEP.min(travel - moved);
            let before = p;
            p = project_out(g, radius, p + dir * s);
            moved += s;
            if (p - before).norm() < 1e-3 * s {
                settled = true;
                break;
            }
        }
    }
    let touching = std::array::from_fn(|k| {
        let c = &g.capsules[k];
        let q = closest_on_segment(&p, &Vector3::from(c.a), &Vector3::from(c.b));
        (p - q).norm() <= c.radius + radius + TOUCH_TOLERANCE
    });
    Pocket { point: p, touching, settled }
}

/// What a penalty contact saw of the lip or the groove, the candidate for
/// the hand-over at the next sub-step.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Candidate {
    pub element: usize,
    /// Closest point on the element, 0 at node e, 1 at e + 1.
    pub s: f64,
    /// The contact's force on the hook, deck frame, N (the spans' pull).
    pub pull: Vector3<f64>,
    /// Speed of the cable at the contact relative to the hook's surface
    /// there, m/s.
    pub relative_speed: f64,
}

/// The engaged state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Engaged {
    /// Material coordinate at P, m (node 1 at 0).
    pub xi: f64,
    /// xi at engagement, m (what has slid through since: xi - xi0).
    pub xi0: f64,
    /// Last free node of the left span (lower index) and of the right span.
    pub a: usize,
    pub b: usize,
    /// Material coordinate of every node, m.
    s: Vec<f64>,
    /// Material rest length of every element, m (restored on release).
    rest: Vec<f64>,
    /// P, where the cable's centre touches the hook, head frame, m.
    pub point_head: Vector3<f64>,
    /// Rate of P over the hook, head frame, m/s (last sub-step).
    slide_rate: Vector3<f64>,
    /// The spans' pull on P at the last evaluation, deck frame, N.
    pub force: Vector3<f64>,
    /// Tension of each span's end element, N.
    pub tension: [f64; 2],
    /// Wrap angle between the spans, rad.
    pub wrap: f64,
    /// Inverse masses of the absorbed nodes before they were absorbed.
    inv_mass: Vec<(usize, f64)>,
    /// Energy the absorbed nodes carry (kinetic at P's velocity plus m g z), J.
    carried: f64,
}

/// The sliding contact's own state and ledger.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Throat {
    /// Capstan friction coefficient mu, 1.
    pub friction: f64,
    /// Cable radius, m.
    pub radius: f64,
    /// Gravity, m/s2 (the absorbed nodes' potential energy).
    pub gravity: f64,
    /// Fastest slide of P over the hook, m/s (0: never engages).
    pub slide_speed: f64,
    pub state: Option<Engaged>,
    /// Net energy the contact took out of the pendant, J (negative: created).
    pub dissipated: f64,
    /// The most energy the contact has created so far, J (<= 0): the
    /// lowest the net line has been. Its O(dt^2) terms (the drift's miss,
    /// the carried nodes' energy) change sign from one sub-step to the
    /// next, so summing the negative ones would count noise that cancels.
    pub created: f64,
    /// Number of hand-overs to the pulley and back.
    pub engagements: u32,
    pub releases: u32,
}

/// Strain energy EA (l - L)^2 / (2 L) of a tension-only element, J.
fn strain(ea: f64, l: f64, rest: f64) -> f64 {
    let s = (l - rest).max(0.0);
    0.5 * ea * s * s / rest
}

/// Force conjugate to the rest length at length l, N: T (1 + eps / 2).
fn conjugate(ea: f64, l: f64, rest: f64) -> f64 {
    let eps = (l / rest - 1.0).max(0.0);
    ea * eps * (1.0 + 0.5 * eps)
}

/// Energy of nodes lo..=hi and elements lo..hi of the rope: kinetic and
/// potential of the free nodes, axial strain, and the bending springs
/// whose stencil lies in the range, J (what a node transfer can change).
fn local_energy(rope: &Rope, g: f64, lo: usize, hi: usize) -> f64 {
    let mut e = 0.0;
    for i in lo..=hi {
        if rope.inv_mass[i] > 0.0 {
            e += rope.mass[i] * (0.5 * rope.v[i].norm_squared() + g * rope.x[i].z);
        }
    }
    for k in lo..hi {
        e += strain(rope.ea, (rope.x[k + 1] - rope.x[k]).norm(), rope.rest[k]);
    }
    if rope.ei > 0.0 {
        let (blo, bhi) = rope.bend_range;
        let (slo, shi) = rope.bend_skip.unwrap_or((usize::MAX, 0));
        for i in (lo + 1).max(blo)..hi.min(bhi) {
            if i >= slo && i <= shi {
                continue;
            }
            let [al, ar, k] = rope.bend[i];
            let x = &rope.x;
            e += 0.5 * k * ((x[i + 1] - x[i]) * ar - (x[i] - x[i - 1]) * al).norm_squared();
        }
    }
    e
}

impl Throat {
    pub fn new(friction: f64, radius: f64, gravity: f64, slide_speed: f64) -> Self {
        Self { friction, radius, gravity, slide_speed, ..Self::default() }
    }

    pub fn engaged(&self) -> bool {
        self.state.is_some()
    }

    /// Elements the penalty contact must leave alone: those of the absorbed
    /// nodes and each span's end element, a..b.
    pub fn elements(&self) -> Option<(usize, usize)> {
        self.state.as_ref().map(|e| (e.a.saturating_sub(SPAN_CLEARANCE), e.b + SPAN_CLEARANCE))
    }

    /// Kinetic and potential energy the absorbed nodes carry, J (part of
    /// the pendant's stored energy).
    pub fn carried(&self) -> f64 {
        self.state.as_ref().map_or(0.0, |e| e.carried)
    }

    fn book(&mut self, e: f64) {
        self.dissipated += e;
        self.created = self.created.min(self.dissipated);
    }

    /// Tries the hand-over from the penalty contact: the candidate's cable
    /// centre, pulled as the contact pulled the hook, settles against the
    /// lip or the groove within [`CAPTURE_TRAVEL`]. Returns whether it
    /// engaged.
    pub fn try_engage(&mut self, rope: &mut Rope, head: &HeadPose, geometry: &HeadGeometry, c: &Candidate) -> bool {
        if self.slide_speed <= 0.0 || c.relative_speed > CAPTURE_SPEED {
            return false;
        }
        let n = rope.nodes();
        let centre = rope.x[c.element] * (1.0 - c.s) + rope.x[c.element + 1] * c.s;
        let to_head = head.rot.transpose();
        let start = to_head * (centre - head.r);
        let pocket = slide(geometry, self.radius, start, to_head * c.pull, CAPTURE_TRAVEL);
        if !(pocket.settled && (pocket.touching[LIP] || pocket.touching[GROOVE])) {
            return false;
        }
        // Material coordinates from node 1 (the lead elements' rest
        // lengths grow with the payout).
        let mut s = vec![0.0; n];
        for i in 2..n {
            s[i] = s[i - 1] + rope.rest[i - 1];
        }
        s[0] = -rope.rest[0];
        let xi = s[c.element] + c.s * (s[c.element + 1] - s[c.element]);
        let length = |i: usize| s[i + 1] - s[i];
        // The free ends: the nearest nodes at least midway between the
        // absorb and release fractions off P.
        let mid = 0.5 * (ABSORB_FRACTION + RELEASE_FRACTION);
        let mut a = c.element;
        while a > 0 && xi - s[a] < mid * length(a.saturating_sub(1)) {
            a -= 1;
        }
        let mut b = c.element + 1;
        while b < n - 1 && s[b] - xi < mid * length(b) {
            b += 1;
        }
        if a < 1 || b > n - 2 || b < a + 2 {
            return false;
        }
        let before = local_energy(rope, self.gravity, a.saturating_sub(1), (b + 1).min(n - 1));
        let rest = rope.rest.clone();
        let p_head = start;
        let state = Engaged {
            xi,
            xi0: xi,
            a,
            b,
            s,
            rest,
            point_head: pocket_start(geometry, self.radius, p_head),
            slide_rate: Vector3::zeros(),
            force: c.pull,
            tension: [0.0; 2],
            wrap: 0.0,
            inv_mass: (a + 1..b).map(|i| (i, rope.inv_mass[i])).collect(),
            carried: 0.0,
        };
        self.state = Some(state);
        self.place_only(rope, head);
        self.set_rests(rope);
        let after = local_energy(rope, self.gravity, a.saturating_sub(1), (b + 1).min(n - 1)) + self.carried();
        self.book(before - after);
        // P sits on the head's plane of symmetry, the contact point may
        // not: the spans take the material to where their tensions agree
        // (straight through, no wrap yet, so no friction holds it).
        self.slip(rope, head);
        self.engagements += 1;
        true
    }

    /// P and its velocity in the deck frame: the cable's centre where it
    /// touches the hook. The spans leave it straight and, over a wrap of
    /// theta about a capsule of radius R (with the cable's), graze the
    /// capsule by up to R (1 - cos(theta / 2)) (4 mm at 0.9 rad); the
    /// penalty contact leaves them alone there ([`SPAN_CLEARANCE`]). Not
    /// the apex of their tangents: placed by the pull's direction, the
    /// apex jumped in as a span went slack and out as it snapped taut,
    /// which fed itself (the point-mass arrest blew up at 0.22 s).
    fn point(e: &Engaged, head: &HeadPose) -> (Vector3<f64>, Vector3<f64>) {
        let p = head.r + head.rot * e.point_head;
        let v = head.v + head.w.cross(&(p - head.r)) + head.rot * e.slide_rate;
        (p, v)
    }

    /// Puts the absorbed nodes at P with P's velocity, booking the work the
    /// spans' last pull did over the displacement the sub-step's drift
    /// missed and the change of the energy they carry.
    fn place(&mut self, rope: &mut Rope, head: &HeadPose) {
        let Some(e) = self.state.as_ref() else { return };
        let (p, _) = Self::point(e, head);
        let mut correction = 0.0;
        for i in e.a + 1..e.b {
            correction += e.force.dot(&(p - rope.x[i]));
        }
        // The spans' pull acts once, on the throat: it was summed over
        // every absorbed node, which all sit at the same point.
        let nodes = (e.b - e.a - 1).max(1) as f64;
        let before = e.carried;
        self.place_only(rope, head);
        let after = self.carried();
        self.book(correction / nodes + before - after);
    }

    /// Rest lengths of the spans' end elements from xi; the absorbed
    /// nodes' elements keep their material length (they lie at P, slack).
    fn set_rests(&self, rope: &mut Rope) {
        let Some(e) = &self.state else { return };
        for k in e.a..e.b {
            rope.set_rest(k, e.rest[k]);
        }
        rope.set_rest(e.a, e.xi - e.s[e.a]);
        rope.set_rest(e.b - 1, e.s[e.b] - e.xi);
    }

    /// One sub-step's update before the rope's internal forces: slide P
    /// over the hook, put the absorbed nodes there, let the cable slip
    /// through, absorb or release nodes; release the pulley altogether if
    /// P has left the hook or reached a lead. Returns false once released.
    pub fn update(&mut self, rope: &mut Rope, head: &HeadPose, geometry: &HeadGeometry, dt: f64) -> bool {
        let Some(e) = self.state.as_mut() else { return false };
        let to_head = head.rot.transpose();
        let old = e.point_head;
        let pocket = slide(geometry, self.radius, old, to_head * e.force, self.slide_speed * dt);
        e.point_head = pocket.point;
        e.slide_rate = if dt > 0.0 { (pocket.point - old) / dt } else { Vector3::zeros() };
        self.place(rope, head);
        if pocket.escaped() {
            self.release(rope, head);
            return false;
        }
        self.slip(rope, head);
        if !self.transfer(rope, head) {
            self.release(rope, head);
            return false;
        }
        true
    }

    /// Capstan slip at fixed positions (module note).
    fn slip(&mut self, rope: &mut Rope, head: &HeadPose) {
        let ea = rope.ea;
        let mu = self.friction;
        let Some(e) = self.state.as_mut() else { return };
        let (p, _) = Self::point(e, head);
        let (dl, dr) = (rope.x[e.a] - p, rope.x[e.b] - p);
        let (ll, lr) = (dl.norm(), dr.norm());
        e.wrap = if ll > 0.0 && lr > 0.0 { (-dl.dot(&dr) / (ll * lr)).clamp(-1.0, 1.0).acos() } else { 0.0 };
        let (sa, sb) = (e.s[e.a], e.s[e.b]);
        let cl = |xi: f64| conjugate(ea, ll, xi - sa);
        let cr = |xi: f64| conjugate(ea, lr, sb - xi);
        let k = (mu * e.wrap).exp();
        let xi0 = e.xi;
        let (c_l, c_r) = (cl(xi0), cr(xi0));
        let margin = 1e-6 * (sb - sa);
        // h decreasing in xi: C_L falls, C_R rises.
        let root = |h: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64| {
            for _ in 0..60 {
                let m = 0.5 * (lo + hi);
                if h(m) > 0.0 { lo = m } else { hi = m }
            }
            0.5 * (lo + hi)
        };
        let xi = if c_l > k * c_r {
            root(&|x| cl(x) - k * cr(x), xi0, sb - margin)
        } else if c_r > k * c_l {
            root(&|x| k * cl(x) - cr(x), sa + margin, xi0)
        } else {
            xi0
        };
        if xi != xi0 {
            let before = strain(ea, ll, xi0 - sa) + strain(ea, lr, sb - xi0);
            e.xi = xi;
            let after = strain(ea, ll, xi - sa) + strain(ea, lr, sb - xi);
            self.book(before - after);
        }
        self.set_rests(rope);
    }

    /// Absorbs a span's end node that P has come within
    /// [`ABSORB_FRACTION`] of, and releases onto its span's line an
    /// absorbed node whose material has moved [`RELEASE_FRACTION`] off P,
    /// booking the energy the transfer changes. False when a span would
    /// have to absorb a lead's node (P has slid to a deck sheave's lead).
    fn transfer(&mut self, rope: &mut Rope, head: &HeadPose) -> bool {
        let g = self.gravity;
        let n = rope.nodes();
        loop {
            let Some(e) = self.state.as_ref() else { return false };
            let (a, b, xi) = (e.a, e.b, e.xi);
            let len = |i: usize| e.s[i + 1] - e.s[i];
            let lo = a.saturating_sub(2);
            let hi = (b + 2).min(n - 1);
            let before = local_energy(rope, g, lo, hi) + e.carried;
            let (p, v) = Self::point(e, head);
            let absorb_left = xi - e.s[a] < ABSORB_FRACTION * len(a - 1);
            let absorb_right = e.s[b] - xi < ABSORB_FRACTION * len(b);
            if (absorb_left && a < 2) || (absorb_right && b + 3 > n) {
                return false;
            }
            let action = if absorb_left {
                Some((a - 1, b, a, None))
            } else if absorb_right {
                Some((a, b + 1, b, None))
            } else if b - a > 2 && xi - e.s[a + 1] >= RELEASE_FRACTION * len(a) {
                Some((a + 1, b, a + 1, Some(a)))
            } else if b - a > 2 && e.s[b - 1] - xi >= RELEASE_FRACTION * len(b - 1) {
                Some((a, b - 1, b - 1, Some(b)))
            } else {
                None
            };
            let Some((na, nb, node, released_towards)) = action else { return true };
            let e = self.state.as_mut().expect("engaged");
            match released_towards {
                None => {
                    e.inv_mass.push((node, rope.inv_mass[node]));
                }
                Some(end) => {
                    // On the straight from P to the span's end node, at its
                    // material's fraction; velocity likewise.
                    let f = (xi - e.s[node]).abs() / (xi - e.s[end]).abs();
                    rope.x[node] = p + (rope.x[end] - p) * f;
                    rope.v[node] = v + (rope.v[end] - v) * f;
                    let w = e.inv_mass.iter().find(|(i, _)| *i == node).map_or(1.0 / rope.mass[node], |(_, w)| *w);
                    rope.inv_mass[node] = w;
                    e.inv_mass.retain(|(i, _)| *i != node);
                }
            }
            // Every element of the old range back to its material length
            // first: a released node's outer element leaves the range and
            // kept the span's end rest length (regression: twice its
            // length, slack, the node flew off at 34 m/s and the spans
            // snapped to 2.5 MN).
            for k in e.a..e.b {
                rope.set_rest(k, e.rest[k]);
            }
            e.a = na;
            e.b = nb;
            self.set_rests(rope);
            self.place_only(rope, head);
            let e = self.state.as_ref().expect("engaged");
            let after = local_energy(rope, g, lo, hi) + e.carried;
            self.book(before - after);
        }
    }

    /// Puts the absorbed nodes at P with P's velocity and refreshes the
    /// energy they carry. The hook is not given their inertia: passed back
    /// as a force (-momentum change / dt), it fed the hook's proxy in the
    /// cable's sub-steps (with hook-fe's 1.32 kg head node the 0.44 kg of
    /// riding cable answered every change of the spans' pull with a third
    /// of it). What their energy changes by goes to the throat's line
    /// (about 0.8 kJ over an arrest from 60 m/s).
    fn place_only(&mut self, rope: &mut Rope, head: &HeadPose) {
        let g = self.gravity;
        let Some(e) = self.state.as_mut() else { return };
        let (p, v) = Self::point(e, head);
        let mut mass = 0.0;
        for i in e.a + 1..e.b {
            rope.x[i] = p;
            rope.v[i] = v;
            rope.inv_mass[i] = 0.0;
            mass += rope.mass[i];
        }
        e.carried = mass * (0.5 * v.norm_squared() + g * p.z);
        rope.bend_skip = Some((e.a, e.b));
    }

    /// Back to the penalty contact: the absorbed nodes go onto their spans'
    /// lines, every rest length back to its material length.
    pub fn release(&mut self, rope: &mut Rope, head: &HeadPose) {
        if let Some(e) = &self.state {
            let (p, v) = Self::point(e, head);
            self.release_at(rope, p, v);
        }
    }

    /// [`Throat::release`] with P where the absorbed nodes are (the head's
    /// pose gone).
    pub fn release_in_place(&mut self, rope: &mut Rope) {
        if let Some(e) = &self.state {
            let i = e.a + 1;
            self.release_at(rope, rope.x[i], rope.v[i]);
        }
    }

    fn release_at(&mut self, rope: &mut Rope, p: Vector3<f64>, v: Vector3<f64>) {
        let g = self.gravity;
        let Some(e) = self.state.take() else { return };
        let n = rope.nodes();
        let (lo, hi) = (e.a.saturating_sub(1), (e.b + 1).min(n - 1));
        let before = local_energy(rope, g, lo, hi) + e.carried;
        for &(i, w) in &e.inv_mass {
            let end = if e.s[i] <= e.xi { e.a } else { e.b };
            let f = (e.xi - e.s[i]).abs() / (e.xi - e.s[end]).abs().max(1e-12);
            rope.x[i] = p + (rope.x[end] - p) * f;
            rope.v[i] = v + (rope.v[end] - v) * f;
            rope.inv_mass[i] = w;
        }
        for k in e.a..e.b {
            rope.set_rest(k, e.rest[k]);
        }
        rope.bend_skip = None;
        let after = local_energy(rope, g, lo, hi);
        self.book(before - after);
        self.releases += 1;
    }

    /// After the rope's internal forces: the spans' pull on P is the load
    /// on the hook (force, moment about the hook point, contact point);
    /// books the work of P's slide over the hook.
    pub fn load(&mut self, rope: &Rope, head: &HeadPose, dt: f64) -> HeadLoad {
        let Some(e) = self.state.as_mut() else { return HeadLoad::default() };
        let mut f = Vector3::zeros();
        for i in e.a + 1..e.b {
            f += rope.force[i] - rope.base_load[i];
        }
        e.force = f;
        e.tension = [rope.tension[e.a], rope.tension[e.b - 1]];
        let (p, _) = Self::point(e, head);
        let slide = (head.rot * e.slide_rate).dot(&e.force) * dt;
        let region = Some(GROOVE);
        let point_head = e.point_head;
        self.book(slide);
        HeadLoad { force: f, moment: (p - head.r).cross(&f), point_head, normal: f.norm(), region, elastic_energy: 0.0 }
    }

    /// How far the pendant has slid through the throat since engagement, m.
    pub fn slip_length(&self) -> f64 {
        self.state.as_ref().map_or(0.0, |e| e.xi - e.xi0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A head with a lip reaching 120 mm forward of the hook point and a
    /// groove behind it along the shank (the shape of the hook's default).
    fn lipped() -> HeadGeometry {
        use tailhook_interfaces::contact_geometry::Capsule;
        let shank = |x0: f64, x1: f64, radius: f64| Capsule { a: [x0, 0.0, 0.0], b: [x1, 0.0, 0.0], radius };
        let lip = Capsule { a: [0.0; 3], b: [0.02, 0.0, -0.12], radius: 0.025 };
        HeadGeometry { capsules: [lip, shank(0.03, 0.12, 0.02), shank(0.12, 0.26, 0.04), shank(0.26, 1.0, 0.045)] }
    }

    /// In the corner of the lip and the groove, a pull towards the hook
    /// point settles the cable's centre touching both; a pull along the lip
    /// towards its end slides it off (escaped).
    #[test]
    fn the_pull_settles_the_cable_in_the_corner_or_slides_it_off_the_lip() {
        let g = lipped();
        let r = 0.0175;
        let start = Vector3::new(0.06, 0.0, -0.045);
        let corner = slide(&g, r, start, Vector3::new(-1.0, 0.0, 0.3), 0.05);
        assert!(corner.settled && corner.touching[0] && corner.touching[GROOVE], "{corner:?}");
        let off = slide(&g, r, start, Vector3::new(-0.2, 0.0, -1.0), 0.5);
        assert!(off.escaped(), "{off:?}");
    }
}

#[cfg(test)]
mod slip_tests {
    use super::*;
    use nalgebra::Matrix3;

    fn post() -> HeadGeometry {
        crate::contact::hook::upright_post()
    }

    /// A V of 0.05 m elements from (-2, -1) over the post's +x side at
    /// (0.0375, 0) back to (-2, 1), both ends held, EA 40 MN; the left
    /// span's rest lengths 0.2 % shorter (80 kN more tension than the
    /// right's 10 kN). Returns the rope and the apex node.
    fn v_over_post() -> (Rope, usize) {
        let apex = Vector3::new(0.0375, 0.0, 0.1);
        let leg = |end: Vector3<f64>| {
            let n = ((end - apex).norm() / 0.05).round() as usize;
            (0..=n).map(move |i| apex + (end - apex) * (i as f64 / n as f64))
        };
        let mut x: Vec<Vector3<f64>> = leg(Vector3::new(-2.0, -1.0, 0.1)).collect();
        x.reverse();
        let k = x.len() - 1;
        x.extend(leg(Vector3::new(-2.0, 1.0, 0.1)).skip(1));
        let mut rope = Rope::through(x, 40e6, 4.4, 0.0, 10e3);
        for e in 0..k {
            let r = rope.rest[e] * (1.0 - 2e-3);
            rope.set_rest(e, r);
        }
        rope.internal_forces();
        (rope, k)
    }

    /// Capstan slip at the hand-over, at fixed positions: without friction
    /// the spans end with equal conjugate tensions C = T (1 + eps / 2), with
    /// mu = 0.2 at the Euler-Eytelwein ratio C_hi / C_lo = exp(mu theta)
    /// for the wrap angle between the spans (2.23 rad here), both within
    /// 1e-6 (the bisection's 60 halvings leave 1e-18 of the bracket).
    /// Passivity: the throat books exactly the strain energy the slip
    /// frees (1e-9 relative), positive, and less with friction.
    #[test]
    fn the_spans_slip_to_the_capstan_ratio_and_book_the_strain_energy_they_free() {
        let head = HeadPose {
            r: Vector3::zeros(),
            rot: Matrix3::identity(),
            v: Vector3::zeros(),
            w: Vector3::zeros(),
            mass: f64::INFINITY,
        };
        let mut freed = Vec::new();
        for mu in [0.0, 0.2] {
            let (mut rope, k) = v_over_post();
            let before = rope.axial_energy();
            let mut throat = Throat::new(mu, 0.0175, 0.0, 20.0);
            let c = Candidate { element: k, s: 0.0, pull: Vector3::new(-1e5, 0.0, 0.0), relative_speed: 0.0 };
            assert!(throat.try_engage(&mut rope, &head, &post(), &c), "engaged");
            rope.internal_forces();
            let e = throat.state.as_ref().unwrap();
            let conj = |t: f64| t * (1.0 + 0.5 * t / rope.ea);
            let (cl, cr) = (conj(rope.tension[e.a]), conj(rope.tension[e.b - 1]));
            let ratio = cl.max(cr) / cl.min(cr);
            let expected = (mu * e.wrap).exp();
            println!("mu {mu}: wrap {:.4} rad, C {cl:.1} / {cr:.1} N, ratio {ratio:.6} vs {expected:.6}", e.wrap);
            assert!((e.wrap - 2.23).abs() < 0.01, "wrap {}", e.wrap);
            assert!((ratio / expected - 1.0).abs() < 1e-6, "ratio {ratio} vs {expected}");
            let drop = before - rope.axial_energy();
            assert!(drop > 0.0 && (throat.dissipated - drop).abs() < 1e-9 * drop, "{} vs {drop}", throat.dissipated);
            freed.push(drop);
        }
        assert!(freed[1] < freed[0], "friction keeps some strain: {freed:?}");
    }
}
