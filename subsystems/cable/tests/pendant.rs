//! The pendant on its supports: static shape against the catenary, energy
//! conservation without damping, and the refusal of bad parameters.

use tailhook_arresting_gear::ArrestingGearParams;
use tailhook_cable::contact::hook::upright_post;
use tailhook_cable::params::CableParams;
use tailhook_cable::{CableString, Pendant};
use tailhook_interfaces::harness::UnitHarness;

#[test]
fn static_sag_between_supports_matches_the_catenary() {
    // Settled long enough that the slowest span mode (about 15 rad/s at
    // alpha = 30 1/s) has decayed by e^-20 or more.
    let p = CableParams { settle_time: 3.0, ..CableParams::default() };
    let pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), false, false).unwrap();
    let rope = &pendant.rope;
    let (a, b) = (pendant.supports.node[1], pendant.supports.node[2]);
    let mid = (a + b) / 2;
    let (za, zb, zm) = (rope.x[a].z, rope.x[b].z, rope.x[mid].z);
    let sag = 0.5 * (za + zb) - zm;
    // The horizontal tension H is constant along an unloaded span; the
    // weight per lab metre is m0 g / (1 + eps).
    let mut r = rope.clone();
    r.internal_forces();
    let e = mid;
    let d = r.x[e + 1] - r.x[e];
    let h = r.tension[e] * d.y.abs() / d.norm();
    let eps = d.norm() / r.rest[e] - 1.0;
    let w = p.mass_per_length * p.gravity / (1.0 + eps);
    let span = rope.x[b].y - rope.x[a].y;
    let catenary = h / w * ((w * span / (2.0 * h)).cosh() - 1.0);
    let err = (sag - catenary).abs() / catenary;
    println!(
        "sag between supports 2-3 (span {span:.3} m, H = {h:.1} N): {:.3} mm vs catenary {:.3} mm, error {:.3} %; \
         cable bottom at mid-span {:.1} mm, support forces {:?}",
        1e3 * sag,
        1e3 * catenary,
        100.0 * err,
        1e3 * (zm - p.radius()),
        pendant.supports.force
    );
    // Measured 7e-5 (issue 6 asked 1 %): the lumped chain's polygon lies on
    // the parabola through its vertices (equal nodal loads), which departs
    // from the catenary by (w s / H)^2 / 48 ~ 1e-4 here; bound 7e-4.
    assert!(err < 7e-4, "sag error {err}");
    // The Navy limit: cable bottom at least 51 mm above the deck at its lowest point.
    assert!(zm - p.radius() > 0.051);
}

/// Drops the pendant (string or fe) from level with the saddles onto its
/// supports and the deck with every dissipation off, and returns the
/// largest |energy residual| over the largest kinetic energy.
fn energy_drift(bending: bool) -> (f64, f64) {
    let mut p = CableParams { settle_time: 0.0, support_damping: 0.0, axial_damping: 0.0, ..CableParams::default() };
    p.deck.damping_ratio = 0.0;
    p.deck.friction = 0.0;
    let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), bending, false).unwrap();
    let dt = pendant.stable_step();
    let steps = (0.5 / dt) as usize;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        pendant.substep(dt, None, &[None, None, None]);
        worst = worst.max(pendant.energy_residual().abs());
        peak = peak.max(pendant.stored().kinetic);
    }
    (worst, peak)
}

#[test]
fn energy_is_conserved_without_damping() {
    for bending in [false, true] {
        let (worst, peak) = energy_drift(bending);
        println!(
            "energy ({}): largest |residual| {worst:.3e} J over 0.5 s, peak kinetic {peak:.3e} J, ratio {:.2e}",
            if bending { "cable-fe" } else { "cable-string" },
            worst / peak
        );
        // The central difference conserves a shadow energy; the half-step
        // kinetic energy differs from it by O(omega dt) of the fastest
        // excited mode's share, and the penalty contacts' on/off switching
        // adds O(dt) per impact. Measured 6.6e-4 of the peak kinetic energy
        // for the string, 6.1e-3 for cable-fe (whose bending modes are the
        // fastest); bounds 6e-3 and 1.2e-2.
        let bound = if bending { 1.2e-2 } else { 6e-3 };
        assert!(worst < bound * peak, "residual {worst} J vs peak kinetic {peak} J");
    }
}

fn init_error(set: impl Fn(&mut UnitHarness<CableString>)) -> String {
    let mut h = UnitHarness::<CableString>::new();
    h.set("settle_time", 0.0);
    set(&mut h);
    h.initialize().expect_err("bad parameter accepted").message
}

#[test]
fn bad_parameters_are_refused_with_the_parameter_named() {
    let e = init_error(|h| h.set("axial_stiffness", 0.0));
    assert!(e.contains("\"axial_stiffness\" = 0") && e.contains("EA > 0"), "{e}");
    let e = init_error(|h| h.set("axial_stiffness", -4e7));
    assert!(e.contains("\"axial_stiffness\""), "{e}");
    let e = init_error(|h| h.set("support_y[1]", -18.5));
    assert!(e.contains("\"support_y[1]\" = -18.5") && e.contains("inside the span"), "{e}");
    let e = init_error(|h| h.set("gear.half_span", 10.0));
    assert!(e.contains("\"support_y[1]\" = -10.8"), "supports outside a narrower span: {e}");
    let e = init_error(|h| h.set_integer("gear.reeving_ratio", 0));
    assert!(e.contains("\"gear.reeving_ratio\" = 0"), "{e}");
    let e = init_error(|h| h.set("mass_per_length", f64::NAN));
    assert!(e.contains("\"mass_per_length\""), "{e}");
}

/// The head's shape comes from the head node's inputs (the hook publishes
/// it); one that is not a shape is refused at the step that would use it,
/// naming the input and where it should come from.
#[test]
fn a_head_shape_with_a_zero_radius_is_refused_naming_the_input() {
    let mut h = UnitHarness::<CableString>::new();
    h.set("settle_time", 0.0);
    let post = upright_post();
    let flat = |f: fn(&tailhook_interfaces::contact_geometry::Capsule) -> [f64; 3]| {
        post.capsules.iter().flat_map(f).collect::<Vec<f64>>()
    };
    h.set_vec("head.capsule_a", &flat(|c| c.a));
    h.set_vec("head.capsule_b", &flat(|c| c.b));
    h.set_vec("head.capsule_radius", &[0.02, 0.0, 0.02, 0.02]);
    h.set_vec("head.q", &[1.0, 0.0, 0.0, 0.0]);
    h.set_vec("head.r", &[-5.0, 0.0, 0.5]);
    h.initialize().expect("the shape is checked where it is used");
    let e = h.step(1e-4).expect_err("zero radius accepted").message;
    assert!(e.contains("head.capsule_radius[2]") && e.contains("join cable.head"), "{e}");
}

#[test]
fn the_cable_slaps_the_deck_and_rebounds() {
    // Seed fig. 15: a wave drives the cable onto the deck and it rebounds.
    // The settled span between supports 2 and 3 is thrown down at 3 m/s; the
    // deck's penalty law must stop it (the bottom stays within 5 mm of the
    // deck surface: the 1e7 N/m penalty under a 0.22 kg node at 3 m/s
    // gives v sqrt(m/k) = 0.4 mm plus the span's tension pulling down), take
    // energy out (damping ratio 0.2) and let it rebound: the stretched span
    // springs back up off the deck.
    let p = CableParams::default();
    let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), true, false).unwrap();
    let (a, b) = (pendant.supports.node[1], pendant.supports.node[2]);
    let mid = (a + b) / 2;
    for i in a + 1..b {
        pendant.rope.v[i].z = -3.0;
    }
    let dt = pendant.stable_step();
    let (mut lowest, mut peak_deck, mut rebound, mut lift) = (f64::INFINITY, 0.0f64, 0.0f64, 0.0f64);
    let mut touched = false;
    for _ in 0..(0.1 / dt) as usize {
        pendant.substep(dt, None, &[None, None, None]);
        let z = pendant.rope.x[mid].z - p.radius();
        lowest = lowest.min(z);
        peak_deck = peak_deck.max(pendant.deck.normal_force);
        touched |= z < 0.0;
        if touched {
            rebound = rebound.max(pendant.rope.v[mid].z);
            lift = lift.max(z);
        }
    }
    println!(
        "deck slap: lowest mid-span bottom {:.2} mm, peak deck force {peak_deck:.0} N, rebound speed {rebound:.2} m/s, \
         lifts {:.1} mm off the deck, deck dissipated {:.2} J",
        1e3 * lowest,
        1e3 * lift,
        pendant.ledger.dissipated_deck
    );
    assert!(touched && lowest > -5e-3, "lowest {lowest}");
    // Measured 90.0 kN: within a factor of two.
    assert!((45e3..180e3).contains(&peak_deck), "peak deck force {peak_deck} N");
    assert!(rebound > 0.1 && lift > 0.01, "rebound {rebound} m/s, lift {lift} m");
    assert!(pendant.ledger.dissipated_deck > 0.0);
}

/// Issue 15, item 1 (regression: the gear used to start with its purchase
/// cables just taut, and the pendant's pretension paid out through the
/// sheaves: 16 mm by 0.086 s, 50 mm by 0.3 s, the centre tension 0 from 26
/// ms). A pendant at rest with the MK7-3 gear on its ends: `pretension` is
/// the settled centre tension (within the settling's 0.2 % at t = 0), and
/// over 1 s it stays within 2 % of it (measured 0.16 % at 5 kN, the issue's
/// bound) with no payout at either sheave: measured 0.8 um at 20 kN, bound
/// 10 um (the issue asked under 1 mm).
#[test]
fn a_pretensioned_pendant_holds_at_battery() {
    for pretension in [5e3, 20e3] {
        let p = CableParams { pretension, ..CableParams::default() };
        let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), true, true).unwrap();
        let centre = pendant.rope.elements() / 2;
        let dt = pendant.stable_step();
        let steps = (1.0 / dt).ceil() as usize;
        let (mut worst_tension, mut worst_payout) = (0.0f64, 0.0f64);
        let mut t0 = None;
        for _ in 0..steps {
            pendant.substep(dt, None, &[None, None, None]);
            let t = pendant.rope.tension[centre];
            t0.get_or_insert(t);
            worst_tension = worst_tension.max((t / pretension - 1.0).abs());
            let u = pendant.gear.as_ref().unwrap().payout();
            worst_payout = worst_payout.max(u[0].abs()).max(u[1].abs());
        }
        println!(
            "pretension {pretension} N: centre tension at start {:.1} N, largest deviation over 1 s {:.3} %, \
             largest payout {:.3} um",
            t0.unwrap(),
            100.0 * worst_tension,
            1e6 * worst_payout
        );
        assert!((t0.unwrap() / pretension - 1.0).abs() < 2e-3 + 1e-4, "settled {} N", t0.unwrap());
        assert!(worst_tension < 0.02, "centre tension off by {worst_tension}");
        assert!(worst_payout < 1e-5, "payout {worst_payout} m");
    }
}

/// The pendant settles at a soft axial stiffness (1 % strain at its
/// pretension) and is then given the rest lengths that carry the settled
/// tensions at its real EA (`Pendant::settle_to_pretension`). If that
/// hand-over left any force out of balance, the pendant at rest with its
/// gear would move off its settled shape at once. Measured: the largest
/// node movement over 0.2 s is 8.0 um with the hand-over (2.2 um when the
/// whole settling ran at the real EA, in 5x the steps; the centre node
/// 10 um higher); with the soft settling's rest lengths kept at the real EA
/// it is 69 mm. A pendant set to no pretension (softened by its weight
/// instead, and lying on the deck at mid-span as before) moves 5.0 um.
/// Asserted 50 um.
#[test]
fn the_settled_pendant_rests_at_its_real_stiffness() {
    for pretension in [CableParams::default().pretension, 0.0] {
        let p = CableParams { pretension, ..CableParams::default() };
        let mut pendant = Pendant::new(p, ArrestingGearParams::default(), upright_post(), true, true).unwrap();
        let x0 = pendant.rope.x.clone();
        let dt = pendant.stable_step();
        let mut worst = 0.0f64;
        for _ in 0..(0.2 / dt).ceil() as usize {
            pendant.substep(dt, None, &[None, None, None]);
            let moved = pendant.rope.x.iter().zip(&x0).map(|(x, x0)| (x - x0).norm()).fold(0.0, f64::max);
            worst = worst.max(moved);
        }
        let centre = pendant.rope.tension[pendant.rope.elements() / 2];
        println!(
            "pretension {pretension} N: centre {centre:.0} N, largest node movement over 0.2 s {:.2} um",
            1e6 * worst
        );
        assert!(worst < 5e-5, "pretension {pretension} N: the settled pendant moved {worst} m");
    }
}
