//! Rolling resistance and load ripple at 60 m/s and 45 mm against the
//! contact damping ratio and the mass damping (the two dissipations a
//! rolling FE tire has): mean longitudinal force over mean load and the
//! load's standard deviation over 0.1-0.2 s.
//!
//! `cargo run --release -p tailhook-tire-fe --example rolling_resistance`

use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

fn main() {
    println!("contact xi  mass damping 1/s   mean Fz N   Fx/Fz    Fz std/mean");
    for (xi, alpha) in [(0.2, 30.0), (0.05, 30.0), (0.0, 30.0), (0.05, 10.0), (0.05, 100.0)] {
        let mut h = UnitHarness::<TireFe>::new();
        h.set("contact_damping_ratio", xi);
        h.set("mass_damping", alpha);
        h.set("axle.q[1]", 1.0);
        h.set("axle.v[1]", 60.0);
        let z0 = 0.391;
        h.set("axle.r[3]", z0);
        h.initialize().expect("initializes");
        let z_hold = h.get("inflated_radius") - 0.045;
        let dt = 1e-4;
        let (mut fz, mut fz2, mut fx, mut n) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..2000 {
            let t = i as f64 * dt;
            let z = (z0 - 2.0 * t).max(z_hold);
            let vz = if z > z_hold { -2.0 } else { 0.0 };
            h.set("axle.r[1]", 60.0 * t);
            h.set("axle.r[3]", z);
            h.set("axle.v[3]", vz);
            h.set_derivatives("axle.r[1]", [60.0, 0.0]);
            h.set_derivatives("axle.r[3]", [vz, 0.0]);
            h.step(dt).expect("stable");
            if t > 0.1 {
                let z = h.get("vertical_load");
                fz += z;
                fz2 += z * z;
                fx += h.get("longitudinal_force");
                n += 1.0;
            }
        }
        let mean = fz / n;
        let std = (fz2 / n - mean * mean).max(0.0).sqrt();
        println!("{xi:>10} {alpha:>16} {mean:>11.0} {:>8.4} {:>12.3}", fx / n / mean, std / mean);
    }
}
