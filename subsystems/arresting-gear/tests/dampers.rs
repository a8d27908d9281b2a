//! The damper sheaves and anchor dampers soften the engagement tension
//! spike (docs/parameters.md: "reduces peak cable tension").

mod common;

use tailhook_arresting_gear::ArrestingGearParams;
use tailhook_arresting_gear::damper::SpringDamper;

fn rigid(mass: f64) -> SpringDamper {
    SpringDamper {
        mass,
        stroke: 1e-9,
        preload: 0.0,
        stiffness: 0.0,
        damping: 0.0,
        stop_stiffness: 1e9,
        stop_damping: 1e5,
    }
}

#[test]
fn dampers_cut_the_pendant_tension_peak() {
    let with = common::matched(16500.0);
    let without = ArrestingGearParams { sheave_damper: rigid(300.0), anchor_damper: rigid(100.0), ..with };
    let thrust = 14e3 * common::G;
    let a = common::arrest(with, 16500.0, 60.0, thrust, 5e-5);
    let b = common::arrest(without, 16500.0, 60.0, thrust, 5e-5);
    println!(
        "pendant peak {} kN with dampers, {} kN rigid; purchase {} / {} kN; runout {} / {} m",
        a.peak_pendant_tension / 1e3,
        b.peak_pendant_tension / 1e3,
        a.peak_purchase_tension / 1e3,
        b.peak_purchase_tension / 1e3,
        a.runout,
        b.runout
    );
    // Measured 342 vs 465 kN (-26 %) for the pendant, 339 vs 390 kN for the
    // purchase cable; bounds -15 % and -5 % leave room for parameter
    // retuning but fail if the dampers stopped stroking.
    assert!(a.peak_pendant_tension < 0.85 * b.peak_pendant_tension);
    assert!(a.peak_purchase_tension < 0.95 * b.peak_purchase_tension);
    // Both still meet the runout.
    assert!(a.runout < 104.0 && b.runout < 104.0);
}
