//! Sweeps: one scenario, many runs. A sweep file ([`spec`]) expands lists of
//! scenario values into runs; [`run_sweep`] runs them (or one shard of them)
//! on a pool of worker threads, each run in its own folder
//! `runs/run-NNNN/` (summary.json, recording.mcap), and writes the results
//! table ([`table`]) and a manifest. Shards are for a batch scheduler's job
//! array: `--shard K/N` in job K, then [`merge`] joins them. A whole sweep
//! or a merge also gets its [`statistics`] (the odds of a safe arrest,
//! metric quantiles, effects) in sweep.json.

mod child;
pub mod plots;
pub mod sampling;
pub mod slurm;
pub mod spec;
pub mod statistics;
pub mod table;

pub use child::{Runner, TERM_GRACE_S};
pub use spec::{Design, Expand, PlotKind, RunSpec, Shard, Sweep, SweepPlot};

use crate::limits::limited_metrics;
use crate::run::{RunOptions, run};
use crate::scenario::load_with;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;
use table::{Manifest, Row, json_cell, manifest_name, table_name, value_cell};
use tailhook_interfaces::import::Verbosity;

/// How to run a sweep.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    pub out_dir: PathBuf,
    /// Worker threads (runs in parallel); 0: one per core.
    pub jobs: usize,
    pub shard: Option<Shard>,
    pub progress: bool,
    pub verbosity: Verbosity,
    /// Where each run runs: a worker thread, or (the CLI) a child process
    /// of its own, which a crash or the sweep's `timeout_s` ends alone.
    pub runner: Runner,
}

/// What a sweep produced.
#[derive(Debug, Clone)]
pub struct SweepReport {
    pub table: PathBuf,
    pub manifest: Manifest,
}

/// Runs the sweep's runs (those of the shard, if any) and writes the table.
///
/// A run that cannot start (a value the scenario refuses) or whose unit
/// fails is a row with its status and message, not an abort: a sweep maps
/// where things work. The metric columns come from the scenario with the
/// first run's values.
pub fn run_sweep(sweep: &Sweep, opts: &SweepOptions) -> Result<SweepReport, String> {
    let wall = Instant::now();
    let first = sweep.runs.first().ok_or("the sweep has no runs")?;
    let probe = load_with(&sweep.scenario, &sweep.edits(first)).map_err(|e| e.to_string())?;
    let mut metrics: Vec<String> = probe.spec.metrics.iter().map(|m| m.name.clone()).collect();
    metrics.push("coupling_energy_error_j".into());
    if !probe.spec.ledger.is_empty() {
        metrics.push("energy_ledger_closure".into());
    }
    if !probe.spec.limits.is_empty() {
        metrics.extend(["safe".into(), "violated".into()]);
    }
    let limited = limited_metrics(&probe.spec.limits);
    if sweep.timeout_s.is_some() && matches!(opts.runner, Runner::InThread) {
        return Err(format!(
            "{}: timeout_s needs each run in a process of its own (as `tailhook sweep` runs them)",
            sweep.file.display()
        ));
    }
    let selected: Vec<&RunSpec> =
        sweep.runs.iter().filter(|r| opts.shard.is_none_or(|s| s.contains(r.index))).collect();
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| format!("{}: {e}", opts.out_dir.display()))?;
    let jobs = if opts.jobs == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { opts.jobs };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| format!("cannot start {jobs} worker threads: {e}"))?;
    let bar = progress_bar(opts.progress, selected.len() as u64);
    let done = AtomicUsize::new(0);
    let results: Vec<(Row, f64)> = pool.install(|| {
        selected
            .par_iter()
            .map(|r| {
                let t = Instant::now();
                let row = one_run(sweep, r, &metrics, opts);
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                bar.set_position(n as u64);
                (row, t.elapsed().as_secs_f64())
            })
            .collect()
    });
    bar.finish_and_clear();
    let shard = opts.shard.map(|s| (s.k, s.n));
    let rows: Vec<Row> = results.iter().map(|(r, _)| r.clone()).collect();
    let table = opts.out_dir.join(table_name(shard));
    table::write(&table, &sweep.keys, &metrics, &rows)?;
    let statistics = match shard {
        None => Some(statistics::compute(sweep, &limited, &table)?),
        Some(_) => None,
    };
    let manifest = Manifest {
        sweep: absolute(&sweep.file),
        scenario: absolute(&sweep.scenario),
        total_runs: sweep.runs.len(),
        shard,
        runs_in_table: rows.len(),
        failed: rows.iter().filter(|r| r.status != "ok").count(),
        jobs,
        wall_time_s: wall.elapsed().as_secs_f64(),
        run_wall_time_s: results.iter().map(|(r, t)| (r.index, *t)).collect(),
        missing_shards: Vec::new(),
        statistics,
    };
    write_manifest(&opts.out_dir.join(manifest_name(shard)), &manifest)?;
    Ok(SweepReport { table, manifest })
}

/// The path from the filesystem root where it exists, so a merge or a plot
/// run from another folder (a Slurm job's) finds the sweep file.
fn absolute(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

fn write_manifest(path: &Path, manifest: &Manifest) -> Result<(), String> {
    let text = serde_json::to_string_pretty(manifest).map_err(|e| e.to_string())?;
    std::fs::write(path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))
}

/// Joins the shard tables in `dir` ([`table::merge`]; a partial folder
/// gives the table of the shards present), computes the statistics and
/// writes `dir/sweep.json`. Returns it and the shard count.
pub fn merge(dir: &Path) -> Result<(Manifest, usize), String> {
    let table::Merged { manifest: mut merged, shards } = table::merge(dir)?;
    let sweep =
        Sweep::load(&merged.sweep).map_err(|e| format!("{e} (the sweep file of the shards in {})", dir.display()))?;
    let first = sweep.runs.first().ok_or_else(|| format!("{}: the sweep has no runs", merged.sweep.display()))?;
    let probe = load_with(&sweep.scenario, &sweep.edits(first)).map_err(|e| e.to_string())?;
    merged.statistics =
        Some(statistics::compute(&sweep, &limited_metrics(&probe.spec.limits), &dir.join(table_name(None)))?);
    write_manifest(&dir.join(manifest_name(None)), &merged)?;
    Ok((merged, shards))
}

/// One run into `out/runs/run-NNNN`, as a row.
fn one_run(sweep: &Sweep, r: &RunSpec, metrics: &[String], opts: &SweepOptions) -> Row {
    let values = r.values.iter().map(value_cell).collect();
    let mut row =
        Row { index: r.index, values, status: "ok", message: String::new(), cells: vec![String::new(); metrics.len()] };
    if let Some(signal) = crate::interrupt::pending() {
        row.status = "interrupted";
        row.message = format!("not started: the sweep was interrupted by {}", crate::interrupt::name(signal));
        return row;
    }
    let dir = opts.out_dir.join("runs").join(format!("run-{:04}", r.index));
    if let Runner::Process { exe, isolate_units } = &opts.runner {
        let timeout = sweep.timeout_s.map(std::time::Duration::from_secs_f64);
        let verbose = opts.verbosity == Verbosity::Debug;
        let job =
            child::ChildRun { exe, isolate_units: *isolate_units, file: &sweep.file, dir: &dir, timeout, verbose };
        child::run_in_child(&job, &mut row, |row, s| fill_cells(row, metrics, s));
        return row;
    }
    let scenario = match load_with(&sweep.scenario, &sweep.edits(r)) {
        Ok(s) => s,
        Err(e) => {
            row.status = "error";
            row.message = e.to_string();
            return row;
        }
    };
    let run_opts = RunOptions { out_dir: dir, verbosity: opts.verbosity, ..Default::default() };
    match run(&scenario, &run_opts) {
        Ok(outcome) => {
            if let Some(f) = &outcome.failure {
                row.status = "failed";
                row.message = f.to_string();
            } else if let Some(m) = &outcome.recording_failure {
                row.status = "failed";
                row.message = m.clone();
            } else if let Some(signal) = outcome.interrupted {
                row.status = "interrupted";
                row.message = format!(
                    "interrupted by {} at t = {} s",
                    crate::interrupt::name(signal),
                    outcome.summary["simulated_time_s"]
                );
            }
            fill_cells(&mut row, metrics, &outcome.summary);
        }
        Err(e) => {
            row.status = "error";
            row.message = e.to_string();
        }
    }
    row
}

/// Copies a run summary's values of the table's metric columns into `row`.
fn fill_cells(row: &mut Row, metrics: &[String], s: &serde_json::Value) {
    for (cell, name) in row.cells.iter_mut().zip(metrics) {
        let v = s["metrics"]
            .get(name)
            .or_else(|| s.get(name))
            .or_else(|| name.strip_prefix("energy_ledger_").and_then(|k| s["energy_ledger"].get(k)))
            .or_else(|| s["verdict"].get(name))
            .filter(|v| !v.is_null());
        if let Some(v) = v {
            *cell = json_cell(v);
        }
    }
}

/// Run `index` of the sweep in `file` into `out_dir`, as the child process
/// of a sweep runs it (`tailhook sweep-run`).
pub fn run_one(file: &Path, index: usize, run_opts: &RunOptions, isolate: bool) -> Result<crate::RunOutcome, String> {
    let sweep = Sweep::load(file).map_err(|e| e.to_string())?;
    let r = sweep
        .runs
        .iter()
        .find(|r| r.index == index)
        .ok_or_else(|| format!("{}: the sweep has no run {index} (it has {})", file.display(), sweep.runs.len()))?;
    let mut scenario = load_with(&sweep.scenario, &sweep.edits(r)).map_err(|e| e.to_string())?;
    if isolate {
        for u in scenario.spec.units.values_mut() {
            u.isolation = crate::scenario::IsolationKind::Process;
        }
    }
    run(&scenario, run_opts).map_err(|e| e.to_string())
}

fn progress_bar(wanted: bool, runs: u64) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !wanted || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(runs);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} runs")
            .expect("template is valid")
            .progress_chars("=> "),
    );
    bar
}
