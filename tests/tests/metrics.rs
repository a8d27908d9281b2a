//! Summary metrics against closed forms: a point mass thrown up at 10 m/s
//! under gravity (exact for this unit: its update is exact for constant
//! loads). Its vertical speed falls at g, so the mean and the windowed
//! rates of decrease, scaled by 1 / g, are 1; the window after a trigger
//! sees the speed's largest value at the trigger; a label at another
//! metric's time takes the code then.

use tailhook_tests::run_text;

const G: f64 = 9.80665;

#[test]
fn rate_and_window_metrics_on_a_thrown_mass() {
    let d = tempfile::tempdir().unwrap();
    let text = format!(
        r#"
[master]
algorithm = "jacobi"
macro_step = 1e-3
stop_time = 1.5

[units.mass]
plugin = "point-mass"
parameters = {{ m = 2.0, "v0[3]" = 10.0 }}
inputs = {{ "body.*" = 0.0 }}

[[metrics]]
name = "mean_rate_g"
kind = "mean-drop-rate"
signal = "mass.body.v[3]"
when = ["mass.body.r[3]"]
threshold = -1.0
scale = {scale}

[[metrics]]
name = "peak_rate_g"
kind = "max-drop-rate"
signal = "mass.body.v[3]"
window = 0.1
scale = {scale}

[[metrics]]
name = "speed_after_3_m_m_s"
kind = "max-within"
signal = "mass.body.v[3]"
when = ["mass.body.r[3]"]
threshold = 3.0
window = 0.2
"#,
        scale = 1.0 / G
    );
    let outcome = run_text(d.path(), &text).unwrap();
    let m = &outcome.summary["metrics"];
    let get = |k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k}: {m}"));
    // Exact dynamics: the rates are g to rounding (1e-9).
    assert!((get("mean_rate_g") - 1.0).abs() < 1e-9, "{m}");
    assert!((get("peak_rate_g") - 1.0).abs() < 1e-9, "{m}");
    // r = 10 t - g t^2 / 2 first exceeds 3 m at t = 0.3420 s; the speed then
    // is 10 - g t = 6.646 m/s, the largest in the window: within one macro
    // step's change (g * 1 ms = 0.0098 m/s).
    let t3 = (10.0 - (100.0 - 2.0 * G * 3.0f64).sqrt()) / G;
    assert!((get("speed_after_3_m_m_s") - (10.0 - G * t3)).abs() < G * 1e-3, "{m}");
}
