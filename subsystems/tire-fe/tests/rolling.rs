//! Rolling at 60 m/s on the deck from a non-rotating wheel: stability over
//! the run and spin-up time against `tire-point` at the same load and inertia.

mod common;

use common::Harness;
use nalgebra::Vector3;
use std::time::Instant;
use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire::TirePoint;

const SPEED: f64 = 60.0;
const SINK: f64 = 2.0;
const DT: f64 = 1e-4;

/// Axle height at time t: from `z0` down at SINK m/s to `z_hold`, then held.
fn height(t: f64, z0: f64, z_hold: f64) -> (f64, f64) {
    let z = z0 - SINK * t;
    if z > z_hold { (z, -SINK) } else { (z_hold, 0.0) }
}

/// Samples (t, spin rate, vertical load, axle force z, longitudinal force) of a run.
struct Run {
    samples: Vec<[f64; 5]>,
    target_spin: f64,
}

impl Run {
    fn spun_up(&self) -> f64 {
        self.samples.iter().find(|s| s[1] >= 0.97 * self.target_spin).map(|s| s[0]).expect("spins up")
    }

    fn mean_load(&self, from: f64, to: f64) -> f64 {
        self.mean(2, from, to)
    }

    fn mean(&self, column: usize, from: f64, to: f64) -> f64 {
        let w: Vec<f64> = self.samples.iter().filter(|s| s[0] > from && s[0] <= to).map(|s| s[column]).collect();
        w.iter().sum::<f64>() / w.len() as f64
    }
}

/// Drives either unit through the same trajectory; `set`/`get`/`step` wrap it.
fn drive(
    duration: f64,
    z0: f64,
    z_hold: f64,
    mut set: impl FnMut(&str, f64),
    mut rate: impl FnMut(&str, f64),
    mut step: impl FnMut() -> Vec<f64>,
) -> Vec<[f64; 5]> {
    let mut samples = Vec::new();
    let n = (duration / DT).round() as usize;
    for i in 0..n {
        // Inputs at the step's start, their rates carry them through it.
        let t = i as f64 * DT;
        let (z, vz) = height(t, z0, z_hold);
        set("axle.r[1]", SPEED * t);
        set("axle.r[3]", z);
        set("axle.v[3]", vz);
        rate("axle.r[1]", SPEED);
        rate("axle.r[3]", vz);
        let out = step();
        samples.push([t + DT, out[0], out[1], out[2], out[3]]);
    }
    samples
}

/// Kinetic energy of the free nodes and the rim's spin, J (half-step velocities).
fn kinetic(m: &tailhook_tire_fe::model::Model) -> f64 {
    let nodes: f64 =
        (0..m.x.len()).filter(|&a| !m.mesh.on_rim[a]).map(|a| 0.5 * m.mass[a] * m.v[a].norm_squared()).sum();
    nodes + 0.5 * m.p.wheel_inertia * m.spin * m.spin
}

#[test]
#[ignore = "slow (26 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn rolling_at_60_m_s_is_stable_and_spins_up() {
    let duration = 1.0;
    let deflection = 0.045;
    let mut fe = Harness::new();
    let z0 = 0.391;
    fe.set_level_axle(0.0, z0, Vector3::new(SPEED, 0.0, -SINK));
    fe.initialize().unwrap();
    let r_inf = fe.get("inflated_radius");
    let z_hold = r_inf - deflection;
    let model = &fe.inner.unit.as_ref().unwrap().model;
    let centre = Vector3::new(0.0, 0.0, z0);
    let inertia = model.p.wheel_inertia
        + (0..model.x.len())
            .filter(|&a| !model.mesh.on_rim[a])
            .map(|a| {
                let d = model.x[a] - centre;
                model.mass[a] * (d.x * d.x + d.z * d.z)
            })
            .sum::<f64>();
    let kinetic0 = kinetic(model);
    let wall = Instant::now();
    let work = std::cell::Cell::new(0.0);
    let fe_cell = std::cell::RefCell::new(fe);
    let samples = drive(
        duration,
        z0,
        z_hold,
        |n, x| fe_cell.borrow_mut().set(n, x),
        |n, d| fe_cell.borrow_mut().inner.set_derivatives(n, [d, 0.0]),
        || {
            let mut h = fe_cell.borrow_mut();
            let v = h.vec3("axle.v");
            let before = h.vec3("axle.f");
            h.step(DT).expect("stable");
            // Work of the axle on the tire (the tire's load on the axle is f).
            work.set(work.get() - 0.5 * (before + h.vec3("axle.f")).dot(&v) * DT);
            vec![h.get("spin_rate"), h.get("vertical_load"), h.get("axle.f[3]"), h.get("longitudinal_force")]
        },
    );
    let wall = wall.elapsed().as_secs_f64();
    let fe = fe_cell.into_inner();
    let r_e = r_inf - deflection / 3.0;
    let run = Run { samples, target_spin: SPEED / r_e };
    let load = run.mean_load(0.1, duration);
    println!("FE: {duration} s rolled in {wall:.1} s wall; polar inertia {inertia:.3} kg.m2; mean load {load:.0} N");

    // Energy: the axle's work equals the change of the tire's elastic and
    // kinetic energy (all free nodes and the rim's spin) plus what it
    // dissipated, to 3 % (measured 1.5 %: the axle force ripples at about
    // 1 kHz and is sampled at the 10 kHz macro steps; the dampers' power is
    // booked with the half-step velocities).
    let m = &fe.inner.unit.as_ref().unwrap().model;
    let energy = fe.get("elastic_energy") + kinetic(m) - kinetic0 + fe.get("energy_dissipated");
    let work = work.get();
    println!(
        "axle work {work:.0} J, tire energy {energy:.0} J (dissipated {:.0} J: mass damping, friction, contact damping, bearing {:?}; elastic {:.0} J, kinetic {:.0} J)",
        fe.get("energy_dissipated"),
        m.dissipated_parts,
        fe.get("elastic_energy"),
        fe.get("spin_kinetic_energy")
    );
    assert!((energy / work - 1.0).abs() < 0.03, "energy {energy} J vs axle work {work} J");

    // Stability: every 0.1 s window's mean load within 10 % of the mean
    // (the coarse mesh's facets make the instantaneous load ripple at the
    // element passing frequency, ~1 kHz, but no window drifts or grows), the
    // axle force never beyond 3 times the mean, and the spin held near free
    // rolling at R - delta/3: within 3 % (measured 2.2 % below: the tread
    // slips back to carry the drag of the tire's hysteresis, and the mesh's
    // rolling radius is not exactly the R - delta/3 rule's).
    for w in 1..(duration / 0.1).round() as usize {
        let m = run.mean_load(0.1 * w as f64, 0.1 * (w + 1) as f64);
        assert!((m / load - 1.0).abs() < 0.1, "window {w}: {m} vs {load}");
    }
    let peak = run.samples.iter().filter(|s| s[0] > 0.1).map(|s| s[3].abs()).fold(0.0, f64::max);
    assert!(peak < 3.0 * load, "axle force peak {peak} N vs mean {load} N");
    let spin = fe.get("spin_rate");
    assert!((spin / run.target_spin - 1.0).abs() < 0.03, "spin {spin} vs free rolling {}", run.target_spin);
    assert!(fe.get("elastic_energy").is_finite() && fe.get("elastic_energy") < 5e3);
    // tire-point through the same trajectory, with the FE's mean load (its
    // linear law at the FE's secant stiffness) and the FE's polar inertia.
    let mut tp = UnitHarness::<TirePoint>::new();
    let r0 = 0.5 * tp.get("outside_diameter");
    tp.set_integer("stiffness_model", 1);
    tp.set("vertical_stiffness", load / deflection);
    tp.set("wheel_inertia", inertia);
    tp.set("axle.q[1]", 1.0);
    tp.set("axle.r[3]", z0 - (r_inf - r0));
    tp.set("axle.v[1]", SPEED);
    tp.initialize().unwrap();
    let offset = r_inf - r0;
    let tp_cell = std::cell::RefCell::new(tp);
    let samples = drive(
        0.4,
        z0,
        z_hold,
        |n, x| {
            let x = if n == "axle.r[3]" { x - offset } else { x };
            tp_cell.borrow_mut().set(n, x)
        },
        |n, d| tp_cell.borrow_mut().set_derivatives(n, [d, 0.0]),
        || {
            let mut h = tp_cell.borrow_mut();
            h.step(DT).unwrap();
            vec![h.get("spin_rate"), h.get("vertical_load"), h.get("axle.f[3]"), h.get("longitudinal_force")]
        },
    );
    let tp_run = Run { samples, target_spin: SPEED / (r0 - deflection / 3.0) };
    let (t_fe, t_tp) = (run.spun_up() - 0.003, tp_run.spun_up() - 0.003);
    println!(
        "spin-up to 97 % of free rolling after touchdown (t = 3 ms): FE {:.1} ms, tire-point {:.1} ms; \
         tire-point mean load {:.0} N",
        1e3 * t_fe,
        1e3 * t_tp,
        tp_run.mean_load(0.05, 0.2)
    );
    // Both are friction-limited (I omega / (mu F_z R) ~ 25 ms at this load);
    // the FE adds the tread's shear compliance and the load ripple, so the
    // two agree within a factor 1.5, not exactly.
    assert!((t_fe / t_tp) > 1.0 / 1.5 && (t_fe / t_tp) < 1.5, "FE {t_fe} s vs tire-point {t_tp} s");
    // Rolling resistance, free rolling after the spin-up: the FE's comes
    // from its hysteresis (mass and contact damping), tire-point's from its
    // coefficient f_r = 0.02. The issue asks for the same sign and order of
    // magnitude: both drag, and their ratios of drag to load lie within a
    // factor 3 of each other (measured FE 0.035, tire-point 0.020).
    let fe_ratio = -run.mean(4, 0.3, duration) / run.mean_load(0.3, duration);
    let tp_ratio = -tp_run.mean(4, 0.3, 0.4) / tp_run.mean_load(0.3, 0.4);
    println!("rolling resistance (drag / load): FE {fe_ratio:.4}, tire-point {tp_ratio:.4}");
    assert!(fe_ratio > 0.0 && tp_ratio > 0.0, "both drag: FE {fe_ratio}, tire-point {tp_ratio}");
    assert!((fe_ratio / tp_ratio).max(tp_ratio / fe_ratio) < 3.0, "FE {fe_ratio} vs tire-point {tp_ratio}");
}
