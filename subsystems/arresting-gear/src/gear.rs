//! The gear's state and its explicit integrator.
//!
//! Scheme per sub-step h (semi-implicit Euler, i.e. leapfrog with the
//! velocities at half steps, the same family as the caller's central
//! difference): forces from the positions at the step's start and the
//! caller's pull; kick the velocities with the viscous terms (damper, stop
//! and valve orifice damping) implicit in the new velocity, so no damping
//! coefficient, however large as the valve closes, limits the step; then
//! drift the positions. Only the springs limit the step: `stable_step` is
//! 2 / omega_max with omega_max^2 bounded by Gershgorin's theorem on
//! M^-1 K at the stiffest tangent (bedded EA / L, stop springs, gas).
//! `step` sub-steps by itself should the caller's dt exceed it.

use crate::cam::CamLaw;
use crate::engine::{Engine, implicit_velocity};
use crate::params::ArrestingGearParams;
use crate::reeving::Reeving;
use crate::report::{EnergyLedger, GearReport};
use crate::rope::RopeLaw;
use serde::{Deserialize, Serialize};

/// The MK7-3 gear: two payout coordinates, two damper sheaves, two anchor
/// dampers and the shared ram, with their energy ledger.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ArrestingGear {
    params: ArrestingGearParams,
    reeving: Reeving,
    rope: RopeLaw,
    engine: Engine,
    cam: CamLaw,
    stable_step: f64,
    /// Stretch offset of each purchase cable, m: the stretch it has at
    /// battery (u = 0) is what carries its rest tension
    /// ([`ArrestingGear::hold_at_rest`]; 0 N, just taut, by default).
    stretch_offset: [f64; 2],
    /// Positions: payout u, damper sheave d, anchor a (per side), ram x, m.
    u: [f64; 2],
    d: [f64; 2],
    a: [f64; 2],
    x: f64,
    /// Their rates, m/s.
    vu: [f64; 2],
    vd: [f64; 2],
    va: [f64; 2],
    vx: f64,
    /// Potential energy at rest (subtracted in the ledger), J.
    strain_rest: f64,
    gas_rest: f64,
    /// Last sub-step, s (for the shadow kinetic energy).
    last_h: f64,
    work_in: f64,
    engine_dissipated: f64,
    damper_dissipated: f64,
    friction_dissipated: f64,
}

/// Tensions and conservative generalized forces at one configuration.
struct Forces {
    tension: [f64; 2],
    /// Conservative force on d, a (per side) and x, N (rope with its
    /// kinematic factor, springs, stops, gas).
    qd: [f64; 2],
    qa: [f64; 2],
    qx: f64,
}

impl ArrestingGear {
    /// Builds the gear at rest (cables just taut, dampers on their extended
    /// stops, ram held at its battery stop by the accumulator pre-charge) and
    /// designs its valve law.
    pub fn new(p: ArrestingGearParams) -> Result<Self, String> {
        p.validate()?;
        let reeving = Reeving::new(&p);
        let rope = RopeLaw { ea: p.cable_ea, bedding_strain: p.cable_bedding_strain, length: reeving.cable_length };
        let engine = Engine::new(&p);
        let cam = CamLaw::design(&p, &reeving, &rope, &engine)?;
        // Ram rest: gas force + stop spring k x = 0 with x < 0 (Newton).
        let mut x = 0.0;
        for _ in 0..50 {
            let f = engine.gas_force(x) + p.ram_stop_stiffness * x;
            let k = engine.gas_stiffness(x) + p.ram_stop_stiffness;
            x -= f / k;
        }
        let d0 = p.sheave_damper.rest_stroke();
        let a0 = p.anchor_damper.rest_stroke();
        let mut gear = Self {
            params: p,
            reeving,
            rope,
            engine,
            cam,
            stable_step: 0.0,
            stretch_offset: [2.0 * d0 + reeving.ratio * x + a0; 2],
            u: [0.0; 2],
            d: [d0; 2],
            a: [a0; 2],
            x,
            vu: [0.0; 2],
            vd: [0.0; 2],
            va: [0.0; 2],
            vx: 0.0,
            strain_rest: 0.0,
            gas_rest: 0.0,
            last_h: 0.0,
            work_in: 0.0,
            engine_dissipated: 0.0,
            damper_dissipated: 0.0,
            friction_dissipated: 0.0,
        };
        gear.strain_rest = gear.strain_energy();
        gear.gas_rest = gear.engine.gas_energy(gear.x);
        gear.stable_step = gear.compute_stable_step();
        Ok(gear)
    }

    /// The parameters the gear was built with.
    pub fn params(&self) -> &ArrestingGearParams {
        &self.params
    }

    /// The designed valve law.
    pub fn cam(&self) -> &CamLaw {
        &self.cam
    }

    /// The reeving's derived coefficients and masses.
    pub fn reeving(&self) -> &Reeving {
        &self.reeving
    }

    fn stretch(&self, i: usize) -> f64 {
        self.u[i] - 2.0 * self.d[i] - self.reeving.ratio * self.x - self.a[i] + self.stretch_offset[i]
    }

    /// Puts the gear at battery holding `tension` (N, per deck sheave, >= 0)
    /// in its purchase cables: the pendant's pretension, which the real
    /// gear's retract system and anchor dampers keep on the cables between
    /// arrests. The dampers and the ram take their equilibrium under it
    /// (on their pre-loaded stops while the load is below the pre-load),
    /// each purchase cable the stretch that carries it, and the payout,
    /// velocities and ledger start from zero there.
    ///
    /// Why: built just taut, the bedding-in law (T = EA eps^2 / (2 eps_t)
    /// below eps_t) carries almost nothing at small stretch, so a
    /// pretensioned pendant paid its tension out through the sheaves: 16
    /// mm of payout by 0.086 s and 50 mm by 0.3 s, the mid-span tension 0
    /// from 26 ms, the pendant's centre sinking from 80 to 20 mm before the
    /// hook arrived (regression test `a_pretensioned_pendant_holds_at_battery`).
    // The side index addresses the per-side arrays and the tension at once.
    #[allow(clippy::needless_range_loop)]
    pub fn hold_at_rest(&mut self, tension: [f64; 2]) {
        let p = self.params;
        let r = self.reeving;
        let tension = tension.map(|t| if t.is_finite() { t.max(0.0) } else { 0.0 });
        // Each member's conservative force balance at rest, by Newton on
        // its piecewise-linear (dampers) or smooth (ram) law.
        let balance = |load: f64, force: &dyn Fn(f64) -> f64, stiffness: &dyn Fn(f64) -> f64, mut s: f64| {
            for _ in 0..60 {
                let f = force(s) - load;
                let k = stiffness(s);
                if f.abs() <= 1e-9 * (1.0 + load.abs()) || k <= 0.0 {
                    break;
                }
                s -= f / k;
            }
            s
        };
        let sd = p.sheave_damper;
        let ad = p.anchor_damper;
        for i in 0..2 {
            let t = tension[i];
            self.d[i] =
                balance(r.damper_sheave.kinematic * t, &|s| sd.spring_force(s), &|s| sd.stiffness_at(s), self.d[i]);
            self.a[i] = balance(r.anchor.kinematic * t, &|s| ad.spring_force(s), &|s| ad.stiffness_at(s), self.a[i]);
        }
        let engine = self.engine;
        let outside = |x: f64| {
            if x < 0.0 {
                x
            } else if x > p.ram_stroke {
                x - p.ram_stroke
            } else {
                0.0
            }
        };
        let stop = |x: f64| if outside(x) != 0.0 { p.ram_stop_stiffness } else { 0.0 };
        self.x = balance(
            r.crosshead.kinematic * (tension[0] + tension[1]),
            &|x| engine.gas_force(x) + p.ram_stop_stiffness * outside(x),
            &|x| engine.gas_stiffness(x) + stop(x),
            self.x,
        );
        for i in 0..2 {
            self.u[i] = 0.0;
            self.stretch_offset[i] = self.rope.stretch(tension[i]) + 2.0 * self.d[i] + r.ratio * self.x + self.a[i];
        }
        self.vu = [0.0; 2];
        self.vd = [0.0; 2];
        self.va = [0.0; 2];
        self.vx = 0.0;
        self.last_h = 0.0;
        self.work_in = 0.0;
        self.engine_dissipated = 0.0;
        self.damper_dissipated = 0.0;
        self.friction_dissipated = 0.0;
        self.strain_rest = self.strain_energy();
        self.gas_rest = self.engine.gas_energy(self.x);
    }

    fn ram_stop_force(&self, x: f64) -> f64 {
        let s = self.params.ram_stroke;
        let k = self.params.ram_stop_stiffness;
        if x < 0.0 {
            k * x
        } else if x > s {
            k * (x - s)
        } else {
            0.0
        }
    }

    fn ram_stop_energy(&self, x: f64) -> f64 {
        0.5 * self.ram_stop_force(x).powi(2) / self.params.ram_stop_stiffness
    }

    fn ram_stop_damping(&self, x: f64) -> f64 {
        if x < 0.0 || x > self.params.ram_stroke { self.params.ram_stop_damping } else { 0.0 }
    }

    /// The payout's stop at battery (u = 0: the pendant's terminal against
    /// the deck sheave), with the ram stop's stiffness and damping. Without
    /// it a payout released after an engagement that lost the pendant ran
    /// on inwards at the retraction's speed once the purchase cable went
    /// slack, and the pendant's lead element, of rest length lead + payout,
    /// turned negative and blew up.
    fn payout_stop_force(&self, u: f64) -> f64 {
        if u < 0.0 { -self.params.ram_stop_stiffness * u } else { 0.0 }
    }

    fn payout_stop_energy(&self, u: f64) -> f64 {
        if u < 0.0 { 0.5 * self.params.ram_stop_stiffness * u * u } else { 0.0 }
    }

    fn payout_stop_damping(&self, u: f64) -> f64 {
        if u < 0.0 { self.params.ram_stop_damping } else { 0.0 }
    }

    fn strain_energy(&self) -> f64 {
        let p = &self.params;
        (0..2)
            .map(|i| {
                self.rope.energy(self.stretch(i))
                    + p.sheave_damper.potential(self.d[i])
                    + p.anchor_damper.potential(self.a[i])
            })
            .sum::<f64>()
            + self.ram_stop_energy(self.x)
            + self.payout_stop_energy(self.u[0])
            + self.payout_stop_energy(self.u[1])
    }

    fn forces(&self) -> Forces {
        let p = &self.params;
        let r = &self.reeving;
        let tension = [self.rope.tension(self.stretch(0)), self.rope.tension(self.stretch(1))];
        let mut qd = [0.0; 2];
        let mut qa = [0.0; 2];
        for i in 0..2 {
            qd[i] = r.damper_sheave.kinematic * tension[i] - p.sheave_damper.spring_force(self.d[i]);
            qa[i] = r.anchor.kinematic * tension[i] - p.anchor_damper.spring_force(self.a[i]);
        }
        let qx = r.crosshead.kinematic * (tension[0] + tension[1])
            - self.engine.gas_force(self.x)
            - self.ram_stop_force(self.x);
        Forces { tension, qd, qa, qx }
    }

    fn compute_stable_step(&self) -> f64 {
        let p = &self.params;
        let r = &self.reeving;
        let k = self.rope.max_stiffness();
        let g_sum = 1.0 + 2.0 + r.ratio + 1.0;
        let x_max = p.ram_stroke * 1.01;
        let rows = [
            (k * g_sum + p.ram_stop_stiffness) / r.payout_mass,
            (k * r.damper_sheave.max() * g_sum + p.sheave_damper.max_stiffness()) / p.sheave_damper.mass,
            (k * r.anchor.max() * g_sum + p.anchor_damper.max_stiffness()) / p.anchor_damper.mass,
            (2.0 * k * r.crosshead.max() * g_sum + p.ram_stop_stiffness + self.engine.gas_stiffness(x_max))
                / r.crosshead_mass,
        ];
        let omega2 = rows.into_iter().fold(0.0, f64::max);
        2.0 / omega2.sqrt()
    }

    /// Largest stable explicit step of the gear's own dynamics, s: 2 / omega_max
    /// with a Gershgorin bound on omega_max (the caller applies its own safety
    /// factor; damping is implicit and does not reduce it).
    pub fn stable_step(&self) -> f64 {
        self.stable_step
    }

    /// Advances by dt (s) with `pull` (N): the pendant's tension at each deck sheave
    /// pulling cable out, index 0 the sheave at y = -half_span, index 1 at y = +half_span.
    pub fn step(&mut self, dt: f64, pull: [f64; 2]) {
        if dt.is_nan() || dt <= 0.0 {
            return;
        }
        let n = (dt / self.stable_step).ceil().max(1.0);
        let h = dt / n;
        for _ in 0..n as usize {
            self.substep(h, pull);
        }
    }

    // The side index addresses six per-side arrays at once.
    #[allow(clippy::needless_range_loop)]
    fn substep(&mut self, h: f64, pull: [f64; 2]) {
        let p = self.params;
        let r = self.reeving;
        let f = self.forces();
        let mean = |v0: f64, v1: f64| 0.5 * (v0 + v1);
        // Ram: rope through the blocks (friction coefficient by its own direction), gas, stop; orifice implicit.
        let cx = r.crosshead.at(self.vx);
        let friction_x = (cx - r.crosshead.kinematic) * (f.tension[0] + f.tension[1]);
        let area = self.cam.area(self.x);
        let cq = self.engine.orifice_coefficient(area);
        let cs = self.ram_stop_damping(self.x);
        let m = r.crosshead_mass;
        let vx1 = implicit_velocity(m, m * self.vx + h * (f.qx + friction_x), h * cs, h * cq);
        let vbar = mean(self.vx, vx1);
        self.friction_dissipated -= friction_x * vbar * h;
        self.engine_dissipated += (cs * vx1 + cq * vx1 * vx1.abs()) * vbar * h;
        self.vx = vx1;
        for i in 0..2 {
            let t = f.tension[i];
            // Payout: pulled out by the pendant, held back by the purchase
            // cable and, at battery, by its stop (damping implicit).
            let m_u = r.payout_mass;
            let q_u = pull[i] - t + self.payout_stop_force(self.u[i]);
            let cu = self.payout_stop_damping(self.u[i]);
            let vu1 = implicit_velocity(m_u, m_u * self.vu[i] + h * q_u, h * cu, 0.0);
            let vbar = mean(self.vu[i], vu1);
            self.work_in += pull[i] * vbar * h;
            self.damper_dissipated += cu * vu1 * vbar * h;
            self.vu[i] = vu1;
            // Damper sheave.
            let sd = &p.sheave_damper;
            let fr = (r.damper_sheave.at(self.vd[i]) - r.damper_sheave.kinematic) * t;
            let c = sd.viscous(self.d[i]);
            let v1 = implicit_velocity(sd.mass, sd.mass * self.vd[i] + h * (f.qd[i] + fr), h * c, 0.0);
            let vbar = mean(self.vd[i], v1);
            self.friction_dissipated -= fr * vbar * h;
            self.damper_dissipated += c * v1 * vbar * h;
            self.vd[i] = v1;
            // Anchor damper.
            let ad = &p.anchor_damper;
            let fr = (r.anchor.at(self.va[i]) - r.anchor.kinematic) * t;
            let c = ad.viscous(self.a[i]);
            let v1 = implicit_velocity(ad.mass, ad.mass * self.va[i] + h * (f.qa[i] + fr), h * c, 0.0);
            let vbar = mean(self.va[i], v1);
            self.friction_dissipated -= fr * vbar * h;
            self.damper_dissipated += c * v1 * vbar * h;
            self.va[i] = v1;
        }
        // Drift.
        self.x += h * self.vx;
        for i in 0..2 {
            self.u[i] += h * self.vu[i];
            self.d[i] += h * self.vd[i];
            self.a[i] += h * self.va[i];
        }
        self.last_h = h;
    }

    /// Cable paid out past each deck sheave since the start, m.
    pub fn payout(&self) -> [f64; 2] {
        self.u
    }

    /// Rate of `payout`, m/s: the velocity of the last sub-step (leapfrog's
    /// half-step velocity, payout advanced by dt times it).
    pub fn payout_rate(&self) -> [f64; 2] {
        self.vu
    }

    /// Effective mass the pendant end feels at each deck sheave, kg (for its stable
    /// step and contact proxies): the lead purchase cable run and the lead
    /// sheaves' reflected inertia. The engine's reflected mass sits behind the
    /// compliant purchase cable and is not rigidly attached to the pendant end.
    pub fn end_mass(&self) -> [f64; 2] {
        [self.reeving.payout_mass; 2]
    }

    /// The energy ledger now.
    pub fn energy(&self) -> EnergyLedger {
        let p = &self.params;
        let r = &self.reeving;
        let f = self.forces();
        let mut kinetic = 0.5 * r.crosshead_mass * self.vx * self.vx;
        // Shadow term (h / 2) Q . v, Q the conservative force on each coordinate.
        let mut shadow = f.qx * self.vx;
        for i in 0..2 {
            kinetic += 0.5 * r.payout_mass * self.vu[i] * self.vu[i]
                + 0.5 * p.sheave_damper.mass * self.vd[i] * self.vd[i]
                + 0.5 * p.anchor_damper.mass * self.va[i] * self.va[i];
            let qu = -f.tension[i] + self.payout_stop_force(self.u[i]);
            shadow += qu * self.vu[i] + f.qd[i] * self.vd[i] + f.qa[i] * self.va[i];
        }
        EnergyLedger {
            work_in: self.work_in,
            kinetic: kinetic + 0.5 * self.last_h * shadow,
            strain: self.strain_energy() - self.strain_rest,
            gas: self.engine.gas_energy(self.x) - self.gas_rest,
            engine_dissipated: self.engine_dissipated,
            damper_dissipated: self.damper_dissipated,
            friction_dissipated: self.friction_dissipated,
        }
    }

    pub fn report(&self) -> GearReport {
        let f = self.forces();
        let area = self.cam.area(self.x);
        let acc = self.engine.gas_pressure(self.x);
        GearReport {
            ram_stroke: self.x,
            ram_velocity: self.vx,
            engine_pressure: acc + self.engine.pressure_drop(area, self.vx),
            accumulator_pressure: acc,
            valve_area: area,
            purchase_tension: f.tension,
            sheave_damper_stroke: self.d,
            anchor_damper_stroke: self.a,
            energy: self.energy(),
        }
    }
}
