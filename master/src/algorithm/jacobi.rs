//! Jacobi: every unit steps from inputs known at the step's start; outputs
//! reach inputs only at the next communication point (a one-step delay).
//! Units are independent within a step, so they can step in parallel
//! threads; the results are bit-identical to the serial run, since each
//! unit's computation does not depend on which thread runs it.

use super::Algorithm;
use super::coupler::{self, Coupler};
use crate::system::{System, UnitFailure};
use rayon::prelude::*;

pub struct Jacobi {
    coupler: Coupler,
    pool: Option<rayon::ThreadPool>,
    states: Vec<tailhook_interfaces::import::FmuState>,
}

impl Jacobi {
    /// `threads`: 1 steps the units in the calling thread; more use a pool.
    pub fn new(extrapolation: usize, threads: usize) -> Self {
        let pool = super::worker_pool(threads, "jacobi");
        Self { coupler: Coupler::new(extrapolation), pool, states: Vec::new() }
    }
}

/// Every unit from the same inputs, on `pool` if there is one.
fn pass(
    pool: Option<&rayon::ThreadPool>,
    c: &mut Coupler,
    sys: &mut System,
    t: f64,
    h: f64,
) -> Result<(), UnitFailure> {
    sys.pass_texts(None, None);
    {
        let histories = &c.histories;
        let order = c.order;
        let step_one = |u: &mut crate::system::UnitHandle| {
            coupler::set_inputs(u, histories, order, t)?;
            coupler::advance(u, t, h)
        };
        // Every unit steps; the first failure in unit order is reported, so
        // the outcome does not depend on thread timing. In one thread no
        // list of results is made (a step allocates nothing).
        match pool {
            Some(pool) => {
                let results: Vec<Result<(), UnitFailure>> =
                    pool.install(|| sys.units.par_iter_mut().map(step_one).collect());
                results.into_iter().collect::<Result<(), _>>()?;
            }
            None => {
                let mut first = None;
                for u in sys.units.iter_mut() {
                    if let Err(e) = step_one(u) {
                        first.get_or_insert(e);
                    }
                }
                if let Some(e) = first {
                    return Err(e);
                }
            }
        }
    }
    for ui in 0..sys.units.len() {
        coupler::publish(sys, &mut c.histories, ui, t + h);
    }
    Ok(())
}

impl Algorithm for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn report(&self) -> serde_json::Value {
        serde_json::json!({ "threads": self.pool.as_ref().map_or(1, |p| p.current_num_threads()) })
    }

    fn start(&mut self, sys: &mut System, t0: f64) -> Result<(), UnitFailure> {
        self.coupler.start(sys, t0);
        Ok(())
    }

    fn step(&mut self, sys: &mut System, t: f64, h: f64) -> Result<(), UnitFailure> {
        let pool = self.pool.as_ref();
        self.coupler.step(sys, &mut self.states, t, h, |c, sys| pass(pool, c, sys, t, h))
    }

    fn interface_error(&self, sys: &System) -> f64 {
        self.coupler.prediction_error(sys)
    }

    fn rewind(&mut self, t: f64) {
        self.coupler.rewind(t);
    }
}
