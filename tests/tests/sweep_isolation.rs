//! Each run of a sweep in a process of its own (issue 16, item 4). Regression:
//! one crashing run killed the whole sweep (no results.csv, no sweep.json,
//! the remaining runs never started) and there was no per-run timeout.

use std::path::Path;
use std::process::Command;
use tailhook_tests::{build_c_fixture, ensure_plugins, tailhook_binary, write_scenario};

/// The sweep's per-run wall-time limit [s]; the hanging run is stopped
/// after it (SIGTERM, then SIGKILL after the grace, being stuck in its unit).
const TIMEOUT_S: f64 = 2.0;

fn fixture(dir: &Path, name: &str, flags: &[&str]) {
    build_c_fixture(&dir.join(name), flags);
}

#[test]
fn a_sweep_with_a_crashing_and_a_hanging_run_writes_every_row() {
    ensure_plugins();
    let d = tempfile::tempdir().unwrap();
    fixture(d.path(), "osc_ok", &[]);
    fixture(d.path(), "osc_segv", &["-DFAIL_AT=0.1", "-DFAIL_MODE=2"]);
    fixture(d.path(), "osc_hang", &["-DFAIL_AT=0.1", "-DFAIL_MODE=4"]);
    write_scenario(
        d.path(),
        "scenario.toml",
        r#"
[master]
algorithm = "gauss-seidel"
macro_step = 1e-3
stop_time = 0.5
[units.osc]
plugin = "./osc_ok"
inputs = { F = 0.0 }
[[metrics]]
name = "x_final_m"
kind = "final"
signal = "osc.x"
"#,
    );
    let sweep = write_scenario(
        d.path(),
        "sweep.toml",
        &format!(
            r#"
scenario = "scenario.toml"
timeout_s = {TIMEOUT_S}
[parameters]
"units.osc.plugin" = ["./osc_ok", "./osc_segv", "./osc_hang", "./osc_ok"]
"#
        ),
    );
    let out = d.path().join("out");
    let run = Command::new(tailhook_binary())
        .args(["-q", "sweep"])
        .arg(&sweep)
        .args(["--jobs", "2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(1), "runs not ok: exit 1; {}", String::from_utf8_lossy(&run.stderr));
    let table = std::fs::read_to_string(out.join("results.csv")).expect("results.csv written");
    let mut reader = csv::Reader::from_reader(table.as_bytes());
    let headers = reader.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name}: {headers:?}"));
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 4, "{table}");
    let status: Vec<&str> = rows.iter().map(|r| &r[col("status")]).collect();
    assert_eq!(status, ["ok", "crashed", "timeout", "ok"], "{table}");
    assert!(rows[1][col("message")].contains("SIGSEGV"), "{table}");
    assert!(rows[2][col("message")].contains("timeout_s = 2 s"), "{table}");
    assert!(!rows[0][col("x_final_m")].is_empty() && rows[0][col("x_final_m")] == rows[3][col("x_final_m")], "{table}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(manifest["failed"], 2, "{manifest}");
}
