//! The tailhook master: reads a scenario, loads its units through the FMI 2.0
//! C ABI, wires their ports, co-steps them with a chosen algorithm, and
//! records the run.
//!
//! Kept apart, as in libcosim: the [`scenario`] (what to run), the
//! [`system`] (unit handles and wiring), the [`algorithm`] (how to step),
//! and the observers in [`record`] and [`metrics`] (what to keep).

pub mod algorithm;
pub mod audit;
pub mod converge;
pub mod figures;
pub mod interrupt;
pub mod labels;
pub mod ledger;
pub mod limits;
pub mod metrics;
pub mod observe;
pub mod plot;
pub mod plugins;
pub mod published;
pub mod record;
pub mod reference;
pub mod report;
pub mod run;
pub mod scenario;
pub mod ssp;
pub mod study_plots;
pub mod sweep;
pub mod system;

pub use run::{RunError, RunOptions, RunOutcome, check, run};
pub use scenario::{Scenario, ScenarioError};
