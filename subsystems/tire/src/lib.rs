//! Point-contact tire on a rigid wheel: vertical load from deflection, slip
//! friction and wheel spin-up, as the `tire-point` unit (the load side of the
//! axle node of a landing gear). Its parameters, ports, contact geometry and
//! slip definitions are the tire template's (tailhook-tire-template), which
//! `tire-fe` shares, so the two levels describe the same tire.
//!
//! Physics libraries only: the FMU symbols live in the thin cdylib crate
//! `fmu/tire-point`, so this crate links into test binaries freely.
//!
//! The unit outputs the tire's load on the axle: the force the deck exerts
//! on the tire, and its moment about the wheel centre minus the part the
//! free bearing does not transmit.
//!
//! # Modules
//!
//! - [`vertical`]: normal load against deflection (data book, linear, pressure footprint);
//! - [`slip`]: the simplified magic-formula forces;
//! - [`parameters`]: the unit's parameters, their defaults and their checks;
//! - [`tire_point`]: the unit itself (sub-stepped, semi-implicit spin).

pub mod parameters;
pub mod slip;
pub mod tire_point;
pub mod vertical;

pub use tire_point::{PointTirePorts, TirePoint};
