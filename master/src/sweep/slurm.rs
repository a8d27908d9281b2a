//! A sweep as a Slurm job array (`tailhook sweep FILE --slurm`).
//!
//! Array task K of N runs `tailhook sweep FILE --shard K/N` into the sweep's
//! folder, the same shards a hand-written job array would run, so the merged
//! table equals a local run's byte for byte. This module writes the sbatch
//! script (`DIR/slurm/sweep.sbatch`), submits it and waits for the array by
//! polling `squeue`, not with `sbatch --wait`: polling lets the command show
//! how many tasks are left and cancel the array (`scancel`) on Ctrl-C.
//! Every path in the script is absolute, as a task starts on a compute node
//! whose working folder need not be the submitter's.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The most array tasks [`default_shards`] asks for: enough to fill a few
/// nodes, few enough that the scheduler's per-task overhead (a few seconds
/// each) stays small against the runs and that the folder holds a readable
/// number of shard tables and logs.
pub const MAX_DEFAULT_SHARDS: usize = 64;

/// How often [`wait`] asks `squeue` about the array [s]: often enough to
/// notice the end within a couple of seconds, rarely enough not to load the
/// controller.
pub const POLL_S: f64 = 2.0;

/// How many `squeue` calls in a row may fail (the controller restarting or
/// busy) before [`wait`] gives up; with [`POLL_S`] about a minute.
const POLL_FAILURES: u32 = 30;

/// How the sweep is submitted as a job array.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SlurmOptions {
    /// The partition (queue) to submit to (`sbatch --partition`); `None`,
    /// the default: the cluster's default partition.
    pub partition: Option<String>,
    /// Wall-time limit of each array task in Slurm's format (`MM`, `MM:SS`,
    /// `HH:MM:SS`, `D-HH`, `D-HH:MM`, `D-HH:MM:SS`; `sbatch --time`); `None`,
    /// the default: the partition's default limit.
    pub time: Option<String>,
    /// At most this many array tasks running at once (the `%K` of
    /// `--array=1-N%K`), to leave room on a shared cluster; `None`, the
    /// default: as many as the scheduler starts.
    pub array_limit: Option<usize>,
    /// Array tasks, each one shard of the sweep (`--shard K/N`); default
    /// [`default_shards`] of the sweep's runs.
    pub shards: usize,
    /// CPUs Slurm gives each task (`--cpus-per-task`); the task runs its
    /// shard's runs on that many threads (`--jobs`). Default 1: runs are
    /// single-threaded, so parallelism comes from the array.
    pub cpus_per_task: usize,
    /// Wait for the array to finish, then merge its tables (the default);
    /// `false` submits it and returns at once.
    pub wait: bool,
    /// Run every unit of every run in a process of its own (`--isolate`);
    /// default `false`.
    pub isolate: bool,
}

impl SlurmOptions {
    /// The defaults for a sweep of `runs` runs.
    pub fn for_runs(runs: usize) -> Self {
        Self {
            partition: None,
            time: None,
            array_limit: None,
            shards: default_shards(runs),
            cpus_per_task: 1,
            wait: true,
            isolate: false,
        }
    }
}

/// Array tasks for a sweep of `runs` runs: one per run up to
/// [`MAX_DEFAULT_SHARDS`] (at least one).
pub fn default_shards(runs: usize) -> usize {
    runs.clamp(1, MAX_DEFAULT_SHARDS)
}

/// What the array runs and where; every path absolute.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Job {
    /// The tailhook binary each task runs.
    pub exe: PathBuf,
    /// The sweep file.
    pub sweep_file: PathBuf,
    /// The sweep's folder: shard tables, runs, and `slurm/` (script, logs).
    pub out_dir: PathBuf,
    /// The tasks' working folder (`--chdir`): the submitter's, so that a
    /// relative path the sweep's scenario resolves against it means the same.
    pub chdir: PathBuf,
    /// The job's name in `squeue`.
    pub name: String,
}

impl Job {
    /// The job for `sweep_file` into `out_dir` run by `exe`, each made
    /// absolute against the current folder; named `tailhook-<file stem>`.
    pub fn new(exe: &Path, sweep_file: &Path, out_dir: &Path) -> Result<Self, String> {
        let abs = |p: &Path, what: &str| {
            std::path::absolute(p).map_err(|e| format!("cannot make the {what} {} absolute: {e}", p.display()))
        };
        let stem = sweep_file.file_stem().map_or("sweep".into(), |s| s.to_string_lossy().into_owned());
        Ok(Self {
            exe: abs(exe, "tailhook binary")?,
            sweep_file: abs(sweep_file, "sweep file")?,
            out_dir: abs(out_dir, "output folder")?,
            chdir: std::env::current_dir().map_err(|e| format!("cannot read the current folder for --chdir: {e}"))?,
            name: format!("tailhook-{stem}"),
        })
    }

    /// `DIR/slurm/`, the script's and the logs' folder.
    pub fn slurm_dir(&self) -> PathBuf {
        self.out_dir.join("slurm")
    }

    /// `DIR/slurm/sweep.sbatch`.
    pub fn script_path(&self) -> PathBuf {
        self.slurm_dir().join("sweep.sbatch")
    }

    /// The log of array task `k` (its stdout and stderr).
    pub fn log_path(&self, k: usize) -> PathBuf {
        self.slurm_dir().join(format!("shard-{k}.log"))
    }
}

/// `text` as one word for a POSIX shell (and for sbatch's reading of
/// `#SBATCH` lines, which honours the same quotes): unchanged when every
/// character is one no shell treats specially, else in single quotes with
/// each `'` written `'\''`.
pub fn shell_quote(text: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "_-./,:=+@%".contains(c);
    if !text.is_empty() && text.chars().all(plain) {
        return text.to_string();
    }
    format!("'{}'", text.replace('\'', r"'\''"))
}

/// Checks a wall-time limit is in one of Slurm's formats (see
/// [`SlurmOptions::time`]), or `INFINITE` / `UNLIMITED`, so a typo is
/// refused before anything is written or submitted.
pub fn check_time(text: &str) -> Result<(), String> {
    let bad = || {
        format!(
            "--time {text}: expected Slurm's time format: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS \
             (e.g. 30 for 30 minutes, 2:00:00, 1-12), or INFINITE"
        )
    };
    if text.eq_ignore_ascii_case("infinite") || text.eq_ignore_ascii_case("unlimited") {
        return Ok(());
    }
    let number = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let (days, clock) = match text.split_once('-') {
        Some((d, c)) => (Some(d), c),
        None => (None, text),
    };
    let fields: Vec<&str> = clock.split(':').collect();
    let fits = match days {
        Some(d) => number(d) && (1..=3).contains(&fields.len()),
        None => (1..=3).contains(&fields.len()),
    };
    if fits && fields.iter().all(|f| number(f)) { Ok(()) } else { Err(bad()) }
}

/// A path as text for the script: refused when it is not UTF-8, or holds a
/// newline (it would end the line) or a backslash (sbatch reads it as an
/// escape in `#SBATCH` lines where the shell would not).
fn script_text<'a>(path: &'a Path, what: &str) -> Result<&'a str, String> {
    let text = path.to_str().ok_or_else(|| format!("the {what} {} is not UTF-8 text", path.display()))?;
    if text.contains(['\n', '\r', '\\']) {
        return Err(format!(
            "the {what} {text:?} holds a newline or a backslash, which an sbatch script cannot name reliably"
        ));
    }
    Ok(text)
}

/// The sbatch script: one array task per shard, each running
/// `tailhook --quiet sweep FILE --out DIR --shard K/N --jobs C`.
pub fn script(job: &Job, opts: &SlurmOptions) -> Result<String, String> {
    check(opts)?;
    let exe = script_text(&job.exe, "tailhook binary")?;
    let file = script_text(&job.sweep_file, "sweep file")?;
    let out = script_text(&job.out_dir, "output folder")?;
    let chdir = script_text(&job.chdir, "working folder")?;
    // `%` starts a replacement (`%a`, the task id) in --output: a literal one
    // in the folder's name is written `%%`.
    let log_dir = script_text(&job.slurm_dir(), "log folder")?.replace('%', "%%");
    let n = opts.shards;
    let array = match opts.array_limit {
        Some(k) => format!("1-{n}%{k}"),
        None => format!("1-{n}"),
    };
    let mut s = String::from("#!/bin/sh\n");
    s += "# Written by `tailhook sweep --slurm`: array task K runs shard K of the sweep;\n";
    s += "# `tailhook sweep merge` on the output folder joins their tables.\n";
    s += &format!("#SBATCH --job-name={}\n", shell_quote(&job.name));
    s += &format!("#SBATCH --array={array}\n");
    s += &format!("#SBATCH --output={}\n", shell_quote(&format!("{log_dir}/shard-%a.log")));
    s += &format!("#SBATCH --chdir={}\n", shell_quote(chdir));
    s += "#SBATCH --ntasks=1\n";
    s += &format!("#SBATCH --cpus-per-task={}\n", opts.cpus_per_task);
    if let Some(p) = &opts.partition {
        s += &format!("#SBATCH --partition={}\n", shell_quote(p));
    }
    if let Some(t) = &opts.time {
        s += &format!("#SBATCH --time={t}\n");
    }
    s += &format!(
        "exec {} --quiet sweep {} --out {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{n}\" --jobs {}{}\n",
        shell_quote(exe),
        shell_quote(file),
        shell_quote(out),
        opts.cpus_per_task,
        if opts.isolate { " --isolate" } else { "" }
    );
    Ok(s)
}

/// Refuses options no array could run: no tasks, no CPUs, a zero throttle,
/// a malformed time limit or partition name.
fn check(opts: &SlurmOptions) -> Result<(), String> {
    if opts.shards == 0 {
        return Err("--shards 0: expected at least one array task".into());
    }
    if opts.cpus_per_task == 0 {
        return Err("--jobs 0 per array task: expected at least one CPU per task".into());
    }
    if opts.array_limit == Some(0) {
        return Err("--array-limit 0: expected at least one task at once (or no --array-limit)".into());
    }
    if let Some(t) = &opts.time {
        check_time(t)?;
    }
    if let Some(p) = &opts.partition {
        if p.is_empty() || p.contains(|c: char| c.is_whitespace() || c == ',' || c == '\\') {
            return Err(format!("--partition {p:?}: expected one partition name (no spaces, commas or backslashes)"));
        }
    }
    Ok(())
}

/// Writes [`script`] to `DIR/slurm/sweep.sbatch`, creating the folder, and
/// removes the folder's shard tables, manifests and logs of an earlier
/// array: they would be merged with (or refused beside) this one's.
pub fn write_script(job: &Job, opts: &SlurmOptions) -> Result<PathBuf, String> {
    let text = script(job, opts)?;
    let dir = job.slurm_dir();
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {} for the sbatch script: {e}", dir.display()))?;
    remove_stale(&job.out_dir, |n| {
        (n.starts_with("results.shard-") && n.ends_with(".csv"))
            || (n.starts_with("sweep.shard-") && n.ends_with(".json"))
    })?;
    remove_stale(&dir, |n| n.starts_with("shard-") && n.ends_with(".log"))?;
    let path = job.script_path();
    std::fs::write(&path, text).map_err(|e| format!("cannot write the sbatch script {}: {e}", path.display()))?;
    Ok(path)
}

/// Removes the files of `dir` whose names `stale` picks.
fn remove_stale(dir: &Path, stale: impl Fn(&str) -> bool) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    for e in entries.flatten() {
        if stale(&e.file_name().to_string_lossy()) {
            let p = e.path();
            std::fs::remove_file(&p)
                .map_err(|err| format!("cannot remove {} of an earlier array: {err}", p.display()))?;
        }
    }
    Ok(())
}

/// Runs one of Slurm's client commands, its stdout on success; the error
/// names the command, and says whether it could not start (Slurm not
/// installed) or what it printed on stderr when it failed.
fn slurm_command(program: &str, args: &[&str]) -> Result<String, String> {
    let line = std::iter::once(program).chain(args.iter().copied()).collect::<Vec<_>>().join(" ");
    let out = Command::new(program).args(args).output().map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            format!("cannot run `{line}`: {program} is not on PATH (--slurm needs Slurm's client commands installed)")
        } else {
            format!("cannot run `{line}`: {e}")
        }
    })?;
    if !out.status.success() {
        return Err(format!("`{line}` failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr).trim()));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Submits the script with `sbatch --parsable`: the job id of the array.
pub fn submit(script: &Path) -> Result<u64, String> {
    let path = script.to_str().ok_or_else(|| format!("the sbatch script {} is not UTF-8 text", script.display()))?;
    let out = slurm_command("sbatch", &["--parsable", path])?;
    parse_job_id(&out)
}

/// The job id in `sbatch --parsable`'s output: `ID`, or `ID;CLUSTER` on a
/// federation of clusters.
fn parse_job_id(out: &str) -> Result<u64, String> {
    let text = out.trim();
    text.split(';')
        .next()
        .and_then(|id| id.trim().parse().ok())
        .ok_or_else(|| format!("sbatch --parsable printed {text:?}, expected a job id (a number)"))
}

/// How [`wait`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Waited {
    /// The array is no longer in the queue: every task ended (ok or not;
    /// the merge tells which shards are missing).
    Finished,
    /// This signal (SIGINT, SIGTERM) came first; the array was cancelled.
    Cancelled(i32),
}

/// Waits for array `job_id` of `tasks` tasks to leave the queue, asking
/// `squeue` every [`POLL_S`] and (with `progress`) saying on stderr how many
/// tasks are left whenever that changes. A signal (see
/// [`crate::interrupt::pending`]) cancels the array with `scancel`.
pub fn wait(job_id: u64, tasks: usize, progress: bool) -> Result<Waited, String> {
    let id = job_id.to_string();
    let mut failures = 0;
    let mut shown = None;
    loop {
        if let Some(signal) = crate::interrupt::pending() {
            slurm_command("scancel", &[&id])
                .map_err(|e| format!("{e}; the array may still be running: cancel it with `scancel {id}`"))?;
            return Ok(Waited::Cancelled(signal));
        }
        match slurm_command("squeue", &["-h", "-r", "-j", &id, "-o", "%i %t"]) {
            Ok(out) => {
                failures = 0;
                let states: Vec<&str> = out.lines().filter_map(|l| l.split_whitespace().nth(1)).collect();
                if states.is_empty() {
                    return Ok(Waited::Finished);
                }
                let running = states.iter().filter(|s| matches!(**s, "R" | "CG")).count();
                if progress && shown != Some((states.len(), running)) {
                    eprintln!("slurm job {id}: {} of {tasks} array tasks left, {running} running", states.len());
                    shown = Some((states.len(), running));
                }
            }
            // A job that has left the controller's memory (MinJobAge after
            // its end) is an invalid id to squeue: it is over.
            Err(e) if e.contains("Invalid job id") => return Ok(Waited::Finished),
            Err(e) => {
                failures += 1;
                if failures >= POLL_FAILURES {
                    return Err(format!(
                        "{e} ({failures} times in a row); the array may still be running: `squeue -j {id}` shows it"
                    ));
                }
            }
        }
        let next = Instant::now() + Duration::from_secs_f64(POLL_S);
        while Instant::now() < next && crate::interrupt::pending().is_none() {
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(out: &str) -> Job {
        Job {
            exe: "/opt/tailhook/bin/tailhook".into(),
            sweep_file: "/home/u/sweeps/grid.toml".into(),
            out_dir: out.into(),
            chdir: "/home/u".into(),
            name: "tailhook-grid".into(),
        }
    }

    #[test]
    fn the_array_line_has_the_throttle_only_when_asked() {
        let mut opts = SlurmOptions::for_runs(10);
        assert_eq!(opts.shards, 10);
        let s = script(&job("/scratch/out"), &opts).unwrap();
        assert!(s.contains("\n#SBATCH --array=1-10\n"), "{s}");
        assert!(s.contains("\n#SBATCH --cpus-per-task=1\n"), "{s}");
        assert!(s.contains("\n#SBATCH --output=/scratch/out/slurm/shard-%a.log\n"), "{s}");
        assert!(!s.contains("--partition") && !s.contains("--time"), "{s}");
        assert!(s.ends_with(
            "\nexec /opt/tailhook/bin/tailhook --quiet sweep /home/u/sweeps/grid.toml --out /scratch/out \
             --shard \"${SLURM_ARRAY_TASK_ID}/10\" --jobs 1\n"
        ));
        opts.array_limit = Some(4);
        opts.shards = 8;
        opts.cpus_per_task = 2;
        opts.partition = Some("short".into());
        opts.time = Some("0-02:00".into());
        opts.isolate = true;
        let s = script(&job("/scratch/out"), &opts).unwrap();
        assert!(s.contains("\n#SBATCH --array=1-8%4\n"), "{s}");
        assert!(s.contains("\n#SBATCH --partition=short\n#SBATCH --time=0-02:00\n"), "{s}");
        assert!(s.ends_with("--shard \"${SLURM_ARRAY_TASK_ID}/8\" --jobs 2 --isolate\n"), "{s}");
    }

    #[test]
    fn paths_with_spaces_quotes_and_percents_are_quoted() {
        assert_eq!(shell_quote("/a/b-c_d.toml"), "/a/b-c_d.toml");
        assert_eq!(shell_quote("/my runs/out"), "'/my runs/out'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert_eq!(shell_quote(""), "''");
        assert_eq!(shell_quote("$HOME"), "'$HOME'");
        let s = script(&job("/my runs/100% out"), &SlurmOptions::for_runs(3)).unwrap();
        assert!(s.contains("\n#SBATCH --output='/my runs/100%% out/slurm/shard-%a.log'\n"), "{s}");
        assert!(s.contains(" --out '/my runs/100% out' --shard"), "{s}");
        let bad = script(&job("/a\\b"), &SlurmOptions::for_runs(3)).unwrap_err();
        assert!(bad.contains("output folder") && bad.contains("backslash"), "{bad}");
    }

    #[test]
    fn defaults_and_bad_options() {
        assert_eq!(default_shards(0), 1);
        assert_eq!(default_shards(6), 6);
        assert_eq!(default_shards(500), MAX_DEFAULT_SHARDS);
        for ok in ["30", "30:00", "2:00:00", "1-12", "1-12:30", "1-12:30:00", "INFINITE"] {
            assert!(check_time(ok).is_ok(), "{ok}");
        }
        for bad in ["", "1h", "1:2:3:4", "-5", "1-", "1-2:3:4:5", "1:", "2 h"] {
            let e = check_time(bad).unwrap_err();
            assert!(e.contains("--time") && e.contains("HH:MM:SS"), "{bad}: {e}");
        }
        let opts = SlurmOptions { shards: 0, ..SlurmOptions::for_runs(3) };
        assert!(script(&job("/o"), &opts).unwrap_err().contains("--shards 0"));
        let opts = SlurmOptions { array_limit: Some(0), ..SlurmOptions::for_runs(3) };
        assert!(script(&job("/o"), &opts).unwrap_err().contains("--array-limit 0"));
        let opts = SlurmOptions { partition: Some("a b".into()), ..SlurmOptions::for_runs(3) };
        assert!(script(&job("/o"), &opts).unwrap_err().contains("--partition"));
        assert_eq!(parse_job_id("42\n"), Ok(42));
        assert_eq!(parse_job_id("42;cluster\n"), Ok(42));
        assert!(parse_job_id("Submitted batch job 42").unwrap_err().contains("expected a job id"));
    }
}
