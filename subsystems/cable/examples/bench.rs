//! Cost of the pendant: wall time per simulated second and element updates
//! per second for both levels at three mesh sizes: the settled pendant on
//! its supports, gear coupled, deck contact checked at every node and
//! sub-step (a few nodes by the sheaves rest on the deck), no hook or tire.
//!
//! `cargo run --release -p tailhook-cable --example bench`

use std::time::Instant;
use tailhook_arresting_gear::ArrestingGearParams;
use tailhook_cable::Pendant;
use tailhook_cable::contact::hook::upright_post;
use tailhook_cable::params::CableParams;

fn main() {
    println!("level         element  elements  sub-step     wall/sim-s   element-updates/s");
    for bending in [false, true] {
        for element in [0.1, 0.05, 0.025] {
            // Settled on its supports first (not timed), as a scenario starts.
            let p = CableParams { element_length: element, ..CableParams::default() };
            let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), bending, true).unwrap();
            let dt = pendant.stable_step();
            // About 3e8 element updates per case.
            let steps = (3e8 / pendant.rope.elements() as f64) as usize;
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
