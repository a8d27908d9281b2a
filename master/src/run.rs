//! One run of a scenario: load and check, initialize, step, observe, and
//! write recording.mcap (always valid, even after a failure) and summary.json.

use crate::algorithm::{self, StepControl, Verdict};
use crate::audit::EnergyAudit;
use crate::ledger::Ledger;
use crate::limits::Limits;
use crate::metrics::Metrics;
use crate::record::scene::Scene;
use crate::record::{CsvRecorder, McapRecorder, Observer};
use crate::scenario::{AlgorithmKind, Clock, Scenario, ScenarioError};
use crate::system::{Override, System, UnitFailure};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;
use tailhook_interfaces::import::Verbosity;

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Folder for recording.mcap, summary.json (and recording.csv).
    pub out_dir: PathBuf,
    pub overrides: Vec<Override>,
    pub verbosity: Verbosity,
    /// Draw a progress bar (on a terminal only).
    pub progress: bool,
    /// Write recording.csv even if the scenario does not ask for it.
    pub csv: bool,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    pub summary: Value,
    pub failure: Option<UnitFailure>,
    /// The signal that stopped the run early (crate::interrupt), if one did.
    pub interrupted: Option<i32>,
    /// Why the recording could not be written (path, OS error, simulated
    /// time), which stopped the run there.
    pub recording_failure: Option<String>,
    /// A unit refused its parameters when initialized: the scenario is bad
    /// input (the same message `tailhook check` gives). `failure` says it too.
    pub refused: Option<ScenarioError>,
    pub summary_path: PathBuf,
    pub recording_path: PathBuf,
}

/// Why a run could not start.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
}

/// Checks that the chosen algorithm can run this system: non-iterative
/// algorithms refuse direct-feedthrough loops (naming the loop), and
/// rollback (iterative coupling, step control) needs every unit to save and
/// restore its state.
pub fn check_algorithm(scenario: &Scenario, sys: &System) -> Result<(), ScenarioError> {
    let master = &scenario.spec.master;
    let file = scenario.file.as_path();
    if master.algorithm != AlgorithmKind::Iterative {
        if let Some(cycle) = sys.feedthrough_loop() {
            return Err(ScenarioError::at(
                file,
                "master.algorithm",
                format!(
                    "direct-feedthrough loop {cycle}: {} cannot solve it; use algorithm = \"iterative\"",
                    master.algorithm.name()
                ),
            ));
        }
    }
    let needs_rollback = master.algorithm == AlgorithmKind::Iterative || master.step_control.is_some();
    let missing = sys.units_without_rollback();
    if needs_rollback && !missing.is_empty() {
        let what = if master.step_control.is_some() { "master.step_control" } else { "master.algorithm" };
        return Err(ScenarioError::at(
            file,
            what,
            format!("needs every unit to roll back (canGetAndSetFMUstate), but these cannot: {}", missing.join(", ")),
        ));
    }
    Ok(())
}

/// Loads, initializes and checks the scenario without stepping (`tailhook check`).
pub fn check(scenario: &Scenario, overrides: &[Override]) -> Result<System, RunError> {
    let mut sys = System::load(scenario, overrides, Verbosity::Quiet)?;
    Metrics::new(scenario, &sys)?;
    EnergyAudit::new(scenario, &sys)?;
    Ledger::new(scenario, &sys)?;
    Limits::new(scenario)?;
    check_algorithm(scenario, &sys)?;
    Scene::resolve(&scenario.spec.scene, &sys, &scenario.file)?;
    sys.initialize(&scenario.clock).map_err(|f| {
        ScenarioError::at(&scenario.file, format!("units.{}", f.unit), format!("initialization failed: {}", f.message))
    })?;
    Ok(sys)
}

pub fn run(scenario: &Scenario, opts: &RunOptions) -> Result<RunOutcome, RunError> {
    let wall = Instant::now();
    let mut sys = System::load(scenario, &opts.overrides, opts.verbosity)?;
    let mut metrics = Metrics::new(scenario, &sys)?;
    let mut audit = EnergyAudit::new(scenario, &sys)?;
    let mut ledger = Ledger::new(scenario, &sys)?;
    let limits = Limits::new(scenario)?;
    check_algorithm(scenario, &sys)?;
    let io = |path: &std::path::Path| {
        let path = path.to_path_buf();
        move |source| RunError::Io { path, source }
    };
    // Everything that can refuse the scenario comes before the folder is
    // touched (a refused scenario leaves the previous run's folder alone).
    let scene = Scene::resolve(&scenario.spec.scene, &sys, &scenario.file)?;
    std::fs::create_dir_all(&opts.out_dir).map_err(io(&opts.out_dir))?;
    let summary_path = opts.out_dir.join("summary.json");
    let csv_wanted = opts.csv || scenario.spec.record.csv;
    clear_previous_run(&opts.out_dir, csv_wanted).map_err(io(&opts.out_dir))?;
    // A run folder says from the start what is in it: a run that dies
    // leaves "running" here, never the previous run's "completed".
    let running = json!({
        "scenario": scenario.file.display().to_string(),
        "description": scenario.spec.description,
        "status": "running",
        "stop_time": scenario.spec.master.stop_time,
        "recording": "recording.mcap",
    });
    write_atomically(&summary_path, &running).map_err(io(&summary_path))?;
    let recording_path = opts.out_dir.join("recording.mcap");
    let master = &scenario.spec.master;
    let mut meta = BTreeMap::new();
    meta.insert("scenario".into(), scenario.file.display().to_string());
    if let Ok(abs) = std::path::absolute(&scenario.file) {
        meta.insert("scenario_path".into(), abs.display().to_string());
    }
    meta.insert("algorithm".into(), master.algorithm.name().into());
    meta.insert("extrapolation".into(), master.extrapolation.to_string());
    meta.insert("macro_step_s".into(), format!("{:?}", master.macro_step));
    meta.insert("tailhook_version".into(), env!("CARGO_PKG_VERSION").into());
    let recorder = McapRecorder::create(&recording_path, meta, scene)
        .map(|r| r.forecast_size(scenario.clock.start, scenario.clock.stop));
    let recorder = recorder.map_err(|source| {
        // Best effort: the folder should not say "running" for a run that never stepped.
        let failed = json!({"scenario": scenario.file.display().to_string(), "status": "failed",
            "recording_failure": format!("cannot create {}: {source}", recording_path.display())});
        let _ = write_atomically(&summary_path, &failed);
        RunError::Io { path: recording_path.clone(), source }
    })?;
    let mut observers: Vec<Box<dyn Observer>> = vec![Box::new(recorder)];
    let mut observer_paths = vec![recording_path.clone()];
    if csv_wanted {
        let p = opts.out_dir.join("recording.csv");
        observers.push(Box::new(CsvRecorder::create(&p).map_err(io(&p))?));
        observer_paths.push(p);
    }
    let mut master_names = vec!["macro_step_s".to_string()];
    if !audit.is_empty() {
        master_names.extend(audit.signal_names());
    }
    // The first write that fails stops the run (issue 16: on a full disk a
    // run simulated on to its stop time and then exited as bad input, with
    // neither the OS's cause nor the time).
    let mut io_error: Option<String> = None;
    let describe = |k: usize, e: std::io::Error, ticks: i64| {
        format!(
            "cannot write {}: {} at t = {} s; the run stopped there",
            observer_paths[k].display(),
            tailhook_interfaces::error_with_causes(&e),
            Clock::seconds(ticks)
        )
    };
    for (k, o) in observers.iter_mut().enumerate() {
        if let Err(e) = o.begin(&sys, &master_names) {
            io_error.get_or_insert(describe(k, e, scenario.clock.start));
        }
    }

    let clock = scenario.clock;
    let mut algo = algorithm::from_spec(master, &sys);
    let mut control = master.step_control.clone().map(|c| StepControl::new(c, master.extrapolation, clock.step));
    let mut steps_taken = 0u64;
    let mut simulated_until = clock.start;
    let mut interrupted = None;
    let mut failure = sys.initialize(&clock).err();
    // A unit refusing its parameters at initialization is bad input, as
    // `tailhook check` reports it (exit 2), not a failure of the simulation.
    let refused = failure.as_ref().map(|f| {
        ScenarioError::at(&scenario.file, format!("units.{}", f.unit), format!("initialization failed: {}", f.message))
    });
    let t0 = Clock::seconds(clock.start);
    let rolls_back = algo.needs_rollback() || control.is_some() || (master.extrapolation >= 2 && sys.can_roll_back());
    if failure.is_none() && rolls_back {
        failure = sys.verify_rollback(t0, Clock::seconds(clock.step)).err();
    }
    if failure.is_none() {
        failure = algo.start(&mut sys, t0).err();
    }
    if failure.is_none() {
        audit.start(&sys, t0);
        ledger.start(&sys);
        metrics.observe(t0, &sys);
        let master_values = |audit: &EnergyAudit, h: i64| {
            let mut v = vec![Clock::seconds(h)];
            if !audit.is_empty() {
                v.extend(audit.signal_values());
            }
            v
        };
        for (k, o) in observers.iter_mut().enumerate() {
            if let Err(e) = o.record(clock.start, &sys, &master_values(&audit, clock.step)) {
                io_error.get_or_insert(describe(k, e, clock.start));
            }
        }
        let bar = progress_bar(opts.progress, (clock.stop - clock.start).max(1) as u64);
        let report_every = ((clock.stop - clock.start) / 200).max(1);
        let mut next_report = clock.start;
        let mut next_record = clock.start + clock.record_every;
        let mut states = Vec::new();
        let mut t = clock.start;
        while t < clock.stop && io_error.is_none() {
            if let Some(signal) = crate::interrupt::pending() {
                interrupted = Some(signal);
                break;
            }
            let wanted = control.as_ref().map_or(clock.step, |c| c.proposal());
            let h = wanted.min(clock.stop - t).min(next_record - t);
            let (ts, hs) = (Clock::seconds(t), Clock::seconds(h));
            if control.is_some() {
                if let Err(f) = sys.save_states(&mut states, ts) {
                    failure = Some(f);
                    break;
                }
            }
            if let Err(f) = algo.step(&mut sys, ts, hs) {
                failure = Some(f);
                break;
            }
            if let Some(c) = &mut control {
                let error = algo.interface_error(&sys);
                if c.judge(error, h) == Verdict::Reject {
                    if let Err(f) = sys.restore_states(&states, ts) {
                        failure = Some(f);
                        break;
                    }
                    algo.rewind(ts);
                    continue;
                }
            }
            steps_taken += 1;
            audit.observe_step(&sys, ts, hs);
            t += h;
            metrics.observe(Clock::seconds(t), &sys);
            if t >= next_record || t == clock.stop {
                next_record += clock.record_every;
                for (k, o) in observers.iter_mut().enumerate() {
                    if let Err(e) = o.record(t, &sys, &master_values(&audit, h)) {
                        io_error.get_or_insert(describe(k, e, t));
                    }
                }
            }
            if t >= next_report {
                next_report += report_every;
                let elapsed = wall.elapsed().as_secs_f64().max(1e-9);
                bar.set_position((t - clock.start) as u64);
                bar.set_message(format!(
                    "t = {:.4} s, {:.2}x real time",
                    Clock::seconds(t),
                    (Clock::seconds(t) - t0) / elapsed
                ));
            }
        }
        bar.finish_and_clear();
        simulated_until = t;
    }
    for (k, o) in observers.iter_mut().enumerate() {
        if let Err(e) = o.end() {
            io_error.get_or_insert(describe(k, e, simulated_until));
        }
    }
    let wall_s = wall.elapsed().as_secs_f64();
    let simulated = Clock::seconds(simulated_until - clock.start);
    let units: serde_json::Map<String, Value> = sys
        .units
        .iter()
        .map(|u| {
            (
                u.name.clone(),
                json!({
                    "plugin": u.plugin,
                    "library": u.fmu.library_path.display().to_string(),
                    "model_name": u.fmu.model.model_name,
                    "guid": u.fmu.model.guid,
                    "steps": u.steps,
                    "wall_time_s": u.busy.as_secs_f64(),
                }),
            )
        })
        .collect();
    let energy = (!audit.is_empty()).then(|| audit.to_json());
    let metric_values = metrics.to_json();
    let summary = json!({
        "scenario": scenario.file.display().to_string(),
        "scenario_path": std::path::absolute(&scenario.file).ok().map(|p| p.display().to_string()),
        "description": scenario.spec.description,
        "status": match (&failure, &io_error, interrupted) {
            (Some(_), _, _) | (None, Some(_), _) => "failed",
            (None, None, Some(_)) => "interrupted",
            (None, None, None) => "completed",
        },
        "recording_failure": io_error,
        "failure": failure.as_ref().map(|f| json!({"unit": f.unit, "time": f.time, "message": f.message})),
        "interrupted": interrupted.map(|s| json!({"signal": crate::interrupt::name(s), "time": Clock::seconds(simulated_until)})),
        "algorithm": algo.name(),
        "extrapolation": master.extrapolation,
        "start_time": master.start_time,
        "stop_time": master.stop_time,
        "macro_step": master.macro_step,
        "macro_steps": steps_taken,
        "simulated_time_s": simulated,
        "wall_time_s": wall_s,
        "real_time_factor": simulated / wall_s.max(1e-12),
        "units": units,
        "metrics": metric_values,
        "verdict": (!limits.is_empty()).then(|| match (interrupted, &failure) {
            (Some(signal), None) => limits.not_judged(&format!(
                "interrupted by {} at t = {} s: the limits judge a whole run",
                crate::interrupt::name(signal),
                Clock::seconds(simulated_until)
            )),
            _ => limits.verdict(&metric_values, failure.as_ref().map(|f| f.unit.as_str())),
        }),
        "coupling_energy_error_j": energy.as_ref().map(|e| e["coupling_energy_error_j"].clone()),
        "energy_audit": energy,
        "energy_ledger": (!ledger.is_empty()).then(|| ledger.to_json(&sys, &audit)),
        "algorithm_report": algo.report(),
        "step_control": control.as_ref().map(StepControl::report),
        "recording": "recording.mcap",
    });
    write_atomically(&summary_path, &summary).map_err(io(&summary_path))?;
    Ok(RunOutcome { summary, failure, interrupted, recording_failure: io_error, refused, summary_path, recording_path })
}

/// Writes `value` to `path` through a temporary file renamed over it, so
/// that a reader sees the old summary or the new one, never half of one.
fn write_atomically(path: &std::path::Path, value: &Value) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(value).expect("a JSON value always serializes") + "\n";
    let partial = path.with_extension("json.partial");
    std::fs::write(&partial, text)?;
    std::fs::rename(&partial, path)
}

/// Removes what an earlier run left in `out` that this one would not
/// replace: its CSV (when this run writes none) and its plots, so a folder
/// never mixes two runs' files (issue 16: a run that died left the previous
/// run's summary and plots beside its own truncated recording).
fn clear_previous_run(out: &std::path::Path, csv: bool) -> std::io::Result<()> {
    let remove_file = |p: std::path::PathBuf| match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    };
    if !csv {
        remove_file(out.join("recording.csv"))?;
    }
    match std::fs::remove_dir_all(out.join("plots")) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

fn progress_bar(wanted: bool, steps: u64) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !wanted || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(steps);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent:>3}% {msg}")
            .expect("template is valid")
            .progress_chars("=> "),
    );
    bar
}
