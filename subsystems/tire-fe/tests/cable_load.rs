//! The arresting cable's load goes onto the tread: pressed up at the bottom
//! of a tire held clear of the deck, the tread gives way locally and the
//! axle carries the load through the carcass, the gas and the rubber.

mod common;

use common::Harness;
use nalgebra::Vector3;

/// Axle 0.5 m above the deck (the tire clears it), a load pushing straight
/// up through the centre (the cable under the wheel) ramped to 5 kN over
/// 0.1 s and held 0.2 s. Then the tire pushes the axle up by the 5 kN
/// (static balance: the mean over the last 0.1 s within 3 %, what is left
/// of the tire's ringing), and its lowest point has moved up by 1-30 mm (a
/// local dent of the crown). Without the load the lowest point stays at the
/// inflated radius within 0.5 mm.
#[test]
#[ignore = "slow (17 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn a_cable_load_dents_the_tread_and_reaches_the_axle() {
    let settle = |force: f64| {
        let mut h = Harness::new();
        h.set_level_axle(0.0, 0.5, Vector3::zeros());
        h.set_vec3("cable.f", Vector3::zeros());
        h.set_vec3("cable.m", Vector3::zeros());
        h.initialize().unwrap();
        let mut mean = 0.0;
        for i in 0..3000 {
            let t = i as f64 * 1e-4;
            h.set_vec3("cable.f", Vector3::new(0.0, 0.0, force * (t / 0.1).min(1.0)));
            h.step(1e-4).unwrap();
            if i >= 2000 {
                mean += h.get("axle.f[3]") / 1000.0;
            }
        }
        (mean, h.get("inflated_radius") - h.get("loaded_radius"))
    };
    let (free_force, free_dent) = settle(0.0);
    println!("no load: axle force {free_force:.1} N, dent {free_dent:.5} m");
    assert!(free_dent.abs() < 5e-4, "{free_dent}");
    let (force, dent) = settle(5e3);
    println!("5 kN up at the bottom: axle force {force:.1} N, dent {dent:.5} m");
    assert!((force / 5e3 - 1.0).abs() < 0.03, "axle force {force} N");
    assert!((1e-3..0.03).contains(&dent), "dent {dent} m");
}
