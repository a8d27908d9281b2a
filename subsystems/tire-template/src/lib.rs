//! What every tire level shares, so that swapping `tire-point` for
//! `tire-fe` changes the fidelity and nothing else (the Chrono pattern:
//! tire template -> parameter set -> unit):
//!
//! - [`data_book`]: the tire as its data book gives it (one parameter set
//!   per tire; shipped sets in scenarios/tires/);
//! - [`template`]: the parameters both levels have and mean the same by;
//! - [`ports`]: the ports both levels have, declared and written once;
//! - [`nodes`]: node `cable` and the axle kinematics reader;
//! - [`geometry`]: where the wheel touches the deck and how fast that point moves;
//! - [`slip`]: the slip ratio and slip angle the levels report.
//!
//! Frames and signs: the deck frame D (x forward, y left, z up); the
//! wheel's spin axis is the axle node frame's y axis; a positive spin is a
//! rotation about it, so a wheel rolling forward spins positively. A tire
//! outputs its load on the axle.

pub mod data_book;
pub mod geometry;
pub mod nodes;
pub mod ports;
pub mod slip;
pub mod template;

/// One Real parameter row of a tire's declaration: name, SI unit, what it
/// is, and the field it fills.
pub type RealRow<P> = (&'static str, &'static str, &'static str, fn(&mut P) -> &mut f64);

pub use data_book::DataBookTire;
pub use ports::{LoadFeedthrough, TirePorts, TireReport};
pub use template::TireTemplate;
