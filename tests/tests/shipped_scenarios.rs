//! Every scenario shipped under scenarios/ loads, wires, sets its parameters
//! and initializes (`tailhook check`), so a renamed parameter or port in a
//! unit cannot leave a broken scenario behind. Sweep files (those with a
//! top-level `scenario` key) are checked run by run, with each run's values
//! applied; a sampled study by the runs holding each key's smallest and
//! largest value. The tire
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

/// A sweep file names its scenario at the top level; a scenario names none.
fn is_sweep(file: &std::path::Path) -> bool {
    let text = std::fs::read_to_string(file).unwrap();
    toml::from_str::<toml::Table>(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display())).contains_key("scenario")
}

/// The runs to check: all of a listed sweep; of a sampled one (hundreds of
/// runs), those at each key's extremes, where a value a unit refuses lies.
fn runs_to_check(sweep: &tailhook_master::sweep::Sweep) -> Vec<&tailhook_master::sweep::RunSpec> {
    if sweep.design == tailhook_master::sweep::Design::Listed {
        return sweep.runs.iter().collect();
    }
    let mut picked: Vec<usize> = vec![0];
    for j in 0..sweep.keys.len() {
        let value = |i: usize| sweep.runs[i].values[j].as_float().unwrap_or(0.0);
        let by = |a: &usize, b: &usize| value(*a).total_cmp(&value(*b));
        picked.extend((0..sweep.runs.len()).min_by(by));
        picked.extend((0..sweep.runs.len()).max_by(by));
    }
    picked.sort_unstable();
    picked.dedup();
    picked.into_iter().map(|i| &sweep.runs[i]).collect()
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
        if is_sweep(f) {
            let sweep = tailhook_master::sweep::Sweep::load(f).unwrap_or_else(|e| panic!("{e}"));
            for r in runs_to_check(&sweep) {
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

/// An axis title names its quantity and ends with its unit in parentheses:
/// "hook-cable force (kN)", "roll (deg)", "safe (1 yes, 0 no)".
fn has_unit(label: &str) -> bool {
    let Some(open) = label.rfind(" (") else { return false };
    label.ends_with(')') && label.len() > open + 3 && !label[..open].trim().is_empty()
}

/// Issue 20: every axis of every shipped plot carries its quantity and unit.
/// Time plots' abscissa is "t (s)" by construction; a profile plot names
/// its own; a sweep plot's axes come from its `y_label` or its `[labels]`.
#[test]
fn every_axis_of_every_shipped_plot_has_a_unit() {
    let mut files = Vec::new();
    scenario_files(&workspace_root().join("scenarios"), &mut files);
    files.sort();
    let mut missing = Vec::new();
    let mut axes = 0;
    for f in &files {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        if is_sweep(f) {
            let sweep = tailhook_master::sweep::Sweep::load(f).unwrap_or_else(|e| panic!("{e}"));
            for p in &sweep.plots {
                let y = match (&p.y_label, p.y.as_slice()) {
                    (Some(l), _) => l.clone(),
                    (None, [one]) => sweep.labels.axis(one),
                    (None, _) => String::new(),
                };
                for (axis, label) in [("x", sweep.labels.axis(&p.x)), ("y", y)] {
                    axes += 1;
                    if !has_unit(&label) {
                        missing.push(format!("{name}: plot \"{}\" {axis} axis \"{label}\"", p.name));
                    }
                }
            }
            continue;
        }
        let s = tailhook_master::scenario::load(f).unwrap_or_else(|e| panic!("{e}"));
        for p in &s.spec.plots {
            let x = match p.kind {
                tailhook_master::scenario::PlotKind::Time => Some("t (s)".to_string()),
                tailhook_master::scenario::PlotKind::Profile => p.x_label.clone(),
            };
            for (axis, label) in [("x", x), ("y", p.y_label.clone())] {
                axes += 1;
                let label = label.unwrap_or_default();
                if !has_unit(&label) {
                    missing.push(format!("{name}: plot \"{}\" {axis} axis \"{label}\"", p.name));
                }
            }
        }
    }
    println!("{axes} axes checked");
    assert!(axes > 40, "{axes} axes");
    assert!(missing.is_empty(), "axes without a quantity and unit:\n{}", missing.join("\n"));
    assert!(!has_unit("N") && !has_unit("m/s, m") && !has_unit("(m)") && has_unit("runout (m)"));
}
