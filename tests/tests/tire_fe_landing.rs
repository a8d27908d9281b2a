//! The paper's landing (scenarios/paper/landing_roll_0.toml) with the main
//! tires swapped from `tire-point` to `tire-fe` by the plugin name alone:
//! it runs, and the gear loads of the first impact compare with the point
//! tire's within stated bands.

use tailhook_tests::run_text;

/// The first 0.25 s: touchdown, the main gears' peak (about 0.17 s) and
/// the nose gear's touchdown (about 0.11 s). Two FE tires cost about 35 s of
/// wall time per simulated second; 0.25 s keeps the test near 10-15 s.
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
    // Both levels on the same tire: the data-book sets of the tire template.
    let footprint = ["30x11.5-14.5-footprint-2.4MPa.toml", "22x6.6-10-footprint-2.0MPa.toml"];
    for (old, new) in footprint.iter().zip(["30x11.5-14.5.toml", "22x6.6-10.toml"]) {
        assert!(text.contains(old), "the scenario's tire set {old} moved: update this test");
        text = text.replace(old, new);
    }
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

#[test]
#[ignore = "slow (11 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn landing_with_fe_main_tires_compares_with_point_tires() {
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
    ] {
        eprintln!("{k}: tire-point {:.4}, tire-fe {:.4}", get(&point, k), get(&fe, k));
    }
    // Bands. The FE tire is softer than the point tire's pressure-footprint
    // law (about 0.6 of its load at a given deflection), so it deflects
    // deeper, and its coarse mesh makes the load ripple at the facet-passing
    // frequency (about 1 kHz at 60 m/s), which the strut's peak force and
    // the tire's peak load pick up. The impulse the gear must absorb is the
    // same, so strokes, timing and the CG's lowest point agree closely.
    let ratio = |k: &str| get(&fe, k) / get(&point, k);
    for k in ["mlg_left_max_force_n", "mlg_right_max_force_n", "nlg_max_force_n"] {
        assert!((ratio(k) - 1.0).abs() < 0.25, "{k}: ratio {}", ratio(k));
    }
    assert!((ratio("mlg_left_max_stroke_m") - 1.0).abs() < 0.05, "stroke ratio {}", ratio("mlg_left_max_stroke_m"));
    let dt = get(&fe, "mlg_left_time_of_max_force_s") - get(&point, "mlg_left_time_of_max_force_s");
    assert!(dt.abs() < 0.01, "time of peak strut force differs by {dt} s");
    let dz = get(&fe, "cg_height_min_m") - get(&point, "cg_height_min_m");
    assert!(dz.abs() < 0.03, "lowest CG differs by {dz} m");
    // Left and right stay symmetric (wings level): the FE units are deterministic.
    assert!((ratio("mlg_left_max_force_n") / ratio("mlg_right_max_force_n") - 1.0).abs() < 1e-3);
}
