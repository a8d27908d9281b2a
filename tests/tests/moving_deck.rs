//! Issue 23, the moving deck: the carrier-deck unit against its closed
//! form through the FMI boundary; a still deck unit joined to every
//! contact unit reproduces the fixed deck to the bit; the rising deck meets
//! the wheels when the closing speed says; the arrest on a pitching deck
//! completes with its energy ledger closed.

use tailhook_tests::{run_shipped, run_text};

fn num(s: &serde_json::Value, k: &str) -> f64 {
    s["metrics"][k].as_f64().unwrap_or_else(|| panic!("{k} missing: {}", s["metrics"]))
}

/// The deck alone: heave, pitch and roll harmonics about an offset centre,
/// every node load held at zero; its published pose and velocity at the
/// stop time as metrics.
fn deck_alone(stop: f64) -> serde_json::Value {
    let mut text = format!(
        r#"
description = "carrier-deck alone"
[master]
algorithm = "jacobi"
macro_step = 5e-4
stop_time = {stop}
record_every = 5e-4
[units.deck]
plugin = "carrier-deck"
inputs = {{ "*" = 0.0 }}
[units.deck.parameters]
"heave_amplitude[1]" = 0.8
"heave_period[1]" = 7.0
"heave_phase[1]" = 0.4
"pitch_amplitude[1]" = 0.02
"pitch_period[1]" = 9.0
"pitch_phase[1]" = -0.7
"roll_amplitude[1]" = 0.05
"roll_period[1]" = 12.0
"roll_phase[1]" = 1.2
"rotation_centre[1]" = 95.0
"rotation_centre[2]" = -6.0
"rotation_centre[3]" = -20.0
"#
    );
    for s in ["r[1]", "r[2]", "r[3]", "q[1]", "q[2]", "q[3]", "q[4]", "v[1]", "v[2]", "v[3]", "w[1]", "w[2]", "w[3]"] {
        let name = s.replace(['[', ']'], "_");
        text += &format!("[[metrics]]\nname = \"{name}\"\nkind = \"final\"\nsignal = \"deck.cable.{s}\"\n");
    }
    let d = tempfile::tempdir().unwrap();
    let outcome = run_text(d.path(), &text).unwrap();
    assert!(outcome.failure.is_none(), "{:?}", outcome.failure);
    outcome.summary
}

/// The pose written out by hand: R = R_y(theta) R_x(phi) as matrices,
/// o = c + h e_z - R c, the quaternion's rotation of e_x and e_z; the
/// velocity and angular velocity as central differences of two more runs
/// a macro step either side, whose own error is h^2 / 6 times the
/// motion's third derivative: 2.7e-8 m/s for the pitch's 0.65 m/s3 at the
/// 95 m lever, 2.8e-10 rad/s for the pitch rate (its 6.8e-3 rad/s3).
/// Bounds: 1e-12 m for the pose (roundoff of 100 m lever arms), 1e-7 m/s
/// and 1e-9 rad/s for the rates (measured 2.7e-8 m/s and 2.8e-10 rad/s,
/// the differencing's error itself).
#[test]
fn carrier_deck_publishes_the_closed_form_motion() {
    use std::f64::consts::TAU;
    let t = 1.25;
    let s = deck_alone(t);
    let harmonic = |a: f64, period: f64, phase: f64| a * (TAU * t / period + phase).sin();
    let h = harmonic(0.8, 7.0, 0.4);
    let theta = harmonic(0.02, 9.0, -0.7);
    let phi = harmonic(0.05, 12.0, 1.2);
    let (ct, st, cp, sp) = (theta.cos(), theta.sin(), phi.cos(), phi.sin());
    // R_y(theta) R_x(phi), rows.
    let r = [[ct, st * sp, st * cp], [0.0, cp, -sp], [-st, ct * sp, ct * cp]];
    let c = [95.0, -6.0, -20.0];
    let rc: Vec<f64> = (0..3).map(|i| (0..3).map(|j| r[i][j] * c[j]).sum()).collect();
    let o = [c[0] - rc[0], c[1] - rc[1], c[2] + h - rc[2]];
    for (i, key) in ["r_1_", "r_2_", "r_3_"].iter().enumerate() {
        assert!((num(&s, key) - o[i]).abs() < 1e-12, "{key}: {} vs {}", num(&s, key), o[i]);
    }
    // The published quaternion rotates e_x and e_z as R does.
    let q = ["q_1_", "q_2_", "q_3_", "q_4_"].map(|k| num(&s, k));
    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
    let (ex, ez) = (rot * nalgebra::Vector3::x(), rot * nalgebra::Vector3::z());
    for i in 0..3 {
        assert!((ex[i] - r[i][0]).abs() < 1e-15 && (ez[i] - r[i][2]).abs() < 1e-15, "R column {i}");
    }
    let step = 5e-4;
    let (ahead, behind) = (deck_alone(t + step), deck_alone(t - step));
    for (i, (rk, vk)) in [("r_1_", "v_1_"), ("r_2_", "v_2_"), ("r_3_", "v_3_")].iter().enumerate() {
        let numeric = (num(&ahead, rk) - num(&behind, rk)) / (2.0 * step);
        assert!((num(&s, vk) - numeric).abs() < 1e-7, "v[{}]: {} vs {numeric}", i + 1, num(&s, vk));
    }
    let quat = |s: &serde_json::Value| {
        let q = ["q_1_", "q_2_", "q_3_", "q_4_"].map(|k| num(s, k));
        nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
    };
    let w = (quat(&ahead) * quat(&behind).inverse()).scaled_axis() / (2.0 * step);
    for (i, k) in ["w_1_", "w_2_", "w_3_"].iter().enumerate() {
        assert!((num(&s, k) - w[i]).abs() < 1e-9, "w[{}]: {} vs {}", i + 1, num(&s, k), w[i]);
    }
}

/// engagement_pitching_deck.toml with every amplitude zero: a carrier-deck
/// unit joined to the three tires, the hook and the pendant, holding the
/// deck still.
fn still_deck_edits() -> Vec<(&'static str, toml::Value)> {
    vec![
        ("units.deck.parameters.\"pitch_amplitude[1]\"", toml::Value::Float(0.0)),
        ("units.deck.parameters.\"heave_amplitude[1]\"", toml::Value::Float(0.0)),
    ]
}

/// Issue 23: "a still deck reproduces the fixed-deck engagement to the
/// bit". Through the first impact and the first yank (0.4 s), at the base
/// fidelity's hook levels and with an FE nose tire (0.15 s, past its
/// first contact at 0.122 s): every metric, the ledger's closure and the
/// coupling's energy error are the same numbers whether the deck comes
/// from a still carrier-deck unit or from each unit's plane z = 0.
#[test]
fn a_still_deck_unit_reproduces_the_fixed_deck_to_the_bit() {
    let f = toml::Value::Float;
    let plugin = |p: &str| toml::Value::String(p.into());
    let cases: Vec<Vec<(&str, toml::Value)>> = vec![
        vec![("master.stop_time", f(0.4))],
        vec![("master.stop_time", f(0.4)), ("units.hook.plugin", plugin("hook-fe"))],
        vec![("master.stop_time", f(0.15)), ("units.tire_nlg.plugin", plugin("tire-fe"))],
    ];
    for edits in cases {
        let fixed = run_shipped("scenarios/paper/engagement.toml", &edits).unwrap();
        let mut on_deck = edits.clone();
        on_deck.extend(still_deck_edits());
        let still = run_shipped("scenarios/paper/engagement_pitching_deck.toml", &on_deck).unwrap();
        let (a, b) = (&fixed["metrics"], &still["metrics"]);
        let mut compared = 0;
        for (k, v) in a.as_object().unwrap() {
            assert_eq!(&b[k], v, "{edits:?}: metric {k}");
            compared += 1;
        }
        assert!(compared > 40, "{compared} metrics");
        assert_eq!(still["metrics"]["ship_work_j"], 0.0, "{edits:?}");
        for k in ["closure", "coupling_energy_error_j"] {
            assert_eq!(fixed["energy_ledger"][k], still["energy_ledger"][k], "{edits:?}: {k}");
        }
        println!("{edits:?}: {compared} metrics equal to the bit");
    }
}

/// The deck rises under the touchdown (engagement_pitching_deck.toml: 0.5
/// m of heave and 1 deg of pitch about a centre 95 m forward, 9 s, phase
/// 0): at t = 0 a deck point at (x, y), near the pendant, rises at
/// h' + theta' (c_x - x) + phi' y = 0.5 (2 pi / 9) + 0.01745 (2 pi /
/// 9)(95 - x) + phi' y, the last term with 2 deg of roll at 12 s added
/// (positive roll lowers starboard: the port wheel at y = +2.1 m meets a
/// deck rising faster). The main wheels (x within 0-1 m when they touch)
/// start at the height the still-deck run closes at 4.5 m/s in t_still, so
/// on the rising deck they touch at t_still 4.5 / (4.5 + v_deck): bound
/// 0.3 ms (the metric's 0.1 ms macro-step resolution and the +-0.006 m/s
/// of the wheels' x; measured within 0.05 ms).
#[test]
fn the_rising_deck_meets_the_main_wheels_when_the_closing_speed_says() {
    use std::f64::consts::TAU;
    let f = toml::Value::Float;
    let short = [("master.stop_time", f(0.05))];
    let still = run_shipped("scenarios/paper/engagement.toml", &short).unwrap();
    let omega = TAU / 9.0;
    let v_pitch_heave = 0.5 * omega + 0.01745 * omega * (95.0 - 0.5);
    let roll_rate = 0.035 * TAU / 12.0;
    for roll in [false, true] {
        let mut edits = short.to_vec();
        if roll {
            edits.push(("units.deck.parameters.\"roll_amplitude[1]\"", f(0.035)));
            edits.push(("units.deck.parameters.\"roll_period[1]\"", f(12.0)));
        }
        let moving = run_shipped("scenarios/paper/engagement_pitching_deck.toml", &edits).unwrap();
        for (side, y) in [("left", 2.1), ("right", -2.1)] {
            let key = format!("mlg_{side}_first_contact_time_s");
            let (t_still, t_moving) = (num(&still, &key), num(&moving, &key));
            let v_deck = v_pitch_heave + if roll { roll_rate * y } else { 0.0 };
            let predicted = t_still * 4.5 / (4.5 + v_deck);
            println!("roll {roll}: {key}: still {t_still} s, moving deck {t_moving} s, predicted {predicted} s");
            assert!((t_moving - predicted).abs() < 3e-4, "{key}: {t_moving} s vs {predicted} s");
        }
    }
}

/// Issue 23: "the arrest on a pitching deck completes with the ledger
/// closed within 0.1 %". The whole arrest on the rising, pitching deck:
/// caught and stopped; the ledger closes within 5e-4 (measured 5.3e-5,
/// 4.8e-5 before tire-point slid at mu; the still deck's 5.6e-5); the
/// ship's work through the deck (+162 kJ: the
/// rising deck lifts what lands on it) is the work the master's audit
/// books on the deck's joins, to 1e-9 of it (measured 1.4e-15: the unit's
/// quadrature of its own loads and the audit's are one integral).
/// The same with 2 deg of roll at 12 s on top (the rolled deck's tilted
/// supports, footprints and sheaves): closure 4.6e-5 (before tire-point
/// slid at mu).
#[test]
#[ignore = "slow (16 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn the_arrest_on_a_pitching_deck_closes_its_ledger() {
    let f = toml::Value::Float;
    let rolled = vec![
        ("units.deck.parameters.\"roll_amplitude[1]\"", f(0.035)),
        ("units.deck.parameters.\"roll_period[1]\"", f(12.0)),
    ];
    for edits in [vec![], rolled] {
        let s = run_shipped("scenarios/paper/engagement_pitching_deck.toml", &edits).unwrap();
        assert_eq!(s["status"], "completed", "{}", s["failure"]);
        assert_eq!(num(&s, "arrested"), 1.0);
        let ledger = &s["energy_ledger"];
        let closure = ledger["closure"].as_f64().unwrap();
        println!("{edits:?}: closure {closure}; deck row {}", ledger["units"]["deck"]);
        assert!(closure < 5e-4, "{edits:?}: ledger closes to {closure}");
        let ship = num(&s, "ship_work_j");
        assert!(ship > 1e5, "the rising deck works on what it lifts: {ship} J");
        let deck = &ledger["units"]["deck"];
        let residual = deck["residual_j"].as_f64().unwrap();
        assert!(residual.abs() < 1e-9 * ship, "deck residual {residual} J of {ship} J");
    }
}

/// Issue 23, "touchdown conditions as results": what the hook latches at
/// its first deck contact is the start seen from the deck. Still deck, the
/// hook point 5 mm above it at 4.5 m/s (engagement.toml) started d = 6 m
/// before the pendant, 1.5 m to port, rolled 0.03 rad and yawed 0.02 rad:
/// it touches after 5 mm / 4.5 m/s = 1.1 ms, at 6 m - 60 m/s x that time
/// before the pendant (bound 5 mm: the 0.1 ms step is 6 mm of travel), on
/// the same offset and attitude (bounds 1e-4 m and rad: 1 ms of the start's
/// rates; measured 1e-5), at the start's sink and speed (bounds 0.05 m/s:
/// the hook point's own swing; measured 4.483 and 60.009). On the rising
/// deck of engagement_pitching_deck.toml the sink rate grows by the deck's
/// rise at the hook point, h' + theta' (c_x - x) with x = -4 m, 1.555 m/s
/// (bound 0.03 m/s; measured 0.013 off it: the earlier touchdown), and the
/// speed over the deck falls by the deck's forward speed there, -theta'
/// c_z = 0.244 m/s (bound 0.05 m/s).
#[test]
fn touchdown_conditions_are_the_start_seen_from_the_deck() {
    use std::f64::consts::TAU;
    let f = toml::Value::Float;
    let short = ("master.stop_time", f(0.01));
    let rolled = run_shipped(
        "scenarios/paper/engagement.toml",
        &[
            short.clone(),
            ("units.uav.parameters.x0", f(-6.0)),
            ("units.uav.parameters.y0", f(1.5)),
            ("units.uav.parameters.roll", f(0.03)),
            ("units.uav.parameters.yaw", f(0.02)),
        ],
    )
    .unwrap();
    let t = num(&rolled, "hook_touchdown_time_s");
    assert!((t - 0.005 / 4.5).abs() < 2e-4, "touchdown at {t} s");
    let distance = num(&rolled, "touchdown_distance_m");
    assert!((distance - (6.0 - 60.0 * t)).abs() < 5e-3, "distance {distance} m");
    for (k, want, bound) in [
        ("touchdown_offset_m", 1.5, 1e-4),
        ("touchdown_roll_rad", 0.03, 1e-4),
        ("touchdown_yaw_rad", 0.02, 1e-4),
        ("touchdown_sink_rate_m_s", 4.5, 0.05),
        ("touchdown_speed_m_s", 60.0, 0.05),
    ] {
        let got = num(&rolled, k);
        assert!((got - want).abs() < bound, "{k}: {got} vs {want}");
    }
    let still = run_shipped("scenarios/paper/engagement.toml", std::slice::from_ref(&short)).unwrap();
    let moving = run_shipped("scenarios/paper/engagement_pitching_deck.toml", &[short]).unwrap();
    let omega = TAU / 9.0;
    let rise = 0.5 * omega + 0.01745 * omega * (95.0 + 4.0);
    let (sink_still, sink_moving) = (num(&still, "touchdown_sink_rate_m_s"), num(&moving, "touchdown_sink_rate_m_s"));
    println!("sink still {sink_still}, rising deck {sink_moving} (deck rise {rise})");
    assert!((sink_moving - sink_still - rise).abs() < 0.03, "sink {sink_moving} vs {sink_still} + {rise}");
    let forward = 0.01745 * omega * 20.0;
    let (speed_still, speed_moving) = (num(&still, "touchdown_speed_m_s"), num(&moving, "touchdown_speed_m_s"));
    assert!((speed_moving - (speed_still - forward)).abs() < 0.05, "speed {speed_moving} vs {speed_still} - {forward}");
}

/// Bad input: a deck node held at no rotation (every q component 0, as
/// `"deck.*" = 0.0` instead of `"start"` would hold it) is refused at
/// initialization with the node's name and what was expected.
#[test]
fn a_deck_node_held_at_no_rotation_is_refused_by_name() {
    let mut held = toml::Table::new();
    held.insert("deck.*".into(), toml::Value::Float(0.0));
    let edits = [("master.stop_time", toml::Value::Float(0.001)), ("units.hook.inputs", toml::Value::Table(held))];
    let e = run_shipped("scenarios/paper/engagement.toml", &edits).unwrap_err();
    println!("{e}");
    assert!(e.contains("deck.q") && e.contains("unit quaternion"), "{e}");
}
