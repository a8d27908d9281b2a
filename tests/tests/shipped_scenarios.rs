//! Every scenario shipped under scenarios/ loads, wires, sets its parameters
//! and initializes (`tailhook check`), so a renamed parameter or port in a
//! unit cannot leave a broken scenario behind. Sweep files (`sweep_*.toml`)
//! are checked run by run, with each run's values applied. The tire
//! template's parameter sets (scenarios/tires/) are not scenarios: each is
//! checked through the scenarios that name it.

use tailhook_tests::{ensure_plugins, workspace_root};

fn scenario_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n == "tires") {
                continue;
            }
            scenario_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "toml") {
            out.push(p);
        }
    }
}

#[test]
#[ignore = "slow (66 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn every_shipped_scenario_checks() {
    ensure_plugins();
    let mut files = Vec::new();
    scenario_files(&workspace_root().join("scenarios"), &mut files);
    files.sort();
    assert!(files.len() >= 7, "{files:?}");
    for f in &files {
        if f.file_name().is_some_and(|n| n.to_string_lossy().starts_with("sweep_")) {
            let sweep = tailhook_master::sweep::Sweep::load(f).unwrap_or_else(|e| panic!("{e}"));
            for r in &sweep.runs {
                let s = tailhook_master::scenario::load_with(&sweep.scenario, &sweep.edits(r))
                    .unwrap_or_else(|e| panic!("{}: run {}: {e}", f.display(), r.index));
                tailhook_master::check(&s, &[]).unwrap_or_else(|e| panic!("{}: run {}: {e}", f.display(), r.index));
            }
            continue;
        }
        let s = tailhook_master::scenario::load(f).unwrap_or_else(|e| panic!("{e}"));
        tailhook_master::check(&s, &[]).unwrap_or_else(|e| panic!("{e}"));
    }
}
