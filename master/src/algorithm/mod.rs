//! Co-simulation algorithms: how the units are stepped over one macro step
//! and when outputs reach inputs. Each algorithm is one module behind
//! [`Algorithm`]; a scenario picks one by name. Macro-step control
//! ([`StepControl`]) works with any of them that can roll back.

mod coupler;
mod extrapolation;
mod gauss_seidel;
mod iterative;
mod jacobi;
mod step_control;

pub use coupler::Coupler;
pub use extrapolation::History;
pub use gauss_seidel::GaussSeidel;
pub use iterative::Iterative;
pub use jacobi::Jacobi;
pub use step_control::{StepControl, Verdict};

use crate::scenario::{AlgorithmKind, MasterSpec};

/// A pool of `threads` workers named `tailhook-{name}-K`, or none for 1
/// (the units then step in the calling thread).
fn worker_pool(threads: usize, name: &'static str) -> Option<rayon::ThreadPool> {
    (threads > 1).then(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(move |i| format!("tailhook-{name}-{i}"))
            .build()
            .expect("a thread pool of the requested size")
    })
}
use crate::system::{System, UnitFailure};

/// One macro step of the whole system.
///
/// Call order: [`Algorithm::start`] once after initialization; then
/// [`Algorithm::step`] per macro step; after a step that is rolled back
/// (the caller restored the unit states), [`Algorithm::rewind`] to its start.
pub trait Algorithm: Send {
    fn name(&self) -> &'static str;

    /// Called once after initialization, with every unit at `t0`.
    fn start(&mut self, sys: &mut System, t0: f64) -> Result<(), UnitFailure>;

    /// Advances every unit from `t` to `t + h`.
    fn step(&mut self, sys: &mut System, t: f64, h: f64) -> Result<(), UnitFailure>;

    /// Relative error estimate of the last step's interface values.
    fn interface_error(&self, sys: &System) -> f64;

    /// Forgets everything after `t` (the units were rolled back to `t`).
    fn rewind(&mut self, t: f64);

    /// Whether the algorithm saves and restores unit states every step.
    fn needs_rollback(&self) -> bool {
        false
    }

    /// Statistics for summary.json.
    fn report(&self) -> serde_json::Value {
        serde_json::Value::Null
    }
}

/// The algorithm a scenario's `[master]` table asks for.
pub fn from_spec(spec: &MasterSpec, sys: &System) -> Box<dyn Algorithm> {
    let order = usize::from(spec.extrapolation);
    match spec.algorithm {
        // More workers than units only spin (issue 16: `threads = 100000`
        // spawned 17,000 spinning threads).
        AlgorithmKind::Jacobi => Box::new(Jacobi::new(order, spec.threads().min(sys.units.len().max(1)))),
        AlgorithmKind::GaussSeidel => {
            let sequence = match &spec.order {
                Some(names) => names
                    .iter()
                    .map(|n| sys.units.iter().position(|u| &u.name == n).expect("order checked at load"))
                    .collect(),
                None => sys.derived_order(),
            };
            let threads = spec.threads().min(sys.units.len().max(1));
            Box::new(GaussSeidel::new(order, sequence, threads, sys))
        }
        AlgorithmKind::Iterative => Box::new(Iterative::new(order, spec.iteration.clone().unwrap_or_default())),
    }
}
