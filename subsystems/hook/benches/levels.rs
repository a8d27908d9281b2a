//! Cost of the two hook levels: wall time per simulated second on the
//! rebound rig (pivot at 60 m/s sinking at 4 m/s onto the deck, 0.5 s
//! simulated at 0.1 ms macro steps), the FE level at three mesh sizes, with
//! the stable (CFL) sub-step it chose and element updates per second.
//!
//! `cargo bench -p tailhook-hook --bench levels` prints a table; no
//! assertion (figures vary about 20 % run to run on a shared machine).

use std::time::Instant;
use tailhook_hook::{HookFe, HookRigid};
use tailhook_interfaces::Unit;
use tailhook_interfaces::harness::UnitHarness;

const SIMULATED: f64 = 0.5;
const MACRO_STEP: f64 = 1e-4;

/// Drives the rig; returns (wall seconds, sub-steps per macro step).
fn drive<U: Unit>(rig: &mut UnitHarness<U>, substeps: impl Fn(&UnitHarness<U>) -> f64) -> (f64, f64) {
    let (mut x, mut z) = (0.0, 1.7);
    let start = Instant::now();
    let steps = (SIMULATED / MACRO_STEP).round() as usize;
    for _ in 0..steps {
        let vz = if z > 1.45 { -4.0 } else { 0.0 };
        rig.set_vec("pivot.r", &[x, 0.0, z]);
        rig.set_vec("pivot.v", &[60.0, 0.0, vz]);
        rig.set_derivatives("pivot.r[1]", [60.0, 0.0]);
        rig.set_derivatives("pivot.r[3]", [vz, 0.0]);
        rig.step(MACRO_STEP).expect("bench step");
        x += 60.0 * MACRO_STEP;
        z = (z + vz * MACRO_STEP).max(1.45);
    }
    (start.elapsed().as_secs_f64(), substeps(rig))
}

fn main() {
    println!("{:<28} {:>10} {:>12} {:>12} {:>16}", "level", "elements", "wall/sim s", "CFL step s", "elem updates/s");
    let mut rigid = UnitHarness::<HookRigid>::new();
    rigid.set("initial_theta", 75f64.to_radians());
    rigid.set_vec("pivot.r", &[0.0, 0.0, 1.7]);
    rigid.initialize().unwrap();
    let (wall, _) = drive(&mut rigid, |_| 0.0);
    println!("{:<28} {:>10} {:>12.4} {:>12} {:>16}", "hook-rigid (RK4)", "-", wall / SIMULATED, "-", "-");
    for (shank, head) in [(6, 1), (12, 1), (24, 2)] {
        let mut fe = UnitHarness::<HookFe>::new();
        fe.set("initial_theta", 75f64.to_radians());
        fe.set_integer("shank_elements", shank);
        fe.set_integer("head_elements", head);
        fe.set_vec("pivot.r", &[0.0, 0.0, 1.7]);
        fe.set_vec("pivot.v", &[60.0, 0.0, -4.0]);
        fe.initialize().unwrap();
        let elements = fe.get("element_count");
        let (wall, substeps) = drive(&mut fe, |r| r.get("substeps"));
        let updates = elements * substeps * (SIMULATED / MACRO_STEP) / wall;
        println!(
            "{:<28} {:>10} {:>12.4} {:>12.3e} {:>16.3e}",
            format!("hook-fe ({shank} shank, {head}/head region)"),
            elements,
            wall / SIMULATED,
            fe.get("stable_step"),
            updates
        );
    }
}
