//! After a unit returns fmi2Error or fmi2Fatal the master keeps to the FMI 2.0
//! state machine (section 2.1.3), proved by a C fixture that writes down every
//! call it receives. Regression (issue 16, item 10): after fmi2Fatal the master
//! still called fmi2FreeFMUstate and fmi2Terminate.

use std::path::Path;
use tailhook_tests::{build_c_fixture, run_text};

/// Builds the C fixture failing in `mode` (5 fmi2Error, 6 fmi2Fatal) at
/// 0.5 s and runs it for 1 s; the calls it received, in order.
fn calls_around_failure(dir: &Path, mode: u8, isolated: bool) -> (tailhook_master::RunOutcome, Vec<String>) {
    let log = dir.join("calls.log");
    let flags = [format!("-DCALL_LOG=\"{}\"", log.display()), "-DFAIL_AT=0.5".into(), format!("-DFAIL_MODE={mode}")];
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    build_c_fixture(&dir.join("osc"), &flags);
    let isolation = if isolated { "isolation = \"process\"" } else { "" };
    let text = format!(
        r#"
[master]
algorithm = "gauss-seidel"
macro_step = 1e-2
stop_time = 1.0
[units.osc]
plugin = "./osc"
inputs = {{ F = 0.0 }}
{isolation}
"#
    );
    let out = run_text(dir, &text).unwrap();
    let calls = std::fs::read_to_string(&log).unwrap().lines().map(String::from).collect();
    (out, calls)
}

/// The calls after the failing fmi2DoStep (the first step ending at 0.5 s:
/// the 50th).
fn after_failure(calls: &[String]) -> &[String] {
    let steps: Vec<usize> = calls.iter().enumerate().filter(|(_, c)| *c == "fmi2DoStep").map(|(i, _)| i).collect();
    assert_eq!(steps.len(), 50, "the fixture fails in its 50th step (0.49 -> 0.5 s): {calls:?}");
    &calls[steps[49] + 1..]
}

fn after_error(isolated: bool) {
    let d = tempfile::tempdir().unwrap();
    let (out, calls) = calls_around_failure(d.path(), 5, isolated);
    let failure = out.failure.expect("the run failed");
    assert!(failure.to_string().contains("fmi2DoStep returned fmi2Error"), "{failure}");
    let after = after_failure(&calls);
    assert_eq!(after.last().map(String::as_str), Some("fmi2FreeInstance"), "{after:?}");
    let allowed = ["fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2FreeInstance"];
    assert!(after.iter().all(|c| allowed.contains(&c.as_str())), "illegal calls after fmi2Error: {after:?}");
}

fn after_fatal(isolated: bool) {
    let d = tempfile::tempdir().unwrap();
    let (out, calls) = calls_around_failure(d.path(), 6, isolated);
    let failure = out.failure.expect("the run failed");
    assert!(failure.to_string().contains("fmi2DoStep returned fmi2Fatal"), "{failure}");
    assert_eq!(after_failure(&calls), &[] as &[String], "calls after fmi2Fatal");
}

#[test]
fn after_fmi2error_the_instance_is_freed_but_not_terminated_or_stepped() {
    after_error(false);
}

#[test]
fn after_fmi2fatal_no_function_of_the_fmu_is_called() {
    after_fatal(false);
}

/// The same discipline when the unit runs in its own process (the host
/// drives it through the same importer code).
#[test]
fn an_isolated_unit_keeps_the_state_machine_after_fmi2error() {
    after_error(true);
}

#[test]
fn an_isolated_unit_keeps_the_state_machine_after_fmi2fatal() {
    after_fatal(true);
}
