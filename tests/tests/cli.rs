//! The `tailhook` command line: run (with and without a scenario), check,
//! describe, export, and exit codes; summary.json and recording.mcap content.

use std::process::Command;
use tailhook_tests::{mcap_summary, read_mcap, tailhook_binary, workspace_root};

fn tailhook(args: &[&str]) -> std::process::Output {
    Command::new(tailhook_binary()).args(args).current_dir(workspace_root()).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn run_writes_summary_and_recording_with_the_required_fields() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let o = tailhook(&[
        "run",
        "scenarios/verification/two_mass_oscillator.toml",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "left.m1=1.0",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["status"], "completed");
    assert!(s["failure"].is_null());
    assert_eq!(s["stop_time"], 10.0);
    assert_eq!(s["macro_steps"], 10_000);
    assert!(s["wall_time_s"].as_f64().unwrap() > 0.0);
    for unit in ["left", "right"] {
        assert_eq!(s["units"][unit]["steps"], 10_000);
        assert!(s["units"][unit]["wall_time_s"].as_f64().is_some());
        assert!(s["units"][unit]["plugin"].as_str().unwrap().starts_with("twomass-"));
    }
    for m in ["x1_final_m", "x2_final_m", "max_abs_error_x1_m"] {
        assert!(s["metrics"][m].as_f64().is_some(), "{m} missing: {}", s["metrics"]);
    }
    // The closed-form error at 1 ms, Gauss-Seidel, linear extrapolation (the
    // convergence tests show it falls as h^2): measured 16.7 mm on a 10 m
    // amplitude; bound 50 mm, 3x.
    assert!(s["metrics"]["max_abs_error_x1_m"].as_f64().unwrap() < 0.05);
    let mcap = out.join("recording.mcap");
    let summary = mcap_summary(&mcap);
    let topics: Vec<&str> = summary.channels.values().map(|c| c.topic.as_str()).collect();
    assert!(topics.contains(&"/units/left") && topics.contains(&"/units/right"), "{topics:?}");
    for c in summary.channels.values() {
        let schema = c.schema.as_ref().expect("every channel has a schema");
        assert_eq!(schema.encoding, "jsonschema");
        assert_eq!(c.message_encoding, "json");
    }
    let msgs = read_mcap(&mcap);
    // Recorded every 10 ms, from 0 to 10 s inclusive: two units and the master.
    assert_eq!(msgs.len(), 3 * 1001);
    assert!(topics.contains(&"/master"), "{topics:?}");
    let (_, ns, m) = msgs.iter().find(|(t, _, _)| t == "/units/left").unwrap();
    assert_eq!(*ns, 0);
    assert_eq!(m["x1"], 0.0);
    assert_eq!(m["v1"], 100.0);
}

#[test]
fn run_without_a_scenario_runs_the_built_in_default() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("default");
    let o = tailhook(&["run", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("built-in default"), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("max_abs_error_x1_m"));
    assert!(out.join("summary.json").exists() && out.join("recording.mcap").exists());
}

#[test]
fn quiet_run_prints_nothing() {
    let d = tempfile::tempdir().unwrap();
    let o = tailhook(&["-q", "run", "--out", d.path().to_str().unwrap()]);
    assert!(o.status.success());
    assert!(o.stdout.is_empty() && o.stderr.is_empty(), "{} {}", text(&o.stdout), text(&o.stderr));
}

#[test]
fn check_accepts_the_shipped_scenario_and_refuses_a_bad_one() {
    let o = tailhook(&["check", "scenarios/verification/two_mass_oscillator.toml"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("ok: 2 units"));
    let d = tempfile::tempdir().unwrap();
    let bad = d.path().join("bad.toml");
    std::fs::write(
        &bad,
        "[master]\nalgorithm = \"sideways\"\nmacro_step = 1e-3\nstop_time = 1\n[units.a]\nplugin = \"fault-unit\"\n",
    )
    .unwrap();
    let o = tailhook(&["check", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("bad.toml") && e.contains("master.algorithm") && e.contains("unknown variant `sideways`"),
        "{e}"
    );
}

#[test]
fn a_failed_run_exits_one_and_keeps_its_recording() {
    let d = tempfile::tempdir().unwrap();
    let scenario = d.path().join("fault.toml");
    std::fs::write(
        &scenario,
        "[master]\nalgorithm = \"jacobi\"\nmacro_step = 1e-3\nstop_time = 1\n\
         [units.f]\nplugin = \"fault-unit\"\nparameters = { fail_at = 0.2, mode = 1 }\ninputs = { u = 1.0 }\n",
    )
    .unwrap();
    let out = d.path().join("out");
    let o = tailhook(&["run", scenario.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let e = text(&o.stderr);
    assert!(e.contains("unit `f` failed at t = 0.2 s") && e.contains("injected failure"), "{e}");
    mcap_summary(&out.join("recording.mcap"));
    let msgs: Vec<_> = read_mcap(&out.join("recording.mcap")).into_iter().filter(|m| m.0 == "/units/f").collect();
    assert_eq!(msgs.len(), 201, "0 to 0.2 s every ms");
    // y' = 1 + u with u = 1: y(0.2) = 0.4.
    assert!((msgs.last().unwrap().2["y"].as_f64().unwrap() - 0.4).abs() < 1e-12);
}

#[test]
fn describe_lists_variables_units_and_capabilities() {
    let o = tailhook(&["describe", "twomass-right"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    for part in ["twomass-right", "interpolate inputs true", "get/set state true", "Fc", "N/m", "Fc <- x1, v1"] {
        assert!(s.contains(part), "describe lacks {part:?}:\n{s}");
    }
    let o = tailhook(&["describe", "no-such-unit"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("unknown unit plugin \"no-such-unit\""));
}

#[test]
fn export_writes_a_standard_fmu_layout() {
    let d = tempfile::tempdir().unwrap();
    let fmu = d.path().join("driver.fmu");
    let o = tailhook(&["export", "kinematic-driver", "-o", fmu.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let names: Vec<String> = (0..zip.len()).map(|i| zip.by_index(i).unwrap().name().unwrap().to_string()).collect();
    assert!(names.contains(&"modelDescription.xml".to_string()), "{names:?}");
    assert!(names.contains(&"binaries/linux64/kinematic_driver.so".to_string()), "{names:?}");
    // The exported archive loads back and describes itself identically.
    let o = tailhook(&["describe", fmu.to_str().unwrap()]);
    assert!(o.status.success() && text(&o.stdout).contains("drive.r[1]"));
}

/// Regression: run from the workspace with a relative path, a variant
/// (hook_rebound_fe_sink_4.0.toml, base hook_rebound_sink_4.0.toml in the
/// same folder) read its base's `motion_file` as
/// scenarios/validation/scenarios/validation/pivot_sink_4.0.csv: the base's
/// folder was prefixed twice. Anchored paths are absolute now.
#[test]
fn a_relative_variant_reads_its_base_files_once() {
    tailhook_tests::ensure_plugins();
    let o = std::process::Command::new(tailhook_tests::tailhook_binary())
        .current_dir(tailhook_tests::workspace_root())
        .args(["check", "scenarios/validation/hook_rebound_fe_sink_4.0.toml"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
}

/// `--set UNIT.plugin=NAME` swaps a unit's fidelity level from the command
/// line as editing the scenario's `units.UNIT.plugin` does; a unit the
/// scenario does not have is refused, not created.
#[test]
fn set_plugin_swaps_the_fidelity_level() {
    let scenario = "scenarios/paper/engagement.toml";
    let o = tailhook(&["check", scenario, "--set", "hook.plugin=hook-fe"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // hook-rigid's modal-stress parameter is not hook-fe's: the message
    // names the plugin the swap put there.
    let o = tailhook(&["check", scenario, "--set", "hook.plugin=hook-fe", "--set", "hook.stress_mode_damping=0.05"]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(e.contains("unit `hook` (hook-fe) has no parameter \"stress_mode_damping\""), "{e}");
    let o = tailhook(&["check", scenario, "--set", "hoook.plugin=hook-fe"]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(e.contains("units.hoook.plugin") && e.contains("unknown unit \"hoook\""), "{e}");
}

/// Regression (issue 16, item 12): a parameter a unit refuses when it is
/// initialized (a negative spring stiffness) made `run` exit 1, a failed
/// simulation, where `check` exits 2, bad input. Both now say 2 with the
/// same message naming the unit and the unit's reason; the run's summary
/// says "failed" with the failure.
#[test]
fn a_refused_parameter_is_bad_input_for_run_as_for_check() {
    let d = tempfile::tempdir().unwrap();
    tailhook_tests::build_c_fixture(&d.path().join("osc"), &[]);
    let scenario = d.path().join("negative_k.toml");
    std::fs::write(
        &scenario,
        "[master]\nalgorithm = \"jacobi\"\nmacro_step = 1e-3\nstop_time = 0.1\n\
         [units.osc]\nplugin = \"./osc\"\nparameters = { k = -1.0 }\ninputs = { F = 0.0 }\n",
    )
    .unwrap();
    let out = d.path().join("out");
    let run = tailhook(&["run", scenario.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let check = tailhook(&["check", scenario.to_str().unwrap()]);
    assert_eq!((run.status.code(), check.status.code()), (Some(2), Some(2)));
    let (r, c) = (text(&run.stderr), text(&check.stderr));
    assert!(c.contains("units.osc") && c.contains("k must be >= 0"), "{c}");
    // `run` also echoes the unit's own log line (warnings are shown there).
    let error = |t: &str| t.lines().filter(|l| l.starts_with("error: ")).map(String::from).collect::<Vec<_>>();
    assert_eq!(error(&r), error(&c), "run and check say the same");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["status"], "failed");
}

/// `tailhook bench` prints the two tailhook rows with a positive cost per
/// macro step, and says plainly when the Python masters cannot run (a
/// Python that does not exist) instead of failing. What it measures is
/// speed, which no test asserts; this holds its table's shape.
#[test]
fn bench_prints_the_masters_table_without_python() {
    let o = tailhook(&["bench", "--steps", "2000", "--repeat", "1", "--python", "/nonexistent/python"]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{out}{}", text(&o.stderr));
    for row in ["tailhook, Gauss-Seidel", "tailhook bare"] {
        let line = out.lines().find(|l| l.starts_with(row)).unwrap_or_else(|| panic!("no row {row}: {out}"));
        let us: f64 = line.split_whitespace().rev().nth(2).and_then(|x| x.parse().ok()).expect("us / step");
        assert!(us > 0.0 && us.is_finite(), "{line}");
    }
    assert!(out.contains("no Python masters: /nonexistent/python does not run"), "{out}");
}
