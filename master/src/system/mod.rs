//! The system a scenario describes: loaded unit instances (through the C ABI
//! only), the wires between their variables, and the checks that run before
//! any unit is stepped.
//!
//! Legal call order per unit, as the master drives it: instantiate, set
//! parameters and fixed inputs, fmi2SetupExperiment, fmi2EnterInitializationMode,
//! (inputs from already-initialized units), fmi2ExitInitializationMode in
//! dependency order, then per macro step: set inputs (and derivatives), fmi2DoStep,
//! get outputs. Instances are terminated and freed on drop.
//!
//! Its seams, one module each: [`build`] (loading, parameters, wiring and
//! the checks, from a scenario), [`graph`] (who depends on whom: the
//! stepping and initialization order, feedthrough loops) and [`runtime`]
//! (initialization, input gathering, state save / restore). The types here
//! are what the algorithms and observers read.

mod build;
mod graph;
mod runtime;

use std::time::Duration;
use tailhook_interfaces::import::{Fmu, Instance};
use tailhook_interfaces::model_description::{BaseType, ScalarVariable};

/// One variable of a unit the master reads or writes: a Real, or an
/// Integer, Enumeration or Boolean carried as its number (exact: every i32
/// is an f64), so recording, metrics and plots read every kind alike.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub name: String,
    pub vr: u32,
    /// Its FMI base type (Enumerations read as Integer); a value reference
    /// names a variable only together with it (FMI 2.0 section 2.2.7).
    pub kind: BaseType,
    pub unit: Option<String>,
    pub description: Option<String>,
    /// An Enumeration's type name (in its unit's TypeDefinitions).
    pub enumeration: Option<String>,
}

impl Signal {
    fn of(v: &ScalarVariable) -> Self {
        Self {
            name: v.name.clone(),
            vr: v.value_reference,
            kind: v.base_type,
            unit: v.unit.clone(),
            description: v.description.clone(),
            enumeration: v.enumeration.clone(),
        }
    }

    /// "a Real", "an Integer", "a Side Enumeration": for messages.
    pub fn type_phrase(&self) -> String {
        match (&self.enumeration, self.kind) {
            (Some(t), _) => format!("a {t} Enumeration"),
            (None, BaseType::Integer) => "an Integer".into(),
            (None, kind) => format!("a {kind:?}"),
        }
    }

    /// Whether it is a Real: extrapolated between communication points,
    /// where the discrete kinds are held.
    pub fn is_real(&self) -> bool {
        self.kind == BaseType::Real
    }
}

/// How many of a unit's outputs (or inputs) are of each kind: the list holds
/// its Reals first, then its Integers (Enumerations included), then its
/// Booleans, each a contiguous run, so each kind goes to the FMU in one call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KindCounts {
    pub real: usize,
    pub integer: usize,
    pub boolean: usize,
}

impl KindCounts {
    /// Counts of an already ordered list (Reals, Integers, Booleans).
    pub fn of(signals: &[Signal]) -> Self {
        let count = |k: BaseType| signals.iter().filter(|s| s.kind == k).count();
        Self { real: count(BaseType::Real), integer: count(BaseType::Integer), boolean: count(BaseType::Boolean) }
    }

    /// Position of a kind's run in the list.
    pub fn range(&self, kind: BaseType) -> std::ops::Range<usize> {
        let (r, i) = (self.real, self.integer);
        match kind {
            BaseType::Real => 0..r,
            BaseType::Integer => r..r + i,
            BaseType::Boolean => r + i..r + i + self.boolean,
            BaseType::String => r + i + self.boolean..r + i + self.boolean,
        }
    }
}

/// The order a unit's signal lists keep: Reals, Integers, Booleans.
pub fn kind_rank(kind: BaseType) -> u8 {
    match kind {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

/// Where an input's value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InputSource {
    /// Index into [`System::wires`].
    Wire(usize),
    /// A value fixed in the scenario (`[units.<name>.inputs]`).
    Fixed(f64),
}

/// A unit instance and its I/O buffers.
pub struct UnitHandle {
    pub name: String,
    /// The plugin as the scenario named it.
    pub plugin: String,
    pub fmu: Fmu,
    pub instance: Instance,
    pub can_interpolate: bool,
    /// Reals, then Integers, then Booleans (`output_kinds`).
    pub outputs: Vec<Signal>,
    pub output_kinds: KindCounts,
    pub output_vrs: Vec<u32>,
    /// Outputs at the unit's current communication point.
    pub output_values: Vec<f64>,
    /// Reals, then Integers, then Booleans (`input_kinds`), once loaded.
    pub inputs: Vec<Signal>,
    pub input_kinds: KindCounts,
    pub input_vrs: Vec<u32>,
    pub input_sources: Vec<InputSource>,
    /// Inputs as last set, and their first and second derivatives.
    pub input_values: Vec<f64>,
    pub input_derivatives: [Vec<f64>; 2],
    /// The order arguments of fmi2SetRealInputDerivatives: all 1, all 2.
    pub derivative_orders: [Vec<i32>; 2],
    /// Macro steps taken and wall time spent in fmi2DoStep and reading the
    /// outputs (estimated from a sample of the steps: coupler::advance).
    pub steps: u64,
    pub busy: Duration,
    /// The time (s) at which the unit ended the run (fmi2DoStep returned
    /// fmi2Discard with fmi2Terminated true, FMI 2.0 section 4.2.3), its
    /// outputs read there; none while it runs on.
    pub ended_at: Option<f64>,
    /// Room for the Integer values exchanged with fmi2Get/SetInteger.
    pub integer_scratch: Vec<i32>,
    /// String variables, which travel beside the numbers: outputs with
    /// their values at the communication point, inputs with their sources
    /// and their values as last set.
    pub texts: TextPorts,
}

/// A unit's String outputs and inputs.
#[derive(Debug, Clone, Default)]
pub struct TextPorts {
    pub outputs: Vec<Signal>,
    pub output_vrs: Vec<u32>,
    pub output_values: Vec<String>,
    pub inputs: Vec<Signal>,
    pub input_vrs: Vec<u32>,
    pub input_sources: Vec<TextSource>,
    pub input_values: Vec<String>,
}

/// Where a String input's value comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum TextSource {
    /// Index into [`System::text_wires`].
    Wire(usize),
    /// A value fixed in the scenario.
    Fixed(String),
}

impl UnitHandle {
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|s| s.name == name)
    }

    /// Reads all outputs into `output_values`, each kind with its own call;
    /// refuses non-finite Reals.
    pub fn read_outputs(&mut self) -> Result<(), String> {
        let k = self.output_kinds;
        let reals = k.range(BaseType::Real);
        self.instance
            .get_real(&self.output_vrs[reals.clone()], &mut self.output_values[reals.clone()])
            .map_err(|e| e.to_string())?;
        if let Some(i) = self.output_values[reals].iter().position(|x| !x.is_finite()) {
            return Err(format!("output `{}` is {} (not finite)", self.outputs[i].name, self.output_values[i]));
        }
        let integers = k.range(BaseType::Integer);
        if !integers.is_empty() {
            let scratch = &mut self.integer_scratch[..integers.len()];
            self.instance.get_integer(&self.output_vrs[integers.clone()], scratch).map_err(|e| e.to_string())?;
            for (x, &i) in self.output_values[integers].iter_mut().zip(scratch.iter()) {
                *x = f64::from(i);
            }
        }
        let booleans = k.range(BaseType::Boolean);
        if !booleans.is_empty() {
            let b = self.instance.get_boolean(&self.output_vrs[booleans.clone()]).map_err(|e| e.to_string())?;
            for (x, b) in self.output_values[booleans].iter_mut().zip(b) {
                *x = if b { 1.0 } else { 0.0 };
            }
        }
        if !self.texts.output_vrs.is_empty() {
            self.texts.output_values = self.instance.get_string(&self.texts.output_vrs).map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// Sets every input from `input_values`, each kind with its own call
    /// (Integers rounded, Booleans true when not 0: the iterative master's
    /// relaxed estimate of a held input can fall between two values), and
    /// the Reals' first `derivative_order` derivatives.
    pub fn write_inputs(&mut self, derivative_order: usize) -> Result<(), tailhook_interfaces::import::FmiError> {
        let k = self.input_kinds;
        let reals = k.range(BaseType::Real);
        self.instance.set_real(&self.input_vrs[reals.clone()], &self.input_values[reals.clone()])?;
        for ord in 1..=derivative_order.min(2) {
            self.instance.set_real_input_derivatives(
                &self.input_vrs[reals.clone()],
                &self.derivative_orders[ord - 1][reals.clone()],
                &self.input_derivatives[ord - 1][reals.clone()],
            )?;
        }
        let integers = k.range(BaseType::Integer);
        if !integers.is_empty() {
            let scratch = &mut self.integer_scratch[..integers.len()];
            for (s, x) in scratch.iter_mut().zip(&self.input_values[integers.clone()]) {
                *s = x.round() as i32;
            }
            self.instance.set_integer(&self.input_vrs[integers], scratch)?;
        }
        let booleans = k.range(BaseType::Boolean);
        if !booleans.is_empty() {
            let b: Vec<bool> = self.input_values[booleans.clone()].iter().map(|&x| x != 0.0).collect();
            self.instance.set_boolean(&self.input_vrs[booleans], &b)?;
        }
        if !self.texts.input_vrs.is_empty() {
            let values: Vec<&str> = self.texts.input_values.iter().map(String::as_str).collect();
            self.instance.set_string(&self.texts.input_vrs, &values)?;
        }
        Ok(())
    }
}

/// An output of one unit feeding an input of another.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wire {
    pub from_unit: usize,
    pub from_output: usize,
    pub to_unit: usize,
    pub to_input: usize,
    /// An Integer, Enumeration or Boolean: its value is held over the step,
    /// never extrapolated, and step control does not judge its jumps.
    pub held: bool,
}

/// An interface node join after checking: who owns the motion, and its wires.
#[derive(Debug, Clone)]
pub struct JoinInfo {
    /// As written in the scenario (`uav.hook`).
    pub a: String,
    pub b: String,
    pub owner: usize,
    pub owner_node: String,
    pub other: usize,
    pub other_node: String,
    /// Every wire this join created.
    pub wires: Vec<usize>,
}

pub struct System {
    pub units: Vec<UnitHandle>,
    pub wires: Vec<Wire>,
    /// String outputs feeding String inputs (`from_output` and `to_input`
    /// index the units' [`TextPorts`]).
    pub text_wires: Vec<Wire>,
    pub joins: Vec<JoinInfo>,
    /// Per unit, the wires it feeds (indices into `wires`).
    pub outgoing: Vec<Vec<usize>>,
}

/// A `--set unit.parameter=value` from the command line.
#[derive(Debug, Clone)]
pub struct Override {
    pub unit: String,
    pub parameter: String,
    pub value: toml::Value,
}

impl Override {
    /// Parses `unit.parameter=value`; the value is read as TOML (a number, a
    /// boolean, a quoted string), and as a plain string otherwise.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (key, value) =
            text.split_once('=').ok_or_else(|| format!("--set {text}: expected unit.parameter=value"))?;
        let (unit, parameter) =
            key.trim().split_once('.').ok_or_else(|| format!("--set {text}: expected unit.parameter=value"))?;
        let value = value.trim();
        let value = toml::from_str::<toml::Table>(&format!("v = {value}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(value.to_string()));
        Ok(Self { unit: unit.to_string(), parameter: parameter.to_string(), value })
    }
}

/// A failure while initializing or stepping: which unit, when, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitFailure {
    pub unit: String,
    /// Simulation time of the failure, s.
    pub time: f64,
    pub message: String,
}

impl std::fmt::Display for UnitFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "unit `{}` failed at t = {} s: {}", self.unit, self.time, self.message)
    }
}

impl System {
    /// `unit.variable` of an output, as (unit index, output index).
    pub fn find_output(&self, path: &str) -> Option<(usize, usize)> {
        let (u, v) = path.split_once('.')?;
        let ui = self.units.iter().position(|x| x.name == u)?;
        Some((ui, self.units[ui].output_index(v)?))
    }
}
