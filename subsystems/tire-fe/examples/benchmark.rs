//! Cost of the FE tire: wall time per simulated second, the CFL sub-step and
//! hexahedron updates per second at three mesh sizes, rolling at 60 m/s
//! under about 75 kN (touchdown at 2 m/s sink, then held at 45 mm).
//!
//! `cargo run --release -p tailhook-tire-fe --example benchmark [simulated seconds, default 0.2]`

use std::time::Instant;
use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

fn main() {
    let duration: f64 = std::env::args().nth(1).map_or(0.2, |a| a.parse().expect("simulated seconds"));
    println!(
        "mesh (around x across x through)  hexahedra  CFL step   sub-steps/s  wall per simulated s  hex updates/s"
    );
    for (nc, na, nt, target) in [(32, 8, 2, 0.0), (40, 10, 2, 0.0), (40, 10, 2, 2e-5), (64, 12, 3, 0.0)] {
        let mut h = UnitHarness::<TireFe>::new();
        h.set_integer("circumferential_elements", nc);
        h.set_integer("across_elements", na);
        h.set_integer("thickness_elements", nt);
        h.set("target_step", target);
        h.set("axle.q[1]", 1.0);
        h.set("axle.v[1]", 60.0);
        let z0 = 0.391;
        h.set("axle.r[3]", z0);
        h.initialize().expect("initializes");
        let z_hold = h.get("inflated_radius") - 0.045;
        let step = h.get("stable_step");
        let dt = 1e-4;
        let n = (duration / dt).round() as usize;
        let wall = Instant::now();
        let (mut load, mut samples) = (0.0, 0);
        for i in 0..n {
            let t = i as f64 * dt;
            let z = (z0 - 2.0 * t).max(z_hold);
            let vz = if z > z_hold { -2.0 } else { 0.0 };
            h.set("axle.r[1]", 60.0 * t);
            h.set("axle.r[3]", z);
            h.set("axle.v[3]", vz);
            h.set_derivatives("axle.r[1]", [60.0, 0.0]);
            h.set_derivatives("axle.r[3]", [vz, 0.0]);
            h.step(dt).expect("stable");
            if t > 0.5 * duration {
                load += h.get("vertical_load");
                samples += 1;
            }
        }
        let wall = wall.elapsed().as_secs_f64();
        let substeps = (dt / step).ceil() / dt;
        let hexes = (nc * na * nt) as f64;
        let scaling =
            if target > 0.0 { format!(" (mass scaled, +{:.1} kg)", h.get("added_mass")) } else { String::new() };
        println!(
            "{nc:>4} x {na:>2} x {nt}{scaling:<22} {hexes:>9} {step:>9.3e} s {substeps:>10.0} {:>14.1} s {:>16.3e}   mean load {:.0} N",
            wall / duration,
            hexes * substeps * duration / wall,
            load / samples as f64
        );
    }
}
