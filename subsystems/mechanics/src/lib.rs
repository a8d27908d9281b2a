//! `tailhook-mechanics`: finite-element building blocks shared by the FE units
//! (hook-fe, cable-fe). No unit or FMU logic lives here.
//!
//! - [`rotation`]: exponential and logarithmic maps of rotations and the
//!   Jacobian that relates a rotation vector's increment to a spin;
//! - [`node`]: the state of a 6-DoF node (position, orientation, velocity,
//!   angular velocity), its load and its lumped mass;
//! - [`section`]: beam cross-section and material properties;
//! - [`beam`]: the 3D co-rotational Euler-Bernoulli beam element (internal
//!   forces, axial force and end moments, von Mises stress, lumped mass);
//! - [`central_difference`]: explicit central difference (seed eq. 1) with
//!   rotations through the exponential map, and the stable (CFL) step;
//! - [`contact`]: the penalty contact law of seed eq. 2-6 with its stick
//!   spring and Coulomb cap, and the calibration helpers.
//!
//! Conventions: SI units; vectors in the deck frame D unless a name says
//! otherwise; orientations map the node frame to D; angular velocities are in
//! D (as the `<node>.w` ports of docs/design.md section 3).

pub mod beam;
pub mod central_difference;
pub mod contact;
pub mod node;
pub mod rotation;
pub mod section;

pub use beam::{Beam, BeamError, BeamResponse, StressPeak};
pub use central_difference::CentralDifference;
pub use contact::{ContactForce, ContactPoint, PenaltyContact, TangentialState};
pub use node::{NodalLoad, NodalMass, NodeState};
pub use section::{FibreLayout, Section};
