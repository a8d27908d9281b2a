//! Interface energy audit: at every force/velocity pair that crosses a unit
//! boundary, the work each side sees is integrated over every accepted macro
//! step, with the values that side actually used:
//!
//! - the motion's owner: the force it was given (the input polynomial the
//!   master set) times the velocity it produced (its output samples);
//! - the other side: the force it produced (its output samples) times the
//!   velocity it was given (its input polynomial).
//!
//! In a monolithic model the two are equal; their difference is the energy
//! the coupling itself created (positive) or destroyed (negative). Outputs are
//! interpolated over the step by the quadratic through their last three
//! samples, inputs are the polynomials passed, and the products are integrated
//! with 3-point Gauss-Legendre quadrature (exact for these degree-4 products),
//! so the audit's own error is O(h^3) globally, below the couplings it measures.
//!
//! Joins are audited without being listed (f.v and m.w, three components
//! each); a scenario adds plain connections with `[[audits]]`.

use crate::algorithm::History;
use crate::scenario::{Scenario, ScenarioError};
use crate::system::{InputSource, System};
use serde_json::{Map, Value, json};

struct Pair {
    owner: usize,
    /// Index into the owner's inputs of the force it receives.
    owner_force: usize,
    /// Index into the owner's outputs of its velocity.
    owner_velocity: usize,
    other: usize,
    other_force: usize,
    other_velocity: usize,
    velocity_samples: History,
    force_samples: History,
    group: usize,
    /// Work done so far on the owner (as it saw it) and on the other side
    /// (minus the work of the force it produced on the velocity it was
    /// given), J.
    work_on_owner: f64,
    work_on_other: f64,
}

struct Group {
    label: String,
    owner_work: f64,
    other_work: f64,
}

pub struct EnergyAudit {
    pairs: Vec<Pair>,
    groups: Vec<Group>,
}

/// Gauss-Legendre nodes on [0, 1] and weights summing to 1.
const GAUSS: [(f64, f64); 3] =
    [(0.112_701_665_379_258_31, 5.0 / 18.0), (0.5, 8.0 / 18.0), (0.887_298_334_620_741_7, 5.0 / 18.0)];

impl EnergyAudit {
    pub fn new(scenario: &Scenario, sys: &System) -> Result<Self, ScenarioError> {
        let mut audit = Self { pairs: Vec::new(), groups: Vec::new() };
        for j in &sys.joins {
            let group = audit.groups.len();
            audit.groups.push(Group { label: format!("{}~{}", j.a, j.b), owner_work: 0.0, other_work: 0.0 });
            let owner = &sys.units[j.owner];
            let other = &sys.units[j.other];
            for (f, v) in [("f", "v"), ("m", "w")] {
                for i in 1..=3 {
                    let find_in = |u: &crate::system::UnitHandle, n: &str| u.inputs.iter().position(|s| s.name == n);
                    let of = find_in(owner, &format!("{}.{f}[{i}]", j.owner_node));
                    let ov = owner.output_index(&format!("{}.{v}[{i}]", j.owner_node));
                    let xf = other.output_index(&format!("{}.{f}[{i}]", j.other_node));
                    let xv = find_in(other, &format!("{}.{v}[{i}]", j.other_node));
                    if let (Some(of), Some(ov), Some(xf), Some(xv)) = (of, ov, xf, xv) {
                        audit.push(j.owner, of, ov, j.other, xf, xv, group);
                    }
                }
            }
        }
        let file = scenario.file.as_path();
        for (i, a) in scenario.spec.audits.iter().enumerate() {
            let key = format!("audits[{i}]");
            let err = |k: &str, m: String| ScenarioError::at(file, format!("{key}.{k}"), m);
            let (ou, fname) = a.force.split_once('.').ok_or_else(|| err("force", "expected unit.input".into()))?;
            let (vu, vname) =
                a.velocity.split_once('.').ok_or_else(|| err("velocity", "expected unit.output".into()))?;
            if ou != vu {
                return Err(err("velocity", format!("must belong to the force's unit `{ou}`, got `{vu}`")));
            }
            let owner = sys
                .units
                .iter()
                .position(|u| u.name == ou)
                .ok_or_else(|| err("force", format!("unknown unit \"{ou}\"")))?;
            let u = &sys.units[owner];
            let of = u
                .inputs
                .iter()
                .position(|s| s.name == fname)
                .ok_or_else(|| err("force", format!("`{}` is not a connected input of `{ou}`", a.force)))?;
            let InputSource::Wire(fw) = u.input_sources[of] else {
                return Err(err("force", format!("`{}` is fixed, not connected to another unit", a.force)));
            };
            let fwire = sys.wires[fw];
            let ov = u
                .output_index(vname)
                .ok_or_else(|| err("velocity", format!("`{}` is not an output of `{ou}`", a.velocity)))?;
            let vwire = sys
                .wires
                .iter()
                .find(|w| w.from_unit == owner && w.from_output == ov && w.to_unit == fwire.from_unit)
                .ok_or_else(|| {
                    err(
                        "velocity",
                        format!(
                            "`{}` must feed the unit that produces `{}` (`{}`)",
                            a.velocity, a.force, sys.units[fwire.from_unit].name
                        ),
                    )
                })?;
            let group = audit.groups.len();
            audit.groups.push(Group {
                label: a.name.clone().unwrap_or_else(|| a.force.clone()),
                owner_work: 0.0,
                other_work: 0.0,
            });
            audit.push(owner, of, ov, fwire.from_unit, fwire.from_output, vwire.to_input, group);
        }
        Ok(audit)
    }

    #[allow(clippy::too_many_arguments)]
    fn push(&mut self, owner: usize, of: usize, ov: usize, other: usize, xf: usize, xv: usize, group: usize) {
        self.pairs.push(Pair {
            owner,
            owner_force: of,
            owner_velocity: ov,
            other,
            other_force: xf,
            other_velocity: xv,
            velocity_samples: History::default(),
            force_samples: History::default(),
            group,
            work_on_owner: 0.0,
            work_on_other: 0.0,
        });
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Takes the initial outputs at `t0`.
    pub fn start(&mut self, sys: &System, t0: f64) {
        for p in &mut self.pairs {
            p.velocity_samples.push(t0, sys.units[p.owner].output_values[p.owner_velocity]);
            p.force_samples.push(t0, sys.units[p.other].output_values[p.other_force]);
        }
    }

    /// Integrates the step just accepted, from `t` over `h`: the input
    /// buffers hold what each unit was given, the outputs are at `t + h`.
    pub fn observe_step(&mut self, sys: &System, t: f64, h: f64) {
        for p in &mut self.pairs {
            let owner = &sys.units[p.owner];
            let other = &sys.units[p.other];
            p.velocity_samples.push(t + h, owner.output_values[p.owner_velocity]);
            p.force_samples.push(t + h, other.output_values[p.other_force]);
            let poly = |u: &crate::system::UnitHandle, k: usize, tau: f64| {
                let (x, d1, d2) = (u.input_values[k], u.input_derivatives[0][k], u.input_derivatives[1][k]);
                x + tau * (d1 + 0.5 * tau * d2)
            };
            let (mut w_owner, mut w_other) = (0.0, 0.0);
            for (s, weight) in GAUSS {
                let tau = s * h;
                let v_own = p.velocity_samples.polynomial_at(2, t + tau)[0];
                let f_in = poly(owner, p.owner_force, tau);
                let f_out = p.force_samples.polynomial_at(2, t + tau)[0];
                let v_in = poly(other, p.other_velocity, tau);
                w_owner += weight * f_in * v_own;
                w_other += weight * f_out * v_in;
            }
            p.work_on_owner += h * w_owner;
            p.work_on_other -= h * w_other;
            let g = &mut self.groups[p.group];
            g.owner_work += h * w_owner;
            g.other_work += h * w_other;
        }
    }

    /// Work done on each unit through its audited ports so far, J, as the
    /// unit itself saw it (indexed like `sys.units`). The sum over units is
    /// [`EnergyAudit::total_error`]: what the coupling created.
    pub fn port_work_by_unit(&self, units: usize) -> Vec<f64> {
        let mut w = vec![0.0; units];
        for p in &self.pairs {
            w[p.owner] += p.work_on_owner;
            w[p.other] += p.work_on_other;
        }
        w
    }

    /// Net energy the coupling created so far, J (all pairs).
    pub fn total_error(&self) -> f64 {
        self.groups.iter().map(|g| g.owner_work - g.other_work).sum()
    }

    /// Labels of the recorded audit signals (dots in interface labels become
    /// ':' so that a recorder nests them one level deep).
    pub fn signal_names(&self) -> Vec<String> {
        let mut names = vec!["coupling_energy_error_j".to_string()];
        names.extend(self.groups.iter().map(|g| format!("interface_energy_error_j.{}", g.label.replace('.', ":"))));
        names
    }

    /// Appends the values of [`EnergyAudit::signal_names`] (every macro
    /// step, so into the caller's buffer rather than a new one).
    pub fn push_signal_values(&self, out: &mut Vec<f64>) {
        out.push(self.total_error());
        out.extend(self.groups.iter().map(|g| g.owner_work - g.other_work));
    }

    pub fn to_json(&self) -> Value {
        let per: Map<String, Value> = self
            .groups
            .iter()
            .map(|g| {
                (
                    g.label.clone(),
                    json!({
                        "work_received_by_owner_j": g.owner_work,
                        "work_given_by_other_j": g.other_work,
                        "coupling_energy_error_j": g.owner_work - g.other_work,
                    }),
                )
            })
            .collect();
        json!({ "coupling_energy_error_j": self.total_error(), "interfaces": per })
    }
}
