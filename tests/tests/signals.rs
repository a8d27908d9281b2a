//! Ctrl-C and SIGTERM keep what a run computed (issue 16, item 1): the run
//! stops at the end of its macro step, finishes its recording, writes
//! summary.json with `status = "interrupted"` and exits 130 / 143; a sweep
//! stops launching runs and still writes its table. Regression: with no
//! handler the engagement run interrupted at 2 s kept no summary and an
//! MCAP without its footer, messages only to 1.12 s.

use nix::sys::signal::{Signal, kill, killpg};
use nix::unistd::Pid;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use tailhook_tests::{ensure_plugins, mcap_summary, read_mcap, tailhook_binary, workspace_root};

fn summary(path: &Path) -> Option<serde_json::Value> {
    serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
}

/// Waits until `file` shows the run stepping (summary "running" and a
/// recording of more than `bytes`), at most 120 s.
fn wait_for_progress(out: &Path, bytes: u64) {
    let start = Instant::now();
    loop {
        let running = summary(&out.join("summary.json")).is_some_and(|s| s["status"] == "running");
        let size = std::fs::metadata(out.join("recording.mcap")).map_or(0, |m| m.len());
        if running && size > bytes {
            return;
        }
        assert!(start.elapsed() < Duration::from_secs(120), "the run never got going");
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn send(child: &Child, signal: &str) {
    let number = match signal {
        "INT" => Signal::SIGINT,
        "TERM" => Signal::SIGTERM,
        other => panic!("no signal {other} here"),
    };
    kill(Pid::from_raw(child.id() as i32), number).unwrap_or_else(|e| panic!("kill -{signal} failed: {e}"));
}

fn spawn(args: &[&str]) -> Child {
    ensure_plugins();
    Command::new(tailhook_binary())
        .args(args)
        .current_dir(workspace_root())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

/// The engagement run (3.5 s simulated, several seconds of wall time here)
/// interrupted once it records: exit status `code`, the summary says who
/// stopped it and when, the MCAP has its summary section and footer, and
/// its last message is within one record interval (2 ms) of that time.
fn interrupt_run(signal: &str, code: i32) {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let mut child = spawn(&["--quiet", "run", "scenarios/paper/engagement.toml", "--out", out.to_str().unwrap()]);
    wait_for_progress(&out, 200_000);
    send(&child, signal);
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(code), "exit status after {signal}");
    let s = summary(&out.join("summary.json")).expect("summary.json written");
    assert_eq!(s["status"], "interrupted", "{s}");
    assert_eq!(s["interrupted"]["signal"], format!("SIG{signal}"), "{s}");
    let t = s["interrupted"]["time"].as_f64().unwrap();
    assert!(t > 0.0 && t < 3.5, "interrupted at {t} s");
    assert_eq!(s["simulated_time_s"].as_f64(), Some(t));
    // Regression: an interrupted run was judged on its partial metrics and
    // called "not safe"; the limits judge whole runs only.
    assert_eq!(s["verdict"]["judged"], false, "{}", s["verdict"]);
    assert!(s["verdict"]["safe"].is_null(), "{}", s["verdict"]);
    mcap_summary(&out.join("recording.mcap"));
    let last = read_mcap(&out.join("recording.mcap")).iter().map(|(_, time, _)| *time).max().unwrap();
    let last = last as f64 * 1e-9;
    assert!((t - last).abs() <= 2e-3 + 1e-9, "last message at {last} s, stopped at {t} s");
}

#[test]
fn sigint_keeps_the_run_s_summary_and_recording() {
    interrupt_run("INT", 130);
}

#[test]
fn sigterm_keeps_the_run_s_summary_and_recording() {
    interrupt_run("TERM", 143);
}

/// A sweep interrupted in its first run: that run is a row marked
/// `interrupted`, the runs not started are rows saying so, results.csv and
/// sweep.json are written, and the sweep exits 130.
#[test]
fn an_interrupted_sweep_writes_its_table() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("sweep");
    let mut child = spawn(&[
        "--quiet",
        "sweep",
        "scenarios/paper/sweep_touchdown.toml",
        "--jobs",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    wait_for_progress(&out.join("runs").join("run-0000"), 100_000);
    send(&child, "INT");
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let table = std::fs::read_to_string(out.join("results.csv")).expect("results.csv written");
    let rows: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(rows.len(), 7, "{table}");
    assert!(rows.iter().all(|r| r.contains("interrupted")), "{table}");
    assert!(out.join("sweep.json").exists());
}

/// Regression (issue 16, item 7): a run that died left the previous run's
/// summary.json (`completed`) and plots beside its own truncated recording.
/// The summary now says `running` from the start and the old plots are
/// gone: a run killed outright (SIGKILL, no handler can run) leaves a
/// folder that says what it holds.
#[test]
fn a_killed_run_leaves_no_earlier_run_s_summary_or_plots() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let first = Command::new(tailhook_binary())
        .args(["--quiet", "run", "scenarios/paper/engagement.toml", "--set", "master.stop_time=0.02", "--out"])
        .arg(&out)
        .current_dir(workspace_root())
        .status()
        .unwrap();
    assert!(first.success());
    assert_eq!(summary(&out.join("summary.json")).unwrap()["status"], "completed");
    assert!(out.join("plots").is_dir(), "the first run drew no plots");
    let mut child = spawn(&["--quiet", "run", "scenarios/paper/engagement.toml", "--out", out.to_str().unwrap()]);
    wait_for_progress(&out, 100_000);
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(summary(&out.join("summary.json")).unwrap()["status"], "running");
    assert!(!out.join("plots").exists(), "the first run's plots are still there");
}

/// Regression (issue 16, item 8): on a full disk the run simulated on to
/// its stop time and then exited 2 (bad input) with no summary and without
/// the OS's cause or the time. With recording.mcap a link to /dev/full
/// (every write: ENOSPC), the run stops at the first failed write, exits
/// 1, and its summary (written beside it) says `failed` with the path, the
/// OS error and the simulated time.
#[test]
#[cfg(target_os = "linux")]
fn a_full_disk_stops_the_run_with_the_os_error_and_the_time() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    std::fs::create_dir_all(&out).unwrap();
    std::os::unix::fs::symlink("/dev/full", out.join("recording.mcap")).unwrap();
    ensure_plugins();
    let run = Command::new(tailhook_binary())
        .args(["--quiet", "run", "scenarios/paper/landing_roll_0.toml", "--out"])
        .arg(&out)
        .current_dir(workspace_root())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("recording.mcap") && stderr.contains("No space left on device"), "{stderr}");
    let s = summary(&out.join("summary.json")).expect("summary.json written");
    assert_eq!(s["status"], "failed", "{s}");
    let message = s["recording_failure"].as_str().unwrap();
    assert!(message.contains("os error 28") && message.contains("at t = "), "{message}");
    // It stopped at once: far short of the scenario's 1 s.
    assert!(s["simulated_time_s"].as_f64().unwrap() < 0.5, "{s}");
}

/// Regression (review of issue 16): a scenario refused after the "running"
/// summary was written (its scene naming no output) left the folder saying
/// "running" for a run that never stepped. Every refusal now comes before
/// the folder is touched: the previous run's summary stays as it was.
#[test]
fn a_refused_scene_leaves_the_previous_run_s_folder_alone() {
    ensure_plugins();
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run");
    let scenario = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let run = |extra: &str| {
        let text = std::fs::read_to_string(&scenario).unwrap() + extra;
        let file = tailhook_tests::write_scenario(d.path(), "scenario.toml", &text);
        Command::new(tailhook_binary())
            .args(["--quiet", "run"])
            .arg(&file)
            .arg("--out")
            .arg(&out)
            .stderr(Stdio::null())
            .status()
            .unwrap()
    };
    assert!(run("").success());
    let bad = "\n[[scene.spheres]]\nname = \"ghost\"\nsize = [0.1, 0.1, 0.1]\nposition = \"left.no_such_output\"\n";
    assert_eq!(run(bad).code(), Some(2), "the scene is refused as bad input");
    assert_eq!(summary(&out.join("summary.json")).unwrap()["status"], "completed");
}

/// A scenario running the C fixture as an .fmu archive (built with
/// `flags`), 1 ms steps of 1 ms wall time each, for 5 s; `extra` goes into
/// [units.osc].
fn fixture_scenario(dir: &Path, flags: &[&str], extra: &str) -> std::path::PathBuf {
    let mut all = vec!["-DSTEP_SLEEP_US=1000"];
    all.extend(flags);
    let folder = tailhook_tests::build_c_fixture(&dir.join("osc"), &all);
    tailhook_tests::zip_folder(&folder, &dir.join("osc.fmu"));
    let text = format!(
        "[master]\nalgorithm = \"gauss-seidel\"\nmacro_step = 1e-3\nstop_time = 5.0\n\
         [units.osc]\nplugin = \"./osc.fmu\"\ninputs = {{ F = 0.0 }}\n{extra}\n"
    );
    tailhook_tests::write_scenario(dir, "scenario.toml", &text)
}

/// `tailhook run SCENARIO --out OUT` with its temporary folder in `tmp`.
fn run_with_tmpdir(scenario: &Path, out: &Path, tmp: &Path) -> Command {
    ensure_plugins();
    let mut c = Command::new(tailhook_binary());
    c.args(["--quiet", "run"]).arg(scenario).arg("--out").arg(out).env("TMPDIR", tmp).stderr(Stdio::null());
    c
}

fn unpacked_folders(tmp: &Path) -> Vec<String> {
    std::fs::read_dir(tmp)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("tailhook-fmu-"))
        .collect()
}

/// Regression (issue 16, archives): a run ended by a second Ctrl-C (its
/// unit hung, so the first could not stop it at a macro step) left the
/// folder its .fmu was unpacked into. The second signal now removes it.
#[test]
fn a_second_sigint_removes_the_unpacked_fmu_folder() {
    let d = tempfile::tempdir().unwrap();
    let tmp = d.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let scenario = fixture_scenario(d.path(), &["-DFAIL_AT=0.3", "-DFAIL_MODE=4"], "");
    let out = d.path().join("run");
    let mut child = run_with_tmpdir(&scenario, &out, &tmp).spawn().unwrap();
    let start = Instant::now();
    while unpacked_folders(&tmp).is_empty() || summary(&out.join("summary.json")).is_none() {
        assert!(start.elapsed() < Duration::from_secs(60), "the run never started");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Past 0.3 s of wall time the unit hangs inside fmi2DoStep.
    std::thread::sleep(Duration::from_millis(1500));
    send(&child, "INT");
    std::thread::sleep(Duration::from_millis(500));
    assert!(child.try_wait().unwrap().is_none(), "the hung run ended on the first SIGINT");
    send(&child, "INT");
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    assert_eq!(unpacked_folders(&tmp), Vec::<String>::new(), "unpacked folders left behind");
}

/// A Ctrl-C at the terminal goes to the whole foreground process group. An
/// isolated unit's host has a group of its own, so the master stops at its
/// macro step as for any run ("interrupted", exit 130) instead of seeing
/// its unit die of SIGINT ("failed"); and the .fmu's folder is removed.
#[test]
fn ctrl_c_at_the_terminal_interrupts_a_run_with_isolated_units() {
    use std::os::unix::process::CommandExt;
    let d = tempfile::tempdir().unwrap();
    let tmp = d.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let scenario = fixture_scenario(d.path(), &[], "isolation = \"process\"");
    let out = d.path().join("run");
    let mut child = run_with_tmpdir(&scenario, &out, &tmp).process_group(0).spawn().unwrap();
    wait_for_progress(&out, 2_000);
    // The process group of our own child (its pid).
    killpg(Pid::from_raw(child.id() as i32), Signal::SIGINT).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let s = summary(&out.join("summary.json")).unwrap();
    assert_eq!(s["status"], "interrupted", "{s}");
    mcap_summary(&out.join("recording.mcap"));
    assert_eq!(unpacked_folders(&tmp), Vec::<String>::new(), "unpacked folders left behind");
}
