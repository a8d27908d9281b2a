//! `tailhook-cable`: the deck pendant across the deck, its four wire rope
//! supports, and every contact with the cable (hook-cable, tire-cable,
//! cable-deck), coupled at the deck sheaves to the MK7-3 arresting gear of
//! `tailhook-arresting-gear` (seed sections 2.3 and 4.2; docs/design.md sections
//! 3-4; issue 6).
//!
//! Two fidelity levels with the same ports: [`CableString`] (lumped masses,
//! tension-only springs) and [`CableFe`] (plus bending springs, so kink
//! waves travel and reflect). Modules: [`params`] (every parameter, defaults
//! and tags), [`rope`] (the chain and its central difference), [`supports`],
//! [`lead`] (the purchase cable's wave impedance at the terminals),
//! [`contact`] (deck, hook, tire, geometry), [`model`] (the pendant with
//! everything attached, gear coupling, energy ledger), [`param_table`] and
//! [`ports`] (the FMI variables), [`arrest`] (engagement, runout and the
//! stop from the head's motion), [`unit`] (the two units).

pub mod arrest;
pub mod contact;
pub mod lead;
pub mod model;
pub mod param_table;
pub mod params;
pub mod ports;
pub mod rope;
pub mod supports;
pub mod unit;

pub use model::Pendant;
pub use params::CableParams;
pub use unit::{CableCore, CableFe, CableString};
