//! `tailhook sweep FILE --slurm` against a real Slurm: the test starts a
//! single-node cluster of its own on localhost (munged, slurmctld, slurmd in
//! a temporary folder, on a private munge socket and free ports, so a
//! system Slurm or munge is neither used nor disturbed), submits a sweep as
//! a job array and checks the merged table equals a local run's byte for
//! byte; then `--no-wait` with every other flag, merged later, and Ctrl-C
//! cancelling a waiting array. It installs Slurm (apt-get) when missing
//! and it can; it skips, saying why, only when it cannot.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};
use tailhook_tests::{tailhook_binary, workspace_root};

/// The daemons and client commands the test needs.
const TOOLS: [&str; 8] = ["munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"];

/// Where a tool is: on PATH, or in an sbin folder a non-login PATH may lack.
fn find_tool(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .chain(["/usr/sbin", "/usr/bin", "/sbin", "/usr/local/sbin", "/usr/local/bin"].map(PathBuf::from))
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

fn missing_tools() -> Vec<&'static str> {
    TOOLS.into_iter().filter(|t| find_tool(t).is_none()).collect()
}

/// Whether this process runs as root (the effective uid in /proc/self/status).
fn is_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("Uid:")).and_then(|l| l.split_whitespace().nth(2)).map(|u| u == "0")
        })
        .unwrap_or(false)
}

/// `apt-get update` and `apt-get install -y slurm-wlm munge`; the error
/// says which step failed and how.
fn install_slurm() -> Result<(), String> {
    for args in [&["update", "-qq"][..], &["install", "-y", "-qq", "slurm-wlm", "munge"][..]] {
        let o = Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .output()
            .map_err(|e| format!("cannot run apt-get {}: {e}", args.join(" ")))?;
        if !o.status.success() {
            let err = String::from_utf8_lossy(&o.stderr);
            return Err(format!("apt-get {} failed ({}): {}", args.join(" "), o.status, err.trim()));
        }
    }
    Ok(())
}

/// Slurm and munge are installed, or installed now. `false` (the test
/// skips) only where they are missing and cannot be installed; under CI a
/// failed install attempt fails the test instead, as CI must run it.
fn ensure_slurm() -> bool {
    let missing = missing_tools();
    if missing.is_empty() {
        return true;
    }
    if !is_root() {
        eprintln!("skipping: {missing:?} not installed, and not root, so `apt-get install slurm-wlm munge` cannot run");
        return false;
    }
    eprintln!("{missing:?} not installed: apt-get install -y slurm-wlm munge");
    let why = match install_slurm() {
        Ok(()) if missing_tools().is_empty() => return true,
        Ok(()) => format!("installed slurm-wlm and munge, but {:?} are still missing", missing_tools()),
        Err(e) => e,
    };
    assert!(std::env::var_os("CI").is_none(), "CI must run the Slurm test, but Slurm is missing: {why}");
    eprintln!("skipping: Slurm is missing and could not be installed: {why}");
    false
}

/// Two TCP ports nothing listens on now (the OS picks them, both bound at
/// once so they differ), for the daemons to bind a moment later; not
/// Slurm's defaults, so a system Slurm keeps its own.
fn free_ports() -> (u16, u16) {
    let bind = || std::net::TcpListener::bind("0.0.0.0:0").expect("an ephemeral TCP port");
    let (a, b) = (bind(), bind());
    (a.local_addr().unwrap().port(), b.local_addr().unwrap().port())
}

/// This user's name, for SlurmUser and SlurmdUser.
fn user_name() -> String {
    let o = Command::new("id").arg("-un").output().expect("id -un runs");
    String::from_utf8_lossy(&o.stdout).trim().to_string()
}

/// A daemon this test started in the foreground: its pid is the child's.
struct Daemon {
    name: &'static str,
    child: Child,
    log: PathBuf,
}

/// A single-node Slurm cluster in a temporary folder. Dropping it (also on
/// a panic) cancels its jobs and stops exactly the daemons it started, by
/// their pids, the last started first.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
    daemons: Vec<Daemon>,
}

impl Cluster {
    fn start(dir: &Path) -> Cluster {
        let mut cluster = Cluster { dir: dir.to_path_buf(), conf: dir.join("slurm.conf"), daemons: Vec::new() };
        for sub in ["munge", "state", "spool"] {
            std::fs::create_dir_all(dir.join(sub)).unwrap();
        }
        // A key of its own (munged refuses one others may read: mode 0400).
        let key = dir.join("munge/munge.key");
        let o =
            Command::new(find_tool("mungekey").unwrap()).arg("--create").arg("--keyfile").arg(&key).output().unwrap();
        assert!(o.status.success(), "mungekey --create failed: {}", String::from_utf8_lossy(&o.stderr));
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o400)).unwrap();
        // --force: munged refuses a socket in a folder others cannot enter
        // (the temporary folder is 0700); the test's clients are this user.
        let socket = dir.join("munge/munge.socket");
        let path_arg = |flag: &str, p: PathBuf| format!("--{flag}={}", p.display());
        let munged = vec![
            "--foreground".to_string(),
            "--force".to_string(),
            path_arg("socket", socket.clone()),
            path_arg("key-file", key),
            path_arg("pid-file", dir.join("munge/munged.pid")),
            path_arg("log-file", dir.join("munge/munged.log")),
            path_arg("seed-file", dir.join("munge/munged.seed")),
        ];
        cluster.spawn("munged", &munged);
        cluster.wait_for("the munge socket", Duration::from_secs(10), || socket.exists());

        let host = std::fs::read_to_string("/proc/sys/kernel/hostname").expect("the hostname");
        let host = host.trim().split('.').next().unwrap().to_string();
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
        let user = user_name();
        let (ctld_port, slurmd_port) = free_ports();
        let d = dir.display();
        let conf = format!(
            "ClusterName=tailhooktest\n\
             SlurmctldHost={host}(127.0.0.1)\n\
             SlurmctldPort={ctld_port}\n\
             SlurmdPort={slurmd_port}\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={socket}\n\
             SlurmUser={user}\n\
             SlurmdUser={user}\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldLogFile={d}/slurmctld.log\n\
             SlurmdLogFile={d}/slurmd.log\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             MpiDefault=none\n\
             SchedulerType=sched/backfill\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN\n\
             PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
            socket = socket.display(),
        );
        std::fs::write(&cluster.conf, conf).unwrap();
        let conf_args = ["-D".to_string(), "-f".to_string(), cluster.conf.display().to_string()];
        cluster.spawn("slurmctld", &conf_args);
        cluster.spawn("slurmd", &conf_args);
        cluster
    }

    /// Starts `name` (in the foreground, so the child is the daemon) with
    /// its output in DIR/NAME.out.
    fn spawn(&mut self, name: &'static str, args: &[String]) {
        let log = self.dir.join(format!("{name}.out"));
        let out = std::fs::File::create(&log).unwrap();
        let child = Command::new(find_tool(name).unwrap())
            .args(args)
            .env("SLURM_CONF", &self.conf)
            .stdin(Stdio::null())
            .stdout(out.try_clone().unwrap())
            .stderr(out)
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {name}: {e}"));
        self.daemons.push(Daemon { name, child, log });
    }

    /// A Slurm client command (or tailhook) pointed at this cluster.
    fn command(&self, program: impl AsRef<std::ffi::OsStr>) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    /// The end of each daemon's output, for a failure's message.
    fn logs(&self) -> String {
        let mut s = String::new();
        for d in &self.daemons {
            let text = std::fs::read_to_string(&d.log).unwrap_or_default();
            let tail: Vec<&str> = text.lines().rev().take(15).collect();
            s += &format!("\n--- {} ({}):\n", d.name, d.log.display());
            for line in tail.into_iter().rev() {
                s += line;
                s += "\n";
            }
        }
        s
    }

    /// Polls `ready` every 0.2 s until it holds; panics (with the daemons'
    /// logs) when `timeout` passes first or a daemon has exited.
    fn wait_for(&mut self, what: &str, timeout: Duration, mut ready: impl FnMut() -> bool) {
        let start = Instant::now();
        loop {
            if ready() {
                return;
            }
            let exited = self.daemons.iter_mut().find_map(|d| Some((d.name, d.child.try_wait().ok()??)));
            if let Some((name, status)) = exited {
                panic!("{name} exited ({status}) while waiting for {what}:{}", self.logs());
            }
            assert!(start.elapsed() < timeout, "no {what} after {timeout:?}:{}", self.logs());
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// Waits (up to 60 s) for `sinfo` to show the node idle.
    fn wait_idle(&mut self) {
        let mut sinfo = self.command("sinfo");
        sinfo.args(["-h", "-N", "-o", "%T"]);
        self.wait_for("idle node in sinfo", Duration::from_secs(60), || {
            sinfo.output().is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "idle")
        });
    }

    /// The ids of the jobs in this cluster's queue.
    fn queued(&self) -> Vec<String> {
        let o = self.command("squeue").args(["-h", "-o", "%F"]).output();
        o.map(|o| String::from_utf8_lossy(&o.stdout).lines().map(str::to_string).collect()).unwrap_or_default()
    }

    /// Whether job `id` (an array's id) is out of the queue within `timeout`.
    fn gone_within(&self, id: &str, timeout: Duration) -> bool {
        let start = Instant::now();
        while start.elapsed() < timeout {
            if !self.queued().iter().any(|j| j == id) {
                return true;
            }
            std::thread::sleep(Duration::from_millis(500));
        }
        false
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let mut ids = self.queued();
        ids.dedup();
        if !ids.is_empty() {
            let _ = self.command("scancel").args(&ids).status();
            let start = Instant::now();
            while !self.queued().is_empty() && start.elapsed() < Duration::from_secs(10) {
                std::thread::sleep(Duration::from_millis(200));
            }
        }
        for d in self.daemons.iter_mut().rev() {
            let pid = nix::unistd::Pid::from_raw(d.child.id() as i32);
            if d.child.try_wait().ok().flatten().is_none() {
                let _ = nix::sys::signal::kill(pid, nix::sys::signal::Signal::SIGTERM);
                let start = Instant::now();
                while d.child.try_wait().ok().flatten().is_none() && start.elapsed() < Duration::from_secs(5) {
                    std::thread::sleep(Duration::from_millis(50));
                }
                let _ = d.child.kill();
            }
            let _ = d.child.wait();
        }
    }
}

/// Six Monte Carlo runs of the two-mass oscillator, 0.5 s each: the
/// coupling stiffness and the initial velocity drawn (the study the odds
/// issue runs on a cluster), so the array's shards must draw what the
/// local run draws.
fn write_sweep(dir: &Path) -> PathBuf {
    let scenario = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let text = format!(
        r#"scenario = "{}"
description = "coupling stiffness and initial velocity, as a Slurm job array"
expand = "monte-carlo"
samples = 6
seed = 22

[distributions]
"units.right.parameters.kc" = {{ kind = "uniform", min = 50.0, max = 300.0 }}
"units.left.parameters.v1_0" = {{ kind = "normal", mean = 100.0, sd = 10.0 }}
"master.stop_time" = {{ kind = "discrete", values = [0.5] }}
"#,
        scenario.display()
    );
    let file = dir.join("kc.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn check_ok(what: &str, o: &Output) {
    assert!(
        o.status.success(),
        "{what}: {}\nstdout: {}\nstderr: {}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn table(dir: &Path) -> String {
    let path = dir.join("results.csv");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The sweep as a 3-task array (waited for, merged) gives the local run's
/// table byte for byte, with its script and one log per task in
/// DIR/slurm/ (the folder's name has a space, which the script quotes);
/// `--no-wait` with the partition, time limit and throttle prints the job
/// id and a later `tailhook sweep merge` gives the same table; Ctrl-C while
/// waiting cancels the array (exit 130, the queue empty).
#[test]
#[ignore = "slow (13 s, and apt-get install slurm-wlm munge where missing): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn a_slurm_job_array_gives_the_local_table() {
    if !ensure_slurm() {
        return;
    }
    let tailhook = tailhook_binary();
    let d = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let mut cluster = Cluster::start(&d.path().join("cluster"));
    cluster.wait_idle();
    eprintln!("slurm cluster up in {:.1} s", t0.elapsed().as_secs_f64());
    let file = write_sweep(d.path());

    let local = d.path().join("local");
    let o = Command::new(&tailhook).arg("-q").arg("sweep").arg(&file).arg("--out").arg(&local).output().unwrap();
    check_ok("the local sweep", &o);
    let expected = table(&local);
    assert_eq!(expected.lines().count(), 7, "{expected}");

    let t = Instant::now();
    let array = d.path().join("out with space/array");
    let o = cluster
        .command(&tailhook)
        .arg("sweep")
        .arg(&file)
        .args(["--slurm", "--shards", "3", "--out"])
        .arg(&array)
        .output()
        .unwrap();
    eprintln!("--slurm --shards 3 in {:.1} s:\n{}", t.elapsed().as_secs_f64(), String::from_utf8_lossy(&o.stderr));
    check_ok(&format!("the sweep as a job array{}", cluster.logs()), &o);
    assert_eq!(table(&array), expected, "the array's merged table differs from the local run's");
    let script = std::fs::read_to_string(array.join("slurm/sweep.sbatch")).unwrap();
    assert!(script.contains("\n#SBATCH --array=1-3\n"), "{script}");
    for k in 1..=3 {
        assert!(array.join(format!("slurm/shard-{k}.log")).is_file(), "no log of task {k}");
    }

    let later = d.path().join("later");
    let o = cluster
        .command(&tailhook)
        .arg("-q")
        .arg("sweep")
        .arg(&file)
        .args(["--slurm", "--no-wait", "--shards", "2", "--array-limit", "1", "--time", "5", "--partition", "debug"])
        .arg("--out")
        .arg(&later)
        .output()
        .unwrap();
    check_ok("the sweep submitted with --no-wait", &o);
    let id = String::from_utf8_lossy(&o.stdout).trim().to_string();
    assert!(id.parse::<u64>().is_ok(), "--no-wait printed {id:?}, expected the job id");
    let script = std::fs::read_to_string(later.join("slurm/sweep.sbatch")).unwrap();
    assert!(script.contains("\n#SBATCH --array=1-2%1\n") && script.contains("\n#SBATCH --time=5\n"), "{script}");
    assert!(cluster.gone_within(&id, Duration::from_secs(120)), "job {id} still queued after 120 s{}", cluster.logs());
    let o = Command::new(&tailhook).arg("-q").args(["sweep", "merge"]).arg(&later).output().unwrap();
    check_ok("tailhook sweep merge after --no-wait", &o);
    assert_eq!(table(&later), expected, "the --no-wait array's merged table differs from the local run's");

    let mut child = cluster
        .command(&tailhook)
        .arg("sweep")
        .arg(&file)
        .args(["--slurm", "--shards", "6", "--array-limit", "1", "--out"])
        .arg(d.path().join("cancelled"))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut said = String::new();
    let id = loop {
        let mut line = String::new();
        assert!(stderr.read_line(&mut line).unwrap() > 0, "tailhook ended before submitting: {said}");
        said += &line;
        if let Some(rest) = line.strip_prefix("submitted slurm job ") {
            break rest.split(':').next().unwrap().to_string();
        }
    };
    nix::sys::signal::kill(nix::unistd::Pid::from_raw(child.id() as i32), nix::sys::signal::Signal::SIGINT).unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "{said}{rest}");
    assert!(rest.contains(&format!("cancelled slurm job {id}")), "{said}{rest}");
    assert!(cluster.gone_within(&id, Duration::from_secs(30)), "job {id} still queued after Ctrl-C{}", cluster.logs());
    eprintln!("the whole test in {:.1} s", t0.elapsed().as_secs_f64());
}
