//! Regression test for the bug "tire-fe handed over its step-end load":
//! the axle load was the rim force at the last sub-step, so the gear held a
//! sample of the tread's node-by-node impacts for the whole macro step, and
//! what the axle received depended on the step that sampled it.

mod common;

use common::Harness;
use nalgebra::Vector3;

/// Window of the comparison, s: 14 element passings of the nose tire at 60 m/s.
const WINDOW: f64 = 0.01;

/// The nose tire's set (scenarios/tires/22x6.6-10.toml).
fn nose_tire() -> Harness {
    let mut h = Harness::new();
    for (k, x) in [
        ("outside_diameter", 0.56388),
        ("section_width", 0.17272),
        ("rim_diameter", 0.254),
        ("rim_width", 0.14644),
        ("flange_height", 0.0254),
        ("rated_load", 53378.66),
        ("rated_pressure", 1.8615845e6),
        ("loaded_radius_rated", 0.23876),
        ("bottoming_load", 160135.98),
        ("loaded_radius_bottoming", 0.18288),
        ("inflation_pressure", 1.8615845e6),
        ("wheel_inertia", 0.92),
        ("sidewall_thickness", 0.014),
        ("mooney_rivlin_a", 1.05e6),
        ("mooney_rivlin_b", 0.2625e6),
    ] {
        h.set(k, x);
    }
    h.set_integer("ply_rating", 20);
    h
}

/// Rolls the nose tire at 60 m/s down to a fixed axle height 70 mm below
/// its inflated crown with macro step `step` (s); the mean axle force z of
/// each [`WINDOW`] from 0.2 to 0.3 s, N.
fn window_means(step: f64) -> Vec<f64> {
    let mut h = nose_tire();
    let speed = 60.0;
    let z0 = 0.5 * 0.56388 + 0.01;
    h.set_level_axle(0.0, z0, Vector3::new(speed, 0.0, 0.0));
    h.initialize().unwrap();
    let z_hold = h.get("inflated_radius") - 0.07;
    let sink = 0.5;
    let per_window = (WINDOW / step).round() as usize;
    let mut samples = Vec::new();
    for i in 0..(0.3 / step).round() as usize {
        let t = i as f64 * step;
        let z = (z0 - sink * t).max(z_hold);
        let vz = if z > z_hold { -sink } else { 0.0 };
        h.set_level_axle(speed * t, z, Vector3::new(speed, 0.0, vz));
        h.inner.set_derivatives("axle.r[1]", [speed, 0.0]);
        h.inner.set_derivatives("axle.r[3]", [vz, 0.0]);
        h.step(step).unwrap();
        if t + 0.5 * step >= 0.2 {
            samples.push(h.get("axle.f[3]"));
        }
    }
    samples.chunks(per_window).map(|w| w.iter().sum::<f64>() / w.len() as f64).collect()
}

/// The load a sub-stepped unit hands over must not depend on the macro
/// step that samples it: the nose tire rolling at about 105 kN, each 10 ms
/// window's mean axle force with 1 ms macro steps against 0.1 ms ones (the
/// landing scenarios'). Measured, the largest difference of the ten windows
/// is 0.96 % with the step means (the two runs' sub-steps differ, so their
/// ripples drift apart); with the step-end samples it was 7.4 % (the
/// tread's load ripples by 14 % rms at 1.3-1.5 kHz, and ten samples a
/// window miss its mean). Asserted 3 %.
#[test]
fn the_axle_load_does_not_depend_on_the_macro_step() {
    let fine = window_means(1e-4);
    let coarse = window_means(1e-3);
    assert_eq!(fine.len(), 10);
    assert_eq!(coarse.len(), 10);
    let mean = fine.iter().sum::<f64>() / 10.0;
    assert!(mean > 90e3 && mean < 120e3, "the load moved: {mean} N");
    let worst = fine.iter().zip(&coarse).map(|(f, c)| ((c - f) / f).abs()).fold(0.0, f64::max);
    println!("load {mean:.0} N, worst window {:.2} %", 100.0 * worst);
    assert!(worst < 0.03, "1 ms steps against 0.1 ms: {:.2} % in a window", 100.0 * worst);
}
