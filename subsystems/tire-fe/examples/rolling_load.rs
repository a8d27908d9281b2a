//! Mean deck load and crown height of an FE tire rolling at constant axle
//! height against the same tire pressed statically to the same deflection
//! (how much the rolling itself adds), and the ripple of the rolling load
//! (rms about its mean of the deck load and of the axle's vertical force,
//! sampled every 0.1 ms macro step). `cargo run --release -p
//! tailhook-tire-fe --example rolling_load -- speed=60 deflection=0.045
//! NAME=VALUE ...` (tire parameters, reals; ply_rating as a number). With
//! `bearing_friction_torque=1e7` the wheel is held and the tire skids
//! instead (the drag is then the friction's).

use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

/// Means over the last 0.15 s: deck load, crown height, drag (N, m, N),
/// and the rms of the deck load and of the axle force z about their means, N.
struct Rolled {
    load: f64,
    top: f64,
    drag: f64,
    load_rms: f64,
    axle_rms: f64,
}

fn run(args: &[(String, f64)], speed: f64, deflection: f64) -> Rolled {
    let mut h = UnitHarness::<TireFe>::new();
    for (k, x) in args {
        if k == "ply_rating" || k.ends_with("_elements") { h.set_integer(k, *x as i32) } else { h.set(k, *x) }
    }
    h.set("axle.q[1]", 1.0);
    h.set("axle.v[1]", speed);
    let z0 = 0.5 * h.get("outside_diameter") + 0.01;
    h.set("axle.r[3]", z0);
    h.initialize().expect("initializes");
    let z_hold = h.get("inflated_radius") - deflection;
    let (dt, sink) = (1e-4, 0.5);
    let (mut fz, mut fx, mut top, mut n) = (0.0, 0.0, 0.0, 0.0);
    let (mut fz2, mut az, mut az2) = (0.0, 0.0, 0.0);
    for i in 0..4000 {
        let t = i as f64 * dt;
        let z = (z0 - sink * t).max(z_hold);
        let vz = if z > z_hold { -sink } else { 0.0 };
        h.set("axle.r[1]", speed * t);
        h.set("axle.r[3]", z);
        h.set("axle.v[3]", vz);
        h.set_derivatives("axle.r[1]", [speed, 0.0]);
        h.set_derivatives("axle.r[3]", [vz, 0.0]);
        h.step(dt).expect("stable");
        if t > 0.25 {
            let (load, axle) = (h.get("vertical_load"), h.get("axle.f[3]"));
            fz += load;
            fz2 += load * load;
            az += axle;
            az2 += axle * axle;
            fx += h.get("longitudinal_force");
            top += h.get("profile_z[28]");
            n += 1.0;
        }
    }
    let rms = |sum: f64, sum2: f64| (sum2 / n - (sum / n).powi(2)).max(0.0).sqrt();
    Rolled { load: fz / n, top: top / n, drag: fx / n, load_rms: rms(fz, fz2), axle_rms: rms(az, az2) }
}

fn main() {
    let mut speed = 60.0;
    let mut deflection = 0.045;
    let mut args = Vec::new();
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').expect("NAME=VALUE");
        let x: f64 = v.parse().expect("a number");
        match k {
            "speed" => speed = x,
            "deflection" => deflection = x,
            _ => args.push((k.to_string(), x)),
        }
    }
    let still = run(&args, 0.0, deflection);
    let rolling = run(&args, speed, deflection);
    println!(
        "deflection {deflection} m: static {:.0} N, rolling at {speed} m/s {:.0} N ({:+.1} %), drag {:.0} N; \
         crown top {:.4} -> {:.4} m; rolling load ripple (rms) {:.1} %, axle force {:.1} %",
        still.load,
        rolling.load,
        100.0 * (rolling.load / still.load - 1.0),
        rolling.drag,
        still.top,
        rolling.top,
        100.0 * rolling.load_rms / rolling.load,
        100.0 * rolling.axle_rms / rolling.load
    );
}
