//! The paper's landing (scenarios/paper/landing_roll_0.toml) on the tire
//! template's data-book sets, with all three tires swapped from
//! `tire-point` to `tire-fe` by the plugin name alone: the gear loads and
//! contact times of the first impact against the point tires'.

use tailhook_tests::run_text;

/// The first 0.25 s: touchdown, the main gears' peak (about 0.17 s) and
/// the nose gear's touchdown (about 0.10 s). Three FE tires cost about 30 s
/// of wall time per simulated second; 0.25 s keeps the test near 11 s.
const STOP: &str = "stop_time = 0.25";

const EXTRA_METRICS: &str = r#"
[[metrics]]
name = "mlg_left_time_of_max_force_s"
kind = "time-of-max"
signal = "gear_mlg_left.strut_force"

[[metrics]]
name = "mlg_left_max_tire_load_n"
kind = "max"
signal = "tire_mlg_left.vertical_load"
"#;

fn run(fe: bool) -> serde_json::Value {
    let base = tailhook_tests::shipped_text("scenarios/paper/landing_roll_0.toml");
    assert!(base.contains("stop_time = 1.0"), "the scenario's stop time moved: update this test");
    let mut text = base.replace("stop_time = 1.0", STOP) + EXTRA_METRICS;
    if fe {
        for tire in ["nlg", "mlg_left", "mlg_right"] {
            let point = format!("[units.tire_{tire}]\nplugin = \"tire-point\"");
            assert!(text.contains(&point), "the scenario's tire {tire} moved: update this test");
            text = text.replace(&point, &format!("[units.tire_{tire}]\nplugin = \"tire-fe\""));
        }
    }
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), &text).unwrap();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    out.summary["metrics"].clone()
}

/// The fidelity swap of issue 19: the same tires (the data-book sets, each
/// level with its own rows) at either level. What the issue asks, and what
/// is met:
/// - each main gear's peak strut force within 10 % (measured +2.1 %,
///   asserted 5 %) and its first contact within 2 ms (measured 0.2 ms
///   later with tire-fe, asserted 1 ms). Before tire-fe's sidewall and
///   rubber were matched per tire (docs/calibration.md 23) the FE main tire
///   was 14 % under its sheet's load at the rated deflection, bottomed on
///   its rim in this landing and gave +7.9 %.
/// - the nose gear's first contact within 2 ms: measured 0.0 ms (101.0 ms
///   both), asserted 1 ms. Before tire-point's slip curve slid at mu
///   (calibration 26) its spin-up drag was a third of tire-fe's, the
///   airframe pitched down more slowly and the nose touched 1.4 ms later.
/// - the nose gear's peak within 10 %: NOT met, measured +40 % (+37 %
///   before the inflation stopped once converged, which moved the tire's
///   static load by 6e-5: the ripple makes this raw peak good to about
///   +-2 %; +44 % while tire-fe handed over its step-end load instead of
///   the step's mean; 80 elements around the nose tire take it to +26 %). The FE
///   nose tire's load ripples at the element passing (14 % rms rolling at
///   60 m/s on the shipped 40 around, 6.7 % on 80), and rolling at 60 m/s
///   it carries 7-10 % more than standing at the same deflection (its
///   tread's inertia, mesh-converged), neither of which a point tire
///   through the sheet's points has; docs/results.md decomposes it. The
///   nose strut's force, 93 % orifice damping, goes with the square of its
///   stroke rate. Asserted as measured (below 1.45) so a change shows, and
///   left open in the issue.
#[test]
#[ignore = "slow (11 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn landing_with_fe_tires_compares_with_point_tires() {
    let point = run(false);
    let fe = run(true);
    let get = |m: &serde_json::Value, k: &str| m[k].as_f64().unwrap_or_else(|| panic!("metric {k}"));
    for k in [
        "mlg_left_max_force_n",
        "mlg_right_max_force_n",
        "nlg_max_force_n",
        "mlg_left_max_stroke_m",
        "mlg_left_time_of_max_force_s",
        "cg_height_min_m",
        "mlg_left_max_tire_load_n",
        "mlg_left_first_contact_time_s",
        "nlg_first_contact_time_s",
    ] {
        eprintln!("{k}: tire-point {:.4}, tire-fe {:.4}", get(&point, k), get(&fe, k));
    }
    let ratio = |k: &str| get(&fe, k) / get(&point, k);
    for k in ["mlg_left_max_force_n", "mlg_right_max_force_n"] {
        assert!((ratio(k) - 1.0).abs() < 0.05, "{k}: ratio {}", ratio(k));
    }
    assert!(ratio("nlg_max_force_n") < 1.45, "nose gear: ratio {}", ratio("nlg_max_force_n"));
    // First contacts: the issue's 2 ms; measured 0.2 / 0.0 ms, bound 1 ms.
    for (k, bound) in [
        ("mlg_left_first_contact_time_s", 0.001),
        ("mlg_right_first_contact_time_s", 0.001),
        ("nlg_first_contact_time_s", 0.001),
    ] {
        let dt = get(&fe, k) - get(&point, k);
        assert!(dt.abs() < bound, "{k} differs by {dt} s");
    }
    // Stroke +0.2 %, bound 5 %; time of the strut peak 0.2 ms earlier,
    // bound 5 ms; the lowest CG within 0.2 mm, bound 10 mm.
    assert!((ratio("mlg_left_max_stroke_m") - 1.0).abs() < 0.05, "stroke ratio {}", ratio("mlg_left_max_stroke_m"));
    let dt = get(&fe, "mlg_left_time_of_max_force_s") - get(&point, "mlg_left_time_of_max_force_s");
    assert!(dt.abs() < 0.005, "time of peak strut force differs by {dt} s");
    let dz = get(&fe, "cg_height_min_m") - get(&point, "cg_height_min_m");
    assert!(dz.abs() < 0.01, "lowest CG differs by {dz} m");
    // Left and right stay symmetric (wings level) within 3e-3 (measured
    // 1.3e-4: the mesh is not mirror-symmetric across its mid-plane, so the
    // two tires' small lateral forces do not cancel exactly).
    let asymmetry = ratio("mlg_left_max_force_n") / ratio("mlg_right_max_force_n") - 1.0;
    assert!(asymmetry.abs() < 3e-3, "left / right {asymmetry}");
}
