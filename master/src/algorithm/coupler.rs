//! The stages every algorithm shares for one unit inside a macro step:
//! inputs from the wire histories (value and derivatives), fmi2DoStep,
//! outputs back into the histories; and the interface prediction error that
//! step control reads.

use super::History;
use crate::system::{InputSource, System, UnitFailure, UnitHandle};
use tailhook_interfaces::import::FmuState;

/// Wire histories, the extrapolation order, and what was predicted for the
/// step being taken.
#[derive(Debug, Clone, Default)]
pub struct Coupler {
    pub order: usize,
    pub histories: Vec<History>,
    /// Per wire: the source value at the step's end as extrapolated before it.
    predicted: Vec<f64>,
    /// True until the first step has been accepted.
    pub first_step: bool,
}

impl Coupler {
    pub fn new(order: usize) -> Self {
        Self { order, first_step: true, ..Self::default() }
    }

    /// Fills every wire's history with the initial outputs at `t0`.
    pub fn start(&mut self, sys: &System, t0: f64) {
        self.histories = vec![History::default(); sys.wires.len()];
        self.predicted = vec![0.0; sys.wires.len()];
        for ui in 0..sys.units.len() {
            publish(sys, &mut self.histories, ui, t0);
        }
        self.first_step = true;
    }

    /// Remembers each wire's extrapolated value at `t + h`, before stepping.
    pub fn predict(&mut self, t: f64, h: f64) {
        for (p, hist) in self.predicted.iter_mut().zip(&self.histories) {
            *p = hist.polynomial_at(self.order, t + h)[0];
        }
    }

    /// Largest difference between the predicted and the actual source values
    /// at the step's end, relative to max(1, |value|): the local error of the
    /// input extrapolation, which step control keeps below its tolerance.
    pub fn prediction_error(&self, sys: &System) -> f64 {
        sys.wires
            .iter()
            .zip(&self.predicted)
            .filter(|(w, _)| !w.held)
            .map(|(w, p)| {
                let y = sys.units[w.from_unit].output_values[w.from_output];
                (y - p).abs() / y.abs().max(1.0)
            })
            .fold(0.0, f64::max)
    }

    /// After a rollback to `t`: forget samples newer than `t`.
    pub fn rewind(&mut self, t: f64) {
        for h in &mut self.histories {
            h.truncate_after(t);
        }
        self.first_step = self.histories.iter().all(|h| h.len() <= 1);
    }

    /// Whether this step should be preceded by predictor passes: the very
    /// first step of a quadratic extrapolation has one sample per wire only,
    /// and holding it constant would cost a one-time O(h^2) error that caps
    /// the scheme at order 2. Taking the first step, rolling it back and
    /// retaking it with the inputs interpolated between the start and the
    /// predicted end gains one order per pass (an output with direct
    /// feedthrough starts one order lower), so [`Coupler::startup_passes`]
    /// passes bring the one-time error to O(h^3). Needs every unit to roll back.
    pub fn wants_startup_pass(&self, sys: &System) -> bool {
        self.first_step && self.order >= 2 && !self.histories.is_empty() && sys.can_roll_back()
    }

    /// Predictor passes before the first step (see [`Coupler::wants_startup_pass`]).
    pub fn startup_passes(&self) -> usize {
        self.order
    }

    /// One macro step of a non-iterative algorithm whose stepping of the
    /// units is `pass`: remembers the prediction, runs the startup passes on
    /// the first step (from saved states in `states`), then the pass itself.
    pub fn step(
        &mut self,
        sys: &mut System,
        states: &mut Vec<FmuState>,
        t: f64,
        h: f64,
        mut pass: impl FnMut(&mut Coupler, &mut System) -> Result<(), UnitFailure>,
    ) -> Result<(), UnitFailure> {
        self.predict(t, h);
        if self.wants_startup_pass(sys) {
            sys.save_states(states, t)?;
            for _ in 0..self.startup_passes() {
                pass(self, sys)?;
                sys.restore_states(states, t)?;
            }
        }
        pass(self, sys)?;
        self.first_step = false;
        Ok(())
    }
}

/// Sets a unit's inputs for the step starting at `t`: the extrapolation
/// polynomial's value and derivatives for units that interpolate inputs, the
/// newest source value (held constant) for those that do not.
pub(crate) fn set_inputs(u: &mut UnitHandle, histories: &[History], order: usize, t: f64) -> Result<(), UnitFailure> {
    if u.inputs.is_empty() && u.texts.inputs.is_empty() {
        return Ok(());
    }
    let interpolate = u.can_interpolate && order > 0;
    let reals = u.input_kinds.real;
    for k in 0..u.inputs.len() {
        // Integers and Booleans (k past the Reals) are held, never extrapolated.
        let [value, d1, d2] = match u.input_sources[k] {
            InputSource::Fixed(x) => [x, 0.0, 0.0],
            InputSource::Wire(w) if interpolate && k < reals => histories[w].polynomial_at(order, t),
            InputSource::Wire(w) => [histories[w].latest(), 0.0, 0.0],
        };
        u.input_values[k] = value;
        u.input_derivatives[0][k] = d1;
        u.input_derivatives[1][k] = d2;
    }
    let derivatives = if interpolate { order } else { 0 };
    u.write_inputs(derivatives).map_err(|e| UnitFailure { unit: u.name.clone(), time: t, message: e.to_string() })
}

/// The clock units' steps are timed with: the processor's time-stamp
/// counter where it is steady (quanta), where the system clock cost a
/// quarter of the two-mass benchmark's macro step (two readings per
/// unit-step, ~20 ns each on this VM).
///
/// Even so a reading costs a tenth of that step on a VM, so a unit is
/// timed on one step in [`TIMED_EVERY`] after its first 100, each timed
/// step standing for that many: an unbiased estimate of its wall time
/// (whose error is a few of its steps' cost over a run), as a sampling
/// profiler's.
const TIMED_EVERY: u64 = 8;

fn unit_clock() -> &'static quanta::Clock {
    static CLOCK: std::sync::OnceLock<quanta::Clock> = std::sync::OnceLock::new();
    CLOCK.get_or_init(quanta::Clock::new)
}

/// fmi2DoStep on a unit and reading its outputs (refusing non-finite ones).
/// Its wall time is charged to the unit (setting inputs is the master's).
pub(crate) fn advance(u: &mut UnitHandle, t: f64, h: f64) -> Result<(), UnitFailure> {
    let weight = match u.steps {
        0..100 => 1,
        n if n % TIMED_EVERY == 0 => TIMED_EVERY as u32,
        _ => 0,
    };
    let clock = unit_clock();
    let started = if weight > 0 { clock.raw() } else { 0 };
    if let Err(e) = u.instance.do_step(t, h, false) {
        return Err(stepped_short(u, t, e));
    }
    u.read_outputs().map_err(|m| UnitFailure { unit: u.name.clone(), time: t + h, message: m })?;
    u.steps += 1;
    if weight > 0 {
        u.busy += clock.delta(started, clock.raw()) * weight;
    }
    Ok(())
}

/// What a step that did not complete means. fmi2Discard is the unit's
/// answer that it could not go all the way (FMI 2.0 section 4.2.3): asked
/// fmi2Terminated, a unit that has ended the simulation is marked
/// (`ended_at`, its outputs read at the time it reached), and the run ends
/// there (the failure returned carries that time; the run loop sees
/// `ended_at` and completes); any other Discard is a failure dated at the
/// unit's last successful time. Other statuses fail at the step's start.
fn stepped_short(u: &mut UnitHandle, t: f64, e: tailhook_interfaces::import::FmiError) -> UnitFailure {
    let name = u.name.clone();
    let fail = |time: f64, message: String| UnitFailure { unit: name.clone(), time, message };
    if e.status != tailhook_interfaces::fmi2::fmi2Status::fmi2Discard {
        return fail(t, e.to_string());
    }
    let reached = u.instance.last_successful_time().ok().filter(|x| x.is_finite()).unwrap_or(t);
    match u.instance.terminated() {
        Ok(true) => match u.read_outputs() {
            Ok(()) => {
                u.ended_at = Some(reached);
                u.steps += 1;
                fail(reached, format!("ended the simulation at t = {reached} s (fmi2Terminated)"))
            }
            Err(m) => fail(reached, format!("ended the simulation, and its outputs there are unreadable: {m}")),
        },
        _ => fail(reached, format!("{e} (not terminated: the step was refused; last successful time {reached} s)")),
    }
}

/// Records unit `ui`'s outputs at `t` into the histories of the wires it feeds.
pub(crate) fn publish(sys: &System, histories: &mut [History], ui: usize, t: f64) {
    let u = &sys.units[ui];
    for &w in &sys.outgoing[ui] {
        histories[w].push(t, u.output_values[sys.wires[w].from_output]);
    }
}
