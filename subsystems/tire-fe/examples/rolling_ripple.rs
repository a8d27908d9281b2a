//! The ripple of an FE tire's loads rolling at constant axle height:
//! mean, rms about the mean and the extremes of the deck load and of the
//! axle's vertical force over the last 0.15 s of a 0.4 s roll. `cargo run
//! --release -p tailhook-tire-fe --example rolling_ripple -- speed=60
//! deflection=0.07 NAME=VALUE ...` (tire parameters; `_elements` and
//! ply_rating as integers).

use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

struct Stats {
    n: f64,
    sum: f64,
    sum2: f64,
    min: f64,
    max: f64,
}

impl Stats {
    fn new() -> Self {
        Self { n: 0.0, sum: 0.0, sum2: 0.0, min: f64::INFINITY, max: f64::NEG_INFINITY }
    }
    fn add(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sum2 += x * x;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }
    fn line(&self) -> String {
        let mean = self.sum / self.n;
        let rms = (self.sum2 / self.n - mean * mean).max(0.0).sqrt();
        format!(
            "mean {:.0} N, rms {:.0} N ({:.1} %), {:.0} .. {:.0} N",
            mean,
            rms,
            100.0 * rms / mean,
            self.min,
            self.max
        )
    }
}

fn main() {
    let (mut speed, mut deflection) = (60.0, 0.07);
    let mut h = UnitHarness::<TireFe>::new();
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').expect("NAME=VALUE");
        let x: f64 = v.parse().expect("a number");
        match k {
            "speed" => speed = x,
            "deflection" => deflection = x,
            _ if k == "ply_rating" || k.ends_with("_elements") => h.set_integer(k, x as i32),
            _ => h.set(k, x),
        }
    }
    h.set("axle.q[1]", 1.0);
    h.set("axle.v[1]", speed);
    let z0 = 0.5 * h.get("outside_diameter") + 0.01;
    h.set("axle.r[3]", z0);
    h.initialize().expect("initializes");
    let z_hold = h.get("inflated_radius") - deflection;
    let (dt, sink) = (1e-4, 0.5);
    let (mut load, mut axle) = (Stats::new(), Stats::new());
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
            load.add(h.get("vertical_load"));
            axle.add(h.get("axle.f[3]"));
        }
    }
    println!(
        "speed {speed} m/s, deflection {deflection} m; sub-step {:.2} us, tire {:.1} kg, last footprint {:.0} cm2",
        1e6 * h.get("stable_step"),
        h.get("tire_mass"),
        1e4 * h.get("contact_area")
    );
    println!("  deck load:  {}", load.line());
    println!("  axle force: {}", axle.line());
}
