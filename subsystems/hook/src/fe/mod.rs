//! `hook-fe`: the arresting hook as co-rotational beams (seed section 2.2.3:
//! "the hook is modelled with finite elements", steel E 210 GPa, nu 0.3).
//!
//! Same mechanism and ports as `hook-rigid`; the difference is the body
//! between the joints and the hook point:
//!
//! - [`params`]: the mesh counts and the head's sections;
//! - [`mesh`]: the beam chain, its regions and mass properties;
//! - [`joint`]: the joint part at the pivot (node 0) on its two revolute
//!   joints, and the pivot load it passes to the fuselage;
//! - [`unit`]: the unit, its stages per sub-step and its outputs.

pub mod joint;
pub mod mesh;
pub mod params;
pub mod unit;

pub use unit::HookFe;
