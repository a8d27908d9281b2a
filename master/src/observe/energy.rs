//! The energy books as one observer: the audit of the work exchanged
//! through every joined port (what the coupling creates) and the per-unit
//! ledger built on it (each unit's own books, whose port-work line is the
//! audit's). One observer, because the ledger cannot be closed without the
//! audit; it publishes the audit's running totals as master signals.

use super::{Moment, RunEnd, RunObserver};
use crate::audit::EnergyAudit;
use crate::ledger::Ledger;
use crate::scenario::Clock;
use serde_json::{Map, Value, json};

pub struct EnergyBooks {
    pub audit: EnergyAudit,
    pub ledger: Ledger,
}

impl RunObserver for EnergyBooks {
    fn name(&self) -> &'static str {
        "energy audit"
    }

    fn published(&self) -> Vec<String> {
        if self.audit.is_empty() { Vec::new() } else { self.audit.signal_names() }
    }

    fn publish(&self, values: &mut Vec<f64>) {
        if !self.audit.is_empty() {
            self.audit.push_signal_values(values);
        }
    }

    fn start(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        self.audit.start(at.sys, Clock::seconds(at.ticks));
        self.ledger.start(at.sys);
        Ok(())
    }

    fn step_taken(&mut self, at: &Moment<'_>) -> std::io::Result<()> {
        self.audit.observe_step(at.sys, Clock::seconds(at.ticks - at.step), Clock::seconds(at.step));
        Ok(())
    }

    fn summarize(&self, summary: &mut Map<String, Value>, end: &RunEnd<'_>) {
        let audit = (!self.audit.is_empty()).then(|| self.audit.to_json());
        summary.insert(
            "coupling_energy_error_j".into(),
            audit.as_ref().map_or(Value::Null, |e| e["coupling_energy_error_j"].clone()),
        );
        summary.insert("energy_audit".into(), json!(audit));
        summary.insert(
            "energy_ledger".into(),
            json!((!self.ledger.is_empty()).then(|| self.ledger.to_json(end.sys, &self.audit))),
        );
    }
}
