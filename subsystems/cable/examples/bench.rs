//! Cost of the pendant: wall time per simulated second and element updates
//! per second for both levels at three mesh sizes: the settled pendant on
//! its supports, gear coupled, deck contact checked at every node and
//! sub-step (a few nodes by the sheaves rest on the deck), no hook or tire.
//!
//! `cargo run --release -p tailhook-cable --example bench`; `-- 1e7` sets
//! the element updates per case (default 3e8), `-- 1e7 fe 0.05` runs one
//! case (for `valgrind --tool=callgrind`, whose instruction counts repeat
//! where this VM's wall times vary by 2x).

use std::time::Instant;
use tailhook_arresting_gear::ArrestingGearParams;
use tailhook_cable::Pendant;
use tailhook_cable::contact::hook::upright_post;
use tailhook_cable::params::CableParams;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let updates: f64 = args.first().map_or(3e8, |a| a.parse().expect("element updates per case, a number"));
    let levels: Vec<bool> = match args.get(1).map(String::as_str) {
        None => vec![false, true],
        Some("fe") => vec![true],
        Some("string") => vec![false],
        Some(other) => panic!("level {other}: expected fe or string"),
    };
    let elements: Vec<f64> = match args.get(2) {
        None => vec![0.1, 0.05, 0.025],
        Some(e) => vec![e.parse().expect("element length, m")],
    };
    println!("level         element  elements  sub-step     wall/sim-s   element-updates/s");
    for &bending in &levels {
        for &element in &elements {
            // Settled on its supports first (not timed), as a scenario starts.
            let p = CableParams { element_length: element, ..CableParams::default() };
            let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), bending, true).unwrap();
            let dt = pendant.stable_step();
            let steps = (updates / pendant.rope.elements() as f64) as usize;
            let start = Instant::now();
            for _ in 0..steps {
                pendant.substep(dt, None, &[None, None, None]);
            }
            let wall = start.elapsed().as_secs_f64();
            let simulated = steps as f64 * dt;
            println!(
                "{:<13} {:>6.3} m {:>9} {:>9.3e} s {:>9.3} s {:>15.3e}",
                if bending { "cable-fe" } else { "cable-string" },
                element,
                pendant.rope.elements(),
                dt,
                wall / simulated,
                (steps * pendant.rope.elements()) as f64 / wall
            );
        }
    }
}
