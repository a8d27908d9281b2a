//! The energy ledger per unit (docs/design.md section 6): for every unit the
//! scenario lists under `[ledger.UNIT]`, the change of its kinetic,
//! potential and strain energy and of what it dissipated, from the energy
//! outputs it reports, beside the work done on it through its ports (from
//! the master's energy audit) and by sources outside the system (thrust,
//! aerodynamics). Its residual,
//!
//! port work + external work - (delta kinetic + delta potential + delta strain + delta dissipated),
//!
//! is the unit's own bookkeeping error (or a term it does not report); the
//! sum of the port work over all units is the energy the coupling created.
//! The master knows no unit's physics: the scenario names the outputs.

use crate::audit::EnergyAudit;
use crate::scenario::{LedgerSpec, Scenario, ScenarioError};
use crate::system::System;
use serde_json::{Map, Value, json};

/// The ledger's categories, in the order of [`LedgerSpec`]'s lists.
const CATEGORIES: [&str; 5] = ["kinetic", "potential", "strain", "dissipated", "external_work"];

struct UnitLedger {
    name: String,
    unit: usize,
    /// Output indices summed into each category.
    outputs: [Vec<usize>; 5],
    /// Each category's sum at the start, J.
    start: [f64; 5],
}

pub struct Ledger {
    units: Vec<UnitLedger>,
}

impl Ledger {
    pub fn new(scenario: &Scenario, sys: &System) -> Result<Self, ScenarioError> {
        let mut units = Vec::new();
        for (name, spec) in &scenario.spec.ledger {
            let err = |k: &str, m: String| ScenarioError::at(&scenario.file, format!("ledger.{name}.{k}"), m);
            let unit = sys.units.iter().position(|u| &u.name == name).ok_or_else(|| {
                let known: Vec<&str> = sys.units.iter().map(|u| u.name.as_str()).collect();
                ScenarioError::at(
                    &scenario.file,
                    format!("ledger.{name}"),
                    format!("unknown unit; the scenario's units are {known:?}"),
                )
            })?;
            let lists = category_lists(spec);
            let mut outputs: [Vec<usize>; 5] = Default::default();
            for (k, list) in lists.iter().enumerate() {
                for o in *list {
                    let i = sys.units[unit]
                        .output_index(o)
                        .ok_or_else(|| err(CATEGORIES[k], format!("`{o}` is not an output of `{name}`")))?;
                    outputs[k].push(i);
                }
            }
            units.push(UnitLedger { name: name.clone(), unit, outputs, start: [0.0; 5] });
        }
        Ok(Self { units })
    }

    pub fn is_empty(&self) -> bool {
        self.units.is_empty()
    }

    /// Takes the starting values (after initialization).
    pub fn start(&mut self, sys: &System) {
        for u in &mut self.units {
            u.start = sums(u, sys);
        }
    }

    /// The ledger table for summary.json: per unit every category's change,
    /// its port work and residual; totals; and `closure`, the units'
    /// summed residual and the coupling's error (both in magnitude, so an
    /// upper bound of the system's imbalance) over `scale_j`, the units'
    /// initial kinetic energy plus the external work: the energy the run
    /// has to account for.
    pub fn to_json(&self, sys: &System, audit: &EnergyAudit) -> Value {
        let port = audit.port_work_by_unit(sys.units.len());
        let mut per = Map::new();
        let (mut residual_total, mut scale) = (0.0, 0.0);
        for u in &self.units {
            let end = sums(u, sys);
            let change: Vec<f64> = (0..5).map(|k| end[k] - u.start[k]).collect();
            let residual = port[u.unit] + change[4] - change[0] - change[1] - change[2] - change[3];
            residual_total += residual;
            scale += u.start[0].abs() + change[4].abs();
            let mut row = Map::new();
            row.insert("port_work_j".into(), json!(port[u.unit]));
            for (k, c) in CATEGORIES.iter().enumerate() {
                row.insert(format!("{c}_change_j"), json!(change[k]));
            }
            row.insert("residual_j".into(), json!(residual));
            per.insert(u.name.clone(), Value::Object(row));
        }
        let coupling = audit.total_error();
        json!({
            "units": per,
            "coupling_energy_error_j": coupling,
            "residual_total_j": residual_total,
            "scale_j": scale,
            "closure": (residual_total.abs() + coupling.abs()) / scale.max(f64::MIN_POSITIVE),
        })
    }
}

fn category_lists(spec: &LedgerSpec) -> [&Vec<String>; 5] {
    [&spec.kinetic, &spec.potential, &spec.strain, &spec.dissipated, &spec.external_work]
}

fn sums(u: &UnitLedger, sys: &System) -> [f64; 5] {
    let values = &sys.units[u.unit].output_values;
    std::array::from_fn(|k| u.outputs[k].iter().map(|&i| values[i]).sum())
}
