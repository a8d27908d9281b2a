//! Regression (payout past battery): an engagement that loses the pendant
//! leaves the gear to retract it. The accumulator drives the ram back to
//! battery, the purchase cable goes slack at the ram's stop, and the payout
//! used to run on inwards at the retraction's speed (-12 m/s at 18:1), so
//! the pendant's lead element, of rest length lead + payout, turned
//! negative and the pendant blew up (3e10 N at d = 8 m, 4 deg of roll, with
//! a square 120 mm lip). The payout now has a stop at battery.

use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};

/// 300 kN on both sides for 0.4 s pays out metres of cable; then the
/// pendant lets go (no pull) for 3 s. The payout comes back, meets its stop
/// at battery and goes no more than 10 mm inside it (measured 5 mm: the
/// 1e9 N/m stop against the payout mass at the retraction's speed), ends
/// within 0.5 m of battery creeping in at under 1 cm/s (measured 0.31 m at
/// 0.8 mm/s: it rebounds off the stop and the slack purchase cable holds
/// nothing, so only the pendant end's own mass moves), and the ledger
/// closes within 2e-5 of the work in (measured 8.4e-6): the design-arrest
/// test's 1e-6 is for smooth springs, whose leapfrog error is O(h^2) a
/// step, while a 1e9 N/m stop met and left inside a sub-step books O(h).
#[test]
fn a_released_payout_retracts_to_battery_and_stops() {
    let mut gear = ArrestingGear::new(ArrestingGearParams::default()).unwrap();
    let dt = 5e-5;
    for _ in 0..8000 {
        gear.step(dt, [3e5, 3e5]);
    }
    let out = gear.payout();
    assert!(out[0] > 2.0, "paid out {out:?}");
    let (mut lowest, mut fastest) = (f64::INFINITY, 0.0f64);
    for _ in 0..60_000 {
        gear.step(dt, [0.0, 0.0]);
        lowest = lowest.min(gear.payout()[0].min(gear.payout()[1]));
        fastest = fastest.max(gear.payout_rate()[0].abs());
    }
    let (u, v) = (gear.payout(), gear.payout_rate());
    let l = gear.report().energy;
    println!("paid out {out:?}, lowest {lowest} m, fastest {fastest} m/s, end {u:?} at {v:?}; {l:#?}");
    assert!(lowest > -0.01, "the payout went {lowest} m past battery");
    assert!(u.iter().all(|x| (-0.01..0.5).contains(x)) && v.iter().all(|x| x.abs() < 0.01), "end {u:?} at {v:?}");
    assert!((l.residual() / l.work_in).abs() < 2e-5, "residual {} of {}", l.residual(), l.work_in);
}
