//! Presses one FE tire onto the deck at constant axle speed and prints its
//! load against loaded radius. `cargo run --release -p tailhook-tire-fe
//! --example press -- NAME=VALUE ...` sets parameters (reals; ply_rating and
//! the element counts as whole numbers).

use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

fn main() {
    let mut h = UnitHarness::<TireFe>::new();
    let mut speed = 0.25;
    let mut depth = 0.13;
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').expect("NAME=VALUE");
        let x: f64 = v.parse().expect("a number");
        match k {
            "speed" => speed = x,
            "depth" => depth = x,
            _ if k == "ply_rating" || k.ends_with("_elements") => h.set_integer(k, x as i32),
            _ => h.set(k, x),
        }
    }
    let z0 = 0.5 * h.get("outside_diameter") + 0.02;
    for (i, c) in [1.0, 0.0, 0.0, 0.0].into_iter().enumerate() {
        h.set(&format!("axle.q[{}]", i + 1), c);
    }
    h.set("axle.r[3]", z0);
    h.initialize().unwrap();
    let r_inf = h.get("inflated_radius");
    println!(
        "inflated radius {r_inf:.4} m, tire mass {:.1} kg, rim inertia {:.3}, step {:.2e} s",
        h.get("tire_mass"),
        h.get("rim_inertia"),
        h.get("stable_step")
    );
    let dt = 1e-4;
    let mut next = 0.0;
    while h.get("deflection") < depth {
        let z = z0 - speed * h.t;
        h.set("axle.r[3]", z);
        h.set("axle.v[3]", -speed);
        h.set_derivatives("axle.r[3]", [-speed, 0.0]);
        h.step(dt).unwrap();
        if h.get("deflection") >= next {
            println!(
                "defl {:.4} m  loaded radius {:.4} m  load {:8.0} N  gas {:.4e} Pa  rim {:.0} N",
                h.get("deflection"),
                h.get("loaded_radius"),
                h.get("vertical_load"),
                h.get("gas_pressure"),
                h.get("rim_contact_force")
            );
            next += 0.005;
        }
    }
}
