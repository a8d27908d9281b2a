//! Wave speeds of the pendant chain (cable-string physics: no bending) from
//! front arrival times, against sqrt(EA/m) and sqrt(T/m), at three meshes.
//!
//! One end node is driven at a constant small velocity (a velocity step);
//! behind a front the particle velocity equals the drive's, so the front is
//! where a node's velocity reaches half of it (the midpoint of the lattice's
//! dispersed step front travels at the long-wave speed). The speed is the
//! distance between two sensors over the difference of their arrival times,
//! which cancels the start-up offset.

use nalgebra::Vector3;
use tailhook_cable::rope::Rope;

const EA: f64 = 40e6;
const M: f64 = 4.4;
const T0: f64 = 5e3;

/// A straight rope along y from 0 to `length` with the end at y = 0 driven
/// at `drive` (m/s); returns the arrival times at nodes nearest the lab
/// distances `sensors`, and the lab distance between those two nodes.
fn arrival_times(
    length: f64,
    element: f64,
    drive: Vector3<f64>,
    sensors: [f64; 2],
    component: usize,
) -> ([f64; 2], f64) {
    let n = (length / element).round() as usize;
    let mut rope = Rope::straight(Vector3::zeros(), Vector3::new(0.0, length, 0.0), n, EA, M, 0.0, T0);
    let spacing = length / n as f64;
    let idx = sensors.map(|s| (s / spacing).round() as usize);
    let dt = rope.stable_step(0.0);
    let half = 0.5 * drive[component].abs();
    let mut times = [f64::NAN; 2];
    let mut prev = [0.0; 2];
    let mut t = 0.0;
    rope.v[0] = drive;
    while times.iter().any(|x| x.is_nan()) {
        rope.internal_forces();
        // The held end node moves with its velocity, the drive.
        rope.step(dt, 0.0);
        t += dt;
        for k in 0..2 {
            let now = rope.v[idx[k]][component].abs();
            if times[k].is_nan() && now >= half {
                // Linear interpolation between the two half-step samples.
                times[k] = t - dt * (now - half) / (now - prev[k]);
            }
            prev[k] = now;
        }
        assert!(t < 10.0, "no arrival");
    }
    (times, (idx[1] - idx[0]) as f64 * spacing)
}

#[test]
fn longitudinal_wave_speed_is_sqrt_ea_over_m() {
    // In material coordinates the linear spring T = EA eps carries waves at
    // sqrt(EA / m0) exactly (m0 per unstretched metre); the sensors' lab
    // distances are divided by the pretension stretch 1 + T0/EA.
    let c = (EA / M).sqrt();
    let stretch = 1.0 + T0 / EA;
    let mut errors = Vec::new();
    for element in [0.2, 0.1, 0.05] {
        let (t, d) = arrival_times(100.0, element, Vector3::new(0.0, -0.1, 0.0), [20.0, 60.0], 1);
        let speed = d / stretch / (t[1] - t[0]);
        let err = (speed - c).abs() / c;
        println!("longitudinal: element {element} m: {speed:.1} m/s vs {c:.1} m/s, error {:.3} %", 100.0 * err);
        errors.push(err);
    }
    // 2 % at the finest (default) mesh, as issue 6 asks; the error must fall
    // with each refinement.
    assert!(errors[2] < 0.02, "{errors:?}");
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "error does not fall under refinement: {errors:?}");
}

#[test]
fn transverse_wave_speed_is_sqrt_t_over_m() {
    // Lab frame: mass per stretched metre m0 / (1 + eps0), so
    // c_t = sqrt(T0 (1 + eps0) / m0). Drive 0.01 m/s sideways: the strain it
    // adds, (v/c_t)^2 / 2 = 4e-8, is negligible against eps0 = 1.25e-4.
    let eps0 = T0 / EA;
    let c = (T0 * (1.0 + eps0) / M).sqrt();
    let mut errors = Vec::new();
    for element in [0.2, 0.1, 0.05] {
        let (t, d) = arrival_times(40.0, element, Vector3::new(0.01, 0.0, 0.0), [5.0, 15.0], 0);
        let speed = d / (t[1] - t[0]);
        let err = (speed - c).abs() / c;
        println!("transverse: element {element} m: {speed:.3} m/s vs {c:.3} m/s, error {:.3} %", 100.0 * err);
        errors.push(err);
    }
    assert!(errors[2] < 0.02, "{errors:?}");
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "error does not fall under refinement: {errors:?}");
}
