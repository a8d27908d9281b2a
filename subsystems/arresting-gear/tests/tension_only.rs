//! Test 4: a slack purchase cable carries no force.

use tailhook_arresting_gear::rope::RopeLaw;
use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};

#[test]
fn the_rope_law_is_tension_only() {
    let rope = RopeLaw { ea: 45e6, bedding_strain: 0.002, length: 222.0 };
    for e in [-10.0, -1e-3, -1e-12, 0.0] {
        assert_eq!(rope.tension(e), 0.0);
        assert_eq!(rope.energy(e), 0.0);
    }
    assert!(rope.tension(1e-3) > 0.0);
    // The law is C1 at the bedding strain and its inverse returns the stretch.
    let et = 0.002 * 222.0;
    let below = rope.tension(et * (1.0 - 1e-9));
    let above = rope.tension(et * (1.0 + 1e-9));
    assert!((above - below).abs() < 1e-6 * above);
    for t in [1e3, 4e4, 4.5e4, 3e5] {
        assert!((rope.tension(rope.stretch(t)) / t - 1.0).abs() < 1e-12);
    }
}

#[test]
fn pushing_the_payout_in_leaves_the_gear_unloaded() {
    let mut gear = ArrestingGear::new(ArrestingGearParams::default()).unwrap();
    let rest = gear.report();
    // A pendant cannot push, but a caller that drives the payout inwards
    // (negative pull) compresses the purchase cable: it must go slack.
    for _ in 0..5000 {
        gear.step(1e-4, [-20e3, -5e3]);
        let r = gear.report();
        assert_eq!(r.purchase_tension, [0.0, 0.0]);
    }
    let r = gear.report();
    // The payout stops at battery (its stop: the pendant's terminal at the
    // deck sheave): 20 kN on the 1e9 N/m stop is 20 um.
    let u = gear.payout();
    assert!(u[0] < 0.0 && u[0] > -1e-4 && u[1] > -1e-4, "payout {u:?}");
    // Nothing behind the slack cable moved.
    assert_eq!(r.ram_stroke, rest.ram_stroke);
    assert_eq!(r.sheave_damper_stroke, rest.sheave_damper_stroke);
    assert_eq!(r.anchor_damper_stroke, rest.anchor_damper_stroke);
}

#[test]
fn the_unpulled_side_goes_slack_as_the_ram_strokes() {
    // Only side 0 pulls: the ram strokes, which pays in cable on side 1
    // (stretch u_1 - N x < 0): that cable must carry nothing.
    let p = ArrestingGearParams::default();
    let mut gear = ArrestingGear::new(p).unwrap();
    let mut max_other = 0.0f64;
    for _ in 0..20_000 {
        gear.step(1e-4, [150e3, 0.0]);
        max_other = max_other.max(gear.report().purchase_tension[1]);
    }
    let r = gear.report();
    println!("stroke {} m, tensions {:?}, side 1 max {max_other} N", r.ram_stroke, r.purchase_tension);
    assert!(r.ram_stroke > 0.1);
    // Exactly zero once slack; before the ram moved it could only see the
    // rest state (zero too).
    assert_eq!(max_other, 0.0);
    assert!(r.purchase_tension[0] > 0.0);
}
