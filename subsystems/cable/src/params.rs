//! The cable unit's parameters as one validated value, with the defaults of a
//! 1-3/8 in MK7-3 deck pendant.
//!
//! Tags as in docs/parameters.md: [P] seed paper, [S] public source,
//! [E] engineering estimate made here.
//!
//! Pendant height: the seed (section 2.3.3) states a minimum of 0.5 m from
//! the cable's bottom to the deck; the Navy figure (docs/parameters.md)
//! is 2 in (51 mm) at the lowest point and at most 5.5 in (140 mm) at the
//! highest. A 0.5 m cable would pass under a hook point only after the hook
//! has bounced, and over most tires, which contradicts the paper's own tire
//! rollover cases (fig. 15, 19); so the Navy range is used: supports hold the
//! cable centre at 0.115 m (bottom 97.5 mm, top 132.5 mm), and the sag between
//! supports (about 40 mm at the default 7 kN pretension, which is chosen
//! for it) keeps the bottom above 51 mm.

use serde::{Deserialize, Serialize};
use tailhook_interfaces::UnitError;

/// Standard gravity, m/s^2 (ISO 80000-3).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Number of wire rope supports (seed section 2.3.3: four, equidistant).
pub const SUPPORT_COUNT: usize = 4;

/// Contact law parameters of one contact pair (seed eq. 2-6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// Penalty stiffness k at first touch, N/m.
    pub stiffness: f64,
    /// Damping ratio xi of eq. 4, 1.
    pub damping_ratio: f64,
    /// Coulomb friction coefficient mu, 1.
    pub friction: f64,
}

impl ContactParams {
    fn validate(&self, prefix: &str) -> Result<(), UnitError> {
        positive(&format!("{prefix}_stiffness"), self.stiffness, "a positive penalty stiffness in N/m")?;
        if !(self.damping_ratio.is_finite() && (0.0..1.0).contains(&self.damping_ratio)) {
            return Err(UnitError::parameter(&format!("{prefix}_damping"), self.damping_ratio, "0 <= xi < 1"));
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(UnitError::parameter(&format!("{prefix}_friction"), self.friction, "mu >= 0"));
        }
        Ok(())
    }
}

/// Every parameter of the pendant, its supports and its contacts, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CableParams {
    /// Height of the cable centre where it leaves the deck sheave, m.
    /// Default 0.0175 [E] (the cable lies on the deck at the sheave).
    pub sheave_height: f64,
    /// Target element length, m. Default 0.05 [S] (a commercial
    /// arresting-gear code uses at most 2 in, docs/parameters.md).
    pub element_length: f64,
    /// Element length outside the fine middle, m. Default 0: the whole
    /// pendant at `element_length`. The pendant's ends carry tension waves
    /// and the V's legs, which 0.2 m elements resolve (the longitudinal wave
    /// speed is within 0.12 % there, cable tests), while the hook's wrap and
    /// the tires need the fine ones; the step is the fine elements' either
    /// way, so the cost falls with the element count.
    pub coarse_element_length: f64,
    /// Half-width of the fine middle, |y| below it, m. Default 4.0 [E]: the
    /// inner supports (3.6 m) and the main wheels' tracks inside it.
    pub fine_half_width: f64,
    /// Axial stiffness EA, N. Default 40e6 [S/E] (36-45 MN).
    pub axial_stiffness: f64,
    /// Mass per metre, kg/m. Default 4.4 [S] (4.2-4.7).
    pub mass_per_length: f64,
    /// Rope diameter, m. Default 0.0349 [S] (1-3/8 in).
    pub diameter: f64,
    /// Bending stiffness EI, N.m2 (cable-fe only). Default 500 [E]: between
    /// wires free to slip (about 15 N.m2 for 6x31 wires of 1.7 mm) and locked
    /// (E A_m d^2 / 16 = 7.5e3 N.m2), nearer the geometric mean (Aerospace
    /// 2024, 11(1) 20: bending stiffness falls as wires slip).
    pub bending_stiffness: f64,
    /// Pretension at rest, N: the settled tension of the centre element,
    /// which the gear holds at battery. Default 7e3 [E] by the Navy's
    /// clearance (docs/parameters.md: the cable's bottom at least 2 in,
    /// 51 mm, above the deck at its lowest point): on 7.2 m spans of 4.4
    /// kg/m the sag is w s^2 / (8 T) = 280 N.m / T, and the supports hold
    /// the centre at 0.115 m, so T >= 6.2 kN; 7 kN leaves 40 mm of sag
    /// (bottom 56 mm). Not published; with 5 kN the bottom sat at 40 mm.
    pub pretension: f64,
    /// Minimum breaking force, N (reported, not enforced). Default 912e3
    /// [S]: the cross-deck pendant's 205,000 lbf (Air & Space Smithsonian,
    /// 2015, docs/parameters.md), a figure for this rope in this use,
    /// where the 650-800 kN before was generic 1-3/8 in wire rope.
    pub breaking_strength: f64,
    /// Support positions along y, m. Default -10.8, -3.6, 3.6, 10.8 [P]:
    /// four equidistant supports (seed 2.3.3) dividing the default 36 m
    /// between the gear's deck sheaves (`gear.half_span` = 18) into five
    /// 7.2 m spans.
    pub support_y: [f64; SUPPORT_COUNT],
    /// Height of the cable centre on an unloaded support, m. Default 0.115
    /// [S] (see the module note).
    pub support_height: f64,
    /// Leaf spring stiffness of one support, N/m. Default 2e5 [E]: the cable
    /// weight on a support (about 310 N) deflects it by 1.6 mm.
    pub support_stiffness: f64,
    /// Support damper, N.s/m. Default 300 [E] (about 0.2 of critical for
    /// the span's tributary mass).
    pub support_damping: f64,
    /// Cable-deck contact (seed fig. 15: the cable slaps the deck and
    /// rebounds). Default k 1e7 N/m [E] (about 0.1 m / dt^2 for a 0.22 kg
    /// node at 1.5e-5 s, docs/parameters.md), xi 0.2 [E], mu 0.3 [S]
    /// (cable-sheave practice, used for the deck too).
    pub deck: ContactParams,
    /// Hook-cable contact. Default k 1e8 N/m [E] (0.1 m / dt^2 at 0.22 kg and
    /// 1.5e-5 s), xi 0.2 [S/M] (LS-DYNA's contact damping, "typical 10 to
    /// 20 % of critical", LSTC FAQ; the top of that range because at 0.1
    /// hook-fe's head rings at 2.2 kHz against the quiet held pendant and
    /// its exchange creates 16 kJ, docs/calibration.md), mu 0.2 [S]
    /// (dynamic cable-sheave friction).
    pub hook: ContactParams,
    /// Fastest slide of the caught pendant's centre over the hook's
    /// surface with the sliding throat contact (contact/throat.rs), m/s; 0
    /// (the default): no sliding contact, the penalty contact throughout.
    /// 20 [E] is the value to use: the cable's centre cannot cross the lip
    /// faster than the hook moves across the cable (1-9 m/s after the
    /// impact). Off by default by measurement (docs/results.md, "The engaged hook"):
    /// with hook-rigid it gives the penalty contact's arrest, but with
    /// hook-fe the cable's books open by 2.9 %.
    pub throat_slide_speed: f64,
    /// Tire-cable contact. Default k 2e6 N/m [E] (the tire's vertical
    /// stiffness, rated load over rated deflection, about 1.6e6), xi 0.3 [E],
    /// mu 0.5 [E] (rubber on steel rope).
    pub tire: ContactParams,
    /// Contact thickness H_cont, m, and its stiffening factor eps of eq. 3.
    /// Defaults 5e-3 [E] and 1 (linear) [E].
    pub contact_thickness: f64,
    pub contact_thickness_factor: f64,
    /// Axial damping ratio of each element's own mode (rope.rs), 1. Default
    /// 0.05 [E]: inter-wire friction is not published; 0.02 already keeps a
    /// released 4 % strain pluck stable at the 0.9 step, 0.05 gives margin to
    /// 30 % and leaves waves of 20+ elements under 0.8 % of critical.
    pub axial_damping: f64,
    /// Mass-proportional damping alpha, 1/s. Default 0 [E].
    pub mass_damping: f64,
    /// Dashpot on each lead element's stretch rate as a fraction of the
    /// purchase cable's wave impedance sqrt(gear.cable_ea *
    /// gear.cable_mass_per_length) (lead.rs), 1. Default 1 [P]: the wave
    /// that leaves the pendant goes on into the purchase cable; 0 makes the
    /// terminals reflect it whole (the model before issue 15). Ignored
    /// without the gear.
    pub lead_radiation: f64,
    /// Gravitational acceleration magnitude along -z, m/s2.
    pub gravity: f64,
    /// Time spent at initialization settling the pendant onto its supports
    /// (dynamic relaxation with alpha = 30 1/s, ends fixed, at a soft axial
    /// stiffness: `model.rs`, `SETTLE_STRAIN`), s, and half of it again
    /// for each rest-length correction. Default 0.5 [E] (about 7 decay
    /// times of the slowest span mode).
    pub settle_time: f64,
    /// Largest sub-step, s. Default 1e-4.
    pub max_substep: f64,
    /// Deck surface height, m. Default 0.
    pub deck_height: f64,
}

impl Default for CableParams {
    fn default() -> Self {
        Self {
            sheave_height: 0.0175,
            element_length: 0.05,
            coarse_element_length: 0.0,
            fine_half_width: 4.0,
            axial_stiffness: 40e6,
            mass_per_length: 4.4,
            diameter: 0.0349,
            bending_stiffness: 500.0,
            pretension: 7e3,
            breaking_strength: 912e3,
            support_y: [-10.8, -3.6, 3.6, 10.8],
            support_height: 0.115,
            support_stiffness: 2e5,
            support_damping: 300.0,
            deck: ContactParams { stiffness: 1e7, damping_ratio: 0.2, friction: 0.3 },
            hook: ContactParams { stiffness: 1e8, damping_ratio: 0.2, friction: 0.2 },
            throat_slide_speed: 0.0,
            tire: ContactParams { stiffness: 2e6, damping_ratio: 0.3, friction: 0.5 },
            contact_thickness: 5e-3,
            contact_thickness_factor: 1.0,
            axial_damping: 0.05,
            mass_damping: 0.0,
            lead_radiation: 1.0,
            gravity: STANDARD_GRAVITY,
            settle_time: 0.5,
            max_substep: 1e-4,
            deck_height: 0.0,
        }
    }
}

fn positive(name: &str, x: f64, expected: &str) -> Result<(), UnitError> {
    if x.is_finite() && x > 0.0 { Ok(()) } else { Err(UnitError::parameter(name, x, expected)) }
}

fn non_negative(name: &str, x: f64, expected: &str) -> Result<(), UnitError> {
    if x.is_finite() && x >= 0.0 { Ok(()) } else { Err(UnitError::parameter(name, x, expected)) }
}

impl CableParams {
    /// Refuses non-physical or inconsistent values, naming the parameter
    /// (the span is the gear's, so the supports are checked against it in
    /// [`crate::model::Pendant::new`]).
    pub fn validate(&self) -> Result<(), UnitError> {
        positive("element_length", self.element_length, "a positive length in m")?;
        if !(self.coarse_element_length == 0.0 || self.coarse_element_length >= self.element_length) {
            return Err(UnitError::parameter(
                "coarse_element_length",
                self.coarse_element_length,
                "0 (uniform) or at least element_length (m)",
            ));
        }
        positive("fine_half_width", self.fine_half_width, "a positive half-width in m")?;
        positive("axial_stiffness", self.axial_stiffness, "EA > 0 in N")?;
        positive("mass_per_length", self.mass_per_length, "a positive mass per metre in kg/m")?;
        positive("diameter", self.diameter, "a positive rope diameter in m")?;
        non_negative("bending_stiffness", self.bending_stiffness, "EI >= 0 in N.m2")?;
        non_negative("pretension", self.pretension, "a tension >= 0 in N")?;
        positive("breaking_strength", self.breaking_strength, "a positive force in N")?;
        if !(self.sheave_height.is_finite() && self.support_height.is_finite() && self.deck_height.is_finite()) {
            return Err(UnitError::new(
                "parameters sheave_height, support_height and deck_height must be finite heights in m",
            ));
        }
        positive("support_stiffness", self.support_stiffness, "a positive leaf spring stiffness in N/m")?;
        non_negative("support_damping", self.support_damping, "a damper >= 0 in N.s/m")?;
        self.deck.validate("deck")?;
        self.hook.validate("hook")?;
        self.tire.validate("tire")?;
        non_negative("throat_slide_speed", self.throat_slide_speed, "a speed >= 0 in m/s (0: no sliding contact)")?;
        positive("contact_thickness", self.contact_thickness, "a positive thickness in m")?;
        if !(self.contact_thickness_factor.is_finite() && self.contact_thickness_factor > 2.0 / 3.0) {
            return Err(UnitError::parameter("contact_thickness_factor", self.contact_thickness_factor, "eps > 2/3"));
        }
        if !(self.axial_damping.is_finite() && (0.0..1.0).contains(&self.axial_damping)) {
            return Err(UnitError::parameter("axial_damping", self.axial_damping, "0 <= xi < 1"));
        }
        non_negative("mass_damping", self.mass_damping, "alpha >= 0 in 1/s")?;
        non_negative("lead_radiation", self.lead_radiation, "a fraction >= 0 of the purchase cable's impedance")?;
        non_negative("gravity", self.gravity, "an acceleration >= 0 in m/s2")?;
        non_negative("settle_time", self.settle_time, "a time >= 0 in s")?;
        positive("max_substep", self.max_substep, "a positive time in s")?;
        Ok(())
    }

    /// Cable radius, m.
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }
}
