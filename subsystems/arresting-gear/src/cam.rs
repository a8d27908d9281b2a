//! The constant runout valve: valve area as a function of ram stroke,
//! programmed for the weight setting m, the design engagement speed v_e, the
//! design runout s_d and the design thrust F_t.
//!
//! Derivation (centred engagement, deck sheaves at +-L = half_span, rigid
//! pendant legs, quasi-static gear):
//! 1. Geometry at runout s: leg length l = sqrt(L^2 + s^2), payout per side
//!    p = l - L, cable angle sin(phi) = s / l; hook force F_h = 2 T sin(phi).
//! 2. Hook force programme: a constant F* (constant deceleration) capped by
//!    the tension cap T_c: F_h(s) = min(F*, 2 T_c sin(phi)). Its work is
//!    W(s) = 2 T_c p(s) for s < s_1 (where 2 T_c sin(phi_1) = F*) and
//!    2 T_c p(s_1) + F* (s - s_1) beyond: closed form.
//! 3. F* from the energy balance W(s_d) = m v_e^2 / 2 + F_t s_d (bisection;
//!    W grows with F*). Then v(s)^2 = v_e^2 - 2 (W(s) - F_t s) / m.
//! 4. Tension T(s) = F_h / (2 sin(phi)). Stroke: the payout not taken by the
//!    quasi-static slack delta(T) (cable stretch from the rope law, damper
//!    sheave 2 s_d(T), anchor s_a(T), each spring at its static stroke)
//!    goes into the blocks: x(s) = (p(s) - delta(T(s))) / N; rate
//!    xdot = v dx/ds (central difference).
//! 5. Ram force F_ram = 2 c_x T (both cables, crosshead friction coefficient
//!    c_x); engine pressure p_e = F_ram / A_ram + p_atm; valve drop
//!    dp = p_e - p_gas(x); valve area from the orifice law
//!    A_valve = A_ram xdot / (Cd sqrt(2 dp / rho)), clipped to
//!    [valve_area_min, valve_area_max] (fully open where dp <= 0).
//!
//! Tabulated on a uniform stroke grid from 0 to x(s_d); past its end the
//! valve is closed (leak area). A heavier aircraft than the setting arrives
//! at each stroke faster, the fixed valve then makes more pressure (dp grows
//! as xdot^2), which is what keeps the runout nearly constant.

use crate::damper::SpringDamper;
use crate::engine::Engine;
use crate::params::{ArrestingGearParams, error};
use crate::reeving::Reeving;
use crate::rope::RopeLaw;
use serde::{Deserialize, Serialize};

/// Knots of the valve table, 1.
pub const CAM_KNOTS: usize = 400;

/// The tabulated valve law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CamLaw {
    /// Stroke of the last knot, m.
    pub stroke_end: f64,
    /// Valve area at the uniform knots 0..stroke_end, m^2.
    pub area: Vec<f64>,
    /// Closed (leak) area past the end, m^2.
    pub closed: f64,
    /// The design hook force F*, N.
    pub design_hook_force: f64,
}

/// The design programme of one gear setting.
struct Programme {
    l: f64,
    cap: f64,
    force: f64,
    s1: f64,
}

impl Programme {
    fn payout(&self, s: f64) -> f64 {
        (self.l * self.l + s * s).sqrt() - self.l
    }
    fn work(&self, s: f64) -> f64 {
        if s < self.s1 {
            2.0 * self.cap * self.payout(s)
        } else {
            2.0 * self.cap * self.payout(self.s1) + self.force * (s - self.s1)
        }
    }
    fn tension(&self, s: f64) -> f64 {
        if s < self.s1 { self.cap } else { self.force * (self.l * self.l + s * s).sqrt() / (2.0 * s) }
    }
    fn with_force(l: f64, cap: f64, force: f64) -> Self {
        let r = (force / (2.0 * cap)).min(1.0 - 1e-12);
        Self { l, cap, force, s1: l * r / (1.0 - r * r).sqrt() }
    }
}

/// Static stroke of a pre-loaded spring-damper under force f, m.
fn static_stroke(d: &SpringDamper, f: f64) -> f64 {
    if f <= d.preload {
        0.0
    } else if d.stiffness > 0.0 {
        ((f - d.preload) / d.stiffness).min(d.stroke)
    } else {
        d.stroke
    }
}

impl CamLaw {
    /// Designs the valve law for `p`; errors name the design parameter that
    /// makes the programme impossible.
    pub fn design(p: &ArrestingGearParams, reeving: &Reeving, rope: &RopeLaw, engine: &Engine) -> Result<Self, String> {
        let (l, cap, m, ve, sd) =
            (p.half_span, p.design_tension_cap, p.weight_setting, p.design_engagement_speed, p.design_runout);
        let need = 0.5 * m * ve * ve + p.design_thrust * sd;
        // F* between the mean force and (just below) 2 T_c, where s_1 -> infinity.
        let (mut lo, mut hi) = (need / sd, 2.0 * cap);
        if Programme::with_force(l, cap, hi * (1.0 - 1e-9)).work(sd) < need {
            return Err(error(
                "design_tension_cap",
                cap,
                &format!("a cap that can stop weight_setting = {m} kg from {ve} m/s within design_runout = {sd} m"),
            ));
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if Programme::with_force(l, cap, mid).work(sd) < need {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let prog = Programme::with_force(l, cap, hi);
        let n = reeving.ratio;
        let c_x = reeving.crosshead.payout;
        let stroke_of = |s: f64| {
            let t = prog.tension(s.max(1e-9));
            let slack = rope.stretch(t)
                + 2.0 * static_stroke(&p.sheave_damper, t * reeving.damper_sheave.payout)
                + static_stroke(&p.anchor_damper, t * reeving.anchor.payout);
            (prog.payout(s) - slack) / n
        };
        let stroke_end = stroke_of(sd);
        if !(stroke_end > 0.0 && stroke_end < p.ram_stroke) {
            return Err(error(
                "design_runout",
                sd,
                &format!("a runout whose ram stroke {stroke_end} m lies in (0, ram_stroke = {} m)", p.ram_stroke),
            ));
        }
        // Walk the runout finely; keep (x, area) where x grows.
        let samples = 20 * CAM_KNOTS;
        let mut xs = Vec::with_capacity(samples);
        let mut areas = Vec::with_capacity(samples);
        for k in 0..=samples {
            let s = sd * k as f64 / samples as f64;
            let x = stroke_of(s);
            // Skip the runout still taken by slack (x < 0) and any non-growing x.
            if x < 0.0 || x <= xs.last().copied().unwrap_or(f64::NEG_INFINITY) {
                continue;
            }
            let h = 1e-4 * sd;
            let dxds = (stroke_of((s + h).min(sd + h)) - stroke_of((s - h).max(0.0))) / ((s + h) - (s - h).max(0.0));
            let v2 = ve * ve - 2.0 * (prog.work(s) - p.design_thrust * s) / m;
            let xdot = v2.max(0.0).sqrt() * dxds.max(0.0);
            let f_ram = 2.0 * c_x * prog.tension(s.max(1e-9));
            let dp = f_ram / p.ram_area + p.atmospheric_pressure - engine.gas_pressure(x);
            let area = if dp <= 0.0 {
                p.valve_area_max
            } else {
                p.ram_area * xdot / (p.discharge_coefficient * (2.0 * dp / p.fluid_density).sqrt())
            };
            xs.push(x);
            areas.push(area.clamp(p.valve_area_min, p.valve_area_max));
        }
        // Resample on the uniform stroke grid (the first knot takes the first kept sample).
        let mut area = Vec::with_capacity(CAM_KNOTS + 1);
        let mut j = 0;
        for k in 0..=CAM_KNOTS {
            let x = stroke_end * k as f64 / CAM_KNOTS as f64;
            while j + 1 < xs.len() && xs[j + 1] < x {
                j += 1;
            }
            let a = if x <= xs[0] || j + 1 >= xs.len() {
                areas[j.min(areas.len() - 1)]
            } else {
                let w = (x - xs[j]) / (xs[j + 1] - xs[j]);
                areas[j] + w * (areas[j + 1] - areas[j])
            };
            area.push(a);
        }
        Ok(Self { stroke_end, area, closed: p.valve_area_min, design_hook_force: prog.force })
    }

    /// Valve area at ram stroke x, m^2 (linear between knots; closed past the end).
    pub fn area(&self, x: f64) -> f64 {
        if x >= self.stroke_end {
            return self.closed;
        }
        let f = (x.max(0.0) / self.stroke_end) * CAM_KNOTS as f64;
        let k = (f as usize).min(CAM_KNOTS - 1);
        let w = f - k as f64;
        self.area[k] + w * (self.area[k + 1] - self.area[k])
    }
}
