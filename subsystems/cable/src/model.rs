//! The pendant with everything attached: supports, deck, hook and tire
//! contacts, and the arresting gear at its ends; one central difference
//! sub-step at a time, with the energy ledger.
//!
//! Gear coupling (the choice issue 6 asks to document): the two end nodes
//! stay at the deck sheaves, and the cable the gear pays out through a
//! sheave lengthens the end element's rest length, L_end = L + u_i. Why: the
//! cable that passes a deck sheave during an arrest is purchase cable (the
//! pendant is shackled to it near the sheave), so the pendant's own material
//! and mass stay on the deck and only the lead's length grows; the lead's
//! mass and the sheaves' inertia are in the gear's payout coordinate (its
//! `end_mass`). Each sub-step passes the end elements' tensions as the pulls
//! and reads the payouts back after the gear's step, so the gear integrates
//! with the unit's own sub-step (it must be within the gear's stable step).

use crate::contact::deck::DeckContact;
use crate::contact::hook::{HeadLoad, HeadPose, HookContact};
use crate::contact::law;
use crate::contact::throat::{Candidate, Throat};
use crate::contact::tire::{TireContact, Wheel, WheelLoad};
use crate::lead::LeadImpedance;
use crate::params::CableParams;
use crate::rope::Rope;
use crate::supports::Supports;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};
use tailhook_deck::{DeckFrame, DeckReaction};
use tailhook_interfaces::UnitError;
use tailhook_interfaces::contact_geometry::{HeadGeometry, HeadShapeRefs};

/// Damping used while settling the pendant at initialization, 1/s: near
/// critical for the 7 m spans' fundamental (omega = pi c_t / s, about 15 rad/s).
const SETTLE_DAMPING: f64 = 30.0;

/// Strain of the pendant at its pretension while it settles, 1: its axial
/// stiffness is lowered to the larger of the pretension and the pendant's
/// weight over this for the settling (never raised; the weight keeps a
/// pendant set to no pretension from stretching under its own sag). Why:
/// the shape a rope settles to under given tensions does not depend on its
/// EA, but the step that resolves its axial waves does (at EA = 40 MN on
/// 0.05 m elements, 14 us, for sags that settle over about a second); at
/// 1 % strain the axial modes no longer set the step.
const SETTLE_STRAIN: f64 = 0.01;

/// Relative error of the settled centre tension against `pretension` that
/// ends the rest-length correction, 1 (a tenth of the 2 % the pendant must
/// hold at rest).
const PRETENSION_TOLERANCE: f64 = 2e-3;

/// Most rest-length corrections after the first settling, 1.
const PRETENSION_ITERATIONS: usize = 6;

/// A gear error with its parameter named as this unit's (`gear.` prefix).
fn gear_error(m: String) -> UnitError {
    UnitError::new(m.replacen("parameter \"", "parameter \"gear.", 1))
}

/// The wheels, in port order.
pub const WHEELS: [&str; 3] = ["tire_nlg", "tire_mlg_left", "tire_mlg_right"];

/// Energy accounts, J (work and dissipation since initialization).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Ledger {
    pub dissipated_damping: f64,
    /// By the element dampers (axial_damping), J.
    pub dissipated_axial: f64,
    pub dissipated_supports: f64,
    pub dissipated_deck: f64,
    pub dissipated_hook: f64,
    pub dissipated_tires: f64,
    /// Work the hook did on the cable (minus the work of the load on it), J.
    pub work_head: f64,
    /// Work each wheel did on the cable, J.
    pub work_tires: [f64; 3],
    /// Work the pendant did on the gear through the deck sheaves, J.
    pub work_gear: f64,
    /// Work the moving deck did on the pendant (supports, deck contact,
    /// the sheaves holding its ends), J.
    #[serde(default)]
    pub work_deck: f64,
    /// Stored energy at the end of initialization, J.
    pub stored0: f64,
}

/// Stored energies now, J.
#[derive(Debug, Clone, Copy, Default)]
pub struct Stored {
    pub kinetic: f64,
    pub axial: f64,
    pub bending: f64,
    pub gravity: f64,
    pub supports: f64,
    pub contact: f64,
}

impl Stored {
    pub fn total(&self) -> f64 {
        self.kinetic + self.axial + self.bending + self.gravity + self.supports + self.contact
    }
}

/// Loads of one sub-step on the bodies the cable touches.
#[derive(Debug, Clone, Copy, Default)]
pub struct Loads {
    pub head: HeadLoad,
    pub wheels: [WheelLoad; 3],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Pendant {
    pub params: CableParams,
    pub gear_params: ArrestingGearParams,
    pub rope: Rope,
    pub supports: Supports,
    pub deck: DeckContact,
    pub hook: HookContact,
    /// The engaged hook's sliding contact (contact/throat.rs).
    pub throat: Throat,
    /// The penalty contact's hand-over candidate of the last sub-step.
    candidate: Option<Candidate>,
    pub tires: [TireContact; 3],
    /// The arresting gear; `None` holds the ends (a test rig).
    pub gear: Option<ArrestingGear>,
    /// The purchase cable's wave impedance at the terminals (lead.rs);
    /// off without the gear.
    pub lead: LeadImpedance,
    /// End element rest length at zero payout, m.
    pub lead_rest0: f64,
    pub ledger: Ledger,
    /// Contact elastic energy of the last sub-step, J.
    contact_elastic: f64,
    /// The largest contact stiffness on one node, N/m (stable step).
    contact_stiffness: f64,
    /// The finest node spacing at rest, m.
    spacing: f64,
    /// The deck for the coming sub-step (the unit sets it from its deck
    /// node); the still deck unless one is joined.
    #[serde(default)]
    pub deck_frame: DeckFrame,
    /// The pendant's load on the deck over the macro step, and the deck's
    /// work on it since the start.
    #[serde(default)]
    pub deck_reaction: DeckReaction,
    /// The held end nodes in the deck's surface frame (where its sheaves are), m.
    #[serde(default)]
    ends_local: [Vector3<f64>; 2],
}

impl Pendant {
    /// Builds the pendant straight between the sheaves at the support
    /// height and, if `settle_time` > 0, lets it settle onto its supports
    /// under gravity with the ends held.
    pub fn new(
        params: CableParams,
        gear_params: ArrestingGearParams,
        geometry: HeadGeometry,
        with_bending: bool,
        with_gear: bool,
    ) -> Result<Self, UnitError> {
        params.validate()?;
        gear_params.validate().map_err(gear_error)?;
        let p = params;
        let half = gear_params.half_span;
        for (k, y) in p.support_y.iter().enumerate() {
            if y.abs() >= half - p.element_length {
                return Err(UnitError::parameter(
                    &format!("support_y[{}]", k + 1),
                    y,
                    &format!(
                        "a support inside the span, |y| < gear.half_span - element_length = {} m",
                        half - p.element_length
                    ),
                ));
            }
        }
        let stations = stations(half, p.element_length, p.coarse_element_length, p.fine_half_width);
        // Start on the saddles' level between the outer supports and on
        // straight lines down to the sheaves, rest lengths at the pretension.
        let ei = if with_bending { p.bending_stiffness } else { 0.0 };
        let (y_lo, y_hi) =
            p.support_y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, y| (a.0.min(*y), a.1.max(*y)));
        let z_at = |y: f64| {
            let ramp =
                |d: f64, run: f64| p.sheave_height + (p.support_height - p.sheave_height) * (d / run).clamp(0.0, 1.0);
            if y < y_lo {
                ramp(y + half, y_lo + half)
            } else if y > y_hi {
                ramp(half - y, half - y_hi)
            } else {
                p.support_height
            }
        };
        let points = stations.iter().map(|&y| Vector3::new(0.0, y, z_at(y))).collect();
        let mut rope = Rope::through(points, p.axial_stiffness, p.mass_per_length, ei, p.pretension);
        rope.set_damping_ratio(p.axial_damping);
        rope.set_gravity(p.gravity);
        let n = rope.nodes();
        // Bending springs on the nodes between pendant elements only: the end
        // elements are the leads, whose rest length grows with the payout.
        rope.bend_range = (2, n - 2);
        let supports = Supports::new(&rope, &p.support_y, p.support_height, p.support_stiffness, p.support_damping);
        let radius = p.radius();
        let gear = if with_gear { Some(ArrestingGear::new(gear_params).map_err(gear_error)?) } else { None };
        let lead_rest0 = rope.rest[0];
        let impedance = if with_gear {
            p.lead_radiation * (gear_params.cable_ea * gear_params.cable_mass_per_length).sqrt()
        } else {
            0.0
        };
        let ends_local = [rope.x[0], rope.x[n - 1]];
        let mut unit = Self {
            params: p,
            gear_params,
            deck: DeckContact::new(law(&p, &p.deck), p.deck_height, radius, n),
            hook: HookContact::new(law(&p, &p.hook), geometry, radius, rope.elements()),
            throat: Throat::new(p.hook.friction, radius, p.gravity, p.throat_slide_speed),
            candidate: None,
            tires: std::array::from_fn(|_| TireContact::new(law(&p, &p.tire), radius, n)),
            rope,
            supports,
            gear,
            lead: LeadImpedance::new(impedance),
            lead_rest0,
            ledger: Ledger::default(),
            contact_elastic: 0.0,
            contact_stiffness: 0.0,
            deck_frame: DeckFrame::STILL,
            deck_reaction: DeckReaction::default(),
            ends_local,
            spacing: stations.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min),
        };
        unit.contact_stiffness = [
            unit.deck.law.max_stiffness(radius),
            unit.hook.law.max_stiffness(radius),
            unit.tires[0].law.max_stiffness(radius),
            p.support_stiffness,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        unit.settle_to_pretension(p.settle_time);
        unit.rope.internal_forces();
        let pulls = unit.end_pulls();
        if let Some(g) = &mut unit.gear {
            g.hold_at_rest(pulls);
        }
        unit.ledger = Ledger { stored0: unit.stored().total(), ..Ledger::default() };
        Ok(unit)
    }

    /// Settles the pendant for `time` (s) and then, until the centre
    /// element carries `pretension` within [`PRETENSION_TOLERANCE`],
    /// scales every rest length and settles again for half the time (at
    /// most [`PRETENSION_ITERATIONS`] rounds; the scale by the secant on
    /// the measured centre tension, which converges where the strain
    /// correction alone does not: a slacker pendant sags more between the
    /// supports and takes back part of the length it was given). Why: the
    /// rest lengths are set for the straight start, and lying in its sags
    /// the pendant stretches; `pretension` is the settled mid-span tension,
    /// what a deck crew sets and measures.
    ///
    /// All of it runs at the soft axial stiffness of [`SETTLE_STRAIN`];
    /// then each element is given the rest length at which, at the real
    /// EA, it carries the tension it settled with, at the length it has.
    /// Every force (axial, bending, supports, deck) is then what it was:
    /// the pendant is in the same equilibrium, at its real stiffness.
    fn settle_to_pretension(&mut self, time: f64) {
        if time <= 0.0 {
            return;
        }
        let target = self.params.pretension;
        let ea = self.rope.ea;
        let weight = self.rope.mass.iter().sum::<f64>() * self.params.gravity;
        let soft = ea.min(target.max(weight).max(1.0) / SETTLE_STRAIN);
        for e in 0..self.rope.elements() {
            let l = (self.rope.x[e + 1] - self.rope.x[e]).norm();
            self.rope.set_rest(e, l / (1.0 + target / soft));
        }
        self.rope.set_axial_stiffness(soft);
        self.settle(time);
        let centre = self.rope.elements() / 2;
        let rest0 = self.rope.rest.clone();
        let mut previous: Option<(f64, f64)> = None;
        let mut scale = 1.0;
        for round in 0..=PRETENSION_ITERATIONS {
            self.rope.internal_forces();
            let t = self.rope.tension[centre];
            if (t - target).abs() <= PRETENSION_TOLERANCE * target.max(1.0) || round == PRETENSION_ITERATIONS {
                break;
            }
            let next = match previous {
                Some((s0, t0)) if (t - t0).abs() > 1e-9 * soft => scale - (t - target) * (scale - s0) / (t - t0),
                _ => scale * (1.0 + t / soft) / (1.0 + target / soft),
            };
            previous = Some((scale, t));
            scale = next;
            for (e, r0) in rest0.iter().enumerate() {
                self.rope.set_rest(e, r0 * scale);
            }
            self.settle(0.5 * time);
        }
        self.rope.internal_forces();
        self.rope.set_axial_stiffness(ea);
        for e in 0..self.rope.elements() {
            let (l, t) = ((self.rope.x[e + 1] - self.rope.x[e]).norm(), self.rope.tension[e]);
            if t > 0.0 {
                self.rope.set_rest(e, l / (1.0 + t / ea));
            }
        }
        self.lead_rest0 = self.rope.rest[0];
    }

    /// The force conjugate to each payout with the pendant as it is, N:
    /// -dU/du for the end element's U = EA (l - L)^2 / (2 L), L = L0 + u,
    /// which is T (1 + eps / 2), the tension plus the strain energy the
    /// paid-out cable carries per metre. With T alone the pendant's ledger
    /// and the gear's differ by eps / 2 of the work (0.36 % over the
    /// point-mass arrest). Needs [`Rope::internal_forces`] first.
    fn end_pulls(&self) -> [f64; 2] {
        let ea = self.rope.ea;
        let conjugate = |t: f64| t * (1.0 + 0.5 * t / ea);
        let last = self.rope.elements() - 1;
        [conjugate(self.rope.tension[0]), conjugate(self.rope.tension[last])]
    }

    /// Dynamic relaxation onto the supports, ends held, no gear, s, at the
    /// step of the rope as it is and of the springs that act while it
    /// settles (supports and deck; the hook's and tires' are far).
    fn settle(&mut self, time: f64) {
        if time <= 0.0 {
            return;
        }
        let springs = self.params.support_stiffness.max(self.deck.law.max_stiffness(self.params.radius()));
        let dt = self.rope.stable_step(springs);
        let steps = (time / dt).ceil() as usize;
        let gear = self.gear.take();
        for _ in 0..steps {
            self.rope.internal_forces();
            self.external_forces(dt);
            self.rope.step(dt, SETTLE_DAMPING);
        }
        self.gear = gear;
        self.rope.v.iter_mut().for_each(|v| *v = Vector3::zeros());
        self.rope.previous_step = 0.0;
    }

    /// Supports and deck (gravity is the rope's constant load); returns
    /// their dissipation over `dt`.
    fn external_forces(&mut self, dt: f64) -> (f64, f64) {
        let (frame, reaction) = (&self.deck_frame, &mut self.deck_reaction);
        let supports = self.supports.apply(&mut self.rope, frame, reaction, dt) * dt;
        let deck = self.deck.apply(&mut self.rope, frame, reaction, dt);
        (supports, deck)
    }

    /// Puts the pendant, built and settled on the still deck (its surface
    /// frame), on the deck `deck`: every node carried to D with the deck's
    /// velocity there. A still deck leaves it as it is.
    pub fn place_on(&mut self, deck: DeckFrame) {
        self.deck_frame = deck;
        if deck.is_still() {
            return;
        }
        for (x, v) in self.rope.x.iter_mut().zip(self.rope.v.iter_mut()) {
            *x = deck.to_global(x);
            *v = deck.vector_to_global(v) + deck.velocity_at(x);
        }
        self.rope.ensure_scratch();
        self.rope.refresh_bounds();
        self.ledger.stored0 = self.stored().total();
    }

    /// The held end nodes where the deck's sheaves are now, moving with them.
    fn hold_ends(&mut self) {
        let deck = self.deck_frame;
        if deck.is_still() {
            return;
        }
        let last = self.rope.nodes() - 1;
        for (i, local) in [(0, self.ends_local[0]), (last, self.ends_local[1])] {
            self.rope.x[i] = deck.to_global(&local);
            self.rope.v[i] = deck.velocity_at(&self.rope.x[i]);
        }
    }

    /// Books what the sheaves put on the held ends (the load that holds
    /// them there, gravity apart: a held node's weight and height are in
    /// no account) on the deck.
    fn book_held_ends(&mut self, dt: f64) {
        if self.deck_frame.is_still() {
            return;
        }
        let last = self.rope.nodes() - 1;
        for i in [0, last] {
            let hold = -(self.rope.force[i] - self.rope.base_load[i]);
            self.deck_reaction.add(&self.deck_frame, &self.rope.x[i], &hold, dt);
        }
    }

    /// The largest stable sub-step, s: the chain with its contact springs
    /// (SAFETY_FACTOR of 2 / omega_max), the gear's own limit and max_substep.
    /// Takes the struck head's capsule chain (from the head node's inputs)
    /// for the contacts; refuses one that is not a shape, naming the input.
    pub fn set_head_geometry(&mut self, geometry: HeadGeometry) -> Result<(), UnitError> {
        geometry.validate_named(|k| HeadShapeRefs::radius_name("head", k)).map_err(|e| {
            UnitError::new(format!(
                "the head's contact shape, {e}: join cable.head to a node that publishes it (the hook's head) \
                 or fix the head.capsule_* inputs"
            ))
        })?;
        self.hook.geometry = geometry;
        Ok(())
    }

    pub fn stable_step(&self) -> f64 {
        let mut dt = self.rope.stable_step(self.contact_stiffness).min(self.params.max_substep);
        if let Some(g) = &self.gear {
            dt = dt.min(g.stable_step());
        }
        dt.min(self.lead.stable_step(&self.rope))
    }

    /// The finest node spacing at rest, m (the elements the hook and the
    /// tires meet).
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// One sub-step of `dt` from the current state: loads at t_n from the
    /// hook head and wheels as given, then the update.
    pub fn substep(&mut self, dt: f64, head: Option<&HeadPose>, wheels: &[Option<Wheel>; 3]) -> Loads {
        let mut loads = Loads::default();
        // The throat first: it places the nodes riding on the hook and
        // sets the spans' end elements before the forces are taken.
        match head {
            Some(h) if self.throat.engaged() => {
                self.throat.update(&mut self.rope, h, &self.hook.geometry, dt);
            }
            Some(h) => {
                if let Some(c) = self.candidate.take() {
                    self.throat.try_engage(&mut self.rope, h, &self.hook.geometry, &c);
                }
            }
            None => self.throat.release_in_place(&mut self.rope),
        }
        self.hold_ends();
        self.rope.internal_forces();
        let throat = match head {
            Some(h) if self.throat.engaged() => Some(self.throat.load(&self.rope, h, dt)),
            _ => None,
        };
        let (ds, dd) = self.external_forces(dt);
        self.ledger.dissipated_supports += ds;
        self.ledger.dissipated_deck += dd;
        let mut elastic = self.deck.elastic_energy;
        if let Some(h) = head {
            self.hook.skip = self.throat.elements();
            loads.head = self.hook.apply(&mut self.rope, h, dt);
            if !self.throat.engaged() {
                self.candidate = self.hook.throat_candidate(loads.head.force);
            }
            if let Some(t) = throat {
                loads.head.point_head = if loads.head.normal > 0.0 {
                    (loads.head.point_head * loads.head.normal + t.point_head * t.normal)
                        / (loads.head.normal + t.normal)
                } else {
                    t.point_head
                };
                loads.head.force += t.force;
                loads.head.moment += t.moment;
                if t.normal >= loads.head.normal {
                    loads.head.region = t.region;
                }
                loads.head.normal += t.normal;
            }
            self.ledger.work_head -= (loads.head.force.dot(&h.v) + loads.head.moment.dot(&h.w)) * dt;
            elastic += loads.head.elastic_energy;
        }
        let spacing = self.spacing();
        let up = self.deck_frame.normal();
        for (k, w) in wheels.iter().enumerate() {
            if let Some(w) = w {
                let l = self.tires[k].apply(&mut self.rope, w, spacing, &up, dt);
                self.ledger.dissipated_tires += l.dissipated;
                self.ledger.work_tires[k] -= (l.force.dot(&w.v) + l.moment.dot(&w.w)) * dt;
                elastic += l.elastic_energy;
                loads.wheels[k] = l;
            }
        }
        self.contact_elastic = elastic;
        let last = self.rope.elements() - 1;
        let mut pull = self.end_pulls();
        if let Some(g) = &self.gear {
            let radiated = self.lead.apply(&mut self.rope, g.payout_rate());
            pull[0] += radiated[0];
            pull[1] += radiated[1];
        }
        self.book_held_ends(dt);
        self.ledger.work_deck = self.deck_reaction.work;
        self.ledger.dissipated_damping += self.rope.step(dt, self.params.mass_damping);
        self.ledger.dissipated_axial += self.rope.damper_power * dt;
        if head.is_none() {
            self.hook.clear();
        }
        self.ledger.dissipated_hook += self.hook.dissipation(&self.rope, loads.head.elastic_energy, dt);
        if let Some(g) = &mut self.gear {
            let before = g.payout();
            g.step(dt, pull);
            let after = g.payout();
            for i in 0..2 {
                self.ledger.work_gear += pull[i] * (after[i] - before[i]);
            }
            self.lead.account(&self.rope, [after[0] - before[0], after[1] - before[1]], dt);
            self.rope.set_rest(0, self.lead_rest0 + after[0]);
            self.rope.set_rest(last, self.lead_rest0 + after[1]);
        }
        loads
    }

    /// Energies stored now, J.
    pub fn stored(&self) -> Stored {
        Stored {
            // With the nodes riding on the hook (their kinetic and m g z).
            kinetic: self.rope.kinetic_energy() + self.throat.carried(),
            axial: self.rope.axial_energy(),
            bending: self.rope.bending_energy(),
            gravity: self.rope.gravity_energy(self.params.gravity),
            supports: self.supports.energy(&self.rope, &self.deck_frame),
            contact: self.contact_elastic,
        }
    }

    /// Total dissipation so far, J.
    pub fn dissipated(&self) -> f64 {
        let l = &self.ledger;
        l.dissipated_damping
            + l.dissipated_axial
            + l.dissipated_supports
            + l.dissipated_deck
            + l.dissipated_hook
            + l.dissipated_tires
            + self.throat.dissipated
            + self.lead.dissipated
    }

    /// Work in minus (stored change + dissipation + work into the gear), J:
    /// zero for an exact ledger; the central difference's half-step kinetic
    /// energy makes it oscillate at O(dt^2).
    pub fn energy_residual(&self) -> f64 {
        let l = &self.ledger;
        let work_in = l.work_head + l.work_tires.iter().sum::<f64>() + l.work_deck;
        work_in - (self.stored().total() - l.stored0) - self.dissipated() - l.work_gear
    }
}

/// Node stations along y from -`half` to `half`, m: elements of about
/// `fine` in |y| < `fine_half_width` and of about `coarse` outside it (0:
/// `fine` everywhere), each part divided evenly.
pub fn stations(half: f64, fine: f64, coarse: f64, fine_half_width: f64) -> Vec<f64> {
    let even = |a: f64, b: f64, target: f64| {
        let n = ((b - a) / target).round().max(1.0) as usize;
        (0..n).map(move |i| a + (b - a) * i as f64 / n as f64)
    };
    let w = fine_half_width.min(half);
    if coarse == 0.0 || w >= half {
        let mut y: Vec<f64> = even(-half, half, fine).collect();
        y.push(half);
        return y;
    }
    let mut y: Vec<f64> = even(-half, -w, coarse).chain(even(-w, w, fine)).chain(even(w, half, coarse)).collect();
    y.push(half);
    y
}
