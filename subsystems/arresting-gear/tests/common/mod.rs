//! A rigid-geometry arrest rig: a point-mass aircraft on the centreline,
//! hooked at the pendant centre, the pendant two straight elastic legs from
//! the hook to the deck sheaves at y = -+half_span (no pendant mass, no
//! waves). It stands in for the cable unit, calling the gear the way the
//! cable unit will: once per sub-step with the pendant tension at each sheave.

#![allow(dead_code)]

use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams, EnergyLedger};

/// Standard gravity, m/s^2.
pub const G: f64 = 9.80665;
/// The pendant's EA, N (docs/parameters.md: 36-45 MN).
pub const PENDANT_EA: f64 = 40e6;
/// Pendant leg loss: Kelvin-Voigt damping as a fraction of the leg
/// stiffness, s. 1.5e-3 s is a loss factor of 0.1 at the 11 Hz the payout
/// mass rings at between leg and purchase cable (5 % of critical); without
/// it that mode, undamped in a massless rig, beats the deceleration trace.
pub const PENDANT_LOSS_TIME: f64 = 1.5e-3;

/// One arrest's measured figures.
#[derive(Debug, Clone, Copy)]
pub struct Outcome {
    /// Runout when the aircraft first stops, m.
    pub runout: f64,
    /// Time to stop, s.
    pub stop_time: f64,
    /// Engagement speed over stop time, m/s^2.
    pub mean_deceleration: f64,
    /// Largest (hook force - thrust) / mass, m/s^2.
    pub peak_deceleration: f64,
    /// Largest purchase cable tension, either side, N.
    pub peak_purchase_tension: f64,
    /// Largest pendant tension, N.
    pub peak_pendant_tension: f64,
    /// Largest ram stroke, m, and engine pressure, Pa.
    pub peak_ram_stroke: f64,
    pub peak_engine_pressure: f64,
    /// The gear's ledger at the stop.
    pub ledger: EnergyLedger,
    /// Aircraft kinetic energy at engagement plus thrust work, J.
    pub energy_in: f64,
    /// What the rig holds at the stop besides the gear: aircraft (shadow)
    /// kinetic energy and pendant strain energy, and what the pendant's
    /// damping dissipated, J.
    pub rig_energy: f64,
    /// Steps taken.
    pub steps: usize,
}

/// Arrests `mass` (kg) engaging at `speed` (m/s) under `thrust` (N) with step `dt` (s).
pub fn arrest(params: ArrestingGearParams, mass: f64, speed: f64, thrust: f64, dt: f64) -> Outcome {
    arrest_traced(params, mass, speed, thrust, dt, 0)
}

/// As [`arrest`], printing a line every `every` steps (0: silent).
pub fn arrest_traced(
    params: ArrestingGearParams,
    mass: f64,
    speed: f64,
    thrust: f64,
    dt: f64,
    every: usize,
) -> Outcome {
    let mut gear = ArrestingGear::new(params).expect("valid parameters");
    let l = params.half_span;
    let k = PENDANT_EA / l;
    let (mut s, mut v) = (0.0f64, speed);
    let mut thrust_work = 0.0;
    let mut out = Outcome {
        runout: 0.0,
        stop_time: 0.0,
        mean_deceleration: 0.0,
        peak_deceleration: 0.0,
        peak_purchase_tension: 0.0,
        peak_pendant_tension: 0.0,
        peak_ram_stroke: 0.0,
        peak_engine_pressure: 0.0,
        ledger: EnergyLedger::default(),
        energy_in: 0.0,
        rig_energy: 0.0,
        steps: 0,
    };
    // Pendant leg tensions, the hook force on the aircraft (along -x) and the legs' strain energy.
    // Damping (explicit, from the step's start rates) adds while taut and
    // never makes the leg push.
    let c = PENDANT_LOSS_TIME * k;
    let legs = |s: f64, u: [f64; 2]| {
        let len = (l * l + s * s).sqrt();
        let stretch = [len - l - u[0], len - l - u[1]];
        let t = [k * stretch[0].max(0.0), k * stretch[1].max(0.0)];
        let energy: f64 = stretch.iter().map(|e| 0.5 * k * e.max(0.0).powi(2)).sum();
        (t, (t[0] + t[1]) * s / len, energy)
    };
    let leg_damping = |s: f64, u: [f64; 2], v: f64, vu: [f64; 2], t: [f64; 2]| {
        let len = (l * l + s * s).sqrt();
        let mut f = [0.0; 2];
        for i in 0..2 {
            if len - l - u[i] > 0.0 {
                f[i] = (c * (v * s / len - vu[i])).max(-t[i]);
            }
        }
        (f, (f[0] + f[1]) * s / len, s / len)
    };
    let mut damping_work = 0.0;
    let t_max = 20.0;
    let mut time = 0.0;
    while time < t_max {
        let (elastic, hook_elastic, _) = legs(s, gear.payout());
        let vu0 = gear.payout_rate();
        let (damping, hook_damping, sin) = leg_damping(s, gear.payout(), v, vu0, elastic);
        let pull = [elastic[0] + damping[0], elastic[1] + damping[1]];
        let hook = hook_elastic + hook_damping;
        let v1 = v + dt * (thrust - hook) / mass;
        thrust_work += thrust * 0.5 * (v + v1) * dt;
        gear.step(dt, pull);
        // Damping work booked with the kicks' mean rates, as in the gear.
        let vu1 = gear.payout_rate();
        let vbar = 0.5 * (v + v1);
        damping_work += (0..2).map(|i| damping[i] * (vbar * sin - 0.5 * (vu0[i] + vu1[i])) * dt).sum::<f64>();
        let v0 = v;
        v = v1;
        s += dt * v;
        time += dt;
        out.steps += 1;
        let r = gear.report();
        out.peak_deceleration = out.peak_deceleration.max((hook - thrust) / mass);
        if every > 0 && out.steps % every == 0 {
            println!(
                "t {time:.3} s {s:.2} v {v:.2} decel {:.3} g T {:.0} kN pendant {:.0} kN x {:.3} xdot {:.3} \
                 p {:.2} MPa valve {:.2} cm2 d {:.3} a {:.3}",
                (hook - thrust) / mass / G,
                r.purchase_tension[0] / 1e3,
                pull[0] / 1e3,
                r.ram_stroke,
                r.ram_velocity,
                r.engine_pressure / 1e6,
                r.valve_area * 1e4,
                r.sheave_damper_stroke[0],
                r.anchor_damper_stroke[0]
            );
        }
        out.peak_purchase_tension = out.peak_purchase_tension.max(r.purchase_tension[0].max(r.purchase_tension[1]));
        out.peak_pendant_tension = out.peak_pendant_tension.max(pull[0].max(pull[1]));
        out.peak_ram_stroke = out.peak_ram_stroke.max(r.ram_stroke);
        out.peak_engine_pressure = out.peak_engine_pressure.max(r.engine_pressure);
        if v <= 0.0 && v0 > 0.0 {
            let (_, hook_new, strain) = legs(s, gear.payout());
            // The rig's own shadow kinetic energy, as the gear's (see EnergyLedger).
            let kinetic = 0.5 * mass * v * v + 0.5 * dt * (thrust - hook_new) * v;
            let pendant_shadow: f64 = {
                let (t, _, _) = legs(s, gear.payout());
                let vu = gear.payout_rate();
                0.5 * dt * (t[0] * vu[0] + t[1] * vu[1])
            };
            let strain = strain + damping_work;
            out.runout = s;
            out.stop_time = time;
            out.mean_deceleration = speed / time;
            out.ledger = r.energy;
            out.energy_in = 0.5 * mass * speed * speed + thrust_work;
            out.rig_energy = kinetic + strain + pendant_shadow;
            break;
        }
    }
    out
}

/// Default parameters with the weight setting matched to `mass`.
pub fn matched(mass: f64) -> ArrestingGearParams {
    ArrestingGearParams { weight_setting: mass, ..ArrestingGearParams::default() }
}
