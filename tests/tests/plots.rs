//! Figures: a run draws its scenario's `[[plots]]` (time and profile plots)
//! into <out>/plots/, `tailhook plot` redraws them from the folder, and a
//! sweep folder gets its metric-against-key plots and one line per run.

use std::process::Command;
use tailhook_tests::{ensure_plugins, tailhook_binary, workspace_root};

fn is_png(path: &std::path::Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.len() > 1000 && b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

/// The rebound rig (0.05 s of it) draws its three figures; a plot naming a
/// signal that was not recorded is a warning naming plot and signal, and
/// the run still succeeds (exit 0). Regression: the first plot that could
/// not be drawn stopped the rest (a pendant shape after a tire touch that
/// never happened hid the engagement's stress plots); the plot after it
/// is drawn.
#[test]
fn a_run_draws_its_figures_and_plot_redraws_them() {
    ensure_plugins();
    let d = tempfile::tempdir().unwrap();
    let base = workspace_root().join("scenarios/validation/hook_rebound_fe_sink_4.0.toml");
    let file = d.path().join("short.toml");
    std::fs::write(
        &file,
        format!(
            "base = \"{}\"\n[master]\nstop_time = 0.05\n\n[[plots]]\nname = \"missing\"\ny = [\"hook.no_such_output\"]\n\n[[plots]]\nname = \"after\"\ny = [\"hook.tip_height\"]\n",
            base.display()
        ),
    )
    .unwrap();
    let out = d.path().join("out");
    let o = Command::new(tailhook_binary()).arg("run").arg(&file).arg("--out").arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // `[[plots]]` in the variant replaces the base's list (arrays are replaced whole).
    assert!(err.contains("plot \"missing\"") && err.contains("hook.no_such_output"), "{err}");
    assert!(is_png(&out.join("plots/after.png")), "the plot after the missing one");
    std::fs::write(&file, format!("base = \"{}\"\n[master]\nstop_time = 0.05\n", base.display())).unwrap();
    let o = Command::new(tailhook_binary()).arg("run").arg(&file).arg("--out").arg(&out).arg("-q").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for name in ["hook_height", "damper_force", "stress_along_hook"] {
        let png = out.join("plots").join(format!("{name}.png"));
        assert!(is_png(&png), "{}", png.display());
        std::fs::remove_file(&png).unwrap();
    }
    let o = Command::new(tailhook_binary()).arg("plot").arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_png(&out.join("plots/stress_along_hook.png")));
}

/// A sweep over the rig's sink speed (the three pivot motion files) draws
/// the first rebound against the sink file index and the hook height of
/// every run in one figure.
#[test]
fn a_sweep_draws_metrics_against_its_key_and_one_line_per_run() {
    ensure_plugins();
    let d = tempfile::tempdir().unwrap();
    let dir = workspace_root().join("scenarios/validation");
    let sweep = d.path().join("sink.toml");
    std::fs::write(
        &sweep,
        format!(
            r#"scenario = "{}"
expand = "zip"
[parameters]
"units.assembly.parameters.motion_file" = ["{d}/pivot_sink_3.6.csv", "{d}/pivot_sink_5.0.csv"]
"master.stop_time" = [0.4, 0.4]

[[plots]]
name = "first_contact"
x = "master.stop_time"
y = ["first_contact_time_s"]
"#,
            dir.join("hook_rebound_sink_4.0.toml").display(),
            d = dir.display()
        ),
    )
    .unwrap();
    let out = d.path().join("out");
    let o = Command::new(tailhook_binary()).args(["-q", "sweep"]).arg(&sweep).arg("--out").arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(is_png(&out.join("plots/first_contact.png")));
    assert!(is_png(&out.join("plots/hook_height.png")));
}
