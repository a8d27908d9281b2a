//! Which phase of its bounce the hook point is in, for the engagement
//! report ("upward phase of the first rebound", "deck drag"; seed 4.2).
//!
//! Codes (the `phase` output): 0 before the first deck contact, 1 on the
//! deck (in contact: a rebound's impact or the drag once it stops
//! bouncing), 2n in the upward and 2n + 1 in the downward phase of flight n
//! (n = 1, 2, ...), up or down by the hook point's vertical velocity
//! relative to the deck.

use serde::{Deserialize, Serialize};

/// Phase names by code - 1 (the metric kind `label` reads them 1-based),
/// for the first six flights.
pub const PHASE_LABELS: [&str; 13] = [
    "deck contact (drag)",
    "upward phase of rebound 1",
    "downward phase of rebound 1",
    "upward phase of rebound 2",
    "downward phase of rebound 2",
    "upward phase of rebound 3",
    "downward phase of rebound 3",
    "upward phase of rebound 4",
    "downward phase of rebound 4",
    "upward phase of rebound 5",
    "downward phase of rebound 5",
    "upward phase of rebound 6",
    "downward phase of rebound 6",
];

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PhaseTracker {
    touched: bool,
    in_contact: bool,
    flights: u32,
}

impl PhaseTracker {
    /// Takes the state at the end of a step and returns the phase code.
    pub fn update(&mut self, in_contact: bool, vertical_velocity: f64) -> f64 {
        if self.in_contact && !in_contact {
            self.flights += 1;
        }
        self.in_contact = in_contact;
        self.touched |= in_contact;
        if !self.touched {
            0.0
        } else if in_contact {
            1.0
        } else {
            f64::from(2 * self.flights) + if vertical_velocity > 0.0 { 0.0 } else { 1.0 }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_follow_contacts_and_the_vertical_velocity() {
        let mut p = PhaseTracker::default();
        let codes: Vec<f64> = [(false, -1.0), (true, -1.0), (false, 2.0), (false, -1.0), (true, 0.0), (false, 1.0)]
            .iter()
            .map(|&(c, v)| p.update(c, v))
            .collect();
        assert_eq!(codes, [0.0, 1.0, 2.0, 3.0, 1.0, 4.0]);
        assert_eq!(PHASE_LABELS[3], "upward phase of rebound 2");
    }
}
