//! A unit's variable table: the one list from which its modelDescription.xml,
//! its value store and its port handles all come, so they cannot drift apart.

use crate::model_description::{
    BaseType, Causality, CoSimulation, DefaultExperiment, EnumerationType, Initial, ModelDescription, ScalarVariable,
    StartValue, Unknown, Variability, known_unit,
};
use crate::nodes::{self, NodeLoad, NodeMotion};
use serde::{Deserialize, Serialize};

/// Handle of a Real variable: its value reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RealRef(pub u32);
/// Handle of an Integer variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct IntegerRef(pub u32);
/// Handle of a Boolean variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct BooleanRef(pub u32);
/// Handle of a String variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct StringRef(pub u32);

/// Every variable's current value, indexed by value reference per base type.
#[derive(Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Vec<String>,
}

/// By hand for `clone_from`, which reuses the lists (a saved FMU state is
/// overwritten every step by the iterative master); the derived one
/// would allocate them anew.
impl Clone for Values {
    fn clone(&self) -> Self {
        Self {
            reals: self.reals.clone(),
            integers: self.integers.clone(),
            booleans: self.booleans.clone(),
            strings: self.strings.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.reals.clone_from(&source.reals);
        self.integers.clone_from(&source.integers);
        self.booleans.clone_from(&source.booleans);
        self.strings.clone_from(&source.strings);
    }
}

impl Values {
    #[inline]
    pub fn real(&self, r: RealRef) -> f64 {
        self.reals[r.0 as usize]
    }
    #[inline]
    pub fn set_real(&mut self, r: RealRef, x: f64) {
        self.reals[r.0 as usize] = x;
    }
    pub fn integer(&self, r: IntegerRef) -> i32 {
        self.integers[r.0 as usize]
    }
    pub fn set_integer(&mut self, r: IntegerRef, x: i32) {
        self.integers[r.0 as usize] = x;
    }
    pub fn boolean(&self, r: BooleanRef) -> bool {
        self.booleans[r.0 as usize]
    }
    pub fn set_boolean(&mut self, r: BooleanRef, x: bool) {
        self.booleans[r.0 as usize] = x;
    }
    pub fn string(&self, r: StringRef) -> &str {
        &self.strings[r.0 as usize]
    }
    pub fn set_string(&mut self, r: StringRef, x: String) {
        self.strings[r.0 as usize] = x;
    }
    /// Three consecutive reals (a vector port such as `<node>.r[1..3]`).
    pub fn vec3(&self, r: &[RealRef; 3]) -> [f64; 3] {
        [self.real(r[0]), self.real(r[1]), self.real(r[2])]
    }
    pub fn set_vec3(&mut self, r: &[RealRef; 3], x: [f64; 3]) {
        for i in 0..3 {
            self.set_real(r[i], x[i]);
        }
    }
}

/// The builder a unit fills in [`crate::Unit::declare`].
///
/// Value references are handed out in declaration order, per base type.
/// Outputs have no direct feedthrough unless [`VariableTable::feedthrough`]
/// says so; that is what tells a master which couplings form algebraic loops.
#[derive(Debug, Clone, Default)]
pub struct VariableTable {
    variables: Vec<ScalarVariable>,
    /// (output index in `variables`, input indices it depends on directly)
    feedthrough: Vec<(usize, Vec<usize>)>,
    counts: [u32; 4],
    /// The Enumeration types the variables declare.
    types: Vec<EnumerationType>,
}

fn unit_of(unit: &str) -> Option<String> {
    (!unit.is_empty()).then(|| unit.to_string())
}

fn description_of(description: &str) -> Option<String> {
    (!description.is_empty()).then(|| description.to_string())
}

impl VariableTable {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn variables(&self) -> &[ScalarVariable] {
        &self.variables
    }

    /// Adds a variable (its value reference is assigned here) and returns
    /// the value reference. The unit string must be in the SI list.
    fn push(&mut self, mut v: ScalarVariable) -> u32 {
        assert!(!self.variables.iter().any(|x| x.name == v.name), "variable table: \"{}\" is declared twice", v.name);
        if let Some(u) = &v.unit {
            assert!(
                known_unit(u).is_some(),
                "variable table: \"{}\" has unit \"{u}\", which is not in the SI unit list",
                v.name
            );
        }
        let slot = &mut self.counts[v.base_type as usize];
        v.value_reference = *slot;
        *slot += 1;
        let vr = v.value_reference;
        self.variables.push(v);
        vr
    }

    /// A fixed Real parameter (set before initialization, never after).
    pub fn parameter(&mut self, name: &str, start: f64, unit: &str, description: &str) -> RealRef {
        RealRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            base_type: BaseType::Real,
            unit: unit_of(unit),
            start: Some(StartValue::Real(start)),
            enumeration: None,
        }))
    }

    /// A fixed Integer parameter.
    pub fn integer_parameter(&mut self, name: &str, start: i32, description: &str) -> IntegerRef {
        IntegerRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            base_type: BaseType::Integer,
            unit: None,
            start: Some(StartValue::Integer(start)),
            enumeration: None,
        }))
    }

    /// A fixed Boolean parameter.
    pub fn boolean_parameter(&mut self, name: &str, start: bool, description: &str) -> BooleanRef {
        BooleanRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            base_type: BaseType::Boolean,
            unit: None,
            start: Some(StartValue::Boolean(start)),
            enumeration: None,
        }))
    }

    /// A fixed String parameter (a file path, a mode name).
    pub fn string_parameter(&mut self, name: &str, start: &str, description: &str) -> StringRef {
        StringRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            base_type: BaseType::String,
            unit: None,
            start: Some(StartValue::String(start.to_string())),
            enumeration: None,
        }))
    }

    /// A continuous Real input with the value it holds until a master sets it.
    pub fn input(&mut self, name: &str, start: f64, unit: &str, description: &str) -> RealRef {
        RealRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            base_type: BaseType::Real,
            unit: unit_of(unit),
            start: Some(StartValue::Real(start)),
            enumeration: None,
        }))
    }

    /// A continuous Real output, computed at initialization and after each step.
    pub fn output(&mut self, name: &str, unit: &str, description: &str) -> RealRef {
        RealRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            base_type: BaseType::Real,
            unit: unit_of(unit),
            start: None,
            enumeration: None,
        }))
    }

    /// A discrete Enumeration output of type `ty` (declared once in the
    /// modelDescription's TypeDefinitions, however many outputs use it),
    /// set with [`Values::set_integer`] to an item's value.
    pub fn enumeration_output(&mut self, name: &str, ty: &EnumerationType, description: &str) -> IntegerRef {
        match self.types.iter().find(|t| t.name == ty.name) {
            Some(known) => assert_eq!(known, ty, "variable table: two Enumerations named \"{}\"", ty.name),
            None => self.types.push(ty.clone()),
        }
        IntegerRef(self.push(ScalarVariable {
            name: name.to_string(),
            value_reference: 0,
            description: description_of(description),
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            base_type: BaseType::Integer,
            unit: None,
            start: None,
            enumeration: Some(ty.name.clone()),
        }))
    }

    /// Declares that `output` depends directly (without delay) on `inputs`.
    pub fn feedthrough(&mut self, output: RealRef, inputs: &[RealRef]) {
        let index_of = |r: RealRef, want: Causality| {
            self.variables
                .iter()
                .position(|v| v.base_type == BaseType::Real && v.value_reference == r.0 && v.causality == want)
                .unwrap_or_else(|| panic!("variable table: feedthrough names Real {} that is not a {want:?}", r.0))
        };
        let out = index_of(output, Causality::Output);
        let ins = inputs.iter().map(|&r| index_of(r, Causality::Input)).collect();
        self.feedthrough.push((out, ins));
    }

    /// The side of an interface node that owns the motion: outputs the node's
    /// kinematics (`r`, `q`, `v`, `w` in the deck frame) and takes its load
    /// (`f`, `m`). The kinematics start at rest at the origin with identity attitude.
    pub fn node_motion(&mut self, node: &str, description: &str) -> NodeMotion {
        let mut out = |c: &nodes::Component, i: usize| {
            self.output(&nodes::signal(node, c.symbol, i), c.unit, &format!("{description}: {}", c.meaning))
        };
        let r = [0, 1, 2].map(|i| out(&nodes::POSITION, i));
        let q = [0, 1, 2, 3].map(|i| out(&nodes::ORIENTATION, i));
        let v = [0, 1, 2].map(|i| out(&nodes::VELOCITY, i));
        let w = [0, 1, 2].map(|i| out(&nodes::ANGULAR_VELOCITY, i));
        let mut inp = |c: &nodes::Component, i: usize| {
            self.input(&nodes::signal(node, c.symbol, i), 0.0, c.unit, &format!("{description}: {}", c.meaning))
        };
        let f = [0, 1, 2].map(|i| inp(&nodes::FORCE, i));
        let m = [0, 1, 2].map(|i| inp(&nodes::MOMENT, i));
        NodeMotion { r, q, v, w, f, m }
    }

    /// The side of an interface node that computes the load: takes the node's
    /// kinematics and outputs the force and moment acting on the motion's owner.
    /// The load depends directly on the kinematics (declared as feedthrough).
    pub fn node_load(&mut self, node: &str, description: &str) -> NodeLoad {
        let mut inp = |c: &nodes::Component, i: usize| {
            let start = if c.symbol == "q" && i == 0 { 1.0 } else { 0.0 };
            self.input(&nodes::signal(node, c.symbol, i), start, c.unit, &format!("{description}: {}", c.meaning))
        };
        let r = [0, 1, 2].map(|i| inp(&nodes::POSITION, i));
        let q = [0, 1, 2, 3].map(|i| inp(&nodes::ORIENTATION, i));
        let v = [0, 1, 2].map(|i| inp(&nodes::VELOCITY, i));
        let w = [0, 1, 2].map(|i| inp(&nodes::ANGULAR_VELOCITY, i));
        let mut out = |c: &nodes::Component, i: usize| {
            self.output(&nodes::signal(node, c.symbol, i), c.unit, &format!("{description}: {}", c.meaning))
        };
        let f = [0, 1, 2].map(|i| out(&nodes::FORCE, i));
        let m = [0, 1, 2].map(|i| out(&nodes::MOMENT, i));
        let node = NodeLoad { r, q, v, w, f, m };
        let kinematics = node.kinematics();
        for o in node.f.iter().chain(&node.m) {
            self.feedthrough(*o, &kinematics);
        }
        node
    }

    /// Declares that the motion a unit outputs at `to` follows directly from
    /// the motion it receives at `from` (a strut's axle from its attach point,
    /// a rigid hook's head from its pivot), so the master orders it after the
    /// unit that owns `from`.
    pub fn kinematics_feedthrough(&mut self, from: &NodeLoad, to: &NodeMotion) {
        let inputs = from.kinematics();
        for o in to.kinematics() {
            self.feedthrough(o, &inputs);
        }
    }

    /// The start values, laid out as the unit's value store.
    pub fn start_values(&self) -> Values {
        let mut v = Values {
            reals: vec![0.0; self.counts[BaseType::Real as usize] as usize],
            integers: vec![0; self.counts[BaseType::Integer as usize] as usize],
            booleans: vec![false; self.counts[BaseType::Boolean as usize] as usize],
            strings: vec![String::new(); self.counts[BaseType::String as usize] as usize],
        };
        for var in &self.variables {
            let i = var.value_reference as usize;
            match &var.start {
                Some(StartValue::Real(x)) => v.reals[i] = *x,
                Some(StartValue::Integer(x)) => v.integers[i] = *x,
                Some(StartValue::Boolean(x)) => v.booleans[i] = *x,
                Some(StartValue::String(x)) => v.strings[i] = x.clone(),
                None => {}
            }
        }
        v
    }

    /// The modelDescription this table stands for (the GUID is left empty:
    /// the export layer derives it from the rest).
    pub fn model_description(&self, info: &crate::UnitInfo) -> ModelDescription {
        let mut units: Vec<String> = self.variables.iter().filter_map(|v| v.unit.clone()).collect();
        units.sort();
        units.dedup();
        let outputs: Vec<Unknown> = self
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| {
                let mut deps: Vec<usize> = self
                    .feedthrough
                    .iter()
                    .filter(|(o, _)| *o == i)
                    .flat_map(|(_, ins)| ins.iter().map(|j| j + 1))
                    .collect();
                deps.sort_unstable();
                deps.dedup();
                Unknown { index: i + 1, dependencies: Some(deps) }
            })
            .collect();
        // Outputs are `initial="calculated"`, so each is an initial unknown; at
        // initialization it may depend on any parameter or input start value.
        let initial_unknowns = outputs.iter().map(|u| Unknown { index: u.index, dependencies: None }).collect();
        ModelDescription {
            type_definitions: self.types.clone(),
            fmi_version: "2.0".into(),
            model_name: info.name.to_string(),
            guid: String::new(),
            description: Some(info.description.to_string()),
            generation_tool: Some(format!("tailhook {}", env!("CARGO_PKG_VERSION"))),
            variable_naming_convention: Some("structured".into()),
            co_simulation: CoSimulation {
                model_identifier: info.model_identifier.to_string(),
                needs_execution_tool: false,
                can_handle_variable_communication_step_size: true,
                can_interpolate_inputs: info.can_interpolate_inputs,
                max_output_derivative_order: info.max_output_derivative_order,
                can_run_asynchronuously: false,
                can_be_instantiated_only_once_per_process: false,
                can_not_use_memory_management_functions: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                provides_directional_derivative: false,
            },
            unit_definitions: units.iter().filter_map(|u| known_unit(u)).collect(),
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(info.default_stop_time),
                tolerance: None,
                step_size: Some(info.default_step_size),
            }),
            variables: self.variables.clone(),
            outputs,
            initial_unknowns,
        }
    }
}
