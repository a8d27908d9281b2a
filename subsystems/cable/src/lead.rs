//! The purchase cable's wave impedance at the pendant's terminals: a
//! dashpot on each lead element's stretch rate, in parallel with its spring.
//!
//! Why: the pendant is shackled to the purchase cable, a rope of almost the
//! same impedance (sqrt(EA mu): 14.8 kN.s/m for the purchase cable, 13.3 for
//! the pendant), so a tension wave running out along the pendant passes its
//! terminal with about 5 % reflected and goes on through the deck sheave to
//! the engine, 222 m of reeving and 25 sheaves that scatter and damp it. The
//! gear lumps that cable as a massless lead element and a payout mass
//! (gear.rs). Without this dashpot a wave reaches a boundary that reflects
//! it whole: a soft spring (free end) once the lead is long, a 0.5 t mass
//! (fixed end) while it is short. The pendant then rings in its quarter-wave
//! mode, 42 Hz on the 18 m arm (c / 4 l with c = 3015 m/s) and its odd
//! harmonics, through the whole arrest: the hook force's rms about its 5 ms
//! mean was 6.2 % (issue 15 asks for below 3 %).
//!
//! A semi-infinite line of impedance Z takes a wave of particle velocity v
//! with a force Z v and sends nothing back. A dashpot Z on the lead's
//! stretch rate (the node's velocity along the lead minus the payout rate)
//! is that line above the lead's corner frequency c / L (the lead spring
//! EA / L is softer than the dashpot there: 43 Hz at 10 m of payout), and a
//! spring, as before, below it: the quasi-static load path is the same. The
//! energy the waves carry into the purchase cable is this dashpot's ledger
//! line. The model keeps no wave that would come back from the engine end
//! (after 2 x 222 m / 3030 m/s = 0.15 s, through the sheaves).

use crate::rope::Rope;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_mechanics::central_difference::SAFETY_FACTOR;

/// The two lead dashpots and their energy.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct LeadImpedance {
    /// Dashpot coefficient Z, N.s/m (0: off, the lead reflects).
    pub impedance: f64,
    /// Each lead's dashpot force of the current sub-step, N (tension
    /// positive), side 0 at y = -half_span.
    pub force: [f64; 2],
    /// Unit vector from each lead element's left node to its right node.
    direction: [Vector3<f64>; 2],
    /// Energy the dashpots took out, J.
    pub dissipated: f64,
}

impl LeadImpedance {
    pub fn new(impedance: f64) -> Self {
        Self { impedance, ..Self::default() }
    }

    /// The end elements, side 0 then side 1.
    fn elements(rope: &Rope) -> [usize; 2] {
        [0, rope.elements() - 1]
    }

    /// The largest stable sub-step with the dashpots on the terminal nodes,
    /// s: like the element dampers (rope.rs), a dashpot on lagged
    /// velocities lowers the bound to (2 / omega)(sqrt(1 + xi^2) - xi), here
    /// with xi the element dampers' ratio plus Z / (2 m omega) of the
    /// lighter terminal node (m its mass, omega the terminal node's top
    /// frequency, 2 sqrt(k_pendant + k_lead) / m). Infinite when off.
    pub fn stable_step(&self, rope: &Rope) -> f64 {
        if self.impedance <= 0.0 {
            return f64::INFINITY;
        }
        let n = rope.nodes();
        [(1, 0, 1), (n - 2, n - 2, n - 3)]
            .into_iter()
            .map(|(node, lead, inner)| {
                let m = rope.mass[node];
                let k = rope.ea / rope.rest[lead] + rope.ea / rope.rest[inner];
                let omega = 2.0 * (k / m).sqrt();
                let xi = rope.damping_ratio + self.impedance / (2.0 * m * omega);
                SAFETY_FACTOR * 2.0 / omega * ((1.0 + xi * xi).sqrt() - xi)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Adds the dashpot forces to the rope's node loads from the half-step
    /// velocities (as the element dampers do) and `payout_rate` (m/s, the
    /// gear's half-step rate per side); returns them, N, to add to the pulls
    /// on the gear. A slack lead takes no force and a taut one never goes
    /// below zero tension with it. Needs [`Rope::internal_forces`] first.
    pub fn apply(&mut self, rope: &mut Rope, payout_rate: [f64; 2]) -> [f64; 2] {
        self.force = [0.0; 2];
        if self.impedance <= 0.0 {
            return self.force;
        }
        for (side, e) in Self::elements(rope).into_iter().enumerate() {
            let d = rope.x[e + 1] - rope.x[e];
            let l = d.norm();
            let t = rope.tension[e];
            if t <= 0.0 || l <= 0.0 {
                continue;
            }
            let u = d / l;
            // Side 0's sheave is the left node, side 1's the right one; the
            // payout lengthens the lead either way.
            let rate = u.dot(&(rope.v[e + 1] - rope.v[e])) - payout_rate[side];
            let f = (self.impedance * rate).max(-t);
            rope.force[e] += u * f;
            rope.force[e + 1] -= u * f;
            self.force[side] = f;
            self.direction[side] = u;
        }
        self.force
    }

    /// Books the dashpots' work over the step of `dt` (s) just taken, with
    /// the rope's centred velocities and the payouts' change `payout_step`
    /// (m), so that it matches the work the pendant's nodes and the gear saw.
    pub fn account(&mut self, rope: &Rope, payout_step: [f64; 2], dt: f64) {
        if self.impedance <= 0.0 || dt <= 0.0 {
            return;
        }
        let vc = &rope.centred_velocity;
        for (side, e) in Self::elements(rope).into_iter().enumerate() {
            let f = self.force[side];
            if f != 0.0 {
                let stretch = self.direction[side].dot(&(vc[e + 1] - vc[e])) * dt - payout_step[side];
                self.dissipated += f * stretch;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pendant defaults: EA 40 MN, 4.4 kg/m; 0.05 m elements.
    const EA: f64 = 40e6;
    const MU: f64 = 4.4;
    const SPACING: f64 = 0.05;
    /// The lead's length, m: long, so that its spring (EA / L, 0.2 MN/m)
    /// is soft beside the dashpot over the pulse's band (k / omega under
    /// 5 % of Z above 100 Hz), which leaves the dashpot's closed form.
    const LEAD: f64 = 200.0;
    /// The pulse's half-width, m.
    const WIDTH: f64 = 0.6;

    /// Element tension at `station` (m from the terminal) over time, for
    /// a left-going strain pulse of peak 1e-3 (40 kN over a 50 kN
    /// pretension) and WIDTH half-width started 10 m from the terminal, on
    /// 20 m of pendant behind a LEAD-long lead with the dashpot `impedance`
    /// (N.s/m) and a held payout; with the energy the pulse carried
    /// (EA times the integral of the strain squared) and the dashpot's.
    fn pulse(impedance: f64, station: f64, time: f64) -> (Vec<f64>, f64, f64) {
        let n_pendant = (20.0 / SPACING) as usize;
        let mut points = vec![Vector3::new(0.0, -LEAD, 0.0)];
        points.extend((0..=n_pendant).map(|i| Vector3::new(0.0, i as f64 * SPACING, 0.0)));
        let mut rope = Rope::through(points, EA, MU, 0.0, 50e3);
        // The terminal carries half a pendant element, as in the pendant,
        // whose lead is paid-out cable with its mass in the gear.
        rope.mass[1] = 0.5 * MU * SPACING;
        rope.inv_mass[1] = 1.0 / rope.mass[1];
        let c = (EA / MU).sqrt();
        let strain = |y: f64| 1e-3 * (-((y - 10.0) / WIDTH).powi(2)).exp();
        // Displacement f with f' = strain, zero at the terminal; nodes move
        // by f(y) and with velocity c f'(y) (a wave running to -y).
        let mut shift = 0.0;
        for i in 1..rope.nodes() {
            let y = (i - 1) as f64 * SPACING;
            if i > 1 {
                shift += 0.5 * (strain(y) + strain(y - SPACING)) * SPACING;
            }
            rope.x[i].y += shift;
            rope.v[i].y = c * strain(y);
        }
        let far = rope.nodes() - 1;
        rope.v[far].y = 0.0;
        let incident = EA * (0..4000).map(|k| strain(k as f64 * 0.005).powi(2) * 0.005).sum::<f64>();
        let lead0 = LeadImpedance::new(impedance);
        let dt = rope.stable_step(0.0).min(lead0.stable_step(&rope));
        let mut lead = lead0;
        let e = 1 + (station / SPACING) as usize;
        let mut history = Vec::new();
        for _ in 0..(time / dt) as usize {
            rope.internal_forces();
            history.push(rope.tension[e] - 50e3);
            lead.apply(&mut rope, [0.0; 2]);
            rope.step(dt, 0.0);
            lead.account(&rope, [0.0; 2], dt);
        }
        (history, incident, lead.dissipated)
    }

    /// The terminal node's speed after `steps` sub-steps of `dt` from a
    /// 1 um/s kick along the rope, with a dashpot 50 times the purchase
    /// cable's on a 0.11 kg terminal node: the dashpot, not the springs,
    /// sets the step bound there (2 m / Z = 0.30 us against the elements'
    /// 17 us). The kick is small so that the dashpot's force stays below
    /// the 50 kN pretension throughout: the cap that keeps the lead from
    /// compression would otherwise clip the growth.
    fn kicked_terminal(dt_fraction_of_bound: f64, steps: usize) -> (f64, f64) {
        let mut points = vec![Vector3::new(0.0, -LEAD, 0.0)];
        points.extend((0..=4).map(|i| Vector3::new(0.0, i as f64 * SPACING, 0.0)));
        let mut rope = Rope::through(points, EA, MU, 0.0, 50e3);
        rope.mass[1] = 0.5 * MU * SPACING;
        rope.inv_mass[1] = 1.0 / rope.mass[1];
        let mut lead = LeadImpedance::new(50.0 * 14.85e3);
        let bound = lead.stable_step(&rope) / SAFETY_FACTOR;
        rope.v[1].y = 1e-6;
        for _ in 0..steps {
            rope.internal_forces();
            lead.apply(&mut rope, [0.0; 2]);
            rope.step(dt_fraction_of_bound * bound, 0.0);
        }
        (rope.v[1].y.abs(), bound)
    }

    /// The bound stable_step states (over the safety factor) is the
    /// critical step of a dashpot on lagged velocities: the speed changes
    /// by a factor 1 - Z dt / m per step, -0.8 at 0.9 of the bound and -1.2
    /// at 1.1 of it, so after 50 steps 0.8^50 = 1.4e-5 and 1.2^50 = 9.1e3
    /// times the kick. Measured 1.3e-5 and 7.2e2 (the growth is 1.14 a
    /// step, not 1.2: the lead's and the first element's springs take part
    /// in each swing). Asserted: below 1e-4 and above 1e2 times the kick
    /// (decay and growth, each within a decade of the measured), and the
    /// bound within 5e-3 of 2 m / Z, what (2 / omega)(sqrt(1 + xi^2) - xi)
    /// tends to for so heavy a dashpot (xi = 84; measured 6e-4).
    #[test]
    fn the_lead_dashpot_s_step_bound_is_the_critical_step_of_a_lagged_dashpot() {
        let (below, bound) = kicked_terminal(0.9, 50);
        let (above, _) = kicked_terminal(1.1, 50);
        let closed = 2.0 * (0.5 * MU * SPACING) / (50.0 * 14.85e3);
        let (below, above) = (below / 1e-6, above / 1e-6);
        println!(
            "bound {bound:.4e} s (2 m / Z = {closed:.4e} s); after 50 steps {below:.2e} of the kick at 0.9, {above:.2e} at 1.1"
        );
        assert!((bound / closed - 1.0).abs() < 5e-3, "bound {bound} vs {closed}");
        assert!(below < 1e-4, "stable step: {below} of the kick");
        assert!(above > 1e2, "past the bound: {above} of the kick");
    }

    /// Largest excursion of `h` (signed) between sample indices a..b.
    fn extreme(h: &[f64], a: usize, b: usize) -> f64 {
        h[a..b].iter().copied().fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m })
    }

    /// A tension wave reaching the terminal goes on into the purchase
    /// cable: a dashpot Z ends a line of impedance Z_c with the tension
    /// reflected by (Z - Z_c) / (Z + Z_c) (+1 a fixed end, -1 a free one),
    /// Z_c = sqrt(EA mu) the pendant's (13.27 kN.s/m) and Z the purchase
    /// cable's (14.85 kN.s/m): +5.6 %, and 99.7 % of the energy into the
    /// dashpot. Measured 5 m from the terminal (the incident pulse passes
    /// at 1.7 ms, the reflection at 5.0 ms): +0.0599, and the dashpot took
    /// 99.24 % of the pulse's energy (0.44 % below 1 - R^2). Bounds 0.01 on
    /// the ratio and 1 % on the energy, about 3 and 2 times those: the
    /// terminal node's lumped mass (half an element) stiffens the end at
    /// the pulse's 0.6 m half-width (+0.0036, +0.003 at 1 m, +0.007 at 0.3
    /// m). Without the dashpot the 200 m lead is a soft spring, a free
    /// end: the pulse comes back whole and inverted.
    #[test]
    fn a_wave_leaves_the_pendant_through_the_lead_impedance() {
        let z_purchase = (45e6f64 * 4.9).sqrt();
        let z_pendant = (EA * MU).sqrt();
        let expected = (z_purchase - z_pendant) / (z_purchase + z_pendant);
        let (h, incident, dissipated) = pulse(z_purchase, 5.0, 7e-3);
        // Samples before the pulse has reached the terminal (1.7 ms of 7).
        let split = h.len() * 10 / 21;
        let (first, back) = (extreme(&h, 0, split), extreme(&h, split, h.len()));
        let ratio = back / first;
        println!("incident {first:.0} N, reflected {back:.0} N: ratio {ratio:.4} (closed form {expected:.4})");
        println!("dashpot took {dissipated:.2} J of {incident:.2} J");
        assert!((ratio - expected).abs() < 0.01, "reflection {ratio} vs {expected}");
        let absorbed = 1.0 - expected * expected;
        assert!((dissipated / incident / absorbed - 1.0).abs() < 0.01, "{dissipated} of {incident} J");
        let (h, _, dissipated) = pulse(0.0, 5.0, 7e-3);
        let split = h.len() * 10 / 21;
        let ratio = extreme(&h, split, h.len()) / extreme(&h, 0, split);
        println!("without the dashpot: ratio {ratio:.4}");
        assert!(ratio < -0.9 && dissipated == 0.0, "reflection without the dashpot {ratio}");
    }
}
