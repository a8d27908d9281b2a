//! Issue 23, the approach: approach-control flies uav-6dof down the 3.5
//! deg glide slope (scenarios/validation/approach_glide_slope.toml, no
//! gear): in still air it settles on the path at the trim the airframe's
//! polars give in closed form, and it recovers from a step gust.

use tailhook_tests::run_shipped;

const SCENARIO: &str = "scenarios/validation/approach_glide_slope.toml";

fn num(s: &serde_json::Value, k: &str) -> f64 {
    s["metrics"][k].as_f64().unwrap_or_else(|| panic!("{k} missing: {}", s["metrics"]))
}

/// The glide-slope trim of the airframe's polars (uav defaults: C_L =
/// 0.24 + 2.8 alpha, C_D = 0.02 + 0.07 C_L^2, S = 74 m2, rho = 1.225), on
/// the path 60 m/s over the deck at 3.5 deg with 15 m/s wind over deck and
/// the thrust along the body x axis: along the air path T cos(alpha) - D +
/// W sin(gamma_a) = 0, across it L + T sin(alpha) - W cos(gamma_a) = 0.
/// Returns (alpha, thrust), solved by fixed-point iteration.
fn closed_form_trim() -> (f64, f64) {
    let (m, g, rho, area) = (16_500.0, 9.80665, 1.225, 74.0);
    let sink = 60.0 * 3.5_f64.to_radians().tan();
    let (u, w) = (75.0, sink);
    let gamma = (w / u).atan();
    let q = 0.5 * rho * (u * u + w * w);
    let weight = m * g;
    let (mut alpha, mut thrust) = (0.14, 4000.0);
    for _ in 0..200 {
        let cl = (weight * gamma.cos() - thrust * f64::sin(alpha)) / (q * area);
        alpha = (cl - 0.24) / 2.8;
        let drag = q * area * (0.02 + 0.07 * cl * cl);
        thrust = (drag - weight * gamma.sin()) / alpha.cos();
    }
    (alpha, thrust)
}

/// Still air, started on the path at the trim pitch: from 2 s on (the
/// controller's integrators take up the trim's last percent) the CG stays
/// within 0.2 m of the glide path (measured -0.074 to -0.003 m) and the
/// airspeed within 0.2 m/s of its 75 m/s (measured 74.98-75.03); at 12 s
/// alpha and thrust are the closed-form trim's within 1e-3 rad and 3 %
/// (measured 0.13984 rad against 0.13930 and 4408 N against 4346 N, 1.4
/// %: the uav interpolates its coefficients linearly between the table's
/// alpha points, the closed form takes the polars themselves); the uav's
/// ledger (with the control moment's work) closes to 1e-13 (measured
/// 9.5e-15).
#[test]
fn the_controller_holds_the_glide_slope_in_still_air() {
    let s = run_shipped(SCENARIO, &[]).unwrap();
    let (lo, hi) = (num(&s, "glide_path_error_min_m"), num(&s, "glide_path_error_max_m"));
    println!("path error {lo} .. {hi} m; final {}", num(&s, "glide_path_error_final_m"));
    assert!(lo > -0.2 && hi < 0.2, "path error {lo} .. {hi} m");
    let (v_lo, v_hi) = (num(&s, "airspeed_min_m_s"), num(&s, "airspeed_max_m_s"));
    assert!(v_lo > 74.8 && v_hi < 75.2, "airspeed {v_lo} .. {v_hi} m/s");
    let (alpha, thrust) = closed_form_trim();
    let (a, t) = (num(&s, "alpha_final_rad"), num(&s, "thrust_final_n"));
    println!("trim: alpha {a} rad (closed form {alpha}), thrust {t} N (closed form {thrust})");
    assert!((a - alpha).abs() < 1e-3, "alpha {a} vs {alpha}");
    assert!((t / thrust - 1.0).abs() < 0.03, "thrust {t} vs {thrust}");
    let closure = s["energy_ledger"]["closure"].as_f64().unwrap();
    assert!(closure < 1e-13, "ledger {closure}");
}

/// A step gust: a 2 m/s downdraft from t = 0 on the still-air trim. The
/// path error peaks below 1 m (measured 0.69 m at about 4 s) and is back
/// within 0.25 m by 12 s (measured 0.05 m), the airspeed held within 0.5
/// m/s (measured 74.65-74.94).
#[test]
fn the_controller_recovers_from_a_step_downdraft() {
    let gust = ("units.uav.inputs.\"control.wind[3]\"", toml::Value::Float(-2.0));
    let s = run_shipped(SCENARIO, &[gust]).unwrap();
    let (lo, last) = (num(&s, "glide_path_error_min_m"), num(&s, "glide_path_error_final_m"));
    println!("downdraft: path error down to {lo} m, {last} m at 12 s");
    assert!(lo > -1.0, "path error {lo} m");
    assert!(last.abs() < 0.25, "path error at 12 s {last} m");
    let (v_lo, v_hi) = (num(&s, "airspeed_min_m_s"), num(&s, "airspeed_max_m_s"));
    assert!(v_lo > 74.5 && v_hi < 75.5, "airspeed {v_lo} .. {v_hi} m/s");
}

/// The approach, touchdown and arrest (scenarios/paper/approach.toml): the
/// controller brings the hook to the deck where the glide path aims it, 4
/// m before the pendant (bound 0.1 m, measured 4.03 m), on the path (CG
/// within 0.1 m of it at the touchdown, measured 0.013 m) at the path's
/// sink, 60 tan(3.5 deg) = 3.670 m/s (bound 0.1 m/s: the hook's own
/// swing; measured 3.654), and the arrest that follows is safe; the ledger
/// closes within 5e-4 (measured 7.3e-5; 6.7e-5 before tire-point slid
/// at mu). Regression (the gears' fall): the struts' unsprung masses
/// carried gravity but reported no potential energy, so on the 49 m
/// descent each gear's ledger row missed m_u g dz
/// (-19.5 kJ nose, -38.6 kJ each main; closure 2.8e-3); now each row's
/// residual is under 100 J (measured 2.4-6.5 J).
#[test]
#[ignore = "slow (20 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn the_approach_lands_on_its_aim_and_the_gears_book_their_fall() {
    let s = run_shipped("scenarios/paper/approach.toml", &[]).unwrap();
    assert_eq!(s["status"], "completed", "{}", s["failure"]);
    let distance = num(&s, "touchdown_distance_m");
    let error = num(&s, "glide_path_error_at_touchdown_m");
    let sink = num(&s, "touchdown_sink_rate_m_s");
    println!("touchdown {distance} m before the pendant, {error} m off the path, sink {sink} m/s");
    assert!((distance - 4.0).abs() < 0.1, "touchdown {distance} m before the pendant");
    assert!(error.abs() < 0.1, "{error} m off the glide path at touchdown");
    assert!((sink - 60.0 * 3.5_f64.to_radians().tan()).abs() < 0.1, "sink {sink} m/s");
    assert_eq!(s["verdict"]["safe"], true, "{}", s["verdict"]);
    let ledger = &s["energy_ledger"];
    let closure = ledger["closure"].as_f64().unwrap();
    assert!(closure < 5e-4, "ledger closes to {closure}");
    for gear in ["gear_nlg", "gear_mlg_left", "gear_mlg_right"] {
        let r = ledger["units"][gear]["residual_j"].as_f64().unwrap();
        assert!(r.abs() < 100.0, "{gear}: residual {r} J");
    }
}
