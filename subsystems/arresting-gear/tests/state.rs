//! The gear as the cable unit uses it: a postcard round trip of its state
//! resumes bit for bit, and its stable step covers the caller's sub-steps.

use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};

#[test]
fn postcard_round_trip_resumes_identically() {
    let mut a = ArrestingGear::new(ArrestingGearParams::default()).unwrap();
    for n in 0..2000 {
        a.step(5e-5, [1e5 + n as f64 * 50.0, 9e4]);
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let mut b: ArrestingGear = postcard::from_bytes(&bytes).unwrap();
    for _ in 0..2000 {
        a.step(5e-5, [2e5, 1.8e5]);
        b.step(5e-5, [2e5, 1.8e5]);
    }
    assert_eq!(a.report(), b.report());
    assert_eq!(a.payout(), b.payout());
}

#[test]
fn stable_step_covers_the_callers_range_and_holds() {
    let p = ArrestingGearParams::default();
    let gear = ArrestingGear::new(p).unwrap();
    let h = gear.stable_step();
    println!("stable step {h} s, end mass {:?} kg", gear.end_mass());
    // The cable unit sub-steps at 1e-5..1e-4 s: the gear must not be the
    // limit there.
    assert!(h > 1e-4);
    // Stepping at 0.95 of it under a steady pull stays bounded, and a
    // caller step of 10 stable steps is sub-stepped and matches it closely.
    let mut fine = ArrestingGear::new(p).unwrap();
    let mut coarse = ArrestingGear::new(p).unwrap();
    for _ in 0..200 {
        for _ in 0..10 {
            fine.step(0.95 * h, [2e5, 2e5]);
        }
        coarse.step(9.5 * h, [2e5, 2e5]);
    }
    let (f, c) = (fine.report(), coarse.report());
    assert!(f.purchase_tension[0].is_finite() && f.purchase_tension[0] < 1e6);
    assert!((f.ram_stroke - c.ram_stroke).abs() < 1e-9 * f.ram_stroke.abs().max(1.0), "{f:?} vs {c:?}");
}
