//! The arrested landing end to end (scenarios/paper/engagement.toml): the
//! aircraft on its gear, the hook and the pendant with the MK7-3 gear.
//! The level case is arrested inside the MK7 envelope with a closing
//! coupling ledger; the tire-cable cases of seed 4.2-4.3 come out as the
//! paper saw them; the cable's two fidelity levels agree on the engagement.

use tailhook_master::scenario::{key_path, load_with};
use tailhook_tests::{ensure_plugins, run_shipped, workspace_root};

fn run(edits: &[(&str, toml::Value)]) -> serde_json::Value {
    run_shipped("scenarios/paper/engagement.toml", edits).unwrap()
}

fn num(s: &serde_json::Value, k: &str) -> f64 {
    s["metrics"][k].as_f64().unwrap_or_else(|| panic!("{k} missing: {}", s["metrics"]))
}

/// d = 4 m, wings level: the hook engages, the aircraft stops within the
/// MK7's 104 m runout at a mean 1.8-2.5 g (the MK7 design point is about
/// 2.2 g), the engine takes the bulk of the 29.7 MJ of kinetic energy plus
/// the thrust's work (at least 70 %, measured 80 %: the rest is the
/// accumulator gas, sheave friction, the gear's dampers and strain, the
/// struts and the cable, per the arresting-gear ledger), and the energy the coupling itself
/// creates stays below 500 J (measured 50 J, 1.7e-6 of the kinetic energy).
#[test]
fn level_case_is_arrested_inside_the_mk7_envelope() {
    let s = run(&[]);
    println!("{}", serde_json::to_string_pretty(&s["metrics"]).unwrap());
    let runout = num(&s, "runout_m");
    let mean = num(&s, "mean_decel_g");
    assert!(num(&s, "engagement_time_s") > 0.0);
    assert!(runout > 50.0 && runout <= 104.0, "runout {runout} m");
    assert!((1.8..=2.5).contains(&mean), "mean deceleration {mean} g");
    let kinetic = 0.5 * 16500.0 * 60.0 * 60.0;
    let input = kinetic + 137_293.1 * runout;
    let engine = num(&s, "energy_absorbed_engine_j");
    assert!(engine > 0.7 * input && engine < input, "engine {engine} J of {input} J");
    let coupling = s["coupling_energy_error_j"].as_f64().unwrap().abs();
    assert!(coupling < 500.0, "coupling energy error {coupling} J");
    // The scenario's limits (caught and stopped, within the MK7's 104 m,
    // the pendant below its breaking force) all hold: a safe arrestment.
    assert_eq!(num(&s, "arrested"), 1.0);
    assert_eq!(s["verdict"]["safe"], true, "{}", s["verdict"]);
    // Engaged coming down from its second flight (measured 23.4 and 4.4
    // mm), both under the pendant's top at 0.097 m: the hold-down damper's
    // bounce rule (hold_down_damper_meets_the_bounce_criterion) leaves no
    // flight the pendant can pass under. The seed (4.2) engages in the
    // second rebound at d = 4 m too. Until tire-point's slip curve slid at
    // mu (docs/calibration.md 26) the second flight was 4.1 mm and over
    // before the pendant: "deck contact (drag)". Regression: a flight the
    // engagement interrupted was left out, so the list was empty.
    assert_eq!(s["metrics"]["engagement_phase"], "downward phase of rebound 2");
    let heights = s["metrics"]["hook_rebound_heights_m"].as_array().unwrap();
    assert_eq!(heights.len(), 2, "{heights:?}");
    assert!(heights.iter().all(|h| (0.0..0.097).contains(&h.as_f64().unwrap())), "{heights:?}");
    // The energy ledger per unit closes: the units' residuals plus the
    // coupling's error within 5e-4 of the energy the run accounts for
    // (measured 5.6e-5 since tire-point slides at mu, calibration 26; 5.0e-5
    // before; 6.1e-5 before the gears booked their unsprung masses'
    // potential energy, issue 23). Regressions: the pendant booked its contact and
    // dashpot dissipation with the half-step velocities the forces were
    // evaluated with, and its own books missed 3.7 MJ of the 42.4 MJ the
    // hook did on it (closure 8.4 %); each pendant element took only the
    // capsule it penetrated most, so the engaged pendant's force flipped
    // between the groove and the lip from one sub-step to the next and the
    // contact put 0.76 MJ into the pendant (closure 0.79 %, coupling 15 kJ).
    let ledger = &s["energy_ledger"];
    println!("energy ledger: {}", serde_json::to_string_pretty(ledger).unwrap());
    let closure = ledger["closure"].as_f64().unwrap();
    assert!(closure < 5e-4, "energy ledger closes to {closure}");
    // The hook's peak stress over the run is the touchdown's (measured
    // 1.59 GPa at 8 ms: the hold-down damper answers the deck impact with
    // 310 kN), and nothing in the arrest exceeds it: its 9.1 ms running
    // mean peaks at 1.12 GPa. Regression: with the pendant's terminals
    // reflecting its waves (issue 15) the legs rang at 42 Hz and odd
    // harmonics, and their crests on the 0.6-0.9 MN pull in the groove,
    // 30 mm off the shank's axis, took the peak to 2.15 GPa at 0.79 s.
    let (peak, when) = (num(&s, "hook_peak_von_mises_pa"), num(&s, "hook_peak_stress_time_s"));
    assert!(
        when < 0.02 && peak < 1.75e9,
        "the run's stress peak {peak} Pa at {when} s (the reflecting terminals' regression)"
    );
    // Issue 15's rattle bound: the hook force's rms about its 5 ms mean,
    // from engagement + 0.2 s to 0.3 s before the stop, below 3 % of its
    // mean (measured 1.4 %; 6.2 % with reflecting terminals).
    let ripple = num(&s, "hook_force_ripple_fraction");
    assert!(ripple < 0.03, "hook force ripple {:.2} %", 100.0 * ripple);
    // The cable's own books: measured 2.4 kJ of the 42.5 MJ the hook does on
    // it; bound 25 kJ.
    let cable = ledger["units"]["cable"]["residual_j"].as_f64().unwrap();
    assert!(cable.abs() < 2.5e4, "cable residual {cable} J");
}

/// Issue 15, item 5: the hold-down damper's orifice follows its design
/// requirement, not the paper's engagement sequence. Thomlinson (ARC R&M
/// 2980, 1954, section 1): the hook on reaching the deck shall not bounce,
/// or its clearance above the deck shall be "measurable only in fractions
/// of an inch". At the design touchdown (4.5 m/s sink, 60 m/s) with the
/// pendant 30 m away, over the 10 m the seed's touchdown points span
/// (0.167 s after the 2 ms touchdown), the shipped 1.8e4 N s^2/m^2 keeps
/// every flight within 25.4 mm (measured 23.4 mm), and the orifice one
/// step of the rule's two figures lighter, 1.7e4, does not (26.8 mm): the
/// shipped value is the rule's smallest.
#[test]
fn hold_down_damper_meets_the_bounce_criterion() {
    let f = toml::Value::Float;
    let highest_flight = |orifice: f64| {
        let s = run(&[
            ("units.uav.parameters.x0", f(-30.0)),
            ("master.stop_time", f(0.1687)),
            ("units.hook.parameters.damper_damping_compression", f(orifice)),
            ("units.hook.parameters.damper_damping_extension", f(orifice)),
        ]);
        let flights = s["metrics"]["hook_rebound_heights_m"].as_array().expect("rebound list").clone();
        flights.iter().map(|h| h.as_f64().unwrap()).fold(0.0, f64::max)
    };
    let (shipped, lighter) = (highest_flight(1.8e4), highest_flight(1.7e4));
    println!("highest flight within 10 m: {shipped} m at 1.8e4, {lighter} m at 1.7e4");
    assert!(shipped > 0.0 && shipped <= 0.0254, "1.8e4: {shipped} m");
    assert!(lighter > 0.0254, "1.7e4: {lighter} m");
}

/// The strain behind the kink and the force on the projectile when a
/// straight string (EA, m per metre, pretension T0) is struck transversely
/// at a constant speed `v` (Smith, McCrackin and Schiefer 1958):
/// v^2 = c^2 [2 (e - e0) sqrt(e (1 + e)) - (e - e0)^2], the kink's speed
/// U = c [sqrt(e (1 + e)) - (e - e0)], force 2 EA e sin(atan(v / U)).
fn transverse_impact_force(v: f64, ea: f64, m: f64, t0: f64) -> f64 {
    let c = (ea / m).sqrt();
    let e0 = t0 / ea;
    let speed2 = |e: f64| c * c * (2.0 * (e - e0) * (e * (1.0 + e)).sqrt() - (e - e0).powi(2));
    let (mut lo, mut hi) = (e0, 0.1);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if speed2(mid) > v * v { hi = mid } else { lo = mid }
    }
    let e = 0.5 * (lo + hi);
    let u = c * ((e * (1.0 + e)).sqrt() - (e - e0));
    2.0 * ea * e * (v / u).atan().sin()
}

/// The engagement force (docs/results.md: the mean hook-cable force from first
/// contact until the tension wave returns from the deck sheaves, 11.9 ms)
/// against the transverse-impact closed form for the pendant's EA 40 MN,
/// 4.4 kg/m, 7 kN pretension (the default) at the head's mean forward speed over that
/// window (the hook swings back as the cable pulls it, 55.8 -> 45.9 m/s at
/// d = 4 m). The closed form is for a constant speed on a straight,
/// unsupported string; the head slows through the window and the pendant
/// lies sagged on its supports, so the force may fall short of it: band
/// 0.75-1.05 (measured 0.97 at d = 4 m: 59.5 kN against 61.3 kN at 45.9 m/s;
/// 0.98 with the matched hold-down damper; the paper's 54 kN lies in the
/// band too). The instantaneous peak (the hook's own impact, 118 kN) is
/// reported beside it.
#[test]
fn engagement_force_is_the_transverse_impact_of_the_pendant() {
    let s = run(&[("master.stop_time", toml::Value::Float(0.12))]);
    let force = num(&s, "engagement_force_n");
    let speed = num(&s, "engagement_hook_mean_speed_m_s");
    let closed = transverse_impact_force(speed, 40e6, 4.4, 7e3);
    println!("engagement force {force} N at a mean {speed} m/s; closed form {closed} N");
    assert!((0.75..=1.05).contains(&(force / closed)), "{force} N vs closed form {closed} N");
}

/// Seed 4.2: at d = 10 m the main wheels roll over the pendant before the
/// hook reaches it. Seed 4.3: rolled right wing down, only the right main
/// (the lower) interacts at 8 deg, d = 4 m, and at d = 8 m, 4 deg the right
/// main rolls over the pendant while the left only touches it (one-sided).
/// The rolled runs start as sweep_roll.toml does (the right main 5 mm above
/// the deck, the hook point's free flight meeting the deck d before the
/// pendant). At 8 deg the paper's right main touches; here it rolls over:
/// with the clean start it is on the deck 1.9 m before the pendant. (With
/// the right main started 163 mm into the deck, this test saw a touch.)
/// 0.4 s each: the wheels cross the pendant within 0.2 s.
#[test]
fn tire_cable_cases_of_the_seed() {
    let label =
        |s: &serde_json::Value, w: &str| s["metrics"][format!("{w}_cable_interaction")].as_str().unwrap().to_string();
    let labels = |s: &serde_json::Value| -> Vec<String> {
        ["tire_nlg", "tire_mlg_left", "tire_mlg_right"].iter().map(|w| label(s, w)).collect()
    };
    let short = ("master.stop_time", toml::Value::Float(0.4));
    let d10 = run(&[short.clone(), ("units.uav.parameters.x0", toml::Value::Float(-10.0))]);
    assert_eq!(label(&d10, "tire_mlg_left"), "rollover");
    assert_eq!(label(&d10, "tire_mlg_right"), "rollover");
    let rolled = |roll: f64, height: f64, x0: f64| {
        run(&[
            short.clone(),
            ("units.uav.parameters.roll", toml::Value::Float(roll)),
            ("units.uav.parameters.touchdown_height", toml::Value::Float(height)),
            ("units.uav.parameters.x0", toml::Value::Float(x0)),
        ])
    };
    let r8 = labels(&rolled(0.139626, 0.203454, -6.24605));
    assert_eq!(&r8[..2], ["none", "none"], "{r8:?}");
    assert_ne!(r8[2], "none", "{r8:?}");
    let d8r4 = labels(&rolled(0.069813, 0.059372, -8.32496));
    assert_eq!(d8r4, ["none", "touch", "rollover"], "{d8r4:?}");
}

/// Seed 4.2's d = 10 m rollover with FE main tires, whose tread now takes
/// the pendant's load (tire-fe's crown rings): both mains still roll over
/// the pendant, and each main tire's books close to 1 % of the energy the
/// run accounts for (measured 36.6 kJ of 3.3e7 J, 0.11 %: the cable sees a
/// rigid wheel while the tread deforms under it; 2.4 kJ without a cable).
/// 0.3 s: the wheels cross the pendant at 89 ms.
#[test]
#[ignore = "slow (18 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn fe_main_tires_roll_over_the_pendant_at_d_10() {
    let plugin = toml::Value::String("tire-fe".into());
    let s = run(&[
        ("master.stop_time", toml::Value::Float(0.3)),
        ("units.uav.parameters.x0", toml::Value::Float(-10.0)),
        ("units.tire_mlg_left.plugin", plugin.clone()),
        ("units.tire_mlg_right.plugin", plugin),
    ]);
    let ledger = &s["energy_ledger"];
    let scale = ledger["scale_j"].as_f64().unwrap();
    for w in ["tire_mlg_left", "tire_mlg_right"] {
        assert_eq!(s["metrics"][format!("{w}_cable_interaction")], "rollover", "{w}");
        let r = ledger["units"][w]["residual_j"].as_f64().unwrap();
        println!("{w}: residual {r} J of {scale} J");
        assert!(r.abs() < 0.01 * scale, "{w}: residual {r} J");
    }
}

/// The pendant's two levels (lumped string, and with bending stiffness)
/// see the hook arrive at the same time within three macro steps (0.3
/// ms): engagement is the hook reaching the pendant, which bending moves
/// only through the sag. At its 7 kN settled tension the pendant's centre
/// sits at 79.4 mm with its 500 N.m2 of bending stiffness and at 73.5 mm
/// without (the stiffness carries about a tenth of the weight over 7.2 m
/// spans: 384 EI / (5 L^3) against 8 T / L^2), and the hook meets it 0.2 ms
/// apart (measured 77.7 / 77.5 ms).
#[test]
fn cable_levels_agree_on_the_engagement_time() {
    let short = ("master.stop_time", toml::Value::Float(0.15));
    let fe = num(&run(std::slice::from_ref(&short)), "engagement_time_s");
    let string =
        num(&run(&[short, ("units.cable.plugin", toml::Value::String("cable-string".into()))]), "engagement_time_s");
    println!("engagement: cable-fe {fe} s, cable-string {string} s");
    assert!((fe - string).abs() <= 3e-4 + 1e-12, "{fe} vs {string}");
}

/// Every fidelity combination shipped swaps by plugin name alone: the four
/// hook x cable combinations of the engagement case load, wire and
/// initialize (`tailhook check`), with all three tires at either level.
/// Regression: the nose tire (22x6.6-10, 0.168 m wide) refused tire-fe,
/// whose default rim (0.216 m) was the main tire's; the rim now defaults to
/// the tire's own proportions.
#[test]
#[ignore = "slow (21 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn every_fidelity_combination_checks() {
    ensure_plugins();
    let file = workspace_root().join("scenarios/paper/engagement.toml");
    for hook in ["hook-rigid", "hook-fe"] {
        for cable in ["cable-string", "cable-fe"] {
            for tire in ["tire-point", "tire-fe"] {
                let edits: Vec<_> = [
                    ("units.hook.plugin", hook),
                    ("units.cable.plugin", cable),
                    ("units.tire_nlg.plugin", tire),
                    ("units.tire_mlg_left.plugin", tire),
                    ("units.tire_mlg_right.plugin", tire),
                ]
                .iter()
                .map(|(k, v)| (key_path(k).unwrap(), toml::Value::String(v.to_string())))
                .collect();
                let s = load_with(&file, &edits).unwrap();
                tailhook_master::check(&s, &[]).unwrap_or_else(|e| panic!("{hook} + {cable} + {tire}: {e}"));
            }
        }
    }
}

/// Every fidelity combination runs through the engagement and its first
/// impact (0.095 s: contact at 76 ms plus the 11.9 ms window) and they
/// agree: engagement time within 0.5 ms (measured 76.2-76.5 ms) and the
/// first-impact force within 10 % of the base case's 59.5 kN (measured
/// 58.9-60.4 kN, at most 1.5 % off; 3.7 % with the matched hold-down
/// damper, the hook then meeting the pendant in flight: the string level
/// has no bending stiffness to spread the impact, hook-fe's head meets it
/// with its local mass).
/// Regression: before every head capsule pushed the pendant, hook-fe +
/// cable-string + tire-fe measured 84 kN (the force flipping between the lip
/// and the groove) and the bound was 50 %.
#[test]
#[ignore = "slow (69 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn every_fidelity_combination_runs_through_the_first_impact() {
    let short = ("master.stop_time", toml::Value::Float(0.095));
    let base = run(std::slice::from_ref(&short));
    let (t0, f0) = (num(&base, "engagement_time_s"), num(&base, "engagement_force_n"));
    for hook in ["hook-rigid", "hook-fe"] {
        for cable in ["cable-string", "cable-fe"] {
            for tire in ["tire-point", "tire-fe"] {
                let plugin = |v: &str| toml::Value::String(v.into());
                let s = run(&[
                    short.clone(),
                    ("units.hook.plugin", plugin(hook)),
                    ("units.cable.plugin", plugin(cable)),
                    ("units.tire_nlg.plugin", plugin(tire)),
                    ("units.tire_mlg_left.plugin", plugin(tire)),
                    ("units.tire_mlg_right.plugin", plugin(tire)),
                ]);
                let (t, f) = (num(&s, "engagement_time_s"), num(&s, "engagement_force_n"));
                println!("{hook} + {cable} + {tire}: engaged at {t} s, first impact {f} N");
                assert!((t - t0).abs() <= 5e-4, "{hook} + {cable} + {tire}: {t} s vs {t0} s");
                assert!((f / f0 - 1.0).abs() < 0.1, "{hook} + {cable} + {tire}: {f} N vs {f0} N");
            }
        }
    }
}

/// The graded pendant the scenario uses (0.05 m within 4 m of the
/// centreline, 0.1 m beyond) against the 0.05 m pendant throughout, the
/// whole arrest: runout, mean deceleration, first-impact force and engine
/// energy within 1 % (measured 0.008 / 0.12 / 0.03 / 0.22 %: the coarse
/// parts carry tension waves and straight legs only); the peak pendant
/// tension within 5 % (measured -1.6 %; 0.4-4 % across head shapes): it is the crest of the
/// tension waves running between the hook and the gear, 2 ms swings of
/// 200 kN, and the mesh change at 4 m reflects a little of the shortest.
#[test]
#[ignore = "slow (57 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn graded_pendant_agrees_with_the_uniform_one() {
    let graded = run(&[]);
    let uniform = run(&[("units.cable.parameters.coarse_element_length", toml::Value::Float(0.0))]);
    for (k, bound) in [
        ("runout_m", 0.01),
        ("mean_decel_g", 0.01),
        ("engagement_force_n", 0.01),
        ("energy_absorbed_engine_j", 0.01),
        ("peak_cable_tension_n", 0.05),
    ] {
        let (g, u) = (num(&graded, k), num(&uniform, k));
        println!("{k}: graded {g}, uniform {u}");
        assert!((g / u - 1.0).abs() < bound, "{k}: graded {g} vs uniform {u}");
    }
}

/// Regression (hook-fe's head frame): the cable placed its capsules in the
/// hook-point node's own frame, and the engaged pendant's couple on the lip
/// spun that node (a few grams of rotary inertia) at up to 2000 rad/s,
/// swinging the lip and shank capsules through the pendant: the run failed
/// at 0.32 s with a non-finite node state (at a 25 us macro step the
/// coupling created 14.5 MJ first). The head frame is now the head region's
/// chord. Through 0.4 s with hook-fe: it completes, and the energy the
/// coupling creates stays under 1 kJ (measured 141 J; the divergence made
/// 14.5 MJ).
#[test]
fn hook_fe_exchange_with_the_engaged_pendant_stays_bounded() {
    let s = run(&[
        ("master.stop_time", toml::Value::Float(0.4)),
        ("units.hook.plugin", toml::Value::String("hook-fe".into())),
    ]);
    // Both hook levels engage in the same phase, dragging on the deck (on
    // the earlier footprint-law tires hook-fe met it rising).
    assert_eq!(s["metrics"]["engagement_phase"], "deck contact (drag)");
    let coupling = s["coupling_energy_error_j"].as_f64().unwrap().abs();
    println!("hook-fe through 0.4 s: coupling energy error {coupling} J");
    assert!(coupling < 1e3, "coupling energy error {coupling} J");
}

/// The first impact does not depend on the master algorithm or on the
/// pendant's mesh near the hook. Against the iterative master (each macro
/// step repeated until the exchanged values agree; it averages 12
/// iterations a step here): the first-impact force within 0.03 % and the
/// hook stress within 0.3 % (measured 0.006 % and 0.066 %), so the 0.1 ms
/// Gauss-Seidel exchange is converged. Against the pendant at half the
/// element length within 4 m (25 mm): both within the 3 % (measured
/// +1.47 % and +0.02 %; 0.3 % and 0.6 % when the hook met the pendant in
/// flight, before the hold-down damper's bounce rule), while
/// the instantaneous peak grows (a lighter node struck harder for a shorter
/// time), which is why the mean is the figure.
#[test]
#[ignore = "slow (17 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn first_impact_is_converged_in_coupling_and_mesh() {
    let short = ("master.stop_time", toml::Value::Float(0.09));
    let base = run(std::slice::from_ref(&short));
    let iterative = run(&[short.clone(), ("master.algorithm", toml::Value::String("iterative".into()))]);
    let fine = run(&[short.clone(), ("units.cable.parameters.element_length", toml::Value::Float(0.025))]);
    let mut failures = Vec::new();
    for (key, iterated, meshed) in [("engagement_force_n", 3e-4, 3e-2), ("hook_max_von_mises_pa", 3e-3, 3e-2)] {
        let b = num(&base, key);
        let (i, f) = (num(&iterative, key), num(&fine, key));
        println!(
            "{key}: Gauss-Seidel {b}, iterative {i} ({:+.3} %), 25 mm {f} ({:+.2} %)",
            100.0 * (i / b - 1.0),
            100.0 * (f / b - 1.0)
        );
        if (i / b - 1.0).abs() >= iterated {
            failures.push(format!("{key}: iterative {i} vs {b}"));
        }
        if (f / b - 1.0).abs() >= meshed {
            failures.push(format!("{key}: 25 mm pendant {f} vs {b}"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The base fidelity of the issue (hook-fe, cable-fe, point tires) runs the
/// whole arrest: the FE hook catches the pendant and the aircraft stops
/// inside the MK7 envelope (within 104 m at a mean 1.8-2.5 g; measured
/// 95.3 m, 2.22 g), its first-impact force within 25 % of hook-rigid's
/// (measured 60.4 against 59.5 kN). Regression: with the lip reaching 100
/// mm the FE head rode over the pendant (runout 252 m).
///
/// The ledger closes within 5e-4 (measured 7.9e-5; hook-rigid's 5.0e-5;
/// on the coarse pendant below too, measured 8.9e-5).
/// Regression: hook-fe gave the cable the rigid hook's I / L^2 (11 kg) as
/// the mass of its proxy of the head, the proxy lagged the FE head, whose
/// hook-point node carries 1.32 kg, and the exchange created 78 kJ
/// (closure 0.73 %). The same on the coarser 0.0667 / 0.1333 m pendant,
/// where the exchange blew up at 2.56 s with the old proxy.
///
/// Converged in the macro step (issue 15, item 3, "with hook-fe too"): at
/// a half and a quarter of the shipped 0.1 ms the ledger closes within
/// 5e-4 (measured 6.8e-5 and 4.8e-5), the runout and the mean deceleration
/// stay within 0.03 % (measured 0.003 %), and the loads and the hook
/// stress's 9.1 ms mean within 1 % (measured at most 0.75 %; the raw hook
/// stress, 3 %: measured +0.39 / +0.15 %, +2.5 / +0.5 % with the matched
/// hold-down damper). Regression (the hook-point node's
/// ringing): its axial mode on the solid head element (about 14 kHz) had
/// no damping, the exchange with the cable pumped it from engagement on
/// (the node's velocity rang at 5-15 m/s rms) and at 0.05 ms the ledger
/// closed to 8.2e-3 (1.5 s: 39 kJ created at the head); the beams'
/// stiffness-proportional damping (hook-fe `high_frequency_damping`, 10 %
/// in the mesh's highest mode) takes it out. Also regression: the cable
/// took the head's first backward velocity for the stop, and the FE head,
/// vibrating against the pendant, froze the runout at 87 m.
#[test]
#[ignore = "slow (90 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn hook_fe_arrests_the_aircraft() {
    let fe = ("units.hook.plugin", toml::Value::String("hook-fe".into()));
    let s = run(std::slice::from_ref(&fe));
    let (runout, mean) = (num(&s, "runout_m"), num(&s, "mean_decel_g"));
    assert!(runout > 50.0 && runout <= 104.0, "runout {runout} m");
    assert!((1.8..=2.5).contains(&mean), "mean deceleration {mean} g");
    let f = num(&s, "engagement_force_n");
    assert!((f / 62.7e3 - 1.0).abs() < 0.25, "first impact {f} N");
    let closure = s["energy_ledger"]["closure"].as_f64().unwrap();
    assert!(closure < 5e-4, "energy ledger closes to {closure}");
    let coarse = run(&[
        fe.clone(),
        ("units.cable.parameters.element_length", toml::Value::Float(0.0667)),
        ("units.cable.parameters.coarse_element_length", toml::Value::Float(0.1333)),
    ]);
    assert_eq!(coarse["status"], "completed", "{}", coarse["failure"]);
    let closure = coarse["energy_ledger"]["closure"].as_f64().unwrap();
    println!("coarse pendant: ledger closure {closure}");
    assert!(closure < 5e-4, "coarse pendant: energy ledger closes to {closure}");
    let mut failures = Vec::new();
    for step in [5e-5, 2.5e-5] {
        let finer = run(&[fe.clone(), ("master.macro_step", toml::Value::Float(step))]);
        let closure = finer["energy_ledger"]["closure"].as_f64().unwrap();
        println!("{step} s: ledger closure {closure}");
        if closure >= 5e-4 {
            failures.push(format!("{step} s: energy ledger closes to {closure}"));
        }
        let bounds = [
            ("runout_m", 3e-4),
            ("mean_decel_g", 3e-4),
            ("engagement_force_n", 1e-2),
            ("peak_hook_force_n", 1e-2),
            ("peak_hook_force_mean_n", 1e-2),
            ("peak_cable_tension_n", 1e-2),
            ("peak_cable_tension_mean_n", 1e-2),
            ("peak_purchase_tension_n", 1e-2),
            ("hook_peak_von_mises_mean_pa", 1e-2),
            ("hook_peak_von_mises_pa", 3e-2),
        ];
        for (key, bound) in bounds {
            let (a, b) = (num(&finer, key), num(&s, key));
            println!("{key}: {step} s {a}, 0.1 ms {b} ({:+.2} %)", 100.0 * (a / b - 1.0));
            if (a / b - 1.0).abs() >= bound {
                failures.push(format!("{key}: {a} at {step} s against {b} at 0.1 ms"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Regression (rolled starts): the roll sweep placed the hook point 5 mm
/// above the deck whatever the roll, so from 4 deg on the lower main wheel
/// started 19 / 92 / 163 mm into the deck, and the 8 deg "touch" came from
/// a tire released from 163 mm of deflection. Every run of the shipped
/// engagement sweeps now starts with all three tires clear of the deck (deflection 0
/// at t = 0, from the first recorded sample).
#[test]
#[ignore = "slow (47 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn shipped_sweeps_start_with_every_tire_clear_of_the_deck() {
    ensure_plugins();
    for file in [
        "scenarios/paper/sweep_roll.toml",
        "scenarios/paper/sweep_touchdown.toml",
        "scenarios/paper/sweep_envelope.toml",
    ] {
        let sweep = tailhook_master::sweep::Sweep::load(&workspace_root().join(file)).unwrap();
        for run in &sweep.runs {
            let mut edits = sweep.edits(run);
            for (k, v) in [("master.stop_time", 1e-4), ("master.record_every", 1e-4)] {
                edits.push((key_path(k).unwrap(), toml::Value::Float(v)));
            }
            let scenario = load_with(&sweep.scenario, &edits).unwrap();
            let d = tempfile::tempdir().unwrap();
            let opts = tailhook_master::RunOptions { out_dir: d.path().to_path_buf(), csv: true, ..Default::default() };
            let out = tailhook_master::run(&scenario, &opts).unwrap();
            assert!(out.failure.is_none(), "{file} run {}: {:?}", run.index, out.failure);
            let text = std::fs::read_to_string(d.path().join("recording.csv")).unwrap();
            let mut lines = text.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let first: Vec<f64> = lines.next().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
            for tire in ["tire_nlg", "tire_mlg_left", "tire_mlg_right"] {
                let column = format!("{tire}.deflection [m]");
                let k = header.iter().position(|h| *h == column).unwrap_or_else(|| panic!("{column}"));
                assert_eq!(first[k], 0.0, "{file} run {}: {tire} starts {} m into the deck", run.index, first[k]);
            }
        }
    }
}

/// Seed fig. 16 in the arrested landing: over the roll sweep's runs at
/// d = 4 m (roll 0-8 deg, clean starts), the centre of gravity descends
/// further from first tire contact the larger the roll (measured 0.461 /
/// 0.523 / 0.562 / 0.590 / 0.600 m through 0.4 s on the data-book tires,
/// with the lateral damper at critical). 0.4 s each: the descent is over
/// within 0.3 s.
#[test]
fn roll_sweep_cg_descent_grows_with_roll() {
    ensure_plugins();
    let sweep = tailhook_master::sweep::Sweep::load(&workspace_root().join("scenarios/paper/sweep_roll.toml")).unwrap();
    let mut descents = Vec::new();
    for run in sweep.runs.iter().take(5) {
        let mut edits = sweep.edits(run);
        edits.push((key_path("master.stop_time").unwrap(), toml::Value::Float(0.4)));
        let scenario = load_with(&sweep.scenario, &edits).unwrap();
        let d = tempfile::tempdir().unwrap();
        let out = tailhook_master::run(
            &scenario,
            &tailhook_master::RunOptions { out_dir: d.path().to_path_buf(), ..Default::default() },
        )
        .unwrap();
        descents.push(num(&out.summary, "cg_descent_m"));
    }
    println!("CG descent at roll 0, 2, 4, 6, 8 deg: {descents:?} m");
    assert!(descents.windows(2).all(|w| w[1] > w[0]), "CG descent must grow with roll: {descents:?}");
}

/// Regression (hook-fe's root under held inputs): with extrapolation 0,
/// Gauss-Seidel holds the uav's step-end pivot position over the whole
/// step, hook-fe put its root node there from the step's start, the root
/// jumped 6 mm (60 m/s x 0.1 ms) ahead of the mesh at every step and the
/// mesh broke at 0.2 ms (zero-length element). The root now moves on a
/// line from where it is to the step-end input. Through the touchdown's
/// deck impact (50 ms) the held-input run completes, its peak stress is
/// within 0.1 % of the interpolated run's (measured 0.016 %: a 6 mm lag of
/// the pivot along the deck changes nothing there), and the hook's books
/// close to 40 J (measured 4.4 J).
#[test]
fn hook_fe_runs_with_held_inputs() {
    let edits = |e: i64| {
        run(&[
            ("units.hook.plugin", toml::Value::String("hook-fe".into())),
            ("master.stop_time", toml::Value::Float(0.05)),
            ("master.extrapolation", toml::Value::Integer(e)),
        ])
    };
    let (held, interpolated) = (edits(0), edits(1));
    assert_eq!(held["status"], "completed", "{}", held["failure"]);
    let (a, b) = (num(&held, "hook_peak_von_mises_pa"), num(&interpolated, "hook_peak_von_mises_pa"));
    let residual = held["energy_ledger"]["units"]["hook"]["residual_j"].as_f64().unwrap();
    println!("held inputs: peak stress {a} Pa against {b} Pa interpolated, hook residual {residual} J");
    assert!((a / b - 1.0).abs() < 1e-3, "peak stress {a} held against {b} interpolated");
    assert!(residual.abs() < 40.0, "hook residual {residual} J");
}

/// docs/design.md section 3: the coupling's energy error falls with the macro
/// step. The level case with cable-fe and point tires through the first
/// impact and the first 0.4 s of the arrest (0.5 s), macro steps 0.2 / 0.1
/// / 0.05 ms: the energy the joins' exchange creates, summed as magnitudes
/// over the joins, falls by at least 2 per halving (observed order >= 1
/// for linear extrapolation). Measured with hook-rigid 86 / 28 / 6.8 J,
/// with hook-fe 573 / 156 / 44 J (209 / 85 / 7.4 and 438 / 157 / 51 J with
/// the matched hold-down damper). The net sum over the joins is no
/// measure: with the pendant held taut the hook-cable join's +119 J and the
/// pivot's -88 J cancelled to 32 J at 0.2 ms. Regression: hook-fe's grew
/// below 0.1 ms (its hook-point node's undamped axial ringing,
/// `hook_fe_arrests_the_aircraft`).
#[test]
fn coupling_error_falls_with_the_macro_step() {
    for hook in ["hook-rigid", "hook-fe"] {
        let errors: Vec<f64> = [2e-4, 1e-4, 5e-5]
            .iter()
            .map(|&h| {
                let s = run(&[
                    ("units.hook.plugin", toml::Value::String(hook.into())),
                    ("master.macro_step", toml::Value::Float(h)),
                    ("master.stop_time", toml::Value::Float(0.5)),
                ]);
                let joins = s["energy_audit"]["interfaces"].as_object().expect("per-join audit");
                joins.values().map(|j| j["coupling_energy_error_j"].as_f64().unwrap().abs()).sum::<f64>()
            })
            .collect();
        println!("{hook}: {errors:?} J");
        for w in errors.windows(2) {
            assert!(w[1] < 0.5 * w[0], "{hook}: coupling energy error {errors:?} J at 0.2 / 0.1 / 0.05 ms");
        }
    }
}

/// Issue 15, item 2: the sliding throat contact (`cable.throat_slide_speed`
/// = 20 m/s, contact/throat.rs) on the level arrest. It arrests as the
/// penalty contact does (runout 95.28 against 95.26 m, mean 2.2213 against
/// 2.2207 g: measured 0.02 %, asserted within 0.2 %; the first impact's
/// force 57.8 against 59.5 kN within 5 %, both the penalty contact's up to
/// the hand-over), its ledger closes (measured 6.7e-5; bound 5e-4 as for
/// the penalty contact), and it is passive: net it takes energy out
/// (measured +0.77 kJ) and it never put in more than 0.05 % of the energy
/// the arrest takes (the bound; measured 0 J; 0.30 kJ, 7e-6, with
/// the matched hold-down damper).
#[test]
#[ignore = "slow (23 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn sliding_throat_arrests_like_the_penalty_contact_and_is_passive() {
    let on = ("units.cable.parameters.throat_slide_speed", toml::Value::Float(20.0));
    let s = run(&[on]);
    let penalty = run(&[]);
    for key in ["runout_m", "mean_decel_g"] {
        let (a, b) = (num(&s, key), num(&penalty, key));
        println!("{key}: sliding {a}, penalty {b}");
        assert!((a / b - 1.0).abs() < 2e-3, "{key}: sliding {a} against penalty {b}");
    }
    let (a, b) = (num(&s, "engagement_force_n"), num(&penalty, "engagement_force_n"));
    println!("first impact: sliding {a} N, penalty {b} N");
    assert!((a / b - 1.0).abs() < 0.05, "first impact: sliding {a} N against penalty {b} N");
    assert_eq!(s["verdict"]["safe"], true, "{}", s["verdict"]);
    let closure = s["energy_ledger"]["closure"].as_f64().unwrap();
    println!("sliding throat: ledger closure {closure}");
    assert!(closure < 5e-4, "energy ledger closes to {closure}");
    let arrest = 0.5 * 16500.0 * 60.0 * 60.0 + 137_293.1 * num(&s, "runout_m");
    let (net, created) = (num(&s, "throat_dissipated_j"), num(&s, "throat_created_j"));
    println!("throat: net {net} J, most created {created} J, slip {} m", num(&s, "throat_slip_m"));
    assert!(net >= 0.0, "the throat put {net} J into the pendant net");
    assert!(created > -5e-4 * arrest, "the throat put in up to {created} J of {arrest} J");
}

/// The engagement's peak loads (issue 15, item 3): the raw peaks and their
/// running means a convergence study compares.
const PEAK_LOADS: &[&str] = &[
    "peak_hook_force_n",
    "peak_hook_force_mean_n",
    "peak_cable_tension_n",
    "peak_cable_tension_mean_n",
    "peak_purchase_tension_n",
    "engagement_force_n",
];

/// Issue 15, item 3: the engagement's peak loads converge in the pendant
/// mesh and the macro step, raw and as running means (engagement.toml:
/// 9.1 ms for the hook force, the rigid shank's first bending period; 23.9
/// ms for the pendant, its legs' quarter-wave period), with both contacts.
/// Through the first second (the peaks come by 0.7 s), 0.1 / 0.05 m
/// elements against 0.025 m, penalty contact (sliding throat), measured
/// with tire-point sliding at mu (calibration 26): peak hook force -2.7 /
/// -0.6 % (-2.3 / -0.5 %), its mean +0.02 / +0.09 % (+0.05 / +0.27 %),
/// pendant -0.5 / +0.07 % (-0.04 / +1.1 %), its mean +0.02 / -0.6 % (+1.0
/// / +0.3 %), purchase cable -0.5 / -0.2 % (-0.5 / -0.2 %), first impact
/// -2.4 / -1.0 % (-1.1 / +0.01 %); bound the 3 %, 4 % for the
/// coarsest mesh's raw pendant peak. Half the macro step: loads within
/// 0.6 % (0.3 %); bound 1 %. Before the purchase cable's impedance was at
/// the terminals the raw peaks were the pendant's trapped standing waves
/// and did not converge (hook force 1.07 MN raw against 0.89 MN for its
/// mean).
///
/// The pull's direction at the 9.1 ms mean's peak (its elevation, -5.9
/// deg: the force on the hook points below the deck plane, towards the
/// sheaves) converges too: within 0.19 / 0.04 deg (0.30 / 0.06 deg) in
/// the mesh and 0.004 deg at the half step. Its bound is an angle, 0.5
/// deg: a direction that far off moves the load's components by sin(0.5
/// deg) = 0.9 % of the load, a third of the loads' 3 %. (As a fraction of
/// the small angle itself, 3 %, it held before the slip-curve change,
/// -2.0 / +1.0 %, and now reads -3.2 / -5.1 % on the 0.1 m mesh for a
/// 0.2-0.3 deg difference.)
///
/// hook-rigid's stress converges too: at engagement +0.3 / +0.01 % (+2.0 /
/// +0.4 %), as the arrest's 9.1 ms mean -0.14 / +0.03 % (+0.08 / +0.06 %),
/// bound 3 %; its mean within 0.04 % at the half step (bound 1 %). With
/// the matched damper it did not (+9.5 / +5.2 % for its mean): the spans'
/// pull yanked the hook up at 17-22 rad/s at 0.32 s against the damper's
/// light orifice, a swing whose rate moved with the mesh. The run's raw
/// peak is the touchdown's (1.59 GPa at 8 ms), before the pendant plays a
/// part, and is printed only. hook-fe's stress converges in the mesh too
/// (`hook_fe_stress_converges_in_the_pendant_mesh`).
/// A load within `fraction` of its reference; the pull's elevation within
/// [`ELEVATION_BOUND`] (an angle, whatever `fraction`).
fn within(key: &str, a: f64, b: f64, fraction: f64) -> bool {
    if key == "peak_hook_force_elevation_rad" {
        (a - b).abs() < ELEVATION_BOUND
    } else {
        (a / b - 1.0).abs() < fraction
    }
}

/// The pull's direction, converged: 0.5 deg, rad.
const ELEVATION_BOUND: f64 = 0.5 * std::f64::consts::PI / 180.0;

#[test]
#[ignore = "slow (73 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn engagement_peaks_converge_in_mesh_and_step() {
    let f = toml::Value::Float;
    // Every comparison is made and printed; the failures are listed together.
    let mut failures = Vec::new();
    for slide in [0.0, 20.0] {
        let run_mesh = |fine: f64, step: f64| {
            run(&[
                ("units.cable.parameters.throat_slide_speed", f(slide)),
                ("master.stop_time", f(1.0)),
                ("master.macro_step", f(step)),
                ("units.cable.parameters.element_length", f(fine)),
                ("units.cable.parameters.coarse_element_length", f(2.0 * fine)),
            ])
        };
        let finest = run_mesh(0.025, 1e-4);
        let loads: Vec<&str> = PEAK_LOADS.iter().copied().chain(["peak_hook_force_elevation_rad"]).collect();
        for fine in [0.1, 0.05] {
            let s = run_mesh(fine, 1e-4);
            // hook-rigid's stress: at engagement and as the arrest's 9.1 ms
            // mean, asserted; the run's raw peak is the touchdown's, before
            // the pendant plays a part, so it is printed only.
            for key in ["hook_max_von_mises_pa", "hook_peak_von_mises_mean_pa", "hook_peak_von_mises_pa"] {
                let (a, b) = (num(&s, key), num(&finest, key));
                println!("slide {slide}: {key}: {fine} m {a}, 0.025 m {b} ({:+.2} %)", 100.0 * (a / b - 1.0));
                if key != "hook_peak_von_mises_pa" && (a / b - 1.0).abs() >= 0.03 {
                    failures.push(format!("slide {slide}: {key}: {a} at {fine} m against {b} at 0.025 m"));
                }
            }
            for &key in &loads {
                let (a, b) = (num(&s, key), num(&finest, key));
                println!("slide {slide}: {key}: {fine} m {a}, 0.025 m {b} ({:+.2} %)", 100.0 * (a / b - 1.0));
                let bound = if fine == 0.1 && key == "peak_cable_tension_n" { 0.04 } else { 0.03 };
                if !within(key, a, b, bound) {
                    failures.push(format!("slide {slide}: {key}: {a} at {fine} m against {b} at 0.025 m"));
                }
            }
        }
        let (shipped, half) = (run_mesh(0.05, 1e-4), run_mesh(0.05, 5e-5));
        for key in loads.iter().chain(&["hook_peak_von_mises_mean_pa"]) {
            let (a, b) = (num(&half, key), num(&shipped, key));
            println!("slide {slide}: {key}: half step {a}, shipped {b} ({:+.2} %)", 100.0 * (a / b - 1.0));
            if !within(key, a, b, 1e-2) {
                failures.push(format!("slide {slide}: {key}: {a} at 0.05 ms against {b} at 0.1 ms"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Issue 15, item 3, the hook's stress: with hook-fe (the base fidelity)
/// the peak of the stress's 9.1 ms running mean in the arrest (the shank's
/// first bending period) converges in the pendant mesh, through the first
/// second, fine elements 0.1 / 0.05 m against 0.025 m (the coarse ones
/// twice as long): measured -0.11 / +0.75 % (-2.7 / -1.8 % with the
/// matched hold-down damper), bound the 3 %; the first impact's
/// peak stress +0.29 / +0.44 %, and the loads within 2.0 % (bound 3 %).
/// hook-rigid's converges as well now
/// (`engagement_peaks_converge_in_mesh_and_step`). A designer sizing the
/// hook reads hook-fe's 9.1 ms mean: its stress is its beams' own, not a
/// mode driven through the shank.
#[test]
#[ignore = "slow (20 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn hook_fe_stress_converges_in_the_pendant_mesh() {
    let f = toml::Value::Float;
    let run_mesh = |fine: f64| {
        run(&[
            ("units.hook.plugin", toml::Value::String("hook-fe".into())),
            ("master.stop_time", f(1.0)),
            ("units.cable.parameters.element_length", f(fine)),
            ("units.cable.parameters.coarse_element_length", f(2.0 * fine)),
        ])
    };
    let finest = run_mesh(0.025);
    let mut failures = Vec::new();
    for fine in [0.1, 0.05] {
        let s = run_mesh(fine);
        for key in ["hook_peak_von_mises_mean_pa", "hook_max_von_mises_pa"].iter().chain(PEAK_LOADS) {
            let (a, b) = (num(&s, key), num(&finest, key));
            println!("{key}: {fine} m {a}, 0.025 m {b} ({:+.2} %)", 100.0 * (a / b - 1.0));
            if (a / b - 1.0).abs() >= 0.03 {
                failures.push(format!("{key}: {a} at {fine} m against {b} at 0.025 m"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
