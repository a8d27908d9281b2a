//! The rebound rig both hook levels are driven through in their tests.

use tailhook_interfaces::Unit;
use tailhook_interfaces::harness::UnitHarness;

/// Peak tip height after the hook leaves the deck when the pivot flies at
/// 60 m/s and sinks at `sink` m/s from 1.7 m (the tip then 0.125 m above the
/// deck, the hook on its down stop) until it is 1.45 m up, then holds its
/// height. The hook hits the deck at 1.575 m and is swung up by the last
/// 0.125 m of sink; when the pivot stops the hook keeps that rate and flies
/// off the deck. 0.8 s at 0.1 ms macro steps.
pub fn rebound_peak<U: Unit>(sink: f64) -> f64 {
    let mut rig = UnitHarness::<U>::new();
    rig.set("initial_theta", 75f64.to_radians());
    rig.set_vec("pivot.r", &[0.0, 0.0, 1.7]);
    rig.set_vec("pivot.v", &[60.0, 0.0, -sink]);
    rig.initialize().unwrap();
    let h = 1e-4;
    let z_hold = 1.45;
    let (mut x, mut z) = (0.0, 1.7);
    let (mut hit, mut left_deck) = (false, false);
    let mut peak: f64 = 0.0;
    for _ in 0..8000 {
        let vz = if z > z_hold { -sink } else { 0.0 };
        rig.set_vec("pivot.r", &[x, 0.0, z]);
        rig.set_vec("pivot.v", &[60.0, 0.0, vz]);
        rig.set_derivatives("pivot.r[1]", [60.0, 0.0]);
        rig.set_derivatives("pivot.r[3]", [vz, 0.0]);
        rig.step(h).unwrap();
        x += 60.0 * h;
        z = (z + vz * h).max(z_hold);
        let touching = rig.get("in_contact") > 0.5;
        hit |= touching;
        left_deck |= hit && vz == 0.0 && !touching;
        if left_deck {
            peak = peak.max(rig.get("tip_height"));
        }
    }
    assert!(hit && left_deck, "sink {sink}: the hook must hit and rebound");
    peak
}
