//! Finite-element tire, the `tire-fe` unit (seed section 2.2.2, eq. 11, fig.
//! 5): eight-node Mooney-Rivlin hexahedra for tread and sidewalls on a rigid
//! rim that follows node `axle`, an inner carcass of cords, an ideal-gas
//! cavity whose volume comes from the mesh, penalty deck contact with
//! friction (seed eq. 2-6), and the rim's spin, integrated by explicit
//! central difference with the mesh's own CFL sub-step. Same ports as
//! `tire-point`, so a scenario swaps them by the plugin name.
//!
//! Physics only: the FMU symbols live in the thin cdylib `fmu/tire-fe`.
//!
//! # Modules
//!
//! - [`material`]: compressible Mooney-Rivlin of eq. 11;
//! - [`hexahedron`]: total-Lagrangian one-point hexahedron with hourglass control;
//! - [`mesh`]: the parametric section, nodes, elements, cords, cavity and tread surface;
//! - [`cavity`]: cavity volume, follower pressure load, gas law;
//! - [`model`]: the state and the central-difference sub-step;
//! - [`stable_step`]: lumped masses, mass scaling and the CFL step;
//! - [`step_mean`]: the loads handed over, means over the step's sub-steps;
//! - [`profile`]: the loaded profile polyline for tire-cable contact;
//! - [`parameters`]: parameters, defaults and checks;
//! - [`tire_fe`]: the unit.

pub mod cavity;
pub mod hexahedron;
pub mod material;
pub mod mesh;
pub mod model;
pub mod parameters;
pub mod profile;
pub mod stable_step;
pub mod step_mean;
pub mod tire_fe;

pub use tire_fe::{TireFe, TireFePorts};
