//! `tailhook sweep` and `tailhook sweep merge`.

use crate::Outcome;
use std::path::{Path, PathBuf};
use tailhook_interfaces::import::Verbosity;
use tailhook_master::RunOptions;
use tailhook_master::sweep::{Runner, Shard, Sweep, SweepOptions, run_sweep, table};

pub fn main(
    file: &Path,
    out: Option<PathBuf>,
    jobs: usize,
    shard: Option<&str>,
    isolate: bool,
    quiet: bool,
    verbosity: Verbosity,
) -> Result<Outcome, String> {
    let sweep = Sweep::load(file).map_err(|e| e.to_string())?;
    let shard = shard.map(Shard::parse).transpose()?;
    let stem = file.file_stem().map_or("sweep".to_string(), |s| s.to_string_lossy().into_owned());
    let opts = SweepOptions {
        out_dir: out.unwrap_or_else(|| Path::new("out").join(stem)),
        jobs,
        shard,
        progress: !quiet,
        verbosity,
        runner: Runner::Process {
            exe: std::env::current_exe()
                .map_err(|e| format!("cannot find the tailhook binary to run each run: {e}"))?,
            isolate_units: isolate,
        },
    };
    let report = run_sweep(&sweep, &opts)?;
    let m = &report.manifest;
    if !quiet {
        eprintln!(
            "{} of {} runs ({} not ok) on {} threads in {:.1} s: {}",
            m.runs_in_table,
            m.total_runs,
            m.failed,
            m.jobs,
            m.wall_time_s,
            report.table.display()
        );
    }
    if let Some(s) = &m.statistics {
        crate::statistics::print(s);
    }
    if shard.is_none() {
        match tailhook_master::sweep::plots::render(&sweep, &opts.out_dir) {
            Ok(w) if !quiet && !w.is_empty() => eprintln!("plots: {}", opts.out_dir.join("plots").display()),
            Ok(_) => {}
            Err(e) => eprintln!("warning: {e}"),
        }
        crate::report::after(&opts.out_dir, quiet);
    }
    if let Some(signal) = tailhook_master::interrupt::pending() {
        eprintln!(
            "interrupted by {}: the table has every run, those not finished marked `interrupted`",
            tailhook_master::interrupt::name(signal)
        );
        return Ok(Outcome::Interrupted(signal));
    }
    Ok(if m.failed > 0 { Outcome::RunFailed } else { Outcome::Done })
}

pub fn merge(dir: &Path, quiet: bool) -> Result<Outcome, String> {
    let (m, shards) = tailhook_master::sweep::merge(dir)?;
    if !quiet {
        eprintln!(
            "merged {} of {} runs into {}",
            m.runs_in_table,
            m.total_runs,
            dir.join(table::table_name(None)).display()
        );
    }
    if let Some(s) = &m.statistics {
        crate::statistics::print(s);
    }
    let sweep = Sweep::load(&m.sweep).map_err(|e| e.to_string())?;
    match tailhook_master::sweep::plots::render(&sweep, dir) {
        Ok(w) if !quiet && !w.is_empty() => eprintln!("plots: {}", dir.join("plots").display()),
        Ok(_) => {}
        Err(e) => eprintln!("warning: {e}"),
    }
    if !m.missing_shards.is_empty() {
        eprintln!(
            "shards {:?} of {shards} are missing, and their runs from the table and its statistics: run each with \
             `tailhook sweep {} --out {} --shard K/{shards}`, then merge again",
            m.missing_shards,
            m.sweep.display(),
            dir.display()
        );
        return Ok(Outcome::RunFailed);
    }
    Ok(if m.failed > 0 { Outcome::RunFailed } else { Outcome::Done })
}

/// `tailhook sweep-run`: one run of a sweep in this process, its exit
/// status that of `tailhook run`.
pub fn run_one(
    file: &Path,
    index: usize,
    out: PathBuf,
    isolate: bool,
    verbosity: Verbosity,
) -> Result<Outcome, String> {
    let opts = RunOptions { out_dir: out, verbosity, ..Default::default() };
    let outcome = tailhook_master::sweep::run_one(file, index, &opts, isolate)?;
    if let Some(signal) = outcome.interrupted {
        return Ok(Outcome::Interrupted(signal));
    }
    if outcome.failure.is_some() || outcome.recording_failure.is_some() {
        return Ok(Outcome::RunFailed);
    }
    Ok(Outcome::Done)
}

/// `tailhook sweep FILE --slurm` and its flags (all but `--slurm` need it).
#[derive(clap::Args)]
pub struct SlurmFlags {
    /// Submit the sweep to Slurm as a job array, one shard per task
    /// (DIR/slurm/sweep.sbatch, logs DIR/slurm/shard-K.log), wait for it
    /// (Ctrl-C cancels it) and merge the shard tables into DIR/results.csv.
    #[arg(long, conflicts_with = "shard")]
    pub slurm: bool,
    /// The Slurm partition to submit to (default: the cluster's default).
    #[arg(long, requires = "slurm", value_name = "P")]
    pub partition: Option<String>,
    /// Wall-time limit of each array task in Slurm's format: MM, MM:SS,
    /// HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (default: the partition's).
    #[arg(long, requires = "slurm", value_name = "T")]
    pub time: Option<String>,
    /// At most K array tasks at once (--array=1-N%K; default: no limit).
    #[arg(long, requires = "slurm", value_name = "K")]
    pub array_limit: Option<usize>,
    /// Array tasks, each one shard of the sweep (default: one per run, at
    /// most 64).
    #[arg(long, requires = "slurm", value_name = "N")]
    pub shards: Option<usize>,
    /// Submit and return at once, printing the job id on stdout; merge the
    /// tables with `tailhook sweep merge DIR` once the array is done.
    #[arg(long, requires = "slurm")]
    pub no_wait: bool,
}

/// `tailhook sweep FILE --slurm`: writes the sbatch script, submits it and,
/// unless `--no-wait`, waits for the array and merges its shard tables.
/// `jobs` is per array task (0: 1), as each task gets that many CPUs.
pub fn slurm_main(
    file: &Path,
    out: Option<PathBuf>,
    jobs: usize,
    isolate: bool,
    flags: &SlurmFlags,
    quiet: bool,
) -> Result<Outcome, String> {
    use tailhook_master::sweep::slurm::{self, Job, SlurmOptions, Waited};
    let sweep = Sweep::load(file).map_err(|e| e.to_string())?;
    let runs = sweep.runs.len();
    if runs == 0 {
        return Err(format!("{}: the sweep has no runs to submit", file.display()));
    }
    let mut opts = SlurmOptions::for_runs(runs);
    if let Some(n) = flags.shards {
        if n > runs && !quiet {
            eprintln!(
                "note: --shards {n} is more than the sweep's {runs} runs: submitting {runs} tasks of one run each"
            );
        }
        opts.shards = n.min(runs);
    }
    opts.partition = flags.partition.clone();
    opts.time = flags.time.clone();
    opts.array_limit = flags.array_limit;
    opts.cpus_per_task = jobs.max(1);
    opts.wait = !flags.no_wait;
    opts.isolate = isolate;
    let stem = file.file_stem().map_or("sweep".to_string(), |s| s.to_string_lossy().into_owned());
    let out_dir = out.unwrap_or_else(|| Path::new("out").join(stem));
    let exe = std::env::current_exe()
        .map_err(|e| format!("cannot find the tailhook binary for the array tasks to run: {e}"))?;
    let job = Job::new(&exe, file, &out_dir)?;
    let script = slurm::write_script(&job, &opts)?;
    let id = slurm::submit(&script)?;
    let logs = job.slurm_dir().join("shard-K.log");
    let merge_line = format!("tailhook sweep merge {}", slurm::shell_quote(&job.out_dir.to_string_lossy()));
    if !opts.wait {
        println!("{id}");
        if !quiet {
            eprintln!(
                "submitted slurm job {id}: {} array tasks ({}), logs {}; once `squeue -j {id}` no longer lists it: {merge_line}",
                opts.shards,
                script.display(),
                logs.display()
            );
        }
        return Ok(Outcome::Done);
    }
    if !quiet {
        eprintln!(
            "submitted slurm job {id}: {} array tasks of up to {} runs on {} CPU(s) each ({}); waiting, Ctrl-C cancels it",
            opts.shards,
            runs.div_ceil(opts.shards),
            opts.cpus_per_task,
            script.display()
        );
    }
    if let Waited::Cancelled(signal) = slurm::wait(id, opts.shards, !quiet)? {
        eprintln!(
            "interrupted by {}: cancelled slurm job {id}; `{merge_line}` joins the shards that finished",
            tailhook_master::interrupt::name(signal)
        );
        return Ok(Outcome::Interrupted(signal));
    }
    merge(&job.out_dir, quiet)
        .map_err(|e| format!("{e} (after slurm job {id}; each task's output is in {})", logs.display()))
}
