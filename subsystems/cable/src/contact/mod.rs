//! Every contact the cable owns (docs/design.md section 3: the cable unit owns
//! hook-cable, tire-cable and cable-deck contact), each with the penalty law
//! of seed eq. 2-6 from tailhook-mechanics. The laws cut the normal force
//! off at zero (no adhesion: a rope does not stick to a deck or a hook).

pub mod deck;
pub mod geometry;
pub mod hook;
pub mod throat;
pub mod tire;

use crate::params::{CableParams, ContactParams};
use tailhook_mechanics::contact::{NormalLaw, PenaltyContact};

/// The law of one contact pair from the unit's parameters.
pub fn law(p: &CableParams, c: &ContactParams) -> PenaltyContact {
    PenaltyContact {
        normal: NormalLaw {
            stiffness: c.stiffness,
            thickness: p.contact_thickness,
            thickness_factor: p.contact_thickness_factor,
            damping_ratio: c.damping_ratio,
        },
        friction: c.friction,
        // Steel rope on steel or rubber: eq. 5's factor only scales the
        // stick spring; 0.3 [E] as the hook's.
        poisson_ratio: 0.3,
        tension_cutoff: true,
    }
}
