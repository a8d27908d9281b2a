//! MK7-3 arresting gear (seed section 2.3; docs/parameters.md "MK7 Mod 3
//! arresting gear"): two purchase cables, the 18:1 reeving, the hydraulic
//! engine with its cam-programmed constant runout valve and accumulator, two
//! damper sheave installations and two cable anchor dampers.
//!
//! Pure physics, no FMU. The cable unit owns the deck pendant; its two end
//! nodes sit at the deck sheaves and the cable through each sheave is one
//! *payout* coordinate that this crate owns. The cable unit calls
//! [`ArrestingGear::step`] once per own central-difference sub-step with the
//! pendant tension at each deck sheave and reads [`ArrestingGear::payout`]
//! back.
//!
//! Degrees of freedom (per side i = 0, 1 unless noted), all along their own
//! travel, m:
//! - `u_i` payout past deck sheave i (mass: lead purchase cable run and the
//!   lead sheaves' reflected inertia);
//! - `d_i` damper sheave stroke: a sheave the cable is wrapped around, on a
//!   pre-loaded spring-damper; stroking by d releases 2 d of cable;
//! - `a_i` anchor damper stroke at the purchase cable's dead end, releases a;
//! - `x` ram / crosshead stroke, shared: the engine's N parts of each cable
//!   release N x.
//!
//! The three compliances of one purchase cable path are *in series* along
//! the cable: deck sheave -> (lead run, damper sheave) -> engine reeving ->
//! anchor damper. Its stretch is e_i = u_i - 2 d_i - N x - a_i, one
//! tension-only bar ([`rope`]) with tension T_i at the deck sheave; the damper
//! sheave, the crosshead and the anchor each feel T_i times the sheave
//! friction efficiency of their place along the path ([`reeving`]).
//!
//! ```
//! use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};
//! let mut gear = ArrestingGear::new(ArrestingGearParams::default()).unwrap();
//! let dt = 5e-5; // the cable unit's sub-step
//! assert!(gear.stable_step() > dt);
//! for _ in 0..100 {
//!     gear.step(dt, [80e3, 80e3]); // pendant tension at each deck sheave, N
//! }
//! let [u0, _u1] = gear.payout(); // the pendant end nodes follow these
//! assert!(u0 > 0.0);
//! assert!(gear.report().energy.residual().abs() < 1e-6 * gear.report().energy.work_in);
//! ```
//!
//! Modules: [`params`] (every parameter, defaults, validation), [`rope`]
//! (purchase cable law), [`reeving`] (block and tackle, friction, reflected
//! inertia), [`engine`] (ram, valve orifice, accumulator), [`cam`] (the
//! constant runout valve law), [`damper`] (sheave and anchor spring-dampers),
//! [`gear`] (state and integrator), [`report`] (outputs and energy ledger).

pub mod cam;
pub mod damper;
pub mod engine;
pub mod gear;
pub mod params;
pub mod reeving;
pub mod report;
pub mod rope;

pub use gear::ArrestingGear;
pub use params::ArrestingGearParams;
pub use report::{EnergyLedger, GearReport};
