//! Point-contact tire on a rigid wheel: vertical load from deflection, slip
//! friction and wheel spin-up, as the `tire-point` unit (the load side of the
//! axle node of a landing gear).
//!
//! Physics libraries only: the FMU symbols live in the thin cdylib crate
//! `fmu/tire-point`, so this crate links into test binaries freely.
//!
//! # Frames and signs
//!
//! Everything is in the deck frame D: x forward (landing direction), y left,
//! z up, gravity along -z, deck surface z = `deck_height`. The wheel's spin
//! axis is the axle node frame's y axis, `n_a = R(q) (0, 1, 0)`; a positive
//! spin rate is a rotation about `+n_a`, so a wheel with its axis to the left
//! rolling forward (+x) spins positively. The unit outputs the tire's load on
//! the axle: the force the deck exerts on the tire, and its moment about the
//! wheel centre minus the part the free bearing does not transmit.
//!
//! # Modules
//!
//! - [`vertical`]: normal load against deflection (pressure-footprint or linear);
//! - [`slip`]: slip ratio, slip angle and the simplified magic-formula forces;
//! - [`geometry`]: where the wheel touches the deck and how fast that point moves;
//! - [`nodes`]: nodes `axle` and `cable`, shared by every tire level;
//! - [`parameters`]: the unit's parameters, their defaults and their checks;
//! - [`tire_point`]: the unit itself (sub-stepped, semi-implicit spin).

pub mod geometry;
pub mod nodes;
pub mod parameters;
pub mod slip;
pub mod tire_point;
pub mod vertical;

pub use tire_point::{TirePoint, TirePorts};
