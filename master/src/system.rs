//! The system a scenario describes: loaded unit instances (through the C ABI
//! only), the wires between their variables, and the checks that run before
//! any unit is stepped.
//!
//! Legal call order per unit, as the master drives it: instantiate, set
//! parameters and fixed inputs, fmi2SetupExperiment, fmi2EnterInitializationMode,
//! (inputs from already-initialized units), fmi2ExitInitializationMode in
//! dependency order, then per macro step: set inputs (and derivatives), fmi2DoStep,
//! get outputs. Instances are terminated and freed on drop.

use crate::scenario::{Clock, Scenario, ScenarioError};
use std::path::Path;
use std::time::Duration;
use tailhook_interfaces::import::{Fmu, FmuState, Instance, Verbosity};
use tailhook_interfaces::model_description::{BaseType, Causality, ScalarVariable};
use tailhook_interfaces::nodes;

/// One Real variable of a unit the master reads or writes.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub name: String,
    pub vr: u32,
    pub unit: Option<String>,
    pub description: Option<String>,
}

impl Signal {
    fn of(v: &ScalarVariable) -> Self {
        Self { name: v.name.clone(), vr: v.value_reference, unit: v.unit.clone(), description: v.description.clone() }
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
    pub outputs: Vec<Signal>,
    pub output_vrs: Vec<u32>,
    /// Outputs at the unit's current communication point.
    pub output_values: Vec<f64>,
    pub inputs: Vec<Signal>,
    pub input_vrs: Vec<u32>,
    pub input_sources: Vec<InputSource>,
    /// Inputs as last set, and their first and second derivatives.
    pub input_values: Vec<f64>,
    pub input_derivatives: [Vec<f64>; 2],
    /// The order arguments of fmi2SetRealInputDerivatives: all 1, all 2.
    pub derivative_orders: [Vec<i32>; 2],
    /// Macro steps taken and wall time spent in fmi2DoStep and I/O.
    pub steps: u64,
    pub busy: Duration,
}

impl UnitHandle {
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|s| s.name == name)
    }

    /// Reads all outputs into `output_values`; refuses non-finite values.
    pub fn read_outputs(&mut self) -> Result<(), String> {
        self.instance.get_real(&self.output_vrs, &mut self.output_values).map_err(|e| e.to_string())?;
        if let Some(i) = self.output_values.iter().position(|x| !x.is_finite()) {
            return Err(format!("output `{}` is {} (not finite)", self.outputs[i].name, self.output_values[i]));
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

fn split_unit<'a>(file: &Path, key: &str, text: &'a str) -> Result<(&'a str, &'a str), ScenarioError> {
    text.split_once('.')
        .filter(|(u, v)| !u.is_empty() && !v.is_empty())
        .ok_or_else(|| ScenarioError::at(file, key, format!("expected \"unit.name\", got \"{text}\"")))
}

fn type_name(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// How unit `name` is to be started: `None` in process, else its host and watchdog.
fn isolation(
    file: &Path,
    name: &str,
    u: &crate::scenario::UnitSpec,
) -> Result<Option<tailhook_interfaces::import::remote::Isolation>, ScenarioError> {
    use crate::scenario::IsolationKind;
    if let Some(t) = u.timeout_s {
        if !(t.is_finite() && t > 0.0) {
            return Err(ScenarioError::at(
                file,
                format!("units.{name}.timeout_s"),
                format!("{t}: expected a time > 0 s"),
            ));
        }
        if u.isolation != IsolationKind::Process {
            return Err(ScenarioError::at(
                file,
                format!("units.{name}.timeout_s"),
                "a per-call timeout needs the unit in its own process: add isolation = \"process\"",
            ));
        }
    }
    if u.isolation == IsolationKind::InProcess {
        return Ok(None);
    }
    let host = crate::plugins::unit_host().ok_or_else(|| {
        ScenarioError::at(
            file,
            format!("units.{name}.isolation"),
            format!(
                "the unit host {} was not found beside the tailhook binary (or set TAILHOOK_UNIT_HOST)",
                tailhook_interfaces::import::remote::HOST_NAME
            ),
        )
    })?;
    Ok(Some(tailhook_interfaces::import::remote::Isolation {
        host,
        timeout: u.timeout_s.map(std::time::Duration::from_secs_f64),
    }))
}

impl System {
    /// Loads every unit, checks every parameter, join, connection and input,
    /// instantiates the units and sets their parameters. Nothing is stepped.
    pub fn load(scenario: &Scenario, overrides: &[Override], verbosity: Verbosity) -> Result<Self, ScenarioError> {
        let file = scenario.file.as_path();
        let spec = &scenario.spec;
        for o in overrides {
            if !spec.units.contains_key(&o.unit) {
                return Err(ScenarioError::at(
                    file,
                    format!("--set {}.{}", o.unit, o.parameter),
                    format!(
                        "unknown unit \"{}\"; the scenario's units are {:?}",
                        o.unit,
                        spec.units.keys().collect::<Vec<_>>()
                    ),
                ));
            }
        }
        let mut units = Vec::with_capacity(spec.units.len());
        for (name, u) in &spec.units {
            let key = format!("units.{name}.plugin");
            let path = crate::plugins::resolve(&u.plugin, &scenario.base_dir)
                .map_err(|e| ScenarioError::at(file, &key, e.to_string()))?;
            let fmu = Fmu::open(&path).map_err(|e| ScenarioError::at(file, &key, e.to_string()))?;
            let instance = match isolation(file, name, u)? {
                None => fmu.instantiate(name, verbosity),
                Some(isolation) => fmu.instantiate_isolated(name, verbosity, &isolation),
            }
            .map_err(|e| ScenarioError::at(file, &key, format!("cannot instantiate: {e}")))?;
            let model = &fmu.model;
            let outputs: Vec<Signal> = model
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Output && v.base_type == BaseType::Real)
                .map(Signal::of)
                .collect();
            units.push(UnitHandle {
                name: name.clone(),
                plugin: u.plugin.clone(),
                can_interpolate: model.co_simulation.can_interpolate_inputs,
                output_vrs: outputs.iter().map(|s| s.vr).collect(),
                output_values: vec![0.0; outputs.len()],
                outputs,
                inputs: Vec::new(),
                input_vrs: Vec::new(),
                input_sources: Vec::new(),
                input_values: Vec::new(),
                input_derivatives: [Vec::new(), Vec::new()],
                derivative_orders: [Vec::new(), Vec::new()],
                steps: 0,
                busy: Duration::ZERO,
                fmu,
                instance,
            });
        }
        let mut sys = System { units, wires: Vec::new(), joins: Vec::new(), outgoing: Vec::new() };
        for (ui, (name, u)) in spec.units.iter().enumerate() {
            for (param, value) in &u.parameters {
                sys.set_parameter(ui, param, value, &format!("units.{name}.parameters.{param}"), scenario)?;
            }
            for o in overrides.iter().filter(|o| &o.unit == name) {
                sys.set_parameter(ui, &o.parameter, &o.value, &format!("--set {}.{}", o.unit, o.parameter), scenario)?;
            }
            for (input, value) in u.inputs.iter().filter(|(k, _)| !k.ends_with('*')) {
                let key = format!("units.{name}.inputs.{input}");
                let v = sys.real_variable(ui, input, Causality::Input, file, &key)?;
                sys.add_input(ui, v, InputSource::Fixed(*value), file, &key)?;
            }
        }
        for (i, j) in spec.joins.iter().enumerate() {
            sys.join(j.a.as_str(), j.b.as_str(), file, &format!("joins[{i}]"))?;
        }
        for (i, c) in spec.connections.iter().enumerate() {
            let key = format!("connections[{i}]");
            let (fu, fv) = split_unit(file, &format!("{key}.from"), &c.from)?;
            let (tu, tv) = split_unit(file, &format!("{key}.to"), &c.to)?;
            let from_unit = sys.unit_index(fu, file, &format!("{key}.from"))?;
            let to_unit = sys.unit_index(tu, file, &format!("{key}.to"))?;
            let out = sys.real_variable(from_unit, fv, Causality::Output, file, &format!("{key}.from"))?;
            let inp = sys.real_variable(to_unit, tv, Causality::Input, file, &format!("{key}.to"))?;
            if out.unit != inp.unit {
                return Err(ScenarioError::at(
                    file,
                    &key,
                    format!(
                        "unit mismatch: {} is in {} but {} is in {}",
                        c.from,
                        out.unit.as_deref().unwrap_or("(dimensionless)"),
                        c.to,
                        inp.unit.as_deref().unwrap_or("(dimensionless)")
                    ),
                ));
            }
            sys.wire(from_unit, &out, to_unit, inp, file, &key)?;
        }
        // `prefix*` fixes every input starting with `prefix` that nothing else
        // feeds (e.g. `"hook.*" = 0.0` leaves a hardpoint free of load); one
        // whose inputs are all fed (a variant that joins what its base left
        // free) fixes nothing; one that matches no input is a typo.
        for (ui, (name, u)) in spec.units.iter().enumerate() {
            for (pattern, value) in u.inputs.iter().filter(|(k, _)| k.ends_with('*')) {
                let key = format!("units.{name}.inputs.{pattern}");
                let prefix = &pattern[..pattern.len() - 1];
                let free: Vec<Signal> = sys.units[ui]
                    .fmu
                    .model
                    .variables
                    .iter()
                    .filter(|v| v.causality == Causality::Input && v.base_type == BaseType::Real)
                    .filter(|v| v.name.starts_with(prefix))
                    .filter(|v| !sys.units[ui].inputs.iter().any(|s| s.vr == v.value_reference))
                    .map(Signal::of)
                    .collect();
                let any = sys.units[ui]
                    .fmu
                    .model
                    .variables
                    .iter()
                    .any(|v| v.causality == Causality::Input && v.name.starts_with(prefix));
                if !any {
                    return Err(ScenarioError::at(
                        file,
                        &key,
                        format!("no input of `{name}` starts with \"{prefix}\""),
                    ));
                }
                for v in free {
                    sys.add_input(ui, v, InputSource::Fixed(*value), file, &key)?;
                }
            }
        }
        sys.check_all_inputs_connected(file)?;
        sys.outgoing = (0..sys.units.len())
            .map(|ui| (0..sys.wires.len()).filter(|&w| sys.wires[w].from_unit == ui).collect())
            .collect();
        for u in &mut sys.units {
            let n = u.inputs.len();
            u.input_values = vec![0.0; n];
            u.input_derivatives = [vec![0.0; n], vec![0.0; n]];
            u.derivative_orders = [vec![1; n], vec![2; n]];
        }
        Ok(sys)
    }

    fn unit_index(&self, name: &str, file: &Path, key: &str) -> Result<usize, ScenarioError> {
        self.units.iter().position(|u| u.name == name).ok_or_else(|| {
            ScenarioError::at(
                file,
                key,
                format!(
                    "unknown unit \"{name}\"; the scenario's units are {:?}",
                    self.units.iter().map(|u| &u.name).collect::<Vec<_>>()
                ),
            )
        })
    }

    fn real_variable(
        &self,
        ui: usize,
        name: &str,
        want: Causality,
        file: &Path,
        key: &str,
    ) -> Result<Signal, ScenarioError> {
        let u = &self.units[ui];
        let Some(v) = u.fmu.model.variable(name) else {
            let candidates: Vec<&str> =
                u.fmu.model.variables.iter().filter(|v| v.causality == want).map(|v| v.name.as_str()).collect();
            return Err(ScenarioError::at(
                file,
                key,
                format!(
                    "unit `{}` ({}) has no variable \"{name}\"; its {}s are: {}",
                    u.name,
                    u.plugin,
                    want,
                    candidates.join(", ")
                ),
            ));
        };
        if v.causality != want || v.base_type != BaseType::Real {
            return Err(ScenarioError::at(
                file,
                key,
                format!("`{}.{name}` is a {:?} {}, expected a Real {want}", u.name, v.base_type, v.causality),
            ));
        }
        Ok(Signal::of(v))
    }

    fn set_parameter(
        &mut self,
        ui: usize,
        name: &str,
        value: &toml::Value,
        key: &str,
        scenario: &Scenario,
    ) -> Result<(), ScenarioError> {
        let file = scenario.file.as_path();
        let u = &mut self.units[ui];
        let Some(v) = u.fmu.model.variable(name).cloned() else {
            let known: Vec<&str> = u
                .fmu
                .model
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Parameter)
                .map(|v| v.name.as_str())
                .collect();
            return Err(ScenarioError::at(
                file,
                key,
                format!(
                    "unit `{}` ({}) has no parameter \"{name}\"; its parameters are: {}",
                    u.name,
                    u.plugin,
                    known.join(", ")
                ),
            ));
        };
        if v.causality != Causality::Parameter {
            return Err(ScenarioError::at(
                file,
                key,
                format!(
                    "`{}.{name}` is an {}, not a parameter{}",
                    u.name,
                    v.causality,
                    if v.causality == Causality::Input {
                        "; connect it, or fix its value under [units.<name>.inputs]"
                    } else {
                        ""
                    }
                ),
            ));
        }
        let wrong = |expected: &str| {
            ScenarioError::at(
                file,
                key,
                format!("expected {expected} for {:?} parameter `{name}`, got {}", v.base_type, type_name(value)),
            )
        };
        let vr = [v.value_reference];
        let result = match (v.base_type, value) {
            (BaseType::Real, toml::Value::Float(x)) => u.instance.set_real(&vr, &[*x]),
            (BaseType::Real, toml::Value::Integer(i)) => u.instance.set_real(&vr, &[*i as f64]),
            (BaseType::Real, _) => {
                return Err(wrong(&format!("a number ({})", v.unit.as_deref().unwrap_or("dimensionless"))));
            }
            (BaseType::Integer, toml::Value::Integer(i)) => {
                let i = i32::try_from(*i).map_err(|_| wrong("an integer that fits 32 bits"))?;
                u.instance.set_integer(&vr, &[i])
            }
            (BaseType::Integer, _) => return Err(wrong("an integer")),
            (BaseType::Boolean, toml::Value::Boolean(b)) => u.instance.set_boolean(&vr, &[*b]),
            (BaseType::Boolean, _) => return Err(wrong("true or false")),
            (BaseType::String, toml::Value::String(s)) => {
                // `*_file` parameters are paths relative to the scenario's folder.
                let s = if name.ends_with("_file") && !s.is_empty() && Path::new(s).is_relative() {
                    scenario.base_dir.join(s).to_string_lossy().into_owned()
                } else {
                    s.clone()
                };
                u.instance.set_string(&vr, &[&s])
            }
            (BaseType::String, _) => return Err(wrong("a string")),
        };
        result.map_err(|e| ScenarioError::at(file, key, format!("unit `{}` refused the value: {e}", u.name)))
    }

    fn add_input(
        &mut self,
        ui: usize,
        v: Signal,
        source: InputSource,
        file: &Path,
        key: &str,
    ) -> Result<(), ScenarioError> {
        let u = &mut self.units[ui];
        if let Some(i) = u.inputs.iter().position(|s| s.vr == v.vr) {
            return Err(ScenarioError::at(
                file,
                key,
                format!(
                    "input `{}.{}` is already fed ({}); an input takes exactly one source",
                    u.name,
                    v.name,
                    match u.input_sources[i] {
                        InputSource::Wire(_) => "by a connection or join".to_string(),
                        InputSource::Fixed(x) => format!("fixed at {x}"),
                    }
                ),
            ));
        }
        u.input_vrs.push(v.vr);
        u.inputs.push(v);
        u.input_sources.push(source);
        Ok(())
    }

    fn wire(
        &mut self,
        from_unit: usize,
        out: &Signal,
        to_unit: usize,
        inp: Signal,
        file: &Path,
        key: &str,
    ) -> Result<usize, ScenarioError> {
        let from_output = self.units[from_unit].output_index(&out.name).expect("outputs come from the model");
        let w = self.wires.len();
        self.add_input(to_unit, inp, InputSource::Wire(w), file, key)?;
        let to_input = self.units[to_unit].inputs.len() - 1;
        self.wires.push(Wire { from_unit, from_output, to_unit, to_input });
        Ok(w)
    }

    /// Node components of `node` on unit `ui`: symbol -> variables (by element).
    fn node_components(&self, ui: usize, node: &str) -> Vec<(String, usize, ScalarVariable)> {
        self.units[ui]
            .fmu
            .model
            .variables
            .iter()
            .filter_map(|v| {
                let (n, sym, i) = nodes::parse_signal(&v.name)?;
                (n == node && v.base_type == BaseType::Real).then(|| (sym.to_string(), i, v.clone()))
            })
            .collect()
    }

    fn node_names(&self, ui: usize) -> Vec<String> {
        let mut names: Vec<String> = self.units[ui]
            .fmu
            .model
            .variables
            .iter()
            .filter_map(|v| nodes::parse_signal(&v.name).filter(|(_, s, _)| *s == "r").map(|(n, _, _)| n.to_string()))
            .collect();
        names.sort();
        names.dedup();
        names
    }

    fn join(&mut self, a: &str, b: &str, file: &Path, key: &str) -> Result<(), ScenarioError> {
        let (ua, na) = split_unit(file, &format!("{key}.a"), a)?;
        let (ub, nb) = split_unit(file, &format!("{key}.b"), b)?;
        let ia = self.unit_index(ua, file, &format!("{key}.a"))?;
        let ib = self.unit_index(ub, file, &format!("{key}.b"))?;
        let ca = self.node_components(ia, na);
        let cb = self.node_components(ib, nb);
        for (c, u, n, side) in [(&ca, ia, na, "a"), (&cb, ib, nb, "b")] {
            if c.is_empty() {
                return Err(ScenarioError::at(
                    file,
                    format!("{key}.{side}"),
                    format!(
                        "unknown port: unit `{}` ({}) has no node \"{n}\"; its nodes are: {}",
                        self.units[u].name,
                        self.units[u].plugin,
                        self.node_names(u).join(", ")
                    ),
                ));
            }
        }
        let owns = |c: &[(String, usize, ScalarVariable)]| {
            c.iter().any(|(s, _, v)| s == "r" && v.causality == Causality::Output)
        };
        let (owner, on, oc, other, xn, xc) = match (owns(&ca), owns(&cb)) {
            (true, false) => (ia, na, ca, ib, nb, cb),
            (false, true) => (ib, nb, cb, ia, na, ca),
            (true, true) => {
                return Err(ScenarioError::at(
                    file,
                    key,
                    format!(
                        "mismatched nodes: both {a} and {b} output their node's kinematics; one side must own the motion and the other compute the load"
                    ),
                ));
            }
            (false, false) => {
                return Err(ScenarioError::at(
                    file,
                    key,
                    format!("mismatched nodes: neither {a} nor {b} outputs its node's kinematics (r, q, v, w)"),
                ));
            }
        };
        let find = |c: &[(String, usize, ScalarVariable)], sym: &str, i: usize| {
            c.iter().find(|(s, j, _)| s == sym && *j == i).map(|(_, _, v)| v.clone())
        };
        let mut wires = Vec::new();
        let mut pairs: Vec<(usize, ScalarVariable, usize, ScalarVariable)> = Vec::new();
        let owner_label = format!("{}.{}", self.units[owner].name, on);
        let other_label = format!("{}.{}", self.units[other].name, xn);
        for comp in nodes::KINEMATICS.iter().chain(&nodes::LOAD) {
            let from_owner = nodes::KINEMATICS.iter().any(|k| k.symbol == comp.symbol);
            let (src_u, src_c, src_l, dst_u, dst_c, dst_l) = if from_owner {
                (owner, &oc, &owner_label, other, &xc, &other_label)
            } else {
                (other, &xc, &other_label, owner, &oc, &owner_label)
            };
            for i in 0..comp.size {
                let name = |l: &str| format!("{l}.{}[{}]", comp.symbol, i + 1);
                let src = find(src_c, comp.symbol, i).filter(|v| v.causality == Causality::Output);
                let dst = find(dst_c, comp.symbol, i).filter(|v| v.causality == Causality::Input);
                let (Some(src), Some(dst)) = (src, dst) else {
                    return Err(ScenarioError::at(
                        file,
                        key,
                        format!(
                            "mismatched nodes: {} needs output {} feeding input {} ({})",
                            comp.meaning,
                            name(src_l),
                            name(dst_l),
                            if from_owner { "kinematics" } else { "load" }
                        ),
                    ));
                };
                if src.unit != dst.unit {
                    return Err(ScenarioError::at(
                        file,
                        key,
                        format!(
                            "unit mismatch: {} is in {:?}, {} in {:?}",
                            name(src_l),
                            src.unit,
                            name(dst_l),
                            dst.unit
                        ),
                    ));
                }
                pairs.push((src_u, src, dst_u, dst));
            }
        }
        // Extra components both sides declare (e.g. a contact point) are wired
        // too, output to input, each side's list walked with its own unit (the
        // two nodes may share the name, so a variable's name alone does not
        // tell its side).
        let sides = [(owner, &oc, other, &xc), (other, &xc, owner, &oc)];
        for (src_u, src_c, dst_u, dst_c) in sides {
            for (sym, i, v) in src_c.iter() {
                let standard = nodes::KINEMATICS.iter().chain(&nodes::LOAD).any(|c| c.symbol == sym);
                if standard || v.causality != Causality::Output {
                    continue;
                }
                if let Some(dst) = find(dst_c, sym, *i).filter(|d| d.causality == Causality::Input && d.unit == v.unit)
                {
                    pairs.push((src_u, v.clone(), dst_u, dst));
                }
            }
        }
        for (src_u, src, dst_u, dst) in pairs {
            wires.push(self.wire(src_u, &Signal::of(&src), dst_u, Signal::of(&dst), file, key)?);
        }
        self.joins.push(JoinInfo {
            a: a.to_string(),
            b: b.to_string(),
            owner,
            owner_node: on.to_string(),
            other,
            other_node: xn.to_string(),
            wires,
        });
        Ok(())
    }

    fn check_all_inputs_connected(&self, file: &Path) -> Result<(), ScenarioError> {
        for u in &self.units {
            for v in &u.fmu.model.variables {
                if v.causality == Causality::Input
                    && v.base_type == BaseType::Real
                    && !u.inputs.iter().any(|s| s.vr == v.value_reference)
                {
                    return Err(ScenarioError::at(
                        file,
                        format!("units.{}", u.name),
                        format!(
                            "unconnected input `{}.{}`: connect it ([[connections]] or [[joins]]) or fix its value in [units.{}.inputs]",
                            u.name, v.name, u.name
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Units ordered so that each comes after the units whose outputs it
    /// reads through a direct-feedthrough output; ties keep the scenario's
    /// order, and units caught in a feedthrough loop keep it too.
    pub fn derived_order(&self) -> Vec<usize> {
        let n = self.units.len();
        let mut before = vec![Vec::<usize>::new(); n];
        for w in &self.wires {
            let consumer = &self.units[w.to_unit];
            let input = &consumer.inputs[w.to_input].name;
            let feeds_through =
                consumer.outputs.iter().any(|o| consumer.fmu.model.direct_inputs_of(&o.name).contains(&input.as_str()));
            if feeds_through && w.from_unit != w.to_unit && !before[w.to_unit].contains(&w.from_unit) {
                before[w.to_unit].push(w.from_unit);
            }
        }
        topological(n, &before)
    }

    /// Units ordered for initialization: a unit whose initial outputs depend
    /// directly on its inputs comes after the units feeding those inputs (the
    /// feedthrough order), so a join's load side sees the motion it starts from.
    fn initialization_order(&self) -> Vec<usize> {
        self.derived_order()
    }

    /// Sets up the experiment and initializes every unit in dependency order,
    /// passing each the outputs of the units initialized before it. Parameter
    /// errors a unit raises here are reported with its name.
    pub fn initialize(&mut self, clock: &Clock) -> Result<(), UnitFailure> {
        let t0 = Clock::seconds(clock.start);
        let t1 = Clock::seconds(clock.stop);
        let fail = |u: &UnitHandle, m: String| UnitFailure { unit: u.name.clone(), time: t0, message: m };
        for u in &mut self.units {
            u.instance.setup_experiment(None, t0, Some(t1)).map_err(|e| UnitFailure {
                unit: u.name.clone(),
                time: t0,
                message: e.to_string(),
            })?;
            if let Err(e) = u.instance.enter_initialization_mode() {
                return Err(fail(u, e.to_string()));
            }
        }
        let mut ready = vec![false; self.units.len()];
        for ui in self.initialization_order() {
            self.gather_inputs(ui, Some(&ready));
            let u = &mut self.units[ui];
            if !u.input_vrs.is_empty() {
                if let Err(e) = u.instance.set_real(&u.input_vrs, &u.input_values) {
                    return Err(fail(u, e.to_string()));
                }
            }
            if let Err(e) = u.instance.exit_initialization_mode() {
                return Err(fail(u, e.to_string()));
            }
            if let Err(e) = u.read_outputs() {
                return Err(fail(u, e));
            }
            ready[ui] = true;
        }
        Ok(())
    }

    /// Copies the current source values into unit `ui`'s input buffer (values
    /// only). With `ready`, sources not yet initialized are skipped.
    pub fn gather_inputs(&mut self, ui: usize, ready: Option<&[bool]>) {
        for k in 0..self.units[ui].inputs.len() {
            let value = match self.units[ui].input_sources[k] {
                InputSource::Fixed(x) => Some(x),
                InputSource::Wire(w) => {
                    let wire = self.wires[w];
                    let ok = ready.is_none_or(|r| r[wire.from_unit]);
                    ok.then(|| self.units[wire.from_unit].output_values[wire.from_output])
                }
            };
            if let Some(x) = value {
                self.units[ui].input_values[k] = x;
            } else {
                // Not yet known: the input keeps its start value.
                let vr = self.units[ui].input_vrs[k];
                let start = self.units[ui]
                    .fmu
                    .model
                    .variables
                    .iter()
                    .find(|v| v.base_type == BaseType::Real && v.value_reference == vr)
                    .and_then(|v| match v.start {
                        Some(tailhook_interfaces::model_description::StartValue::Real(x)) => Some(x),
                        _ => None,
                    })
                    .unwrap_or(0.0);
                self.units[ui].input_values[k] = start;
            }
        }
    }

    /// Whether every unit can save and restore its state.
    pub fn can_roll_back(&self) -> bool {
        self.units.iter().all(|u| u.fmu.model.co_simulation.can_get_and_set_fmu_state)
    }

    /// Units that cannot roll back (for the message that refuses a rollback algorithm).
    pub fn units_without_rollback(&self) -> Vec<String> {
        self.units
            .iter()
            .filter(|u| !u.fmu.model.co_simulation.can_get_and_set_fmu_state)
            .map(|u| format!("{} ({})", u.name, u.plugin))
            .collect()
    }

    /// Saves every unit's state into `states` (reusing its allocations).
    pub fn save_states(&mut self, states: &mut Vec<FmuState>, t: f64) -> Result<(), UnitFailure> {
        let fail = |u: &UnitHandle, e: tailhook_interfaces::import::FmiError| UnitFailure {
            unit: u.name.clone(),
            time: t,
            message: e.to_string(),
        };
        if states.len() == self.units.len() {
            for (u, s) in self.units.iter_mut().zip(states.iter_mut()) {
                u.instance.update_state(s).map_err(|e| fail(u, e))?;
            }
        } else {
            states.clear();
            for u in &mut self.units {
                let s = u.instance.get_state().map_err(|e| fail(u, e))?;
                states.push(s);
            }
        }
        Ok(())
    }

    /// Restores every unit to `states` (taken at `t`) and re-reads the outputs.
    pub fn restore_states(&mut self, states: &[FmuState], t: f64) -> Result<(), UnitFailure> {
        for (u, s) in self.units.iter_mut().zip(states) {
            u.instance.set_state(s).map_err(|e| UnitFailure {
                unit: u.name.clone(),
                time: t,
                message: e.to_string(),
            })?;
            u.read_outputs().map_err(|m| UnitFailure { unit: u.name.clone(), time: t, message: m })?;
        }
        Ok(())
    }

    /// Checks that each unit's rollback can be trusted before relying on it:
    /// save, step `h`, restore, step again: the outputs must be bit-identical,
    /// and after a last restore the outputs are those of `t` again.
    pub fn verify_rollback(&mut self, t: f64, h: f64) -> Result<(), UnitFailure> {
        for u in &mut self.units {
            let name = u.name.clone();
            let fail = |m: String| UnitFailure { unit: name.clone(), time: t, message: m };
            let before = u.output_values.clone();
            let state = u.instance.get_state().map_err(|e| fail(e.to_string()))?;
            let mut first = vec![0.0; u.output_vrs.len()];
            let mut second = first.clone();
            u.instance.do_step(t, h, false).map_err(|e| fail(format!("rollback check: {e}")))?;
            u.instance.get_real(&u.output_vrs, &mut first).map_err(|e| fail(e.to_string()))?;
            u.instance.set_state(&state).map_err(|e| fail(format!("rollback check: {e}")))?;
            u.instance.do_step(t, h, false).map_err(|e| fail(format!("rollback check: {e}")))?;
            u.instance.get_real(&u.output_vrs, &mut second).map_err(|e| fail(e.to_string()))?;
            u.instance.set_state(&state).map_err(|e| fail(format!("rollback check: {e}")))?;
            u.read_outputs().map_err(fail)?;
            let differs = |a: &[f64], b: &[f64]| a.iter().zip(b).position(|(x, y)| x.to_bits() != y.to_bits());
            if let Some(i) = differs(&first, &second) {
                return Err(fail(format!(
                    "claims canGetAndSetFMUstate, but a step retaken from a restored state differs: output `{}` {} then {}",
                    u.outputs[i].name, first[i], second[i]
                )));
            }
            if let Some(i) = differs(&before, &u.output_values) {
                return Err(fail(format!(
                    "claims canGetAndSetFMUstate, but restoring does not restore output `{}` ({} then {})",
                    u.outputs[i].name, before[i], u.output_values[i]
                )));
            }
        }
        Ok(())
    }

    /// A direct-feedthrough loop between units, if there is one, as the
    /// chain of variables around it (`a.y -> b.u -> b.y -> a.u -> a.y`).
    pub fn feedthrough_loop(&self) -> Option<String> {
        // Nodes: (unit, output index). Edge o -> o' when o feeds an input of
        // unit u' on which output o' of u' depends directly.
        let node_id: Vec<(usize, usize)> =
            self.units.iter().enumerate().flat_map(|(ui, u)| (0..u.outputs.len()).map(move |o| (ui, o))).collect();
        let index = |ui: usize, o: usize| node_id.iter().position(|&n| n == (ui, o)).expect("node exists");
        let mut next: Vec<Vec<(usize, String)>> = vec![Vec::new(); node_id.len()];
        for w in &self.wires {
            let consumer = &self.units[w.to_unit];
            let input = consumer.inputs[w.to_input].name.as_str();
            for (o, out) in consumer.outputs.iter().enumerate() {
                if consumer.fmu.model.direct_inputs_of(&out.name).contains(&input) {
                    next[index(w.from_unit, w.from_output)]
                        .push((index(w.to_unit, o), format!("{}.{}", consumer.name, input)));
                }
            }
        }
        // Depth-first search for a back edge, keeping the path.
        let n = node_id.len();
        let mut colour = vec![0u8; n];
        let name = |i: usize| {
            let (ui, o) = node_id[i];
            format!("{}.{}", self.units[ui].name, self.units[ui].outputs[o].name)
        };
        fn visit(
            i: usize,
            next: &[Vec<(usize, String)>],
            colour: &mut [u8],
            path: &mut Vec<(usize, String)>,
        ) -> Option<Vec<(usize, String)>> {
            colour[i] = 1;
            for (j, via) in &next[i] {
                path.push((*j, via.clone()));
                if colour[*j] == 1 {
                    let start = path.iter().position(|(k, _)| k == j).unwrap_or(0);
                    return Some(path[start..].to_vec());
                }
                if colour[*j] == 0 {
                    if let Some(c) = visit(*j, next, colour, path) {
                        return Some(c);
                    }
                }
                path.pop();
            }
            colour[i] = 2;
            None
        }
        for s in 0..n {
            if colour[s] == 0 {
                let mut path = vec![(s, String::new())];
                if let Some(cycle) = visit(s, &next, &mut colour, &mut path) {
                    let mut text = name(cycle.last().map_or(s, |c| c.0));
                    for (j, via) in &cycle[1..] {
                        text.push_str(&format!(" -> {via} -> {}", name(*j)));
                    }
                    return Some(text);
                }
            }
        }
        None
    }

    /// `unit.variable` of an output, as (unit index, output index).
    pub fn find_output(&self, path: &str) -> Option<(usize, usize)> {
        let (u, v) = path.split_once('.')?;
        let ui = self.units.iter().position(|x| x.name == u)?;
        Some((ui, self.units[ui].output_index(v)?))
    }
}

/// Kahn's algorithm with ties broken by index; what is left in a cycle is
/// appended in index order.
fn topological(n: usize, before: &[Vec<usize>]) -> Vec<usize> {
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n).find(|&i| !done[i] && before[i].iter().all(|&j| done[j]));
        match next {
            Some(i) => {
                done[i] = true;
                order.push(i);
            }
            None => {
                let i = (0..n).find(|&i| !done[i]).expect("some unit is not done");
                done[i] = true;
                order.push(i);
            }
        }
    }
    order
}
