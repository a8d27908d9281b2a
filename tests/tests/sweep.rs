//! `tailhook sweep`: a sweep file expands into runs on worker threads, one
//! results table; shards of it merged give the unsharded table byte for
//! byte; bad sweep files and incomplete merges are refused by name.

use std::path::Path;
use std::process::Command;
use tailhook_tests::{ensure_plugins, tailhook_binary, workspace_root};

/// A 2 x 3 grid over the two-mass oscillator: the macro step and the input
/// extrapolation (master keys), 0.5 s each, plus a unit parameter held at
/// its scenario value (a key into a unit's table).
fn write_sweep(dir: &Path) -> std::path::PathBuf {
    let scenario = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let text = format!(
        r#"scenario = "{}"
description = "macro step x extrapolation"
expand = "grid"

[parameters]
"master.macro_step" = [2e-3, 1e-3]
"master.stop_time" = [0.5]
"master.extrapolation" = [0, 1, 2]
"units.right.parameters.kc" = [100.0]
"#,
        scenario.display()
    );
    let file = dir.join("grid.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn sweep(args: &[&str]) -> std::process::Output {
    ensure_plugins();
    Command::new(tailhook_binary()).arg("-q").arg("sweep").args(args).output().unwrap()
}

/// The unsharded table has the 6 runs in grid order (the first key varying
/// slowest) with every metric filled; three shards (3 worker threads
/// unsharded, 1 per shard) merged are identical to it; the error of a
/// finer macro step is smaller (the coupling converges), a check that the
/// swept values reached the runs.
#[test]
fn shards_merged_equal_the_unsharded_sweep() {
    let d = tempfile::tempdir().unwrap();
    let file = write_sweep(d.path());
    let whole = d.path().join("whole");
    let o = sweep(&[file.to_str().unwrap(), "--out", whole.to_str().unwrap(), "--jobs", "3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = std::fs::read_to_string(whole.join("results.csv")).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), 7, "{table}");
    assert!(lines[0].starts_with(
        "run,master.macro_step,master.stop_time,master.extrapolation,units.right.parameters.kc,status,message,"
    ));
    assert!(
        lines[1].starts_with("0,0.002,0.5,0,100.0,ok,,") && lines[4].starts_with("3,0.001,0.5,0,100.0,ok,,"),
        "{table}"
    );
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = header.iter().position(|h| *h == "max_abs_error_x1_m").expect("metric column");
    let err = |line: &str| line.split(',').nth(col).unwrap().parse::<f64>().unwrap();
    for k in 1..=3 {
        assert!(err(lines[k + 3]) < err(lines[k]), "finer step, smaller error: {} vs {}", lines[k + 3], lines[k]);
    }
    let sharded = d.path().join("sharded");
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let o = sweep(&[file.to_str().unwrap(), "--out", sharded.to_str().unwrap(), "--shard", &shard, "--jobs", "1"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let o = sweep(&["merge", sharded.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(sharded.join("results.csv")).unwrap(), table);
    assert!(sharded.join("runs/run-0005/summary.json").is_file());
}

/// A merge with shards missing merges the one present and names the missing
/// ones (exit 1: the table is not whole); a sweep key the scenario refuses
/// is a row with status `error` naming the key (and the exit status 1); a
/// sweep file with an unknown key, or a label of a column it does not
/// have, is refused (exit 2) naming the file and the key.
#[test]
fn bad_sweeps_and_merges_are_refused_by_name() {
    let d = tempfile::tempdir().unwrap();
    let file = write_sweep(d.path());
    let out = d.path().join("part");
    let o = sweep(&[file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--shard", "2/3"]);
    assert!(o.status.success());
    let o = Command::new(tailhook_binary()).args(["sweep", "merge", out.to_str().unwrap()]).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("shards [1, 3] of 3 are missing"), "{e}");
    let merged = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let runs: Vec<&str> = merged.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(runs, ["1", "4"], "shard 2 of 3 holds runs 1 and 4");

    let scenario = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let bad_value = d.path().join("bad_value.toml");
    std::fs::write(
        &bad_value,
        format!(
            "scenario = \"{}\"\n[parameters]\n\"master.macro_step\" = [1e-3, -1.0]\n\"master.stop_time\" = [0.1]\n",
            scenario.display()
        ),
    )
    .unwrap();
    let out = d.path().join("bad_value");
    let o = sweep(&[bad_value.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    let table = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let row = table.lines().nth(2).unwrap();
    assert!(row.starts_with("1,-1.0,0.1,error,") && row.contains("macro_step"), "{row}");

    let unknown = d.path().join("unknown.toml");
    std::fs::write(
        &unknown,
        format!("scenario = \"{}\"\nexpnad = \"zip\"\n[parameters]\n\"a.b\" = [1]\n", scenario.display()),
    )
    .unwrap();
    let o = sweep(&[unknown.to_str().unwrap(), "--out", d.path().join("u").to_str().unwrap()]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(e.contains("unknown.toml") && e.contains("expnad"), "{e}");

    // A label for a column the sweep neither varies nor plots, and a label
    // whose scale would draw nothing, are refused naming the file and key.
    for (label, says) in [
        ("\"master.stop_tme\" = { name = \"stop\", unit = \"s\" }", "not a swept key or a plotted metric"),
        ("\"master.stop_time\" = { name = \"stop\", unit = \"s\", scale = 0.0 }", "non-zero"),
    ] {
        let labelled = d.path().join("labelled.toml");
        let text = format!(
            "scenario = \"{}\"\n[parameters]\n\"master.stop_time\" = [0.1]\n[labels]\n{label}\n",
            scenario.display()
        );
        std::fs::write(&labelled, text).unwrap();
        let o = sweep(&[labelled.to_str().unwrap(), "--out", d.path().join("l").to_str().unwrap()]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{e}");
        assert!(e.contains("labelled.toml") && e.contains("labels.\"master.stop_t") && e.contains(says), "{e}");
    }
}

/// A scenario that keeps an energy ledger adds its closure to the table:
/// two short landings (0.3 s, wings level and rolled 3 deg) whose units
/// close their books to well under 1e-3 (landing ledger test: 2e-6).
#[test]
fn the_ledger_closure_is_a_column() {
    let d = tempfile::tempdir().unwrap();
    let scenario = workspace_root().join("scenarios/paper/landing_roll_0.toml");
    let file = d.path().join("ledger.toml");
    std::fs::write(
        &file,
        format!(
            "scenario = \"{}\"\n[parameters]\n\"master.stop_time\" = [0.3]\n\"units.uav.parameters.roll\" = [0.0, 0.0524]\n",
            scenario.display()
        ),
    )
    .unwrap();
    let out = d.path().join("out");
    let o = sweep(&[file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = header.iter().position(|h| *h == "energy_ledger_closure").expect("closure column");
    for row in &lines[1..] {
        let closure: f64 = row.split(',').nth(col).unwrap().parse().unwrap();
        assert!((0.0..1e-3).contains(&closure), "{row}");
    }
}

/// A scenario with `[[limits]]` adds the verdict to the table: `safe` and
/// the `violated` lines. The two-mass oscillator against its closed form
/// at a 1 ms macro step, 1 cm allowed on x1: the zero-order hold's coupling
/// error (first order, 0.10 m measured) breaks it, quadratic extrapolation
/// (1.2e-5 m) holds it: an order of magnitude above the bound and three
/// below.
#[test]
fn the_verdict_is_a_column() {
    let d = tempfile::tempdir().unwrap();
    let base = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let scenario = d.path().join("limited.toml");
    std::fs::write(
        &scenario,
        format!(
            "base = \"{}\"\n[[limits]]\nmetric = \"max_abs_error_x1_m\"\nmax = 0.01\nwhy = \"1 cm\"\n",
            base.display()
        ),
    )
    .unwrap();
    let file = d.path().join("sweep.toml");
    std::fs::write(
        &file,
        format!(
            "scenario = \"{}\"\n[parameters]\n\"master.stop_time\" = [0.5]\n\"master.extrapolation\" = [0, 2]\n",
            scenario.display()
        ),
    )
    .unwrap();
    let out = d.path().join("out");
    let o = sweep(&[file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut table = csv::Reader::from_path(out.join("results.csv")).unwrap();
    let header = table.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name} column"));
    let (safe, violated) = (col("safe"), col("violated"));
    let rows: Vec<csv::StringRecord> = table.records().map(Result::unwrap).collect();
    assert_eq!(&rows[0][safe], "false");
    assert!(
        rows[0][violated].contains("max_abs_error_x1_m = ") && rows[0][violated].contains("> 0.01"),
        "{:?}",
        rows[0]
    );
    assert_eq!((&rows[1][safe], &rows[1][violated]), ("true", "[]"));
    let n = tailhook_master::sweep::table::count_safe(&out.join("results.csv")).unwrap();
    assert_eq!(n, Some((1, 2)));
}
