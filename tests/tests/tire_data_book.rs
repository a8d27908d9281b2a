//! The tire template's data-book sets pressed to their sheet's rated and
//! bottoming loads (scenarios/validation/tire_data_book_*.toml), at both
//! fidelity levels: the loaded radii against the data book.

use tailhook_tests::run_shipped;

/// (scenario, rated loaded radius m, bottoming loaded radius m), from the
/// sheets (12.5 / 10.4 in and 9.4 / 7.2 in).
const TIRES: [(&str, f64, f64); 2] = [
    ("scenarios/validation/tire_data_book_30x11.5-14.5.toml", 0.3175, 0.264_16),
    ("scenarios/validation/tire_data_book_22x6.6-10.toml", 0.238_76, 0.182_88),
];

fn radii(scenario: &str, plugin: &str) -> (f64, f64) {
    let s = run_shipped(scenario, &[("units.tire.plugin", plugin.into())]).unwrap();
    let m = |k: &str| s["metrics"][k].as_f64().unwrap_or_else(|| panic!("{scenario} ({plugin}): {k} missing"));
    (m("loaded_radius_rated_m"), m("loaded_radius_bottoming_m"))
}

/// tire-point's law passes through both sheet points, so the press finds
/// them to what the press itself adds: the damping force at 0.2 m/s (800 N)
/// and one macro step's travel. Measured 0.06-0.2 %; asserted 0.5 %.
#[test]
fn point_tire_meets_both_data_books() {
    for (scenario, rated, bottoming) in TIRES {
        let (r, b) = radii(scenario, "tire-point");
        eprintln!("{scenario}: tire-point rated {r:.5} m (sheet {rated}), bottoming {b:.5} m (sheet {bottoming})");
        assert!((r / rated - 1.0).abs() < 5e-3, "{scenario}: rated loaded radius {r}");
        assert!((b / bottoming - 1.0).abs() < 5e-3, "{scenario}: bottoming loaded radius {b}");
    }
}

/// tire-fe on the same sets, each with its `[tire-fe]` rows: each loaded
/// radius within 1 % of the sheet (the issue asks 5 %; measured main
/// +0.07 % / -0.14 %, nose +0.13 % / -0.08 %: the sidewall and rubber are
/// matched per tire, docs/calibration.md entries 22 and 23).
#[test]
#[ignore = "slow (40 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn fe_tire_meets_both_data_books() {
    for (scenario, rated, bottoming) in TIRES {
        let (r, b) = radii(scenario, "tire-fe");
        eprintln!("{scenario}: tire-fe rated {r:.5} m (sheet {rated}), bottoming {b:.5} m (sheet {bottoming})");
        assert!((r / rated - 1.0).abs() < 0.01, "{scenario}: rated loaded radius {r}");
        assert!((b / bottoming - 1.0).abs() < 0.01, "{scenario}: bottoming loaded radius {b}");
    }
}
